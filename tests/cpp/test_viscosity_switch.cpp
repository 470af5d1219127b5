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

// ---------------------------------------------------------------- exactness at rest

TEST(ViscositySwitch, AtRestAtTheFloorNothingChanges)
{
  // an atom at rest (div v = 0, and -0.0) at alpha_min keeps it bit for
  // bit: the activity flags' exactness at threshold 0 needs it
  auto p = params();
  for (double amin : {0.1, 0.0, 0.37, 1.0 / 3.0}) {
    p.alpha_min = amin;
    for (double d : {0.0, -0.0}) {
      EXPECT_EQ(morris_monaghan(p, amin, d, 1.3, 0.77, 0.013), amin);
      EXPECT_EQ(cullen_dehnen(p, amin, d, 1.3, 0.77, 0.013), amin);
      EXPECT_EQ(morris_monaghan_source(p, amin, d), 0.0);
      EXPECT_EQ(cullen_dehnen_source(p, d, 1.3, 0.77), 0.0);
    }
  }
  EXPECT_EQ(balsara(0.0, 0.0, 1.0, 1.0), 0.0);
}

TEST(ViscositySwitch, SourcesAreTheTermsOfTheUpdate)
{
  const auto p = params();
  // Morris & Monaghan: the compression term of d alpha/dt
  EXPECT_DOUBLE_EQ(morris_monaghan_source(p, 0.4, -2.0), 2.0 * (1.5 - 0.4));
  EXPECT_EQ(morris_monaghan_source(p, 0.4, 2.0), 0.0);
  // Cullen & Dehnen: alpha_loc, the value the switch jumps to
  const double h = 0.8, c = 1.1, A = 5.0;
  EXPECT_DOUBLE_EQ(cullen_dehnen_source(p, -A, h, c), cullen_dehnen(p, 0.1, -A, h, c, 1e-3));
}

// ---------------------------------------------------------------- the pair terms

#include "physics/sph_pair.h"

#include <random>

namespace {
struct Rec {
  double w[rec::SIZE];
};

Rec make_record(const PairTerms &t, std::mt19937 &gen, double alpha_rel, double bal)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double x[3], v[3], s[6] = {0, 0, 0, 0, 0, 0};
  for (double &k : x) k = 0.6 * u(gen);
  for (double &k : v) k = u(gen);
  Rec r{};
  fill_record<0, 0>(t, r.w, x, v, 1.0 + 0.3 * u(gen), 2.0 + 0.5 * u(gen), 1.0 + 0.5 * u(gen), 1.5 + 0.5 * u(gen),
                    1.0, 1.0 + 0.1 * u(gen), 0.0, s, 1.0);
  fill_viscosity(r.w, alpha_rel, bal);
  return r;
}

template <int VISC> void pair(const PairTerms &t, const Rec &a, const Rec &b, double *ca, double *cb)
{
  double rsq = 0.0;
  for (int k = 0; k < 3; k++) rsq += (a.w[rec::X + k] - b.w[rec::X + k]) * (a.w[rec::X + k] - b.w[rec::X + k]);
  for (int k = 0; k < acc::SIZE; k++) ca[k] = cb[k] = 0.0;
  sph_pair<CONTINUITY, VISC, 0, 0>(t, a.w, b.w, rsq, 0.5 * (a.w[rec::H] + b.w[rec::H]), ca, cb, nullptr, nullptr);
}

PairTerms pair_terms(const CubicSpline &k)
{
  PairTerms t{};
  t.kernel = &k;
  t.alpha = 1.2;
  t.beta = 2.4;
  t.eps_visc = 0.1;
  return t;
}
}    // namespace

TEST(ViscositySwitchPair, UnitFactorsAreTheConstantViscosityBitForBit)
{
  const CubicSpline kern(3);
  const PairTerms t = pair_terms(kern);
  std::mt19937 gen(3);
  for (int trial = 0; trial < 200; trial++) {
    const Rec a = make_record(t, gen, 1.0, 1.0), b = make_record(t, gen, 1.0, 1.0);
    double c1a[acc::SIZE], c1b[acc::SIZE], c2a[acc::SIZE], c2b[acc::SIZE];
    pair<VISC_CONST>(t, a, b, c1a, c1b);
    pair<VISC_PARTICLE>(t, a, b, c2a, c2b);
    for (int k = 0; k < acc::L; k++) {
      EXPECT_EQ(c1a[k], c2a[k]);
      EXPECT_EQ(c1b[k], c2b[k]);
    }
  }
}

TEST(ViscositySwitchPair, PerParticleCoefficientsConserveAndScale)
{
  const CubicSpline kern(3);
  PairTerms t = pair_terms(kern);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int approaching = 0;
  for (int trial = 0; trial < 300; trial++) {
    const double aa = u(gen), ab = u(gen), fa = u(gen), fb = u(gen);
    const Rec a = make_record(t, gen, aa, fa), b = make_record(t, gen, ab, fb);
    double ca[acc::SIZE], cb[acc::SIZE], c0a[acc::SIZE], c0b[acc::SIZE];
    pair<VISC_BALSARA>(t, a, b, ca, cb);
    pair<VISC_OFF>(t, a, b, c0a, c0b);
    // the force is antisymmetric; the viscous force does no net work
    // that the energies do not book
    double power = 0.0, scale = 0.0, vdotr = 0.0;
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(cb[acc::F + k], -ca[acc::F + k]);
      const double dv = a.w[rec::V + k] - b.w[rec::V + k];
      power += ca[acc::F + k] * dv;
      scale += std::fabs(ca[acc::F + k] * dv);
      vdotr += dv * (a.w[rec::X + k] - b.w[rec::X + k]);
    }
    const double de = a.w[rec::M] * ca[acc::DE] + b.w[rec::M] * cb[acc::DE];
    EXPECT_NEAR(power + de, 0.0, 1e-13 * (scale + std::fabs(de)));
    // beta scaled: Pi_ij = (A_i + A_j)/2 (f_i + f_j)/2 Pi(alpha_max, beta)
    if (vdotr < 0.0) {
      approaching++;
      const Rec a1 = [&] { Rec r = a; fill_viscosity(r.w, 1.0, 1.0); return r; }();
      const Rec b1 = [&] { Rec r = b; fill_viscosity(r.w, 1.0, 1.0); return r; }();
      double cfa[acc::SIZE], cfb[acc::SIZE];
      pair<VISC_CONST>(t, a1, b1, cfa, cfb);
      const double w = 0.25 * (aa + ab) * (fa + fb);
      for (int k = 0; k < 3; k++)
        EXPECT_NEAR(ca[acc::F + k] - c0a[acc::F + k], w * (cfa[acc::F + k] - c0a[acc::F + k]),
                    1e-12 * std::fabs(cfa[acc::F + k] - c0a[acc::F + k]) + 1e-300);
    }
  }
  EXPECT_GT(approaching, 60);
}

TEST(ViscositySwitchPair, BalsaraPathAccumulatesTheVelocityGradient)
{
  // VISC_BALSARA without strength gives the same L as the strength path
  const CubicSpline kern(3);
  const PairTerms t = pair_terms(kern);
  std::mt19937 gen(5);
  const Rec a = make_record(t, gen, 0.5, 0.5), b = make_record(t, gen, 0.5, 0.5);
  double ca[acc::SIZE], cb[acc::SIZE], sa[acc::SIZE], sb[acc::SIZE];
  pair<VISC_BALSARA>(t, a, b, ca, cb);
  double rsq = 0.0;
  for (int k = 0; k < 3; k++) rsq += (a.w[rec::X + k] - b.w[rec::X + k]) * (a.w[rec::X + k] - b.w[rec::X + k]);
  for (int k = 0; k < acc::SIZE; k++) sa[k] = sb[k] = 0.0;
  sph_pair<CONTINUITY, VISC_PARTICLE, 0, 1>(t, a.w, b.w, rsq, 0.5 * (a.w[rec::H] + b.w[rec::H]), sa, sb, nullptr,
                                            nullptr);
  double norm = 0.0;
  for (int k = 0; k < 9; k++) {
    EXPECT_EQ(ca[acc::L + k], sa[acc::L + k]);
    EXPECT_EQ(cb[acc::L + k], sb[acc::L + k]);
    norm += std::fabs(ca[acc::L + k]);
  }
  EXPECT_GT(norm, 0.0);
}
