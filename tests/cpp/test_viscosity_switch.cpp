// Time-dependent viscosity coefficients and the Balsara limiter.
#include "physics/viscosity_switch.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace magi;

namespace {
ViscositySwitch params()
{
  ViscositySwitch p;
  p.alpha_min = 0.1;
  p.alpha_max = 1.5;
  p.decay = 0.2;
  return p;
}
}    // namespace

TEST(MorrisMonaghan, DecaysToTheFloorWithItsTime)
{
  // no compression: alpha - alpha_min falls by e over tau = h/(l c),
  // whether taken in one step or a thousand
  const auto p = params();
  const double h = 2.0, c = 3.0, tau = h / (p.decay * c);
  double a = 1.5;
  const int n = 1000;
  for (int k = 0; k < n; k++) a = morris_monaghan(p, a, 0.4, h, c, tau / n);
  EXPECT_NEAR(a - p.alpha_min, (1.5 - p.alpha_min) / std::exp(1.0), 1e-12);
  EXPECT_NEAR(morris_monaghan(p, 1.5, 0.4, h, c, tau) - p.alpha_min, (1.5 - p.alpha_min) / std::exp(1.0), 1e-14);
}

TEST(MorrisMonaghan, RisesInCompressionAndStaysBounded)
{
  const auto p = params();
  const double h = 1.0, c = 1.0;
  // strong convergence: alpha rises towards alpha_eq, close to alpha_max
  const double s = 50.0, rate = p.decay * c / h;
  const double eq = (p.alpha_min * rate + s * p.alpha_max) / (rate + s);
  double a = p.alpha_min;
  for (int k = 0; k < 200; k++) a = morris_monaghan(p, a, -s, h, c, 0.01);
  EXPECT_NEAR(a, eq, 1e-12);
  EXPECT_GT(a, 0.99 * p.alpha_max);
  // an enormous step lands on alpha_eq, never beyond the bounds
  EXPECT_NEAR(morris_monaghan(p, p.alpha_min, -s, h, c, 1e9), eq, 1e-15);
  EXPECT_LE(morris_monaghan(p, p.alpha_max, -1e12, h, c, 1e3), p.alpha_max);
  EXPECT_GE(morris_monaghan(p, p.alpha_min, 1e12, h, c, 1e3), p.alpha_min);
  // the rate matches the ODE for a small step
  const double dt = 1e-7, a0 = 0.5, divv = -3.0;
  const double rhs = -(a0 - p.alpha_min) * rate + 3.0 * (p.alpha_max - a0);
  EXPECT_NEAR((morris_monaghan(p, a0, divv, h, c, dt) - a0) / dt, rhs, 1e-5 * std::fabs(rhs));
}

TEST(MorrisMonaghan, NoSoundNoCompressionNoChange)
{
  const auto p = params();
  EXPECT_EQ(morris_monaghan(p, 0.7, 0.3, 1.0, 0.0, 1.0), 0.7);
}

TEST(CullenDehnen, JumpsUpToTheLocalValue)
{
  const auto p = params();
  const double h = 1.0, c = 2.0;
  // growing convergence, d(div v)/dt = -A: alpha_loc = alpha_max h^2 A/(c^2 + h^2 A)
  const double A = 12.0;
  const double loc = p.alpha_max * A / (4.0 + A);
  EXPECT_NEAR(cullen_dehnen(p, 0.1, -A, h, c, 1e-3), loc, 1e-15);
  // very strong: alpha_max
  EXPECT_NEAR(cullen_dehnen(p, 0.1, -1e12, h, c, 1e-3), p.alpha_max, 1e-9);
}

TEST(CullenDehnen, DecaysWhereTheConvergenceStopsGrowing)
{
  const auto p = params();
  const double h = 1.5, c = 2.0, tau = h / (p.decay * c);
  // d(div v)/dt >= 0 (steady or relaxing flow): decay to alpha_min over tau
  EXPECT_NEAR(cullen_dehnen(p, 1.2, 0.5, h, c, tau) - p.alpha_min, (1.2 - p.alpha_min) / std::exp(1.0), 1e-14);
  EXPECT_NEAR(cullen_dehnen(p, 1.2, 0.0, h, c, 1e6), p.alpha_min, 1e-14);
  // a weak growth decays towards its local value, not below
  const double A = 0.4, loc = p.alpha_max * h * h * A / (c * c + h * h * A);
  EXPECT_NEAR(cullen_dehnen(p, 1.2, -A, h, c, 1e6), loc, 1e-14);
}

TEST(Balsara, OneInCompressionZeroInShear)
{
  // pure compression: L = -I
  const double comp[9] = {-1, 0, 0, 0, -1, 0, 0, 0, -1};
  EXPECT_DOUBLE_EQ(divergence(comp), -3.0);
  EXPECT_DOUBLE_EQ(curl_norm(comp), 0.0);
  EXPECT_NEAR(balsara(divergence(comp), curl_norm(comp), 1.0, 1.0), 1.0, 1e-4);
  // rigid rotation about z: v = (-y, x, 0), L = [[0,-1,0],[1,0,0],[0,0,0]]
  const double rot[9] = {0, -1, 0, 1, 0, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(divergence(rot), 0.0);
  EXPECT_DOUBLE_EQ(curl_norm(rot), 2.0);
  EXPECT_DOUBLE_EQ(balsara(divergence(rot), curl_norm(rot), 1.0, 1.0), 0.0);
  // half and half
  const double f = balsara(-2.0, 2.0, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(f, 0.5);
  // at rest: the full viscosity (nothing to limit)
  EXPECT_DOUBLE_EQ(balsara(0.0, 0.0, 1.0, 0.0), 1.0);
}
