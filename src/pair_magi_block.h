/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the block form of pair style magi's neighbor loop (issue 19),
   used by PairMagi::eval (pair_magi_eval.h) for the standard terms
   without mirror images: per atom i, its neighbors are taken a block at a
   time; those inside the kernel support (and not skipped by activity) are
   gathered without branches (at simd avx512 with its gathers and
   compresses, pair_block_select.h; at avx2 with transposed loads and
   left-packs, pair_block_select_avx2.h), sph_pair_block (physics/sph_pair_block.h)
   computes their terms in a loop the compiler vectorises, and the terms
   are added to i and to each j in neighbor order, as the scalar loop adds
   them: the results are the scalar loop's, bit for bit.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_PAIR_BLOCK_H
#define LMP_MAGI_PAIR_BLOCK_H

#include "lmptype.h"
#include "magi_selection.h"
#include "neigh_list.h"

#include "pair_block_select.h"
#include "pair_block_select_avx2.h"
#include "physics/sph_pair_block.h"
#include "simd_level.h"

namespace LAMMPS_NS {

// One force evaluation over the half list hl: the records work (read),
// every atom's x and h (xh, xhc::: the distance test's) and the records
// accum (added to; with NEWTON off only the locals, below nlocal), the
// updated set upd (null: every atom), s2 the squared kernel support in
// units of h. ncomp, nskip: the neighbor pairs visited and skipped.
// LEVEL: the vector level it is compiled for (SIMD_AVX512, SIMD_AVX2: the
// distance test and the gather in that level's instructions,
// pair_block_select.h, pair_block_select_avx2.h).
template <int DENS, int VISC, int HEAT, int STRENGTH, int NEWTON, int LEVEL>
void magi_eval_block(const magi::PairTerms &pt, const MagiHalfList &hl, double *const *work, const double *xh,
                     double h_all, double *const *accum, int nlocal, const double *upd, double s2,
                     bigint &ncomp, bigint &nskip)
{
  using namespace magi;
  if (hl.inum == 0) return;
  // the records are one contiguous array (Memory::create): row j at base + j * SIZE
  const double *base = work[0];
  double *abase = accum[0];
  constexpr std::ptrdiff_t RS = rec::SIZE;
  constexpr bool GRAD = STRENGTH || VISC == VISC_BALSARA;
  // the distance tests without gather instructions (sse2, avx2) prefetch
  // each candidate's record; with strength the gather reads S/rho^2 too,
  // on the record's third line
  constexpr int LINE2 = STRENGTH ? rec::T : 0;
  PairBlock blk;
  blk.h_all = h_all;
  for (int ii = 0; ii < hl.inum; ii++) {
    const int i = hl.ilist[ii];
    const double *wi = base + i * RS;
    const double xhi[4] = {wi[rec::X], wi[rec::X + 1], wi[rec::X + 2], wi[rec::H]};
    double ci[acc::SIZE] = {0.0};
    const int *jlist = hl.firstneigh[i];
    const int jnum = hl.numneigh[i];
    // activity: an atom outside the updated set skips its neighbors outside it
    const double *skip_upd = !upd || upd[i] != 0.0 ? nullptr : upd;
    for (int j0 = 0; j0 < jnum; j0 += PairBlock::B) {
      const int j1 = jnum - j0 < PairBlock::B ? jnum : j0 + PairBlock::B;
      int n = 0, skipped = 0;
#if MAGI_SIMD_X86
      if constexpr (LEVEL == SIMD_AVX512) {
        if (j1 - j0 >= SELECT_WIDE) {
          n = blk.n = select_pairs<8>(jlist, j0, j1, NEIGHMASK, xh, xhi, s2, skip_upd, skipped, blk);
          gather_fields<8, DENS, VISC, HEAT, STRENGTH, RS>(blk, base);
        } else {
          n = blk.n = select_pairs<4>(jlist, j0, j1, NEIGHMASK, xh, xhi, s2, skip_upd, skipped, blk);
          gather_fields<4, DENS, VISC, HEAT, STRENGTH, RS>(blk, base);
        }
      } else if constexpr (LEVEL == SIMD_AVX2) {
        n = blk.n = select_pairs_avx2<RS, LINE2>(jlist, j0, j1, NEIGHMASK, xh, xhi, s2, skip_upd, skipped, blk, base);
        gather_fields_avx2<DENS, VISC, HEAT, STRENGTH, RS>(blk, base);
      } else
#endif
      {
        n = blk.n =
            select_pairs_scalar<RS, LINE2>(jlist, j0, j1, NEIGHMASK, xh, xhi, s2, skip_upd, skipped, blk, base,
                                           h_all);
        gather_fields_scalar<DENS, VISC, HEAT, STRENGTH, RS>(blk, base);
      }
      nskip += skipped;
      ncomp += (j1 - j0) - skipped;
      if (n == 0) continue;
      sph_pair_block<DENS, VISC, HEAT, STRENGTH>(pt, wi, blk);
      // add the terms in neighbor order (sph_pair's order of additions)
      for (int k = 0; k < n; k++) {
        const int j = blk.j[k];
        ci[acc::DRHO] += blk.drho_a[k];
        if (GRAD)
          for (int c = 0; c < 9; c++) ci[acc::L + c] -= blk.la[c][k];
        for (int c = 0; c < 3; c++) ci[acc::F + c] += blk.fa[c][k];
        ci[acc::DE] += blk.de_a[k];
        if (HEAT & HEAT_WALL) ci[acc::DE] += blk.heat_a[k];
        if (HEAT & HEAT_CONDUCTION) ci[acc::DE] += blk.cond_a[k];
        if (!NEWTON && j >= nlocal) continue;
        double *cj = abase + j * std::ptrdiff_t(acc::SIZE);
        cj[acc::DRHO] += blk.drho_b[k];
        if (GRAD)
          for (int c = 0; c < 9; c++) cj[acc::L + c] -= blk.lb[c][k];
        for (int c = 0; c < 3; c++) cj[acc::F + c] -= blk.fa[c][k];
        cj[acc::DE] += blk.de_b[k];
        if (HEAT & HEAT_WALL) cj[acc::DE] += blk.heat_b[k];
        if (HEAT & HEAT_CONDUCTION) cj[acc::DE] += blk.cond_b[k];
      }
    }
    double *acci = abase + i * std::ptrdiff_t(acc::SIZE);
    constexpr int ncols = GRAD ? acc::L + 9 : acc::L;
    for (int k = 0; k < ncols; k++) acci[k] += ci[k];
  }
}

// The block loop compiled for one instruction set (simd_level.h's
// MAGI_TARGET_*: `flatten` inlines sph_pair_block and the kernel's block
// loops into it); the code outside stays plain x86-64.
#define MAGI_BLOCK_PARAMS                                                                                  \
  const magi::PairTerms &pt, const MagiHalfList &hl, double *const *work, const double *xh, double h_all,  \
      double *const *accum, int nlocal, const double *upd, double s2, bigint &ncomp, bigint &nskip
#define MAGI_BLOCK_ARGS pt, hl, work, xh, h_all, accum, nlocal, upd, s2, ncomp, nskip

template <int DENS, int VISC, int HEAT, int STRENGTH, int NEWTON>
MAGI_TARGET_BASE void magi_eval_block_base(MAGI_BLOCK_PARAMS)
{
  magi_eval_block<DENS, VISC, HEAT, STRENGTH, NEWTON, magi::SIMD_BASE>(MAGI_BLOCK_ARGS);
}

#if MAGI_SIMD_X86
template <int DENS, int VISC, int HEAT, int STRENGTH, int NEWTON>
MAGI_TARGET_AVX2 void magi_eval_block_avx2(MAGI_BLOCK_PARAMS)
{
  magi_eval_block<DENS, VISC, HEAT, STRENGTH, NEWTON, magi::SIMD_AVX2>(MAGI_BLOCK_ARGS);
}

template <int DENS, int VISC, int HEAT, int STRENGTH, int NEWTON>
MAGI_TARGET_AVX512 void magi_eval_block_avx512(MAGI_BLOCK_PARAMS)
{
  magi_eval_block<DENS, VISC, HEAT, STRENGTH, NEWTON, magi::SIMD_AVX512>(MAGI_BLOCK_ARGS);
}
#endif

// the block loop at the run's level (simd_run_level: what the CPU has)
template <int DENS, int VISC, int HEAT, int STRENGTH, int NEWTON>
void magi_eval_block_simd(int level, MAGI_BLOCK_PARAMS)
{
#if MAGI_SIMD_X86
  if (level == magi::SIMD_AVX512) return magi_eval_block_avx512<DENS, VISC, HEAT, STRENGTH, NEWTON>(MAGI_BLOCK_ARGS);
  if (level == magi::SIMD_AVX2) return magi_eval_block_avx2<DENS, VISC, HEAT, STRENGTH, NEWTON>(MAGI_BLOCK_ARGS);
#endif
  magi_eval_block_base<DENS, VISC, HEAT, STRENGTH, NEWTON>(MAGI_BLOCK_ARGS);
}

#undef MAGI_BLOCK_PARAMS
#undef MAGI_BLOCK_ARGS

}    // namespace LAMMPS_NS

#endif
