/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: neighbor lists near the active set (fix magi/leapfrog
   activity ... neighbors near). The half list of the pairs that have an atom
   within two hops of the active set, built on the cell grid of
   physics/cell_grid.h instead of LAMMPS's list of every atom.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_NEAR_LISTS_H
#define LMP_MAGI_NEAR_LISTS_H

#include "lmptype.h"
#include "magi_selection.h"
#include "pointers.h"

#include "physics/cell_grid.h"

#include <functional>
#include <vector>

namespace LAMMPS_NS {

class MagiNearLists : protected Pointers {
 public:
  explicit MagiNearLists(class LAMMPS *lmp) : Pointers(lmp) {}

  // Build the lists at cutoff rlist. seed[i] (locals and ghosts): the atom
  // is active or otherwise updated (level 0). comm_levels(): forward
  // communication of levels() to the ghosts, called after each hop.
  // margin >= 0 (variable h): a pair is kept only within hb_i + hb_j +
  // margin, hb = max(k h now, k h at LAMMPS's last build = atom->radius),
  // k = half_support (of the kernel, in units of h: 1 for the cubic)
  void build(double rlist, const std::vector<char> &seed, const std::function<void()> &comm_levels,
             double margin = -1.0, double half_support = 1.0);

  // hops from the active set at the last build (0 active, 1 within half a
  // neighbor cutoff, 2 within a list cutoff more, 3 beyond), locals and
  // ghosts; valid until atoms are exchanged
  double *levels() { return level.data(); }
  double level_of(int i) const { return level[i]; }
  MagiHalfList lists() const;
  const std::vector<int> &touched() const { return touch; }
  int atoms() const { return static_cast<int>(ilist.size()); }
  bigint builds() const { return nbuilds; }
  double memory_usage() const;

 private:
  std::vector<double> level, hb;
  std::vector<char> flag, kind;
  std::vector<int> ilist, numneigh, pairs, touch;
  std::vector<int *> firstneigh;
  magi::CellGrid grid;
  bigint nbuilds = 0;
};

}    // namespace LAMMPS_NS

#endif
