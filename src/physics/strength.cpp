/* MAGI-SPH physics unit (no LAMMPS dependency): deviatoric stress models. */
#include "strength.h"

#include <cmath>
#include <sstream>

using namespace magi;

double magi::von_mises(const double *s)
{
  return std::sqrt(1.5 * double_dot(s));
}

std::string ElasticStrength::describe() const
{
  std::ostringstream out;
  out << "elastic shear " << g;
  return out.str();
}

std::string ElasticPlasticStrength::describe() const
{
  std::ostringstream out;
  out << "elastic/plastic shear " << g << " yield " << y0;
  return out.str();
}

double JohnsonCookStrength::thermal(double e) const
{
  const double tstar = (e / cv) / (tmelt - troom);
  if (tstar <= 0.0) return 1.0;
  if (tstar >= 1.0) return 0.0;
  return 1.0 - std::pow(tstar, m);
}

double JohnsonCookStrength::yield(double epsp, double rate, double e) const
{
  const double r = rate / epsdot0;
  const double visc = r > 1.0 ? 1.0 + c * std::log(r) : 1.0;
  return hardening(epsp) * visc * thermal(e);
}

bool JohnsonCookStrength::plastic_return(double *s, double &epsp, double dt, double e) const
{
  const double seq2 = 1.5 * double_dot(s);
  const double th = thermal(e);
  const double y_now = hardening(epsp) * th;    // rate term 1
  if (seq2 <= y_now * y_now) return false;
  const double seq = std::sqrt(seq2);
  if (th <= 0.0) {
    // melted: no deviatoric stress; the whole trial deviator is plastic flow
    for (int k = 0; k < 6; ++k) s[k] = 0.0;
    epsp += seq / (3.0 * g);
    return true;
  }
  // f(d) = seq - 3 G d - Y(epsp + d, d/dt): f(0) > 0, f(seq/(3G)) <= 0
  auto f = [&](double d) { return seq - 3.0 * g * d - yield(epsp + d, dt > 0.0 ? d / dt : 0.0, e); };
  double lo = 0.0, hi = seq / (3.0 * g);
  double d = (seq - y_now) / (3.0 * g);    // the rate-free, hardening-free guess
  for (int it = 0; it < 60; ++it) {
    const double fd = f(d);
    if (fd > 0.0) lo = d; else hi = d;
    if (std::fabs(fd) <= 1e-12 * seq || hi - lo <= 1e-15 * (seq / (3.0 * g))) break;
    // Newton step with a numerical slope; bisect when it leaves the bracket
    const double h = 1e-7 * (hi - lo) + 1e-300;
    const double slope = (f(d + h) - fd) / h;
    double next = slope < 0.0 ? d - fd / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    d = next;
  }
  const double scale = (seq - 3.0 * g * d) / seq;
  for (int k = 0; k < 6; ++k) s[k] *= scale;
  epsp += d;
  return true;
}

std::string JohnsonCookStrength::describe() const
{
  std::ostringstream out;
  out << "johnson/cook shear " << g << " a " << a << " b " << b << " n " << n << " c " << c << " m " << m
      << " tmelt " << tmelt << " troom " << troom << " cv " << cv << " epsdot0 " << epsdot0;
  return out.str();
}
