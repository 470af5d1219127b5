/* MAGI-SPH physics unit (no LAMMPS dependency): see artificial_stress.h. */
#include "artificial_stress.h"

#include <algorithm>
#include <cmath>

namespace magi {

void eigen_sym3(const double a[6], double lambda[3], double q[3][3])
{
  double m[3][3] = {{a[0], a[3], a[4]}, {a[3], a[1], a[5]}, {a[4], a[5], a[2]}};
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};    // columns: eigenvectors
  const double scale = std::fabs(a[0]) + std::fabs(a[1]) + std::fabs(a[2]) + std::fabs(a[3]) +
      std::fabs(a[4]) + std::fabs(a[5]);
  for (int sweep = 0; sweep < 50 && scale > 0.0; sweep++) {
    const double off = std::fabs(m[0][1]) + std::fabs(m[0][2]) + std::fabs(m[1][2]);
    if (off <= 1e-18 * scale) break;
    for (int p = 0; p < 2; p++)
      for (int r = p + 1; r < 3; r++) {
        if (m[p][r] == 0.0) continue;
        // the rotation in the (p, r) plane that zeroes m[p][r]
        const double theta = (m[r][r] - m[p][p]) / (2.0 * m[p][r]);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), sn = t * c;
        for (int k = 0; k < 3; k++) {    // m <- m J
          const double mkp = m[k][p], mkr = m[k][r];
          m[k][p] = c * mkp - sn * mkr;
          m[k][r] = sn * mkp + c * mkr;
        }
        for (int k = 0; k < 3; k++) {    // m <- J^T m
          const double mpk = m[p][k], mrk = m[r][k];
          m[p][k] = c * mpk - sn * mrk;
          m[r][k] = sn * mpk + c * mrk;
        }
        for (int k = 0; k < 3; k++) {    // v <- v J
          const double vkp = v[k][p], vkr = v[k][r];
          v[k][p] = c * vkp - sn * vkr;
          v[k][r] = sn * vkp + c * vkr;
        }
      }
  }
  for (int k = 0; k < 3; k++) {
    lambda[k] = m[k][k];
    for (int d = 0; d < 3; d++) q[k][d] = v[d][k];
  }
}

bool artificial_stress(const double s[6], double p, double rho, double eps, double r[6])
{
  for (int k = 0; k < 6; k++) r[k] = 0.0;
  const double sig[6] = {s[0] - p, s[1] - p, s[2] - p, s[3], s[4], s[5]};
  // Gershgorin: every eigenvalue lies below max over rows of (diagonal +
  // sum of |off-diagonal|); none tensile, nothing to do
  const double g0 = sig[0] + std::fabs(sig[3]) + std::fabs(sig[4]);
  const double g1 = sig[1] + std::fabs(sig[3]) + std::fabs(sig[5]);
  const double g2 = sig[2] + std::fabs(sig[4]) + std::fabs(sig[5]);
  if (std::max(g0, std::max(g1, g2)) <= 0.0) return false;
  double lambda[3], q[3][3];
  eigen_sym3(sig, lambda, q);
  bool any = false;
  const double f = -eps / (rho * rho);
  for (int k = 0; k < 3; k++) {
    if (lambda[k] <= 0.0) continue;
    any = true;
    const double rk = f * lambda[k];
    const double *u = q[k];
    r[0] += rk * u[0] * u[0];
    r[1] += rk * u[1] * u[1];
    r[2] += rk * u[2] * u[2];
    r[3] += rk * u[0] * u[1];
    r[4] += rk * u[0] * u[2];
    r[5] += rk * u[1] * u[2];
  }
  return any;
}

}    // namespace magi
