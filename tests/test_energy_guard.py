"""The energy guard of fix magi/leapfrog (`guard energy TOL`, on by default
at 0.1; src/energy_guard.*): D = E - E_ref - W, with W the time integral of
the non-pair power sum_i (f_i . v_i + m_i de_i) at each force evaluation.

* a conservative run: D is the energy error of the time integration, and
  W stays at round-off;
* external work is counted: gravity and a moving piston change E by far
  more than the tolerance while D stays small;
* the error: a tolerance below the integration error stops the run and
  names the time, the energies and the atoms;
* run N + run N and write_restart/read_restart: the same D as run 2N;
  edits between runs do not count; 2 ranks = 1 rank;
* bad input.
(The default guard stopping a real blow-up before the state check:
tests/test_unphysical.py.)"""

from __future__ import annotations

import re

import numpy as np
import pytest

from magisph import env

import scenes
from conftest import lammps_error, run_lmp

# a hot gas ball expanding into vacuum (3-D, 257 atoms)
BALL = """lattice sc 1.0 origin 0.5 0.5 0.5
region box block -12 12 -12 12 -12 12 units box
create_box 1 box
region ball sphere 0 0 0 4.0 units box
create_atoms 1 region ball
magi/set group all mass 1.0 rho 1.0 e 1.0 h 1.3
velocity all set 0.1 -0.2 0.05 units box
pair_style magi
pair_coeff 1 1 eos ideal/gas 1.4
"""


def ball(lmp, fix="", extra=""):
    lmp.commands_string(scenes.header(boundary="s s s") + BALL + extra +
                        f"fix step all magi/leapfrog {fix}\ncompute g all magi/global\n"
                        "thermo_style custom step c_g[3] f_step[5]\nthermo_modify norm no\n")


def drift_and_energy(lmp):
    return lmp.extract_fix("step", 0, 1, 4), lmp.extract_compute("g", 0, 1)[2]


def test_conservative_run_drift_is_the_energy_error():
    lmp = env.lammps_instance()
    ball(lmp)
    lmp.command("run 0")
    e0 = lmp.extract_compute("g", 0, 1)[2]
    lmp.command("magi/run 3.0")
    d, e = drift_and_energy(lmp)
    lmp.close()
    # no external force: W is round-off (the power sums to 1e-15 a step),
    # D = (E - E0)/scale with the scale E0 (the start energy; E_ref + W = E0)
    assert abs(e - e0) / e0 > 1e-5
    assert d == pytest.approx((e - e0) / e0, rel=1e-9, abs=1e-13)
    assert abs(d) < 1e-3


def test_gravity_work_is_counted():
    # the ball falls under fix gravity for t = 3: its kinetic energy grows by
    # far more than the tolerance; D stays the integration error
    lmp = env.lammps_instance()
    ball(lmp, extra="fix g all gravity 1.0 vector 0 0 -1\n")
    lmp.command("run 0")
    e0 = lmp.extract_compute("g", 0, 1)[2]
    lmp.command("magi/run 3.0")
    d, e = drift_and_energy(lmp)
    lmp.close()
    assert (e - e0) / e0 > 0.5     # measured +1.3: the work of gravity
    assert abs(d) < 1e-3


def test_moving_piston_work_is_counted():
    # a piston (fix magi/mirror xlo vel 0.5) drives a shock into a 1-D gas
    # column: E grows by the piston's work; D stays small
    n = 200
    x, _ = scenes.line_1d(n)
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(dimension=2, boundary="f f p"), x=x, mass=1.0, rho=1.0, e=1.0,
                h=1.0, box=((0.0, n + 40.0), (-1.0, 1.0), (-0.5, 0.5)))
    lmp.commands_string("""pair_style magi dimension 1 wallheat 0.5 1.0
pair_coeff 1 1 eos ideal/gas 1.6666667
fix piston all magi/mirror xlo 0.0 vel 0.5
fix step all magi/leapfrog
compute g all magi/global
run 0""")
    e0 = lmp.extract_compute("g", 0, 1)[2]
    lmp.command("magi/run 40.0")
    d, e = drift_and_energy(lmp)
    lmp.close()
    assert (e - e0) / e0 > 0.05, (e, e0)
    assert abs(d) < 1e-3, d


def test_tolerance_below_the_integration_error_stops_the_run():
    msg = lammps_error("magi/run 3.0", setup=lambda lmp: ball(lmp, fix="guard energy 1e-9"))
    m = re.search(r"guard energy: total energy drifted ([-0-9.e+]+) of its scale \(tolerance 1e-09\) at t = "
                  r"([0-9.e+-]+), step (\d+)", msg)
    assert m, msg
    assert abs(float(m.group(1))) > 1e-9
    assert float(m.group(2)) > 0.0 and int(m.group(3)) >= 1


def test_error_names_the_energies_and_atoms(tmp_path):
    # the full message (the Python module cuts it): from the log
    script = scenes.header(boundary="s s s") + BALL + "fix step all magi/leapfrog guard energy 1e-9\nmagi/run 3.0\n"
    proc = run_lmp(script, tmp_path, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    m = re.search(r"E ([0-9.e+-]+) against the reference ([0-9.e+-]+) plus external work ([0-9.e+-]+) \(kinetic "
                  r"([0-9.e+-]+), internal ([0-9.e+-]+), scale ([0-9.e+-]+)\); fastest energy rates: atom (\d+) "
                  r"\(rate [^)]*\), atom (\d+) \(rate [^)]*\), atom (\d+)", out)
    assert m, out[-3000:]
    E, ref, work, ke, ie = (float(m.group(k)) for k in range(1, 6))
    assert E == pytest.approx(ke + ie, rel=1e-5)
    assert abs(work) < 1e-10 * ref
    assert len({m.group(7), m.group(8), m.group(9)}) == 3


def test_run_n_plus_run_n_and_restart_keep_the_drift(tmp_path):
    def drift(commands):
        lmp = env.lammps_instance()
        ball(lmp)
        lmp.commands_string(commands)
        d = lmp.extract_fix("step", 0, 1, 4)
        lmp.close()
        return d

    whole = drift("run 40")
    assert abs(whole) > 1e-9
    assert drift("run 20\nrun 20") == pytest.approx(whole, rel=1e-9, abs=1e-15)
    drift(f"run 20\nwrite_restart {tmp_path / 'mid.restart'}")
    lmp = env.lammps_instance()
    lmp.command(f"read_restart {tmp_path / 'mid.restart'}")
    lmp.commands_string("fix step all magi/leapfrog\nrun 20")
    cont = lmp.extract_fix("step", 0, 1, 4)
    lmp.close()
    assert cont == pytest.approx(whole, rel=1e-9, abs=1e-15)
    # an edit between runs (the ball heated) does not count as drift
    edited = drift("run 20\nmagi/set group all e 2.0\nrun 20")
    assert abs(edited) < 1e-3


def test_two_ranks_match_serial(tmp_path):
    script = scenes.header(boundary="s s s") + BALL + """fix step all magi/leapfrog
variable d equal f_step[5]
run 40
print "DRIFT $(v_d:%.17g)"
"""
    out = {}
    for np_ in (1, 2):
        d = tmp_path / f"np{np_}"
        d.mkdir()
        text = run_lmp(script, d, np_=np_).stdout
        out[np_] = float(re.search(r"DRIFT ([-0-9.e+]+)", text).group(1))
    assert out[1] != 0.0
    assert out[2] == pytest.approx(out[1], rel=1e-9, abs=1e-15)


@pytest.mark.parametrize("args,pattern", [
    ("guard", r"Illegal fix magi/leapfrog guard command: missing argument"),
    ("guard foo", r"fix magi/leapfrog: unknown guard foo; use guard energy TOL or guard off"),
    ("guard energy", r"Illegal fix magi/leapfrog guard energy command: missing argument"),
    ("guard energy 0", r"fix magi/leapfrog: guard energy tolerance 0 must be > 0"),
    ("guard energy -1", r"fix magi/leapfrog: guard energy tolerance -1 must be > 0"),
    ("guard off guard off", r"fix magi/leapfrog: guard given twice"),
])
def test_bad_input(args, pattern):
    msg = lammps_error(f"fix step all magi/leapfrog {args}",
                       setup=lambda lmp: lmp.commands_string(scenes.gas_lattice() +
                                                             "pair_style magi\npair_coeff 1 1 eos ideal/gas 1.4\n"))
    assert re.search(pattern, msg), msg


def test_guard_off_reports_zero():
    lmp = env.lammps_instance()
    ball(lmp, fix="guard off")
    lmp.command("run 20")
    assert lmp.extract_fix("step", 0, 1, 4) == 0.0
    lmp.close()


def test_atoms_leaving_the_box_take_their_energy():
    # the hot ball in a fixed box a little larger than itself: the outer
    # atoms leave it and are removed (fix magi/leapfrog, lost_atoms.h); E
    # falls by their energy. Measured: 280 -> 112 atoms, E 0.31 E0, D
    # 2.1e-3 (-4e-4 before the first removal: the leap-frog's two halves
    # of the step a removed atom misses leave the rest), not the 0.69
    # that the removed energy would be without the bookkeeping
    lmp = env.lammps_instance()
    lmp.commands_string(scenes.header(boundary="f f f") + BALL.replace("block -12 12 -12 12 -12 12",
                                                                       "block -5 5 -5 5 -5 5") +
                        "fix step all magi/leapfrog\ncompute g all magi/global\nrun 0")
    n0, e0 = lmp.get_natoms(), lmp.extract_compute("g", 0, 1)[2]
    lmp.command("magi/run 6.0")
    n1, e1 = lmp.get_natoms(), lmp.extract_compute("g", 0, 1)[2]
    d = lmp.extract_fix("step", 0, 1, 4)
    lmp.close()
    assert n1 < n0
    assert (e0 - e1) / e0 > 0.5, (e0, e1)
    assert abs(d) < 5e-3, d
