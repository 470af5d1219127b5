// The pairwise Riemann solver of viscosity riemann (physics/riemann.h) and
// its pair terms (physics/sph_pair.h, VISC_RIEMANN): the solution against
// exact cases, the floor, the limiter, and per pair the antisymmetry of the
// force and the energy balance.
#include "physics/mirror.h"
#include "physics/riemann.h"
#include "physics/sph_pair.h"

#include "random_particle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace magi;

namespace {

// equal states: no wave, P* = P and U* = u, whatever the impedances
TEST(RiemannSolver, EqualStates)
{
  for (double s : {0.0, 1.0, 1.4}) {
    const RiemannStar st = riemann_acoustic(2.0, 1.3, 0.7, 0.25, 2.0, 1.3, 0.7, 0.25, s);
    EXPECT_NEAR(st.p, 0.7, 1e-15);
    EXPECT_NEAR(st.u, 0.25, 1e-15);
  }
}

// a symmetric collision at +-w: U* = 0, P* = P + rho c du/2 acoustically
// (s = 0), P + rho (c + s w) w with the two-shock impedance
TEST(RiemannSolver, SymmetricCollision)
{
  const double rho = 1.5, c = 0.8, p = 0.4, w = 0.3;
  RiemannStar st = riemann_acoustic(rho, c, p, w, rho, c, p, -w, 0.0);
  EXPECT_NEAR(st.u, 0.0, 1e-15);
  EXPECT_NEAR(st.p, p + rho * c * (2.0 * w) / 2.0, 1e-14);
  st = riemann_acoustic(rho, c, p, w, rho, c, p, -w, 1.2);
  EXPECT_NEAR(st.p, p + rho * (c + 1.2 * w) * w, 1e-14);
  // the cold gas of Noh's problem (c = 0, P = 0) against its mirror image:
  // the strong shock's post-shock pressure rho (gamma+1)/2 w^2 with s = (gamma+1)/2
  const double g = 5.0 / 3.0;
  st = riemann_acoustic(1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, -1.0, 0.5 * (g + 1.0));
  EXPECT_NEAR(st.p, 0.5 * (g + 1.0), 1e-14);
  EXPECT_NEAR(st.u, 0.0, 1e-15);
}

// a pressure jump at rest: the acoustic solution of the linear waves,
// U* = (P_L - P_R)/(Z_L + Z_R), P* = (Z_R P_L + Z_L P_R)/(Z_L + Z_R)
TEST(RiemannSolver, PressureJumpAtRest)
{
  const double zl = 1.0 * 1.2, zr = 0.125 * 1.06;
  const RiemannStar st = riemann_acoustic(1.0, 1.2, 1.0, 0.0, 0.125, 1.06, 0.1, 0.0, 1.2);
  EXPECT_NEAR(st.u, (1.0 - 0.1) / (zl + zr), 1e-14);
  EXPECT_NEAR(st.p, (zr * 1.0 + zl * 0.1) / (zl + zr), 1e-14);
  EXPECT_GT(st.p, 0.1);
  EXPECT_LT(st.p, 1.0);
}

// floors: an expansion into vacuum leaves P* = 0 in a gas (the acoustic
// formula would give tension); a state in tension keeps at most its own;
// a cold gas in uniform motion (Z_L + Z_R = 0) gets the mean state
TEST(RiemannSolver, ExpansionFloors)
{
  RiemannStar st = riemann_acoustic(1.0, 1.0, 0.2, -2.0, 1.0, 1.0, 0.2, 2.0, 1.0);
  EXPECT_EQ(st.p, 0.0);
  st = riemann_acoustic(1.0, 1.0, -0.3, -2.0, 1.0, 1.0, -0.1, 2.0, 1.0);
  EXPECT_EQ(st.p, -0.3);
  st = riemann_acoustic(1.0, 0.0, 0.0, -1.0, 1.0, 0.0, 0.0, -1.0, 1.3);
  EXPECT_EQ(st.p, 0.0);
  EXPECT_EQ(st.u, -1.0);
  // no floor in a mild expansion
  st = riemann_acoustic(1.0, 1.0, 1.0, -0.1, 1.0, 1.0, 1.0, 0.1, 1.0);
  EXPECT_NEAR(st.p, 1.0 - 0.1, 1e-14);
}

// the limiter: first order (0) where the particle's slope and the pair's
// difference disagree (an extremum) or the slope is 0; the exact linear
// change for a linear field; never more than the pair's difference
TEST(RiemannLimiter, Extrema)
{
  for (int lim : {LIMITER_MINMOD, LIMITER_VANLEER}) {
    EXPECT_EQ(limit_slope(lim, -0.5, 1.0), 0.0);
    EXPECT_EQ(limit_slope(lim, 0.5, -1.0), 0.0);
    EXPECT_EQ(limit_slope(lim, 0.0, 1.0), 0.0);
    EXPECT_DOUBLE_EQ(limit_slope(lim, 0.7, 0.7), 0.7);
    EXPECT_DOUBLE_EQ(limit_slope(lim, -0.7, -0.7), -0.7);
    EXPECT_DOUBLE_EQ(limit_slope(lim, 5.0, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(limit_slope(lim, -5.0, -1.0), -1.0);
  }
  EXPECT_EQ(limit_slope(LIMITER_OFF, 0.7, 0.7), 0.0);
  EXPECT_DOUBLE_EQ(limit_slope(LIMITER_MINMOD, 0.5, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(limit_slope(LIMITER_VANLEER, 0.5, 1.0), 2.0 * 0.5 / 1.5);
}

// the reconstruction: a linear pressure and velocity field (gradients
// equal to the pair's differences over r) gives equal midpoint states, the
// field's values there; at an extremum (the particles' gradients against
// the pair's difference) it is the first-order problem
TEST(RiemannLimiter, MidpointReconstruction)
{
  RiemannTerms t;
  t.shock = 1.0;
  const double n[3] = {1.0, 0.0, 0.0}, r = 0.5;
  const double va[3] = {0.2, 0.0, 0.0}, vb[3] = {0.1, 0.0, 0.0};
  // dv/dx = -0.2, dP/dx = 0.4 for both
  const double d[6] = {-0.2, 0, 0, 0, 0, 0}, gp[3] = {0.4, 0, 0};
  for (int lim : {LIMITER_MINMOD, LIMITER_VANLEER}) {
    t.limiter = lim;
    const RiemannStar st = riemann_pair(t, n, r, 1.0, 1.0, 1.0, va, d, gp, 1.0, 1.0, 1.2, vb, d, gp);
    EXPECT_NEAR(st.p, 1.1, 1e-14);
    EXPECT_NEAR(st.u, 0.15, 1e-14);
  }
  // extremum: both particles' gradients point against the pair's differences
  const double dx[6] = {0.2, 0, 0, 0, 0, 0}, gpx[3] = {-0.4, 0, 0};
  t.limiter = LIMITER_VANLEER;
  const RiemannStar st = riemann_pair(t, n, r, 1.0, 1.0, 1.0, va, dx, gpx, 1.0, 1.0, 1.2, vb, dx, gpx);
  const RiemannStar first = riemann_acoustic(1.0, 1.0, 1.0, 0.2, 1.0, 1.0, 1.2, 0.1, 1.0);
  EXPECT_EQ(st.p, first.p);
  EXPECT_EQ(st.u, first.u);
}

using magi_test::Particle;

// positive pressures, exactly h, the gradients the reconstruction reads
Particle random_particle(std::mt19937 &gen, double h)
{
  magi_test::Draw w;
  w.p0 = 1.0;
  w.pa = 0.8;
  w.vary_h = false;
  w.divv = false;
  w.gradients = true;
  return magi_test::random_particle(gen, h, w);
}

void record(const PairTerms &t, const Particle &q, double *w)
{
  for (int k = 0; k < rec::SIZE; k++) w[k] = 0.0;
  fill_record<HEAT_CONDUCTION, 0>(t, w, q.x, q.v, q.m, q.rho, q.p, q.c, q.e, q.h, 0.0, nullptr, 1.0);
  for (int k = 0; k < 6; k++) w[rec::DSYM + k] = q.d[k];
  for (int k = 0; k < 3; k++) w[rec::GP + k] = q.gp[k];
}

PairTerms terms(const Kernel &k, int limiter)
{
  PairTerms t;
  t.kernel = &k;
  t.alpha = t.beta = t.eps_visc = 0.0;
  t.g1 = t.g2 = t.eps_heat = 0.0;
  t.astress_eps = 0.0;
  t.astress_n = 4;
  t.cond_alpha = 1.0;
  t.riemann.limiter = limiter;
  t.riemann.shock = 1.2;
  return t;
}

template <int DENS, int HEAT>
void pair(const PairTerms &t, const double *a, const double *b, double *ca, double *cb)
{
  const double dx[3] = {a[rec::X] - b[rec::X], a[rec::X + 1] - b[rec::X + 1], a[rec::X + 2] - b[rec::X + 2]};
  const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
  for (int k = 0; k < acc::SIZE; k++) ca[k] = cb[k] = 0.0;
  sph_pair<DENS, VISC_RIEMANN, HEAT, 0>(t, a, b, rsq, 0.5 * (a[rec::H] + b[rec::H]), ca, cb, nullptr, nullptr);
}

// the pair's accumulations conserve momentum (f_b = -f_a exactly) and
// energy (m_a de_a + m_b de_b + f_a . (v_a - v_b) = 0 to round-off)
void expect_conserving(const Particle &pa, const Particle &pb, const double *ca, const double *cb)
{
  double scale = 0.0, work = 0.0;
  for (int k = 0; k < 3; k++) {
    EXPECT_EQ(ca[acc::F + k], -cb[acc::F + k]);
    work += ca[acc::F + k] * (pa.v[k] - pb.v[k]);
    scale += std::fabs(ca[acc::F + k] * (pa.v[k] - pb.v[k]));
  }
  const double balance = pa.m * ca[acc::DE] + pb.m * cb[acc::DE] + work;
  scale += std::fabs(pa.m * ca[acc::DE]) + std::fabs(pb.m * cb[acc::DE]);
  EXPECT_LE(std::fabs(balance), 1e-13 * (scale + 1e-300));
}

// per pair: f_b = -f_a along r_ab, and m_a de_a + m_b de_b + f_a . (v_a - v_b) = 0
// to round-off, for every limiter, the three density forms, with conduction
TEST(RiemannPair, AntisymmetryAndEnergy)
{
  std::mt19937 gen(7);
  const Kernel kern(KernelType::CUBIC, 3);
  for (int lim : {LIMITER_OFF, LIMITER_MINMOD, LIMITER_VANLEER})
    for (int trial = 0; trial < 200; trial++) {
      const PairTerms t = terms(kern, lim);
      const Particle pa = random_particle(gen, 1.0), pb = random_particle(gen, 1.0);
      double a[rec::SIZE], b[rec::SIZE], ca[acc::SIZE], cb[acc::SIZE];
      record(t, pa, a);
      record(t, pb, b);
      for (int dens : {CONTINUITY, CONTINUITY_VOLUME, SUMMATION}) {
        if (dens == CONTINUITY)
          pair<CONTINUITY, HEAT_CONDUCTION>(t, a, b, ca, cb);
        else if (dens == CONTINUITY_VOLUME)
          pair<CONTINUITY_VOLUME, HEAT_CONDUCTION>(t, a, b, ca, cb);
        else
          pair<SUMMATION, 0>(t, a, b, ca, cb);
        expect_conserving(pa, pb, ca, cb);
        // the force is along r_ab (central): no torque
        const double dx[3] = {pa.x[0] - pb.x[0], pa.x[1] - pb.x[1], pa.x[2] - pb.x[2]};
        const double cr[3] = {dx[1] * ca[acc::F + 2] - dx[2] * ca[acc::F + 1],
                              dx[2] * ca[acc::F] - dx[0] * ca[acc::F + 2],
                              dx[0] * ca[acc::F + 1] - dx[1] * ca[acc::F]};
        const double fmag = std::sqrt(ca[acc::F] * ca[acc::F] + ca[acc::F + 1] * ca[acc::F + 1] +
                                      ca[acc::F + 2] * ca[acc::F + 2]);
        const double r = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
        for (double c : cr) EXPECT_LE(std::fabs(c), 1e-12 * fmag * r + 1e-300);
      }
    }
}

// the swapped pair (b, a) gives the same terms, swapped: the solver does
// not depend on which particle is on the left
TEST(RiemannPair, SwapSymmetry)
{
  std::mt19937 gen(11);
  const Kernel kern(KernelType::WENDLAND_C2, 3);
  const PairTerms t = terms(kern, LIMITER_VANLEER);
  for (int trial = 0; trial < 100; trial++) {
    const Particle pa = random_particle(gen, 1.0), pb = random_particle(gen, 1.0);
    double a[rec::SIZE], b[rec::SIZE], ca[acc::SIZE], cb[acc::SIZE], ca2[acc::SIZE], cb2[acc::SIZE];
    record(t, pa, a);
    record(t, pb, b);
    pair<SUMMATION, 0>(t, a, b, ca, cb);
    pair<SUMMATION, 0>(t, b, a, cb2, ca2);
    for (int k = 0; k < 5; k++) {
      const double tol = 1e-13 * (std::fabs(ca[k]) + std::fabs(cb[k]) + 1e-12);
      EXPECT_NEAR(ca[k], ca2[k], tol);
      EXPECT_NEAR(cb[k], cb2[k], tol);
    }
  }
}

// two particles at rest with equal pressure: P* = P, the force the
// standard SPH form's 2 P/(rho_a rho_b) and no heating
TEST(RiemannPair, EqualPressureAtRest)
{
  const Kernel kern(KernelType::CUBIC, 3);
  const PairTerms t = terms(kern, LIMITER_VANLEER);
  Particle pa{}, pb{};
  pa.x[0] = 0.3;
  pa.m = pb.m = 1.0;
  pa.rho = 1.0, pb.rho = 2.0;
  pa.p = pb.p = 0.5;
  pa.c = pb.c = 1.0;
  pa.h = pb.h = 1.0;
  double a[rec::SIZE], b[rec::SIZE], ca[acc::SIZE], cb[acc::SIZE];
  record(t, pa, a);
  record(t, pb, b);
  pair<SUMMATION, 0>(t, a, b, ca, cb);
  const double fw = kern.grad_over_r(0.3, 1.0);
  EXPECT_NEAR(ca[acc::F], -2.0 * 0.5 / 2.0 * fw * 0.3, 1e-14);
  EXPECT_EQ(ca[acc::DE], 0.0);
  EXPECT_EQ(cb[acc::DE], 0.0);
}

// density continuity/volume (eq. 19's energy form, physics/riemann.h): a
// linear pressure and velocity field on two particles of different
// densities and pressures, the gradients the field's. With a limiter the
// midpoint states are equal (P* and v* the midpoint's, the means), and
// force, density rate and energy rates are eq. 19's standard terms to
// round-off: de_a = (P_a/rho_a^2) drho_a, no heating. Eq. 24's force and
// the contact's own energy split (the continuity form's) are not.
TEST(RiemannPair, LinearFieldIsEq19)
{
  std::mt19937 gen(43);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Kernel kern(KernelType::CUBIC, 3);
  int checked = 0;
  double split_gap = 0.0, eq24_gap = 0.0;
  for (int lim : {LIMITER_MINMOD, LIMITER_VANLEER})
    for (int trial = 0; trial < 100; trial++) {
      const PairTerms t = terms(kern, lim);
      Particle pa = random_particle(gen, 1.0), pb = random_particle(gen, 1.0);
      for (int k = 0; k < 3; k++) pb.x[k] = pa.x[k] + 0.7 * u(gen);
      const double dx[3] = {pb.x[0] - pa.x[0], pb.x[1] - pa.x[1], pb.x[2] - pa.x[2]};
      const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      if (rsq >= 4.0) continue;
      double L[9];
      for (double &k : L) k = u(gen);
      for (int i = 0; i < 3; i++) pb.v[i] = pa.v[i] + L[3 * i] * dx[0] + L[3 * i + 1] * dx[1] + L[3 * i + 2] * dx[2];
      const double d[6] = {L[0], L[4], L[8], 0.5 * (L[1] + L[3]), 0.5 * (L[2] + L[6]), 0.5 * (L[5] + L[7])};
      for (int k = 0; k < 6; k++) pa.d[k] = pb.d[k] = d[k];
      // grad P along the pair: r n . grad P = P_b - P_a
      for (int k = 0; k < 3; k++) pa.gp[k] = pb.gp[k] = (pb.p - pa.p) * dx[k] / rsq;
      double a[rec::SIZE], b[rec::SIZE], ca[acc::SIZE], cb[acc::SIZE];
      record(t, pa, a);
      record(t, pb, b);
      pair<CONTINUITY_VOLUME, 0>(t, a, b, ca, cb);
      double a0[rec::SIZE], b0[rec::SIZE], ca0[acc::SIZE], cb0[acc::SIZE];
      for (int k = 0; k < rec::SIZE; k++) a0[k] = b0[k] = 0.0;
      fill_record<0, 0>(t, a0, pa.x, pa.v, pa.m, pa.rho, pa.p, pa.c, pa.e, pa.h, 0.0, nullptr, 1.0);
      fill_record<0, 0>(t, b0, pb.x, pb.v, pb.m, pb.rho, pb.p, pb.c, pb.e, pb.h, 0.0, nullptr, 1.0);
      for (int k = 0; k < acc::SIZE; k++) ca0[k] = cb0[k] = 0.0;
      sph_pair<CONTINUITY_VOLUME, VISC_OFF, 0, 0>(t, a0, b0, rsq, 1.0, ca0, cb0, nullptr, nullptr);
      double scale = 0.0;
      for (int k = 0; k <= acc::DE; k++) scale = std::max(scale, std::max(std::fabs(ca0[k]), std::fabs(cb0[k])));
      for (int k = 0; k <= acc::DE; k++) {
        EXPECT_NEAR(ca[k], ca0[k], 1e-12 * scale) << "a " << k << " limiter " << lim;
        EXPECT_NEAR(cb[k], cb0[k], 1e-12 * scale) << "b " << k << " limiter " << lim;
      }
      // each particle's energy rate is its own P/rho^2 times its density rate
      EXPECT_NEAR(ca[acc::DE], pa.p / (pa.rho * pa.rho) * ca[acc::DRHO], 1e-12 * scale);
      EXPECT_NEAR(cb[acc::DE], pb.p / (pb.rho * pb.rho) * cb[acc::DRHO], 1e-12 * scale);
      // the continuity form's split (the mean traction's work on each side)
      // and eq. 24's force are different terms here
      double c2[acc::SIZE], d2[acc::SIZE], c24[acc::SIZE], d24[acc::SIZE];
      pair<CONTINUITY, 0>(t, a, b, c2, d2);
      for (int k = 0; k < acc::SIZE; k++) c24[k] = d24[k] = 0.0;
      sph_pair<CONTINUITY, VISC_OFF, 0, 0>(t, a0, b0, rsq, 1.0, c24, d24, nullptr, nullptr);
      split_gap = std::max(split_gap, std::fabs(c2[acc::DE] - ca0[acc::DE]) / scale);
      eq24_gap = std::max(eq24_gap, std::fabs(c24[acc::F] - ca0[acc::F]) / scale);
      checked++;
    }
  EXPECT_GT(checked, 100);
  EXPECT_GT(split_gap, 1e-3);
  EXPECT_GT(eq24_gap, 1e-3);
}

// the gradient pair terms: the SPH difference gradient of a linear field
// on a symmetric stencil is the field's gradient times sum V grad W
TEST(RiemannGradient, PairShares)
{
  const double g[3] = {0.3, -0.2, 0.1}, dv[3] = {1.0, 2.0, -1.0};
  double ga[grec::SIZE] = {0}, gb[grec::SIZE] = {0};
  gradient_pair(g, 2.0, 3.0, dv, 0.5, ga, gb);
  EXPECT_DOUBLE_EQ(ga[grec::GP], 3.0 * 0.5 * 0.3);
  EXPECT_DOUBLE_EQ(gb[grec::GP], 2.0 * 0.5 * 0.3);
  EXPECT_DOUBLE_EQ(ga[grec::D + 3], 3.0 * 0.5 * (1.0 * -0.2 + 2.0 * 0.3));
  EXPECT_DOUBLE_EQ(gb[grec::D + 2], 2.0 * -1.0 * 0.1);
}

// ---------------------------------------------------------------- solids
// The contact of two solids (riemann_solid_pair, Parshikov & Medin 2002)
// and its pair terms (sph_pair with VISC_RIEMANN and strength).

// a unit vector and a unit vector normal to it, drawn at random
void random_frame(std::mt19937 &gen, double *n, double *t)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double a[3] = {u(gen), u(gen), u(gen)}, b[3] = {u(gen), u(gen), u(gen)};
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for (int k = 0; k < 3; k++) n[k] = a[k] / na;
  tangential(b, n, t);
  const double nt = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  for (int k = 0; k < 3; k++) t[k] /= nt;
}

// Two elastic half-spaces in contact, first order, acoustic (s = 0): the
// exact solution of linear elasticity is one longitudinal and one shear
// wave into each side, and the contact state satisfies each wave's jump
// condition, sigma* - sigma_L = Z_L (u* - u_L), sigma* - sigma_R =
// -Z_R (u* - u_R) with Z = rho c_L, and the same for the shear traction
// and tangential velocity with Zs = sqrt(rho G).
TEST(RiemannSolid, ElasticHalfSpacesExact)
{
  std::mt19937 gen(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RiemannTerms t;
  t.limiter = LIMITER_OFF;
  t.shock = 0.0;
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  for (int trial = 0; trial < 100; trial++) {
    double n[3], tt[3];
    random_frame(gen, n, tt);
    const double rhol = 2.0 + u(gen), rhor = 2.0 + u(gen), gl = 1.0 + 0.5 * u(gen), gr = 1.0 + 0.5 * u(gen);
    const double cl = std::sqrt((1.0 + 4.0 * gl / 3.0) / rhol), cr = std::sqrt((2.0 + 4.0 * gr / 3.0) / rhor);
    double vl[3], vr[3], sl[6], sr[6];
    for (int k = 0; k < 3; k++) vl[k] = u(gen), vr[k] = u(gen);
    for (int k = 0; k < 6; k++) sl[k] = 0.5 * u(gen), sr[k] = 0.5 * u(gen);
    const double pl = u(gen), pr = u(gen);
    const double zsl = std::sqrt(rhol * gl), zsr = std::sqrt(rhor * gr);
    const RiemannContact c = riemann_solid_pair(t, n, 1.0, rhol, cl, pl, vl, zero, zero, zero, sl, zsl, rhor, cr, pr,
                                                vr, zero, zero, zero, sr, zsr);
    const double snl = -pl + normal_component(sl, n), snr = -pr + normal_component(sr, n);
    const double ul = vl[0] * n[0] + vl[1] * n[1] + vl[2] * n[2], ur = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
    if (-c.p > std::max(0.0, std::max(-snl, -snr)) - 1e-300 &&
        c.p > std::min(0.0, std::min(-snl, -snr))) {
      EXPECT_NEAR(-c.p - snl, rhol * cl * (c.u - ul), 1e-13);
      EXPECT_NEAR(-c.p - snr, -rhor * cr * (c.u - ur), 1e-13);
    }
    double trl[3], trr[3], tl[3], tr[3], vtl[3], vtr[3];
    tdot_sym(sl, n, trl);
    tdot_sym(sr, n, trr);
    tangential(trl, n, tl);
    tangential(trr, n, tr);
    tangential(vl, n, vtl);
    tangential(vr, n, vtr);
    for (int k = 0; k < 3; k++) {
      EXPECT_NEAR(c.t[k] - tl[k], zsl * (c.vt[k] - vtl[k]), 1e-13);
      EXPECT_NEAR(c.t[k] - tr[k], -zsr * (c.vt[k] - vtr[k]), 1e-13);
    }
    // the contact values are tangential
    EXPECT_NEAR(c.t[0] * n[0] + c.t[1] * n[1] + c.t[2] * n[2], 0.0, 1e-14);
    EXPECT_NEAR(c.vt[0] * n[0] + c.vt[1] * n[1] + c.vt[2] * n[2], 0.0, 1e-14);
  }
  // equal unstressed half-spaces approaching at +-w and sliding at +-v:
  // U* = 0, P* = rho c_L w, v*_t = 0, t* = -Zs v (the right one drags the
  // left one along its own motion, -t)
  double n[3], tt[3];
  random_frame(gen, n, tt);
  const double rho = 1.7, cL = 2.1, zs = 1.3, w = 0.2, v = 0.35;
  double vl[3], vr[3];
  for (int k = 0; k < 3; k++) vl[k] = w * n[k] + v * tt[k], vr[k] = -w * n[k] - v * tt[k];
  const RiemannContact c = riemann_solid_pair(t, n, 1.0, rho, cL, 0.0, vl, zero, zero, zero, zero, zs, rho, cL, 0.0,
                                              vr, zero, zero, zero, zero, zs);
  EXPECT_NEAR(c.u, 0.0, 1e-15);
  EXPECT_NEAR(c.p, rho * cL * w, 1e-14);
  for (int k = 0; k < 3; k++) {
    EXPECT_NEAR(c.vt[k], 0.0, 1e-15);
    EXPECT_NEAR(c.t[k], -zs * v * tt[k], 1e-14);
  }
}

// a solid's particle: S drawn, gradients drawn
Particle random_solid(std::mt19937 &gen, double h)
{
  magi_test::Draw w;
  w.p0 = 0.2;
  w.pa = 1.0;
  w.vary_h = false;
  w.divv = false;
  w.s = true;
  w.gradients = true;
  return magi_test::random_particle(gen, h, w);
}

// the standard stress form of the pair (records with S/rho^2, no
// viscosity) for density form DENS: what the contact reduces to on a
// linear field
template <int DENS>
void standard_stress_terms(const PairTerms &t, const Particle &pa, const Particle &pb, double rsq, double *ca0,
                           double *cb0)
{
  double a0[rec::SIZE], b0[rec::SIZE];
  for (int k = 0; k < rec::SIZE; k++) a0[k] = b0[k] = 0.0;
  fill_record<0, 1>(t, a0, pa.x, pa.v, pa.m, pa.rho, pa.p, pa.c, pa.e, pa.h, 0.0, pa.s, 1.0);
  fill_record<0, 1>(t, b0, pb.x, pb.v, pb.m, pb.rho, pb.p, pb.c, pb.e, pb.h, 0.0, pb.s, 1.0);
  for (int k = 0; k < acc::SIZE; k++) ca0[k] = cb0[k] = 0.0;
  sph_pair<DENS, VISC_OFF, 0, 1>(t, a0, b0, rsq, 1.0, ca0, cb0, nullptr, nullptr);
}


// S = 0 and G = 0: the gas solver's P* and U* to the bit, for every limiter;
// the pair's force and energy rates those of the gas path (to round-off:
// the force is formed as T* |g| instead of P* g)
TEST(RiemannSolid, ReducesToTheGasSolver)
{
  std::mt19937 gen(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Kernel kern(KernelType::CUBIC, 3);
  for (int lim : {LIMITER_OFF, LIMITER_MINMOD, LIMITER_VANLEER})
    for (int trial = 0; trial < 100; trial++) {
      const PairTerms t = terms(kern, lim);
      Particle pa = random_solid(gen, 1.0), pb = random_solid(gen, 1.0);
      for (int k = 0; k < 6; k++) pa.s[k] = pb.s[k] = 0.0;
      const double dx[3] = {pb.x[0] - pa.x[0], pb.x[1] - pa.x[1], pb.x[2] - pa.x[2]};
      const double r = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
      const double n[3] = {dx[0] / r, dx[1] / r, dx[2] / r};
      const RiemannStar g = riemann_pair(t.riemann, n, r, pa.rho, pa.c, pa.p, pa.v, pa.d, pa.gp, pb.rho, pb.c, pb.p,
                                         pb.v, pb.d, pb.gp);
      const double spin[3] = {u(gen), u(gen), u(gen)};
      const RiemannContact c = riemann_solid_pair(t.riemann, n, r, pa.rho, pa.c, pa.p, pa.v, pa.d, spin, pa.gp, pa.s,
                                                  0.0, pb.rho, pb.c, pb.p, pb.v, pb.d, spin, pb.gp, pb.s, 0.0);
      EXPECT_EQ(c.p, g.p);
      EXPECT_EQ(c.u, g.u);
      for (int k = 0; k < 3; k++) EXPECT_EQ(c.t[k], 0.0);
      double a[rec::SIZE], b[rec::SIZE], ca[acc::SIZE], cb[acc::SIZE], ca0[acc::SIZE], cb0[acc::SIZE];
      double ra[asr::SIZE], rb[asr::SIZE];
      record(t, pa, a);
      record(t, pb, b);
      fill_riemann_solid(ra, pa.s, pa.rho, 0.0);
      fill_riemann_solid(rb, pb.s, pb.rho, 0.0);
      const double rsq = r * r;
      for (int dens : {CONTINUITY, CONTINUITY_VOLUME}) {
        for (int k = 0; k < acc::SIZE; k++) ca[k] = cb[k] = 0.0;
        if (dens == CONTINUITY) {
          pair<CONTINUITY, 0>(t, a, b, ca0, cb0);
          sph_pair<CONTINUITY, VISC_RIEMANN, 0, 1>(t, a, b, rsq, 1.0, ca, cb, ra, rb);
        } else {
          pair<CONTINUITY_VOLUME, 0>(t, a, b, ca0, cb0);
          sph_pair<CONTINUITY_VOLUME, VISC_RIEMANN, 0, 1>(t, a, b, rsq, 1.0, ca, cb, ra, rb);
        }
        // the scale of the terms (|v| < 2): the energy rate is a difference
        // of P* (u - U*) terms of that size
        double scale = 0.0;
        for (int k = 0; k <= acc::DE; k++) scale = std::max(scale, std::max(std::fabs(ca0[k]), std::fabs(cb0[k])));
        for (int k = 0; k <= acc::DE; k++) {
          EXPECT_NEAR(ca[k], ca0[k], 1e-13 * scale) << k << " density " << dens;
          EXPECT_NEAR(cb[k], cb0[k], 1e-13 * scale) << k << " density " << dens;
        }
      }
    }
}

// per pair, with stress and shear impedances: f_b = -f_a exactly, and
// m_a de_a + m_b de_b + f_a . (v_a - v_b) = 0 to round-off (the contact
// traction's work at the contact velocity cancels), for every limiter,
// with summation and with continuity/volume (whose exchange is zero-sum)
TEST(RiemannSolidPair, AntisymmetryAndEnergy)
{
  std::mt19937 gen(37);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Kernel kern(KernelType::WENDLAND_C2, 3);
  for (int lim : {LIMITER_OFF, LIMITER_MINMOD, LIMITER_VANLEER})
    for (int trial = 0; trial < 200; trial++) {
      const PairTerms t = terms(kern, lim);
      const Particle pa = random_solid(gen, 1.0), pb = random_solid(gen, 1.0);
      double a[rec::SIZE], b[rec::SIZE], ca[acc::SIZE], cb[acc::SIZE], ra[asr::SIZE], rb[asr::SIZE];
      record(t, pa, a);
      record(t, pb, b);
      for (int k = 0; k < 3; k++) a[rec::WSPIN + k] = u(gen), b[rec::WSPIN + k] = u(gen);
      fill_riemann_solid(ra, pa.s, pa.rho, 0.8);
      fill_riemann_solid(rb, pb.s, pb.rho, trial % 4 == 0 ? 0.0 : 1.3);    // some solid-fluid pairs
      const double dx[3] = {pa.x[0] - pb.x[0], pa.x[1] - pb.x[1], pa.x[2] - pb.x[2]};
      const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      for (int k = 0; k < acc::SIZE; k++) ca[k] = cb[k] = 0.0;
      sph_pair<SUMMATION, VISC_RIEMANN, HEAT_WALL, 1>(t, a, b, rsq, 1.0, ca, cb, ra, rb);
      expect_conserving(pa, pb, ca, cb);
      // eq. 19's form: the same force, the energy exchanged between the two
      double cv[acc::SIZE], dv[acc::SIZE];
      for (int k = 0; k < acc::SIZE; k++) cv[k] = dv[k] = 0.0;
      sph_pair<CONTINUITY_VOLUME, VISC_RIEMANN, HEAT_WALL, 1>(t, a, b, rsq, 1.0, cv, dv, ra, rb);
      expect_conserving(pa, pb, cv, dv);
      for (int k = 0; k < 3; k++) EXPECT_EQ(cv[acc::F + k], ca[acc::F + k]);
    }
}

// a uniform stress and a linear velocity field v = L x (any L: shear,
// rotation; the gradients the reconstruction reads) on two equal
// particles: with a limiter the midpoint states are equal, the contact
// velocity the midpoint's, and force, energy rates and velocity gradient
// the standard stress form's (eqs. 20, 21, 36); first order (limiter off)
// is not (its jumps dissipate)
TEST(RiemannSolidPair, LinearFieldIsTheStandardForm)
{
  std::mt19937 gen(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Kernel kern(KernelType::CUBIC, 3);
  for (int lim : {LIMITER_MINMOD, LIMITER_VANLEER})
    for (int trial = 0; trial < 50; trial++) {
      const PairTerms t = terms(kern, lim);
      Particle pa = random_solid(gen, 1.0), pb = pa;
      for (int k = 0; k < 3; k++) pb.x[k] = pa.x[k] + 0.7 * u(gen);
      double L[9];
      for (double &k : L) k = u(gen);
      const double dx[3] = {pb.x[0] - pa.x[0], pb.x[1] - pa.x[1], pb.x[2] - pa.x[2]};
      for (int i = 0; i < 3; i++) pb.v[i] = pa.v[i] + L[3 * i] * dx[0] + L[3 * i + 1] * dx[1] + L[3 * i + 2] * dx[2];
      const double d[6] = {L[0], L[4], L[8], 0.5 * (L[1] + L[3]), 0.5 * (L[2] + L[6]), 0.5 * (L[5] + L[7])};
      const double w[3] = {0.5 * (L[1] - L[3]), 0.5 * (L[2] - L[6]), 0.5 * (L[5] - L[7])};
      for (int k = 0; k < 6; k++) pa.d[k] = pb.d[k] = d[k];
      for (int k = 0; k < 3; k++) pa.gp[k] = pb.gp[k] = 0.0;
      const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      if (rsq >= 4.0) continue;
      double a[rec::SIZE], b[rec::SIZE], ra[asr::SIZE], rb[asr::SIZE], ca[acc::SIZE], cb[acc::SIZE];
      record(t, pa, a);
      record(t, pb, b);
      for (int k = 0; k < 3; k++) a[rec::WSPIN + k] = b[rec::WSPIN + k] = w[k];
      fill_riemann_solid(ra, pa.s, pa.rho, 0.9);
      fill_riemann_solid(rb, pb.s, pb.rho, 0.9);
      for (int k = 0; k < acc::SIZE; k++) ca[k] = cb[k] = 0.0;
      sph_pair<CONTINUITY, VISC_RIEMANN, 0, 1>(t, a, b, rsq, 1.0, ca, cb, ra, rb);
      // the standard stress form: records with S/rho^2, no viscosity
      double ca0[acc::SIZE], cb0[acc::SIZE];
      standard_stress_terms<CONTINUITY>(t, pa, pb, rsq, ca0, cb0);
      double scale = 0.0;
      for (int k = 0; k < acc::SIZE; k++) scale = std::max(scale, std::fabs(ca0[k]));
      for (int k = 0; k < acc::L + 9; k++) {
        EXPECT_NEAR(ca[k], ca0[k], 1e-12 * scale) << "a " << k << " limiter " << lim;
        EXPECT_NEAR(cb[k], cb0[k], 1e-12 * scale) << "b " << k << " limiter " << lim;
      }
    }
}

// density continuity/volume with strength: a uniform S, a linear pressure
// and velocity field (any L) on two particles of different densities and
// pressures. With a limiter the contact traction is the mean traction and
// v* the midpoint's, and force, density rate, energy rates and velocity
// gradient are eq. 19's standard stress terms to round-off
TEST(RiemannSolidPair, LinearFieldIsEq19)
{
  std::mt19937 gen(47);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Kernel kern(KernelType::CUBIC, 3);
  int checked = 0;
  for (int lim : {LIMITER_MINMOD, LIMITER_VANLEER})
    for (int trial = 0; trial < 60; trial++) {
      const PairTerms t = terms(kern, lim);
      Particle pa = random_solid(gen, 1.0), pb = random_solid(gen, 1.0);
      for (int k = 0; k < 6; k++) pb.s[k] = pa.s[k];
      for (int k = 0; k < 3; k++) pb.x[k] = pa.x[k] + 0.7 * u(gen);
      const double dx[3] = {pb.x[0] - pa.x[0], pb.x[1] - pa.x[1], pb.x[2] - pa.x[2]};
      const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      if (rsq >= 4.0) continue;
      double L[9];
      for (double &k : L) k = u(gen);
      for (int i = 0; i < 3; i++) pb.v[i] = pa.v[i] + L[3 * i] * dx[0] + L[3 * i + 1] * dx[1] + L[3 * i + 2] * dx[2];
      const double d[6] = {L[0], L[4], L[8], 0.5 * (L[1] + L[3]), 0.5 * (L[2] + L[6]), 0.5 * (L[5] + L[7])};
      const double w[3] = {0.5 * (L[1] - L[3]), 0.5 * (L[2] - L[6]), 0.5 * (L[5] - L[7])};
      for (int k = 0; k < 6; k++) pa.d[k] = pb.d[k] = d[k];
      for (int k = 0; k < 3; k++) pa.gp[k] = pb.gp[k] = (pb.p - pa.p) * dx[k] / rsq;
      double a[rec::SIZE], b[rec::SIZE], ra[asr::SIZE], rb[asr::SIZE], ca[acc::SIZE], cb[acc::SIZE];
      record(t, pa, a);
      record(t, pb, b);
      for (int k = 0; k < 3; k++) a[rec::WSPIN + k] = b[rec::WSPIN + k] = w[k];
      fill_riemann_solid(ra, pa.s, pa.rho, 0.9);
      fill_riemann_solid(rb, pb.s, pb.rho, 0.9);
      for (int k = 0; k < acc::SIZE; k++) ca[k] = cb[k] = 0.0;
      sph_pair<CONTINUITY_VOLUME, VISC_RIEMANN, 0, 1>(t, a, b, rsq, 1.0, ca, cb, ra, rb);
      double ca0[acc::SIZE], cb0[acc::SIZE];
      standard_stress_terms<CONTINUITY_VOLUME>(t, pa, pb, rsq, ca0, cb0);
      double scale = 0.0;
      for (int k = 0; k < acc::SIZE; k++) scale = std::max(scale, std::max(std::fabs(ca0[k]), std::fabs(cb0[k])));
      for (int k = 0; k < acc::L + 9; k++) {
        EXPECT_NEAR(ca[k], ca0[k], 1e-12 * scale) << "a " << k << " limiter " << lim;
        EXPECT_NEAR(cb[k], cb0[k], 1e-12 * scale) << "b " << k << " limiter " << lim;
      }
      checked++;
    }
  EXPECT_GT(checked, 60);
}

}    // namespace
