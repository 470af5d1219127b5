// Kernel normalisation and gradient consistency in 1-, 2- and 3-D.
#include "physics/kernel.h"

#include <gtest/gtest.h>

#include <cmath>

using magi::CubicSpline;

namespace {
constexpr double pi = 3.14159265358979323846;

// integral of W over R^d by Simpson's rule in r (radial measure per dimension)
double integral(const CubicSpline &k, double h)
{
  const int n = 20000;
  const double rmax = 2.0 * h, dr = rmax / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr;
    const double measure = k.dimension() == 1 ? 2.0 : k.dimension() == 2 ? 2.0 * pi * r : 4.0 * pi * r * r;
    const double wgt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += wgt * measure * k.w(r, h);
  }
  return sum * dr / 3.0;
}
}    // namespace

class KernelDim : public ::testing::TestWithParam<int> {};

TEST_P(KernelDim, IntegratesToOne)
{
  const CubicSpline k(GetParam());
  for (double h : {0.3, 1.0, 2.5}) EXPECT_NEAR(integral(k, h), 1.0, 1e-9) << "h = " << h;
}

TEST_P(KernelDim, LatticeSumIsOne)
{
  // sum_j V W(x_j) over a lattice of spacing dx = h/2 approximates the integral
  const int d = GetParam();
  const CubicSpline k(d);
  const double h = 1.3, dx = h / 2.0;
  const int n = 6;
  double sum = 0.0;
  for (int i = -n; i <= n; ++i)
    for (int j = (d > 1 ? -n : 0); j <= (d > 1 ? n : 0); ++j)
      for (int l = (d > 2 ? -n : 0); l <= (d > 2 ? n : 0); ++l) {
        const double r = dx * std::sqrt(double(i * i + j * j + l * l));
        sum += std::pow(dx, d) * k.w(r, h);
      }
  EXPECT_NEAR(sum, 1.0, 1e-3);
}

TEST_P(KernelDim, GradientMatchesFiniteDifference)
{
  const CubicSpline k(GetParam());
  const double h = 0.8, eps = 1e-6;
  for (double r = 0.05; r < 2.0 * h; r += 0.037) {
    const double fd = (k.w(r + eps, h) - k.w(r - eps, h)) / (2.0 * eps);
    EXPECT_NEAR(k.grad_over_r(r, h) * r, fd, 1e-6 * std::fabs(k.w(0.0, h) / h)) << "r = " << r;
  }
  EXPECT_EQ(k.w(2.0 * h, h), 0.0);
  EXPECT_EQ(k.grad_over_r(2.0 * h, h), 0.0);
  EXPECT_LT(k.grad_over_r(1e-12, h), 0.0);
}

TEST_P(KernelDim, LinearConsistencyOnLattice)
{
  // sum_j V (x_j - x_i) (x) grad_i W_ij = I on a regular lattice interior:
  // the SPH velocity gradient of a linear field is exact there.
  const int d = GetParam();
  const CubicSpline k(d);
  const double h = 1.0, dx = h / 2.0;
  const int n = 5;
  double m[3][3] = {{0}};
  for (int i = -n; i <= n; ++i)
    for (int j = (d > 1 ? -n : 0); j <= (d > 1 ? n : 0); ++j)
      for (int l = (d > 2 ? -n : 0); l <= (d > 2 ? n : 0); ++l) {
        const double x[3] = {i * dx, j * dx, l * dx};
        const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        if (r == 0.0) continue;
        // grad_i W_ij with x_i = 0: (x_i - x_j) F = -x F
        const double f = k.grad_over_r(r, h);
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) m[a][b] += std::pow(dx, d) * x[a] * (-x[b] * f);
      }
  for (int a = 0; a < d; ++a)
    for (int b = 0; b < d; ++b) EXPECT_NEAR(m[a][b], a == b ? 1.0 : 0.0, 2e-3) << a << b;
}

INSTANTIATE_TEST_SUITE_P(Dimensions, KernelDim, ::testing::Values(1, 2, 3));

TEST(Kernel, NormalisationConstants)
{
  EXPECT_DOUBLE_EQ(CubicSpline::normalisation(1), 1.0);
  EXPECT_DOUBLE_EQ(CubicSpline::normalisation(2), 15.0 / (7.0 * pi));
  EXPECT_DOUBLE_EQ(CubicSpline::normalisation(3), 3.0 / (2.0 * pi));
}

TEST_P(KernelDim, DivisionFreeGradientAgrees)
{
  const CubicSpline k(GetParam());
  for (double h : {0.7, 1.0, 2.3})
    for (double r = 0.01; r < 2.0 * h; r += 0.013 * h)
      EXPECT_NEAR(k.grad_over_r_inv(r, 1.0 / r, h, 1.0 / h), k.grad_over_r(r, h),
                  1e-12 * std::fabs(k.grad_over_r(0.0, h)));
}
