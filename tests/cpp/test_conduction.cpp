// Price's artificial conductivity (physics/conduction.h) alone and inside
// the pair terms (physics/sph_pair.h, HEAT & HEAT_CONDUCTION): the pair term
// is antisymmetric (m_a du_a + m_b du_b = 0), zero for equal u, sends heat
// from hot to cold, has the signal speeds of its three forms and the value
// of Price's eq. (28); mirror images see it as the real pair does.
#include "physics/mirror.h"
#include "physics/sph_pair.h"

#include "random_particle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace magi;

namespace {

using magi_test::Particle;

// positive pressures: the pressure signal sqrt(|P_a - P_b| / rho_ab) is real
Particle random_particle(std::mt19937 &gen, double h)
{
  magi_test::Draw w;
  w.p0 = 1.0;
  w.pa = 0.8;
  return magi_test::random_particle(gen, h, w);
}

PairTerms terms(const CubicSpline &k, double wp, double wv)
{
  PairTerms t = magi_test::test_terms(k);
  t.cond_alpha = 0.8;
  t.cond_wp = wp;
  t.cond_wv = wv;
  return t;
}

struct Rec {
  double w[rec::SIZE];
};

Rec record(const PairTerms &t, const Particle &q)
{
  Rec r{};
  fill_record<HEAT_WALL | HEAT_CONDUCTION, 0>(t, r.w, q.x, q.v, q.m, q.rho, q.p, q.c, q.e, q.h, q.divv,
                                              nullptr, 1.0);
  return r;
}

double distsq(const double *a, const double *b)
{
  double r2 = 0.0;
  for (int k = 0; k < 3; k++) r2 += (a[rec::X + k] - b[rec::X + k]) * (a[rec::X + k] - b[rec::X + k]);
  return r2;
}

// the conduction's share of the energy rates: the pair terms with it
// (HEAT) minus the same terms without it; mag (if not null): the size of
// the energy rates, the scale of the subtraction's round-off
template <int DENS, int HEAT>
void conduction_share(const PairTerms &t, const Rec &a, const Rec &b, double *dea, double *deb,
                      double *mag = nullptr)
{
  const double rsq = distsq(a.w, b.w), hij = 0.5 * (a.w[rec::H] + b.w[rec::H]);
  double ca[acc::SIZE] = {0.0}, cb[acc::SIZE] = {0.0}, c0a[acc::SIZE] = {0.0}, c0b[acc::SIZE] = {0.0};
  sph_pair<DENS, 1, HEAT, 0>(t, a.w, b.w, rsq, hij, ca, cb, nullptr, nullptr);
  sph_pair<DENS, 1, HEAT & ~HEAT_CONDUCTION, 0>(t, a.w, b.w, rsq, hij, c0a, c0b, nullptr, nullptr);
  // nothing but the energy rates changes
  for (int k = 0; k < acc::DE; k++) {
    EXPECT_EQ(ca[k], c0a[k]);
    EXPECT_EQ(cb[k], c0b[k]);
  }
  *dea = ca[acc::DE] - c0a[acc::DE];
  *deb = cb[acc::DE] - c0b[acc::DE];
  if (mag)
    *mag = a.w[rec::M] * (std::fabs(ca[acc::DE]) + std::fabs(c0a[acc::DE])) +
        b.w[rec::M] * (std::fabs(cb[acc::DE]) + std::fabs(c0b[acc::DE]));
}

// antisymmetry and the sign, every density form, with and without wall
// heating, each signal
template <int DENS, int HEAT> void check_antisymmetric(double wp, double wv)
{
  const CubicSpline kern(3);
  const PairTerms t = terms(kern, wp, wv);
  std::mt19937 gen(3 + DENS + 5 * HEAT);
  int inside = 0;
  for (int trial = 0; trial < 300; trial++) {
    const Particle pa = random_particle(gen, 1.0), pb = random_particle(gen, 1.1);
    const Rec a = record(t, pa), b = record(t, pb);
    const double rsq = distsq(a.w, b.w), hij = 0.5 * (pa.h + pb.h);
    if (rsq >= 4.0 * hij * hij) continue;
    inside++;
    double dea, deb, mag;
    conduction_share<DENS, HEAT>(t, a, b, &dea, &deb, &mag);
    // m_a du_a + m_b du_b = 0 to round-off (of the rates and of the
    // subtraction of the other terms): total energy conserved
    EXPECT_GT(std::fabs(pa.m * dea) + std::fabs(pb.m * deb), 0.0) << "trial " << trial;
    const double scale = std::fabs(pa.m * dea) + std::fabs(pb.m * deb) + mag;
    EXPECT_NEAR(pa.m * dea + pb.m * deb, 0.0, 1e-14 * scale) << "trial " << trial;
    // heat flows from the hotter particle to the colder one
    if (pa.e > pb.e) {
      EXPECT_LT(dea, 0.0);
      EXPECT_GT(deb, 0.0);
    } else if (pa.e < pb.e) {
      EXPECT_GT(dea, 0.0);
      EXPECT_LT(deb, 0.0);
    }
  }
  EXPECT_GT(inside, 100);
}

}    // namespace

TEST(Conduction, SignalSpeeds)
{
  // pressure: sqrt(|P_a - P_b| / rho_ab), symmetric in a, b
  EXPECT_DOUBLE_EQ(conduction_signal(3.0, 1.0, 0.5, -2.0, 0.5, 1.0, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(conduction_signal(1.0, 3.0, 0.5, 2.0, 0.5, 1.0, 0.0), 2.0);
  // tension: only the difference counts
  EXPECT_DOUBLE_EQ(conduction_signal(-1.0, 1.0, 2.0, 0.0, 1.0, 1.0, 0.0), 1.0);
  EXPECT_EQ(conduction_signal(1.5, 1.5, 2.0, 3.0, 1.0, 1.0, 0.0), 0.0);
  // velocity: |v_ab . r_ab| / r, approaching or receding
  EXPECT_DOUBLE_EQ(conduction_signal(3.0, 1.0, 0.5, -2.0, 0.5, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(conduction_signal(3.0, 1.0, 0.5, 2.0, 0.5, 0.0, 1.0), 1.0);
  // both: the sum (SPHENIX)
  EXPECT_DOUBLE_EQ(conduction_signal(3.0, 1.0, 0.5, -2.0, 0.5, 1.0, 1.0), 3.0);
  // the pair factor: -alpha v |grad W| / rho
  EXPECT_DOUBLE_EQ(conduction_pair(0.5, 2.0, 4.0, 3.0), -0.75);
}

TEST(Conduction, AntisymmetricAndDownhillInEveryForm)
{
  for (double wv = 0.0; wv <= 1.0; wv += 1.0)
    for (double wp = 0.0; wp <= 1.0; wp += 1.0) {
      if (wp == 0.0 && wv == 0.0) continue;
      check_antisymmetric<CONTINUITY, HEAT_CONDUCTION>(wp, wv);
      check_antisymmetric<CONTINUITY_VOLUME, HEAT_CONDUCTION>(wp, wv);
      check_antisymmetric<SUMMATION, HEAT_CONDUCTION>(wp, wv);
      check_antisymmetric<CONTINUITY, HEAT_WALL | HEAT_CONDUCTION>(wp, wv);
    }
}

TEST(Conduction, PriceEq28Value)
{
  // two particles 0.7 h apart along x, P 2 and 1, v_ab along r: the rate
  // is -m_b alpha v_sig (u_a - u_b) |dW/dr| / rho_ab with |dW/dr| taken
  // from the kernel by a central difference
  const CubicSpline kern(3);
  for (int form = 0; form < 3; form++) {
    const double wp = form == 1 ? 0.0 : 1.0, wv = form == 0 ? 0.0 : 1.0;
    const PairTerms t = terms(kern, wp, wv);
    Particle pa{}, pb{};
    pb.x[0] = 0.7;
    pa.v[0] = -0.3, pb.v[0] = 0.2;
    pa.m = 1.0, pb.m = 1.5;
    pa.rho = 1.0, pb.rho = 3.0;
    pa.p = 2.0, pb.p = 1.0;
    pa.c = pb.c = 1.0;
    pa.h = pb.h = 1.0;
    pa.e = 2.5, pb.e = 1.0;
    const Rec a = record(t, pa), b = record(t, pb);
    double dea, deb;
    conduction_share<CONTINUITY, HEAT_CONDUCTION>(t, a, b, &dea, &deb);
    const double rhobar = 2.0, dr = 1e-5;
    const double dwdr = (kern.w(0.7 + dr, 1.0) - kern.w(0.7 - dr, 1.0)) / (2.0 * dr);
    const double vsig = wp * std::sqrt(1.0 / rhobar) + wv * 0.5;
    const double expect_a = -pb.m * t.cond_alpha * vsig * (pa.e - pb.e) * (-dwdr) / rhobar;
    EXPECT_NEAR(dea, expect_a, 1e-8 * std::fabs(expect_a)) << "form " << form;
    EXPECT_NEAR(deb, -expect_a * pa.m / pb.m, 1e-8 * std::fabs(expect_a)) << "form " << form;
  }
}

TEST(Conduction, ZeroForEqualEnergiesOrNoSignal)
{
  const CubicSpline kern(3);
  std::mt19937 gen(5);
  for (int trial = 0; trial < 100; trial++) {
    const PairTerms t = terms(kern, 1.0, 1.0);
    Particle pa = random_particle(gen, 1.0), pb = random_particle(gen, 1.0);
    pb.e = pa.e;    // equal u: no conduction, whatever the signal
    double dea, deb;
    conduction_share<CONTINUITY, HEAT_CONDUCTION>(t, record(t, pa), record(t, pb), &dea, &deb);
    EXPECT_EQ(dea, 0.0);
    EXPECT_EQ(deb, 0.0);
    // pressure signal, equal P: a contact in pressure equilibrium is left alone
    const PairTerms tp = terms(kern, 1.0, 0.0);
    pb = random_particle(gen, 1.0);
    pb.p = pa.p;
    conduction_share<CONTINUITY, HEAT_CONDUCTION>(tp, record(tp, pa), record(tp, pb), &dea, &deb);
    EXPECT_EQ(dea, 0.0);
    EXPECT_EQ(deb, 0.0);
    // velocity signal, no relative velocity along r: none either
    const PairTerms tv = terms(kern, 0.0, 1.0);
    for (int k = 0; k < 3; k++) pb.v[k] = pa.v[k];
    conduction_share<CONTINUITY, HEAT_CONDUCTION>(tv, record(tv, pa), record(tv, pb), &dea, &deb);
    EXPECT_EQ(dea, 0.0);
    EXPECT_EQ(deb, 0.0);
  }
}

TEST(Conduction, OffLeavesTheWallHeatingPathUnchanged)
{
  // HEAT = 1 (wall heating only) reads no P and adds nothing for it: the
  // record's P slot does not matter
  const CubicSpline kern(3);
  const PairTerms t = terms(kern, 1.0, 1.0);
  std::mt19937 gen(9);
  for (int trial = 0; trial < 50; trial++) {
    Rec a = record(t, random_particle(gen, 1.0)), b = record(t, random_particle(gen, 1.0));
    const double rsq = distsq(a.w, b.w), hij = 0.5 * (a.w[rec::H] + b.w[rec::H]);
    double c1a[acc::SIZE] = {0.0}, c1b[acc::SIZE] = {0.0}, c2a[acc::SIZE] = {0.0}, c2b[acc::SIZE] = {0.0};
    sph_pair<CONTINUITY, 1, HEAT_WALL, 0>(t, a.w, b.w, rsq, hij, c1a, c1b, nullptr, nullptr);
    a.w[rec::P] = 1e300, b.w[rec::P] = -1e300;
    sph_pair<CONTINUITY, 1, HEAT_WALL, 0>(t, a.w, b.w, rsq, hij, c2a, c2b, nullptr, nullptr);
    for (int k = 0; k < acc::SIZE; k++) {
      EXPECT_EQ(c1a[k], c2a[k]);
      EXPECT_EQ(c1b[k], c2b[k]);
    }
  }
}

TEST(Conduction, ImageSeenFromTheOtherSide)
{
  // the pair loop adds to b the reflection of what b's image gets from a:
  // with conduction (P and e are not reflected) it equals what b gets from
  // a's image, for fixed and moving planes
  const CubicSpline kern(3);
  const PairTerms t = terms(kern, 1.0, 1.0);
  MirrorPlanes mp;
  mp.planes = {Plane::axis_aligned(0, 1, -0.3, 0.4), Plane::axis_aligned(1, -1, 0.2),
               Plane::axis_aligned(2, 1, 0.05)};
  std::mt19937 gen(13);
  for (int P = 1; P < 8; P++)
    for (int trial = 0; trial < 30; trial++) {
      const Rec a = record(t, random_particle(gen, 1.0)), b = record(t, random_particle(gen, 1.0));
      Rec ia = a, ib = b;
      mp.reflect_record<0>(b.w, P, ib.w);
      mp.reflect_record<0>(a.w, P, ia.w);
      double ca[acc::SIZE] = {0.0}, cib[acc::SIZE] = {0.0}, cia[acc::SIZE] = {0.0}, cb[acc::SIZE] = {0.0};
      const double hij = 0.5 * (a.w[rec::H] + b.w[rec::H]);
      sph_pair<CONTINUITY, 1, HEAT_CONDUCTION, 0>(t, a.w, ib.w, distsq(a.w, ib.w), hij, ca, cib, nullptr,
                                                  nullptr);
      sph_pair<CONTINUITY, 1, HEAT_CONDUCTION, 0>(t, ia.w, b.w, distsq(ia.w, b.w), hij, cia, cb, nullptr,
                                                  nullptr);
      double seen[acc::SIZE] = {0.0};
      mp.add_reflected<0>(cib, P, seen);
      for (int k = 0; k < acc::L; k++) EXPECT_NEAR(seen[k], cb[k], 1e-12 * (1.0 + std::fabs(cb[k])));
    }
}
