/* ----------------------------------------------------------------------
   MAGI-SPH: command magi/run.

   magi/run T [upto] [pre yes|no] [post yes|no]

   Runs fix magi/leapfrog until the simulated time has advanced by T (upto:
   until it is T). The step varies (CFL), so the number of steps is not
   known in advance: each LAMMPS run made here is given the steps that the
   current step size needs to reach T, and fix magi/leapfrog ends it on the
   step that lands on T (step_control.h), with thermo output there. If the
   step shrank on the way, another run follows, without setup, as the runs
   of "run N every M" do. LAMMPS's own estimates (thermo cpuremain, the
   "Loop time ... for N steps" line) are those of the steps actually
   planned and taken.
------------------------------------------------------------------------- */

#include "magi_run.h"

#include "domain.h"
#include "error.h"
#include "finish.h"
#include "fix_magi_leapfrog.h"
#include "integrate.h"
#include "modify.h"
#include "output.h"
#include "timer.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <exception>

using namespace LAMMPS_NS;

// the steps one LAMMPS run may take (Verlet::run counts them in an int)
static constexpr bigint MAX_RUN = 1000000000;

// the steps planned to reach the end time at the current step size: 5 %
// and one step more than a constant step would need, so that a step that
// grows a little on the way does not need a second run; a run that lands
// early ends there (its last step and estimates follow, step_control.h)
static bigint planned_steps(double left, double dt)
{
  if (!(left > 0.0)) return 0;
  const double n = std::ceil(left / dt * 1.05) + 1.0;
  return n < static_cast<double>(MAX_RUN) ? static_cast<bigint>(n) : MAX_RUN;
}

/* ---------------------------------------------------------------------- */

void MagiRun::command(int narg, char **arg)
{
  if (narg < 1) utils::missing_cmd_args(FLERR, "magi/run", error);
  if (domain->box_exist == 0) error->all(FLERR, "magi/run before the simulation box is defined");
  const double value = utils::numeric(FLERR, arg[0], false, lmp);
  bool upto = false, pre = true, post = true;
  for (int iarg = 1; iarg < narg; iarg++) {
    const std::string key = arg[iarg];
    if (key == "upto") {
      upto = true;
    } else if (key == "pre" || key == "post") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "magi/run " + key, error);
      (key == "pre" ? pre : post) = utils::logical(FLERR, arg[++iarg], false, lmp) != 0;
    } else
      error->all(FLERR, "magi/run: unknown keyword {}; valid keywords are upto, pre, post", key);
  }
  const auto fixes = modify->get_fix_by_style("^magi/leapfrog$");
  if (fixes.empty()) error->all(FLERR, "magi/run needs fix magi/leapfrog (it sets the time step)");
  auto *fix = dynamic_cast<FixMagiLeapfrog *>(fixes.front());
  if (!fix) error->all(FLERR, "magi/run: fix {} is not fix magi/leapfrog", fixes.front()->id);
  if (update->integrate_style && !utils::strmatch(update->integrate_style, "^verlet"))
    error->all(FLERR, "magi/run needs run_style verlet, not {}", update->integrate_style);

  // as the run command: nothing to do once a timeout has expired
  if (timer->is_timeout()) return;

  MagiStepControl &step = fix->step_control();
  const double t0 = step.time();
  if (!std::isfinite(value)) error->all(FLERR, "magi/run: time {} must be finite", value);
  if (!upto && value < 0.0) error->all(FLERR, "magi/run: time {} must be >= 0 (or use upto)", value);
  if (upto && value < t0 * (1.0 - 1e-12))
    error->all(FLERR, "magi/run {} upto: the simulated time is already {}", value, t0);
  const double goal = upto ? value : t0 + value;

  // the goal and the held account last as long as this command, also when
  // a run in it ends in an error (a Python session goes on after one)
  struct Scope {
    FixMagiLeapfrog *fix;
    bool print = false;
    Scope(FixMagiLeapfrog *f, double goal) : fix(f)
    {
      fix->step_control().set_goal(goal);
      fix->hold_account();
    }
    ~Scope()
    {
      fix->step_control().set_goal(-1.0);
      fix->release_account(print);
    }
  } scope(fix, goal);

  update->whichflag = 1;
  bool first = true;
  bigint steps = 0;
  while (true) {
    timer->init_timeout();
    const double left = step.end() - step.time();
    // the first run's step is only known after its setup: it is planned there
    const bool setup = first && (pre || update->first_update == 0);
    const bigint n = setup ? MAX_RUN : std::max<bigint>(planned_steps(left, update->dt), 1);
    run_once(n, setup, fix);
    steps += update->nsteps;
    first = false;
    const bool done = step.reached() || timer->is_timeout() || !(step.end() > step.time());
    Finish finish(lmp);
    finish.end(done && post ? 1 : 0);
    if (done) break;
  }
  update->whichflag = 0;
  update->firststep = update->laststep = 0;
  update->beginstep = update->endstep = 0;
  scope.print = post && steps > 0;
  if (step.get_goal() > 0.0 && step.end() < step.get_goal() && step.reached())
    utils::logmesg(lmp, "magi/run: stopped at tstop {} before the goal {}\n", step.end(), step.get_goal());
}

/* ----------------------------------------------------------------------
   one LAMMPS run of nsteps (as Run::command does it). With setup, the
   steps are planned after the setup, which sets the first time step.
------------------------------------------------------------------------- */

void MagiRun::run_once(bigint nsteps, bool setup, FixMagiLeapfrog *fix)
{
  update->nsteps = static_cast<int>(nsteps);
  update->firststep = update->ntimestep;
  update->laststep = update->ntimestep + nsteps;
  update->beginstep = update->firststep;
  update->endstep = update->laststep;

  if (setup) {
    lmp->init();
    update->integrate->setup(1);
    // the step is known now: plan the steps that reach the end with it
    MagiStepControl &step = fix->step_control();
    const double left = step.end() - step.time();
    const bigint n = step.reached() ? 0 : planned_steps(left, update->dt);
    update->nsteps = static_cast<int>(n);
    update->laststep = update->endstep = update->firststep + n;
    // the output planned at setup for the provisional last step
    if (output->next_thermo > update->laststep) {
      output->next_thermo = update->laststep;
      modify->addstep_compute(output->next_thermo);
    }
    output->next = std::min(output->next, output->next_thermo);
  } else
    output->setup(0);
  // the output LAMMPS planned does not know where the end time falls
  fix->step_control().schedule_end_output();

  timer->init();
  timer->barrier_start();
  update->integrate->run(update->nsteps);
  timer->barrier_stop();
  update->integrate->cleanup();
}
