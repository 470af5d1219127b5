/* ----------------------------------------------------------------------
   MAGI-SPH: the energy guard of fix magi/leapfrog (see energy_guard.h).
------------------------------------------------------------------------- */

#include "energy_guard.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "error.h"
#include "lost_atoms.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

static constexpr int NWORST = 3;    // atoms named in the error

MagiEnergyGuard::MagiEnergyGuard(LAMMPS *lmp, double tolerance, int bits) :
    Pointers(lmp), tol(tolerance), groupbit(bits)
{
}

/* ---------------------------------------------------------------------- */

void MagiEnergyGuard::force_evaluated()
{
  const auto *avec = static_cast<AtomVecMagi *>(atom->avec);
  double **v = atom->v, **f = atom->f;
  const double *rmass = atom->rmass, *de = avec->de;
  const int *mask = atom->mask;
  double p = 0.0;
  const int n = atom->nlocal;
  // (on threads the partial sums add in another order: the guard's
  // energies move at round-off, the run's state does not)
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) schedule(static) reduction(+ : p) if (nthreads > 1)
#endif
  for (int i = 0; i < n; i++)
    if (mask[i] & groupbit) p += f[i][0] * v[i][0] + f[i][1] * v[i][1] + f[i][2] * v[i][2] + rmass[i] * de[i];
  ploc = p;
}

/* ---------------------------------------------------------------------- */

void MagiEnergyGuard::local_energies(double *ke_ie) const
{
  const auto *avec = static_cast<AtomVecMagi *>(atom->avec);
  double **v = atom->v;
  const double *rmass = atom->rmass, *e = avec->e;
  const int *mask = atom->mask;
  double ke = 0.0, ie = 0.0;
  const int n = atom->nlocal;
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) schedule(static) reduction(+ : ke, ie) if (nthreads > 1)
#endif
  for (int i = 0; i < n; i++)
    if (mask[i] & groupbit) {
      ke += 0.5 * rmass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
      ie += rmass[i] * e[i];
    }
  ke_ie[0] = ke;
  ke_ie[1] = ie;
}

bigint MagiEnergyGuard::remove_atoms_outside_box()
{
  double local = 0.0, all = 0.0;
  const bigint n = magi_remove_atoms_outside_box(lmp, &local, groupbit);
  if (n == 0) return 0;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  eref -= all;
  return n;
}

/* ----------------------------------------------------------------------
   a run starts: the first one sets the reference; a later one (or one
   read from a restart file) moves it by what changed the state between
   runs, so that only the steps count
------------------------------------------------------------------------- */

void MagiEnergyGuard::setup()
{
  // one reduction: the power and both energies
  double loc[3] = {ploc, 0.0, 0.0}, all[3];
  local_energies(loc + 1);
  MPI_Allreduce(loc, all, 3, MPI_DOUBLE, MPI_SUM, world);
  const double p = all[0], ke = all[1], ie = all[2];
  const double energy = ke + ie;
  if (!started) {
    eref = energy;
    work = 0.0;
    started = true;
  } else
    eref += energy - elast;
  elast = energy;
  pprev = p;
  // the scale starts from the energy content at the start of a run (an
  // edit between runs may add some)
  scale = std::max(scale, ke + std::fabs(ie));
}

/* ---------------------------------------------------------------------- */

void MagiEnergyGuard::step_done(double dt, double time)
{
  // one reduction a step: the power and both energies
  double loc[3] = {ploc, 0.0, 0.0}, all[3];
  local_energies(loc + 1);
  MPI_Allreduce(loc, all, 3, MPI_DOUBLE, MPI_SUM, world);
  work += 0.5 * dt * (pprev + all[0]);
  pprev = all[0];
  const double ke = all[1], ie = all[2];
  elast = ke + ie;
  const double d = elast - eref - work;
  // the scale grows with the energy in motion and heat, less what the
  // balance cannot account for (a blow-up's growth is all D), or with the
  // energy the balance expects, E_ref + W
  scale = std::max(scale, std::max(ke + std::fabs(ie) - std::fabs(d), std::fabs(eref + work)));
  // a non-finite balance is an overflow that the state and step checks name
  // with its cause (the guard would only say inf)
  if (!std::isfinite(d) || !std::isfinite(scale)) return;
  if (scale > 0.0 && std::fabs(d) > tol * scale) fail(ke, ie, d, time);
}

/* ----------------------------------------------------------------------
   the error: the drift, the energy terms and the atoms whose energy
   changes fastest (|f . v + m de| at the last force evaluation, with the
   step's final velocities), gathered from every rank
------------------------------------------------------------------------- */

void MagiEnergyGuard::fail(double ke, double ie, double d, double time)
{
  const auto *avec = static_cast<AtomVecMagi *>(atom->avec);
  double **v = atom->v, **f = atom->f;
  const double *rmass = atom->rmass, *de = avec->de, *e = avec->e;
  const int *mask = atom->mask;
  // local candidates: (|rate|, id, e, |v|)
  std::vector<double> mine(4 * NWORST, -1.0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double rate =
        std::fabs(f[i][0] * v[i][0] + f[i][1] * v[i][1] + f[i][2] * v[i][2] + rmass[i] * de[i]);
    for (int k = 0; k < NWORST; k++)
      if (rate > mine[4 * k]) {
        for (int j = NWORST - 1; j > k; j--) std::copy_n(&mine[4 * (j - 1)], 4, &mine[4 * j]);
        mine[4 * k] = rate;
        mine[4 * k + 1] = static_cast<double>(atom->tag[i]);
        mine[4 * k + 2] = e[i];
        mine[4 * k + 3] = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
        break;
      }
  }
  std::vector<double> all(mine.size() * comm->nprocs);
  MPI_Allgather(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), static_cast<int>(mine.size()),
                MPI_DOUBLE, world);
  std::vector<int> order;
  for (int k = 0; k < static_cast<int>(all.size() / 4); k++)
    if (all[4 * k] >= 0.0) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return all[4 * a] > all[4 * b]; });
  std::string atoms;
  for (int k = 0; k < std::min<int>(NWORST, order.size()); k++) {
    const double *c = &all[4 * order[k]];
    atoms += fmt::format("{}atom {} (rate {:.3g}, e {:.3g}, |v| {:.3g})", k ? ", " : "",
                         static_cast<tagint>(c[1]), c[0], c[2], c[3]);
  }
  error->all(FLERR,
             "fix magi/leapfrog guard energy: total energy drifted {:.3g} of its scale (tolerance {}) at t = {:.6g}, "
             "step {}: E {:.6g} against the reference {:.6g} plus external work {:.6g} (kinetic {:.6g}, internal "
             "{:.6g}, scale {:.6g}); fastest energy rates: {}. Lower cfl, or raise the tolerance "
             "(guard energy TOL, guard off)",
             d / scale, tol, time, update->ntimestep,
             elast, eref, work, ke, ie, scale, atoms);
}

/* ---------------------------------------------------------------------- */

void MagiEnergyGuard::pack(double *buf) const
{
  buf[0] = started ? 1.0 : 0.0;
  buf[1] = eref;
  buf[2] = work;
  buf[3] = pprev;
  buf[4] = elast;
  buf[5] = scale;
}

void MagiEnergyGuard::unpack(const double *buf)
{
  started = buf[0] != 0.0;
  eref = buf[1];
  work = buf[2];
  pprev = buf[3];
  elast = buf[4];
  scale = buf[5];
}
