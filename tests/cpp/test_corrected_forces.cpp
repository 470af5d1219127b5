// The corrected-gradient pair terms (physics/sph_pair.h, CORR; pair_style
// magi gradient corrected/forces, Bonet & Lok 1999): per pair with random
// M^-1 the force is antisymmetric and the energy rates balance its work;
// at M = I they are the plain terms; the velocity gradient is the plain
// one times M^-1 (gradient corrected's L M^-1); on a small lattice with
// free surfaces L is exact for a linear velocity field at every particle
// and the forces do the exact virtual work of any stress field on it.
#include "physics/corrected_gradient.h"
#include "physics/sph_pair.h"

#include "random_particle.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace magi;

namespace {

using magi_test::Particle;

PairTerms terms(const CubicSpline &k) { return magi_test::test_terms(k); }

// a random symmetric positive M^-1 near I (xx yy zz xy xz yz)
void random_minv(std::mt19937 &gen, double *m)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 3; k++) m[k] = 1.0 + 0.4 * u(gen);
  for (int k = 3; k < 6; k++) m[k] = 0.2 * u(gen);
}

void record(const PairTerms &t, const Particle &q, const double *minv, double *w)
{
  fill_record<1, 1>(t, w, q.x, q.v, q.m, q.rho, q.p, q.c, q.e, q.h, q.divv, q.s, 1.0);
  for (int k = 0; k < 6; k++) w[rec::MINV + k] = minv[k];
}

template <int DENS, int VISC, int HEAT, int STRENGTH> void check_pairs()
{
  const CubicSpline kern(3);
  const PairTerms t = terms(kern);
  std::mt19937 gen(3 + DENS + 5 * VISC + 7 * HEAT + 11 * STRENGTH);
  magi_test::Draw draw;
  draw.s = true;
  const double eye[6] = {1, 1, 1, 0, 0, 0};
  int inside = 0;
  for (int trial = 0; trial < 300; trial++) {
    const Particle pa = magi_test::random_particle(gen, 1.0, draw), pb = magi_test::random_particle(gen, 1.0, draw);
    double ma[6], mb[6];
    random_minv(gen, ma);
    random_minv(gen, mb);
    double wa[rec::SIZE] = {0.0}, wb[rec::SIZE] = {0.0}, ia[rec::SIZE] = {0.0}, ib[rec::SIZE] = {0.0};
    record(t, pa, ma, wa);
    record(t, pb, mb, wb);
    record(t, pa, eye, ia);
    record(t, pb, eye, ib);
    double rsq = 0.0;
    for (int k = 0; k < 3; k++) rsq += (pa.x[k] - pb.x[k]) * (pa.x[k] - pb.x[k]);
    const double hij = 0.5 * (pa.h + pb.h);
    if (rsq >= 4.0 * hij * hij) continue;
    inside++;
    double ca[acc::SIZE] = {0.0}, cb[acc::SIZE] = {0.0};
    sph_pair<DENS, VISC, HEAT, STRENGTH, 1>(t, wa, wb, rsq, hij, ca, cb, nullptr, nullptr);
    // momentum: exact, bit for bit
    double power = 0.0, scale = 0.0;
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(cb[acc::F + k], -ca[acc::F + k]);
      power += ca[acc::F + k] * (pa.v[k] - pb.v[k]);
      scale += std::fabs(ca[acc::F + k] * (pa.v[k] - pb.v[k]));
    }
    // energy: the pair's work goes into the two energies
    const double de = pa.m * ca[acc::DE] + pb.m * cb[acc::DE];
    scale += std::fabs(pa.m * ca[acc::DE]) + std::fabs(pb.m * cb[acc::DE]);
    EXPECT_NEAR(power + de, 0.0, 1e-13 * scale) << "trial " << trial;
    ASSERT_GT(scale, 0.0);

    // M = I: the plain terms (to round-off: g . v is summed in another order)
    double pa_[acc::SIZE] = {0.0}, pb_[acc::SIZE] = {0.0}, qa[acc::SIZE] = {0.0}, qb[acc::SIZE] = {0.0};
    sph_pair<DENS, VISC, HEAT, STRENGTH, 1>(t, ia, ib, rsq, hij, qa, qb, nullptr, nullptr);
    sph_pair<DENS, VISC, HEAT, STRENGTH, 0>(t, ia, ib, rsq, hij, pa_, pb_, nullptr, nullptr);
    double big = 0.0;
    for (int k = 0; k < acc::SIZE; k++) big = std::fmax(big, std::fmax(std::fabs(pa_[k]), std::fabs(pb_[k])));
    for (int k = 0; k < acc::SIZE; k++) {
      EXPECT_NEAR(qa[k], pa_[k], 1e-14 * big) << "trial " << trial << " slot " << k;
      EXPECT_NEAR(qb[k], pb_[k], 1e-14 * big) << "trial " << trial << " slot " << k;
    }
    // the velocity gradient: the plain pair's share times M^-1 on each side
    if (STRENGTH) {
      const double *mi[2] = {ma, mb};
      const double *plain[2] = {pa_, pb_}, *corr[2] = {ca, cb};
      for (int side = 0; side < 2; side++) {
        const double *m = mi[side];
        const double M[9] = {m[0], m[3], m[4], m[3], m[1], m[5], m[4], m[5], m[2]};
        for (int i = 0; i < 3; i++)
          for (int j = 0; j < 3; j++) {
            double s = 0.0;
            for (int c = 0; c < 3; c++) s += plain[side][acc::L + 3 * i + c] * M[3 * c + j];
            EXPECT_NEAR(corr[side][acc::L + 3 * i + j], s, 1e-13 * big) << "side " << side;
          }
      }
    }
  }
  EXPECT_GT(inside, 100);
}

}    // namespace

TEST(CorrectedForces, PairTermsConserveAndReduceToThePlainOnes)
{
  check_pairs<CONTINUITY, VISC_OFF, 0, 1>();
  check_pairs<CONTINUITY, VISC_CONST, 0, 1>();
  check_pairs<CONTINUITY, VISC_CONST, HEAT_WALL, 1>();
  check_pairs<CONTINUITY, VISC_CONST, HEAT_WALL, 0>();
  check_pairs<CONTINUITY_VOLUME, VISC_CONST, 0, 1>();
  check_pairs<CONTINUITY_VOLUME, VISC_CONST, HEAT_WALL, 1>();
  check_pairs<CONTINUITY_VOLUME, VISC_OFF, 0, 0>();
}

TEST(CorrectedForces, SymmetricInverse)
{
  std::mt19937 gen(5);
  for (int dim = 1; dim <= 3; dim++)
    for (int trial = 0; trial < 20; trial++) {
      double m[6], inv[6];
      random_minv(gen, m);
      if (dim < 3) m[2] = m[4] = m[5] = 0.0;    // no z row or column
      if (dim < 2) m[1] = m[3] = 0.0;
      ASSERT_TRUE(symmetric_inverse(m, dim, inv));
      const double M[9] = {m[0], m[3], m[4], m[3], m[1], m[5], m[4], m[5], m[2]};
      const double I[9] = {inv[0], inv[3], inv[4], inv[3], inv[1], inv[5], inv[4], inv[5], inv[2]};
      for (int i = 0; i < dim; i++)
        for (int j = 0; j < dim; j++) {
          double s = 0.0;
          for (int c = 0; c < dim; c++) s += M[3 * i + c] * I[3 * c + j];
          EXPECT_NEAR(s, i == j ? 1.0 : 0.0, 1e-13);
        }
    }
  const double sing[6] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0};    // neighbours on one line
  double inv[6];
  EXPECT_FALSE(symmetric_inverse(sing, 2, inv));
  for (int k = 0; k < 6; k++) EXPECT_EQ(inv[k], k < 3 ? 1.0 : 0.0);
}

// A 2-D block of 7 x 5 particles (spacing 1, h 1.3, uniform density):
// every particle is within the support of a free surface. With a linear
// velocity v = c + B x, the corrected pair terms give L_a = B at every
// particle, and the forces of any stress field do the work
// sum_a f_a . v_a = -sum_a V_a sigma_a : B exactly (the discrete virtual
// work of a linear field: the variational form's first-order consistency,
// free surfaces included); the plain terms miss both at the surface.
TEST(CorrectedForces, LinearFieldsExactOnALatticeWithFreeSurfaces)
{
  const CubicSpline kern(2);
  const PairTerms t = terms(kern);
  const double h = 1.3, rho = 1.0, vol = 1.0;
  std::vector<std::array<double, 2>> x;
  for (int i = 0; i < 7; i++)
    for (int j = 0; j < 5; j++) x.push_back({double(i), double(j)});
  const int n = static_cast<int>(x.size());
  const double c[2] = {0.1, -0.3}, B[4] = {0.3, -0.2, 0.5, -0.4};
  // a linear stress field: sigma = -P I + S
  auto stress = [](const std::array<double, 2> &p, double *s, double &pr) {
    pr = 0.2 + 0.05 * p[0] - 0.03 * p[1];
    s[0] = 0.1 * p[1];
    s[1] = -0.1 * p[1];
    s[2] = 0.0;
    s[3] = 0.2 - 0.04 * p[0];
    s[4] = s[5] = 0.0;
  };
  // M of every particle, as pair_magi_gradient.cpp sums it
  std::vector<std::array<double, 6>> minv(n);
  const double s2 = kern.support() * kern.support() * h * h;
  for (int a = 0; a < n; a++) {
    double m[6] = {0, 0, 0, 0, 0, 0};
    for (int b = 0; b < n; b++) {
      const double d[2] = {x[a][0] - x[b][0], x[a][1] - x[b][1]};
      const double rsq = d[0] * d[0] + d[1] * d[1];
      if (b == a || rsq >= s2) continue;
      const double fw = kern.grad_over_r(std::sqrt(rsq), h);
      m[0] -= vol * fw * d[0] * d[0];
      m[1] -= vol * fw * d[1] * d[1];
      m[3] -= vol * fw * d[0] * d[1];
    }
    ASSERT_TRUE(symmetric_inverse(m, 2, minv[a].data()));
  }
  const double eye[6] = {1, 1, 1, 0, 0, 0};
  for (int corr = 0; corr < 2; corr++) {
    std::vector<std::array<double, rec::SIZE>> w(n);
    std::vector<std::array<double, acc::SIZE>> acc(n);
    double work_exact = 0.0;
    for (int a = 0; a < n; a++) {
      Particle q{};
      q.x[0] = x[a][0];
      q.x[1] = x[a][1];
      q.v[0] = c[0] + B[0] * x[a][0] + B[1] * x[a][1];
      q.v[1] = c[1] + B[2] * x[a][0] + B[3] * x[a][1];
      q.m = rho * vol;
      q.rho = rho;
      q.c = 1.0;
      q.h = h;
      stress(x[a], q.s, q.p);
      record(t, q, corr ? minv[a].data() : eye, w[a].data());
      acc[a].fill(0.0);
      // sigma : B
      const double sxx = -q.p + q.s[0], syy = -q.p + q.s[1], sxy = q.s[3];
      work_exact -= vol * (sxx * B[0] + sxy * (B[1] + B[2]) + syy * B[3]);
    }
    for (int a = 0; a < n; a++)
      for (int b = a + 1; b < n; b++) {
        const double d[2] = {x[a][0] - x[b][0], x[a][1] - x[b][1]};
        const double rsq = d[0] * d[0] + d[1] * d[1];
        if (rsq >= s2) continue;
        if (corr)
          sph_pair<CONTINUITY, VISC_OFF, 0, 1, 1>(t, w[a].data(), w[b].data(), rsq, h, acc[a].data(),
                                                  acc[b].data(), nullptr, nullptr);
        else
          sph_pair<CONTINUITY, VISC_OFF, 0, 1, 0>(t, w[a].data(), w[b].data(), rsq, h, acc[a].data(),
                                                  acc[b].data(), nullptr, nullptr);
      }
    double lerr = 0.0, work = 0.0, fsum[2] = {0.0, 0.0};
    for (int a = 0; a < n; a++) {
      const double L[4] = {acc[a][acc::L], acc[a][acc::L + 1], acc[a][acc::L + 3], acc[a][acc::L + 4]};
      for (int k = 0; k < 4; k++) lerr = std::fmax(lerr, std::fabs(L[k] - B[k]));
      for (int k = 0; k < 2; k++) {
        work += acc[a][acc::F + k] * w[a][rec::V + k];
        fsum[k] += acc[a][acc::F + k];
      }
    }
    for (int k = 0; k < 2; k++) EXPECT_NEAR(fsum[k], 0.0, 1e-14);
    if (corr) {
      EXPECT_LT(lerr, 1e-13);
      EXPECT_NEAR(work, work_exact, 1e-13 * std::fabs(work_exact));
    } else {
      EXPECT_GT(lerr, 0.1);    // the plain gradient misses at the surface
      EXPECT_GT(std::fabs(work - work_exact), 0.05 * std::fabs(work_exact));
    }
  }
}
