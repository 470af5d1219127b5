/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: fix magi/mirror, reflecting planes realised as mirror images
   in the pair sums (symmetry planes, rigid anvils, moving or inclined
   rigid plates).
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

  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  // Reflect atom i back if its drift took it across a plane (position,
  // normal velocity and half-step velocity, about the plane's velocity),
  // so particles never cross.
  void constrain(int i);
  const std::vector<magi::Plane> &plane_list() const { return planes; }

 private:
  std::vector<magi::Plane> planes;    // where they are now
  std::vector<double> origin;         // n.x = origin + w (t - t0)
  std::vector<bool> edge;             // "EDGE" planes: the box face at the first setup
  bool placed;                        // the first setup is done: planes fixed, atoms checked
  bool moving;                        // some plane has w != 0
  double t0;                          // simulated time of the first setup
  bigint synced;                      // the step the planes were last moved to
  double work;                        // done by the moving planes on the material
  double power;                       // at the last force evaluation
  double bounce_work;                 // of the reflections on this rank since the last sum
  class PairMagi *pair;

  void parse_plane(int narg, char **arg, int &iarg);
  void check_orthogonal();
  void place();
  void sync();
  double simulated_time() const;
  double wall_power();
  void check_atoms(bool on_plane_refused);
};

}    // namespace LAMMPS_NS

#endif
#endif
