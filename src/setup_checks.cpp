/* ----------------------------------------------------------------------
   MAGI-SPH: checks of a scene before it runs (see setup_checks.h).
------------------------------------------------------------------------- */

#include "setup_checks.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "lammps.h"
#include "material.h"
#include "modify.h"
#include "pair_settings.h"
#include "thread_accum.h"
#include "update.h"

#include "physics/smoothing.h"
#include "physics/sph_pair.h"
#include "physics/state_check.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void LAMMPS_NS::magi_check_integrator(LAMMPS *lmp)
{
  Modify *modify = lmp->modify;
  if (!modify->get_fix_by_style("^magi/leapfrog$").empty()) return;
  for (const auto &f : modify->get_fix_list())
    if (f->time_integrate)
      lmp->error->all(FLERR,
                      "pair_style magi: fix {} ({}) moves atoms but leaves density, energy and stress "
                      "unintegrated: use fix magi/leapfrog",
                      f->id, f->style);
}

/* ---------------------------------------------------------------------- */

void LAMMPS_NS::magi_check_smoothing(LAMMPS *lmp, const MagiPairSettings &set, const MagiMaterials &mat)
{
  if (set.smoothing == MagiPairSettings::FIXED) {
    for (int t = 1; t <= lmp->atom->ntypes; t++)
      if (mat.defined(t) && (mat.hmin(t) > 0.0 || mat.hmax(t) > 0.0))
        lmp->error->all(FLERR, "pair_coeff magi {} {} hmin/hmax need pair_style magi smoothing density (h is fixed)",
                        t, t);
    return;
  }
  // artificial stress: its spacing is dp = h/eta (physics/sph_pair.h
  // fill_astress), inside the support S h only if eta > 1/S; eta is the atom's,
  // or the one it gets at the run's setup (the setting, or initial's
  // h/(m/rho)^(1/d)). A fixed-h run's (m/rho0)^(1/d) is not checked here.
  if (set.terms.astress_eps > 0.0) {
    Atom *atom = lmp->atom;
    auto avec = static_cast<AtomVecMagi *>(atom->avec);
    magi::SmoothingLaw law;
    law.dim = set.kernel_dim == 1 ? 1 : lmp->domain->dimension;
    const double support = magi::Kernel::support_of(set.kernel);
    for (int i = 0; i < atom->nlocal; i++) {
      const double eta = avec->eta[i] > 0.0 ? avec->eta[i]
          : set.eta > 0.0                   ? set.eta
                                            : law.eta_of(avec->h[i], atom->rmass[i], avec->rho[i]);
      if (!(eta > 1.0 / support))
        lmp->error->one(FLERR,
                        "artificial/stress: atom {} (type {}) has eta {:.6g} <= 1/{}: its spacing h/eta >= {}h, W = 0 "
                        "there; raise h or smoothing density eta",
                        atom->tag[i], atom->type[i], eta, support, support);
    }
  }
  if (lmp->modify->get_fix_by_style("^magi/leapfrog$").empty())
    lmp->error->all(FLERR, "pair_style magi smoothing density needs fix magi/leapfrog: it sets h from the density "
                           "and the neighbor radii");
}

/* ---------------------------------------------------------------------- */

void LAMMPS_NS::magi_check_line(LAMMPS *lmp)
{
  Atom *atom = lmp->atom;
  Domain *domain = lmp->domain;
  if (domain->dimension != 2) lmp->error->all(FLERR, "pair_style magi dimension 1 needs a 2d box (dimension 2)");
  if (domain->yperiodic) lmp->error->all(FLERR, "pair_style magi dimension 1 needs a non-periodic y boundary");
  double ymin = 1.0e300, ymax = -1.0e300, all[2];
  for (int i = 0; i < atom->nlocal; i++) {
    ymin = std::min(ymin, atom->x[i][1]);
    ymax = std::max(ymax, atom->x[i][1]);
  }
  double loc[2] = {ymin, -ymax};
  MPI_Allreduce(loc, all, 2, MPI_DOUBLE, MPI_MIN, lmp->world);
  if (atom->natoms > 0 && all[0] != -all[1])
    lmp->error->all(FLERR, "pair_style magi dimension 1: all atoms must have the same y (found {} to {})", all[0],
                    -all[1]);
}

/* ---------------------------------------------------------------------- */

void LAMMPS_NS::magi_check_atoms(LAMMPS *lmp, const MagiMaterials &mat, const magi::PairTerms &terms)
{
  Atom *atom = lmp->atom;
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  const double support = terms.kernel->support();
  for (int i = 0; i < atom->nlocal; i++) {
    const double h = avec->h[i];
    if (!(h > 0.0))
      lmp->error->one(FLERR, "pair_style magi: atom {} has smoothing length h = {}; set it with magi/set or pair_coeff h",
                      atom->tag[i], h);
    if (!(avec->rho[i] > 0.0))
      lmp->error->one(FLERR, "pair_style magi: atom {} has density rho = {}; set it with magi/set", atom->tag[i],
                      avec->rho[i]);
    if (!(atom->rmass[i] > 0.0))
      lmp->error->one(FLERR, "pair_style magi: atom {} has mass = {}; set it with magi/set or set mass",
                      atom->tag[i], atom->rmass[i]);
    if (!std::isfinite(support * support * h * h))
      lmp->error->one(FLERR, "pair_style magi: atom {} has h = {}: its kernel support ({}h)^2 overflows",
                      atom->tag[i], h, support);
    if (terms.astress_eps > 0.0 && !terms.astress_dp_h) {
      double as[magi::asr::SIZE];
      const double zero[6] = {0, 0, 0, 0, 0, 0};
      const int t = atom->type[i];
      magi::fill_astress(terms, as, zero, 0.0, avec->rho[i], atom->rmass[i], mat.reference_density(t), h, 0.0);
      if (!(as[magi::asr::DP] < support * h))
        lmp->error->one(FLERR,
                        "artificial/stress: atom {} (type {}) has spacing {:.6g} >= {}h = {:.6g}: W = 0 there "
                        "(spacing (m/rho0)^(1/d)); raise h",
                        atom->tag[i], t, as[magi::asr::DP], support, support * h);
    }
  }
}

/* ---------------------------------------------------------------------- */

void LAMMPS_NS::magi_check_neighbors(LAMMPS *lmp, const std::vector<double> &count, const magi::Kernel &kernel,
                                     double hmax)
{
  const int dimension = kernel.dimension();
  const double support = kernel.support();
  Atom *atom = lmp->atom;
  const int ntypes = atom->ntypes;
  // per type: atoms, neighbors, atoms with a neighbor
  std::vector<double> loc(3 * (ntypes + 1), 0.0), all(3 * (ntypes + 1), 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    loc[3 * t] += 1.0;
    loc[3 * t + 1] += count[i];
    loc[3 * t + 2] += count[i] > 0.0 ? 1.0 : 0.0;
  }
  MPI_Allreduce(loc.data(), all.data(), 3 * (ntypes + 1), MPI_DOUBLE, MPI_SUM, lmp->world);
  const double needs = dimension == 1 ? 1.0 : dimension == 2 ? 4.0 : 13.0;
  for (int t = 1; t <= ntypes; t++) {
    const double n = all[3 * t], mean = n > 0.0 ? all[3 * t + 1] / n : 0.0;
    if (n < 2.0) continue;    // a lone particle is isolated by design
    if (all[3 * t + 2] == 0.0)
      lmp->error->all(FLERR,
                      "pair_style magi: none of the {} atoms of type {} has a neighbor within {}h (largest "
                      "h {}): h is far below the particle spacing",
                      static_cast<long>(n), t, support, hmax);
    if (mean < needs && lmp->comm->me == 0)
      lmp->error->warning(FLERR,
                          "pair_style magi: atoms of type {} have {:.3g} neighbors within {}h on average; "
                          "the {}-d kernel needs {} or more ({}h = 2 spacings gives {}): raise h",
                          t, mean, support, dimension, needs, support, 2.0 * needs);
  }
}

/* ---------------------------------------------------------------------- */

void LAMMPS_NS::magi_check_states(LAMMPS *lmp, const MagiMaterials &mat)
{
  Atom *atom = lmp->atom;
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    const double c = avec->cs[i];
    if (!std::isfinite(avec->p[i]) || !std::isfinite(c))
      lmp->error->one(FLERR,
                      "pair_style magi: atom {} (type {}) has pressure {} and sound speed {} at rho {} and e {}: "
                      "its material ({}) overflows there; check the input values",
                      atom->tag[i], atom->type[i], avec->p[i], c, avec->rho[i], avec->e[i],
                      mat.words_of(atom->type[i]));
    // the sums square speeds and multiply them with pressures: a speed whose
    // fourth power overflows gives infinities a step later
    const double v2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    if (!std::isfinite(c * c * c * c))
      lmp->error->one(FLERR,
                      "pair_style magi: atom {} (type {}) has sound speed {} at rho {} and e {}: too large for the "
                      "sums (its 4th power overflows); check e and the material",
                      atom->tag[i], atom->type[i], c, avec->rho[i], avec->e[i]);
    if (!std::isfinite(v2 * v2))
      lmp->error->one(FLERR, "pair_style magi: atom {} has speed {}: too large for the sums (its 4th power overflows)",
                      atom->tag[i], std::sqrt(v2));
  }
}

/* ---------------------------------------------------------------------- */

void LAMMPS_NS::magi_check_particle_states(LAMMPS *lmp, const MagiMaterials &mat, int nthreads)
{
  Atom *atom = lmp->atom;
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  const int nlocal = atom->nlocal;
  double **x = atom->x, **v = atom->v;
  const double *rho = avec->rho, *e = avec->e, *p = avec->p, *cs = avec->cs;
  auto state_of = [&](int i) {
    return magi::ParticleState{rho[i], e[i], p[i], cs[i], x[i], v[i], mat.admissible(i)};
  };
  // the particle to name: the root of the trouble first (the first atom
  // of the highest severity; on the pair's threads, per range)
  int worst = 0;
  const int nthr = nlocal >= 4 * nthreads ? nthreads : 1;
  const int bad = magi_first_best(
      nlocal, nthr, worst,
      [&](int i, int &sev) {
        sev = magi::state_severity(state_of(i));
        return true;
      },
      [](int a, int b) { return a > b; }, [](int sev) { return sev >= 3; });
  struct {
    int sev, rank;
  } local = {worst, lmp->comm->me}, global;
  MPI_Allreduce(&local, &global, 1, MPI_2INT, MPI_MAXLOC, lmp->world);
  if (global.sev == 0) return;
  const bigint step = lmp->update->ntimestep;
  if (lmp->comm->me == global.rank) {
    const int i = bad;
    const magi::BadState b = magi::describe_bad_state(state_of(i));
    lmp->error->one(FLERR,
                    "fix magi/leapfrog: atom {} (type {}) at step {} has {} (rho {:.6g}, e {:.6g}, h {:.6g}): {}",
                    atom->tag[i], atom->type[i], step, b.what, rho[i], e[i], avec->h[i], b.cause);
  }
  MPI_Barrier(lmp->world);
  lmp->error->all(FLERR, "fix magi/leapfrog: unphysical particle state at step {}", step);
}
