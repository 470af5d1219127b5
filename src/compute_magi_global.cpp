/* ----------------------------------------------------------------------
   MAGI-SPH: compute magi/global
   compute ID group magi/global
   vector: 1 kinetic energy, 2 internal energy (sum m e), 3 total energy,
           4-6 momentum, 7 mass, 8 active atoms
------------------------------------------------------------------------- */

#include "compute_magi_global.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "error.h"
#include "update.h"

using namespace LAMMPS_NS;

static constexpr int NVALUES = 8;

ComputeMagiGlobal::ComputeMagiGlobal(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg)
{
  if (narg != 3) error->all(FLERR, "compute magi/global takes no arguments beyond the group");
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 1;
  vector = new double[NVALUES];
}

ComputeMagiGlobal::~ComputeMagiGlobal()
{
  delete[] vector;
}

void ComputeMagiGlobal::init()
{
  if (!dynamic_cast<AtomVecMagi *>(atom->avec))
    error->all(FLERR, "compute magi/global requires atom_style magi, not {}", atom->get_style());
}

void ComputeMagiGlobal::compute_vector()
{
  invoked_vector = update->ntimestep;
  const auto avec = static_cast<AtomVecMagi *>(atom->avec);
  double **v = atom->v;
  const double *m = atom->rmass;
  const int *mask = atom->mask;
  double local[NVALUES] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double v2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    local[0] += 0.5 * m[i] * v2;
    local[1] += m[i] * avec->e[i];
    for (int k = 0; k < 3; k++) local[3 + k] += m[i] * v[i][k];
    local[6] += m[i];
    local[7] += avec->active[i] != 0;
  }
  local[2] = local[0] + local[1];
  MPI_Allreduce(local, vector, NVALUES, MPI_DOUBLE, MPI_SUM, world);
}
