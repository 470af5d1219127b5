/* MAGI-SPH physics unit (no LAMMPS dependency): equations of state. */
#include "eos.h"

#include <cmath>
#include <sstream>

using namespace magi;

static std::string fmt_params(const char *name, std::initializer_list<std::pair<const char *, double>> kv)
{
  std::ostringstream out;
  out << name;
  for (const auto &p : kv) out << ' ' << p.first << ' ' << p.second;
  return out.str();
}

std::string IdealGasEos::describe() const
{
  return fmt_params("ideal/gas", {{"gamma", gamma}});
}

MieGruneisenEos::MieGruneisenEos(double r0, double c, double sl, double g0) :
    rho0(r0), c0(c), s(sl), gamma0(g0)
{
  a0 = rho0 * c0 * c0;
  b0 = a0 * (1.0 + 2.0 * (s - 1.0));
  cc0 = a0 * (2.0 * (s - 1.0) + 3.0 * (s - 1.0) * (s - 1.0));
}

double MieGruneisenEos::hugoniot(double eta, double *slope) const
{
  if (eta > 0.0) {
    if (slope) *slope = a0 + eta * (2.0 * b0 + 3.0 * cc0 * eta);
    return eta * (a0 + eta * (b0 + cc0 * eta));
  }
  if (slope) *slope = a0;
  return a0 * eta;
}

void MieGruneisenEos::evaluate(double rho, double e, double &p, double &c) const
{
  const double eta = rho / rho0 - 1.0;
  double dpdrho, dpde;
  if (eta > 0.0) {
    // P = P_H + Gamma0 rho0 (e - e_H), e_H = P_H eta / (2 rho0 (1 + eta)) the
    // Rankine-Hugoniot energy: exactly P_H on the Hugoniot
    double dph;
    const double ph = hugoniot(eta, &dph);
    const double f = 1.0 - 0.5 * gamma0 * eta / (1.0 + eta);
    const double df = -0.5 * gamma0 / ((1.0 + eta) * (1.0 + eta));
    p = ph * f + gamma0 * rho0 * e;
    dpdrho = (dph * f + ph * df) / rho0;
    dpde = gamma0 * rho0;
  } else {
    // expanded: the linear reference curve alone (the e_H term would grow
    // without bound as rho -> 0), and a thermal pressure that falls with
    // the density: Gamma rho = Gamma0 rho0 x (2 - x), x = rho/rho0, equal
    // to the compressed branch's Gamma0 rho0 at x = 1 with zero slope (P
    // and c continuous there) and going as 2 Gamma0 rho e at low density,
    // as a hot expanded metal behaves like a gas. With Gamma rho held at
    // Gamma0 rho0 the thermal pressure of a hot particle stretched to 0.02
    // rho0 stayed at its value at rho0 and c^2 gained P Gamma0 rho0 / rho^2:
    // the 3-D impact with Steinberg's gammas blew up (docs/validation.md).
    const double x = 1.0 + eta, g = gamma0 * rho0 * x * (2.0 - x);
    p = a0 * eta + g * e;
    dpdrho = a0 / rho0 + gamma0 * e * (2.0 - 2.0 * x);
    dpde = g;
  }
  // c^2 = dP/drho at fixed e + (P/rho^2) dP/de at fixed rho
  const double c2 = dpdrho + p / (rho * rho) * dpde;
  c = c2 > 0.0 ? std::sqrt(c2) : 0.0;
}

void MieGruneisenEos::evaluate_n(int n, const double *rho, const double *e, double *p, double *c) const
{
  for (int i = 0; i < n; i++) MieGruneisenEos::evaluate(rho[i], e[i], p[i], c[i]);
}

std::string MieGruneisenEos::describe() const
{
  return fmt_params("mie/gruneisen", {{"rho0", rho0}, {"c0", c0}, {"s", s}, {"gamma", gamma0}});
}

std::string LinearEos::describe() const
{
  return fmt_params("linear", {{"rho0", rho0}, {"c0", c0}});
}
