/* MAGI-SPH physics unit: particle state checks (see state_check.h). */
#include "state_check.h"

#include <cmath>
#include <cstdio>

namespace magi {

namespace {

std::string g6(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

bool bad_density(const ParticleState &s)
{
  return !(s.rho > 0.0) || !std::isfinite(s.rho);
}

bool bad_eos(const ParticleState &s)
{
  return !s.admissible || !std::isfinite(s.e + s.p) || !(s.c >= 0.0) || !std::isfinite(s.c);
}

}    // namespace

int state_severity(const ParticleState &s)
{
  if (bad_density(s)) return 3;
  if (bad_eos(s)) return 2;
  if (!std::isfinite(s.x[0] + s.x[1] + s.x[2] + s.v[0] + s.v[1] + s.v[2])) return 1;
  return 0;
}

BadState describe_bad_state(const ParticleState &s)
{
  if (bad_density(s))
    return {"density " + g6(s.rho),
            "its density rate overshot in one step: compressed through its neighbors (lower cfl, use "
        "signal viscous, raise the viscosity) or a solid expanded far beyond its EOS's range (its "
        "sound speed, and the step, collapse)"};
  if (!s.admissible)
    return {"energy " + g6(s.e),
            "a gas with negative internal energy (pressure work in a strong expansion beyond what the "
        "viscosity and time step resolve; lower cfl)"};
  if (!std::isfinite(s.e))
    return {"energy " + g6(s.e),
            "a non-finite energy rate (a neighbor's state blew up, or particles on top of each other)"};
  if (!std::isfinite(s.p) || !(s.c >= 0.0) || !std::isfinite(s.c))
    return {"pressure " + g6(s.p) + ", sound speed " + g6(s.c),
            "its equation of state gives no finite pressure or sound speed at this density and energy "
        "(check the material's constants, or it expanded far beyond the EOS's range)"};
  return {"velocity (" + g6(s.v[0]) + " " + g6(s.v[1]) + " " + g6(s.v[2]) + ")",
          "a non-finite force: a neighbor's state blew up"};
}

}    // namespace magi
