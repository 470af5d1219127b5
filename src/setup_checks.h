/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: checks of a scene before it runs. pair_style magi calls them
   at init and setup, so that an input that cannot give correct physics
   stops with an error naming the input (or warns), instead of running
   silently wrong or failing later with a message about a symptom.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_SETUP_CHECKS_H
#define LMP_MAGI_SETUP_CHECKS_H

#include <vector>

namespace magi {
struct PairTerms;
class Kernel;
}

namespace LAMMPS_NS {

class LAMMPS;
class MagiMaterials;
class MagiPairSettings;

// pair_style magi dimension 1: a 2d box with non-periodic y and every atom
// on one line along x.
void magi_check_line(LAMMPS *lmp);

// Per atom: positive h, density and mass; a smoothing length whose support
// squared overflows; with the artificial stress, a particle spacing
// (m/rho0)^(1/d) at or beyond the support (2h for the cubic; W(dp) = 0:
// the term divides by it).
void magi_check_atoms(LAMMPS *lmp, const MagiMaterials &mat, const magi::PairTerms &terms);

// A fix that moves the atoms (fix nve, ...) without fix magi/leapfrog
// leaves density, energy and stress unintegrated: error naming it.
void magi_check_integrator(LAMMPS *lmp);

// The smoothing-length settings: smoothing density with density summation
// (h would lag the density it defines), or without fix magi/leapfrog (which
// sets h and the neighbor radii), and pair_coeff hmin/hmax with fixed h
// (bounds that nothing would apply) are errors naming the keyword; so is
// smoothing density with artificial/stress (its spacing is the type's).
void magi_check_smoothing(LAMMPS *lmp, const MagiPairSettings &set, const MagiMaterials &mat);
// Neighbors within the kernel support, per owned atom (count), checked for
// runs of more than 0 steps (run 0 may evaluate isolated atoms): an atom
// type none of whose atoms has a neighbor is an error (h far below the
// spacing); a type whose mean is below what the kernel needs in this
// dimension (half the count of a lattice with a support of 2 spacings: 1,
// 4, 13) is warned about. kernel: its dimension and support; hmax: the
// largest h (for the message).
void magi_check_neighbors(LAMMPS *lmp, const std::vector<double> &count, const magi::Kernel &kernel, double hmax);

// Pressure and sound speed finite for every owned atom, and sound speed
// and speed small enough that the sums' products do not overflow (a value
// that overflows at input, e.g. e 1e300 or c0 1e300): error naming the
// atom, its state and its material.
void magi_check_states(LAMMPS *lmp, const MagiMaterials &mat);

// After every step of fix magi/leapfrog: a particle whose state is
// unphysical (physics/state_check.h) stops the run with an error that names
// it, the quantity and the likely cause, the root of the trouble first.
void magi_check_particle_states(LAMMPS *lmp, const MagiMaterials &mat, int nthreads = 1);
}    // namespace LAMMPS_NS

#endif
