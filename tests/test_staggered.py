"""fix magi/leapfrog scheme staggered: the time-centred step of the
updated-Lagrangian solver (src/pair_magi_stagger.cpp; issue 17).

rho, e and S advance at the step's force with the half-step velocities (a
midpoint pass of the solver's own pair terms), so the leap-frog of x and S
is Stormer-Verlet: the inviscid free block of tests/test_total_lagrangian.py
keeps its energy bounded over many periods, where the default scheme's
predictor-corrector grows it; the error falls as dt^2, momentum is kept to
round-off, runs continue exactly, 2 ranks agree with 1, a smooth nonlinear
1-D wave converges at second order, and the options the step does not
support stop with their names.
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import continuation_runs, serial_and_two_ranks
from magisph import env
from test_solver_1d import final_state, L as L1D
from test_total_lagrangian import BLOCK, VIBRATE, owned

KE0 = 0.5 * 48 * 0.01**2    # the block's initial kinetic energy


def ul_block(inst, visc="off", strength="strength elastic shear 0.5", nx=8, ny=6):
    """The free 2-D block of tests/test_total_lagrangian.py, updated-Lagrangian."""
    inst.commands_string(BLOCK.format(nx=nx, ny=ny, h=1.3, visc=visc, hg="", c0=1.0, strength=strength, skin=0.4)
                         .replace("formulation total ", ""))


def energy_series(cfl, scheme, times):
    """|E(t) - E(0)| / KE(0) and the largest momentum change of the inviscid
    block at the given times (guard off: the centred scheme grows)."""
    inst = env.lammps_instance()
    try:
        ul_block(inst)
        inst.commands_string(VIBRATE.format(cfl=cfl).replace("account no", f"account no guard off scheme {scheme}"))
        inst.command("run 0")
        g0 = [inst.extract_compute("g", 0, 1)[k] for k in (2, 3, 4)]
        errs, dp = [], 0.0
        for t in times:
            inst.command(f"magi/run {t}")
            g = [inst.extract_compute("g", 0, 1)[k] for k in (2, 3, 4)]
            errs.append(abs(g[0] - g0[0]) / KE0)
            dp = max(dp, abs(g[1] - g0[1]), abs(g[2] - g0[2]))
        return np.array(errs), dp
    finally:
        inst.close()


def test_inviscid_block_energy_bounded_second_order_momentum():
    """Viscosity off, about 20 periods of the block's lowest modes: the
    energy error stays bounded (its level over t = 80-150 is that of
    t = 10-30) and falls as dt^2 (cfl 0.3 -> 0.15); momentum to round-off.
    The centred scheme on the same block grows (measured in these chunks
    of 10 time units at cfl 0.3: 1.3e-3 at t = 10, 2.7e-2 at t = 60)."""
    times = list(range(10, 151, 10))
    a, pa = energy_series(0.3, "staggered", times)
    b, pb = energy_series(0.15, "staggered", times)
    assert a.max() < 2e-3, a                          # measured 9.1e-4
    assert a[7:].max() < 1.5 * a[:3].max(), a         # no growth from t = 10-30 to 80-150
    assert 0.15 < b.max() / a.max() < 0.35, (a, b)   # dt^2: measured 0.26
    assert max(pa, pb) < 1e-15
    c, _ = energy_series(0.3, "centred", times[:6])
    assert c[-1] > 10 * c[0] and c[-1] > 20 * a.max(), c


def test_energy_guard_balance_holds():
    """With viscosity and the guard on its default tolerance, the guard's
    drift stays small (its balance reads the force loop's rates at the
    velocities that force saw) and falls with the step."""
    drift = []
    for cfl in (0.3, 0.15):
        inst = env.lammps_instance()
        ul_block(inst, visc="0.5 1.0 0.1")
        inst.commands_string(VIBRATE.format(cfl=cfl).replace("account no", "account no scheme staggered"))
        inst.command("magi/run 20")
        drift.append(abs(inst.extract_fix("step", 0, 1, 4)))
        inst.close()
    assert drift[0] < 1e-3 and drift[1] < 0.35 * drift[0], drift


@pytest.mark.parametrize("scheme", ["centred", "staggered"])
def test_time_convergence_second_order(scheme):
    """The smooth nonlinear 1-D wave of tests/test_solver_1d.py (Mie-
    Grueneisen, shear 0.75, amplitude 0.02): the error against a fine-step
    reference falls as dt^2 in both schemes; the staggered one's is the
    smaller (measured 2.8 times)."""
    tstop = L1D / np.sqrt(2.0) / 8.0
    ref = final_state(0.0125, "centred", tstop)
    errs = {}
    for sch in ("centred", scheme):
        errs[sch] = []
        for cfl in (0.4, 0.2, 0.1):
            st = final_state(cfl, sch, tstop)
            errs[sch].append(max(np.abs(st["rho"] - ref["rho"]).max() / 0.02,
                                 np.abs(st["v"][:, 0] - ref["v"][:, 0]).max() / 0.02))
    e = errs[scheme]
    rates = [np.log2(e[k] / e[k + 1]) for k in range(2)]
    assert all(abs(r - 2.0) < 0.3 for r in rates), (e, rates)
    if scheme == "staggered":
        assert all(s < 0.6 * c for s, c in zip(e, errs["centred"])), errs


def final(inst):
    return np.hstack([owned(inst, "x"), owned(inst, "v"), owned(inst, "rho")[:, None], owned(inst, "e")[:, None],
                      owned(inst, "s")])


def test_continuation_exact(lmp, tmp_path):
    """run N + run N = run 2N, and write_restart after N, read_restart and
    run N, to round-off: rho, e and S carry no offsets (the pair advanced
    them), v its offset as in the centred scheme."""
    def setup(inst):
        ul_block(inst, visc="0.5 1.0 0.1", strength="strength elastic/plastic shear 0.5 yield 2e-3")
        inst.commands_string(VIBRATE.format(cfl=0.3).replace("account no", "account no scheme staggered"))

    ref, split, restarted, _ = continuation_runs(lmp, setup, final, tmp_path / "st.restart",
                                                 "fix step all magi/leapfrog cfl 0.3 account no scheme staggered")
    scale = np.abs(ref).max(axis=0) + 1e-300
    assert np.abs(ref[:, 3:5]).max() > 1e-3    # it moved
    assert np.abs(split - ref).max() < 1e-13 * scale.max()
    assert (np.abs(restarted - ref) / scale).max() < 1e-12


def test_two_ranks_agree_with_one(tmp_path):
    """Serial and 2 MPI ranks (the midpoint pass across the cut: the
    ghosts' half-step velocities and midpoint state by communication, their
    shares of the rates back by the reverse one) agree to round-off."""
    script = BLOCK.format(nx=12, ny=6, h=1.3, visc="0.5 1.0 0.1", hg="", c0=1.0,
                          strength="strength elastic shear 0.5", skin=0.4).replace("formulation total ", "") \
        + VIBRATE.format(cfl=0.3).replace("account no", "account no scheme staggered") + """
write_dump all custom start.dump id x y modify format float %.17g
run 400
write_dump all custom final.dump id x y vx vy modify format float %.17g
"""
    def by_site(path):
        # by lattice site (the atom IDs of create_atoms depend on the ranks)
        a0 = np.loadtxt(path.parent / "start.dump", skiprows=9)
        a = np.loadtxt(path, skiprows=9)
        site = {int(r[0]): (r[1], r[2]) for r in a0}
        a[:, 0] = [site[int(i)][0] * 100 + site[int(i)][1] for i in a[:, 0]]
        return a[np.argsort(a[:, 0])]

    one, two, _ = serial_and_two_ranks(script.replace("boundary s s p", "boundary s s p\nprocessors * 1 1"),
                                       tmp_path, "final.dump", by_site)
    out = {1: one, 2: two}
    assert np.array_equal(out[1][:, 0], out[2][:, 0])
    assert np.abs(out[1][:, 1:3] - out[2][:, 1:3]).max() < 1e-12
    assert np.abs(out[1][:, 3:] - out[2][:, 3:]).max() < 1e-11 * np.abs(out[1][:, 3:]).max()
    assert np.abs(out[1][:, 3:]).max() > 1e-3    # it moved


@pytest.mark.parametrize("pair_words,fix_words,expect", [
    ("formulation total", "", "scheme staggered with formulation total"),
    ("density summation", "", "scheme staggered with density summation"),
    ("smoothing density", "", "scheme staggered with smoothing density"),
    ("gradient corrected", "", "scheme staggered with gradient corrected"),
    ("", "activity on", "scheme staggered with activity on"),
])
def test_refused_options(lmp, pair_words, fix_words, expect):
    """What the step does not support stops at init with its name."""
    lmp.commands_string(BLOCK.format(nx=4, ny=4, h=1.3, visc="off", hg=pair_words, c0=1.0,
                                     strength="strength elastic shear 0.5", skin=0.4)
                        .replace("formulation total ", ""))
    lmp.command(f"fix step all magi/leapfrog scheme staggered {fix_words} account no")
    with pytest.raises(Exception) as ex:
        lmp.command("run 1")
    assert expect in str(ex.value)


def test_refused_riemann(lmp):
    """viscosity riemann (a gas here: with strength it needs its contact
    terms at the midpoint) is refused by name."""
    lmp.commands_string(BLOCK.format(nx=4, ny=4, h=1.3, visc="riemann", hg="", c0=1.0, strength="", skin=0.4)
                        .replace("formulation total ", ""))
    lmp.command("fix step all magi/leapfrog scheme staggered account no")
    with pytest.raises(Exception) as ex:
        lmp.command("run 1")
    assert "scheme staggered with viscosity riemann" in str(ex.value)


def test_unknown_scheme_names_staggered(lmp):
    ul_block(lmp)
    with pytest.raises(Exception) as ex:
        lmp.command("fix step all magi/leapfrog scheme heun")
    assert "use centred, report or staggered" in str(ex.value)


def test_omp_threads_agree():
    """pair_style magi/omp: the midpoint pass and the per-atom step on
    package omp's threads; 1 thread bit for bit, 2 threads to round-off."""
    out = {}
    for n in (0, 1, 2):
        inst = env.lammps_instance()
        txt = BLOCK.format(nx=16, ny=8, h=1.3, visc="0.5 1.0 0.1", hg="", c0=1.0,
                           strength="strength elastic shear 0.5", skin=0.4).replace("formulation total ", "")
        if n:
            txt = f"package omp {n}\n" + txt.replace("pair_style magi", "pair_style magi/omp")
        inst.commands_string(txt)
        inst.commands_string(VIBRATE.format(cfl=0.3).replace("account no", "account no scheme staggered"))
        inst.command("run 200")
        out[n] = np.hstack([owned(inst, "x"), owned(inst, "v"), owned(inst, "s")])
        inst.close()
    assert np.array_equal(out[1], out[0])
    assert np.abs(out[2] - out[0]).max() < 1e-13
    assert np.abs(out[0][:, 3:5]).max() > 1e-3    # it moved
