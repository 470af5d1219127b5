// The total-Lagrangian SPH solid (physics/total_lagrangian.h).
#include "physics/kernel.h"
#include "physics/total_lagrangian.h"

#include "jittered_lattice.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace magi;

namespace {

using Vec = std::array<double, 3>;

using magi_test::jittered_lattice;

Vec affine(const double *A, const Vec &c, const Vec &X)
{
  Vec x;
  for (int i = 0; i < 3; i++) x[i] = c[i] + A[3 * i] * X[0] + A[3 * i + 1] * X[1] + A[3 * i + 2] * X[2];
  return x;
}

// M, A = sum V (x_b - x_a) (x) g and B = sum V (v_b - v_a) (x) g of particle a
void sums(const Kernel &kern, double h, const std::vector<Vec> &X, const std::vector<Vec> &x,
          const std::vector<Vec> &v, int a, double *M, double *A, double *B)
{
  for (int k = 0; k < 9; k++) M[k] = A[k] = B[k] = 0.0;
  for (size_t b = 0; b < X.size(); b++) {
    if (static_cast<int>(b) == a) continue;
    double D[3], d[3], dv[3], g[3];
    for (int k = 0; k < 3; k++) {
      D[k] = X[b][k] - X[a][k];
      d[k] = x[b][k] - x[a][k];
      dv[k] = v[b][k] - v[a][k];
    }
    const double r = std::sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]);
    if (r >= kern.support() * h) continue;
    const double fw = kern.grad_over_r(r, h);
    for (int k = 0; k < 3; k++) g[k] = -D[k] * fw;    // grad_a W = (X_a - X_b) W'/r
    tl_add_outer(D, g, 1.0, M);
    tl_add_outer(d, g, 1.0, A);
    tl_add_outer(dv, g, 1.0, B);
  }
}

}    // namespace

// F and Fdot of an affine motion are exact for every particle of a
// disordered cloud, its corner (a free surface, a quarter of the
// neighbours) included: the reference correction L0 = M^{-1}
TEST(TotalLagrangian, AffineMapExactInDisorderedCloud)
{
  for (int dim : {2, 3}) {
    const Kernel kern(KernelType::CUBIC, dim);
    const auto X = jittered_lattice(dim, dim == 3 ? 5 : 8, 7);
    const double Fm[9] = {1.2, 0.3, dim == 3 ? -0.1 : 0.0, -0.2, 0.9, dim == 3 ? 0.15 : 0.0,
                          dim == 3 ? 0.05 : 0.0, dim == 3 ? 0.1 : 0.0, dim == 3 ? 1.1 : 1.0};
    const double G[9] = {0.5, -1.0, dim == 3 ? 0.2 : 0.0, 0.7, 0.25, dim == 3 ? -0.3 : 0.0,
                         dim == 3 ? 0.4 : 0.0, dim == 3 ? 0.6 : 0.0, dim == 3 ? -0.5 : 0.0};
    std::vector<Vec> x, v;
    for (const auto &p : X) {
      x.push_back(affine(Fm, {3.0, -1.0, 0.5}, p));
      v.push_back(affine(G, {0.1, 0.2, 0.0}, p));
    }
    int checked = 0;
    for (int a : {0, static_cast<int>(X.size()) / 2}) {
      double M[9], A[9], B[9], L0[9], F[9], Fdot[9];
      sums(kern, 1.3, X, x, v, a, M, A, B);
      ASSERT_TRUE(tl_correction(M, dim, L0));
      tl_apply(A, L0, dim, true, F);
      tl_apply(B, L0, dim, false, Fdot);
      for (int k = 0; k < 9; k++) {
        EXPECT_NEAR(F[k], Fm[k], 1e-12) << "dim " << dim << " atom " << a << " F[" << k << "]";
        EXPECT_NEAR(Fdot[k], G[k], 1e-12) << "dim " << dim << " atom " << a << " Fdot[" << k << "]";
      }
      // the plain (uncorrected) sum is not exact at the corner: the
      // correction is what makes it so
      if (a == 0) EXPECT_GT(std::fabs(A[0] - Fm[0]), 0.1);
      checked++;
    }
    EXPECT_EQ(checked, 2);
  }
}

TEST(TotalLagrangian, CorrectionRefusesSingularM)
{
  // neighbours on one line in 2-D: M has rank 1
  const double M[9] = {2.0, 0, 0, 0, 0.0, 0, 0, 0, 0};
  double L0[9];
  EXPECT_FALSE(tl_correction(M, 2, L0));
  for (double c : L0) EXPECT_EQ(c, 0.0);
}

// P = J sigma F^{-T} for a known F and sigma, checked against the
// definition sigma = P F^T / J
TEST(TotalLagrangian, FirstPiolaOfKnownState)
{
  const double F[9] = {1.1, 0.2, 0.0, -0.1, 0.95, 0.05, 0.0, 0.1, 1.02};
  const double S[6] = {0.3, -0.1, -0.2, 0.05, -0.02, 0.04};
  const double p = 0.7;
  double P[9];
  const double J = tl_first_piola(F, p, S, P);
  const double detF = F[0] * (F[4] * F[8] - F[5] * F[7]) - F[1] * (F[3] * F[8] - F[5] * F[6]) +
      F[2] * (F[3] * F[7] - F[4] * F[6]);
  EXPECT_NEAR(J, detF, 1e-15);
  const double sig[9] = {S[0] - p, S[3], S[4], S[3], S[1] - p, S[5], S[4], S[5], S[2] - p};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0.0;
      for (int k = 0; k < 3; k++) s += P[3 * i + k] * F[3 * j + k];
      EXPECT_NEAR(s / J, sig[3 * i + j], 1e-14) << i << j;
    }
  // uniaxial stretch 2 of a bar under tension T: P_xx = J T / 2 = T (J = 2)
  const double Fs[9] = {2.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0};
  const double St[6] = {2.0 / 3.0, -1.0 / 3.0, -1.0 / 3.0, 0, 0, 0};
  tl_first_piola(Fs, -1.0 / 3.0, St, P);    // sigma = diag(1, 0, 0)
  EXPECT_NEAR(P[0], 1.0, 1e-15);
  EXPECT_NEAR(P[4], 0.0, 1e-15);
}

TEST(TotalLagrangian, VelocityGradientOfAffineMotion)
{
  // x = F(t) X: v = Fdot X = Fdot F^{-1} x, L = Fdot F^{-1}
  const double F[9] = {1.1, 0.2, 0.0, -0.1, 0.95, 0.0, 0.0, 0.0, 1.0};
  const double Fdot[9] = {0.3, -0.1, 0.0, 0.2, 0.05, 0.0, 0.0, 0.0, 0.0};
  double L[9], LF[9];
  tl_velocity_gradient(Fdot, F, L);
  tl_apply(L, F, 3, false, LF);
  for (int k = 0; k < 9; k++) EXPECT_NEAR(LF[k], Fdot[k], 1e-15);
}

// the hourglass force is zero for any affine motion (F X_ab = x_ab exactly)
// and equal and opposite on the two atoms; it pushes a pair apart that is
// closer than the atoms' F say
TEST(TotalLagrangian, HourglassZeroForAffineMap)
{
  const double F[9] = {1.2, 0.3, -0.1, -0.2, 0.9, 0.15, 0.05, 0.1, 1.1};
  const double X[3] = {0.7, -0.4, 0.3};
  double x[3];
  for (int i = 0; i < 3; i++) x[i] = F[3 * i] * X[0] + F[3 * i + 1] * X[1] + F[3 * i + 2] * X[2];
  double f[3];
  const double delta = tl_hourglass_force(F, F, X, x, 5.0, f);
  EXPECT_NEAR(delta, 0.0, 1e-15);
  for (double c : f) EXPECT_NEAR(c, 0.0, 1e-15);
  // b displaced towards a by 10 %: f_a points away from b (along -x_ab)
  const double xc[3] = {0.9 * x[0], 0.9 * x[1], 0.9 * x[2]};
  const double dc = tl_hourglass_force(F, F, X, xc, 5.0, f);
  EXPECT_GT(dc, 0.0);
  EXPECT_LT(f[0] * xc[0] + f[1] * xc[1] + f[2] * xc[2], 0.0);
  // and parallel to x_ab
  const double cross = f[0] * xc[1] - f[1] * xc[0];
  EXPECT_NEAR(cross, 0.0, 1e-14);
}

// sum_a f_a . v_a + sum_a V0_a P_a : Fdot_a = 0 for random pairs, states
// and velocities (TL.5, TL.6): the energy identity of the comment in
// total_lagrangian.h, to round-off
TEST(TotalLagrangian, EnergyIdentityOnRandomPairs)
{
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 12;
  std::vector<Vec> X(n), x(n), v(n);
  std::vector<double> V0(n);
  std::vector<std::array<double, 9>> P(n), L0(n), Fdot(n, std::array<double, 9>{});
  for (int a = 0; a < n; a++) {
    for (int k = 0; k < 3; k++) {
      X[a][k] = u(gen);
      x[a][k] = X[a][k] + 0.2 * u(gen);
      v[a][k] = u(gen);
    }
    V0[a] = 0.5 + 0.5 * std::fabs(u(gen));
    // L0 = M^{-1} is symmetric, as M (TL.1) is: the identity uses it
    for (int k = 0; k < 9; k++) P[a][k] = u(gen);
    for (int i = 0; i < 3; i++)
      for (int j = i; j < 3; j++) L0[a][3 * i + j] = L0[a][3 * j + i] = u(gen);
  }
  const Kernel kern(KernelType::CUBIC, 3);
  const double h = 0.8;
  std::vector<Vec> f(n, Vec{0, 0, 0});
  double power = 0.0;
  for (int a = 0; a < n; a++) {
    double Qa[9];
    tl_apply(P[a].data(), L0[a].data(), 3, false, Qa);
    for (int b = a + 1; b < n; b++) {
      double D[3], g[3];
      for (int k = 0; k < 3; k++) D[k] = X[a][k] - X[b][k];
      const double r = std::sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]);
      if (r >= kern.support() * h) continue;
      const double fw = kern.grad_over_r(r, h);
      for (int k = 0; k < 3; k++) g[k] = D[k] * fw;    // g_ab
      double Qb[9], fab[3], gb[3], dv[3], Lg[3];
      tl_apply(P[b].data(), L0[b].data(), 3, false, Qb);
      tl_pair_force(Qa, Qb, g, V0[a] * V0[b], fab);
      for (int k = 0; k < 3; k++) {
        f[a][k] += fab[k];
        f[b][k] -= fab[k];
        dv[k] = v[b][k] - v[a][k];
        gb[k] = -g[k];
      }
      // Fdot_a += V0_b (v_b - v_a) (x) L0_a g_ab, Fdot_b likewise (raw
      // outer products, then times L0 on the right: the same sum)
      double Ra[9] = {0}, Rb[9] = {0};
      tl_add_outer(dv, g, V0[b], Ra);
      for (int k = 0; k < 3; k++) Lg[k] = -dv[k];
      tl_add_outer(Lg, gb, V0[a], Rb);
      double Fa[9], Fb[9];
      tl_apply(Ra, L0[a].data(), 3, false, Fa);
      tl_apply(Rb, L0[b].data(), 3, false, Fb);
      for (int k = 0; k < 9; k++) {
        Fdot[a][k] += Fa[k];
        Fdot[b][k] += Fb[k];
      }
    }
  }
  double fv = 0.0, scale = 0.0, mom[3] = {0, 0, 0};
  for (int a = 0; a < n; a++) {
    const double pw = V0[a] * tl_power(P[a].data(), Fdot[a].data());
    power += pw;
    scale += std::fabs(pw);
    for (int k = 0; k < 3; k++) {
      fv += f[a][k] * v[a][k];
      mom[k] += f[a][k];
    }
  }
  ASSERT_GT(scale, 1e-3);    // pairs were found
  EXPECT_NEAR(fv + power, 0.0, 1e-13 * scale);
  for (double c : mom) EXPECT_NEAR(c, 0.0, 1e-13 * scale);
}

// the largest eigenvalue of symmetric 3x3 matrices: a diagonal one, one
// with a known spectrum (Q diag(3, -1, 0.5) Q^T, Q a rotation) and a 2-D block
TEST(TotalLagrangian, SymmetricMaxEigenvalue)
{
  const double D[6] = {0.2, 1.5, -0.3, 0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(tl_sym_max_eigenvalue(D), 1.5);
  const double c = std::cos(0.7), s = std::sin(0.7), c2 = std::cos(-1.1), s2 = std::sin(-1.1);
  // Q = Rz(0.7) Rx(-1.1)
  const double Q[9] = {c, -s * c2, s * s2, s, c * c2, -c * s2, 0.0, s2, c2};
  const double lam[3] = {3.0, -1.0, 0.5};
  double A[9] = {0};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++) A[3 * i + j] += Q[3 * i + k] * lam[k] * Q[3 * j + k];
  const double T[6] = {A[0], A[4], A[8], A[1], A[2], A[5]};
  EXPECT_NEAR(tl_sym_max_eigenvalue(T), 3.0, 1e-13);
  const double T2[6] = {2.0, 1.0, 0.0, 1.0, 0.0, 0.0};    // eigenvalues (3 +- sqrt 5)/2, 0
  EXPECT_NEAR(tl_sym_max_eigenvalue(T2), 0.5 * (3.0 + std::sqrt(5.0)), 1e-14);
}

// TL.9 from TL.7: in a mode F does not see (F = I) a particle displaced by
// u against neighbours displaced by -u feels -2 sum_b k_ab (u . X^) X^ with
// k_ab = G V0^2 W_ab Ebar / R^2; its largest m omega^2 over directions u is
// 2 G Ebar V0 lambda_max(T) (m = rho V0 = V0 at rho 1): the k of
// tl_hourglass_stiffness. Checked on a square lattice at h = 1.5 (unit
// spacing), with the force of tl_hourglass_force at a small u.
TEST(TotalLagrangian, HourglassStiffnessMatchesForce)
{
  const CubicSpline kern(2);
  const double h = 1.5, G = 10.0, ebar = 1.7, V0 = 1.0, eps = 1e-7;
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double T[6] = {0, 0, 0, 0, 0, 0};
  std::vector<Vec> nb;
  for (int i = -4; i <= 4; i++)
    for (int j = -4; j <= 4; j++) {
      const double R = std::hypot(i, j);
      if (R == 0.0 || R >= kern.support() * h) continue;
      nb.push_back({double(i), double(j), 0.0});
      tl_add_hourglass_tensor(nb.back().data(), R, kern.w(R, h), V0, T);
    }
  const double k = tl_hourglass_stiffness(T, h);
  EXPECT_NEAR(k, 0.334, 0.001);    // the value quoted in total_lagrangian.h
  // the stiffness matrix K (2x2) of particle a from the pair forces
  double K[2][2] = {{0, 0}, {0, 0}};
  for (int d = 0; d < 2; d++) {
    const double u[3] = {d == 0 ? eps : 0.0, d == 1 ? eps : 0.0, 0.0};
    for (const Vec &X : nb) {
      const double R = std::hypot(X[0], X[1]);
      // x_ab = X + u_b - u_a = X - 2u
      const double x[3] = {X[0] - 2 * u[0], X[1] - 2 * u[1], 0.0};
      double f[3];
      tl_hourglass_force(I, I, X.data(), x, G * V0 * V0 * kern.w(R, h) * ebar, f);
      for (int c = 0; c < 2; c++) K[c][d] -= f[c] / eps;
    }
  }
  const double tr = K[0][0] + K[1][1], det = K[0][0] * K[1][1] - K[0][1] * K[1][0];
  const double kmax = 0.5 * tr + std::sqrt(0.25 * tr * tr - det);
  // m omega^2 = kmax; omega_HG h / 2 = c_HG, c^2 = Ebar / rho: k G = c_HG^2 / c^2
  const double omega2 = kmax / V0;
  EXPECT_NEAR(omega2 * h * h / 4.0 / ebar, k * G, 1e-5 * k * G);
}
