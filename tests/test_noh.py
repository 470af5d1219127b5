"""Noh implosion: the exact solution module, and a reduced 2-D run through
the magisph command line (run, dump reading, metrics, figure)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from magisph import cli
from magisph.analysis import noh


def test_exact_solution_values():
    assert noh.shock_radius(48.0) == pytest.approx(16.0)
    assert [noh.post_shock_density(d) for d in (1, 2, 3)] == pytest.approx([4.0, 16.0, 64.0])
    r = np.array([5.0, 15.9, 16.1, 32.0])
    assert noh.density(r, 48.0, 2) == pytest.approx([16.0, 16.0, 1 + 48 / 16.1, 2.5])
    assert noh.density(r, 48.0, 3) == pytest.approx([64.0, 64.0, (1 + 48 / 16.1) ** 2, 6.25])
    assert noh.density(r, 48.0, 1) == pytest.approx([4.0, 4.0, 1.0, 1.0])
    assert noh.energy(r, 48.0) == pytest.approx([0.5, 0.5, 0.0, 0.0])


def test_metrics_of_the_exact_profile():
    r = np.linspace(0.05, 30.0, 4000)
    m = noh.metrics(r, noh.density(r, 48.0, 2), noh.energy(r, 48.0), 48.0, 2, 1.0)
    assert m["plateau_error"] == pytest.approx(0.0, abs=1e-12)
    assert abs(m["shock_error_in_h"]) < 0.01
    assert m["e_post"] == pytest.approx(0.5)
    assert m["trough_depth"] == pytest.approx(0.0, abs=1e-12)
    assert m["L1_density"] < 1e-3


def test_noh2d_plateau(tmp_path):
    """The report's 2-D case to t = 60 at twice its resolution (dx = h =
    0.5; the disk cut to R = 90, whose free surface ends 10 = 20 h outside
    the shock, the same plateau as R = 113; 25,445 particles, 2 ranks): the plateau within 5 %
    of 16, the issue's target (R 113 gives 15.64, -2.2 %; at the report's
    h = 1 it is -3.4 %, docs/validation.md), the shock within two smoothing
    lengths of t/3, the post-shock energy within 2 % of 1/2."""
    info = cli.run("noh2d", tmp_path, 2, {"R": "90", "T": "60", "dx": "0.5"}, quiet=True)
    assert info["natoms"] == 25445
    m = cli.analyze("noh2d", tmp_path)
    assert m["plateau_mean"] == pytest.approx(16.0, rel=0.05), m
    assert abs(m["shock_error_in_h"]) <= 2.0, m
    assert m["e_post"] == pytest.approx(0.5, rel=0.02), m
    assert (tmp_path / "noh2d.png").stat().st_size > 10_000
    saved = json.loads((tmp_path / "noh2d.json").read_text())
    assert saved["plateau_mean"] == m["plateau_mean"]
