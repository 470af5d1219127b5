/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the settings of pair_style magi (the keywords of the
   pair_style command): which density form, viscosity, wall heating,
   artificial stress and kernel dimension, with their constants. Parsed
   from the command, stored in restart files, described in the account.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_PAIR_SETTINGS_H
#define LMP_MAGI_PAIR_SETTINGS_H

#include "pointers.h"

#include "physics/sph_pair.h"

#include <cstdio>
#include <string>

namespace LAMMPS_NS {

class MagiPairSettings : protected Pointers {
 public:
  explicit MagiPairSettings(class LAMMPS *lmp) : Pointers(lmp) { reset(); }

  magi::DensityForm density;
  int viscosity, wallheat;
  int kernel_dim;           // 0 = the run's dimension, 1 = 1-D
  magi::PairTerms terms;    // the constants (terms.kernel: set by the pair)

  // the defaults (the report's viscosity, nothing else)
  void reset();
  // the words after pair_style magi; every setting not given is its default
  void parse(int narg, char **arg);
  void write_restart(FILE *fp) const;
  void read_restart(FILE *fp);
  // one line per term, for the account; dimension: the kernel's
  std::string describe(int dimension) const;
};

}    // namespace LAMMPS_NS

#endif
