/* ----------------------------------------------------------------------
   MAGI-SPH: pair style magi, the summation density pass, eq. (23):
   rho_i = sum_j m_j W_ij, the self term and mirror images included; the
   ghosts' partial sums return to their owners.

   Without mirror planes the pass runs in block form (issue 19), as the
   force loop does (pair_magi_block.h): per atom i its half list is taken
   64 candidates at a time, those inside the support kept without a
   branch, W of the kept pairs computed in one loop the compiler
   vectorises (Kernel::w_block), and m_j W, m_i W added to i and j in
   neighbor order: the sums of the scalar pass, bit for bit, at each
   vector level of pair_style magi simd (simd_level.h). With mirror
   planes the scalar pass (the image masks branch per pair on data).
   Compiled with -fno-trapping-math (CMakeLists.txt): the values are the
   same, only the vectorisation needs it.
------------------------------------------------------------------------- */

#include "pair_magi.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "force.h"
#include "neigh_list.h"
#include "pair_block_select.h"
#include "pair_block_select_avx2.h"
#include "simd_level.h"
#include "thread_accum.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace magi;

namespace {

// the kept candidates of one block of i's list: which atom j, |x_i - x_j|^2
// and h_ij, then |x_i - x_j| and W
struct SumBlock {
  static constexpr int B = 64;
  int j[B];
  double rsq[B], hij[B], r[B], w[B];
};

// what the block pass reads
struct SumInput {
  const int *ilist, *numneigh;
  int *const *firstneigh;
  const double *x;    // Memory::grow: one contiguous array
  const double *h, *rmass;
  const int *type;
  double *const *cutsq;
  double cutsq_all;    // > 0: every type pair's cutsq (type not read)
  const Kernel *kern;
  double s2;    // the keep's squared support (below)
  int nlocal;
};

// The distance test of candidates jlist[j0..j1) at LEVEL into blk, with
// the per-type cutoffs cuti (PERTYPE) or the one cutoff cuti[0]
template <int LEVEL, bool PERTYPE>
MAGI_HOT_INLINE int sum_select(const int *jlist, int j0, int j1, const SumInput &in, const double *cuti,
                               const double xhi[4], SumBlock &blk)
{
#if MAGI_SIMD_X86
  if constexpr (LEVEL == SIMD_AVX512)
    return j1 - j0 >= SELECT_WIDE ? select_sum_pairs<8, PERTYPE>(jlist, j0, j1, NEIGHMASK, in.x, in.h, in.type, cuti,
                                                                 xhi, in.s2, blk.j, blk.rsq, blk.hij)
                                  : select_sum_pairs<4, PERTYPE>(jlist, j0, j1, NEIGHMASK, in.x, in.h, in.type, cuti,
                                                                 xhi, in.s2, blk.j, blk.rsq, blk.hij);
  if constexpr (LEVEL == SIMD_AVX2)
    return select_sum_pairs_avx2<PERTYPE>(jlist, j0, j1, NEIGHMASK, in.x, in.h, in.type, cuti, xhi, in.s2, blk.j,
                                          blk.rsq, blk.hij);
#endif
  return select_sum_pairs_scalar<PERTYPE>(jlist, j0, j1, NEIGHMASK, in.x, in.h, in.type, cuti, xhi, in.s2, blk.j,
                                          blk.rsq, blk.hij);
}

// The block pass over ilist[lo..hi) into r; the wrappers below compile it
// for one instruction set each (simd_level.h's MAGI_TARGET_*), LEVEL:
// which (SIMD_AVX512, SIMD_AVX2: the distance test in that level's
// instructions, pair_block_select.h, pair_block_select_avx2.h).
template <int NEWTON, int LEVEL> MAGI_HOT_INLINE void sum_block(const SumInput &in, int lo, int hi, double *r)
{
  const Kernel &kern = *in.kern;
  const double *xa = in.x, *h = in.h, *rmass = in.rmass;
  const int *type = in.type;
  const int nlocal = in.nlocal;
  SumBlock blk;
  for (int ii = lo; ii < hi; ii++) {
    const int i = in.ilist[ii];
    const double xhi[4] = {xa[3 * i], xa[3 * i + 1], xa[3 * i + 2], h[i]};
    const double mi = rmass[i];
    const double *cuti = in.cutsq_all > 0.0 ? &in.cutsq_all : in.cutsq[type[i]];
    // r[i] is added to in the scalar pass's order: what it holds (j's
    // shares of earlier atoms), the self term, the neighbors in order
    double ri = r[i] + mi * kern.w(0.0, xhi[3]);
    const int *jlist = in.firstneigh[i];
    const int jnum = in.numneigh[i];
    for (int j0 = 0; j0 < jnum; j0 += SumBlock::B) {
      const int j1 = jnum - j0 < SumBlock::B ? jnum : j0 + SumBlock::B;
      const int n = in.cutsq_all > 0.0 ? sum_select<LEVEL, false>(jlist, j0, j1, in, cuti, xhi, blk)
                                       : sum_select<LEVEL, true>(jlist, j0, j1, in, cuti, xhi, blk);
      if (n == 0) continue;
      for (int k = 0; k < n; k++) blk.r[k] = std::sqrt(blk.rsq[k]);
      kern.w_block(n, blk.r, blk.hij, blk.w);
      // the scalar pass's products and additions, in neighbor order (one
      // loop: each loop over n costs a mispredicted exit per block)
      for (int k = 0; k < n; k++) {
        const int j = blk.j[k];
        const double w = blk.w[k];
        ri += rmass[j] * w;
        if (NEWTON || j < nlocal) r[j] += mi * w;
      }
    }
    r[i] = ri;
  }
}

template <int NEWTON> MAGI_TARGET_BASE void sum_block_base(const SumInput &in, int lo, int hi, double *r)
{
  sum_block<NEWTON, SIMD_BASE>(in, lo, hi, r);
}
#if MAGI_SIMD_X86
template <int NEWTON>
MAGI_TARGET_AVX2 void sum_block_avx2(const SumInput &in, int lo, int hi, double *r)
{
  sum_block<NEWTON, SIMD_AVX2>(in, lo, hi, r);
}
template <int NEWTON>
MAGI_TARGET_AVX512 void sum_block_avx512(const SumInput &in, int lo, int hi, double *r)
{
  sum_block<NEWTON, SIMD_AVX512>(in, lo, hi, r);
}
#endif

template <int NEWTON> void sum_block_simd(int level, const SumInput &in, int lo, int hi, double *r)
{
  if (lo >= hi) return;
#if MAGI_SIMD_X86
  if (level == SIMD_AVX512) return sum_block_avx512<NEWTON>(in, lo, hi, r);
  if (level == SIMD_AVX2) return sum_block_avx2<NEWTON>(in, lo, hi, r);
#endif
  sum_block_base<NEWTON>(in, lo, hi, r);
}

}    // namespace

template <int NEWTON, int MIRROR> void PairMagi::sum_density()
{
  double **x = atom->x;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  double *rho = avec->rho;
  const double *h = avec->h;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const Kernel &kern = kernel;
  const double reach = mirror_reach();
  // the block's keep: inside the pair's cutoff (the scalar pass's test) and
  // inside the support to a relative 1e-12 (a few ulps would do): a pair
  // kept with W = 0 adds +0 (the sums are positive), so what decides the
  // bits is w_block's own test, the scalar w's
  const double s2 = kern.support() * kern.support() * (1.0 + 1e-12);

  for (int i = 0; i < (NEWTON ? nall : nlocal); i++) rho[i] = 0.0;

  // sum of m W over the images of particle b (mask P) seen from point a
  auto image_sum = [&](const double *xa, const double *xb, double hij, int mask) {
    double sum = 0.0;
    for (int P = mask; P; P = (P - 1) & mask) sum += kern.w(std::sqrt(mirror.image_distsq(xa, xb, P)), hij);
    return sum;
  };

  // the scalar pass (mirror planes) over ilist[lo..hi) into r
  auto run_scalar = [&](int lo, int hi, double *r) {
    const int *ilist = list->ilist, *numneigh = list->numneigh;
    int **firstneigh = list->firstneigh;
    for (int ii = lo; ii < hi; ii++) {
      const int i = ilist[ii];
      const int maski = MIRROR ? mirror.mask(x[i], reach) : 0;
      r[i] += rmass[i] * kern.w(0.0, h[i]);
      if (MIRROR) r[i] += rmass[i] * image_sum(x[i], x[i], h[i], maski);
      const int *jlist = firstneigh[i];
      for (int jj = 0; jj < numneigh[i]; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        const double rsq = dx * dx + dy * dy + dz * dz;
        if (rsq >= cutsq[type[i]][type[j]]) continue;
        const double hij = 0.5 * (h[i] + h[j]);
        double w = kern.w(std::sqrt(rsq), hij);
        if (MIRROR) {
          const int common = maski & mirror.mask(x[j], reach);
          // |x_i - x_j'| = |x_j - x_i'|: one image sum serves both particles
          if (common) w += image_sum(x[i], x[j], hij, common);
        }
        r[i] += rmass[j] * w;
        if (NEWTON || j < nlocal) r[j] += rmass[i] * w;
      }
    }
  };

  // one cutoff for every type pair (the usual case): the distance test
  // compares with it and does not read j's type
  double cutsq_all = cutsq[1][1];
  for (int t = 1; t <= atom->ntypes; t++)
    for (int u = 1; u <= atom->ntypes; u++)
      if (cutsq[t][u] != cutsq_all) cutsq_all = 0.0;
  const SumInput blockin{list->ilist, list->numneigh, list->firstneigh, nall ? x[0] : nullptr, h, rmass, type,
                         cutsq, cutsq_all, &kern, s2, nlocal};

  // the sums of the owned atoms ilist[lo..hi) into r (rho, or a thread's
  // copy of it under magi/omp: thread_accum.h)
  auto run = [&](int lo, int hi, double *r) {
    if constexpr (MIRROR)
      run_scalar(lo, hi, r);
    else
      sum_block_simd<NEWTON>(simd_level, blockin, lo, hi, r);
  };
  const int inum = list->inum, nthr = threads_for(inum), nacc = NEWTON ? nall : nlocal;
  if (nthr == 1)
    run(0, inum, rho);
  else {
    thr_rho->grow(nthr, 1);
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthr)
#endif
    {
      const int tid = magi_thread_id();
      int lo, hi;
      MagiThreadAccum::pair_range(tid, nthr, inum, list->ilist, list->numneigh, lo, hi);
      thr_rho->zero(tid, 1, 0, nullptr, nacc);
      run(lo, hi, tid ? thr_rho->copy(tid)[0] : rho);
#if defined(_OPENMP)
#pragma omp barrier
#endif
      thr_rho->reduce(rho, nthr, 1, 0, nullptr, nacc);
    }
  }
  if (NEWTON) {
    comm_stage = COMM_RHO;
    comm->reverse_comm(this);
  }
}

// PairMagi::compute (pair_magi.cpp) calls these four
template void PairMagi::sum_density<0, 0>();
template void PairMagi::sum_density<0, 1>();
template void PairMagi::sum_density<1, 0>();
template void PairMagi::sum_density<1, 1>();
