/* ----------------------------------------------------------------------
   MAGI-SPH: neighbor lists near the active set (see near_lists.h).
------------------------------------------------------------------------- */

#include "activity/near_lists.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "neighbor.h"

#include <algorithm>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   The half list of the pairs that have an atom within two hops of the
   active set (a hop is a distance between two atoms: half a LAMMPS
   neighbor cutoff R = 2 h_max + skin first, the list cutoff rlist after).
   The updated set (within 2h of an active atom) is inside while the active
   set stays within the first hop; every partner of an updated atom is
   found by the search, wherever it is. Levels spread hop by hop with a
   forward communication after each, so ghosts carry their owners' levels.
   A pair of two listed atoms is kept once (owned: by the earlier of their
   cell-order slots; ghost: by coordinates, as LAMMPS's newton lists do); a
   pair with an unlisted partner is kept by the listed atom's owner only.
------------------------------------------------------------------------- */

void MagiNearLists::build(double rlist, const std::vector<char> &seed,
                          const std::function<void()> &comm_levels, double margin, double half_support)
{
  double **x = atom->x;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const double hop1 = 0.5 * neighbor->cutneighmax;
  constexpr double UNREACHED = 3.0;
  if ((int) level.size() < atom->nmax) {
    level.resize(atom->nmax);
    flag.resize(atom->nmax);
  }
  for (int i = 0; i < nall; i++) level[i] = seed[i] ? 0.0 : UNREACHED;
  grid.build(x, nall, rlist, 2);
  for (int k = 1; k <= 2; k++) {
    for (int j = 0; j < nall; j++) flag[j] = level[j] <= k - 1;
    grid.mark(flag.data());
    const double r = k == 1 ? hop1 : rlist;
    for (int i = 0; i < nlocal; i++)
      if (level[i] == UNREACHED && grid.any_within(x[i], r)) level[i] = k;
    comm_levels();
  }

  // ilist (in the grid's cell order: neighbouring rows of the list are
  // neighbours in space), and numneigh and firstneigh indexed by atom, as
  // LAMMPS's are. A pair of two listed owned atoms is kept by the one
  // earlier in cell order: the grid scans the slots behind i for the other
  // partners only (unlisted atoms and ghosts).
  enum : char { UNLISTED = 0, OWNED = 1, GHOST = 2 };
  kind.resize(nall);
  for (int m = 0; m < nall; m++) {
    const int j = grid.point(m);
    kind[m] = level[j] > 2.0 ? UNLISTED : (j < nlocal ? OWNED : GHOST);
    flag[j] = kind[m] != OWNED;
  }
  grid.mark(flag.data());
  const char *kd = kind.data();
  // variable h: every pair within rlist would be every pair within the
  // largest support. A pair can come within its support k (h_i + h_j), k =
  // half_support, before the next LAMMPS build only if it is within hb_i +
  // hb_j + margin now: each atom's drift plus growth of k h since that build
  // stays below skin/2 (smoothing.cpp's trigger), and the margin holds the
  // drift since it (rlist's room beyond the largest support).
  const bool sized = margin >= 0.0;
  if (sized) {
    const double *h = static_cast<AtomVecMagi *>(atom->avec)->h, *radius = atom->radius;
    hb.resize(nall);
    for (int j = 0; j < nall; j++) hb[j] = std::max(half_support * h[j], radius[j]);
  }
  ilist.clear();
  numneigh.assign(nlocal, 0);
  // the last list's size is a good guess for this one (no regrowth)
  const size_t guess = pairs.size() + pairs.size() / 8;
  pairs.clear();
  pairs.reserve(guess);
  for (int mi = 0; mi < nall; mi++) {
    if (kd[mi] != OWNED) continue;
    const int i = grid.point(mi);
    const double *xi = x[i];
    const size_t first = pairs.size();
    grid.for_each_slot_within_after(xi, mi, rlist, [&](int m) {
      const int j = grid.point(m);
      // a listed ghost: one of the two ranks keeps the pair, by coordinates
      if (kd[m] == GHOST &&
          (x[j][2] < xi[2] ||
           (x[j][2] == xi[2] && (x[j][1] < xi[1] || (x[j][1] == xi[1] && x[j][0] < xi[0])))))
        return;
      if (sized) {
        const double dx = xi[0] - x[j][0], dy = xi[1] - x[j][1], dz = xi[2] - x[j][2];
        const double reach = hb[i] + hb[j] + margin;
        if (dx * dx + dy * dy + dz * dz > reach * reach) return;
      }
      pairs.push_back(j);
    });
    ilist.push_back(i);
    numneigh[i] = static_cast<int>(pairs.size() - first);
  }
  firstneigh.assign(nlocal, nullptr);
  size_t offset = 0;
  for (const int i : ilist) {
    firstneigh[i] = pairs.data() + offset;
    offset += numneigh[i];
  }
  // the atoms the sums can touch (listed or a partner): the force
  // evaluation prepares and accumulates records for these only
  for (int j = 0; j < nall; j++) flag[j] = 0;
  for (const int i : ilist) flag[i] = 1;
  for (const int j : pairs) flag[j] = 1;
  touch.clear();
  for (int j = 0; j < nall; j++)
    if (flag[j]) touch.push_back(j);
  nbuilds++;
}

/* ---------------------------------------------------------------------- */

MagiHalfList MagiNearLists::lists() const
{
  return {static_cast<int>(ilist.size()), ilist.data(), numneigh.data(), firstneigh.data()};
}

double MagiNearLists::memory_usage() const
{
  double bytes = static_cast<double>(pairs.capacity() + ilist.capacity() + numneigh.capacity()) * sizeof(int);
  bytes += static_cast<double>(firstneigh.capacity()) * sizeof(int *);
  bytes += static_cast<double>(level.capacity()) * (sizeof(double) + sizeof(char));
  bytes += static_cast<double>(hb.capacity()) * sizeof(double);
  return bytes;
}
