"""pair_style magi/omp (issue 19): the force loop, the summation density
and fix magi/leapfrog's per-atom updates on OpenMP threads (package omp N),
against the serial pair_style magi on the same scenes: bit for bit on one
thread, to round-off on two (the reduction adds the threads' partial sums
in another order), also with mirror planes, strength, summation density,
and on 2 MPI ranks x 2 threads. Each scene runs a few seconds."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from conftest import max_column_error, run_lmp
from magisph import io
from scenes import header, impact

# round-off of the reordered sums, grown over a few tens of steps: the
# columns agree to 1e-12 of their largest value (a changed term, not a
# reordered sum, differs by many orders of magnitude more)
ROUNDOFF = 1e-12

# a 3-D periodic gas (ideal gas, viscosity, wall heating): a hot slab in a
# cold one, random velocities; {pair} is the pair_style line's options
GAS = header(boundary="p p p") + """lattice sc 1.0
region box block 0 16 0 6 0 6 units box
create_box 2 box
create_atoms 1 box
region hot block 5 11 EDGE EDGE EDGE EDGE units box
set region hot type 2
magi/set type 1 mass 1.0 rho 1.0 e 1.0 h 1.2
magi/set type 2 mass 1.0 rho 1.0 e 4.0 h 1.2
velocity all create 0.05 4928459 dist gaussian mom yes loop geom
pair_style magi {pair}
pair_coeff * * eos ideal/gas 1.4
fix step all magi/leapfrog cfl 0.3
compute q all property/atom rho e
"""

# the final state with 17 digits, sorted by ID (the dumps compared)
FINAL = """
run {n}
write_dump all custom dump.final id mass x y z vx vy vz c_q[*] modify sort id format float %.17g
"""


def threaded(script: str, n: int, suffix: bool = False) -> str:
    """script with package omp n and pair_style magi/omp (or suffix omp)."""
    if suffix:
        return f"package omp {n}\nsuffix omp\n" + script
    return f"package omp {n}\n" + re.sub(r"^pair_style magi\b", "pair_style magi/omp", script, count=1, flags=re.M)


def final_state(script: str, d: Path, np_: int = 1, extra_env=None):
    """Run script in folder d; the final dump's array and the screen output."""
    d.mkdir(parents=True, exist_ok=True)
    out = run_lmp(script, d, np_=np_, extra_env=extra_env).stdout
    return io.dump_array(d / "dump.final"), out


def gas(pair="viscosity 0.5 1.0 0.1 wallheat 0.5 1.0", n=30):
    return GAS.format(pair=pair) + FINAL.format(n=n)


def solid(n=20):
    """The copper block on the aluminium plate (strength, Mie-Gruneisen,
    mirror planes xlo and ylo), with its final dump (S, epsp included)."""
    return impact() + FINAL.format(n=n)


NOH2D = Path(__file__).resolve().parents[1] / "examples" / "noh" / "in.noh2d"


def noh2d():
    """The report's 2-D Noh implosion (wall heating, two mirror planes),
    radius 16 to t = 3; its final dump renamed to the one compared."""
    pre = "variable R index 16\nvariable T index 3.0\nvariable every index 1000000\n"
    script = pre + NOH2D.read_text().replace("dump.noh2d.final", "dump.final")
    return script.replace("dump.noh2d.*", "dump.noh2d.all")


SCENES = {
    "gas": gas(),
    "gas_summation": gas("density summation viscosity 0.5 1.0 0.1"),
    "solid": solid(),
    "noh2d": noh2d(),
}


@pytest.mark.parametrize("name", list(SCENES))
def test_two_threads_match_serial(name, tmp_path):
    script = SCENES[name]
    a, _ = final_state(script, tmp_path / "serial")
    b, out = final_state(threaded(script, 2), tmp_path / "omp2")
    assert "pair_style magi/omp: 2 OpenMP thread(s) per MPI rank" in out
    assert a.shape == b.shape and np.array_equal(a[:, 0], b[:, 0])
    err = max_column_error(a, b)
    assert err < ROUNDOFF, f"{name}: largest column error {err:.3g}"
    # and the run did something: the state moved from its start by far more
    # than the tolerance (velocities, densities)
    assert np.abs(a[:, 5:8]).max() > 1e-3


@pytest.mark.parametrize("name", ["gas", "solid"])
def test_one_thread_is_serial_bit_for_bit(name, tmp_path):
    script = SCENES[name]
    a, _ = final_state(script, tmp_path / "serial")
    b, out = final_state(threaded(script, 1), tmp_path / "omp1")
    assert "pair_style magi/omp: 1 OpenMP thread(s)" in out
    assert np.array_equal(a, b)


def test_momentum_conserved_on_threads(tmp_path):
    """The periodic gas on 2 threads: total momentum stays zero (velocity
    create ... mom yes) to round-off of the sum m |v|: every pair's force
    goes to i and, with the opposite sign, to j, through the thread copies."""
    b, _ = final_state(threaded(gas(n=40), 2), tmp_path)
    m, v = b[:, 1], b[:, 5:8]
    p = (m[:, None] * v).sum(axis=0)
    scale = (m[:, None] * np.abs(v)).sum()
    assert scale > 1.0
    assert np.abs(p).max() < 1e-13 * scale, p


def test_two_ranks_by_two_threads_match_serial(tmp_path):
    """The impact (strength, mirror planes, ghosts across the rank
    boundary and their shares returned by the reverse communication)."""
    a, _ = final_state(solid(), tmp_path / "serial")
    b, out = final_state(threaded(solid(), 2), tmp_path / "mpi2x2", np_=2)
    assert re.search(r"\d by \d by \d MPI processor grid", out) and "set 2 OpenMP thread(s) per MPI task" in out
    assert "pair_style magi/omp: 2 OpenMP thread(s) per MPI rank" in out
    assert max_column_error(a, b) < ROUNDOFF


def test_suffix_omp_picks_magi_omp(tmp_path):
    """suffix omp (after package omp) turns pair_style magi into magi/omp;
    fix package_omp names it the active /omp style."""
    a, _ = final_state(gas(n=10), tmp_path / "serial")
    b, out = final_state(threaded(gas(n=10), 2, suffix=True), tmp_path / "suffix")
    assert "pair_style magi/omp: 2 OpenMP thread(s)" in out
    assert "Last active /omp style is pair_style magi/omp" in out
    assert max_column_error(a, b) < ROUNDOFF


def test_more_threads_than_cores(tmp_path):
    """4 threads on this machine's 2 cores is no error: the same sums."""
    a, _ = final_state(gas(n=10), tmp_path / "serial")
    b, out = final_state(threaded(gas(n=10), 4), tmp_path / "omp4")
    assert "pair_style magi/omp: 4 OpenMP thread(s)" in out
    assert max_column_error(a, b) < ROUNDOFF


def test_omp_num_threads(tmp_path):
    """package omp 0 takes OMP_NUM_THREADS; plain pair_style magi stays on
    one thread whatever OMP_NUM_THREADS says (bit for bit the serial run)."""
    a, _ = final_state(gas(n=10), tmp_path / "serial", extra_env={"OMP_NUM_THREADS": "1"})
    b, out = final_state(threaded(gas(n=10), 0), tmp_path / "env", extra_env={"OMP_NUM_THREADS": "2"})
    assert "pair_style magi/omp: 2 OpenMP thread(s)" in out
    assert max_column_error(a, b) < ROUNDOFF
    c, _ = final_state(gas(n=10), tmp_path / "plain", extra_env={"OMP_NUM_THREADS": "2"})
    assert np.array_equal(a, c)


@pytest.mark.parametrize("suffix", [False, True])
def test_magi_omp_needs_package_omp(suffix, tmp_path):
    script = gas(n=1)
    script = "suffix omp\n" + script if suffix else script.replace("pair_style magi ", "pair_style magi/omp ")
    proc = run_lmp(script, tmp_path, check=False)
    assert proc.returncode != 0
    assert "pair_style magi/omp requires the 'package omp' command" in proc.stdout + proc.stderr


def test_step_and_energy_guard_on_threads(tmp_path):
    """fix magi/leapfrog's CFL minimum and the energy guard's sums run on
    the pair's threads (each its range of atoms, the ranges combined): on
    2 and 4 threads the step sequence and the guard's drift are the serial
    ones to round-off (the states differ at round-off; a minimum taken
    from the wrong range would give a longer step, by far more)."""
    thermo = "thermo_style custom step f_step[1] f_step[5]\nthermo_modify format float %.17g\nthermo 1\n"
    script = gas(n=30).replace("compute q all", thermo + "compute q all")
    rows = {}
    for nt in (0, 2, 4):
        d = tmp_path / f"t{nt}"
        d.mkdir()
        out = run_lmp(threaded(script, nt) if nt else script, d).stdout
        rows[nt] = np.array([[float(w) for w in line.split()] for line in out.splitlines()
                             if re.fullmatch(r"\s*\d+\s+\S+\s+\S+\s*", line)])
    a = rows[0]
    assert len(a) == 31 and np.ptp(a[:, 1]) > 0.1 * a[0, 1]    # the step changes during the run
    assert np.abs(a[:, 2]).max() > 0.0
    for nt in (2, 4):
        b = rows[nt]
        assert a.shape == b.shape
        assert np.abs(b[:, 1] / a[:, 1] - 1.0).max() < ROUNDOFF, f"{nt} threads: the step sequence differs"
        assert np.abs(a[:, 2] - b[:, 2]).max() < ROUNDOFF


HVI = Path(__file__).resolve().parents[1] / "examples" / "hvi" / "in.hvi"


def test_state_check_on_threads_names_the_same_atom(tmp_path):
    """The state check on the pair's threads takes, as the serial loop, the
    first atom of the highest severity: the HVI quarter with eq. 24's
    density and damage floorjc (the stability suite's hvi_damage_eq24)
    stops when an aluminium particle's density overshoots; on 2 threads
    the error names the same atom at the same step."""
    pre = "variable dx index 0.5\nvariable T index 3.0\nvariable damage index floorjc\n"
    found = {}
    for nt in (0, 2):
        d = tmp_path / f"t{nt}"
        d.mkdir()
        script = pre + HVI.read_text()
        proc = run_lmp(f"package omp {nt}\nsuffix omp\n" + script if nt else script, d, check=False)
        assert proc.returncode != 0
        m = re.search(r"fix magi/leapfrog: atom (\d+) \(type (\d)\) at step (\d+) has (\w+)", proc.stdout)
        assert m, proc.stdout[-2000:]
        found[nt] = m.groups()
    assert found[0] == found[2], found
    assert found[0][3] == "density"
