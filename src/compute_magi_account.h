/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: compute magi/account, the scene's cost account of the run as
   numbers (the account fix magi/leapfrog prints after each run).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
#else

#ifndef LMP_COMPUTE_MAGI_ACCOUNT_H
#define LMP_COMPUTE_MAGI_ACCOUNT_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeMagiAccount : public Compute {
 public:
  ComputeMagiAccount(class LAMMPS *, int, char **);
  ~ComputeMagiAccount() override;
  void init() override;
  void compute_vector() override;

 private:
  class FixMagiLeapfrog *fix;
};

}    // namespace LAMMPS_NS

#endif
#endif
