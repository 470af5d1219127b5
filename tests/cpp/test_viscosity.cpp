// Artificial viscosity and heat conduction pair terms.
#include "physics/viscosity.h"

#include <gtest/gtest.h>

using namespace magi;

TEST(Viscosity, OnlyInApproach)
{
  EXPECT_EQ(monaghan_pi(0.5, 1.0, 1.0, 1.0, 1.0, 0.5, 1.0, 0.1), 0.0);
  EXPECT_EQ(monaghan_pi(0.0, 1.0, 1.0, 1.0, 1.0, 0.5, 1.0, 0.1), 0.0);
  const double pi = monaghan_pi(-0.5, 1.0, 1.0, 2.0, 1.5, 0.5, 1.0, 0.1);
  const double mu = -0.5 / 1.1;
  EXPECT_NEAR(pi, (-0.5 * 2.0 * mu + mu * mu) / 1.5, 1e-15);
  EXPECT_GT(pi, 0.0);
}

TEST(Heat, DiffusivityTermsSwitchOnCompression)
{
  EXPECT_NEAR(heat_diffusivity(2.0, 3.0, 0.7, 0.5, 1.0), 0.5 * 2 * 3, 1e-15);    // expansion
  EXPECT_NEAR(heat_diffusivity(2.0, 3.0, -0.7, 0.5, 1.0), 3.0 + 4.0 * 1.4, 1e-15);
}

TEST(Heat, PairFactorSendsHeatDownhill)
{
  // r . grad W < 0 inside the support: (e_i - e_j) > 0 gives H_i < 0
  const double f = heat_pair(1.0, 1.0, -0.3, 0.5, 1.0, 0.1);
  EXPECT_LT(f * (2.0 - 1.0), 0.0);
}
