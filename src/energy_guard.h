/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the energy guard of fix magi/leapfrog (`guard energy TOL`).

   The pair terms of pair_style magi conserve energy pair by pair at the
   velocities they were evaluated with: sum_i (f_i . v_i + m_i de_i) = 0 to
   round-off when the pair is the only force (mirror images of a fixed
   plane included). Evaluated at every force evaluation, that sum is
   therefore the power of everything else: other fixes' forces (gravity,
   fix setforce, walls), moving mirror planes. Integrated in time
   (trapezoidal) it is the external work W, and

     D = E - E_ref - W,   E = sum_i m_i (v_i^2/2 + e_i),

   is what the time integration added or lost. The guard stops the run with
   an error when |D| exceeds TOL times the scale: the largest so far of
   the kinetic plus |internal| energy less |D| (what a blow-up adds is all
   D, so it does not inflate the scale; energy moving between motion and a
   released stress does) and of the energy the balance expects, |E_ref + W|. The error names the time, the energy terms and the atoms with
   the largest energy rates. Between runs (edits by set, velocity, magi/set)
   the reference follows the state (the drift carries over); atoms removed
   after leaving the box take their energy with them.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_ENERGY_GUARD_H
#define LMP_MAGI_ENERGY_GUARD_H

#include "lmptype.h"
#include "pointers.h"

namespace LAMMPS_NS {

class MagiEnergyGuard : protected Pointers {
 public:
  MagiEnergyGuard(class LAMMPS *lmp, double tolerance, int groupbit);

  // at a force evaluation, before the velocities change: the local power
  // sum f . v + m de of the group's atoms
  void force_evaluated();
  // the threads of its sums over atoms (pair_style magi/omp; 1: serial)
  int nthreads = 1;
  // at a run's setup: after force_evaluated() on the setup force, with the
  // state the run starts from
  void setup();
  // at the end of a step of size dt, at simulated time t: book the work,
  // check the drift
  void step_done(double dt, double time);
  // magi_remove_atoms_outside_box (lost_atoms.h), the energy of the atoms
  // it removes (summed as it removes them) taken out of the balance;
  // returns their number (all ranks)
  bigint remove_atoms_outside_box();

  // D / scale of the last check (0 before any)
  double drift() const { return scale > 0.0 ? (elast - eref - work) / scale : 0.0; }

  // restart: the balance, so that a continued run keeps its reference
  static constexpr int NRESTART = 6;
  void pack(double *buf) const;
  void unpack(const double *buf);

 private:
  double tol;
  int groupbit;
  bool started = false;
  double eref = 0.0;     // the reference energy
  double work = 0.0;     // the external work since the reference
  double pprev = 0.0;    // the external power at the previous force evaluation
  double ploc = 0.0;     // local power of the latest force evaluation
  double elast = 0.0;    // the energy at the last check
  double scale = 0.0;    // the largest KE + |IE| - |D| or |E_ref + W| seen

  // the group's local kinetic and internal energy (ke_ie[0], ke_ie[1])
  void local_energies(double *ke_ie) const;
  void fail(double ke, double ie, double d, double time);
};

}    // namespace LAMMPS_NS

#endif
