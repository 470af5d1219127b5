/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: activity flags (report, "Code architecture"). Only active atoms
   (changed by some step) and the atoms within 2 h_ij of one are updated;
   pairs of two atoms outside that set are skipped, and those atoms drift
   with the material at rest. This unit owns the flags' rules, the updated
   set, the near lists and their communication. fix magi/leapfrog owns the
   unit and carries its communication; pair_style magi sees it as a
   MagiSelection.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_ACTIVITY_H
#define LMP_MAGI_ACTIVITY_H

#include "activity/near_lists.h"
#include "lmptype.h"
#include "magi_selection.h"
#include "pointers.h"

#include <vector>

namespace LAMMPS_NS {

class MagiActivity : protected Pointers, public MagiSelection {
 public:
  struct Settings {
    double vref[3] = {0.0, 0.0, 0.0};    // velocity of the material at rest
    double threshold = 0.0;              // relative change per step that activates (0: any)
    bool near = false;                   // neighbors near: lists near the active set only
  };
  // the words of "activity on ..." from iarg (at "activity"); iarg ends
  // after them
  static Settings parse(class LAMMPS *, int narg, char **arg, int &iarg);
  // owner: the fix that carries the unit's communication
  MagiActivity(class LAMMPS *, class Fix *owner, const Settings &);

  const Settings &settings() const { return set; }
  // before a run (after pair_style magi's init)
  void init();
  // at the start of a run: fresh (continuing = false), an atom is at rest
  // iff v = vref, S = 0, P = 0; continuing, the flags carry over and an
  // atom at rest is activated only if its state has departed from rest
  void classify(bool continuing);
  // before every force evaluation: ghosts get their owners' flags, the near
  // lists are rebuilt if needed, and the updated set is marked
  void prepare();

  // does this step change atom i by more than the threshold of its own
  // scales? (uses the rates of the last force evaluation)
  bool significant(int i, double dt) const;
  // has inactive atom i's state left rest by more than the threshold?
  bool departed(int i) const;
  // atom i becomes active from the next step on
  void activate(int i);
  bigint count_active() const;
  bool is_updated(int i) const { return mark[i] != 0.0; }

  // numbers for the account
  bigint near_builds() const { return near.builds(); }
  int near_atoms() const { return set.near ? near.atoms() : 0; }
  double memory_usage() const;

  // MagiSelection
  const double *updated() const override { return mark.data(); }
  bool own_lists() const override { return set.near; }
  MagiHalfList lists() const override;
  const std::vector<int> &touched() const override { return near.touched(); }

  // doubles per atom of the forward communication: the flag, and h with
  // pair_style magi smoothing density (known after init())
  int forward_size() const { return varh ? 2 : 1; }
  // communication, carried by the owning fix
  int pack_forward_comm(int, int *, double *);
  void unpack_forward_comm(int, int, double *);
  int pack_reverse_comm(int, int, double *);
  void unpack_reverse_comm(int, int *, double *);

 private:
  Settings set;
  class Fix *owner;    // carries the communication
  class PairMagi *pair;
  class AtomVecMagi *avec;
  std::vector<double> mark;    // the updated set of the last force, locals and ghosts
  std::vector<char> act_one;   // active == 1, as bytes
  std::vector<char> seed;      // the near lists' level-0 atoms (kept: rebuilt every few steps)
  MagiNearLists near;
  int rebuild;                 // an atom became active beyond the near lists' first hop
  bool varh = false;           // smoothing density: h changes every step
  int stage;
  enum { COMM_FLAGS, COMM_MARK, COMM_LEVEL };

  void dilate();
  void comm_levels();
};

}    // namespace LAMMPS_NS

#endif
