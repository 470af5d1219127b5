/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: fix magi/mirror, axis-aligned reflecting planes realised as
   mirror images in the pair sums (symmetry planes, rigid anvils).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
#else

#ifndef LMP_FIX_MAGI_MIRROR_H
#define LMP_FIX_MAGI_MIRROR_H

#include "fix.h"
#include "physics/mirror.h"

#include <vector>

namespace LAMMPS_NS {

class FixMagiMirror : public Fix {
 public:
  FixMagiMirror(class LAMMPS *, int, char **);

  int setmask() override { return 0; }
  void init() override;
  // Reflect atom i back if its drift took it across a plane (position,
  // normal velocity and half-step velocity), so particles never cross.
  void constrain(int i);
  const std::vector<magi::Plane> &plane_list() const { return planes; }

 private:
  std::vector<magi::Plane> planes;
  std::vector<bool> edge;    // "EDGE" planes: the box face at the first setup
  bool placed;               // the first setup is done: planes fixed, atoms checked

  void place(const class PairMagi *pair);
  void check_atoms(bool on_plane_refused);
};

}    // namespace LAMMPS_NS

#endif
#endif
