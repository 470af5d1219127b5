// Strength models: von Mises return, Hooke's law rate, Jaumann objectivity.
#include "physics/strength.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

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
  EXPECT_TRUE(m.plastic_return(s, epsp, 1.0, 0.0));
  EXPECT_NEAR(von_mises(s), 0.006, 1e-15);
  EXPECT_NEAR(epsp, (before - 0.006) / (3 * 0.8), 1e-15);
  // direction kept
  double again[6] = {s[0], s[1], s[2], s[3], s[4], s[5]};
  EXPECT_FALSE(m.plastic_return(again, epsp, 1.0, 0.0));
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

// ---------------------------------------------------------------- Johnson-Cook
namespace {
// ARMCO iron (physics notes), SI: A 175 MPa, B 380 MPa, n 0.32, C 0.06,
// m 0.55, Tmelt 1811 K, Troom 294 K, cv 452 J/kg/K, epsdot0 1/s
JohnsonCookStrength armco(double b = 380e6, double c = 0.06)
{
  return JohnsonCookStrength(81.8e9, 175e6, b, 0.32, c, 0.55, 1811.0, 294.0, 452.0, 1.0);
}
void trial(double *s, double scale)
{
  const double t[6] = {1.0, -0.4, -0.6, 0.2, -0.1, 0.3};
  for (int k = 0; k < 6; ++k) s[k] = scale * t[k];
}
}    // namespace

TEST(JohnsonCook, WithoutHardeningRateOrHeatItIsVonMisesAtA)
{
  const JohnsonCookStrength jc = armco(0.0, 0.0);
  const ElasticPlasticStrength vm(81.8e9, 175e6);
  double s1[6], s2[6];
  trial(s1, 4e8);
  trial(s2, 4e8);
  double e1 = 0.0, e2 = 0.0;
  EXPECT_TRUE(jc.plastic_return(s1, e1, 1e-8, 0.0));
  EXPECT_TRUE(vm.plastic_return(s2, e2));
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(s1[k], s2[k], 1e-6 * 175e6);
  EXPECT_NEAR(e1, e2, 1e-12);
}

TEST(JohnsonCook, ReturnLandsOnTheHardenedRateDependentSurface)
{
  const JohnsonCookStrength jc = armco();
  for (double dt : {1e-8, 1e-6, 1e-3}) {
    double s[6];
    trial(s, 6e8);
    const double seq = von_mises(s);
    double epsp = 0.05;
    const double before = epsp;
    ASSERT_TRUE(jc.plastic_return(s, epsp, dt, 0.0));
    const double d = epsp - before;
    EXPECT_GT(d, 0.0);
    // consistency: the stress is the yield at the new strain and the step's rate
    EXPECT_NEAR(von_mises(s), jc.yield(epsp, d / dt, 0.0), 1e-9 * von_mises(s)) << dt;
    // and the trial less the plastic part
    EXPECT_NEAR(von_mises(s), seq - 3.0 * jc.g * d, 1e-9 * seq) << dt;
  }
  // a faster step (smaller dt for the same trial) ends on a higher stress
  double fast[6], slow[6];
  trial(fast, 6e8);
  trial(slow, 6e8);
  double ef = 0.05, es = 0.05;
  jc.plastic_return(fast, ef, 1e-9, 0.0);
  jc.plastic_return(slow, es, 1e-3, 0.0);
  EXPECT_GT(von_mises(fast), von_mises(slow));
}

TEST(JohnsonCook, ElasticBelowYieldSoftensWhenHotAndMelts)
{
  const JohnsonCookStrength jc = armco();
  double s[6];
  trial(s, 1e8);    // sigma_eq about 1.6e8 < A
  const double keep = s[0];
  double epsp = 0.0;
  EXPECT_FALSE(jc.plastic_return(s, epsp, 1e-8, 0.0));
  EXPECT_EQ(s[0], keep);
  // half way to melting (e = cv (Tm - Tr) / 2): Y scaled by 1 - 0.5^m
  const double ehalf = 0.5 * 452.0 * (1811.0 - 294.0);
  EXPECT_NEAR(jc.yield(0.0, 0.0, ehalf), 175e6 * (1.0 - std::pow(0.5, 0.55)), 1e-6 * 175e6);
  EXPECT_TRUE(jc.plastic_return(s, epsp, 1e-8, ehalf));    // the same stress now yields
  // melted: no deviator left
  trial(s, 1e8);
  EXPECT_TRUE(jc.plastic_return(s, epsp, 1e-8, 2.0 * ehalf));
  for (int k = 0; k < 6; ++k) EXPECT_EQ(s[k], 0.0);
}

// The integrator's pass (Strength::plastic_return_n, one call per run of
// atoms of one type) gives each particle the bits of plastic_return():
// elastic and plastic trial stresses, hot and cold, for each model.
TEST(StrengthBatch, PlasticReturnNIsPlasticReturnBitForBit)
{
  const ElasticStrength el(81.8e9);
  const ElasticPlasticStrength ep(81.8e9, 3.5e8);
  const JohnsonCookStrength jc = armco();
  const Strength *all[] = {&el, &ep, &jc};
  for (const Strength *m : all) {
    constexpr int N = 23;
    double s[6 * N], s1[6 * N], epsp[N], epsp1[N], e[N];
    for (int k = 0; k < N; k++) {
      trial(s + 6 * k, 2e7 * (k + 1));    // sigma_eq from 3e7 to 7e8
      epsp[k] = 0.01 * (k % 4);
      e[k] = 1e4 * k;
    }
    std::memcpy(s1, s, sizeof s);
    std::memcpy(epsp1, epsp, sizeof epsp);
    const double dt = 1e-7;
    m->plastic_return_n(N, s, epsp, e, dt);
    for (int k = 0; k < N; k++) {
      m->plastic_return(s1 + 6 * k, epsp1[k], dt, e[k]);
      EXPECT_EQ(std::memcmp(s1 + 6 * k, s + 6 * k, 6 * sizeof(double)), 0) << m->describe() << " k " << k;
      EXPECT_EQ(std::memcmp(&epsp1[k], &epsp[k], sizeof(double)), 0) << m->describe() << " k " << k;
    }
  }
}
