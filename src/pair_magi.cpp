/* ----------------------------------------------------------------------
   MAGI-SPH: pair style magi.

   The SPH sums of the MAGI solver for one force evaluation: density rate
   (eq. 19 or 24) or summation density (eq. 23), acceleration, specific
   energy rate and velocity gradient. The pair terms are physics/sph_pair.h,
   the mirror images physics/mirror.h, the materials material.h; this file
   holds the settings and the communication; the neighbor loop of the
   force evaluation is pair_magi_eval.h, the summation density's
   pair_magi_sum.cpp.
------------------------------------------------------------------------- */

#include "pair_magi.h"
#include "simd_level.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "magi_selection.h"
#include "memory.h"
#include "mirror_restart.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "setup_checks.h"
#include "smoothing.h"
#include "thread_accum.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace magi;

/* ---------------------------------------------------------------------- */

PairMagi::PairMagi(LAMMPS *lmp) : Pair(lmp), set(lmp), records(lmp)
{
  single_enable = 0;
  restartinfo = 1;
  manybody_flag = 0;
  comm_forward = 0;
  comm_reverse = 0;

  material = std::make_unique<MagiMaterials>(lmp);
  thr_accum = std::make_unique<MagiThreadAccum>(lmp);
  thr_rho = std::make_unique<MagiThreadAccum>(lmp);
  dimension = 3;
  avec = nullptr;
  selection = nullptr;
  comm_stage = COMM_STATE;
  npair_computed = npair_skipped = 0;
  image_fn[0] = image_fn[1] = image_fn[2] = 0.0;
}

/* ---------------------------------------------------------------------- */

PairMagi::~PairMagi()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  memory->destroy(rgrad);
  memory->destroy(mgrad);
  memory->destroy(tlsum);
  memory->destroy(tlaux);
  memory->destroy(tlqf);
  memory->destroy(tlpow);
  memory->destroy(st_save);
  memory->destroy(st_xmid);
}

/* ---------------------------------------------------------------------- */

void PairMagi::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  // Materials are per type and cross-type pairs need no coefficients, so
  // every pair counts as set; the material table's init() checks that each
  // type with atoms has a material and names the one that does not.
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 1;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  material->allocate(n);
  hmax.assign(n + 1, 0.0);
}

/* ----------------------------------------------------------------------
   pair_style magi keywords (pair_settings.cpp)
------------------------------------------------------------------------- */

void PairMagi::settings(int narg, char **arg)
{
  // allocated here already so that a type without pair_coeff gets the
  // named error of init_style() rather than a generic one
  if (!allocated && domain->box_exist) allocate();
  set.parse(narg, arg);
  material->set_support(Kernel::support_of(set.kernel));
}

/* ----------------------------------------------------------------------
   pair_coeff I J [h value] eos STYLE args [strength STYLE args]
   materials are per type: only I == J pairs are set; cross-type pairs use
   each particle's own material
------------------------------------------------------------------------- */

void PairMagi::coeff(int narg, char **arg)
{
  if (narg < 2) utils::missing_cmd_args(FLERR, "pair_coeff magi", error);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds_typelabel(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, lmp, Atom::ATOM);
  utils::bounds_typelabel(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, lmp, Atom::ATOM);
  if (ilo != jlo || ihi != jhi)
    error->all(FLERR,
               "pair_coeff magi {} {}: materials are per atom type, give the same type (range) "
               "twice; pairs of different types need no pair_coeff",
               arg[0], arg[1]);

  std::vector<std::string> args(arg + 2, arg + narg);
  for (int i = ilo; i <= ihi; i++) material->parse(i, args);
}

/* ---------------------------------------------------------------------- */

void PairMagi::init_style()
{
  avec = dynamic_cast<AtomVecMagi *>(atom->avec);
  if (!avec) error->all(FLERR, "pair_style magi requires atom_style magi, not {}", atom->get_style());
  // every atom's material is the pair's: no sub-style of a hybrid
  if (force->pair != this)
    error->all(FLERR, "pair_style magi cannot be a sub-style of pair_style {}: use pair_style magi alone",
               force->pair_style);
  if (force->ftm2v != 1.0)
    error->all(FLERR,
               "pair_style magi: units {} not supported; use units with force = mass * "
               "acceleration (lj, si, cgs, micro, nano)",
               update->unit_style);
  if (domain->dimension == 2 && domain->zperiodic == 0)
    error->all(FLERR, "pair_style magi in 2d needs a periodic z dimension");
  dimension = domain->dimension;
  if (set.kernel_dim == 1) {
    // 1-D SPH: particles on one line along x of a 2d box, 1-D kernel
    magi_check_line(lmp);
    dimension = 1;
  }
  kernel = Kernel(set.kernel, dimension);
  set.terms.kernel = &kernel;

  // the rates need the velocities of ghost atoms
  comm->ghost_velocity = 1;

  if (!allocated) allocate();
  omp_clear = modify->get_fix_by_id("package_omp") != nullptr;    // as Verlet::init
  material->init();
  set.check_conduction(material->count_strength());

  // smoothing lengths: pair_coeff h overrides the per-atom values of a
  // type; with variable h only as the initial h (an atom without eta yet)
  const bool var = variable_h();
  magi_type_smoothing(lmp, *material, var, hmax);
  magi_check_atoms(lmp, *material, set.terms);
  magi_check_integrator(lmp);
  magi_check_smoothing(lmp, set, *material);
  if (var) magi_smoothing_bounds(lmp, *material, hmax, hcap);

  // fix magi/mirror sets the planes in its init(), which follows this one;
  // a fix that was removed leaves nothing behind
  mirror.planes.clear();

  // the activity unit of fix magi/leapfrog, if activity is on; with its own
  // lists (neighbors near) the pair requests none (LAMMPS would list every
  // atom, at rest or not)
  selection = nullptr;
  for (const auto &f : modify->get_fix_list()) {
    int dim = 0;
    if (void *p = f->extract("magi/selection", dim)) selection = static_cast<MagiSelection *>(p);
  }
  check_gradient();    // pair_magi_gradient.cpp
  set.check_riemann(material->count_strength(), selection != nullptr);
  if (total()) init_total();    // pair_magi_tl.cpp
  simd_level = magi::simd_run_level(set.simd);
  comm_forward = forward_size();
  comm_reverse = reverse_size();
  // variable h: a size list, radius = half the support, radius_i + radius_j
  // + skin; with neighbor multi and collection/interval, classes by support
  finitecutflag = var ? 1 : 0;
  if (!selection || !selection->own_lists()) neighbor->add_request(this, var ? NeighConst::REQ_SIZE : 0);
}

/* ---------------------------------------------------------------------- */

double PairMagi::atom2cut(int i) { return 2.0 * atom->radius[i]; }

double PairMagi::init_one(int i, int j)
{
  // kernel support is support() h; the pair's h is the mean of the two
  // particles' h. Variable h: the largest support the bounds allow (hence
  // the ghost cutoff)
  if (variable_h()) return 0.5 * kernel.support() * (hcap[i] + hcap[j]);
  return kernel.support() * std::max(hmax[i], hmax[j]);
}

// doubles per atom of the state forward communication
int PairMagi::forward_size() const
{
  const int state = 4 + (material->count_strength() ? 6 : 0) + (set.wallheat ? 1 : 0) + (variable_h() ? 1 : 0) +
      (visc_switch() ? 1 : 0) + (balsara() ? 1 : 0);
  // formulation total: also Q and F (TL_QF); viscosity riemann: also the
  // gradients (rgrad_size())
  if (total()) return std::max(state, std::max(tl_nq() + TL_QF - TQ_F, 4));
  return set.riemann ? std::max(state, rgrad_size()) : state;
}

bool PairMagi::gradient_on() const
{
  return material->count_strength() > 0 || set.visc_form() == VISC_BALSARA;
}

// doubles per atom of the reverse communications: the velocity gradient
// (strength), summation density's partial sums, the neighbor counts
MagiHalfList PairMagi::half_list() const
{
  if (selection && selection->own_lists()) return selection->lists();
  return {list->inum, list->ilist, list->numneigh, list->firstneigh};
}

int PairMagi::reverse_size() const
{
  // at least 1: the neighbor count of the setup check
  if (total()) return std::max(9, tl_nsum());
  return std::max(gradient_on() ? 9 : 0, set.riemann ? rgrad_size() : 1);
}

/* ----------------------------------------------------------------------
   before a run's setup force (the integrator has set P and c): the checks
   that need the planes and the neighbor lists
------------------------------------------------------------------------- */

void PairMagi::setup()
{
  npair_computed = npair_skipped = 0;
  if (!planes_read.empty() && mirror.empty())
    error->all(FLERR, "pair_style magi: re-issue fix magi/mirror: the restart file's run had {} mirror plane(s), this one none",
               planes_read.size());
  magi_check_states(lmp, *material);
  if (total()) setup_total();    // pair_magi_tl.cpp
  // with the activity unit's own lists there is no LAMMPS list to count
  // on; a run of 0 steps only evaluates (isolated atoms there are by design)
  if ((!selection || !selection->own_lists()) && update->nsteps > 0) {
    count_neighbors();
    magi_check_neighbors(lmp, nneigh, kernel, *std::max_element(hmax.begin(), hmax.end()));
  }
}

/* ----------------------------------------------------------------------
   neighbors within the kernel support of every owned atom (images not
   counted), from the half list; ghosts' counts go to their owners
------------------------------------------------------------------------- */

void PairMagi::count_neighbors()
{
  double **x = atom->x;
  const double *h = avec->h;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const double s2 = kernel.support() * kernel.support();
  nneigh.assign(atom->nmax, 0.0);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double hij = 0.5 * (h[i] + h[j]);
      if (dx * dx + dy * dy + dz * dz >= s2 * hij * hij) continue;
      nneigh[i] += 1.0;
      if (j < nall && (force->newton_pair || j < nlocal)) nneigh[j] += 1.0;
    }
  }
  if (force->newton_pair) {
    comm_stage = COMM_COUNT;
    comm->reverse_comm(this, 1);
    comm_stage = COMM_STATE;
  }
}

/* ----------------------------------------------------------------------
   how far from a plane a particle can see its images: the largest support
------------------------------------------------------------------------- */

double PairMagi::mirror_reach() const
{
  double hmax_all = 0.0;
  for (double hm : variable_h() ? hcap : hmax) hmax_all = std::max(hmax_all, hm);
  return kernel.support() * hmax_all;
}

/* ---------------------------------------------------------------------- */

void PairMagi::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // package omp: Verlet leaves the clearing to fix package_omp, which
  // clears f and drho only; de and the velocity gradient are cleared here,
  // each thread its range of the atoms (a serial clear of the gas's 72,000
  // atoms and ghosts was 8 MB a step outside the threaded work)
  if (omp_clear) {
    const int n = atom->nlocal + (force->newton_pair ? atom->nghost : 0), nthr = threads_for(n);
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthr) if (nthr > 1)
#endif
    {
      int lo, hi;
      MagiThreadAccum::range(magi_thread_id(), nthr, n, lo, hi);
      if (hi > lo) avec->force_clear(lo, sizeof(double) * (hi - lo));
    }
  }

  if (total()) {
    comm_stage = COMM_STATE;
    comm->forward_comm(this);
    compute_total();    // pair_magi_tl.cpp
    return;
  }
  // ghosts get the fields that changed since borders (rho, e, p, c, [S],
  // [divv], [h], [alpha], [balsara])
  // scheme staggered: rho, e, S advance to the step's end first
  // (pair_magi_stagger.cpp), then the ghosts get them here
  if (st_dt > 0.0) stagger_advance();
  comm_stage = COMM_STATE;
  comm->forward_comm(this);

  if (set.density == SUMMATION) {
    const bool m = !mirror.empty();
    if (force->newton_pair)
      m ? sum_density<1, 1>() : sum_density<1, 0>();
    else
      m ? sum_density<0, 1>() : sum_density<0, 0>();
    // per atom, no sums: the same values on any number of threads
    const int nlocal = atom->nlocal, nthr = threads_for(nlocal);
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthr) schedule(static) if (nthr > 1)
#endif
    for (int i = 0; i < nlocal; i++) material->update_eos(i);
    comm_stage = COMM_STATE;
    comm->forward_comm(this);
  }

  eval_dispatch();

  if (gradient_on() && force->newton_pair) {
    comm_stage = COMM_STATE;
    comm->reverse_comm(this);
  }
  if (set.gradient) correct_gradient();    // pair_magi_gradient.cpp
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   restart: settings, then each type's pair_coeff arguments, re-parsed
------------------------------------------------------------------------- */

void PairMagi::write_restart_settings(FILE *fp)
{
  set.write_restart(fp);
}

void PairMagi::read_restart_settings(FILE *fp)
{
  set.read_restart(fp);
}

void PairMagi::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  material->write_restart(fp);
  // the mirror planes, so that a continuation without them is noticed
  magi_write_planes(fp, mirror.planes);
  magi_write_h_bounds(lmp, fp, hcap);
}

void PairMagi::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  if (!allocated) allocate();
  material->set_support(Kernel::support_of(set.kernel));
  material->read_restart(fp);
  planes_read = magi_read_planes(lmp, fp);
  hcap = magi_read_h_bounds(lmp, fp, set.legacy_restart);
  // the atoms of a file from before the switch have no alpha, balsara
  if (auto *av = dynamic_cast<AtomVecMagi *>(atom->avec)) {
    av->restart_without_switch = set.restart_without_switch;
    av->restart_without_reference = set.restart_without_reference;
  }
}

/* ---------------------------------------------------------------------- */

std::string PairMagi::describe() const
{
  std::string out = material->describe() + set.describe(dimension);
  const int ns = material->count_strength();
  out += ns ? fmt::format("  strength: on for {} type(s)\n", ns)
            : std::string("  strength: off (no deviatoric stress work)\n");
  out += set.terms.astress_eps > 0.0 ? fmt::format("  artificial stress: eps {} n {}\n", set.terms.astress_eps, set.terms.astress_n)
                                 : std::string("  artificial stress: off\n");
  out += fmt::format("  mirror planes: {}\n", mirror.size());
  out += fmt::format("  block loops: {} vectors (simd {}; this CPU: {})\n", magi::simd_name(simd_level),
                     magi::simd_name(set.simd), magi::simd_name(magi::simd_cpu_level()));
  return out;
}

/* ---------------------------------------------------------------------- */

double PairMagi::memory_usage()
{
  return Pair::memory_usage() + records.memory_usage() + thr_accum->memory_usage() +
      thr_rho->memory_usage() + static_cast<double>(nmax_rgrad) * grec::SIZE_SOLID * sizeof(double);
}
