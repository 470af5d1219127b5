/* MAGI-SPH unit (no LAMMPS dependency): points binned into cubic cells, to
   ask "is there a point with property X within distance r of this point?"
   cheaply when few points have X, and to list the points within r of a
   point. Used by pair magi's neighbor lists near the active set. */
#ifndef MAGI_PHYSICS_CELL_GRID_H
#define MAGI_PHYSICS_CELL_GRID_H

#include <vector>

namespace magi {

class CellGrid {
 public:
  // Bin points x[0..n) (x[i] points to 3 coordinates) into cubic cells of
  // edge >= r / sub over their bounding box; a query of radius <= r visits
  // the cells within sub of its own (sub = 2: 125 cells of (r/2)^3, 58 % of
  // the volume of 27 cells of r^3). The cell count is capped (the edge
  // grows when the points are spread far apart), so memory stays O(n).
  void build(const double *const *x, int n, double r, int sub = 1);

  // Select the points with flag[j] != 0, listed per cell: queries visit only
  // them, and a point far from every flagged point costs only empty cells.
  void mark(const char *flag);

  // Is there a flagged point (of the last mark()) within distance r (< r, as
  // the kernel support) of the point xi? r must not exceed build()'s r.
  bool any_within(const double *xi, double r) const;

  // Call f(j) for every point j within distance r (< r) of xi for which
  // skip(j) is false (asked first: it saves the distance); r must not
  // exceed build()'s r.
  template <class Skip, class F> void for_each_within(const double *xi, double r, Skip skip, F f) const
  {
    const double r2 = r * r;
    rows_around(xi, [&](int c0, int c1) {
      // the bound once: f may write memory the compiler cannot rule out
      const int mend = start[c1 + 1];
      for (int m = start[c0]; m < mend; m++) {
        const int j = index[m];
        if (skip(j)) continue;
        // coordinates in cell order: the scan reads memory in sequence
        const double dx = xi[0] - cxyz[3 * m], dy = xi[1] - cxyz[3 * m + 1], dz = xi[2] - cxyz[3 * m + 2];
        if (dx * dx + dy * dy + dz * dz < r2) f(j);
      }
      return false;
    });
  }
  template <class F> void for_each_within(const double *xi, double r, F f) const
  {
    for_each_within(xi, r, [](int) { return false; }, f);
  }

  int cells() const { return static_cast<int>(start.size()) - 1; }
  double edge() const { return 1.0 / inv_edge; }

 private:
  double lo[3] = {0.0, 0.0, 0.0};
  double inv_edge = 1.0;
  int nc[3] = {1, 1, 1};
  int sub_ = 1;
  std::vector<int> start;    // points of cell c: index[start[c] .. start[c+1])
  std::vector<int> index;
  std::vector<double> cxyz;    // their coordinates, in the same order
  std::vector<double> fxyz;    // the flagged points' coordinates, in findex's order
  std::vector<int> fstart;    // flagged points of cell c: findex[fstart[c] .. fstart[c+1])
  std::vector<int> findex;
  int clamp_cell(double xk, int k) const
  {
    const int c = static_cast<int>((xk - lo[k]) * inv_edge);
    return c < 0 ? 0 : (c > nc[k] - 1 ? nc[k] - 1 : c);
  }
  // Call visit(c0, c1) for each row of cells c0..c1 (contiguous in the
  // sorted order) within sub cells of xi's cell; stop when visit says true.
  // A point outside the box of the points is clamped to a face cell: the
  // block around it still holds every point within r.
  template <class V> bool rows_around(const double *xi, V visit) const
  {
    int ci[3];
    for (int k = 0; k < 3; k++) ci[k] = clamp_cell(xi[k], k);
    for (int cz = lower(ci[2]); cz <= upper(ci[2], 2); cz++)
      for (int cy = lower(ci[1]); cy <= upper(ci[1], 1); cy++) {
        const int row = (cz * nc[1] + cy) * nc[0];
        if (visit(row + lower(ci[0]), row + upper(ci[0], 0))) return true;
      }
    return false;
  }
  int lower(int c) const { return c > sub_ ? c - sub_ : 0; }
  int upper(int c, int k) const { return c < nc[k] - 1 - sub_ ? c + sub_ : nc[k] - 1; }
};

}    // namespace magi

#endif
