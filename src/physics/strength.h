/* MAGI-SPH physics unit (no LAMMPS dependency): deviatoric stress models. */
#ifndef MAGI_PHYSICS_STRENGTH_H
#define MAGI_PHYSICS_STRENGTH_H

#include <cmath>
#include <string>

namespace magi {

// Symmetric tensors are stored as 6 values: xx yy zz xy xz yz.
// Velocity gradients as 9 values, row major: L[3a+b] = dv^a/dx^b.

// S : S for a symmetric deviator in 6-component storage.
inline double double_dot(const double *s)
{
  return s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + 2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
}

// Von Mises equivalent stress sqrt(3/2 S:S) (report eq. 39 as corrected in
// the physics notes: J2 = S:S/2, so sigma_eq = sqrt(3 J2)).
double von_mises(const double *s);

// Jaumann rate of the deviatoric stress (report eqs. 35-38, corrected):
//   dS/dt = 2 G (D - tr(D)/3 I) + W S - S W,
//   D = (L + L^T)/2, W = (L - L^T)/2.
// Inline and written out per component: it runs twice per atom and step.
inline void jaumann_rate(const double *L, const double *s, double shear, double *ds)
{
  // spin components W_xy, W_xz, W_yz (W antisymmetric)
  const double wxy = 0.5 * (L[1] - L[3]), wxz = 0.5 * (L[2] - L[6]), wyz = 0.5 * (L[5] - L[7]);
  const double trd3 = (L[0] + L[4] + L[8]) / 3.0;
  const double g2 = 2.0 * shear;
  const double sxx = s[0], syy = s[1], szz = s[2], sxy = s[3], sxz = s[4], syz = s[5];
  // (W S - S W)_ab for symmetric S
  ds[0] = g2 * (L[0] - trd3) + 2.0 * (wxy * sxy + wxz * sxz);
  ds[1] = g2 * (L[4] - trd3) + 2.0 * (-wxy * sxy + wyz * syz);
  ds[2] = g2 * (L[8] - trd3) - 2.0 * (wxz * sxz + wyz * syz);
  ds[3] = shear * (L[1] + L[3]) + wxy * (syy - sxx) + wxz * syz + wyz * sxz;
  ds[4] = shear * (L[2] + L[6]) + wxz * (szz - sxx) + wxy * syz - wyz * sxy;
  ds[5] = shear * (L[5] + L[7]) + wyz * (szz - syy) - wxy * sxz - wxz * sxy;
}

class Strength {
 public:
  virtual ~Strength() = default;
  virtual double shear_modulus() const = 0;
  // Bring S back to the yield surface if needed, accumulating the equivalent
  // plastic strain; returns true if the step was plastic. dt is the step
  // the trial stress was integrated over (for a rate-dependent yield), e
  // the specific internal energy (for a temperature-dependent one).
  virtual bool plastic_return(double *s, double &epsp, double dt, double e) const = 0;
  // plastic_return() for n particles at once: s their deviators (6 values
  // each, one after the other), epsp, e theirs. One virtual call for the
  // n, and a loop where plastic_return() is inline. Same values as n calls.
  virtual void plastic_return_n(int n, double *s, double *epsp, const double *e, double dt) const
  {
    for (int k = 0; k < n; k++) plastic_return(s + 6 * k, epsp[k], dt, e[k]);
  }
  virtual std::string describe() const = 0;
};

// Hooke's law with the Jaumann rate, no yield.
class ElasticStrength : public Strength {
 public:
  explicit ElasticStrength(double shear) : g(shear) {}
  double shear_modulus() const override { return g; }
  bool plastic_return(double *, double &, double, double) const override { return false; }
  std::string describe() const override;
  double g;
};

// Elastic-perfectly plastic, von Mises radial return (eq. 39): if
// sigma_eq > Y0, S is scaled by Y0/sigma_eq and the equivalent plastic strain
// grows by (sigma_eq - Y0)/(3 G).
class ElasticPlasticStrength final : public ElasticStrength {
 public:
  ElasticPlasticStrength(double shear, double yield) : ElasticStrength(shear), y0(yield) {}
  bool plastic_return(double *s, double &epsp, double = 0.0, double = 0.0) const override
  {
    // compare squares first: most calls are elastic and need no sqrt
    const double seq2 = 1.5 * double_dot(s);
    if (seq2 <= y0 * y0) return false;
    const double seq = std::sqrt(seq2);
    const double scale = y0 / seq;
    for (int k = 0; k < 6; ++k) s[k] *= scale;
    epsp += (seq - y0) / (3.0 * g);
    return true;
  }
  void plastic_return_n(int n, double *s, double *epsp, const double *, double) const override
  {
    for (int k = 0; k < n; k++) ElasticPlasticStrength::plastic_return(s + 6 * k, epsp[k]);
  }
  std::string describe() const override;
  double y0;
};

// Johnson and Cook (1983), named in the report as the next step:
//   Y = (A + B epsp^n) (1 + C ln(max(1, epsdot / epsdot0))) (1 - T*^m),
//   T* = (T - Troom)/(Tmelt - Troom) in [0, 1], T = Troom + e / cv
// (e the specific internal energy from the room-temperature state, all of
// it taken as heat). The radial return solves for the plastic strain
// increment d of the step, sigma_trial - 3 G d = Y(epsp + d, d/dt), by
// Newton's method kept inside a bracket (f decreases in d); a melted
// particle (T* >= 1) keeps no deviatoric stress.
class JohnsonCookStrength final : public ElasticStrength {
 public:
  JohnsonCookStrength(double shear, double a, double b, double n, double c, double m, double tmelt,
                      double troom, double cv, double epsdot0) :
      ElasticStrength(shear), a(a), b(b), n(n), c(c), m(m), tmelt(tmelt), troom(troom),
      cv(cv), epsdot0(epsdot0)
  {
  }
  // the yield stress at plastic strain epsp, plastic strain rate rate and
  // specific internal energy e
  double yield(double epsp, double rate, double e) const;
  bool plastic_return(double *s, double &epsp, double dt, double e) const override;
  std::string describe() const override;
  double a, b, n, c, m, tmelt, troom, cv, epsdot0;

 private:
  double hardening(double epsp) const { return a + (epsp > 0.0 ? b * std::pow(epsp, n) : 0.0); }
  double thermal(double e) const;
};

}    // namespace magi

#endif
