/* ----------------------------------------------------------------------
   MAGI-SPH: fix magi/leapfrog, its account of a run (account.h): when it
   is printed, and magi/run's hold over it; the fix's global vector. Kept apart from
   fix_magi_leapfrog.cpp to hold that file under the size limit.
------------------------------------------------------------------------- */

#include "fix_magi_leapfrog.h"

#include "account.h"
#include "activity/activity.h"
#include "atom.h"
#include "comm.h"
#include "energy_guard.h"
#include "input.h"
#include "pair_magi.h"
#include "timer.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   the account goes with LAMMPS's statistics of a run: not after run 0
   (nothing to account) nor after "run N post no" (Run::command keeps its
   post keyword to itself: it is read from the command being executed)
------------------------------------------------------------------------- */

bool FixMagiLeapfrog::account_wanted() const
{
  if (update->nsteps == 0) return false;
  if (!input->command || strcmp(input->command, "run") != 0) return true;
  for (int k = 1; k + 1 < input->narg; k++)
    if (strcmp(input->arg[k], "post") == 0) return utils::logical(FLERR, input->arg[k + 1], false, lmp) != 0;
  return true;
}

/* ----------------------------------------------------------------------
   magi/run makes one or more LAMMPS runs: its account is printed once, at
   its end, with LAMMPS's times of all of them added up
------------------------------------------------------------------------- */

void FixMagiLeapfrog::hold_account()
{
  held = true;
  for (double &t : held_times) t = 0.0;
}

void FixMagiLeapfrog::release_account(bool print)
{
  if (print && set.account) print_account();
  held = false;
}

/* ----------------------------------------------------------------------
   the scene's account of this run (account.h), totals over all ranks; the
   times are LAMMPS's timers
------------------------------------------------------------------------- */

MagiAccount FixMagiLeapfrog::account() const
{
  return MagiAccount::collect(lmp, *pair, activity.get(), nupdate, nupdate_skipped, near_builds0);
}

void FixMagiLeapfrog::print_account()
{
  MagiAccount a = account();
  if (held)
    for (int k = MagiAccount::TIME; k < MagiAccount::SIZE; k++) a.v[k] = held_times[k - MagiAccount::TIME];
  if (comm->me == 0) utils::logmesg(lmp, a.text(pair->describe(), activity.get(), atom->natoms));
}

/* ---------------------------------------------------------------------- */

void FixMagiLeapfrog::post_run()
{
  if (stopped) timer->reset_timeout();
  stopped = 0;
  if (held) {
    const MagiAccount a = account();
    for (int k = MagiAccount::TIME; k < MagiAccount::SIZE; k++) held_times[k - MagiAccount::TIME] += a.v[k];
  } else if (set.account && account_wanted())
    print_account();
}

/* ----------------------------------------------------------------------
   1 = current dt, 2 = simulated time, 3 = atoms removed after leaving the
   box, 4 = active atoms, 5 = the energy guard's drift (of its scale)
------------------------------------------------------------------------- */

double FixMagiLeapfrog::compute_vector(int n)
{
  if (n == 0) return update->dt;
  if (n == 1) return step.time();
  if (n == 2) return static_cast<double>(nlost);
  if (n == 4) return guard ? guard->drift() : 0.0;
  return static_cast<double>(activity ? activity->count_active() : atom->natoms);
}
