/* MAGI-SPH physics unit (no LAMMPS dependency): the images of the
   total-Lagrangian solid (physics/total_lagrangian.h) in mirror planes.

   An image in the planes of a set P (physics/mirror.h) has the reference
   position X' = S X, S the product of the planes' reflections, and a
   current position that is an affine function of the real one, x' = J x +
   c(X), applied plane by plane (the planes are orthogonal and the maps
   commute):
     slip plane:   x' = S x,          u' = S u,   J = S
     clamp plane:  x' = S X + X - x,  u' = -u,    J = -I
   A slip plane is the free-slip wall of the updated form; a clamp plane
   holds the displacement at zero on it with the field continued oddly, so
   that a displacement that grows linearly from the wall is continued as
   the same linear function and the corrected gradient next to the wall
   stays exact for it (a block of particles held at rest would cut it off
   at the wall: an error of the first order in h at the root of a clamped
   beam, docs/validation.md "Clamped beam: the clamp").

   The velocities map as the displacements (v' = J v; the planes do not
   move). The deformation gradient of an image, F' = dx'/dX', is S F S
   (slip) or I + S - F S (clamp). An image's gradient sums enter only its
   owner's F (the one-sided view): with the energy U = sum_a V_a W(F_a) of
   the real atoms and x' a function of x, what the pair terms give an image
   reaches its real particle as J^T f = J f (J symmetric). */
#ifndef MAGI_PHYSICS_TL_IMAGE_H
#define MAGI_PHYSICS_TL_IMAGE_H

#include "physics/mirror.h"

namespace magi {

// the image of (X, x) in the planes of P: X' and x' in place
inline void tl_image_point(const MirrorPlanes &mp, int P, double *X, double *x)
{
  for (int k = 0; k < mp.size(); k++) {
    if (!(P & (1 << k))) continue;
    const Plane &pl = mp.planes[k];
    if (pl.clamp) {
      double Xr[3] = {X[0], X[1], X[2]};
      pl.reflect_point(Xr);
      for (int a = 0; a < 3; a++) {
        x[a] = Xr[a] + X[a] - x[a];
        X[a] = Xr[a];
      }
    } else {
      pl.reflect_point(X);
      pl.reflect_point(x);
    }
  }
}

// a velocity, or a force sent back to the real particle: J v (J = J^T)
inline void tl_image_vector(const MirrorPlanes &mp, int P, double *v)
{
  for (int k = 0; k < mp.size(); k++) {
    if (!(P & (1 << k))) continue;
    const Plane &pl = mp.planes[k];
    if (pl.clamp) {
      for (int a = 0; a < 3; a++) v[a] = -v[a];
    } else {
      pl.reflect_vector(v);
    }
  }
}

// the image's deformation gradient (3 x 3, row major) in place
inline void tl_image_gradient(const MirrorPlanes &mp, int P, double *F)
{
  for (int k = 0; k < mp.size(); k++) {
    if (!(P & (1 << k))) continue;
    const Plane &pl = mp.planes[k];
    if (pl.clamp) {
      // I + S - F S, F S = F - 2 (F n) n^T, S = I - 2 n n^T
      double Fn[3];
      for (int a = 0; a < 3; a++) Fn[a] = F[3 * a] * pl.n[0] + F[3 * a + 1] * pl.n[1] + F[3 * a + 2] * pl.n[2];
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
          const double id = a == b ? 1.0 : 0.0;
          const double s = id - 2.0 * pl.n[a] * pl.n[b];
          F[3 * a + b] = id + s - (F[3 * a + b] - 2.0 * Fn[a] * pl.n[b]);
        }
    } else {
      pl.reflect_tensor(F);
    }
  }
}

// the adjoint of tl_image_gradient's map on a change of F: A in place by
// A' with A' : dF = A : dF' for every dF (slip: S A S; clamp: -A S), so
// that a term of an image's F reaches its real atom's F
inline void tl_image_gradient_adjoint(const MirrorPlanes &mp, int P, double *A)
{
  for (int k = 0; k < mp.size(); k++) {
    if (!(P & (1 << k))) continue;
    const Plane &pl = mp.planes[k];
    if (pl.clamp) {
      // -A S = -(A - 2 (A n) n^T)
      double An[3];
      for (int a = 0; a < 3; a++) An[a] = A[3 * a] * pl.n[0] + A[3 * a + 1] * pl.n[1] + A[3 * a + 2] * pl.n[2];
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) A[3 * a + b] = -(A[3 * a + b] - 2.0 * An[a] * pl.n[b]);
    } else {
      pl.reflect_tensor(A);
    }
  }
}

}    // namespace magi

#endif
