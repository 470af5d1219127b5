/* ----------------------------------------------------------------------
   MAGI-SPH: fix magi/mirror
   fix ID all magi/mirror plane-spec [plane-spec ...]
     plane-spec = face coord [vel w] [clamp] | plane px py pz nx ny nz [vel w] [clamp]
     face = xlo | xhi | ylo | yhi | zlo | zhi (material on the inner side)
     coord = plane position, or EDGE for the box face
     plane: through point p with normal n (material on the side n points to)
     vel w = the plane moves along its normal at speed w (n.x = d0 + w t)
     clamp = the images carry the negated displacement (formulation total)
------------------------------------------------------------------------- */

#include "fix_magi_mirror.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "pair_magi.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

static std::string plane_name(const magi::Plane &pl, size_t k)
{
  if (pl.axis >= 0) return std::string(1, char('x' + pl.axis)) + (pl.side > 0 ? "lo" : "hi");
  return fmt::format("#{} (n {:.6g} {:.6g} {:.6g})", k + 1, pl.n[0], pl.n[1], pl.n[2]);
}

/* ---------------------------------------------------------------------- */

FixMagiMirror::FixMagiMirror(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), placed(false), moving(false), t0(0.0), synced(-1), work(0.0), power(0.0), bounce_work(0.0),
    pair(nullptr)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, "fix magi/mirror", error);
  if (strcmp(arg[1], "all") != 0)
    error->all(FLERR, "fix magi/mirror: the planes reflect every particle, use group all");
  int iarg = 3;
  while (iarg < narg) parse_plane(narg, arg, iarg);
  if (planes.size() > 3) error->all(FLERR, "fix magi/mirror: {} planes given, at most 3", planes.size());
  check_orthogonal();

  scalar_flag = 1;
  extscalar = 1;
  vector_flag = 1;
  size_vector = static_cast<int>(planes.size());
  extvector = 1;
  global_freq = 1;
}

/* ----------------------------------------------------------------------
   one plane-spec from arg[iarg]; iarg is left after it
------------------------------------------------------------------------- */

void FixMagiMirror::parse_plane(int narg, char **arg, int &iarg)
{
  const std::string face = arg[iarg];
  magi::Plane pl;
  bool is_edge = false;
  if (face == "plane") {
    if (iarg + 7 > narg) error->all(FLERR, "fix magi/mirror: plane needs px py pz nx ny nz");
    double p[3], nn[3];
    for (int a = 0; a < 3; a++) {
      p[a] = utils::numeric(FLERR, arg[iarg + 1 + a], false, lmp);
      nn[a] = utils::numeric(FLERR, arg[iarg + 4 + a], false, lmp);
    }
    if (nn[0] == 0.0 && nn[1] == 0.0 && nn[2] == 0.0)
      error->all(FLERR, "fix magi/mirror: plane normal 0 0 0 has no direction");
    if (domain->dimension == 2 && nn[2] != 0.0)
      error->all(FLERR, "fix magi/mirror: plane normal {} {} {} has a z component in a 2d run", nn[0], nn[1],
                 nn[2]);
    for (int a = 0; a < 3; a++)
      if (nn[a] != 0.0 && domain->periodicity[a])
        error->all(FLERR, "fix magi/mirror: plane normal {} {} {} along periodic {}: needs a non-periodic {} boundary",
                   nn[0], nn[1], nn[2], char('x' + a), char('x' + a));
    pl = magi::Plane::through(p, nn);
    iarg += 7;
  } else {
    if (face.size() != 3 || (face[0] != 'x' && face[0] != 'y' && face[0] != 'z') ||
        (face.substr(1) != "lo" && face.substr(1) != "hi"))
      error->all(FLERR, "fix magi/mirror: unknown face {}; use xlo, xhi, ylo, yhi, zlo, zhi or plane", face);
    if (iarg + 2 > narg) error->all(FLERR, "fix magi/mirror: face {} has no coordinate", face);
    const int axis = face[0] - 'x', side = face.substr(1) == "lo" ? 1 : -1;
    for (const auto &other : planes)
      if (other.axis == axis)
        error->all(FLERR, "fix magi/mirror: at most one plane per axis ({} given twice)", face[0]);
    if (axis == 2 && domain->dimension == 2) error->all(FLERR, "fix magi/mirror: plane {} along z in a 2d run", face);
    if (domain->periodicity[axis])
      error->all(FLERR, "fix magi/mirror: plane {} needs a non-periodic {} boundary", face, face[0]);
    const double lo = domain->boxlo[axis], hi = domain->boxhi[axis];
    double coord;
    if (strcmp(arg[iarg + 1], "EDGE") == 0) {
      coord = side > 0 ? lo : hi;    // until the first setup (place())
      is_edge = true;
    } else {
      coord = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      // a shrink-wrapped face may lie inside the plane's outer side (the box
      // of a restarted run hugs the atoms, not the plane)
      const bool shrink_lo = domain->boundary[axis][0] >= 2, shrink_hi = domain->boundary[axis][1] >= 2;
      const bool outside = side > 0 ? (coord > hi || (coord < lo && !shrink_lo))
                                    : (coord < lo || (coord > hi && !shrink_hi));
      if (outside)
        error->all(FLERR, "fix magi/mirror: plane {} {} lies outside the box ({} to {})", face, coord, lo, hi);
    }
    pl = magi::Plane::axis_aligned(axis, side, coord);
    iarg += 2;
  }
  if (iarg < narg && strcmp(arg[iarg], "vel") == 0) {
    if (iarg + 2 > narg) error->all(FLERR, "fix magi/mirror: vel needs the plane's normal speed w");
    pl.w = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (!std::isfinite(pl.w)) error->all(FLERR, "fix magi/mirror: vel {} must be finite", arg[iarg + 1]);
    moving = moving || pl.w != 0.0;
    iarg += 2;
  }
  if (iarg < narg && strcmp(arg[iarg], "clamp") == 0) {
    if (pl.w != 0.0) error->all(FLERR, "fix magi/mirror: a clamp plane cannot move (vel {})", pl.w);
    pl.clamp = true;
    iarg += 1;
  }
  planes.push_back(pl);
  origin.push_back(pl.d);
  edge.push_back(is_edge);
}

/* ----------------------------------------------------------------------
   the image in several planes is the reflection in each: the reflections
   commute (and the images are those of one rigid corner) only when the
   planes are mutually orthogonal
------------------------------------------------------------------------- */

void FixMagiMirror::check_orthogonal()
{
  for (size_t k = 0; k < planes.size(); k++)
    for (size_t l = k + 1; l < planes.size(); l++) {
      const double c = planes[k].dot_n(planes[l].n);
      if (std::fabs(c) > 1e-12)
        error->all(FLERR,
                   "fix magi/mirror: planes {} and {} are not orthogonal (n.n = {:.6g}); the images of "
                   "several planes need mutually orthogonal planes",
                   plane_name(planes[k], k), plane_name(planes[l], l), c);
    }
}

/* ---------------------------------------------------------------------- */

int FixMagiMirror::setmask()
{
  // a moving plane follows the clock and books its work
  return moving ? (INITIAL_INTEGRATE | POST_FORCE) : 0;
}

/* ---------------------------------------------------------------------- */

void FixMagiMirror::init()
{
  pair = dynamic_cast<PairMagi *>(force->pair);
  if (!pair) error->all(FLERR, "fix magi/mirror requires pair_style magi");
  // the pair holds one set of planes (the last fix's) and the integrator
  // reflects at one fix's (the first): two fixes would disagree. Checked
  // here, not in the constructor, so that unfix of one of them mends it.
  const auto mirrors = modify->get_fix_by_style("^magi/mirror$");
  if (mirrors.size() > 1)
    error->all(FLERR,
               "fix magi/mirror: fixes {} and {} both define planes; put all planes in one fix "
               "magi/mirror (it takes several faces)",
               mirrors[0]->id, mirrors[1]->id);
  // the activity unit marks the atoms near a plane at its near-list
  // builds; a plane that moves between builds would leave them behind
  if (moving)
    for (const auto &f : modify->get_fix_list()) {
      int dim = 0;
      if (f->extract("magi/selection", dim))
        error->all(FLERR, "fix magi/mirror: a moving plane (vel) needs activity off in fix {}", f->id);
    }
  // a clamp images the displacement from the reference: only the
  // total-Lagrangian solid has one
  for (size_t k = 0; k < planes.size(); k++)
    if (planes[k].clamp && !pair->total_lagrangian())
      error->all(FLERR, "fix magi/mirror: clamp plane {} needs pair_style magi formulation total",
                 plane_name(planes[k], k));
  if (!placed) place();
  synced = -1;
  sync();
  // the positions the user gave are checked for atoms on a plane once:
  // later an atom may land exactly on one (by the drift, or the rounding of
  // a reflection), the limit of an atom that approaches it; the atoms of a
  // continuation come from a run that was checked
  check_atoms(!placed && pair->restart_planes().empty());
  placed = true;
  pair->set_planes(planes);
}

/* ----------------------------------------------------------------------
   the first setup: an EDGE plane takes its box face and keeps it. A
   shrink-wrapped face follows the atoms; a plane that moved with it
   between runs would make run 10 + run 10 differ from run 20. After
   read_restart an EDGE plane, and a moving plane, takes the position of
   the plane of the run that wrote the file with the same normal and
   velocity. The clock of the moving planes starts here.
------------------------------------------------------------------------- */

void FixMagiMirror::place()
{
  t0 = simulated_time();
  for (size_t k = 0; k < planes.size(); k++) {
    auto &pl = planes[k];
    if (edge[k]) pl.place(pl.side > 0 ? domain->boxlo[pl.axis] : -domain->boxhi[pl.axis]);
    if (edge[k] || pl.w != 0.0)
      for (const auto &old : pair->restart_planes())
        if (old.axis == pl.axis && old.side == pl.side && old.w == pl.w && old.n[0] == pl.n[0] &&
            old.n[1] == pl.n[1] && old.n[2] == pl.n[2])
          pl.place(old.d);
    origin[k] = pl.d;
  }
}

double FixMagiMirror::simulated_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

/* ----------------------------------------------------------------------
   the moving planes to the time of this step (t^{n+1} once the step has
   begun), once per step, and the pair's copy with them
------------------------------------------------------------------------- */

void FixMagiMirror::sync()
{
  if (!moving || synced == update->ntimestep) return;
  synced = update->ntimestep;
  const double dt = simulated_time() - t0;
  for (size_t k = 0; k < planes.size(); k++)
    if (planes[k].w != 0.0) planes[k].place(origin[k] + planes[k].w * dt);
  if (pair) pair->set_planes(planes);
}

void FixMagiMirror::initial_integrate(int /*vflag*/)
{
  sync();
}

/* ----------------------------------------------------------------------
   the work of the moving planes: their power w n.F (F the force of their
   images on the material, MirrorPlanes::tally) at the start and the end
   of each step, trapezoidal in time like the leap-frog's kick, and the
   work of their impulses on atoms that crossed them (constrain())
------------------------------------------------------------------------- */

double FixMagiMirror::wall_power()
{
  // with the work of the atoms that bounced off a moving plane since the last call
  const double *f = pair->image_normal_force();
  double loc[4] = {f[0], f[1], f[2], bounce_work}, all[4];
  MPI_Allreduce(loc, all, 4, MPI_DOUBLE, MPI_SUM, world);
  bounce_work = 0.0;
  work += all[3];
  double p = 0.0;
  for (size_t k = 0; k < planes.size(); k++) p += planes[k].w * all[k];
  return p;
}

void FixMagiMirror::setup(int /*vflag*/)
{
  if (moving) power = wall_power();
}

void FixMagiMirror::post_force(int /*vflag*/)
{
  const double p = wall_power();
  work += 0.5 * update->dt * (power + p);
  power = p;
}

// the work done on the material by the moving planes since the fix's first run
double FixMagiMirror::compute_scalar()
{
  return work;
}

// the force of plane n's images on the material along its normal, at the
// last force evaluation
double FixMagiMirror::compute_vector(int n)
{
  if (!pair) return 0.0;
  double fn[3] = {0.0, 0.0, 0.0};
  MPI_Allreduce(pair->image_normal_force(), fn, 3, MPI_DOUBLE, MPI_SUM, world);
  return fn[n];
}

/* ----------------------------------------------------------------------
   every atom on the inner side; with on_plane_refused none on a plane
   (it would be its own image at distance 0, counted twice)
------------------------------------------------------------------------- */

void FixMagiMirror::check_atoms(bool on_plane_refused)
{
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++)
    for (size_t k = 0; k < planes.size(); k++) {
      const auto &pl = planes[k];
      const double d = pl.distance(x[i]);
      if (d < 0.0 && pl.axis >= 0)
        error->one(FLERR,
                   "fix magi/mirror: atom {} at {} = {} lies on the wrong side of the {} plane at {}",
                   atom->tag[i], char('x' + pl.axis), x[i][pl.axis], plane_name(pl, k), pl.coord);
      if (d < 0.0)
        error->one(FLERR, "fix magi/mirror: atom {} at ({}, {}, {}) lies {} on the wrong side of plane {}",
                   atom->tag[i], x[i][0], x[i][1], x[i][2], -d, plane_name(pl, k));
      if (d == 0.0 && on_plane_refused)
        error->one(FLERR,
                   "fix magi/mirror: atom {} at {} on the {} plane: place it half a spacing "
                   "inside (on the plane it is its own image at distance 0, counted twice)",
                   atom->tag[i],
                   pl.axis >= 0 ? fmt::format("{} = {}", char('x' + pl.axis), x[i][pl.axis])
                                : fmt::format("({}, {}, {})", x[i][0], x[i][1], x[i][2]),
                   plane_name(pl, k));
    }
}

/* ---------------------------------------------------------------------- */

// An atom that lands exactly on a plane stays there: its image coincides
// with it, and their pair term at distance 0 is finite (no force, W(0) in
// the density), the limit of an atom approaching the plane. Its next drift
// moves it inside, or across and back.
void FixMagiMirror::constrain(int i)
{
  sync();
  double *x = atom->x[i], *v = atom->v[i];
  double *vh = static_cast<AtomVecMagi *>(atom->avec)->vhalf[i];
  for (const auto &pl : planes)
    if (pl.distance(x) < 0.0) {
      // a moving plane's impulse 2 m (w - n.vh) n does the work w times it
      if (pl.w != 0.0) bounce_work += 2.0 * atom->rmass[i] * pl.w * (pl.w - pl.dot_n(vh));
      pl.reflect_point(x);
      pl.reflect_velocity(v);
      pl.reflect_velocity(vh);
    }
}
