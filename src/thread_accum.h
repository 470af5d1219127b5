/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: thread-private accumulators for the threaded pair sums of
   pair_style magi/omp (issue 19), in the spirit of LAMMPS's ThrData
   (src/OPENMP/thr_data.h): the owned atoms i are split among the threads
   in contiguous ranges of the half list; thread 0 adds to the shared
   per-atom array itself, thread t > 0 to a private copy of it (the
   half list adds j's share too, and j may be anyone's), and the copies are
   added to the shared array afterwards, atom by atom in thread order.
   ThrData cannot be reused for this: it carries f, torque, de, drho of
   LAMMPS's own arrays, while the pair sums accumulate a record of 5 or 14
   columns per atom (force, density and energy rates, velocity gradient)
   and the summation density a column of its own.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_THREAD_ACCUM_H
#define LMP_MAGI_THREAD_ACCUM_H

#include "pointers.h"

#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace LAMMPS_NS {

// the calling thread's number in its team (0 outside a parallel region)
inline int magi_thread_id()
{
#if defined(_OPENMP)
  return omp_get_thread_num();
#else
  return 0;
#endif
}

class MagiThreadAccum : protected Pointers {
 public:
  explicit MagiThreadAccum(class LAMMPS *lmp) : Pointers(lmp) {}
  ~MagiThreadAccum() override;

  // the contiguous range [from, to) of n items that thread tid of nthr
  // works on (LAMMPS's loop_setup_thr: equal shares, the first ones larger)
  static void range(int tid, int nthr, int n, int &from, int &to)
  {
    const int chunk = n / nthr, rest = n % nthr;
    from = tid * chunk + (tid < rest ? tid : rest);
    to = from + chunk + (tid < rest ? 1 : 0);
  }

  // the contiguous range [from, to) of a half list's atoms ilist[0..inum)
  // that thread tid of nthr works on: equal shares of neighbor pairs, not
  // of atoms (a half list holds unequal shares: in a rod the atoms at the
  // end the bin stencil points to hold fewer; equal atom counts left one
  // thread 16 % more pairs). numneigh null: equal shares of atoms.
  static void pair_range(int tid, int nthr, int inum, const int *ilist, const int *numneigh, int &from, int &to)
  {
    if (!numneigh || nthr == 1) return range(tid, nthr, inum, from, to);
    bigint total = 0;
    for (int ii = 0; ii < inum; ii++) total += numneigh[ilist[ii]];
    // thread t starts at the first atom whose preceding pairs reach t/nthr of them
    const bigint lo = total * tid / nthr, hi = total * (tid + 1) / nthr;
    bigint before = 0;
    from = tid == 0 ? 0 : -1;
    to = inum;
    for (int ii = 0; ii < inum; ii++) {
      if (from < 0 && before >= lo) from = ii;
      if (tid + 1 < nthr && before >= hi) {
        to = ii;
        break;
      }
      before += numneigh[ilist[ii]];
    }
    if (from < 0) from = inum;
    if (to < from) to = from;
  }

  // private arrays of width columns for threads 1..nthr-1, each with
  // atom->nmax rows (row i at copy(t)[0] + i * width); thread 0's is the
  // caller's shared array
  void grow(int nthr, int width);
  double **copy(int tid) const { return copies[tid - 1]; }

  // Zero, in thread tid's own copy (tid > 0), the first ncols columns of
  // the atoms the shared array accumulates: touch[0..ntouch) below nacc
  // (touch ascends; null: atoms 0..nacc). Called by thread tid itself
  // (first touch: its pages stay near it).
  void zero(int tid, int ncols, int ntouch, const int *touch, int nacc) const;
  // Add the copies of threads 1..nthr-1, in that order, to the first ncols
  // columns of the shared array base (row i at base + i * width), for the
  // same atoms; called by every thread of the team (omp for inside).
  void reduce(double *base, int nthr, int ncols, int ntouch, const int *touch, int nacc) const;

  double memory_usage() const;

 private:
  std::vector<double **> copies;
  int nmax = 0, width = 0;
};

// The first of the atoms 0..n-1 with the best value, on nthr threads: each
// searches its range, the ranges are taken in order, so the atom found is
// the serial loop's. value(i, v): atom i's value v, false if it does not
// count; better(a, b): a beats b (strictly); a range stops early at a value
// for which enough(v) holds. best: the starting value in, the best out;
// returns the atom (-1: none beat the start).
template <class T, class Value, class Better, class Enough>
int magi_first_best(int n, int nthr, T &best, Value value, Better better, Enough enough)
{
  std::vector<T> tbest(nthr, best);
  std::vector<int> tidx(nthr, -1);
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthr) if (nthr > 1)
#endif
  {
    const int tid = magi_thread_id();
    int lo, hi;
    MagiThreadAccum::range(tid, nthr, n, lo, hi);
    T v;
    for (int i = lo; i < hi && !enough(tbest[tid]); i++)
      if (value(i, v) && better(v, tbest[tid])) tbest[tid] = v, tidx[tid] = i;
  }
  int idx = -1;
  for (int t = 0; t < nthr; t++)
    if (better(tbest[t], best)) best = tbest[t], idx = tidx[t];
  return idx;
}

}    // namespace LAMMPS_NS

#endif
