"""Shock tubes with pair_style magi against the exact Riemann solution
(python/magisph/analysis/shocktube.py): LAMMPS's own shock tube at its own
resolution, and a reduced Sod problem. Only the MAGI scripts run here: the
stock sph/rhosum + sph/idealgas runs of the same cases test LAMMPS's code,
not ours, and would double the time (their numbers are in
docs/validation.md). Bounds are the measured values times 1.3, to catch a
regression, not to flatter: the runs are deterministic, so the margin is
for changes in the solver that move the answer, not for noise."""

from __future__ import annotations

import json

import pytest

from magisph import cli


def run_magi(case: str, outdir, overrides: dict) -> dict:
    """Run the MAGI script of a shock-tube case alone and analyse it."""
    cli.run(case, outdir, 1, overrides, quiet=True, magi_only=True)
    m = cli.analyze(case, outdir)
    assert list(m["styles"]) == ["magi"]
    assert (outdir / f"{case}.png").stat().st_size > 10_000
    assert json.loads((outdir / f"{case}.json").read_text())["styles"]["magi"]["L1_rho"] == m["magi_L1_rho"]
    return m["styles"]["magi"]


def test_lammps_shocktube_summation_against_exact(tmp_path):
    """LAMMPS's shock3d particles (16,064, t = 20) with pair magi, summation
    density, against LAMMPS's exact_solution.dat placed at the particles'
    diaphragm x0 = 0.5. Measured L1 0.0106, 0.0199, 0.0127 (rho, u, p; the
    stock styles: 0.0118, 0.0206, 0.0132)."""
    s = run_magi("shocktube", tmp_path, {"density": "summation"})
    assert s["natoms"] == 16064
    assert s["window_clear_of_ends"]
    assert s["L1_rho"] < 0.0138
    assert s["L1_u"] < 0.0259
    assert s["L1_p"] < 0.0165


@pytest.fixture(scope="module")
def sod_runs(tmp_path_factory):
    """The reduced Sod runs: the default column (2 x 2 left particles a
    layer, h = 3 dx) at dx = 0.01 and 0.005 (320 and 640 particles, about
    2 s and 8 s on one core)."""
    out = {}
    for dx in ("0.01", "0.005"):
        d = tmp_path_factory.mktemp(f"sod_{dx}")
        out[dx] = run_magi("sod", d, {"dx": dx})
    return out


def test_sod_l1_errors(sod_runs):
    """Measured at dx = 0.005: L1 0.0090, 0.0213, 0.0094 (rho, u, p)."""
    s = sod_runs["0.005"]
    assert s["natoms"] == 640 and s["window_clear_of_ends"]
    assert s["L1_rho"] < 0.0117
    assert s["L1_u"] < 0.0277
    assert s["L1_p"] < 0.0122


def test_sod_converges(sod_runs):
    """Halving dx halves the density error (measured 0.0180 -> 0.0090, first
    order as expected across jumps); with h = 2 local spacings instead
    (hfac 2, hratio 2) it fell only 10 % and then stalled (the stretched
    left star gas under-resolved): the bound 0.7 tells the two apart."""
    assert sod_runs["0.005"]["L1_rho"] < 0.7 * sod_runs["0.01"]["L1_rho"]
    assert sod_runs["0.005"]["L1_p"] < 0.7 * sod_runs["0.01"]["L1_p"]


def test_sod_star_plateaus(sod_runs):
    """The star region (one h inside the rarefaction's tail, the contact and
    the shock) against the exact p* = 0.30313, u* = 0.92745, rho*_L =
    0.42632, rho*_R = 0.26557. Measured at dx = 0.005: u +0.5 %, p -1.2 %,
    rho_L -1.8 %, rho_R -1.0 %; they halve again at dx = 0.0025. Bound: 3 %."""
    s = sod_runs["0.005"]
    for name in ("u", "p", "rho_left", "rho_right"):
        assert s[f"star_{name}_n"] >= 10, name
        assert abs(s[f"star_{name}_error"]) < 0.03, (name, s[f"star_{name}"])


@pytest.mark.parametrize("density,hfac,bounds", [
    # measured L1 0.0034, 0.0110, 0.0034; plateaus p -0.46 %, u +0.18 %,
    # rho_L -0.58 %, rho_R -0.65 % (they halve at dx/2 and dx/4)
    ("summation", "2.0", (0.0044, 0.0143, 0.0044)),
    # measured L1 0.0071, 0.0124, 0.0084; plateaus +0.14, -0.39, +0.53,
    # -0.32 % (they do not converge: rho_L +1.0 / +1.2 % at dx/2 and dx/4)
    ("continuity/volume", "1.5", (0.0093, 0.0161, 0.0110)),
])
def test_sod_1d_variable_h(tmp_path, density, hfac, bounds):
    """Sod in 1-D SPH (examples/shocktube/in.sod1d_magi: periodic, equal
    masses, spacing dx | 8 dx) with smoothing density at dx = 0.00125 (660
    particles, 0.1 s): summation density at h = 2 local spacings (the
    script's default) and eq. (19) at 1.5. Bounds: 1.3 x the measured L1,
    1 % on the plateaus (docs/validation.md)."""
    s = run_magi("sod1d", tmp_path, {"dx": "0.00125", "density": density, "hfac": hfac})
    assert s["natoms"] == 660 and s["window_clear_of_ends"]
    assert s["L1_rho"] < bounds[0]
    assert s["L1_u"] < bounds[1]
    assert s["L1_p"] < bounds[2]
    for name in ("u", "p", "rho_left", "rho_right"):
        assert s[f"star_{name}_n"] >= 10, name
        assert abs(s[f"star_{name}_error"]) < 0.01, (name, s[f"star_{name}"])
