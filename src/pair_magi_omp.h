/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: pair style magi/omp, pair style magi with its loops over the
   owned atoms on the threads of LAMMPS's package omp (issue 19).
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
#else

#ifndef LMP_PAIR_MAGI_OMP_H
#define LMP_PAIR_MAGI_OMP_H

#include "pair_magi.h"

namespace LAMMPS_NS {

class PairMagiOMP : public PairMagi {
 public:
  PairMagiOMP(class LAMMPS *);

  void init_style() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
