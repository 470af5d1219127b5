/* MAGI-SPH physics unit (no LAMMPS dependency): mirror planes.

   An axis-aligned reflecting plane is realised by images: a particle within
   a kernel support of the plane sees the reflection of every neighbor that
   is near the plane too, and its own reflection (the report's "ghost"
   boundary). An image has the position and the normal velocity reflected
   and its stress reflected as M S M. Up to three planes (one per axis); a
   set of planes is a bitmask P, and the image in P is the reflection in
   every plane of P. */
#ifndef MAGI_PHYSICS_MIRROR_H
#define MAGI_PHYSICS_MIRROR_H

#include "physics/sph_pair.h"

#include <cmath>
#include <vector>

namespace magi {

// A reflecting plane: x[axis] = coord, material on the side 'side' (+1
// above, -1 below).
struct Plane {
  int axis;
  double coord;
  int side;
};

class MirrorPlanes {
 public:
  std::vector<Plane> planes;

  bool empty() const { return planes.empty(); }
  int size() const { return static_cast<int>(planes.size()); }

  // bitmask of the planes within reach of position x
  int mask(const double *x, double reach) const
  {
    int m = 0;
    for (size_t k = 0; k < planes.size(); k++)
      if (std::fabs(x[planes[k].axis] - planes[k].coord) < reach) m |= 1 << k;
    return m;
  }

  // the planes whose images move against material moving with velocity v
  // (a component of v normal to the plane)
  int moving(const double *v) const
  {
    int m = 0;
    for (size_t k = 0; k < planes.size(); k++)
      if (v[planes[k].axis] != 0.0) m |= 1 << k;
    return m;
  }

  // squared distance from xa to the image of xb in the planes of mask P
  double image_distsq(const double *xa, const double *xb, int P) const
  {
    double img[3] = {xb[0], xb[1], xb[2]};
    for (size_t k = 0; k < planes.size(); k++)
      if (P & (1 << k)) img[planes[k].axis] = 2.0 * planes[k].coord - img[planes[k].axis];
    const double dx = xa[0] - img[0], dy = xa[1] - img[1], dz = xa[2] - img[2];
    return dx * dx + dy * dy + dz * dz;
  }

  // a symmetric tensor (xx yy zz xy xz yz) reflected in the plane along
  // axis ax, M T M: the off-diagonal components with one index along ax
  // change sign
  static void reflect_offdiag(double *t, int ax)
  {
    const int c1 = ax == 2 ? 4 : 3, c2 = ax == 0 ? 4 : 5;
    t[c1] = -t[c1];
    t[c2] = -t[c2];
  }

  // the image of pair record q (physics/sph_pair.h) in the planes of P
  template <int STRENGTH> void reflect_record(const double *q, int P, double *out) const
  {
    for (int k = 0; k < rec::SIZE; k++) out[k] = q[k];
    for (size_t k = 0; k < planes.size(); k++) {
      if (!(P & (1 << k))) continue;
      const int ax = planes[k].axis;
      out[rec::X + ax] = 2.0 * planes[k].coord - out[rec::X + ax];
      out[rec::V + ax] = -out[rec::V + ax];
      if (STRENGTH) reflect_offdiag(out + rec::T, ax);
    }
  }

  // the artificial-stress record of an image: reflected as S is
  void reflect_astress(const double *q, int P, double *out) const
  {
    for (int k = 0; k < asr::SIZE; k++) out[k] = q[k];
    for (size_t k = 0; k < planes.size(); k++)
      if (P & (1 << k)) reflect_offdiag(out, planes[k].axis);
  }

  // add the contribution c to an image in the planes of P onto the real
  // particle's accumulator to (force and velocity gradient reflected back)
  template <int STRENGTH> void add_reflected(const double *c, int P, double *to) const
  {
    int sg[3] = {1, 1, 1};
    for (size_t k = 0; k < planes.size(); k++)
      if (P & (1 << k)) sg[planes[k].axis] = -sg[planes[k].axis];
    for (int a = 0; a < 3; a++) to[acc::F + a] += sg[a] * c[acc::F + a];
    to[acc::DRHO] += c[acc::DRHO];
    to[acc::DE] += c[acc::DE];
    if (STRENGTH)
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) to[acc::L + 3 * a + b] += sg[a] * sg[b] * c[acc::L + 3 * a + b];
  }
};

}    // namespace magi

#endif
