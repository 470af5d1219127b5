// The block form of the pair terms (physics/sph_pair_block.h) against the
// scalar sph_pair (physics/sph_pair.h): for every combination of the
// options it covers, random pairs, equal and unequal h, every kernel and
// dimension, each stored term must be the scalar one to the bit; and the
// kernel's block gradient equals grad_over_r_inv to the bit, inside and
// outside the support. Each check runs at every vector level this CPU has
// (simd_level.h: the loop compiled for SSE2, AVX2, AVX-512, as the pair
// loop's are): each must give the scalar bits.
#include "physics/sph_pair_block.h"
#include "simd_level.h"

#include "random_particle.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

using namespace magi;

namespace {

// bitwise equality (0.0 and -0.0 differ; the sums they enter do not care,
// but the block form claims the same bits)
::testing::AssertionResult same_bits(double a, double b)
{
  if (std::memcmp(&a, &b, sizeof(double)) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " != " << b << " (difference " << a - b << ")";
}

// the pair-term tests' constants, with conduction's alpha 0.8 and both
// parts of its signal (pressure weight 1, velocity weight 0.5)
PairTerms terms(const Kernel &k)
{
  PairTerms t = magi_test::test_terms(k);
  t.cond_alpha = 0.8;
  t.cond_wp = 1.0;
  t.cond_wv = 0.5;
  return t;
}

// sph_pair_block compiled for one instruction set, as pair_magi_block.h's wrappers compile the pair loop
template <int DENS, int VISC, int HEAT, int STRENGTH>
MAGI_TARGET_BASE void block_base(const PairTerms &t, const double *a, PairBlock &blk)
{
  sph_pair_block<DENS, VISC, HEAT, STRENGTH>(t, a, blk);
}
#if MAGI_SIMD_X86
template <int DENS, int VISC, int HEAT, int STRENGTH>
MAGI_TARGET_AVX2 void block_avx2(const PairTerms &t, const double *a, PairBlock &blk)
{
  sph_pair_block<DENS, VISC, HEAT, STRENGTH>(t, a, blk);
}
template <int DENS, int VISC, int HEAT, int STRENGTH>
MAGI_TARGET_AVX512 void block_avx512(const PairTerms &t, const double *a, PairBlock &blk)
{
  sph_pair_block<DENS, VISC, HEAT, STRENGTH>(t, a, blk);
}
#endif

template <int DENS, int VISC, int HEAT, int STRENGTH>
void block_at(int level, const PairTerms &t, const double *a, PairBlock &blk)
{
#if MAGI_SIMD_X86
  if (level == SIMD_AVX512) return block_avx512<DENS, VISC, HEAT, STRENGTH>(t, a, blk);
  if (level == SIMD_AVX2) return block_avx2<DENS, VISC, HEAT, STRENGTH>(t, a, blk);
#endif
  block_base<DENS, VISC, HEAT, STRENGTH>(t, a, blk);
}

template <int DENS, int VISC, int HEAT, int STRENGTH> void check(const Kernel &kern, unsigned seed, bool vary_h)
{
  const PairTerms t = terms(kern);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  magi_test::Draw draw;
  draw.s = true;
  draw.vary_h = vary_h;
  int checked = 0;
  for (int trial = 0; trial < 6; trial++) {
    const magi_test::Particle pa = magi_test::random_particle(gen, 1.0, draw);
    double a[rec::SIZE] = {0.0};
    fill_record<HEAT, STRENGTH>(t, a, pa.x, pa.v, pa.m, pa.rho, pa.p, pa.c, pa.e, pa.h, pa.divv, pa.s, 1.0);
    fill_viscosity(a, 0.3 + u(gen), 0.2 + 0.8 * u(gen));
    // a block of neighbors, some beyond the support (kept: the pair loop
    // keeps those its distance test lets through, q may still reach the support)
    PairBlock blk;
    static double b[PAIR_BLOCK][rec::SIZE];
    const int n = PAIR_BLOCK - 3 * trial;
    for (int k = 0; k < n; k++) {
      magi_test::Particle pb = magi_test::random_particle(gen, 1.0, draw);
      const double span = 0.7 * kern.support();
      for (int c = 0; c < 3; c++) pb.x[c] = pa.x[c] + span * (2.0 * u(gen) - 1.0);
      if (k == 1) pb.h = pa.h;    // an equal-h pair
      std::memset(b[k], 0, sizeof(b[k]));
      fill_record<HEAT, STRENGTH>(t, b[k], pb.x, pb.v, pb.m, pb.rho, pb.p, pb.c, pb.e, pb.h, pb.divv, pb.s, 1.0);
      fill_viscosity(b[k], 0.3 + u(gen), 0.2 + 0.8 * u(gen));
      for (int c = 0; c < 3; c++) blk.dx[c][k] = a[rec::X + c] - b[k][rec::X + c];
      blk.rsq[k] = blk.dx[0][k] * blk.dx[0][k] + blk.dx[1][k] * blk.dx[1][k] + blk.dx[2][k] * blk.dx[2][k];
      blk.hij[k] = 0.5 * (a[rec::H] + b[k][rec::H]);
      gather_record<DENS, VISC, HEAT, STRENGTH>(blk, k, b[k]);
    }
    blk.n = n;
    // every h equal: odd trials take the kernel pass's one-h branch
    if (!vary_h && trial % 2) blk.h_all = a[rec::H];
    static PairBlock in;
    in = blk;
    for (int level = SIMD_BASE; level <= simd_cpu_level(); level++) {
    blk = in;
    block_at<DENS, VISC, HEAT, STRENGTH>(level, t, a, blk);
    for (int k = 0; k < n; k++) {
      // the scalar form, each addition into zeroed accumulators
      double ca[acc::SIZE] = {0.0}, cb[acc::SIZE] = {0.0};
      sph_pair<DENS, VISC, HEAT, STRENGTH>(t, a, b[k], blk.rsq[k], blk.hij[k], ca, cb, nullptr, nullptr);
      // the block's terms added the way the pair loop adds them
      double xa[acc::SIZE] = {0.0}, xb[acc::SIZE] = {0.0};
      xa[acc::DRHO] += blk.drho_a[k];
      xb[acc::DRHO] += blk.drho_b[k];
      for (int c = 0; c < 3; c++) {
        xa[acc::F + c] += blk.fa[c][k];
        xb[acc::F + c] -= blk.fa[c][k];
      }
      xa[acc::DE] += blk.de_a[k];
      xb[acc::DE] += blk.de_b[k];
      if (HEAT & HEAT_WALL) {
        xa[acc::DE] += blk.heat_a[k];
        xb[acc::DE] += blk.heat_b[k];
      }
      if (HEAT & HEAT_CONDUCTION) {
        xa[acc::DE] += blk.cond_a[k];
        xb[acc::DE] += blk.cond_b[k];
      }
      constexpr bool GRAD = STRENGTH || VISC == VISC_BALSARA;
      if (GRAD)
        for (int c = 0; c < 9; c++) {
          xa[acc::L + c] -= blk.la[c][k];
          xb[acc::L + c] -= blk.lb[c][k];
        }
      const int ncols = GRAD ? acc::L + 9 : acc::L;
      for (int c = 0; c < ncols; c++) {
        EXPECT_TRUE(same_bits(xa[c], ca[c])) << "a column " << c << " pair " << k << " simd " << simd_name(level);
        EXPECT_TRUE(same_bits(xb[c], cb[c])) << "b column " << c << " pair " << k << " simd " << simd_name(level);
      }
      checked += ca[acc::DRHO] != 0.0;
    }
    }
  }
  EXPECT_GT(checked, 100 * (simd_cpu_level() + 1));    // most pairs were inside the support
}

template <int DENS, int VISC, int HEAT> void check_strength(const Kernel &k, unsigned seed)
{
  check<DENS, VISC, HEAT, 0>(k, seed, true);
  check<DENS, VISC, HEAT, 1>(k, seed + 1, true);
  check<DENS, VISC, HEAT, 0>(k, seed + 2, false);
  check<DENS, VISC, HEAT, 1>(k, seed + 3, false);
}

template <int DENS, int VISC> void check_heat(const Kernel &k, unsigned seed)
{
  check_strength<DENS, VISC, 0>(k, seed);
  check_strength<DENS, VISC, HEAT_WALL>(k, seed + 10);
  check_strength<DENS, VISC, HEAT_CONDUCTION>(k, seed + 20);
  check_strength<DENS, VISC, HEAT_WALL | HEAT_CONDUCTION>(k, seed + 30);
}

template <int DENS> void check_visc(const Kernel &k, unsigned seed)
{
  check_heat<DENS, VISC_OFF>(k, seed);
  check_heat<DENS, VISC_CONST>(k, seed + 100);
  check_heat<DENS, VISC_PARTICLE>(k, seed + 200);
  check_heat<DENS, VISC_BALSARA>(k, seed + 300);
}

}    // namespace

TEST(SphPairBlock, SameBitsAsScalarPairTermsEveryOption)
{
  const Kernel cubic(KernelType::CUBIC, 3);
  check_visc<CONTINUITY>(cubic, 1);
  check_visc<CONTINUITY_VOLUME>(cubic, 1001);
  check_visc<SUMMATION>(cubic, 2001);
}

TEST(SphPairBlock, SameBitsAsScalarPairTermsEveryKernel)
{
  for (int kind = 0; kind < NKERNELS; kind++)
    for (int d = 1; d <= 3; d++) {
      const Kernel k(static_cast<KernelType>(kind), d);
      check<CONTINUITY, VISC_CONST, 0, 1>(k, 5000 + 10 * kind + d, true);
      check<CONTINUITY, VISC_CONST, 0, 0>(k, 6000 + 10 * kind + d, false);
    }
}

TEST(SphPairBlock, KernelBlockGradientSameBitsInsideAndOutside)
{
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int n = 301;
  double r[n], ir[n], h[n], ih[n], out[n];
  for (int kind = 0; kind < NKERNELS; kind++)
    for (int d = 1; d <= 3; d++) {
      const Kernel k(static_cast<KernelType>(kind), d);
      for (int i = 0; i < n; i++) {
        h[i] = 0.5 + u(gen);
        ih[i] = 1.0 / h[i];
        // q from 0 to 1.1 support, and the pieces' joins exactly
        const double q = i < 5 ? (i == 4 ? k.support() : 1.0 * i) : 1.1 * k.support() * u(gen);
        r[i] = q * h[i];
        ir[i] = 1.0 / r[i];
      }
      r[0] = 1e-300;    // next to coincident: finite
      ir[0] = 1e300;
      k.grad_over_r_block(n, r, ir, h, ih, out);
      int inside = 0;
      for (int i = 0; i < n; i++) {
        EXPECT_TRUE(same_bits(out[i], k.grad_over_r_inv(r[i], ir[i], h[i], ih[i])))
            << Kernel::name(k.type()) << " d " << d << " r/h " << r[i] * ih[i];
        inside += out[i] != 0.0;
      }
      EXPECT_GT(inside, 200);
    }
}
