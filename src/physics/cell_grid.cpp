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
  slots.resize(n);
  cx.resize(n);
  cy.resize(n);
  cz.resize(n);
  for (int m = 0; m < n; m++) {
    const double *xm = x[index[m]];
    slots[index[m]] = m;
    cx[m] = xm[0];
    cy[m] = xm[1];
    cz[m] = xm[2];
  }
  fstart.assign(ncell + 1, 0);
  fslot.clear();
  fxyz.clear();
  nflag = 0;
  fnear.assign(ncell, 0);
}

void CellGrid::mark(const char *flag)
{
  const int ncell = cells();
  fstart.assign(ncell + 1, 0);
  fslot.clear();
  for (int c = 0; c < ncell; c++) {
    for (int m = start[c]; m < start[c + 1]; m++)
      if (flag[index[m]]) fslot.push_back(m);
    fstart[c + 1] = static_cast<int>(fslot.size());
  }
  nflag = static_cast<int>(fslot.size());
  // fnear[c]: a flagged point in the block of cells a query from c visits
  // (within sub_ cells on each axis), by three one-axis dilations; a query
  // far from every flagged point then costs one lookup
  fnear.assign(ncell, 0);
  for (int c = 0; c < ncell; c++) fnear[c] = fstart[c + 1] > fstart[c];
  std::vector<char> tmp(ncell);
  const int stride[3] = {1, nc[0], nc[0] * nc[1]};
  for (int k = 0; k < 3; k++) {
    int c = 0;
    for (int cz = 0; cz < nc[2]; cz++)
      for (int cy = 0; cy < nc[1]; cy++)
        for (int cx0 = 0; cx0 < nc[0]; cx0++, c++) {
          const int ck = k == 0 ? cx0 : (k == 1 ? cy : cz);
          char any = 0;
          for (int d = lower(ck); d <= upper(ck, k) && !any; d++) any = fnear[c + (d - ck) * stride[k]];
          tmp[c] = any;
        }
    fnear.swap(tmp);
  }
  fxyz.resize(3 * static_cast<size_t>(nflag));
  for (int k = 0; k < nflag; k++) {
    fxyz[k] = cx[fslot[k]];
    fxyz[nflag + k] = cy[fslot[k]];
    fxyz[2 * nflag + k] = cz[fslot[k]];
  }
}

bool CellGrid::any_within(const double *xi, double r) const
{
  const int c = (clamp_cell(xi[2], 2) * nc[1] + clamp_cell(xi[1], 1)) * nc[0] + clamp_cell(xi[0], 0);
  if (!fnear[c]) return false;
  const double r2 = r * r;
  return rows_around(xi, [&](int c0, int c1) {
    const double *fx = fxyz.data(), *fy = fx + nflag, *fz = fy + nflag;
    for (int m = fstart[c0]; m < fstart[c1 + 1]; m++) {
      const double dx = xi[0] - fx[m], dy = xi[1] - fy[m], dz = xi[2] - fz[m];
      if (dx * dx + dy * dy + dz * dz < r2) return true;
    }
    return false;
  });
}

}    // namespace magi
