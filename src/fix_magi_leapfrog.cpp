/* ----------------------------------------------------------------------
   MAGI-SPH: fix magi/leapfrog.

   The report's leap-frog (eqs. 41-45) with a variable step dt^n from the
   CFL limit, written in kick-drift-kick form so that LAMMPS's two
   integration hooks bracket one force evaluation. With a^n = F^n/m and the
   rates drho^n, de^n, L^n of the force evaluation at t^n:

   initial_integrate (before the force of step n+1):
     v^{n+1/2} = v^n + dt^n/2 a^n, x^{n+1} = x^n + dt^n v^{n+1/2}    (45)
     chained over steps this is v^{n+1/2} = v^{n-1/2} + (dt^n + dt^{n-1})/2 a^n,
     the report's eq. (42), with the full-step velocity v^n in between.
     rho, e, S: rho^{n+1} = rho^n + dt^n drho^n, e and S likewise       (41, 43, 44)
     with the plastic return (39), then P and c from the EOS; the rates at
     t^{n+1} use these and the velocity estimate v^n + dt^n a^n.
   final_integrate (after the force of step n+1):
     v^{n+1} = v^{n+1/2} + dt^n/2 a^{n+1}
     scheme centred (default): rho^{n+1} = rho^n + dt^n (drho^n + drho^{n+1})/2,
       e and S likewise, the plastic return, the EOS: second order in dt.
     scheme report: the forward values of initial_integrate are kept, as
       eqs. (41), (43), (44) print them: first order in dt for rho, e, S.
   end_of_step: dt^{n+1} = omega min h/(c + |v|) from the state at t^{n+1}.
------------------------------------------------------------------------- */

#include "fix_magi_leapfrog.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_magi_mirror.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "pair_magi.h"
#include "timer.h"
#include "update.h"

#include "physics/viscosity.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr double BIG = 1.0e300;

/* ----------------------------------------------------------------------
   fix ID group magi/leapfrog [cfl omega] [signal report|viscous] [scheme centred|report]
                              [wallheat g1 g2 [eps e] | off] [tstop T] [dtmin dt] [dtmax dt]
                              [activity on [vref vx vy vz] [threshold eps] [neighbors near|all] | off]
                              [account yes|no]
------------------------------------------------------------------------- */

FixMagiLeapfrog::FixMagiLeapfrog(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), cfl(0.3), viscous_signal(0), centred(1), wallheat(0), g1(0.5), g2(1.0), eps_heat(0.1),
    tstop(-1.0), dtmin(0.0), dtmax(0.0), nlost(0), stopped(0), rates_valid(0), activity(0),
    vref{0.0, 0.0, 0.0}, threshold(0.0), account(1), nupdate(0), nupdate_skipped(0),
    near(0), near_builds0(0), pair(nullptr), mirror(nullptr), avec(nullptr)
{
  time_integrate = 1;
  restart_global = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;

  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "cfl") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog cfl", error);
      cfl = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(cfl > 0.0 && cfl <= 1.0))
        error->all(FLERR, "fix magi/leapfrog: cfl = {} must be in (0, 1]", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "wallheat") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog wallheat", error);
      if (strcmp(arg[iarg + 1], "off") == 0) {
        wallheat = 0;
        iarg += 2;
        continue;
      }
      if (iarg + 3 > narg) error->all(FLERR, "fix magi/leapfrog wallheat needs g1 g2, or off");
      wallheat = 1;
      g1 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      g2 = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (g1 < 0.0) error->all(FLERR, "fix magi/leapfrog: wallheat g1 = {} must be >= 0", g1);
      if (g2 < 0.0) error->all(FLERR, "fix magi/leapfrog: wallheat g2 = {} must be >= 0", g2);
      iarg += 3;
      if (iarg + 1 < narg && strcmp(arg[iarg], "eps") == 0) {
        eps_heat = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (!(eps_heat > 0.0))
          error->all(FLERR, "fix magi/leapfrog: wallheat eps = {} must be > 0", eps_heat);
        iarg += 2;
      }
    } else if (key == "signal") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog signal", error);
      if (strcmp(arg[iarg + 1], "report") == 0)
        viscous_signal = 0;
      else if (strcmp(arg[iarg + 1], "viscous") == 0)
        viscous_signal = 1;
      else
        error->all(FLERR, "fix magi/leapfrog: unknown signal {}; use report or viscous", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "scheme") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog scheme", error);
      if (strcmp(arg[iarg + 1], "centred") == 0 || strcmp(arg[iarg + 1], "centered") == 0)
        centred = 1;
      else if (strcmp(arg[iarg + 1], "report") == 0)
        centred = 0;
      else
        error->all(FLERR, "fix magi/leapfrog: unknown scheme {}; use centred or report", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "tstop") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog tstop", error);
      tstop = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(tstop > 0.0)) error->all(FLERR, "fix magi/leapfrog: tstop = {} must be > 0", tstop);
      iarg += 2;
    } else if (key == "dtmin" || key == "dtmax") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog " + key, error);
      const double val = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(val > 0.0)) error->all(FLERR, "fix magi/leapfrog: {} = {} must be > 0", key, val);
      (key == "dtmin" ? dtmin : dtmax) = val;
      iarg += 2;
    } else if (key == "activity") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog activity", error);
      if (strcmp(arg[iarg + 1], "off") == 0) {
        activity = 0;
        iarg += 2;
        continue;
      }
      if (strcmp(arg[iarg + 1], "on") != 0)
        error->all(FLERR, "fix magi/leapfrog: activity {} must be on or off", arg[iarg + 1]);
      activity = 1;
      iarg += 2;
      while (iarg < narg) {
        if (strcmp(arg[iarg], "vref") == 0) {
          if (iarg + 4 > narg) error->all(FLERR, "fix magi/leapfrog: activity vref needs vx vy vz");
          for (int k = 0; k < 3; k++) vref[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
          iarg += 4;
        } else if (strcmp(arg[iarg], "threshold") == 0) {
          if (iarg + 2 > narg) error->all(FLERR, "fix magi/leapfrog: activity threshold needs a value");
          threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
          if (!(threshold >= 0.0 && threshold < 1.0))
            error->all(FLERR, "fix magi/leapfrog: activity threshold = {} must be in [0, 1)", arg[iarg + 1]);
          iarg += 2;
        } else if (strcmp(arg[iarg], "neighbors") == 0) {
          if (iarg + 2 > narg) error->all(FLERR, "fix magi/leapfrog: activity neighbors needs near or all");
          if (strcmp(arg[iarg + 1], "near") == 0)
            near = 1;
          else if (strcmp(arg[iarg + 1], "all") == 0)
            near = 0;
          else
            error->all(FLERR, "fix magi/leapfrog: activity neighbors {} must be near or all", arg[iarg + 1]);
          iarg += 2;
        } else
          break;
      }
    } else if (key == "account") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix magi/leapfrog account", error);
      account = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else {
      error->all(FLERR,
                 "fix magi/leapfrog: unknown keyword {}; valid keywords are cfl, signal, scheme, "
                 "wallheat, tstop, dtmin, dtmax, activity, account",
                 key);
    }
  }
  if (dtmax > 0.0 && dtmin > dtmax)
    error->all(FLERR, "fix magi/leapfrog: dtmin = {} exceeds dtmax = {}", dtmin, dtmax);
  if (!activity) near = 0;
}

/* ---------------------------------------------------------------------- */

int FixMagiLeapfrog::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE | END_OF_STEP | PRE_EXCHANGE;
}

/* ---------------------------------------------------------------------- */

void FixMagiLeapfrog::init()
{
  avec = dynamic_cast<AtomVecMagi *>(atom->avec);
  if (!avec) error->all(FLERR, "fix magi/leapfrog requires atom_style magi, not {}", atom->get_style());
  pair = dynamic_cast<PairMagi *>(force->pair);
  if (!pair) error->all(FLERR, "fix magi/leapfrog requires pair_style magi");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "fix magi/leapfrog does not support run_style respa");
  if (modify->get_fix_by_style("^magi/leapfrog$").size() > 1)
    error->all(FLERR, "Only one fix magi/leapfrog may be defined");

  pair->set_wall_heating(wallheat, g1, g2, eps_heat);
  pair->set_activity(activity, vref);
  if (activity && pair->density_mode() == PairMagi::SUMMATION && comm->me == 0)
    error->warning(FLERR,
                   "fix magi/leapfrog activity with summation density is not exact: the density "
                   "of an atom at rest changes when its neighbors move before it is activated");
  if (activity && groupbit != 1)
    error->all(FLERR, "fix magi/leapfrog activity on needs the fix to act on group all");
  if (neighbor->includegroup)
    error->all(FLERR,
               "fix magi/leapfrog: neigh_modify include {} leaves atoms without neighbors; for "
               "neighbor lists near the active set use 'activity on neighbors near'",
               group->names[neighbor->includegroup]);
  const auto mirrors = modify->get_fix_by_style("^magi/mirror$");
  mirror = mirrors.empty() ? nullptr : dynamic_cast<FixMagiMirror *>(mirrors.front());
}

/* ----------------------------------------------------------------------
   before the setup force: put back the predicted state that the last
   force evaluation of the previous run (or of the run a restart file came
   from) saw, so the setup force reproduces its rates and the run continues
   exactly; zero offsets on a fresh start. Then the EOS (ghosts get p and c
   at the borders that follow).
------------------------------------------------------------------------- */

void FixMagiLeapfrog::setup_pre_exchange()
{
  // continuing: on the state the last step ended with (the offsets add the
  // predicted one); fresh: on the EOS of the initial state
  if (rates_valid) classify_activity();
  apply_offsets(1.0);
  if (!rates_valid) classify_activity();
}

/* ----------------------------------------------------------------------
   activity at the start of a run. Fresh (no run before, no restart file):
   an atom is inactive if it is at rest in the exact sense that makes its
   rates zero next to other such atoms: velocity vref, zero deviatoric
   stress, zero pressure. Continuing (a second run, a restart file): the
   flags carry over, so the run continues as if uninterrupted; an inactive
   atom is activated only if its state left rest by more than the
   threshold's scales since (a velocity or set command between runs).
   With activity off every atom is active.
------------------------------------------------------------------------- */

void FixMagiLeapfrog::classify_activity()
{
  const int nlocal = atom->nlocal;
  int *active = avec->active;
  double **v = atom->v, **s = avec->s;
  const bool continuing = rates_valid != 0;
  bigint pressed = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!activity) {
      active[i] = 1;
      continue;
    }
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
  if (!activity) return;
  bigint all = 0;
  MPI_Allreduce(&pressed, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all && comm->me == 0)
    error->warning(FLERR,
                   "fix magi/leapfrog activity: {} atoms at rest have non-zero pressure and stay "
                   "active (set rho = rho0 and e so that P(rho, e) = 0 to let them rest)",
                   all);
}

/* ----------------------------------------------------------------------
   does this step change atom i by more than the threshold, relative to its
   own scales? |a| dt against eps c, |drho| dt against eps rho, |de| dt
   against eps c^2, |L| dt against eps. With eps = 0: any non-zero rate.
------------------------------------------------------------------------- */

bool FixMagiLeapfrog::significant(int i, double dt) const
{
  double **f = atom->f;
  const double c = avec->cs[i];
  const double a = std::sqrt(f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2]) / atom->rmass[i];
  if (a * dt > threshold * c) return true;
  if (std::fabs(avec->drho[i]) * dt > threshold * avec->rho[i]) return true;
  if (std::fabs(avec->de[i]) * dt > threshold * c * c) return true;
  if (pair->any_strength()) {
    double l2 = 0.0;
    for (int k = 0; k < 9; k++) l2 += avec->vgrad[i][k] * avec->vgrad[i][k];
    if (std::sqrt(l2) * dt > threshold) return true;
  }
  return false;
}

/* ----------------------------------------------------------------------
   has inactive atom i's state left rest by more than the threshold's
   scales? |v - vref| against eps c, |P| and |S| against eps rho c^2.
   With eps = 0: any departure. Every step activates such atoms, so an
   atom inactive at the end of a step has not departed, and a continuation
   that finds it departed knows its state was changed between the runs.
------------------------------------------------------------------------- */

bool FixMagiLeapfrog::departed(int i) const
{
  const double *v = atom->v[i], *s = avec->s[i];
  const double c = avec->cs[i], eps = threshold;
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
   atom i becomes active in this step's final_integrate. Flag 2: active
   from the next step on (initial_integrate makes it 1), so that the setup
   force of a restart written now sees the updated set this force saw.
------------------------------------------------------------------------- */

void FixMagiLeapfrog::activate(int i)
{
  avec->active[i] = 2;
  // beyond the first hop of the near list: the next force needs a new one
  if (near && pair->near_level(i) > 1.0) pair->request_near_rebuild();
}

bigint FixMagiLeapfrog::count_active() const
{
  bigint n = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++) n += avec->active[i] != 0;
  MPI_Allreduce(&n, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

void FixMagiLeapfrog::apply_offsets(double sign)
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **v = atom->v;
  for (int i = 0; i < nlocal; i++) {
    if (mask[i] & groupbit) {
      for (int k = 0; k < 3; k++) v[i][k] += sign * avec->voff[i][k];
      avec->rho[i] += sign * avec->rhooff[i];
      avec->e[i] += sign * avec->eoff[i];
      for (int k = 0; k < 6; k++) avec->s[i][k] += sign * avec->soff[i][k];
    }
    avec->divv[i] += sign * avec->divvoff[i];
    pair->update_eos(i);
  }
}

/* ---------------------------------------------------------------------- */

void FixMagiLeapfrog::setup(int /*vflag*/)
{
  apply_offsets(-1.0);
  const bool fresh = !rates_valid;
  // a fresh start has no divergence yet: take it from the setup force
  if (fresh && wallheat) update_divergence();
  rates_valid = 1;
  stopped = 0;
  nupdate = nupdate_skipped = 0;
  near_builds0 = pair->near_builds();
  if (tstop > 0.0 && simulated_time() >= tstop * (1.0 - 1e-12)) {
    if (comm->me == 0)
      utils::logmesg(lmp, "fix magi/leapfrog: simulated time {} already at tstop {}\n",
                     simulated_time(), tstop);
    timer->force_timeout();
    stopped = 1;
    return;
  }
  set_dt(cfl_step());
  // atoms that the setup force changed (next to active ones) are active
  // before the first step moves them: the next force must update their
  // neighbors (every atom that differs from rest is active at every force).
  // Continuing, the flags carried over were decided on these same rates.
  if (activity && fresh) {
    const double *updated = pair->updated();
    for (int i = 0; i < atom->nlocal; i++)
      if (updated[i] != 0.0 && !avec->active[i] && significant(i, update->dt)) avec->active[i] = 1;
  }
}

/* ---------------------------------------------------------------------- */

void FixMagiLeapfrog::initial_integrate(int /*vflag*/)
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt, dth = 0.5 * dt;
  const bool advance_rho = pair->density_mode() != PairMagi::SUMMATION;
  const bool strength = pair->any_strength();
  double **vhalf = avec->vhalf, **s = avec->s, **sh = avec->sh;
  double *rho = avec->rho, *drho = avec->drho, *e = avec->e, *de = avec->de;
  double *rhoh = avec->rhoh, *eh = avec->eh, *epsp = avec->epsp;
  // the updated set of the last force evaluation (no exchange since)
  const double *updated = activity ? pair->updated() : nullptr;

  int *active = avec->active;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    nupdate++;
    if (active[i] == 2) active[i] = 1;
    if (activity && updated[i] == 0.0) {
      // not updated: its rates are taken as zero (exactly zero with
      // threshold 0), so the update below reduces to a drift, and the
      // half-step values are the current ones (final_integrate reads them)
      for (int k = 0; k < 3; k++) {
        vhalf[i][k] = v[i][k];
        x[i][k] += dt * v[i][k];
      }
      if (centred) {
        rhoh[i] = rho[i];
        eh[i] = e[i];
        if (strength)
          for (int k = 0; k < 6; k++) sh[i][k] = s[i][k];
      }
      if (mirror) mirror->constrain(i);
      nupdate_skipped++;
      continue;
    }
    const double im = 1.0 / rmass[i];
    for (int k = 0; k < 3; k++) {
      const double a = f[i][k] * im;
      vhalf[i][k] = v[i][k] + dth * a;
      x[i][k] += dt * vhalf[i][k];
      v[i][k] = vhalf[i][k] + dth * a;    // estimate of v^{n+1} for the rates
    }
    if (mirror) mirror->constrain(i);
    if (centred) {
      rhoh[i] = rho[i] + dth * drho[i];
      eh[i] = e[i] + dth * de[i];
    }
    if (advance_rho) rho[i] += dt * drho[i];
    e[i] += dt * de[i];
    if (strength) {
      double ds[6];
      pair->stress_rate(i, s[i], ds);
      for (int k = 0; k < 6; k++) {
        if (centred) sh[i][k] = s[i][k] + dth * ds[k];
        s[i][k] += dt * ds[k];
      }
      // the predictor's plastic strain is not booked: the corrector's is
      double scratch = epsp[i];
      pair->plastic_return(i, s[i], centred ? scratch : epsp[i], dt);
    }
    pair->update_eos(i);
  }
}

/* ----------------------------------------------------------------------
   after the force evaluation: second velocity half-kick, the time-centred
   correction of rho, e, S, and the velocity divergence for wall heating
------------------------------------------------------------------------- */

void FixMagiLeapfrog::final_integrate()
{
  double **v = atom->v, **f = atom->f;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dth = 0.5 * update->dt;
  const bool advance_rho = pair->density_mode() != PairMagi::SUMMATION;
  const bool strength = pair->any_strength();
  double **vhalf = avec->vhalf, **s = avec->s, **sh = avec->sh;
  double *rho = avec->rho, *drho = avec->drho, *e = avec->e, *de = avec->de;
  double *rhoh = avec->rhoh, *eh = avec->eh, *epsp = avec->epsp;

  double **voff = avec->voff, **soff = avec->soff;
  double *rhooff = avec->rhooff, *eoff = avec->eoff;
  // The offsets matter only where a later setup can follow: the last step
  // of the run, a step that writes a restart file, the step that reaches
  // tstop. (A run stopped by fix halt or a time limit continues with the
  // offsets of the last such step: O(dt^2) away from exact.)
  const bigint step = update->ntimestep;
  const bool keep = step == update->laststep ||
      (output->restart_flag && step == output->next_restart) ||
      (tstop > 0.0 && simulated_time() >= tstop * (1.0 - 1e-12));

  int *active = avec->active;
  const double *updated = activity ? pair->updated() : nullptr;
  const double dt = update->dt;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double im = 1.0 / rmass[i];
    if (activity) {
      if (updated[i] == 0.0) {
        // the pair did not compute it; another fix may have pushed it
        // (gravity, an applied force): then it becomes active here
        if (!significant(i, dt)) {
          // finish the step with zero rates (for an atom that drifted in
          // initial_integrate this changes nothing)
          for (int k = 0; k < 3; k++) {
            if (keep) voff[i][k] = v[i][k] - vhalf[i][k];
            v[i][k] = vhalf[i][k];
          }
          if (centred) {
            if (advance_rho) {
              if (keep) rhooff[i] = rho[i] - rhoh[i];
              rho[i] = rhoh[i];
            }
            if (keep) eoff[i] = e[i] - eh[i];
            e[i] = eh[i];
            if (strength)
              for (int k = 0; k < 6; k++) {
                if (keep) soff[i][k] = s[i][k] - sh[i][k];
                s[i][k] = sh[i][k];
              }
          }
          continue;
        }
        activate(i);
      } else if (!active[i] && significant(i, dt))
        activate(i);
    }
    for (int k = 0; k < 3; k++) {
      const double vnew = vhalf[i][k] + dth * f[i][k] * im;
      if (keep) voff[i][k] = v[i][k] - vnew;
      v[i][k] = vnew;
    }
    if (!centred) {
      if (activity && !active[i] && departed(i)) activate(i);
      continue;
    }
    if (advance_rho) {
      const double rnew = rhoh[i] + dth * drho[i];
      if (keep) rhooff[i] = rho[i] - rnew;
      rho[i] = rnew;
    }
    const double enew = eh[i] + dth * de[i];
    if (keep) eoff[i] = e[i] - enew;
    e[i] = enew;
    if (strength) {
      double ds[6], pred[6];
      pair->stress_rate(i, s[i], ds);
      for (int k = 0; k < 6; k++) {
        pred[k] = s[i][k];
        s[i][k] = sh[i][k] + dth * ds[k];
      }
      pair->plastic_return(i, s[i], epsp[i], update->dt);
      if (keep)
        for (int k = 0; k < 6; k++) soff[i][k] = pred[k] - s[i][k];
    }
    pair->update_eos(i);
    // an updated atom below the rate threshold whose state has drifted
    // from rest by more than the threshold's scales is active too
    if (activity && !active[i] && departed(i)) activate(i);
  }
  // the divergence feeds only the wall heating of the next step
  if (wallheat) update_divergence();
  check_state();
}

/* ----------------------------------------------------------------------
   after every step: a particle whose state is unphysical (non-positive or
   non-finite density, non-finite energy, pressure, sound speed, velocity or
   position) stops the run with an error that names it, the quantity and
   the likely cause, instead of spreading garbage through its neighbors
------------------------------------------------------------------------- */

void FixMagiLeapfrog::check_state()
{
  const int nlocal = atom->nlocal;
  double **x = atom->x, **v = atom->v;
  const double *rho = avec->rho, *e = avec->e, *p = avec->p, *cs = avec->cs;
  // the particle to name: the root of the trouble first (a bad density,
  // then a bad EOS state, then a non-finite velocity its neighbors caught)
  int bad = -1, worst = 0;
  for (int i = 0; i < nlocal && worst < 3; i++) {
    int sev = 0;
    if (!(rho[i] > 0.0) || !std::isfinite(rho[i]))
      sev = 3;
    else if (!pair->admissible(i) || !std::isfinite(e[i] + p[i]) || !(cs[i] >= 0.0) ||
             !std::isfinite(cs[i]))
      sev = 2;
    else if (!std::isfinite(x[i][0] + x[i][1] + x[i][2] + v[i][0] + v[i][1] + v[i][2]))
      sev = 1;
    if (sev > worst) worst = sev, bad = i;
  }
  struct {
    int sev, rank;
  } local = {worst, comm->me}, global;
  MPI_Allreduce(&local, &global, 1, MPI_2INT, MPI_MAXLOC, world);
  if (global.sev == 0) return;
  const int first = global.rank;
  if (comm->me == first) {
    const int i = bad;
    std::string what, cause;
    if (!(rho[i] > 0.0) || !std::isfinite(rho[i])) {
      what = fmt::format("density {:.6g}", rho[i]);
      cause = "its density rate overshot in one step: compressed through its neighbors (lower "
              "cfl, use signal viscous, raise the viscosity) or a solid expanded far beyond "
              "its EOS's range (its sound speed, and the step, collapse)";
    } else if (!pair->admissible(i)) {
      what = fmt::format("energy {:.6g}", e[i]);
      cause = "a gas with negative internal energy (pressure work in a strong expansion beyond "
              "what the viscosity and time step resolve; lower cfl)";
    } else if (!std::isfinite(e[i])) {
      what = fmt::format("energy {:.6g}", e[i]);
      cause = "a non-finite energy rate (a neighbor's state blew up, or particles on top of "
              "each other)";
    } else if (!std::isfinite(p[i]) || !(cs[i] >= 0.0) || !std::isfinite(cs[i])) {
      what = fmt::format("pressure {:.6g}, sound speed {:.6g}", p[i], cs[i]);
      cause = "its equation of state gives no finite pressure or sound speed at this density and "
              "energy (check the material's constants, or it expanded far beyond the EOS's range)";
    } else {
      what = fmt::format("velocity ({:.6g} {:.6g} {:.6g})", v[i][0], v[i][1], v[i][2]);
      cause = "a non-finite force: a neighbor's state blew up";
    }
    error->one(FLERR,
               "fix magi/leapfrog: atom {} (type {}) at step {} has {} (rho {:.6g}, e {:.6g}, "
               "h {:.6g}): {}",
               atom->tag[i], atom->type[i], update->ntimestep, what, rho[i], e[i], avec->h[i], cause);
  }
  MPI_Barrier(world);
  error->all(FLERR, "fix magi/leapfrog: unphysical particle state at step {}", update->ntimestep);
}

void FixMagiLeapfrog::update_divergence()
{
  // the continuity sum in drho, m_j v_ij.gradW (eq. 24, also accumulated
  // under summation density) or rho_i V_j v_ij.gradW (eq. 19), is -rho div v
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    const double d = -avec->drho[i] / avec->rho[i];
    avec->divvoff[i] = avec->divv[i] - d;    // the value the last force used
    avec->divv[i] = d;
  }
}

/* ---------------------------------------------------------------------- */

void FixMagiLeapfrog::end_of_step()
{
  // book the elapsed time every step, not only when dt changes: a restart
  // file written now stores the clock LAMMPS restarts from
  update->update_time();
  if (tstop > 0.0 && simulated_time() >= tstop * (1.0 - 1e-12)) {
    if (comm->me == 0)
      utils::logmesg(lmp, "fix magi/leapfrog: reached tstop {} at step {}\n", tstop,
                     update->ntimestep);
    timer->force_timeout();
    stopped = 1;
    return;
  }
  set_dt(cfl_step());
}

/* ----------------------------------------------------------------------
   dt = omega min h / (c + |v|) over the group (report, "Time integration")
------------------------------------------------------------------------- */

double FixMagiLeapfrog::cfl_step()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **v = atom->v;
  struct {
    double value;
    int rank;
  } local = {BIG, comm->me}, global;
  int imin = -1;
  // report: h/(c + |v|). viscous: the viscosity's signal speed added, as in
  // Monaghan's limit h/(c + 1.2 (alpha c + beta max mu)), with mu estimated
  // per particle as h |div v| in compression (div v = -drho/rho of the last
  // force evaluation): it keeps a cold gas (c = 0) from imploding in one step.
  const double a12 = 1.2 * pair->visc_alpha(), b12 = 1.2 * pair->visc_beta();
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double speed = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    double denom = avec->cs[i] + speed;
    if (viscous_signal) {
      const double divv = -avec->drho[i] / avec->rho[i];
      denom += a12 * avec->cs[i] + b12 * avec->h[i] * (divv < 0.0 ? -divv : 0.0);
    }
    double dt = denom > 0.0 ? cfl * avec->h[i] / denom : BIG;
    // wall heating is an explicit diffusion: its step limit h^2/xi (xi
    // grows with h^2 |div v| in compression, and at the centre of an
    // implosion exceeds c h: the CFL step alone let e overshoot below 0)
    if (wallheat) {
      const double xi = magi::heat_diffusivity(avec->h[i], avec->cs[i], avec->divv[i], g1, g2);
      if (xi > 0.0) dt = std::min(dt, cfl * avec->h[i] * avec->h[i] / xi);
    }
    if (dt < local.value) {
      local.value = dt;
      imin = i;
    }
  }
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  double dt = global.value;
  if (dt >= BIG) dt = dtmax > 0.0 ? dtmax : update->dt;    // nothing moves, no sound
  if (!std::isfinite(dt) || dt < dtmin) {
    if (comm->me == global.rank && imin >= 0) {
      const int i = imin;
      error->one(FLERR,
                 "fix magi/leapfrog: time step {:.6g} below dtmin {:.6g} set by atom {} "
                 "(h {:.6g}, c {:.6g}, rho {:.6g}, e {:.6g}): the particle is crushed or its "
                 "state is unphysical",
                 dt, dtmin, atom->tag[i], avec->h[i], avec->cs[i], avec->rho[i], avec->e[i]);
    }
    MPI_Barrier(world);
    error->all(FLERR, "fix magi/leapfrog: time step {:.6g} below dtmin {:.6g}", dt, dtmin);
  }
  if (dtmax > 0.0) dt = std::min(dt, dtmax);
  if (tstop > 0.0) {
    const double left = tstop - simulated_time();
    if (left > 0.0 && dt > left) dt = left;
  }
  return dt;
}

/* ---------------------------------------------------------------------- */

double FixMagiLeapfrog::simulated_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

/* ----------------------------------------------------------------------
   change the step as fix dt/reset does: book the elapsed time first, then
   tell every class that depends on the step size
------------------------------------------------------------------------- */

void FixMagiLeapfrog::set_dt(double dt)
{
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list())
    if (ifix != this) ifix->reset_dt();
  output->reset_dt();
}

/* ----------------------------------------------------------------------
   remove atoms that left a fixed (non-periodic, non-shrink-wrapped) box
   before LAMMPS would lose them in the exchange
------------------------------------------------------------------------- */

void FixMagiLeapfrog::pre_exchange()
{
  int fixed[3];
  for (int d = 0; d < 3; d++)
    fixed[d] = !domain->periodicity[d] && domain->boundary[d][0] != 2 && domain->boundary[d][1] != 2;
  if (!fixed[0] && !fixed[1] && !fixed[2]) return;

  double **x = atom->x;
  int nlocal = atom->nlocal;
  const double *lo = domain->boxlo, *hi = domain->boxhi;
  int ndel = 0;
  for (int i = nlocal - 1; i >= 0; i--) {
    bool out = false;
    for (int d = 0; d < domain->dimension; d++)
      if (fixed[d] && (x[i][d] < lo[d] || x[i][d] >= hi[d])) out = true;
    if (!out) continue;
    atom->avec->copy(nlocal - 1, i, 1);
    nlocal--;
    ndel++;
  }
  bigint nd = ndel, alldel = 0;
  MPI_Allreduce(&nd, &alldel, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (alldel == 0) return;
  atom->nlocal = nlocal;
  atom->natoms -= alldel;
  nlost += alldel;
  if (atom->map_style != Atom::MAP_NONE) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }
  if (comm->me == 0)
    utils::logmesg(lmp, "fix magi/leapfrog: removed {} atoms that left the box at step {} ({} in all)\n",
                   alldel, update->ntimestep, nlost);
}

/* ---------------------------------------------------------------------- */

void FixMagiLeapfrog::post_run()
{
  if (stopped) timer->reset_timeout();
  stopped = 0;
  if (account) print_account();
}

/* ----------------------------------------------------------------------
   the scene's account after a run: which physics was on, what activity
   skipped, where the time went
------------------------------------------------------------------------- */

void FixMagiLeapfrog::print_account()
{
  bigint loc[5] = {pair->pairs_computed(), pair->pairs_skipped(), nupdate, nupdate_skipped,
                   static_cast<bigint>(near ? pair->near_atoms() : 0)},
         all[5];
  MPI_Allreduce(loc, all, 5, MPI_LMP_BIGINT, MPI_SUM, world);
  const bigint nact = count_active();
  if (comm->me != 0) return;
  auto pct = [](double a, double b) { return b > 0.0 ? 100.0 * a / b : 0.0; };
  std::string out = "fix magi/leapfrog: scene account of this run\n";
  out += pair->describe_materials();
  out += pair->describe_terms();
  out += activity ? fmt::format("  activity: on, vref ({} {} {}), threshold {}{}\n", vref[0], vref[1],
                                vref[2], threshold, threshold > 0.0 ? " (not exact)" : " (exact)")
                  : std::string("  activity: off\n");
  if (near)
    out += fmt::format("  neighbor lists: near the active set, {} of {} atoms listed now; {} builds\n",
                       all[4], atom->natoms, pair->near_builds() - near_builds0);
  const double npairs = static_cast<double>(all[0] + all[1]);
  out += fmt::format("  pair interactions (neighbor-list pairs): {} computed, {} skipped ({:.1f} %)\n", all[0], all[1],
                     pct(all[1], npairs));
  out += fmt::format("  atom updates: {} done, {} skipped ({:.1f} %); active now {} of {}\n",
                     all[2] - all[3], all[3], pct(all[3], all[2]), nact, atom->natoms);
  const double total = timer->get_wall(Timer::TOTAL);
  if (total > 0.0) {
    const double tp = timer->get_wall(Timer::PAIR), tn = timer->get_wall(Timer::NEIGH),
                 tc = timer->get_wall(Timer::COMM), tm = timer->get_wall(Timer::MODIFY),
                 to = timer->get_wall(Timer::OUTPUT);
    out += fmt::format("  time: pair {:.1f} %, neighbor {:.1f} %, comm {:.1f} %, integrate and fixes "
                       "{:.1f} %, output {:.1f} %, other {:.1f} % of {:.4g} s\n",
                       pct(tp, total), pct(tn, total), pct(tc, total), pct(tm, total), pct(to, total),
                       pct(total - tp - tn - tc - tm - to, total), total);
  }
  utils::logmesg(lmp, out);
}

/* ---------------------------------------------------------------------- */

void FixMagiLeapfrog::write_restart(FILE *fp)
{
  // the state between steps is all per-atom; only the count of lost atoms
  // is the fix's own
  const double list[2] = {static_cast<double>(nlost), static_cast<double>(rates_valid)};
  if (comm->me == 0) {
    const int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2, fp);
  }
}

void FixMagiLeapfrog::restart(char *buf)
{
  const auto *list = reinterpret_cast<double *>(buf);
  nlost = static_cast<bigint>(list[0]);
  rates_valid = static_cast<int>(list[1]);
}

/* ----------------------------------------------------------------------
   1 = current dt, 2 = simulated time, 3 = atoms removed after leaving the
   box, 4 = active atoms
------------------------------------------------------------------------- */

double FixMagiLeapfrog::compute_vector(int n)
{
  if (n == 0) return update->dt;
  if (n == 1) return simulated_time();
  if (n == 2) return static_cast<double>(nlost);
  return static_cast<double>(count_active());
}
