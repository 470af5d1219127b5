// The quadratic fit of the total-Lagrangian solid (physics/tl_quadratic.h).
#include "physics/kernel.h"
#include "physics/tl_quadratic.h"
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

// x = c + A X + (1/2) H_i : X X, H_i symmetric per component i
struct Quadratic {
  double A[9], H[3][9];
  Vec c;
  Vec at(const Vec &X, int dim) const
  {
    Vec x;
    for (int i = 0; i < 3; i++) {
      double s = c[i];
      for (int j = 0; j < dim; j++) s += A[3 * i + j] * X[j];
      for (int j = 0; j < dim; j++)
        for (int k = 0; k < dim; k++) s += 0.5 * H[i][3 * j + k] * X[j] * X[k];
      x[i] = i < dim ? s : X[i];
    }
    return x;
  }
  // the exact gradient at X (dim x dim block)
  double grad(const Vec &X, int i, int j, int dim) const
  {
    double s = A[3 * i + j];
    for (int k = 0; k < dim; k++) s += H[i][3 * j + k] * X[k];
    return s;
  }
};

Quadratic random_quadratic(unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  Quadratic q;
  for (double &a : q.A) a = u(gen);
  for (int i = 0; i < 3; i++) q.A[4 * i] += 1.0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = j; k < 3; k++) q.H[i][3 * j + k] = q.H[i][3 * k + j] = u(gen);
  q.c = {u(gen), u(gen), u(gen)};
  return q;
}

// the fit's sums of particle a and its rows C; false where M is singular
bool fit(const Kernel &kern, double h, const std::vector<Vec> &X, const std::vector<Vec> &x, int a, int dim,
         double *C, double *A)
{
  const int nb = tlq_size(dim);
  double M[TLQ_MSYM] = {};
  for (int k = 0; k < 3 * nb; k++) A[k] = 0.0;
  for (size_t b = 0; b < X.size(); b++) {
    if (static_cast<int>(b) == a) continue;
    double D[3], d[3], P[TLQ_NB];
    for (int k = 0; k < 3; k++) D[k] = X[b][k] - X[a][k], d[k] = x[b][k] - x[a][k];
    const double r = std::sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]);
    if (r >= kern.support() * h) continue;
    tlq_basis(D, dim, P);
    const double w = kern.w(r, h);
    tlq_add_moment(P, nb, w, M);
    tlq_add_outer(d, P, nb, w, A);
  }
  return tlq_fit_rows(M, nb, dim, C);
}

}    // namespace

// TLQ.1 is exact for a quadratic motion at every particle, the corner of the
// disordered cloud included; the corrected gradient of TL.2 is not there
TEST(TLQuadratic, GradientOfAQuadraticFieldIsExactAtFreeSurfaces)
{
  for (int dim : {2, 3}) {
    const Kernel kern(KernelType::CUBIC, dim);
    const auto X = jittered_lattice(dim, dim == 2 ? 7 : 5, 11);
    const Quadratic q = random_quadratic(5);
    std::vector<Vec> x;
    for (const auto &Xa : X) x.push_back(q.at(Xa, dim));
    const int nb = tlq_size(dim);
    double worst = 0.0, worst_linear_corner = 0.0;
    for (int a = 0; a < static_cast<int>(X.size()); a++) {
      double C[3 * TLQ_NB], A[3 * TLQ_NB], F[9];
      ASSERT_TRUE(fit(kern, 1.5, X, x, a, dim, C, A)) << "dim " << dim << " atom " << a;
      tlq_apply(A, C, nb, dim, true, F);
      for (int i = 0; i < dim; i++)
        for (int j = 0; j < dim; j++) worst = std::max(worst, std::fabs(F[3 * i + j] - q.grad(X[a], i, j, dim)));
      if (dim == 2) EXPECT_EQ(F[8], 1.0);
    }
    EXPECT_LT(worst, 1e-10) << "dim " << dim;
    // the corrected gradient at the corner: first order only
    double M[9] = {}, Al[9] = {}, L0[9], Fl[9];
    for (size_t b = 1; b < X.size(); b++) {
      double D[3], d[3], g[3];
      for (int k = 0; k < 3; k++) D[k] = X[b][k] - X[0][k], d[k] = x[b][k] - x[0][k];
      const double r = std::sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]);
      if (r >= 3.0) continue;
      const double fw = kern.grad_over_r(r, 1.5);
      for (int k = 0; k < 3; k++) g[k] = -D[k] * fw;
      tl_add_outer(D, g, 1.0, M);
      tl_add_outer(d, g, 1.0, Al);
    }
    ASSERT_TRUE(tl_correction(M, dim, L0));
    tl_apply(Al, L0, dim, true, Fl);
    for (int i = 0; i < dim; i++)
      for (int j = 0; j < dim; j++)
        worst_linear_corner = std::max(worst_linear_corner, std::fabs(Fl[3 * i + j] - q.grad(X[0], i, j, dim)));
    EXPECT_GT(worst_linear_corner, 1e-2) << "dim " << dim;
  }
}

// TLQ.2 with TLQ.1: sum_a f_a . v_a = -sum_a V_a P_a : Fdot_a for any P per
// atom and any velocities
TEST(TLQuadratic, ForcesAreTheFitEnergysDerivative)
{
  for (int dim : {2, 3}) {
    const Kernel kern(KernelType::CUBIC, dim);
    const double h = 1.5;
    const auto X = jittered_lattice(dim, dim == 2 ? 6 : 4, 3);
    const int n = static_cast<int>(X.size()), nb = tlq_size(dim);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Vec> v(n);
    for (auto &vi : v) vi = {u(gen), u(gen), dim == 3 ? u(gen) : 0.0};
    std::vector<std::array<double, 9>> P(n);
    for (auto &p : P)
      for (int k = 0; k < 9; k++) p[k] = (k % 3 < dim && k / 3 < dim) ? u(gen) : 0.0;
    const double vol = 1.0;
    // per atom: C, Fdot (from v), R = P C
    std::vector<std::array<double, 3 * TLQ_NB>> C(n), R(n);
    double power = 0.0;
    for (int a = 0; a < n; a++) {
      double A[3 * TLQ_NB], Fdot[9];
      ASSERT_TRUE(fit(kern, h, X, v, a, dim, C[a].data(), A));
      tlq_apply(A, C[a].data(), nb, dim, false, Fdot);
      power += vol * tl_power(P[a].data(), Fdot);
      tlq_response(P[a].data(), C[a].data(), nb, dim, R[a].data());
    }
    double fv = 0.0;
    for (int a = 0; a < n; a++)
      for (int b = a + 1; b < n; b++) {
        double D[3], Pab[TLQ_NB], Pba[TLQ_NB], f[3];
        for (int k = 0; k < 3; k++) D[k] = X[b][k] - X[a][k];
        const double r = std::sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]);
        if (r >= kern.support() * h) continue;
        tlq_basis(D, dim, Pab);
        tlq_reverse(Pab, dim, nb, Pba);
        tlq_pair_force(R[a].data(), R[b].data(), Pab, Pba, nb, vol * vol * kern.w(r, h), f);
        for (int k = 0; k < 3; k++) fv += f[k] * (v[a][k] - v[b][k]);    // f_b = -f_a
      }
    EXPECT_NEAR(fv, -power, 1e-12 * std::fabs(power)) << "dim " << dim;
    EXPECT_GT(std::fabs(power), 1e-3);
  }
}

// neighbours on a line do not span the quadratic fields: the fit refuses
TEST(TLQuadratic, SingularMomentsAreRefused)
{
  const Kernel kern(KernelType::CUBIC, 2);
  std::vector<Vec> X, x;
  for (int i = 0; i < 6; i++) X.push_back({double(i), 0.0, 0.0});
  x = X;
  double C[3 * TLQ_NB], A[3 * TLQ_NB];
  EXPECT_FALSE(fit(kern, 1.5, X, x, 2, 2, C, A));
  // two rows span x, y, x^2, xy but not y^2
  for (int i = 0; i < 6; i++) X.push_back({double(i), 1.0, 0.0});
  x = X;
  EXPECT_FALSE(fit(kern, 1.5, X, x, 2, 2, C, A));
  for (int i = 0; i < 6; i++) X.push_back({double(i), 2.0, 0.0});
  x = X;
  EXPECT_TRUE(fit(kern, 1.5, X, x, 8, 2, C, A));
}
