/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: compute magi/global, the conserved totals of a group.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
#else

#ifndef LMP_COMPUTE_MAGI_GLOBAL_H
#define LMP_COMPUTE_MAGI_GLOBAL_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeMagiGlobal : public Compute {
 public:
  ComputeMagiGlobal(class LAMMPS *, int, char **);
  ~ComputeMagiGlobal() override;
  void init() override;
  void compute_vector() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
