"""pair_style magi formulation total: the total-Lagrangian SPH solid
(src/pair_magi_tl.cpp, src/physics/total_lagrangian.h; issue 17 item 2).

The deformation gradient of an affine motion is exact at free surfaces,
the density follows rho0/J, the forces and the energy rate conserve
momentum and energy in every evaluation, the total energy of a vibrating
block is kept to the time step's error (second order), runs continue
exactly, 2 ranks agree with 1, the refused combinations stop with their
names, and a reduced clamped beam vibrates closer to Euler-Bernoulli than
the updated-Lagrangian default at the same resolution.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from conftest import continuation_runs, lammps_error, serial_and_two_ranks
from magisph import cli, env, extract_atom, io
from magisph.analysis import beam
from magisph.scene import header

# a free 2-D block, nx x ny particles at spacing 1, rho0 1, c0 1, elastic
BLOCK = header(dimension=2, boundary="s s p") + """
lattice sq 1.0 origin 0.5 0.5 0.0
region box block 0 {nx} 0 {ny} -0.5 0.5 units box
create_box 1 box
create_atoms 1 box
magi/set group all mass 1.0 rho 1.0 e 0.0 h {h}
pair_style magi viscosity {visc} formulation total {hg}
pair_coeff 1 1 eos linear rho0 1.0 c0 {c0} {strength}
neighbor {skin} bin
neigh_modify every 1 delay 0 check yes
"""


def block(lmp, nx=8, ny=6, h=1.3, visc="off", hg="", c0=1.0, strength="strength elastic shear 0.5", skin=0.4):
    lmp.commands_string(BLOCK.format(nx=nx, ny=ny, h=h, visc=visc, hg=hg, c0=c0, strength=strength, skin=skin))


def owned(lmp, name):
    n = lmp.extract_global("nlocal")
    order = np.argsort(lmp.numpy.extract_atom("id")[:n])
    a = lmp.numpy.extract_atom(name)[:n] if name in ("x", "v", "f", "id", "rmass") else extract_atom(lmp, name)
    return np.asarray(a)[order].copy()


def test_affine_stretch_gradient_and_density_exact(lmp):
    """A block in free affine motion v = G X (no stress: c0 tiny, no
    strength) keeps x = (I + t G) X: the corrected F and Fdot are exact at
    every particle, the corner ones included, so the step's velocity
    gradient L = G (I + (t - dt/2) G)^{-1} (at the midpoint of the last
    step, dt the step capped by dtmax) to round-off, and rho = rho0/J to
    round-off: the step sets it from det F."""
    block(lmp, c0=1e-7, strength="")
    Gm = np.array([[0.02, 0.01], [-0.005, -0.01]])
    lmp.commands_string(f"""
variable vx atom {Gm[0, 0]}*x+{Gm[0, 1]}*y
variable vy atom {Gm[1, 0]}*x+{Gm[1, 1]}*y
velocity all set v_vx v_vy 0.0 units box
fix step all magi/leapfrog cfl 0.3 dtmax 0.05 account no
run 100
""")
    t = lmp.get_thermo("time")
    A = np.eye(2) + t * Gm
    x0 = owned(lmp, "x0")[:, :2]
    x = owned(lmp, "x")[:, :2]
    np.testing.assert_allclose(x - x[0], (x0 - x0[0]) @ A.T, rtol=0, atol=1e-9)
    dt = lmp.get_thermo("dt")
    assert dt == 0.05
    Lexp = Gm @ np.linalg.inv(np.eye(2) + (t - 0.5 * dt) * Gm)
    L = owned(lmp, "vgrad").reshape(-1, 3, 3)
    assert np.abs(L[:, :2, :2] - Lexp).max() < 1e-11 * np.abs(Lexp).max()
    assert np.abs(L[:, 2, :]).max() == 0.0 and np.abs(L[:, :, 2]).max() == 0.0
    rho = owned(lmp, "rho")
    J = np.linalg.det(A)
    err = np.abs(rho - 1.0 / J).max()
    assert err < 1e-12 and abs(J - 1.0) > 0.02
    assert np.ptp(rho) < 1e-12


VIBRATE = """
variable vx atom 0.01*sin(PI*y/6.0)
variable vy atom 0.01*cos(PI*x/8.0)
velocity all set v_vx v_vy 0.0 units box
compute g all magi/global
thermo_style custom step time c_g[1] c_g[2] c_g[3] c_g[4] c_g[5]
thermo_modify norm no format float %.17g
fix step all magi/leapfrog cfl {cfl} account no
"""


def energy_drift(cfl, hg="", setup=None):
    """The vibrating free block (the TL block with hg, or setup(inst)) to t
    = 2, 4, 6: the largest |E - E0| / KE0, the largest momentum change,
    and E0."""
    inst = env.lammps_instance()
    try:
        if setup:
            setup(inst)
        else:
            block(inst, hg=hg)
        inst.commands_string(VIBRATE.format(cfl=cfl))
        inst.command("run 0")
        e0 = inst.extract_compute("g", 0, 1)[2]
        p0 = [inst.extract_compute("g", 0, 1)[k] for k in (3, 4)]
        es, ps = [], []
        for _ in range(3):
            inst.command("magi/run $(time+2.0)")
            es.append(inst.extract_compute("g", 0, 1)[2])
            ps.append([inst.extract_compute("g", 0, 1)[k] for k in (3, 4)])
        ke0 = 0.5 * 48 * 0.01**2
        return np.abs(np.array(es) - e0).max() / ke0, np.abs(np.array(ps) - p0).max(), e0
    finally:
        inst.close()


def test_vibrating_block_energy_second_order_and_momentum():
    """Viscosity off: over the first 6 time units (about 1.5 periods of the
    block's lowest modes) the total energy of a vibrating free block is
    kept to the time step's error, which falls at least as dt^2 (cfl 0.3
    -> 0.15: a quarter or less), and the momentum to round-off, with the
    hourglass control on (its work is heat) and off."""
    for hg in ("", "hourglass 0"):
        d1, p1, e0 = energy_drift(0.3, hg)
        d2, p2, _ = energy_drift(0.15, hg)
        assert d1 < 2e-2, hg    # measured 1.1e-2 with the hourglass, 4.6e-3 without
        assert d1 / d2 > 3.5, (hg, d1, d2)
        assert max(p1, p2) < 1e-15


def long_energy_error(cfl, hg):
    """|E(t) - E(0)| / KE(0) of the inviscid block at t = 10, 20, ..., 80
    (one run each, so the step is the CFL one throughout)"""
    inst = env.lammps_instance()
    try:
        block(inst, hg=hg)
        inst.commands_string(VIBRATE.format(cfl=cfl).replace("account no", "account no guard off"))
        inst.command("run 0")
        e0 = inst.extract_compute("g", 0, 1)[2]
        errs = []
        for t in range(10, 81, 10):
            inst.command(f"magi/run {t}")
            errs.append(abs(inst.extract_compute("g", 0, 1)[2] - e0) / (0.5 * 48 * 0.01**2))
        return np.array(errs)
    finally:
        inst.close()


def test_inviscid_block_energy_stays_bounded_over_many_periods():
    """The step of formulation total is time-centred (S from the half-step
    velocities, rho from det F, e from the trapezoidal work): without the
    hourglass control the inviscid block's energy error stays bounded over
    about 20 periods of its lowest modes (no growth from the first tenth of
    the run to the last) and falls as dt^2. The integrator's former
    predictor-corrector on S grew it at every step size (e-folding rates
    1.43 / 0.36 per time unit at cfl 0.3 / 0.15; docs/validation.md). With
    the hourglass control its heat is booked at the velocity estimate: a
    drift that grows with t but falls as dt^3."""
    a, b = long_energy_error(0.3, "hourglass 0"), long_energy_error(0.15, "hourglass 0")
    assert a.max() < 2e-3 and a[-2:].max() < 3 * a[:2].max(), a    # measured 1.3e-3, no trend
    assert 0.15 < b.max() / a.max() < 0.35, (a, b)                   # measured 0.24
    c, d = long_energy_error(0.3, "hourglass 10"), long_energy_error(0.15, "hourglass 10")
    assert c.max() < 2e-2 and d.max() < 0.2 * c.max(), (c, d)      # measured 1.0e-2, ratio 0.13


def assert_one_evaluation_balance(lmp, walls=""):
    """On the block already set up in lmp: displace it at random, stress and
    move it, evaluate once; sum f.v + sum m de = 0 to round-off, and sum f
    = 0 to round-off, or, with walls (fix magi/mirror planes), the walls'
    force (not zero)."""
    lmp.commands_string(walls + """
fix step all magi/leapfrog cfl 0.3 account no
run 0
displace_atoms all random 0.12 0.12 0.0 4821 units box
velocity all create 0.01 881 dist gaussian
velocity all set NULL NULL 0.0
magi/set group all rho 1.02 sxx 0.003 sxy -0.002 syy 0.001
run 0
""")
    f, v, m, de = owned(lmp, "f"), owned(lmp, "v"), owned(lmp, "rmass"), owned(lmp, "de")
    fv = np.sum(f * v, axis=1)
    scale = np.abs(fv).sum()
    assert scale > 1e-6
    assert abs(fv.sum() + np.sum(m * de)) < 1e-13 * scale
    if walls:
        assert np.abs(f.sum(axis=0)).max() > 1e-3 * np.abs(f).sum()
    else:
        assert np.abs(f.sum(axis=0)).max() < 1e-14 * np.abs(f).sum()


def test_energy_identity_in_one_evaluation(lmp):
    """sum f.v + sum m de = 0 and sum f = 0 to round-off in one force
    evaluation of a randomly displaced, stressed, moving block, with the
    viscosity and the hourglass control on (total_lagrangian.h TL.5-8)."""
    block(lmp, visc="0.5 1.0 0.1")
    assert_one_evaluation_balance(lmp)


def test_continuation_exact(lmp, tmp_path):
    """run N + run N = run 2N, and write_restart after N then read_restart
    and run N, to round-off (the reference X0, V0, n0 are in the restart
    file, the formulation in the pair's settings)."""
    def setup(inst):
        block(inst, visc="0.5 1.0 0.1")
        inst.commands_string(VIBRATE.format(cfl=0.3))

    def final(inst):
        # x0 last: the restarted run's reference must be the file's
        return np.hstack([owned(inst, "x"), owned(inst, "v"), owned(inst, "rho")[:, None], owned(inst, "s"),
                          owned(inst, "x0")])

    ref, split, restarted, natoms = continuation_runs(lmp, setup, final, tmp_path / "tl.restart",
                                                      "fix step all magi/leapfrog cfl 0.3 account no")
    assert natoms == 48
    x0 = restarted[:, -3:]
    assert np.abs(x0[:, :2] - np.round(x0[:, :2] - 0.5) - 0.5).max() == 0.0    # the lattice sites
    scale = np.abs(ref).max(axis=0) + 1e-300
    assert np.abs(split - ref).max(axis=0).max() < 1e-13 * scale.max()
    assert (np.abs(restarted - ref) / scale).max() < 1e-12


def by_site(path):
    """A dump's rows by reference site (its first two columns X0x, X0y):
    the atom IDs of create_atoms depend on the ranks."""
    a = np.loadtxt(path, skiprows=9)
    return a[np.lexsort((a[:, 1], a[:, 0]))]


def test_two_ranks_agree_with_one(tmp_path):
    """Serial and 2 MPI ranks (the reference pairs across the cut, their
    ghosts' X0, V0, Q and F by communication) agree to round-off."""
    script = BLOCK.format(nx=12, ny=6, h=1.3, visc="0.5 1.0 0.1", hg="", c0=1.0,
                          strength="strength elastic shear 0.5", skin=0.4) + VIBRATE.format(cfl=0.3) + """
compute r all property/atom x0x x0y
run 400
write_dump all custom final.dump c_r[1] c_r[2] x y vx vy modify format float %.17g
"""
    one, two, _ = serial_and_two_ranks(script.replace("boundary s s p", "boundary s s p\nprocessors * 1 1"),
                                       tmp_path, "final.dump", by_site)
    out = {1: one, 2: two}
    assert np.array_equal(out[1][:, :2], out[2][:, :2])
    assert np.abs(out[1][:, 2:4] - out[2][:, 2:4]).max() < 1e-12
    # round-off of the ghosts' sums in another order, relative to |v| ~ 1e-2
    assert np.abs(out[1][:, 4:] - out[2][:, 4:]).max() < 1e-11 * np.abs(out[1][:, 4:]).max()
    assert np.abs(out[1][:, 4:]).max() > 1e-3    # it moved


@pytest.mark.parametrize("words,expect", [
    ("density summation", "formulation total with density summation"),
    ("density continuity/volume", "formulation total with density continuity/volume"),
    ("smoothing density", "formulation total with smoothing density"),
    ("viscosity riemann", "formulation total with viscosity riemann"),
    ("artificial/stress 0.3 4", "formulation total with artificial/stress"),
    ("gradient corrected", "formulation total with gradient corrected"),
    ("viscosity 0.5 1.0 0.1 switch morris", "formulation total with a viscosity switch"),
])
def test_refused_combinations(words, expect):
    msg = lammps_error(BLOCK.format(nx=4, ny=4, h=1.3, visc="0.5 1.0 0.1", hg="", c0=1.0, strength="",
                                    skin=0.4).replace("formulation total", f"formulation total {words}")
                       .replace("viscosity 0.5 1.0 0.1 formulation total viscosity", "formulation total viscosity"))
    assert expect in msg


def test_keyword_errors():
    base = BLOCK.format(nx=4, ny=4, h=1.3, visc="off", hg="", c0=1.0, strength="", skin=0.4)
    assert "unknown formulation lagrange" in lammps_error(base.replace("formulation total", "formulation lagrange"))
    assert "hourglass G = -1 must be in [0, 1000]" in lammps_error(
        base.replace("formulation total", "formulation total hourglass -1"))
    assert "hourglass is an option of formulation total" in lammps_error(
        base.replace("formulation total", "formulation updated hourglass 1"))
    act = base + "fix step all magi/leapfrog cfl 0.3 activity on account no\nrun 0\n"
    assert "formulation total with fix magi/leapfrog activity on" in lammps_error(act)
    rep = base + "fix step all magi/leapfrog cfl 0.3 scheme report account no\nrun 0\n"
    assert "scheme report with pair_style magi formulation total is not supported" in lammps_error(rep)


def test_lost_reference_neighbour_stops_the_run():
    """An atom pulled out of its neighbours' reach (beyond list cutoff
    plus skin) stops the run naming it and the skin."""
    msg = lammps_error(BLOCK.format(nx=6, ny=6, h=1.3, visc="off", hg="", c0=1.0,
                                    strength="strength elastic shear 0.5", skin=0.2) + """
fix step all magi/leapfrog cfl 0.3 account no
run 0
group one id 15
displace_atoms one move 2.5 0.0 0.0 units box
run 1
""")
    assert re.search(r"atom \d+ lost 1 of its \d+ reference neighbours", msg) and "raise the neighbor skin" in msg


# the reduced beam: N = 5 through the thickness, 1.2 theory periods
BEAM_SHORT = {"N": "5", "periods": "1.2", "nframes": "4", "root": "held"}


def beam_period_error(tmp_path, formulation):
    out = tmp_path / formulation.split()[0]
    cli.run("beam", out, 1, dict(BEAM_SHORT, formulation=formulation), quiet=True)
    v = cli.default_vars(env.examples_dir() / "beam" / "in.beam")
    v.update(BEAM_SHORT)
    th = io.read_thermo(out / "log.beam.lammps")
    return beam.metrics(th, [], v)


def test_reduced_beam_closer_to_theory_than_updated(tmp_path):
    """At N = 5 the TL beam's first-mode period is within 3 % of
    Euler-Bernoulli (measured +1.4 % over 2 periods, +1.5 % at N = 10:
    docs/validation.md "Total-Lagrangian solids"; 3 % is twice that
    spread, not a fit), the UL default's is not (+32 %), and no pair
    closes below 0.7 dx (measured 0.99)."""
    tl = beam_period_error(tmp_path, "total")
    ul = beam_period_error(tmp_path, "updated")
    assert abs(tl["period_error"]) < 0.03
    assert ul["period_error"] > 0.2
    assert tl["closest_pair_min"] > 0.7


def test_hourglass_stiffness_in_the_time_step(tmp_path):
    """The CFL law knows the hourglass term (total_lagrangian.h TL.9): at
    hourglass 10 the signal speed is c x sqrt(1 + k G) = c x 2.08 (k = 0.334
    on the square lattice at h = 1.5 dx), and the reduced beam at N = 4
    runs 1.2 periods at cfl 0.3 (it stopped on the energy guard at t = 24
    when the step knew only c), within 2 % of Euler-Bernoulli (measured
    +0.44 %), energy error 1e-7, no pairing."""
    v = dict(BEAM_SHORT, N="4", formulation="total hourglass 10", cfl="0.3")
    out = tmp_path / "hg10"
    cli.run("beam", out, 1, v, quiet=True)
    log = (out / "log.beam.lammps").read_text()
    fac = float(re.search(r"hourglass 10 stiffens the CFL signal speed to c x ([0-9.]+)", log).group(1))
    assert abs(fac - np.sqrt(1 + 10 * 0.334)) < 0.01
    th = io.read_thermo(out / "log.beam.lammps")
    # the step: cfl h / (c fac + |v|), c = sqrt(1 + 4G/3), h = 1.5 dx
    dt0 = th["Dt"][0]
    assert abs(dt0 - 0.3 * 1.5 * 0.25 / (np.sqrt(1 + 4 * 0.5 / 3) * fac)) < 0.02 * dt0
    allv = cli.default_vars(env.examples_dir() / "beam" / "in.beam")
    allv.update(v)
    m = beam.metrics(th, [], allv)
    assert m["periods_reached"] > 1.19
    assert abs(m["period_error"]) < 0.02
    assert m["energy_error_max"] < 1e-5
    assert m["closest_pair_min"] > 0.7


def test_stretched_bar_stays_a_lattice_at_h_1p2_dx():
    """The free bar of tests/test_stability.py (24 x 4 x 4, v = 0.2 (x -
    xc)/xc) at h = 1.2 dx, where the updated form pairs up (nearest
    neighbour 0.38 dx, energy out of its bound, no spring-back): with
    formulation total it stays a lattice (nearest neighbour >= 0.7 dx;
    0.86), keeps its energy within 1e-3 (4.9e-4), springs back past rest
    with its elastic energy back as motion (KE/KE0 0.95), and stretches as
    the first axial mode of a thin bar does: the linear velocity puts
    8 v/pi^2 into it, so Delta L = 16 v L / (pi^3 c_bar), c_bar = sqrt(E/rho)
    = sqrt(9/7), L = 24: 2.18 (measured 2.16; the updated form at h = 2 dx
    3.9, soft)."""
    import scenes
    r = scenes.tension(1.2, pair="formulation total")
    assert r["finite"] and r["bad_atom"] is None and r["momentum_drift"] < 1e-10, r
    assert r["outcome"] == "completed" and abs(r["energy_drift"]) < 1e-3, r
    assert r["nn_min"] > 0.7, r
    stretch = r["length_max"] - r["initial"]["length"]
    assert abs(stretch / (16 * 0.2 * 24 / (np.pi**3 * np.sqrt(9 / 7))) - 1) < 0.05, stretch
    assert r["final"]["length"] < r["initial"]["length"], r["final"]
    assert max(x["ke_over_ke0"] for x in r["history"] if x["time"] > 20.0) > 0.5
