/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the leap-frog's per-atom sweeps of the centred scheme (fix
   magi/leapfrog), on plain arrays, for the common case: every atom of the
   group updated (no activity flags), no failure models, no mirror planes,
   the updated-Lagrangian pair. The fix's general loop tests these
   options per atom; here they are decided once per sweep, and every
   field is a flat array the compiler keeps in registers (the general
   loop runs as an OpenMP outlined function, which reloads them per atom).
   The operations and their order are the general loop's, so the values
   are the same bits (tests/cpp/test_leapfrog_sweep.cpp).
------------------------------------------------------------------------- */

#ifndef MAGI_PHYSICS_LEAPFROG_SWEEP_H
#define MAGI_PHYSICS_LEAPFROG_SWEEP_H

#include "physics/strength.h"

namespace magi {

// The fields of a sweep: per atom (3 values for x, v, vhalf, f; 6 for s
// and sh, xx yy zz xy xz yz; 9 for the velocity gradient, row major) and
// per type (shear modulus; solid: the type has a strength model).
struct LeapfrogFields {
  double *x, *v, *vhalf;
  const double *f, *rmass;
  const int *mask, *type;
  int *active;
  double *rho, *e, *rhoh, *eh;
  const double *drho, *de, *damage;
  double *s, *sh;
  const double *vgrad;
  const double *shear;
  const bool *solid;
};

// The Jaumann rate of atom i (MagiMaterials::stress_rate without damage
// models): zero for a type without strength or a failed atom.
inline void sweep_stress_rate(const LeapfrogFields &a, int i, const double *s, double *ds)
{
  const int t = a.type[i];
  if (a.solid[t] && a.damage[i] < 1.0)
    jaumann_rate(a.vgrad + 9 * i, s, a.shear[t], ds);
  else
    for (int k = 0; k < 6; k++) ds[k] = 0.0;
}

// Before the force (eqs. 41, 43-45): the half kick, the drift, the full
// step estimate of v for the rates, the half-step values of rho, e, S
// and their forward steps, for the group's atoms lo..hi-1. RHO: the
// density advances (continuity); STRENGTH: some type has strength.
// Returns the number of group atoms.
template <bool RHO, bool STRENGTH>
int predict_centred(const LeapfrogFields &a, int groupbit, int lo, int hi, double dt)
{
  const double dth = 0.5 * dt;
  // the fields in locals: the stores below cannot change them
  double *x = a.x, *v = a.v, *vh = a.vhalf, *rho = a.rho, *e = a.e, *rhoh = a.rhoh, *eh = a.eh;
  const double *f = a.f, *rmass = a.rmass, *drho = a.drho, *de = a.de;
  const int *mask = a.mask;
  int *active = a.active, n = 0;
  for (int i = lo; i < hi; i++) {
    if (!(mask[i] & groupbit)) continue;
    n++;
    if (active[i] == 2) active[i] = 1;
    const double im = 1.0 / rmass[i];
    for (int k = 0; k < 3; k++) {
      const int c = 3 * i + k;
      const double acc = f[c] * im;
      vh[c] = v[c] + dth * acc;
      x[c] += dt * vh[c];
      v[c] = vh[c] + dth * acc;
    }
    rhoh[i] = rho[i] + dth * drho[i];
    eh[i] = e[i] + dth * de[i];
    if (RHO) rho[i] += dt * drho[i];
    e[i] += dt * de[i];
    if (STRENGTH) {
      double *s = a.s + 6 * i, *sh = a.sh + 6 * i, ds[6];
      sweep_stress_rate(a, i, s, ds);
      for (int k = 0; k < 6; k++) {
        sh[k] = s[k] + dth * ds[k];
        s[k] += dt * ds[k];
      }
    }
  }
  return n;
}

// After the force: the second half kick and the time-centred rho, e, S
// from the half-step values and the new rates.
template <bool RHO, bool STRENGTH>
void correct_centred(const LeapfrogFields &a, int groupbit, int lo, int hi, double dt)
{
  const double dth = 0.5 * dt;
  double *v = a.v, *rho = a.rho, *e = a.e;
  const double *vh = a.vhalf, *f = a.f, *rmass = a.rmass, *rhoh = a.rhoh, *eh = a.eh;
  const double *drho = a.drho, *de = a.de;
  const int *mask = a.mask;
  for (int i = lo; i < hi; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double im = 1.0 / rmass[i];
    for (int k = 0; k < 3; k++) v[3 * i + k] = vh[3 * i + k] + dth * f[3 * i + k] * im;
    if (RHO) rho[i] = rhoh[i] + dth * drho[i];
    e[i] = eh[i] + dth * de[i];
    if (STRENGTH) {
      double *s = a.s + 6 * i, ds[6];
      const double *sh = a.sh + 6 * i;
      sweep_stress_rate(a, i, s, ds);
      for (int k = 0; k < 6; k++) s[k] = sh[k] + dth * ds[k];
    }
  }
}

}    // namespace magi

#endif
