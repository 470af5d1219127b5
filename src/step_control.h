/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the time step of fix magi/leapfrog and where a run ends.

   The step is the smallest the CFL law allows over the fix's group
   (physics/timestep.h), within dtmin/dtmax, shortened so that the run lands
   exactly on its end time. The end time is the fix's tstop or the goal of a
   magi/run command, whichever comes first. The step before the end asks
   LAMMPS for thermo output at the end step, and the end step stops the run
   (the way fix halt does), so a run to a time ends like a run of N steps:
   with its final thermo line and the step count it took.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_STEP_CONTROL_H
#define LMP_MAGI_STEP_CONTROL_H

#include "pointers.h"

namespace LAMMPS_NS {

struct MagiLeapfrogSettings;

class MagiStepControl : protected Pointers {
 public:
  MagiStepControl(class LAMMPS *lmp, const MagiLeapfrogSettings &set) : Pointers(lmp), set(set) {}

  // the simulated time (LAMMPS's elapsed time plus the steps since)
  double time() const;
  // the end time of this run: the earlier of tstop and the goal; <= 0: none
  double end() const;
  bool reached() const;
  // the goal of a magi/run command (<= 0: none), kept until cleared
  void set_goal(double t) { goal = t; }
  double get_goal() const { return goal; }

  // the step from the state of the group's atoms, set on LAMMPS as fix
  // dt/reset does (self: the calling fix, not told twice); on the step
  // before the end, thermo output is scheduled for the end step
  void next_step(int groupbit, const class AtomVecMagi *avec, class Fix *self);
  // the CFL step of the group, bounded by dtmin/dtmax and the end time
  double cfl(int groupbit, const class AtomVecMagi *avec) const;
  // if the next step lands on the end time: thermo output there, and the
  // run's last step is that one (also after Output::setup planned anew)
  void schedule_end_output();

 private:
  const MagiLeapfrogSettings &set;
  double goal = -1.0;

  void set_dt(double dt, class Fix *self);
};

}    // namespace LAMMPS_NS

#endif
