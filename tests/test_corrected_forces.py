"""pair_style magi gradient corrected/forces: the corrected kernel gradient
M^-1 grad W in every pair term of the updated-Lagrangian solid (Bonet &
Lok 1999; src/physics/sph_pair.h CORR, src/pair_magi_gradient.cpp; issue
17 item 1).

In one force evaluation of a displaced, stressed, moving block sum f = 0
and sum f.v + sum m de = 0 to round-off and L is exact for a linear
velocity field at the free surfaces; the total energy of the vibrating
block of test_total_lagrangian.py (here updated-Lagrangian) is kept to the
time step's error (second order) and its momentum to round-off; 2 ranks
agree with 1; the options it is not built for stop with their names; the
reduced beam runs (its period: docs/validation.md).
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import lammps_error, serial_and_two_ranks
from magisph import cli, env, io
from magisph.analysis import beam
from test_total_lagrangian import BEAM_SHORT, BLOCK, VIBRATE, assert_one_evaluation_balance, energy_drift, owned


def block(lmp, nx=8, ny=6, visc="off", extra="", strength="strength elastic shear 0.5"):
    lmp.commands_string(ul_block(nx, ny, visc, extra, strength))


def ul_block(nx=8, ny=6, visc="off", extra="", strength="strength elastic shear 0.5"):
    return BLOCK.format(nx=nx, ny=ny, h=1.3, visc=visc, hg="", c0=1.0, strength=strength, skin=0.4).replace(
        "formulation total ", f"gradient corrected/forces {extra}")


def test_one_evaluation_conserves(lmp):
    """A randomly displaced, stressed, moving block with the viscosity on:
    sum f = 0 and sum f.v + sum m de = 0 to round-off (the exact L of a
    linear field: velocity_gradient_error below)."""
    block(lmp, visc="0.5 1.0 0.1")
    assert_one_evaluation_balance(lmp)


def velocity_gradient_error(gradient):
    inst = env.lammps_instance()
    try:
        inst.commands_string(ul_block().replace("corrected/forces", gradient) + """
variable vx atom 0.3*x-0.2*y
variable vy atom 0.5*x-0.4*y
velocity all set v_vx v_vy 0.0 units box
fix step all magi/leapfrog cfl 0.3 account no
run 0
""")
        L = owned(inst, "vgrad").reshape(-1, 9)
        B = np.array([0.3, -0.2, 0.0, 0.5, -0.4, 0.0, 0.0, 0.0, 0.0])
        return np.abs(L - B).max()
    finally:
        inst.close()


def test_velocity_gradient_exact_at_free_surfaces():
    assert velocity_gradient_error("corrected/forces") < 1e-12
    assert velocity_gradient_error("plain") > 0.1


def test_vibrating_block_energy_second_order_and_momentum():
    """Viscosity off, the free block of test_total_lagrangian.py in the
    updated-Lagrangian form: over 6 time units the energy error falls at
    least as dt^2 (cfl 0.3 -> 0.15: a quarter or less) and the momentum
    stays at round-off."""
    d1, p1, _ = energy_drift(0.3, setup=block)
    d2, p2, _ = energy_drift(0.15, setup=block)
    assert d1 < 2e-2, d1
    assert d1 / d2 > 3.5, (d1, d2)
    assert max(p1, p2) < 1e-15


def test_two_ranks_agree_with_one(tmp_path):
    """M^-1 of the ghosts by forward communication: serial and 2 ranks
    agree to round-off."""
    script = ul_block(nx=12, visc="0.5 1.0 0.1") + VIBRATE.format(cfl=0.3) + """
run 400
write_dump all custom final.dump x y vx vy modify format float %.17g sort id
"""
    def by_position(path):
        a = np.loadtxt(path, skiprows=9)
        return a[np.lexsort((np.round(a[:, 1], 6), np.round(a[:, 0], 6)))]

    one, two, _ = serial_and_two_ranks(script.replace("boundary s s p", "boundary s s p\nprocessors * 1 1"),
                                       tmp_path, "final.dump", by_position)
    out = {1: one, 2: two}
    assert np.abs(out[1][:, :2] - out[2][:, :2]).max() < 1e-12
    assert np.abs(out[1][:, 2:] - out[2][:, 2:]).max() < 1e-11 * np.abs(out[1][:, 2:]).max()
    assert np.abs(out[1][:, 2:]).max() > 1e-3    # it moved


@pytest.mark.parametrize("words,expect", [
    ("density summation", "gradient corrected/forces with density summation"),
    ("viscosity riemann", "gradient corrected/forces with viscosity riemann"),
    ("artificial/stress 0.3 4", "gradient corrected/forces with artificial/stress"),
    ("formulation total", "formulation total with gradient corrected"),
])
def test_refused_combinations(words, expect):
    script = ul_block(extra=words).replace("viscosity off gradient corrected/forces viscosity", "viscosity")
    assert expect in lammps_error(script.replace("viscosity riemann", "viscosity riemann gradient corrected/forces")
                                  + "fix step all magi/leapfrog cfl 0.3 account no\nrun 0\n")


def test_refused_setups():
    base = ul_block()
    assert "gradient corrected/forces with no type with strength" in lammps_error(
        ul_block(strength="") + "fix step all magi/leapfrog cfl 0.3 account no\nrun 0\n")
    assert "gradient corrected/forces with fix magi/leapfrog activity on" in lammps_error(
        base + "fix step all magi/leapfrog cfl 0.3 activity on account no\nrun 0\n")
    assert "gradient corrected/forces with fix magi/mirror is not supported" in lammps_error(
        base + "fix m all magi/mirror plane -0.5 0.0 0.0 1.0 0.0 0.0\n"
        "fix step all magi/leapfrog cfl 0.3 account no\nrun 0\n")
    assert "unknown gradient sideways; use plain, corrected or corrected/forces" in lammps_error(
        base.replace("corrected/forces", "sideways"))


def test_reduced_beam_runs(tmp_path):
    """The reduced beam (N = 5, 1.2 periods) in the updated-Lagrangian form
    with the corrected forces: it runs to the end without pairing
    (measured closest pair 0.95 dx), energy kept (measured 1e-6), and its
    period, like the TL form's without hourglass control, stays about 30 %
    long (docs/validation.md: the missing stiffness is not the surface
    gradient)."""
    out = tmp_path / "cf"
    over = dict(BEAM_SHORT, formulation="updated", gradient="corrected/forces", root="held")
    cli.run("beam", out, 1, over, quiet=True)
    v = cli.default_vars(env.examples_dir() / "beam" / "in.beam")
    v.update(over)
    met = beam.metrics(io.read_thermo(out / "log.beam.lammps"), [], v)
    assert met["closest_pair_min"] > 0.7
    assert met["energy_error_max"] < 1e-4
    assert 0.2 < met["period_error"] < 0.45
