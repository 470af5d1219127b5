/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: command magi/run, a run to a simulated time.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_RUN_H
#define LMP_MAGI_RUN_H

#include "command.h"

namespace LAMMPS_NS {

class MagiRun : public Command {
 public:
  MagiRun(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  // one LAMMPS run of at most nsteps steps (Run::command's single run)
  void run_once(bigint nsteps, bool setup, class FixMagiLeapfrog *fix);
};

}    // namespace LAMMPS_NS

#endif
