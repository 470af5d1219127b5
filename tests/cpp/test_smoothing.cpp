// The density-following smoothing length (physics/smoothing.h) and the
// kernel's h derivative (physics/kernel.h dw_dh): dW/dh against finite
// differences and its zero mean, h_of round trip and clamping, h^d rho
// conserved under compression, and the consistency of the pair gradient
// with the mean h of the pair (formulation R) where h varies in space.
#include "physics/kernel.h"
#include "physics/smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using magi::CubicSpline;
using magi::SmoothingLaw;

namespace {
constexpr double pi = 3.14159265358979323846;

double measure(int d, double r)
{
  return d == 1 ? 2.0 : d == 2 ? 2.0 * pi * r : 4.0 * pi * r * r;
}
}    // namespace

class SmoothingDim : public ::testing::TestWithParam<int> {};

TEST_P(SmoothingDim, DwDhMatchesFiniteDifference)
{
  const CubicSpline k(GetParam());
  const double h = 0.7, eps = 1e-6;
  const double scale = k.w(0.0, h) / h;
  for (double r = 0.0; r < 2.0 * h; r += 0.0311) {
    const double fd = (k.w(r, h + eps) - k.w(r, h - eps)) / (2.0 * eps);
    EXPECT_NEAR(k.dw_dh(r, h), fd, 1e-8 * scale) << "r = " << r;
  }
  EXPECT_EQ(k.dw_dh(2.0 * h, h), 0.0);
  EXPECT_EQ(k.dw_dh(3.0 * h, h), 0.0);
  // at the centre the kernel only scales: dW/dh = -d W(0)/h
  EXPECT_NEAR(k.dw_dh(0.0, h), -GetParam() * k.w(0.0, h) / h, 1e-15 * scale);
}

TEST_P(SmoothingDim, DwDhHasZeroMean)
{
  // the integral of W is 1 for every h, so that of dW/dh is 0
  const int d = GetParam();
  const CubicSpline k(d);
  const double h = 1.3;
  const int n = 20000;
  const double dr = 2.0 * h / n;
  double sum = 0.0, mag = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr;
    const double wgt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += wgt * measure(d, r) * k.dw_dh(r, h);
    mag += wgt * measure(d, r) * std::fabs(k.dw_dh(r, h));
  }
  EXPECT_GT(mag * dr / 3.0, 0.1 / h);
  EXPECT_NEAR(sum * dr / 3.0, 0.0, 1e-10 / h);
}

TEST_P(SmoothingDim, HOfRoundTripAndCompression)
{
  SmoothingLaw law;
  law.dim = GetParam();
  law.hmin = 0.0;
  law.hmax = 1e300;
  const double m = 0.37, rho0 = 2.9, h0 = 0.113;
  const double eta = law.eta_of(h0, m, rho0);
  int bound = 7;
  EXPECT_NEAR(law.h_of(m, rho0, eta, bound), h0, 2e-16 * h0);
  EXPECT_EQ(bound, SmoothingLaw::INSIDE);
  // compressed by s: h shrinks by s^(1/d), h^d rho stays eta^d m
  const double invariant = std::pow(h0, law.dim) * rho0;
  for (double s : {0.25, 0.5, 1.7, 4.0, 64.0}) {
    const double h = law.h_of(m, s * rho0, eta, bound);
    EXPECT_NEAR(h, h0 / std::pow(s, 1.0 / law.dim), 1e-15 * h0) << "s = " << s;
    EXPECT_NEAR(std::pow(h, law.dim) * s * rho0, invariant, 1e-14 * invariant) << "s = " << s;
  }
}

TEST_P(SmoothingDim, HOfClampsAndFlagsTheBound)
{
  SmoothingLaw law;
  law.dim = GetParam();
  law.hmin = 0.5;
  law.hmax = 2.0;
  const double m = 1.0, eta = 1.0;
  int bound = 0;
  // rho = 1: spacing 1, inside
  EXPECT_DOUBLE_EQ(law.h_of(m, 1.0, eta, bound), 1.0);
  EXPECT_EQ(bound, SmoothingLaw::INSIDE);
  // rho small: spacing above hmax
  const double lo = std::pow(0.1, law.dim);
  EXPECT_EQ(law.h_of(m, lo, eta, bound), 2.0);
  EXPECT_EQ(bound, SmoothingLaw::ABOVE);
  const double hi = std::pow(10.0, law.dim);
  EXPECT_EQ(law.h_of(m, hi, eta, bound), 0.5);
  EXPECT_EQ(bound, SmoothingLaw::BELOW);
  // exactly at a bound is inside
  EXPECT_EQ(law.h_of(m, 1.0, 2.0, bound), 2.0);
  EXPECT_EQ(bound, SmoothingLaw::INSIDE);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, SmoothingDim, ::testing::Values(1, 2, 3));

namespace {
// At the centre a of a 2-D square lattice of spacing 1 (V_b = 1) with
// h(x, y) = eta (1 + slope x), formulation R's pair gradient
// grad_a W(r_ab, (h_a + h_b)/2): the error of the zeroth moment
// |sum_b V_b grad_a W_ab| (exact: 0) and of the first moment
// max |sum_b V_b (x_b - x_a) (x) grad_a W_ab - I| (exact: I)
struct GradientError {
  double zeroth, first;
};

GradientError gradient_error(double slope)
{
  const CubicSpline k(2);
  const double eta = 1.3;
  auto hof = [&](double x) { return eta * (1.0 + slope * x); };
  const double ha = hof(0.0);
  double g0[2] = {0.0, 0.0}, m[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
  const int n = 8;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++) {
      const double d[2] = {0.0 - i, 0.0 - j};    // x_a - x_b
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1]);
      const double g = k.grad_over_r(r, 0.5 * (ha + hof(i)));    // grad_a W = (x_a - x_b) g
      for (int p = 0; p < 2; p++) {
        g0[p] += d[p] * g;
        for (int q = 0; q < 2; q++) m[p][q] += -d[p] * d[q] * g;
      }
    }
  GradientError e{std::hypot(g0[0], g0[1]), 0.0};
  for (int p = 0; p < 2; p++)
    for (int q = 0; q < 2; q++) e.first = std::max(e.first, std::fabs(m[p][q] - (p == q ? 1.0 : 0.0)));
  return e;
}
}    // namespace

TEST(Smoothing, PairGradientErrorWithAnHGradient)
{
  // uniform h: the lattice error only (zeroth moment 0 by symmetry). A
  // small gradient of h (grad h = eta slope) adds the kernel-average error
  // of R, linear in grad h in the zeroth moment; in the first moment the
  // linear part cancels between x and -x on a symmetric lattice
  const GradientError e0 = gradient_error(0.0), e1 = gradient_error(0.0025), e2 = gradient_error(0.005),
                      e4 = gradient_error(0.01), e32 = gradient_error(0.08);
  std::printf("R gradient consistency (2-D lattice, eta 1.3), zeroth / first moment error: grad h 0: %.3g / %.3g, "
              "0.00325: %.3g / %.3g, 0.0065: %.3g / %.3g, 0.013: %.3g / %.3g, 0.104: %.3g / %.3g\n",
              e0.zeroth, e0.first, e1.zeroth, e1.first, e2.zeroth, e2.first, e4.zeroth, e4.first, e32.zeroth,
              e32.first);
  EXPECT_LT(e0.zeroth, 1e-14);
  EXPECT_NEAR(e2.zeroth / e1.zeroth, 2.0, 0.02);
  EXPECT_NEAR(e4.zeroth / e2.zeroth, 2.0, 0.02);
  // second order in the first moment: a doubling changes it 4 times as much
  EXPECT_NEAR((e4.first - e0.first) / (e2.first - e0.first), 4.0, 0.2);
}
