/* ----------------------------------------------------------------------
   MAGI-SPH: removal of atoms that left a fixed box (see lost_atoms.h).
------------------------------------------------------------------------- */

#include "lost_atoms.h"

#include "atom.h"
#include "atom_vec.h"
#include "atom_vec_magi.h"
#include "domain.h"
#include "lammps.h"

using namespace LAMMPS_NS;

bigint LAMMPS_NS::magi_remove_atoms_outside_box(LAMMPS *lmp, double *energy, int groupbit)
{
  if (energy) *energy = 0.0;
  Atom *atom = lmp->atom;
  Domain *domain = lmp->domain;
  int fixed[3];
  for (int d = 0; d < 3; d++)
    fixed[d] = !domain->periodicity[d] && domain->boundary[d][0] != 2 && domain->boundary[d][1] != 2;
  if (!fixed[0] && !fixed[1] && !fixed[2]) return 0;

  double **x = atom->x;
  int nlocal = atom->nlocal;
  const double *lo = domain->boxlo, *hi = domain->boxhi;
  int ndel = 0;
  for (int i = nlocal - 1; i >= 0; i--) {
    bool out = false;
    for (int d = 0; d < domain->dimension; d++)
      if (fixed[d] && (x[i][d] < lo[d] || x[i][d] >= hi[d])) out = true;
    if (!out) continue;
    if (energy && (atom->mask[i] & groupbit)) {
      const double *v = atom->v[i];
      const double e = static_cast<AtomVecMagi *>(atom->avec)->e[i];
      *energy += atom->rmass[i] * (0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + e);
    }
    atom->avec->copy(nlocal - 1, i, 1);
    nlocal--;
    ndel++;
  }
  bigint nd = ndel, alldel = 0;
  MPI_Allreduce(&nd, &alldel, 1, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  if (alldel == 0) return 0;
  atom->nlocal = nlocal;
  atom->natoms -= alldel;
  if (atom->map_style != Atom::MAP_NONE) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }
  return alldel;
}
