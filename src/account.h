/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the scene's cost account of a run: what was computed, what
   activity skipped, where the time went. fix magi/leapfrog fills it and
   prints it after each run; compute magi/account gives it as a vector.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_ACCOUNT_H
#define LMP_MAGI_ACCOUNT_H

#include "lmptype.h"

#include <string>

namespace LAMMPS_NS {

struct MagiAccount {
  // the vector of compute magi/account, in this order (1-based there)
  enum { PAIRS, PAIRS_SKIPPED, UPDATES, UPDATES_SKIPPED, ACTIVE, NEAR_ATOMS, NEAR_BUILDS, TIME, PAIR, NEIGH, COMM,
         MODIFY, OUTPUT, SIZE };
  double v[SIZE];

  // the counts since the run's setup, totals over all ranks (every rank
  // calls it): the pair's pairs, the integrator's atom updates (updates,
  // of which skipped), the activity unit's flags and near lists (act may be
  // null), and LAMMPS's timers
  static MagiAccount collect(class LAMMPS *lmp, const class PairMagi &pair, const class MagiActivity *act,
                             bigint updates, bigint skipped, bigint near_builds0);
  // the printed account: the scene (materials and terms), activity, numbers
  std::string text(const std::string &scene, const class MagiActivity *act, bigint natoms) const;
};

}    // namespace LAMMPS_NS

#endif
