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

 private:
  MagiLeapfrogSettings set;    // the keywords (set.law: the time-step limit)
  bigint nlost;                // atoms removed after leaving a fixed box
  int stopped;                 // this fix ended the run at tstop
  int rates_valid;             // a force evaluation has set divv (and offsets)
  bigint nupdate, nupdate_skipped;    // atom updates in this run, and those skipped
  bigint near_builds0;         // the activity unit's near-list builds at this run's setup

  MagiContinuation continuation;                  // the offsets of exact continuation
  std::unique_ptr<class MagiActivity> activity;    // null: activity off
  class PairMagi *pair;
  class FixMagiMirror *mirror;
  class AtomVecMagi *avec;

  double simulated_time() const;
  double cfl_step();
  void set_dt(double dt);
  void update_divergence();
  void print_account();
  void check_state();
};

}    // namespace LAMMPS_NS

#endif
#endif
