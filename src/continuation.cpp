/* ----------------------------------------------------------------------
   MAGI-SPH: exact continuation of a run (see continuation.h).
------------------------------------------------------------------------- */

#include "continuation.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "material.h"
#include "output.h"
#include "smoothing.h"
#include "update.h"

using namespace LAMMPS_NS;

void MagiContinuation::apply(double sign, int groupbit, const MagiMaterials &mat, const MagiSmoothing *sm)
{
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **v = atom->v;
  for (int i = 0; i < nlocal; i++) {
    if (mask[i] & groupbit) {
      for (int k = 0; k < 3; k++) v[i][k] += sign * avec->voff[i][k];
      avec->rho[i] += sign * avec->rhooff[i];
      if (sm && avec->rhooff[i] != 0.0) sm->set_h(i);
      avec->e[i] += sign * avec->eoff[i];
      for (int k = 0; k < 6; k++) avec->s[i][k] += sign * avec->soff[i][k];
    }
    avec->divv[i] += sign * avec->divvoff[i];
    mat.update_eos(i);
  }
}

bool MagiContinuation::keep(bool at_tstop) const
{
  const bigint step = update->ntimestep;
  return step == update->laststep || (output->restart_flag && step == output->next_restart) || at_tstop;
}
