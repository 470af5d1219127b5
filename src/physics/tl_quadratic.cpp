/* MAGI-SPH physics unit: the quadratic fit of the total-Lagrangian solid
   (tl_quadratic.h). */
#include "tl_quadratic.h"

#include <cmath>

namespace magi {

bool tlq_fit_rows(const double *M, int nb, int dim, double *C)
{
  // unpack, then L L^T = M; a pivot below 1e-12 of its diagonal entry is
  // round-off of a singular M (the test is independent of the units)
  double A[TLQ_NB][TLQ_NB];
  int c = 0;
  for (int i = 0; i < nb; i++)
    for (int j = i; j < nb; j++) A[i][j] = A[j][i] = M[c++];
  double L[TLQ_NB][TLQ_NB] = {};
  for (int j = 0; j < nb; j++) {
    double d = A[j][j];
    for (int k = 0; k < j; k++) d -= L[j][k] * L[j][k];
    if (!(d > 1e-12 * A[j][j]) || !(A[j][j] > 0.0)) return false;
    L[j][j] = std::sqrt(d);
    for (int i = j + 1; i < nb; i++) {
      double s = A[i][j];
      for (int k = 0; k < j; k++) s -= L[i][k] * L[j][k];
      L[i][j] = s / L[j][j];
    }
  }
  // row r of M^{-1} = M^{-1} e_r (M symmetric): L y = e_r, L^T z = y
  for (int r = 0; r < dim; r++) {
    double y[TLQ_NB], z[TLQ_NB];
    for (int i = 0; i < nb; i++) {
      double s = i == r ? 1.0 : 0.0;
      for (int k = 0; k < i; k++) s -= L[i][k] * y[k];
      y[i] = s / L[i][i];
    }
    for (int i = nb - 1; i >= 0; i--) {
      double s = y[i];
      for (int k = i + 1; k < nb; k++) s -= L[k][i] * z[k];
      z[i] = s / L[i][i];
    }
    for (int k = 0; k < nb; k++) C[r * nb + k] = z[k];
  }
  return true;
}

void tlq_apply(const double *A, const double *C, int nb, int dim, bool identity, double *F)
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0.0;
      if (j < dim && i < dim)
        for (int k = 0; k < nb; k++) s += A[i * nb + k] * C[j * nb + k];
      F[3 * i + j] = s;
    }
  if (identity)
    for (int i = dim; i < 3; i++) F[4 * i] = 1.0;
}

void tlq_response(const double *P, const double *C, int nb, int dim, double *R)
{
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < nb; k++) {
      double s = 0.0;
      for (int j = 0; j < dim; j++) s += P[3 * i + j] * C[j * nb + k];
      R[i * nb + k] = s;
    }
}

}    // namespace magi
