// The cell grid's "any flagged point within r" against brute force.
#include "physics/cell_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace {

struct Cloud {
  std::vector<double> xyz;
  std::vector<const double *> ptr;
  std::vector<char> flag;
};

Cloud random_cloud(int n, double size, double pflag, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, size), p(0.0, 1.0);
  Cloud c;
  c.xyz.resize(3 * n);
  for (auto &v : c.xyz) v = u(gen);
  for (int i = 0; i < n; i++) {
    c.ptr.push_back(&c.xyz[3 * i]);
    c.flag.push_back(p(gen) < pflag ? 1 : 0);
  }
  return c;
}

bool brute(const Cloud &c, const double *xi, double r)
{
  for (size_t j = 0; j < c.flag.size(); j++) {
    if (!c.flag[j]) continue;
    const double dx = xi[0] - c.ptr[j][0], dy = xi[1] - c.ptr[j][1], dz = xi[2] - c.ptr[j][2];
    if (dx * dx + dy * dy + dz * dz < r * r) return true;
  }
  return false;
}

}    // namespace

TEST(CellGrid, AnyWithinMatchesBruteForce)
{
  for (int sub : {1, 2, 3})
  for (double pflag : {0.0, 0.01, 0.2, 1.0}) {
    Cloud c = random_cloud(2000, 10.0, pflag, 7);
    magi::CellGrid g;
    g.build(c.ptr.data(), 2000, 0.9, sub);
    g.mark(c.flag.data());
    int hits = 0;
    for (int i = 0; i < 2000; i++) {
      const bool b = brute(c, c.ptr[i], 0.9);
      EXPECT_EQ(g.any_within(c.ptr[i], 0.9), b) << "point " << i;
      hits += b;
    }
    if (pflag == 0.0) EXPECT_EQ(hits, 0);
    if (pflag == 1.0) EXPECT_EQ(hits, 2000);    // every point finds itself
  }
}

TEST(CellGrid, QueryOutsideTheBoxAndSmallerRadius)
{
  Cloud c = random_cloud(500, 5.0, 0.3, 11);
  magi::CellGrid g;
  g.build(c.ptr.data(), 500, 1.0);
  g.mark(c.flag.data());
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1.5, 6.5);
  for (int q = 0; q < 2000; q++) {
    const double xi[3] = {u(gen), u(gen), u(gen)};
    for (double r : {1.0, 0.4})
      EXPECT_EQ(g.any_within(xi, r), brute(c, xi, r));
  }
}

TEST(CellGrid, FarOutlierKeepsTheGridSmallAndCorrect)
{
  Cloud c = random_cloud(300, 3.0, 0.5, 5);
  c.xyz[0] = 1e9;    // one atom flung far away
  magi::CellGrid g;
  g.build(c.ptr.data(), 300, 0.5);
  EXPECT_LE(g.cells(), 2 * 300 + 8);
  EXPECT_GE(g.edge(), 0.5);
  g.mark(c.flag.data());
  for (int i = 0; i < 300; i++)
    EXPECT_EQ(g.any_within(c.ptr[i], 0.5), brute(c, c.ptr[i], 0.5));
}

TEST(CellGrid, ForEachWithinVisitsExactlyThePointsWithinR)
{
  Cloud c = random_cloud(800, 6.0, 0.5, 13);
  for (int sub : {1, 2, 3}) {
  magi::CellGrid g;
  g.build(c.ptr.data(), 800, 1.1, sub);
  g.mark(c.flag.data());
  for (int i = 0; i < 800; i += 7) {
    EXPECT_EQ(g.any_within(c.ptr[i], 1.1), brute(c, c.ptr[i], 1.1)) << "sub " << sub;
    for (double r : {1.1, 0.6}) {
      std::vector<int> got;
      g.for_each_within(c.ptr[i], r, [&](int j) { got.push_back(j); });
      std::vector<int> want;
      for (int j = 0; j < 800; j++) {
        const double dx = c.ptr[i][0] - c.ptr[j][0], dy = c.ptr[i][1] - c.ptr[j][1],
                     dz = c.ptr[i][2] - c.ptr[j][2];
        if (dx * dx + dy * dy + dz * dz < r * r) want.push_back(j);
      }
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, want) << "point " << i << " r " << r << " sub " << sub;
    }
    // skipped points are never handed on
    std::vector<int> odd;
    g.for_each_within(
        c.ptr[i], 1.1, [](int j) { return j % 2 == 1; }, [&](int j) { odd.push_back(j); });
    for (int j : odd) EXPECT_EQ(j % 2, 0);
    // slots: a permutation, and the slot scan finds the same points
    std::vector<int> by_slot, by_point;
    g.for_each_slot_within(c.ptr[i], 1.1, [&](int m) { by_slot.push_back(g.point(m)); });
    g.for_each_within(c.ptr[i], 1.1, [&](int j) { by_point.push_back(j); });
    EXPECT_EQ(by_slot, by_point);
  }
  std::vector<int> seen(800, 0);
  for (int j = 0; j < 800; j++) {
    EXPECT_EQ(g.point(g.slot(j)), j);
    seen[g.slot(j)]++;
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 800);
  }
}

TEST(CellGrid, SlotsAfterFindEachPairOnceAndFlaggedPartnersAlways)
{
  // what pair magi's near lists rely on: from each unflagged point, the
  // unflagged partners with a later slot and every flagged partner
  Cloud c = random_cloud(1500, 8.0, 0.3, 21);
  for (int sub : {1, 2}) {
    magi::CellGrid g;
    g.build(c.ptr.data(), 1500, 1.0, sub);
    g.mark(c.flag.data());
    for (double r : {1.0, 0.7}) {
      for (int i = 0; i < 1500; i++) {
        if (c.flag[i]) continue;
        const int mi = g.slot(i);
        std::vector<int> got;
        g.for_each_slot_within_after(c.ptr[i], mi, r, [&](int m) { got.push_back(g.point(m)); });
        std::vector<int> want;
        for (int j = 0; j < 1500; j++) {
          const double dx = c.ptr[i][0] - c.ptr[j][0], dy = c.ptr[i][1] - c.ptr[j][1],
                       dz = c.ptr[i][2] - c.ptr[j][2];
          if (j == i || dx * dx + dy * dy + dz * dz >= r * r) continue;
          if (c.flag[j] || g.slot(j) > mi) want.push_back(j);
        }
        std::sort(got.begin(), got.end());
        EXPECT_EQ(got, want) << "point " << i << " r " << r << " sub " << sub;
      }
    }
  }
}
