/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: command magi/set, the input-script path to every per-atom
   field of atom_style magi (density, energy, stress, ...).
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_SET_H
#define LMP_MAGI_SET_H

#include "command.h"

#include <vector>

namespace LAMMPS_NS {

class MagiSet : public Command {
 public:
  MagiSet(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  std::vector<int> select(const char *style, const char *id);
};

}    // namespace LAMMPS_NS

#endif
