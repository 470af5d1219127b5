"""Rarefaction into vacuum: the exact solution module, and a reduced 1-D
run through the magisph command line (run, dump and log reading, metrics,
figure).

The vacuum front is a target of the variable smoothing length (issue 15):
with fixed h the outermost particles detach and the front lags (about 1.7
against the escape speed 5.9, docs/stability.md). The run here asserts
what fixed h gets right: the head of the fan, the wall impulse, the
conservation of mass and energy.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from magisph import cli, io
from magisph.analysis import vacuum


def test_exact_solution():
    c0 = np.sqrt(1.4)
    assert vacuum.front_speed(1.0, 1.0, 1.4) == pytest.approx(2 * c0 / 0.4)
    t = 0.5
    x = np.array([-1.0, -c0 * t, 0.0, 2 * c0 * t / 0.4 - 1e-9, 3.0])
    ex = vacuum.exact(x, t)
    assert ex["rho"][:2] == pytest.approx([1.0, 1.0])
    assert ex["u"][:2] == pytest.approx([0.0, 0.0])
    # at x = 0: u = 2 c0/(gamma + 1), c = c0 (1 - (gamma - 1)/(gamma + 1))
    assert ex["u"][2] == pytest.approx(2 * c0 / 2.4)
    assert ex["rho"][2] == pytest.approx((2 / 2.4) ** 5)
    assert ex["rho"][3] == pytest.approx(0.0, abs=1e-12)
    assert ex["rho"][4] == 0.0 and ex["u"][4] == 0.0
    # the fan holds the mass and the momentum that the gas column had lost:
    # mass conserved, momentum = p0 t (the wall's push, the head not there yet)
    trapz = getattr(np, "trapezoid", None) or np.trapz
    xx = np.linspace(-1.0, 4.0, 400001)
    ex = vacuum.exact(xx, t)
    assert trapz(ex["rho"], xx) == pytest.approx(1.0, rel=1e-6)
    assert trapz(ex["rho"] * ex["u"], xx) == pytest.approx(t, rel=1e-6)


def test_outermost_particle_holds_its_mass():
    """outer_particle: the exact gas beyond it holds half the particle's
    mass; it approaches the front as the mass goes to 0."""
    t, m = 0.6, 0.0025
    x0 = vacuum.outer_particle(m, t)
    xf = vacuum.front_speed(1.0, 1.0, 1.4) * t
    xx = np.linspace(x0, xf, 200001)
    trapz = getattr(np, "trapezoid", None) or np.trapz
    assert trapz(vacuum.exact(xx, t)["rho"], xx) == pytest.approx(m / 2, rel=1e-6)
    assert x0 < vacuum.outer_particle(m / 8, t) < vacuum.outer_particle(m / 64, t) < xf


def test_detached_particles():
    x = np.array([0.0, 1.0, 2.0, 10.0, 3.0])
    h = np.full(5, 0.6)
    assert list(vacuum.detached(x, h)) == [False, False, False, True, False]
    assert vacuum.detached(x, np.full(5, 0.4)).all()


def test_metrics_of_the_exact_profile():
    t = 0.4
    front = vacuum.front_speed(1.0, 1.0, 1.4) * t
    x = np.linspace(-1.0, front * (1 - 1e-6), 20001)
    ex = vacuum.exact(x, t)
    hist = {"Time": np.linspace(0, t, 11), "front": np.linspace(0, front, 11)}
    m = vacuum.metrics(x, ex["rho"], ex["u"], np.full(x.size, 1e-3), t, history=hist)
    assert m["front_error"] == pytest.approx(0.0, abs=1e-5)
    assert m["front_speed_error"] == pytest.approx(0.0, abs=1e-12)
    assert m["L1_density"] < 1e-12 and m["L1_velocity"] < 1e-12
    assert abs(m["head_error_in_h"]) < 1.0
    assert m["detached"] == 0


def test_vacuum_run(tmp_path):
    """200 particles to t = 0.3: the head of the fan within 3 h of -c0 t,
    the wall's impulse p0 t in the momentum, mass and energy kept; the
    figure and metrics written."""
    out = tmp_path / "vacuum"
    info = cli.run("vacuum", out, 1, {"dx": "0.005", "T": "0.3"}, quiet=True)
    m = cli.analyze("vacuum", out)
    assert info["natoms"] == 200
    assert abs(m["head_error_in_h"]) < 3.0, m
    assert (out / "vacuum.png").is_file()
    assert json.loads((out / "vacuum.json").read_text())["natoms"] == 200
    th = io.read_thermo(out / "log.vacuum.lammps")
    assert th["Time"][-1] == pytest.approx(0.3, rel=1e-9)
    assert th["px"] == pytest.approx(th["Time"], rel=1e-3, abs=1e-6)
    assert np.max(np.abs(th["etot"] / th["etot"][0] - 1)) < 1e-4
    # no particle outruns the escape speed (with fixed h the front lags far
    # behind it: the target of the variable smoothing length)
    assert 0.0 < m["front_speed"] < 1.05 * m["escape_speed"], m


def test_vacuum_variable_h_summation_follows_the_outermost_mass(tmp_path):
    """Variable h with summation density, 400 particles to t = 0.6 (0.5 s):
    no particle detaches, the outermost particle follows the exact
    trajectory of its mass (measured +0.7 % in position, +2.0 % in speed
    over the second half; 2.070 and 3.75 exact) and the fan's density
    error is 0.0007 (fixed h: 0.072). Bounds: 1.5 % and 4 %, 0.001."""
    out = tmp_path / "vacuum"
    cli.run("vacuum", out, 1, {"smoothing": "density bound clamp density summation", "hbounds": "hmax 0.2"},
            quiet=True)
    m = cli.analyze("vacuum", out)
    assert m["natoms"] == 400 and m["detached"] == 0, m
    assert abs(m["outer_error"]) < 0.015, m
    assert abs(m["front_speed"] / m["outer_speed"] - 1.0) < 0.04, m
    assert m["L1_density"] < 0.001, m
    th = io.read_thermo(out / "log.vacuum.lammps")
    assert th["px"] == pytest.approx(th["Time"], rel=1e-3, abs=1e-6)
    assert np.max(np.abs(th["etot"] / th["etot"][0] - 1)) < 1e-4
