/* ----------------------------------------------------------------------
   MAGI-SPH: pair_style magi gradient corrected. After the force loop has
   summed the velocity gradient L (eq. 36), a pass over the same pairs
   (and mirror images) sums M_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab,
   ghosts' shares return to their owners, and every owned atom's L becomes
   L M^{-1} (physics/corrected_gradient.h): exact for any linear velocity
   field, at free surfaces too. The forces and the energy rate are those of
   the plain pair terms (momentum and energy conserved pair by pair); the
   corrected L drives the stress rate and the Balsara factor.
   gradient corrected/forces (Bonet & Lok 1999): the same M before the
   force loop, inverted per owned atom and sent to the ghosts, so that
   every pair term uses the corrected kernel gradient M^-1 grad W
   (physics/sph_pair.h, CORR): L comes out corrected, and the forces are
   the variationally consistent ones of that L.
------------------------------------------------------------------------- */

#include "pair_magi.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "magi_selection.h"
#include "memory.h"
#include "neigh_list.h"

#include "physics/corrected_gradient.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace magi;

// M is symmetric: xx yy zz xy xz yz, as the stress
template <int NEWTON, int MIRROR> void PairMagi::gradient_matrix()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  if (atom->nmax > nmax_mgrad) {
    nmax_mgrad = atom->nmax;
    memory->destroy(mgrad);
    memory->create(mgrad, nmax_mgrad, 6, "pair:mgrad");
  }
  for (int i = 0; i < nall; i++)
    for (int c = 0; c < 6; c++) mgrad[i][c] = 0.0;

  const MagiHalfList hl = half_list();
  // the force loop's records: x, h and V = m/rho of every atom it read
  double **work = records.work;
  const Kernel &kern = kernel;
  const double reach = mirror_reach(), s2 = kern.support() * kern.support();
  double img[rec::SIZE], mimg[6];

  // the share -V fw d (x) d of a partner at d = x_a - x_b (volume V)
  auto add = [&](const double *d, double fw, double vol, double *m) {
    const double c = -vol * fw;
    m[0] += c * d[0] * d[0];
    m[1] += c * d[1] * d[1];
    m[2] += c * d[2] * d[2];
    m[3] += c * d[0] * d[1];
    m[4] += c * d[0] * d[2];
    m[5] += c * d[1] * d[2];
  };
  for (int ii = 0; ii < hl.inum; ii++) {
    const int i = hl.ilist[ii];
    const double *wi = work[i];
    const int maski = MIRROR ? mirror.mask(wi + rec::X, reach) : 0;
    const int *jlist = hl.firstneigh[i];
    for (int jj = 0; jj < hl.numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double *wj = work[j];
      const double d[3] = {wi[rec::X] - wj[rec::X], wi[rec::X + 1] - wj[rec::X + 1], wi[rec::X + 2] - wj[rec::X + 2]};
      const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const double hij = 0.5 * (wi[rec::H] + wj[rec::H]);
      if (rsq >= s2 * hij * hij) continue;
      const double fw = kern.grad_over_r(std::sqrt(rsq), hij);
      add(d, fw, wj[rec::VOL], mgrad[i]);
      if (NEWTON || j < nlocal) add(d, fw, wi[rec::VOL], mgrad[j]);
      if (MIRROR) {
        const int common = maski & mirror.mask(wj + rec::X, reach);
        for (int P = common; P; P = (P - 1) & common) {
          const double d2 = mirror.image_distsq(wi + rec::X, wj + rec::X, P);
          if (d2 >= s2 * hij * hij) continue;
          mirror.reflect_record<0>(wj, P, img);
          const double di[3] = {wi[rec::X] - img[rec::X], wi[rec::X + 1] - img[rec::X + 1],
                                wi[rec::X + 2] - img[rec::X + 2]};
          const double fwi = kern.grad_over_r(std::sqrt(d2), hij);
          add(di, fwi, wj[rec::VOL], mgrad[i]);
          if (NEWTON || j < nlocal) {
            // j's image of i is i's image of j, reflected
            for (int c = 0; c < 6; c++) mimg[c] = 0.0;
            add(di, fwi, wi[rec::VOL], mimg);
            for (int k = 0; k < mirror.size(); k++)
              if (P & (1 << k)) mirror.planes[k].reflect_symmetric(mimg);
            for (int c = 0; c < 6; c++) mgrad[j][c] += mimg[c];
          }
        }
      }
    }
    if (MIRROR)
      for (int P = maski; P; P = (P - 1) & maski) {
        const double d2 = mirror.image_distsq(wi + rec::X, wi + rec::X, P);
        if (d2 >= s2 * wi[rec::H] * wi[rec::H]) continue;
        mirror.reflect_record<0>(wi, P, img);
        const double di[3] = {wi[rec::X] - img[rec::X], wi[rec::X + 1] - img[rec::X + 1],
                              wi[rec::X + 2] - img[rec::X + 2]};
        add(di, kern.grad_over_r(std::sqrt(d2), wi[rec::H]), wi[rec::VOL], mgrad[i]);
      }
  }
}

/* ---------------------------------------------------------------------- */

void PairMagi::correct_gradient()
{
  // corrected/forces: L was summed with the corrected gradient
  if (set.gradient == MagiPairSettings::GRADIENT_FORCES) return;
  const bool m = !mirror.empty();
  if (force->newton_pair) {
    m ? gradient_matrix<1, 1>() : gradient_matrix<1, 0>();
    comm_stage = COMM_MATRIX;
    comm->reverse_comm(this);
  } else
    m ? gradient_matrix<0, 1>() : gradient_matrix<0, 0>();
  double **vgrad = avec->vgrad;
  const double *upd = selection ? selection->updated() : nullptr;
  for (int i = 0; i < atom->nlocal; i++) {
    if (upd && upd[i] == 0.0) continue;    // not updated: its L is zero
    const double *s = mgrad[i];
    const double M[9] = {s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2]};
    double out[9];
    corrected_gradient(vgrad[i], M, dimension, out);
    for (int c = 0; c < 9; c++) vgrad[i][c] = out[c];
  }
}

/* ----------------------------------------------------------------------
   gradient corrected/forces: M of every owned atom (the pairs of the
   records the force loop is about to read; ghosts' shares return to their
   owners), M^-1 in its place (the plain gradient, M^-1 = I, where M is
   singular: an atom with neighbours on one line or none), forwarded to
   the ghosts, and into every record's MINV slots.
------------------------------------------------------------------------- */

void PairMagi::corrected_inverse()
{
  if (force->newton_pair) {
    gradient_matrix<1, 0>();
    comm_stage = COMM_MATRIX;
    comm->reverse_comm(this);
  } else
    gradient_matrix<0, 0>();
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nlocal; i++) {
    double inv[6];
    symmetric_inverse(mgrad[i], dimension, inv);
    for (int c = 0; c < 6; c++) mgrad[i][c] = inv[c];
  }
  comm_stage = COMM_MATRIX;
  comm->forward_comm(this);
  comm_stage = COMM_STATE;
  double **work = records.work;
  for (int i = 0; i < nall; i++)
    for (int c = 0; c < 6; c++) work[i][rec::MINV + c] = mgrad[i][c];
}

/* ----------------------------------------------------------------------
   at init: the gradient choice against the other options
------------------------------------------------------------------------- */

void PairMagi::check_gradient()
{
  if (!set.gradient) return;
  const char *name = set.gradient == MagiPairSettings::GRADIENT_FORCES ? "corrected/forces" : "corrected";
  if (set.gradient == MagiPairSettings::GRADIENT_CORRECTED && !gradient_on())
    error->all(FLERR, "pair_style magi gradient corrected needs a velocity gradient: a type with strength, "
                      "or viscosity ... balsara yes");
  if (set.gradient != MagiPairSettings::GRADIENT_FORCES) return;
  // the corrected forces: built and tested for the updated-Lagrangian
  // solid with a continuity density and the standard viscosities
  auto refuse = [&](const char *what, const char *why) {
    error->all(FLERR, "pair_style magi gradient {} with {} is not supported: {}", name, what, why);
  };
  if (material->count_strength() == 0) refuse("no type with strength", "it is for solids");
  if (set.riemann) refuse("viscosity riemann", "the contact's terms have no corrected form");
  if (set.terms.astress_eps > 0.0) refuse("artificial/stress", "not derived with M^-1");
  if (set.density == SUMMATION) refuse("density summation", "its energy rate would not match the density");
  if (selection) refuse("fix magi/leapfrog activity on", "M^-1 needs every atom's pairs");
}
