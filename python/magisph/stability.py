"""Stability suite: run hard scenes to completion and check invariants every
few steps: no NaN or Inf in any field, density and sound speed positive,
momentum conserved to round-off (the components that no wall or mirror
plane pushes on), total energy within a stated bound, the time step above a
floor (the fix's dtmin, which stops the run with an error naming the atom).

    python examples/stability/stability.py [SCENE ...] [--every N] [--list]
    python -m magisph.stability [SCENE ...] [--every N] [--list]

Each scene is a LAMMPS input built here (1-D tubes, blocks and bars) or one
of the example inputs (examples/noh, hvi, taylor) read up to its output
section, with index variables set first. The line printed per scene and
runs/stability/stability.json say what each showed. A scene that cannot go
on must stop with a LAMMPS error naming the atom and the quantity; that is
reported as the scene's outcome, never retried with other settings (a
variant that shows what the user can do is a scene of its own).

Momentum: scenes with mirror planes conserve only the momentum components
parallel to every plane (hvi: pz; Noh octant and Taylor rod: none); there the symmetry of the set-up is measured instead (|px - py|, and
|py - pz| for the octant, relative to max|v| times the mass: round-off at
the start, it may grow where the flow amplifies it).

The scenes, the checks and the driver live here, in the package, for the
tests (tests/test_stability.py) and the example's command line alike.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from . import env
from .analysis import taylor
from .atom import extract_atom
from .scene import header

REPO = env.REPO_ROOT

FIELDS = ("rho", "e", "cs", "p")

# 1-D tubes of equal-mass particles in a 2-D box (pair magi dimension 1)
TUBE = header(dimension=2, boundary="s f p") + """region box block -{L} {L} -1 1 -0.5 0.5 units box
create_box 1 box
"""

# the totals every check reads, after any scene's set-up
TAIL = """
compute g all magi/global
thermo_style custom step time dt c_g[3] c_g[4]
thermo_modify norm no
run 0
"""

# a periodic block of gas (or of a pre-compressed solid) on a simple cubic
# lattice of spacing 1, displaced at random by up to {a} in each component
BLOCK = header(boundary="p p p") + """lattice sc 1.0 origin 0.5 0.5 0.5
region box block 0 {n} 0 {n} 0 {n} units box
create_box 1 box
create_atoms 1 box
{displace}
{extra}
magi/set group all mass 1.0 rho {rho} e {e} h {h}
pair_style magi {pair}
pair_coeff 1 1 eos {eos}
neighbor {skin} bin
neigh_modify every 1 delay 0 check yes one 4000
fix step all magi/leapfrog cfl 0.3 tstop {T} dtmin {dtmin} account no
"""

# a free bar (nx x ny x ny particles, spacing 1, rho0 1, c0 1, elastic) given
# the velocity field vx = v (x - xc)/xc: it stretches, comes to rest in
# tension (strain about 0.58 v / c_bar) and springs back
BAR = header(boundary="s s s") + """lattice sc 1.0 origin 0.5 0.5 0.5
region box block 0 {nx} 0 {ny} 0 {ny} units box
create_box 1 box
create_atoms 1 box
magi/set group all mass 1.0 rho 1.0 e 0.0 h {h}
variable vx atom {v}*(x-{xc})/{xc}
velocity all set v_vx 0 0 units box
pair_style magi {pair}
pair_coeff 1 1 eos linear rho0 1.0 c0 1.0 strength elastic shear {G}
neighbor {skin} bin
neigh_modify every 1 delay 0 check yes
fix step all magi/leapfrog cfl {cfl} tstop {T} dtmin {dtmin} account no
"""

# a ball of radius R (lattice spacing 1) of hot Tillotson aluminium at
# rest in vacuum (in.hvi's constants, lj units read as mm, us, mg: g/cc,
# km/s, GPa, MJ/kg); e above Ecv: the expanded hot branch, a vapour
BALL = header(boundary="s s s") + """lattice sc 1.0 origin 0.5 0.5 0.5
region box block -{R} {R} -{R} {R} -{R} {R} units box
region ball sphere 0 0 0 {R} units box
create_box 1 box
create_atoms 1 region ball
magi/set group all mass 2.7 rho 2.7 e {e} h {h}
pair_style magi {pair}
pair_coeff 1 1 eos tillotson rho0 2.7 A 75.2 B 65.0 a 0.5 b 1.63 E0 5.0 alpha 5.0 beta 5.0 Eiv 3.0 Ecv 13.9
neighbor {skin} bin
neigh_modify every 1 delay 0 check yes
fix step all magi/leapfrog cfl {cfl} tstop {T} dtmin {dtmin} account no
"""

GAS = {"rho": 1.0, "e": 2.5, "eos": "ideal/gas 1.4", "pair": ""}          # p = 1, c = 1.18
# linear EOS, c0 = 1, compressed 10 %: P = 0.1, elastic-plastic
# (the energy drift of this scene is relative to its stored elastic energy,
# M c0^2 (ln 1.1 + 1/1.1 - 1) = 0.0044 M: its total energy is 0)
SOLID = {"rho": 1.1, "e": 0.0, "eos": "linear rho0 1.0 c0 1.0 strength elastic/plastic shear 0.5 yield 0.05",
         "pair": ""}

# the free elastic bar of the tension scenes (each sets hfac = h/dx)
TENSION = {
    "build": "bar", "nx": 48, "ny": 8, "v": 0.2, "G": 0.5, "T": 60.0, "dtmin": 1e-3, "run_through": True,
    "energy_bound": 1e-3, "momentum": (0, 1, 2), "analyse": "clumps", "every": 10,
}

SCENES = {
    # Mach > 100: a cold gas (p = 1e-6 of the left state) hit by a pressure
    # ratio of 1e6 (a strong blast tube; the shock Mach number in the right
    # gas is about 500)
    "mach500": {
        "build": "tube", "left": (1.0, 1.0), "right": (1.0, 1e-6), "gamma": 1.4, "T": 0.15,
        "energy_bound": 2e-3, "momentum": (0,),
    },
    # rarefaction into vacuum: a gas column at rest next to empty space;
    # the edge particles reach nearly zero density and energy
    "vacuum": {
        "build": "tube", "left": (1.0, 1.0), "right": None, "gamma": 1.4, "T": 0.6,
        "energy_bound": 2e-3, "momentum": (0,),
    },
    # 3-D spherical Noh (examples/noh/in.noh3d: octant, three mirror planes,
    # h = dx, wall heating, signal viscous; its default R 40, T 24) to late
    # time: at T = 0.6 R the shock is at 0.2 R and the gas still falls in
    # from 0.4 R (at 0.75 R all of it is shocked); behind it
    # rho = 64 (about 2,100 neighbours per atom). No momentum component is
    # conserved (three mirrors); px = py = pz by symmetry, and the density
    # scatter in shells behind the shock measures the spherical symmetry.
    "noh3d": {
        "build": "input", "input": "examples/noh/in.noh3d", "stop": "compute g all magi/global",
        "vars": {"R": 40, "T": 24.0}, "T": 24.0, "every": 20, "dtmin": 1e-4,
        "energy_bound": 1e-3, "momentum": (), "symmetry": "xyz", "analyse": "noh",
    },
    # Cu disk on an Al bumper (examples/hvi/in.hvi: quarter, two mirror
    # planes, h = 2 dx, Gamma0 = 0) at dx = 0.5 mm to 10 us: pz conserved
    "hvi": {
        "build": "input", "input": "examples/hvi/in.hvi", "stop": "# early-time gauges",
        "vars": {"dx": 0.5, "T": 10.0}, "T": 10.0, "every": 20, "dtmin": 1e-5,
        "energy_bound": 5e-3, "momentum": (2,), "symmetry": "xy",
    },
    # the same at 10 km/s
    "hvi10": {
        "build": "input", "input": "examples/hvi/in.hvi", "stop": "# early-time gauges",
        "vars": {"dx": 0.5, "T": 10.0, "v0": 10.0}, "T": 10.0, "every": 20, "dtmin": 1e-5,
        "energy_bound": 5e-3, "momentum": (2,), "symmetry": "xy",
    },
    # the known failure (docs/validation.md): Steinberg's Gruneisen gammas;
    # here to record how it stops (which error, which atom); runs on after
    # the first broken invariant to show how LAMMPS ends it
    "hvi_gamma": {
        "run_through": True,
        "build": "input", "input": "examples/hvi/in.hvi", "stop": "# early-time gauges",
        "vars": {"dx": 0.5, "T": 3.0, "gcu": 2.02, "gal": 1.97}, "T": 3.0, "every": 5, "dtmin": 1e-5,
        "energy_bound": 5e-3, "momentum": (2,), "symmetry": "xy",
    },
    # the same at dx 0.4, to 5 us: still fails (at about 3.8 us)
    "hvi_gamma04": {
        "run_through": True,
        "build": "input", "input": "examples/hvi/in.hvi", "stop": "# early-time gauges",
        "vars": {"dx": 0.4, "T": 5.0, "gcu": 2.02, "gal": 1.97}, "T": 5.0, "every": 5, "dtmin": 1e-5,
        "energy_bound": 5e-3, "momentum": (2,), "symmetry": "xy",
    },
    # the same with eq. (19)'s density rate and its consistent forces and
    # energy rate: runs
    "hvi_gamma04_volume": {
        "build": "input", "input": "examples/hvi/in.hvi", "stop": "# early-time gauges",
        "vars": {"dx": 0.4, "T": 5.0, "gcu": 2.02, "gal": 1.97, "density": "continuity/volume"}, "T": 5.0,
        "every": 5, "dtmin": 1e-5, "energy_bound": 5e-3, "momentum": (2,), "symmetry": "xy",
    },
    # failure and damage on (in.hvi -var damage floorjc): with eq. 19 it
    # runs; with the default eq. 24 a failed Al atom expands through zero
    # density (recorded, runs on to the fix's error)
    "hvi_damage": {
        "build": "input", "input": "examples/hvi/in.hvi", "stop": "# early-time gauges",
        "vars": {"dx": 0.5, "T": 10.0, "damage": "floorjc", "density": "continuity/volume"}, "T": 10.0,
        "every": 20, "dtmin": 1e-5, "energy_bound": 5e-3, "momentum": (2,), "symmetry": "xy", "analyse": "failure",
    },
    "hvi_damage_eq24": {
        "run_through": True, "build": "input", "input": "examples/hvi/in.hvi", "stop": "# early-time gauges",
        "vars": {"dx": 0.5, "T": 3.0, "damage": "floorjc"}, "T": 3.0, "every": 5, "dtmin": 1e-5,
        "energy_bound": 5e-3, "momentum": (2,), "symmetry": "xy", "analyse": "failure",
    },
    # Taylor impact (examples/taylor/in.taylor at the report's dx = 0.38 mm,
    # three mirror planes, the third the anvil) run to 160 us, twice the
    # example's 80 us (the rod stops at 42-45 us): no momentum component
    # conserved, px = py by symmetry
    "taylor2x": {
        "build": "input", "input": "examples/taylor/in.taylor", "stop": "compute g all magi/global",
        "vars": {"dx": 0.38e-3, "T": 160e-6}, "T": 160e-6, "every": 50, "dtmin": 1e-10,
        "energy_bound": 5e-3, "momentum": (), "symmetry": "xy", "analyse": "taylor",
    },
    # a free elastic bar stretched to about 10 % strain, h = 1.2 dx: the SPH
    # tensile instability (no momentum is exchanged with anything: all three
    # components conserved). Runs on after an invariant breaks, to show
    # where the instability leads.
    "tension": dict(TENSION, hfac=1.2),
    # the same bar at h = dx (the Noh examples' one particle per h)
    "tension_h1": dict(TENSION, hfac=1.0),
    # h = 1.2 dx with twice the viscosity (alpha 1, beta 2)
    "tension_visc": dict(TENSION, hfac=1.2, pair="viscosity 1.0 2.0 0.1"),
    # what the user can do: more neighbours per h, h = 1.5 dx and 2 dx
    "tension_h15": dict(TENSION, hfac=1.5),
    "tension_h2": dict(TENSION, hfac=2.0),
    # the cure at the resolution that failed: Gray, Monaghan and Swift's
    # artificial stress (pair_style magi artificial/stress eps n). Their
    # eps 0.3 is not enough here; eps 1 is, with half the time step
    "tension_as03": dict(TENSION, hfac=1.2, pair="artificial/stress 0.3 4"),
    "tension_as": dict(TENSION, hfac=1.2, pair="artificial/stress 1.0 4"),
    "tension_as_cfl": dict(TENSION, hfac=1.2, pair="artificial/stress 1.0 4", cfl=0.15),
    "tension_h1_as_cfl": dict(TENSION, hfac=1.0, pair="artificial/stress 1.0 4", cfl=0.15),
    # the failing resolution with the total-Lagrangian form (issue 17): the
    # default hourglass control, none, and the default without viscosity
    "tension_tl": dict(TENSION, hfac=1.2, pair="formulation total"),
    "tension_tl_hg0": dict(TENSION, hfac=1.2, pair="formulation total hourglass 0"),
    "tension_tl_visc0": dict(TENSION, hfac=1.2, pair="viscosity off formulation total"),
    # the TL options the beam chose (the quadratic fit, the hourglass
    # potential), with and without viscosity
    "tension_tlq": dict(TENSION, hfac=1.2, pair="formulation total hourglass 10 hgform potential fit quadratic"),
    "tension_tlq_visc0": dict(TENSION, hfac=1.2,
                              pair="viscosity off formulation total hourglass 10 hgform potential fit quadratic"),
    # 1-D spall (examples/spall/in.spall at dx 0.02 mm, 150 particles, the
    # failure floor pmin -1.2 GPa): the target fails at the spall plane;
    # px conserved, and no failed atom carries tension (p >= 0, S = 0)
    "spall": {
        "build": "input", "input": "examples/spall/in.spall", "stop": "# the free-surface velocity",
        "vars": {"dx": 0.02, "T": 1.5}, "T": 1.5, "every": 50, "dtmin": 1e-6,
        "energy_bound": 1e-3, "momentum": (0,), "analyse": "failure",
    },
    # a hot Tillotson aluminium ball (radius 5 dx, e 20 MJ/kg above Ecv
    # 13.9: vapour) releasing into vacuum to 2.4 radii: no NaN, c > 0,
    # all three momentum components conserved; the energy drift (-1.1e-3,
    # all in the first 0.5 us of the release) is time-integration error:
    # -2.9e-4 at cfl 0.15 (tests/test_stability.py)
    "tillotson_ball": {
        "build": "ball", "R": 5.0, "e": 20.0, "hfac": 1.3, "T": 1.5, "every": 10, "dtmin": 1e-5,
        "energy_bound": 2e-3, "momentum": (0, 1, 2), "cs_positive": True, "analyse": "expansion",
    },
    # two particles at the same position: one extra atom on a lattice site of
    # a periodic gas block at rest (p = 1); the pair has no force between
    # them (grad W = 0 at r = 0) and the same acceleration, so it stays one
    # site of double mass
    "coincident": {
        "build": "block", "n": 10, "hfac": 1.3, "a": 0.0, "material": GAS, "T": 20.0, "dtmin": 1e-4,
        "extra": "create_atoms 1 single 4.5 4.5 4.5 units box", "energy_bound": 1e-3,
        "momentum": (0, 1, 2), "analyse": "pair",
    },
    # the same with the two atoms of the pair moving apart at +-0.5 (Mach 0.4)
    "coincident_moving": {
        "build": "block", "n": 10, "hfac": 1.3, "a": 0.0, "material": GAS, "T": 20.0, "dtmin": 1e-4,
        "extra": ("create_atoms 1 single 4.5 4.5 4.5 units box\n"
                  "region dup sphere 4.5 4.5 4.5 1e-6 units box\ngroup dup region dup\n"
                  "group new id 1001\nvelocity dup set -0.5 0 0 units box\nvelocity new set 0.5 0 0 units box"),
        "energy_bound": 1e-3, "momentum": (0, 1, 2), "analyse": "pair",
    },
    # heavily disordered lattice: every atom displaced by up to 0.45 dx in
    # each component (uniform), periodic gas block at uniform p = 1
    "disorder": {
        "build": "block", "n": 12, "hfac": 1.3, "a": 0.45, "material": GAS, "T": 20.0, "dtmin": 1e-4,
        "energy_bound": 1e-3, "momentum": (0, 1, 2), "analyse": "pair",
    },
    # the same lattice as an elastic-plastic solid compressed by 10 %
    "disorder_solid": {
        "build": "block", "n": 12, "hfac": 1.3, "a": 0.45, "material": SOLID, "T": 20.0, "dtmin": 1e-4,
        "energy_bound": 1e-3, "energy_per_mass": 0.00440, "momentum": (0, 1, 2), "analyse": "pair",
    },
}


def build_tube(lmp, spec, n=400):
    """Equal-spaced particles on y = 0: left state on x < 0, right on x > 0
    (or vacuum), the kernel in 1-D."""
    lmp.commands_string(TUBE.format(L=3.0))
    dx = 1.0 / n
    xs = np.arange(-1.0 + 0.5 * dx, 1.0, dx)
    if spec["right"] is None:
        xs = xs[xs < 0.0]
    g = spec["gamma"]
    for k, x in enumerate(xs):
        lmp.command(f"create_atoms 1 single {x:.17g} 0.0 0.0 units box")
    rho_l, p_l = spec["left"]
    lmp.command(f"magi/set group all mass {rho_l * dx} rho {rho_l} e {p_l / ((g - 1) * rho_l)} h {2 * dx}")
    if spec["right"] is not None:
        rho_r, p_r = spec["right"]
        lmp.command("region r block 0 EDGE EDGE EDGE EDGE EDGE units box")
        lmp.command("group right region r")
        # equal spacing: the right mass carries the density ratio
        lmp.command(f"magi/set group right mass {rho_r * dx} rho {rho_r} e {p_r / ((g - 1) * rho_r)}")
    lmp.commands_string(f"""
        pair_style magi dimension 1 density continuity viscosity 1.0 2.0 0.1
        pair_coeff 1 1 eos ideal/gas {g}
        fix step all magi/leapfrog cfl 0.3 signal viscous tstop {spec["T"]} dtmin 1e-12 account no
    """)
    lmp.commands_string(TAIL)


def build_input(lmp, spec):
    """An example input up to its output section, with index variables set
    first (an index variable keeps its first value) and tstop (the examples
    end with magi/run, cut off here), dtmin added to the fix."""
    text = (REPO / spec["input"]).read_text()
    text = text[:text.index(spec["stop"])]
    fix = "fix step all magi/leapfrog"
    assert text.count(fix) == 1, spec["input"]
    text = text.replace(fix, f"{fix} tstop {spec['T']} dtmin {spec['dtmin']} account no")
    pre = "".join(f"variable {k} index {v}\n" for k, v in spec.get("vars", {}).items())
    lmp.commands_string(pre + text)
    lmp.commands_string(TAIL)


def build_block(lmp, spec):
    h = spec["hfac"]
    disp = f"displace_atoms all random {spec['a']} {spec['a']} {spec['a']} 4711 units box" if spec["a"] else ""
    lmp.commands_string(BLOCK.format(n=spec["n"], displace=disp, extra=spec.get("extra", ""), h=h,
                                     skin=0.3 * h, T=spec["T"], dtmin=spec["dtmin"], **spec["material"]))
    lmp.commands_string(TAIL)


def build_bar(lmp, spec):
    h = spec["hfac"]
    lmp.commands_string(BAR.format(nx=spec["nx"], ny=spec["ny"], xc=0.5 * spec["nx"], h=h, v=spec["v"],
                                   G=spec["G"], pair=spec.get("pair", ""), skin=0.3 * h, T=spec["T"],
                                   dtmin=spec["dtmin"], cfl=spec.get("cfl", 0.3)))
    lmp.commands_string(TAIL)


def build_ball(lmp, spec):
    h = spec["hfac"]
    lmp.commands_string(BALL.format(R=spec["R"], e=spec["e"], h=h, pair=spec.get("pair", ""), skin=0.3 * h,
                                    T=spec["T"], dtmin=spec["dtmin"], cfl=spec.get("cfl", 0.3)))
    lmp.commands_string(TAIL)


BUILD = {"tube": build_tube, "input": build_input, "block": build_block, "bar": build_bar, "ball": build_ball}


def totals(lmp):
    return np.array([lmp.extract_compute("g", 0, 1)[k] for k in range(8)])


def state(lmp):
    n = lmp.extract_global("nlocal")
    s = {"x": lmp.numpy.extract_atom("x")[:n].copy(), "v": lmp.numpy.extract_atom("v")[:n].copy(),
         "id": lmp.numpy.extract_atom("id")[:n].copy()}
    for k in FIELDS + ("damage", "s"):
        s[k] = extract_atom(lmp, k).copy()
    return s


def first_bad(s):
    """The first atom (by id) with a non-finite field or rho <= 0 or c < 0,
    as 'atom ID field = value'; None if there is none."""
    for k in ("x", "v") + FIELDS:
        a = s[k].reshape(len(s["id"]), -1)
        bad = ~np.all(np.isfinite(a), axis=1)
        if k == "rho":
            bad |= ~(a[:, 0] > 0)
        if k == "cs":
            bad |= ~(a[:, 0] >= 0)
        if bad.any():
            i = np.flatnonzero(bad)
            j = i[np.argmin(s["id"][i])]
            return f"atom {int(s['id'][j])} {k} = {a[j].tolist()} ({bad.sum()} atoms)"
    return None


def invariants(lmp, g0, spec):
    s = state(lmp)
    g = totals(lmp)
    vmax = max(float(np.abs(s["v"]).max()) if len(s["v"]) else 0.0, 1e-300)
    pscale = vmax * g0[6]
    comps = spec.get("momentum", (0, 1, 2))
    inv = {
        "finite": all(np.all(np.isfinite(s[k])) for k in ("x", "v") + FIELDS),
        "bad_atom": first_bad(s),
        "rho_min": float(s["rho"].min()), "rho_max": float(s["rho"].max()),
        "cs_min": float(s["cs"].min()), "e_min": float(s["e"].min()),
        "momentum_drift": float(max((abs(g[3 + k] - g0[3 + k]) for k in comps), default=0.0) / pscale),
        "energy_drift": float((g[2] - g0[2]) / (spec.get("energy_per_mass", 0.0) * g0[6] or g0[2])),
        "ke_over_ke0": float(g[0] / g0[0]) if g0[0] > 0 else 0.0,
        "ke_over_e0": float(g[0] / g0[2]) if g0[2] != 0 else 0.0,
        "dt": float(lmp.extract_fix("step", 0, 1, 0)),
        "time": float(lmp.extract_fix("step", 0, 1, 1)),
        "natoms": int(lmp.get_natoms()),
    }
    sym = spec.get("symmetry")
    if sym:
        d = abs(g[3] - g[4])
        if sym == "xyz":
            d = max(d, abs(g[4] - g[5]))
        inv["symmetry_momentum"] = float(d / pscale)
    return inv, s


# ------------------------------------------------------------------ analyses

def analyse_noh(s, spec):
    """Density scatter (std/mean) in radial shells of width dx behind the
    shock (r_s = T/3): shells in 0.3-0.9 r_s, away from the centre (wall
    heating) and the front; and the post-shock plateau (exact 64)."""
    T = spec["T"]
    rs = T / 3.0
    r = np.linalg.norm(s["x"], axis=1)
    rho = s["rho"]
    edges = np.arange(0.3 * rs, 0.9 * rs + 1e-9, 1.0)
    scat, means = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        m = (r >= a) & (r < b)
        if m.sum() >= 5:
            scat.append(float(rho[m].std() / rho[m].mean()))
            means.append(float(rho[m].mean()))
    # neighbours within 2h of the densest atoms (h = dx = 1)
    from scipy.spatial import cKDTree
    tree = cKDTree(s["x"])
    dense = np.argsort(rho)[-50:]
    nb = [len(tree.query_ball_point(s["x"][i], 2.0)) - 1 for i in dense]
    return {"shell_scatter_max": max(scat), "shell_scatter_mean": float(np.mean(scat)),
            "shell_rho_mean": float(np.mean(means)), "shells": len(scat),
            "neighbours_max": int(max(nb)), "rho_max": float(rho.max())}


def analyse_clumps(s, spec):
    """Pairing of the tensile instability: the nearest-neighbour distance of
    every atom (lattice spacing 1), the fraction of atoms whose nearest
    neighbour is closer than 0.5 dx, and the spread of the nearest-neighbour
    distances."""
    from scipy.spatial import cKDTree
    d, _ = cKDTree(s["x"]).query(s["x"], k=2)
    nn = d[:, 1]
    xs = s["x"][:, 0]
    length = float(xs.max() - xs.min())
    return {"nn_min": float(nn.min()), "nn_max": float(nn.max()), "paired": float(np.mean(nn < 0.5)),
            "length": length, "length_max": length}


def analyse_pair(s, spec):
    from scipy.spatial import cKDTree
    d, _ = cKDTree(s["x"]).query(s["x"], k=2)
    return {"nn_min": float(d[:, 1].min()), "v_max": float(np.abs(s["v"]).max())}


def analyse_taylor(s, spec):
    """L/L0 and D/D0 of the rod, both measured as in examples/taylor
    (magisph.analysis.taylor.shape; L0, D0 of the lattice rod at t = 0, the
    first call)."""
    L, D = taylor.shape(s["x"], float(spec["vars"]["dx"]))
    L0, D0 = spec.setdefault("_shape0", (L, D))
    return {"L_over_L0": L / L0, "D_over_D0": D / D0}


def analyse_failure(s, spec):
    """The failed atoms (damage 1): how many, the lowest pressure and the
    largest deviatoric stress component among them (a failed atom carries
    no tension: p >= 0 and S = 0; 0 where none has failed); and the lowest
    pressure of all."""
    failed = s["damage"] >= 1.0
    return {"failed": int(failed.sum()), "p_min": float(s["p"].min()),
            "failed_p_min": float(s["p"][failed].min()) if failed.any() else 0.0,
            "failed_s_max": float(np.abs(s["s"][failed]).max()) if failed.any() else 0.0}


def analyse_expansion(s, spec):
    """The outer radius (largest distance from the centre of the atoms) and
    the fastest atom."""
    x = s["x"] - s["x"].mean(axis=0)
    return {"radius": float(np.linalg.norm(x, axis=1).max()), "v_max": float(np.linalg.norm(s["v"], axis=1).max())}


ANALYSE = {"noh": analyse_noh, "clumps": analyse_clumps, "pair": analyse_pair, "taylor": analyse_taylor,
           "failure": analyse_failure, "expansion": analyse_expansion}
EVERY_CHECK = ("clumps", "pair", "taylor", "failure", "expansion")

WORST_MIN = ("rho_min", "cs_min", "e_min", "dt", "nn_min", "failed_p_min", "p_min")
WORST_MAX = ("rho_max", "nn_max", "paired", "neighbours_max", "v_max", "length_max", "failed", "failed_s_max",
             "radius")


def broken(inv, spec):
    why = []
    if not inv["finite"] or inv["bad_atom"]:
        why.append(f"bad state: {inv['bad_atom']}")
    if abs(inv["energy_drift"]) > spec["energy_bound"]:
        why.append(f"energy drift {inv['energy_drift']:.3g} beyond {spec['energy_bound']}")
    if inv["momentum_drift"] > 1e-10:
        why.append(f"momentum drift {inv['momentum_drift']:.3g}")
    if spec.get("cs_positive") and not inv["cs_min"] > 0.0:
        why.append(f"sound speed {inv['cs_min']:.3g} not positive")
    if inv.get("failed_p_min", 0.0) < 0.0 or inv.get("failed_s_max", 0.0) > 0.0:
        why.append(f"a failed atom carries tension: p {inv['failed_p_min']:.3g}, |S| {inv['failed_s_max']:.3g}")
    if inv["dt"] < spec.get("dtmin", 0.0):
        why.append(f"dt {inv['dt']:.3g} below the floor {spec['dtmin']}")
    return "; ".join(why)


def run_scene(name, every=None, spec=None, history=False):
    """Run one scene, checking every `every` steps; returns its record
    (outcome, the worst value of each invariant, the analyses, wall time)."""
    spec = dict(SCENES[name] if spec is None else spec)
    every = every or spec.get("every", 10)
    lmp = env.lammps_instance()
    t0 = time.time()
    out = {"scene": name, "checks": 0, "natoms0": None}
    hist = []
    last = None
    try:
        BUILD[spec["build"]](lmp, spec)
        g0 = totals(lmp)
        inv, s = invariants(lmp, g0, spec)
        out["natoms0"] = inv["natoms"]
        out["dt0"] = inv["dt"]
        if spec.get("analyse") in EVERY_CHECK:
            out["initial"] = ANALYSE[spec["analyse"]](s, spec)
        worst = None
        while True:
            lmp.command(f"run {every}")
            inv, s = invariants(lmp, g0, spec)
            if spec.get("analyse") in EVERY_CHECK:
                inv.update(ANALYSE[spec["analyse"]](s, spec))
            out["checks"] += 1
            if "half" not in out and inv["time"] >= 0.5 * spec["T"]:
                out["half"] = dict(inv)         # the first check past half the end time
            last = inv
            if history:
                hist.append(inv)
            end = inv["time"] >= spec["T"] * (1 - 1e-12)
            if worst is None:
                worst = dict(inv)
            else:
                for k, val in inv.items():
                    if k == "dt" and end:
                        continue        # tstop shortens the last step
                    if k in WORST_MIN:
                        worst[k] = min(worst[k], val)
                    elif k in WORST_MAX:
                        worst[k] = max(worst[k], val)
                    elif k.endswith("drift") or k.startswith("symmetry"):
                        worst[k] = max(worst[k], val, key=abs)
                    else:
                        worst[k] = val
            why = broken(inv, spec)
            if why and "broken" not in out:
                out["broken"] = f"invariant broken at t = {inv['time']:.4g}: {why}"
                out["broken_check"] = dict(inv)
                if not spec.get("run_through"):
                    out["outcome"] = out["broken"]
                    break
            if end:
                out["outcome"] = "completed" if "broken" not in out else out["broken"] + "; ran on to the end"
                break
        out.update(worst)
        if spec.get("analyse") == "noh":
            out.update(analyse_noh(s, spec))
        if spec.get("analyse") in EVERY_CHECK:
            out["final"] = ANALYSE[spec["analyse"]](s, spec)
            out["final"]["ke_over_ke0"] = last["ke_over_ke0"]
    except Exception as exc:  # a LAMMPS error is an outcome, reported
        out["outcome"] = (out["broken"] + "; then " if "broken" in out else "") + f"LAMMPS error: {exc}"
        if last is not None:
            out["last_check"] = last
            out.update({k: v for k, v in last.items() if k not in out})
    finally:
        lmp.close()
    out["wall_s"] = time.time() - t0
    if history:
        out["history"] = hist
    return out


def line(r):
    f = lambda k: r.get(k, float("nan"))  # noqa: E731
    extra = ""
    for k in ("symmetry_momentum", "shell_scatter_max", "shell_scatter_mean", "shell_rho_mean",
              "neighbours_max", "nn_min", "paired", "length_max", "natoms", "failed", "failed_p_min",
              "failed_s_max", "radius", "ke_over_e0"):
        if k in r:
            extra += f", {k} {r[k]:.3g}"
    if "final" in r:
        extra += ", final " + " ".join(f"{k} {v:.4g}" for k, v in r["final"].items())
    if "half" in r and "L_over_L0" in r["half"]:
        extra += f", at t {r['half']['time']:.4g}: L/L0 {r['half']['L_over_L0']:.4g} D/D0 {r['half']['D_over_D0']:.4g}"
    return (f"{r['scene']}: {r['outcome']}; checks {r['checks']}, t {f('time'):.4g}, min rho {f('rho_min'):.3g}, "
            f"max rho {f('rho_max'):.3g}, min e {f('e_min'):.3g}, energy drift {f('energy_drift'):.2e}, "
            f"momentum drift {f('momentum_drift'):.2e}, min dt {f('dt'):.3g} (dt0 {f('dt0'):.3g}){extra}, "
            f"{r['wall_s']:.1f} s")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenes", nargs="*", default=list(SCENES))
    ap.add_argument("--every", type=int, default=None, help="steps between checks (default: the scene's, 10)")
    ap.add_argument("--out", type=Path, default=Path("runs/stability"))
    ap.add_argument("--list", action="store_true")
    args = ap.parse_args(argv)
    if args.list:
        print("\n".join(SCENES))
        return
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / "stability.json"
    old = {r["scene"]: r for r in json.loads(path.read_text())} if path.exists() else {}
    for name in args.scenes:
        r = run_scene(name, args.every)
        old[name] = r
        print(line(r), flush=True)
        path.write_text(json.dumps(list(old.values()), indent=1))


if __name__ == "__main__":
    main()
