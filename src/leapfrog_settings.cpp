/* ----------------------------------------------------------------------
   MAGI-SPH: the settings of fix magi/leapfrog (see leapfrog_settings.h).
   fix ID group magi/leapfrog [cfl omega] [signal report|viscous] [scheme centred|report|staggered]
                              [tstop T] [dtmin dt] [dtmax dt]
                              [activity on [vref vx vy vz] [threshold eps] [neighbors near|all] | off]
                              [account yes|no] [guard energy TOL | guard off]
------------------------------------------------------------------------- */

#include "leapfrog_settings.h"

#include "error.h"

#include <cstring>
#include <set>
#include <string>

using namespace LAMMPS_NS;

void MagiLeapfrogSettings::parse(LAMMPS *lmp, int narg, char **arg)
{
  Error *error = lmp->error;
  // a keyword given twice would silently keep the last value
  std::set<std::string> seen;
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (!seen.insert(key).second) error->all(FLERR, "fix magi/leapfrog: {} given twice", key);
    if (key == "cfl") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog cfl", error);
      law.cfl = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(law.cfl > 0.0 && law.cfl <= 1.0))
        error->all(FLERR, "fix magi/leapfrog: cfl = {} must be in (0, 1]", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "wallheat") {
      // a pair term: its owner is the pair style (the message fits the
      // 100 characters LAMMPS's Python module keeps)
      error->all(FLERR, "fix magi/leapfrog: wallheat goes on pair_style magi: pair_style magi ... wallheat G1 G2 [eps E]");
    } else if (key == "signal") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog signal", error);
      if (strcmp(arg[iarg + 1], "report") == 0)
        law.viscous = false;
      else if (strcmp(arg[iarg + 1], "viscous") == 0)
        law.viscous = true;
      else
        error->all(FLERR, "fix magi/leapfrog: unknown signal {}; use report or viscous", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "scheme") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog scheme", error);
      if (strcmp(arg[iarg + 1], "centred") == 0 || strcmp(arg[iarg + 1], "centered") == 0)
        centred = true;
      else if (strcmp(arg[iarg + 1], "report") == 0)
        centred = false;
      else if (strcmp(arg[iarg + 1], "staggered") == 0)
        staggered = true;
      else
        error->all(FLERR, "fix magi/leapfrog: unknown scheme {}; use centred, report or staggered", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "tstop") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog tstop", error);
      tstop = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(tstop > 0.0)) error->all(FLERR, "fix magi/leapfrog: tstop = {} must be > 0", tstop);
      iarg += 2;
    } else if (key == "dtmin" || key == "dtmax") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog " + key, error);
      const double val = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(val > 0.0)) error->all(FLERR, "fix magi/leapfrog: {} = {} must be > 0", key, val);
      (key == "dtmin" ? dtmin : dtmax) = val;
      iarg += 2;
    } else if (key == "activity") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog activity", error);
      if (strcmp(arg[iarg + 1], "off") == 0) {
        activity = false;
        iarg += 2;
        continue;
      }
      activity = true;
      act = MagiActivity::parse(lmp, narg, arg, iarg);
    } else if (key == "guard") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog guard", error);
      if (strcmp(arg[iarg + 1], "off") == 0) {
        guard = 0.0;
        iarg += 2;
        continue;
      }
      if (strcmp(arg[iarg + 1], "energy") != 0)
        error->all(FLERR, "fix magi/leapfrog: unknown guard {}; use guard energy TOL or guard off", arg[iarg + 1]);
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog guard energy", error);
      guard = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(guard > 0.0))
        error->all(FLERR, "fix magi/leapfrog: guard energy tolerance {} must be > 0 (guard off to switch it off)",
                   arg[iarg + 2]);
      iarg += 3;
    } else if (key == "account") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog account", error);
      account = utils::logical(FLERR, arg[iarg + 1], false, lmp) != 0;
      iarg += 2;
    } else {
      error->all(FLERR,
                 "fix magi/leapfrog: unknown keyword {}; valid keywords are cfl, signal, scheme, "
                 "tstop, dtmin, dtmax, activity, account, guard",
                 key);
    }
  }
  if (dtmax > 0.0 && dtmin > dtmax)
    error->all(FLERR, "fix magi/leapfrog: dtmin = {} exceeds dtmax = {}", dtmin, dtmax);
}
