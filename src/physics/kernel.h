/* MAGI-SPH physics unit (no LAMMPS dependency): SPH smoothing kernels.

   One convention for h across kernels: h is the smoothing length of
   pair_coeff (or of the smoothing law), and every kernel is
       W(r, h) = sigma_d / h^d * f(q),   q = r/h,
   with a compact support q < support (in units of h): cubic 2, quintic 3,
   Wendland C2 and C4 2 (Dehnen & Aly's functions with H = 2h). The kind is
   a run-time choice held by one Kernel object; w, dw_dh and the gradients
   branch once on it (one switch, the same for every pair of a run: the
   branch predictor takes it for free), so there is no per-pair virtual
   call and the cubic's arithmetic is exactly what it was before the other
   kernels existed. */
#ifndef MAGI_PHYSICS_KERNEL_H
#define MAGI_PHYSICS_KERNEL_H

#include <cmath>
#include <string>

namespace magi {

enum class KernelType { CUBIC = 0, QUINTIC = 1, WENDLAND_C2 = 2, WENDLAND_C4 = 3 };
constexpr int NKERNELS = 4;

class Kernel {
 public:
  Kernel(KernelType kind, int dimension) :
      kind_(kind), dim(dimension), shape(shape_of(kind, dimension)), sigma(normalisation(kind, dimension)),
      supp(support_of(kind))
  {
  }

  // the pair_style keyword value of a kernel, and back (false: unknown)
  static const char *name(KernelType k)
  {
    switch (k) {
      case KernelType::QUINTIC: return "quintic";
      case KernelType::WENDLAND_C2: return "wendland/c2";
      case KernelType::WENDLAND_C4: return "wendland/c4";
      default: return "cubic";
    }
  }
  static bool parse(const std::string &word, KernelType &k)
  {
    for (int i = 0; i < NKERNELS; i++)
      if (word == name(static_cast<KernelType>(i))) {
        k = static_cast<KernelType>(i);
        return true;
      }
    return false;
  }
  // what the settings printout says of it
  static const char *description(KernelType k)
  {
    switch (k) {
      case KernelType::QUINTIC: return "quintic B-spline (Morris 1996), support 3h";
      case KernelType::WENDLAND_C2: return "Wendland C2 (Dehnen & Aly 2012), support 2h";
      case KernelType::WENDLAND_C4: return "Wendland C4 (Dehnen & Aly 2012), support 2h";
      default: return "cubic B-spline, support 2h";
    }
  }

  // compact support in units of h
  static double support_of(KernelType k) { return k == KernelType::QUINTIC ? 3.0 : 2.0; }

  // sigma_d of W = sigma_d / h^d f(r/h), for d = 1, 2, 3.
  // Cubic (report eq. 40; erratum in the physics notes: the report prints
  // 15/(7 pi h^3), the 2-D constant with the 3-D power of h): 1, 15/(7 pi),
  // 3/(2 pi). Quintic (Morris 1996, support 3h): 1/120, 7/(478 pi),
  // 1/(120 pi). Wendland (Dehnen & Aly 2012, Table 1, constants for
  // support H, here H = 2h, so divided by 2^d): C2 5/4, 7/pi, 21/(2 pi) ->
  // 5/8, 7/(4 pi), 21/(16 pi); C4 3/2, 9/pi, 495/(32 pi) -> 3/4, 9/(4 pi),
  // 495/(256 pi).
  static double normalisation(KernelType k, int d)
  {
    constexpr double pi = 3.14159265358979323846;
    switch (k) {
      case KernelType::QUINTIC: return d == 1 ? 1.0 / 120.0 : d == 2 ? 7.0 / (478.0 * pi) : 1.0 / (120.0 * pi);
      case KernelType::WENDLAND_C2: return d == 1 ? 5.0 / 8.0 : d == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi);
      case KernelType::WENDLAND_C4: return d == 1 ? 0.75 : d == 2 ? 9.0 / (4.0 * pi) : 495.0 / (256.0 * pi);
      default: return d == 1 ? 1.0 : d == 2 ? 15.0 / (7.0 * pi) : 1.5 / pi;
    }
  }

  KernelType type() const { return kind_; }
  int dimension() const { return dim; }
  double support() const { return supp; }

  double w(double r, double h) const
  {
    const double q = r / h;
    if (!(q < supp)) return 0.0;
    return sigma * f(q) / hpow(h);
  }

  // dW/dh at fixed r = -(sigma_d / h^(d+1)) [d f(q) + q f'(q)]: the change
  // of a kernel value with the smoothing length (grad-h terms; zero-mean
  // over space, because the integral of W is 1 for every h)
  double dw_dh(double r, double h) const
  {
    const double q = r / h;
    if (shape == CUBIC) {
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
    if (!(q < supp)) return 0.0;
    // q f'(q) = q^2 g(q), g = f'(q)/q (finite at q = 0)
    return -sigma * (dim * f(q) + q * q * g(q, 1.0 / q)) / (hpow(h) * h);
  }

  // (dW/dr)/r from r, its inverse and the inverse of h: the form the pair
  // loop uses (no division inside). Same value as grad_over_r(r, h).
  double grad_over_r_inv(double r, double inv_r, double h, double inv_h) const
  {
    const double q = r * inv_h;
    double gq;
    if (shape == CUBIC) {
      // f'(q)/q, written with 1/q = h/r
      if (q < 1.0)
        gq = -2.0 + 1.5 * q;
      else if (q < 2.0) {
        const double t = 2.0 - q;
        gq = -0.5 * t * t * h * inv_r;
      } else
        return 0.0;
    } else {
      if (!(q < supp)) return 0.0;
      gq = g(q, h * inv_r);
    }
    const double ih2 = inv_h * inv_h;
    return sigma * gq * ih2 * (dim == 1 ? inv_h : dim == 2 ? ih2 : ih2 * inv_h);
  }

  // grad_over_r_inv of n pairs at once (r, 1/r, h, 1/h per pair), each
  // value the same to the bit: the shape is chosen once for the block, and
  // inside it the pieces of f'(q)/q are all computed and one selected, so
  // the loop has no branches and the compiler vectorises it (the pair
  // loop's block path, physics/sph_pair_block.h). q >= support gives 0.
  void grad_over_r_block(int n, const double *r, const double *inv_r, const double *h, const double *inv_h,
                         double *out) const
  {
    switch (shape) {
      case CUBIC:
        // the scalar form's (f'/q)(q) of the outer piece: -0.5 t^2 h / r
        return block(n, r, inv_r, h, inv_h, out, [](double q, double hh, double ir) {
          const double t = 2.0 - q;
          const double inner = -2.0 + 1.5 * q, outer = -0.5 * t * t * hh * ir;
          return q < 1.0 ? inner : outer;
        });
      case QUINTIC:
        return block(n, r, inv_r, h, inv_h, out, [](double q, double hh, double ir) {
          const double inv_q = hh * ir;
          const double t3 = 3.0 - q, t3_4 = t3 * t3 * t3 * t3, t2 = 2.0 - q, t2sq = t2 * t2;
          const double g1 = q * q * (120.0 - 50.0 * q) - 120.0;
          const double g2 = -5.0 * (t3_4 - 6.0 * t2sq * t2sq) * inv_q, g3 = -5.0 * t3_4 * inv_q;
          const double g23 = q < 2.0 ? g2 : g3;
          return q < 1.0 ? g1 : g23;
        });
      case WC2:
        return block(n, r, inv_r, h, inv_h, out, [](double q, double, double) {
          const double t = 1.0 - 0.5 * q;
          return -5.0 * t * t * t;
        });
      case WC4:
        return block(n, r, inv_r, h, inv_h, out, [](double q, double, double) {
          const double s = 0.5 * q, t = 1.0 - s, t2 = t * t;
          return -(14.0 / 3.0) * t2 * t2 * t * (1.0 + 5.0 * s);
        });
      case WC2_1D:
        return block(n, r, inv_r, h, inv_h, out, [](double q, double, double) {
          const double t = 1.0 - 0.5 * q;
          return -3.0 * t * t;
        });
      case WC4_1D:
        return block(n, r, inv_r, h, inv_h, out, [](double q, double, double) {
          const double s = 0.5 * q, t = 1.0 - s, t2 = t * t;
          return -3.5 * t2 * t2 * (1.0 + 4.0 * s);
        });
    }
  }

  // w of n pairs at once (r, h per pair), each value the same to the bit
  // as w(r[k], h[k]): as grad_over_r_block, the shape chosen once for the
  // block, every piece of f(q) computed (the same expressions as f) and
  // one selected, so that the loop has no branches and vectorises (the
  // summation density's block pass, pair_magi_sum.cpp). q >= support, or
  // q not a number, gives 0 as w does.
  void w_block(int n, const double *r, const double *h, double *out) const
  {
    switch (shape) {
      case CUBIC:
        return wblock(n, r, h, out, [](double q) {
          const double t = 2.0 - q;
          const double inner = 2.0 / 3.0 - q * q + 0.5 * q * q * q, outer = t * t * t / 6.0;
          return q < 1.0 ? inner : outer;
        });
      case QUINTIC:
        return wblock(n, r, h, out, [](double q) {
          const double t3 = 3.0 - q, t3_5 = t3 * t3 * t3 * t3 * t3, q2 = q * q, t2 = 2.0 - q;
          const double f1 = 66.0 + q2 * (-60.0 + q2 * (30.0 - 10.0 * q));
          const double f2 = t3_5 - 6.0 * t2 * t2 * t2 * t2 * t2;
          const double f23 = q < 2.0 ? f2 : t3_5;
          return q < 1.0 ? f1 : f23;
        });
      case WC2:
        return wblock(n, r, h, out, [](double q) {
          const double s = 0.5 * q, t = 1.0 - s, t2 = t * t;
          return t2 * t2 * (1.0 + 4.0 * s);
        });
      case WC4:
        return wblock(n, r, h, out, [](double q) {
          const double s = 0.5 * q, t = 1.0 - s, t2 = t * t;
          return t2 * t2 * t2 * (1.0 + s * (6.0 + s * (35.0 / 3.0)));
        });
      case WC2_1D:
        return wblock(n, r, h, out, [](double q) {
          const double s = 0.5 * q, t = 1.0 - s;
          return t * t * t * (1.0 + 3.0 * s);
        });
      case WC4_1D:
        return wblock(n, r, h, out, [](double q) {
          const double s = 0.5 * q, t = 1.0 - s, t2 = t * t;
          return t2 * t2 * t * (1.0 + s * (5.0 + 8.0 * s));
        });
    }
  }

  // (dW/dr)/r, so that grad_i W_ij = (x_i - x_j) * grad_over_r(r_ij, h).
  // Finite at r = 0 (sigma g(0)/h^(d+2)); negative inside the support.
  double grad_over_r(double r, double h) const
  {
    const double q = r / h;
    double gq;
    if (shape == CUBIC) {
      if (q < 1.0)
        gq = -2.0 + 1.5 * q;
      else if (q < 2.0) {
        const double t = 2.0 - q;
        gq = -0.5 * t * t / q;
      } else
        return 0.0;
    } else {
      if (!(q < supp)) return 0.0;
      gq = g(q, 1.0 / q);
    }
    return sigma * gq / (hpow(h) * h * h);
  }

 private:
  // the function of q: the kernel, and for Wendland whether 1-D (Dehnen &
  // Aly's 1-D Wendland functions are others than those of 2-D and 3-D)
  enum Shape { CUBIC, QUINTIC, WC2, WC4, WC2_1D, WC4_1D };

  KernelType kind_;
  int dim;
  Shape shape;
  double sigma;
  double supp;

  static Shape shape_of(KernelType k, int d)
  {
    switch (k) {
      case KernelType::QUINTIC: return QUINTIC;
      case KernelType::WENDLAND_C2: return d == 1 ? WC2_1D : WC2;
      case KernelType::WENDLAND_C4: return d == 1 ? WC4_1D : WC4;
      default: return CUBIC;
    }
  }

  // the block loop of grad_over_r_block for one shape's f'(q)/q, gq(q, h, 1/r)
  template <class G>
  void block(int n, const double *r, const double *inv_r, const double *h, const double *inv_h, double *out,
             G gq) const
  {
    const double sg = sigma, sp = supp;
    const int d = dim;
    for (int k = 0; k < n; k++) {
      const double ih = inv_h[k], q = r[k] * ih, ih2 = ih * ih;
      const double dpow = d == 1 ? ih : d == 2 ? ih2 : ih2 * ih;
      const double val = sg * gq(q, h[k], inv_r[k]) * ih2 * dpow;
      out[k] = q < sp ? val : 0.0;
    }
  }

  // the block loop of w_block for one shape's f(q): w's arithmetic,
  // sigma f(q) / h^d, and its test, !(q < support) -> 0
  template <class F> void wblock(int n, const double *r, const double *h, double *out, F fq) const
  {
    const double sg = sigma, sp = supp;
    const int d = dim;
    for (int k = 0; k < n; k++) {
      const double hk = h[k], q = r[k] / hk;
      const double hp = d == 1 ? hk : d == 2 ? hk * hk : hk * hk * hk;
      const double val = sg * fq(q) / hp;
      out[k] = q < sp ? val : 0.0;
    }
  }

  double hpow(double h) const { return dim == 1 ? h : dim == 2 ? h * h : h * h * h; }

  // f(q) for 0 <= q < support.
  // Cubic (eq. 40): 2/3 - q^2 + q^3/2 (q < 1), (2 - q)^3/6 (q < 2).
  // Quintic (Morris 1996): (3-q)^5 - 6(2-q)^5 + 15(1-q)^5 (q < 1, written
  // out: 66 - 60 q^2 + 30 q^4 - 10 q^5), (3-q)^5 - 6(2-q)^5 (q < 2),
  // (3-q)^5 (q < 3).
  // Wendland, s = q/2 = r/H (Dehnen & Aly 2012, Table 1): 2-D and 3-D
  // C2 psi_{3,1} = (1-s)^4 (1+4s), C4 psi_{4,2} = (1-s)^6 (1+6s+35/3 s^2);
  // 1-D C2 psi_{2,1} = (1-s)^3 (1+3s), C4 psi_{3,2} = (1-s)^5 (1+5s+8s^2).
  double f(double q) const
  {
    switch (shape) {
      case CUBIC:
        if (q < 1.0) return 2.0 / 3.0 - q * q + 0.5 * q * q * q;
        {
          const double t = 2.0 - q;
          return t * t * t / 6.0;
        }
      case QUINTIC: {
        const double t3 = 3.0 - q, t3_5 = t3 * t3 * t3 * t3 * t3;
        if (q < 1.0) {
          const double q2 = q * q;
          return 66.0 + q2 * (-60.0 + q2 * (30.0 - 10.0 * q));
        }
        if (q < 2.0) {
          const double t2 = 2.0 - q;
          return t3_5 - 6.0 * t2 * t2 * t2 * t2 * t2;
        }
        return t3_5;
      }
      case WC2: {
        const double s = 0.5 * q, t = 1.0 - s, t2 = t * t;
        return t2 * t2 * (1.0 + 4.0 * s);
      }
      case WC4: {
        const double s = 0.5 * q, t = 1.0 - s, t2 = t * t;
        return t2 * t2 * t2 * (1.0 + s * (6.0 + s * (35.0 / 3.0)));
      }
      case WC2_1D: {
        const double s = 0.5 * q, t = 1.0 - s;
        return t * t * t * (1.0 + 3.0 * s);
      }
      case WC4_1D: {
        const double s = 0.5 * q, t = 1.0 - s, t2 = t * t;
        return t2 * t2 * t * (1.0 + s * (5.0 + 8.0 * s));
      }
    }
    return 0.0;
  }

  // g = f'(q)/q for 0 <= q < support; inv_q = 1/q (used only where f'
  // does not vanish at q = 0 by itself, never for q < 1).
  // Quintic: -120 + 120 q^2 - 50 q^3 (q < 1), -5 [(3-q)^4 - 6(2-q)^4]/q,
  // -5 (3-q)^4/q. Wendland (s = q/2, f'(q)/q = psi'(s)/(4s)): 2-D/3-D C2
  // -5 (1-s)^3, C4 -(14/3)(1-s)^5 (1+5s); 1-D C2 -3 (1-s)^2, C4
  // -(7/2)(1-s)^4 (1+4s): no division, finite at r = 0.
  double g(double q, double inv_q) const
  {
    switch (shape) {
      case CUBIC:
        if (q < 1.0) return -2.0 + 1.5 * q;
        {
          const double t = 2.0 - q;
          return -0.5 * t * t * inv_q;
        }
      case QUINTIC: {
        if (q < 1.0) return q * q * (120.0 - 50.0 * q) - 120.0;
        const double t3 = 3.0 - q, t3_4 = t3 * t3 * t3 * t3;
        if (q < 2.0) {
          const double t2 = 2.0 - q, t2sq = t2 * t2;
          return -5.0 * (t3_4 - 6.0 * t2sq * t2sq) * inv_q;
        }
        return -5.0 * t3_4 * inv_q;
      }
      case WC2: {
        const double t = 1.0 - 0.5 * q;
        return -5.0 * t * t * t;
      }
      case WC4: {
        const double s = 0.5 * q, t = 1.0 - s, t2 = t * t;
        return -(14.0 / 3.0) * t2 * t2 * t * (1.0 + 5.0 * s);
      }
      case WC2_1D: {
        const double t = 1.0 - 0.5 * q;
        return -3.0 * t * t;
      }
      case WC4_1D: {
        const double s = 0.5 * q, t = 1.0 - s, t2 = t * t;
        return -3.5 * t2 * t2 * (1.0 + 4.0 * s);
      }
    }
    return 0.0;
  }
};

// The cubic B-spline W4 (report eq. 40), support 2h: the Kernel of type
// cubic, by the name the report and the unit tests use.
class CubicSpline : public Kernel {
 public:
  explicit CubicSpline(int dimension) : Kernel(KernelType::CUBIC, dimension) {}
  static double normalisation(int d) { return Kernel::normalisation(KernelType::CUBIC, d); }
};

}    // namespace magi

#endif
