/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the first stages of the block loops (pair_magi_block.h, the
   force loop; pair_magi_sum.cpp, the summation density): which candidates
   of a block of i's neighbor list lie inside the kernel support (the
   distance test), and for the force loop the gather of the kept
   neighbors' record fields into PairBlock's columns. No LAMMPS
   dependency (the neighbor mask is an argument).

   The scalar forms (*_scalar: simd sse2, and the last candidates of a
   block at avx2) load and store one value per instruction; the AVX2
   forms, without gather instructions, are in pair_block_select_avx2.h.
   The AVX-512 forms take a vector of candidates with one
   gather per field, one compare into a mask and one compress per column.
   The arithmetic is the scalar forms' in the same order (no fused
   multiply-adds), and the compress keeps neighbor order: the kept pairs,
   their order and their values are the scalar forms' to the bit
   (tests/cpp/test_block_select.cpp, tests/test_simd.py). Two widths:
   eight doubles (zmm) for the long lists of a gas, four (ymm, AVX-512VL)
   for short ones, where the eight-wide remainders cost more than they
   save (docs/performance.md).
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_PAIR_BLOCK_SELECT_H
#define LMP_MAGI_PAIR_BLOCK_SELECT_H

#include "physics/sph_pair_block.h"
#include "simd_level.h"

#if MAGI_SIMD_X86
#include <immintrin.h>
#endif

namespace magi {

// The force loop's distance test: of the candidates jlist[j0..j1) of atom
// i (xi: its position and smoothing length; xh: every atom's, xhc::),
// each one with !(|x_i - x_j|^2 >= s2 h_ij^2) and not skipped goes to the
// next slot of blk (its atom, x_i - x_j, |x_i - x_j|^2, h_ij, h_j).
// skip_upd: when i is not updated, the updated set (a neighbor with 0 is
// skipped; null: none is). Returns the count kept; skipped: the count
// skipped. The scalar form (from slot n on; nskip: added to): every
// candidate is written at slot n, which
// advances only for a kept one (no branch per pair), and its record (at
// rbase, RS doubles apart) is prefetched for the gather that follows (its
// first line, and the line at LINE2 > 0 too):
// without gathers in hardware the gather's loads would otherwise wait on
// each record's cache lines in turn.
template <int RS, int LINE2, bool ONE_H>
MAGI_HOT_INLINE int select_pairs_scalar_h(const int *jlist, int j0, int j1, int neighmask, const double *xh,
                                          const double xi[4], double s2, const double *skip_upd, int &nskip,
                                          PairBlock &blk, const double *rbase, int n)
{
  // ONE_H: every atom's h is xi[3], so h_ij = 0.5 (h + h) = h exactly and
  // s2 h_ij h_ij is one number
  const double thr = s2 * xi[3] * xi[3];
  for (int jj = j0; jj < j1; jj++) {
    const int j = jlist[jj] & neighmask;
    __builtin_prefetch(rbase + std::ptrdiff_t(j) * RS);
    if (LINE2) __builtin_prefetch(rbase + std::ptrdiff_t(j) * RS + LINE2);
    const double *wj = xh + std::ptrdiff_t(j) * xhc::SIZE;
    const double dx = xi[0] - wj[xhc::X], dy = xi[1] - wj[xhc::X + 1], dz = xi[2] - wj[xhc::X + 2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    const double hj = ONE_H ? xi[3] : wj[xhc::H], hij = ONE_H ? xi[3] : 0.5 * (xi[3] + hj);
    const int skip = skip_upd ? skip_upd[j] == 0.0 : 0;
    blk.j[n] = j;
    blk.dx[0][n] = dx;
    blk.dx[1][n] = dy;
    blk.dx[2][n] = dz;
    blk.rsq[n] = rsq;
    blk.hij[n] = hij;
    blk.bh[n] = hj;
    nskip += skip;
    n += !skip & !(rsq >= (ONE_H ? thr : s2 * hij * hij));
  }
  return n;
}

// h_all > 0: every atom's h is h_all (then i's too)
template <int RS, int LINE2 = 0>
MAGI_HOT_INLINE int select_pairs_scalar(const int *jlist, int j0, int j1, int neighmask, const double *xh,
                                        const double xi[4], double s2, const double *skip_upd, int &skipped,
                                        PairBlock &blk, const double *rbase, double h_all = 0.0)
{
  skipped = 0;
  return h_all > 0.0
      ? select_pairs_scalar_h<RS, LINE2, true>(jlist, j0, j1, neighmask, xh, xi, s2, skip_upd, skipped, blk, rbase, 0)
      : select_pairs_scalar_h<RS, LINE2, false>(jlist, j0, j1, neighmask, xh, xi, s2, skip_upd, skipped, blk, rbase,
                                                0);
}

// The fields of the kept neighbors' records, by field (scalar form)
template <int DENS, int VISC, int HEAT, int STRENGTH, int RS>
MAGI_HOT_INLINE void gather_fields_scalar(PairBlock &blk, const double *base)
{
  for (int k = 0; k < blk.n; k++) {
    const double *b = base + std::ptrdiff_t(blk.j[k]) * RS;
    for_each_gathered<DENS, VISC, HEAT, STRENGTH>(blk, [&](double *col, int field) { col[k] = b[field]; });
  }
}

// The summation density's distance test (pair_magi_sum.cpp): of the
// candidates jlist[j0..j1) of atom i (xi: position and h), each one with
// |x_i - x_j|^2 < cuti[type_j] and < s2 h_ij^2 goes to the next slot
// (jk, rsqk, hijk). x: positions, 3 doubles per atom. Returns the count.
// PERTYPE false: every type pair has the cutoff cuti[0] (type unread), so
// that no candidate's test waits on two dependent loads.
template <bool PERTYPE = true>
MAGI_HOT_INLINE int select_sum_pairs_scalar(const int *jlist, int j0, int j1, int neighmask, const double *x,
                                            const double *h, const int *type, const double *cuti, const double xi[4],
                                            double s2, int *jk, double *rsqk, double *hijk)
{
  int n = 0;
  for (int jj = j0; jj < j1; jj++) {
    const int j = jlist[jj] & neighmask;
    const double dx = xi[0] - x[3 * j], dy = xi[1] - x[3 * j + 1], dz = xi[2] - x[3 * j + 2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    const double hij = 0.5 * (xi[3] + h[j]);
    const double cut = PERTYPE ? cuti[type[j]] : cuti[0];
    jk[n] = j;
    rsqk[n] = rsq;
    hijk[n] = hij;
    n += (rsq < cut) & (rsq < s2 * hij * hij);
  }
  return n;
}

#if MAGI_SIMD_X86

static_assert(PairBlock::B % 8 == 0, "blocks of whole vectors");

// W doubles per vector: the instructions the stages use, at each width
template <int W> struct Avx512Vec;

template <> struct Avx512Vec<8> {
  using D = __m512d;
  using I64 = __m512i;
  using I32 = __m256i;
  MAGI_TARGET_AVX512 static __mmask8 lanes(int left) { return left >= 8 ? 0xff : __mmask8((1u << left) - 1u); }
  MAGI_TARGET_AVX512 static D set1(double x) { return _mm512_set1_pd(x); }
  MAGI_TARGET_AVX512 static D zero() { return _mm512_setzero_pd(); }
  MAGI_TARGET_AVX512 static I32 set1i(int x) { return _mm256_set1_epi32(x); }
  MAGI_TARGET_AVX512 static I32 loadi(__mmask8 m, const int *p) { return _mm256_maskz_loadu_epi32(m, p); }
  MAGI_TARGET_AVX512 static I32 andi(I32 a, I32 b) { return _mm256_and_si256(a, b); }
  // 64-bit element offsets j << s, and 3 j (the zero-masked forms: GCC 12
  // warns of the unmasked ones' undefined source, PR 105593)
  MAGI_TARGET_AVX512 static I64 widen(I32 j) { return _mm512_maskz_cvtepu32_epi64(0xff, j); }
  MAGI_TARGET_AVX512 static I64 shl(I32 j, int s) { return _mm512_maskz_slli_epi64(0xff, widen(j), s); }
  MAGI_TARGET_AVX512 static I64 times3(I32 j)
  {
    const I64 j64 = widen(j);
    return _mm512_add_epi64(_mm512_maskz_slli_epi64(0xff, j64, 1), j64);
  }
  MAGI_TARGET_AVX512 static D gather(__mmask8 m, I64 off, const double *p)
  {
    return _mm512_mask_i64gather_pd(zero(), m, off, p, 8);
  }
  MAGI_TARGET_AVX512 static D gather32(__mmask8 m, I32 j, const double *p)
  {
    return _mm512_mask_i32gather_pd(zero(), m, j, p, 8);
  }
  MAGI_TARGET_AVX512 static I32 gatheri(__mmask8 m, I32 j, const int *p)
  {
    return _mm256_mmask_i32gather_epi32(_mm256_setzero_si256(), m, j, p, 4);
  }
  MAGI_TARGET_AVX512 static D add(D a, D b) { return _mm512_add_pd(a, b); }
  MAGI_TARGET_AVX512 static D sub(D a, D b) { return _mm512_sub_pd(a, b); }
  MAGI_TARGET_AVX512 static D mul(D a, D b) { return _mm512_mul_pd(a, b); }
  // !(a >= b) (true for a NaN), a < b (false for a NaN), a == b
  MAGI_TARGET_AVX512 static __mmask8 nge(__mmask8 m, D a, D b) { return _mm512_mask_cmp_pd_mask(m, a, b, _CMP_NGE_UQ); }
  MAGI_TARGET_AVX512 static __mmask8 lt(__mmask8 m, D a, D b) { return _mm512_mask_cmp_pd_mask(m, a, b, _CMP_LT_OQ); }
  MAGI_TARGET_AVX512 static __mmask8 eq(__mmask8 m, D a, D b) { return _mm512_mask_cmp_pd_mask(m, a, b, _CMP_EQ_OQ); }
  // the lanes of k, in order, at p (all W lanes written)
  MAGI_TARGET_AVX512 static void compress(double *p, __mmask8 k, D a)
  {
    _mm512_storeu_pd(p, _mm512_maskz_compress_pd(k, a));
  }
  MAGI_TARGET_AVX512 static void compressi(int *p, __mmask8 k, I32 a)
  {
    _mm256_storeu_si256(reinterpret_cast<__m256i *>(p), _mm256_maskz_compress_epi32(k, a));
  }
  MAGI_TARGET_AVX512 static void store(double *p, D a) { _mm512_storeu_pd(p, a); }
};

template <> struct Avx512Vec<4> {
  using D = __m256d;
  using I64 = __m256i;
  using I32 = __m128i;
  MAGI_TARGET_AVX512 static __mmask8 lanes(int left) { return left >= 4 ? 0xf : __mmask8((1u << left) - 1u); }
  MAGI_TARGET_AVX512 static D set1(double x) { return _mm256_set1_pd(x); }
  MAGI_TARGET_AVX512 static D zero() { return _mm256_setzero_pd(); }
  MAGI_TARGET_AVX512 static I32 set1i(int x) { return _mm_set1_epi32(x); }
  MAGI_TARGET_AVX512 static I32 loadi(__mmask8 m, const int *p) { return _mm_maskz_loadu_epi32(m, p); }
  MAGI_TARGET_AVX512 static I32 andi(I32 a, I32 b) { return _mm_and_si128(a, b); }
  MAGI_TARGET_AVX512 static I64 shl(I32 j, int s) { return _mm256_slli_epi64(_mm256_cvtepu32_epi64(j), s); }
  MAGI_TARGET_AVX512 static I64 times3(I32 j)
  {
    const I64 j64 = _mm256_cvtepu32_epi64(j);
    return _mm256_add_epi64(_mm256_slli_epi64(j64, 1), j64);
  }
  MAGI_TARGET_AVX512 static D gather(__mmask8 m, I64 off, const double *p)
  {
    return _mm256_mmask_i64gather_pd(zero(), m, off, p, 8);
  }
  MAGI_TARGET_AVX512 static D gather32(__mmask8 m, I32 j, const double *p)
  {
    return _mm256_mmask_i32gather_pd(zero(), m, j, p, 8);
  }
  MAGI_TARGET_AVX512 static I32 gatheri(__mmask8 m, I32 j, const int *p)
  {
    return _mm_mmask_i32gather_epi32(_mm_setzero_si128(), m, j, p, 4);
  }
  MAGI_TARGET_AVX512 static D add(D a, D b) { return _mm256_add_pd(a, b); }
  MAGI_TARGET_AVX512 static D sub(D a, D b) { return _mm256_sub_pd(a, b); }
  MAGI_TARGET_AVX512 static D mul(D a, D b) { return _mm256_mul_pd(a, b); }
  MAGI_TARGET_AVX512 static __mmask8 nge(__mmask8 m, D a, D b) { return _mm256_mask_cmp_pd_mask(m, a, b, _CMP_NGE_UQ); }
  MAGI_TARGET_AVX512 static __mmask8 lt(__mmask8 m, D a, D b) { return _mm256_mask_cmp_pd_mask(m, a, b, _CMP_LT_OQ); }
  MAGI_TARGET_AVX512 static __mmask8 eq(__mmask8 m, D a, D b) { return _mm256_mask_cmp_pd_mask(m, a, b, _CMP_EQ_OQ); }
  MAGI_TARGET_AVX512 static void compress(double *p, __mmask8 k, D a)
  {
    _mm256_storeu_pd(p, _mm256_maskz_compress_pd(k, a));
  }
  MAGI_TARGET_AVX512 static void compressi(int *p, __mmask8 k, I32 a)
  {
    _mm_storeu_si128(reinterpret_cast<__m128i *>(p), _mm_maskz_compress_epi32(k, a));
  }
  MAGI_TARGET_AVX512 static void store(double *p, D a) { _mm256_storeu_pd(p, a); }
};

// Below this many candidates in a block the stages take four lanes
constexpr int SELECT_WIDE = 32;

// select_pairs_scalar in W lanes
template <int W>
MAGI_TARGET_AVX512 inline int select_pairs(const int *jlist, int j0, int j1, int neighmask, const double *xh,
                                           const double xi[4], double s2, const double *skip_upd, int &skipped,
                                           PairBlock &blk)
{
  using V = Avx512Vec<W>;
  constexpr int SHIFT = __builtin_ctz(xhc::SIZE);
  const typename V::D vx = V::set1(xi[0]), vy = V::set1(xi[1]), vz = V::set1(xi[2]);
  const typename V::D vh = V::set1(xi[3]), half = V::set1(0.5), vs2 = V::set1(s2), zero = V::zero();
  const typename V::I32 mask = V::set1i(neighmask);
  int n = 0, nskip = 0;
  // n <= jj - j0 at each store: the W lanes written stay in the block
  for (int jj = j0; jj < j1; jj += W) {
    const __mmask8 m = V::lanes(j1 - jj);
    const typename V::I32 j = V::andi(V::loadi(m, jlist + jj), mask);
    const typename V::I64 off = V::shl(j, SHIFT);
    const typename V::D dx = V::sub(vx, V::gather(m, off, xh + xhc::X));
    const typename V::D dy = V::sub(vy, V::gather(m, off, xh + xhc::X + 1));
    const typename V::D dz = V::sub(vz, V::gather(m, off, xh + xhc::X + 2));
    // dx dx + dy dy + dz dz, 0.5 (h_i + h_j), s2 h_ij h_ij: the scalar order
    const typename V::D rsq = V::add(V::add(V::mul(dx, dx), V::mul(dy, dy)), V::mul(dz, dz));
    const typename V::D hj = V::gather(m, off, xh + xhc::H), hij = V::mul(half, V::add(vh, hj));
    __mmask8 keep = V::nge(m, rsq, V::mul(V::mul(vs2, hij), hij));
    if (skip_upd) {
      const __mmask8 sk = V::eq(m, V::gather32(m, j, skip_upd), zero);
      nskip += __builtin_popcount(sk);
      keep = __mmask8(keep & ~sk);
    }
    V::compressi(blk.j + n, keep, j);
    V::compress(blk.dx[0] + n, keep, dx);
    V::compress(blk.dx[1] + n, keep, dy);
    V::compress(blk.dx[2] + n, keep, dz);
    V::compress(blk.rsq + n, keep, rsq);
    V::compress(blk.hij + n, keep, hij);
    V::compress(blk.bh + n, keep, hj);
    n += __builtin_popcount(keep);
  }
  skipped = nskip;
  return n;
}

// One vector of the kept neighbors' values of a field into its column (a
// functor: a lambda's body would not take the function's target)
template <int W> struct GatherColumn {
  const double *base;
  typename Avx512Vec<W>::I64 off;
  __mmask8 m;
  int k;
  MAGI_TARGET_AVX512 void operator()(double *col, int field) const
  {
    Avx512Vec<W>::store(col + k, Avx512Vec<W>::gather(m, off, base + field));
  }
};

// gather_fields_scalar in W lanes
template <int W, int DENS, int VISC, int HEAT, int STRENGTH, int RS>
MAGI_TARGET_AVX512 inline void gather_fields(PairBlock &blk, const double *base)
{
  using V = Avx512Vec<W>;
  constexpr int SHIFT = __builtin_ctz(RS);
  // k + W <= PairBlock::B: the whole-vector stores stay in the columns
  for (int k = 0; k < blk.n; k += W) {
    const __mmask8 m = V::lanes(blk.n - k);
    const GatherColumn<W> g{base, V::shl(V::loadi(m, blk.j + k), SHIFT), m, k};
    for_each_gathered<DENS, VISC, HEAT, STRENGTH>(blk, g);
  }
}

// select_sum_pairs_scalar in W lanes
template <int W, bool PERTYPE = true>
MAGI_TARGET_AVX512 inline int select_sum_pairs(const int *jlist, int j0, int j1, int neighmask, const double *x,
                                               const double *h, const int *type, const double *cuti,
                                               const double xi[4], double s2, int *jk, double *rsqk, double *hijk)
{
  using V = Avx512Vec<W>;
  const typename V::D vx = V::set1(xi[0]), vy = V::set1(xi[1]), vz = V::set1(xi[2]);
  const typename V::D vh = V::set1(xi[3]), half = V::set1(0.5), vs2 = V::set1(s2);
  const typename V::I32 mask = V::set1i(neighmask);
  int n = 0;
  for (int jj = j0; jj < j1; jj += W) {
    const __mmask8 m = V::lanes(j1 - jj);
    const typename V::I32 j = V::andi(V::loadi(m, jlist + jj), mask);
    const typename V::I64 off = V::times3(j);
    const typename V::D dx = V::sub(vx, V::gather(m, off, x));
    const typename V::D dy = V::sub(vy, V::gather(m, off, x + 1));
    const typename V::D dz = V::sub(vz, V::gather(m, off, x + 2));
    const typename V::D rsq = V::add(V::add(V::mul(dx, dx), V::mul(dy, dy)), V::mul(dz, dz));
    const typename V::D hij = V::mul(half, V::add(vh, V::gather32(m, j, h)));
    const typename V::D cut = PERTYPE ? V::gather32(m, V::gatheri(m, j, type), cuti) : V::set1(cuti[0]);
    const __mmask8 keep = V::lt(V::lt(m, rsq, cut), rsq, V::mul(V::mul(vs2, hij), hij));
    V::compressi(jk + n, keep, j);
    V::compress(rsqk + n, keep, rsq);
    V::compress(hijk + n, keep, hij);
    n += __builtin_popcount(keep);
  }
  return n;
}

#endif

}    // namespace magi

#endif
