/* MAGI-SPH physics unit: the total-Lagrangian SPH solid (total_lagrangian.h). */
#include "total_lagrangian.h"

#include "corrected_gradient.h"

#include <algorithm>
#include <cmath>

namespace magi {

bool tl_correction(const double *M, int dim, double *L0)
{
  return leading_block_inverse(M, dim, L0);
}

void tl_apply(const double *A, const double *L0, int dim, bool identity, double *F)
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0.0;
      for (int k = 0; k < 3; k++) s += A[3 * i + k] * L0[3 * k + j];
      F[3 * i + j] = s;
    }
  // the dimensions the run does not have: no deformation there
  for (int i = dim; i < 3; i++) {
    for (int j = 0; j < 3; j++) F[3 * i + j] = F[3 * j + i] = 0.0;
    if (identity) F[4 * i] = 1.0;
  }
}

double tl_inverse(const double *F, double *Finv)
{
  const double c00 = F[4] * F[8] - F[5] * F[7], c01 = F[5] * F[6] - F[3] * F[8], c02 = F[3] * F[7] - F[4] * F[6];
  const double det = F[0] * c00 + F[1] * c01 + F[2] * c02;
  if (det == 0.0) return 0.0;
  const double id = 1.0 / det;
  Finv[0] = c00 * id;
  Finv[1] = (F[2] * F[7] - F[1] * F[8]) * id;
  Finv[2] = (F[1] * F[5] - F[2] * F[4]) * id;
  Finv[3] = c01 * id;
  Finv[4] = (F[0] * F[8] - F[2] * F[6]) * id;
  Finv[5] = (F[2] * F[3] - F[0] * F[5]) * id;
  Finv[6] = c02 * id;
  Finv[7] = (F[1] * F[6] - F[0] * F[7]) * id;
  Finv[8] = (F[0] * F[4] - F[1] * F[3]) * id;
  return det;
}

double tl_first_piola(const double *F, double p, const double *S, double *P)
{
  double Finv[9];
  const double J = tl_inverse(F, Finv);
  const double sig[9] = {S[0] - p, S[3], S[4], S[3], S[1] - p, S[5], S[4], S[5], S[2] - p};
  // P_ij = J sigma_ik (F^{-T})_kj = J sigma_ik Finv_jk
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0.0;
      for (int k = 0; k < 3; k++) s += sig[3 * i + k] * Finv[3 * j + k];
      P[3 * i + j] = J * s;
    }
  return J;
}

void tl_velocity_gradient(const double *Fdot, const double *F, double *L)
{
  double Finv[9];
  tl_inverse(F, Finv);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0.0;
      for (int k = 0; k < 3; k++) s += Fdot[3 * i + k] * Finv[3 * k + j];
      L[3 * i + j] = s;
    }
}

double tl_hourglass_force(const double *Fa, const double *Fb, const double *X, const double *x, double coef,
                          double *f)
{
  const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
  const double R2 = X[0] * X[0] + X[1] * X[1] + X[2] * X[2];
  f[0] = f[1] = f[2] = 0.0;
  if (!(r2 > 0.0) || !(R2 > 0.0)) return 0.0;
  const double r = std::sqrt(r2);
  // delta_a + delta_b: the errors of both predictions along x_ab; F_b
  // predicts x_ba = -x_ab from X_ba = -X_ab, the same projection
  double delta = 0.0;
  for (int i = 0; i < 3; i++) {
    const double ea = Fa[3 * i] * X[0] + Fa[3 * i + 1] * X[1] + Fa[3 * i + 2] * X[2] - x[i];
    const double eb = Fb[3 * i] * X[0] + Fb[3 * i + 1] * X[1] + Fb[3 * i + 2] * X[2] - x[i];
    delta += (ea + eb) * x[i];
  }
  delta /= r;
  // delta > 0: the pair is closer than the smooth field says: push apart
  const double mag = -0.5 * coef * delta / R2;
  for (int i = 0; i < 3; i++) f[i] = mag * x[i] / r;
  return delta;
}

double tl_sym_max_eigenvalue(const double *T)
{
  // the trigonometric solution of the characteristic cubic (Smith 1961):
  // eigenvalues q + 2 sqrt(p/6) cos(phi + 2 pi k/3) of A = q I + B
  const double off = T[3] * T[3] + T[4] * T[4] + T[5] * T[5];
  if (off == 0.0) return std::max(T[0], std::max(T[1], T[2]));
  const double q = (T[0] + T[1] + T[2]) / 3.0;
  const double a = T[0] - q, b = T[1] - q, c = T[2] - q;
  const double p2 = a * a + b * b + c * c + 2.0 * off;
  const double p = std::sqrt(p2 / 6.0);
  // det(B) / (2 p^3), B = (A - q I) / p
  const double det = a * (b * c - T[5] * T[5]) - T[3] * (T[3] * c - T[5] * T[4]) + T[4] * (T[3] * T[5] - b * T[4]);
  const double r = std::max(-1.0, std::min(1.0, det / (2.0 * p * p * p)));
  return q + 2.0 * p * std::cos(std::acos(r) / 3.0);
}

}    // namespace magi
