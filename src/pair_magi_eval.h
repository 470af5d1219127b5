/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the force evaluation of pair style magi, one pass over the
   half neighbor list, as a template over the run's options (included by
   pair_magi_eval.cpp, pair_magi_eval_particle.cpp and
   pair_magi_eval_riemann.cpp, which instantiate it: the constant and the
   per-particle viscosities and the Riemann solver compile apart).
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_MAGI_EVAL_H
#define LMP_PAIR_MAGI_EVAL_H

#include "pair_magi.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "error.h"
#include "force.h"
#include "magi_selection.h"
#include "neigh_list.h"
#include "pair_magi_block.h"
#include "thread_accum.h"

#include <vector>

namespace LAMMPS_NS {

using namespace magi;


// a spin (W xy xz yz, the antisymmetric velocity gradient) reflected in
// the planes of P: the antisymmetric part of R W R
inline void reflect_spin(const MirrorPlanes &mp, int P, double *w)
{
  double l[9] = {0.0, w[0], w[1], -w[0], 0.0, w[2], -w[1], -w[2], 0.0};
  for (int k = 0; k < mp.size(); k++)
    if (P & (1 << k)) mp.planes[k].reflect_tensor(l);
  w[0] = 0.5 * (l[1] - l[3]);
  w[1] = 0.5 * (l[2] - l[6]);
  w[2] = 0.5 * (l[5] - l[7]);
}

// a vector (a pressure gradient) reflected in the planes of P
inline void PairMagi::reflect_vector(int P, double *u) const
{
  for (int k = 0; k < mirror.size(); k++)
    if (P & (1 << k)) mirror.planes[k].reflect_vector(u);
}

template <int DENS, int VISC, int HEAT, int STRENGTH, int NEWTON, int MIRROR, int CORR>
void PairMagi::eval()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const PairTerms &pt = set.terms;
  const double reach = mirror_reach(), s2 = kernel.support() * kernel.support();
  // activity: a pair of two atoms outside the updated set is skipped (both
  // at rest, zero stress, P = 0, away from moving images: exactly zero)
  const double *upd = selection ? selection->updated() : nullptr;
  const bool own = selection && selection->own_lists();
  bigint ncomp = 0, nskip = 0;

  // with own lists only the atoms they hold are read or written (the rest
  // of the records is stale and never looked at); else every atom
  const int nacc = NEWTON ? nall : nlocal;
  const int ntouch = own ? static_cast<int>(selection->touched().size()) : nall;
  const int *touch = own ? selection->touched().data() : nullptr;
  // per-particle viscosity: the switch's alpha and the Balsara factors
  const double *alpha = VISC >= VISC_PARTICLE && set.visc_switch ? avec->alpha : nullptr;
  const double *bal = VISC == VISC_BALSARA ? avec->balsara : nullptr;
  records.nthreads = threads_for(ntouch);
  records.prepare<VISC, HEAT, STRENGTH>(pt, *material, upd, ntouch, touch, nacc, alpha, bal);
  double **work = records.work, **accum = records.accum, **astress = records.astress;
  // the velocity gradient: with strength, or for the Balsara factor
  constexpr int GRAD = STRENGTH || VISC == VISC_BALSARA;
  const int nacc_cols = MagiPairRecords::columns(GRAD);
  // gradient corrected/forces: M^-1 into the records (its own pass)
  if constexpr (CORR) corrected_inverse();

  const MagiHalfList hl = half_list();
  // the Riemann solver's gradients, into the records (its own pass)
  if constexpr (VISC == VISC_RIEMANN) riemann_gradients<NEWTON, MIRROR>(hl);
  // an image's record: with the Riemann solver its velocity gradient (in
  // T's slots) is reflected as S is, and its pressure gradient as a vector
  [[maybe_unused]] constexpr int RREC = VISC == VISC_RIEMANN ? 1 : STRENGTH;
  // the records of the artificial stress, or (the Riemann solver with
  // strength) of the solid's contact: S and sqrt(rho G), reflected as R
  [[maybe_unused]] constexpr bool SREC = STRENGTH == 2 || (VISC == VISC_RIEMANN && STRENGTH);
  if (MIRROR) image_fn[0] = image_fn[1] = image_fn[2] = 0.0;

  // the standard terms without images: the block form (pair_magi_block.h),
  // the same sums; the artificial stress, the Riemann solver and mirror
  // images: the scalar loop below
  constexpr bool BLOCK = !MIRROR && VISC <= VISC_BALSARA && STRENGTH <= 1 && !CORR;
  // the pairs of the owned atoms in h (all of hl, or one thread's range),
  // added to acc (the records' accumulators, or a thread's copy), the
  // images' normal forces to ifn
  auto run = [&](const MagiHalfList &h, double **out, double *ifn, bigint &nc, bigint &ns) {
    if constexpr (BLOCK)
      magi_eval_block_simd<DENS, VISC, HEAT, STRENGTH, NEWTON>(simd_level, pt, h, work, records.xh, records.h_all,
                                                              out, nlocal, upd, s2, nc, ns);
    else {
    // per thread: the images' records and j's discarded shares
    double img[rec::SIZE], cimg[acc::SIZE], discard[acc::SIZE], asimg[asr::SIZE];
    for (int ii = 0; ii < h.inum; ii++) {
      const int i = h.ilist[ii];
      const double *wi = work[i];
      double ci[acc::SIZE] = {0.0};
      const int maski = MIRROR ? mirror.mask(wi + rec::X, reach) : 0;
      const int *jlist = h.firstneigh[i];
      const int jnum = h.numneigh[i];
      // activity: a neighbor pair of two atoms outside the updated set is
      // skipped on one flag (a compact array) before anything of j is read
      const bool ui = !upd || upd[i] != 0.0;
      const double *asi = SREC ? astress[i] : nullptr;
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (!ui && upd[j] == 0.0) {
          ns++;
          continue;
        }
        nc++;
        const double *wj = work[j];
        const double dx = wi[rec::X] - wj[rec::X], dy = wi[rec::X + 1] - wj[rec::X + 1],
                     dz = wi[rec::X + 2] - wj[rec::X + 2];
        const double rsq = dx * dx + dy * dy + dz * dz;
        const double hij = 0.5 * (wi[rec::H] + wj[rec::H]);
        // the kernel's support; images are never closer than the particle itself
        if (rsq >= s2 * hij * hij) continue;
        double *cj = (NEWTON || j < nlocal) ? out[j] : discard;
        const double *asj = SREC ? astress[j] : nullptr;
        sph_pair<DENS, VISC, HEAT, STRENGTH, CORR>(pt, wi, wj, rsq, hij, ci, cj, asi, asj);
        if (MIRROR) {
          const int common = maski & mirror.mask(wj + rec::X, reach);
          for (int P = common; P; P = (P - 1) & common) {
            const double d2 = mirror.image_distsq(wi + rec::X, wj + rec::X, P);
            if (d2 >= s2 * hij * hij) continue;
            mirror.reflect_record<RREC>(wj, P, img);
            if constexpr (VISC == VISC_RIEMANN) reflect_vector(P, img + rec::GP);
          if constexpr (VISC == VISC_RIEMANN && STRENGTH) reflect_spin(mirror, P, img + rec::WSPIN);
            if (SREC) mirror.reflect_astress(asj, P, asimg);
            for (int k = 0; k < acc::SIZE; k++) cimg[k] = 0.0;
            const double f0[3] = {ci[acc::F], ci[acc::F + 1], ci[acc::F + 2]};
            // j feels i's image as i feels j's image, reflected
            sph_pair<DENS, VISC, HEAT, STRENGTH>(pt, wi, img, d2, hij, ci, cimg, asi, asimg);
            mirror.add_reflected<GRAD>(cimg, P, cj);
            const double fi[3] = {ci[acc::F] - f0[0], ci[acc::F + 1] - f0[1], ci[acc::F + 2] - f0[2]};
            mirror.tally(P, fi, cj == discard ? nullptr : cimg + acc::F, ifn);
          }
        }
      }
      if (MIRROR && wi[rec::ACT] != 0.0)
        for (int P = maski; P; P = (P - 1) & maski) {
          const double d2 = mirror.image_distsq(wi + rec::X, wi + rec::X, P);
          if (d2 >= s2 * wi[rec::H] * wi[rec::H]) continue;
          mirror.reflect_record<RREC>(wi, P, img);
          if constexpr (VISC == VISC_RIEMANN) reflect_vector(P, img + rec::GP);
          if constexpr (VISC == VISC_RIEMANN && STRENGTH) reflect_spin(mirror, P, img + rec::WSPIN);
          if (SREC) mirror.reflect_astress(asi, P, asimg);
          const double f0[3] = {ci[acc::F], ci[acc::F + 1], ci[acc::F + 2]};
          sph_pair<DENS, VISC, HEAT, STRENGTH>(pt, wi, img, d2, wi[rec::H], ci, discard, asi, asimg);
          const double fi[3] = {ci[acc::F] - f0[0], ci[acc::F + 1] - f0[1], ci[acc::F + 2] - f0[2]};
          mirror.tally(P, fi, nullptr, ifn);
        }
      double *acci = out[i];
      for (int k = 0; k < nacc_cols; k++) acci[k] += ci[k];
    }
    }
  };
  // pair_style magi/omp: thread-private accumulators (thread_accum.h)
  const int nthr = threads_for(hl.inum);
  if (nthr == 1)
    run(hl, accum, image_fn, ncomp, nskip);
  else {
    thr_accum->grow(nthr, acc::SIZE);
    std::vector<double> ifn(3 * nthr, 0.0);
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthr) reduction(+ : ncomp, nskip)
#endif
    {
      const int tid = magi_thread_id();
      int lo, hi;
      MagiThreadAccum::pair_range(tid, nthr, hl.inum, hl.ilist, hl.numneigh, lo, hi);
      thr_accum->zero(tid, nacc_cols, ntouch, touch, nacc);
      const MagiHalfList sub{hi - lo, hl.ilist + lo, hl.numneigh, hl.firstneigh};
      run(sub, tid ? thr_accum->copy(tid) : accum, &ifn[3 * tid], ncomp, nskip);
#if defined(_OPENMP)
#pragma omp barrier
#endif
      thr_accum->reduce(accum[0], nthr, nacc_cols, ntouch, touch, nacc);
    }
    if (MIRROR)
      for (int t = 0; t < nthr; t++)
        for (int c = 0; c < 3; c++) image_fn[c] += ifn[3 * t + c];
  }
  npair_computed += ncomp;
  npair_skipped += nskip;
  records.scatter<GRAD>(ntouch, touch, nacc);
}

}    // namespace LAMMPS_NS

// the dispatch of one viscosity form V over the other options: 3 x (2 x 3 +
// 2) x 2 x 2 instantiations (conduction: gases, S = 0); every switch is
// decided once per call, so unused physics costs nothing
#define MAGI_EVAL(D, V, H, S, N, M) \
  if (set.density == D && v == V && set.heat_terms() == H && s == S && n == N && m == M) \
    return eval<D, V, H, S, N, M>();
#define MAGI_EVAL_NM(D, V, H, S) \
  MAGI_EVAL(D, V, H, S, 0, 0) MAGI_EVAL(D, V, H, S, 0, 1) MAGI_EVAL(D, V, H, S, 1, 0) MAGI_EVAL(D, V, H, S, 1, 1)
#define MAGI_EVAL_S(D, V, H) MAGI_EVAL_NM(D, V, H, 0) MAGI_EVAL_NM(D, V, H, 1) MAGI_EVAL_NM(D, V, H, 2)
#define MAGI_EVAL_H(D, V) \
  MAGI_EVAL_S(D, V, 0) MAGI_EVAL_S(D, V, 1) MAGI_EVAL_NM(D, V, 2, 0) MAGI_EVAL_NM(D, V, 3, 0)
#define MAGI_EVAL_D(V) MAGI_EVAL_H(CONTINUITY, V) MAGI_EVAL_H(CONTINUITY_VOLUME, V) MAGI_EVAL_H(SUMMATION, V)

#endif
