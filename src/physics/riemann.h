/* MAGI-SPH physics unit (no LAMMPS dependency): the pairwise Riemann
   solver of `viscosity riemann` (docs/theory.md, "Riemann-solver pair
   pressure").

   Each pair a, b solves a 1-D Riemann problem along the line of centres,
   n = (x_b - x_a)/r, a on the left, b on the right. The states are the
   particles' pressure P and normal velocity u = v.n, linearly
   reconstructed to the midpoint with the particles' gradients and a
   limiter (as Parshikov & Medin 2002, Sec. 3; Inutsuka 2002), and the
   solution is the acoustic one of Parshikov & Medin (2002) with the two-shock impedance Z = rho (c + s w) (Dukowicz 1985), w the
   half approach speed, so that a strong shock in a cold gas (c = 0) still
   has its jump P* - P = rho s w^2:
     U* = (Z_L u_L + Z_R u_R - (P_R - P_L)) / (Z_L + Z_R),
     P* = (Z_R P_L + Z_L P_R + Z_L Z_R (u_L - u_R)) / (Z_L + Z_R).
   The pair terms (physics/sph_pair.h) then are
     f_a = -m_a m_b 2 P* / (rho_a rho_b) grad_a W_ab,
     de_a = m_b 2 P* / (rho_a rho_b) (v_a - v*) . grad_a W_ab,
   v* . n = U*, which conserve momentum and energy pair by pair. */
#ifndef MAGI_PHYSICS_RIEMANN_H
#define MAGI_PHYSICS_RIEMANN_H

#include <algorithm>
#include <cmath>

namespace magi {

// The slope limiters of the midpoint reconstruction: none (first order),
// minmod, van Leer (capped at the pair's difference, see limit_slope).
enum RiemannLimiter { LIMITER_OFF = 0, LIMITER_MINMOD = 1, LIMITER_VANLEER = 2 };

// The run's constants of the Riemann solver.
struct RiemannTerms {
  int limiter = LIMITER_VANLEER;
  double shock = 1.0;    // s of the two-shock impedance Z = rho (c + s w)
};

// The limited change from a particle to the midpoint is phi/2: delta is
// the change across the pair that the particle's own gradient predicts
// (r n . grad q), diff the pair's difference q_b - q_a. phi = 0 where they
// disagree in sign (an extremum: first order); minmod takes the smaller;
// van Leer the harmonic mean 2 delta diff/(delta + diff), at most diff, so
// that the two midpoint states never cross (q_L - q_a and q_b - q_R each
// stay within half the pair's difference).
inline double limit_slope(int limiter, double delta, double diff)
{
  if (limiter == LIMITER_OFF || delta * diff <= 0.0) return 0.0;
  const double ad = std::fabs(delta), af = std::fabs(diff);
  if (limiter == LIMITER_MINMOD) return ad < af ? delta : diff;
  return ad < af ? 2.0 * delta * diff / (delta + diff) : diff;
}

// The solution of one pair's Riemann problem: the interface pressure and
// velocity (along n).
struct RiemannStar {
  double p, u;
};

// The acoustic solution with the two-shock impedances for left state
// (rhol, cl, pl, ul) and right state (rhor, cr, pr, ur). In compression
// (ul > ur) the impedances grow with w = (ul - ur)/2; a pair that neither
// has a sound speed nor approaches (Z_L + Z_R = 0: a cold gas in uniform
// motion) gets the mean states. The floor: P* >= min(0, P_L, P_R), so an
// expansion into vacuum gives P* = 0 in a gas, and a state in tension
// never gets more tension than its own.
inline RiemannStar riemann_acoustic(double rhol, double cl, double pl, double ul, double rhor, double cr, double pr,
                                    double ur, double shock)
{
  const double w = ul > ur ? 0.5 * (ul - ur) : 0.0;
  const double zl = rhol * (cl + shock * w), zr = rhor * (cr + shock * w);
  const double zs = zl + zr;
  RiemannStar s;
  if (!(zs > 0.0)) {
    s.p = 0.5 * (pl + pr);
    s.u = 0.5 * (ul + ur);
  } else {
    const double iz = 1.0 / zs;
    s.u = (zl * ul + zr * ur - (pr - pl)) * iz;
    s.p = (zr * pl + zl * pr + zl * zr * (ul - ur)) * iz;
  }
  const double floor = std::min(0.0, std::min(pl, pr));
  if (s.p < floor) s.p = floor;
  return s;
}

// n . D n for a symmetric tensor D (xx yy zz xy xz yz)
inline double normal_component(const double *d, const double *n)
{
  return d[0] * n[0] * n[0] + d[1] * n[1] * n[1] + d[2] * n[2] * n[2] +
      2.0 * (d[3] * n[0] * n[1] + d[4] * n[0] * n[2] + d[5] * n[1] * n[2]);
}

// The pair's star state from the two particles: a at the left, b at the
// right of n = (x_b - x_a)/r. da, db: the symmetric velocity gradients
// (xx yy zz xy xz yz), gpa, gpb: the pressure gradients.
inline RiemannStar riemann_pair(const RiemannTerms &t, const double *n, double r, double rhoa, double ca, double pa,
                                const double *va, const double *da, const double *gpa, double rhob, double cb,
                                double pb, const double *vb, const double *db, const double *gpb)
{
  double ul = va[0] * n[0] + va[1] * n[1] + va[2] * n[2];
  double ur = vb[0] * n[0] + vb[1] * n[1] + vb[2] * n[2];
  double pl = pa, pr = pb;
  if (t.limiter != LIMITER_OFF) {
    const double dp = pb - pa, du = ur - ul;
    const double spa = r * (gpa[0] * n[0] + gpa[1] * n[1] + gpa[2] * n[2]);
    const double spb = r * (gpb[0] * n[0] + gpb[1] * n[1] + gpb[2] * n[2]);
    const double sua = r * normal_component(da, n), sub = r * normal_component(db, n);
    pl += 0.5 * limit_slope(t.limiter, spa, dp);
    pr -= 0.5 * limit_slope(t.limiter, spb, dp);
    ul += 0.5 * limit_slope(t.limiter, sua, du);
    ur -= 0.5 * limit_slope(t.limiter, sub, du);
  }
  return riemann_acoustic(rhoa, ca, pl, ul, rhob, cb, pr, ur, t.shock);
}

// The gradient record of a particle: the symmetric velocity gradient D
// (xx yy zz xy xz yz) and the pressure gradient, sums over neighbours of
// V_b (q_b - q_a) grad_a W_ab (the SPH difference gradient).
namespace grec {
  enum { D = 0, GP = 6, SIZE = 9 };
}

// One pair's share of the gradients: to a (ga) and to b (gb). g = grad_a W_ab;
// grad_b W_ba = -g, so both sides add (q_b - q_a) times their partner's
// volume times g.
inline void gradient_pair(const double *g, double vola, double volb, const double *dv, double dp, double *ga,
                          double *gb)
{
  // dv = v_b - v_a, dp = P_b - P_a
  const double sym[6] = {dv[0] * g[0],
                         dv[1] * g[1],
                         dv[2] * g[2],
                         0.5 * (dv[0] * g[1] + dv[1] * g[0]),
                         0.5 * (dv[0] * g[2] + dv[2] * g[0]),
                         0.5 * (dv[1] * g[2] + dv[2] * g[1])};
  for (int k = 0; k < 6; k++) {
    ga[grec::D + k] += volb * sym[k];
    gb[grec::D + k] += vola * sym[k];
  }
  for (int k = 0; k < 3; k++) {
    ga[grec::GP + k] += volb * dp * g[k];
    gb[grec::GP + k] += vola * dp * g[k];
  }
}

}    // namespace magi

#endif
