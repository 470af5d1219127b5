/* MAGI-SPH physics unit (no LAMMPS dependency): the corrected (normalised)
   velocity gradient of Randles & Libersky (1996) and Bonet & Lok (1999).

   The SPH velocity gradient L_a = sum_b V_b (v_b - v_a) (x) grad_a W_ab
   (report eq. 36) is exact for a linear field v = A x only where
   M_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab is the identity: in the bulk
   of a regular lattice, not at a free surface, where half the neighbours
   are missing, nor in a disordered set. L_a M_a^{-1} is exact for every
   linear field wherever M_a can be inverted (first-order consistency).
   The corrected forces (pair_style magi gradient corrected/forces) use
   the corrected kernel gradient g~_ab = M_a^{-1} grad_a W_ab in every
   pair term (physics/sph_pair.h): symmetric_inverse() gives M_a^{-1}. */
#ifndef MAGI_PHYSICS_CORRECTED_GRADIENT_H
#define MAGI_PHYSICS_CORRECTED_GRADIENT_H

#include <cmath>

namespace magi {

// inv = M^{-1} for a 3x3 row-major M in dim (1, 2 or 3) dimensions: only
// the leading dim x dim block is inverted (a 2-D run has no z gradient;
// M's z row and column are zero), the rest of inv is zero. Returns false,
// with inv = 0, where M is too close to singular to invert (|det| below
// 1e-6 of the product of its diagonal: neighbours on one line or none).
inline bool leading_block_inverse(const double *M, int dim, double *inv)
{
  for (int k = 0; k < 9; k++) inv[k] = 0.0;
  if (dim == 1) {
    if (!(std::fabs(M[0]) > 0.0)) return false;
    inv[0] = 1.0 / M[0];
    return true;
  }
  if (dim == 2) {
    const double det = M[0] * M[4] - M[1] * M[3];
    if (!(std::fabs(det) > 1e-6 * std::fabs(M[0] * M[4]))) return false;
    inv[0] = M[4] / det;
    inv[1] = -M[1] / det;
    inv[3] = -M[3] / det;
    inv[4] = M[0] / det;
    return true;
  }
  const double c00 = M[4] * M[8] - M[5] * M[7], c01 = M[5] * M[6] - M[3] * M[8], c02 = M[3] * M[7] - M[4] * M[6];
  const double det = M[0] * c00 + M[1] * c01 + M[2] * c02;
  if (!(std::fabs(det) > 1e-6 * std::fabs(M[0] * M[4] * M[8]))) return false;
  const double id = 1.0 / det;
  inv[0] = c00 * id;
  inv[1] = (M[2] * M[7] - M[1] * M[8]) * id;
  inv[2] = (M[1] * M[5] - M[2] * M[4]) * id;
  inv[3] = c01 * id;
  inv[4] = (M[0] * M[8] - M[2] * M[6]) * id;
  inv[5] = (M[2] * M[3] - M[0] * M[5]) * id;
  inv[6] = c02 * id;
  inv[7] = (M[1] * M[6] - M[0] * M[7]) * id;
  inv[8] = (M[0] * M[4] - M[1] * M[3]) * id;
  return true;
}

// out = L M^{-1} for 3x3 row-major L and M in dim dimensions (M's leading
// block, leading_block_inverse). Returns false, with out = L, where M is
// too close to singular to invert.
inline bool corrected_gradient(const double *L, const double *M, int dim, double *out)
{
  double inv[9];
  if (!leading_block_inverse(M, dim, inv)) {
    for (int k = 0; k < 9; k++) out[k] = L[k];
    return false;
  }
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      double sum = 0.0;
      for (int c = 0; c < 3; c++) sum += L[3 * a + c] * inv[3 * c + b];
      out[3 * a + b] = sum;
    }
  return true;
}

// inv = M^{-1} for a symmetric M, both as xx yy zz xy xz yz, in dim
// dimensions (the leading dim x dim block; the unused diagonal of inv is 1,
// its unused off-diagonal 0). Returns false, with inv = I, where M is too
// close to singular (the test of corrected_gradient()): that atom keeps
// the plain kernel gradient.
inline bool symmetric_inverse(const double *m, int dim, double *inv)
{
  inv[0] = inv[1] = inv[2] = 1.0;
  inv[3] = inv[4] = inv[5] = 0.0;
  if (dim == 1) {
    if (!(std::fabs(m[0]) > 0.0)) return false;
    inv[0] = 1.0 / m[0];
    return true;
  }
  if (dim == 2) {
    const double det = m[0] * m[1] - m[3] * m[3];
    if (!(std::fabs(det) > 1e-6 * std::fabs(m[0] * m[1]))) return false;
    inv[0] = m[1] / det;
    inv[1] = m[0] / det;
    inv[3] = -m[3] / det;
    return true;
  }
  const double c00 = m[1] * m[2] - m[5] * m[5], c01 = m[5] * m[4] - m[3] * m[2], c02 = m[3] * m[5] - m[1] * m[4];
  const double det = m[0] * c00 + m[3] * c01 + m[4] * c02;
  if (!(std::fabs(det) > 1e-6 * std::fabs(m[0] * m[1] * m[2]))) return false;
  const double id = 1.0 / det;
  inv[0] = c00 * id;
  inv[1] = (m[0] * m[2] - m[4] * m[4]) * id;
  inv[2] = (m[0] * m[1] - m[3] * m[3]) * id;
  inv[3] = c01 * id;
  inv[4] = c02 * id;
  inv[5] = (m[4] * m[3] - m[0] * m[5]) * id;
  return true;
}

}    // namespace magi

#endif
