// The kernel's block W (Kernel::w_block, the summation density's block
// pass) against the scalar Kernel::w: every kernel in 1-, 2- and 3-D, at
// r = 0, at and a few ulps around the joins of the pieces (q = 1, 2) and
// the support's edge, random r inside and outside the support, blocks of
// every length up to 70 (the vector loop's tails): each value the same to
// the bit. Compiled with -fno-trapping-math, as the pair files are.
#include "physics/kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using magi::Kernel;
using magi::KernelType;

namespace {

::testing::AssertionResult same_bits(double a, double b)
{
  if (std::memcmp(&a, &b, sizeof(double)) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " != " << b << " (difference " << a - b << ")";
}

// r values for smoothing length h: 0, the smallest normal and subnormal
// distances, 4 ulps each side of q = 1, 2 and the support in r, the same
// around r = q h computed as the pair loop computes q (so that r / h lands
// on either side of the join), and random r in [0, 1.3 support h)
std::vector<double> radii(const Kernel &k, double h, std::mt19937_64 &gen)
{
  std::vector<double> r = {0.0, 1e-300, 5e-324, 1e-8 * h};
  const double joins[] = {1.0, 2.0, k.support()};
  for (double qj : joins) {
    double up = qj * h, down = qj * h;
    r.push_back(up);
    for (int u = 0; u < 4; u++) {
      up = std::nextafter(up, 1e300);
      down = std::nextafter(down, 0.0);
      r.push_back(up);
      r.push_back(down);
    }
  }
  std::uniform_real_distribution<double> u(0.0, 1.3 * k.support() * h);
  for (int i = 0; i < 400; i++) r.push_back(u(gen));
  return r;
}

struct Case {
  KernelType type;
  int dim;
};

std::vector<Case> every_kernel()
{
  std::vector<Case> c;
  for (int t = 0; t < magi::NKERNELS; t++)
    for (int d = 1; d <= 3; d++) c.push_back({static_cast<KernelType>(t), d});
  return c;
}

std::string label(const Case &c)
{
  return std::string(Kernel::name(c.type)) + " " + std::to_string(c.dim) + "-D";
}

}    // namespace

TEST(KernelBlock, SameBitsAsScalarW)
{
  std::mt19937_64 gen(19);
  for (const Case &c : every_kernel()) {
    const Kernel k(c.type, c.dim);
    for (double h : {1.0, 0.37, 2.5, 1.3e-3, 17.0}) {
      const std::vector<double> r = radii(k, h, gen);
      const std::vector<double> hv(r.size(), h);
      std::vector<double> out(r.size(), -1.0);
      // in blocks of at most 64, as the pair loop calls it
      for (std::size_t k0 = 0; k0 < r.size(); k0 += 64) {
        const int n = static_cast<int>(std::min<std::size_t>(64, r.size() - k0));
        k.w_block(n, r.data() + k0, hv.data() + k0, out.data() + k0);
      }
      int inside = 0, outside = 0;
      for (std::size_t i = 0; i < r.size(); i++) {
        const double w = k.w(r[i], h);
        EXPECT_TRUE(same_bits(out[i], w)) << label(c) << " h " << h << " r " << r[i] << " q " << r[i] / h;
        (w > 0.0 ? inside : outside) += 1;
      }
      // the points straddle the edge: some inside, some outside
      EXPECT_GT(inside, 50) << label(c);
      EXPECT_GT(outside, 20) << label(c);
    }
  }
}

TEST(KernelBlock, EdgeOfSupportInQ)
{
  // r chosen so that r / h is the largest double below the support, the
  // support itself and the next one above: W > 0, then exactly 0
  for (const Case &c : every_kernel()) {
    const Kernel k(c.type, c.dim);
    const double h = 0.7;
    std::vector<double> r, hv;
    double rr = k.support() * h;
    for (int u = 0; u < 64; u++) rr = std::nextafter(rr, 0.0);
    for (int u = 0; u < 128; u++) {
      r.push_back(rr);
      rr = std::nextafter(rr, 1e300);
    }
    hv.assign(r.size(), h);
    std::vector<double> out(r.size());
    for (std::size_t k0 = 0; k0 < r.size(); k0 += 64) k.w_block(64, r.data() + k0, hv.data() + k0, out.data() + k0);
    bool saw_in = false, saw_out = false;
    for (std::size_t i = 0; i < r.size(); i++) {
      const double w = k.w(r[i], h);
      EXPECT_TRUE(same_bits(out[i], w)) << label(c) << " r " << r[i];
      if (r[i] / h < k.support())
        saw_in = true;
      else {
        saw_out = true;
        EXPECT_EQ(out[i], 0.0) << label(c);
      }
    }
    EXPECT_TRUE(saw_in && saw_out) << label(c);
  }
}

TEST(KernelBlock, EveryBlockLengthAndPerPairH)
{
  // per-pair h (the mean of two particles' h) and every length 1..70: the
  // vector loop's body and its scalar tail give the same bits
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> uh(0.5, 1.5), uq(0.0, 3.3);
  for (const Case &c : every_kernel()) {
    const Kernel k(c.type, c.dim);
    for (int n = 1; n <= 70; n++) {
      std::vector<double> r(n), h(n), out(n);
      for (int i = 0; i < n; i++) {
        h[i] = uh(gen);
        r[i] = uq(gen) * h[i];
      }
      k.w_block(n, r.data(), h.data(), out.data());
      for (int i = 0; i < n; i++) EXPECT_TRUE(same_bits(out[i], k.w(r[i], h[i]))) << label(c) << " n " << n;
    }
  }
}

TEST(KernelBlock, ValueAtZeroIsSigmaF0OverHd)
{
  // W(0, h) = sigma_d f(0) / h^d: f(0) is 2/3 (cubic), 66 (quintic), 1
  // (Wendland); the block gives the scalar's value (the summation's self
  // term uses the scalar w)
  const double f0[] = {2.0 / 3.0, 66.0, 1.0, 1.0};
  for (const Case &c : every_kernel()) {
    const Kernel k(c.type, c.dim);
    const double r = 0.0, h = 1.6;
    double out;
    k.w_block(1, &r, &h, &out);
    const double expect = Kernel::normalisation(c.type, c.dim) * f0[static_cast<int>(c.type)] / std::pow(h, c.dim);
    EXPECT_NEAR(out, expect, 1e-14 * expect) << label(c);
    EXPECT_TRUE(same_bits(out, k.w(0.0, h))) << label(c);
  }
}

TEST(KernelBlock, NotANumberGivesZeroAsScalar)
{
  const double r[2] = {std::nan(""), 0.5}, h[2] = {1.0, std::nan("")};
  for (const Case &c : every_kernel()) {
    const Kernel k(c.type, c.dim);
    double out[2] = {-1.0, -1.0};
    k.w_block(2, r, h, out);
    EXPECT_TRUE(same_bits(out[0], k.w(r[0], h[0]))) << label(c);
    EXPECT_TRUE(same_bits(out[1], k.w(r[1], h[1]))) << label(c);
    EXPECT_EQ(out[0], 0.0);
    EXPECT_EQ(out[1], 0.0);
  }
}
