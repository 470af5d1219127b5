"""LAMMPS's own 3-D shock tube with pair_style magi (summation density)
against the exact solution LAMMPS ships: L1 errors of density, velocity and
pressure. Measured 0.0109, 0.0233, 0.0138 (the stock sph/rhosum +
sph/idealgas: 0.0113, 0.0220, 0.0131; docs/validation.md); the bounds are
those plus about a third, to catch a regression, not to flatter."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

from magisph import env

sys.path.insert(0, str(env.REPO_ROOT / "examples" / "shocktube"))
import compare  # noqa: E402

import numpy as np  # noqa: E402


def test_shocktube_summation_against_exact(tmp_path):
    here = env.REPO_ROOT / "examples" / "shocktube"
    for f in ("in.shocktube_magi", "exact_solution.dat"):
        shutil.copy(here / f, tmp_path / f)
    compare.run("in.shocktube_magi", tmp_path, ["-var", "density", "summation"])
    exact = np.loadtxt(tmp_path / "exact_solution.dat")
    x, *vals = compare.load(tmp_path / "dump.shocktube_magi.final", False)
    l1_rho, l1_v, l1_p = compare.l1(x, vals, exact)
    assert l1_rho < 0.015
    assert l1_v < 0.031
    assert l1_p < 0.018
    assert len(x) == 16064
