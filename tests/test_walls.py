"""Walls for MAGI atoms (docs/fix_magi_mirror.md, "Stock LAMMPS walls").

* stock walls: fix wall/reflect (also with a moving position) is refused
  by fix magi/leapfrog (it reverses v after the drift, not the half-step
  velocity the next kick starts from: the gas crept into the wall with its
  momentum unchanged and its energy growing); the force walls (wall/harmonic,
  wall/lj93, wall/region, and wall/region on a moving region) add to f,
  which the leap-frog integrates: no atom crosses, the momentum reverses,
  the energy with the wall's is kept (given a step that resolves the wall's
  stiffness: dtmax);
* fix magi/mirror with a moving plane (a piston into ideal gas at rest):
  the Rankine-Hugoniot state behind the shock, the force on the piston,
  and the energy of the gas changing by the work the fix reports;
* an inclined plane: an oblique impact onto a plate at 30 degrees is the
  impact onto an axis-aligned plate, rotated; the momentum along a
  stationary plate is conserved;
* the inputs it refuses.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

import scenes
from conftest import lammps_error
from magisph import env

# --------------------------------------------------------------- stock walls

# a 2-d gas block (8 x 4 atoms) moving at -0.5 towards a wall at x = 0
GAS = scenes.header(dimension=2, boundary="f p p") + """
lattice sq 1.0 origin 0.5 0.5 0.0
region box block -4 40 0 4 -0.5 0.5 units box
create_box 1 box
region gas block 0 8 0 4 EDGE EDGE units box
create_atoms 1 region gas
magi/set group all mass 1.0 rho 1.0 e 1.0 h 1.3
velocity all set -0.5 0.0 0.0 units box
pair_style magi
pair_coeff 1 1 eos ideal-gas 1.4
"""


def energy_momentum(lmp, wall=True):
    s = scenes.state(lmp)
    m = s["mass"]
    e = float((0.5 * m * (s["v"] ** 2).sum(1) + m * s["e"]).sum())
    return e + (lmp.extract_fix("w", 0, 0) if wall else 0.0), float((m * s["v"][:, 0]).sum()), s


@pytest.mark.parametrize("wall", ["fix w all wall/reflect xlo 0.0",
                                  "variable xw equal 0.1*time\nfix w all wall/reflect xlo v_xw"])
def test_wall_reflect_refused(wall):
    err = lammps_error(GAS + wall + "\nfix step all magi/leapfrog\nrun 0")
    assert re.search(r"fix magi/leapfrog cannot use fix wall/reflect w: it reverses v, not the "
                     r"half-step velocity; use fix magi/mirror", err), err


# the walls start 1 spacing from the first layer (no force at t = 0); a
# region wall's distance is from the region's surface
FORCE_WALLS = {
    "wall/harmonic": "fix w all wall/harmonic xlo -0.5 20.0 0.0 1.0",
    "wall/lj93": "fix w all wall/lj93 xlo -0.5 0.2 1.0 0.858",
    "wall/region": "region wr block -0.5 100 -100 100 -1 1 side in units box\n"
                   "fix w all wall/region wr harmonic 20.0 0.0 1.0",
}


@pytest.mark.parametrize("name", list(FORCE_WALLS))
def test_force_walls_reverse_the_gas_and_keep_the_energy(name):
    lmp = env.lammps_instance()
    lmp.commands_string(GAS + FORCE_WALLS[name] + "\nfix_modify w energy yes\n"
                        "fix step all magi/leapfrog dtmax 0.02 tstop 30\nrun 0")
    e0, p0, _ = energy_momentum(lmp)
    lmp.command("run 100000")
    e1, p1, s = energy_momentum(lmp)
    lmp.close()
    assert p0 == -16.0 and p1 > 8.0, p1          # bounced: the momentum reversed
    assert s["x"][:, 0].min() > -0.5, s["x"][:, 0].min()    # nothing crossed the wall
    assert abs(e1 / e0 - 1.0) < 1e-3, (e0, e1)   # gas + wall energy kept (1e-4 measured)


def test_wall_region_on_a_moving_region_pushes_the_gas():
    # a harmonic region wall moving at +0.2 into the gas at rest: the gas
    # ends up ahead of it, moving with it
    lmp = env.lammps_instance()
    lmp.commands_string(GAS.replace("velocity all set -0.5 0.0 0.0 units box", "") + """
variable xw equal -0.5+0.2*time
region wr block -0.5 100 -100 100 -1 1 side in units box move v_xw NULL NULL
fix w all wall/region wr harmonic 20.0 0.0 1.0
fix step all magi/leapfrog dtmax 0.02 tstop 20
run 100000""")
    s = scenes.state(lmp)
    lmp.close()
    wall = -0.5 + 0.2 * 20.0 - 0.5    # the region's face moved by 4 (the v_xw offset starts at -0.5)
    assert s["x"][:, 0].min() > wall - 1.0, (s["x"][:, 0].min(), wall)
    assert (s["mass"] * s["v"][:, 0]).sum() > 0.2 * 0.5 * 32


# --------------------------------------------------------------- moving plane: the piston

GAMMA, RHO0, E0, W = 1.4, 1.0, 2.5, 1.0
P0 = (GAMMA - 1.0) * RHO0 * E0


def piston(cfl, tstop, order="mirror first"):
    """A piston (xlo plane moving at W) into 200 particles of ideal gas at
    rest (1-D, dx 1, h 2). Returns (state, work, force, energy change)."""
    n = 200
    x = np.zeros((n, 3))
    x[:, 0] = np.arange(n) + 0.5
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(dimension=2, boundary="fs f p"), x=x, mass=1.0, rho=RHO0, e=E0, h=2.0,
                box=((0.0, n), (-1.0, 1.0), (-0.5, 0.5)))
    mirror = f"fix w all magi/mirror xlo 0.0 vel {W}\n"
    step = f"fix step all magi/leapfrog cfl {cfl} tstop {tstop}\n"
    lmp.commands_string("pair_style magi dimension 1\npair_coeff 1 1 eos ideal-gas 1.4\n"
                        + (mirror + step if order == "mirror first" else step + mirror))
    e0 = energy_momentum(lmp, wall=False)[0]
    lmp.command("run 100000")
    e1, _, s = energy_momentum(lmp, wall=False)
    work, force = lmp.extract_fix("w", 0, 0), lmp.extract_fix("w", 0, 1, 0)
    assert lmp.get_thermo("time") == pytest.approx(tstop, rel=1e-12)
    lmp.close()
    return s, work, force, e1 - e0


def test_piston_drives_the_rankine_hugoniot_shock():
    s, work, force, de = piston(0.3, 40.0)
    # the shock of a piston at u_p = W into gas at rest: Us from the
    # Hugoniot of an ideal gas, rho1 = rho0 Us/(Us - u_p), p1 = p0 + rho0 Us u_p
    c0 = np.sqrt(GAMMA * P0 / RHO0)
    us = (GAMMA + 1.0) / 4.0 * W + np.sqrt(((GAMMA + 1.0) / 4.0 * W) ** 2 + c0 ** 2)
    rho1, p1 = RHO0 * us / (us - W), P0 + RHO0 * us * W
    x = s["x"][:, 0]
    assert x.min() > W * 40.0    # behind the piston, which moved to x = 40
    plateau = (x > W * 40.0 + 5.0) & (x < us * 40.0 - 8.0)
    assert plateau.sum() >= 10
    assert s["rho"][plateau].mean() == pytest.approx(rho1, rel=0.01)
    assert s["p"][plateau].mean() == pytest.approx(p1, rel=0.01)
    assert s["v"][plateau, 0].mean() == pytest.approx(W, rel=0.01)
    # the shock is where Us puts it: half-way up at Us t within 2 h
    half = x[np.argmin(np.abs(s["rho"] - 0.5 * (RHO0 + rho1)))]
    assert abs(half - us * 40.0) < 4.0, (half, us * 40.0)
    # the piston pushes with p1 (per unit area in 1-D), and does that work
    assert force == pytest.approx(p1, rel=0.01)
    assert work == pytest.approx(p1 * W * 40.0, rel=0.02)


def test_piston_energy_change_is_the_reported_work():
    # to time-integration error: the gap shrinks with the step; the gas at
    # rest hit by the moving wall in a fixed frame conserves energy to
    # the same order (-0.002 of 59 at cfl 0.15)
    coarse = piston(0.3, 20.0)
    fine = piston(0.15, 20.0)
    gap_coarse, gap_fine = abs(coarse[3] - coarse[1]), abs(fine[3] - fine[1])
    assert gap_fine < 3e-4 * fine[1], (fine[3], fine[1])
    assert gap_fine < 0.2 * gap_coarse
    # the order of the fixes does not matter (the planes follow the clock)
    other = piston(0.15, 20.0, order="leapfrog first")
    for name in ("x", "v", "rho", "e"):
        assert np.array_equal(other[0][name], fine[0][name]), name
    assert other[1] == fine[1]


def test_moving_plane_restart_continues(tmp_path):
    n = 60
    x = np.zeros((n, 3))
    x[:, 0] = np.arange(n) + 0.5
    body = ("pair_style magi dimension 1\npair_coeff 1 1 eos ideal-gas 1.4\n"
            f"fix w all magi/mirror xlo 0.0 vel {W}\n")
    step = "fix step all magi/leapfrog cfl 0.3\n"

    def start():
        lmp = env.lammps_instance()
        scenes.load(lmp, scenes.header(dimension=2, boundary="fs f p"), x=x, mass=1.0, rho=RHO0, e=E0, h=2.0,
                    box=((0.0, n), (-1.0, 1.0), (-0.5, 0.5)))
        lmp.commands_string(body + step)
        return lmp

    lmp = start()
    lmp.command("run 40")
    whole, t = scenes.state(lmp), lmp.get_thermo("time")
    lmp.close()
    lmp = start()
    lmp.commands_string(f"run 20\nwrite_restart {tmp_path / 'p.restart'}")
    lmp.close()
    lmp = env.lammps_instance()
    lmp.commands_string(f"read_restart {tmp_path / 'p.restart'}\n" + body.split("\n", 2)[2] + step + "run 20")
    cont = scenes.state(lmp)
    lmp.close()
    for name in ("x", "v", "rho", "e"):
        scale = np.abs(whole[name]).max()
        assert np.abs(whole[name] - cont[name]).max() <= 1e-10 * scale, name
    assert t > 5.0 and whole["x"][:, 0].min() > W * t    # the plate moved on, the gas ahead of it


# --------------------------------------------------------------- an inclined plate

THETA = np.radians(30.0)
ROT = np.array([[np.cos(THETA), -np.sin(THETA), 0.0], [np.sin(THETA), np.cos(THETA), 0.0], [0.0, 0.0, 1.0]])


def oblique_impact(rotate):
    """An elastic-plastic block (6 x 4, dx 1) at (0.4, -0.3) on a plate
    along x (rotate False), or the same scene rotated by 30 degrees onto
    the plate n = R e_y. A fixed step (dtmax below the CFL step), so both
    take the same steps."""
    x = scenes.cubic_lattice((6, 4, 1), 1.0, origin=(-3.0, 0.0, 0.0), dim=2)
    v = np.tile([0.4, -0.3, 0.0], (len(x), 1))
    rot = ROT if rotate else np.eye(3)
    x, v = x @ rot.T, v @ rot.T
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(dimension=2, boundary="s s p"), x=x, mass=1.0, rho=1.0, e=0.0, h=1.3, v=v,
                box=((-10.0, 10.0), (-10.0, 10.0), (-0.5, 0.5)))
    n = [float(c) for c in rot @ np.array([0.0, 1.0, 0.0])]
    lmp.commands_string(f"""
pair_style magi
pair_coeff 1 1 eos linear rho0 1.0 c0 1.0 strength elastic-plastic shear 0.5 yield 0.05
fix w all magi/mirror plane 0 0 0 {n[0]!r} {n[1]!r} 0
fix step all magi/leapfrog dtmax 0.05 tstop 6
run 100000""")
    s = scenes.state(lmp)
    lmp.close()
    s["x"], s["v"] = s["x"] @ rot, s["v"] @ rot      # back to the plate's frame
    return s


def test_inclined_plate_is_the_rotated_axis_plate():
    flat, tilted = oblique_impact(False), oblique_impact(True)
    assert flat["epsp"].max() > 0.0                  # it yielded: the stress took part
    assert flat["v"][:, 1].mean() > -0.2             # the plate stopped it
    for name in ("x", "v"):
        diff = np.abs(tilted[name] - flat[name]).max()
        assert diff < 1e-9 * np.abs(flat[name]).max(), (name, diff)
    for name in ("rho", "e", "epsp"):
        assert np.abs(tilted[name] - flat[name]).max() < 1e-9 * max(np.abs(flat[name]).max(), 1e-12), name
    # free slip: the momentum along the stationary plate is kept (24 atoms of mass 1 at 0.4)
    for s in (flat, tilted):
        assert (s["mass"] * s["v"][:, 0]).sum() == pytest.approx(24 * 0.4, rel=1e-12)


# --------------------------------------------------------------- refused input

REFUSED = [
    ("not orthogonal", "fix m all magi/mirror xlo 0.0 plane 0 0 0 1 1 0",
     r"fix magi/mirror: planes xlo and #2 \(n 0.707107 0.707107 0\) are not orthogonal"),
    ("zero normal", "fix m all magi/mirror plane 0 0 0 0 0 0", r"plane normal 0 0 0 has no direction"),
    ("z in 2d", "fix m all magi/mirror plane 0 0 0 1 0 1", r"plane normal 1 0 1 has a z component in a 2d run"),
    ("periodic", "fix m all magi/mirror plane 0 0 0 1 1 0", r"plane normal 1 1 0 along periodic y"),
    ("short plane", "fix m all magi/mirror plane 0 0 0 1 1", r"plane needs px py pz nx ny nz"),
    ("vel", "fix m all magi/mirror xlo 0.0 vel", r"vel needs the plane's normal speed w"),
    ("wrong side", "fix m all magi/mirror plane 1 1 0 1 2 0\nfix s all magi/leapfrog\nrun 0",
     r"fix magi/mirror: atom \d+ at \(.*\) lies .* on the wrong side of plane #1"),
    ("activity", "fix m all magi/mirror xlo 0.0 vel 0.1\nfix s all magi/leapfrog activity on\nrun 0",
     r"fix magi/mirror: a moving plane \(vel\) needs activity off in fix s"),
]


@pytest.mark.parametrize("command,message", [r[1:] for r in REFUSED], ids=[r[0] for r in REFUSED])
def test_refused(command, message):
    boundary = "f p p" if "periodic" in command or "periodic y" in message else "f f p"
    err = lammps_error(GAS.replace("boundary f p p", f"boundary {boundary}") + command)
    assert re.search(message, err), err
