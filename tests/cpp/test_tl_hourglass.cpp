// The hourglass potential of the total-Lagrangian solid
// (physics/tl_hourglass.h) with the quadratic fit (physics/tl_quadratic.h).
#include "physics/kernel.h"
#include "physics/tl_hourglass.h"
#include "physics/tl_quadratic.h"

#include "jittered_lattice.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace magi;

namespace {

using Vec = std::array<double, 3>;

struct Cloud {
  int dim;
  double h = 1.5;
  std::vector<Vec> X;
  std::vector<std::array<int, 2>> pairs;
  std::vector<std::array<double, 3 * TLQ_NB>> C;    // the fit's rows per atom (reference only)
};

Cloud make_cloud(int dim, int n, unsigned seed)
{
  Cloud c;
  c.dim = dim;
  c.X = magi_test::jittered_lattice(dim, n, seed);
  const Kernel kern(KernelType::CUBIC, dim);
  const int na = static_cast<int>(c.X.size()), nb = tlq_size(dim);
  std::vector<std::array<double, TLQ_MSYM>> M(na);
  for (auto &m : M) m.fill(0.0);
  for (int a = 0; a < na; a++)
    for (int b = a + 1; b < na; b++) {
      double D[3], P[TLQ_NB], Pr[TLQ_NB];
      for (int k = 0; k < 3; k++) D[k] = c.X[b][k] - c.X[a][k];
      const double r = std::sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]);
      if (r >= kern.support() * c.h) continue;
      c.pairs.push_back({a, b});
      tlq_basis(D, dim, P);
      tlq_reverse(P, dim, nb, Pr);
      tlq_add_moment(P, nb, kern.w(r, c.h), M[a].data());
      tlq_add_moment(Pr, nb, kern.w(r, c.h), M[b].data());
    }
  c.C.resize(na);
  for (int a = 0; a < na; a++) EXPECT_TRUE(tlq_fit_rows(M[a].data(), nb, dim, c.C[a].data()));
  return c;
}

// F of every atom at positions x (TLQ.1, unit volumes)
std::vector<std::array<double, 9>> gradients(const Cloud &c, const std::vector<Vec> &x)
{
  const Kernel kern(KernelType::CUBIC, c.dim);
  const int na = static_cast<int>(x.size()), nb = tlq_size(c.dim);
  std::vector<std::array<double, 3 * TLQ_NB>> A(na);
  for (auto &a : A) a.fill(0.0);
  for (const auto &p : c.pairs) {
    const int a = p[0], b = p[1];
    double D[3], d[3], P[TLQ_NB], Pr[TLQ_NB];
    for (int k = 0; k < 3; k++) D[k] = c.X[b][k] - c.X[a][k], d[k] = x[b][k] - x[a][k];
    const double r = std::sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]), w = kern.w(r, c.h);
    tlq_basis(D, c.dim, P);
    tlq_reverse(P, c.dim, nb, Pr);
    tlq_add_outer(d, P, nb, w, A[a].data());
    tlq_add_outer(d, Pr, nb, -w, A[b].data());
  }
  std::vector<std::array<double, 9>> F(na);
  for (int a = 0; a < na; a++) tlq_apply(A[a].data(), c.C[a].data(), nb, c.dim, true, F[a].data());
  return F;
}

double kappa(const Cloud &c, const double *D)
{
  const Kernel kern(KernelType::CUBIC, c.dim);
  const double r = std::sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]);
  return 7.0 * kern.w(r, c.h) / (r * r);    // G Ebar V V = 7
}

double potential(const Cloud &c, const std::vector<Vec> &x)
{
  const auto F = gradients(c, x);
  double U = 0.0;
  for (const auto &p : c.pairs) {
    double D[3], d[3], eps[3];
    for (int k = 0; k < 3; k++) D[k] = c.X[p[1]][k] - c.X[p[0]][k], d[k] = x[p[1]][k] - x[p[0]][k];
    tlh_error(F[p[0]].data(), F[p[1]].data(), D, d, eps);
    U += 0.5 * kappa(c, D) * (eps[0] * eps[0] + eps[1] * eps[1] + eps[2] * eps[2]);
  }
  return U;
}

// TLH.2 and T through TLQ.2
std::vector<Vec> forces(const Cloud &c, const std::vector<Vec> &x)
{
  const Kernel kern(KernelType::CUBIC, c.dim);
  const auto F = gradients(c, x);
  const int na = static_cast<int>(x.size()), nb = tlq_size(c.dim);
  std::vector<Vec> f(na, Vec{0.0, 0.0, 0.0});
  std::vector<std::array<double, 9>> T(na);
  for (auto &t : T) t.fill(0.0);
  for (const auto &p : c.pairs) {
    double D[3], d[3], eps[3];
    for (int k = 0; k < 3; k++) D[k] = c.X[p[1]][k] - c.X[p[0]][k], d[k] = x[p[1]][k] - x[p[0]][k];
    tlh_error(F[p[0]].data(), F[p[1]].data(), D, d, eps);
    const double kap = kappa(c, D);
    for (int k = 0; k < 3; k++) f[p[0]][k] += kap * eps[k], f[p[1]][k] -= kap * eps[k];
    tlh_add_tensor(eps, D, -0.5 * kap, T[p[0]].data());
    tlh_add_tensor(eps, D, -0.5 * kap, T[p[1]].data());
  }
  std::vector<std::array<double, 3 * TLQ_NB>> R(na);
  for (int a = 0; a < na; a++) tlq_response(T[a].data(), c.C[a].data(), nb, c.dim, R[a].data());
  for (const auto &p : c.pairs) {
    double D[3], P[TLQ_NB], Pr[TLQ_NB], fp[3];
    for (int k = 0; k < 3; k++) D[k] = c.X[p[1]][k] - c.X[p[0]][k];
    const double r = std::sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]);
    tlq_basis(D, c.dim, P);
    tlq_reverse(P, c.dim, nb, Pr);
    tlq_pair_force(R[p[0]].data(), R[p[1]].data(), P, Pr, nb, kern.w(r, c.h), fp);
    for (int k = 0; k < 3; k++) f[p[0]][k] += fp[k], f[p[1]][k] -= fp[k];
  }
  return f;
}

}    // namespace

// the forces are -dU_HG/dx (central differences), the decomposition into
// the direct pair terms and T through the fit included
TEST(TLHourglass, ForcesAreThePotentialsGradient)
{
  for (int dim : {2, 3}) {
    const Cloud c = make_cloud(dim, dim == 2 ? 6 : 4, 13);
    std::mt19937 gen(21);
    std::uniform_real_distribution<double> u(-0.08, 0.08);
    std::vector<Vec> x = c.X;
    for (auto &xi : x)
      for (int k = 0; k < dim; k++) xi[k] += u(gen);
    const auto f = forces(c, x);
    double worst = 0.0, scale = 0.0;
    const double step = 1e-6;
    for (size_t a = 0; a < x.size(); a++)
      for (int k = 0; k < dim; k++) {
        auto xp = x, xm = x;
        xp[a][k] += step;
        xm[a][k] -= step;
        const double fd = -(potential(c, xp) - potential(c, xm)) / (2.0 * step);
        worst = std::max(worst, std::fabs(fd - f[a][k]));
        scale = std::max(scale, std::fabs(f[a][k]));
      }
    EXPECT_GT(scale, 1e-4) << dim;
    EXPECT_LT(worst, 1e-7 * scale) << dim;
  }
}

// eps vanishes for a quadratic motion (the fit's F exact): no hourglass
// energy in a smoothly bent body; a zig-zag costs energy
TEST(TLHourglass, NoEnergyInAQuadraticMotion)
{
  const Cloud c = make_cloud(2, 6, 5);
  std::vector<Vec> x = c.X, z = c.X;
  for (size_t a = 0; a < x.size(); a++) {
    const double X = c.X[a][0], Y = c.X[a][1];
    x[a][0] = X + 0.01 * X * Y - 0.02 * Y * Y;
    x[a][1] = Y - 0.015 * X * X + 0.005 * X;
    z[a][1] += (a % 2 ? 0.01 : -0.01);
  }
  EXPECT_LT(potential(c, x), 1e-26);
  EXPECT_GT(potential(c, z), 1e-6);
}
