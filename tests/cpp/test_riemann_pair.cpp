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

// per pair: f_b = -f_a along r_ab, and m_a de_a + m_b de_b + f_a . (v_a - v_b) = 0
// to round-off, for every limiter, both density forms, with conduction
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
      for (int dens : {CONTINUITY, SUMMATION}) {
        if (dens == CONTINUITY)
          pair<CONTINUITY, HEAT_CONDUCTION>(t, a, b, ca, cb);
        else
          pair<SUMMATION, 0>(t, a, b, ca, cb);
        double scale = 0.0, work = 0.0;
        for (int k = 0; k < 3; k++) {
          EXPECT_EQ(ca[acc::F + k], -cb[acc::F + k]);
          work += ca[acc::F + k] * (pa.v[k] - pb.v[k]);
          scale += std::fabs(ca[acc::F + k] * (pa.v[k] - pb.v[k]));
        }
        const double balance = pa.m * ca[acc::DE] + pb.m * cb[acc::DE] + work;
        scale += std::fabs(pa.m * ca[acc::DE]) + std::fabs(pb.m * cb[acc::DE]);
        EXPECT_LE(std::fabs(balance), 1e-13 * (scale + 1e-300));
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

}    // namespace
