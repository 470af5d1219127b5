/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: compute magi/atom, derived per-atom quantities of the solver.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
#else

#ifndef LMP_COMPUTE_MAGI_ATOM_H
#define LMP_COMPUTE_MAGI_ATOM_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeMagiAtom : public Compute {
 public:
  ComputeMagiAtom(class LAMMPS *, int, char **);
  ~ComputeMagiAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  enum Quantity { PRESSURE, SOUND, SIGXX, SIGYY, SIGZZ, SIGXY, SIGXZ, SIGYZ, VONMISES, EPSP };
  std::vector<Quantity> columns;
  int nmax;
  double *vector;
  double **array;
  double value(int i, Quantity q) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
