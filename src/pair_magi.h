/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: pair style magi, the SPH sums of the MAGI solver
   (report eqs. 19-30, 36-38) over LAMMPS half neighbor lists.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
#else

#ifndef LMP_PAIR_MAGI_H
#define LMP_PAIR_MAGI_H

#include "atom.h"
#include "atom_vec_magi.h"
#include "pair.h"
#include "physics/cell_grid.h"

#include "physics/eos.h"
#include "physics/kernel.h"
#include "physics/strength.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairMagi : public Pair {
 public:
  enum DensityMode { CONTINUITY, CONTINUITY_VOLUME, SUMMATION };

  // A reflecting plane: x[axis] = coord, material on the side 'side' (+1
  // above, -1 below). Set by fix magi/mirror.
  struct Plane {
    int axis;
    double coord;
    int side;
  };

  PairMagi(class LAMMPS *);
  ~PairMagi() override;

  void compute(int, int) override;
  void setup() override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // --- interface for fix magi/leapfrog and fix magi/mirror ---
  // Wall heating (eqs. 28-30), switched and parameterised by the integrator.
  void set_wall_heating(bool on, double g1, double g2, double eps);
  void set_planes(const std::vector<Plane> &p) { planes = p; }
  // Activity flags (report, "Code architecture"), switched by the integrator:
  // pairs of two inactive atoms are skipped; vref is the velocity of
  // material "at rest" (inactive atoms drift with it).
  void set_activity(bool on, const double *vref);
  // neighbor-list pairs since the last setup: visited, and skipped
  // because neither atom was in the updated set
  bigint pairs_computed() const { return npair_computed; }
  bigint pairs_skipped() const { return npair_skipped; }
  // the updated set of the last force evaluation (1: active or within 2h
  // of an active atom), locals and ghosts; valid until atoms are exchanged
  const double *updated() const { return actmark.data(); }
  // the mirror planes (bit k: planes[k]) whose images move against the
  // material at rest (vref normal to the plane): atoms within their reach
  // are in the updated set although at rest
  int moving_planes() const;
  // activity neighbors near (fix magi/leapfrog): the pair keeps its own half
  // list of the pairs with an atom near the active set instead of LAMMPS's.
  // near_level(i): hops from the active set at the last build (0 active,
  // 1 within half a neighbor cutoff, 2 within a list cutoff more, 3 beyond),
  // valid until atoms are exchanged. An atom that becomes active beyond
  // level 1 needs a rebuild before the next force.
  double near_level(int i) const { return near_levels[i]; }
  void request_near_rebuild() { near_rebuild = 1; }
  bigint near_builds() const { return nnear_builds; }
  int near_atoms() const { return static_cast<int>(near_ilist.size()); }
  // Pressure and sound speed of atom i from its EOS (sound speed includes the
  // elastic part for solids: c^2 = c_eos^2 + 4G/(3 rho)).
  void update_eos(int i)
  {
    const int t = atom->type[i];
    double p, c;
    const magi::Eos *m = eos[t].get();
    const double r = avec->rho[i], en = avec->e[i];
    // qualified calls of the final classes: inlined, no virtual dispatch
    switch (m->kind) {
      case magi::Eos::IDEAL_GAS:
        static_cast<const magi::IdealGasEos *>(m)->magi::IdealGasEos::evaluate(r, en, p, c);
        break;
      case magi::Eos::LINEAR:
        static_cast<const magi::LinearEos *>(m)->magi::LinearEos::evaluate(r, en, p, c);
        break;
      default:
        m->evaluate(r, en, p, c);
    }
    if (strength[t]) c = std::sqrt(c * c + strength_c2[t] / avec->rho[i]);
    avec->p[i] = p;
    avec->cs[i] = c;
  }
  // Jaumann rate dS/dt of atom i for deviatoric stress s (eqs. 35-38
  // corrected) from its velocity gradient; zero for types without strength.
  void stress_rate(int i, const double *s, double *ds) const
  {
    const int t = atom->type[i];
    if (strength[t])
      magi::jaumann_rate(avec->vgrad[i], s, shear[t], ds);
    else
      for (int k = 0; k < 6; k++) ds[k] = 0.0;
  }
  // Plastic return of eq. (39) for atom i's material, adding to epsp.
  // dt: the step the trial stress was integrated over (rate-dependent yield)
  void plastic_return(int i, double *s, double &epsp, double dt) const
  {
    const magi::Strength *m = strength[atom->type[i]].get();
    if (m && m->kind == magi::Strength::ELASTIC_PLASTIC)
      static_cast<const magi::ElasticPlasticStrength *>(m)->magi::ElasticPlasticStrength::plastic_return(
          s, epsp);
    else if (m)
      m->plastic_return(s, epsp, dt, avec->e[i]);
  }
  // does atom i's EOS describe its state (a gas: e >= 0)?
  bool admissible(int i) const { return eos[atom->type[i]]->admissible(avec->rho[i], avec->e[i]); }
  bool has_strength(int type) const { return strength[type] != nullptr; }
  bool any_strength() const { return nstrength > 0; }
  DensityMode density_mode() const { return density; }
  // alpha and beta of the viscosity, 0 when it is off
  double visc_alpha() const { return viscosity ? alpha : 0.0; }
  double visc_beta() const { return viscosity ? beta : 0.0; }
  std::string describe_materials() const;
  std::string describe_terms() const;

 protected:
  DensityMode density;
  int viscosity;
  double alpha, beta, eps_visc;
  // artificial stress (pair_style keyword; off: eps 0): Gray et al.'s eps
  // and power n, and per atom (locals and ghosts) R (6) and the spacing dp
  double astress_eps;
  int astress_n;
  double **astress;
  int nmax_astress = 0;
  enum { AS_DP = 6, AS_IWDP, AS_ON, AS_SIZE = 10 };    // R, dp, 1/W(dp, h), R != 0
  int wallheat;
  double g1, g2, eps_heat;
  int dimension;                  // of the kernel: the run's, or 1
  int kernel_dim;                 // 0 = the run's dimension, 1 = 1-D

  std::unique_ptr<magi::CubicSpline> kernel;
  std::vector<std::unique_ptr<magi::Eos>> eos;              // per type, 1..ntypes
  std::vector<std::unique_ptr<magi::Strength>> strength;    // nullptr = none
  std::vector<std::string> coeff_args;                      // for restart
  std::vector<double> htype;      // pair_coeff h (0 = per-atom h as set)
  std::vector<double> hmax;       // largest per-atom h of each type
  int nstrength;
  std::vector<double> shear, strength_c2;    // per type: G and 4G/3
  std::vector<Plane> planes;
  int activity;                   // 1: skip pairs of two inactive atoms
  double vref[3];                 // velocity of inactive material
  bigint npair_computed, npair_skipped;
  std::vector<double> actmark;    // the updated set (1) of the last force, locals and ghosts

  // neighbors near the active set (see near_level)
  int near_lists, near_rebuild;
  bigint nnear_builds;
  std::vector<double> near_levels;
  std::vector<char> near_flag, near_kind, act_one;
  std::vector<int> near_ilist, near_numneigh, near_pairs, near_touched;
  std::vector<int *> near_firstneigh;
  magi::CellGrid near_grid;
  void build_near_lists(double rlist);
  // the half list the sums run over: LAMMPS's, or the near list
  struct HalfList {
    int inum;
    const int *ilist, *numneigh;
    int *const *firstneigh;
  };
  HalfList half_list() const;

  AtomVecMagi *avec;
  // per-atom records of the pair sums: what they read (R_*) and what they
  // accumulate (A_*), one contiguous row per atom, padded to whole cache
  // lines:
  // line 1: x, h, v, m (every neighbor); line 2: P/rho^2, V, S/rho^2 (every
  // neighbor, S only with strength); line 3: rho and c (viscosity, only
  // for approaching pairs), 1/h (read for i only), e and xi (heat)
  enum { R_X = 0, R_H = 3, R_V = 4, R_M = 7, R_PR2 = 8, R_VOL = 9, R_T = 10, R_RHO = 16, R_C, R_IH, R_E,
         R_XI, R_ACT, R_IRHO, R_SIZE = 24 };
  enum { A_F = 0, A_DRHO = 3, A_DE, A_L, A_SIZE = 16 };
  double **work, **accum;
  int nmax_work;
  int comm_stage;                 // what pack/unpack (forward/reverse) moves
  enum { COMM_STATE, COMM_RHO, COMM_ACTIVE, COMM_LEVEL };

  void allocate();
  void default_settings();
  void parse_material(int itype, const std::vector<std::string> &args);
  template <int DENS, int VISC, int HEAT, int STRENGTH, int NEWTON, int MIRROR> void eval();
  template <int NEWTON, int MIRROR> void sum_density();
  void eval_dispatch();
  void dilate_activity();
  int forward_size() const;
  int reverse_size() const;
  int plane_mask(const double *x, double reach) const;
  double mirror_reach() const;
  double image_distsq(const double *xa, const double *xb, int P) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
