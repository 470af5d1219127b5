// The time-step limit of one particle (physics/timestep.h) and the
// particle state check (physics/state_check.h).
#include "physics/state_check.h"
#include "physics/timestep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace magi;

TEST(Timestep, ReportLaw)
{
  CflLaw law;
  law.cfl = 0.3;
  EXPECT_DOUBLE_EQ(law.step(2.0, 3.0, 1.0, 0.0, 0.0), 0.3 * 2.0 / 4.0);
  // nothing moves, no sound: no limit
  EXPECT_EQ(law.step(2.0, 0.0, 0.0, 0.0, 0.0), CflLaw::NO_LIMIT);
}

TEST(Timestep, ViscousSignalOnlyInCompression)
{
  CflLaw law;
  law.viscous = true;
  law.alpha = 1.0;
  law.beta = 2.0;
  const double h = 1.0, c = 1.0;
  // expansion: only the alpha term
  EXPECT_DOUBLE_EQ(law.step(h, c, 0.0, 0.5, 0.0), 0.3 * h / (c + 1.2 * c));
  // compression div v = -0.5: beta h |div v| too
  EXPECT_DOUBLE_EQ(law.step(h, c, 0.0, -0.5, 0.0), 0.3 * h / (c + 1.2 * c + 1.2 * 2.0 * h * 0.5));
  // a cold gas (c = 0) being compressed still gets a finite step
  EXPECT_LT(law.step(h, 0.0, 0.0, -1.0, 0.0), CflLaw::NO_LIMIT);
}

TEST(Timestep, HeatConductionLimit)
{
  CflLaw law;
  law.heat = true;
  law.g1 = 0.5;
  law.g2 = 1.0;
  const double h = 1.0, c = 0.1;
  // strong compression: xi = g1 h c + 2 g2 h^2 |div v| = 0.05 + 20 > c h
  const double xi = 0.5 * h * c + 2.0 * h * h * 10.0;
  EXPECT_DOUBLE_EQ(law.step(h, c, 0.0, 0.0, -10.0), 0.3 * h * h / xi);
  // in expansion the diffusion is weak and the CFL step rules
  EXPECT_DOUBLE_EQ(law.step(h, c, 0.0, 0.0, 10.0), 0.3 * h / c);
}

TEST(StateCheck, SeverityRanksTheRootFirst)
{
  const double x[3] = {0, 0, 0}, v[3] = {1, 0, 0};
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const double bad_v[3] = {nan, 0, 0};
  EXPECT_EQ(state_severity({1.0, 1.0, 1.0, 1.0, x, v, true}), 0);
  EXPECT_EQ(state_severity({1.0, 1.0, 1.0, 1.0, x, bad_v, true}), 1);
  EXPECT_EQ(state_severity({1.0, -1.0, -0.4, 0.0, x, v, false}), 2);
  EXPECT_EQ(state_severity({1.0, 1.0, inf, 1.0, x, v, true}), 2);
  EXPECT_EQ(state_severity({1.0, 1.0, 1.0, -1.0, x, v, true}), 2);
  EXPECT_EQ(state_severity({-0.2, 1.0, 1.0, 1.0, x, bad_v, true}), 3);
  EXPECT_EQ(state_severity({nan, 1.0, 1.0, 1.0, x, v, true}), 3);
}

TEST(StateCheck, MessagesNameTheQuantity)
{
  const double x[3] = {0, 0, 0}, v[3] = {1, 0, 0};
  BadState b = describe_bad_state({-0.2411, 1.0, 1.0, 1.0, x, v, true});
  EXPECT_EQ(b.what, "density -0.2411");
  EXPECT_NE(b.cause.find("density rate overshot"), std::string::npos);
  b = describe_bad_state({1.0, -1.00269, -0.4, 0.0, x, v, false});
  EXPECT_EQ(b.what, "energy -1.00269");
  EXPECT_NE(b.cause.find("negative internal energy"), std::string::npos);
}
