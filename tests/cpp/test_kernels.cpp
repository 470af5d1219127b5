// The four kernels of pair_style magi (cubic, quintic, Wendland C2 and C4)
// in 1-, 2- and 3-D: normalisation, gradients, dW/dh, support, and the
// lattice consistency at equal standard deviation (Dehnen & Aly 2012).
#include "physics/kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

using magi::Kernel;
using magi::KernelType;

namespace {
constexpr double pi = 3.14159265358979323846;

// the radial measure of R^d
double measure(int d, double r)
{
  return d == 1 ? 2.0 : d == 2 ? 2.0 * pi * r : 4.0 * pi * r * r;
}

// integral over R^d of u(r) by Simpson's rule in r; the pieces of the
// splines join at q = 1, 2: on even nodes of the grid
template <class F> double radial_integral(int d, double rmax, F u)
{
  const int n = 24000;
  const double dr = rmax / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr;
    const double wgt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += wgt * measure(d, r) * u(r);
  }
  return sum * dr / 3.0;
}

// the standard deviation of W(., h) in units of h: sigma^2 = (1/d) int r^2 W
double standard_deviation(const Kernel &k)
{
  const int d = k.dimension();
  return std::sqrt(radial_integral(d, k.support(), [&](double r) { return r * r * k.w(r, 1.0); }) / d);
}

// Dehnen & Aly 2012, Table 1: H/h with h = 2 sigma, for d = 1, 2, 3
double dehnen_aly_ratio(KernelType t, int d)
{
  static const double table[4][3] = {{1.732051, 1.778002, 1.825742},
                                     {2.121321, 2.158131, 2.195775},
                                     {1.620185, 1.897367, 1.936492},
                                     {1.936492, 2.171239, 2.207940}};
  return table[static_cast<int>(t)][d - 1];
}

const KernelType all_types[] = {KernelType::CUBIC, KernelType::QUINTIC, KernelType::WENDLAND_C2,
                                KernelType::WENDLAND_C4};
}    // namespace

class Kernels : public ::testing::TestWithParam<std::tuple<KernelType, int>> {
 protected:
  KernelType type() const { return std::get<0>(GetParam()); }
  int dim() const { return std::get<1>(GetParam()); }
  Kernel kernel() const { return Kernel(type(), dim()); }
};

TEST_P(Kernels, IntegratesToOne)
{
  const Kernel k = kernel();
  for (double h : {0.3, 1.0, 2.5})
    EXPECT_NEAR(radial_integral(dim(), k.support() * h, [&](double r) { return k.w(r, h); }), 1.0, 1e-6)
        << Kernel::name(type()) << " h = " << h;
}

TEST_P(Kernels, StandardDeviationIsDehnenAlys)
{
  // H/(2 sigma) of Dehnen & Aly's Table 1 (H = the support): checks shape
  // and normalisation together against the published numbers
  const Kernel k = kernel();
  EXPECT_NEAR(k.support() / (2.0 * standard_deviation(k)), dehnen_aly_ratio(type(), dim()), 2e-6);
}

TEST_P(Kernels, NonNegativeAndZeroFromTheSupportOn)
{
  const Kernel k = kernel();
  // h and support h exact in binary: r/h at r = support h is the support
  // (with h = 0.7 it is 1 ulp below, W ~ 1e-79 there)
  const double h = 0.75, s = k.support() * h;
  for (double r = 0.0; r < s; r += 1e-3 * h) {
    EXPECT_GE(k.w(r, h), 0.0) << "r = " << r;
    EXPECT_LE(k.grad_over_r(r, h), 0.0) << "r = " << r;    // decreasing
  }
  EXPECT_GT(k.w(0.999 * s, h), 0.0);
  for (double r : {s, s * (1.0 + 1e-15), 1.01 * s, 10.0 * s}) {
    EXPECT_EQ(k.w(r, h), 0.0) << "r = " << r;
    EXPECT_EQ(k.grad_over_r(r, h), 0.0);
    EXPECT_EQ(k.grad_over_r_inv(r, 1.0 / r, h, 1.0 / h), 0.0);
    EXPECT_EQ(k.dw_dh(r, h), 0.0);
  }
  // the value just inside the support is continuous with 0
  EXPECT_LT(k.w(s * (1.0 - 1e-6), h), 1e-12 * k.w(0.0, h));
}

TEST_P(Kernels, GradientMatchesFiniteDifference)
{
  const Kernel k = kernel();
  const double h = 0.8, eps = 1e-6;
  const double scale = k.w(0.0, h) / h;
  for (double r = 0.05 * h; r < k.support() * h - eps; r += 0.0173 * h) {
    const double fd = (k.w(r + eps, h) - k.w(r - eps, h)) / (2.0 * eps);
    EXPECT_NEAR(k.grad_over_r(r, h) * r, fd, 1e-6 * scale) << Kernel::name(type()) << " r = " << r;
  }
  // finite and negative at r = 0 (no division by r there)
  EXPECT_TRUE(std::isfinite(k.grad_over_r(0.0, h)));
  EXPECT_LT(k.grad_over_r(1e-12, h), 0.0);
  EXPECT_NEAR(k.grad_over_r(1e-9, h), k.grad_over_r(0.0, h), 1e-6 * std::fabs(k.grad_over_r(0.0, h)));
}

TEST_P(Kernels, DivisionFreeGradientAgrees)
{
  const Kernel k = kernel();
  for (double h : {0.7, 1.0, 2.3})
    for (double r = 0.01 * h; r < k.support() * h; r += 0.013 * h)
      EXPECT_NEAR(k.grad_over_r_inv(r, 1.0 / r, h, 1.0 / h), k.grad_over_r(r, h),
                  1e-12 * std::fabs(k.grad_over_r(0.0, h)))
          << Kernel::name(type()) << " r = " << r;
}

TEST_P(Kernels, DwDhMatchesFiniteDifferenceAndIntegratesToZero)
{
  const Kernel k = kernel();
  const double h = 0.9, eps = 1e-6;
  const double scale = k.w(0.0, h) / h;
  for (double r = 0.0; r < k.support() * h; r += 0.021 * h) {
    const double fd = (k.w(r, h + eps) - k.w(r, h - eps)) / (2.0 * eps);
    EXPECT_NEAR(k.dw_dh(r, h), fd, 1e-6 * scale) << Kernel::name(type()) << " r = " << r;
  }
  // d/dh of the integral of W, which is 1 for every h
  const double mean = radial_integral(dim(), k.support() * h, [&](double r) { return k.dw_dh(r, h); });
  EXPECT_NEAR(mean, 0.0, 1e-6 / h);
}

TEST_P(Kernels, ConsistentOnALatticeAtEqualStandardDeviation)
{
  // sum_j V W_ij = 1 and sum_j V (x_j - x_i) (x) grad_i W_ij = I on a
  // regular lattice (x_i = 0, V = dx^d), each kernel at the h of the same
  // standard deviation as the cubic's at h_cubic = 2 dx (3 dx in 1-D, where
  // a line holds fewer neighbours; at 1.2-1.5 dx the cubic itself is off by
  // 1e-2 in the gradient sum)
  const int d = dim();
  const Kernel k = kernel();
  const double dx = 1.0, hc = (d == 1 ? 3.0 : 2.0) * dx;
  const double h = hc * standard_deviation(Kernel(KernelType::CUBIC, d)) / standard_deviation(k);
  const int n = static_cast<int>(std::ceil(k.support() * h / dx)) + 1;
  const double vol = std::pow(dx, d);
  double sum = 0.0, m[3][3] = {{0.0}};
  for (int i = -n; i <= n; ++i)
    for (int j = (d > 1 ? -n : 0); j <= (d > 1 ? n : 0); ++j)
      for (int l = (d > 2 ? -n : 0); l <= (d > 2 ? n : 0); ++l) {
        const double x[3] = {i * dx, j * dx, l * dx};
        const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        sum += vol * k.w(r, h);
        // grad_i W_ij with x_i = 0: (x_i - x_j) F = -x F
        const double f = k.grad_over_r(r, h);
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) m[a][b] += vol * x[a] * (-x[b] * f);
      }
  EXPECT_NEAR(sum, 1.0, 1e-3) << Kernel::name(type()) << " h = " << h;
  for (int a = 0; a < d; ++a)
    for (int b = 0; b < d; ++b) EXPECT_NEAR(m[a][b], a == b ? 1.0 : 0.0, 2e-3) << Kernel::name(type()) << a << b;
}

INSTANTIATE_TEST_SUITE_P(AllKernelsAndDimensions, Kernels,
                         ::testing::Combine(::testing::ValuesIn(all_types), ::testing::Values(1, 2, 3)),
                         [](const ::testing::TestParamInfo<Kernels::ParamType> &p) {
                           std::string n = Kernel::name(std::get<0>(p.param));
                           for (char &c : n)
                             if (c == '/') c = '_';
                           return n + "_" + std::to_string(std::get<1>(p.param)) + "d";
                         });

TEST(Kernels, NormalisationConstantsAreThePublishedOnes)
{
  // Morris 1996 (support 3h); Dehnen & Aly 2012 Table 1 for support H = 2h
  for (int d = 1; d <= 3; ++d) {
    const double two_d = std::pow(2.0, d);
    EXPECT_DOUBLE_EQ(Kernel::normalisation(KernelType::QUINTIC, d),
                     d == 1 ? 1.0 / 120.0 : d == 2 ? 7.0 / (478.0 * pi) : 1.0 / (120.0 * pi));
    EXPECT_DOUBLE_EQ(Kernel::normalisation(KernelType::WENDLAND_C2, d) * two_d,
                     d == 1 ? 5.0 / 4.0 : d == 2 ? 7.0 / pi : 21.0 / (2.0 * pi));
    EXPECT_DOUBLE_EQ(Kernel::normalisation(KernelType::WENDLAND_C4, d) * two_d,
                     d == 1 ? 1.5 : d == 2 ? 9.0 / pi : 495.0 / (32.0 * pi));
  }
}

TEST(Kernels, OneDimensionalWendlandAreTheirOwnFunctions)
{
  // 1-D: psi_{2,1} = (1-s)^3 (1+3s) and psi_{3,2} = (1-s)^5 (1+5s+8s^2);
  // 2-D and 3-D: psi_{3,1} = (1-s)^4 (1+4s) and psi_{4,2} =
  // (1-s)^6 (1+6s+35/3 s^2), s = r/H, H = 2h
  const double s = 0.3, r = 2.0 * s;
  const Kernel c2_1(KernelType::WENDLAND_C2, 1), c4_1(KernelType::WENDLAND_C4, 1);
  const Kernel c2_3(KernelType::WENDLAND_C2, 3), c4_3(KernelType::WENDLAND_C4, 3);
  EXPECT_DOUBLE_EQ(c2_1.w(r, 1.0), 5.0 / 8.0 * std::pow(1 - s, 3) * (1 + 3 * s));
  EXPECT_DOUBLE_EQ(c4_1.w(r, 1.0), 0.75 * std::pow(1 - s, 5) * (1 + 5 * s + 8 * s * s));
  EXPECT_DOUBLE_EQ(c2_3.w(r, 1.0), 21.0 / (16.0 * pi) * std::pow(1 - s, 4) * (1 + 4 * s));
  EXPECT_DOUBLE_EQ(c4_3.w(r, 1.0), 495.0 / (256.0 * pi) * std::pow(1 - s, 6) * (1 + 6 * s + 35.0 / 3.0 * s * s));
}

TEST(Kernels, QuinticPiecesAreMorris)
{
  const Kernel k(KernelType::QUINTIC, 1);
  auto p5 = [](double x) { return x > 0.0 ? std::pow(x, 5) : 0.0; };
  for (double q : {0.0, 0.4, 0.99, 1.0, 1.5, 2.0, 2.7}) {
    const double f = p5(3 - q) - 6 * p5(2 - q) + 15 * p5(1 - q);
    EXPECT_NEAR(k.w(q, 1.0), f / 120.0, 1e-14 * 66.0) << "q = " << q;
  }
}

TEST(Kernels, CubicIsTheReportKernel)
{
  // the cubic's values are the report's eq. 40 as before the other kernels
  const Kernel k(KernelType::CUBIC, 3);
  const double h = 1.3, sigma = 1.5 / pi;
  for (double q : {0.0, 0.5, 1.0, 1.7}) {
    const double f = q < 1.0 ? 2.0 / 3.0 - q * q + 0.5 * q * q * q : std::pow(2.0 - q, 3) / 6.0;
    EXPECT_DOUBLE_EQ(k.w(q * h, h), sigma * f / (h * h * h));
  }
  EXPECT_EQ(k.support(), 2.0);
  EXPECT_EQ(magi::CubicSpline(3).w(0.9, 1.3), k.w(0.9, 1.3));
}

TEST(Kernels, NamesAndSupports)
{
  const char *names[] = {"cubic", "quintic", "wendland/c2", "wendland/c4"};
  const double supports[] = {2.0, 3.0, 2.0, 2.0};
  for (int i = 0; i < magi::NKERNELS; ++i) {
    KernelType t = KernelType::CUBIC;
    ASSERT_TRUE(Kernel::parse(names[i], t)) << names[i];
    EXPECT_EQ(static_cast<int>(t), i);
    EXPECT_STREQ(Kernel::name(t), names[i]);
    EXPECT_EQ(Kernel::support_of(t), supports[i]);
    EXPECT_EQ(Kernel(t, 2).support(), supports[i]);
  }
  KernelType t = KernelType::QUINTIC;
  EXPECT_FALSE(Kernel::parse("foo", t));
  EXPECT_FALSE(Kernel::parse("wendland", t));
  EXPECT_FALSE(Kernel::parse("Cubic", t));
  EXPECT_EQ(t, KernelType::QUINTIC);    // unchanged on failure
}
