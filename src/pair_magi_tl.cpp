/* ----------------------------------------------------------------------
   MAGI-SPH: pair_style magi formulation total, the total-Lagrangian SPH
   solid (physics/total_lagrangian.h, equations TL.1-TL.8 there).

   The reference configuration is each atom's X0 and V0 = m/rho at the
   first setup of a run that finds them unset (atom_style magi fields x0,
   v0, with n0, the number of its reference neighbours then). The reference
   pairs are the pairs of LAMMPS's half list whose reference distance is
   within the kernel support; an atom that finds fewer than n0 of them has
   a reference pair stretched out of the list: the run stops. The other
   pairs of the list are ignored (no contact inside a TL body).

   Pass 1 sums M, (x_b - x_a) (x) g, (v_b - v_a) (x) g and, at a step's
   force, (vh_b - vh_a) (x) g of the half-step velocities over the
   reference pairs; ghosts' shares return to their owners. Per owned atom:
   L0 = M^{-1}, F, Fdot, and, at a step's force, the step itself (below);
   P = J sigma F^{-T}, the elastic power V0 P : Fdot / m into de (the
   energy guard's balance at the velocities the force saw). Q = P L0, F, rho
   and c go to the ghosts. Pass 2: the forces TL.5, the Monaghan viscosity
   of today's Pi term on the current geometry of the reference pairs (with
   its heating), and the hourglass control TL.7 (its power booked as heat,
   TL.8).

   The step (time-centred, TL.10): with F fixed by the reference sums, the
   half-step velocities give the step's change of F exactly, dF = dt Fdot^h
   = F^{n+1} - F^n. The velocity gradient of the step is L^h = Fdot^h
   (F^{n+1/2})^{-1}; S advances over dt with the Jaumann rate of L^h
   (midpoint in S), then the plastic return; rho = m / (V0 det F); e gains
   the work V0 (P^n + P^{n+1}) : dF / 2 / m (the predicted P^{n+1} where the
   EOS depends on e). For a linear elastic solid the stress is then a
   function of the positions and the leap-frog of x, v is symplectic: no
   energy grows at any step size, where the predictor-corrector of the
   integrator (Heun's method on rho, e, S) amplified every mode by
   1 + (omega dt)^4 / 4 per step. The integrator integrates only the heat.
------------------------------------------------------------------------- */

#include "pair_magi.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "update.h"

#include "physics/tl_quadratic.h"
#include "physics/total_lagrangian.h"
#include "physics/viscosity.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace LAMMPS_NS;
using namespace magi;

// the columns of the pass-1 sums (pair_magi.h): M, A = sum V0 dx (x) g, B =
// sum V0 dv (x) g, C = sum V0 dvh (x) g of the half-step velocities, count;
// with fit quadratic the moments sum V0 W P P^T and the raw sums V0 W dx (x)
// P, dv (x) P, dvh (x) P in their place. The pass-2 records: Q = P L0 (R =
// P C of the fit), F, rho, c

/* ----------------------------------------------------------------------
   the restrictions that need the other styles (the keyword conflicts are
   refused at parse: MagiPairSettings::check_total)
------------------------------------------------------------------------- */

void PairMagi::init_total()
{
  if (selection)
    error->all(FLERR, "pair_style magi formulation total with fix magi/leapfrog activity on is not supported; "
                      "use activity off");
  // periodic dimensions: X0_a - X0_b by the minimum image (a box that does
  // not change shape)
  if (domain->box_change && (domain->xperiodic || domain->yperiodic || (dimension == 3 && domain->zperiodic)))
    error->all(FLERR, "pair_style magi formulation total: a periodic box that changes is not supported");
  periodic_ref = domain->xperiodic || domain->yperiodic || (dimension == 3 && domain->zperiodic);
}

/* ----------------------------------------------------------------------
   at every setup: the reference of the atoms that have none (X0 = x,
   V0 = m/rho), its copy on the ghosts, and their reference neighbour count
------------------------------------------------------------------------- */

void PairMagi::setup_total()
{
  for (const auto &pl : mirror.planes)
    if (pl.w != 0.0)
      error->all(FLERR, "pair_style magi formulation total: a moving plane of fix magi/mirror (vel {}) is "
                        "not supported; its planes must be at rest", pl.w);
  double **x = atom->x, **x0 = avec->x0;
  double *v0 = avec->v0;
  const int nlocal = atom->nlocal;
  std::vector<int> fresh(nlocal, 0);
  for (int i = 0; i < nlocal; i++)
    if (v0[i] == 0.0) {
      for (int k = 0; k < 3; k++) x0[i][k] = x[i][k];
      v0[i] = atom->rmass[i] / avec->rho[i];
      fresh[i] = 1;
    }
  comm_stage = COMM_TL_REF;
  comm->forward_comm(this);
  comm_stage = COMM_STATE;
  grow_total();
  hourglass_setup();
  // the count of pass 1's sums
  force->newton_pair ? total_sums<1>() : total_sums<0>();
  for (int i = 0; i < nlocal; i++)
    if (fresh[i]) avec->n0[i] = tlsum[i][TS_N];
}

/* ----------------------------------------------------------------------
   k G of the hourglass term for the CFL law (TL.9): T_a summed over the
   reference pairs in the columns of pass 1's sums (their reverse
   communication), the largest k G over all atoms
------------------------------------------------------------------------- */

void PairMagi::hourglass_setup()
{
  tl_hgk = 0.0;
  if (!(set.hourglass > 0.0)) return;
  if (hg_potential()) {
    // M of TLH.1 per type: the reference P-wave modulus
    tl_hgmod.assign(atom->ntypes + 1, 0.0);
    for (int t = 1; t <= atom->ntypes; t++) {
      tl_hgmod[t] = material->reference_modulus(t);
      if (!(tl_hgmod[t] > 0.0))
        error->all(FLERR, "pair_style magi formulation total hgform potential: type {} has no reference density "
                          "(its EOS {}); use hgform projected", t, material->words_of(t));
    }
  }
  const double *v0 = avec->v0, *h = avec->h;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const bool newton = force->newton_pair;
  for (int i = 0; i < nall; i++)
    for (int c = 0; c < nsum_tl; c++) tlsum[i][c] = 0.0;
  for_each_reference_pair([&](int i, int j, const double *D, double R, double hij) {
    if (!(R > 0.0)) return;
    const double w = kernel.w(R, hij);
    tl_add_hourglass_tensor(D, R, w, v0[j], tlsum[i]);
    if (newton || j < nlocal) tl_add_hourglass_tensor(D, R, w, v0[i], tlsum[j]);
  });
  if (!mirror.empty()) total_image_hourglass_tensor(newton);
  if (newton) {
    comm_stage = COMM_TL_SUM;
    comm->reverse_comm(this);
    comm_stage = COMM_STATE;
  }
  double kmax = 0.0;
  // TLH: the potential's spring acts in every direction (tr T), TL.7's
  // along the pair (the largest eigenvalue of T)
  const bool hgp = hg_potential();
  for (int i = 0; i < nlocal; i++) {
    const double *T = tlsum[i];
    kmax = std::max(kmax, hgp ? 0.5 * h[i] * h[i] * (T[0] + T[1] + T[2]) : tl_hourglass_stiffness(T, h[i]));
  }
  MPI_Allreduce(&kmax, &tl_hgk, 1, MPI_DOUBLE, MPI_MAX, world);
  // T's sums end in another order on another decomposition (the ghosts'
  // shares come last): k to single precision, so that the step, and the
  // run, are the same on any number of ranks
  tl_hgk = static_cast<double>(static_cast<float>(tl_hgk)) * set.hourglass;
  if (comm->me == 0)
    utils::logmesg(lmp, "pair_style magi formulation total: hourglass {} stiffens the CFL signal speed to c x {:.4g}\n",
                   set.hourglass, std::sqrt(1.0 + tl_hgk));
}

void PairMagi::grow_total()
{
  if (atom->nmax <= nmax_tl && nsum_tl == tl_nsum()) return;
  nmax_tl = atom->nmax;
  nsum_tl = tl_nsum();
  memory->destroy(tlsum);
  memory->destroy(tlqf);
  memory->destroy(tlpow);
  memory->destroy(tlaux);
  memory->create(tlsum, nmax_tl, nsum_tl, "pair:tlsum");
  memory->create(tlaux, nmax_tl, TL_AUX, "pair:tlaux");
  memory->create(tlqf, nmax_tl, TL_QF, "pair:tlqf");
  memory->create(tlpow, nmax_tl, "pair:tlpow");
  for (int i = 0; i < nmax_tl; i++) tlpow[i] = 0.0;
}

/* ----------------------------------------------------------------------
   a reference pair: D = X0_j - X0_i, its length R and the pair's h;
   false where the reference distance is outside the kernel support
------------------------------------------------------------------------- */

bool PairMagi::reference_pair(int i, int j, double *D, double &R, double &hij) const
{
  double **x0 = avec->x0;
  const double *h = avec->h;
  for (int k = 0; k < 3; k++) D[k] = x0[j][k] - x0[i][k];
  if (periodic_ref) domain->minimum_image(D);
  const double R2 = D[0] * D[0] + D[1] * D[1] + D[2] * D[2];
  hij = 0.5 * (h[i] + h[j]);
  const double s = kernel.support() * hij;
  if (R2 >= s * s) return false;
  R = std::sqrt(R2);
  return true;
}

/* ----------------------------------------------------------------------
   pass 1: M (TL.1) and the raw sums of F and Fdot (TL.2, TL.3) before
   their right factor L0, and the reference-pair count, ghosts' included
------------------------------------------------------------------------- */

template <int NEWTON> void PairMagi::total_sums()
{
  double **x = atom->x, **v = atom->v, **vh = avec->vhalf;
  const bool step = tl_dt > 0.0;
  const double *v0 = avec->v0;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < (NEWTON ? nall : nlocal); i++)
    for (int c = 0; c < nsum_tl; c++) tlsum[i][c] = 0.0;
  const bool quad = tl_quadratic();
  const int nb = tlq_size(dimension);
  for_each_reference_pair([&](int i, int j, const double *D, double R, double hij) {
    double *si = tlsum[i];
    const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
    const double dv[3] = {v[j][0] - v[i][0], v[j][1] - v[i][1], v[j][2] - v[i][2]};
    double dvh[3] = {0.0, 0.0, 0.0};
    if (step)
      for (int k = 0; k < 3; k++) dvh[k] = vh[j][k] - vh[i][k];
    const bool upd_j = NEWTON || j < nlocal;
    if (quad) {
      // TLQ.1: b's share of a's fit with P(D), a's of b's with P(-D) and
      // the differences reversed
      double Pab[TLQ_NB], Pba[TLQ_NB];
      tlq_basis(D, dimension, Pab);
      tlq_reverse(Pab, dimension, nb, Pba);
      const double w = kernel.w(R, hij);
      tlq_add_side(Pab, nb, w * v0[j], w * v0[j], d, dv, dvh, step, si);
      si[TS_N] += 1.0;
      if (upd_j) {
        tlq_add_side(Pba, nb, w * v0[i], -w * v0[i], d, dv, dvh, step, tlsum[j]);
        tlsum[j][TS_N] += 1.0;
      }
      return;
    }
    const double fw = kernel.grad_over_r(R, hij);
    // g_ab = grad_a W = (X_a - X_b) W'/R; for b the pair's sums are the
    // same products: (X_a - X_b) (x) g_ba = D (x) g_ab
    const double g[3] = {-D[0] * fw, -D[1] * fw, -D[2] * fw};
    tl_add_side(D, d, dv, dvh, g, v0[j], step, si);
    si[TS_N] += 1.0;
    if (upd_j) {
      tl_add_side(D, d, dv, dvh, g, v0[i], step, tlsum[j]);
      tlsum[j][TS_N] += 1.0;
    }
  });
  if (!mirror.empty()) total_image_sums(NEWTON, step);
  if (NEWTON) {
    comm_stage = COMM_TL_SUM;
    comm->reverse_comm(this);
    comm_stage = COMM_STATE;
  }
}

/* ---------------------------------------------------------------------- */

void PairMagi::compute_total()
{
  grow_total();
  const bool newton = force->newton_pair;
  const double dt = tl_dt;
  if (dt > 0.0) {
    // the ghosts' half-step velocities (pass 1's C)
    comm_stage = COMM_TL_VH;
    comm->forward_comm(this, 3);
    comm_stage = COMM_STATE;
  }
  newton ? total_sums<1>() : total_sums<0>();
  tl_dt = 0.0;    // one force per announced step
  for (double &fn : image_fn) fn = 0.0;    // the images' forces of pass H and 2

  const int nlocal = atom->nlocal;
  const bool strength = material->count_strength() > 0;
  double **vgrad = avec->vgrad, **s = avec->s;
  double *drho = avec->drho, *de = avec->de;
  const double *rho = avec->rho;
  const double *p = avec->p, *v0 = avec->v0, *n0 = avec->n0, *rmass = atom->rmass;
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  const bool quad = tl_quadratic(), hgp = hg_potential();
  const int nb = tlq_size(dimension);
  for (int i = 0; i < nlocal; i++) {
    const double *si = tlsum[i];
    if (si[TS_N] < n0[i])
      error->one(FLERR,
                 "pair_style magi formulation total: atom {} lost {} of its {} reference neighbours "
                 "(stretched out of the neighbor list): raise the neighbor skin",
                 atom->tag[i], static_cast<int>(n0[i] - si[TS_N]), static_cast<int>(n0[i]));
    double L0[9], Cq[3 * TLQ_NB], F[9], Fdot[9], Fdoth[9], L[9], P[9];
    if (quad) {
      if (!tlq_fit_rows(si + TS_QM, nb, dimension, Cq))
        error->one(FLERR,
                   "pair_style magi formulation total fit quadratic: atom {} has reference neighbours ({}) "
                   "that do not span the quadratic fields (a thin row or a corner): use fit linear or a larger h",
                   atom->tag[i], static_cast<int>(si[TS_N]));
      tlq_apply(si + TS_QA, Cq, nb, dimension, true, F);
      tlq_apply(si + TS_QB, Cq, nb, dimension, false, Fdot);
      if (dt > 0.0) tlq_apply(si + TS_QC, Cq, nb, dimension, false, Fdoth);
    } else {
      if (!tl_correction(si + TS_M, dimension, L0))
        error->one(FLERR,
                   "pair_style magi formulation total: atom {} has too few reference neighbours off one "
                   "line ({}) to invert its correction M",
                   atom->tag[i], static_cast<int>(si[TS_N]));
      tl_apply(si + TS_A, L0, dimension, true, F);
      tl_apply(si + TS_B, L0, dimension, false, Fdot);
      if (dt > 0.0) tl_apply(si + TS_C, L0, dimension, false, Fdoth);
    }
    if (dt > 0.0) advance_total(i, dt, Fdoth, F);
    const double J = tl_first_piola(F, p[i], strength ? s[i] : zero, P);
    if (!(J > 0.0))
      error->one(FLERR, "pair_style magi formulation total: atom {} has det F = {} <= 0 (an inverted neighbourhood)",
                 atom->tag[i], J);
    if (dt > 0.0) {
      // the step's rate of strain stays in vgrad (the Jaumann rate and the
      // return used it); drho reports the same rate
      for (int c = 0; c < 9; c++) L[c] = vgrad[i][c];
    } else {
      tl_velocity_gradient(Fdot, F, L);
      for (int c = 0; c < 9; c++) vgrad[i][c] = L[c];
    }
    drho[i] += -rho[i] * (L[0] + L[4] + L[8]);
    // TL.6 at the velocities the force saw: with the forces of TL.5 it sums
    // to zero over the atoms (the energy guard's balance); the step's e
    // gained its own time-centred work in advance_total
    tlpow[i] = v0[i] * tl_power(P, Fdot) / rmass[i];
    de[i] += tlpow[i];
    if (hgp) {
      // Q waits for T of the hourglass potential (below)
      double *xi = tlaux[i];
      for (int c = 0; c < 9; c++) xi[TX_P + c] = P[c], xi[TX_FDOT + c] = Fdot[c];
      for (int c = 0; c < (quad ? 3 * nb : 9); c++) xi[TX_CORR + c] = quad ? Cq[c] : L0[c];
    } else if (quad)
      tlq_response(P, Cq, nb, dimension, tlqf[i] + TQ_Q);
    else
      tl_apply(P, L0, 3, false, tlqf[i] + TQ_Q);
    for (int c = 0; c < 9; c++) tlqf[i][TQ_F + c] = F[c];
    tlqf[i][TQ_RHO] = rho[i];
    tlqf[i][TQ_C] = avec->cs[i];
  }
  if (hgp) {
    // the ghosts' F, then T = dU_HG/dF (TLH) and the direct forces; Q from
    // P + T / V0, the power T : Fdot into de
    comm_stage = COMM_TL_QF;
    comm->forward_comm(this);
    comm_stage = COMM_STATE;
    hourglass_potential(newton);
    for (int i = 0; i < nlocal; i++) {
      const double *xi = tlaux[i];
      double Pt[9];
      for (int c = 0; c < 9; c++) Pt[c] = xi[TX_P + c] + xi[TX_T + c] / v0[i];
      de[i] += tl_power(xi + TX_T, xi + TX_FDOT) / rmass[i];
      if (quad)
        tlq_response(Pt, xi + TX_CORR, nb, dimension, tlqf[i] + TQ_Q);
      else
        tl_apply(Pt, xi + TX_CORR, 3, false, tlqf[i] + TQ_Q);
    }
  }
  comm_stage = COMM_TL_QF;
  comm->forward_comm(this);
  comm_stage = COMM_STATE;
  newton ? total_forces<1>() : total_forces<0>();
  if (!mirror.empty()) total_image_forces(newton);
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   the step of atom i over dt (TL.10, top of the file): F = F^{n+1} from the
   positions, Fdoth of the half-step velocities gives dF; S, rho, e, P
   and c of the atom advance to t^{n+1}, then failure and damage on them
------------------------------------------------------------------------- */

void PairMagi::advance_total(int i, double dt, const double *Fdoth, const double *F)
{
  const bool strength = material->count_strength() > 0;
  double **s = avec->s;
  double *rho = avec->rho, *e = avec->e;
  const double *v0 = avec->v0, *rmass = atom->rmass;
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  double dF[9], Fn[9], Fm[9], Pn[9], Pp[9], Lh[9];
  for (int c = 0; c < 9; c++) {
    dF[c] = dt * Fdoth[c];
    Fn[c] = F[c] - dF[c];
    Fm[c] = F[c] - 0.5 * dF[c];
  }
  // P^n: the state the step starts from (p^n of the last EOS call)
  tl_first_piola(Fn, avec->p[i], strength ? s[i] : zero, Pn);
  tl_velocity_gradient(Fdoth, Fm, Lh);
  for (int c = 0; c < 9; c++) avec->vgrad[i][c] = Lh[c];
  double depsp = 0.0;
  if (strength) {
    // midpoint in S of the Jaumann rate at the step's L^h (eqs. 35-38)
    double ds[6], smid[6];
    material->stress_rate(i, s[i], ds);
    for (int k = 0; k < 6; k++) smid[k] = s[i][k] + 0.5 * dt * ds[k];
    material->stress_rate(i, smid, ds);
    for (int k = 0; k < 6; k++) s[i][k] += dt * ds[k];
    const double before = avec->epsp[i];
    material->plastic_return(i, s[i], avec->epsp[i], dt);    // eq. (39)
    depsp = avec->epsp[i] - before;
  }
  const double J = tl_inverse(F, Fn);    // Fn: scratch from here
  if (!(J > 0.0))
    error->one(FLERR, "pair_style magi formulation total: atom {} has det F = {} <= 0 (an inverted neighbourhood)",
               atom->tag[i], J);
  rho[i] = rmass[i] / (v0[i] * J);
  // e: the trapezoidal work of the step, with the predicted P^{n+1} (exact
  // where the EOS does not depend on e)
  const double e0 = e[i], vm = v0[i] / rmass[i];
  e[i] = e0 + vm * tl_power(Pn, dF);
  material->update_eos(i);
  tl_first_piola(F, avec->p[i], strength ? s[i] : zero, Pp);
  for (int c = 0; c < 9; c++) Pp[c] = 0.5 * (Pn[c] + Pp[c]);
  e[i] = e0 + vm * tl_power(Pp, dF);
  material->update_eos(i);
  // failure and damage on the state the force sees (material.h)
  if (material->any_failure()) material->check_failure(i, depsp, dt);
}

/* ----------------------------------------------------------------------
   pass 2: the pair forces TL.5, the viscosity and the hourglass control;
   ghosts' forces and heating return by LAMMPS's reverse communication
------------------------------------------------------------------------- */

template <int NEWTON> void PairMagi::total_forces()
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double *v0 = avec->v0, *rmass = atom->rmass;
  double *de = avec->de;
  const int nlocal = atom->nlocal;
  const bool visc = set.viscosity != 0, hg = set.hourglass > 0.0 && !hg_potential();
  const bool quad = tl_quadratic();
  const int nb = tlq_size(dimension);
  for_each_reference_pair([&](int i, int j, const double *D, double R, double hij) {
    const bool upd_j = NEWTON || j < nlocal;
    const double *qi = tlqf[i], *qj = tlqf[j];
    double fp[3];
    if (quad) {
      double Pab[TLQ_NB], Pba[TLQ_NB];
      tlq_basis(D, dimension, Pab);
      tlq_reverse(Pab, dimension, nb, Pba);
      tlq_pair_force(qi + TQ_Q, qj + TQ_Q, Pab, Pba, nb, v0[i] * v0[j] * kernel.w(R, hij), fp);
    } else {
      const double fw = kernel.grad_over_r(R, hij);
      const double g[3] = {-D[0] * fw, -D[1] * fw, -D[2] * fw};
      tl_pair_force(qi + TQ_Q, qj + TQ_Q, g, v0[i] * v0[j], fp);
    }
    const double dx[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
    const double vij[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
    // m_i de_i + m_j de_j of the pair, half each
    const double heat = (visc || hg) ? tl_pair_dissipation(i, j, qj + TQ_F, D, R, hij, dx, vij, 1.0, fp) : 0.0;
    for (int k = 0; k < 3; k++) f[i][k] += fp[k];
    de[i] += 0.5 * heat / rmass[i];
    if (upd_j) {
      for (int k = 0; k < 3; k++) f[j][k] -= fp[k];
      de[j] += 0.5 * heat / rmass[j];
    }
  });
}

/* ----------------------------------------------------------------------
   the dissipative terms of a reference pair a-b at weight w (1 for a
   pair, 1/2 for an image's view, b then the image's real atom and Fb the
   image's F; dx = x_a - x_b', vij = v_a - v_b'): the Monaghan viscosity on
   the current geometry, f_a = -w m_a m_b Pi grad_a W, and the projected
   hourglass term TL.7, added to fp; returns their heat -f_a . vij >= 0
   for the viscosity (TL.8 for the hourglass term)
------------------------------------------------------------------------- */

double PairMagi::tl_pair_dissipation(int a, int b, const double *Fb, const double *D, double R, double hij,
                                     const double *dx, const double *vij, double w, double *fp) const
{
  const double *qa = tlqf[a], *qb = tlqf[b], *v0 = avec->v0, *rmass = atom->rmass;
  const PairTerms &pt = set.terms;
  double fd[3] = {0.0, 0.0, 0.0};
  if (set.viscosity != 0) {
    const double s = kernel.support() * hij;
    const double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
    const double vdotr = vij[0] * dx[0] + vij[1] * dx[1] + vij[2] * dx[2];
    if (r2 < s * s && vdotr < 0.0) {
      const double pi = monaghan_pi(vdotr, r2, hij, 0.5 * (qa[TQ_C] + qb[TQ_C]), 0.5 * (qa[TQ_RHO] + qb[TQ_RHO]),
                                    pt.alpha, pt.beta, pt.eps_visc);
      const double c = -w * rmass[a] * rmass[b] * pi * kernel.grad_over_r(std::sqrt(r2), hij);
      for (int k = 0; k < 3; k++) fd[k] += c * dx[k];
    }
  }
  if (set.hourglass > 0.0 && !hg_potential()) {
    // TL.7: the modulus rho c^2 (bulk and shear) in place of Young's
    const double ebar = 0.5 * (qa[TQ_RHO] * qa[TQ_C] * qa[TQ_C] + qb[TQ_RHO] * qb[TQ_C] * qb[TQ_C]);
    const double coef = w * set.hourglass * v0[a] * v0[b] * kernel.w(R, hij) * ebar;
    const double xab[3] = {-dx[0], -dx[1], -dx[2]};
    double fh[3];
    tl_hourglass_force(qa + TQ_F, Fb, D, xab, coef, fh);
    for (int k = 0; k < 3; k++) fd[k] += fh[k];
  }
  for (int k = 0; k < 3; k++) fp[k] += fd[k];
  return -(fd[0] * vij[0] + fd[1] * vij[1] + fd[2] * vij[2]);
}

/* ----------------------------------------------------------------------
   one side's share of a pass-1 pair (total_sums, total_image_sums)
------------------------------------------------------------------------- */

void PairMagi::tl_add_side(const double *D, const double *d, const double *dv, const double *dvh, const double *g,
                           double v0, bool step, double *s)
{
  tl_add_outer(D, g, v0, s + TS_M);
  tl_add_outer(d, g, v0, s + TS_A);
  tl_add_outer(dv, g, v0, s + TS_B);
  if (step) tl_add_outer(dvh, g, v0, s + TS_C);
}

void PairMagi::tlq_add_side(const double *P, int nb, double wm, double wf, const double *d, const double *dv,
                            const double *dvh, bool step, double *s)
{
  tlq_add_moment(P, nb, wm, s + TS_QM);
  tlq_add_outer(d, P, nb, wf, s + TS_QA);
  tlq_add_outer(dv, P, nb, wf, s + TS_QB);
  if (step) tlq_add_outer(dvh, P, nb, wf, s + TS_QC);
}
