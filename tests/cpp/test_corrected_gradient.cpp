// The corrected velocity gradient L M^{-1} (Randles & Libersky 1996).
#include "physics/corrected_gradient.h"
#include "physics/kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <random>
#include <vector>

using namespace magi;

namespace {

// L and M of particle a from a set of neighbours (unit volumes) in dim
// dimensions, the velocity field v = A x
void sums(const std::vector<std::array<double, 3>> &x, int a, const double *A, double h, int dim, double *L,
          double *M)
{
  const Kernel kern(KernelType::CUBIC, dim);
  for (int k = 0; k < 9; k++) L[k] = M[k] = 0.0;
  for (size_t b = 0; b < x.size(); b++) {
    if (static_cast<int>(b) == a) continue;
    double dx[3], dv[3];
    for (int k = 0; k < 3; k++) dx[k] = x[a][k] - x[b][k];
    const double r = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
    if (r >= kern.support() * h) continue;
    const double fw = kern.grad_over_r(r, h);
    for (int k = 0; k < 3; k++) dv[k] = -(A[3 * k] * dx[0] + A[3 * k + 1] * dx[1] + A[3 * k + 2] * dx[2]);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        L[3 * i + j] += dv[i] * dx[j] * fw;        // (v_b - v_a) (x) grad_a W
        M[3 * i + j] += -dx[i] * dx[j] * fw;       // (x_b - x_a) (x) grad_a W
      }
  }
}

}    // namespace

TEST(CorrectedGradient, LinearFieldExactAtAFreeCorner)
{
  // a 3-D block of spacing 1, h 1.3: the corner particle has 1/8 of its
  // neighbours; the plain L is far off, the corrected one exact
  std::vector<std::array<double, 3>> x;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      for (int k = 0; k < 6; k++) x.push_back({double(i), double(j), double(k)});
  const double A[9] = {0.3, -0.2, 0.1, 0.5, -0.4, 0.05, -0.1, 0.2, 0.25};
  double L[9], M[9], out[9];
  sums(x, 0, A, 1.3, 3, L, M);
  double plain_err = 0.0;
  for (int k = 0; k < 9; k++) plain_err = std::fmax(plain_err, std::fabs(L[k] - A[k]));
  EXPECT_GT(plain_err, 0.1);
  ASSERT_TRUE(corrected_gradient(L, M, 3, out));
  for (int k = 0; k < 9; k++) EXPECT_NEAR(out[k], A[k], 1e-13) << k;
}

TEST(CorrectedGradient, LinearFieldExactInADisorderedSet2D)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.35, 0.35);
  std::vector<std::array<double, 3>> x;
  for (int i = 0; i < 9; i++)
    for (int j = 0; j < 9; j++) x.push_back({i + u(rng), j + u(rng), 0.0});
  const double A[9] = {0.3, -0.2, 0.0, 0.5, -0.4, 0.0, 0.0, 0.0, 0.0};
  double L[9], M[9], out[9];
  for (int a : {0, 4, 40, 80}) {
    sums(x, a, A, 1.5, 2, L, M);
    ASSERT_TRUE(corrected_gradient(L, M, 2, out));
    for (int k = 0; k < 9; k++) EXPECT_NEAR(out[k], A[k], 1e-12) << a << " " << k;
  }
}

TEST(CorrectedGradient, SingularFallsBackToThePlainGradient)
{
  // neighbours on one line in 2-D: M has rank 1
  const double M[9] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const double L[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  double out[9];
  EXPECT_FALSE(corrected_gradient(L, M, 2, out));
  for (int k = 0; k < 9; k++) EXPECT_EQ(out[k], L[k]);
  // and 1-D: a plain scalar normalisation
  const double M1[9] = {0.8, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_TRUE(corrected_gradient(L, M1, 1, out));
  EXPECT_DOUBLE_EQ(out[0], 1.0 / 0.8);
  EXPECT_DOUBLE_EQ(out[3], 4.0 / 0.8);
}
