/* MAGI-SPH unit (no LAMMPS dependency): points binned into cubic cells, to
   ask "is there a point with property X within distance r of this point?"
   cheaply when few points have X. Used by fix magi/leapfrog's activity to
   find the atoms a few kernel supports away from the active set. */
#ifndef MAGI_PHYSICS_CELL_GRID_H
#define MAGI_PHYSICS_CELL_GRID_H

#include <vector>

namespace magi {

class CellGrid {
 public:
  // Bin points x[0..n) (x[i] points to 3 coordinates) into cells of edge
  // >= r over their bounding box. The cell count is capped (the edge grows
  // when the points are spread far apart), so memory stays O(n).
  void build(const double *const *x, int n, double r);

  // Select the points with flag[j] != 0, listed per cell: queries visit only
  // them, and a point far from every flagged point costs 27 empty cells.
  void mark(const char *flag);

  // Is there a flagged point (of the last mark()) within distance r (< r, as
  // the kernel support) of the point xi? r must not exceed build()'s edge.
  bool any_within(const double *xi, double r) const;

  int cells() const { return static_cast<int>(start.size()) - 1; }
  double edge() const { return 1.0 / inv_edge; }

 private:
  const double *const *x_ = nullptr;
  double lo[3] = {0.0, 0.0, 0.0};
  double inv_edge = 1.0;
  int nc[3] = {1, 1, 1};
  std::vector<int> start;      // points of cell c: index[start[c] .. start[c+1])
  std::vector<int> index;
  std::vector<int> fstart;     // flagged points of cell c: findex[fstart[c] .. fstart[c+1])
  std::vector<int> findex;
  int cell_of(const double *p) const;
};

}    // namespace magi

#endif
