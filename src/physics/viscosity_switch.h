/* MAGI-SPH physics unit (no LAMMPS dependency): time-dependent viscosity
   coefficients per particle and the Balsara shear limiter.

   The report's viscosity (eqs. 25-27) has one alpha everywhere, so it
   dissipates as much in smooth compression, in shear flow and behind a
   shock as in the shock itself. A switch gives every particle its own
   alpha_i that rises where the flow converges and decays back to a floor
   over a few smoothing lengths of sound travel; the pair uses
   (alpha_i + alpha_j)/2. The limiter scales Pi_ij down where the velocity
   field is mostly rotation. These functions are the per-particle updates;
   the pair loop supplies div v, curl v and, for Cullen-Dehnen, the rate of
   change of div v. */
#ifndef MAGI_PHYSICS_VISCOSITY_SWITCH_H
#define MAGI_PHYSICS_VISCOSITY_SWITCH_H

#include <cmath>

namespace magi {

// div v = trace of the velocity gradient L (row major, L[3a+b] = dv_a/dx_b)
inline double divergence(const double *L) { return L[0] + L[4] + L[8]; }

// |curl v| from the velocity gradient
inline double curl_norm(const double *L)
{
  const double cx = L[7] - L[5], cy = L[2] - L[6], cz = L[3] - L[1];
  return std::sqrt(cx * cx + cy * cy + cz * cz);
}

// The switch's constants. alpha_min: the floor (0 in pure SPH practice,
// 0.1 in Morris & Monaghan); alpha_max: the ceiling (the report's alpha in
// a shock); decay: the dimensionless l of the decay time tau = h / (l c).
struct ViscositySwitch {
  double alpha_min = 0.1;
  double alpha_max = 1.0;
  double decay = 0.2;
};

// Morris & Monaghan (1997, J. Comput. Phys. 136, 41, eq. 16), with the
// source limited by (alpha_max - alpha) as in Rosswog et al. (2000):
//   d alpha/dt = -(alpha - alpha_min)/tau + max(-div v, 0) (alpha_max - alpha),
//   tau = h / (l c).
// Linear in alpha: with div v, h and c held over the step it is integrated
// exactly, alpha(t + dt) = alpha_eq + (alpha - alpha_eq) exp(-k dt), k =
// 1/tau + S, alpha_eq = (alpha_min/tau + S alpha_max)/k. The update stays
// inside [alpha_min, alpha_max] for every dt (no step limit of its own).
inline double morris_monaghan(const ViscositySwitch &p, double alpha, double divv, double h, double c, double dt)
{
  const double s = divv < 0.0 ? -divv : 0.0;
  const double rate = p.decay * c / h;    // 1/tau
  const double k = rate + s;
  if (!(k > 0.0)) return alpha;           // c = 0 and no compression: nothing changes
  // alpha_eq written as alpha_min plus the source's share: without
  // compression it is alpha_min exactly, and an atom at rest at the floor
  // stays there bit for bit (activity flags, threshold 0)
  const double eq = s > 0.0 ? p.alpha_min + s * (p.alpha_max - p.alpha_min) / k : p.alpha_min;
  return eq + (alpha - eq) * std::exp(-k * dt);
}

// Cullen & Dehnen (2010, MNRAS 408, 669, eqs. 12-14) without their
// shear/ratio limiter xi (the Balsara factor below plays its part):
//   A = max(-d(div v)/dt, 0), alpha_loc = alpha_max h^2 A / (c^2 + h^2 A);
//   alpha = alpha_loc where alpha_loc exceeds alpha (the switch rises
//   before the shock arrives, when the convergence starts to grow), else
//   it decays to max(alpha_loc, alpha_min) with tau = h / (l c) (exact
//   exponential over the step).
inline double cullen_dehnen(const ViscositySwitch &p, double alpha, double ddivv_dt, double h, double c,
                            double dt)
{
  const double a = ddivv_dt < 0.0 ? -ddivv_dt : 0.0;
  const double h2a = h * h * a;
  const double den = c * c + h2a;
  double loc = den > 0.0 ? p.alpha_max * h2a / den : 0.0;
  if (loc < p.alpha_min) loc = p.alpha_min;
  if (loc >= alpha) return loc;
  const double rate = p.decay * c / h;
  return loc + (alpha - loc) * std::exp(-rate * dt);
}

// The source of the switch, for output: Morris & Monaghan's
// max(-div v, 0) (alpha_max - alpha) (1/time), Cullen & Dehnen's alpha_loc.
inline double morris_monaghan_source(const ViscositySwitch &p, double alpha, double divv)
{
  return (divv < 0.0 ? -divv : 0.0) * (p.alpha_max - alpha);
}
inline double cullen_dehnen_source(const ViscositySwitch &p, double ddivv_dt, double h, double c)
{
  const double a = ddivv_dt < 0.0 ? -ddivv_dt : 0.0;
  const double h2a = h * h * a;
  const double den = c * c + h2a;
  return den > 0.0 ? p.alpha_max * h2a / den : 0.0;
}

// Balsara (1995, J. Comput. Phys. 121, 357) limiter:
//   f = |div v| / (|div v| + |curl v| + eps c/h),  eps = 1e-4,
// 1 in pure compression, 0 in pure shear; the pair term is Pi_ij (f_i + f_j)/2.
inline double balsara(double divv, double curl, double h, double c)
{
  const double ad = divv < 0.0 ? -divv : divv;
  const double den = ad + curl + 1.0e-4 * c / h;
  return den > 0.0 ? ad / den : 1.0;
}

}    // namespace magi

#endif
