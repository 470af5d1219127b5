"""pair_style magi conduction price (Price 2008's artificial conductivity,
physics/conduction.h) in runs: the pair terms conserve energy to round-off
(every density form, mirror planes, variable h, with wall heating), the
total energy error is the time integration's (about dt^2), 2 ranks give the
serial result, a restart continues the run, bad input is refused naming
it, and the physics: a contact in pressure equilibrium (density 1 : 8, e
8 : 1) keeps its pressure with conduction, and Sod's contact loses its
pressure blip. The pair formula itself: tests/cpp/test_conduction.cpp."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

import scenes
import test_restart_examples as restart_examples
from conftest import lammps_error, run_lmp
from magisph import env, extract_atom, io
from magisph.analysis import shocktube

SOD = env.REPO_ROOT / "examples" / "shocktube" / "in.sod_magi"


# ------------------------------------------------------------ scenes

def contact_script(density: str, conduction: str, T: float, dx: float = 0.01, L: float = 0.32,
                   dump: str = "") -> str:
    """A periodic 3-D column (Sod's cross-section: 2 x 2 dense particles and
    1 light one per layer, equal masses), dense gas (rho 1, e 2.5) on
    [-L, 0), light gas (rho 0.125, e 20) on [0, L): P = 1 everywhere, two
    contacts (x = 0 and x = +-L) in pressure equilibrium, at rest."""
    lo, hi = -0.75 * dx, 1.25 * dx
    return f"""units lj
atom_style magi
atom_modify map array
boundary p p p
region box block -{L} {L} {lo} {hi} {lo} {hi} units box
create_box 2 box
region left block -{L} 0.0 EDGE EDGE EDGE EDGE units box
region right block 0.0 {L} EDGE EDGE EDGE EDGE units box
lattice sc {1.0 / dx**3} origin 0.5 0.5 0.5
create_atoms 1 region left
lattice sc {1.0 / (8 * dx**3)} origin 0.5 0.5 0.5
create_atoms 2 region right
magi/set group all mass {dx**3}
magi/set type 1 rho 1.0 e 2.5
magi/set type 2 rho 0.125 e 20.0
pair_style magi density {density} viscosity 1.5 0.0 0.04 conduction {conduction}
pair_coeff 1 1 h {3 * dx} eos ideal/gas 1.4
pair_coeff 2 2 h {3 * dx} eos ideal/gas 1.4
neighbor {dx} bin
neigh_modify every 1 delay 0 check yes one 10000
fix 1 all setforce NULL 0.0 0.0
fix step all magi/leapfrog cfl 0.3
compute q all property/atom p
{dump}
magi/run {T} upto
"""


def gas_script(conduction: str, cfl: float = 0.2, T: float = 0.0, density: str = "continuity",
               mirror: bool = False, extra: str = "") -> str:
    """A 6^3 gas lattice (rho 1, h 1.2), periodic (or with a mirror plane
    at x = 0), e = 1 + 0.5 sin(2 pi x/6) + 0.2 cos(2 pi y/6), a shear flow
    vx = 0.05 sin(2 pi z/6): pressure differences drive the conduction."""
    n = 6
    return f"""units lj
atom_style magi
atom_modify map array
boundary {"f p p" if mirror else "p p p"}
lattice sc 1.0 origin 0.5 0.5 0.5
region box block 0 {n} 0 {n} 0 {n} units box
create_box 1 box
create_atoms 1 box
variable e atom 1.0+0.5*sin(2*PI*x/{n})+0.2*cos(2*PI*y/{n})
variable vx atom 0.05*sin(2*PI*z/{n})
magi/set group all mass 1.0 rho 1.0 e v_e h 1.2
velocity all set v_vx 0 0
pair_style magi density {density} conduction {conduction} {extra}
pair_coeff 1 1 eos ideal/gas 1.4
neighbor 0.4 bin
fix step all magi/leapfrog cfl {cfl}
{"fix walls all magi/mirror xlo EDGE" if mirror else ""}
compute g all magi/global
thermo_style custom step time c_g[3]
run 0
variable E0 equal $(c_g[3]:%.17g)
{f"magi/run {T} upto" if T > 0 else ""}
"""


def run_in_python(script: str):
    """Run a script in a LAMMPS instance; the instance (caller closes)."""
    lmp = env.lammps_instance()
    lmp.commands_string(script)
    return lmp


def owned(lmp, name: str) -> np.ndarray:
    n = lmp.extract_global("nlocal")
    if name in ("x", "v", "f", "rmass"):
        return np.array(lmp.numpy.extract_atom(name)[:n])
    return np.array(extract_atom(lmp, name)[:n])


# ------------------------------------------------------------ conservation

@pytest.mark.parametrize("variant", [
    dict(),
    dict(density="summation"),
    dict(density="continuity/volume"),
    dict(mirror=True),
    dict(extra="wallheat 0.5 1.0"),
    dict(extra="smoothing density"),
    dict(conduction="price signal both alpha 2", mirror=True),
])
def test_pair_terms_conserve_energy_to_round_off(variant):
    """sum m de + sum f . v = 0: the conduction moves energy between
    particles and nothing else (it is most of sum |m de|: a term that is
    not antisymmetric would show)."""
    kw = {"conduction": "price", **variant}
    rates = {}
    for cond in ("off", kw["conduction"]):
        lmp = run_in_python(gas_script(**{**kw, "conduction": cond}))
        m, de, f, v = owned(lmp, "rmass"), owned(lmp, "de"), owned(lmp, "f"), owned(lmp, "v")
        lmp.close()
        rates[cond] = (m * de, np.sum(f * v))
    mde, power = rates[kw["conduction"]]
    scale = np.sum(np.abs(mde)) + abs(power)
    # the conduction's share of the rates: most of them
    assert np.sum(np.abs(mde - rates["off"][0])) > 0.3 * scale, (rates, "the conduction did not act")
    balance = np.sum(mde) + power
    assert abs(balance) < 1e-14 * scale, (balance, scale)


def test_total_energy_error_is_the_time_integration_error():
    """With conduction on, the total energy at t = 1 departs from its
    initial value by the leapfrog's error, which falls about as dt^2 when
    the CFL number halves (measured: 1.71e-5 at cfl 0.1, 4.73e-6 at 0.05,
    ratio 3.62; without conduction 1.10e-5 and 3.07e-6)."""
    err = {}
    for cfl in (0.1, 0.05):
        lmp = run_in_python(gas_script("price", cfl=cfl, T=1.0))
        lmp.command("variable E1 equal $(c_g[3]:%.17g)")
        err[cfl] = abs(lmp.extract_variable("E1") / lmp.extract_variable("E0") - 1.0)
        lmp.close()
    assert err[0.1] < 5e-5, err
    assert 3.0 < err[0.1] / err[0.05] < 5.0, err


# ------------------------------------------------------------ the physics

def contact_blip(density: str, conduction: str, T: float) -> float:
    """max |P - 1| within 2h of a contact at time T"""
    lmp = run_in_python(contact_script(density, conduction, T))
    p, x = owned(lmp, "p"), owned(lmp, "x")[:, 0]
    lmp.close()
    near = np.minimum(np.abs(x), 0.32 - np.abs(x)) < 0.06
    return float(np.abs(p[near] - 1.0).max())


def test_conduction_keeps_a_contact_in_pressure_equilibrium():
    """Summation density smooths rho across the contact while u stays
    sharp: P = (gamma - 1) rho u blips there (measured at t = 1: 0.220
    without conduction, 0.0196 with conduction price, 11x smaller; the
    velocity signal alone 0.196, no cure at rest)."""
    off = contact_blip("summation", "off", 1.0)
    on = contact_blip("summation", "price", 1.0)
    assert off > 0.15, off
    assert on < off / 5.0, (off, on)


def test_conduction_with_a_continuity_density_is_warned_about(tmp_path):
    """With a continuity density rho is sharp at the contact and P starts
    uniform; conducting u then moves P off equilibrium (measured with
    continuity/volume at t = 0.5: 0.024 without, 0.99 with): the run says so."""
    proc = run_lmp(contact_script("continuity/volume", "price", 0.0), tmp_path)
    assert re.search(r"WARNING: pair_style magi conduction price with density continuity/volume: "
                     r"conducting u across a sharp density", proc.stdout), proc.stdout[-2000:]
    (tmp_path / "sum").mkdir()
    proc = run_lmp(contact_script("summation", "price", 0.0), tmp_path / "sum")
    assert "WARNING: pair_style magi conduction" not in proc.stdout


def sod_run(tmp: Path, conduction: str) -> dict:
    tmp.mkdir()
    proc_cmd = f"variable dx index 0.005\nvariable T index 0.2\nvariable conduction index \"{conduction}\"\n" \
               f"include {SOD}\n"
    run_lmp(proc_cmd, tmp)
    d = shocktube.load(tmp / "dump.sod_magi.final", stock=False, gamma=1.4)
    star = shocktube.star_region("sod", 0.2, 0.0)
    ex = dict(zip(shocktube.FIELDS, shocktube.exact("sod", d["x"], 0.2, 0.0)))
    lp = shocktube.l1_particles(d["x"], d, ex, shocktube.WINDOWS["sod"])
    near = np.abs(d["x"] - star["x_contact"]) < 3 * 0.015
    return {"blip": float(np.max(np.abs(d["p"][near] / star["p"] - 1.0))), "L1_rho": lp["rho"]}


def test_sod_contact_pressure_blip_shrinks(tmp_path):
    """examples/shocktube/in.sod_magi at dx 0.005 (summation density, h 3
    dx), t = 0.2: max |p/p* - 1| within 3h of the contact, measured 0.148
    without conduction and 0.0148 with conduction price (10x); the price is
    a wider contact, L1(rho) 0.0090 -> 0.0119 (window of magisph analyze)."""
    off = sod_run(tmp_path / "off", "off")
    on = sod_run(tmp_path / "on", "price")
    assert off["blip"] > 0.1, off
    assert on["blip"] < 0.3 * off["blip"], (off, on)
    assert on["L1_rho"] < 1.5 * off["L1_rho"], (off, on)


# ------------------------------------------------------------ MPI, restart

def final_state(tmp: Path, np_: int, conduction: str) -> np.ndarray:
    dump = ("dump d all custom 1 dump.final id x y z vx vy vz c_q\n"
            "dump_modify d sort id format float %.17g\n")
    script = contact_script("summation", conduction, 0.3, dump="").replace(
        "magi/run 0.3 upto", "dump i all custom 1 dump.initial id x\ndump_modify i sort id format float %.17g\n"
        "run 0\nundump i\nmagi/run 0.3 upto\n" + dump + "run 0 post no")
    tmp.mkdir()
    run_lmp(script, tmp, np_=np_)
    first, last = io.dump_array(tmp / "dump.initial"), io.dump_array(tmp / "dump.final")
    assert np.array_equal(first[:, 0], last[:, 0])
    # create_atoms numbers atoms by rank: compare atom by atom through the
    # initial positions
    key = np.lexsort(np.round(first[:, 1:4] * 1e6).T)
    return last[key, 1:]


def test_two_ranks_give_the_serial_result(tmp_path):
    """The column split in x between 2 ranks: ghosts carry e and P (the
    forward communication already sends them); the sums run in another
    order, so the fields agree to round-off."""
    ref = final_state(tmp_path / "np1", 1, "price")
    par = final_state(tmp_path / "np2", 2, "price")
    off = final_state(tmp_path / "off", 1, "off")
    scale = np.abs(ref).max(axis=0)
    scale = np.where(scale > 0, scale, 1.0)    # (vy = vz = 0: setforce)
    err = np.max(np.abs(par - ref) / scale)
    assert err < 1e-10, err
    assert np.max(np.abs(off - ref) / scale) > 1e-4    # the conduction changed the run


def test_restart_continues_a_run_with_conduction(tmp_path, monkeypatch):
    """Sod with conduction price signal both alpha 0.7 written to a restart
    file at step 32 and continued: the continuation reads the conduction
    from the file (its account line equal) and ends as the uninterrupted run."""
    monkeypatch.setitem(restart_examples.CASES, "sod-conduction",
                        {"example": "shocktube/in.sod_magi",
                         "vars": {"dx": "0.005", "T": "0.1", "conduction": "price signal both alpha 0.7"},
                         "restart": 32})
    err = restart_examples.run_case("sod-conduction", tmp_path)
    bad = {k: v for k, v in err.items() if not v <= restart_examples.TOL}
    assert not bad, bad


def test_account_names_the_conduction(tmp_path):
    """The scene account of a run with conduction has its line; a run
    without has none (the account of runs without it is as it was)."""
    proc = run_lmp(gas_script("price alpha 0.5 signal velocity", T=0.3), tmp_path)
    assert "  conduction: price (Price 2008), alpha 0.5, signal velocity, |v . r_hat|\n" in proc.stdout
    (tmp_path / "off").mkdir()
    proc = run_lmp(gas_script("off", T=0.3), tmp_path / "off")
    assert "scene account" in proc.stdout and "conduction:" not in proc.stdout


# ------------------------------------------------------------ bad input

STRENGTH = "pair_coeff 1 1 eos linear rho0 1 c0 1 strength elastic shear 1\n"


@pytest.mark.parametrize("commands, message", [
    ("pair_style magi conduction", r"pair_style magi conduction"),
    ("pair_style magi conduction sphenix", r"unknown conduction sphenix; use price"),
    ("pair_style magi conduction price alpha", r"pair_style magi conduction alpha needs a value"),
    ("pair_style magi conduction price alpha 0", r"pair_style magi conduction alpha = 0 must be in \(0, 2\]"),
    ("pair_style magi conduction price alpha 2.5", r"pair_style magi conduction alpha = 2.5 must be in"),
    ("pair_style magi conduction price alpha -1", r"pair_style magi conduction alpha = -1 must be in"),
    ("pair_style magi conduction price signal sound", r"conduction signal sound unknown; use pressure"),
    ("pair_style magi conduction price alpha 1 alpha 2", r"pair_style magi: conduction alpha given twice"),
    ("pair_style magi conduction price conduction off", r"pair_style magi: conduction given twice"),
    ("pair_style magi alpha 1", r"alpha is an option of conduction price"),
    ("pair_style magi signal velocity", r"signal is an option of conduction price"),
    ("pair_style magi conduction price artificial/stress 0.3 4",
     r"conduction price with artificial/stress is not supported"),
    ("pair_style magi conduction price\n" + STRENGTH + "fix step all magi/leapfrog\nrun 0",
     r"pair_style magi conduction price: not for materials with strength \(1 type"),
])
def test_bad_conduction_input_is_refused_naming_it(commands, message):
    err = lammps_error(scenes.gas_lattice() + commands)
    assert re.search(message, err), err
