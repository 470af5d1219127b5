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
     scheme set.centred (default): rho^{n+1} = rho^n + dt^n (drho^n + drho^{n+1})/2,
       e and S likewise, the plastic return, the EOS: second order in dt.
     scheme report: the forward values of initial_integrate are kept, as
       eqs. (41), (43), (44) print them: first order in dt for rho, e, S.
     pair_style magi formulation total advances rho, S and the elastic part
       of e at the force of the step (time-centred, pair_magi_tl.cpp); this
       fix integrates only the heat there, half before the force, half after.
     scheme staggered: rho, e, S advance at the force (pair_magi_stagger.cpp)
       with the half-step velocities from the midpoint state predicted here.
   end_of_step: dt^{n+1} from the state at t^{n+1} (physics/timestep.h).

   The materials (EOS, strength) are the pair's table (material.h); the
   activity flags are a unit of their own (activity/activity.h) that this
   fix owns and whose communication it carries.
------------------------------------------------------------------------- */

#include "fix_magi_leapfrog.h"

#include "account.h"
#include "activity/activity.h"
#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "continuation.h"
#include "domain.h"
#include "error.h"
#include "fix_magi_mirror.h"
#include "leapfrog_settings.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "lost_atoms.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "pair_magi.h"
#include "setup_checks.h"
#include "smoothing.h"
#include "energy_guard.h"
#include "step_control.h"
#include "timer.h"
#include "update.h"
#include "viscosity_switch.h"

#include <cmath>
#include <cstring>
#include <set>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID group magi/leapfrog [keywords] (leapfrog_settings.cpp)
------------------------------------------------------------------------- */

FixMagiLeapfrog::FixMagiLeapfrog(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), nlost(0), stopped(0), rates_valid(0), nupdate(0), nupdate_skipped(0), near_builds0(0),
    continuation(lmp), step(lmp, set), pair(nullptr), mirror(nullptr), avec(nullptr)
{
  time_integrate = 1;
  restart_global = 1;
  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extvector = 0;

  set.parse(lmp, narg, arg);
  if (set.activity) {
    activity = std::make_unique<MagiActivity>(lmp, this, set.act);
    // the activity unit's communication: one double per atom
    comm_forward = comm_reverse = 1;
  }
  if (set.guard > 0.0) guard = std::make_unique<MagiEnergyGuard>(lmp, set.guard, groupbit);
}

FixMagiLeapfrog::~FixMagiLeapfrog() = default;

/* ---------------------------------------------------------------------- */

int FixMagiLeapfrog::setmask()
{
  // the activity unit marks the updated set before every force
  // (the neighbor hooks serve smoothing density; with fixed h they return)
  return INITIAL_INTEGRATE | FINAL_INTEGRATE | END_OF_STEP | PRE_EXCHANGE | PRE_NEIGHBOR | POST_NEIGHBOR |
      (activity ? PRE_FORCE : 0);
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

  // the pair's terms that limit the step
  const PairMagi::WallHeating wh = pair->wall_heating();
  set.law.alpha = pair->visc_alpha();
  set.law.beta = pair->visc_beta();
  set.law.heat = wh.on;
  set.law.g1 = wh.g1;
  set.law.g2 = wh.g2;

  if (activity) {
    if (groupbit != 1) error->all(FLERR, "fix magi/leapfrog activity on needs the fix to act on group all");
    activity->init();
    // the flags, and h with variable h (Comm::init, after this, sizes its buffers)
    comm_forward = activity->forward_size();
  }
  if (neighbor->includegroup)
    error->all(FLERR,
               "fix magi/leapfrog: neigh_modify include {} leaves atoms without neighbors; for "
               "neighbor lists near the active set use 'activity on neighbors near'",
               group->names[neighbor->includegroup]);
  // fix wall/reflect reverses v after the drift, but the next kick starts
  // from the half-step velocity: the atom would creep into the wall
  for (const auto &f : modify->get_fix_by_style("^wall/reflect"))
    error->all(FLERR, "fix magi/leapfrog cannot use fix {} {}: it reverses v, not the half-step velocity; "
               "use fix magi/mirror", f->style, f->id);
  // formulation total advances rho, e, S time-centred at the force itself
  if (pair->total_lagrangian() && !set.centred)
    error->all(FLERR, "fix magi/leapfrog scheme report with pair_style magi formulation total is not supported: "
                      "that formulation advances rho, e and S time-centred itself; use scheme centred");
  if (set.staggered) pair->stagger_init();    // the options it refuses
  // smoothing density: h from rho, the list radii, the reneighbor trigger
  // (Neighbor::init, after this, lists the fix for next_reneighbor)
  smoothing.reset();
  force_reneighbor = 0;
  if (pair->variable_h()) {
    smoothing = std::make_unique<MagiSmoothing>(lmp);
    const MagiPairSettings &ps = pair->settings();
    smoothing->init(pair->kernel_of(), ps.eta, ps.hclamp, pair->materials(), pair->h_bounds());
    force_reneighbor = 1;
    next_reneighbor = -1;
  }
  // the viscosity's per-particle coefficients (pair_style magi viscosity switch, balsara)
  vswitch = std::make_unique<MagiViscositySwitch>(lmp);
  if (!vswitch->init(*pair)) vswitch.reset();
  const auto mirrors = modify->get_fix_by_style("^magi/mirror$");
  mirror = mirrors.empty() ? nullptr : dynamic_cast<FixMagiMirror *>(mirrors.front());
}

/* ----------------------------------------------------------------------
   the activity unit, for pair_style magi (magi_selection.h)
------------------------------------------------------------------------- */

void *FixMagiLeapfrog::extract(const char *name, int &dim)
{
  dim = 0;
  if (activity && strcmp(name, "magi/selection") == 0) return static_cast<MagiSelection *>(activity.get());
  return nullptr;
}

/* ----------------------------------------------------------------------
   before the setup force: put back the predicted state that the last
   force evaluation of the previous run (or of the run a restart file came
   from) saw, so the setup force reproduces its rates and the run continues
   exactly; zero offsets on a fresh start. Then the EOS (ghosts get p and c
   at the borders that follow). Activity flags: classified on the state the
   last step ended with when continuing, on the initial EOS state when fresh;
   with activity off every atom is active.
------------------------------------------------------------------------- */

void FixMagiLeapfrog::setup_pre_exchange()
{
  auto classify = [&]() {
    if (activity)
      activity->classify(rates_valid != 0);
    else
      for (int i = 0; i < atom->nlocal; i++) avec->active[i] = 1;
  };
  if (rates_valid) classify();
  if (vswitch) vswitch->before_setup_force(groupbit, rates_valid != 0);
  if (smoothing) smoothing->assign_eta(groupbit);
  continuation.apply(1.0, groupbit, pair->materials(), smoothing.get());
  if (!rates_valid) classify();
}

/* ---------------------------------------------------------------------- */

void FixMagiLeapfrog::setup_pre_force(int /*vflag*/)
{
  if (activity) activity->prepare();
}

void FixMagiLeapfrog::pre_force(int /*vflag*/)
{
  activity->prepare();
}

// smoothing density: the size list reads radius = h of owned and ghost
// atoms (ghosts have theirs from the borders just before the build)
void FixMagiLeapfrog::setup_pre_neighbor() { if (smoothing) smoothing->sync_radius(); }
void FixMagiLeapfrog::pre_neighbor() { if (smoothing) smoothing->sync_radius(); }
void FixMagiLeapfrog::setup_post_neighbor() { if (smoothing) smoothing->record_build(); }
void FixMagiLeapfrog::post_neighbor() { if (smoothing) smoothing->record_build(); }

/* ---------------------------------------------------------------------- */

void FixMagiLeapfrog::setup(int /*vflag*/)
{
  if (guard) {
    guard->nthreads = pair->threads();    // its sums on the pair's threads
    guard->force_evaluated();             // at the velocities the setup force saw
  }
  continuation.apply(-1.0, groupbit, pair->materials(), smoothing.get());
  if (guard) guard->setup();
  const bool fresh = !rates_valid;
  // a fresh start has no divergence yet: take it from the setup force
  if (fresh && (set.law.heat || (vswitch && vswitch->switch_on()))) update_divergence();
  if (vswitch) vswitch->after_setup_force(groupbit, !fresh);
  rates_valid = 1;
  stopped = 0;
  nupdate = nupdate_skipped = 0;
  near_builds0 = activity ? activity->near_builds() : 0;
  if (step.end() > 0.0 && comm->me == 0)
    utils::logmesg(lmp, "fix magi/leapfrog: simulated time {:.10g} -> {:.10g}\n", step.time(), step.end());
  if (step.reached()) {
    if (comm->me == 0 && set.tstop > 0.0 && step.end() == set.tstop)
      utils::logmesg(lmp, "fix magi/leapfrog: simulated time already at tstop\n");
    timer->force_timeout();
    stopped = 1;
    return;
  }
  step.next_step(groupbit, avec, this);
  // atoms that the setup force changed (next to active ones) are active
  // before the first step moves them: the next force must update their
  // neighbors (every atom that differs from rest is active at every force).
  // Continuing, the flags carried over were decided on these same rates.
  if (activity && fresh)
    for (int i = 0; i < atom->nlocal; i++)
      if (activity->is_updated(i) && !avec->active[i] && activity->significant(i, update->dt))
        avec->active[i] = 1;
}

/* ---------------------------------------------------------------------- */

void FixMagiLeapfrog::initial_integrate(int /*vflag*/)
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt, dth = 0.5 * dt;
  const bool advance_rho = pair->density_form() != magi::SUMMATION;
  const MagiMaterials &mat = pair->materials();
  const bool strength = mat.count_strength() > 0, failure = mat.any_failure();
  double **vhalf = avec->vhalf, **s = avec->s, **sh = avec->sh;
  double *rho = avec->rho, *drho = avec->drho, *e = avec->e, *de = avec->de;
  double *rhoh = avec->rhoh, *eh = avec->eh, *epsp = avec->epsp;
  // the updated set of the last force evaluation (no exchange since)
  const MagiActivity *act = activity.get();
  const bool total = pair->total_lagrangian();
  if (total) pair->tl_step(dt);
  if (set.staggered) pair->stagger_step(dt, groupbit);

  int *active = avec->active;
  // pair_style magi/omp: the per-atom updates on its threads (none with
  // activity on: its flags are shared); the mirror planes' reflections
  // after the loop, in atom order (they sum the moving planes' work)
  const int nthr = act || nlocal < 4 * pair->threads() ? 1 : pair->threads();
  // the returns and the EOS in passes after the loop (same values, material.h)
  // where nothing in the loop reads them and every atom of the group gets them
  const bool material_pass = !act && !failure && !total && !set.staggered;
  bigint nup = 0, nskipped = 0;
  // the common case on plain arrays (leapfrog_sweep.cpp); the loop below,
  // with its options tested per atom, then has nothing to do
  const bool sweep = sweeps_apply();
  if (sweep) nup = sweep_predict(nthr, dt);
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthr) schedule(static) reduction(+ : nup, nskipped) if (nthr > 1)
#endif
  for (int i = 0; i < (sweep ? 0 : nlocal); i++) {
    if (!(mask[i] & groupbit)) continue;
    nup++;
    if (active[i] == 2) active[i] = 1;
    if (act && !act->is_updated(i)) {
      // not updated: its rates are taken as zero (exactly zero with
      // threshold 0), so the update below reduces to a drift, and the
      // half-step values are the current ones (final_integrate reads them)
      for (int k = 0; k < 3; k++) {
        vhalf[i][k] = v[i][k];
        x[i][k] += dt * v[i][k];
      }
      if (set.centred) {
        rhoh[i] = rho[i];
        eh[i] = e[i];
        if (strength)
          for (int k = 0; k < 6; k++) sh[i][k] = s[i][k];
      }
      if (mirror) mirror->constrain(i);
      avec->epspdot[i] = 0.0;    // no plastic return this step: no plastic flow
      nskipped++;
      continue;
    }
    const double im = 1.0 / rmass[i];
    for (int k = 0; k < 3; k++) {
      const double a = f[i][k] * im;
      vhalf[i][k] = v[i][k] + dth * a;
      x[i][k] += dt * vhalf[i][k];
      v[i][k] = vhalf[i][k] + dth * a;    // estimate of v^{n+1} for the rates
    }
    if (mirror && nthr == 1) mirror->constrain(i);
    if (total) {
      // formulation total: the pair advances rho, S and the elastic work at
      // the force (pair_magi_tl.cpp); here the first half of the heat
      e[i] += dth * (de[i] - pair->tl_elastic_rate(i));
      continue;
    }
    if (set.centred) {
      rhoh[i] = rho[i] + dth * drho[i];
      eh[i] = e[i] + dth * de[i];
    }
    if (set.staggered) {
      // the midpoint state the pair's step predicts from; rho, e, S wait
      if (strength) {
        double ds[6];
        mat.stress_rate(i, s[i], ds);
        for (int k = 0; k < 6; k++) sh[i][k] = s[i][k] + dth * ds[k];
      }
      continue;
    }
    if (advance_rho) rho[i] += dt * drho[i];
    e[i] += dt * de[i];
    double depsp = 0.0;
    if (strength) {
      double ds[6];
      mat.stress_rate(i, s[i], ds);
      for (int k = 0; k < 6; k++) {
        if (set.centred) sh[i][k] = s[i][k] + dth * ds[k];
        s[i][k] += dt * ds[k];
      }
      if (!material_pass) {
        // the predictor's plastic strain is not booked: the corrector's is
        double scratch = epsp[i];
        double &ep = set.centred ? scratch : epsp[i];
        const double before = ep;
        mat.plastic_return(i, s[i], ep, dt);
        depsp = ep - before;
      }
    }
    if (!material_pass) mat.update_eos(i);
    // failure and damage on the predicted state only (material.h)
    if (failure) mat.check_failure(i, depsp, dt);
  }
  if (material_pass) {
    if (strength) mat.plastic_return_group(nlocal, groupbit, nthr, dt, !set.centred);
    mat.update_eos_group(nlocal, groupbit, nthr);
  }
  nupdate += nup;
  nupdate_skipped += nskipped;
  if (mirror && nthr > 1)
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) mirror->constrain(i);
  // smoothing density: h from the new density; a drift plus growth of h
  // beyond skin/2 since the last build forces one now
  if (smoothing) {
    smoothing->update(groupbit);
    if (smoothing->must_rebuild()) next_reneighbor = update->ntimestep;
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
  const bool advance_rho = pair->density_form() != magi::SUMMATION;
  const MagiMaterials &mat = pair->materials();
  const bool strength = mat.count_strength() > 0;
  double **vhalf = avec->vhalf, **s = avec->s, **sh = avec->sh;
  double *rho = avec->rho, *drho = avec->drho, *e = avec->e, *de = avec->de;
  double *rhoh = avec->rhoh, *eh = avec->eh, *epsp = avec->epsp;

  double **voff = avec->voff, **soff = avec->soff;
  double *rhooff = avec->rhooff, *eoff = avec->eoff;
  // the offsets of the predicted state (continuation.h), where a later
  // setup can follow
  const bool keep = continuation.keep(step.reached());
  // the corrected value of a field, and its offset from the predicted one
  auto correct = [keep](double &value, double corrected, double &offset) {
    if (keep) offset = value - corrected;
    value = corrected;
  };

  int *active = avec->active;
  MagiActivity *act = activity.get();
  const double dt = update->dt;
  const bool total = pair->total_lagrangian();
  if (guard) guard->force_evaluated();    // before v changes: the velocities the force saw

  // pair_style magi/omp: per atom on its threads (not with activity on)
  const int nthr = act || nlocal < 4 * pair->threads() ? 1 : pair->threads();
  // the material passes as in initial_integrate (not where offsets are kept)
  const bool material_pass = !act && !total && !set.staggered && set.centred && !keep;
  // the common case on plain arrays, as in initial_integrate
  const bool sweep = material_pass && sweeps_apply();
  if (sweep) sweep_correct(nthr, dt);
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthr) schedule(static) if (nthr > 1)
#endif
  for (int i = 0; i < (sweep ? 0 : nlocal); i++) {
    if (!(mask[i] & groupbit)) continue;
    const double im = 1.0 / rmass[i];
    if (act) {
      if (!act->is_updated(i)) {
        // the pair did not compute it; another fix may have pushed it
        // (gravity, an applied force): then it becomes active here
        if (!act->significant(i, dt)) {
          // finish the step with zero rates (for an atom that drifted in
          // initial_integrate this changes nothing)
          for (int k = 0; k < 3; k++) correct(v[i][k], vhalf[i][k], voff[i][k]);
          if (set.centred) {
            if (advance_rho) correct(rho[i], rhoh[i], rhooff[i]);
            correct(e[i], eh[i], eoff[i]);
            if (strength)
              for (int k = 0; k < 6; k++) correct(s[i][k], sh[i][k], soff[i][k]);
          }
          continue;
        }
        act->activate(i);
      } else if (!active[i] && act->significant(i, dt))
        act->activate(i);
    }
    for (int k = 0; k < 3; k++) correct(v[i][k], vhalf[i][k] + dth * f[i][k] * im, voff[i][k]);
    if (total) {
      // formulation total: rho and S are the step's (no offsets), e gains
      // the second half of the heat (pair_magi_tl.cpp)
      correct(e[i], e[i] + dth * (de[i] - pair->tl_elastic_rate(i)), eoff[i]);
      if (keep) {
        rhooff[i] = 0.0;
        for (int k = 0; k < 6; k++) soff[i][k] = 0.0;
      }
      mat.update_eos(i);
      continue;
    }
    if (set.staggered) {
      // rho, e, S are the step's (pair_magi_stagger.cpp): no offsets
      if (keep) rhooff[i] = eoff[i] = soff[i][0] = soff[i][1] = soff[i][2] = soff[i][3] = soff[i][4] = soff[i][5] = 0.0;
      continue;
    }
    if (!set.centred) {
      if (act && !active[i] && act->departed(i)) act->activate(i);
      continue;
    }
    if (advance_rho) correct(rho[i], rhoh[i] + dth * drho[i], rhooff[i]);
    correct(e[i], eh[i] + dth * de[i], eoff[i]);
    if (strength) {
      double ds[6], pred[6];
      mat.stress_rate(i, s[i], ds);
      for (int k = 0; k < 6; k++) {
        pred[k] = s[i][k];
        s[i][k] = sh[i][k] + dth * ds[k];
      }
      if (!material_pass) mat.plastic_return(i, s[i], epsp[i], update->dt);
      if (keep)
        for (int k = 0; k < 6; k++) soff[i][k] = pred[k] - s[i][k];
    }
    if (!material_pass) mat.update_eos(i);
    // an updated atom below the rate threshold whose state has drifted
    // from rest by more than the threshold's scales is active too
    if (act && !active[i] && act->departed(i)) act->activate(i);
  }
  if (material_pass) {
    if (strength) mat.plastic_return_group(nlocal, groupbit, nthr, update->dt, true);
    mat.update_eos_group(nlocal, groupbit, nthr);
  }
  if (smoothing) smoothing->update(groupbit);
  // the switch reads the last force's divergence, before it is replaced;
  // the divergence feeds the wall heating of the next step and the switch
  if (vswitch) vswitch->update(groupbit, update->dt);
  if (set.law.heat || (vswitch && vswitch->switch_on())) update_divergence();
  check_state();
}

/* ----------------------------------------------------------------------
   after every step: a particle whose state is unphysical (physics/
   state_check.h) stops the run with an error that names it, the quantity
   and the likely cause, instead of spreading garbage through its neighbors
------------------------------------------------------------------------- */

void FixMagiLeapfrog::check_state()
{
  magi_check_particle_states(lmp, pair->materials(), pair->threads());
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
  if (guard) guard->step_done(update->dt, step.time());
  if (step.reached()) {
    if (comm->me == 0)
      utils::logmesg(lmp, "fix magi/leapfrog: reached simulated time {:.10g} at step {}\n", step.end(),
                     update->ntimestep);
    // the run's last step: end the loop (as fix halt does) unless it ends anyway
    if (update->ntimestep < update->firststep + update->nsteps) {
      timer->force_timeout();
      stopped = 1;
    }
    return;
  }
  step.next_step(groupbit, avec, this);
}

/* ----------------------------------------------------------------------
   remove atoms that left a fixed (non-periodic, non-shrink-wrapped) box
   before LAMMPS would lose them in the exchange (lost_atoms.h); with the
   energy guard on, their energy leaves its balance
------------------------------------------------------------------------- */

void FixMagiLeapfrog::pre_exchange()
{
  const bigint n = guard ? guard->remove_atoms_outside_box() : magi_remove_atoms_outside_box(lmp);
  if (n == 0) return;
  nlost += n;
  if (comm->me == 0)
    utils::logmesg(lmp, "fix magi/leapfrog: removed {} atoms that left the box at step {} ({} in all)\n", n,
                   update->ntimestep, nlost);
}

/* ----------------------------------------------------------------------
   the activity unit's communication
------------------------------------------------------------------------- */

int FixMagiLeapfrog::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  return activity->pack_forward_comm(n, list, buf);
}

void FixMagiLeapfrog::unpack_forward_comm(int n, int first, double *buf)
{
  activity->unpack_forward_comm(n, first, buf);
}

int FixMagiLeapfrog::pack_reverse_comm(int n, int first, double *buf)
{
  return activity->pack_reverse_comm(n, first, buf);
}

void FixMagiLeapfrog::unpack_reverse_comm(int n, int *list, double *buf)
{
  activity->unpack_reverse_comm(n, list, buf);
}

double FixMagiLeapfrog::memory_usage()
{
  return activity ? activity->memory_usage() : 0.0;
}
