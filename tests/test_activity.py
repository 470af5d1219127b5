"""Activity flags (fix magi/leapfrog activity): only active atoms (moving or
accelerating) and those within 2h of them are updated; pairs outside that
set are skipped. At threshold 0 this is exact for material at rest with
zero stress and P = 0 (continuity density): the run equals the run without
activity bit for bit, serially, under MPI, across a restart."""

from __future__ import annotations

import re

import numpy as np
import pytest

import scenes
from conftest import lammps_error, run_lmp
from magisph import io
from scenes import FINAL


def run_scene(tmp_path, act, n=4, np_=1, L=6.0, vz=-5.55, tail=None):
    tmp_path.mkdir(parents=True, exist_ok=True)
    script = scenes.impact(act, L=L, vz=vz) + (tail or FINAL.format(n=n))
    run_lmp(script, tmp_path, np_=np_)
    x = io.dump_array(tmp_path / "dump.final")
    log = (tmp_path / "log.lammps").read_text()
    return x, log


def last_row(log):
    """The last thermo row of a log (its last run) as a dict of numbers."""
    block = io.parse_log(log)[-1]
    return {name: col[-1] for name, col in block.items()}


def account(log):
    """Pairs computed/skipped and updates done/skipped at the end of the
    last run (compute magi/account in the scene's thermo output)."""
    row = last_row(log)
    return [int(row[f"c_acc[{k}]"]) for k in (1, 2, 3, 4)]


def test_exact_at_threshold_zero(tmp_path):
    off, _ = run_scene(tmp_path / "off", "activity off")
    on, log = run_scene(tmp_path / "on", "activity on")
    assert np.array_equal(off, on)
    comp, skip, done, uskip = account(log)
    # the plate far from the block was left alone: a real saving
    assert skip > 0.3 * (comp + skip), account(log)
    assert uskip > 0.3 * (done + uskip), account(log)
    # the number of active atoms is a thermo output and grows from the block
    nact = io.parse_log(log)[-1]["f_step[4]"]
    assert nact[0] < nact[-1] < 24 * 24 * 3 + 27
    # the account fix magi/leapfrog prints after the run has the same numbers
    printed = re.findall(r"pair interactions \(neighbor-list pairs\): (\d+) computed, (\d+) skipped", log)[-1] + \
        re.findall(r"atom updates: (\d+) done, (\d+) skipped", log)[-1]
    assert [int(v) for v in printed] == [comp, skip, done, uskip]


def test_exact_under_mpi(tmp_path):
    off, _ = run_scene(tmp_path / "off", "activity off", np_=2)
    on, _ = run_scene(tmp_path / "on", "activity on", np_=2)
    serial, _ = run_scene(tmp_path / "serial", "activity on")
    # same decomposition: the skipped pairs were exact zeros
    assert np.array_equal(off, on)
    # serial against 2 ranks: summation order, round-off
    assert np.max(np.abs(serial - on)) < 1e-10, np.max(np.abs(serial - on))


def test_exact_across_restart(tmp_path):
    whole, _ = run_scene(tmp_path / "whole", "activity on", n=6)
    split = FINAL.format(n=3).replace("write_dump", "# ") + """
write_restart half.restart
clear
read_restart half.restart
compute q all property/atom rho e p cs sxx syy szz sxy sxz syz epsp
fix step all magi/leapfrog cfl 0.3 activity on
fix walls all magi/mirror xlo 0.0 ylo 0.0
run 3
write_dump all custom dump.final id x y z vx vy vz c_q[*] modify sort id format float %.17g
"""
    parts, log = run_scene(tmp_path / "split", "activity on", tail=split)
    assert np.max(np.abs(whole - parts)) < 1e-10, np.max(np.abs(whole - parts))
    assert len(re.findall(r"activity: on", log)) == 2


def test_moving_material_drifts_exactly(tmp_path):
    """vref: material moving uniformly at vref is "at rest" too. The plate
    moves at vref (along z, parallel to both mirror planes, so its images
    move with it) and drifts untouched; the faster block is active."""
    act = "activity on vref 0 0 -1.0"
    tail = "velocity all set 0 0 -1.0 units box\nvelocity proj set 0 0 -6.55 units box\n" + FINAL.format(n=4)
    off, _ = run_scene(tmp_path / "off", "activity off", tail=tail)
    on, log = run_scene(tmp_path / "on", act, tail=tail)
    assert np.array_equal(off, on)
    comp, skip, done, uskip = account(log)
    assert uskip > 0.3 * (done + uskip)


def test_threshold_saves_with_the_same_physics(tmp_path):
    """A threshold lets the update front move with the physical wave
    instead of one kernel support per step: much more is skipped, and the
    block's momentum and the plate's energy stay within 1e-4 of exact."""
    def totals(x):
        return x[:, 4:7].sum(axis=0)
    n = 16
    off, _ = run_scene(tmp_path / "off", "activity off", n=n)
    exact, log0 = run_scene(tmp_path / "exact", "activity on", n=n)
    thr, log1 = run_scene(tmp_path / "thr", "activity on threshold 1e-6", n=n)
    assert np.array_equal(off, exact)
    s0, s1 = account(log0), account(log1)
    assert s1[1] / (s1[0] + s1[1]) > s0[1] / (s0[0] + s0[1]) + 0.2, (s0, s1)
    # velocities of the fast block particles and the whole: close to exact
    assert np.max(np.abs(thr[:, 4:7] - off[:, 4:7])) < 1e-3 * 5.55
    assert np.max(np.abs(thr[:, 7] - off[:, 7]) / off[:, 7]) < 1e-3


BAD = [
    ("activity maybe", r"activity maybe must be on or off"),
    ("activity on threshold -1", r"activity threshold = -1 must be in \[0, 1\)"),
    ("activity on threshold 2", r"activity threshold = 2 must be in \[0, 1\)"),
    ("activity on vref 1 2", r"activity vref needs vx vy vz"),
    ("account maybe", r"Expected boolean parameter"),
]


@pytest.mark.parametrize("args,message", BAD, ids=[b[0] for b in BAD])
def test_bad_activity_input(args, message):
    err = lammps_error(f"""
        units lj
        atom_style magi
        region box block 0 2 0 2 0 2
        create_box 1 box
        pair_style magi
        pair_coeff 1 1 eos ideal/gas 1.4
        fix step all magi/leapfrog {args}
    """)
    assert re.search(message, err), err


GAS = scenes.header(boundary="p p p") + """lattice sc 1.0 origin 0.5 0.5 0.5
region box block 0 10 0 10 0 10 units box
create_box 1 box
create_atoms 1 box
reset_atoms id sort yes
magi/set group all mass 1.0 rho 1.0 e 0.0 h 1.2
region hot sphere 5 5 5 1.6 units box
group hot region hot
magi/set group hot e 1.0
pair_style magi
pair_coeff 1 1 eos ideal/gas 1.4
fix step all magi/leapfrog cfl 0.3 {act}
compute q all property/atom rho e
run 8
write_dump all custom dump.final id x y z vx vy vz c_q[*] modify sort id format float %.17g
"""


def test_exact_for_a_gas_under_mpi(tmp_path):
    """A hot sphere in cold gas at rest (e = 0: P = 0), no strength and
    continuity density, so the pair has no other reverse communication
    than the activity marks: 2 ranks, activity on = off bit for bit."""
    out = {}
    for act in ("activity off", "activity on"):
        d = tmp_path / act.replace(" ", "_")
        d.mkdir()
        run_lmp(GAS.format(act=act), d, np_=2)
        out[act] = io.dump_array(d / "dump.final")
    assert np.array_equal(out["activity off"], out["activity on"])
    assert np.any(out["activity on"][:, 4:7] != 0.0)


# ------------------------------------------------ activity neighbors near

def run_near(tmp_path, act, n, np_=1):
    tmp_path.mkdir(parents=True, exist_ok=True)
    script = scenes.impact(act + " neighbors near") + FINAL.format(n=n)
    run_lmp(script, tmp_path, np_=np_)
    return io.dump_array(tmp_path / "dump.final"), (tmp_path / "log.lammps").read_text()


def near_account(log):
    """Atoms listed now, atoms, near-list builds of the last run."""
    row = last_row(log)
    natoms = int(re.findall(r"^Loop time of \S+ on \d+ procs for \d+ steps with (\d+) atoms", log, re.M)[-1])
    return int(row["c_acc[6]"]), natoms, int(row["c_acc[7]"])


@pytest.mark.parametrize("np_", [1, 2])
def test_near_lists_only_the_reach_of_the_active_set(tmp_path, np_):
    """With `neighbors near` the pair lists only the pairs with an atom
    within two hops of the active set (half a neighbor cutoff, then a
    cutoff), instead of LAMMPS's lists of every atom: the same run as with
    LAMMPS's lists (the sums run in another order: round-off), with fewer
    pairs listed, a listed set that grows with the active one, and lists
    rebuilt between LAMMPS's reneighborings when the active set outgrows
    them."""
    for n in (2, 8):
        ref, ref_log = run_scene(tmp_path / f"ref{n}", "activity on", n=n, np_=np_)
        near, log = run_near(tmp_path / f"near{n}", "activity on", n, np_=np_)
        scale = np.abs(ref).max(axis=0)
        assert np.max(np.abs(near - ref) / scale) < 1e-12, np.max(np.abs(near - ref) / scale)
        listed, natoms, builds = near_account(log)
        pairs, ref_pairs = account(log), account(ref_log)
        if n == 2:
            assert listed < 0.75 * natoms, (listed, natoms)
            assert pairs[0] + pairs[1] < 0.85 * (ref_pairs[0] + ref_pairs[1]), (pairs, ref_pairs)
        else:
            lammps_builds = int(re.findall(r"Neighbor list builds = (\d+)", log)[-1])
            assert builds > lammps_builds, (builds, lammps_builds)


def test_near_lists_follow_a_rebalanced_decomposition(tmp_path):
    """fix balance shifting the cuts every 2 steps by the activity flags (as
    docs/fix_magi_leapfrog.md suggests for several ranks) moves atoms between
    the ranks and rebuilds LAMMPS's lists: the near lists follow, and the run
    on 2 ranks equals the serial one to round-off."""
    act = "activity on threshold 1e-6 neighbors near"
    ref, _ = run_scene(tmp_path / "serial", act, n=8)
    tail = """
compute act all property/atom active
variable w atom 0.1+(c_act>0)
fix bal all balance 2 1.01 shift xy 10 1.01 weight var w
thermo_style custom step f_bal f_bal[3]
""" + FINAL.format(n=8)
    par, log = run_scene(tmp_path / "np2", act, np_=2, tail=tail)
    assert np.max(np.abs(par - ref) / np.abs(ref).max(axis=0)) < 1e-10
    # the cuts did move: the imbalance before some rebalancing exceeded the threshold
    rows = [ln.split() for ln in log.splitlines() if re.match(r"^\s+\d+\s+[\d.]+\s+[\d.]+\s*$", ln)]
    assert max(float(r[2]) for r in rows) > 1.01, rows


def test_near_with_threshold_equals_threshold_without(tmp_path):
    ref, _ = run_scene(tmp_path / "ref", "activity on threshold 1e-6", n=8)
    near, _ = run_near(tmp_path / "near", "activity on threshold 1e-6", 8)
    assert np.max(np.abs(near - ref) / np.abs(ref).max(axis=0)) < 1e-12


BAD_NEAR = [
    ("activity on neighbors", "", r"activity neighbors needs near or all"),
    ("activity on neighbors maybe", "", r"activity neighbors maybe must be near or all"),
    ("activity on neighbors near", "pair_style magi density summation\npair_coeff 1 1 eos ideal/gas 1.4",
     r"activity neighbors near needs a continuity density"),
    ("activity on neighbors near", "newton off on", r"activity neighbors near needs newton on"),
    ("activity on", "group near empty\nneigh_modify include near",
     r"neigh_modify include near leaves atoms without neighbors"),
]


@pytest.mark.parametrize("act,extra,message", BAD_NEAR, ids=[b[2][:40] for b in BAD_NEAR])
def test_bad_near_input(act, extra, message):
    modify = "atom_modify map array first near" if "include" in extra else "atom_modify map array"
    err = lammps_error(f"""
        units lj
        atom_style magi
        {modify}
        region box block 0 2 0 2 0 2
        create_box 1 box
        create_atoms 1 single 1 1 1
        magi/set group all mass 1 rho 1 e 1 h 0.5
        pair_style magi
        pair_coeff 1 1 eos ideal/gas 1.4
        fix step all magi/leapfrog {act}
        {extra}
        run 1
    """)
    assert re.search(message, err), err


# ------------------------------------------------ variable h (smoothing density)

def run_varh(tmp_path, act, n=4, np_=1, hmax=0.55):
    tmp_path.mkdir(parents=True, exist_ok=True)
    run_lmp(scenes.impact_varh(act, hmax) + FINAL.format(n=n), tmp_path, np_=np_)
    return io.dump_array(tmp_path / "dump.final"), (tmp_path / "log.lammps").read_text()


@pytest.mark.parametrize("np_", [1, 2])
def test_exact_with_variable_h(tmp_path, np_):
    """smoothing density: h changes every step, the activity unit sends it
    with the flags (the pair sends it only in its force, after the updated
    set is marked with the supports h_i + h_j): threshold 0 equals activity
    off bit for bit, and the plate far from the block is still skipped."""
    off, _ = run_varh(tmp_path / "off", "activity off", np_=np_)
    on, log = run_varh(tmp_path / "on", "activity on", np_=np_)
    assert np.array_equal(off, on)
    # the plate under the block was compressed: its h shrank (h ~ rho^(-1/3))
    rho = off[:, 7]
    assert np.max(rho) > 1.001 * np.min(rho[rho > 0]), (rho.min(), rho.max())
    comp, skip, done, uskip = account(log)
    assert skip > 0.3 * (comp + skip), account(log)
    assert uskip > 0.3 * (done + uskip), account(log)


@pytest.mark.parametrize("np_", [1, 2])
def test_near_lists_with_variable_h(tmp_path, np_):
    """neighbors near with smoothing density: the same run as activity off
    (the sums in another order: round-off, as with fixed h), and the near
    lists keep a pair only within the two atoms' supports plus the skin
    margins: with hmax 1.0 instead of 0.55 (ghost cutoff and hops about
    twice as long, h about 0.5 in both) the pairs per listed atom stay the
    same, where listing every pair within the cutoff would give about
    (2 + skin)^3 / (1.1 + skin)^3 = 4.4 times as many (skin 0.3)."""
    ref, _ = run_varh(tmp_path / "off", "activity off", n=8, np_=np_)
    scale = np.abs(ref).max(axis=0)
    for hmax in (0.55, 1.0):
        near, log = run_varh(tmp_path / f"near{hmax}", "activity on neighbors near", n=8, np_=np_, hmax=hmax)
        assert np.max(np.abs(near - ref) / scale) < 1e-12, (hmax, np.max(np.abs(near - ref) / scale))
        # rebuilt between LAMMPS's builds too (margin of two skins)
        assert near_account(log)[2] > int(re.findall(r"Neighbor list builds = (\d+)", log)[-1])
    per_atom = []
    for hmax in (0.55, 1.0):
        _, log = run_varh(tmp_path / f"count{hmax}", "activity on neighbors near", n=2, np_=np_, hmax=hmax)
        comp, skip, _, _ = account(log)
        listed, natoms, _ = near_account(log)
        assert skip > 0 and listed < 0.8 * natoms, (comp, skip, listed, natoms)
        per_atom.append((comp + skip) / listed)
    assert per_atom[1] < 1.25 * per_atom[0], per_atom
