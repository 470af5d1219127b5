/* MAGI-SPH physics unit (no LAMMPS dependency): is a particle's state
   physical? The integrator checks every particle after every step and
   stops the run with an error that names the worst one, so that garbage
   does not spread through its neighbors. */
#ifndef MAGI_PHYSICS_STATE_CHECK_H
#define MAGI_PHYSICS_STATE_CHECK_H

#include <string>

namespace magi {

struct ParticleState {
  double rho, e, p, c;
  const double *x, *v;
  bool admissible;    // its EOS describes (rho, e) (a gas: e >= 0)
};

// How bad a state is, the root of the trouble ranking highest: 0 fine, 1 a
// non-finite position or velocity (its neighbors' fault, usually), 2 a bad
// EOS state (inadmissible, or non-finite e, P or c < 0), 3 a non-positive or
// non-finite density.
int state_severity(const ParticleState &s);

// What is wrong with a state of severity > 0 ("density -0.24") and the
// likely cause, for the error message.
struct BadState {
  std::string what, cause;
};
BadState describe_bad_state(const ParticleState &s);

}    // namespace magi

#endif
