"""magi/run: a run to a simulated time that ends like a LAMMPS run.

The scene: a periodic gas lattice with a hot cube in the middle (the step
changes as the cube expands); with gravity on every atom the whole gas
falls faster and faster, so the step shrinks steadily and the steps
planned from the first step do not reach the end: magi/run then makes
more runs.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from conftest import bits, lammps_error, run_lmp
from magisph import env
from scenes import gas_lattice, state

SCENE = gas_lattice(h="1.3").replace("region box block 0 4 0 4 0 4", "region box block 0 6 0 6 0 6") + """
region hot block 2 4 2 4 2 4 units box
group hot region hot
magi/set group hot e 10.0
pair_style magi
pair_coeff 1 1 eos ideal/gas 1.4
"""
THERMO = "thermo_style custom step time dt cpuremain ke\nthermo 10\n"
GRAVITY = "fix fall all gravity 2.0 vector 1 0 0\n"

LOOP = re.compile(r"Loop time of \S+ on \d+ procs for (\d+) steps")


def thermo_rows(log: str) -> list[tuple[int, float, float, float]]:
    """(step, time, dt, cpuremain) of every thermo line of the log."""
    rows, cols = [], None
    for line in log.splitlines():
        words = line.split()
        if words[:2] == ["Step", "Time"]:
            cols = words
            continue
        if line.startswith("Loop time"):
            cols = None
        elif cols and len(words) == len(cols):
            try:
                rows.append((int(words[0]), float(words[1]), float(words[2]), float(words[3])))
            except ValueError:
                pass
    return rows


def run_script(tmp_path, body: str) -> str:
    proc = run_lmp(SCENE + THERMO + body, tmp_path)
    return proc.stdout


def test_ends_on_the_time_with_its_final_line(tmp_path):
    log = run_script(tmp_path, "fix 1 all magi/leapfrog\nmagi/run 1.0\n")
    rows = thermo_rows(log)
    assert "fix magi/leapfrog: simulated time 0 -> 1" in log
    last = rows[-1]
    # the final thermo line is the end time, exactly (to its printed digits)
    assert last[1] == pytest.approx(1.0, rel=1e-7), rows
    # not a multiple of thermo 10: printed because the run ended there
    assert last[0] % 10 != 0, rows
    # the loop line counts the steps taken: first step to final step
    steps = [int(n) for n in LOOP.findall(log)]
    assert steps == [last[0] - rows[0][0]], (steps, rows)
    # nothing left at the end; the account once, after the run
    assert last[3] == 0.0
    assert log.count("scene account of this run") == 1


def assert_same_run(a, b, t_end):
    """Two instances took the same steps to the same state, bit for bit,
    and b's integrator is at t_end; both are closed."""
    try:
        assert a.extract_global("ntimestep") == b.extract_global("ntimestep")
        sa, sb = state(a), state(b)
        for k in ("x", "v", "rho", "e"):
            assert np.array_equal(bits(sa[k]), bits(sb[k])), k
        assert b.numpy.extract_fix("1", 0, 1, 1) == pytest.approx(t_end, rel=1e-12)
    finally:
        a.close()
        b.close()


def test_same_steps_as_a_run_with_tstop(tmp_path):
    """magi/run T and "run N" with fix magi/leapfrog tstop T take the same
    steps: bit-for-bit the same state."""
    a = env.lammps_instance()
    a.commands_string(SCENE + "fix 1 all magi/leapfrog tstop 1.0\nrun 100000\n")
    b = env.lammps_instance()
    b.commands_string(SCENE + "fix 1 all magi/leapfrog\nmagi/run 1.0\n")
    assert_same_run(a, b, 1.0)


def test_upto_across_a_restart_continues_exactly(tmp_path):
    """magi/run 0.5 upto; magi/run 1.2 upto in one session, and with a
    restart file in between: the same state, bit for bit."""
    restart = tmp_path / "half.restart"
    a = env.lammps_instance()
    a.commands_string(SCENE + "fix 1 all magi/leapfrog\nmagi/run 0.5 upto\nmagi/run 1.2 upto\n")
    b = env.lammps_instance()
    b.commands_string(SCENE + f"fix 1 all magi/leapfrog\nmagi/run 0.5 upto\nwrite_restart {restart}\n")
    b.close()
    c = env.lammps_instance()
    c.commands_string(f"read_restart {restart}\nfix 1 all magi/leapfrog\nmagi/run 1.2 upto\n")
    assert_same_run(a, c, 1.2)


def test_more_runs_when_the_step_shrinks(tmp_path):
    """Falling faster and faster, the gas needs more steps than the first
    step size promises: magi/run goes on in more runs (without setup) until
    the time is reached; the step counts add up and the account is printed
    once, for all of them."""
    log = run_script(tmp_path, GRAVITY + "fix 1 all magi/leapfrog\nmagi/run 3.0\n")
    rows = thermo_rows(log)
    steps = [int(n) for n in LOOP.findall(log)]
    assert len(steps) >= 2, steps
    assert sum(steps) == rows[-1][0] - rows[0][0]
    # every run ends with a thermo line; the last one on the end time
    assert rows[-1][1] == pytest.approx(3.0, rel=1e-7)
    assert log.count("Setting up Verlet run") == 1
    assert log.count("scene account of this run") == 1
    # the step shrank: the last full steps are smaller than the first
    assert rows[-2][2] < 0.8 * rows[0][2]


def test_cpu_left_follows_the_planned_steps(tmp_path):
    """thermo cpuremain: LAMMPS's estimate from the steps planned to the
    end time; positive while running, 0 on the final line."""
    log = run_script(tmp_path, "thermo 1\nfix 1 all magi/leapfrog\nmagi/run 1.0\n")
    rows = thermo_rows(log)
    assert all(r[3] > 0.0 for r in rows[1:-1]), rows
    assert rows[-1][3] == 0.0


def test_account_follows_lammps_statistics(tmp_path):
    """The account is printed with LAMMPS's full statistics: not after
    run 0 or post no."""
    log = run_script(tmp_path, "fix 1 all magi/leapfrog\nrun 0\nrun 3 post no\nmagi/run 0\n"
                     "magi/run 0.3 post no\n")
    assert "scene account" not in log
    log = run_script(tmp_path, "fix 1 all magi/leapfrog\nrun 3\nmagi/run 0.3\n")
    assert log.count("scene account of this run") == 2


def test_runs_after_it_are_not_skipped(tmp_path):
    """The end of a magi/run (a forced timeout inside LAMMPS) leaves later
    run commands working."""
    lmp = env.lammps_instance()
    try:
        lmp.commands_string(SCENE + "fix 1 all magi/leapfrog\nmagi/run 0.4\n")
        n = lmp.extract_global("ntimestep")
        lmp.command("run 3")
        assert lmp.extract_global("ntimestep") == n + 3
        t = lmp.numpy.extract_fix("1", 0, 1, 1)
        lmp.command("magi/run 0.2")
        assert lmp.numpy.extract_fix("1", 0, 1, 1) == pytest.approx(t + 0.2, rel=1e-12)
    finally:
        lmp.close()


def test_tstop_before_the_goal_stops_there(tmp_path):
    log = run_script(tmp_path, "fix 1 all magi/leapfrog tstop 0.5\nmagi/run 1.0\n")
    assert thermo_rows(log)[-1][1] == pytest.approx(0.5, rel=1e-7)
    assert "magi/run: stopped at tstop 0.5 before the goal 1" in log


@pytest.mark.parametrize("command, message", [
    ("magi/run", r"Illegal magi/run command: missing argument"),
    ("magi/run 1.0 sometime", r"magi/run: unknown keyword sometime; valid keywords are upto, pre, post"),
    ("magi/run -1", r"magi/run: time -1 must be >= 0 \(or use upto\)"),
    ("magi/run 1.0 post", r"Illegal magi/run post command: missing argument"),
    ("magi/run 1.0 pre maybe", r"Expected boolean parameter instead of 'maybe'"),
])
def test_bad_input(command, message):
    msg = lammps_error(SCENE + "fix 1 all magi/leapfrog\n" + command)
    assert re.search(message, msg), msg


def test_upto_in_the_past_is_refused():
    msg = lammps_error(SCENE + "fix 1 all magi/leapfrog\nmagi/run 0.5\nmagi/run 0.2 upto")
    assert re.search(r"magi/run 0.2 upto: the simulated time is already 0.5", msg), msg


def test_needs_the_integrator():
    msg = lammps_error(SCENE + "magi/run 1.0")
    assert "magi/run needs fix magi/leapfrog" in msg, msg


def test_two_ranks_end_on_the_same_step(tmp_path):
    serial = thermo_rows(run_script(tmp_path, GRAVITY + "fix 1 all magi/leapfrog\nmagi/run 2.0\n"))
    proc = run_lmp(SCENE + THERMO + GRAVITY + "fix 1 all magi/leapfrog\nmagi/run 2.0\n", tmp_path, np_=2)
    ranks = thermo_rows(proc.stdout)
    assert [r[0] for r in ranks] == [r[0] for r in serial]
    assert ranks[-1][1] == pytest.approx(2.0, rel=1e-7)
