/* MAGI-SPH unit (no LAMMPS dependency): see cell_grid.h. */
#include "cell_grid.h"

#include <algorithm>
#include <cmath>

namespace magi {

void CellGrid::build(const double *const *x, int n, double r, int sub)
{
  sub_ = sub > 1 ? sub : 1;
  double hi[3];
  for (int k = 0; k < 3; k++) {
    lo[k] = n ? x[0][k] : 0.0;
    hi[k] = lo[k];
  }
  for (int i = 1; i < n; i++)
    for (int k = 0; k < 3; k++) {
      lo[k] = std::min(lo[k], x[i][k]);
      hi[k] = std::max(hi[k], x[i][k]);
    }
  // no more cells than about 2 per point: a few atoms flung far away must
  // not make the grid huge (their cells merge, queries stay correct)
  double edge = r > 0.0 ? r / sub_ : 1.0;
  const double cap = 2.0 * n + 8.0;
  for (;;) {
    double count = 1.0;
    for (int k = 0; k < 3; k++) count *= std::floor((hi[k] - lo[k]) / edge) + 1.0;
    if (count <= cap) break;
    edge *= 1.5;
  }
  inv_edge = 1.0 / edge;
  for (int k = 0; k < 3; k++) nc[k] = static_cast<int>(std::floor((hi[k] - lo[k]) * inv_edge)) + 1;
  const int ncell = nc[0] * nc[1] * nc[2];

  // counting sort of the points by cell
  start.assign(ncell + 1, 0);
  std::vector<int> cell(n);
  for (int i = 0; i < n; i++) {
    cell[i] = (clamp_cell(x[i][2], 2) * nc[1] + clamp_cell(x[i][1], 1)) * nc[0] + clamp_cell(x[i][0], 0);
    start[cell[i] + 1]++;
  }
  for (int c = 0; c < ncell; c++) start[c + 1] += start[c];
  index.resize(n);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int i = 0; i < n; i++) index[fill[cell[i]]++] = i;
  cxyz.resize(3 * static_cast<size_t>(n));
  for (int m = 0; m < n; m++)
    for (int k = 0; k < 3; k++) cxyz[3 * m + k] = x[index[m]][k];
  fstart.assign(ncell + 1, 0);
  findex.clear();
  fxyz.clear();
}

void CellGrid::mark(const char *flag)
{
  const int ncell = cells();
  fstart.assign(ncell + 1, 0);
  findex.clear();
  fxyz.clear();
  for (int c = 0; c < ncell; c++) {
    for (int m = start[c]; m < start[c + 1]; m++)
      if (flag[index[m]]) {
        findex.push_back(index[m]);
        fxyz.insert(fxyz.end(), cxyz.begin() + 3 * m, cxyz.begin() + 3 * m + 3);
      }
    fstart[c + 1] = static_cast<int>(findex.size());
  }
}

bool CellGrid::any_within(const double *xi, double r) const
{
  const double r2 = r * r;
  return rows_around(xi, [&](int c0, int c1) {
    for (int m = fstart[c0]; m < fstart[c1 + 1]; m++) {
      const double dx = xi[0] - fxyz[3 * m], dy = xi[1] - fxyz[3 * m + 1], dz = xi[2] - fxyz[3 * m + 2];
      if (dx * dx + dy * dy + dz * dz < r2) return true;
    }
    return false;
  });
}

}    // namespace magi
