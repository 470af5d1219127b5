// Strength models: von Mises return, Hooke's law rate, Jaumann objectivity.
#include "physics/strength.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace magi;

TEST(Strength, VonMisesOfUniaxialStress)
{
  // uniaxial sigma_xx = Y: deviator (2Y/3, -Y/3, -Y/3)
  const double y = 0.006;
  const double s[6] = {2 * y / 3, -y / 3, -y / 3, 0, 0, 0};
  EXPECT_NEAR(von_mises(s), y, 1e-15);
  // pure shear tau: sigma_eq = sqrt(3) tau
  const double t[6] = {0, 0, 0, 0.5, 0, 0};
  EXPECT_NEAR(von_mises(t), std::sqrt(3.0) * 0.5, 1e-15);
}

TEST(Strength, RadialReturnLandsOnYieldSurface)
{
  const ElasticPlasticStrength m(0.8, 0.006);
  double s[6] = {0.01, -0.004, -0.006, 0.002, -0.001, 0.003};
  const double before = von_mises(s);
  double epsp = 0.0;
  EXPECT_TRUE(m.plastic_return(s, epsp));
  EXPECT_NEAR(von_mises(s), 0.006, 1e-15);
  EXPECT_NEAR(epsp, (before - 0.006) / (3 * 0.8), 1e-15);
  // direction kept
  double again[6] = {s[0], s[1], s[2], s[3], s[4], s[5]};
  EXPECT_FALSE(m.plastic_return(again, epsp));
  for (int k = 0; k < 6; ++k) EXPECT_EQ(again[k], s[k]);
}

TEST(Strength, HookesLawRate)
{
  // pure shear rate gamma_dot: dS_xy/dt = G gamma_dot (2 G D_xy, D_xy = gamma_dot/2)
  const double G = 0.8, gd = 1e-3;
  const double L[9] = {0, gd, 0, 0, 0, 0, 0, 0, 0};
  const double s0[6] = {0, 0, 0, 0, 0, 0};
  double ds[6];
  jaumann_rate(L, s0, G, ds);
  EXPECT_NEAR(ds[3], G * gd, 1e-18);
  // uniaxial strain rate: deviatoric part only
  const double Lx[9] = {gd, 0, 0, 0, 0, 0, 0, 0, 0};
  jaumann_rate(Lx, s0, G, ds);
  EXPECT_NEAR(ds[0], 2 * G * gd * 2.0 / 3.0, 1e-18);
  EXPECT_NEAR(ds[1], -2 * G * gd / 3.0, 1e-18);
  EXPECT_NEAR(ds[0] + ds[1] + ds[2], 0.0, 1e-18);
}

TEST(Strength, JaumannRateIsObjectiveUnderRigidRotation)
{
  // v = omega x r about z: L = [[0,-w,0],[w,0,0],[0,0,0]]; S(t) = Q S0 Q^T
  const double w = 2.0, T = 1.3;
  const double L[9] = {0, -w, 0, w, 0, 0, 0, 0, 0};
  double s[6] = {0.3, -0.1, -0.2, 0.05, 0.02, -0.04};
  const double s0[6] = {s[0], s[1], s[2], s[3], s[4], s[5]};
  const int n = 2000;
  const double dt = T / n;
  auto rate = [&](const double *x, double *out) { jaumann_rate(L, x, 5.0, out); };
  for (int i = 0; i < n; ++i) {    // RK4
    double k1[6], k2[6], k3[6], k4[6], tmp[6];
    rate(s, k1);
    for (int k = 0; k < 6; ++k) tmp[k] = s[k] + 0.5 * dt * k1[k];
    rate(tmp, k2);
    for (int k = 0; k < 6; ++k) tmp[k] = s[k] + 0.5 * dt * k2[k];
    rate(tmp, k3);
    for (int k = 0; k < 6; ++k) tmp[k] = s[k] + dt * k3[k];
    rate(tmp, k4);
    for (int k = 0; k < 6; ++k) s[k] += dt / 6 * (k1[k] + 2 * k2[k] + 2 * k3[k] + k4[k]);
  }
  const double c = std::cos(w * T), sn = std::sin(w * T);
  const double Q[3][3] = {{c, -sn, 0}, {sn, c, 0}, {0, 0, 1}};
  const double S0[3][3] = {{s0[0], s0[3], s0[4]}, {s0[3], s0[1], s0[5]}, {s0[4], s0[5], s0[2]}};
  double R[3][3] = {{0}};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) R[a][b] += Q[a][p] * S0[p][q] * Q[b][q];
  const int ia[6] = {0, 1, 2, 0, 0, 1}, ib[6] = {0, 1, 2, 1, 2, 2};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(s[k], R[ia[k]][ib[k]], 1e-10) << k;
}
