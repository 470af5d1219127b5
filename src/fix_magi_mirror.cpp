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
#include "pair_magi.h"

#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixMagiMirror::FixMagiMirror(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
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
      pl.coord = pl.side > 0 ? lo : hi;
      edge.push_back(face);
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
      edge.emplace_back();
    }
    planes.push_back(pl);
  }
}

/* ---------------------------------------------------------------------- */

void FixMagiMirror::init()
{
  auto pair = dynamic_cast<PairMagi *>(force->pair);
  if (!pair) error->all(FLERR, "fix magi/mirror requires pair_style magi");
  for (size_t k = 0; k < planes.size(); k++) {
    auto &pl = planes[k];
    if (!edge[k].empty()) pl.coord = pl.side > 0 ? domain->boxlo[pl.axis] : domain->boxhi[pl.axis];
  }
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++)
    for (const auto &pl : planes)
      if ((x[i][pl.axis] - pl.coord) * pl.side < 0.0)
        error->one(FLERR, "fix magi/mirror: atom {} lies on the wrong side of the {}{} plane at {}",
                   atom->tag[i], char('x' + pl.axis), pl.side > 0 ? "lo" : "hi", pl.coord);
  pair->set_planes(planes);
}

/* ---------------------------------------------------------------------- */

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
