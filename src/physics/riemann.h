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
   v* . n = U*, which conserve momentum and energy pair by pair.
   With strength (riemann_solid_pair) the normal stress sigma_n = -P + S_nn
   takes -P's place and the tangential traction and velocity come from the
   shear impedance rho c_s (Parshikov & Medin 2002); the pair force is
   m_a m_b 2 T* / (rho_a rho_b) |grad W| with T* the contact traction, the
   energy rate -m_b 2 T* . (v_a - v*)/(rho_a rho_b) |grad W|, and the
   velocity gradient 2 sum V_b (v* - v_a) (x) grad_a W_ab.

   With `density continuity/volume` (eq. 19) the force stays the one
   above: its weight m_a m_b/(rho_a rho_b) = V_a V_b is already eq. 19's,
   whose force is f_a = V_a V_b (sigma_a + sigma_b) . g (g = grad_a W_ab =
   |g| n), so that a contact traction T* equal to the mean traction
   (tau_a + tau_b)/2, tau = sigma . n, gives eq. 19's force. The energy
   rate is not: eq. 19's is m_a de_a = -V_a V_b tau_a . v_ab |g| (each
   particle's own stress times its own volume change, de_a = (P_a/rho_a^2)
   drho_a for a gas), while the contact's, -2 V_a V_b T* . (v_a - v*) |g|,
   gives each side the mean traction's work, -V_a V_b tau_bar . v_ab |g|,
   when T* = tau_bar and v* = (v_a + v_b)/2. Against eq. 19's density rate
   the difference V_a V_b (tau_b - tau_a)/2 . v_ab |g| would heat or cool
   a particle in smooth flow where no wave dissipates. So eq. 19's form
   takes the reversible work from eq. 19 and only the contact's excess
   from the Riemann solution:
     m_a de_a = V_a V_b |g| [-tau_a . v_ab - 2 T* . (v_a - v*) + tau_bar . v_ab]
              = -2 V_a V_b |g| T* . (v_a - v*) + V_a V_b |g| (tau_b - tau_a)/2 . v_ab,
   m_b de_b the same with a and b exchanged (v* - v_b for v_a - v*). The
   added terms are equal and opposite (volume_exchange), so the pair's
   energy balance m_a de_a + m_b de_b + f_a . v_ab = 0 and the force are
   those of the contact; with T* = tau_bar and v* = the mean (a linear
   field, reconstructed with a limiter) the terms are eq. 19's, force,
   density rate and energy rate. For a gas tau = -P n and the added term
   is V_a V_b (P_a - P_b)/2 (u_a - u_b) |g|, u = v . n. */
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

// D n for a symmetric tensor D (xx yy zz xy xz yz)
inline void tdot_sym(const double *d, const double *n, double *out)
{
  out[0] = d[0] * n[0] + d[3] * n[1] + d[4] * n[2];
  out[1] = d[3] * n[0] + d[1] * n[1] + d[5] * n[2];
  out[2] = d[4] * n[0] + d[5] * n[1] + d[2] * n[2];
}

// n . D n for a symmetric tensor D (xx yy zz xy xz yz)
inline double normal_component(const double *d, const double *n)
{
  return d[0] * n[0] * n[0] + d[1] * n[1] * n[1] + d[2] * n[2] * n[2] +
      2.0 * (d[3] * n[0] * n[1] + d[4] * n[0] * n[2] + d[5] * n[1] * n[2]);
}

// The midpoint states of a pair: a at the left, b at the right of
// n = (x_b - x_a)/r. da, db: the symmetric velocity gradients (xx yy zz xy
// xz yz), gpa, gpb: the pressure gradients. q[0..3] = P_L, u_L, P_R, u_R.
inline void riemann_states(const RiemannTerms &t, const double *n, double r, double pa, const double *va,
                           const double *da, const double *gpa, double pb, const double *vb, const double *db,
                           const double *gpb, double *q)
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
  q[0] = pl, q[1] = ul, q[2] = pr, q[3] = ur;
}

// The pair's star state from the two particles (riemann_states, then the
// acoustic solution).
inline RiemannStar riemann_pair(const RiemannTerms &t, const double *n, double r, double rhoa, double ca, double pa,
                                const double *va, const double *da, const double *gpa, double rhob, double cb,
                                double pb, const double *vb, const double *db, const double *gpb)
{
  double q[4];
  riemann_states(t, n, r, pa, va, da, gpa, pb, vb, db, gpb, q);
  return riemann_acoustic(rhoa, ca, q[0], q[1], rhob, cb, q[2], q[3], t.shock);
}

// The contact of a solid pair (Parshikov & Medin 2002, Sec. 2-3;
// Parshikov et al. 2000): the normal problem is the gas's with the normal
// stress sigma_n = n . sigma . n = -P + S_nn in place of -P (P* below is
// -sigma*_n), the tangential one the same acoustic problem for the shear
// traction t = sigma . n - sigma_n n and the tangential velocity with the
// shear impedances Zs = rho c_s = sqrt(rho G):
//   v*_t = (Zs_L v_tL + Zs_R v_tR + t_R - t_L) / (Zs_L + Zs_R),
//   t*   = (Zs_R t_L + Zs_L t_R + Zs_L Zs_R (v_tR - v_tL)) / (Zs_L + Zs_R).
// A pair without shear stiffness (Zs_L + Zs_R = 0: two fluids) gets the
// mean states (their tractions are zero). The contact traction is
// -P* n + t*, the contact velocity U* n + v*_t.
struct RiemannContact {
  double p, u;            // -sigma*_n and the normal velocity U*
  double t[3], vt[3];     // tangential traction and velocity (both normal to n)
};

// (D + W) n for the symmetric part D (xx yy zz xy xz yz) and the
// antisymmetric part W (xy xz yz: W_xy = (L_xy - L_yx)/2) of a velocity
// gradient L_ij = dv_i/dx_j: the change of v along n per unit length
inline void gradient_dot(const double *d, const double *w, const double *n, double *out)
{
  tdot_sym(d, n, out);
  out[0] += w[0] * n[1] + w[1] * n[2];
  out[1] += -w[0] * n[0] + w[2] * n[2];
  out[2] += -w[1] * n[0] - w[2] * n[1];
}

// the tangential part q - (q . n) n of a vector
inline void tangential(const double *q, const double *n, double *out)
{
  const double qn = q[0] * n[0] + q[1] * n[1] + q[2] * n[2];
  for (int k = 0; k < 3; k++) out[k] = q[k] - qn * n[k];
}

// The contact of a pair with deviatoric stresses sa, sb (xx yy zz xy xz yz)
// and shear impedances zsa, zsb: P and the normal velocity are
// reconstructed to the midpoint as riemann_pair() does (gradients da, gpa,
// db, gpb), the tangential velocities likewise with the full velocity
// gradients (da + wa, db + wb: wa, wb the spins, xy xz yz); S_nn and the
// shear tractions are the particles' own (first order: no stress
// gradients are summed). With sa = sb = 0, p and u are riemann_pair's to the bit
// (P - 0 = P).
inline RiemannContact riemann_solid_pair(const RiemannTerms &t, const double *n, double r, double rhoa, double ca,
                                         double pa, const double *va, const double *da, const double *wa,
                                         const double *gpa, const double *sa, double zsa, double rhob, double cb,
                                         double pb, const double *vb, const double *db, const double *wb,
                                         const double *gpb, const double *sb, double zsb)
{
  RiemannContact c;
  // P is reconstructed against its own difference (the gradient is P's),
  // then S_nn is added: sigma_n,L = -(P_L - S_nn,a)
  double q[4];
  riemann_states(t, n, r, pa, va, da, gpa, pb, vb, db, gpb, q);
  const RiemannStar st = riemann_acoustic(rhoa, ca, q[0] - normal_component(sa, n), q[1], rhob, cb,
                                          q[2] - normal_component(sb, n), q[3], t.shock);
  c.p = st.p;
  c.u = st.u;
  double tra[3], trb[3], ta[3], tb[3], vta[3], vtb[3];
  tdot_sym(sa, n, tra);
  tdot_sym(sb, n, trb);
  tangential(tra, n, ta);
  tangential(trb, n, tb);
  tangential(va, n, vta);
  tangential(vb, n, vtb);
  if (t.limiter != LIMITER_OFF) {
    // the tangential velocities reconstructed to the midpoint along their
    // difference e: each particle's change r e . (L n), L = D + W, limited
    // as the normal one (a rigid rotation or a uniform shear gives equal
    // midpoint states: no shear traction from the jump)
    double diff[3];
    for (int k = 0; k < 3; k++) diff[k] = vtb[k] - vta[k];
    const double dd = std::sqrt(diff[0] * diff[0] + diff[1] * diff[1] + diff[2] * diff[2]);
    if (dd > 0.0) {
      double la[3], lb[3];
      gradient_dot(da, wa, n, la);
      gradient_dot(db, wb, n, lb);
      const double ia = r / dd;
      const double dela = (la[0] * diff[0] + la[1] * diff[1] + la[2] * diff[2]) * ia;
      const double delb = (lb[0] * diff[0] + lb[1] * diff[1] + lb[2] * diff[2]) * ia;
      const double fa = 0.5 * limit_slope(t.limiter, dela, dd) / dd, fb = 0.5 * limit_slope(t.limiter, delb, dd) / dd;
      for (int k = 0; k < 3; k++) {
        vta[k] += fa * diff[k];
        vtb[k] -= fb * diff[k];
      }
    }
  }
  const double zs = zsa + zsb;
  if (!(zs > 0.0)) {
    for (int k = 0; k < 3; k++) {
      c.t[k] = 0.5 * (ta[k] + tb[k]);
      c.vt[k] = 0.5 * (vta[k] + vtb[k]);
    }
    return c;
  }
  const double iz = 1.0 / zs;
  for (int k = 0; k < 3; k++) {
    c.vt[k] = (zsa * vta[k] + zsb * vtb[k] + tb[k] - ta[k]) * iz;
    c.t[k] = (zsb * ta[k] + zsa * tb[k] + zsa * zsb * (vtb[k] - vta[k])) * iz;
  }
  return c;
}

// The energy exchange of eq. 19's form (density continuity/volume; the
// head of this file): (tau_b - tau_a)/2 . dv, dv = v_a - v_b, with the
// tractions tau = (-P I + S) n of the particles' own P and S (xx yy zz xy
// xz yz; s null: a gas). Times V_a V_b |g| it is added to m_a de_a and
// taken from m_b de_b.
inline double volume_exchange(const double *n, double pa, const double *sa, double pb, const double *sb,
                              const double *dv)
{
  const double dun = dv[0] * n[0] + dv[1] * n[1] + dv[2] * n[2];
  double x = 0.5 * (pa - pb) * dun;
  if (sa && sb) {
    double ta[3], tb[3];
    tdot_sym(sa, n, ta);
    tdot_sym(sb, n, tb);
    x += 0.5 * ((tb[0] - ta[0]) * dv[0] + (tb[1] - ta[1]) * dv[1] + (tb[2] - ta[2]) * dv[2]);
  }
  return x;
}

// The gradient record of a particle: the symmetric velocity gradient D
// (xx yy zz xy xz yz) and the pressure gradient, sums over neighbours of
// V_b (q_b - q_a) grad_a W_ab (the SPH difference gradient).
// With strength also the spin W (xy xz yz), the antisymmetric part, for
// the tangential reconstruction: SIZE_SOLID.
namespace grec {
  enum { D = 0, GP = 6, SIZE = 9, W = 9, SIZE_SOLID = 12 };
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

// With strength: the pair's share of the spins, W_xy = (dv_x g_y - dv_y
// g_x)/2 etc., into ga and gb (slots grec::W)
inline void spin_pair(const double *g, double vola, double volb, const double *dv, double *ga, double *gb)
{
  const double w[3] = {0.5 * (dv[0] * g[1] - dv[1] * g[0]), 0.5 * (dv[0] * g[2] - dv[2] * g[0]),
                       0.5 * (dv[1] * g[2] - dv[2] * g[1])};
  for (int k = 0; k < 3; k++) {
    ga[grec::W + k] += volb * w[k];
    gb[grec::W + k] += vola * w[k];
  }
}

}    // namespace magi

#endif
