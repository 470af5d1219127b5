/* MAGI-SPH physics unit (no LAMMPS dependency): the time-step limit of one
   particle (report, "Time integration"). */
#ifndef MAGI_PHYSICS_TIMESTEP_H
#define MAGI_PHYSICS_TIMESTEP_H

#include "physics/viscosity.h"

#include <algorithm>
#include <cmath>

namespace magi {

// The CFL law of a run: dt = omega h / (c + |v|), the report's limit, with
// optional terms.
struct CflLaw {
  static constexpr double NO_LIMIT = 1.0e300;    // a particle that sets no limit
  double cfl = 0.3;                              // omega
  // signal viscous: the viscosity's signal speed added, as in Monaghan's
  // limit h/(c + 1.2 (alpha c + beta max mu)), with mu estimated per
  // particle as h |div v| in compression; it keeps a cold gas (c = 0) from
  // imploding in one step
  bool viscous = false;
  double alpha = 0.0, beta = 0.0;    // the viscosity's (0 when it is off)
  // wall heating is an explicit diffusion: its step limit is h^2/xi (xi
  // grows with h^2 |div v| in compression, and at the centre of an
  // implosion exceeds c h: the CFL step alone let e overshoot below 0)
  bool heat = false;
  double g1 = 0.0, g2 = 0.0;

  // The step particle i allows. speed = |v|; divv_rate = -drho/rho of the
  // last force evaluation; divv_heat = the divergence the wall heating
  // uses.
  double step(double h, double c, double speed, double divv_rate, double divv_heat) const
  {
    double denom = c + speed;
    if (viscous) denom += 1.2 * alpha * c + 1.2 * beta * h * (divv_rate < 0.0 ? -divv_rate : 0.0);
    double dt = denom > 0.0 ? cfl * h / denom : NO_LIMIT;
    if (heat) {
      const double xi = heat_diffusivity(h, c, divv_heat, g1, g2);
      if (xi > 0.0) dt = std::min(dt, cfl * h * h / xi);
    }
    return dt;
  }
};

}    // namespace magi

#endif
