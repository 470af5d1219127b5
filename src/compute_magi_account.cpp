/* ----------------------------------------------------------------------
   MAGI-SPH: compute magi/account
   compute ID all magi/account
   vector (since the run's setup, totals over all ranks):
     1 pair interactions computed, 2 pairs skipped by activity, 3 atom
     updates done, 4 atom updates skipped, 5 active atoms, 6 atoms in the
     near lists, 7 near-list builds, 8-13 wall time: total, pair, neighbor,
     comm, integrate and fixes, output (s)
------------------------------------------------------------------------- */

#include "compute_magi_account.h"

#include "account.h"
#include "error.h"
#include "fix_magi_leapfrog.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeMagiAccount::ComputeMagiAccount(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), fix(nullptr)
{
  if (narg != 3) error->all(FLERR, "compute magi/account takes no arguments beyond the group");
  if (igroup != 0) error->all(FLERR, "compute magi/account counts the whole scene: use group all");
  vector_flag = 1;
  size_vector = MagiAccount::SIZE;
  extvector = 0;
  vector = new double[size_vector];
  for (int k = 0; k < size_vector; k++) vector[k] = 0.0;
}

ComputeMagiAccount::~ComputeMagiAccount()
{
  delete[] vector;
}

void ComputeMagiAccount::init()
{
  const auto fixes = modify->get_fix_by_style("^magi/leapfrog$");
  fix = fixes.empty() ? nullptr : dynamic_cast<FixMagiLeapfrog *>(fixes.front());
  if (!fix) error->all(FLERR, "compute magi/account requires fix magi/leapfrog");
}

void ComputeMagiAccount::compute_vector()
{
  invoked_vector = update->ntimestep;
  const MagiAccount a = fix->account();
  for (int k = 0; k < size_vector; k++) vector[k] = a.v[k];
}
