/* ----------------------------------------------------------------------
   MAGI-SPH: the per-particle viscosity coefficients (see viscosity_switch.h).
------------------------------------------------------------------------- */

#include "viscosity_switch.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "error.h"
#include "pair_magi.h"

#include <utility>

using namespace LAMMPS_NS;

bool MagiViscositySwitch::init(const PairMagi &pair)
{
  mode = pair.visc_switch();
  limiter = pair.balsara();
  par = pair.switch_params();
  return mode || limiter;
}

/* ---------------------------------------------------------------------- */

void MagiViscositySwitch::before_setup_force(int groupbit, bool continuing)
{
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double *alpha = avec->alpha, *aprev = avec->alphaprev, *bal = avec->balsara, *bprev = avec->balsaraprev;
  tagint bad = 0;
  double badval = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (alpha[i] < 0.0) alpha[i] = par.alpha_min;
    if (aprev[i] < 0.0) aprev[i] = alpha[i];
    if (bal[i] < 0.0) bal[i] = 1.0;
    if (bprev[i] < 0.0) bprev[i] = bal[i];
    // (a relative tolerance: alpha_max scaled by alpha/alpha_max and back)
    if (mode && (alpha[i] < par.alpha_min || alpha[i] > par.alpha_max * (1.0 + 1e-14)) && !bad) {
      bad = atom->tag[i];
      badval = alpha[i];
    }
  }
  tagint badall = 0;
  MPI_Allreduce(&bad, &badall, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (badall) {
    double v = bad == badall ? badval : 0.0, vall = 0.0;
    MPI_Allreduce(&v, &vall, 1, MPI_DOUBLE, MPI_SUM, world);
    error->all(FLERR,
               "pair_style magi viscosity switch: atom {} has alpha {} outside [min {}, alpha_max {}]; "
               "set it with magi/set alpha, or change min",
               badall, vall, par.alpha_min, par.alpha_max);
  }
  if (!continuing) return;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    std::swap(alpha[i], aprev[i]);
    std::swap(bal[i], bprev[i]);
  }
}

/* ---------------------------------------------------------------------- */

void MagiViscositySwitch::after_setup_force(int groupbit, bool continuing)
{
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (continuing) {
      std::swap(avec->alpha[i], avec->alphaprev[i]);
      std::swap(avec->balsara[i], avec->balsaraprev[i]);
    } else if (limiter) {
      avec->balsaraprev[i] = avec->balsara[i];
      limit(i);
    }
  }
}

/* ---------------------------------------------------------------------- */

void MagiViscositySwitch::update(int groupbit, double dt)
{
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const double *rho = avec->rho, *drho = avec->drho, *divv = avec->divv, *h = avec->h, *cs = avec->cs;
  double *alpha = avec->alpha, *aprev = avec->alphaprev, *src = avec->alphasrc;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (mode) {
      // the continuity sum is -rho div v (fix magi/leapfrog's divv); an
      // atom at rest has drho = 0 exactly and, at alpha_min, keeps it
      const double d = -drho[i] / rho[i];
      const double a = alpha[i];
      aprev[i] = a;
      if (mode == MagiPairSettings::SWITCH_MORRIS) {
        src[i] = magi::morris_monaghan_source(par, a, d);
        alpha[i] = magi::morris_monaghan(par, a, d, h[i], cs[i], dt);
      } else {
        const double dd = (d - divv[i]) / dt;
        src[i] = magi::cullen_dehnen_source(par, dd, h[i], cs[i]);
        alpha[i] = magi::cullen_dehnen(par, a, dd, h[i], cs[i], dt);
      }
    }
    if (limiter) {
      avec->balsaraprev[i] = avec->balsara[i];
      limit(i);
    }
  }
}

void MagiViscositySwitch::limit(int i)
{
  auto avec = static_cast<AtomVecMagi *>(atom->avec);
  const double *l = avec->vgrad[i];
  avec->balsara[i] = magi::balsara(magi::divergence(l), magi::curl_norm(l), avec->h[i], avec->cs[i]);
}
