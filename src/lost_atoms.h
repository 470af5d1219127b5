/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: removal of atoms that left a fixed box. Debris of an impact
   flies out of a non-periodic, non-shrink-wrapped box; LAMMPS would lose
   such atoms in the next exchange and stop with "Lost atoms". fix
   magi/leapfrog removes them before that, counts and reports them.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_LOST_ATOMS_H
#define LMP_MAGI_LOST_ATOMS_H

#include "lmptype.h"

namespace LAMMPS_NS {

// Remove the owned atoms outside the box along its fixed dimensions;
// returns how many were removed on all ranks (every rank gets the same).
// energy: if given, gets the total energy sum m (v^2/2 + e) of this rank's
// removed atoms of the group (atom_style magi's e).
bigint magi_remove_atoms_outside_box(class LAMMPS *lmp, double *energy = nullptr, int groupbit = 1);

}    // namespace LAMMPS_NS

#endif
