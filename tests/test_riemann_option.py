"""pair_style magi viscosity riemann (the pairwise Riemann solver in place
of the artificial viscosity; physics/riemann.h) in runs: momentum to
round-off and energy to the time integration's error, 2 ranks give the
serial result, a restart continues the run, bad input is refused naming
it; the same with strength (the solid's contact), and the elastic
precursor's speed; and the physics: Sod's tube at dx 0.01 with a smaller L1(rho) than the
artificial viscosity at the same particles and h, the 1-D planar Noh
plateau within 1 %, and the Mach-500 tube of the stability suite runs
through. (Not tests/test_riemann.py: that is the exact solver of the
analysis.) The pair formulas: tests/cpp/test_riemann_pair.cpp."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import scenes
import test_restart_examples as restart_examples
from conftest import lammps_error, max_column_error, run_lmp, serial_and_two_ranks
from magisph import env, io, stability
from magisph.analysis import noh, shocktube

SOD = env.REPO_ROOT / "examples" / "shocktube" / "in.sod_magi"
NOH1D = env.REPO_ROOT / "examples" / "noh" / "in.noh1d"

# periodic 2-D colliding streams (a shock pair in x) with a shear in y
STREAMS = scenes.header(dimension=2, boundary="p p p") + """lattice sq 1.0 origin 0.5 0.5 0.0
region box block 0 16 0 16 -0.5 0.5 units box
create_box 1 box
create_atoms 1 box
reset_atoms id sort yes
magi/set group all mass 1.0 rho 1.0 e 1.0 h 1.3
variable vc atom 0.8*(1-2*(x>8))
variable vs atom 0.2*sin(2*PI*y/16)
velocity all set v_vc v_vs 0.0 units box
pair_style magi {pair}
pair_coeff 1 1 eos ideal/gas 1.4
fix step all magi/leapfrog cfl {cfl}
compute g all magi/global
"""

RIEMANN = "density summation viscosity riemann limiter vanleer shock 1.2"


def by_id(lmp):
    n = lmp.extract_global("nlocal")
    ids = np.array(lmp.numpy.extract_atom("id")[:n])
    order = np.argsort(ids)
    return {"x": np.array(lmp.numpy.extract_atom("x")[:n])[order],
            "v": np.array(lmp.numpy.extract_atom("v")[:n])[order]}


# ------------------------------------------------------------ conservation

@pytest.mark.parametrize("pair", [RIEMANN, "viscosity riemann limiter minmod conduction price",
                                  "density continuity/volume viscosity riemann limiter vanleer shock 1.2"])
def test_conservation(pair):
    """Momentum to round-off; energy to the time integration's error
    (second order: half the step, about a quarter of the error)."""
    errs = []
    for cfl in (0.2, 0.1):
        lmp = env.lammps_instance()
        lmp.commands_string(STREAMS.format(pair=pair, cfl=cfl))
        lmp.command("run 0 post no")
        e0 = lmp.extract_compute("g", 0, 1)[2]
        ke0 = lmp.extract_compute("g", 0, 1)[0]
        p0 = by_id(lmp)["v"].sum(axis=0)
        lmp.command("magi/run 3.0")
        s = by_id(lmp)
        assert np.all(np.abs(s["v"].sum(axis=0) - p0) < 1e-11)
        # the collision turned kinetic energy into heat (the solver dissipates)
        assert lmp.extract_compute("g", 0, 1)[0] < 0.9 * ke0
        errs.append(abs(lmp.extract_compute("g", 0, 1)[2] - e0) / e0)
        lmp.close()
    assert errs[0] < 1e-3, errs
    assert errs[1] < errs[0] / 3.0, errs


# ------------------------------------------------------------ MPI, restart

def test_two_ranks_match_serial(tmp_path):
    """The gradients of the ghosts come from their owners (reverse, then
    forward communication): 2 ranks give the serial run to round-off."""
    script = STREAMS.format(pair=RIEMANN, cfl=0.3) + """compute q all property/atom rho e
run 60
write_dump all custom dump.final id x y vx vy c_q[*] modify sort id format float %.17g
"""
    a, b, _ = serial_and_two_ranks(script, tmp_path)
    err = max_column_error(a, b)
    assert err < 1e-10, err


def test_restart_continues_a_riemann_run(tmp_path, monkeypatch):
    """Sod (dx 0.01, viscosity riemann limiter minmod shock 1.3) written to
    a restart file at step 30 and continued: the continuation reads the
    solver's settings from the file and ends as the uninterrupted run."""
    monkeypatch.setitem(restart_examples.CASES, "sod-riemann",
                        {"example": "shocktube/in.sod_magi",
                         "vars": {"dx": "0.01", "T": "0.15", "hfac": "2.0", "riemann": "on",
                                  "limiter": "minmod", "shock": "1.3"},
                         "restart": 30})
    err = restart_examples.run_case("sod-riemann", tmp_path)
    bad = {k: v for k, v in err.items() if not v <= restart_examples.TOL}
    assert not bad, bad


def test_run_n_plus_restart_noh_with_mirror(tmp_path):
    """1-D Noh (a mirror plane: the gradients see the images) run 60 = run
    30, write_restart, read_restart, run 30."""
    base = NOH1D.read_text().split("compute g all")[0]
    head = f"variable riemann index on\nvariable T index 60\n"
    whole = env.lammps_instance()
    whole.commands_string(head + base + "run 60")
    ref = by_id(whole)
    whole.close()
    split = env.lammps_instance()
    split.commands_string(head + base + f"run 30\nwrite_restart {tmp_path / 'mid.restart'}")
    split.close()
    again = env.lammps_instance()
    again.command(f"read_restart {tmp_path / 'mid.restart'}")
    again.commands_string("fix walls all magi/mirror xlo EDGE\nfix step all magi/leapfrog cfl 0.3\nrun 30")
    got = by_id(again)
    again.close()
    for k in ("x", "v"):
        assert np.allclose(got[k], ref[k], rtol=1e-12, atol=1e-14), k


# ------------------------------------------------------------ solids

# periodic 2-D colliding elastic-plastic streams (plastic shock pair in x)
# with a shear in y: the solid's contact (normal stress, shear traction)
SOLID_STREAMS = scenes.header(dimension=2, boundary="p p p") + """lattice sq 1.0 origin 0.5 0.5 0.0
region box block 0 16 0 16 -0.5 0.5 units box
create_box 1 box
create_atoms 1 box
reset_atoms id sort yes
magi/set group all mass 1.0 rho 1.0 e 0.0 h 1.3
variable vc atom 0.15*(1-2*(x>8))
variable vs atom 0.1*sin(2*PI*y/16)
velocity all set v_vc v_vs 0.0 units box
pair_style magi {pair}
pair_coeff 1 1 eos linear rho0 1.0 c0 1.0 strength elastic/plastic shear 0.5 yield 0.02
fix step all magi/leapfrog cfl {cfl}
compute g all magi/global
"""

SOLID_RIEMANN = "density continuity viscosity riemann limiter vanleer shock 1.0"
# eq. 19's density rate with the contact (its energy form, physics/riemann.h)
SOLID_RIEMANN_VOLUME = "density continuity/volume viscosity riemann limiter vanleer shock 1.0"


@pytest.mark.parametrize("pair", [SOLID_RIEMANN, "density summation viscosity riemann limiter minmod wallheat 0.5 1.0",
                                  SOLID_RIEMANN_VOLUME])
def test_conservation_with_strength(pair):
    """With strength: momentum to round-off, energy to the time
    integration's error (second order), and the collision's plastic work
    and the shear's damping turn kinetic energy into heat."""
    errs = []
    for cfl in (0.2, 0.1):
        lmp = env.lammps_instance()
        lmp.commands_string(SOLID_STREAMS.format(pair=pair, cfl=cfl))
        lmp.command("run 0 post no")
        g0 = lmp.extract_compute("g", 0, 1)
        e0, ke0 = g0[2], g0[0]
        p0 = by_id(lmp)["v"].sum(axis=0)
        lmp.command("magi/run 20.0")
        s = by_id(lmp)
        assert np.all(np.abs(s["v"].sum(axis=0) - p0) < 1e-12)
        g = lmp.extract_compute("g", 0, 1)
        assert g[0] < 0.8 * ke0
        errs.append(abs(g[2] - e0) / e0)
        lmp.close()
    assert errs[0] < 2e-3, errs
    assert errs[1] < errs[0] / 3.0, errs


@pytest.mark.parametrize("pair", [SOLID_RIEMANN, SOLID_RIEMANN_VOLUME])
def test_two_ranks_match_serial_with_strength(tmp_path, pair):
    """The spins travel with the gradients: 2 ranks give the serial run
    (eq. 24 and eq. 19's density rate)."""
    script = SOLID_STREAMS.format(pair=pair, cfl=0.3) + """compute q all property/atom rho e
run 60
write_dump all custom dump.final id x y vx vy c_q[*] modify sort id format float %.17g
"""
    a, b, _ = serial_and_two_ranks(script, tmp_path)
    err = max_column_error(a, b)
    assert err < 1e-10, err


# an elastic-plastic block (8 x 12) onto a mirror plane at y = 0, with a
# sideways speed (the contact's shear, the images' spins)
BLOCK = scenes.header(dimension=2, boundary="f f p") + """lattice sq 1.0 origin 0.5 0.5 0.0
region box block -2 12 0 16 -0.5 0.5 units box
create_box 1 box
region blk block 0 8 0 12 -0.5 0.5 units box
create_atoms 1 region blk
magi/set group all mass 1.0 rho 1.0 e 0.0 h 1.3
variable vx atom 0.05*y/12
velocity all set v_vx -0.2 0.0 units box
pair_style magi density continuity viscosity riemann limiter minmod
pair_coeff 1 1 eos linear rho0 1.0 c0 1.0 strength elastic/plastic shear 0.5 yield 0.02
"""
BLOCK_FIXES = "fix walls all magi/mirror ylo 0.0\nfix step all magi/leapfrog cfl 0.3\n"


def test_restart_continues_with_strength_and_mirror(tmp_path):
    """A solid onto a mirror plane: run 60 = run 30, write_restart,
    read_restart, run 30 (S, the plastic strain and the settings from the
    file)."""
    whole = env.lammps_instance()
    whole.commands_string(BLOCK + BLOCK_FIXES + "run 60")
    ref = by_id(whole)
    # the wall has stopped the block's foot and the plastic wave runs up
    assert np.abs(ref["v"][:, 1] + 0.2).max() > 0.1
    whole.close()
    split = env.lammps_instance()
    split.commands_string(BLOCK + BLOCK_FIXES + f"run 30\nwrite_restart {tmp_path / 'mid.restart'}")
    split.close()
    again = env.lammps_instance()
    again.command(f"read_restart {tmp_path / 'mid.restart'}")
    again.commands_string(BLOCK_FIXES + "run 30")
    got = by_id(again)
    again.close()
    for k in ("x", "v"):
        assert np.allclose(got[k], ref[k], rtol=1e-12, atol=1e-14), k


def precursor_speed(n: int, u0=0.05, Y=0.01, G=0.75) -> float:
    """Two elastic-plastic bars (1-D, periodic, unit length, n particles,
    linear EOS c0 = 1) collide at +-u0: from the centre an elastic
    precursor of jump u_e = c_L Y/(2G) runs ahead of the plastic wave.
    Its front (where v is half-way up the jump), in Lagrangian position,
    at t = 0.08 and 0.16 L/c_L (before the waves from the other contact
    arrive): the speed over c_L."""
    dx = 1.0 / n
    x, box = scenes.line_1d(n, dx)
    v = np.zeros((n, 3))
    v[:, 0] = np.where(x[:, 0] < 0.5, u0, -u0)
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.HEADER_1D, x=x, mass=dx, rho=1.0, h=2 * dx, v=v, box=box)
    lmp.commands_string(f"""
        pair_style magi dimension 1 density continuity viscosity riemann
        pair_coeff 1 1 eos linear rho0 1.0 c0 1.0 strength elastic/plastic shear {G} yield {Y}
        fix step all magi/leapfrog cfl 0.3
        run 0 post no""")
    cl = np.sqrt(1.0 + 4.0 * G / 3.0)
    thr = -u0 + 0.5 * cl * Y / (2.0 * G)
    X0 = x[:, 0]
    sel = (X0 > 0.5) & (X0 < 0.7)
    fronts = []
    for frac in (0.08, 0.16):
        lmp.command(f"magi/run {frac / cl} upto")
        vx = scenes.state(lmp)["v"][sel, 0]
        Xs = X0[sel]
        k = np.where(vx > thr)[0].max()
        fronts.append(Xs[k] + (Xs[k + 1] - Xs[k]) * (vx[k] - thr) / (vx[k] - vx[k + 1]))
    lmp.close()
    return (fronts[1] - fronts[0]) / (0.08 / cl) / cl


def test_elastic_precursor_speed():
    """The elastic precursor runs at c_L = sqrt((K + 4G/3)/rho) (c_L/c0 =
    1.41 here, the plastic wave at about c0 behind it; at the precursor's
    finite strain Y/2G the exact jump runs 0.17 % faster, p being
    nonlinear in strain). Measured: -0.76 % at 200 particles, -0.56 % at
    400, -0.20 % at 800 (the front's smoothing over 2h shrinks with h):
    1 % holds with margin at the two coarse ones, and the error falls
    with resolution."""
    e200, e400 = precursor_speed(200) - 1.0, precursor_speed(400) - 1.0
    assert abs(e200) < 0.01, e200
    assert abs(e400) < 0.01, e400
    assert abs(e400) < abs(e200), (e200, e400)


# ------------------------------------------------------------ bad input

GAS_BOX = """units lj
dimension 2
boundary p p p
atom_style magi
lattice sq 1.0
region box block 0 4 0 4 -0.5 0.5
create_box 1 box
create_atoms 1 box
magi/set group all mass 1.0 rho 1.0 e 1.0 h 1.3
"""


@pytest.mark.parametrize("args, message", [
    ("viscosity riemann limiter superbee", "limiter superbee unknown"),
    ("viscosity riemann shock -1", "shock = -1 must be in"),
    ("viscosity riemann shock", "shock needs a value"),
    ("viscosity riemann limiter minmod limiter vanleer", "limiter given twice"),
    ("limiter minmod", "limiter is an option of viscosity riemann"),
    ("viscosity riemann shock 1.2 viscosity 1 1 0.1", "viscosity given twice"),
])
def test_bad_keywords(args, message):
    err = lammps_error(GAS_BOX + f"pair_style magi {args}")
    assert message in err, err


@pytest.mark.parametrize("args, coeff, extra, message", [
    ("viscosity riemann gradient corrected",
     "eos linear rho0 1.0 c0 1.0 strength elastic/plastic shear 0.5 yield 0.05", "",
     "viscosity riemann with gradient corrected and strength"),
    ("viscosity riemann density continuity/volume gradient corrected",
     "eos linear rho0 1.0 c0 1.0 strength elastic/plastic shear 0.5 yield 0.05", "",
     "viscosity riemann with gradient corrected and strength"),
    ("viscosity riemann artificial/stress 0.3 4", "eos ideal/gas 1.4", "",
     "viscosity riemann with artificial/stress is not supported"),
    ("viscosity riemann", "eos ideal/gas 1.4", "activity on",
     "viscosity riemann with fix magi/leapfrog activity on"),
])
def test_refused_combinations(args, coeff, extra, message):
    err = lammps_error(GAS_BOX + f"pair_style magi {args}\npair_coeff 1 1 {coeff}\n"
                       f"fix step all magi/leapfrog {extra}\nrun 0")
    assert message in err, err


# ------------------------------------------------------------ physics

def sod_l1(tmp: Path, variables: dict) -> float:
    tmp.mkdir()
    head = "".join(f"variable {k} index {v}\n" for k, v in variables.items())
    run_lmp(head + f"include {SOD}\n", tmp)
    d = shocktube.load(tmp / "dump.sod_magi.final", stock=False, gamma=1.4)
    ex = dict(zip(shocktube.FIELDS, shocktube.exact("sod", d["x"], 0.2, 0.0)))
    dx = float(variables["dx"])
    return shocktube.l1_binned(d["x"], d, ex, shocktube.WINDOWS["sod"], shocktube.BIN_SPACINGS * dx)["rho"]


def test_sod_beats_the_viscosity_at_equal_particles(tmp_path):
    """examples/shocktube/in.sod_magi at dx 0.01 (320 particles, summation
    density, cubic h = 2 dx), t = 0.2, L1(rho) in the window of magisph
    analyze: measured 0.0105 with the example's viscosity (alpha 1.5, eps
    0.04), 0.0093 with viscosity riemann limiter minmod (0.0180 with the
    viscosity at the example's default h = 3 dx; stock sph/idealgas 0.0191)."""
    base = {"dx": 0.01, "density": "summation", "hfac": 2.0}
    av = sod_l1(tmp_path / "av", base)
    rs = sod_l1(tmp_path / "riemann", {**base, "riemann": "on", "limiter": "minmod"})
    assert rs < 0.0100, (av, rs)
    assert rs < 0.95 * av, (av, rs)


def test_noh1d_plateau_within_one_percent(tmp_path):
    """examples/noh/in.noh1d (dx 1, h = dx, 100 particles, T = 60) with
    viscosity riemann: plateau mean within 1 % of 4 (measured -0.10 %), the
    shock within 1 h of t/3, e behind it near 1/2."""
    run_lmp(f"variable riemann index on\ninclude {NOH1D}\n", tmp_path)
    data = io.read_particles(tmp_path / "dump.noh1d.final", ("rho", "e"))
    m = noh.metrics(np.abs(data["x"][:, 0]), data["rho"], data["e"], 60.0, 1, 1.0)
    assert abs(m["plateau_error"]) < 0.01, m
    assert abs(m["shock_error_in_h"]) < 1.0, m
    assert abs(m["e_post"] - 0.5) < 0.02, m


def test_mach500_tube_runs_through(monkeypatch):
    """The stability suite's Mach-500 blast tube with the pair style
    re-issued as viscosity riemann: completes, energy within its bound, no
    bad state."""
    def build(lmp, spec):
        stability.build_tube(lmp, spec)
        lmp.commands_string("pair_style magi dimension 1 density continuity viscosity riemann shock 1.2\n"
                            f"pair_coeff 1 1 eos ideal/gas {spec['gamma']}\nrun 0")
    monkeypatch.setitem(stability.BUILD, "tube_riemann", build)
    r = scenes.stability_scene("mach500", build="tube_riemann")
    assert r["outcome"] == "completed", r
