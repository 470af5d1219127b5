/* MAGI-SPH physics unit (no LAMMPS dependency): the SPH pair interaction
   of physics/sph_pair.h for a block of neighbours b of one particle a at
   once, in structure-of-arrays form, so that the compiler vectorises it.

   Same terms, same arithmetic, same order of operations as sph_pair():
   every value it stores is, to the bit, what sph_pair() adds for that pair
   (tests/cpp/test_sph_pair_block.cpp). What differs is the shape: the pair
   loop (src/pair_magi_block.h) first gathers the neighbours inside the
   kernel support into a PairBlock (their record offsets and separations,
   without branches), then one call computes every pair's terms, and the
   loop adds them to a and b in neighbour order (so the sums, too, are the
   scalar loop's). Branches of the scalar form (the kernel's pieces, the
   viscosity's v.r < 0, an equal-h pair's 1/h) are computed both ways and
   one value selected.

   It covers the standard forms: density CONTINUITY, CONTINUITY_VOLUME or
   SUMMATION (eqs. 24, 19, 23), viscosity off, constant or per particle
   (VISC_OFF .. VISC_BALSARA), both heat terms, STRENGTH 0 or 1. The
   artificial stress (STRENGTH 2), the Riemann solver and mirror images
   keep the scalar sph_pair(). */
#ifndef MAGI_PHYSICS_SPH_PAIR_BLOCK_H
#define MAGI_PHYSICS_SPH_PAIR_BLOCK_H

#include "physics/sph_pair.h"

#include <cmath>

namespace magi {

// neighbours per block: large enough to amortise the loop set-up over a
// gas atom's ~130 neighbours in range, small enough for L1 (about 20 kB)
constexpr int PAIR_BLOCK = 64;

// The neighbours b of one particle a, inside the kernel support.
// In (filled by the pair loop): n; per pair a - b (dx), |a - b|^2, the
// pair's h, and the fields of b's record the terms read (gather_record).
// Out (sph_pair_block): per pair, what sph_pair() adds to a (ca) and to b
// (cb): the force on a (b gets minus it), the density rates, the energy
// rates (the work and viscous heating, the wall heating, the conductivity:
// three terms, added one after the other as sph_pair() adds them) and the
// velocity-gradient terms (subtracted: ca[L] -= la, cb[L] -= lb).
struct PairBlock {
  static constexpr int B = PAIR_BLOCK;
  int n = 0;
  double h_all = 0.0;    // > 0: every b's h (the pair loop's, when all atoms share one)
  int j[B];    // the pair loop's: which atom b is
  double dx[3][B], rsq[B], hij[B];
  // b's record, by field (rec::)
  double bh[B], bv[3][B], bm[B], bpr2[B], bvol[B], brho[B], bc[B], bxi[B], be[B], birho[B], bp[B], balpha[B],
      bbal[B], bt[6][B];
  double fa[3][B], drho_a[B], drho_b[B], de_a[B], de_b[B], heat_a[B], heat_b[B], cond_a[B], cond_b[B];
  double la[9][B], lb[9][B];
  double r[B], inv_r[B], inv_h[B], fw[B];    // scratch: the kernel pass
};

// Call f(column, field) for each field of b's record that
// sph_pair_block<DENS, VISC, HEAT, STRENGTH> reads: column is the block's
// array for it (slot k: pair k), field its place in the record (rec::).
// One list for the scalar copy below and the vector gathers of the pair
// loop (src/pair_block_select.h).
template <int DENS, int VISC, int HEAT, int STRENGTH, class F>
MAGI_HOT_INLINE void for_each_gathered(PairBlock &blk, F &&f)
{
  for (int c = 0; c < 3; c++) f(blk.bv[c], rec::V + c);
  f(blk.bm, rec::M);
  f(blk.bpr2, rec::PR2);
  f(blk.brho, rec::RHO);
  if (DENS == CONTINUITY_VOLUME || STRENGTH || VISC == VISC_BALSARA) f(blk.bvol, rec::VOL);
  if (DENS == CONTINUITY_VOLUME) f(blk.birho, rec::IRHO);
  if (VISC != VISC_OFF) f(blk.bc, rec::C);
  if (VISC >= VISC_PARTICLE) {
    f(blk.balpha, rec::ALPHA);
    f(blk.bbal, rec::BAL);
  }
  if (HEAT) f(blk.be, rec::E);
  if (HEAT & HEAT_WALL) f(blk.bxi, rec::XI);
  if (HEAT & HEAT_CONDUCTION) f(blk.bp, rec::P);
  if (STRENGTH)
    for (int c = 0; c < 6; c++) f(blk.bt[c], rec::T + c);
}

// Copy into slot k of the block the fields of b's record that
// sph_pair_block<DENS, VISC, HEAT, STRENGTH> reads, and its h (which the
// pair loop's distance test stores, src/pair_block_select.h).
template <int DENS, int VISC, int HEAT, int STRENGTH>
MAGI_HOT_INLINE void gather_record(PairBlock &blk, int k, const double *b)
{
  blk.bh[k] = b[rec::H];
  for_each_gathered<DENS, VISC, HEAT, STRENGTH>(blk, [&](double *col, int field) { col[k] = b[field]; });
}

// The terms of the pairs (a, b_k), k < blk.n, as sph_pair<DENS, VISC,
// HEAT, STRENGTH>(t, a, b_k, rsq_k, hij_k, ...) gives them. a: a's
// record (rec::).
template <int DENS, int VISC, int HEAT, int STRENGTH>
void sph_pair_block(const PairTerms &t, const double *a, PairBlock &blk)
{
  static_assert(VISC <= VISC_BALSARA && STRENGTH <= 1, "the block form covers the standard terms only");
  const int n = blk.n;
  // the kernel pass: r, 1/r, 1/h (an equal-h pair reuses a's 1/h), fw
  {
    const double ha = a[rec::H], iha = a[rec::IH];
    double *r = blk.r, *ir = blk.inv_r, *ih = blk.inv_h;
    const double *rsq = blk.rsq, *hij = blk.hij;
    if (blk.h_all == ha)
      // every b has a's h (blk.h_all): every pair takes a's 1/h
      for (int k = 0; k < n; k++) {
        const double rr = std::sqrt(rsq[k]);
        r[k] = rr;
        ir[k] = 1.0 / rr;
        ih[k] = iha;
      }
    else
      for (int k = 0; k < n; k++) {
        const double hb = blk.bh[k];
        const double rr = std::sqrt(rsq[k]);
        const double ihd = 1.0 / hij[k];
        r[k] = rr;
        ir[k] = 1.0 / rr;
        ih[k] = ha == hb ? iha : ihd;
      }
    t.kernel->grad_over_r_block(n, blk.r, blk.inv_r, blk.hij, blk.inv_h, blk.fw);
  }

  const double avx = a[rec::V], avy = a[rec::V + 1], avz = a[rec::V + 2];
  const double ma = a[rec::M], arho = a[rec::RHO], avol = a[rec::VOL], airho = a[rec::IRHO], apr2 = a[rec::PR2];
  const double ac = a[rec::C], aalpha = a[rec::ALPHA], abal = a[rec::BAL];
  const double axi = a[rec::XI], ae = a[rec::E], ap = a[rec::P];
  double at[6];
  for (int c = 0; c < 6; c++) at[c] = STRENGTH ? a[rec::T + c] : 0.0;
  const double alpha = t.alpha, beta = t.beta, epsv = t.eps_visc, bscale = t.beta_scaled;
  const double epsh = t.eps_heat, calpha = t.cond_alpha, cwp = t.cond_wp, cwv = t.cond_wv;

  double *fa0 = blk.fa[0], *fa1 = blk.fa[1], *fa2 = blk.fa[2];
  for (int k = 0; k < n; k++) {
    const double fw = blk.fw[k], rsq = blk.rsq[k], hij = blk.hij[k];
    const double dx[3] = {blk.dx[0][k], blk.dx[1][k], blk.dx[2][k]};
    const double g[3] = {dx[0] * fw, dx[1] * fw, dx[2] * fw};
    const double dv[3] = {avx - blk.bv[0][k], avy - blk.bv[1][k], avz - blk.bv[2][k]};
    const double vdotr = dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2];
    const double vdotg = fw * vdotr;
    const double mb = blk.bm[k], brho = blk.brho[k];

    if (DENS == CONTINUITY_VOLUME) {
      blk.drho_a[k] = arho * blk.bvol[k] * vdotg;
      blk.drho_b[k] = brho * avol * vdotg;
    } else {
      blk.drho_a[k] = mb * vdotg;
      blk.drho_b[k] = ma * vdotg;
    }

    // viscosity, eqs. 25-27 (physics/viscosity.h: monaghan_pi), computed
    // for every pair and kept where v.r < 0
    double visc = 0.0;
    if (VISC != VISC_OFF) {
      const double cbar = 0.5 * (ac + blk.bc[k]), rhobar = 0.5 * (arho + brho);
      double al = alpha, be = beta, fbar = 1.0;
      if (VISC >= VISC_PARTICLE) {
        const double abar = 0.5 * (aalpha + blk.balpha[k]);
        fbar = 0.5 * (abal + blk.bbal[k]);
        al = alpha * abar;
        be = beta * (1.0 + bscale * (abar - 1.0));
      }
      const double mu = hij * vdotr / (rsq + epsv * hij * hij);
      const double pi = (-al * cbar * mu + be * mu * mu) / rhobar;
      const double pik = VISC >= VISC_PARTICLE ? fbar * pi : pi;
      visc = vdotr < 0.0 ? pik : 0.0;
    }

    const double qa = DENS == CONTINUITY_VOLUME ? arho * blk.birho[k] : 1.0;
    const double qb = DENS == CONTINUITY_VOLUME ? brho * airho : 1.0;
    const double pa = apr2 * qa, pb = blk.bpr2[k] * qb;
    double wa = pa * vdotg, wb = pb * vdotg;
    const double iso = pa + pb + visc;
    const double mm = ma * mb;
    double f[3] = {-mm * iso * g[0], -mm * iso * g[1], -mm * iso * g[2]};
    constexpr bool GRAD = STRENGTH || VISC == VISC_BALSARA;
    double dvg[9];
    if constexpr (GRAD) {
      for (int aa = 0; aa < 3; aa++)
        for (int bb = 0; bb < 3; bb++) dvg[3 * aa + bb] = dv[aa] * g[bb];
      const double vb = blk.bvol[k];
      for (int c = 0; c < 9; c++) {
        blk.la[c][k] = vb * dvg[c];
        blk.lb[c][k] = avol * dvg[c];
      }
    }
    if constexpr (STRENGTH) {
      double ta[6], tb[6], ts[6], tg[3];
      for (int c = 0; c < 6; c++) {
        ta[c] = at[c] * qa;
        tb[c] = blk.bt[c][k] * qb;
        ts[c] = ta[c] + tb[c];
      }
      tdot(ts, g, tg);
      for (int c = 0; c < 3; c++) f[c] += mm * tg[c];
      const double sxy = dvg[1] + dvg[3], sxz = dvg[2] + dvg[6], syz = dvg[5] + dvg[7];
      wa -= ta[0] * dvg[0] + ta[1] * dvg[4] + ta[2] * dvg[8] + ta[3] * sxy + ta[4] * sxz + ta[5] * syz;
      wb -= tb[0] * dvg[0] + tb[1] * dvg[4] + tb[2] * dvg[8] + tb[3] * sxy + tb[4] * sxz + tb[5] * syz;
    }
    fa0[k] = f[0];
    fa1[k] = f[1];
    fa2[k] = f[2];

    const double vh = 0.5 * visc * vdotg;
    blk.de_a[k] = mb * (wa + vh);
    blk.de_b[k] = ma * (wb + vh);

    if (HEAT & HEAT_WALL) {
      // eq. (28) with m_j restored (physics/viscosity.h: heat_pair)
      const double xibar = 0.5 * (axi + blk.bxi[k]), rhobar = 0.5 * (arho + brho);
      const double hp = 2.0 * (xibar / rhobar) * (fw * rsq) / (rsq + epsh * hij * hij);
      const double be = blk.be[k];
      blk.heat_a[k] = mb * hp * (ae - be);
      blk.heat_b[k] = ma * hp * (be - ae);
    }
    if (HEAT & HEAT_CONDUCTION) {
      // Price's conductivity (physics/conduction.h), |grad W| = -fw r
      const double rhobar = 0.5 * (arho + brho), bp = blk.bp[k];
      const double d1 = ap - bp, d2 = bp - ap;
      const double dp = ap > bp ? d1 : d2;
      const double vr = vdotr < 0.0 ? -vdotr : vdotr;
      const double vs = std::sqrt(cwp * dp / rhobar) + cwv * vr * blk.inv_r[k];
      const double kc = -calpha * vs * (-fw * blk.r[k]) / rhobar;
      const double be = blk.be[k];
      blk.cond_a[k] = mb * kc * (ae - be);
      blk.cond_b[k] = ma * kc * (be - ae);
    }
  }
}

}    // namespace magi

#endif
