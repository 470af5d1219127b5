/* MAGI-SPH physics unit (no LAMMPS dependency): SPH smoothing kernels. */
#ifndef MAGI_PHYSICS_KERNEL_H
#define MAGI_PHYSICS_KERNEL_H

#include <cmath>

namespace magi {

// Cubic B-spline W4 (report eq. 40), compact support 2h:
//   W(r, h) = sigma_d / h^d * f(q), q = r/h,
//   f = 2/3 - q^2 + q^3/2 (q < 1), (2 - q)^3/6 (1 <= q < 2), 0 beyond.
// Erratum (physics notes): the report prints 15/(7 pi h^3), the 2-D constant
// with the 3-D power of h; here sigma_d belongs to the run's dimension.
class CubicSpline {
 public:
  static constexpr double support = 2.0;    // in units of h

  explicit CubicSpline(int dimension) : dim(dimension), sigma(normalisation(dimension)) {}

  static double normalisation(int d)
  {
    constexpr double pi = 3.14159265358979323846;
    return d == 1 ? 1.0 : d == 2 ? 15.0 / (7.0 * pi) : 1.5 / pi;
  }

  int dimension() const { return dim; }

  double w(double r, double h) const
  {
    const double q = r / h;
    double f;
    if (q < 1.0)
      f = 2.0 / 3.0 - q * q + 0.5 * q * q * q;
    else if (q < 2.0) {
      const double t = 2.0 - q;
      f = t * t * t / 6.0;
    } else
      return 0.0;
    return sigma * f / hpow(h);
  }

  // dW/dh at fixed r = -(sigma_d / h^(d+1)) [d f(q) + q f'(q)]: the change
  // of a kernel value with the smoothing length (grad-h terms; zero-mean
  // over space, because the integral of W is 1 for every h)
  double dw_dh(double r, double h) const
  {
    const double q = r / h;
    double f, fp;
    if (q < 1.0) {
      f = 2.0 / 3.0 - q * q + 0.5 * q * q * q;
      fp = -2.0 * q + 1.5 * q * q;
    } else if (q < 2.0) {
      const double t = 2.0 - q;
      f = t * t * t / 6.0;
      fp = -0.5 * t * t;
    } else
      return 0.0;
    return -sigma * (dim * f + q * fp) / (hpow(h) * h);
  }

  // (dW/dr)/r from r, its inverse and the inverse of h: the form the pair
  // loop uses (no division inside). Same value as grad_over_r(r, h).
  double grad_over_r_inv(double r, double inv_r, double h, double inv_h) const
  {
    const double q = r * inv_h;
    double g;    // f'(q)/q, written with 1/q = h/r
    if (q < 1.0)
      g = -2.0 + 1.5 * q;
    else if (q < 2.0) {
      const double t = 2.0 - q;
      g = -0.5 * t * t * h * inv_r;
    } else
      return 0.0;
    const double ih2 = inv_h * inv_h;
    return sigma * g * ih2 * (dim == 1 ? inv_h : dim == 2 ? ih2 : ih2 * inv_h);
  }

  // (dW/dr)/r, so that grad_i W_ij = (x_i - x_j) * grad_over_r(r_ij, h).
  // Finite at r = 0 (-2 sigma/h^(d+2)); negative inside the support.
  double grad_over_r(double r, double h) const
  {
    const double q = r / h;
    double g;    // f'(q)/q
    if (q < 1.0)
      g = -2.0 + 1.5 * q;
    else if (q < 2.0) {
      const double t = 2.0 - q;
      g = -0.5 * t * t / q;
    } else
      return 0.0;
    return sigma * g / (hpow(h) * h * h);
  }

 private:
  int dim;
  double sigma;
  double hpow(double h) const { return dim == 1 ? h : dim == 2 ? h * h : h * h * h; }
};

}    // namespace magi

#endif
