/* MAGI-SPH physics unit (no LAMMPS dependency): mirror planes.

   A reflecting plane is realised by images: a particle within a kernel
   support of the plane sees the reflection of every neighbor that is near
   the plane too, and its own reflection (the report's "ghost" boundary).
   The plane is n.x = d(t), d(t) = d0 + w t, with the material on the side
   n points to; R = I - 2 n n^T is the reflection. An image has
       x' = x - 2 (n.x - d) n,  v' = v - 2 (n.v - w) n,  S' = R S R,
   and what the pair term gives the image goes back to the real particle
   reflected: the force as R f, the velocity gradient as R L R. Up to three
   mutually orthogonal planes (their reflections commute); a set of planes
   is a bitmask P, and the image in P is the reflection in every plane of
   P. An axis-aligned plane (n = +-e_axis) takes exact sign changes instead
   of the products with n. A clamp plane (formulation total only,
   physics/tl_image.h) images the displacement oddly instead: u' = -u. */
#ifndef MAGI_PHYSICS_MIRROR_H
#define MAGI_PHYSICS_MIRROR_H

#include "physics/sph_pair.h"

#include <cmath>
#include <vector>

namespace magi {

// A reflecting plane n.x = d, material on the side n points to, moving
// along n at w. Axis-aligned (axis 0..2): n = side e_axis, the plane is
// x[axis] = coord (d = side coord). Any orientation: axis = -1.
struct Plane {
  int axis = -1;
  int side = 0;
  double coord = 0.0;
  double n[3] = {0.0, 0.0, 0.0};
  double d = 0.0;
  double w = 0.0;
  // a clamp: the images carry the negated displacement (physics/tl_image.h);
  // set by fix magi/mirror from its arguments, not kept in restart files
  bool clamp = false;

  static Plane axis_aligned(int axis, int side, double coord, double w = 0.0)
  {
    Plane pl;
    pl.axis = axis;
    pl.side = side;
    pl.n[axis] = side;
    pl.w = w;
    pl.place(side * coord);
    return pl;
  }
  // through point p with normal nn (normalised here; an axis-aligned nn
  // gives the axis-aligned plane)
  static Plane through(const double *p, const double *nn, double w = 0.0)
  {
    for (int a = 0; a < 3; a++)
      if (nn[a] != 0.0 && nn[(a + 1) % 3] == 0.0 && nn[(a + 2) % 3] == 0.0)
        return axis_aligned(a, nn[a] > 0.0 ? 1 : -1, p[a], w);
    Plane pl;
    const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
    for (int a = 0; a < 3; a++) pl.n[a] = nn[a] / len;
    pl.w = w;
    pl.place(pl.n[0] * p[0] + pl.n[1] * p[1] + pl.n[2] * p[2]);
    return pl;
  }
  // move the plane to n.x = dnew
  void place(double dnew)
  {
    d = dnew;
    if (axis >= 0) coord = side * dnew;
  }
  // signed distance of x from the plane, > 0 on the material side
  double distance(const double *x) const
  {
    if (axis >= 0) return (x[axis] - coord) * side;
    return n[0] * x[0] + n[1] * x[1] + n[2] * x[2] - d;
  }
  double dot_n(const double *u) const { return n[0] * u[0] + n[1] * u[1] + n[2] * u[2]; }

  // a point reflected: x' = x - 2 (n.x - d) n
  void reflect_point(double *x) const
  {
    if (axis >= 0) {
      x[axis] = 2.0 * coord - x[axis];
      return;
    }
    const double s = 2.0 * distance(x);
    for (int a = 0; a < 3; a++) x[a] -= s * n[a];
  }
  // a velocity reflected about the plane's motion: v' = v - 2 (n.v - w) n
  void reflect_velocity(double *v) const
  {
    if (axis >= 0) {
      v[axis] = w == 0.0 ? -v[axis] : 2.0 * side * w - v[axis];
      return;
    }
    const double s = 2.0 * (dot_n(v) - w);
    for (int a = 0; a < 3; a++) v[a] -= s * n[a];
  }
  // a vector reflected: R f
  void reflect_vector(double *f) const
  {
    if (axis >= 0) {
      f[axis] = -f[axis];
      return;
    }
    const double s = 2.0 * dot_n(f);
    for (int a = 0; a < 3; a++) f[a] -= s * n[a];
  }
  // a symmetric tensor t (xx yy zz xy xz yz) reflected: R t R
  void reflect_symmetric(double *t) const
  {
    if (axis >= 0) {
      // the off-diagonal components with one index along the axis
      const int c1 = axis == 2 ? 4 : 3, c2 = axis == 0 ? 4 : 5;
      t[c1] = -t[c1];
      t[c2] = -t[c2];
      return;
    }
    double full[9] = {t[0], t[3], t[4], t[3], t[1], t[5], t[4], t[5], t[2]};
    reflect_tensor(full);
    t[0] = full[0], t[1] = full[4], t[2] = full[8], t[3] = full[1], t[4] = full[2], t[5] = full[5];
  }
  // a tensor L (3 x 3, row major) reflected: R L R =
  // L - 2 n (L^T n)^T - 2 (L n) n^T + 4 (n.L n) n n^T
  void reflect_tensor(double *l) const
  {
    if (axis >= 0) {
      for (int b = 0; b < 3; b++)
        if (b != axis) l[3 * axis + b] = -l[3 * axis + b], l[3 * b + axis] = -l[3 * b + axis];
      return;
    }
    double u[3], r[3];
    for (int a = 0; a < 3; a++) {
      u[a] = l[3 * a] * n[0] + l[3 * a + 1] * n[1] + l[3 * a + 2] * n[2];
      r[a] = n[0] * l[a] + n[1] * l[3 + a] + n[2] * l[6 + a];
    }
    const double q = 4.0 * dot_n(u);
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) l[3 * a + b] += q * n[a] * n[b] - 2.0 * (n[a] * r[b] + u[a] * n[b]);
  }

  // the plane as doubles (restart files) and back
  static constexpr int PACKED = 8;
  void pack(double *buf) const
  {
    const double v[PACKED] = {double(axis), double(side), coord, n[0], n[1], n[2], d, w};
    for (int k = 0; k < PACKED; k++) buf[k] = v[k];
  }
  static Plane unpack(const double *buf)
  {
    Plane pl;
    pl.axis = static_cast<int>(buf[0]);
    pl.side = static_cast<int>(buf[1]);
    pl.coord = buf[2];
    for (int a = 0; a < 3; a++) pl.n[a] = buf[3 + a];
    pl.d = buf[6];
    pl.w = buf[7];
    return pl;
  }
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
      if (std::fabs(planes[k].distance(x)) < reach) m |= 1 << k;
    return m;
  }

  // the planes whose images move against material moving with velocity v
  // (a normal velocity other than the plane's)
  int moving(const double *v) const
  {
    int m = 0;
    for (size_t k = 0; k < planes.size(); k++) {
      const Plane &pl = planes[k];
      const double vn = pl.axis >= 0 ? v[pl.axis] * pl.side : pl.dot_n(v);
      if (vn != pl.w) m |= 1 << k;
    }
    return m;
  }

  // squared distance from xa to the image of xb in the planes of mask P
  double image_distsq(const double *xa, const double *xb, int P) const
  {
    double img[3] = {xb[0], xb[1], xb[2]};
    for (size_t k = 0; k < planes.size(); k++)
      if (P & (1 << k)) planes[k].reflect_point(img);
    const double dx = xa[0] - img[0], dy = xa[1] - img[1], dz = xa[2] - img[2];
    return dx * dx + dy * dy + dz * dz;
  }

  // the image of pair record q (physics/sph_pair.h) in the planes of P
  template <int STRENGTH> void reflect_record(const double *q, int P, double *out) const
  {
    for (int k = 0; k < rec::SIZE; k++) out[k] = q[k];
    for (size_t k = 0; k < planes.size(); k++) {
      if (!(P & (1 << k))) continue;
      planes[k].reflect_point(out + rec::X);
      planes[k].reflect_velocity(out + rec::V);
      if (STRENGTH) planes[k].reflect_symmetric(out + rec::T);
    }
  }

  // the artificial-stress record of an image: reflected as S is
  void reflect_astress(const double *q, int P, double *out) const
  {
    for (int k = 0; k < asr::SIZE; k++) out[k] = q[k];
    for (size_t k = 0; k < planes.size(); k++)
      if (P & (1 << k)) planes[k].reflect_symmetric(out);
  }

  // add the contribution c to an image in the planes of P onto the real
  // particle's accumulator to (force and velocity gradient reflected back)
  template <int STRENGTH> void add_reflected(const double *c, int P, double *to) const
  {
    double f[3] = {c[acc::F], c[acc::F + 1], c[acc::F + 2]}, l[9];
    if (STRENGTH)
      for (int k = 0; k < 9; k++) l[k] = c[acc::L + k];
    for (size_t k = 0; k < planes.size(); k++) {
      if (!(P & (1 << k))) continue;
      planes[k].reflect_vector(f);
      if (STRENGTH) planes[k].reflect_tensor(l);
    }
    for (int a = 0; a < 3; a++) to[acc::F + a] += f[a];
    to[acc::DRHO] += c[acc::DRHO];
    to[acc::DE] += c[acc::DE];
    if (STRENGTH)
      for (int k = 0; k < 9; k++) to[acc::L + k] += l[k];
  }

  // The force along each plane's normal that the images in P exert on the
  // material, added to fn: fi the force on the real particle from the
  // image, fimg (null when the partner's share is not kept here) the force
  // on the image, which its real particle feels as R fimg, and
  // n_k . R fimg = -n_k . fimg for every plane k of P (the others are
  // orthogonal to n_k). The work of a moving plane is w n.F (its images'
  // velocities are offset by 2 w n: the pair terms' energy balance leaves
  // exactly that power in the material).
  void tally(int P, const double *fi, const double *fimg, double *fn) const
  {
    for (size_t k = 0; k < planes.size(); k++) {
      if (!(P & (1 << k))) continue;
      fn[k] += planes[k].dot_n(fi);
      if (fimg) fn[k] -= planes[k].dot_n(fimg);
    }
  }
};

}    // namespace magi

#endif
