/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: fix magi/leapfrog, the report's variable-step leap-frog
   (eqs. 41-45) under a CFL limit, with the EOS and plastic return.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
#else

#ifndef LMP_FIX_MAGI_LEAPFROG_H
#define LMP_FIX_MAGI_LEAPFROG_H

#include "fix.h"
#include "physics/cell_grid.h"

#include <vector>

namespace LAMMPS_NS {

class FixMagiLeapfrog : public Fix {
 public:
  FixMagiLeapfrog(class LAMMPS *, int, char **);
  ~FixMagiLeapfrog() override;

  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void end_of_step() override;
  void pre_exchange() override;
  void pre_neighbor() override;
  void setup_pre_neighbor() override { pre_neighbor(); }
  void post_run() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double compute_vector(int) override;

  // the reach levels of activity include travel with their atoms
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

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

  // activity include G: the fix keeps group G (atom_modify first G,
  // neigh_modify include G) to the atoms whose pairs the next steps can
  // need, so LAMMPS builds neighbor lists only for them
  int include_group, include_bit;
  double *level;               // per atom: kernel-support hops from the active set
  std::vector<char> flag;      // scratch: atoms of the previous hop
  magi::CellGrid grid;
  int comm_stage;              // what pack_forward_comm sends
  bigint nrebuild_forced;      // reneighborings requested because the active set outgrew G
  int outgrown;                // this step activated an atom outside G's core
  void select_include_group(bool all);
  void check_include_reach();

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
