/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: fix magi/leapfrog, the report's variable-step leap-frog
   (eqs. 41-45) under a CFL limit, with the EOS and plastic return.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
#else

#ifndef LMP_FIX_MAGI_LEAPFROG_H
#define LMP_FIX_MAGI_LEAPFROG_H

#include "account.h"
#include "continuation.h"
#include "fix.h"
#include "leapfrog_settings.h"
#include "step_control.h"


#include <memory>

namespace LAMMPS_NS {

class FixMagiLeapfrog : public Fix {
 public:
  FixMagiLeapfrog(class LAMMPS *, int, char **);
  ~FixMagiLeapfrog() override;

  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void setup_pre_force(int) override;
  void setup_pre_neighbor() override;
  void setup_post_neighbor() override;
  void pre_neighbor() override;
  void post_neighbor() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void pre_force(int) override;
  void final_integrate() override;
  void end_of_step() override;
  void pre_exchange() override;
  void post_run() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double compute_vector(int) override;
  void *extract(const char *, int &) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // the scene's cost account of this run (compute magi/account)
  MagiAccount account() const;
  // the time step and the end time; magi/run sets its goal there
  MagiStepControl &step_control() { return step; }
  // magi/run: no account after each of its LAMMPS runs, one at its end
  void hold_account();
  void release_account(bool print);

 private:
  MagiLeapfrogSettings set;    // the keywords (set.law: the time-step limit)
  bigint nlost;                // atoms removed after leaving a fixed box
  int stopped;                 // this fix ended the run early at its end time
  bool held = false;           // magi/run holds the account (hold_account)
  double held_times[MagiAccount::SIZE - MagiAccount::TIME] = {};    // LAMMPS's times of its runs
  int rates_valid;             // a force evaluation has set divv (and offsets)
  bigint nupdate, nupdate_skipped;    // atom updates in this run, and those skipped
  bigint near_builds0;         // the activity unit's near-list builds at this run's setup

  MagiContinuation continuation;                  // the offsets of exact continuation
  MagiStepControl step;                           // the time step and the end time
  std::unique_ptr<class MagiActivity> activity;    // null: activity off
  std::unique_ptr<class MagiSmoothing> smoothing;  // null: fixed h
  std::unique_ptr<class MagiEnergyGuard> guard;    // null: guard off
  std::unique_ptr<class MagiViscositySwitch> vswitch;    // null: no viscosity switch or limiter
  class PairMagi *pair;
  class FixMagiMirror *mirror;
  class AtomVecMagi *avec;

  void update_divergence();
  // the centred scheme's sweeps on plain arrays (leapfrog_sweep.cpp)
  bool sweeps_apply() const;
  bigint sweep_predict(int nthr, double dt);
  void sweep_correct(int nthr, double dt);
  void print_account();
  bool account_wanted() const;
  void check_state();
};

}    // namespace LAMMPS_NS

#endif
#endif
