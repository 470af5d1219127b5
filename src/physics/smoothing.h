/* MAGI-SPH physics unit (no LAMMPS dependency): the density-following
   smoothing length of pair_style magi smoothing density. */
#ifndef MAGI_PHYSICS_SMOOTHING_H
#define MAGI_PHYSICS_SMOOTHING_H

#include <cmath>

namespace magi {

// h_a = clamp(eta_a (m_a/rho_a)^(1/d), hmin, hmax) (docs/theory.md): eta is
// the particle's h in units of its own spacing (m/rho)^(1/d), constant along
// its path, so h^d rho = eta^d m is conserved and h follows the density
// exactly. Differentiated along the path this is the report-style rate
// dh/dt = -(h/(d rho)) drho/dt = +(h/d) div v, integrated without drift.
struct SmoothingLaw {
  int dim = 3;          // of the kernel
  double hmin = 0.0;    // bounds of the type (hmax > 0)
  double hmax = 0.0;

  enum Bound { INSIDE = 0, BELOW = -1, ABOVE = 1 };

  // (m/rho)^(1/d): the particle's own spacing
  double spacing(double m, double rho) const
  {
    const double v = m / rho;
    return dim == 1 ? v : dim == 2 ? std::sqrt(v) : std::cbrt(v);
  }
  // h without the bounds
  double h_free(double m, double rho, double eta) const { return eta * spacing(m, rho); }
  // eta that gives h at this mass and density (eta initial)
  double eta_of(double h, double m, double rho) const { return h / spacing(m, rho); }

  // h within [hmin, hmax]; bound: where the free value fell
  double h_of(double m, double rho, double eta, int &bound) const
  {
    const double h = h_free(m, rho, eta);
    if (h > hmax) {
      bound = ABOVE;
      return hmax;
    }
    if (h < hmin) {
      bound = BELOW;
      return hmin;
    }
    bound = INSIDE;
    return h;
  }
};

}    // namespace magi

#endif
