/* ----------------------------------------------------------------------
   MAGI-SPH: pair style magi, the force evaluation with the pairwise
   Riemann solver in place of the artificial viscosity (viscosity riemann;
   physics/riemann.h): its gradient pass and its instantiations of the pair
   loop (pair_magi_eval.h), apart from the others'. Density continuity,
   continuity/volume (eq. 19's energy form, physics/riemann.h) or
   summation; gases with any heat terms, solids (the contact of Parshikov
   & Medin 2002) with or without wall heating.
------------------------------------------------------------------------- */

#include "pair_magi_eval.h"

#include "comm.h"
#include "memory.h"

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   The gradients the midpoint reconstruction reads: for every atom the
   symmetric velocity gradient and the pressure gradient (grec::), sums of
   V_b (q_b - q_a) grad_a W_ab over its neighbours and their mirror
   images, with the positions, velocities and volumes of the records
   (filled by prepare()). Ghosts' partial sums go to their owners, then
   the owners' sums to the ghosts; last, into the records' DSYM and GP
   slots (with P, which the records hold only with conduction).
------------------------------------------------------------------------- */

template <int NEWTON, int MIRROR> void PairMagi::riemann_gradients(const MagiHalfList &hl)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  if (atom->nmax > nmax_rgrad) {
    nmax_rgrad = atom->nmax;
    memory->destroy(rgrad);
    memory->create(rgrad, nmax_rgrad, grec::SIZE_SOLID, "pair:rgrad");
  }
  // with strength also the spins (the tangential reconstruction)
  const bool solid = material->count_strength() > 0;
  const int ng = rgrad_size();
  double **work = records.work;
  const double *p = avec->p;
  for (int i = 0; i < nall; i++) {
    work[i][rec::P] = p[i];
    for (int c = 0; c < ng; c++) rgrad[i][c] = 0.0;
  }
  const Kernel &kern = kernel;
  const double reach = mirror_reach(), s2 = kern.support() * kern.support();
  double img[rec::SIZE], gimg[grec::SIZE_SOLID], discard[grec::SIZE_SOLID];

  // pair a, b (b maybe an image): their shares into ga and gb
  auto pair = [&](const double *a, const double *b, double rsq, double hij, double *ga, double *gb) {
    const double r = std::sqrt(rsq);
    const double fw = kern.grad_over_r_inv(r, 1.0 / r, hij, 1.0 / hij);
    const double g[3] = {(a[rec::X] - b[rec::X]) * fw, (a[rec::X + 1] - b[rec::X + 1]) * fw,
                         (a[rec::X + 2] - b[rec::X + 2]) * fw};
    const double dv[3] = {b[rec::V] - a[rec::V], b[rec::V + 1] - a[rec::V + 1], b[rec::V + 2] - a[rec::V + 2]};
    gradient_pair(g, a[rec::VOL], b[rec::VOL], dv, b[rec::P] - a[rec::P], ga, gb);
    if (solid) spin_pair(g, a[rec::VOL], b[rec::VOL], dv, ga, gb);
  };
  // an image's share back to its real particle: reflected
  auto add_reflected = [&](const double *gi, int P, double *to) {
    double d[6], gp[3];
    for (int k = 0; k < 6; k++) d[k] = gi[grec::D + k];
    for (int k = 0; k < 3; k++) gp[k] = gi[grec::GP + k];
    for (int k = 0; k < mirror.size(); k++)
      if (P & (1 << k)) {
        mirror.planes[k].reflect_symmetric(d);
        mirror.planes[k].reflect_vector(gp);
      }
    for (int k = 0; k < 6; k++) to[grec::D + k] += d[k];
    for (int k = 0; k < 3; k++) to[grec::GP + k] += gp[k];
    if (solid) {
      // the spin as the antisymmetric part of R W R
      const double *w = gi + grec::W;
      double l[9] = {0.0, w[0], w[1], -w[0], 0.0, w[2], -w[1], -w[2], 0.0};
      for (int k = 0; k < mirror.size(); k++)
        if (P & (1 << k)) mirror.planes[k].reflect_tensor(l);
      to[grec::W] += 0.5 * (l[1] - l[3]);
      to[grec::W + 1] += 0.5 * (l[2] - l[6]);
      to[grec::W + 2] += 0.5 * (l[5] - l[7]);
    }
  };

  for (int ii = 0; ii < hl.inum; ii++) {
    const int i = hl.ilist[ii];
    const double *wi = work[i];
    double *gi = rgrad[i];
    const int maski = MIRROR ? mirror.mask(wi + rec::X, reach) : 0;
    const int *jlist = hl.firstneigh[i];
    for (int jj = 0; jj < hl.numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double *wj = work[j];
      const double dx = wi[rec::X] - wj[rec::X], dy = wi[rec::X + 1] - wj[rec::X + 1],
                   dz = wi[rec::X + 2] - wj[rec::X + 2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double hij = 0.5 * (wi[rec::H] + wj[rec::H]);
      if (rsq >= s2 * hij * hij) continue;
      double *gj = (NEWTON || j < nlocal) ? rgrad[j] : discard;
      pair(wi, wj, rsq, hij, gi, gj);
      if (MIRROR) {
        const int common = maski & mirror.mask(wj + rec::X, reach);
        for (int P = common; P; P = (P - 1) & common) {
          const double d2 = mirror.image_distsq(wi + rec::X, wj + rec::X, P);
          if (d2 >= s2 * hij * hij) continue;
          mirror.reflect_record<0>(wj, P, img);
          for (int k = 0; k < ng; k++) gimg[k] = 0.0;
          pair(wi, img, d2, hij, gi, gimg);
          // j's image of i is i's image of j, reflected
          if (gj != discard) add_reflected(gimg, P, gj);
        }
      }
    }
    if (MIRROR)
      for (int P = maski; P; P = (P - 1) & maski) {
        const double d2 = mirror.image_distsq(wi + rec::X, wi + rec::X, P);
        if (d2 >= s2 * wi[rec::H] * wi[rec::H]) continue;
        mirror.reflect_record<0>(wi, P, img);
        pair(wi, img, d2, wi[rec::H], gi, discard);
      }
  }
  comm_stage = COMM_GRAD;
  if (NEWTON) comm->reverse_comm(this, ng);
  comm->forward_comm(this, ng);
  comm_stage = COMM_STATE;
  for (int i = 0; i < nall; i++) {
    for (int k = 0; k < 6; k++) work[i][rec::DSYM + k] = rgrad[i][grec::D + k];
    for (int k = 0; k < 3; k++) work[i][rec::GP + k] = rgrad[i][grec::GP + k];
    if (solid)
      for (int k = 0; k < 3; k++) work[i][rec::WSPIN + k] = rgrad[i][grec::W + k];
  }
}

/* ---------------------------------------------------------------------- */

void PairMagi::eval_dispatch_riemann()
{
  const int v = VISC_RIEMANN;
  const int n = force->newton_pair ? 1 : 0;
  const int m = mirror.empty() ? 0 : 1;
  // strength (the solid's contact) or none; no artificial stress, and no
  // conduction with strength (MagiPairSettings::check_riemann,
  // check_conduction)
  const int s = material->count_strength() ? 1 : 0;
#define MAGI_EVAL_RH(D) \
  MAGI_EVAL_NM(D, VISC_RIEMANN, 0, 0) MAGI_EVAL_NM(D, VISC_RIEMANN, 1, 0) MAGI_EVAL_NM(D, VISC_RIEMANN, 2, 0) \
  MAGI_EVAL_NM(D, VISC_RIEMANN, 3, 0) MAGI_EVAL_NM(D, VISC_RIEMANN, 0, 1) MAGI_EVAL_NM(D, VISC_RIEMANN, 1, 1)
  MAGI_EVAL_RH(CONTINUITY)
  MAGI_EVAL_RH(CONTINUITY_VOLUME)
  MAGI_EVAL_RH(SUMMATION)
#undef MAGI_EVAL_RH
  error->all(FLERR, "pair_style magi: internal error, no viscosity riemann kernel for these options");
}
