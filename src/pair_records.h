/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the per-atom records the pair sums read and accumulate
   (layout: physics/sph_pair.h). One contiguous record per atom (locals and
   ghosts) with everything the pair terms read, and one with everything
   they add: a neighbor costs two cache-line regions instead of a dozen
   arrays, and the per-atom factors (V, P/rho^2, S/rho^2, 1/h, xi) are
   computed once per atom instead of once per pair.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_PAIR_RECORDS_H
#define LMP_MAGI_PAIR_RECORDS_H

#include "atom.h"
#include "atom_vec_magi.h"
#include "material.h"
#include "memory.h"
#include "pointers.h"

#include "physics/sph_pair.h"

namespace LAMMPS_NS {

class MagiPairRecords : protected Pointers {
 public:
  explicit MagiPairRecords(class LAMMPS *lmp) : Pointers(lmp) {}
  ~MagiPairRecords() override
  {
    memory->destroy(work);
    memory->destroy(accum);
    memory->destroy(astress);
    memory->destroy(xh);
  }

  double **work = nullptr;       // what the pair terms read (rec::)
  double **accum = nullptr;      // what they add (acc::)
  double **astress = nullptr;    // the artificial-stress records (asr::)
  // each atom's x and h again (magi::xhc::): the block loop's distance
  // test reads these for every candidate neighbor, two atoms to a cache
  // line, where each record is four lines (pair_magi_block.h)
  double *xh = nullptr;
  // > 0: the h every atom prepare() filled has (the block loops then skip
  // h's loads and its division; pair_magi_block.h); 0: they differ
  double h_all = 0.0;
  // where prepare() reads x and v (null: atom->x, atom->v); scheme
  // staggered's midpoint pass sets them (pair_magi_stagger.cpp)
  double **xsrc = nullptr, **vsrc = nullptr;

  // Fill the records of the atoms touch[0..ntouch) (touch null: atoms
  // 0..ntouch), and zero the accumulators of those below nacc (touch
  // ascends: ghosts last). upd: the updated set (null: every atom).
  // VISC >= VISC_PARTICLE: alpha (the switch's, null: none) over
  // alpha_max and the Balsara factors (null: none) go in the records.
  template <int VISC, int HEAT, int STRENGTH>
  void prepare(const magi::PairTerms &t, const MagiMaterials &mat, const double *upd, int ntouch,
               const int *touch, int nacc, const double *alpha = nullptr, const double *bal = nullptr)
  {
    // the Riemann solver with strength keeps its contact data (S, sqrt(rho G))
    // in the artificial-stress records (physics/sph_pair.h, asr::)
    constexpr bool RSOLID = VISC == magi::VISC_RIEMANN && STRENGTH;
    grow(STRENGTH == 2 || RSOLID);
    auto avec = static_cast<AtomVecMagi *>(atom->avec);
    double **x = xsrc ? xsrc : atom->x, **v = vsrc ? vsrc : atom->v, **s = avec->s;
    const double *rmass = atom->rmass, *rho = avec->rho, *p = avec->p, *cs = avec->cs, *e = avec->e;
    const double *h = avec->h, *divv = avec->divv;
    const double ialpha = t.alpha > 0.0 ? 1.0 / t.alpha : 0.0;
    const double h0 = ntouch > 0 ? h[touch ? touch[0] : 0] : 0.0;
    int one_h = 1;
    // per atom, independent: on the pair's threads under magi/omp
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) schedule(static) if (nthreads > 1) reduction(&& : one_h)
#endif
    for (int k = 0; k < ntouch; k++) {
      const int i = touch ? touch[k] : k;
      one_h = one_h && h[i] == h0;
      magi::fill_record<HEAT, STRENGTH>(t, work[i], x[i], v[i], rmass[i], rho[i], p[i], cs[i], e[i], h[i],
                                        divv[i], STRENGTH ? s[i] : nullptr, upd ? upd[i] : 1.0);
      double *xhi = xh + std::ptrdiff_t(i) * magi::xhc::SIZE;
      for (int c = 0; c < 3; c++) xhi[magi::xhc::X + c] = x[i][c];
      xhi[magi::xhc::H] = h[i];
      if (VISC >= magi::VISC_PARTICLE)
        magi::fill_viscosity(work[i], alpha ? alpha[i] * ialpha : 1.0, bal ? bal[i] : 1.0);
      if constexpr (RSOLID) magi::fill_riemann_solid(astress[i], s[i], rho[i], mat.shear_modulus(atom->type[i]));
      if (STRENGTH == 2)
        magi::fill_astress(t, astress[i], s[i], p[i], rho[i], rmass[i], mat.reference_density(atom->type[i]),
                           h[i], avec->eta[i]);
    }
    h_all = one_h && h0 > 0.0 ? h0 : 0.0;
    const int ncols = columns(STRENGTH || VISC == magi::VISC_BALSARA), nk = below(ntouch, touch, nacc);
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) schedule(static) if (nthreads > 1)
#endif
    for (int k = 0; k < nk; k++) {
      const int i = touch ? touch[k] : k;
      for (int c = 0; c < ncols; c++) accum[i][c] = 0.0;
    }
  }

  // Add the accumulators of the atoms touched below nacc to the force,
  // density and energy rates and the velocity gradient (GRAD: accumulated,
  // with strength or the Balsara limiter).
  template <int GRAD> void scatter(int ntouch, const int *touch, int nacc)
  {
    auto avec = static_cast<AtomVecMagi *>(atom->avec);
    double **f = atom->f, **vgrad = avec->vgrad;
    double *drho = avec->drho, *de = avec->de;
    const int nk = below(ntouch, touch, nacc);
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) schedule(static) if (nthreads > 1)
#endif
    for (int k = 0; k < nk; k++) {
      const int i = touch ? touch[k] : k;
      const double *a = accum[i];
      for (int c = 0; c < 3; c++) f[i][c] += a[magi::acc::F + c];
      drho[i] += a[magi::acc::DRHO];
      de[i] += a[magi::acc::DE];
      if (GRAD)
        for (int c = 0; c < 9; c++) vgrad[i][c] += a[magi::acc::L + c];
    }
  }

  // the threads of prepare and scatter (pair_style magi/omp; 1: serial)
  int nthreads = 1;

  // accumulator columns in use: the velocity gradient only where accumulated
  static constexpr int columns(int grad) { return grad ? magi::acc::L + 9 : magi::acc::L; }

  double memory_usage() const
  {
    return static_cast<double>(nmax_work) * (magi::rec::SIZE + magi::acc::SIZE + magi::xhc::SIZE) * sizeof(double) +
        static_cast<double>(nmax_astress) * magi::asr::SIZE * sizeof(double);
  }

 private:
  int nmax_work = 0, nmax_astress = 0;

  // how many of touch[0..ntouch) (ascending; null: 0..ntouch) are below nacc
  static int below(int ntouch, const int *touch, int nacc)
  {
    if (!touch) return ntouch < nacc ? ntouch : nacc;
    int lo = 0, hi = ntouch;
    while (lo < hi) {
      const int mid = lo + (hi - lo) / 2;
      if (touch[mid] < nacc)
        lo = mid + 1;
      else
        hi = mid;
    }
    return lo;
  }

  void grow(bool with_astress)
  {
    if (with_astress && atom->nmax > nmax_astress) {
      nmax_astress = atom->nmax;
      memory->destroy(astress);
      memory->create(astress, nmax_astress, magi::asr::SIZE, "pair:astress");
    }
    if (atom->nmax > nmax_work) {
      nmax_work = atom->nmax;
      memory->destroy(work);
      memory->destroy(accum);
      memory->destroy(xh);
      memory->create(work, nmax_work, magi::rec::SIZE, "pair:work");
      memory->create(accum, nmax_work, magi::acc::SIZE, "pair:accum");
      memory->create(xh, std::ptrdiff_t(nmax_work) * magi::xhc::SIZE, "pair:xh");
    }
  }
};

}    // namespace LAMMPS_NS

#endif
