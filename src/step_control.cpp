/* ----------------------------------------------------------------------
   MAGI-SPH: the time step of fix magi/leapfrog and where a run ends
   (step_control.h).
------------------------------------------------------------------------- */

#include "step_control.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "leapfrog_settings.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "pair_magi.h"
#include "thread_accum.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

static constexpr double BIG = magi::CflLaw::NO_LIMIT;
// the end counts as reached within this fraction of it (the sum of steps
// that land on it carries round-off)
static constexpr double END_TOLERANCE = 1e-12;

double MagiStepControl::time() const
{
  return update->atime + static_cast<double>(update->ntimestep - update->atimestep) * update->dt;
}

double MagiStepControl::end() const
{
  if (set.tstop > 0.0 && goal > 0.0) return std::min(set.tstop, goal);
  return set.tstop > 0.0 ? set.tstop : goal;
}

bool MagiStepControl::reached() const
{
  const double t = end();
  return t > 0.0 && time() >= t * (1.0 - END_TOLERANCE);
}

/* ---------------------------------------------------------------------- */

void MagiStepControl::next_step(int groupbit, const AtomVecMagi *avec, Fix *self)
{
  set_dt(cfl(groupbit, avec), self);
  schedule_end_output();
}

/* ----------------------------------------------------------------------
   the smallest step any atom of the group allows (physics/timestep.h)
------------------------------------------------------------------------- */

double MagiStepControl::cfl(int groupbit, const AtomVecMagi *avec) const
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **v = atom->v;
  // formulation total: the hourglass term's stiffness raises the signal
  // speed to c sqrt(1 + k G) (physics/total_lagrangian.h TL.9)
  const auto *pm = dynamic_cast<const PairMagi *>(force->pair);
  const double cfac = pm ? std::sqrt(1.0 + pm->hourglass_stiffness()) : 1.0;
  struct {
    double value;
    int rank;
  } local = {BIG, comm->me}, global;
  // pair_style magi/omp: on the pair's threads, each its range of atoms
  // (the atom found is the serial loop's: the first with the smallest step)
  const int nthr = pm && nlocal >= 4 * pm->threads() ? pm->threads() : 1;
  const int imin = magi_first_best(
      nlocal, nthr, local.value,
      [&](int i, double &dt) {
        if (!(mask[i] & groupbit)) return false;
        const double speed = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
        dt = set.law.step(avec->h[i], cfac * avec->cs[i], speed, -avec->drho[i] / avec->rho[i], avec->divv[i]);
        // a NaN step would lose every comparison: count it as 0, the worst
        if (!(dt > 0.0 && dt <= BIG)) dt = 0.0;
        return true;
      },
      [](double a, double b) { return a < b; }, [](double) { return false; });
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  double dt = global.value;
  if (dt <= 0.0) {
    // |v|^2 overflowing (|v| > 1e154) gives dt = h/inf = 0 exactly: the run
    // would do all its steps with the time frozen. The atom's values go to
    // every rank for one error->all (error->one's longer prefix would cut
    // them out of a Python exception).
    double bad[6] = {0, 0, 0, 0, 0, 0};    // step, tag, |v|, h, c, |v|^2 finite
    if (comm->me == global.rank) {
      const int i = imin;
      const double *vi = v[i];
      const double v2 = vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2];
      bad[0] = set.law.step(avec->h[i], cfac * avec->cs[i], std::sqrt(v2), -avec->drho[i] / avec->rho[i],
                            avec->divv[i]);
      bad[1] = static_cast<double>(atom->tag[i]);
      bad[2] = std::hypot(vi[0], vi[1], vi[2]);
      bad[3] = avec->h[i];
      bad[4] = avec->cs[i];
      bad[5] = std::isfinite(v2) ? 1.0 : 0.0;
    }
    MPI_Bcast(bad, 6, MPI_DOUBLE, global.rank, world);
    error->all(FLERR, "fix magi/leapfrog: time step {:.4g} from atom {} (|v| {:.4g}, h {:.4g}, c {:.4g}): {}",
               bad[0], static_cast<tagint>(bad[1]), bad[2], bad[3], bad[4],
               bad[5] != 0.0 ? "must be > 0 and finite" : "|v|^2 = inf");
  }
  if (dt >= BIG) dt = set.dtmax > 0.0 ? set.dtmax : update->dt;    // nothing moves, no sound
  if (dt < set.dtmin) {
    if (comm->me == global.rank && imin >= 0) {
      const int i = imin;
      error->one(FLERR,
                 "fix magi/leapfrog: time step {:.6g} below dtmin {:.6g} set by atom {} "
                 "(h {:.6g}, c {:.6g}, rho {:.6g}, e {:.6g}): the particle is crushed or its "
                 "state is unphysical",
                 dt, set.dtmin, atom->tag[i], avec->h[i], avec->cs[i], avec->rho[i], avec->e[i]);
    }
    MPI_Barrier(world);
    error->all(FLERR, "fix magi/leapfrog: time step {:.6g} below dtmin {:.6g}", dt, set.dtmin);
  }
  if (set.dtmax > 0.0) dt = std::min(dt, set.dtmax);
  if (end() > 0.0) {
    const double left = end() - time();
    if (left > 0.0 && dt > left) dt = left;
  }
  return dt;
}

/* ----------------------------------------------------------------------
   change the step as fix dt/reset does: book the elapsed time first, then
   tell every class that depends on the step size
------------------------------------------------------------------------- */

void MagiStepControl::set_dt(double dt, Fix *self)
{
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list())
    if (ifix != self) ifix->reset_dt();
  output->reset_dt();
}

/* ----------------------------------------------------------------------
   the next step lands on the end time: thermo output there, as LAMMPS
   does on the last step of a run (Output::write), with the computes it
   invokes told that they are needed then (energy tallied on that step)
------------------------------------------------------------------------- */

void MagiStepControl::schedule_end_output()
{
  const double t = end();
  if (!(t > 0.0)) return;
  if (time() + update->dt < t * (1.0 - END_TOLERANCE)) return;
  // the run ends there: LAMMPS's estimates (thermo cpuremain) and the
  // output it plans after this step's (Output::write) follow
  const bigint last = update->ntimestep + 1;
  if (update->laststep > last) update->laststep = last;
  if (output->next_thermo <= last) return;
  output->next_thermo = last;
  output->next = std::min(output->next, last);
  modify->addstep_compute(last);
}
