/* ----------------------------------------------------------------------
   MAGI-SPH: activity flags (see activity.h).
------------------------------------------------------------------------- */

#include "activity/activity.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_magi.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <string>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

MagiActivity::MagiActivity(LAMMPS *lmp, Fix *fix, const Settings &s) :
    Pointers(lmp), set(s), owner(fix), pair(nullptr), avec(nullptr), near(lmp), rebuild(0),
    stage(COMM_FLAGS)
{
}

/* ----------------------------------------------------------------------
   activity on [vref vx vy vz] [threshold eps] [neighbors near|all]
   iarg: at "activity" on entry, after the last activity word on return
------------------------------------------------------------------------- */

MagiActivity::Settings MagiActivity::parse(LAMMPS *lmp, int narg, char **arg, int &iarg)
{
  Error *error = lmp->error;
  Settings act;
  if (strcmp(arg[iarg + 1], "on") != 0)
    error->all(FLERR, "fix magi/leapfrog: activity {} must be on or off", arg[iarg + 1]);
  iarg += 2;
  // a keyword given twice would silently keep the last value
  std::set<std::string> seen;
  while (iarg < narg) {
    const bool own = strcmp(arg[iarg], "vref") == 0 || strcmp(arg[iarg], "threshold") == 0 ||
        strcmp(arg[iarg], "neighbors") == 0;
    if (own && !seen.insert(arg[iarg]).second)
      error->all(FLERR, "fix magi/leapfrog: activity {} given twice", arg[iarg]);
    if (strcmp(arg[iarg], "vref") == 0) {
      if (iarg + 4 > narg) error->all(FLERR, "fix magi/leapfrog: activity vref needs vx vy vz");
      for (int k = 0; k < 3; k++) act.vref[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
      iarg += 4;
    } else if (strcmp(arg[iarg], "threshold") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "fix magi/leapfrog: activity threshold needs a value");
      act.threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(act.threshold >= 0.0 && act.threshold < 1.0))
        error->all(FLERR, "fix magi/leapfrog: activity threshold = {} must be in [0, 1)", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "neighbors") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "fix magi/leapfrog: activity neighbors needs near or all");
      if (strcmp(arg[iarg + 1], "near") == 0)
        act.near = true;
      else if (strcmp(arg[iarg + 1], "all") == 0)
        act.near = false;
      else
        error->all(FLERR, "fix magi/leapfrog: activity neighbors {} must be near or all", arg[iarg + 1]);
      iarg += 2;
    } else
      break;
  }
  return act;
}

/* ---------------------------------------------------------------------- */

void MagiActivity::init()
{
  avec = dynamic_cast<AtomVecMagi *>(atom->avec);
  pair = dynamic_cast<PairMagi *>(force->pair);
  if (!avec || !pair) error->all(FLERR, "fix magi/leapfrog activity needs atom_style magi and pair_style magi");
  if (pair->density_form() == magi::SUMMATION) {
    // summation sums over every atom's neighbors
    if (set.near)
      error->all(FLERR,
                 "fix magi/leapfrog activity neighbors near needs a continuity density (summation "
                 "sums over every atom's neighbors)");
    if (comm->me == 0)
      error->warning(FLERR,
                     "fix magi/leapfrog activity with summation density is not exact: the density "
                     "of an atom at rest changes when its neighbors move before it is activated");
  }
  if (set.near && !force->newton_pair)
    error->all(FLERR, "fix magi/leapfrog activity neighbors near needs newton on");
  varh = pair->variable_h();
  rebuild = 0;
}

/* ----------------------------------------------------------------------
   activity at the start of a run. Fresh (no run before, no restart file):
   an atom is inactive if it is at rest in the exact sense that makes its
   rates zero next to other such atoms: velocity vref, zero deviatoric
   stress, zero pressure. Continuing (a second run, a restart file): the
   flags carry over, so the run continues as if uninterrupted; an inactive
   atom is activated only if its state left rest by more than the
   threshold's scales since (a velocity or set command between runs).
------------------------------------------------------------------------- */

void MagiActivity::classify(bool continuing)
{
  const int nlocal = atom->nlocal;
  int *active = avec->active;
  double **v = atom->v, **s = avec->s;
  const double *vref = set.vref;
  bigint pressed = 0;
  for (int i = 0; i < nlocal; i++) {
    if (continuing) {
      if (!active[i] && departed(i)) active[i] = 1;
      continue;
    }
    bool rest = v[i][0] == vref[0] && v[i][1] == vref[1] && v[i][2] == vref[2];
    for (int k = 0; k < 6 && rest; k++) rest = s[i][k] == 0.0;
    if (rest && avec->p[i] != 0.0) {
      pressed++;
      rest = false;
    }
    active[i] = rest ? 0 : 1;
  }
  bigint all = 0;
  MPI_Allreduce(&pressed, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all && comm->me == 0)
    error->warning(FLERR,
                   "fix magi/leapfrog activity: {} atoms at rest have non-zero pressure and stay "
                   "active (set rho = rho0 and e so that P(rho, e) = 0 to let them rest)",
                   all);
}

/* ----------------------------------------------------------------------
   |a| dt against eps c, |drho| dt against eps rho, |de| dt against eps c^2,
   |L| dt against eps. With eps = 0: any non-zero rate.
------------------------------------------------------------------------- */

bool MagiActivity::significant(int i, double dt) const
{
  double **f = atom->f;
  const double c = avec->cs[i], eps = set.threshold;
  const double a = std::sqrt(f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2]) / atom->rmass[i];
  if (a * dt > eps * c) return true;
  if (std::fabs(avec->drho[i]) * dt > eps * avec->rho[i]) return true;
  if (std::fabs(avec->de[i]) * dt > eps * c * c) return true;
  if (pair->materials().count_strength()) {
    double l2 = 0.0;
    for (int k = 0; k < 9; k++) l2 += avec->vgrad[i][k] * avec->vgrad[i][k];
    if (std::sqrt(l2) * dt > eps) return true;
  }
  return false;
}

/* ----------------------------------------------------------------------
   |v - vref| against eps c, |P| and |S| against eps rho c^2. With eps = 0:
   any departure. Every step activates such atoms, so an atom inactive at
   the end of a step has not departed, and a continuation that finds it
   departed knows its state was changed between the runs.
------------------------------------------------------------------------- */

bool MagiActivity::departed(int i) const
{
  const double *v = atom->v[i], *s = avec->s[i], *vref = set.vref;
  const double c = avec->cs[i], eps = set.threshold;
  const double dv2 = (v[0] - vref[0]) * (v[0] - vref[0]) + (v[1] - vref[1]) * (v[1] - vref[1]) +
      (v[2] - vref[2]) * (v[2] - vref[2]);
  if (dv2 > eps * eps * c * c) return true;
  const double sc = eps * avec->rho[i] * c * c;
  if (std::fabs(avec->p[i]) > sc) return true;
  double ss = 0.0;
  for (int k = 0; k < 6; k++) ss += s[k] * s[k];
  return ss > sc * sc;
}

/* ----------------------------------------------------------------------
   Flag 2: active from the next step on (the integrator makes it 1 at the
   next step's start), so that the setup force of a restart written now
   sees the updated set this force saw.
------------------------------------------------------------------------- */

void MagiActivity::activate(int i)
{
  avec->active[i] = 2;
  // beyond the first hop of the near list: the next force needs a new one
  if (set.near && near.level_of(i) > 1.0) rebuild = 1;
}

bigint MagiActivity::count_active() const
{
  bigint n = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++) n += avec->active[i] != 0;
  MPI_Allreduce(&n, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void MagiActivity::prepare()
{
  // ghosts get their owners' flags, and with variable h their owners' h:
  // the pair sends h only in its force evaluation, after this, and dilate()
  // needs the h of this force (a stale ghost h would miss or add pairs)
  stage = COMM_FLAGS;
  comm->forward_comm(owner);

  if (set.near) {
    // LAMMPS rebuilt its ghosts this step (new indices): rebuild at its
    // cutoff; the active set outgrew the list on some rank: rebuild with
    // room for the motion since LAMMPS's build (up to skin per atom)
    int any = 0;
    MPI_Allreduce(&rebuild, &any, 1, MPI_INT, MPI_MAX, world);
    if (neighbor->lastcall == update->ntimestep || any) {
      const double rlist = neighbor->cutneighmax + (neighbor->lastcall == update->ntimestep ? 0.0 : neighbor->skin);
      // atoms in reach of a plane whose image moves against them are
      // updated although at rest (dilate): they seed the levels too, with a
      // skin of room for the motion until the next build
      const auto &mp = pair->mirror_planes();
      const int moving = mp.moving(set.vref);
      const double reach = pair->mirror_reach() + neighbor->skin;
      // variable h: the lists keep a pair within the two atoms' supports
      // plus the margin that rlist carries beyond the largest support
      const double margin = varh ? rlist - (neighbor->cutneighmax - neighbor->skin) : -1.0;
      double **x = atom->x;
      const int *active = avec->active;
      const int nall = atom->nlocal + atom->nghost;
      seed.resize(nall);
      for (int i = 0; i < nall; i++) seed[i] = active[i] || (moving && (mp.mask(x[i], reach) & moving));
      near.build(rlist, seed, [this]() { comm_levels(); }, margin, 0.5 * pair->kernel_of().support());
    }
    rebuild = 0;
  }
  dilate();
}

void MagiActivity::comm_levels()
{
  stage = COMM_LEVEL;
  comm->forward_comm(owner);
  stage = COMM_FLAGS;
}

/* ----------------------------------------------------------------------
   mark the updated set: the active atoms (flag 1; flag 2 is active from the
   next step, so the setup force of a continuation sees the set the last
   force saw) and the atoms within their kernel support (2 h_ij for the cubic), locals and
   ghosts. Atoms within reach of a mirror plane are in the set too when vref
   has a component normal to that plane (their images move against them).
------------------------------------------------------------------------- */

void MagiActivity::dilate()
{
  double **x = atom->x;
  const double *h = avec->h;
  const int *active = avec->active;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const double s2 = pair->kernel_of().support() * pair->kernel_of().support();
  if ((int) mark.size() < nall) mark.resize(atom->nmax);
  for (int i = 0; i < nall; i++) mark[i] = active[i] == 1 ? 1.0 : 0.0;

  const auto &mp = pair->mirror_planes();
  const int moving = mp.moving(set.vref);
  if (moving) {
    const double reach = pair->mirror_reach();
    for (int i = 0; i < nlocal; i++)
      if (active[i] != 1 && (mp.mask(x[i], reach) & moving)) mark[i] = 1.0;
  }

  // active == 1 as bytes: the pass reads one per pair, from a compact array
  if ((int) act_one.size() < nall) act_one.resize(atom->nmax);
  char *one = act_one.data();
  for (int i = 0; i < nall; i++) one[i] = active[i] == 1;
  const MagiHalfList hl = lists();
  for (int ii = 0; ii < hl.inum; ii++) {
    const int i = hl.ilist[ii];
    const int *jlist = hl.firstneigh[i];
    const int jnum = hl.numneigh[i];
    const char onei = one[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (one[j] == onei) continue;    // nothing to spread
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double hij = 0.5 * (h[i] + h[j]);
      if (dx * dx + dy * dy + dz * dz >= s2 * hij * hij) continue;
      mark[i] = mark[j] = 1.0;
    }
  }
  // marks on ghosts go to their owners (with newton off the owner has the
  // pair too), then every ghost gets its owner's final mark
  stage = COMM_MARK;
  if (force->newton_pair) comm->reverse_comm(owner);
  comm->forward_comm(owner);
  stage = COMM_FLAGS;
}

double MagiActivity::memory_usage() const
{
  return static_cast<double>(mark.capacity()) * sizeof(double) + static_cast<double>(act_one.capacity() + seed.capacity()) +
      near.memory_usage();
}

MagiHalfList MagiActivity::lists() const
{
  if (set.near) return near.lists();
  const NeighList *l = pair->list;
  return {l->inum, l->ilist, l->numneigh, l->firstneigh};
}

/* ---------------------------------------------------------------------- */

int MagiActivity::pack_forward_comm(int n, int *list, double *buf)
{
  const double *level = near.levels();
  if (stage == COMM_FLAGS && varh) {
    for (int k = 0; k < n; k++) {
      buf[2 * k] = avec->active[list[k]];
      buf[2 * k + 1] = avec->h[list[k]];
    }
    return 2 * n;
  }
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    buf[k] = stage == COMM_MARK ? mark[j] : stage == COMM_LEVEL ? level[j] : avec->active[j];
  }
  return n;
}

void MagiActivity::unpack_forward_comm(int n, int first, double *buf)
{
  double *level = near.levels();
  if (stage == COMM_FLAGS && varh) {
    for (int k = 0; k < n; k++) {
      avec->active[first + k] = static_cast<int>(buf[2 * k]);
      avec->h[first + k] = buf[2 * k + 1];
    }
    return;
  }
  for (int k = 0; k < n; k++) {
    const int i = first + k;
    if (stage == COMM_MARK)
      mark[i] = buf[k];
    else if (stage == COMM_LEVEL)
      level[i] = buf[k];
    else
      avec->active[i] = static_cast<int>(buf[k]);
  }
}

int MagiActivity::pack_reverse_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) buf[k] = mark[first + k];
  return n;
}

void MagiActivity::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int k = 0; k < n; k++) mark[list[k]] = std::max(mark[list[k]], buf[k]);
}
