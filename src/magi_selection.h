/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: what a unit that selects the pair interactions (the activity
   unit of fix magi/leapfrog) hands pair_style magi. The pair knows this
   interface only; it finds the unit through Fix::extract("magi/selection").
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_SELECTION_H
#define LMP_MAGI_SELECTION_H

#include <vector>

namespace LAMMPS_NS {

// a half neighbor list in LAMMPS's layout
struct MagiHalfList {
  int inum;
  const int *ilist, *numneigh;
  int *const *firstneigh;
};

class MagiSelection {
 public:
  // per atom (locals and ghosts): 1 if its rates are computed in this force
  // evaluation, 0 if not; a pair of two atoms with 0 is skipped
  virtual const double *updated() const = 0;
  // true: the pair sums over lists() instead of a LAMMPS neighbor list
  virtual bool own_lists() const = 0;
  virtual MagiHalfList lists() const = 0;
  // with own lists: the atoms they can touch (listed or a partner), ascending
  virtual const std::vector<int> &touched() const = 0;

 protected:
  ~MagiSelection() = default;    // not deleted through this interface
};

}    // namespace LAMMPS_NS

#endif
