// The leap-frog's sweeps on plain arrays (physics/leapfrog_sweep.h): the
// kick-drift-kick of a constant force, Hooke's law of the stress rate, the
// fix's per-atom formulas to the bit, and the atoms outside the group or the
// range left alone.
#include "physics/leapfrog_sweep.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace magi;

namespace {
// the per-atom and per-type arrays of n atoms of types 1 and 2 (type 2
// without strength)
struct Atoms {
  explicit Atoms(int n, unsigned seed = 7) :
      x(3 * n), v(3 * n), vhalf(3 * n), f(3 * n), rmass(n), rho(n), e(n), rhoh(n), eh(n), drho(n), de(n),
      damage(n), s(6 * n), sh(6 * n), vgrad(9 * n), mask(n, 1), type(n, 1), active(n, 0)
  {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto *a : {&x, &v, &f, &drho, &de, &s, &vgrad})
      for (double &q : *a) q = u(gen);
    for (int i = 0; i < n; i++) {
      rmass[i] = 1.5 + u(gen);
      rho[i] = 2.0 + u(gen);
      e[i] = 3.0 + u(gen);
    }
  }
  LeapfrogFields fields()
  {
    return {x.data(),    v.data(),     vhalf.data(), f.data(),    rmass.data(), mask.data(), type.data(),
            active.data(), rho.data(), e.data(),     rhoh.data(), eh.data(),    drho.data(), de.data(),
            damage.data(), s.data(),   sh.data(),    vgrad.data(), shear,       solid};
  }
  std::vector<double> x, v, vhalf, f, rmass, rho, e, rhoh, eh, drho, de, damage, s, sh, vgrad;
  std::vector<int> mask, type, active;
  double shear[3] = {0.0, 0.8, 0.0};
  bool solid[3] = {false, true, false};
};
}    // namespace

TEST(LeapfrogSweep, ConstantForceIsKickDriftKick)
{
  // one step under a constant force: x = x0 + v0 dt + a dt^2/2, v = v0 + a dt
  Atoms a(1);
  const double x0 = a.x[0], v0 = a.v[0], acc = a.f[0] / a.rmass[0], dt = 0.01;
  predict_centred<true, false>(a.fields(), 1, 0, 1, dt);
  correct_centred<true, false>(a.fields(), 1, 0, 1, dt);
  EXPECT_NEAR(a.x[0], x0 + v0 * dt + 0.5 * acc * dt * dt, 1e-15);
  EXPECT_NEAR(a.v[0], v0 + acc * dt, 1e-15);
}

TEST(LeapfrogSweep, StressRateIsHookesLawWithoutSpin)
{
  // a symmetric, traceless velocity gradient D and S = 0: S = 2 G D dt
  Atoms a(1);
  for (double &q : a.s) q = 0.0;
  const double d[9] = {1e-3, 2e-4, 0.0, 2e-4, -4e-4, 3e-4, 0.0, 3e-4, -6e-4};
  for (int k = 0; k < 9; k++) a.vgrad[k] = d[k];
  const double dt = 0.5, g = 0.8;
  predict_centred<true, true>(a.fields(), 1, 0, 1, dt);
  const int diag[3] = {0, 4, 8}, off[3] = {1, 2, 5};
  for (int k = 0; k < 3; k++) {
    EXPECT_NEAR(a.s[k], 2 * g * d[diag[k]] * dt, 1e-18);
    EXPECT_NEAR(a.s[3 + k], 2 * g * d[off[k]] * dt, 1e-18);
    EXPECT_NEAR(a.sh[k], 2 * g * d[diag[k]] * dt / 2, 1e-18);
  }
}

TEST(LeapfrogSweep, SameBitsAsTheFixsPerAtomFormulas)
{
  // fix_magi_leapfrog.cpp's general loop, written out for one atom of the
  // group (centred scheme, continuity density, strength)
  const int n = 64;
  Atoms a(n), ref(n);
  for (int i = 0; i < n; i++) {
    const int t = i % 5 == 0 ? 2 : 1;
    a.type[i] = ref.type[i] = t;
    a.mask[i] = ref.mask[i] = i % 7 == 3 ? 2 : 1;
    a.active[i] = ref.active[i] = i % 3 == 0 ? 2 : 0;
    a.damage[i] = ref.damage[i] = i % 11 == 4 ? 1.0 : 0.0;
  }
  const double dt = 0.013, dth = 0.5 * dt;
  auto rate = [&](int i, const double *s, double *ds) {
    if (ref.solid[ref.type[i]] && ref.damage[i] < 1.0)
      jaumann_rate(&ref.vgrad[9 * i], s, ref.shear[ref.type[i]], ds);
    else
      for (int k = 0; k < 6; k++) ds[k] = 0.0;
  };
  int nup = 0;
  for (int i = 0; i < n; i++) {
    if (!(ref.mask[i] & 1)) continue;
    nup++;
    if (ref.active[i] == 2) ref.active[i] = 1;
    const double im = 1.0 / ref.rmass[i];
    for (int k = 0; k < 3; k++) {
      const double acc = ref.f[3 * i + k] * im;
      ref.vhalf[3 * i + k] = ref.v[3 * i + k] + dth * acc;
      ref.x[3 * i + k] += dt * ref.vhalf[3 * i + k];
      ref.v[3 * i + k] = ref.vhalf[3 * i + k] + dth * acc;
    }
    ref.rhoh[i] = ref.rho[i] + dth * ref.drho[i];
    ref.eh[i] = ref.e[i] + dth * ref.de[i];
    ref.rho[i] += dt * ref.drho[i];
    ref.e[i] += dt * ref.de[i];
    double ds[6];
    rate(i, &ref.s[6 * i], ds);
    for (int k = 0; k < 6; k++) {
      ref.sh[6 * i + k] = ref.s[6 * i + k] + dth * ds[k];
      ref.s[6 * i + k] += dt * ds[k];
    }
  }
  // the sweep in two ranges, as two threads take it
  const int first = predict_centred<true, true>(a.fields(), 1, 0, 29, dt);
  const int second = predict_centred<true, true>(a.fields(), 1, 29, n, dt);
  EXPECT_EQ(first + second, nup);
  // new rates between the two halves of the step
  for (auto *q : {&a.f, &a.drho, &a.de, &a.vgrad, &ref.f, &ref.drho, &ref.de, &ref.vgrad})
    for (double &w : *q) w = 0.5 * w + 0.125;
  for (int i = 0; i < n; i++) {
    if (!(ref.mask[i] & 1)) continue;
    const double im = 1.0 / ref.rmass[i];
    for (int k = 0; k < 3; k++) ref.v[3 * i + k] = ref.vhalf[3 * i + k] + dth * ref.f[3 * i + k] * im;
    ref.rho[i] = ref.rhoh[i] + dth * ref.drho[i];
    ref.e[i] = ref.eh[i] + dth * ref.de[i];
    double ds[6];
    rate(i, &ref.s[6 * i], ds);
    for (int k = 0; k < 6; k++) ref.s[6 * i + k] = ref.sh[6 * i + k] + dth * ds[k];
  }
  correct_centred<true, true>(a.fields(), 1, 0, 40, dt);
  correct_centred<true, true>(a.fields(), 1, 40, n, dt);
  // bit for bit; the atoms outside the group keep their values
  EXPECT_EQ(a.x, ref.x);
  EXPECT_EQ(a.v, ref.v);
  EXPECT_EQ(a.vhalf, ref.vhalf);
  EXPECT_EQ(a.rho, ref.rho);
  EXPECT_EQ(a.e, ref.e);
  EXPECT_EQ(a.rhoh, ref.rhoh);
  EXPECT_EQ(a.eh, ref.eh);
  EXPECT_EQ(a.s, ref.s);
  EXPECT_EQ(a.sh, ref.sh);
  EXPECT_EQ(a.active, ref.active);
}

TEST(LeapfrogSweep, SummationDensityAndNoStrengthLeaveRhoAndStress)
{
  // RHO false: rho is the summation's, untouched; STRENGTH false: S untouched
  Atoms a(8);
  const auto rho = a.rho, s = a.s;
  predict_centred<false, false>(a.fields(), 1, 0, 8, 0.1);
  correct_centred<false, false>(a.fields(), 1, 0, 8, 0.1);
  EXPECT_EQ(a.rho, rho);
  EXPECT_EQ(a.s, s);
  // ... while e advanced
  Atoms b(8);
  EXPECT_NE(a.e, b.e);
}

TEST(LeapfrogSweep, RangeBoundsAreKept)
{
  // the atoms outside lo..hi are another thread's: untouched
  Atoms a(10), b(10);
  predict_centred<true, true>(a.fields(), 1, 3, 6, 0.2);
  for (int i = 0; i < 10; i++) {
    const bool in = i >= 3 && i < 6;
    EXPECT_EQ(a.x[3 * i] != b.x[3 * i], in) << i;
    EXPECT_EQ(a.rho[i] != b.rho[i], in) << i;
  }
}
