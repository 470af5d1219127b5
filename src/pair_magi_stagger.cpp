/* ----------------------------------------------------------------------
   MAGI-SPH: pair_style magi, the time-centred step of the updated-
   Lagrangian solver (fix magi/leapfrog scheme staggered, issue 17).

   Why: the default scheme advances rho, e, S by forward Euler with the last
   force's rates before the force and corrects them after (Heun); no force
   sees the corrected S, and on the oscillator v' = -s, s' = k v that
   amplifies every mode by 1 + (omega dt)^4 / 4 per step (docs/validation.md,
   "The TL option finished", item 1). Here, as formulation total does
   (pair_magi_tl.cpp, TL.10), the state advances with the step's half-step
   velocities before the force that uses it: the leap-frog of (x, S) is
   then Stormer-Verlet.

   The step (ST.1-ST.4), at the force of step n+1, after the drift
   x^{n+1} = x^n + dt vh (vh = v^{n+1/2}):
   ST.1 one pass of the solver's own pair terms (sph_pair, the force loop's
        template, mirror images and threads included) at the midpoint
        geometry x^{n+1/2} = x^{n+1} - dt/2 vh with the velocities vh and
        the midpoint state predicted by the integrator (rhoh, eh, sh: the
        state plus dt/2 times the last force's rates, its EOS): the step's
        continuity rate drho^h, velocity gradient L^h and energy rate de^h.
   ST.2 rho^{n+1} = rho^n + dt drho^h; S^{n+1} = S^n + dt Sdot(L^h, S^{n+1/2})
        (the Jaumann rate, midpoint in S), then the plastic return.
   ST.3 e^{n+1} = e^n + dt de^h with the predicted pressure and stress work
        replaced by the time-centred one: the pair's pressure work is
        exactly (P_a/rho_a^2) drho_a in both continuity forms (sph_pair.h,
        eqs. 19, 21, 24), its stress work (S_a/rho_a) : L_a in eq. (19)'s
        form (eq. (24)'s: to the density's variation over the support), so
        de = de^h + ((P^n + P^{n+1})/2/rho_m^2 - P^h/rho^h^2) drho^h
        + (S^{n+1/2} - S^h) : L^h / rho^h, rho_m = (rho^n + rho^{n+1})/2,
        P^{n+1} predicted from e^n + dt de (P^n in the work), then
        corrected once, as advance_total.
   ST.4 the EOS, failure and damage (material.h) on the new state; then the
        usual force loop, whose rates serve the energy guard, the outputs
        and the next step's predictor only.
   Viscosity (Pi) and the heat terms are in de^h at the midpoint.
------------------------------------------------------------------------- */

#include "pair_magi.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace magi;

namespace {
// the columns of the saved state of step n: rho, e, P, c, S
constexpr int SV_RHO = 0, SV_E = 1, SV_P = 2, SV_C = 3, SV_S = 4, SV_SIZE = 10;
}    // namespace

/* ----------------------------------------------------------------------
   fix magi/leapfrog scheme staggered: the options the step supports (the
   ones refused would need their own midpoint passes)
------------------------------------------------------------------------- */

void PairMagi::stagger_init() const
{
  const char *head = "fix magi/leapfrog scheme staggered";
  if (total())
    error->all(FLERR, "{} with formulation total is not supported: that formulation has its own "
               "time-centred step; use scheme centred", head);
  if (set.density == SUMMATION)
    error->all(FLERR, "{} with density summation is not supported; use density continuity", head);
  if (variable_h())
    error->all(FLERR, "{} with smoothing density is not supported; use fixed h", head);
  if (set.riemann) error->all(FLERR, "{} with viscosity riemann is not supported", head);
  if (set.gradient) error->all(FLERR, "{} with gradient corrected is not supported", head);
  if (selection) error->all(FLERR, "{} with activity on is not supported; use activity off", head);
}

/* ----------------------------------------------------------------------
   ST.1-ST.4 (top of the file) for the atoms of st_group; the integrator
   set vhalf, x^{n+1} and the predicted midpoint state rhoh, eh, sh
------------------------------------------------------------------------- */

void PairMagi::stagger_advance()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const double dt = st_dt, dth = 0.5 * dt;
  st_dt = 0.0;    // one force per announced step
  for (const auto &pl : mirror.planes)
    if (pl.w != 0.0)
      error->all(FLERR, "fix magi/leapfrog scheme staggered with a moving fix magi/mirror plane is not supported");
  if (atom->nmax > nmax_st) {
    nmax_st = atom->nmax;
    memory->destroy(st_save);
    memory->destroy(st_xmid);
    memory->create(st_save, nmax_st, SV_SIZE, "pair:st_save");
    memory->create(st_xmid, nmax_st, 3, "pair:st_xmid");
  }
  const bool strength = material->count_strength() > 0, failure = material->any_failure();
  const int *mask = atom->mask;
  double **x = atom->x, **s = avec->s, **vh = avec->vhalf, **vgrad = avec->vgrad;
  double *rho = avec->rho, *e = avec->e, *p = avec->p, *cs = avec->cs;
  double *drho = avec->drho, *de = avec->de;
  const double *rhoh = avec->rhoh, *eh = avec->eh;
  double **sh = avec->sh;
  const int nthr = threads_for(nlocal);

  // the state of step n aside; the midpoint prediction in its place
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthr) schedule(static) if (nthr > 1)
#endif
  for (int i = 0; i < nlocal; i++) {
    double *sv = st_save[i];
    sv[SV_RHO] = rho[i];
    sv[SV_E] = e[i];
    sv[SV_P] = p[i];
    sv[SV_C] = cs[i];
    for (int k = 0; k < 6; k++) sv[SV_S + k] = strength ? s[i][k] : 0.0;
    if (!(mask[i] & st_group)) continue;
    rho[i] = rhoh[i];
    e[i] = eh[i];
    if (strength)
      for (int k = 0; k < 6; k++) s[i][k] = sh[i][k];
    material->update_eos(i);
  }
  comm_stage = COMM_TL_VH;
  comm->forward_comm(this, 3);
  comm_stage = COMM_STATE;
  comm->forward_comm(this);
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 3; k++) st_xmid[i][k] = x[i][k] - dth * vh[i][k];

  // ST.1: the force loop itself on the midpoint records (its force is not
  // used; its pair counts are the force loop's alone)
  const bigint nc = npair_computed, ns = npair_skipped;
  records.xsrc = st_xmid;
  records.vsrc = vh;
  eval_dispatch();
  records.xsrc = records.vsrc = nullptr;
  npair_computed = nc;
  npair_skipped = ns;
  // ghosts' shares to their owners: f, drho, de (the atom style's reverse
  // fields) and L (the pair's)
  const bool newton = force->newton_pair;
  if (newton) {
    comm->reverse_comm();
    if (gradient_on()) comm->reverse_comm(this);
  }

  // ST.2-ST.4 per atom
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthr) schedule(static) if (nthr > 1)
#endif
  for (int i = 0; i < nlocal; i++) {
    const double *sv = st_save[i];
    const double rho_pred = rho[i], p_pred = p[i];
    double s_pred[6];
    for (int k = 0; k < 6; k++) {
      s_pred[k] = strength ? s[i][k] : 0.0;
      if (strength) s[i][k] = sv[SV_S + k];
    }
    rho[i] = sv[SV_RHO];
    e[i] = sv[SV_E];
    p[i] = sv[SV_P];
    cs[i] = sv[SV_C];
    if (!(mask[i] & st_group)) continue;
    const double drhoh = drho[i], deh = de[i];
    rho[i] += dt * drhoh;
    double depsp = 0.0, swork = 0.0;
    if (strength) {
      // ST.2: midpoint in S of the Jaumann rate at L^h (vgrad holds it)
      double ds[6], smid[6];
      material->stress_rate(i, s[i], ds);
      for (int k = 0; k < 6; k++) smid[k] = s[i][k] + dth * ds[k];
      material->stress_rate(i, smid, ds);
      for (int k = 0; k < 6; k++) s[i][k] += dt * ds[k];
      const double before = avec->epsp[i];
      material->plastic_return(i, s[i], avec->epsp[i], dt);    // eq. (39)
      depsp = avec->epsp[i] - before;
      // (S^{n+1/2} - S^h) : L^h, S symmetric (xx yy zz xy xz yz)
      const double *L = vgrad[i];
      double ds_c[6];
      for (int k = 0; k < 6; k++) ds_c[k] = 0.5 * (sv[SV_S + k] + s[i][k]) - s_pred[k];
      swork = ds_c[0] * L[0] + ds_c[1] * L[4] + ds_c[2] * L[8] + ds_c[3] * (L[1] + L[3]) +
          ds_c[4] * (L[2] + L[6]) + ds_c[5] * (L[5] + L[7]);
      swork /= rho_pred;
    }
    // ST.3: the rate without the predicted pressure work, then the
    // trapezoid in P at the midpoint density
    const double base = deh - p_pred / (rho_pred * rho_pred) * drhoh + swork;
    const double rm = 0.5 * (sv[SV_RHO] + rho[i]), wrho = drhoh / (rm * rm);
    const double e0 = sv[SV_E], pn = sv[SV_P];
    e[i] = e0 + dt * (base + pn * wrho);
    material->update_eos(i);
    e[i] = e0 + dt * (base + 0.5 * (pn + p[i]) * wrho);
    material->update_eos(i);    // ST.4
    if (failure) material->check_failure(i, depsp, dt);
  }
  // the force loop starts from cleared rates (as Verlet's force_clear)
  const int nclear = newton ? nall : nlocal;
  for (int i = 0; i < nclear; i++) {
    double *fi = atom->f[i];
    fi[0] = fi[1] = fi[2] = 0.0;
  }
  avec->force_clear(0, sizeof(double) * nclear);
}
