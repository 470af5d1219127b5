/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the internal helper fix of compute magi/atom (style
   MAGI/ATOM/FRESH, created and deleted by the compute). LAMMPS gives a
   compute no call when a step ends or atoms move; a fix it does. This one
   is told of both (end of every step; atoms copied, sent, received or
   grown) and marks the compute's values stale, so the next dump or
   reduction recomputes them.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_MAGI_ATOM_FRESH_H
#define LMP_FIX_MAGI_ATOM_FRESH_H

#include "fix.h"

#include <functional>

namespace LAMMPS_NS {

class FixMagiAtomFresh : public Fix {
 public:
  FixMagiAtomFresh(class LAMMPS *, int, char **);
  ~FixMagiAtomFresh() override;

  int setmask() override;
  void end_of_step() override { stale(); }
  void grow_arrays(int) override { stale(); }
  void copy_arrays(int, int, int) override { stale(); }
  void set_arrays(int) override { stale(); }
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;

  // the owner (compute magi/atom) and what it does when its values go stale
  const void *owner = nullptr;
  std::function<void()> on_stale;

 private:
  void stale()
  {
    if (on_stale) on_stale();
  }
};

}    // namespace LAMMPS_NS

#endif
