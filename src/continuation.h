/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: exact continuation of a run. The force of a step is evaluated
   on the predicted state (the leap-frog's estimate of the new v, rho, e,
   S), the stored state is the corrected one. The per-atom offsets
   (predicted minus corrected, atom style fields voff, rhooff, eoff, soff,
   divvoff) let the setup force of the next run, or of a run read from a
   restart file, see exactly the state the last force saw: run 2N = run N +
   restart + run N to round-off.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_CONTINUATION_H
#define LMP_MAGI_CONTINUATION_H

#include "pointers.h"

namespace LAMMPS_NS {

class MagiContinuation : protected Pointers {
 public:
  explicit MagiContinuation(class LAMMPS *lmp) : Pointers(lmp) {}

  // Add (sign +1: before the setup force) or take away (-1: after it) the
  // offsets of the atoms of groupbit, then P and c from the materials. The
  // divergence offset applies to every atom (the wall heating reads it).
  // Smoothing density (sm not null): h follows the density put back (an
  // atom whose density has no offset keeps its h).
  void apply(double sign, int groupbit, const class MagiMaterials &mat, const class MagiSmoothing *sm = nullptr);

  // Must this step store its offsets? Only where a later setup can follow:
  // the last step of the run, a step that writes a restart file, the step
  // that reaches tstop (at_tstop). A run stopped by fix halt or a time
  // limit continues with the offsets of the last such step: O(dt^2) away
  // from exact.
  bool keep(bool at_tstop) const;
};

}    // namespace LAMMPS_NS

#endif
