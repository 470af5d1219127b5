"""The scaling model of examples/benchmark/sm.py (issue 19): its pure
functions (ghost shell, message counts, time per step, efficiency) and the
reading of LAMMPS's run summary on one tiny 1-rank run. No MPI runs."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import run_lmp

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "examples" / "benchmark"))
import scaling  # noqa: E402
import scaling_model as sm  # noqa: E402

# synthetic per-rank costs of the order of the measured ones (seconds)
COSTS = sm.Costs(pair_per_pair=2e-8, pair_per_ghost=1e-7, neigh_per_pair=1e-8, neigh_per_ghost=5e-8,
                      modify_per_atom=5e-8, copy_per_double=2e-9)
NET = sm.Network()
GAS = sm.Scene()


def lattice_shell_count(n, rc, sides, offset):
    """Sites of the lattice k + offset (spacing 1) in the ghost region of the
    subdomain [0, n)^3: the extended box (rc beyond each face with ghosts)
    less the subdomain, counted site by site."""
    lo = [-rc if s == 2 else 0.0 for s in sides]
    hi = [n + rc if s >= 1 else float(n) for s in sides]
    axes = []
    for d in range(3):
        k = np.arange(math.floor(lo[d]) - 2, math.ceil(hi[d]) + 2) + offset[d]
        axes.append(k[(k >= lo[d]) & (k < hi[d])])
    X, Y, Z = np.meshgrid(*axes, indexing="ij")
    inside = (X >= 0) & (X < n) & (Y >= 0) & (Y < n) & (Z >= 0) & (Z < n)
    return int(X.size - inside.sum())


@pytest.mark.parametrize("sides", [(2, 2, 2), (2, 1, 0), (1, 1, 1), (2, 2, 0)])
def test_ghost_shell_exact_on_a_cell_centred_lattice(sides):
    # sites at k + 1/2 and an integer cutoff: no site on a face, so the count
    # is the volume exactly
    for n, rc in ((6, 2), (10, 4), (12, 5)):
        count = lattice_shell_count(n, rc, sides, (0.5, 0.5, 0.5))
        assert count == sm.ghost_shell_volume((n, n, n), rc, sides)


def test_ghost_shell_is_the_mean_count_over_lattice_offsets():
    # a non-integer cutoff: a single offset misses the volume by up to a
    # layer per face. Over M equispaced offsets per dimension the mean count
    # of sites in [a, b) is the count of a lattice M times finer, over M:
    # within 1/M of b - a. The inner box (integer side) is counted exactly
    # at every offset, so |mean - V| <= 3 B^2/M + 3 B/M^2 + 1/M^3, B = n + 2 rc
    n, rc, M = 20, 4.3, 8
    V = sm.ghost_shell_volume((n, n, n), rc)
    us = (np.arange(M) + 0.5) / M
    # x slabs only (y and z sides exact at offset 1/2): the 1-D count
    one_d = np.mean([lattice_shell_count(n, rc, (2, 0, 0), (u, 0.5, 0.5)) for u in us]) / n ** 2 + n
    assert abs(one_d - (n + 2 * rc)) <= 1.0 / M
    counts = [lattice_shell_count(n, rc, (2, 2, 2), (u, v, w)) for u in us for v in us for w in us]
    B = n + 2 * rc
    assert abs(np.mean(counts) - V) <= 3 * B ** 2 / M + 3 * B / M ** 2 + 1 / M ** 3
    # a single offset is off by more than that bound: the averaging matters
    assert abs(lattice_shell_count(n, rc, (2, 2, 2), (0.0, 0.0, 0.0)) - V) > 3 * B ** 2 / M


def test_slabs_follow_lammps_staged_exchange():
    # x slabs over the subdomain, y over the x-extended box, z over both
    sx, sy, sz = sm.ghost_slabs((10.0, 20.0, 30.0), 2.0)
    assert sx == 2 * 2 * 20 * 30
    assert sy == 2 * 2 * 14 * 30
    assert sz == 2 * 2 * 14 * 24
    assert sx + sy + sz == 14 * 24 * 34 - 10 * 20 * 30


def test_swaps_and_grid():
    assert sm.swaps_needed(10.0, 4.5) == 1
    assert sm.swaps_needed(4.0, 4.5) == 2
    assert sm.swaps_needed(1.0, 4.5) == 5
    assert sm.proc_grid(8) == (2, 2, 2)
    assert sm.proc_grid(4, (2.0, 2.0, 1.0)) == (2, 2, 1)
    assert sm.proc_grid(2, (2.0, 1.0, 1.0)) == (2, 1, 1)
    assert sorted(sm.proc_grid(1000)) == [10, 10, 10]


def test_one_rank_has_no_communication():
    N = 1e6
    t = sm.step_time(GAS, COSTS, NET, N, 1)
    assert t["ghosts"] == 0 and t["comm"] == 0 and t["pair_comm"] == 0 and t["reduce"] == 0
    assert t["total"] == pytest.approx(sm.compute_time(GAS, COSTS, N), rel=1e-15)
    assert sm.efficiency(GAS, COSTS, NET, N, 1) == pytest.approx(1.0, rel=1e-15)
    # periodic on one rank: ghosts (self images), packed, but no messages
    tp = sm.step_time(GAS, COSTS, NET, N, 1, periodic=(True, True, True))
    assert tp["ghosts"] > 0 and tp["sends_per_phase"] == 0 and tp["reduce"] == 0


def test_interior_rank_messages():
    c = sm.rank_counts(GAS, 1e5, (4, 4, 4))
    assert c["sends_per_phase"] == 6 and c["exchange_sends"] == 6 and c["ghosts"] == c["ghosts_messaged"]
    c2 = sm.rank_counts(GAS, 13824, (2, 1, 1), periodic=(True, True, True))
    assert c2["sends_per_phase"] == 2 and c2["exchange_sends"] == 1
    # 24^3 atoms per rank, rc 4.5: the x slabs, 9 x 24 x 24, travel
    assert c2["ghosts_messaged"] == pytest.approx(9 * 24 * 24)
    tr = sm.traffic(sm.Scene(steps_per_build=5.0), c2)
    # forward x,v 4 steps in 5, reverse, pair forward, borders 1 in 5
    assert tr["sends"] == pytest.approx(2 * 0.8 + 2 + 2 + 4 * 0.2 + 2 * 0.2)


def test_efficiency_tends_to_one_as_a_surface_term():
    P = 4096
    ns = [1e4, 1e6, 1e8, 1e10]
    eff = [sm.efficiency(GAS, COSTS, NET, n * P, P) for n in ns]
    assert all(a < b for a, b in zip(eff, eff[1:]))
    assert 0.99 < eff[-1] < 1.0
    # the loss falls as the surface over the volume, n^(-1/3)
    loss = [(1 - sm.efficiency(GAS, COSTS, NET, n * P, P)) * n ** (1 / 3) for n in (1e12, 1e15)]
    assert loss[1] == pytest.approx(loss[0], rel=0.01)


def test_latency_dominates_at_tiny_subdomains():
    # 8 atoms per rank: subdomains of 2 spacings, the cutoff 4.5 reaches 3
    # subdomains away (3 swaps per direction); the messages' latency
    # outweighs their bytes
    N, P = 1e6, 125000
    t = sm.step_time(GAS, COSTS, NET, N, P)
    assert t["sends_per_phase"] == 6 * 3
    assert t["latency"] > t["wire"]
    # the latency's share of the message time grows as the subdomains shrink
    ratio = []
    for n in (1e6, 1e4, 1e2, 8, 1):
        tn = sm.step_time(GAS, COSTS, NET, n * 4096, 4096)
        ratio.append(tn["latency"] / tn["wire"])
    assert all(a < b for a, b in zip(ratio, ratio[1:]))
    assert ratio[0] < 0.1 and ratio[-1] > 2
    quiet = sm.Network(latency_s=0.0, bandwidth_Bps=NET.bandwidth_Bps, reduce_latency_s=0.0)
    t0 = sm.step_time(GAS, COSTS, quiet, N, P)
    assert t0["latency"] == 0 and t["total"] - t0["total"] == pytest.approx(t["latency"] + t["reduce"])
    # a million atoms per rank: the bytes outweigh the latency, and both are
    # a small part of the step
    tb = sm.step_time(GAS, COSTS, NET, 1e6 * 4096, 4096)
    assert tb["wire"] > 10 * tb["latency"]
    assert tb["latency"] + tb["wire"] < 0.05 * tb["total"]


def test_monotone_in_ranks_and_cutoff():
    N = 1e8
    Ps = [2 ** k for k in range(0, 17)]     # down to 1,526 atoms per rank
    times = [sm.step_time(GAS, COSTS, NET, N, P)["total"] for P in Ps]
    effs = [sm.efficiency(GAS, COSTS, NET, N, P) for P in Ps]
    assert all(a > b for a, b in zip(times, times[1:]))
    assert all(a >= b for a, b in zip(effs, effs[1:]))
    vols = [sm.ghost_shell_volume((10, 10, 10), rc) for rc in (1.0, 2.0, 4.5)]
    assert vols[0] < vols[1] < vols[2]


def test_parse_rejects_text_without_a_run():
    with pytest.raises(ValueError, match="Loop time"):
        sm.parse_run_summary("LAMMPS (4 Feb 2025)\nno run here\n")


def test_tiny_run_summary_against_the_model(tmp_path):
    # the bench gas as a periodic cube of 8^3 sites on 1 rank, 10 steps
    L = 8
    run_lmp(scaling.cube_setup(L) + "run 10\n", tmp_path)
    text = (tmp_path / "log.lammps").read_text()
    r = sm.parse_run_summary(text)
    assert (r["procs"], r["steps"], r["atoms"]) == (1, 10, L ** 3)
    assert set(r["timers"]) >= {"Pair", "Neigh", "Comm", "Output", "Modify", "Other"}
    total = sum(v["avg"] for v in r["timers"].values())
    # LAMMPS prints Other as the loop time less the sections (6 digits each)
    assert total == pytest.approx(r["loop_s"], rel=1e-4, abs=1e-5)
    assert r["timers"]["Pair"]["avg"] > 0
    # the ghost cutoff: support 2h (h = 2) plus the skin 0.5
    rc = sm.ghost_cutoff(text)
    assert rc == 4.5
    # every ghost of the periodic cube: the shell of the model, exactly
    assert r["Nghost"]["ave"] == sm.ghost_shell_volume((L, L, L), rc)
    # the half list: half the lattice vectors shorter than rc, per atom
    k = np.arange(-5, 6)
    X, Y, Z = np.meshgrid(k, k, k, indexing="ij")
    r2 = X ** 2 + Y ** 2 + Z ** 2
    nvec = int(((r2 > 0) & (r2 < rc ** 2)).sum())
    assert r["Neighs"]["ave"] == L ** 3 * nvec / 2
    assert r["builds"] == 2      # moving 0.057 a step: a build every 5 steps (check every 5)
