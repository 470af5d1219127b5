// The AVX-512 and AVX2 distance tests and gathers of the block loops
// (src/pair_block_select.h, src/pair_block_select_avx2.h) against the
// scalar stages they replace (the *_scalar forms, which simd sse2 runs):
// for every block length from 1 to PAIR_BLOCK, at each width, the same pairs are
// kept in the same order, with the same bits, and every gathered column
// equals the record's field; the distance test reads the compact x and h
// array (xhc::) and stores h_j. Candidates include
// pairs outside the support, exactly on it, with a NaN distance, with the
// neighbor list's special bits set, and (activity) neighbors that are
// skipped. Skipped on a CPU without AVX-512 (AVX2 for the AVX2 forms),
// except the scalar forms' own checks.
#include "pair_block_select.h"
#include "pair_block_select_avx2.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <utility>
#include <vector>

using namespace magi;

#if MAGI_SIMD_X86

namespace {

constexpr int MASK = 0x1fffffff;    // LAMMPS's NEIGHMASK: bits 30 and 31 mark special pairs
constexpr int RS = rec::SIZE;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// atoms at random in a box of side 4 h, h from two values (equal-h pairs)
// with some random; every record field random; a few atoms exactly on the
// support of atom 0 and one with a NaN position
struct Scene {
  int nall;
  std::vector<double> rec;    // nall records, RS doubles apart
  std::vector<double> xh;     // x and h again, xhc::SIZE doubles an atom
  std::vector<double> x, h;   // positions (3 per atom) and h, for the summation pass
  std::vector<int> type;
  std::vector<double> upd;
  std::vector<int> jlist;

  explicit Scene(unsigned seed, double s2) :
      nall(200), rec(std::size_t(nall) * RS), xh(std::size_t(nall) * xhc::SIZE), x(3 * nall), h(nall), type(nall),
      upd(nall)
  {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int j = 0; j < nall; j++) {
      double *r = rec.data() + std::size_t(j) * RS;
      for (int f = 0; f < RS; f++) r[f] = u(gen) - 0.5;
      r[rec::H] = j % 3 == 0 ? 1.0 : (j % 3 == 1 ? 1.25 : 0.8 + 0.5 * u(gen));
      for (int c = 0; c < 3; c++) r[rec::X + c] = 4.0 * r[rec::H] * (u(gen) - 0.5);
      type[j] = 1 + j % 2;
      upd[j] = u(gen) < 0.3 ? 0.0 : 1.0;
    }
    // atom 5 exactly on atom 0's support along x (h_ij = 1): rsq = s2 h_ij^2
    double *r0 = rec.data(), *r5 = rec.data() + 5 * RS;
    r0[rec::H] = r5[rec::H] = 1.0;
    r0[rec::X] = r0[rec::X + 1] = r0[rec::X + 2] = 0.0;
    r5[rec::X] = std::sqrt(s2);
    r5[rec::X + 1] = r5[rec::X + 2] = 0.0;
    rec[7 * RS + rec::X + 1] = std::numeric_limits<double>::quiet_NaN();
    for (int j = 0; j < nall; j++) {
      for (int c = 0; c < 3; c++) x[3 * j + c] = rec[std::size_t(j) * RS + rec::X + c];
      h[j] = rec[std::size_t(j) * RS + rec::H];
      for (int c = 0; c < 3; c++) xh[std::size_t(j) * xhc::SIZE + xhc::X + c] = x[3 * j + c];
      xh[std::size_t(j) * xhc::SIZE + xhc::H] = h[j];
    }
    // atom 0's candidates: the others in a random order, some marked special
    for (int j = 1; j < nall; j++) jlist.push_back(j | (u(gen) < 0.1 ? 1 << 30 : 0));
    std::shuffle(jlist.begin(), jlist.end(), gen);
  }
  const double *at(int j) const { return rec.data() + std::size_t(j) * RS; }
};

// the force loop's scalar distance test for atom 0 (select_pairs_scalar)
int select_scalar(const Scene &sc, int j0, int j1, double s2, const double *skip_upd, int &skipped, PairBlock &blk)
{
  const double *a = sc.at(0);
  const double xi[4] = {a[rec::X], a[rec::X + 1], a[rec::X + 2], a[rec::H]};
  return select_pairs_scalar<RS>(sc.jlist.data(), j0, j1, MASK, sc.xh.data(), xi, s2, skip_upd, skipped, blk,
                                 sc.rec.data());
}

// select(xi, blk, skipped) -> kept: a vector form of the test, against the scalar form
template <class Select>
void check_pairs_of(const Scene &sc, int j0, int j1, double s2, const double *skip_upd, Select select,
                    const char *form)
{
  PairBlock ref, vec;
  int sref = 0, svec = -1;
  const int nref = select_scalar(sc, j0, j1, s2, skip_upd, sref, ref);
  const double *a = sc.at(0);
  const double xi[4] = {a[rec::X], a[rec::X + 1], a[rec::X + 2], a[rec::H]};
  const int nvec = select(xi, vec, svec);
  ASSERT_EQ(nvec, nref) << form << " block " << j0 << ".." << j1;
  ASSERT_EQ(svec, sref);
  for (int k = 0; k < nref; k++) {
    ASSERT_EQ(vec.j[k], ref.j[k]) << "slot " << k;
    for (int c = 0; c < 3; c++) EXPECT_TRUE(same_bits(vec.dx[c][k], ref.dx[c][k]));
    EXPECT_TRUE(same_bits(vec.rsq[k], ref.rsq[k]));
    EXPECT_TRUE(same_bits(vec.hij[k], ref.hij[k]));
    EXPECT_TRUE(same_bits(vec.bh[k], ref.bh[k]));
  }
}

template <int W>
void check_pairs(const Scene &sc, int j0, int j1, double s2, const double *skip_upd)
{
  check_pairs_of(
      sc, j0, j1, s2, skip_upd,
      [&](const double *xi, PairBlock &blk, int &skipped) {
        return select_pairs<W>(sc.jlist.data(), j0, j1, MASK, sc.xh.data(), xi, s2, skip_upd, skipped, blk);
      },
      W == 8 ? "avx512 W 8" : "avx512 W 4");
}

// the AVX2 form (pair_block_select_avx2.h), prefetching the records as the scalar form does
void check_pairs_avx2(const Scene &sc, int j0, int j1, double s2, const double *skip_upd)
{
  check_pairs_of(
      sc, j0, j1, s2, skip_upd,
      [&](const double *xi, PairBlock &blk, int &skipped) {
        return select_pairs_avx2<RS, rec::T>(sc.jlist.data(), j0, j1, MASK, sc.xh.data(), xi, s2, skip_upd, skipped,
                                             blk, sc.rec.data());
      },
      "avx2");
}

// every column a vector gather fills equals gather_record's
template <int DENS, int VISC, int HEAT, int STRENGTH, class Gather>
void check_gather_of(const Scene &sc, int n, Gather gather, const char *form)
{
  PairBlock ref, vec;
  for (int k = 0; k < n; k++) ref.j[k] = vec.j[k] = (sc.jlist[k] & MASK);
  ref.n = vec.n = n;
  gather_fields_scalar<DENS, VISC, HEAT, STRENGTH, RS>(ref, sc.rec.data());
  gather(vec);
  // the columns, in for_each_gathered's order, of each block
  std::vector<std::pair<const double *, int>> cref, cvec;
  for_each_gathered<DENS, VISC, HEAT, STRENGTH>(ref, [&](double *col, int field) { cref.emplace_back(col, field); });
  for_each_gathered<DENS, VISC, HEAT, STRENGTH>(vec, [&](double *col, int field) { cvec.emplace_back(col, field); });
  ASSERT_EQ(cref.size(), cvec.size());
  const int columns = static_cast<int>(cref.size());
  for (int c = 0; c < columns; c++)
    for (int k = 0; k < n; k++)
      EXPECT_TRUE(same_bits(cvec[c].first[k], cref[c].first[k]) &&
                  same_bits(cref[c].first[k], sc.at(ref.j[k])[cref[c].second]))
          << "field " << cref[c].second << " slot " << k << " " << form;
  EXPECT_GE(columns, 7);    // v, m, P/rho^2, rho and c at least
}

template <int W, int DENS, int VISC, int HEAT, int STRENGTH> void check_gather(const Scene &sc, int n)
{
  check_gather_of<DENS, VISC, HEAT, STRENGTH>(
      sc, n, [&](PairBlock &blk) { gather_fields<W, DENS, VISC, HEAT, STRENGTH, RS>(blk, sc.rec.data()); },
      W == 8 ? "avx512 W 8" : "avx512 W 4");
}

template <int DENS, int VISC, int HEAT, int STRENGTH> void check_gather_avx2(const Scene &sc, int n)
{
  check_gather_of<DENS, VISC, HEAT, STRENGTH>(
      sc, n, [&](PairBlock &blk) { gather_fields_avx2<DENS, VISC, HEAT, STRENGTH, RS>(blk, sc.rec.data()); },
      "avx2");
}

// the summation pass's scalar distance test for atom 0 (select_sum_pairs_scalar)
int sum_scalar(const Scene &sc, int j0, int j1, const double *cuti, double s2, int *jk, double *rsqk, double *hijk)
{
  const double xi[4] = {sc.x[0], sc.x[1], sc.x[2], sc.h[0]};
  return select_sum_pairs_scalar(sc.jlist.data(), j0, j1, MASK, sc.x.data(), sc.h.data(), sc.type.data(), cuti, xi,
                                 s2, jk, rsqk, hijk);
}

// PERTYPE false: cuti holds the one cutoff (cuti[0]) and types are not read.
// W: the AVX-512 form's lanes; 0: the AVX2 form
template <int W, bool PERTYPE = true>
void check_sum(const Scene &sc, int j0, int j1, const double *cuti, double s2)
{
  int jr[PAIR_BLOCK], jv[PAIR_BLOCK];
  double rr[PAIR_BLOCK], rv[PAIR_BLOCK], hr[PAIR_BLOCK], hv[PAIR_BLOCK];
  const double cut_types[3] = {0.0, cuti[0], cuti[0]};
  const int nref = sum_scalar(sc, j0, j1, PERTYPE ? cuti : cut_types, s2, jr, rr, hr);
  const double xi[4] = {sc.x[0], sc.x[1], sc.x[2], sc.h[0]};
  const int *type = PERTYPE ? sc.type.data() : nullptr;
  int nvec;
  if constexpr (W == 0)
    nvec = select_sum_pairs_avx2<PERTYPE>(sc.jlist.data(), j0, j1, MASK, sc.x.data(), sc.h.data(), type, cuti, xi,
                                          s2, jv, rv, hv);
  else
    nvec = select_sum_pairs<W, PERTYPE>(sc.jlist.data(), j0, j1, MASK, sc.x.data(), sc.h.data(), type, cuti, xi, s2,
                                        jv, rv, hv);
  ASSERT_EQ(nvec, nref) << "W " << W << " block " << j0 << ".." << j1;
  for (int k = 0; k < nref; k++) {
    ASSERT_EQ(jv[k], jr[k]);
    EXPECT_TRUE(same_bits(rv[k], rr[k]));
    EXPECT_TRUE(same_bits(hv[k], hr[k]));
  }
}

// check_sum at every block length 1..PAIR_BLOCK, three offsets, three scenes
template <int W> void check_sum_every_block()
{
  const double s2 = 4.0 * (1.0 + 1e-12);
  // per type pair cutoffs: type 2 neighbors inside a smaller one
  const double cuti[3] = {0.0, 5.0, 1.5};
  for (unsigned seed = 1; seed <= 3; seed++) {
    const Scene sc(seed, s2);
    for (int len = 1; len <= PAIR_BLOCK; len++)
      for (int j0 : {0, 5, 100}) {
        check_sum<W>(sc, j0, j0 + len, cuti, s2);
        // one cutoff for every type pair (pair_magi_sum.cpp: cutsq_all)
        check_sum<W, false>(sc, j0, j0 + len, cuti + 2, s2);
      }
  }
}

bool have_avx2() { return simd_cpu_level() >= SIMD_AVX2; }
bool have_avx512() { return simd_cpu_level() >= SIMD_AVX512; }

}    // namespace

TEST(BlockSelect, ForceLoopDistanceTestKeepsTheScalarPairs)
{
  if (!have_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  const double s2 = 4.0;    // the cubic spline's support, 2 h
  for (unsigned seed = 1; seed <= 3; seed++) {
    const Scene sc(seed, s2);
    int kept = 0;
    for (int len = 1; len <= PAIR_BLOCK; len++)
      for (int j0 : {0, 3, 64}) {
        for (const double *skip : {static_cast<const double *>(nullptr), sc.upd.data()}) {
          check_pairs<4>(sc, j0, j0 + len, s2, skip);
          check_pairs<8>(sc, j0, j0 + len, s2, skip);
        }
        PairBlock b;
        int s;
        kept += select_scalar(sc, j0, j0 + len, s2, nullptr, s, b);
      }
    EXPECT_GT(kept, 0);    // some pairs inside the support, some not
    EXPECT_LT(kept, 3 * PAIR_BLOCK * (PAIR_BLOCK + 1) / 2);
  }
}

TEST(BlockSelect, SupportBoundaryAndNaNDecideAsScalar)
{
  if (!have_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  const double s2 = 4.0;
  Scene sc(7, s2);
  // atom 5 (on the support: dropped) and 7 (NaN: kept, as the scalar test) first
  std::vector<int> front = {5, 7, 5 | (1 << 30)};
  sc.jlist.insert(sc.jlist.begin(), front.begin(), front.end());
  PairBlock b;
  int s;
  const int n = select_scalar(sc, 0, 3, s2, nullptr, s, b);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(b.j[0], 7);
  check_pairs<4>(sc, 0, 3, s2, nullptr);
  check_pairs<8>(sc, 0, 3, s2, nullptr);
}

TEST(BlockSelect, GatherFillsEveryColumnAsGatherRecord)
{
  if (!have_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  const Scene sc(11, 4.0);
  for (int n = 1; n <= PAIR_BLOCK; n++) {
    check_gather<4, CONTINUITY, VISC_CONST, 0, 0>(sc, n);
    check_gather<8, CONTINUITY, VISC_CONST, 0, 0>(sc, n);
    check_gather<4, CONTINUITY_VOLUME, VISC_BALSARA, HEAT_WALL | HEAT_CONDUCTION, 1>(sc, n);
    check_gather<8, CONTINUITY_VOLUME, VISC_BALSARA, HEAT_WALL | HEAT_CONDUCTION, 1>(sc, n);
    check_gather<8, SUMMATION, VISC_OFF, HEAT_WALL, 1>(sc, n);
  }
}

TEST(BlockSelect, SummationDistanceTestKeepsTheScalarPairs)
{
  if (!have_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  check_sum_every_block<4>();
  check_sum_every_block<8>();
}

// The scalar force-loop test (every level but avx512 runs it) keeps, in
// order, exactly the candidates a direct computation keeps, with their
// separations, h_ij and h_j from the compact array
TEST(BlockSelect, ScalarForceLoopTestMatchesDirect)
{
  const double s2 = 4.0;
  for (unsigned seed = 1; seed <= 3; seed++) {
    const Scene sc(seed, s2);
    for (const double *skip : {static_cast<const double *>(nullptr), sc.upd.data()}) {
      PairBlock b;
      int skipped = 0;
      const int n = select_scalar(sc, 0, PAIR_BLOCK, s2, skip, skipped, b);
      const double *a = sc.at(0);
      int m = 0, sk = 0;
      for (int jj = 0; jj < PAIR_BLOCK; jj++) {
        const int j = sc.jlist[jj] & MASK;
        const double *r = sc.at(j);
        const double dx = a[rec::X] - r[rec::X], dy = a[rec::X + 1] - r[rec::X + 1], dz = a[rec::X + 2] - r[rec::X + 2];
        const double rsq = dx * dx + dy * dy + dz * dz, hij = 0.5 * (a[rec::H] + r[rec::H]);
        if (skip && skip[j] == 0.0) {
          sk++;
          continue;
        }
        if (rsq >= s2 * hij * hij) continue;
        ASSERT_LT(m, n);
        EXPECT_EQ(b.j[m], j);
        EXPECT_TRUE(same_bits(b.dx[0][m], dx) && same_bits(b.dx[1][m], dy) && same_bits(b.dx[2][m], dz));
        EXPECT_TRUE(same_bits(b.rsq[m], rsq) && same_bits(b.hij[m], hij) && same_bits(b.bh[m], r[rec::H]));
        m++;
      }
      EXPECT_EQ(n, m);
      EXPECT_EQ(skipped, sk);
      EXPECT_GT(n, 0);
      EXPECT_LT(n, PAIR_BLOCK);
    }
  }
}

// The summation test with one cutoff for every type pair keeps what the
// per-type test keeps when every type's cutoff is that one
TEST(BlockSelect, ScalarSummationOneCutoffAsPerType)
{
  const double s2 = 4.0 * (1.0 + 1e-12);
  for (const double cut : {1.5, 3.0, 5.0}) {
    const double one[1] = {cut}, per[3] = {0.0, cut, cut};
    const Scene sc(5, s2);
    int jr[PAIR_BLOCK], jv[PAIR_BLOCK];
    double rr[PAIR_BLOCK], rv[PAIR_BLOCK], hr[PAIR_BLOCK], hv[PAIR_BLOCK];
    const double xi[4] = {sc.x[0], sc.x[1], sc.x[2], sc.h[0]};
    const int nref = sum_scalar(sc, 0, PAIR_BLOCK, per, s2, jr, rr, hr);
    const int n = select_sum_pairs_scalar<false>(sc.jlist.data(), 0, PAIR_BLOCK, MASK, sc.x.data(), sc.h.data(),
                                                 nullptr, one, xi, s2, jv, rv, hv);
    ASSERT_EQ(n, nref);
    for (int k = 0; k < n; k++) {
      EXPECT_EQ(jv[k], jr[k]);
      EXPECT_TRUE(same_bits(rv[k], rr[k]) && same_bits(hv[k], hr[k]));
    }
  }
}


// With one h for every atom (h_all) the scalar test skips h's loads: the
// same pairs, order and bits as the general test on the same atoms
TEST(BlockSelect, ScalarForceLoopTestWithOneHAsGeneral)
{
  const double s2 = 4.0;
  Scene sc(9, s2);
  for (int j = 0; j < sc.nall; j++) {
    sc.rec[std::size_t(j) * RS + rec::H] = 1.25;
    sc.xh[std::size_t(j) * xhc::SIZE + xhc::H] = 1.25;
  }
  const double xi[4] = {sc.at(0)[rec::X], sc.at(0)[rec::X + 1], sc.at(0)[rec::X + 2], 1.25};
  for (const double *skip : {static_cast<const double *>(nullptr), static_cast<const double *>(sc.upd.data())})
    for (int len : {1, 17, PAIR_BLOCK}) {
      PairBlock gen, one;
      int sg = 0, so = -1;
      const int ng = select_pairs_scalar<RS>(sc.jlist.data(), 0, len, MASK, sc.xh.data(), xi, s2, skip, sg, gen,
                                             sc.rec.data());
      const int no = select_pairs_scalar<RS>(sc.jlist.data(), 0, len, MASK, sc.xh.data(), xi, s2, skip, so, one,
                                             sc.rec.data(), 1.25);
      ASSERT_EQ(no, ng);
      EXPECT_EQ(so, sg);
      for (int k = 0; k < ng; k++) {
        EXPECT_EQ(one.j[k], gen.j[k]);
        for (int c = 0; c < 3; c++) EXPECT_TRUE(same_bits(one.dx[c][k], gen.dx[c][k]));
        EXPECT_TRUE(same_bits(one.rsq[k], gen.rsq[k]) && same_bits(one.hij[k], gen.hij[k]) &&
                    same_bits(one.bh[k], gen.bh[k]));
      }
      if (len == PAIR_BLOCK) EXPECT_GT(ng, 0);
    }
}

// The AVX2 forms (simd avx2: transposed loads and left-packs, no
// gathers) keep the scalar forms' pairs, order and bits, and their
// gather fills the scalar gather's columns, at every block length
TEST(BlockSelect, Avx2ForceLoopDistanceTestKeepsTheScalarPairs)
{
  if (!have_avx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  const double s2 = 4.0;
  for (unsigned seed = 1; seed <= 3; seed++) {
    const Scene sc(seed, s2);
    for (int len = 1; len <= PAIR_BLOCK; len++)
      for (int j0 : {0, 3, 64})
        for (const double *skip : {static_cast<const double *>(nullptr), sc.upd.data()})
          check_pairs_avx2(sc, j0, j0 + len, s2, skip);
  }
  // on the support (dropped), a NaN distance (kept), a special bit
  Scene sc(7, s2);
  const std::vector<int> front = {5, 7, 5 | (1 << 30), 7 | (1 << 29)};
  sc.jlist.insert(sc.jlist.begin(), front.begin(), front.end());
  check_pairs_avx2(sc, 0, 4, s2, nullptr);
  check_pairs_avx2(sc, 0, 6, s2, nullptr);
}

TEST(BlockSelect, Avx2GatherFillsEveryColumnAsGatherRecord)
{
  if (!have_avx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  const Scene sc(11, 4.0);
  for (int n = 1; n <= PAIR_BLOCK; n++) {
    check_gather_avx2<CONTINUITY, VISC_CONST, 0, 0>(sc, n);
    check_gather_avx2<CONTINUITY_VOLUME, VISC_BALSARA, HEAT_WALL | HEAT_CONDUCTION, 1>(sc, n);
    check_gather_avx2<SUMMATION, VISC_OFF, HEAT_WALL, 1>(sc, n);
    check_gather_avx2<CONTINUITY, VISC_PARTICLE, HEAT_CONDUCTION, 0>(sc, n);
  }
}

TEST(BlockSelect, Avx2SummationDistanceTestKeepsTheScalarPairs)
{
  if (!have_avx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  check_sum_every_block<0>();
}

#endif
