/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: pair style magi, the SPH sums of the MAGI solver
   (report eqs. 19-30, 36-38) over a half neighbor list.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
#else

#ifndef LMP_PAIR_MAGI_H
#define LMP_PAIR_MAGI_H

#include "material.h"
#include "neigh_list.h"
#include "pair.h"
#include "pair_records.h"
#include "pair_settings.h"

#include "physics/kernel.h"
#include "physics/mirror.h"
#include "physics/sph_pair.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairMagi : public Pair {
 public:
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

  // wall heating, eqs. 28-30 (the Noh/Monaghan artificial heat conduction)
  struct WallHeating {
    bool on;
    double g1, g2, eps;
  };

  // --- what the other MAGI styles read ---
  const MagiMaterials &materials() const { return *material; }
  magi::DensityForm density_form() const { return set.density; }
  // alpha and beta of the viscosity, 0 when it is off
  // (viscosity riemann: 1 and its shock s, the coefficients of c and of
  // the approach speed in its P* - P = rho (c + s w) w, for the CFL law)
  double visc_alpha() const { return set.riemann ? 1.0 : (set.viscosity ? set.terms.alpha : 0.0); }
  double visc_beta() const { return set.riemann ? set.terms.riemann.shock : (set.viscosity ? set.terms.beta : 0.0); }
  // formulation total: k G of the hourglass term (physics/total_lagrangian.h
  // TL.9), the largest over the atoms of the last setup; the CFL law's c
  // becomes c sqrt(1 + k G). 0 without it.
  double hourglass_stiffness() const { return set.formulation == MagiPairSettings::TOTAL ? tl_hgk : 0.0; }
  // formulation total advances rho, S and the elastic part of e itself, at
  // the force of a step (pair_magi_tl.cpp): the integrator announces the
  // step dt before that force (tl_step), leaves those fields alone, and
  // integrates only the heat rate de - tl_elastic_rate(i) of each atom
  bool total_lagrangian() const { return total(); }
  void tl_step(double dt) { tl_dt = dt; }
  double tl_elastic_rate(int i) const { return tlpow[i]; }
  // fix magi/leapfrog scheme staggered (pair_magi_stagger.cpp): the
  // integrator announces the step dt (and its group) before the force and
  // predicts the midpoint state (rhoh, eh, sh); the pair advances rho, e, S
  // of the group's atoms time-centred before its force loop.
  // stagger_init refuses the options that step does not support.
  void stagger_init() const;
  void stagger_step(double dt, int groupbit)
  {
    st_dt = dt;
    st_group = groupbit;
  }
  // the per-particle viscosity options (the switch, the Balsara limiter)
  int visc_switch() const { return set.viscosity ? set.visc_switch : 0; }
  bool balsara() const { return set.viscosity && set.balsara; }
  const magi::ViscositySwitch &switch_params() const { return set.vswitch; }
  WallHeating wall_heating() const
  {
    return {set.wallheat != 0, set.terms.g1, set.terms.g2, set.terms.eps_heat};
  }
  // the planes of fix magi/mirror (their one owner, which sets them at
  // every init) and how far from a plane a particle sees its images
  void set_planes(const std::vector<magi::Plane> &p) { mirror.planes = p; }
  const magi::MirrorPlanes &mirror_planes() const { return mirror; }
  // the planes of the run a restart file came from (empty otherwise)
  const std::vector<magi::Plane> &restart_planes() const { return planes_read; }
  double mirror_reach() const;
  // the force along each plane's normal that its images exerted on this
  // rank's atoms in the last force evaluation (MirrorPlanes::tally)
  const double *image_normal_force() const { return image_fn; }
  // neighbor-list pairs since the last setup: visited with an updated atom,
  // and skipped because neither atom was in the updated set
  bigint pairs_computed() const { return npair_computed; }
  bigint pairs_skipped() const { return npair_skipped; }
  // smoothing density (variable h): its settings, the kernel dimension and
  // each type's largest h (the bound that sets the ghost cutoff)
  bool variable_h() const { return set.smoothing == MagiPairSettings::DENSITY; }
  // neighbor multi with collection/interval (variable h): an atom's class is
  // its support (atom->radius holds half the support, h for the cubic, at
  // every build), a pair's radius_i + radius_j
  double atom2cut(int i) override;
  double radii2cut(double r1, double r2) override { return r1 + r2; }
  const MagiPairSettings &settings() const { return set; }
  int kernel_dimension() const { return dimension; }
  // the run's kernel (set by init_style), its support in units of h
  const magi::Kernel &kernel_of() const { return kernel; }
  const std::vector<double> &h_bounds() const { return hcap; }
  // materials and terms, for the scene account
  std::string describe() const;
  // the threads of the per-atom work (the pair's loops, the integrator's):
  // 1 for magi, package omp's count for magi/omp (pair_magi_omp.h); the
  // total-Lagrangian path runs on one
  int threads() const { return total() ? 1 : nthreads_run; }

 protected:
  MagiPairSettings set;    // the pair_style keywords
  int dimension;           // of the kernel: the run's, or 1
  magi::Kernel kernel{magi::KernelType::CUBIC, 3};
  std::unique_ptr<MagiMaterials> material;
  std::vector<double> hmax;    // largest per-atom h of each type
  std::vector<double> hcap;    // smoothing density: largest h each type may reach
  magi::MirrorPlanes mirror;
  std::vector<magi::Plane> planes_read;    // from a restart file
  double image_fn[3];                      // image_normal_force()
  std::vector<double> nneigh;              // neighbors within the support (setup check)
  // the activity unit, when fix magi/leapfrog has activity on (else null):
  // the updated set, and maybe the half list
  const class MagiSelection *selection;
  bigint npair_computed, npair_skipped;

  class AtomVecMagi *avec;
  MagiPairRecords records;    // what the pair sums read and accumulate
  int comm_stage;    // what pack/unpack (forward/reverse) moves
  enum {
    COMM_STATE,
    COMM_RHO,
    COMM_COUNT,
    COMM_GRAD,
    COMM_MATRIX,
    COMM_TL_REF,
    COMM_TL_SUM,
    COMM_TL_QF,
    COMM_TL_VH,
    COMM_TL_T
  };
  // viscosity riemann: the gradients of v and P of every atom (grec::),
  // summed before the force loop (pair_magi_eval_riemann.cpp)
  double **rgrad = nullptr;
  int nmax_rgrad = 0;
  // its columns in use: grec::SIZE, with strength grec::SIZE_SOLID (the spin)
  int rgrad_size() const { return material->count_strength() ? magi::grec::SIZE_SOLID : magi::grec::SIZE; }
  // gradient corrected: M of every atom (6, symmetric), pair_magi_gradient.cpp
  double **mgrad = nullptr;
  int nmax_mgrad = 0;

  // formulation total (pair_magi_tl.cpp): per atom the sums of pass 1 (M,
  // the raw F and Fdot, the reference-pair count; with fit quadratic its
  // moments and raw sums after them) and the records of pass 2 (Q = P L0,
  // or R = P C of the fit, F, rho, c); periodic_ref: X0 differences by the
  // minimum image; tlpow: the elastic power V0 P : Fdot / m of the last force
  static constexpr int TS_M = 0, TS_A = 9, TS_B = 18, TS_C = 27, TS_N = 36;
  static constexpr int TS_QM = 37, TS_QA = TS_QM + 45, TS_QB = TS_QA + 27, TS_QC = TS_QB + 27;
  static constexpr int TL_SUM_LINEAR = 37, TL_SUM_QUADRATIC = TS_QC + 27;
  static constexpr int TQ_Q = 0, TQ_F = 27, TQ_RHO = 36, TQ_C = 37, TL_QF = 38;
  bool tl_quadratic() const { return set.tl_fit == MagiPairSettings::FIT_QUADRATIC; }
  int tl_nsum() const { return tl_quadratic() ? TL_SUM_QUADRATIC : TL_SUM_LINEAR; }
  // the columns of Q (or R) that travel: 9, or 3 x nb of the fit
  int tl_nq() const { return tl_quadratic() ? 3 * (dimension == 3 ? 9 : 5) : 9; }
  // one side's share of a pass-1 pair in its sums s (a real pair's two
  // sides and an image's owner add the same products): M, A, B and, with
  // step, C of the separations D, d, dv, dvh against the kernel gradient g,
  // weighted by the other side's V0; with fit quadratic the moment (weight
  // wm) and the fits (weight wf) of the basis P (nb terms)
  static void tl_add_side(const double *D, const double *d, const double *dv, const double *dvh,
                          const double *g, double v0, bool step, double *s);
  static void tlq_add_side(const double *P, int nb, double wm, double wf, const double *d, const double *dv,
                           const double *dvh, bool step, double *s);
  int nsum_tl = 0;
  double **tlsum = nullptr, **tlqf = nullptr, *tlpow = nullptr;
  double tl_dt = 0.0;    // the step the next force advances over (0: none)
  int nmax_tl = 0;
  bool periodic_ref = false;
  double tl_hgk = 0.0;    // k G of TL.9 (hourglass_stiffness)
  void hourglass_setup();
  bool total() const { return set.formulation == MagiPairSettings::TOTAL; }
  void init_total();
  void setup_total();
  void compute_total();
  void advance_total(int i, double dt, const double *Fdoth, const double *F);
  void grow_total();
  bool reference_pair(int i, int j, double *D, double &R, double &hij) const;
  // fn(i, j, D, R, hij) for every pair of the half list inside the
  // reference support (reference_pair): the walk of the TL passes
  template <class F> void for_each_reference_pair(F &&fn) const
  {
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int *jlist = list->firstneigh[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        double D[3], R, hij;
        if (reference_pair(i, j, D, R, hij)) fn(i, j, D, R, hij);
      }
    }
  }
  template <int NEWTON> void total_sums();
  template <int NEWTON> void total_forces();
  // the images in fix magi/mirror's planes (pair_magi_tl_image.cpp)
  bool image_pair(int o, int s, int P, double *Xs, double *xs, double *D, double &R, double &hij) const;
  void for_each_image(const std::function<void(int, int, int)> &fn);
  // hgform potential (pair_magi_tl_hourglass.cpp): per owned atom P,
  // Fdot, the correction (L0, or C of the fit) and T of TLH between the
  // passes; M of TLH.1 per type
  static constexpr int TX_P = 0, TX_FDOT = 9, TX_CORR = 18, TX_T = 45, TL_AUX = 54;
  double **tlaux = nullptr;
  std::vector<double> tl_hgmod;
  bool hg_potential() const
  {
    return set.hgform == MagiPairSettings::HG_POTENTIAL && set.hourglass > 0.0;
  }
  void hourglass_potential(bool newton);
  void total_image_hourglass_potential(bool newton);
  void total_image_sums(bool newton, bool step);
  void total_image_hourglass_tensor(bool newton);
  void total_image_forces(bool newton);
  double tl_pair_dissipation(int a, int b, const double *Fb, const double *D, double R, double hij, const double *dx,
                             const double *vij, double w, double *fp) const;

  // scheme staggered: the announced step, its group, the state of step n
  // of the owned atoms and the midpoint positions (pair_magi_stagger.cpp)
  double st_dt = 0.0;
  int st_group = 1;
  double **st_save = nullptr, **st_xmid = nullptr;
  int nmax_st = 0;
  void stagger_advance();

  // pair_style magi/omp: the threads of the pair's loops (1: serial) and
  // their private accumulators
  int nthreads_run = 1;
  // the block loops' instruction set (simd_level.h), set in init_style
  int simd_level = 0;
  bool omp_clear = false;    // package omp clears the forces (not all rates)
  // the force loop's (acc::SIZE columns) and the summation pass's (one):
  // apart, so that neither reallocates when the other runs
  std::unique_ptr<class MagiThreadAccum> thr_accum, thr_rho;
  // the threads for a loop over n owned atoms: one for small loops
  int threads_for(int n) const { return n >= 4 * nthreads_run ? nthreads_run : 1; }

  void allocate();
  template <int DENS, int VISC, int HEAT, int STRENGTH, int NEWTON, int MIRROR, int CORR = 0> void eval();
  template <int NEWTON, int MIRROR> void sum_density();
  void eval_dispatch();             // pair_magi_eval.cpp
  void eval_dispatch_particle();    // pair_magi_eval_particle.cpp
  void eval_dispatch_riemann();     // pair_magi_eval_riemann.cpp
  void eval_dispatch_corrected();   // gradient corrected/forces: pair_magi_eval_corrected.cpp
  // viscosity riemann: the gradients into the records, ghosts' included
  template <int NEWTON, int MIRROR> void riemann_gradients(const struct MagiHalfList &hl);
  void reflect_vector(int P, double *u) const;    // in the planes of P (pair_magi_eval.h)
  // the half list of this force evaluation: the activity unit's own lists
  // (neighbors near) or LAMMPS's
  struct MagiHalfList half_list() const;
  // gradient corrected: L M^{-1} for the owned atoms (pair_magi_gradient.cpp)
  template <int NEWTON, int MIRROR> void gradient_matrix();
  void correct_gradient();
  // gradient corrected/forces: M^-1 of every atom, ghosts' included, into
  // the records' MINV slots before the force loop; the options it refuses
  void corrected_inverse();
  void check_gradient();
  // the velocity gradient is accumulated (strength, the Balsara limiter)
  bool gradient_on() const;
  int forward_size() const;
  int reverse_size() const;
  void count_neighbors();
};

}    // namespace LAMMPS_NS

#endif
#endif
