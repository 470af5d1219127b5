/* ----------------------------------------------------------------------
   MAGI-SPH: the images of pair_style magi formulation total in the planes
   of fix magi/mirror (physics/tl_image.h): slip planes (x' = S x) and
   clamp planes (u' = -u).

   One-sided: an image s' of atom s in the planes P enters only the sums
   and the forces of its owner o (the atom whose reference neighbour it
   is). Pass 1 adds the pair (o, s') to o's sums (M, F, Fdot, the step's
   Fdot^h, or the moments and sums of the quadratic fit). Pass 2: the
   variational force of U = sum_a V_a W(F_a) over the real atoms, o's share
   V_o V_s Q_o g_os' (TL.5; V_o V_s W R_o P(D_os') of TLQ.2) on o and -J
   (that) on s (x_s' depends on x_s through J); the viscosity and the hourglass term of the
   pair (o, s') at half weight on o and, mapped by J, on s (a pair of real
   atoms has two such views, o and s; with a slip plane the two views of
   (o, s') and (s, o') are one pair's mirror halves). The self image (o,
   o') is one view. What the images give the material along each plane's
   normal is tallied (image_normal_force).
------------------------------------------------------------------------- */

#include "pair_magi.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "domain.h"
#include "force.h"
#include "neigh_list.h"

#include "physics/tl_hourglass.h"
#include "physics/tl_image.h"
#include "physics/tl_quadratic.h"
#include "physics/total_lagrangian.h"
#include "physics/viscosity.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace magi;

/* ----------------------------------------------------------------------
   the image of s in P as a reference neighbour of o: its X', x', and D =
   X_s' - X_o, R, the pair's h; false outside the kernel support
------------------------------------------------------------------------- */

bool PairMagi::image_pair(int o, int s, int P, double *Xs, double *xs, double *D, double &R, double &hij) const
{
  double **x0 = avec->x0, **x = atom->x;
  const double *h = avec->h;
  for (int k = 0; k < 3; k++) Xs[k] = x0[s][k], xs[k] = x[s][k];
  if (periodic_ref) {
    // a ghost's x is its periodic copy's, its X0 the atom's: the clamp's
    // map needs both of one copy (X = x - u, u by the minimum image)
    double u[3] = {x[s][0] - x0[s][0], x[s][1] - x0[s][1], x[s][2] - x0[s][2]};
    domain->minimum_image(u);
    for (int k = 0; k < 3; k++) Xs[k] = x[s][k] - u[k];
  }
  tl_image_point(mirror, P, Xs, xs);
  for (int k = 0; k < 3; k++) D[k] = Xs[k] - x0[o][k];
  if (periodic_ref) domain->minimum_image(D);
  const double R2 = D[0] * D[0] + D[1] * D[1] + D[2] * D[2];
  hij = 0.5 * (h[o] + h[s]);
  const double sup = kernel.support() * hij;
  if (!(R2 > 0.0) || R2 >= sup * sup) return false;
  R = std::sqrt(R2);
  return true;
}

/* ----------------------------------------------------------------------
   calls fn(o, s, P) for every image view of the list's pairs and the self
   images of the owned atoms (both views of every pair: what each keeps
   is the caller's, by newton and ownership)
------------------------------------------------------------------------- */

void PairMagi::for_each_image(const std::function<void(int, int, int)> &fn)
{
  double **x0 = avec->x0;
  const double reach = mirror_reach();
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int mi = mirror.mask(x0[i], reach);
    if (!mi) continue;
    for (int P = mi; P; P = (P - 1) & mi) fn(i, i, P);
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int common = mi & mirror.mask(x0[j], reach);
      if (!common) continue;
      for (int P = common; P; P = (P - 1) & common) {
        fn(i, j, P);
        fn(j, i, P);
      }
    }
  }
}

/* ----------------------------------------------------------------------
   pass 1: the images' shares of their owners' sums
------------------------------------------------------------------------- */

void PairMagi::total_image_sums(bool newton, bool step)
{
  double **x = atom->x, **v = atom->v, **vh = avec->vhalf;
  const double *v0 = avec->v0;
  const int nlocal = atom->nlocal;
  const bool quad = tl_quadratic();
  const int nb = tlq_size(dimension);
  for_each_image([&](int o, int s, int P) {
    // o's sums are kept if o is owned, or returned to its owner (newton)
    if (!newton && o >= nlocal) return;
    double Xs[3], xs[3], D[3], R, hij;
    if (!image_pair(o, s, P, Xs, xs, D, R, hij)) return;
    double vs[3] = {v[s][0], v[s][1], v[s][2]};
    tl_image_vector(mirror, P, vs);
    const double d[3] = {xs[0] - x[o][0], xs[1] - x[o][1], xs[2] - x[o][2]};
    const double dv[3] = {vs[0] - v[o][0], vs[1] - v[o][1], vs[2] - v[o][2]};
    double dvh[3] = {0.0, 0.0, 0.0};
    if (step) {
      double vhs[3] = {vh[s][0], vh[s][1], vh[s][2]};
      tl_image_vector(mirror, P, vhs);
      for (int k = 0; k < 3; k++) dvh[k] = vhs[k] - vh[o][k];
    }
    double *so = tlsum[o];
    if (quad) {
      double Pb[TLQ_NB];
      tlq_basis(D, dimension, Pb);
      const double w = kernel.w(R, hij) * v0[s];
      tlq_add_side(Pb, nb, w, w, d, dv, dvh, step, so);
      return;
    }
    const double fw = kernel.grad_over_r(R, hij);
    const double g[3] = {-D[0] * fw, -D[1] * fw, -D[2] * fw};
    tl_add_side(D, d, dv, dvh, g, v0[s], step, so);
  });
}

/* ----------------------------------------------------------------------
   the hourglass tensor T of TL.9 over the images (hourglass_setup)
------------------------------------------------------------------------- */

void PairMagi::total_image_hourglass_tensor(bool newton)
{
  const double *v0 = avec->v0;
  const int nlocal = atom->nlocal;
  for_each_image([&](int o, int s, int P) {
    if (!newton && o >= nlocal) return;
    double Xs[3], xs[3], D[3], R, hij;
    if (!image_pair(o, s, P, Xs, xs, D, R, hij)) return;
    tl_add_hourglass_tensor(D, R, kernel.w(R, hij), v0[s], tlsum[o]);
  });
}

/* ----------------------------------------------------------------------
   pass 2: the images' forces on their owners and, through J, on their
   real atoms; the heating of their viscosity and hourglass terms
------------------------------------------------------------------------- */

void PairMagi::total_image_forces(bool newton)
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double *v0 = avec->v0, *rmass = atom->rmass;
  double *de = avec->de;
  const int nlocal = atom->nlocal;
  const bool visc = set.viscosity != 0, hg = set.hourglass > 0.0 && !hg_potential();
  const bool quad = tl_quadratic();
  const int nb = tlq_size(dimension);
  for_each_image([&](int o, int s, int P) {
    // the force on o is kept if o is owned or newton, the reaction on s
    // likewise (without newton each rank computes both views of its pairs)
    const bool upd_o = newton || o < nlocal, upd_s = newton || s < nlocal;
    if (!upd_o && !upd_s) return;
    double Xs[3], xs[3], D[3], R, hij;
    if (!image_pair(o, s, P, Xs, xs, D, R, hij)) return;
    const double *qo = tlqf[o], *qs = tlqf[s];
    double fp[3];
    if (quad) {
      // o's share of TLQ.2: V_o V_s W R_o P(D_os')
      double Pb[TLQ_NB];
      tlq_basis(D, dimension, Pb);
      const double zero[3 * TLQ_NB] = {};
      tlq_pair_force(qo + TQ_Q, zero, Pb, Pb, nb, v0[o] * v0[s] * kernel.w(R, hij), fp);
    } else {
      // o's share of TL.5: V_o V_s Q_o g_os'
      const double fw = kernel.grad_over_r(R, hij);
      const double g[3] = {-D[0] * fw, -D[1] * fw, -D[2] * fw};
      const double zero[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
      tl_pair_force(qo + TQ_Q, zero, g, v0[o] * v0[s], fp);
    }
    double vs[3] = {v[s][0], v[s][1], v[s][2]};
    tl_image_vector(mirror, P, vs);
    const double dx[3] = {x[o][0] - xs[0], x[o][1] - xs[1], x[o][2] - xs[2]};
    const double vij[3] = {v[o][0] - vs[0], v[o][1] - vs[1], v[o][2] - vs[2]};
    // the dissipative terms of the view at half weight, their heat half to
    // each real atom
    double heat = 0.0;
    if (visc || hg) {
      double Fs[9];
      for (int k = 0; k < 9; k++) Fs[k] = qs[TQ_F + k];
      tl_image_gradient(mirror, P, Fs);
      heat = tl_pair_dissipation(o, s, Fs, D, R, hij, dx, vij, 0.5, fp);
    }
    // the force on the image, -fp, reaches s as J (-fp)
    double fs[3] = {-fp[0], -fp[1], -fp[2]};
    tl_image_vector(mirror, P, fs);
    if (upd_o) {
      for (int k = 0; k < 3; k++) f[o][k] += fp[k];
      de[o] += 0.5 * heat / rmass[o];
    }
    if (upd_s) {
      for (int k = 0; k < 3; k++) f[s][k] += fs[k];
      de[s] += 0.5 * heat / rmass[s];
    }
    // what the images give the material, each share where it is kept
    for (int k = 0; k < mirror.size(); k++) {
      if (!(P & (1 << k))) continue;
      if (upd_o) image_fn[k] += mirror.planes[k].dot_n(fp);
      if (upd_s) image_fn[k] += mirror.planes[k].dot_n(fs);
    }
  });
}

/* ----------------------------------------------------------------------
   hgform potential (pair_magi_tl_hourglass.cpp): the images' pairs of
   TLH at half weight per view; the image's F is its real atom's mapped,
   so its share of T reaches that atom by the map's adjoint
------------------------------------------------------------------------- */

void PairMagi::total_image_hourglass_potential(bool newton)
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double *v0 = avec->v0, *rmass = atom->rmass;
  const int *type = atom->type;
  double *de = avec->de;
  const int nlocal = atom->nlocal;
  for_each_image([&](int o, int s, int P) {
    const bool upd_o = newton || o < nlocal, upd_s = newton || s < nlocal;
    if (!upd_o && !upd_s) return;
    double Xs[3], xs[3], D[3], R, hij;
    if (!image_pair(o, s, P, Xs, xs, D, R, hij)) return;
    double Fs[9], eps[3], vs[3] = {v[s][0], v[s][1], v[s][2]};
    for (int k = 0; k < 9; k++) Fs[k] = tlqf[s][TQ_F + k];
    tl_image_gradient(mirror, P, Fs);
    tl_image_vector(mirror, P, vs);
    const double d[3] = {xs[0] - x[o][0], xs[1] - x[o][1], xs[2] - x[o][2]};
    tlh_error(tlqf[o] + TQ_F, Fs, D, d, eps);
    const double kap = 0.5 * set.hourglass * v0[o] * v0[s] * kernel.w(R, hij) * 0.5 *
        (tl_hgmod[type[o]] + tl_hgmod[type[s]]) / (R * R);
    const double pw =
        kap * (eps[0] * (vs[0] - v[o][0]) + eps[1] * (vs[1] - v[o][1]) + eps[2] * (vs[2] - v[o][2]));
    const double fo[3] = {kap * eps[0], kap * eps[1], kap * eps[2]};
    double fs[3] = {-fo[0], -fo[1], -fo[2]};
    tl_image_vector(mirror, P, fs);
    if (upd_o) {
      for (int k = 0; k < 3; k++) f[o][k] += fo[k];
      de[o] += 0.5 * pw / rmass[o];
      tlh_add_tensor(eps, D, -0.5 * kap, tlaux[o] + TX_T);
    }
    if (upd_s) {
      for (int k = 0; k < 3; k++) f[s][k] += fs[k];
      de[s] += 0.5 * pw / rmass[s];
      double A[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
      tlh_add_tensor(eps, D, -0.5 * kap, A);
      tl_image_gradient_adjoint(mirror, P, A);
      for (int k = 0; k < 9; k++) tlaux[s][TX_T + k] += A[k];
    }
    for (int k = 0; k < mirror.size(); k++) {
      if (!(P & (1 << k))) continue;
      if (upd_o) image_fn[k] += mirror.planes[k].dot_n(fo);
      if (upd_s) image_fn[k] += mirror.planes[k].dot_n(fs);
    }
  });
}
