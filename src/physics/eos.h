/* MAGI-SPH physics unit (no LAMMPS dependency): equations of state. */
#ifndef MAGI_PHYSICS_EOS_H
#define MAGI_PHYSICS_EOS_H

#include <cmath>
#include <string>

namespace magi {

// P(rho, e) and the adiabatic sound speed c^2 = dP/drho|_e + (P/rho^2) dP/de|_rho.
class Eos {
 public:
  virtual ~Eos() = default;
  virtual void evaluate(double rho, double e, double &p, double &c) const = 0;
  // evaluate() for n states at once (the integrator's pass over a run of
  // atoms of one type): one virtual call per run, and a loop the compiler
  // can vectorise where evaluate() is inline. Same values as n calls.
  virtual void evaluate_n(int n, const double *rho, const double *e, double *p, double *c) const
  {
    for (int i = 0; i < n; i++) evaluate(rho[i], e[i], p[i], c[i]);
  }
  // Reference density (where a solid is unstressed); 0 if the EOS has none.
  virtual double reference_density() const { return 0.0; }
  // Is (rho, e) a state the EOS describes? A gas needs e >= 0.
  virtual bool admissible(double /*rho*/, double /*e*/) const { return true; }
  virtual std::string describe() const = 0;
};

// Ideal gas, report eq. (33): P = (gamma - 1) rho e, c = sqrt(gamma P / rho).
class IdealGasEos final : public Eos {
 public:
  explicit IdealGasEos(double g) : gamma(g) {}
  void evaluate(double rho, double e, double &p, double &c) const override
  {
    p = (gamma - 1.0) * rho * e;
    // e < 0 has no meaning for a gas; c = 0 there rather than NaN, and the
    // integrator's state checks report the particle.
    c = p > 0.0 ? std::sqrt(gamma * p / rho) : 0.0;
  }
  void evaluate_n(int n, const double *rho, const double *e, double *p, double *c) const override
  {
    for (int i = 0; i < n; i++) IdealGasEos::evaluate(rho[i], e[i], p[i], c[i]);
  }
  bool admissible(double /*rho*/, double e) const override { return e >= 0.0; }
  std::string describe() const override;
  double gamma;
};

// Mie-Gruneisen from a linear Hugoniot Us = C0 + S up, report eq. (32),
// in the form that is exact on its own Hugoniot (Gamma rho = Gamma0 rho0):
//   eta = rho/rho0 - 1 > 0:  P = P_H(eta) (1 - Gamma0 eta / (2 (1 + eta))) + Gamma0 rho0 e
//   eta <= 0 (expanded):     P = a0 eta + Gamma0 rho0 x (2 - x) e,  x = rho/rho0
//   P_H = a0 eta + b0 eta^2 + c0 eta^3,
//   a0 = rho0 C0^2, b0 = a0 (1 + 2(S - 1)), c0 = a0 (2(S - 1) + 3(S - 1)^2),
// the Hugoniot P = rho0 C0^2 eta (1 + eta)/(1 - (S - 1) eta)^2 to third
// order in eta. The physics notes print the compressed branch as
// P_H (1 - Gamma0 eta / 2): the same to first order in eta, but it misses
// P_H on the Hugoniot by Gamma0 eta^2/(2(1 + eta)) and, for aluminium with
// Gamma0 = 2, peaks at 91 GPa, below the 107 GPa of the report's 5.55 km/s
// impact (docs/theory.md). The expanded branch is Steinberg's cold curve
// with a thermal pressure that falls with the density (see evaluate()).
class MieGruneisenEos final : public Eos {
 public:
  MieGruneisenEos(double rho0, double c0, double s, double gamma0);
  void evaluate(double rho, double e, double &p, double &c) const override;
  void evaluate_n(int n, const double *rho, const double *e, double *p, double *c) const override;
  double reference_density() const override { return rho0; }
  std::string describe() const override;
  // Hugoniot reference curve P_H(eta) and dP_H/deta
  double hugoniot(double eta, double *slope = nullptr) const;
  double rho0, c0, s, gamma0;

 private:
  double a0, b0, cc0;
};

// Linear (Tait-free) EOS, as pair smd/ulsph's linear EOS: P = c0^2 (rho - rho0).
class LinearEos final : public Eos {
 public:
  LinearEos(double r0, double c) : rho0(r0), c0(c) {}
  void evaluate(double rho, double, double &p, double &c) const override
  {
    p = c0 * c0 * (rho - rho0);
    c = c0;
  }
  void evaluate_n(int n, const double *rho, const double *e, double *p, double *c) const override
  {
    for (int i = 0; i < n; i++) LinearEos::evaluate(rho[i], e[i], p[i], c[i]);
  }
  double reference_density() const override { return rho0; }
  std::string describe() const override;
  double rho0, c0;
};

}    // namespace magi

#endif
