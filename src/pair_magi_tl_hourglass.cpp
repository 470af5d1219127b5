/* ----------------------------------------------------------------------
   MAGI-SPH: pair_style magi formulation total hgform potential, the
   hourglass potential TLH (physics/tl_hourglass.h): pass H between the
   deformation gradients and the forces. Per reference pair the error eps
   of its separation, the direct forces k eps, the energy rate into de, and
   T = dU_HG/dF of both atoms (the ghosts' shares returned); the images of
   fix magi/mirror as their one-sided views at half weight
   (pair_magi_tl_image.cpp).
------------------------------------------------------------------------- */

#include "pair_magi.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "neigh_list.h"

#include "physics/tl_hourglass.h"

using namespace LAMMPS_NS;
using namespace magi;

void PairMagi::hourglass_potential(bool newton)
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double *v0 = avec->v0, *rmass = atom->rmass;
  const int *type = atom->type;
  double *de = avec->de;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < (newton ? nall : nlocal); i++)
    for (int c = 0; c < 9; c++) tlaux[i][TX_T + c] = 0.0;
  for_each_reference_pair([&](int i, int j, const double *D, double R, double hij) {
    const bool upd_j = newton || j < nlocal;
    const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
    double eps[3];
    tlh_error(tlqf[i] + TQ_F, tlqf[j] + TQ_F, D, d, eps);
    const double kap = set.hourglass * v0[i] * v0[j] * kernel.w(R, hij) * 0.5 *
        (tl_hgmod[type[i]] + tl_hgmod[type[j]]) / (R * R);
    // the rate of U_HG through the separations, half to each atom
    const double pw = kap * (eps[0] * (v[j][0] - v[i][0]) + eps[1] * (v[j][1] - v[i][1]) +
                             eps[2] * (v[j][2] - v[i][2]));
    for (int k = 0; k < 3; k++) f[i][k] += kap * eps[k];
    de[i] += 0.5 * pw / rmass[i];
    tlh_add_tensor(eps, D, -0.5 * kap, tlaux[i] + TX_T);
    if (upd_j) {
      for (int k = 0; k < 3; k++) f[j][k] -= kap * eps[k];
      de[j] += 0.5 * pw / rmass[j];
      tlh_add_tensor(eps, D, -0.5 * kap, tlaux[j] + TX_T);
    }
  });
  if (!mirror.empty()) total_image_hourglass_potential(newton);
  if (newton) {
    comm_stage = COMM_TL_T;
    comm->reverse_comm(this);
    comm_stage = COMM_STATE;
  }
}
