// The images of the total-Lagrangian solid in slip and clamp planes
// (physics/tl_image.h).
#include "physics/tl_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace magi;

namespace {

// two orthogonal planes, neither along an axis: a slip plane and a clamp
MirrorPlanes two_planes()
{
  const double p1[3] = {0.3, -0.2, 0.1}, n1[3] = {1.0, 2.0, 2.0};
  const double p2[3] = {-0.1, 0.4, 0.2}, n2[3] = {2.0, -1.0, 0.0};
  MirrorPlanes mp;
  mp.planes.push_back(Plane::through(p1, n1));
  mp.planes.push_back(Plane::through(p2, n2));
  mp.planes[1].clamp = true;
  return mp;
}

void affine(const double *F, const double *c, const double *X, double *x)
{
  for (int i = 0; i < 3; i++) x[i] = c[i] + F[3 * i] * X[0] + F[3 * i + 1] * X[1] + F[3 * i + 2] * X[2];
}

}    // namespace

// clamp: X' = S X and u' = -u; slip: x' = S x; the images of an axis plane
TEST(TLImage, PointMapsOfSlipAndClamp)
{
  MirrorPlanes mp;
  mp.planes.push_back(Plane::axis_aligned(0, 1, 0.0));
  mp.planes[0].clamp = true;
  double X[3] = {0.2, 0.5, -0.1}, x[3] = {0.25, 0.45, -0.1};
  tl_image_point(mp, 1, X, x);
  EXPECT_DOUBLE_EQ(X[0], -0.2);
  EXPECT_DOUBLE_EQ(X[1], 0.5);
  EXPECT_NEAR(x[0] - X[0], -(0.25 - 0.2), 1e-15);    // u' = -u
  EXPECT_NEAR(x[1] - X[1], -(0.45 - 0.5), 1e-15);
  mp.planes[0].clamp = false;
  double Y[3] = {0.2, 0.5, -0.1}, y[3] = {0.25, 0.45, -0.1};
  tl_image_point(mp, 1, Y, y);
  EXPECT_DOUBLE_EQ(y[0], -0.25);
  EXPECT_DOUBLE_EQ(y[1], 0.45);
  double v[3] = {1.0, 2.0, 3.0};
  tl_image_vector(mp, 1, v);
  EXPECT_DOUBLE_EQ(v[0], -1.0);
  EXPECT_DOUBLE_EQ(v[1], 2.0);
}

// for an affine motion x = F X + c the images of all points are the affine
// motion x' = F' X' + c' with F' of tl_image_gradient, for every set of
// planes; J (tl_image_vector) is dx'/dx
TEST(TLImage, GradientAndVectorMapsMatchThePointMap)
{
  const MirrorPlanes mp = two_planes();
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  double F[9], c[3] = {u(gen), u(gen), u(gen)};
  for (int k = 0; k < 9; k++) F[k] = (k % 4 == 0 ? 1.0 : 0.0) + u(gen);
  for (int P = 1; P <= 3; P++) {
    double Fp[9];
    for (int k = 0; k < 9; k++) Fp[k] = F[k];
    tl_image_gradient(mp, P, Fp);
    // two points' images: x'_b - x'_a = F' (X'_b - X'_a)
    double Xa[3] = {0.1, 0.2, 0.3}, Xb[3] = {0.4, -0.1, 0.25}, xa[3], xb[3];
    affine(F, c, Xa, xa);
    affine(F, c, Xb, xb);
    tl_image_point(mp, P, Xa, xa);
    tl_image_point(mp, P, Xb, xb);
    const double D[3] = {Xb[0] - Xa[0], Xb[1] - Xa[1], Xb[2] - Xa[2]};
    for (int i = 0; i < 3; i++)
      EXPECT_NEAR(xb[i] - xa[i], Fp[3 * i] * D[0] + Fp[3 * i + 1] * D[1] + Fp[3 * i + 2] * D[2], 1e-14) << P;
    // J: a displacement dx of the real point moves its image by J dx
    double X0[3] = {0.1, 0.2, 0.3}, x0[3] = {0.2, 0.1, 0.3};
    double X1[3] = {0.1, 0.2, 0.3}, x1[3] = {0.2 + 1e-3, 0.1 - 2e-3, 0.3 + 3e-3};
    tl_image_point(mp, P, X0, x0);
    tl_image_point(mp, P, X1, x1);
    double dx[3] = {1e-3, -2e-3, 3e-3};
    tl_image_vector(mp, P, dx);
    for (int i = 0; i < 3; i++) EXPECT_NEAR(x1[i] - x0[i], dx[i], 1e-15) << P;
  }
}

// the clamp plane holds the displacement at zero on it: a point on the plane
// is its own image in X and in x whatever F
TEST(TLImage, ClampImagesVanishOnThePlane)
{
  MirrorPlanes mp = two_planes();
  const Plane &pl = mp.planes[1];
  double X[3] = {-0.1, 0.4, 0.7};    // on plane 2 (p2 + t (0, 0, 1))
  ASSERT_NEAR(pl.distance(X), 0.0, 1e-15);
  double x[3] = {X[0], X[1], X[2]}, Xi[3] = {X[0], X[1], X[2]};
  tl_image_point(mp, 2, Xi, x);
  for (int i = 0; i < 3; i++) EXPECT_NEAR(x[i], X[i], 1e-15);
}

// the adjoint: A' : dF = A : dF' with dF' the change of the image's F for
// a change dF of the real one (the map is affine in F)
TEST(TLImage, GradientAdjointIsTheTransposeOfTheMap)
{
  const MirrorPlanes mp = two_planes();
  std::mt19937 gen(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int P = 1; P <= 3; P++) {
    double F[9], dF[9], A[9];
    for (int k = 0; k < 9; k++) F[k] = u(gen), dF[k] = u(gen), A[k] = u(gen);
    double F0[9], F1[9], Aa[9];
    for (int k = 0; k < 9; k++) F0[k] = F[k], F1[k] = F[k] + dF[k], Aa[k] = A[k];
    tl_image_gradient(mp, P, F0);
    tl_image_gradient(mp, P, F1);
    tl_image_gradient_adjoint(mp, P, Aa);
    double lhs = 0.0, rhs = 0.0;
    for (int k = 0; k < 9; k++) lhs += Aa[k] * dF[k], rhs += A[k] * (F1[k] - F0[k]);
    EXPECT_NEAR(lhs, rhs, 1e-14) << P;
  }
}
