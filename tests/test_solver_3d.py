"""Solver checks in 2-D and 3-D: conservation, objectivity, yield, mirror
planes, MPI and restart."""

from __future__ import annotations

import numpy as np
import pytest

from magisph import env, io
from magisph.materials import ALUMINIUM_TESTS, COPPER_TESTS

import scenes
from conftest import lammps_error, run_lmp
from scenes import AL, CU
from scenes import cubic_lattice as lattice


def globals_(lmp):
    return np.array([lmp.extract_compute("g", 0, 1)[k] for k in range(8)])


# ---------------------------------------------------------------- conservation

def impact_scene(lmp, cfl=0.3):
    """Copper block on an aluminium plate at 5.55 km/s (mm, us, mg units)."""
    dx, h = 0.25, 0.5     # 2 particles per h, as the report (h = 1.2 dx blows up: see docs)
    plate = lattice((8, 8, 3), dx)
    proj = lattice((4, 4, 3), dx, origin=(0.5, 0.5, 0.85))
    x = np.vstack([plate, proj])
    types = np.r_[np.full(len(plate), 2), np.full(len(proj), 1)]
    rho = np.where(types == 1, COPPER_TESTS.rho0, ALUMINIUM_TESTS.rho0)
    v = np.zeros_like(x)
    v[types == 1, 2] = -5.55
    scenes.load(lmp, scenes.header(boundary="s s s"), x=x, types=types, mass=rho * dx ** 3,
                rho=rho, h=h, v=v, box=((0, 2), (0, 2), (0, 2)))
    lmp.commands_string(f"""
        pair_style magi
        pair_coeff 1 1 {CU}
        pair_coeff 2 2 {AL}
        fix step all magi/leapfrog cfl {cfl}
        compute g all magi/global
        thermo_style custom step time c_g[3]
    """)


def test_multimaterial_impact_conserves_momentum_and_energy():
    lmp = env.lammps_instance()
    impact_scene(lmp)
    lmp.command("run 0")
    g0 = globals_(lmp)
    lmp.command("run 60")
    g1 = globals_(lmp)
    lmp.close()
    p0 = abs(g0[5])
    assert p0 > 1.0
    # momentum to round-off: each pair force is applied with opposite signs
    assert np.all(np.abs(g1[3:6] - g0[3:6]) < 1e-12 * p0)
    # a strong shock formed: kinetic energy became internal energy
    assert g1[1] - g0[1] > 0.2 * g0[0]
    # total energy to time-integration error
    assert abs(g1[2] - g0[2]) < 5e-3 * g0[0]


def gas_wave_energy_error(cfl):
    n = 8
    x = lattice((n, n, n), 1.0)
    v = np.zeros_like(x)
    v[:, 0] = 0.1 * np.sin(2 * np.pi * x[:, 0] / n)
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(boundary="p p p"), x=x, mass=1.0, rho=1.0, e=1.0, h=1.2, v=v,
                box=((0, n), (0, n), (0, n)))
    lmp.commands_string(f"""
        pair_style magi viscosity 0.5 1.0 0.1 wallheat 0.5 1.0
        pair_coeff 1 1 eos ideal/gas 1.6667
        fix step all magi/leapfrog cfl {cfl} tstop 20.0
        compute g all magi/global
        thermo_style custom step time c_g[3]
        run 0
    """)
    g0 = globals_(lmp)
    lmp.command("run 10000")
    g1 = globals_(lmp)
    lmp.close()
    return abs(g1[2] - g0[2]) / g0[0], g1[1] - g0[1]


def test_energy_conserved_with_viscosity_and_wall_heating():
    # measured: |dE|/KE0 = 3.8e-2, 4.9e-3, 5.7e-4, 5.7e-5 at cfl 0.4, 0.2, 0.1, 0.05
    err1, heat = gas_wave_energy_error(0.1)
    err2, _ = gas_wave_energy_error(0.05)
    assert heat > 0.5          # viscosity and heat conduction turned most KE into heat
    assert err1 < 1e-3         # relative to the initial kinetic energy
    assert err1 / err2 > 3.0   # and it is time-integration error: dt^2 or better


# ---------------------------------------------------------------- strength

def test_jaumann_objectivity_in_rigid_rotation():
    """A pre-stressed spinning block keeps S = Q S0 Q^T in its interior.
    Nothing holds the block together against the centrifugal motion, so the
    particles fly straight on: x = (I + t W) x0, whose polar rotation (and the
    time integral of the spin skew(L)) is atan(w t), not w t. G is tiny, so
    the stretching part of that motion adds no stress."""
    n, dx, h, w, T = 12, 1.0, 2.0, 0.1, 5.0
    x = lattice((n, n, n), dx)
    c = x.mean(axis=0)
    v = np.zeros_like(x)
    v[:, 0] = -w * (x[:, 1] - c[1])
    v[:, 1] = w * (x[:, 0] - c[0])
    s0 = np.array([0.02, -0.005, -0.015, 0.01, 0.004, -0.006])
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(boundary="s s s"), x=x, mass=1.0, rho=1.0, h=h, v=v, s=s0,
                box=((0, n), (0, n), (0, n)))
    lmp.commands_string(f"""
        pair_style magi viscosity off
        pair_coeff 1 1 eos linear rho0 1.0 c0 0.02 strength elastic shear 1e-6
        fix step all magi/leapfrog cfl 0.3 tstop {T} dtmax 0.05
        run 100000
    """)
    st = scenes.state(lmp)
    lmp.close()
    angle = np.arctan(w * T)
    ct, sn = np.cos(angle), np.sin(angle)
    Q = np.array([[ct, -sn, 0], [sn, ct, 0], [0, 0, 1]])
    S0 = np.array([[s0[0], s0[3], s0[4]], [s0[3], s0[1], s0[5]], [s0[4], s0[5], s0[2]]])
    R = Q @ S0 @ Q.T
    want = np.array([R[0, 0], R[1, 1], R[2, 2], R[0, 1], R[0, 2], R[1, 2]])
    x0 = lattice((n, n, n), dx)
    inner = np.all(np.abs(x0 - c) < 1.6, axis=1)
    assert inner.sum() >= 27
    err = np.abs(st["s"][inner] - want).max() / np.abs(s0).max()
    assert err < 0.01, err
    # without the rotation terms S would have stayed S0: the test can tell
    assert np.abs(want - s0).max() / np.abs(s0).max() > 0.3


def test_uniaxial_strain_yields_at_y0():
    """Homogeneous uniaxial compression of a periodic elastic-plastic block:
    S_xx grows as (4/3) G strain until the von Mises stress reaches Y0,
    then sigma_yy - sigma_xx = Y0 (= S_yy - S_xx) and plastic strain grows."""
    n, dx, G, Y, rate = 6, 1.0, 1.0, 0.01, -1e-3
    x = lattice((n, n, n), dx)
    v = np.zeros_like(x)
    v[:, 0] = rate * (x[:, 0] - n / 2)
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(boundary="p p p"), x=x, mass=1.0, rho=1.0, h=2.0, v=v,
                box=((0, n), (0, n), (0, n)))
    lmp.commands_string(f"""
        pair_style magi viscosity off
        pair_coeff 1 1 eos linear rho0 1.0 c0 1.0 strength elastic/plastic shear {G} yield {Y}
        fix squeeze all deform 1 x erate {rate} remap v
        fix step all magi/leapfrog cfl 0.3 tstop 2.0
        run 100
    """)
    early = scenes.state(lmp)
    t_early = lmp.get_thermo("time")
    lmp.command("unfix step")
    lmp.command("fix step all magi/leapfrog cfl 0.3 tstop 10.0")
    lmp.command("run 100")
    late = scenes.state(lmp)
    lmp.close()
    strain = -np.expm1(rate * t_early)   # compressive engineering strain ~ |rate| t
    sxx = early["s"][:, 0]
    assert np.allclose(sxx, -(4.0 / 3.0) * G * strain, rtol=0.02)
    assert np.all(early["epsp"] == 0.0)
    s = late["s"]
    seq = np.sqrt(1.5 * (s[:, :3] ** 2).sum(1) + 3.0 * (s[:, 3:] ** 2).sum(1))
    assert np.allclose(seq, Y, rtol=1e-12)
    assert np.allclose(s[:, 1] - s[:, 0], Y, rtol=1e-9)
    assert np.all(late["epsp"] > 0.0)


# ---------------------------------------------------------------- mirrors, MPI, restart

BLAST_MATERIAL = "eos mie/gruneisen rho0 1.0 c0 1.0 s 1.5 gamma 1.5 strength elastic/plastic shear 0.3 yield 0.05"


def blast_2d(full: bool, n=10, dx=1.0):
    """2-D solid with a hot spot at the origin; the full square, or the
    quarter x, y > 0 with two mirror planes."""
    if full:
        x = lattice((2 * n, 2 * n, 1), dx, origin=(-n * dx, -n * dx, 0), dim=2)
    else:
        x = lattice((n, n, 1), dx, dim=2)
    r2 = (x[:, 0] ** 2 + x[:, 1] ** 2) / 9.0
    e = 0.2 * np.exp(-r2)
    v = np.zeros_like(x)
    v[:, 0] = 0.05 * np.sin(0.3 * x[:, 0]) * np.cos(0.2 * x[:, 1])   # odd in x, even in y
    v[:, 1] = 0.03 * np.cos(0.25 * x[:, 0]) * np.sin(0.4 * x[:, 1])
    L = n * dx + 3.0
    box = ((-L, L), (-L, L), (-0.5, 0.5)) if full else ((0.0, L), (0.0, L), (-0.5, 0.5))
    return x, e, v, box


def blast_commands(full: bool, pair: str = "") -> str:
    mirror = "" if full else "fix walls all magi/mirror xlo EDGE ylo EDGE"
    return f"""
        pair_style magi {pair} wallheat 0.5 1.0
        pair_coeff 1 1 {BLAST_MATERIAL}
        {mirror}
        fix step all magi/leapfrog cfl 0.3
    """


def load_blast(lmp, full, pair=""):
    x, e, v, box = blast_2d(full)
    b = "s s p" if full else "fs fs p"
    scenes.load(lmp, scenes.header(dimension=2, boundary=b), x=x,
                mass=1.0, rho=1.0, e=e, h=1.5, v=v, box=box)
    lmp.commands_string(blast_commands(full, pair))


@pytest.mark.parametrize("pair", ["", "artificial/stress 0.5 4"])
def test_quarter_with_two_mirror_planes_equals_full_domain(pair):
    # with the artificial stress too: an image carries its particle's R
    # reflected as S is
    full = env.lammps_instance()
    load_blast(full, True, pair)
    full.command("run 40")
    sf = scenes.state(full)
    full.close()
    quarter = env.lammps_instance()
    load_blast(quarter, False, pair)
    quarter.command("run 40")
    sq = scenes.state(quarter)
    quarter.close()
    # quarter particle k starts where full-domain particle m(k) starts
    x0f, _, _, _ = blast_2d(True)
    x0q, _, _, _ = blast_2d(False)
    key = lambda p: tuple(np.round(p[:2], 6))
    where = {key(p): i for i, p in enumerate(x0f)}
    m = np.array([where[key(p)] for p in x0q])
    assert np.abs(sq["x"] - sf["x"][m]).max() < 1e-10
    assert np.abs(sq["v"] - sf["v"][m]).max() < 1e-10
    for name in ("rho", "e", "s"):
        scale = np.abs(sf[name]).max()
        assert np.abs(sq[name] - sf[name][m]).max() < 1e-10 * scale, name
    assert np.abs(sf["s"][:, 3]).max() > 1e-4       # shear stress was part of it
    if pair:
        # the artificial stress took part (the release puts the solid in tension)
        plain = env.lammps_instance()
        load_blast(plain, True)
        plain.command("run 40")
        sp = scenes.state(plain)
        plain.close()
        assert np.abs(sp["v"] - sf["v"]).max() > 1e-6 * np.abs(sf["v"]).max()


def dump_script(tmp_path, nsteps, restart=None, read=None, every=None):
    """Input script for the quarter blast: fresh or from a restart file."""
    x, e, v, box = blast_2d(False)
    if read is None:
        scenes.write_data(tmp_path / "blast.data", x=x, mass=1.0, rho=1.0, e=e, h=1.5, v=v, box=box)
        head = scenes.header(dimension=2, boundary="fs fs p")
        head += f"\nread_data {tmp_path / 'blast.data'}\n" + blast_commands(False)
    else:
        head = f"read_restart {read}\nfix walls all magi/mirror xlo EDGE ylo EDGE\n" \
               "fix step all magi/leapfrog cfl 0.3\n"
    tail = f"restart {every} {every_file(tmp_path)}\n" if every else ""
    tail += f"run {nsteps}\n"
    if restart:
        tail += f"write_restart {restart}\n"
    tail += ("compute q all property/atom rho e sxx syy szz sxy\n"
             "dump d all custom 1 final.dump id x y vx vy c_q[*]\n"
             "dump_modify d sort id format float %.17g\nrun 0\n")
    return head + tail


def every_file(tmp_path):
    return tmp_path / "periodic.*.restart"


@pytest.mark.parametrize("nprocs", [2, 4])
def test_mpi_matches_serial(tmp_path, nprocs):
    """Atoms migrate between ranks (the blast pushes them out) and ghosts
    cross the mirror planes; the result agrees with the serial run to
    round-off (different summation order only)."""
    ref_dir = tmp_path / "np1"
    par_dir = tmp_path / f"np{nprocs}"
    ref_dir.mkdir()
    par_dir.mkdir()
    run_lmp(dump_script(ref_dir, 60), ref_dir)
    out = run_lmp(dump_script(par_dir, 60), par_dir, np_=nprocs).stdout
    assert f"{nprocs} by 1 by 1" in out or f"1 by {nprocs} by 1" in out or "2 by 2 by 1" in out
    a, b = io.dump_array(ref_dir / "final.dump"), io.dump_array(par_dir / "final.dump")
    assert a.shape == b.shape
    scale = np.abs(a).max(axis=0) + 1e-300
    assert np.all(np.abs(a - b).max(axis=0) <= 1e-9 * scale)


def test_restart_continues_exactly(tmp_path):
    """run 2N equals run N, write_restart, read_restart, run N (to round-off:
    the restarted run rebuilds neighbor lists, so sums run in another order)."""
    one, two = tmp_path / "one", tmp_path / "two"
    one.mkdir()
    two.mkdir()
    run_lmp(dump_script(one, 60), one)
    run_lmp(dump_script(two, 30, restart=two / "half.restart"), two)
    (two / "final.dump").unlink()
    run_lmp(dump_script(two, 30, read=two / "half.restart"), two)
    a, b = io.dump_array(one / "final.dump"), io.dump_array(two / "final.dump")
    scale = np.abs(a).max(axis=0) + 1e-300
    assert np.all(np.abs(a - b).max(axis=0) <= 1e-10 * scale)
    log = (two / "log.lammps").read_text()
    assert "pair_style magi" not in log.split("read_restart")[1].split("run")[0]


def test_periodic_restart_mid_run_continues_exactly(tmp_path):
    """A restart file written by the restart command in the middle of a run
    continues that run to round-off as well."""
    one, two = tmp_path / "one", tmp_path / "two"
    one.mkdir()
    two.mkdir()
    run_lmp(dump_script(one, 60, every=20), one)
    run_lmp(dump_script(two, 20, read=one / "periodic.40.restart"), two)
    a, b = io.dump_array(one / "final.dump"), io.dump_array(two / "final.dump")
    scale = np.abs(a).max(axis=0) + 1e-300
    assert np.all(np.abs(a - b).max(axis=0) <= 1e-10 * scale)


# ---------------------------------------------------------------- bad input

def small_set(lmp):
    x = lattice((3, 3, 3), 1.0)
    scenes.load(lmp, scenes.header(boundary="p p p"), x=x, types=np.r_[np.ones(26, int), 2],
                mass=1.0, rho=1.0, e=1.0, h=1.0, box=((0, 3), (0, 3), (0, 3)))


GAS = "pair_coeff * * eos ideal/gas 1.4\n"
BAD_SOLVER_INPUT = [
    ("pair_style magi bogus 1", r"unknown keyword bogus"),
    ("pair_style magi density cheese", r"unknown density form cheese"),
    ("pair_style magi viscosity 0.5 1.0", r"viscosity needs alpha beta eps"),
    ("pair_style magi viscosity -1 1 0.1", r"alpha = -1 must be >= 0"),
    ("pair_style magi kernel gauss", r"unknown kernel gauss"),
    ("pair_style magi wallheat 0.5", r"wallheat needs g1 g2, or off"),
    ("pair_style magi wallheat -1 1", r"wallheat g1 = -1 must be >= 0"),
    ("pair_style magi wallheat 0.5 1 eps", r"wallheat eps needs a value"),
    ("pair_style magi wallheat 0.5 1 eps 0", r"wallheat eps = 0 must be > 0"),
    ("pair_style magi\n" + GAS + "fix s all magi/leapfrog wallheat 0.5 1.0",
     r"wallheat goes on pair_style magi: pair_style magi ... wallheat G1 G2"),
    ("pair_style magi artificial/stress 0.3", r"artificial/stress needs eps n, or off"),
    ("pair_style magi\npair_coeff * * eos linear rho0 1 c0 1 strength johnson/cook shear 1 a 1 b 1 n 0.3 c 0.1 m 1 "
     "tmelt 2 troom 1 cv 1", r"strength johnson/cook needs epsdot0"),
    ("pair_style magi\npair_coeff * * eos linear rho0 1 c0 1 strength johnson/cook shear 1 a 1 b 1 n 0.3 c 0.1 m 1 "
     "tmelt 1 troom 1 cv 1 epsdot0 1", r"tmelt = 1 must be above troom = 1"),
    ("pair_style magi\npair_coeff * * eos linear rho0 1 c0 1 strength johnson/cook shear 1 a 1 b 1 n 0.3 c 0.1 m 1 "
     "tmelt 2 troom 1 cv 1 epsdot0 1 d 3", r"unknown johnson/cook parameter d"),
    ("pair_style magi\npair_coeff * * eos linear rho0 1 c0 1 strength johnson/cook shear 1 a 0 b 1 n 0.3 c 0.1 m 1 "
     "tmelt 2 troom 1 cv 1 epsdot0 1", r"a = 0 must be > 0"),
    ("pair_style magi artificial/stress 0 4", r"artificial/stress eps = 0 must be in \(0, 1\]"),
    ("pair_style magi artificial/stress 0.3 0", r"artificial/stress n = 0 must be an integer in 1..12"),
    ("pair_style magi artificial/stress 0.3 2.5", r"Expected integer parameter"),
    ("pair_style magi\npair_coeff 1 2 eos ideal/gas 1.4", r"materials are per atom type"),
    ("pair_style magi\npair_coeff * * eos ideal/gas 1.0", r"gamma = 1 must be > 1"),
    ("pair_style magi\npair_coeff * * eos ideal/gas", r"missing value for ideal/gas gamma"),
    ("pair_style magi\npair_coeff * * eos steam", r"unknown eos steam"),
    ("pair_style magi\npair_coeff * * eos mie/gruneisen rho0 -1 c0 1 s 1 gamma 1", r"rho0 = -1 must be > 0"),
    ("pair_style magi\npair_coeff * * eos mie/gruneisen rho0 1 c0 0 s 1 gamma 1", r"c0 = 0 must be > 0"),
    ("pair_style magi\npair_coeff * * eos mie/gruneisen rho0 1 c0 1 s 1", r"needs gamma"),
    ("pair_style magi\npair_coeff * * eos linear rho0 1 c0 1 strength elastic/plastic shear 1 yield 0",
     r"yield = 0 must be > 0"),
    ("pair_style magi\npair_coeff * * eos linear rho0 1 c0 1 strength elastic/plastic shear 1",
     r"needs yield"),
    ("pair_style magi\npair_coeff * * eos linear rho0 1 c0 1 strength putty", r"unknown strength putty"),
    ("pair_style magi\npair_coeff * * h -1 eos ideal/gas 1.4", r"h = -1 must be > 0"),
    ("pair_style magi\npair_coeff 1 1 eos ideal/gas 1.4\nrun 0", r"atom type 2 has 1 atoms but no pair_coeff"),
    ("pair_style magi\n" + GAS + "fix s all magi/leapfrog cfl 1.5", r"cfl = 1.5 must be in \(0, 1\]"),
    ("pair_style magi\n" + GAS + "fix s all magi/leapfrog cfl 0", r"cfl = 0 must be in \(0, 1\]"),
    ("pair_style magi\n" + GAS + "fix s all magi/leapfrog tstop -1", r"tstop = -1 must be > 0"),
    ("pair_style magi\n" + GAS + "fix s all magi/leapfrog warp 9", r"unknown keyword warp"),
    ("pair_style magi\n" + GAS + "fix s all magi/leapfrog scheme euler", r"unknown scheme euler"),
    ("pair_style magi\n" + GAS + "fix s all magi/leapfrog signal sound", r"unknown signal sound"),
    ("pair_style zero 1.0\npair_coeff * *\nfix s all magi/leapfrog\nrun 0", r"requires pair_style magi"),
    ("pair_style magi\n" + GAS + "fix m all magi/mirror xlo 0.0", r"needs a non-periodic x boundary"),
]


@pytest.mark.parametrize("setup,message", BAD_SOLVER_INPUT, ids=[m for _, m in BAD_SOLVER_INPUT])
def test_bad_solver_input_gives_clear_error(setup, message):
    import re
    err = lammps_error(setup, setup=small_set)
    assert re.search(message, err), err


def test_unsupported_units_error():
    err = lammps_error("""units metal
        atom_style magi
        region b block 0 2 0 2 0 2
        create_box 1 b
        create_atoms 1 single 1 1 1
        magi/set group all mass 1 rho 1 h 1
        pair_style magi
        pair_coeff * * eos ideal/gas 1.4
        run 0""")
    assert "units metal not supported" in err


@pytest.mark.parametrize("plane,message", [("xlo -1.0", "lies outside the box"),
                                           ("zlo -0.5", "along z in a 2d run")])
def test_mirror_plane_outside_box_or_along_z_in_2d(plane, message):
    err = lammps_error(f"""dimension 2
        boundary f f p
        atom_style magi
        region b block 0 2 0 2 -0.5 0.5
        create_box 1 b
        fix m all magi/mirror {plane}""")
    assert message in err, err


# ---------------------------------------------------------------- options

def test_newton_off_equals_newton_on():
    def run(newton):
        lmp = env.lammps_instance()
        x, e, v, box = blast_2d(True)
        scenes.load(lmp, f"newton {newton}\n" + scenes.header(dimension=2, boundary="s s p"),
                    x=x, mass=1.0, rho=1.0, e=e, h=1.5, v=v, box=box)
        lmp.commands_string(blast_commands(True))
        lmp.command("run 20")
        st = scenes.state(lmp)
        lmp.close()
        return st
    a, b = run("on"), run("off")
    for name in ("x", "v", "rho", "e", "s"):
        scale = np.abs(a[name]).max()
        assert np.abs(a[name] - b[name]).max() <= 1e-11 * scale, name


def test_summation_density_on_lattice_and_with_mirrors():
    """Summation density (eq. 23) gives the lattice density in the interior
    (h = 2 dx: the kernel sum is exact there), less at free surfaces, and a
    mirror plane restores the full value at the plane."""
    n, dx = 10, 1.0
    x = lattice((n, n, 1), dx, dim=2)
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(dimension=2, boundary="fs fs p"), x=x,
                mass=1.0, rho=1.0, e=0.0, h=2.0, box=((0, n + 2.0), (0, n + 2.0), (-0.5, 0.5)))
    lmp.commands_string("""
        pair_style magi density summation viscosity off
        pair_coeff 1 1 eos linear rho0 1.0 c0 1.0
        fix walls all magi/mirror xlo EDGE ylo EDGE
        fix step all magi/leapfrog
        run 0
    """)
    st = scenes.state(lmp)
    lmp.close()
    xs, ys = st["x"][:, 0], st["x"][:, 1]
    # within 4 dx of the mirrored faces and away from the free faces: full density
    inner = (xs < 4) & (ys < 4)
    assert np.allclose(st["rho"][inner], 1.0, atol=2e-3)
    corner_free = (xs > n - 1) & (ys > n - 1)
    assert np.all(st["rho"][corner_free] < 0.6)


def test_atoms_leaving_a_fixed_box_are_removed_and_counted():
    x = lattice((4, 4, 1), 1.0, dim=2)
    v = np.zeros_like(x)
    v[x[:, 0] > 3, 0] = 5.0       # the right column flies out through xhi
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(dimension=2, boundary="f f p"), x=x,
                mass=1.0, rho=1.0, e=0.01, h=1.0, v=v, box=((0, 4.5), (0, 4.0), (-0.5, 0.5)))
    lmp.commands_string("""
        pair_style magi
        pair_coeff 1 1 eos ideal/gas 1.4
        fix step all magi/leapfrog dtmax 0.05
        run 40
    """)
    assert lmp.get_natoms() == 12
    assert lmp.numpy.extract_fix("step", 0, 1, 2) == 4.0
    lmp.close()


def test_density_forms_agree_on_uniform_density():
    """eq. (19) rho_i sum V_j v_ij.gradW and eq. (24) sum m_j v_ij.gradW are
    the same sum where rho_i = rho_j (uniform initial density); they part
    once densities differ."""
    def run(form, nsteps):
        x = lattice((8, 8, 8), 1.0)
        v = np.zeros_like(x)
        v[:, 0] = 0.2 * np.sin(2 * np.pi * x[:, 0] / 8)
        lmp = env.lammps_instance()
        scenes.load(lmp, scenes.header(boundary="p p p"), x=x, mass=1.0, rho=1.0, e=1.0, h=1.2, v=v,
                    box=((0, 8), (0, 8), (0, 8)))
        lmp.commands_string(f"""
            pair_style magi density {form}
            pair_coeff 1 1 eos ideal/gas 1.6667
            fix step all magi/leapfrog scheme report
            run {nsteps}
        """)
        st = scenes.state(lmp)
        lmp.close()
        return st
    a, b = run("continuity", 1), run("continuity/volume", 1)
    assert np.abs(a["rho"] - b["rho"]).max() < 1e-14
    assert np.abs(a["rho"] - 1.0).max() > 1e-4     # density did change
    a, b = run("continuity", 30), run("continuity/volume", 30)
    assert np.abs(a["rho"] - b["rho"]).max() > 1e-8


def cold_implosion_energy_error(signal):
    """2-D cold (e = 0, c = 0) gas converging on two mirror planes, with the
    report's wall heating (its g2 h^2 |div v| conduction is large where the
    flow converges)."""
    x = lattice((30, 30, 1), 1.0, dim=2)
    r = np.hypot(x[:, 0], x[:, 1])
    x, r = x[r < 30], r[r < 30]
    v = np.zeros_like(x)
    v[:, 0], v[:, 1] = -x[:, 0] / r, -x[:, 1] / r
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(dimension=2, boundary="fs fs p"), x=x,
                mass=1.0, rho=1.0, e=0.0, h=1.0, v=v, box=((0, 32), (0, 32), (-0.5, 0.5)))
    lmp.commands_string(f"""
        pair_style magi wallheat 0.5 1.0
        pair_coeff 1 1 eos ideal/gas 1.6666667
        fix walls all magi/mirror xlo EDGE ylo EDGE
        fix step all magi/leapfrog cfl 0.3 signal {signal} tstop 6.0
        compute g all magi/global
        thermo_style custom step c_g[3]
        run 0
    """)
    e0 = lmp.extract_compute("g", 0, 1)[2]
    lmp.command("run 1000")
    e1 = lmp.extract_compute("g", 0, 1)[2]
    lmp.close()
    return abs(e1 / e0 - 1.0)


def test_conduction_step_limit_keeps_a_cold_implosion_stable():
    """With c = 0 the report's CFL step is h/|v|, too long for the heat
    conduction of the converging flow (g2 h^2 |div v| is an explicit
    diffusion): energy grew by 7.6 % and e went below 0 at the centre. The
    fix limits the step to cfl h^2/xi as well: with the report's signal
    speed and with the viscous one the energy stays within 1e-3 (5.7e-5
    and 3e-5 measured)."""
    report, viscous = cold_implosion_energy_error("report"), cold_implosion_energy_error("viscous")
    assert report < 1e-3
    assert viscous < 1e-3
