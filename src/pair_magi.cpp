/* ----------------------------------------------------------------------
   MAGI-SPH: pair style magi.

   The SPH sums of the MAGI solver for one force evaluation: density rate
   (eq. 19 or 24) or summation density (eq. 23), acceleration (eq. 20 with
   sigma = P I - S and the Monaghan-Gingold viscosity, eqs. 25-27),
   specific energy rate (eq. 21 with viscous heating; artificial heat
   conduction, eqs. 28-30, when the integrator switches it on) and the
   velocity gradient (eqs. 36-38) for the Jaumann stress rate. Mirror planes
   of fix magi/mirror enter as reflected images of real particles. See
   docs/theory.md for the equations and their signs.
------------------------------------------------------------------------- */

#include "pair_magi.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "fix_magi_leapfrog.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include "physics/artificial_stress.h"
#include "physics/viscosity.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

using namespace LAMMPS_NS;

static constexpr double BIG_Y = 1.0e300;

namespace {

inline void tdot(const double *t, const double *g, double *out)
{
  out[0] = t[0] * g[0] + t[3] * g[1] + t[4] * g[2];
  out[1] = t[3] * g[0] + t[1] * g[1] + t[5] * g[2];
  out[2] = t[4] * g[0] + t[5] * g[1] + t[2] * g[2];
}

}    // namespace

/* ---------------------------------------------------------------------- */

PairMagi::PairMagi(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 0;
  restartinfo = 1;
  manybody_flag = 0;
  comm_forward = 0;
  comm_reverse = 0;

  default_settings();
  wallheat = 0;
  g1 = 0.5;
  g2 = 1.0;
  eps_heat = 0.1;
  dimension = 3;
  nstrength = 0;
  avec = nullptr;
  comm_stage = COMM_STATE;
  work = nullptr;
  accum = nullptr;
  astress = nullptr;
  nmax_work = 0;
  activity = 0;
  vref[0] = vref[1] = vref[2] = 0.0;
  npair_computed = npair_skipped = 0;
  near_lists = near_rebuild = 0;
  nnear_builds = 0;
}

/* ---------------------------------------------------------------------- */

PairMagi::~PairMagi()
{
  memory->destroy(work);
  memory->destroy(accum);
  memory->destroy(astress);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

/* ---------------------------------------------------------------------- */

void PairMagi::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  // Materials are per type and cross-type pairs need no coefficients, so
  // every pair counts as set; init_style() checks that each type with atoms
  // has a material and names the one that does not.
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 1;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  eos.resize(n + 1);
  strength.resize(n + 1);
  coeff_args.assign(n + 1, std::string());
  htype.assign(n + 1, 0.0);
  hmax.assign(n + 1, 0.0);
}

/* ----------------------------------------------------------------------
   the defaults of pair_style magi (the report's viscosity)
------------------------------------------------------------------------- */

void PairMagi::default_settings()
{
  density = CONTINUITY;
  viscosity = 1;
  alpha = 0.5;
  beta = 1.0;
  eps_visc = 0.1;
  kernel_dim = 0;
  astress_eps = 0.0;
  astress_n = 4;
}

/* ----------------------------------------------------------------------
   pair_style magi [density continuity|continuity/volume|summation]
                   [viscosity alpha beta eps | viscosity off] [kernel cubic]
                   [artificial-stress eps n | artificial-stress off]
------------------------------------------------------------------------- */

void PairMagi::settings(int narg, char **arg)
{
  // allocated here already so that a type without pair_coeff gets the
  // named error of init_style() rather than a generic one
  if (!allocated && domain->box_exist) allocate();
  default_settings();

  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "density") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi density", error);
      const std::string mode = arg[iarg + 1];
      if (mode == "continuity")
        density = CONTINUITY;
      else if (mode == "continuity/volume")
        density = CONTINUITY_VOLUME;
      else if (mode == "summation")
        density = SUMMATION;
      else
        error->all(FLERR,
                   "pair_style magi: unknown density form {}; use continuity, continuity/volume "
                   "or summation",
                   mode);
      iarg += 2;
    } else if (key == "viscosity") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi viscosity", error);
      if (strcmp(arg[iarg + 1], "off") == 0) {
        viscosity = 0;
        iarg += 2;
      } else {
        if (iarg + 4 > narg)
          error->all(FLERR, "pair_style magi viscosity needs alpha beta eps, or off");
        viscosity = 1;
        alpha = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        beta = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        eps_visc = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        if (alpha < 0.0) error->all(FLERR, "pair_style magi viscosity alpha = {} must be >= 0", alpha);
        if (beta < 0.0) error->all(FLERR, "pair_style magi viscosity beta = {} must be >= 0", beta);
        if (eps_visc <= 0.0)
          error->all(FLERR, "pair_style magi viscosity eps = {} must be > 0", eps_visc);
        iarg += 4;
      }
    } else if (key == "dimension") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi dimension", error);
      const std::string d = arg[iarg + 1];
      if (d != "1" && d != "auto")
        error->all(FLERR, "pair_style magi: dimension {} not supported; use 1 (particles on a line "
                   "in a 2d box) or auto (the run's dimension)", d);
      kernel_dim = d == "1" ? 1 : 0;
      iarg += 2;
    } else if (key == "artificial-stress") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi artificial-stress", error);
      if (strcmp(arg[iarg + 1], "off") == 0) {
        astress_eps = 0.0;
        iarg += 2;
      } else {
        if (iarg + 3 > narg) error->all(FLERR, "pair_style magi artificial-stress needs eps n, or off");
        astress_eps = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        astress_n = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
        if (astress_eps <= 0.0 || astress_eps > 1.0)
          error->all(FLERR, "pair_style magi artificial-stress eps = {} must be in (0, 1] (Gray et al.: 0.3)",
                     astress_eps);
        if (astress_n < 1 || astress_n > 12)
          error->all(FLERR, "pair_style magi artificial-stress n = {} must be an integer in 1..12 (Gray et al.: 4)",
                     astress_n);
        iarg += 3;
      }
    } else if (key == "kernel") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi kernel", error);
      if (strcmp(arg[iarg + 1], "cubic") != 0)
        error->all(FLERR, "pair_style magi: unknown kernel {}; available: cubic", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "pair_style magi: unknown keyword {}; valid keywords are density, viscosity, dimension, kernel, "
                 "artificial-stress",
                 key);
    }
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J [h value] eos STYLE args [strength STYLE args]
   materials are per type: only I == J pairs are set; cross-type pairs use
   each particle's own material
------------------------------------------------------------------------- */

void PairMagi::coeff(int narg, char **arg)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "pair_coeff magi", error);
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
  for (int i = ilo; i <= ihi; i++) parse_material(i, args);
}

/* ---------------------------------------------------------------------- */

void PairMagi::parse_material(int itype, const std::vector<std::string> &args)
{
  auto number = [&](size_t k, const std::string &what) {
    if (k >= args.size()) error->all(FLERR, "pair_coeff magi: missing value for {}", what);
    return utils::numeric(FLERR, args[k], false, lmp);
  };
  auto positive = [&](double v, const std::string &what) {
    if (!(v > 0.0)) error->all(FLERR, "pair_coeff magi: {} = {} must be > 0", what, v);
    return v;
  };

  std::unique_ptr<magi::Eos> neweos;
  std::unique_ptr<magi::Strength> newstrength;
  double hval = 0.0;
  bool strength_given = false;

  size_t k = 0;
  while (k < args.size()) {
    const std::string &key = args[k];
    if (key == "h") {
      hval = positive(number(k + 1, "h"), "h");
      k += 2;
    } else if (key == "eos") {
      if (k + 1 >= args.size()) error->all(FLERR, "pair_coeff magi: eos needs a style");
      const std::string style = args[k + 1];
      k += 2;
      if (style == "ideal-gas") {
        const double gamma = number(k, "ideal-gas gamma");
        if (!(gamma > 1.0)) error->all(FLERR, "pair_coeff magi: ideal-gas gamma = {} must be > 1", gamma);
        neweos = std::make_unique<magi::IdealGasEos>(gamma);
        k += 1;
      } else if (style == "mie-gruneisen" || style == "linear") {
        const bool mg = style == "mie-gruneisen";
        double rho0 = -1, c0 = -1, s = -1, gamma = -1;
        while (k < args.size() && args[k] != "strength" && args[k] != "h" && args[k] != "eos") {
          const std::string &p = args[k];
          if (p == "rho0")
            rho0 = positive(number(k + 1, "rho0"), "rho0");
          else if (p == "c0")
            c0 = positive(number(k + 1, "c0"), "c0");
          else if (mg && p == "s") {
            s = number(k + 1, "s");
            if (s < 0.0) error->all(FLERR, "pair_coeff magi: mie-gruneisen s = {} must be >= 0", s);
          } else if (mg && p == "gamma") {
            gamma = number(k + 1, "gamma");
            if (gamma < 0.0)
              error->all(FLERR, "pair_coeff magi: mie-gruneisen gamma = {} must be >= 0", gamma);
          } else
            error->all(FLERR, "pair_coeff magi: unknown {} parameter {}; expected {}", style, p,
                       mg ? "rho0, c0, s, gamma" : "rho0, c0");
          k += 2;
        }
        if (rho0 < 0) error->all(FLERR, "pair_coeff magi: eos {} needs rho0", style);
        if (c0 < 0) error->all(FLERR, "pair_coeff magi: eos {} needs c0", style);
        if (mg) {
          if (s < 0) error->all(FLERR, "pair_coeff magi: eos mie-gruneisen needs s");
          if (gamma < 0) error->all(FLERR, "pair_coeff magi: eos mie-gruneisen needs gamma");
          neweos = std::make_unique<magi::MieGruneisenEos>(rho0, c0, s, gamma);
        } else
          neweos = std::make_unique<magi::LinearEos>(rho0, c0);
      } else
        error->all(FLERR, "pair_coeff magi: unknown eos {}; available: ideal-gas, mie-gruneisen, linear",
                   style);
    } else if (key == "strength") {
      if (k + 1 >= args.size()) error->all(FLERR, "pair_coeff magi: strength needs a style");
      const std::string style = args[k + 1];
      k += 2;
      strength_given = true;
      if (style == "none") {
        newstrength.reset();
      } else if (style == "elastic" || style == "elastic-plastic") {
        const bool plastic = style == "elastic-plastic";
        double shear = -1, yield = -1;
        while (k < args.size() && args[k] != "eos" && args[k] != "h" && args[k] != "strength") {
          const std::string &p = args[k];
          if (p == "shear")
            shear = positive(number(k + 1, "shear"), "shear");
          else if (plastic && p == "yield")
            yield = positive(number(k + 1, "yield"), "yield");
          else
            error->all(FLERR, "pair_coeff magi: unknown {} parameter {}; expected {}", style, p,
                       plastic ? "shear, yield" : "shear");
          k += 2;
        }
        if (shear < 0) error->all(FLERR, "pair_coeff magi: strength {} needs shear", style);
        if (plastic) {
          if (yield < 0) error->all(FLERR, "pair_coeff magi: strength elastic-plastic needs yield");
          newstrength = std::make_unique<magi::ElasticPlasticStrength>(shear, yield);
        } else
          newstrength = std::make_unique<magi::ElasticStrength>(shear);
      } else if (style == "johnson-cook") {
        // every parameter named, none defaulted: their units are the run's
        static const char *names[] = {"shear", "a", "b", "n", "c", "m", "tmelt", "troom", "cv", "epsdot0"};
        std::map<std::string, double> v;
        while (k < args.size() && args[k] != "eos" && args[k] != "h" && args[k] != "strength") {
          const std::string &p = args[k];
          if (std::find(std::begin(names), std::end(names), p) == std::end(names))
            error->all(FLERR,
                       "pair_coeff magi: unknown johnson-cook parameter {}; expected shear, a, b, n, c, m, "
                       "tmelt, troom, cv, epsdot0",
                       p);
          v[p] = number(k + 1, p.c_str());
          k += 2;
        }
        for (const char *name : names)
          if (!v.count(name)) error->all(FLERR, "pair_coeff magi: strength johnson-cook needs {}", name);
        for (const char *name : {"shear", "a", "n", "m", "cv", "epsdot0"}) positive(v[name], name);
        if (v["b"] < 0.0) error->all(FLERR, "pair_coeff magi: johnson-cook b = {} must be >= 0", v["b"]);
        if (v["c"] < 0.0) error->all(FLERR, "pair_coeff magi: johnson-cook c = {} must be >= 0", v["c"]);
        if (v["tmelt"] <= v["troom"])
          error->all(FLERR, "pair_coeff magi: johnson-cook tmelt = {} must be above troom = {}", v["tmelt"],
                     v["troom"]);
        newstrength = std::make_unique<magi::JohnsonCookStrength>(v["shear"], v["a"], v["b"], v["n"], v["c"],
                                                                  v["m"], v["tmelt"], v["troom"], v["cv"],
                                                                  v["epsdot0"]);
      } else
        error->all(FLERR,
                   "pair_coeff magi: unknown strength {}; available: none, elastic, elastic-plastic, "
                   "johnson-cook",
                   style);
    } else {
      error->all(FLERR, "pair_coeff magi: unknown keyword {}; valid keywords are h, eos, strength", key);
    }
  }
  if (!neweos) error->all(FLERR, "pair_coeff magi: type {} needs an eos", itype);
  if (!strength_given) newstrength.reset();

  eos[itype] = std::move(neweos);
  strength[itype] = std::move(newstrength);
  htype[itype] = hval;
  std::string joined;
  for (const auto &a : args) joined += (joined.empty() ? "" : " ") + a;
  coeff_args[itype] = joined;
}

/* ---------------------------------------------------------------------- */

void PairMagi::init_style()
{
  avec = dynamic_cast<AtomVecMagi *>(atom->avec);
  if (!avec) error->all(FLERR, "pair_style magi requires atom_style magi, not {}", atom->get_style());
  if (force->ftm2v != 1.0)
    error->all(FLERR,
               "pair_style magi: units {} not supported; use units with force = mass * "
               "acceleration (lj, si, cgs, micro, nano)",
               update->unit_style);
  if (domain->dimension == 2 && domain->zperiodic == 0)
    error->all(FLERR, "pair_style magi in 2d needs a periodic z dimension");
  dimension = domain->dimension;
  if (kernel_dim == 1) {
    // 1-D SPH: particles on one line along x of a 2d box, 1-D kernel
    if (dimension != 2) error->all(FLERR, "pair_style magi dimension 1 needs a 2d box (dimension 2)");
    if (domain->yperiodic) error->all(FLERR, "pair_style magi dimension 1 needs a non-periodic y boundary");
    double ymin = BIG_Y, ymax = -BIG_Y, all[2];
    for (int i = 0; i < atom->nlocal; i++) {
      ymin = std::min(ymin, atom->x[i][1]);
      ymax = std::max(ymax, atom->x[i][1]);
    }
    double loc[2] = {ymin, -ymax};
    MPI_Allreduce(loc, all, 2, MPI_DOUBLE, MPI_MIN, world);
    if (atom->natoms > 0 && all[0] != -all[1])
      error->all(FLERR, "pair_style magi dimension 1: all atoms must have the same y (found {} to {})",
                 all[0], -all[1]);
    dimension = 1;
  }
  kernel = std::make_unique<magi::CubicSpline>(dimension);

  // the rates need the velocities of ghost atoms
  comm->ghost_velocity = 1;

  const int ntypes = atom->ntypes;
  if (!allocated) allocate();
  {
    std::vector<bigint> count(ntypes + 1, 0), total(ntypes + 1, 0);
    for (int i = 0; i < atom->nlocal; i++) count[atom->type[i]]++;
    MPI_Allreduce(count.data(), total.data(), ntypes + 1, MPI_LMP_BIGINT, MPI_SUM, world);
    for (int t = 1; t <= ntypes; t++)
      if (total[t] > 0 && !eos[t])
        error->all(FLERR, "pair_style magi: atom type {} has {} atoms but no pair_coeff material", t,
                   total[t]);
  }
  nstrength = 0;
  shear.assign(ntypes + 1, 0.0);
  strength_c2.assign(ntypes + 1, 0.0);
  for (int t = 1; t <= ntypes; t++)
    if (strength[t]) {
      nstrength++;
      shear[t] = strength[t]->shear_modulus();
      strength_c2[t] = 4.0 * shear[t] / 3.0;
    }

  // smoothing lengths: pair_coeff h overrides the per-atom values of a type
  double *h = avec->h, *rho = avec->rho, *rmass = atom->rmass;
  int *type = atom->type;
  std::vector<double> hloc(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = type[i];
    if (htype[t] > 0.0) h[i] = htype[t];
    if (!(h[i] > 0.0))
      error->one(FLERR, "pair_style magi: atom {} has smoothing length h = {}; set it with magi/set or pair_coeff h",
                 atom->tag[i], h[i]);
    if (!(rho[i] > 0.0))
      error->one(FLERR, "pair_style magi: atom {} has density rho = {}; set it with magi/set", atom->tag[i],
                 rho[i]);
    if (!(rmass[i] > 0.0))
      error->one(FLERR, "pair_style magi: atom {} has mass = {}; set it with magi/set or set mass",
                 atom->tag[i], rmass[i]);
    hloc[t] = std::max(hloc[t], h[i]);
  }
  MPI_Allreduce(hloc.data(), hmax.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);

  // fix magi/leapfrog and fix magi/mirror switch these on in their init(),
  // which follows this one; a fix that was removed leaves nothing behind
  planes.clear();
  wallheat = 0;
  activity = 0;

  comm_forward = forward_size();
  comm_reverse = reverse_size();

  // activity neighbors near: the pair builds its own list (LAMMPS would
  // list every atom, at rest or not)
  near_lists = 0;
  for (const auto &f : modify->get_fix_by_style("^magi/leapfrog$"))
    near_lists = static_cast<FixMagiLeapfrog *>(f)->wants_near_lists();
  if (near_lists) {
    if (density == SUMMATION)
      error->all(FLERR,
                 "fix magi/leapfrog activity neighbors near needs a continuity density (summation "
                 "sums over every atom's neighbors)");
    if (!force->newton_pair)
      error->all(FLERR, "fix magi/leapfrog activity neighbors near needs newton on");
    near_rebuild = 0;
  } else
    neighbor->add_request(this);
}

/* ---------------------------------------------------------------------- */

double PairMagi::init_one(int i, int j)
{
  // kernel support is 2h; the pair's h is the mean of the two particles' h
  const double cut = magi::CubicSpline::support * std::max(hmax[i], hmax[j]);
  return cut;
}

/* ---------------------------------------------------------------------- */

void PairMagi::set_wall_heating(bool on, double a, double b, double eps)
{
  wallheat = on ? 1 : 0;
  g1 = a;
  g2 = b;
  eps_heat = eps;
  comm_forward = forward_size();
}

void PairMagi::set_activity(bool on, const double *v)
{
  activity = on ? 1 : 0;
  for (int k = 0; k < 3; k++) vref[k] = v ? v[k] : 0.0;
  comm_forward = forward_size();
  comm_reverse = reverse_size();
}

// doubles per atom of the state forward communication
int PairMagi::forward_size() const
{
  return 4 + (nstrength ? 6 : 0) + (wallheat ? 1 : 0) + (activity ? 1 : 0);
}

// doubles per atom of the reverse communications: the velocity gradient
// (strength), summation density's partial sums, the activity marks
int PairMagi::reverse_size() const
{
  int n = nstrength ? 9 : 0;
  if (density == SUMMATION || activity) n = std::max(n, 1);
  return n;
}

void PairMagi::setup()
{
  npair_computed = npair_skipped = 0;
}

/* ----------------------------------------------------------------------
   bitmask of the mirror planes within reach of position x
------------------------------------------------------------------------- */

int PairMagi::plane_mask(const double *x, double reach) const
{
  int mask = 0;
  for (size_t k = 0; k < planes.size(); k++)
    if (std::fabs(x[planes[k].axis] - planes[k].coord) < reach) mask |= 1 << k;
  return mask;
}

/* ----------------------------------------------------------------------
   how far from a plane a particle can see its images: the largest support
------------------------------------------------------------------------- */

double PairMagi::mirror_reach() const
{
  double hmax_all = 0.0;
  for (double hm : hmax) hmax_all = std::max(hmax_all, hm);
  return magi::CubicSpline::support * hmax_all;
}

/* ----------------------------------------------------------------------
   squared distance from xa to the image of xb in the planes of mask P
------------------------------------------------------------------------- */

double PairMagi::image_distsq(const double *xa, const double *xb, int P) const
{
  double img[3] = {xb[0], xb[1], xb[2]};
  for (size_t k = 0; k < planes.size(); k++)
    if (P & (1 << k)) img[planes[k].axis] = 2.0 * planes[k].coord - img[planes[k].axis];
  const double dx = xa[0] - img[0], dy = xa[1] - img[1], dz = xa[2] - img[2];
  return dx * dx + dy * dy + dz * dz;
}

/* ---------------------------------------------------------------------- */

void PairMagi::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  // ghosts get the fields that changed since borders (rho, e, p, c, [S], [divv])
  comm_stage = COMM_STATE;
  comm->forward_comm(this);

  if (density == SUMMATION) {
    const bool mirror = !planes.empty();
    if (force->newton_pair)
      mirror ? sum_density<1, 1>() : sum_density<1, 0>();
    else
      mirror ? sum_density<0, 1>() : sum_density<0, 0>();
    for (int i = 0; i < atom->nlocal; i++) update_eos(i);
    comm_stage = COMM_STATE;
    comm->forward_comm(this);
  }

  if (near_lists) {
    // LAMMPS rebuilt its ghosts this step (new indices): rebuild at its
    // cutoff; the active set outgrew the list on some rank: rebuild with
    // room for the motion since LAMMPS's build (up to skin per atom)
    int want = near_rebuild, any = 0;
    MPI_Allreduce(&want, &any, 1, MPI_INT, MPI_MAX, world);
    if (neighbor->lastcall == update->ntimestep)
      build_near_lists(neighbor->cutneighmax);
    else if (any)
      build_near_lists(neighbor->cutneighmax + neighbor->skin);
    near_rebuild = 0;
  }
  if (activity) dilate_activity();
  eval_dispatch();

  if (nstrength && force->newton_pair) {
    comm_stage = COMM_STATE;
    comm->reverse_comm(this);
  }
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   activity (report, "Code architecture"): only active atoms (fix
   magi/leapfrog's flag: moving or accelerating) and the atoms within their
   kernel support (2 h_ij) are updated. This marks that set, C, in actmark
   for locals and ghosts. Atoms within reach of a mirror plane are in C too
   when the inactive material's velocity vref has a component normal to
   that plane (their images move against them).
------------------------------------------------------------------------- */

void PairMagi::dilate_activity()
{
  double **x = atom->x;
  const double *h = avec->h;
  const int *active = avec->active;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  if ((int) actmark.size() < nall) actmark.resize(atom->nmax);
  // active == 2: activated by the last step, active from the next one (the
  // setup force of a continuation sees the set the last force saw)
  for (int i = 0; i < nall; i++) actmark[i] = active[i] == 1 ? 1.0 : 0.0;

  const int moving = moving_planes();
  if (moving) {
    const double reach = mirror_reach();
    for (int i = 0; i < nlocal; i++)
      if (active[i] != 1 && (plane_mask(x[i], reach) & moving)) actmark[i] = 1.0;
  }

  // active == 1 as bytes: the pass reads one per pair, from a compact array
  if ((int) act_one.size() < nall) act_one.resize(atom->nmax);
  char *one = act_one.data();
  for (int i = 0; i < nall; i++) one[i] = active[i] == 1;
  const HalfList hl = half_list();
  const int inum = hl.inum;
  const int *ilist = hl.ilist, *numneigh = hl.numneigh;
  int *const *firstneigh = hl.firstneigh;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const char onei = one[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (one[j] == onei) continue;    // nothing to spread
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double hij = 0.5 * (h[i] + h[j]);
      if (dx * dx + dy * dy + dz * dz >= 4.0 * hij * hij) continue;
      actmark[i] = actmark[j] = 1.0;
    }
  }
  // marks on ghosts go to their owners (with newton off the owner has the
  // pair too), then every ghost gets its owner's final mark
  if (force->newton_pair) {
    comm_stage = COMM_ACTIVE;
    comm->reverse_comm(this);
  }
  comm_stage = COMM_ACTIVE;
  comm->forward_comm(this);
  comm_stage = COMM_STATE;
}

PairMagi::HalfList PairMagi::half_list() const
{
  if (near_lists)
    return {static_cast<int>(near_ilist.size()), near_ilist.data(), near_numneigh.data(),
            near_firstneigh.data()};
  return {list->inum, list->ilist, list->numneigh, list->firstneigh};
}

/* ----------------------------------------------------------------------
   activity neighbors near: the half list of the pairs that have an atom
   within two hops of the active set (a hop is a distance between two
   atoms: half a LAMMPS neighbor cutoff R = 2 h_max + skin first, the list
   cutoff rlist after). The updated set (within 2h of an active atom) is
   inside while the active set stays within the first hop; every partner of
   an updated atom is found by the search, wherever it is. Levels spread
   hop by hop with a forward communication after each, so ghosts carry
   their owners' levels. A pair of two listed atoms is kept once (owned:
   by the earlier of their cell-order slots; ghost: by coordinates, as
   LAMMPS's newton lists do); a pair with an unlisted partner is kept by
   the listed atom's owner only.
------------------------------------------------------------------------- */

void PairMagi::build_near_lists(double rlist)
{
  double **x = atom->x;
  const int *active = avec->active;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const double hop1 = 0.5 * neighbor->cutneighmax;
  constexpr double UNREACHED = 3.0;
  if ((int) near_levels.size() < atom->nmax) {
    near_levels.resize(atom->nmax);
    near_flag.resize(atom->nmax);
  }
  double *level = near_levels.data();
  // atoms in reach of a plane whose image moves against them are updated
  // although at rest (dilate_activity): they seed the levels too, with a
  // skin of room for the motion until the next build
  const int moving = moving_planes();
  const double reach = mirror_reach() + neighbor->skin;
  for (int i = 0; i < nall; i++)
    level[i] = (active[i] || (moving && (plane_mask(x[i], reach) & moving))) ? 0.0 : UNREACHED;
  near_grid.build(x, nall, rlist, 2);
  for (int k = 1; k <= 2; k++) {
    for (int j = 0; j < nall; j++) near_flag[j] = level[j] <= k - 1;
    near_grid.mark(near_flag.data());
    const double r = k == 1 ? hop1 : rlist;
    for (int i = 0; i < nlocal; i++)
      if (level[i] == UNREACHED && near_grid.any_within(x[i], r)) level[i] = k;
    comm_stage = COMM_LEVEL;
    comm->forward_comm(this);
  }
  comm_stage = COMM_STATE;

  // ilist (in the grid's cell order: neighbouring rows of the list are
  // neighbours in space), and numneigh and firstneigh indexed by atom, as
  // LAMMPS's are. A pair of two listed owned atoms is kept by the one
  // earlier in cell order: the grid scans the slots behind i for the other
  // partners only (unlisted atoms and ghosts).
  enum : char { UNLISTED = 0, OWNED = 1, GHOST = 2 };
  near_kind.resize(nall);
  for (int m = 0; m < nall; m++) {
    const int j = near_grid.point(m);
    near_kind[m] = level[j] > 2.0 ? UNLISTED : (j < nlocal ? OWNED : GHOST);
    near_flag[j] = near_kind[m] != OWNED;
  }
  near_grid.mark(near_flag.data());
  const char *kind = near_kind.data();
  near_ilist.clear();
  near_numneigh.assign(nlocal, 0);
  // the last list's size is a good guess for this one (no regrowth)
  const size_t guess = near_pairs.size() + near_pairs.size() / 8;
  near_pairs.clear();
  near_pairs.reserve(guess);
  for (int mi = 0; mi < nall; mi++) {
    if (kind[mi] != OWNED) continue;
    const int i = near_grid.point(mi);
    const double *xi = x[i];
    const size_t first = near_pairs.size();
    near_grid.for_each_slot_within_after(xi, mi, rlist, [&](int m) {
      const int j = near_grid.point(m);
      // a listed ghost: one of the two ranks keeps the pair, by coordinates
      if (kind[m] == GHOST &&
          (x[j][2] < xi[2] ||
           (x[j][2] == xi[2] && (x[j][1] < xi[1] || (x[j][1] == xi[1] && x[j][0] < xi[0])))))
        return;
      near_pairs.push_back(j);
    });
    near_ilist.push_back(i);
    near_numneigh[i] = static_cast<int>(near_pairs.size() - first);
  }
  near_firstneigh.assign(nlocal, nullptr);
  size_t offset = 0;
  for (const int i : near_ilist) {
    near_firstneigh[i] = near_pairs.data() + offset;
    offset += near_numneigh[i];
  }
  // the atoms the sums can touch (listed or a partner): the force
  // evaluation prepares and accumulates records for these only
  for (int j = 0; j < nall; j++) near_flag[j] = 0;
  for (const int i : near_ilist) near_flag[i] = 1;
  for (const int j : near_pairs) near_flag[j] = 1;
  near_touched.clear();
  for (int j = 0; j < nall; j++)
    if (near_flag[j]) near_touched.push_back(j);
  nnear_builds++;
}

/* ---------------------------------------------------------------------- */

int PairMagi::moving_planes() const
{
  int moving = 0;
  for (size_t k = 0; k < planes.size(); k++)
    if (vref[planes[k].axis] != 0.0) moving |= 1 << k;
  return moving;
}

/* ---------------------------------------------------------------------- */

void PairMagi::eval_dispatch()
{
  const int n = force->newton_pair ? 1 : 0;
  const int m = planes.empty() ? 0 : 1;
  // 2: the stress path with the artificial stress (also for a scene without
  // strength: its tensile pressure clumps particles too)
  const int s = astress_eps > 0.0 ? 2 : (nstrength ? 1 : 0);
  // 3 x 2 x 2 x 3 x 2 x 2 instantiations: every switch is decided once per
  // call, so physics that a scene does not use costs nothing in the loop
#define MAGI_EVAL(D, V, H, S, N, M) \
  if (density == D && viscosity == V && wallheat == H && s == S && n == N && m == M) \
    return eval<D, V, H, S, N, M>();
#define MAGI_EVAL_NM(D, V, H, S) \
  MAGI_EVAL(D, V, H, S, 0, 0) MAGI_EVAL(D, V, H, S, 0, 1) MAGI_EVAL(D, V, H, S, 1, 0) MAGI_EVAL(D, V, H, S, 1, 1)
#define MAGI_EVAL_S(D, V, H) MAGI_EVAL_NM(D, V, H, 0) MAGI_EVAL_NM(D, V, H, 1) MAGI_EVAL_NM(D, V, H, 2)
#define MAGI_EVAL_H(D, V) MAGI_EVAL_S(D, V, 0) MAGI_EVAL_S(D, V, 1)
#define MAGI_EVAL_V(D) MAGI_EVAL_H(D, 0) MAGI_EVAL_H(D, 1)
  MAGI_EVAL_V(CONTINUITY)
  MAGI_EVAL_V(CONTINUITY_VOLUME)
  MAGI_EVAL_V(SUMMATION)
#undef MAGI_EVAL_V
#undef MAGI_EVAL_H
#undef MAGI_EVAL_S
#undef MAGI_EVAL_NM
#undef MAGI_EVAL
  error->all(FLERR, "pair_style magi: internal error, no kernel for this combination of options");
}

/* ----------------------------------------------------------------------
   the force evaluation: one pass over the half neighbor list
------------------------------------------------------------------------- */

template <int DENS, int VISC, int HEAT, int STRENGTH, int NEWTON, int MIRROR>
void PairMagi::eval()
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double *rmass = atom->rmass;
  const double *rho = avec->rho, *e = avec->e, *h = avec->h, *p = avec->p, *cs = avec->cs;
  const double *divv = avec->divv;
  double *drho = avec->drho, *de = avec->de;
  double **s = avec->s, **vgrad = avec->vgrad;
  [[maybe_unused]] const int *type = atom->type;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const magi::CubicSpline &kern = *kernel;

  const double reach = mirror_reach();
  // activity: a pair of two atoms outside the updated set is skipped (both
  // at rest, zero stress, P = 0, away from moving images: exactly zero)
  const bool act = activity != 0;
  const double *upd = act ? actmark.data() : nullptr;
  bigint ncomp = 0, nskip = 0;

  // One contiguous record per atom (locals and ghosts) with everything the
  // pair sums read, and one with everything they accumulate: a neighbor
  // costs two cache-line regions instead of a dozen arrays, and the
  // per-atom factors (V, P/rho^2, S/rho^2, 1/h, xi) are computed once per
  // atom instead of once per pair.
  if (STRENGTH == 2 && atom->nmax > nmax_astress) {
    nmax_astress = atom->nmax;
    memory->destroy(astress);
    memory->create(astress, nmax_astress, AS_SIZE, "pair:astress");
  }
  if (atom->nmax > nmax_work) {
    nmax_work = atom->nmax;
    memory->destroy(work);
    memory->destroy(accum);
    memory->create(work, nmax_work, R_SIZE, "pair:work");
    memory->create(accum, nmax_work, A_SIZE, "pair:accum");
  }
  const int nacc = NEWTON ? nall : nlocal;
  // with near lists only the atoms they hold are read or written (the rest
  // of the records is stale and never looked at); else every atom
  const int ntouch = near_lists ? static_cast<int>(near_touched.size()) : nall;
  const int *touch = near_lists ? near_touched.data() : nullptr;
  for (int t = 0; t < ntouch; t++) {
    const int i = touch ? touch[t] : t;
    double *w = work[i];
    const double ir = 1.0 / rho[i];
    for (int k = 0; k < 3; k++) {
      w[R_X + k] = x[i][k];
      w[R_V + k] = v[i][k];
    }
    w[R_M] = rmass[i];
    w[R_RHO] = rho[i];
    w[R_IRHO] = ir;
    w[R_VOL] = rmass[i] * ir;
    w[R_PR2] = p[i] * ir * ir;
    w[R_C] = cs[i];
    w[R_E] = e[i];
    w[R_H] = h[i];
    w[R_IH] = 1.0 / h[i];
    if (HEAT) w[R_XI] = magi::heat_diffusivity(h[i], cs[i], divv[i], g1, g2);
    w[R_ACT] = act ? actmark[i] : 1.0;
    if (STRENGTH)
      for (int k = 0; k < 6; k++) w[R_T + k] = s[i][k] * ir * ir;
    if (STRENGTH == 2) {
      // the artificial stress R_i and the particle spacing (m/rho0)^(1/d)
      // of its W(dp) (rho0 of the type's EOS; a gas: the current density)
      double *as = astress[i];
      as[AS_ON] = magi::artificial_stress(s[i], p[i], rho[i], astress_eps, as) ? 1.0 : 0.0;
      const double r0 = eos[type[i]]->reference_density();
      const double vol = rmass[i] / (r0 > 0.0 ? r0 : rho[i]);
      as[AS_DP] = kern.dimension() == 3 ? std::cbrt(vol) : (kern.dimension() == 2 ? std::sqrt(vol) : vol);
      as[AS_IWDP] = 1.0 / kern.w(as[AS_DP], h[i]);
    }
  }
  const int nacc_cols = STRENGTH ? A_L + 9 : A_L;
  for (int t = 0; t < ntouch; t++) {
    const int i = touch ? touch[t] : t;
    if (i >= nacc) break;    // ascending: the ghosts come last
    for (int k = 0; k < nacc_cols; k++) accum[i][k] = 0.0;
  }

  // One interaction a <-> b of two records: adds to ca (on a) and cb (on b).
  auto interact = [&](const double *a, const double *b, double rsq, double hij, double *ca,
                      double *cb, const double *ra, const double *rb) {
    const double r = std::sqrt(rsq);
    const double inv_r = 1.0 / r;
    // equal smoothing lengths (the common case) reuse the atom's 1/h
    const double inv_h = a[R_H] == b[R_H] ? a[R_IH] : 1.0 / hij;
    const double fw = kern.grad_over_r_inv(r, inv_r, hij, inv_h);
    const double dx[3] = {a[R_X] - b[R_X], a[R_X + 1] - b[R_X + 1], a[R_X + 2] - b[R_X + 2]};
    const double g[3] = {dx[0] * fw, dx[1] * fw, dx[2] * fw};    // grad_a W_ab
    const double dv[3] = {a[R_V] - b[R_V], a[R_V + 1] - b[R_V + 1], a[R_V + 2] - b[R_V + 2]};
    const double vdotr = dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2];
    const double vdotg = fw * vdotr;
    const double ma = a[R_M], mb = b[R_M];

    // density rate: eq. (24) m_b v_ab . grad W, or eq. (19) rho_a V_b v_ab . grad W
    if (DENS == CONTINUITY_VOLUME) {
      ca[A_DRHO] += a[R_RHO] * b[R_VOL] * vdotg;
      cb[A_DRHO] += b[R_RHO] * a[R_VOL] * vdotg;
    } else {
      ca[A_DRHO] += mb * vdotg;
      cb[A_DRHO] += ma * vdotg;
    }

    double visc = 0.0;
    if (VISC)
      visc = magi::monaghan_pi(vdotr, rsq, hij, 0.5 * (a[R_C] + b[R_C]), 0.5 * (a[R_RHO] + b[R_RHO]),
                               alpha, beta, eps_visc);

    // momentum, eq. (20):
    // f_a = -m_a m_b [(P_a/rho_a^2 + P_b/rho_b^2 + Pi) g - (S_a/rho_a^2 + S_b/rho_b^2) g]
    // With eq. (19)'s density rate the weights are 1/(rho_a rho_b) instead
    // of 1/rho^2 (qa = rho_a/rho_b turns P_a/rho_a^2 into P_a/(rho_a rho_b)):
    // f_a = -V_a V_b (P_a + P_b) g, and de_a = (P_a/rho_a^2) drho_a per
    // particle, so the energy equation matches the density rate at a
    // material interface as eq. (24)'s weights do for eq. (24).
    const double qa = DENS == CONTINUITY_VOLUME ? a[R_RHO] * b[R_IRHO] : 1.0;
    const double qb = DENS == CONTINUITY_VOLUME ? b[R_RHO] * a[R_IRHO] : 1.0;
    const double pa = a[R_PR2] * qa, pb = b[R_PR2] * qb;
    const double iso = pa + pb + visc;
    const double mm = ma * mb;
    double fa[3] = {-mm * iso * g[0], -mm * iso * g[1], -mm * iso * g[2]};
    double wa = pa * vdotg, wb = pb * vdotg;    // work terms of eq. (21)
    if (STRENGTH) {
      // (S_a/rho_a^2 + S_b/rho_b^2) g for the force
      double tsum[6], tg[3];
      double taq[6], tbq[6];
      for (int k = 0; k < 6; k++) {
        taq[k] = a[R_T + k] * qa;
        tbq[k] = b[R_T + k] * qb;
        tsum[k] = taq[k] + tbq[k];
      }
      tdot(tsum, g, tg);
      for (int k = 0; k < 3; k++) fa[k] += mm * tg[k];
      // dv (x) g serves the work terms S : (dv (x) g) and the velocity
      // gradient L^ab = sum V_j (v_j - v_i)^a grad^b W_ij (eq. 36)
      double dvg[9];
      for (int aa = 0; aa < 3; aa++)
        for (int bb = 0; bb < 3; bb++) dvg[3 * aa + bb] = dv[aa] * g[bb];
      const double *ta = taq, *tb = tbq;
      const double sxy = dvg[1] + dvg[3], sxz = dvg[2] + dvg[6], syz = dvg[5] + dvg[7];
      wa -= ta[0] * dvg[0] + ta[1] * dvg[4] + ta[2] * dvg[8] + ta[3] * sxy + ta[4] * sxz + ta[5] * syz;
      wb -= tb[0] * dvg[0] + tb[1] * dvg[4] + tb[2] * dvg[8] + tb[3] * sxy + tb[4] * sxz + tb[5] * syz;
      const double va = a[R_VOL], vb = b[R_VOL];
      for (int k = 0; k < 9; k++) {
        ca[A_L + k] -= vb * dvg[k];
        cb[A_L + k] -= va * dvg[k];
      }
      if (STRENGTH == 2 && ra[AS_ON] + rb[AS_ON] > 0.0) {
        // artificial stress (Gray, Monaghan and Swift 2001, eq. 4.10): the
        // pair's R_a + R_b weighted by f^n, f = W(r)/W(dp), repels particles
        // that tension pulls closer than their spacing; its work, split
        // half and half, keeps the total energy conserved. (A pair of two
        // particles without tension has R = 0: skipped.)
        const double iwd = ra[AS_DP] == rb[AS_DP] && a[R_H] == b[R_H]
            ? ra[AS_IWDP]    // the common case: the particle's own 1/W(dp)
            : 1.0 / kern.w(0.5 * (ra[AS_DP] + rb[AS_DP]), hij);
        const double fr = kern.w(r, hij) * iwd;
        double fn = fr;
        for (int k = 1; k < astress_n; k++) fn *= fr;
        double tr[6], trg[3];
        for (int k = 0; k < 6; k++) tr[k] = (ra[k] + rb[k]) * fn;
        tdot(tr, g, trg);
        for (int k = 0; k < 3; k++) fa[k] += mm * trg[k];
        const double was =
            -0.5 * (tr[0] * dvg[0] + tr[1] * dvg[4] + tr[2] * dvg[8] + tr[3] * sxy + tr[4] * sxz + tr[5] * syz);
        wa += was;
        wb += was;
      }
    }
    for (int k = 0; k < 3; k++) {
      ca[A_F + k] += fa[k];
      cb[A_F + k] -= fa[k];
    }

    // energy, eq. (21) with viscous heating:
    // de_a = m_b [sigma_a/rho_a^2 : v_ab (x) g + Pi/2 v_ab . g]
    const double vh = 0.5 * visc * vdotg;
    ca[A_DE] += mb * (wa + vh);
    cb[A_DE] += ma * (wb + vh);

    if (HEAT) {
      const double hp = magi::heat_pair(0.5 * (a[R_XI] + b[R_XI]), 0.5 * (a[R_RHO] + b[R_RHO]),
                                        fw * rsq, rsq, hij, eps_heat);
      ca[A_DE] += mb * hp * (a[R_E] - b[R_E]);
      cb[A_DE] += ma * hp * (b[R_E] - a[R_E]);
    }
  };

  // image of record q in the planes of mask P: positions and normal
  // velocities reflected, S' = M S M
  // a symmetric tensor (xx yy zz xy xz yz) reflected in the plane along
  // axis ax, M T M: the off-diagonal components with one index along ax
  // change sign
  auto reflect_offdiag = [](double *t, int ax) {
    const int c1 = ax == 2 ? 4 : 3, c2 = ax == 0 ? 4 : 5;
    t[c1] = -t[c1];
    t[c2] = -t[c2];
  };
  auto reflect_record = [&](const double *q, int P, double *out) {
    for (int k = 0; k < R_SIZE; k++) out[k] = q[k];
    for (size_t k = 0; k < planes.size(); k++) {
      if (!(P & (1 << k))) continue;
      const int ax = planes[k].axis;
      out[R_X + ax] = 2.0 * planes[k].coord - out[R_X + ax];
      out[R_V + ax] = -out[R_V + ax];
      if (STRENGTH) reflect_offdiag(out + R_T, ax);
    }
  };
  // the artificial stress of an image: reflected as S is
  auto reflect_astress = [&](const double *q, int P, double *out) {
    for (int k = 0; k < AS_SIZE; k++) out[k] = q[k];
    for (size_t k = 0; k < planes.size(); k++)
      if (P & (1 << k)) reflect_offdiag(out, planes[k].axis);
  };
  // add a contribution to an image onto the real particle (reflected back)
  auto add_reflected = [&](const double *c, int P, double *to) {
    int sg[3] = {1, 1, 1};
    for (size_t k = 0; k < planes.size(); k++)
      if (P & (1 << k)) sg[planes[k].axis] = -sg[planes[k].axis];
    for (int a = 0; a < 3; a++) to[A_F + a] += sg[a] * c[A_F + a];
    to[A_DRHO] += c[A_DRHO];
    to[A_DE] += c[A_DE];
    if (STRENGTH)
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) to[A_L + 3 * a + b] += sg[a] * sg[b] * c[A_L + 3 * a + b];
  };

  const HalfList hl = half_list();
  const int inum = hl.inum;
  const int *ilist = hl.ilist, *numneigh = hl.numneigh;
  int *const *firstneigh = hl.firstneigh;
  double img[R_SIZE], cimg[A_SIZE], discard[A_SIZE], asimg[AS_SIZE];

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double *wi = work[i];
    double ci[A_SIZE] = {0.0};
    const int maski = MIRROR ? plane_mask(wi + R_X, reach) : 0;
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    // activity: a neighbor pair of two atoms outside the updated set is
    // skipped on one flag (a compact array) before anything of j is read
    const bool ui = !act || upd[i] != 0.0;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!ui && upd[j] == 0.0) {
        nskip++;
        continue;
      }
      ncomp++;
      const double *wj = work[j];
      const double dx = wi[R_X] - wj[R_X], dy = wi[R_X + 1] - wj[R_X + 1],
                   dz = wi[R_X + 2] - wj[R_X + 2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double hij = 0.5 * (wi[R_H] + wj[R_H]);
      // the kernel's support; images are never closer than the particle itself
      if (rsq >= 4.0 * hij * hij) continue;
      double *cj = (NEWTON || j < nlocal) ? accum[j] : discard;
      const double *asi = STRENGTH == 2 ? astress[i] : nullptr, *asj = STRENGTH == 2 ? astress[j] : nullptr;
      interact(wi, wj, rsq, hij, ci, cj, asi, asj);
      if (MIRROR) {
        const int common = maski & plane_mask(wj + R_X, reach);
        for (int P = common; P; P = (P - 1) & common) {
          const double d2 = image_distsq(wi + R_X, wj + R_X, P);
          if (d2 >= 4.0 * hij * hij) continue;
          reflect_record(wj, P, img);
          if (STRENGTH == 2) reflect_astress(asj, P, asimg);
          for (int k = 0; k < A_SIZE; k++) cimg[k] = 0.0;
          // j feels i's image as i feels j's image, reflected
          interact(wi, img, d2, hij, ci, cimg, asi, asimg);
          add_reflected(cimg, P, cj);
        }
      }
    }
    if (MIRROR && wi[R_ACT] != 0.0)
      for (int P = maski; P; P = (P - 1) & maski) {
        const double d2 = image_distsq(wi + R_X, wi + R_X, P);
        if (d2 >= 4.0 * wi[R_H] * wi[R_H]) continue;
        reflect_record(wi, P, img);
        const double *asi = STRENGTH == 2 ? astress[i] : nullptr;
        if (STRENGTH == 2) reflect_astress(asi, P, asimg);
        interact(wi, img, d2, wi[R_H], ci, discard, asi, asimg);
      }
    double *acci = accum[i];
    for (int k = 0; k < nacc_cols; k++) acci[k] += ci[k];
  }
  npair_computed += ncomp;
  npair_skipped += nskip;

  for (int t = 0; t < ntouch; t++) {
    const int i = touch ? touch[t] : t;
    if (i >= nacc) break;
    const double *a = accum[i];
    for (int k = 0; k < 3; k++) f[i][k] += a[A_F + k];
    drho[i] += a[A_DRHO];
    de[i] += a[A_DE];
    if (STRENGTH)
      for (int k = 0; k < 9; k++) vgrad[i][k] += a[A_L + k];
  }
}

/* ----------------------------------------------------------------------
   summation density, eq. (23): rho_i = sum_j m_j W_ij, self and images
   included; ghosts' partial sums return to their owners
------------------------------------------------------------------------- */

template <int NEWTON, int MIRROR> void PairMagi::sum_density()
{
  double **x = atom->x;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  double *rho = avec->rho;
  const double *h = avec->h;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const magi::CubicSpline &kern = *kernel;
  const double reach = mirror_reach();

  for (int i = 0; i < (NEWTON ? nall : nlocal); i++) rho[i] = 0.0;

  // sum of m W over the images of particle b (mask P) seen from point a
  auto image_sum = [&](const double *xa, const double *xb, double hij, int mask) {
    double sum = 0.0;
    for (int P = mask; P; P = (P - 1) & mask) sum += kern.w(std::sqrt(image_distsq(xa, xb, P)), hij);
    return sum;
  };

  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int maski = MIRROR ? plane_mask(x[i], reach) : 0;
    rho[i] += rmass[i] * kern.w(0.0, h[i]);
    if (MIRROR) rho[i] += rmass[i] * image_sum(x[i], x[i], h[i], maski);
    const int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      if (rsq >= cutsq[type[i]][type[j]]) continue;
      const double hij = 0.5 * (h[i] + h[j]);
      double w = kern.w(std::sqrt(rsq), hij);
      if (MIRROR) {
        const int common = maski & plane_mask(x[j], reach);
        // |x_i - x_j'| = |x_j - x_i'|: one image sum serves both particles
        if (common) w += image_sum(x[i], x[j], hij, common);
      }
      rho[i] += rmass[j] * w;
      if (NEWTON || j < nlocal) rho[j] += rmass[i] * w;
    }
  }
  if (NEWTON) {
    comm_stage = COMM_RHO;
    comm->reverse_comm(this);
  }
}

/* ---------------------------------------------------------------------- */

int PairMagi::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  if (comm_stage == COMM_ACTIVE) {
    for (int k = 0; k < n; k++) buf[m++] = actmark[list[k]];
    return m;
  }
  if (comm_stage == COMM_LEVEL) {
    for (int k = 0; k < n; k++) buf[m++] = near_levels[list[k]];
    return m;
  }
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    buf[m++] = avec->rho[j];
    buf[m++] = avec->e[j];
    buf[m++] = avec->p[j];
    buf[m++] = avec->cs[j];
    if (nstrength)
      for (int c = 0; c < 6; c++) buf[m++] = avec->s[j][c];
    if (wallheat) buf[m++] = avec->divv[j];
    if (activity) buf[m++] = avec->active[j];
  }
  return m;
}

void PairMagi::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_stage == COMM_ACTIVE) {
    for (int i = first; i < first + n; i++) actmark[i] = buf[m++];
    return;
  }
  if (comm_stage == COMM_LEVEL) {
    for (int i = first; i < first + n; i++) near_levels[i] = buf[m++];
    return;
  }
  for (int i = first; i < first + n; i++) {
    avec->rho[i] = buf[m++];
    avec->e[i] = buf[m++];
    avec->p[i] = buf[m++];
    avec->cs[i] = buf[m++];
    if (nstrength)
      for (int c = 0; c < 6; c++) avec->s[i][c] = buf[m++];
    if (wallheat) avec->divv[i] = buf[m++];
    if (activity) avec->active[i] = static_cast<int>(buf[m++]);
  }
}

int PairMagi::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (comm_stage == COMM_ACTIVE)
      buf[m++] = actmark[i];
    else if (comm_stage == COMM_RHO)
      buf[m++] = avec->rho[i];
    else
      for (int c = 0; c < 9; c++) buf[m++] = avec->vgrad[i][c];
  }
  return m;
}

void PairMagi::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    if (comm_stage == COMM_ACTIVE)
      actmark[j] = std::max(actmark[j], buf[m++]);
    else if (comm_stage == COMM_RHO)
      avec->rho[j] += buf[m++];
    else
      for (int c = 0; c < 9; c++) avec->vgrad[j][c] += buf[m++];
  }
}

/* ----------------------------------------------------------------------
   restart: settings, then each type's pair_coeff arguments, re-parsed
------------------------------------------------------------------------- */

void PairMagi::write_restart_settings(FILE *fp)
{
  const int ival[4] = {static_cast<int>(density), viscosity, kernel_dim, astress_n};
  const double dval[4] = {alpha, beta, eps_visc, astress_eps};
  fwrite(ival, sizeof(int), 4, fp);
  fwrite(dval, sizeof(double), 4, fp);
}

void PairMagi::read_restart_settings(FILE *fp)
{
  int ival[4];
  double dval[4];
  if (comm->me == 0) {
    utils::sfread(FLERR, ival, sizeof(int), 4, fp, nullptr, error);
    utils::sfread(FLERR, dval, sizeof(double), 4, fp, nullptr, error);
  }
  MPI_Bcast(ival, 4, MPI_INT, 0, world);
  MPI_Bcast(dval, 4, MPI_DOUBLE, 0, world);
  astress_n = ival[3];
  astress_eps = dval[3];
  density = static_cast<DensityMode>(ival[0]);
  viscosity = ival[1];
  kernel_dim = ival[2];
  alpha = dval[0];
  beta = dval[1];
  eps_visc = dval[2];
}

void PairMagi::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int t = 1; t <= atom->ntypes; t++) {
    const int len = eos[t] ? static_cast<int>(coeff_args[t].size()) : -1;
    fwrite(&len, sizeof(int), 1, fp);
    if (len > 0) fwrite(coeff_args[t].data(), 1, len, fp);
  }
}

void PairMagi::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  if (!allocated) allocate();
  for (int t = 1; t <= atom->ntypes; t++) {
    int len = 0;
    if (comm->me == 0) utils::sfread(FLERR, &len, sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&len, 1, MPI_INT, 0, world);
    if (len < 0) continue;
    std::string text(len, ' ');
    if (comm->me == 0 && len > 0) utils::sfread(FLERR, text.data(), 1, len, fp, nullptr, error);
    MPI_Bcast(text.data(), len, MPI_CHAR, 0, world);
    parse_material(t, utils::split_words(text));
  }
}

/* ---------------------------------------------------------------------- */

std::string PairMagi::describe_materials() const
{
  std::string out;
  for (int t = 1; t < (int) eos.size(); t++) {
    if (!eos[t]) continue;
    out += fmt::format("  type {}: eos {}, strength {}{}\n", t, eos[t]->describe(),
                       strength[t] ? strength[t]->describe() : "none",
                       htype[t] > 0.0 ? fmt::format(", h {}", htype[t]) : "");
  }
  return out;
}

std::string PairMagi::describe_terms() const
{
  const char *dens = density == CONTINUITY ? "continuity (eq. 24)"
      : density == CONTINUITY_VOLUME       ? "continuity/volume (eq. 19)"
                                           : "summation (eq. 23)";
  std::string out = fmt::format("  kernel: cubic B-spline, {}-d\n  density: {}\n", dimension, dens);
  out += viscosity ? fmt::format("  viscosity: alpha {} beta {} eps {}\n", alpha, beta, eps_visc)
                   : std::string("  viscosity: off\n");
  out += wallheat ? fmt::format("  wall heating: g1 {} g2 {} eps {}\n", g1, g2, eps_heat)
                  : std::string("  wall heating: off\n");
  out += nstrength ? fmt::format("  strength: on for {} type(s)\n", nstrength)
                   : std::string("  strength: off (no deviatoric stress work)\n");
  out += astress_eps > 0.0 ? fmt::format("  artificial stress: eps {} n {}\n", astress_eps, astress_n)
                           : std::string("  artificial stress: off\n");
  out += fmt::format("  mirror planes: {}\n", planes.size());
  return out;
}

/* ---------------------------------------------------------------------- */

double PairMagi::memory_usage()
{
  double bytes = Pair::memory_usage() + static_cast<double>(nmax_work) * (R_SIZE + A_SIZE) * sizeof(double) +
      static_cast<double>(nmax_astress) * AS_SIZE * sizeof(double);
  // the near lists (activity neighbors near)
  bytes += static_cast<double>(near_pairs.capacity() + near_ilist.capacity() + near_numneigh.capacity()) *
      sizeof(int);
  bytes += static_cast<double>(near_firstneigh.capacity()) * sizeof(int *);
  bytes += static_cast<double>(near_levels.capacity()) * (sizeof(double) + sizeof(char));
  return bytes;
}
