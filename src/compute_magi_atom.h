/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: compute magi/atom, derived per-atom quantities of the solver
   and the stored fields of atom_style magi, always current when output.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
#else

#ifndef LMP_COMPUTE_MAGI_ATOM_H
#define LMP_COMPUTE_MAGI_ATOM_H

#include "atom_vec_magi.h"
#include "compute.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeMagiAtom : public Compute {
 public:
  ComputeMagiAtom(class LAMMPS *, int, char **);
  ~ComputeMagiAtom() override;
  void init() override;
  void compute_peratom() override;
  void set_arrays(int) override;
  double memory_usage() override;

  // LAMMPS reuses per-atom values while invoked_flag says they were computed
  // on this step: a dump with dump_modify every/time, or write_dump after
  // atoms moved between ranks, then prints other steps' or other atoms'
  // values. The helper fix calls this whenever values or their order change.
  void mark_stale();

 private:
  enum Quantity { FIELD, SIGXX, SIGYY, SIGZZ, SIGXY, SIGXZ, SIGYZ, VONMISES, TEMP };
  struct Column {
    Quantity q;
    const AtomVecMagi::Field *field;    // for FIELD: the stored field
    int col;                            //   and its column (-1: a vector)
  };
  std::vector<Column> columns;
  bool need_thermal = false;    // a temp column: the pair's per-type cv and troom
  const class MagiMaterials *materials = nullptr;
  std::string id_fresh;    // ID of the helper fix
  int nmax;
  double *vector;
  double **array;
  double value(int i, const Column &c) const;
  const class MagiMaterials *thermal_materials(bool all_types);
};

}    // namespace LAMMPS_NS

#endif
#endif
