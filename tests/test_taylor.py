"""Taylor cylinder impact, reduced: the report's ARMCO iron rod at 221 m/s
on a rigid anvil, at half the report's resolution (dx = 0.76 mm, 660
particles in the quarter rod, about 6 s), through the magisph command line.

Tolerances come from the resolution series in docs/validation.md: L/L0
varies by well under 1 % between dx = 0.76, 0.38 and 0.25 mm, so it is held
to 2 % of the experiment's 0.78. The foot diameter of an elastic-perfectly
plastic rod falls short of the experiment's 1.80 (the report's MAGI: 1.55,
the same model); it is held to 5 % of the report's value."""

from __future__ import annotations

import json

import pytest

from magisph import cli
from magisph.analysis import taylor


def test_shape_definition():
    """L and D of a lattice rod standing on z = 0 are its geometric size."""
    import numpy as np

    dx = 0.5
    g = (np.arange(8) + 0.5) * dx - 2.0
    x, y, z = np.meshgrid(g, g, (np.arange(20) + 0.5) * dx, indexing="ij")
    pts = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    pts = pts[np.hypot(pts[:, 0], pts[:, 1]) < 2.0]
    L, D = taylor.shape(pts, dx)
    assert L == pytest.approx(10.0)
    assert D == pytest.approx(2 * (np.hypot(1.75, 0.75) + 0.25))


def test_taylor_reduced(tmp_path):
    info = cli.run("taylor", tmp_path, 1, {"dx": "0.76e-3"}, quiet=True, magi_only=True)
    assert info["natoms"] == 660
    m = cli.analyze("taylor", tmp_path)
    assert m["L_over_L0"] == pytest.approx(taylor.EXPERIMENT["L_over_L0"], rel=0.02), m
    assert m["D_over_D0"] == pytest.approx(taylor.REPORT["D_over_D0"], rel=0.05), m
    # the rod has come to rest and total energy is conserved (no loss at a
    # mirror anvil) to time-integration error
    assert m["ke_final_over_ke0"] < 0.01, m
    assert abs(m["energy_drift"]) < 5e-3, m
    assert m["epsp_max"] > 0.5, m          # the foot flows plastically
    assert (tmp_path / "taylor.png").stat().st_size > 10_000
    assert json.loads((tmp_path / "taylor.json").read_text())["L_over_L0"] == m["L_over_L0"]


def test_taylor_johnson_cook_reduced(tmp_path):
    """The rod with Johnson-Cook for ARMCO iron (in.taylor -var jc 1, the
    physics notes' constants) at dx = 0.76 mm: it comes to rest, total
    energy to time-integration error, the foot flows plastically, and the
    final length is within 5 % of the experiment's 0.78 (measured 0.750,
    -3.9 %; the constant yield 0.6 GPa gives 0.785: docs/validation.md)."""
    cli.run("taylor", tmp_path, 1, {"dx": "0.76e-3", "jc": "1"}, quiet=True, magi_only=True)
    m = cli.analyze("taylor", tmp_path)
    assert m["ke_final_over_ke0"] < 0.01, m
    assert abs(m["energy_drift"]) < 5e-3, m
    assert m["epsp_max"] > 0.5, m
    assert m["L_over_L0"] == pytest.approx(taylor.EXPERIMENT["L_over_L0"], rel=0.05), m
    log = (tmp_path / "log.taylor.lammps").read_text()
    assert "johnson/cook" in log, "the account names the strength model"
