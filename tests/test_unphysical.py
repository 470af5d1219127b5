"""A run that cannot go on stops with a LAMMPS error naming the particle,
the quantity and the likely cause (fix magi/leapfrog checks every atom's
state after every step), serially and under MPI; it never writes garbage
silently or hangs."""

from __future__ import annotations

import re

import pytest

import scenes
from conftest import run_lmp

GAS = scenes.header(boundary="p p p") + """lattice sc 1.0 origin 0.5 0.5 0.5
region box block 0 6 0 6 0 6 units box
create_box 1 box
create_atoms 1 box
magi/set group all mass 1.0 rho 1.0 e 1.0 h 1.2
group one id 100
magi/set group one e -0.5
pair_style magi
pair_coeff 1 1 eos ideal/gas 1.4
fix step all magi/leapfrog cfl 0.3
run 5
"""


@pytest.mark.parametrize("np_", [1, 2])
def test_negative_energy_gas_names_the_atom(tmp_path, np_):
    """A gas particle with negative internal energy has no sound speed."""
    proc = run_lmp(GAS, tmp_path, np_=np_, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    m = re.search(r"fix magi/leapfrog: atom (\d+) \(type 1\) at step (\d+) has (.*)", out)
    assert m, out[-3000:]
    assert "negative internal energy" in m.group(3) or "density" in m.group(3), m.group(0)
    assert int(m.group(2)) <= 1


def test_thin_plate_impact_blow_up_is_named(tmp_path):
    """The activity tests' scene (a copper block at 5.55 km/s on a 0.75 mm
    aluminium plate, h = 2 dx) at cfl 1.0, allowed but past what the
    leap-frog with this viscosity keeps stable: at step 11 an aluminium
    particle's density overshoots to < 0. The run stops with an error
    naming the atom, not a NaN later; the energy guard stops it before
    that, naming the atoms whose energy grows fastest. (At cfl 0.3 the scene runs: before
    the expanded branch's thermal pressure fell with density it blew up at
    step 27, docs/stability.md.)"""
    script = scenes.impact("activity off") + "run 40\n"
    script = script.replace("magi/leapfrog cfl 0.3", "magi/leapfrog cfl 1.0")
    # the state check (the energy guard off)
    (tmp_path / "state").mkdir()
    proc = run_lmp(script.replace("cfl 1.0", "cfl 1.0 guard off"), tmp_path / "state", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    m = re.search(r"fix magi/leapfrog: atom (\d+) \(type (\d)\) at step (\d+) has (\w+)", out)
    assert m, out[-3000:]
    state_step = int(m.group(3))
    assert 5 <= state_step <= 30
    assert "Non-numeric atom coords" not in out

    # the energy guard (on by default, 10 %) stops it earlier (measured: at
    # step 5, energy +10.9 % of the start energy, atom 1153 named first)
    (tmp_path / "guard").mkdir()
    proc = run_lmp(script, tmp_path / "guard", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    m = re.search(r"guard energy: total energy drifted ([-0-9.e+]+) of its scale \(tolerance 0.1\) "
                  r"at t = [-0-9.e+]+, step (\d+).*fastest energy rates: atom (\d+)", out)
    assert m, out[-3000:]
    assert abs(float(m.group(1))) > 0.1
    assert int(m.group(2)) < state_step

    # at cfl 0.3 the same 40 steps run through
    (tmp_path / "ok").mkdir()
    ok = run_lmp(script.replace("magi/leapfrog cfl 1.0", "magi/leapfrog cfl 0.3"), tmp_path / "ok")
    assert ok.returncode == 0

