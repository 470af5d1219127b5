/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the settings of fix magi/leapfrog (its keywords): the CFL
   law's constants, the scheme, the stop time and step bounds, activity
   and the account. Parsed from the fix command.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_LEAPFROG_SETTINGS_H
#define LMP_MAGI_LEAPFROG_SETTINGS_H

#include "activity/activity.h"
#include "pointers.h"

#include "physics/timestep.h"

namespace LAMMPS_NS {

struct MagiLeapfrogSettings {
  magi::CflLaw law;             // cfl and signal (the pair's terms are set at init)
  bool centred = true;          // time-centred rho, e, S (2nd order); false: as printed
  bool staggered = false;       // rho, e, S advanced by the pair at the force (pair_magi_stagger.cpp)
  double tstop = -1.0;          // < 0: no stop time
  double dtmin = 0.0;           // smallest allowed step
  double dtmax = 0.0;           // largest step, <= 0: no cap
  bool account = true;          // print the scene's cost account after each run
  double guard = 0.1;           // energy guard tolerance (energy_guard.h); <= 0: off
  bool activity = false;        // activity flags on
  MagiActivity::Settings act;   // and their settings

  // the words after "fix ID group magi/leapfrog" (arg[3..narg))
  void parse(class LAMMPS *lmp, int narg, char **arg);
};

}    // namespace LAMMPS_NS

#endif
