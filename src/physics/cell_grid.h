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

  // Points are kept in cell order; a slot m (0 <= m < n) is a position in
  // that order: point(m) is the point there, slot(i) where point i is.
  // Neighbouring slots are neighbouring in space, so a loop over slots
  // reads memory in sequence and a slot order decides "each pair once"
  // without touching per-point arrays.
  int point(int m) const { return index[m]; }
  int slot(int i) const { return slots[i]; }

  // Call f(m) for every slot m whose point is within distance r (< r) of
  // xi; r must not exceed build()'s r.
  template <class F> void for_each_slot_within(const double *xi, double r, F f) const
  {
    const double r2 = r * r;
    rows_around(xi, [&](int c0, int c1) {
      scan(xi, r2, cx.data(), cy.data(), cz.data(), nullptr, start[c0], start[c1 + 1], f);
      return false;
    });
  }

  // The same, but of the slots up to mi only the flagged ones (of the last
  // mark()): with mi the slot of xi's own point and the points that must be
  // found from both sides flagged, every other pair is found once, from its
  // earlier slot, and the rows behind mi cost only their flagged points.
  template <class F> void for_each_slot_within_after(const double *xi, int mi, double r, F f) const
  {
    const double r2 = r * r;
    const double *fx = fxyz.data(), *fy = fx + nflag, *fz = fy + nflag;
    rows_around(xi, [&](int c0, int c1) {
      const int s0 = start[c0], s1 = start[c1 + 1];
      if (s0 <= mi) {
        // flagged slots up to mi (fslot ascends), then every slot after
        const int f0 = fstart[c0], f1 = fstart[c1 + 1];
        int fend = f0;
        while (fend < f1 && fslot[fend] <= mi) fend++;
        scan(xi, r2, fx, fy, fz, fslot.data(), f0, fend, f);
      }
      scan(xi, r2, cx.data(), cy.data(), cz.data(), nullptr, s0 > mi ? s0 : mi + 1, s1, f);
      return false;
    });
  }

  // Call f(j) for every point j within distance r (< r) of xi for which
  // skip(j) is false; r must not exceed build()'s r.
  template <class Skip, class F> void for_each_within(const double *xi, double r, Skip skip, F f) const
  {
    for_each_slot_within(xi, r, [&](int m) {
      const int j = index[m];
      if (!skip(j)) f(j);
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
  std::vector<int> index;    // point of each slot
  std::vector<int> slots;    // slot of each point
  std::vector<double> cx, cy, cz;    // coordinates by slot
  static constexpr int BLOCK = 64;
  // the flagged slots, cell by cell (ascending): fslot[fstart[c] .. fstart[c+1]),
  // and their coordinates: x in fxyz[0 .. nflag), y after, z after that
  std::vector<int> fstart, fslot;
  std::vector<double> fxyz;
  int nflag = 0;
  std::vector<char> fnear;    // a flagged point within a query's block of cells

  // f(m) for the slots m of entries k in [k0, k1) within r of xi (r2 = r^2),
  // with entry k at slot k (map null) or map[k] and its coordinates at
  // px[k], py[k], pz[k]. The distances of a block are computed without
  // branches (the compiler vectorises them) and only the hits go on: a hit
  // rate of about 1/4, in runs, defeats branch prediction.
  template <class F>
  static void scan(const double *xi, double r2, const double *px, const double *py, const double *pz,
                   const int *map, int k0, int k1, F &f)
  {
    double d2[BLOCK];
    int hits[BLOCK];
    for (int b0 = k0; b0 < k1; b0 += BLOCK) {
      const int nb = k1 - b0 < BLOCK ? k1 - b0 : BLOCK;
      for (int t = 0; t < nb; t++) {
        const double dx = xi[0] - px[b0 + t], dy = xi[1] - py[b0 + t], dz = xi[2] - pz[b0 + t];
        d2[t] = dx * dx + dy * dy + dz * dz;
      }
      int nh = 0;
      for (int t = 0; t < nb; t++) {
        hits[nh] = b0 + t;
        nh += d2[t] < r2;
      }
      for (int q = 0; q < nh; q++) f(map ? map[hits[q]] : hits[q]);
    }
  }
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
