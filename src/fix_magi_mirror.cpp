/* ----------------------------------------------------------------------
   MAGI-SPH: fix magi/mirror
   fix ID group magi/mirror face coord [face coord ...]
     face = xlo | xhi | ylo | yhi | zlo | zhi (material on the inner side)
     coord = plane position, or EDGE for the box face
------------------------------------------------------------------------- */

#include "fix_magi_mirror.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "pair_magi.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;

static std::string face_name(const magi::Plane &pl)
{
  return std::string(1, char('x' + pl.axis)) + (pl.side > 0 ? "lo" : "hi");
}

/* ---------------------------------------------------------------------- */

FixMagiMirror::FixMagiMirror(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), placed(false)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, "fix magi/mirror", error);
  if ((narg - 3) % 2) error->all(FLERR, "fix magi/mirror: face {} has no coordinate", arg[narg - 1]);
  if (strcmp(arg[1], "all") != 0)
    error->all(FLERR, "fix magi/mirror: the planes reflect every particle, use group all");

  for (int iarg = 3; iarg < narg; iarg += 2) {
    const std::string face = arg[iarg];
    if (face.size() != 3 || (face[0] != 'x' && face[0] != 'y' && face[0] != 'z') ||
        (face.substr(1) != "lo" && face.substr(1) != "hi"))
      error->all(FLERR, "fix magi/mirror: unknown face {}; use xlo, xhi, ylo, yhi, zlo or zhi", face);
    magi::Plane pl;
    pl.axis = face[0] - 'x';
    pl.side = face.substr(1) == "lo" ? 1 : -1;
    for (const auto &other : planes)
      if (other.axis == pl.axis)
        error->all(FLERR, "fix magi/mirror: at most one plane per axis ({} given twice)", face[0]);
    if (pl.axis == 2 && domain->dimension == 2)
      error->all(FLERR, "fix magi/mirror: plane {} along z in a 2d run", face);
    if (domain->periodicity[pl.axis])
      error->all(FLERR, "fix magi/mirror: plane {} needs a non-periodic {} boundary", face, face[0]);
    const double lo = domain->boxlo[pl.axis], hi = domain->boxhi[pl.axis];
    if (strcmp(arg[iarg + 1], "EDGE") == 0) {
      pl.coord = pl.side > 0 ? lo : hi;    // until the first setup (place())
      edge.push_back(true);
    } else {
      pl.coord = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      // a shrink-wrapped face may lie inside the plane's outer side (the box
      // of a restarted run hugs the atoms, not the plane)
      const bool shrink_lo = domain->boundary[pl.axis][0] >= 2, shrink_hi = domain->boundary[pl.axis][1] >= 2;
      const bool outside = pl.side > 0 ? (pl.coord > hi || (pl.coord < lo && !shrink_lo))
                                       : (pl.coord < lo || (pl.coord > hi && !shrink_hi));
      if (outside)
        error->all(FLERR, "fix magi/mirror: plane {} {} lies outside the box ({} to {})", face,
                   pl.coord, lo, hi);
      edge.push_back(false);
    }
    planes.push_back(pl);
  }
}

/* ---------------------------------------------------------------------- */

void FixMagiMirror::init()
{
  auto pair = dynamic_cast<PairMagi *>(force->pair);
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
  if (!placed) place(pair);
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
   read_restart it takes the same face of the run that wrote the file.
------------------------------------------------------------------------- */

void FixMagiMirror::place(const PairMagi *pair)
{
  for (size_t k = 0; k < planes.size(); k++) {
    if (!edge[k]) continue;
    auto &pl = planes[k];
    pl.coord = pl.side > 0 ? domain->boxlo[pl.axis] : domain->boxhi[pl.axis];
    for (const auto &old : pair->restart_planes())
      if (old.axis == pl.axis && old.side == pl.side) pl.coord = old.coord;
  }
}

/* ----------------------------------------------------------------------
   every atom on the inner side; with on_plane_refused none on a plane
   (it would be its own image at distance 0, counted twice)
------------------------------------------------------------------------- */

void FixMagiMirror::check_atoms(bool on_plane_refused)
{
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++)
    for (const auto &pl : planes) {
      const double d = (x[i][pl.axis] - pl.coord) * pl.side;
      if (d < 0.0)
        error->one(FLERR,
                   "fix magi/mirror: atom {} at {} = {} lies on the wrong side of the {} plane at {}",
                   atom->tag[i], char('x' + pl.axis), x[i][pl.axis], face_name(pl), pl.coord);
      if (d == 0.0 && on_plane_refused)
        error->one(FLERR,
                   "fix magi/mirror: atom {} at {} = {} on the {} plane: place it half a spacing "
                   "inside (on the plane it is its own image at distance 0, counted twice)",
                   atom->tag[i], char('x' + pl.axis), x[i][pl.axis], face_name(pl));
    }
}

/* ---------------------------------------------------------------------- */

// An atom that lands exactly on a plane stays there: its image coincides
// with it, and their pair term at distance 0 is finite (no force, W(0) in
// the density), the limit of an atom approaching the plane. Its next drift
// moves it inside, or across and back.
void FixMagiMirror::constrain(int i)
{
  double *x = atom->x[i], *v = atom->v[i];
  double *vh = static_cast<AtomVecMagi *>(atom->avec)->vhalf[i];
  for (const auto &pl : planes) {
    const int a = pl.axis;
    if ((x[a] - pl.coord) * pl.side < 0.0) {
      x[a] = 2.0 * pl.coord - x[a];
      v[a] = -v[a];
      vh[a] = -vh[a];
    }
  }
}
