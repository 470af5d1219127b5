/* MAGI-SPH physics unit (no LAMMPS dependency): one SPH pair interaction.

   Everything pair_style magi adds for one pair of particles a, b in one force
   evaluation: the density rate (report eq. 19 or 24), the force (eq. 20 with
   sigma = -P I + S, the Monaghan-Gingold viscosity of eqs. 25-27 and Gray et
   al.'s artificial stress), the specific energy rate (eq. 21 with viscous
   heating, the artificial heat conduction of eqs. 28-30 and Price's
   artificial conductivity, physics/conduction.h) and the velocity
   gradient (eqs. 36-38). The pair loop calls sph_pair() once per neighbor
   pair and once per mirror image (physics/mirror.h); it holds no physics. */
#ifndef MAGI_PHYSICS_SPH_PAIR_H
#define MAGI_PHYSICS_SPH_PAIR_H

#include "physics/artificial_stress.h"
#include "physics/conduction.h"
#include "physics/kernel.h"
#include "physics/riemann.h"
#include "physics/viscosity.h"

#include <cmath>

// The pair loop calls sph_pair() from several places of several loop
// instantiations; inlined into each, the compiler keeps its values in
// registers across the terms (out of line, shared by the instantiations,
// it cost about 5 % of a benchmark step).
#if defined(__GNUC__) || defined(__clang__)
#define MAGI_HOT_INLINE inline __attribute__((always_inline))
#else
#define MAGI_HOT_INLINE inline
#endif

namespace magi {

// How the density evolves: eq. (24) (mass weights), eq. (19) (volume
// weights, with forces and energy rate consistent with it), or eq. (23).
enum DensityForm { CONTINUITY = 0, CONTINUITY_VOLUME = 1, SUMMATION = 2 };

// What the pair terms read of a particle: one contiguous record per atom,
// padded to whole cache lines.
// line 1: v, m, P/rho^2, V = m/rho, rho and c (viscosity): what the block
// loop gathers of every neighbor of a gas (its distance test reads x and
// h from a compact array of their own, src/pair_records.h: xh); line 2:
// x and h (the scalar loop's distance test), 1/h (read for a only), 1/rho
// (eq. 19's weights), e and xi (heat); line 3: S/rho^2 (strength), the
// updated-set flag, P (conduction, the Riemann solver); line 4 (read only
// with per-particle viscosity, VISC >= 2): alpha_i / alpha_max of the
// switch and the Balsara factor f_i (each 1 when its option is off). The
// block loop reads one line of each neighbor of a gas without heat terms,
// two of a solid's (issue 19).
// The Riemann solver (VISC == VISC_RIEMANN, no strength) reads the
// symmetric velocity gradient in T's slots (DSYM) and the pressure
// gradient GP (physics/riemann.h), with P; with strength also the spin
// WSPIN (xy xz yz). The corrected forces (CORR, never with the Riemann
// solver) read M^-1 (xx yy zz xy xz yz, physics/corrected_gradient.h) in
// the same six slots (MINV).
namespace rec {
  enum { V = 0, M = 3, PR2 = 4, VOL = 5, RHO = 6, C = 7, X = 8, H = 11, IH = 12, IRHO = 13, E = 14, XI = 15,
         T = 16, ACT = 22, P = 23, ALPHA = 24, BAL = 25, GP = 26, WSPIN = GP + 3, SIZE = 32, DSYM = T, MINV = GP };
}
// The block loops' compact copy of each particle's x and h (the distance
// test's; MagiPairRecords::xh): 4 doubles an atom, two atoms to a line.
namespace xhc {
  enum { X = 0, H = 3, SIZE = 4 };
}
// What the pair terms add to a particle: force, density rate, energy rate,
// velocity gradient (9, row major; with strength, or with the Balsara
// limiter, VISC == VISC_BALSARA).
namespace acc {
  enum { F = 0, DRHO = 3, DE, L, SIZE = 16 };
}
// The artificial-stress record: R (6 components), the particle spacing dp,
// 1/W(dp, h), and whether R != 0. With the Riemann solver and strength
// (no artificial stress then) the same record holds the solid's contact
// data: S (6 components, xx yy zz xy xz yz) and the shear impedance
// ZS = sqrt(rho G) (fill_riemann_solid); images reflect both as R.
namespace asr {
  enum { DP = 6, IWDP, ON, SIZE = 10, ZS = 6 };
}

// The viscosity of a run, the template flag VISC of sph_pair: off, the
// report's constant alpha and beta, per-particle coefficients (a switch,
// physics/viscosity_switch.h: the records' ALPHA and BAL), the same
// with the velocity gradient accumulated for the Balsara factor, and the
// pairwise Riemann solver in place of Pi (physics/riemann.h; gases only).
enum ViscosityForm { VISC_OFF = 0, VISC_CONST = 1, VISC_PARTICLE = 2, VISC_BALSARA = 3, VISC_RIEMANN = 4 };

// The heat terms of a run, the template flag HEAT of fill_record and
// sph_pair: a sum of these bits.
enum HeatTerms { HEAT_WALL = 1, HEAT_CONDUCTION = 2 };

// The run's constants of the pair terms.
struct PairTerms {
  const Kernel *kernel;
  double alpha, beta, eps_visc;    // viscosity, eqs. 25-27 (alpha: alpha_max with a switch)
  double beta_scaled = 1.0;        //   per-particle: 1 beta_ij = beta alpha_ij/alpha_max, 0 beta fixed
  double g1, g2, eps_heat;         // wall heating, eqs. 28-30
  double cond_alpha = 0.0;         // conduction (Price 2008): alpha_u
  double cond_wp = 1.0, cond_wv = 0.0;    //   the weights of its signal's pressure and velocity parts
  double astress_eps;              // artificial stress: Gray et al.'s eps (0: off)
  int astress_n;                   //   and the power n of W(r)/W(dp)
  int astress_dp_h = 0;            //   1 (variable h): dp = h/eta, the current spacing
  RiemannTerms riemann;            // the Riemann solver (VISC_RIEMANN)
};

// t . g for a symmetric tensor t (xx yy zz xy xz yz) and a vector g
inline void tdot(const double *t, const double *g, double *out)
{
  out[0] = t[0] * g[0] + t[3] * g[1] + t[4] * g[2];
  out[1] = t[3] * g[0] + t[1] * g[1] + t[5] * g[2];
  out[2] = t[4] * g[0] + t[5] * g[1] + t[2] * g[2];
}

// Fill the record w of a particle from its state. s may be null without
// strength. act: 1 if the particle is in the updated set. HEAT: the heat
// terms on (HeatTerms bits), which read xi and P.
template <int HEAT, int STRENGTH>
MAGI_HOT_INLINE void fill_record(const PairTerms &t, double *w, const double *x, const double *v, double m,
                        double rho, double p, double c, double e, double h, double divv,
                        const double *s, double act)
{
  const double ir = 1.0 / rho;
  for (int k = 0; k < 3; k++) {
    w[rec::X + k] = x[k];
    w[rec::V + k] = v[k];
  }
  w[rec::M] = m;
  w[rec::RHO] = rho;
  w[rec::IRHO] = ir;
  w[rec::VOL] = m * ir;
  w[rec::PR2] = p * ir * ir;
  w[rec::C] = c;
  w[rec::E] = e;
  w[rec::H] = h;
  w[rec::IH] = 1.0 / h;
  if (HEAT & HEAT_WALL) w[rec::XI] = heat_diffusivity(h, c, divv, t.g1, t.g2);
  if (HEAT & HEAT_CONDUCTION) w[rec::P] = p;
  w[rec::ACT] = act;
  if (STRENGTH)
    for (int k = 0; k < 6; k++) w[rec::T + k] = s[k] * ir * ir;
}

// The per-particle viscosity slots of a record (VISC >= 2): the switch's
// alpha_i over alpha_max (1 without a switch) and the Balsara factor f_i
// (1 without the limiter).
inline void fill_viscosity(double *w, double alpha_rel, double balsara)
{
  w[rec::ALPHA] = alpha_rel;
  w[rec::BAL] = balsara;
}

// Fill the artificial-stress record as of a particle: R from its stress
// (physics/artificial_stress.h), its spacing dp and 1/W(dp, h). Fixed h:
// dp = (m/rho0)^(1/d) (rho0 of its EOS; the current density if the EOS has
// none). Variable h (t.astress_dp_h): dp = h/eta, the current spacing of
// the smoothing law (physics/smoothing.h), so dp/h = 1/eta and W(r, h)/W(dp, h)
// does not change under compression; with a fixed spacing, dp would reach 2h
// (W = 0) as h shrinks.
inline void fill_astress(const PairTerms &t, double *as, const double *s, double p, double rho,
                         double m, double rho0, double h, double eta)
{
  as[asr::ON] = artificial_stress(s, p, rho, t.astress_eps, as) ? 1.0 : 0.0;
  if (t.astress_dp_h)
    as[asr::DP] = h / eta;
  else {
    const double vol = m / (rho0 > 0.0 ? rho0 : rho);
    const int d = t.kernel->dimension();
    as[asr::DP] = d == 3 ? std::cbrt(vol) : (d == 2 ? std::sqrt(vol) : vol);
  }
  as[asr::IWDP] = 1.0 / t.kernel->w(as[asr::DP], h);
}

// The solid's contact record (Riemann solver with strength): S and the
// shear impedance sqrt(rho G) (0 without strength: a fluid).
inline void fill_riemann_solid(double *as, const double *s, double rho, double shear)
{
  for (int k = 0; k < 6; k++) as[k] = s[k];
  as[asr::ZS] = std::sqrt(rho * shear);
}

// One interaction a <-> b of two records at squared distance rsq with the
// pair's smoothing length hij: adds to ca (on a) and cb (on b). ra, rb: the
// artificial-stress records (STRENGTH == 2 only). STRENGTH: 0 no deviatoric
// stress, 1 with it, 2 with it and the artificial stress. HEAT: the heat
// terms on (HeatTerms bits: wall heating, conduction). VISC: ViscosityForm.
// CORR (gradient corrected/forces, Bonet & Lok 1999): the stress terms,
// the density rate and the velocity gradient of each side use its
// corrected kernel gradient, g~_ab = M_a^-1 grad_a W_ab on a and g~_ba =
// -M_b^-1 grad_a W_ab on b (M^-1 in the records' MINV slots):
// f_a = m_a m_b (sigma_a/rho_a^2 g~_ab - sigma_b/rho_b^2 g~_ba),
// drho_a = m_b v_ab . g~_ab, L_a = V_b (v_b - v_a) (x) g~_ab and
// de_a = -m_b sigma_a/rho_a^2 : v_ab (x) g~_ab, so the pair still
// conserves momentum and energy exactly; the viscosity, its heating and
// the heat terms keep the plain gradient (a symmetric pair term balanced
// on its own). Not with the Riemann solver or the artificial stress.
// The force on b is
// minus the force on a; the energy rates balance the work of the force
// (conservation to round-off, tests/cpp/test_sph_pair.cpp).
template <int DENS, int VISC, int HEAT, int STRENGTH, int CORR = 0>
MAGI_HOT_INLINE void sph_pair(const PairTerms &t, const double *a, const double *b, double rsq, double hij,
                     double *ca, double *cb, const double *ra, const double *rb)
{
  static_assert(!CORR || (VISC != VISC_RIEMANN && STRENGTH <= 1), "corrected forces: no Riemann solver, no astress");
  const Kernel &kern = *t.kernel;
  const double r = std::sqrt(rsq);
  const double inv_r = 1.0 / r;
  // equal smoothing lengths (the common case) reuse the atom's 1/h
  const double inv_h = a[rec::H] == b[rec::H] ? a[rec::IH] : 1.0 / hij;
  const double fw = kern.grad_over_r_inv(r, inv_r, hij, inv_h);
  const double dx[3] = {a[rec::X] - b[rec::X], a[rec::X + 1] - b[rec::X + 1], a[rec::X + 2] - b[rec::X + 2]};
  const double g[3] = {dx[0] * fw, dx[1] * fw, dx[2] * fw};    // grad_a W_ab
  const double dv[3] = {a[rec::V] - b[rec::V], a[rec::V + 1] - b[rec::V + 1], a[rec::V + 2] - b[rec::V + 2]};
  const double vdotr = dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2];
  const double vdotg = fw * vdotr;
  const double ma = a[rec::M], mb = b[rec::M];
  // the kernel gradients of the two sides: g, or (CORR) M_a^-1 g and
  // M_b^-1 g (g~_ba = -M_b^-1 g: the sign is the pair's, as for g)
  double gca[3], gcb[3];
  if constexpr (CORR) {
    tdot(a + rec::MINV, g, gca);
    tdot(b + rec::MINV, g, gcb);
  }
  const double *ga = CORR ? gca : g, *gb = CORR ? gcb : g;
  const double vdotga = CORR ? dv[0] * ga[0] + dv[1] * ga[1] + dv[2] * ga[2] : vdotg;
  const double vdotgb = CORR ? dv[0] * gb[0] + dv[1] * gb[1] + dv[2] * gb[2] : vdotg;

  // density rate: eq. (24) m_b v_ab . grad W, or eq. (19) rho_a V_b v_ab . grad W
  if (DENS == CONTINUITY_VOLUME) {
    ca[acc::DRHO] += a[rec::RHO] * b[rec::VOL] * vdotga;
    cb[acc::DRHO] += b[rec::RHO] * a[rec::VOL] * vdotgb;
  } else {
    ca[acc::DRHO] += mb * vdotga;
    cb[acc::DRHO] += ma * vdotgb;
  }

  double visc = 0.0;
  if (VISC == VISC_CONST)
    visc = monaghan_pi(vdotr, rsq, hij, 0.5 * (a[rec::C] + b[rec::C]), 0.5 * (a[rec::RHO] + b[rec::RHO]),
                       t.alpha, t.beta, t.eps_visc);
  if ((VISC == VISC_PARTICLE || VISC == VISC_BALSARA) && vdotr < 0.0) {
    // per-particle coefficients: alpha_ij = alpha_max (A_i + A_j)/2, beta
    // scaled alike (Morris & Monaghan's beta/alpha fixed) or fixed, the
    // Balsara factors (f_i + f_j)/2 on the whole term (docs/pair_magi.md)
    const double abar = 0.5 * (a[rec::ALPHA] + b[rec::ALPHA]);
    const double fbar = 0.5 * (a[rec::BAL] + b[rec::BAL]);
    visc = fbar * monaghan_pi(vdotr, rsq, hij, 0.5 * (a[rec::C] + b[rec::C]), 0.5 * (a[rec::RHO] + b[rec::RHO]),
                              t.alpha * abar, t.beta * (1.0 + t.beta_scaled * (abar - 1.0)), t.eps_visc);
  }

  // momentum, eq. (20):
  // f_a = -m_a m_b [(P_a/rho_a^2 + P_b/rho_b^2 + Pi) g - (S_a/rho_a^2 + S_b/rho_b^2) g]
  // With eq. (19)'s density rate the weights are 1/(rho_a rho_b) instead
  // of 1/rho^2 (qa = rho_a/rho_b turns P_a/rho_a^2 into P_a/(rho_a rho_b)):
  // f_a = -V_a V_b (P_a + P_b) g, and de_a = (P_a/rho_a^2) drho_a per
  // particle, so the energy equation matches the density rate at a
  // material interface as eq. (24)'s weights do for eq. (24).
  const double qa = DENS == CONTINUITY_VOLUME ? a[rec::RHO] * b[rec::IRHO] : 1.0;
  const double qb = DENS == CONTINUITY_VOLUME ? b[rec::RHO] * a[rec::IRHO] : 1.0;
  double pa = a[rec::PR2] * qa, pb = b[rec::PR2] * qb;
  double wa, wb;
  // the Riemann solver with strength: the solid's contact (ra, rb: S and
  // the shear impedance) gives the whole force, work and velocity gradient
  constexpr bool RSOLID = VISC == VISC_RIEMANN && STRENGTH;
  double fsol[3] = {0.0, 0.0, 0.0};
  if constexpr (RSOLID) {
    // the contact traction T* = -P* n + t* and velocity v* = U* n + v*_t
    // (physics/riemann.h); g = |g| n, |g| = -fw r:
    // f_a = m_a m_b 2 T*/(rho_a rho_b) |g|,
    // de_a = -m_b 2 T* . (v_a - v*)/(rho_a rho_b) |g|, de_b likewise with
    // (v* - v_b): sum m de + f . (v_a - v_b) = 0 pair by pair; the velocity
    // gradient from the contact velocity: L_a += 2 V_b (v* - v_a) (x) g,
    // L_b += 2 V_a (v_b - v*) (x) g (the standard form when v* is the mean)
    const double n[3] = {-dx[0] * inv_r, -dx[1] * inv_r, -dx[2] * inv_r};
    const RiemannContact st = riemann_solid_pair(
        t.riemann, n, r, a[rec::RHO], a[rec::C], a[rec::P], a + rec::V, a + rec::DSYM, a + rec::WSPIN, a + rec::GP,
        ra, ra[asr::ZS], b[rec::RHO], b[rec::C], b[rec::P], b + rec::V, b + rec::DSYM, b + rec::WSPIN, b + rec::GP, rb,
        rb[asr::ZS]);
    const double ps = 2.0 * a[rec::IRHO] * b[rec::IRHO] * (-fw * r);
    double ts[3], vs[3];
    for (int k = 0; k < 3; k++) {
      ts[k] = -st.p * n[k] + st.t[k];
      vs[k] = st.u * n[k] + st.vt[k];
    }
    double wsa = 0.0, wsb = 0.0;
    for (int k = 0; k < 3; k++) {
      fsol[k] = ma * mb * ps * ts[k];
      wsa += ts[k] * (a[rec::V + k] - vs[k]);
      wsb += ts[k] * (vs[k] - b[rec::V + k]);
    }
    pa = pb = 0.0;
    wa = -ps * wsa;
    wb = -ps * wsb;
    if constexpr (DENS == CONTINUITY_VOLUME) {
      // eq. 19's reversible work, the contact's excess (physics/riemann.h)
      const double x = a[rec::IRHO] * b[rec::IRHO] * (-fw * r) * volume_exchange(n, a[rec::P], ra, b[rec::P], rb, dv);
      wa += x;
      wb -= x;
    }
    const double va2 = 2.0 * a[rec::VOL], vb2 = 2.0 * b[rec::VOL];
    for (int aa = 0; aa < 3; aa++)
      for (int bb = 0; bb < 3; bb++) {
        ca[acc::L + 3 * aa + bb] += vb2 * (vs[aa] - a[rec::V + aa]) * g[bb];
        cb[acc::L + 3 * aa + bb] += va2 * (b[rec::V + aa] - vs[aa]) * g[bb];
      }
  } else if (VISC == VISC_RIEMANN) {
    // the pair pressure P* of the Riemann problem along n = (x_b - x_a)/r
    // in place of P_a/rho_a^2 + P_b/rho_b^2 + Pi (physics/riemann.h):
    // f_a = -m_a m_b 2 P*/(rho_a rho_b) g; de_a = m_b 2 P*/(rho_a rho_b)
    // (v_a - v*) . g, de_b = m_a 2 P*/(rho_a rho_b) (v* - v_b) . g, v* . n = U*
    // (g is along n: (v_a - v*) . g = (u_a - U*) n . g, n . g = -fw r)
    const double n[3] = {-dx[0] * inv_r, -dx[1] * inv_r, -dx[2] * inv_r};
    const RiemannStar st =
        riemann_pair(t.riemann, n, r, a[rec::RHO], a[rec::C], a[rec::P], a + rec::V, a + rec::DSYM, a + rec::GP,
                     b[rec::RHO], b[rec::C], b[rec::P], b + rec::V, b + rec::DSYM, b + rec::GP);
    const double ps = 2.0 * st.p * a[rec::IRHO] * b[rec::IRHO];
    const double ua = a[rec::V] * n[0] + a[rec::V + 1] * n[1] + a[rec::V + 2] * n[2];
    const double ub = b[rec::V] * n[0] + b[rec::V + 1] * n[1] + b[rec::V + 2] * n[2];
    const double ng = -fw * r;
    pa = ps, pb = 0.0;
    wa = ps * (ua - st.u) * ng;
    wb = ps * (st.u - ub) * ng;
    if constexpr (DENS == CONTINUITY_VOLUME) {
      // eq. 19's reversible work, the contact's excess (physics/riemann.h)
      const double x = a[rec::IRHO] * b[rec::IRHO] * ng * volume_exchange(n, a[rec::P], nullptr, b[rec::P], nullptr, dv);
      wa += x;
      wb -= x;
    }
  } else {
    wa = pa * vdotga, wb = pb * vdotgb;    // work terms of eq. (21)
  }
  const double iso = pa + pb + visc;
  const double mm = ma * mb;
  double fa[3] = {-mm * iso * g[0], -mm * iso * g[1], -mm * iso * g[2]};
  if constexpr (CORR)
    for (int k = 0; k < 3; k++) fa[k] = -mm * (pa * ga[k] + pb * gb[k] + visc * g[k]);
  if constexpr (RSOLID)
    for (int k = 0; k < 3; k++) fa[k] = fsol[k];
  // dv (x) g serves the work terms S : (dv (x) g) and the velocity
  // gradient L^ab = sum V_j (v_j - v_i)^a grad^b W_ij (eq. 36), which the
  // stress rate and the Balsara factor read
  constexpr bool GRAD = (STRENGTH || VISC == VISC_BALSARA) && !RSOLID;
  // (CORR: dvg = dv (x) g~ of a, dvgb of b)
  double dvg[9], dvgb[CORR ? 9 : 1];
  if constexpr (GRAD) {
    for (int aa = 0; aa < 3; aa++)
      for (int bb = 0; bb < 3; bb++) dvg[3 * aa + bb] = dv[aa] * ga[bb];
    if constexpr (CORR)
      for (int aa = 0; aa < 3; aa++)
        for (int bb = 0; bb < 3; bb++) dvgb[3 * aa + bb] = dv[aa] * gb[bb];
    const double *dgb = CORR ? dvgb : dvg;
    const double va = a[rec::VOL], vb = b[rec::VOL];
    for (int k = 0; k < 9; k++) {
      ca[acc::L + k] -= vb * dvg[k];
      cb[acc::L + k] -= va * dgb[k];
    }
  }
  if constexpr (STRENGTH && !RSOLID) {
    // (S_a/rho_a^2 + S_b/rho_b^2) g for the force
    double tsum[6], tg[3];
    double taq[6], tbq[6];
    for (int k = 0; k < 6; k++) {
      taq[k] = a[rec::T + k] * qa;
      tbq[k] = b[rec::T + k] * qb;
      tsum[k] = taq[k] + tbq[k];
    }
    const double *ta = taq, *tb = tbq;
    const double sxy = dvg[1] + dvg[3], sxz = dvg[2] + dvg[6], syz = dvg[5] + dvg[7];
    wa -= ta[0] * dvg[0] + ta[1] * dvg[4] + ta[2] * dvg[8] + ta[3] * sxy + ta[4] * sxz + ta[5] * syz;
    if constexpr (CORR) {
      // S_a/rho_a^2 g~_ab - S_b/rho_b^2 g~_ba, and b's work with its own g~
      double tgb[3];
      tdot(taq, ga, tg);
      tdot(tbq, gb, tgb);
      for (int k = 0; k < 3; k++) fa[k] += mm * (tg[k] + tgb[k]);
      const double bxy = dvgb[1] + dvgb[3], bxz = dvgb[2] + dvgb[6], byz = dvgb[5] + dvgb[7];
      wb -= tb[0] * dvgb[0] + tb[1] * dvgb[4] + tb[2] * dvgb[8] + tb[3] * bxy + tb[4] * bxz + tb[5] * byz;
    } else {
      tdot(tsum, g, tg);
      for (int k = 0; k < 3; k++) fa[k] += mm * tg[k];
      wb -= tb[0] * dvg[0] + tb[1] * dvg[4] + tb[2] * dvg[8] + tb[3] * sxy + tb[4] * sxz + tb[5] * syz;
    }
    if (STRENGTH == 2 && ra[asr::ON] + rb[asr::ON] > 0.0) {
      // artificial stress (Gray, Monaghan and Swift 2001, eq. 4.10): the
      // pair's R_a + R_b weighted by f^n, f = W(r)/W(dp), repels particles
      // that tension pulls closer than their spacing; its work, split
      // half and half, keeps the total energy conserved. (A pair of two
      // particles without tension has R = 0: skipped.)
      const double iwd = ra[asr::DP] == rb[asr::DP] && a[rec::H] == b[rec::H]
          ? ra[asr::IWDP]    // the common case: the particle's own 1/W(dp)
          : 1.0 / kern.w(0.5 * (ra[asr::DP] + rb[asr::DP]), hij);
      const double fr = kern.w(r, hij) * iwd;
      double fn = fr;
      for (int k = 1; k < t.astress_n; k++) fn *= fr;
      double tr[6], trg[3];
      for (int k = 0; k < 6; k++) tr[k] = (ra[k] + rb[k]) * fn;
      tdot(tr, g, trg);
      for (int k = 0; k < 3; k++) fa[k] += mm * trg[k];
      const double was =
          -0.5 * (tr[0] * dvg[0] + tr[1] * dvg[4] + tr[2] * dvg[8] + tr[3] * sxy + tr[4] * sxz + tr[5] * syz);
      wa += was;
      wb += was;
    }
  }
  for (int k = 0; k < 3; k++) {
    ca[acc::F + k] += fa[k];
    cb[acc::F + k] -= fa[k];
  }

  // energy, eq. (21) with viscous heating:
  // de_a = m_b [sigma_a/rho_a^2 : v_ab (x) g + Pi/2 v_ab . g]
  const double vh = 0.5 * visc * vdotg;
  ca[acc::DE] += mb * (wa + vh);
  cb[acc::DE] += ma * (wb + vh);

  if (HEAT & HEAT_WALL) {
    // eq. (28) with the missing m_j restored (physics notes)
    const double hp = heat_pair(0.5 * (a[rec::XI] + b[rec::XI]), 0.5 * (a[rec::RHO] + b[rec::RHO]), fw * rsq,
                                rsq, hij, t.eps_heat);
    ca[acc::DE] += mb * hp * (a[rec::E] - b[rec::E]);
    cb[acc::DE] += ma * hp * (b[rec::E] - a[rec::E]);
  }
  if (HEAT & HEAT_CONDUCTION) {
    // Price's artificial conductivity (physics/conduction.h); |grad W| = -fw r
    const double rhobar = 0.5 * (a[rec::RHO] + b[rec::RHO]);
    const double vs = conduction_signal(a[rec::P], b[rec::P], rhobar, vdotr, inv_r, t.cond_wp, t.cond_wv);
    const double kc = conduction_pair(t.cond_alpha, vs, rhobar, -fw * r);
    ca[acc::DE] += mb * kc * (a[rec::E] - b[rec::E]);
    cb[acc::DE] += ma * kc * (b[rec::E] - a[rec::E]);
  }
}

}    // namespace magi

#endif
