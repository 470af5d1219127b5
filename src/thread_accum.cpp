/* ----------------------------------------------------------------------
   MAGI-SPH: thread-private accumulators of pair_style magi/omp
   (thread_accum.h).
------------------------------------------------------------------------- */

#include "thread_accum.h"

#include "atom.h"
#include "memory.h"

using namespace LAMMPS_NS;

MagiThreadAccum::~MagiThreadAccum()
{
  for (double **c : copies) memory->destroy(c);
}

void MagiThreadAccum::grow(int nthr, int w)
{
  const int want = nthr > 1 ? nthr - 1 : 0;
  if (atom->nmax > nmax || w != width || static_cast<int>(copies.size()) < want) {
    for (double **c : copies) memory->destroy(c);
    copies.assign(want, nullptr);
    nmax = atom->nmax;
    width = w;
    for (auto &c : copies) memory->create(c, nmax, width, "pair:thread_accum");
  }
}

void MagiThreadAccum::zero(int tid, int ncols, int ntouch, const int *touch, int nacc) const
{
  if (tid == 0) return;
  double *b = copy(tid)[0];
  const int n = touch ? ntouch : nacc;
  for (int k = 0; k < n; k++) {
    const int i = touch ? touch[k] : k;
    if (i >= nacc) break;
    double *r = b + static_cast<std::ptrdiff_t>(i) * width;
    for (int c = 0; c < ncols; c++) r[c] = 0.0;
  }
}

void MagiThreadAccum::reduce(double *base, int nthr, int ncols, int ntouch, const int *touch, int nacc) const
{
  int n = touch ? ntouch : nacc;
  // touch ascends: the atoms below nacc are its first entries
  if (touch)
    while (n > 0 && touch[n - 1] >= nacc) n--;
#if defined(_OPENMP)
#pragma omp for schedule(static)
#endif
  for (int k = 0; k < n; k++) {
    const int i = touch ? touch[k] : k;
    double *r = base + static_cast<std::ptrdiff_t>(i) * width;
    for (int t = 1; t < nthr; t++) {
      const double *s = copy(t)[0] + static_cast<std::ptrdiff_t>(i) * width;
      for (int c = 0; c < ncols; c++) r[c] += s[c];
    }
  }
}

double MagiThreadAccum::memory_usage() const
{
  return static_cast<double>(copies.size()) * nmax * width * sizeof(double);
}
