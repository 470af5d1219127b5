// Equations of state: analytic values, thermodynamic sound speed, Hugoniot.
#include "physics/eos.h"
#include "physics/tillotson.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace magi;

namespace {
// c^2 = dP/drho|_e + P/rho^2 dP/de|_rho by central differences
double c2_numeric(const Eos &eos, double rho, double e)
{
  double p, c, pa, pb;
  eos.evaluate(rho, e, p, c);
  const double dr = 1e-6 * rho, de = 1e-6 * (std::fabs(e) + 1.0);
  eos.evaluate(rho + dr, e, pa, c);
  eos.evaluate(rho - dr, e, pb, c);
  const double dpdrho = (pa - pb) / (2 * dr);
  eos.evaluate(rho, e + de, pa, c);
  eos.evaluate(rho, e - de, pb, c);
  const double dpde = (pa - pb) / (2 * de);
  return dpdrho + p / (rho * rho) * dpde;
}
}    // namespace

TEST(IdealGas, PressureAndSoundSpeed)
{
  const IdealGasEos eos(5.0 / 3.0);
  double p, c;
  eos.evaluate(4.0, 0.5, p, c);
  EXPECT_DOUBLE_EQ(p, (2.0 / 3.0) * 4.0 * 0.5);
  EXPECT_NEAR(c, std::sqrt(5.0 / 3.0 * p / 4.0), 1e-15);
  EXPECT_NEAR(c * c, c2_numeric(eos, 4.0, 0.5), 1e-8);
  eos.evaluate(1.0, 0.0, p, c);
  EXPECT_EQ(p, 0.0);
  EXPECT_EQ(c, 0.0);
}

// ARMCO-iron-like numbers in cgs-microsecond style units (g/cc, cm/us)
const MieGruneisenEos iron(7.89, 0.458, 1.49, 1.69);

TEST(MieGruneisen, ReferenceState)
{
  double p, c;
  iron.evaluate(iron.rho0, 0.0, p, c);
  EXPECT_EQ(p, 0.0);
  EXPECT_NEAR(c, iron.c0, 1e-14);
}

TEST(MieGruneisen, SoundSpeedIsThermodynamic)
{
  for (double eta : {-0.05, -0.01, 0.02, 0.1, 0.3})
    for (double e : {0.0, 0.01, 0.05}) {
      double p, c;
      const double rho = iron.rho0 * (1.0 + eta);
      iron.evaluate(rho, e, p, c);
      EXPECT_NEAR(c * c, c2_numeric(iron, rho, e), 1e-6 * c * c) << eta << " " << e;
    }
}

TEST(MieGruneisen, PolynomialMatchesHugoniotToThirdOrder)
{
  // P_H(exact) = rho0 C0^2 eta (1 + eta)/(1 - (S - 1) eta)^2; the cubic
  // polynomial agrees to O(eta^4): the error ratio at eta and eta/2 is ~16.
  auto exact = [](double eta) {
    const double a0 = iron.rho0 * iron.c0 * iron.c0;
    const double d = 1.0 - (iron.s - 1.0) * eta;
    return a0 * eta * (1.0 + eta) / (d * d);
  };
  double prev = 0.0;
  for (double eta : {0.08, 0.04, 0.02, 0.01}) {
    const double err = std::fabs(iron.hugoniot(eta) - exact(eta));
    if (prev > 0.0) EXPECT_NEAR(prev / err, 16.0, 1.5) << eta;
    prev = err;
    EXPECT_LT(err / exact(eta), 0.1 * eta * eta);
  }
}

TEST(MieGruneisen, OnTheHugoniot)
{
  // A state on the Hugoniot (Rankine-Hugoniot energy e_H = P_H (1/rho0 -
  // 1/rho)/2) gives back the Hugoniot pressure, to round-off, at every
  // compression (the notes' printed form misses it by Gamma0 eta^2/2).
  for (double eta : {0.005, 0.02, 0.05, 0.1, 0.3, 0.6, 1.0}) {
    const double rho = iron.rho0 * (1.0 + eta);
    const double ph = iron.hugoniot(eta);
    const double eh = 0.5 * ph * (1.0 / iron.rho0 - 1.0 / rho);
    double p, c;
    iron.evaluate(rho, eh, p, c);
    EXPECT_NEAR(p, ph, 1e-13 * ph) << eta;
  }
}

TEST(MieGruneisen, PressureRisesAlongTheHugoniot)
{
  // The shock states of a 5.55 km/s Cu-on-Al impact (about 107 GPa in the
  // aluminium) exist: P on the Hugoniot grows monotonically with density
  // (the printed form's curve for Al, Gamma0 2, peaks at 91 GPa).
  const MieGruneisenEos al(2.70, 5.3, 1.5, 2.0);
  double prev = 0.0;
  for (double eta = 0.01; eta < 1.0; eta += 0.01) {
    const double rho = al.rho0 * (1.0 + eta);
    const double ph = al.hugoniot(eta);
    double p, c;
    al.evaluate(rho, 0.5 * ph * (1.0 / al.rho0 - 1.0 / rho), p, c);
    EXPECT_GT(p, prev) << eta;
    EXPECT_GT(c, 0.0) << eta;
    prev = p;
  }
  EXPECT_GT(prev, 107.0);
}

TEST(MieGruneisen, TensionIsLinear)
{
  double p, c;
  const double eta = -0.02;
  iron.evaluate(iron.rho0 * (1.0 + eta), 0.0, p, c);
  EXPECT_NEAR(p, iron.rho0 * iron.c0 * iron.c0 * eta, 1e-15);
  // c^2 = c0^2 + Gamma0 x (2 - x) rho0 P / rho^2 (x = rho/rho0, e = 0)
  const double x = 1.0 + eta;
  EXPECT_NEAR(c, iron.c0 * std::sqrt(1.0 + iron.gamma0 * (2.0 - x) * p / (iron.rho0 * iron.c0 * iron.c0 * x)), 1e-12);
}

TEST(MieGruneisen, ExpandedThermalPressureFallsWithDensity)
{
  // hot and expanded: P = rho0 C0^2 eta + Gamma0 rho0 x (2 - x) e, so at a
  // fiftieth of rho0 the thermal part is 0.04 of its value at rho0, and c
  // stays finite and thermodynamic
  const MieGruneisenEos al(2.70, 5.3, 1.5, 1.97);
  const double e = 10.0;    // 10 MJ/kg in (km/s)^2
  for (double x : {0.9, 0.5, 0.1, 0.02}) {
    const double rho = x * al.rho0;
    double p, c;
    al.evaluate(rho, e, p, c);
    EXPECT_NEAR(p, al.rho0 * al.c0 * al.c0 * (x - 1.0) + al.gamma0 * al.rho0 * x * (2.0 - x) * e,
                1e-12 * al.rho0 * al.c0 * al.c0);
    if (c > 0.0) EXPECT_NEAR(c * c, c2_numeric(al, rho, e), 1e-6 * c * c) << x;
  }
  // P and c continuous across eta = 0 for any e
  double pa, pb, ca, cb;
  al.evaluate(al.rho0 * (1.0 + 1e-9), 3.0, pa, ca);
  al.evaluate(al.rho0 * (1.0 - 1e-9), 3.0, pb, cb);
  EXPECT_NEAR(pa, pb, 1e-6);
  EXPECT_NEAR(ca, cb, 1e-6);
}

TEST(LinearEos, Values)
{
  const LinearEos eos(1.0, 10.0);
  double p, c;
  eos.evaluate(1.01, 123.0, p, c);
  EXPECT_NEAR(p, 100.0 * 0.01, 1e-12);
  EXPECT_EQ(c, 10.0);
}

// The integrator's pass (Eos::evaluate_n, one call per run of atoms of one
// type) gives each state the bits of evaluate(): compressed and expanded
// states, a gas at e < 0 (c = 0), the default loop (Tillotson) included.
TEST(EosBatch, EvaluateNIsEvaluateBitForBit)
{
  const IdealGasEos gas(1.4);
  const MieGruneisenEos mg(2785.0, 5328.0, 1.338, 2.0);
  const LinearEos lin(7890.0, 4569.0);
  const TillotsonEos til(2.7, 75.2, 65.0, 0.5, 1.63, 5.0, 5.0, 5.0, 3.0, 13.9);
  const Eos *all[] = {&gas, &mg, &lin, &til};
  for (const Eos *eos : all) {
    const double r0 = eos->reference_density() > 0.0 ? eos->reference_density() : 1.0;
    constexpr int N = 37;
    double rho[N], e[N], p[N], c[N];
    for (int k = 0; k < N; k++) {
      rho[k] = r0 * (0.3 + 0.04 * k);
      e[k] = (k % 5 == 0 ? -0.1 : 1.0) * (0.5 + 0.1 * k) * r0;
    }
    eos->evaluate_n(N, rho, e, p, c);
    for (int k = 0; k < N; k++) {
      double pk, ck;
      eos->evaluate(rho[k], e[k], pk, ck);
      EXPECT_EQ(std::memcmp(&pk, &p[k], sizeof(double)), 0) << eos->describe() << " k " << k;
      EXPECT_EQ(std::memcmp(&ck, &c[k], sizeof(double)), 0) << eos->describe() << " k " << k;
    }
  }
}
