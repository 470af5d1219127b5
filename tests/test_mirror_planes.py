"""fix magi/mirror: the planes the pair images and the integrator reflects
at are one set, no atom starts on a plane, and the planes stay where the
first run put them (later runs, restart files).

* two fix magi/mirror commands: the pair kept the last one's planes, the
  integrator reflected at the first one's; refused at init, naming both
  (unfix of one mends it);
* an atom exactly on a plane is its own image at distance 0, counted
  twice: refused when the positions are the user's, allowed when the run
  took it there (the limit of an atom approaching the plane);
* an EDGE plane on a shrink-wrapped face took the box face at every run
  (run 10 + run 10 != run 20), and after read_restart the face of the
  restart file's box; it now keeps the face of its first setup, and after
  read_restart takes the plane of the run that wrote the file;
* a restart file written with planes and read without fix magi/mirror
  stops at the setup (pair_style magi), and with the fix re-issued the
  run continues the uninterrupted one.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

import scenes
from conftest import lammps_error
from magisph import env

# A 2-d ideal gas on a square lattice of spacing 1 (create_atoms: atoms at
# the lattice points, origin {o}), h = 1.3, in the box {box}.
GAS = scenes.header(dimension=2, boundary="{b}") + """
lattice sq 1.0 origin {o} {o} 0.0
region box block {box} -0.5 0.5 units box
create_box 1 box
region gas block {gas} EDGE EDGE units box
create_atoms 1 region gas
magi/set group all mass 1.0 rho 1.0 e 1.0 h 1.3
pair_style magi
pair_coeff 1 1 eos ideal/gas 1.4
"""


def gas(b="f f p", o=0.5, box="0 6 0 6", gas_region="0 6 0 6"):
    return GAS.format(b=b, o=o, box=box, gas=gas_region)


STEP = "fix step all magi/leapfrog cfl 0.3\n"

# bad inputs: the commands and the error they must give
REFUSED = [
    ("two fixes", gas() + "fix wx all magi/mirror xlo 0.0\nfix wy all magi/mirror ylo 0.0\n" + STEP + "run 0",
     r"fix magi/mirror: fixes wx and wy both define planes; put all planes in one fix magi/mirror"),
    # the lattice at the box corner: the first layer on the planes
    ("atom on xlo", gas(o=0.0) + "fix w all magi/mirror xlo 0.0\n" + STEP + "run 0",
     r"fix magi/mirror: atom 1 at x = 0 on the xlo plane: place it half a spacing"),
    ("atom on xhi", gas(o=0.0) + "fix w all magi/mirror xhi 5.0\n" + STEP + "run 0",
     r"fix magi/mirror: atom \d+ at x = 5 on the xhi plane: place it half a spacing"),
    ("atom on EDGE ylo", gas(o=0.0) + "fix w all magi/mirror ylo EDGE\n" + STEP + "run 0",
     r"fix magi/mirror: atom 1 at y = 0 on the ylo plane: place it half a spacing"),
]


@pytest.mark.parametrize("commands,message", [r[1:] for r in REFUSED], ids=[r[0] for r in REFUSED])
def test_refused(commands, message):
    err = lammps_error(commands)
    assert re.search(message, err), err


def momentum(lmp):
    s = scenes.state(lmp)
    return (s["mass"][:, None] * s["v"]).sum(axis=0)


# hot in the corner, symmetric under x <-> y: the two planes must push alike
HOT = "variable ehot atom 1.0+2.0*exp(-(x*x+y*y)/4.0)\nmagi/set group all e v_ehot\n"


def test_two_fixes_mended_by_one_fix_or_unfix():
    # refused, then one fix with both faces: px = py (the scene is symmetric)
    lmp = env.lammps_instance()
    lmp.commands_string(gas() + HOT + "fix wx all magi/mirror xlo 0.0\nfix wy all magi/mirror ylo 0.0\n" + STEP)
    with pytest.raises(Exception, match=r"fixes wx and wy both define planes"):
        lmp.command("run 0")
    lmp.commands_string("unfix wx\nunfix wy\nfix w all magi/mirror xlo 0.0 ylo 0.0\nrun 30")
    p = momentum(lmp)
    lmp.close()
    assert p[0] > 0.1 and abs(p[0] - p[1]) < 1e-12 * p[0], p
    # unfix of one: the run is that of the other alone
    lmp = env.lammps_instance()
    lmp.commands_string(gas() + HOT + "fix wx all magi/mirror xlo 0.0\nfix wy all magi/mirror ylo 0.0\n" + STEP)
    with pytest.raises(Exception, match=r"fixes wx and wy both define planes"):
        lmp.command("run 0")
    lmp.commands_string("unfix wx\nrun 30")
    after = scenes.state(lmp)
    lmp.close()
    lmp = env.lammps_instance()
    lmp.commands_string(gas() + HOT + "fix wy all magi/mirror ylo 0.0\n" + STEP + "run 30")
    alone = scenes.state(lmp)
    lmp.close()
    for name in ("x", "v", "rho", "e"):
        assert np.array_equal(after[name], alone[name]), name


# Two atoms at x = 1/4 moving at -1 towards the xlo plane at 0, in a gas
# without pressure (e = 0) or viscosity: no force, and the CFL step
# 0.25 h / |v| = 1/4 takes them exactly onto the plane in one step.
LANDING = scenes.header(dimension=2, boundary="f p p") + """
region box block 0 4 0 2 -0.5 0.5 units box
create_box 1 box
create_atoms 1 single {x} 0.5 0.0 units box
create_atoms 1 single {x} 1.5 0.0 units box
magi/set group all mass 1.0 rho 1.0 e 0.0 h 1.0
velocity all set -1.0 0.0 0.0 units box
pair_style magi viscosity off
pair_coeff 1 1 eos ideal/gas 1.4
fix w all magi/mirror xlo 0.0
fix step all magi/leapfrog cfl 0.25
"""


def test_on_the_plane_refused_as_given_allowed_when_landed(tmp_path):
    err = lammps_error(LANDING.format(x=0.0) + "run 0")
    assert re.search(r"atom 1 at x = 0 on the xlo plane: place it half a spacing", err), err
    lmp = env.lammps_instance()
    lmp.commands_string(LANDING.format(x=0.25) + "run 1")
    s = scenes.state(lmp)
    assert np.all(s["x"][:, 0] == 0.0) and np.all(s["v"][:, 0] == -1.0)
    assert np.all(np.isfinite(s["rho"])) and np.all(s["rho"] > 0.0)
    # the next run (and a continuation from a restart file) goes on: across
    # the plane and reflected back
    lmp.command(f"write_restart {tmp_path / 'landed.restart'}")
    lmp.command("run 1")
    s = scenes.state(lmp)
    lmp.close()
    assert np.all(s["x"][:, 0] == 0.25) and np.all(s["v"][:, 0] == 1.0), s["x"]
    lmp = env.lammps_instance()
    lmp.commands_string(f"read_restart {tmp_path / 'landed.restart'}\nfix w all magi/mirror xlo 0.0\n"
                        "fix step all magi/leapfrog cfl 0.25\nrun 1")
    r = scenes.state(lmp)
    lmp.close()
    assert np.all(r["x"][:, 0] == 0.25) and np.all(r["v"][:, 0] == 1.0), r["x"]


# A gas moving away from an EDGE plane on a shrink-wrapped face: the face
# follows the atoms, the plane must stay where the first run put it.
SHRINK = gas(b="s p p", box="0 8 0 4", gas_region="0 8 0 4") + """
velocity all set 0.3 0.0 0.0 units box
fix w all magi/mirror xlo EDGE
""" + STEP


def close(a, b):
    """a and b to round-off: each field to 1e-10 of its scale."""
    for name in ("x", "v", "rho", "e"):
        scale = np.abs(a[name]).max()
        assert np.abs(a[name] - b[name]).max() <= 1e-10 * scale, (name, np.abs(a[name] - b[name]).max())


def run_state(commands):
    lmp = env.lammps_instance()
    lmp.commands_string(commands)
    s = scenes.state(lmp)
    lmp.close()
    return s


def test_shrink_wrapped_edge_plane_stays_for_the_next_run():
    whole = run_state(SHRINK + "run 20")
    split = run_state(SHRINK + "run 10\nrun 10")
    close(whole, split)


def restart_then(tmp_path, first, n, then):
    """Run first + run n + write_restart in one instance; then read the
    file in a new instance and run the commands then. Returns the state
    at the end of them."""
    path = tmp_path / "half.restart"
    lmp = env.lammps_instance()
    lmp.commands_string(first + f"run {n}\nwrite_restart {path}\n")
    lmp.close()
    return run_state(f"read_restart {path}\n" + then)


def test_restart_continuation_keeps_a_shrink_wrapped_edge_plane(tmp_path):
    # the re-issued EDGE plane takes the position of the run that wrote the
    # file, not the face of the file's box (which followed the atoms)
    whole = run_state(SHRINK + "run 20")
    cont = restart_then(tmp_path, SHRINK, 10, "fix w all magi/mirror xlo EDGE\n" + STEP + "run 10")
    close(whole, cont)


# the gas moving towards a plane on a fixed face (room to expand on the other side)
WALL = gas(b="f p p", box="0 16 0 4", gas_region="0 8 0 4") + """
velocity all set -0.3 0.0 0.0 units box
fix w all magi/mirror xlo 0.0
""" + STEP


def test_restart_without_the_planes_stops_with_them_continues(tmp_path):
    whole = run_state(WALL + "run 20")
    # without the fix: stopped at the setup (the whole message from the log:
    # LAMMPS's Python module cuts it at 100 characters)
    path = tmp_path / "half.restart"
    lmp = env.lammps_instance()
    lmp.commands_string(WALL + f"run 10\nwrite_restart {path}\n")
    lmp.close()
    log = tmp_path / "log.lammps"
    lmp = env.lammps_instance(quiet=False, cmdargs=["-screen", "none", "-log", str(log), "-nocite"])
    with pytest.raises(Exception, match=r"re-issue fix magi/mirror: the restart file's run had 1 mirror plane"):
        lmp.commands_string(f"read_restart {path}\n" + STEP + "run 10")
    lmp.close()
    assert ("ERROR: pair_style magi: re-issue fix magi/mirror: the restart file's run had 1 mirror plane(s), "
            "this one none") in log.read_text()
    # with the fix re-issued: the uninterrupted run
    cont = run_state(f"read_restart {path}\nfix w all magi/mirror xlo 0.0\n" + STEP + "run 10")
    close(whole, cont)
    # the wall took part: without it atoms leave the box across x = 0
    assert len(whole["x"]) == 32
    assert len(run_state(WALL.replace("fix w all magi/mirror xlo 0.0\n", "") + "run 20")["x"]) < 32
