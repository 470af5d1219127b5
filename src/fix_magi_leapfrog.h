/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: fix magi/leapfrog, the report's variable-step leap-frog
   (eqs. 41-45) under a CFL limit, with the EOS and plastic return.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
#else

#ifndef LMP_FIX_MAGI_LEAPFROG_H
#define LMP_FIX_MAGI_LEAPFROG_H

#include "fix.h"

namespace LAMMPS_NS {

class FixMagiLeapfrog : public Fix {
 public:
  FixMagiLeapfrog(class LAMMPS *, int, char **);

  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void end_of_step() override;
  void pre_exchange() override;
  void post_run() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double compute_vector(int) override;

  // activity neighbors near: pair magi builds its own lists
  int wants_near_lists() const { return activity && near; }

 private:
  double cfl;                  // omega of the CFL limit
  int viscous_signal;          // 1: the CFL speed includes the viscous signal speed
  int centred;                 // 1: time-centred rho, e, S (2nd order); 0: as printed
  int wallheat;
  double g1, g2, eps_heat;
  double tstop;                // < 0: no stop time
  double dtmin, dtmax;         // dtmax <= 0: no cap
  bigint nlost;                // atoms removed after leaving a fixed box
  int stopped;                 // this fix ended the run at tstop
  int rates_valid;             // a force evaluation has set divv (and offsets)
  int activity;                // 1: activity flags (inactive atoms are not integrated)
  double vref[3];              // velocity of inactive material ("at rest")
  double threshold;            // relative change per step that makes an atom active (0: any)
  int account;                 // 1: print the scene's cost account after each run
  bigint nupdate, nupdate_skipped;    // atom updates in this run, and those skipped

  int near;                    // activity neighbors near: lists near the active set only
  bigint near_builds0;         // the pair's near-list builds at this run's setup

  class PairMagi *pair;
  class FixMagiMirror *mirror;
  class AtomVecMagi *avec;

  double simulated_time() const;
  double cfl_step();
  void set_dt(double dt);
  void update_divergence();
  void apply_offsets(double sign);
  void classify_activity();
  bigint count_active() const;
  void print_account();
  bool significant(int i, double dt) const;
  bool departed(int i) const;
  void activate(int i);
  void check_state();
};

}    // namespace LAMMPS_NS

#endif
#endif
