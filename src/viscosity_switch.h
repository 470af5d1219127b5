/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the per-particle viscosity coefficients of pair_style magi
   (viscosity ... switch morris|cullen, balsara yes), advanced by fix
   magi/leapfrog, which owns this unit and calls it after each force
   evaluation. The formulas are physics/viscosity_switch.h; this unit holds
   the per-atom bookkeeping: alpha and the Balsara factor of the next force
   (atom style fields alpha, balsara), those the last force used (alphaprev,
   balsaraprev: exact continuation) and the switch's source (alphasrc).
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_VISCOSITY_SWITCH_H
#define LMP_MAGI_VISCOSITY_SWITCH_H

#include "pointers.h"

#include "physics/viscosity_switch.h"

namespace LAMMPS_NS {

class MagiViscositySwitch : protected Pointers {
 public:
  explicit MagiViscositySwitch(class LAMMPS *lmp) : Pointers(lmp) {}

  // the pair's options, at every init; false: neither switch nor limiter
  bool init(const class PairMagi &pair);
  bool switch_on() const { return mode != 0; }

  // Before the setup force: unset values start at alpha_min and f = 1
  // (alpha outside [alpha_min, alpha_max] is an error); continuing, the
  // values the last force used are put back, so the setup force
  // reproduces its rates.
  void before_setup_force(int groupbit, bool continuing);
  // After it: continuing, the updated values back; fresh, the Balsara
  // factor from the setup force's velocity gradient (alpha keeps its start).
  void after_setup_force(int groupbit, bool continuing);
  // After a step's force (the step dt just taken): alpha from that force's
  // div v = -drho/rho (Morris & Monaghan) or its change since the last
  // force, avec->divv (Cullen & Dehnen; call before divv is replaced), and
  // the Balsara factor from its velocity gradient. One step behind: the
  // next force uses them.
  void update(int groupbit, double dt);

 private:
  int mode = 0;         // MagiPairSettings::SWITCH_*
  bool limiter = false; // balsara
  magi::ViscositySwitch par;

  void limit(int i);    // the Balsara factor of atom i from its vgrad
};

}    // namespace LAMMPS_NS

#endif
