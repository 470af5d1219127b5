/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the force loop's distance test and gather at simd avx2
   (pair_magi_block.h), without gather instructions: on the AVX2 CPUs
   measured (Zen 3) a vgatherdpd is slower than the scalar loads it
   replaces. Instead four candidates' rows are loaded two doubles at a
   time and transposed with unpacks (a row's x, y, z, h, or two adjacent
   record fields, become one lane of two columns), and the kept lanes go
   to the front of each column with one permute whose lane indices come
   from a table of the 16 keep masks (a left-pack). The arithmetic is the
   scalar forms' (pair_block_select.h) in the same order: the kept pairs,
   their order and their values are theirs to the bit
   (tests/cpp/test_block_select.cpp).
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_PAIR_BLOCK_SELECT_AVX2_H
#define LMP_MAGI_PAIR_BLOCK_SELECT_AVX2_H

#include "pair_block_select.h"

#if MAGI_SIMD_X86

namespace magi {

// For each mask of four lanes, the lane indices that put the kept lanes
// first: as eight 32-bit lanes (vpermps on four doubles) and as four
// (vpermilps on four ints). The lanes after the kept ones are don't-cares.
struct LeftPack4 {
  alignas(32) int d[16][8];
  alignas(16) int i[16][4];
};

constexpr LeftPack4 make_left_pack4()
{
  LeftPack4 t{};
  for (int m = 0; m < 16; m++) {
    int n = 0;
    for (int l = 0; l < 4; l++)
      if (m >> l & 1) {
        t.d[m][2 * n] = 2 * l;
        t.d[m][2 * n + 1] = 2 * l + 1;
        t.i[m][n] = l;
        n++;
      }
  }
  return t;
}

inline constexpr LeftPack4 LEFT_PACK4 = make_left_pack4();

// doubles p[0], p[1] in the low half, q[0], q[1] in the high half
MAGI_TARGET_AVX2 inline __m256d load_halves(const double *p, const double *q)
{
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p)), _mm_loadu_pd(q), 1);
}

// the lanes of v that the mask's table row idx keeps, first
MAGI_TARGET_AVX2 inline __m256d left_pack(__m256d v, __m256i idx)
{
  return _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), idx));
}

// Two adjacent doubles at offset f of rows a, b, c, d as two columns:
// lo = (a[f], b[f], c[f], d[f]), hi = the same at f + 1
MAGI_TARGET_AVX2 inline void transpose_pair(const double *a, const double *b, const double *c, const double *d, int f,
                                            __m256d &lo, __m256d &hi)
{
  const __m256d ac = load_halves(a + f, c + f), bd = load_halves(b + f, d + f);
  lo = _mm256_unpacklo_pd(ac, bd);
  hi = _mm256_unpackhi_pd(ac, bd);
}

// transpose_pair's columns stored at slot k of col0 and col1
MAGI_TARGET_AVX2 inline void gather_pair(const double *a, const double *b, const double *c, const double *d, int f,
                                         double *col0, double *col1, int k)
{
  __m256d lo, hi;
  transpose_pair(a, b, c, d, f, lo, hi);
  _mm256_storeu_pd(col0 + k, lo);
  _mm256_storeu_pd(col1 + k, hi);
}

// select_pairs_scalar in four lanes: whole groups of four candidates, the
// rest (fewer than four) in the scalar form
template <int RS, int LINE2>
MAGI_TARGET_AVX2 inline int select_pairs_avx2(const int *jlist, int j0, int j1, int neighmask, const double *xh,
                                              const double xi[4], double s2, const double *skip_upd, int &skipped,
                                              PairBlock &blk, const double *rbase)
{
  static_assert(xhc::X == 0 && xhc::H == 3, "x, y in the first half of an xh row, z, h in the second");
  const __m256d vx = _mm256_set1_pd(xi[0]), vy = _mm256_set1_pd(xi[1]), vz = _mm256_set1_pd(xi[2]);
  const __m256d vh = _mm256_set1_pd(xi[3]), half = _mm256_set1_pd(0.5), vs2 = _mm256_set1_pd(s2);
  const __m128i mask = _mm_set1_epi32(neighmask);
  int n = 0, nskip = 0, jj = j0;
  // n <= jj - j0 at each store: the four lanes written stay in the block
  for (; jj + 4 <= j1; jj += 4) {
    const __m128i jv = _mm_and_si128(_mm_loadu_si128(reinterpret_cast<const __m128i *>(jlist + jj)), mask);
    const int ja = jlist[jj] & neighmask, jb = jlist[jj + 1] & neighmask;
    const int jc = jlist[jj + 2] & neighmask, jd = jlist[jj + 3] & neighmask;
    for (const int j : {ja, jb, jc, jd}) {
      __builtin_prefetch(rbase + std::ptrdiff_t(j) * RS);
      if (LINE2) __builtin_prefetch(rbase + std::ptrdiff_t(j) * RS + LINE2);
    }
    const double *pa = xh + std::ptrdiff_t(ja) * xhc::SIZE, *pb = xh + std::ptrdiff_t(jb) * xhc::SIZE;
    const double *pc = xh + std::ptrdiff_t(jc) * xhc::SIZE, *pd = xh + std::ptrdiff_t(jd) * xhc::SIZE;
    __m256d xj, yj, zj, hj;
    transpose_pair(pa, pb, pc, pd, xhc::X, xj, yj);
    transpose_pair(pa, pb, pc, pd, xhc::X + 2, zj, hj);
    const __m256d dx = _mm256_sub_pd(vx, xj), dy = _mm256_sub_pd(vy, yj), dz = _mm256_sub_pd(vz, zj);
    // dx dx + dy dy + dz dz, 0.5 (h_i + h_j), s2 h_ij h_ij: the scalar order
    const __m256d rsq =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
    const __m256d hij = _mm256_mul_pd(half, _mm256_add_pd(vh, hj));
    // !(rsq >= s2 h_ij^2): a NaN distance is kept, as in the scalar test
    int keep = _mm256_movemask_pd(_mm256_cmp_pd(rsq, _mm256_mul_pd(_mm256_mul_pd(vs2, hij), hij), _CMP_NGE_UQ));
    if (skip_upd) {
      const __m256d u = _mm256_setr_pd(skip_upd[ja], skip_upd[jb], skip_upd[jc], skip_upd[jd]);
      const int sk = _mm256_movemask_pd(_mm256_cmp_pd(u, _mm256_setzero_pd(), _CMP_EQ_OQ));
      nskip += __builtin_popcount(sk);
      keep &= ~sk;
    }
    const __m256i idx = _mm256_load_si256(reinterpret_cast<const __m256i *>(LEFT_PACK4.d[keep]));
    const __m128i idx4 = _mm_load_si128(reinterpret_cast<const __m128i *>(LEFT_PACK4.i[keep]));
    _mm_storeu_si128(reinterpret_cast<__m128i *>(blk.j + n),
                     _mm_castps_si128(_mm_permutevar_ps(_mm_castsi128_ps(jv), idx4)));
    _mm256_storeu_pd(blk.dx[0] + n, left_pack(dx, idx));
    _mm256_storeu_pd(blk.dx[1] + n, left_pack(dy, idx));
    _mm256_storeu_pd(blk.dx[2] + n, left_pack(dz, idx));
    _mm256_storeu_pd(blk.rsq + n, left_pack(rsq, idx));
    _mm256_storeu_pd(blk.hij + n, left_pack(hij, idx));
    _mm256_storeu_pd(blk.bh + n, left_pack(hj, idx));
    n += __builtin_popcount(keep);
  }
  n = select_pairs_scalar_h<RS, LINE2, false>(jlist, jj, j1, neighmask, xh, xi, s2, skip_upd, nskip, blk, rbase, n);
  skipped = nskip;
  return n;
}

// select_sum_pairs_scalar in four lanes (x: 3 doubles an atom; x, y
// transposed, z, h and the cutoff loaded one by one), the rest scalar
template <bool PERTYPE = true>
MAGI_TARGET_AVX2 inline int select_sum_pairs_avx2(const int *jlist, int j0, int j1, int neighmask, const double *x,
                                                  const double *h, const int *type, const double *cuti,
                                                  const double xi[4], double s2, int *jk, double *rsqk, double *hijk)
{
  const __m256d vx = _mm256_set1_pd(xi[0]), vy = _mm256_set1_pd(xi[1]), vz = _mm256_set1_pd(xi[2]);
  const __m256d vh = _mm256_set1_pd(xi[3]), half = _mm256_set1_pd(0.5), vs2 = _mm256_set1_pd(s2);
  const __m256d cut1 = _mm256_set1_pd(cuti[0]);
  const __m128i mask = _mm_set1_epi32(neighmask);
  int n = 0, jj = j0;
  for (; jj + 4 <= j1; jj += 4) {
    const __m128i jv = _mm_and_si128(_mm_loadu_si128(reinterpret_cast<const __m128i *>(jlist + jj)), mask);
    const int ja = jlist[jj] & neighmask, jb = jlist[jj + 1] & neighmask;
    const int jc = jlist[jj + 2] & neighmask, jd = jlist[jj + 3] & neighmask;
    const double *pa = x + 3 * std::ptrdiff_t(ja), *pb = x + 3 * std::ptrdiff_t(jb);
    const double *pc = x + 3 * std::ptrdiff_t(jc), *pd = x + 3 * std::ptrdiff_t(jd);
    __m256d xj, yj;
    transpose_pair(pa, pb, pc, pd, 0, xj, yj);
    const __m256d zj = _mm256_setr_pd(pa[2], pb[2], pc[2], pd[2]);
    const __m256d dx = _mm256_sub_pd(vx, xj), dy = _mm256_sub_pd(vy, yj), dz = _mm256_sub_pd(vz, zj);
    const __m256d rsq =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
    const __m256d hij = _mm256_mul_pd(half, _mm256_add_pd(vh, _mm256_setr_pd(h[ja], h[jb], h[jc], h[jd])));
    const __m256d cut =
        PERTYPE ? _mm256_setr_pd(cuti[type[ja]], cuti[type[jb]], cuti[type[jc]], cuti[type[jd]]) : cut1;
    const int keep = _mm256_movemask_pd(_mm256_cmp_pd(rsq, cut, _CMP_LT_OQ)) &
        _mm256_movemask_pd(_mm256_cmp_pd(rsq, _mm256_mul_pd(_mm256_mul_pd(vs2, hij), hij), _CMP_LT_OQ));
    const __m256i idx = _mm256_load_si256(reinterpret_cast<const __m256i *>(LEFT_PACK4.d[keep]));
    const __m128i idx4 = _mm_load_si128(reinterpret_cast<const __m128i *>(LEFT_PACK4.i[keep]));
    _mm_storeu_si128(reinterpret_cast<__m128i *>(jk + n),
                     _mm_castps_si128(_mm_permutevar_ps(_mm_castsi128_ps(jv), idx4)));
    _mm256_storeu_pd(rsqk + n, left_pack(rsq, idx));
    _mm256_storeu_pd(hijk + n, left_pack(hij, idx));
    n += __builtin_popcount(keep);
  }
  return n + select_sum_pairs_scalar<PERTYPE>(jlist, jj, j1, neighmask, x, h, type, cuti, xi, s2, jk + n, rsqk + n,
                                              hijk + n);
}

// Whether the AVX2 gather moves field f (with its neighbor f + 1, in
// pairs): the record's first line (v, m, P/rho^2, V, rho, c), e and xi,
// S/rho^2. The others a run reads go one by one.
template <int HEAT, int STRENGTH> constexpr bool gathered_in_pairs(int f)
{
  return f < rec::X || (HEAT && (f == rec::E || f == rec::XI)) || (STRENGTH && f >= rec::T && f < rec::T + 6);
}

// gather_fields_scalar in four lanes: the kept neighbors four at a time,
// the last group padded with the first neighbor (the columns hold
// PairBlock::B slots, a multiple of four), their fields two at a time.
// Columns of the pairs a run does not read are written too, unread.
template <int DENS, int VISC, int HEAT, int STRENGTH, int RS>
MAGI_TARGET_AVX2 inline void gather_fields_avx2(PairBlock &blk, const double *base)
{
  static_assert(rec::V == 0 && rec::M == 3 && rec::PR2 == 4 && rec::VOL == 5 && rec::RHO == 6 && rec::C == 7 &&
                    rec::XI == rec::E + 1 && rec::E % 2 == 0 && rec::T % 2 == 0,
                "the fields moved in pairs are adjacent");
  static_assert(PairBlock::B % 4 == 0, "blocks of whole groups of four");
  const int n = blk.n;
  for (int k = 0; k < n; k += 4) {
    const int j0 = blk.j[k];
    const int ja = j0, jb = k + 1 < n ? blk.j[k + 1] : j0, jc = k + 2 < n ? blk.j[k + 2] : j0,
              jd = k + 3 < n ? blk.j[k + 3] : j0;
    const double *a = base + std::ptrdiff_t(ja) * RS, *b = base + std::ptrdiff_t(jb) * RS;
    const double *c = base + std::ptrdiff_t(jc) * RS, *d = base + std::ptrdiff_t(jd) * RS;
    gather_pair(a, b, c, d, rec::V, blk.bv[0], blk.bv[1], k);
    gather_pair(a, b, c, d, rec::V + 2, blk.bv[2], blk.bm, k);
    gather_pair(a, b, c, d, rec::PR2, blk.bpr2, blk.bvol, k);
    gather_pair(a, b, c, d, rec::RHO, blk.brho, blk.bc, k);
    if (HEAT) gather_pair(a, b, c, d, rec::E, blk.be, blk.bxi, k);
    if (STRENGTH)
      for (int t = 0; t < 6; t += 2) gather_pair(a, b, c, d, rec::T + t, blk.bt[t], blk.bt[t + 1], k);
  }
  for (int k = 0; k < n; k++) {
    const double *b = base + std::ptrdiff_t(blk.j[k]) * RS;
    for_each_gathered<DENS, VISC, HEAT, STRENGTH>(blk, [&](double *col, int field) {
      if (!gathered_in_pairs<HEAT, STRENGTH>(field)) col[k] = b[field];
    });
  }
}

}    // namespace magi

#endif

#endif
