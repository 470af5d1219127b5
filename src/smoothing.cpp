/* ----------------------------------------------------------------------
   MAGI-SPH: the density-following smoothing length (see smoothing.h).
------------------------------------------------------------------------- */

#include "smoothing.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "error.h"
#include "material.h"
#include "neighbor.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   pair_coeff h onto the atoms, and each type's largest h (smoothing.h)
------------------------------------------------------------------------- */

void LAMMPS_NS::magi_type_smoothing(LAMMPS *lmp, const MagiMaterials &mat, bool variable, std::vector<double> &hmax)
{
  auto *avec = static_cast<AtomVecMagi *>(lmp->atom->avec);
  const int *type = lmp->atom->type;
  double *h = avec->h;
  std::vector<double> hloc(lmp->atom->ntypes + 1, 0.0);
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    if (mat.h(type[i]) > 0.0 && (!variable || avec->eta[i] == 0.0)) h[i] = mat.h(type[i]);
    hloc[type[i]] = std::max(hloc[type[i]], h[i]);
  }
  hmax.assign(hloc.size(), 0.0);
  MPI_Allreduce(hloc.data(), hmax.data(), static_cast<int>(hloc.size()), MPI_DOUBLE, MPI_MAX, lmp->world);
}

/* ---------------------------------------------------------------------- */

void LAMMPS_NS::magi_smoothing_bounds(LAMMPS *lmp, const MagiMaterials &mat, const std::vector<double> &hmax_atoms,
                                      std::vector<double> &hcap)
{
  Atom *atom = lmp->atom;
  const int ntypes = atom->ntypes;
  hcap.resize(ntypes + 1, 0.0);
  for (int t = 1; t <= ntypes; t++) {
    if (mat.hmax(t) > 0.0)
      hcap[t] = mat.hmax(t);
    else if (!(hcap[t] > 0.0))
      hcap[t] = hmax_atoms[t];
    if (mat.hmin(t) > 0.0 && hcap[t] > 0.0 && !(mat.hmin(t) < hcap[t]))
      lmp->error->all(FLERR, "pair_coeff magi {} {} hmin {} must be below the type's hmax {}", t, t, mat.hmin(t),
                      hcap[t]);
  }
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    const double h = avec->h[i];
    if (h > hcap[t])
      lmp->error->one(FLERR,
                      "pair_style magi smoothing density: atom {} (type {}) has h {} above the type's hmax {}; "
                      "give pair_coeff {} {} hmax",
                      atom->tag[i], t, h, hcap[t], t, t);
    if (h < mat.hmin(t))
      lmp->error->one(FLERR, "pair_style magi smoothing density: atom {} (type {}) has h {} below pair_coeff hmin {}",
                      atom->tag[i], t, h, mat.hmin(t));
  }
}

/* ---------------------------------------------------------------------- */

void LAMMPS_NS::magi_write_h_bounds(LAMMPS *lmp, FILE *fp, const std::vector<double> &hcap)
{
  std::vector<double> cap(lmp->atom->ntypes + 1, 0.0);
  std::copy_n(hcap.begin(), std::min(hcap.size(), cap.size()), cap.begin());
  fwrite(cap.data(), sizeof(double), cap.size(), fp);
}

std::vector<double> LAMMPS_NS::magi_read_h_bounds(LAMMPS *lmp, FILE *fp, bool legacy)
{
  if (auto *av = dynamic_cast<AtomVecMagi *>(lmp->atom->avec)) av->restart_without_eta = legacy;
  std::vector<double> hcap(lmp->atom->ntypes + 1, 0.0);
  if (legacy) return hcap;
  if (lmp->comm->me == 0)
    utils::sfread(FLERR, hcap.data(), sizeof(double), hcap.size(), fp, nullptr, lmp->error);
  MPI_Bcast(hcap.data(), hcap.size(), MPI_DOUBLE, 0, lmp->world);
  return hcap;
}

/* ---------------------------------------------------------------------- */

void MagiSmoothing::init(const magi::Kernel &kernel, double eta, int clamp_bounds, const MagiMaterials &mat,
                         const std::vector<double> &hcap)
{
  const int dimension = kernel.dimension();
  half_support = 0.5 * kernel.support();
  eta_set = eta;
  clamp = clamp_bounds;
  law.assign(atom->ntypes + 1, magi::SmoothingLaw());
  for (int t = 1; t <= atom->ntypes; t++) {
    law[t].dim = dimension;
    law[t].hmin = mat.defined(t) ? mat.hmin(t) : 0.0;
    law[t].hmax = t < static_cast<int>(hcap.size()) ? hcap[t] : 0.0;
  }
}

/* ---------------------------------------------------------------------- */

void MagiSmoothing::assign_eta(int groupbit)
{
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || avec->eta[i] > 0.0) continue;
    const magi::SmoothingLaw &l = law[atom->type[i]];
    avec->eta[i] = eta_set > 0.0 ? eta_set : l.eta_of(avec->h[i], atom->rmass[i], avec->rho[i]);
  }
}

/* ---------------------------------------------------------------------- */

int MagiSmoothing::set_h(int i) const
{
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  int bound;
  avec->h[i] = law[atom->type[i]].h_of(atom->rmass[i], avec->rho[i], avec->eta[i], bound);
  return bound;
}

void MagiSmoothing::update(int groupbit)
{
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  const int *mask = atom->mask;
  int bad = -1, badbound = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int bound = set_h(i);
    if (bound && !clamp && bad < 0) bad = i, badbound = bound;
  }
  if (clamp) return;
  int any = bad >= 0, all = 0;
  MPI_Allreduce(&any, &all, 1, MPI_INT, MPI_MAX, world);
  if (!all) return;
  if (bad >= 0) {
    const int t = atom->type[bad];
    const magi::SmoothingLaw &l = law[t];
    const double hfree = l.h_free(atom->rmass[bad], avec->rho[bad], avec->eta[bad]);
    if (badbound > 0)
      error->one(FLERR,
                 "atom {} (type {}) reached hmax {} (h would be {:.6g}): raise pair_coeff {} {} hmax "
                 "(the ghost cutoff is support * hmax + skin), or smoothing density bound clamp",
                 atom->tag[bad], t, l.hmax, hfree, t, t);
    error->one(FLERR,
               "atom {} (type {}) reached hmin {} (h would be {:.6g}): lower pair_coeff {} {} hmin, or "
               "smoothing density bound clamp",
               atom->tag[bad], t, l.hmin, hfree, t, t);
  }
  MPI_Barrier(world);
  error->all(FLERR, "pair_style magi smoothing density: an atom reached its h bound");
}

/* ---------------------------------------------------------------------- */

void MagiSmoothing::sync_radius()
{
  const double *h = static_cast<AtomVecMagi *>(atom->avec)->h;
  double *radius = atom->radius;
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) radius[i] = half_support * h[i];
}

void MagiSmoothing::record_build()
{
  double **x = atom->x;
  const double *h = static_cast<AtomVecMagi *>(atom->avec)->h;
  nbuild = atom->nlocal;
  xbuild.resize(3 * static_cast<size_t>(nbuild));
  hbuild.resize(nbuild);
  for (int i = 0; i < nbuild; i++) {
    for (int k = 0; k < 3; k++) xbuild[3 * i + k] = x[i][k];
    hbuild[i] = h[i];
  }
}

/* ----------------------------------------------------------------------
   a pair within k (h_i + h_j) now (k = support/2: its support) was within
   k (h_i^b + h_j^b) + skin at the build while every atom's |x - x^b| +
   k max(0, h - h^b) stays below skin/2; LAMMPS checks the drift alone, this
   adds the growth of the radius
------------------------------------------------------------------------- */

bool MagiSmoothing::must_rebuild()
{
  double **x = atom->x;
  const double *h = static_cast<AtomVecMagi *>(atom->avec)->h;
  const double half = 0.5 * neighbor->skin;
  int trip = atom->nlocal != nbuild;    // the owned atoms changed without a build: rebuild
  for (int i = 0; i < nbuild && !trip; i++) {
    const double dx = x[i][0] - xbuild[3 * i], dy = x[i][1] - xbuild[3 * i + 1], dz = x[i][2] - xbuild[3 * i + 2];
    const double grow = half_support * std::max(0.0, h[i] - hbuild[i]);
    if (std::sqrt(dx * dx + dy * dy + dz * dz) + grow >= half) trip = 1;
  }
  int any = 0;
  MPI_Allreduce(&trip, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) nforced++;
  return any != 0;
}

double MagiSmoothing::memory_usage() const
{
  return sizeof(double) * (xbuild.capacity() + hbuild.capacity());
}
