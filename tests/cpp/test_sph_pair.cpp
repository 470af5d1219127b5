// One SPH pair interaction (physics/sph_pair.h) and its mirror images
// (physics/mirror.h): per pair, the force is antisymmetric, the energy
// rates balance the work of the force, the rates do not depend on a common
// velocity, heat flows from hot to cold, and an image interaction seen from
// the other particle equals the reflected one.
#include "physics/mirror.h"
#include "physics/sph_pair.h"

#include "random_particle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace magi;

namespace {

using magi_test::Particle;

// pressure in tension or compression, deviatoric stress
Particle random_particle(std::mt19937 &gen, double h)
{
  magi_test::Draw w;
  w.s = true;
  return magi_test::random_particle(gen, h, w);
}

struct Records {
  double w[rec::SIZE], as[asr::SIZE];
};

Records records(const PairTerms &t, const Particle &q)
{
  Records r{};
  fill_record<1, 2>(t, r.w, q.x, q.v, q.m, q.rho, q.p, q.c, q.e, q.h, q.divv, q.s, 1.0);
  fill_astress(t, r.as, q.s, q.p, q.rho, q.m, 0.0, q.h, 0.0);
  return r;
}

PairTerms terms(const CubicSpline &k) { return magi_test::test_terms(k, 0.3); }

// every term on: viscosity, heat, strength with the artificial stress
template <int DENS> void interact(const PairTerms &t, const Records &a, const Records &b, double *ca, double *cb)
{
  double rsq = 0.0;
  for (int k = 0; k < 3; k++) rsq += (a.w[rec::X + k] - b.w[rec::X + k]) * (a.w[rec::X + k] - b.w[rec::X + k]);
  const double hij = 0.5 * (a.w[rec::H] + b.w[rec::H]);
  for (int k = 0; k < acc::SIZE; k++) ca[k] = cb[k] = 0.0;
  sph_pair<DENS, 1, 1, 2>(t, a.w, b.w, rsq, hij, ca, cb, a.as, b.as);
}

template <int DENS> void check_balance()
{
  const CubicSpline kern(3);
  const PairTerms t = terms(kern);
  std::mt19937 gen(7 + DENS);
  int approaching = 0;
  for (int trial = 0; trial < 500; trial++) {
    const Particle pa = random_particle(gen, 1.0), pb = random_particle(gen, 1.0);
    const Records a = records(t, pa), b = records(t, pb);
    double ca[acc::SIZE], cb[acc::SIZE];
    interact<DENS>(t, a, b, ca, cb);
    double dvdx = 0.0, power = 0.0, scale = 0.0;
    for (int k = 0; k < 3; k++) {
      // momentum: the force on b is exactly minus the force on a
      EXPECT_EQ(cb[acc::F + k], -ca[acc::F + k]);
      power += ca[acc::F + k] * (pa.v[k] - pb.v[k]);
      scale += std::fabs(ca[acc::F + k] * (pa.v[k] - pb.v[k]));
      dvdx += (pa.v[k] - pb.v[k]) * (pa.x[k] - pb.x[k]);
    }
    approaching += dvdx < 0.0;
    // energy: the work of the pair force goes into the two energies
    const double de = pa.m * ca[acc::DE] + pb.m * cb[acc::DE];
    scale += std::fabs(pa.m * ca[acc::DE]) + std::fabs(pb.m * cb[acc::DE]);
    EXPECT_NEAR(power + de, 0.0, 1e-13 * scale) << "trial " << trial;
  }
  EXPECT_GT(approaching, 100);    // the viscosity was exercised
}

// per-pair balance with h_a != h_b (variable smoothing length, formulation
// R: the kernel at the mean h of the pair, support h_a + h_b), for one
// combination of the terms; ratio: h_b / h_a
template <int DENS, int VISC, int HEAT, int STRENGTH> void check_unequal_h(double ratio)
{
  const CubicSpline kern(3);
  const PairTerms t = terms(kern);
  std::mt19937 gen(11 + DENS + 3 * VISC + 5 * HEAT + 7 * STRENGTH);
  int inside = 0;
  for (int trial = 0; trial < 300; trial++) {
    Particle pa = random_particle(gen, 1.0), pb = random_particle(gen, ratio);
    const Records a = records(t, pa), b = records(t, pb);
    double rsq = 0.0;
    for (int k = 0; k < 3; k++) rsq += (pa.x[k] - pb.x[k]) * (pa.x[k] - pb.x[k]);
    const double hij = 0.5 * (pa.h + pb.h);
    if (rsq >= 4.0 * hij * hij) continue;
    inside++;
    double ca[acc::SIZE] = {0.0}, cb[acc::SIZE] = {0.0};
    sph_pair<DENS, VISC, HEAT, STRENGTH>(t, a.w, b.w, rsq, hij, ca, cb, a.as, b.as);
    double power = 0.0, scale = 0.0;
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(cb[acc::F + k], -ca[acc::F + k]);
      power += ca[acc::F + k] * (pa.v[k] - pb.v[k]);
      scale += std::fabs(ca[acc::F + k] * (pa.v[k] - pb.v[k]));
    }
    const double de = pa.m * ca[acc::DE] + pb.m * cb[acc::DE];
    scale += std::fabs(pa.m * ca[acc::DE]) + std::fabs(pb.m * cb[acc::DE]);
    EXPECT_NEAR(power + de, 0.0, 1e-13 * scale) << "trial " << trial << " ratio " << ratio;
    // something was computed: the pair is within the support
    EXPECT_GT(scale, 0.0);
  }
  EXPECT_GT(inside, 100);
}

template <int DENS, int VISC, int HEAT> void check_unequal_h_strength(double ratio)
{
  check_unequal_h<DENS, VISC, HEAT, 0>(ratio);
  check_unequal_h<DENS, VISC, HEAT, 1>(ratio);
  check_unequal_h<DENS, VISC, HEAT, 2>(ratio);
}

template <int DENS> void check_unequal_h_all(double ratio)
{
  check_unequal_h_strength<DENS, 0, 0>(ratio);
  check_unequal_h_strength<DENS, 0, 1>(ratio);
  check_unequal_h_strength<DENS, 1, 0>(ratio);
  check_unequal_h_strength<DENS, 1, 1>(ratio);
}

}    // namespace

TEST(SphPair, BalanceWithUnequalSmoothingLengths)
{
  for (double ratio : {1.7, 4.0}) {
    check_unequal_h_all<CONTINUITY>(ratio);
    check_unequal_h_all<CONTINUITY_VOLUME>(ratio);
  }
}

// Artificial stress with variable h: dp = h/eta, so W(dp, h) h^d (hence
// W(r, h)/W(dp, h) at r/h fixed) is the same at every compression; the
// fixed-h spacing (m/rho0)^(1/d) does not move with h.
TEST(SphPair, ArtificialStressSpacingFollowsVariableH)
{
  for (int d : {1, 2, 3}) {
    const CubicSpline kern(d);
    PairTerms t = terms(kern);
    t.astress_dp_h = 1;
    const double s[6] = {0.1, -0.2, 0.05, 0.0, 0.0, 0.0}, eta = 1.3, m = 1.0;
    double ref = 0.0;
    for (double h : {1.3, 0.9, 0.4}) {
      double as[asr::SIZE];
      fill_astress(t, as, s, 0.0, 1.0, m, 1.0, h, eta);
      EXPECT_DOUBLE_EQ(as[asr::DP], h / eta);
      const double scaled = std::pow(h, d) / as[asr::IWDP];
      if (ref == 0.0) ref = scaled;
      EXPECT_NEAR(scaled, ref, 1e-14 * ref) << "d " << d << " h " << h;
    }
    // fixed h: (m/rho0)^(1/d), whatever h and eta
    t.astress_dp_h = 0;
    double as[asr::SIZE];
    fill_astress(t, as, s, 0.0, 1.0, 8.0, 1.0, 0.4, eta);
    EXPECT_DOUBLE_EQ(as[asr::DP], d == 3 ? 2.0 : d == 2 ? std::sqrt(8.0) : 8.0);
  }
}

TEST(SphPair, MomentumAndEnergyBalanceEq24)
{
  check_balance<CONTINUITY>();
}

TEST(SphPair, MomentumAndEnergyBalanceEq19)
{
  check_balance<CONTINUITY_VOLUME>();
}

TEST(SphPair, RatesIndependentOfCommonVelocity)
{
  const CubicSpline kern(3);
  const PairTerms t = terms(kern);
  std::mt19937 gen(3);
  for (int trial = 0; trial < 100; trial++) {
    Particle pa = random_particle(gen, 1.0), pb = random_particle(gen, 1.0);
    double c0a[acc::SIZE], c0b[acc::SIZE], c1a[acc::SIZE], c1b[acc::SIZE];
    interact<CONTINUITY>(t, records(t, pa), records(t, pb), c0a, c0b);
    for (int k = 0; k < 3; k++) {
      pa.v[k] += 10.0 * (k + 1);
      pb.v[k] += 10.0 * (k + 1);
    }
    interact<CONTINUITY>(t, records(t, pa), records(t, pb), c1a, c1b);
    for (int k = 0; k < acc::L + 9; k++) {
      EXPECT_NEAR(c1a[k], c0a[k], 1e-11 * (1.0 + std::fabs(c0a[k])));
      EXPECT_NEAR(c1b[k], c0b[k], 1e-11 * (1.0 + std::fabs(c0b[k])));
    }
  }
}

TEST(SphPair, HeatFlowsFromHotToCold)
{
  const CubicSpline kern(2);
  PairTerms t = terms(kern);
  Particle pa{}, pb{};
  pa.x[0] = 0.0, pb.x[0] = 0.7;
  pa.m = pb.m = 1.0;
  pa.rho = pb.rho = 1.0;
  pa.c = pb.c = 1.0;
  pa.h = pb.h = 1.0;
  pa.e = 2.0, pb.e = 1.0;    // at rest, no pressure, no stress: only heat
  const Records a = records(t, pa), b = records(t, pb);
  double ca[acc::SIZE] = {0.0}, cb[acc::SIZE] = {0.0};
  sph_pair<CONTINUITY, 1, 1, 0>(t, a.w, b.w, 0.49, 1.0, ca, cb, nullptr, nullptr);
  EXPECT_LT(ca[acc::DE], 0.0);
  EXPECT_GT(cb[acc::DE], 0.0);
  EXPECT_DOUBLE_EQ(pa.m * ca[acc::DE] + pb.m * cb[acc::DE], 0.0);
  for (int k = 0; k < 3; k++) EXPECT_EQ(ca[acc::F + k], 0.0);
  // without wall heating nothing changes
  double da[acc::SIZE] = {0.0}, db[acc::SIZE] = {0.0};
  sph_pair<CONTINUITY, 1, 0, 0>(t, a.w, b.w, 0.49, 1.0, da, db, nullptr, nullptr);
  EXPECT_EQ(da[acc::DE], 0.0);
}

TEST(SphPair, CompressionHeatsAndRaisesDensity)
{
  // two particles approaching: density rises, a gas under pressure is
  // pushed apart and heated
  const CubicSpline kern(3);
  const PairTerms t = terms(kern);
  Particle pa{}, pb{};
  pa.x[0] = 0.0, pb.x[0] = 1.0;
  pa.v[0] = 1.0, pb.v[0] = -1.0;
  pa.m = pb.m = pa.rho = pb.rho = pa.c = pb.c = pa.h = pb.h = 1.0;
  pa.p = pb.p = 1.0;
  const Records a = records(t, pa), b = records(t, pb);
  double ca[acc::SIZE] = {0.0}, cb[acc::SIZE] = {0.0};
  sph_pair<CONTINUITY, 1, 0, 0>(t, a.w, b.w, 1.0, 1.0, ca, cb, nullptr, nullptr);
  EXPECT_GT(ca[acc::DRHO], 0.0);
  EXPECT_DOUBLE_EQ(ca[acc::DRHO], cb[acc::DRHO]);
  EXPECT_LT(ca[acc::F], 0.0);    // a is pushed back, away from b
  EXPECT_GT(ca[acc::DE], 0.0);
  EXPECT_DOUBLE_EQ(ca[acc::DE], cb[acc::DE]);
}

TEST(Mirror, ImageInteractionSeenFromTheOtherSide)
{
  // the pair loop adds to b the reflection of what b's image gets from a;
  // that must equal what b gets from a's image directly
  const CubicSpline kern(3);
  const PairTerms t = terms(kern);
  MirrorPlanes mp;
  mp.planes = {Plane::axis_aligned(0, 1, -0.3), Plane::axis_aligned(1, -1, 0.2), Plane::axis_aligned(2, 1, 0.05)};
  std::mt19937 gen(11);
  for (int P = 1; P < 8; P++)
    for (int trial = 0; trial < 50; trial++) {
      const Records a = records(t, random_particle(gen, 1.0)), b = records(t, random_particle(gen, 1.0));
      Records ib = b, ia = a;
      mp.reflect_record<2>(b.w, P, ib.w);
      mp.reflect_astress(b.as, P, ib.as);
      mp.reflect_record<2>(a.w, P, ia.w);
      mp.reflect_astress(a.as, P, ia.as);
      double ca[acc::SIZE], cib[acc::SIZE], cia[acc::SIZE], cb[acc::SIZE];
      interact<CONTINUITY>(t, a, ib, ca, cib);
      double seen[acc::SIZE] = {0.0};
      mp.add_reflected<2>(cib, P, seen);
      interact<CONTINUITY>(t, ia, b, cia, cb);
      for (int k = 0; k < acc::L + 9; k++) EXPECT_NEAR(seen[k], cb[k], 1e-12 * (1.0 + std::fabs(cb[k])));
      // and a feels b's image as a's image feels b, reflected
      double back[acc::SIZE] = {0.0};
      mp.add_reflected<2>(cia, P, back);
      for (int k = 0; k < acc::L + 9; k++) EXPECT_NEAR(back[k], ca[k], 1e-12 * (1.0 + std::fabs(ca[k])));
    }
}

TEST(Mirror, MaskDistanceAndMovingPlanes)
{
  MirrorPlanes mp;
  mp.planes = {Plane::axis_aligned(0, 1, 0.0), Plane::axis_aligned(2, -1, 5.0)};
  const double x[3] = {0.5, 9.0, 4.0};
  EXPECT_EQ(mp.mask(x, 0.6), 1);
  EXPECT_EQ(mp.mask(x, 1.1), 3);
  EXPECT_EQ(mp.mask(x, 0.4), 0);
  // the image of x in both planes is (-0.5, 9, 6): distance 2 from x... in z
  // and 1 in x
  EXPECT_DOUBLE_EQ(mp.image_distsq(x, x, 3), 1.0 + 4.0);
  const double v[3] = {0.0, 1.0, -2.0};
  EXPECT_EQ(mp.moving(v), 2);
  // M S M: xy and xz change sign for a plane normal to x
  double s[6] = {1, 2, 3, 4, 5, 6};
  mp.planes[0].reflect_symmetric(s);
  EXPECT_EQ(s[3], -4);
  EXPECT_EQ(s[4], -5);
  EXPECT_EQ(s[5], 6);
}

// ------------------------------------------------ planes of any orientation

namespace {

// the rows of a rotation: the normals of three mutually orthogonal planes
void rotation(double q[3][3])
{
  const double a = 0.5, b = -0.3, c = 1.1;    // z-y-x angles
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c),
               sc = std::sin(c);
  const double m[3][3] = {{ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc},
                          {sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc},
                          {-sb, cb * sc, cb * cc}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) q[i][j] = m[j][i];
}

// three orthogonal planes through (0.1, -0.2, 0.05) with normals the rows of q,
// moving at w
MirrorPlanes general_planes(const double q[3][3], const double *w)
{
  const double p[3] = {0.1, -0.2, 0.05};
  MirrorPlanes mp;
  for (int k = 0; k < 3; k++) mp.planes.push_back(Plane::through(p, q[k], w[k]));
  return mp;
}

// u -> Q u for the vectors of a particle, S -> Q S Q^T
Particle rotated(const Particle &a, const double q[3][3])
{
  // Q maps the axis frame to the plane frame: column k of Q^T... the rows of
  // q are the plane normals, so a vector u of the axis frame is sum u_k q[k]
  Particle r = a;
  for (int i = 0; i < 3; i++) {
    r.x[i] = r.v[i] = 0.0;
    for (int k = 0; k < 3; k++) {
      r.x[i] += q[k][i] * a.x[k];
      r.v[i] += q[k][i] * a.v[k];
    }
  }
  const double s[3][3] = {{a.s[0], a.s[3], a.s[4]}, {a.s[3], a.s[1], a.s[5]}, {a.s[4], a.s[5], a.s[2]}};
  double t[3][3] = {};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++) t[i][j] += q[k][i] * s[k][l] * q[l][j];
  r.s[0] = t[0][0], r.s[1] = t[1][1], r.s[2] = t[2][2], r.s[3] = t[0][1], r.s[4] = t[0][2], r.s[5] = t[1][2];
  return r;
}

// the image of b in P seen by a: the contributions to a, to the image and,
// reflected back, to b
void image_interaction(const PairTerms &t, const MirrorPlanes &mp, const Records &a, const Records &b, int P,
                       double *ca, double *cimg, double *cb)
{
  Records ib = b;
  mp.reflect_record<2>(b.w, P, ib.w);
  mp.reflect_astress(b.as, P, ib.as);
  interact<CONTINUITY>(t, a, ib, ca, cimg);
  for (int k = 0; k < acc::SIZE; k++) cb[k] = 0.0;
  mp.add_reflected<2>(cimg, P, cb);
}

}    // namespace

TEST(Mirror, GeneralMovingPlanesSeenFromTheOtherSide)
{
  const CubicSpline kern(3);
  const PairTerms t = terms(kern);
  double q[3][3];
  rotation(q);
  const double w[3] = {0.3, 0.0, -0.7};
  const MirrorPlanes mp = general_planes(q, w);
  for (int k = 0; k < 3; k++) EXPECT_EQ(mp.planes[k].axis, -1);
  std::mt19937 gen(13);
  for (int P = 1; P < 8; P++)
    for (int trial = 0; trial < 50; trial++) {
      const Records a = records(t, random_particle(gen, 1.0)), b = records(t, random_particle(gen, 1.0));
      double ca[acc::SIZE], cib[acc::SIZE], seen[acc::SIZE], cia[acc::SIZE], cb[acc::SIZE], back[acc::SIZE];
      image_interaction(t, mp, a, b, P, ca, cib, seen);
      image_interaction(t, mp, b, a, P, cb, cia, back);
      for (int k = 0; k < acc::L + 9; k++) {
        EXPECT_NEAR(seen[k], cb[k], 1e-12 * (1.0 + std::fabs(cb[k])));
        EXPECT_NEAR(back[k], ca[k], 1e-12 * (1.0 + std::fabs(ca[k])));
      }
    }
}

TEST(Mirror, RotatedPlanesGiveTheRotatedInteraction)
{
  // the image interaction with planes of normals q[k] equals the one with
  // the axis planes through the same point, rotated
  const CubicSpline kern(3);
  const PairTerms t = terms(kern);
  double q[3][3];
  rotation(q);
  const double w[3] = {0.3, -0.2, 0.5};
  const MirrorPlanes gen_planes = general_planes(q, w);
  // in the axis frame the point p has coordinates q p
  const double p[3] = {0.1, -0.2, 0.05};
  MirrorPlanes axis_planes;
  for (int k = 0; k < 3; k++)
    axis_planes.planes.push_back(Plane::axis_aligned(k, 1, q[k][0] * p[0] + q[k][1] * p[1] + q[k][2] * p[2], w[k]));
  std::mt19937 gen(17);
  for (int P = 1; P < 8; P++)
    for (int trial = 0; trial < 30; trial++) {
      const Particle pa = random_particle(gen, 1.0), pb = random_particle(gen, 1.0);
      double ca[acc::SIZE], ci[acc::SIZE], cb[acc::SIZE], ra[acc::SIZE], ri[acc::SIZE], rb[acc::SIZE];
      image_interaction(t, axis_planes, records(t, pa), records(t, pb), P, ca, ci, cb);
      image_interaction(t, gen_planes, records(t, rotated(pa, q)), records(t, rotated(pb, q)), P, ra, ri, rb);
      for (const auto &pr : {std::make_pair(ca, ra), std::make_pair(cb, rb)}) {
        const double *c = pr.first, *r = pr.second;
        EXPECT_NEAR(r[acc::DRHO], c[acc::DRHO], 1e-12 * (1.0 + std::fabs(c[acc::DRHO])));
        EXPECT_NEAR(r[acc::DE], c[acc::DE], 1e-12 * (1.0 + std::fabs(c[acc::DE])));
        for (int i = 0; i < 3; i++) {
          double f = 0.0;
          for (int k = 0; k < 3; k++) f += q[k][i] * c[acc::F + k];
          EXPECT_NEAR(r[acc::F + i], f, 1e-12 * (1.0 + std::fabs(f)));
          for (int j = 0; j < 3; j++) {
            double l = 0.0;
            for (int k = 0; k < 3; k++)
              for (int m = 0; m < 3; m++) l += q[k][i] * c[acc::L + 3 * k + m] * q[m][j];
            EXPECT_NEAR(r[acc::L + 3 * i + j], l, 1e-12 * (1.0 + std::fabs(l)));
          }
        }
      }
    }
}

TEST(Mirror, MovingPlaneWorkIsItsSpeedTimesTheNormalForce)
{
  // the power that an image interaction leaves in the two real particles,
  // F.v + m de, is sum_k w_k n_k.F_k (MirrorPlanes::tally): what fix
  // magi/mirror integrates as the work of the moving planes
  const CubicSpline kern(3);
  const PairTerms t = terms(kern);
  double q[3][3];
  rotation(q);
  const double w[3] = {0.3, -0.4, 0.7};
  const MirrorPlanes mp = general_planes(q, w);
  std::mt19937 gen(19);
  for (int P = 1; P < 8; P++)
    for (int trial = 0; trial < 50; trial++) {
      const Particle pa = random_particle(gen, 1.0), pb = random_particle(gen, 1.0);
      const Records a = records(t, pa), b = records(t, pb);
      double ca[acc::SIZE], cimg[acc::SIZE], cb[acc::SIZE];
      image_interaction(t, mp, a, b, P, ca, cimg, cb);
      double fn[3] = {0.0, 0.0, 0.0};
      mp.tally(P, ca + acc::F, cimg + acc::F, fn);
      double power = pa.m * ca[acc::DE] + pb.m * cb[acc::DE], scale = std::fabs(power), wall = 0.0;
      for (int k = 0; k < 3; k++) {
        power += ca[acc::F + k] * pa.v[k] + cb[acc::F + k] * pb.v[k];
        scale += std::fabs(ca[acc::F + k] * pa.v[k]) + std::fabs(cb[acc::F + k] * pb.v[k]);
        wall += w[k] * fn[k];
      }
      EXPECT_NEAR(power, wall, 1e-12 * scale) << "P " << P << " trial " << trial;
      // a particle and its own image: a keeps its half (the image's is discarded)
      double sa[acc::SIZE], simg[acc::SIZE], unused[acc::SIZE];
      image_interaction(t, mp, a, a, P, sa, simg, unused);
      double sn[3] = {0.0, 0.0, 0.0};
      mp.tally(P, sa + acc::F, nullptr, sn);
      double spower = pa.m * sa[acc::DE], sscale = std::fabs(spower), swall = 0.0;
      for (int k = 0; k < 3; k++) {
        spower += sa[acc::F + k] * pa.v[k];
        sscale += std::fabs(sa[acc::F + k] * pa.v[k]);
        swall += w[k] * sn[k];
      }
      EXPECT_NEAR(spower, swall, 1e-12 * sscale) << "self, P " << P << " trial " << trial;
    }
}

TEST(Mirror, PlaneReflectionsAndPacking)
{
  const double p[3] = {1.0, 2.0, 3.0}, nn[3] = {1.0, 1.0, 0.0};
  const Plane pl = Plane::through(p, nn, 0.5);
  EXPECT_EQ(pl.axis, -1);
  EXPECT_DOUBLE_EQ(pl.n[0], std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(pl.distance(p), 0.0);
  double x[3] = {2.0, 2.0, 7.0};
  const double dist = pl.distance(x);
  EXPECT_NEAR(dist, std::sqrt(0.5), 1e-15);
  pl.reflect_point(x);
  EXPECT_NEAR(pl.distance(x), -dist, 1e-15);
  EXPECT_EQ(x[2], 7.0);
  pl.reflect_point(x);
  EXPECT_NEAR(x[0], 2.0, 1e-15);
  EXPECT_NEAR(x[1], 2.0, 1e-15);
  // the normal velocity is reflected about the plane's: 1.5 -> 2 w - 1.5
  double v[3] = {1.5 * std::sqrt(0.5), 1.5 * std::sqrt(0.5), 0.25};
  pl.reflect_velocity(v);
  EXPECT_NEAR(pl.dot_n(v), 2.0 * 0.5 - 1.5, 1e-15);
  EXPECT_EQ(v[2], 0.25);
  // an axis-aligned normal gives the exact axis-aligned plane
  const double ny[3] = {0.0, -2.0, 0.0};
  const Plane ay = Plane::through(p, ny);
  EXPECT_EQ(ay.axis, 1);
  EXPECT_EQ(ay.side, -1);
  EXPECT_EQ(ay.coord, 2.0);
  EXPECT_EQ(ay.d, -2.0);
  // packed and unpacked: the same plane
  double buf[Plane::PACKED];
  pl.pack(buf);
  const Plane back = Plane::unpack(buf);
  EXPECT_EQ(back.axis, pl.axis);
  EXPECT_EQ(back.d, pl.d);
  EXPECT_EQ(back.w, pl.w);
  for (int a = 0; a < 3; a++) EXPECT_EQ(back.n[a], pl.n[a]);
}
