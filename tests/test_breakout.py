"""Free-surface breakout of a shock (issue 18; docs/validation.md, "Free-surface
breakout of a strong shock"): a 1-D aluminium flyer on an aluminium target
(up = v0/2 exactly), the target's last layers against the exact release of
the solver's Mie-Gruneisen EOS with Gamma0 0 (analysis.shock.release_velocity).
Each run is one second or less (examples/validation/breakout.py)."""

from __future__ import annotations

import importlib.util

import pytest

from magisph import env
from magisph.analysis import shock
from magisph.materials import ALUMINIUM_HVI as AL

_spec = importlib.util.spec_from_file_location(
    "breakout", env.REPO_ROOT / "examples" / "validation" / "breakout.py")
breakout = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(breakout)


def test_release_reference():
    """The exact release of a weak shock is the acoustic 2 up; a strong one
    (up 4 km/s) releases below it (the Hugoniot's curvature)."""
    assert shock.release_velocity(0.2, AL, 0.0) == pytest.approx(0.4, rel=5e-4)
    assert shock.release_velocity(4.0, AL, 0.0) / 8.0 == pytest.approx(0.9698, abs=2e-3)


def test_weak_shock_free_surface_velocity(tmp_path):
    """0.4 km/s, the report's viscosity: after breakout the free-surface
    layer moves at 2 up = the exact release (measured -0.1 %); 1 % is the
    window mean's spread over h 1.5-2 dx and dx/2."""
    r = breakout.run(0.4, dx=0.01, hfac=1.5, workdir=tmp_path)
    assert r["late_mean"][0] == pytest.approx(r["u_release"], rel=0.01)
    assert r["momentum_drift"] == pytest.approx(0.0, abs=1e-12)


def test_strong_shock_report_viscosity_overshoots(tmp_path):
    """8 km/s, the report's viscosity (alpha 0.5 beta 1, off in expansion):
    the last layer's peak overshoots the exact release by more than 10 %
    (measured +13.4 %; the HVI column's +18 %), a transient: the window
    mean after it is the release within 1.5 % (measured -0.3 %). The
    incident shock carries a front spike above up (+18 % of up measured)."""
    r = breakout.run(8.0, dx=0.01, hfac=1.5, workdir=tmp_path)
    assert r["peak_error"] > 0.10
    assert r["late_mean"][0] == pytest.approx(r["u_release"], rel=0.015)
    assert r["shock"]["spike"] > 0.10
    assert abs(r["shock"]["plateau"]) < 0.01


def test_strong_shock_first_order_riemann(tmp_path):
    """8 km/s with `viscosity riemann limiter off` (the first-order contact
    dissipates in expansion as in compression): the second layer peaks at
    the exact release (measured -0.2 %, and -0.1 % at h 2 dx and dx/2;
    1.5 % allowed), the free-surface layer within 6 % (measured +3.8 %,
    +5.0 % at h 2 dx: the surface particle's own residual, docs), the window
    mean within 1.5 %; momentum to round-off, energy to the step's 1e-3."""
    r = breakout.run(8.0, dx=0.01, hfac=1.5, pair="viscosity riemann limiter off", workdir=tmp_path)
    u = r["u_release"]
    assert r["peak"][1] == pytest.approx(u, rel=0.015)
    assert 0.0 < r["peak_error"] < 0.06
    assert r["late_mean"][0] == pytest.approx(u, rel=0.015)
    assert r["momentum_drift"] == pytest.approx(0.0, abs=1e-12)
    assert abs(r["energy_drift"]) < 1e-3
