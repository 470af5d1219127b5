// The artificial stress of Gray, Monaghan and Swift (2001) and its 3x3
// symmetric eigen-decomposition.
#include "physics/artificial_stress.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

// full 3x3 from the stored xx, yy, zz, xy, xz, yz
void full(const double a[6], double m[3][3])
{
  m[0][0] = a[0], m[1][1] = a[1], m[2][2] = a[2];
  m[0][1] = m[1][0] = a[3];
  m[0][2] = m[2][0] = a[4];
  m[1][2] = m[2][1] = a[5];
}

// Q A Q^T for a rotation Q, stored form in and out
void rotate(const double q[3][3], const double a[6], double out[6])
{
  double m[3][3], t[3][3] = {}, o[3][3] = {};
  full(a, m);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++) t[i][j] += q[i][k] * m[k][j];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++) o[i][j] += t[i][k] * q[j][k];
  out[0] = o[0][0], out[1] = o[1][1], out[2] = o[2][2], out[3] = o[0][1], out[4] = o[0][2], out[5] = o[1][2];
}

void random_rotation(std::mt19937 &gen, double q[3][3])
{
  // from a random unit quaternion
  std::normal_distribution<double> n(0.0, 1.0);
  double w = n(gen), x = n(gen), y = n(gen), z = n(gen);
  const double s = 1.0 / std::sqrt(w * w + x * x + y * y + z * z);
  w *= s, x *= s, y *= s, z *= s;
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) q[i][j] = r[i][j];
}

}    // namespace

TEST(EigenSym3, ReconstructsRandomTensorsWithOrthonormalVectors)
{
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 500; trial++) {
    double a[6];
    for (double &v : a) v = u(gen);
    if (trial % 5 == 0) a[3] = a[4] = 0.0;    // partly diagonal already
    if (trial % 7 == 0) a[0] = a[1] = a[2];    // repeated diagonal
    double lambda[3], q[3][3];
    magi::eigen_sym3(a, lambda, q);
    double m[3][3];
    full(a, m);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double rec = 0.0, dot = 0.0;
        for (int k = 0; k < 3; k++) {
          rec += lambda[k] * q[k][i] * q[k][j];
          dot += q[i][k] * q[j][k];
        }
        EXPECT_NEAR(rec, m[i][j], 1e-13 * 18.0) << "trial " << trial;
        EXPECT_NEAR(dot, i == j ? 1.0 : 0.0, 1e-14) << "trial " << trial;
      }
  }
}

TEST(ArtificialStress, UniaxialTensionOnlyAlongItsAxis)
{
  // sigma = diag(4, 0, 0) as p = -4/3 and S = diag(8/3, -4/3, -4/3)
  const double s[6] = {8.0 / 3.0, -4.0 / 3.0, -4.0 / 3.0, 0.0, 0.0, 0.0};
  double r[6];
  ASSERT_TRUE(magi::artificial_stress(s, -4.0 / 3.0, 2.0, 0.3, r));
  EXPECT_NEAR(r[0], -0.3 * 4.0 / 4.0, 1e-15);
  for (int k = 1; k < 6; k++) EXPECT_NEAR(r[k], 0.0, 1e-15) << k;
}

TEST(ArtificialStress, NoneInCompressionAndOnlyTheTensilePartOfAMixedState)
{
  double r[6];
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_FALSE(magi::artificial_stress(zero, 1.0, 1.0, 0.3, r));    // pressure
  for (double v : r) EXPECT_EQ(v, 0.0);
  EXPECT_FALSE(magi::artificial_stress(zero, 0.0, 1.0, 0.3, r));    // no stress
  // isotropic tension p = -2: R = -eps (2 / rho^2) I
  ASSERT_TRUE(magi::artificial_stress(zero, -2.0, 1.0, 0.25, r));
  for (int k = 0; k < 3; k++) EXPECT_NEAR(r[k], -0.5, 1e-15);
  for (int k = 3; k < 6; k++) EXPECT_NEAR(r[k], 0.0, 1e-15);
  // pure shear tau in xy: principal stresses +tau, -tau along (1, 1)/sqrt2, (1, -1)/sqrt2
  const double shear[6] = {0, 0, 0, 1.0, 0, 0};
  ASSERT_TRUE(magi::artificial_stress(shear, 0.0, 1.0, 0.2, r));
  EXPECT_NEAR(r[0], -0.1, 1e-15);
  EXPECT_NEAR(r[1], -0.1, 1e-15);
  EXPECT_NEAR(r[3], -0.1, 1e-15);
  EXPECT_NEAR(r[2], 0.0, 1e-15);
}

TEST(ArtificialStress, IsObjective)
{
  // R(Q sigma Q^T) = Q R(sigma) Q^T for a mixed-sign stress
  std::mt19937 gen(11);
  for (int trial = 0; trial < 50; trial++) {
    double q[3][3];
    random_rotation(gen, q);
    const double s[6] = {1.5, -0.7, -0.8, 0.3, -0.4, 0.2};
    const double p = -0.1 * trial / 10.0;
    double r[6], srot[6], rrot[6], want[6];
    magi::artificial_stress(s, p, 1.3, 0.3, r);
    rotate(q, s, srot);    // p I is unchanged by the rotation
    magi::artificial_stress(srot, p, 1.3, 0.3, rrot);
    rotate(q, r, want);
    for (int k = 0; k < 6; k++) EXPECT_NEAR(rrot[k], want[k], 1e-13) << "trial " << trial << " k " << k;
  }
}
