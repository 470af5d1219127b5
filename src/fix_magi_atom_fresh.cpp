/* ----------------------------------------------------------------------
   MAGI-SPH: fix MAGI/ATOM/FRESH, compute magi/atom's helper (see the
   header). Internal: upper-case style, as LAMMPS's STORE/ATOM.
------------------------------------------------------------------------- */

#include "fix_magi_atom_fresh.h"

#include "atom.h"

using namespace LAMMPS_NS;

FixMagiAtomFresh::FixMagiAtomFresh(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  nevery = 1;
  atom->add_callback(Atom::GROW);
}

FixMagiAtomFresh::~FixMagiAtomFresh()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
}

int FixMagiAtomFresh::setmask()
{
  return FixConst::END_OF_STEP;
}

// atoms leaving or arriving: no data of its own travels with them
int FixMagiAtomFresh::pack_exchange(int, double *)
{
  stale();
  return 0;
}

int FixMagiAtomFresh::unpack_exchange(int, double *)
{
  stale();
  return 0;
}
