"""A scaling model of pair_style magi past one machine (issue 19, item 3).

    python scaling.py measure [--rounds 3]   fit the per-rank costs on 1 rank
    python scaling.py weak [--rounds 3]      1, 2, 4 ranks at constant atoms per rank,
                                             MAGI and lj/cut, against the model
    python scaling.py model [--latency S] [--bandwidth B/S] [--ranks-per-node R]
                                             time per step and efficiency for
                                             N = 1e8, 1e9 on P ranks (table; the
                                             figure 1e6..1e9), from the fit; with
                                             weak runs present, their check again
    python scaling.py all                    the three in turn

Results go to runs/scaling/scaling_*.json (--out DIR; model reads the fit
there), the figure to docs/figures/scaling_model.png (--figure). The
model's functions (ghost shell, message counts, time per step,
efficiency) are in scaling_model.py, pure and importable; the
measurements import bench.py's scenes.

Where the numbers come from:
* times: LAMMPS's timer breakdown of the run (Pair, Neigh, Comm, Modify,
  Other, average over ranks), read from the log (parse_run_summary);
* ghosts and listed neighbours: the run summary's Nghost and Neighs;
* messages, bytes and collective calls: a PMPI counter (mpicount.c, built
  here with mpicc and preloaded into every rank), as the difference of two
  runs of different lengths (what a run costs once cancels);
* the doubles each ghost carries: the pack functions' field counts
  (scaling_model.doubles_per_ghost, from src/atom_vec_magi.cpp,
  src/pair_magi.cpp and src/pair_magi_comm.cpp).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from dataclasses import asdict
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(HERE))

from scaling_model import (LJ_DOUBLES, Costs, Network, Scene, compute_time, doubles_per_ghost,  # noqa: E402
                           efficiency, ghost_cutoff, parse_run_summary, proc_grid, step_time, traffic)

# ---------------------------------------------------------------------------
# the scenes (bench.py's, imported): the bench gas tube and rods at other
# sizes, and the bench gas state as a uniform periodic cube per rank,
# translating (v = 1, 0.5, 0.25: lists rebuilt every 5 steps as in the
# bench, atoms migrate; no forces, being uniform)
# ---------------------------------------------------------------------------


def _sub(text: str, old: str, new: str) -> str:
    if old not in text:
        raise ValueError(f"bench.py's scene changed: {old!r} not found")
    return text.replace(old, new)


def _bench():
    sys.path.insert(0, str(HERE))
    import bench
    return bench


def cube_setup(L: int, grid=(1, 1, 1), lj=False) -> str:
    """The bench gas (spacing 1, h 2, support 4, skin 0.5) in a periodic box
    of L^3 lattice sites per rank on grid."""
    b = _bench()
    text = b.GAS_LJ if lj else b.GAS_MAGI
    X, Y, Z = (L * g for g in grid)
    text = _sub(text, "boundary s p p", f"boundary p p p\nprocessors {grid[0]} {grid[1]} {grid[2]}")
    text = _sub(text, "region box block -100 150 -4 4 -4 4 units box", f"region box block 0 {X} 0 {Y} 0 {Z} units box")
    text = _sub(text, "fix 1 all setforce NULL 0.0 0.0\n", "")
    if not lj:
        text = _sub(text, "magi/set type 2 mass 0.25 rho 0.25", "magi/set type 2 mass 1.0 rho 1.0")
    return text + "velocity all set 1.0 0.5 0.25 units box\n"


def scene_setup(name: str, size: float, grid=(1, 1, 1)) -> str:
    """A scene by name: cube, cube_lj, cube/cut<R> (the cube with its ghost
    cutoff raised to R by comm_modify: more ghosts, the same pairs), gas
    (the bench tube, box to x = size), rod2, rod4 (size: length, mm)."""
    b = _bench()
    if name.startswith("cube/cut"):
        return cube_setup(int(size), grid) + f"comm_modify cutoff {float(name[8:])}\n"
    if name == "cube":
        return cube_setup(int(size), grid)
    if name == "cube_lj":
        return cube_setup(int(size), grid, lj=True)
    if name == "gas":
        return b.gas_sized(b.GAS_MAGI, int(size))
    if name in ("rod2", "rod4"):
        return b.rod_sized(b.solid_magi(int(name[-1])), size)
    raise ValueError(f"unknown scene {name}")


class Counter:
    """The PMPI counters of mpicount.c when preloaded (MAGISPH_MPICOUNT)."""

    def __init__(self):
        import ctypes
        path = os.environ.get("MAGISPH_MPICOUNT")
        self.lib = ctypes.CDLL(path) if path else None
        self.n = self.lib.mpicount_size() if self.lib else 0
        self._ct = ctypes

    def read(self):
        if not self.lib:
            return None
        arr = (self._ct.c_longlong * self.n)()
        self.lib.mpicount_read(arr)
        return list(arr)


COUNT_NAMES = ("sends", "send_bytes", "allreduce", "allreduce_bytes", "other_collectives")


def child(scene: str, size: float, grid, steps: int, out: str, sync: bool = False) -> None:
    """One measurement (run under mpirun with prod(grid) ranks): warm-up,
    two counted runs of 10 and 30 steps (per step: their difference over 20
    steps), then the timed run with LAMMPS's summary (its own setup, so
    that the summary counts this run's list builds). sync: LAMMPS's timer
    sync (a barrier before each timed section), so that the wait for other
    ranks shows as Sync, not as Comm."""
    from mpi4py import MPI

    sys.path.insert(0, str(ROOT / "python"))
    from magisph import env
    comm = MPI.COMM_WORLD
    counter = Counter()
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "log.lammps") if comm.rank == 0 else "none"
        lmp = env.lammps_instance(cmdargs=["-screen", "none", "-log", log, "-nocite"], comm=comm, quiet=False)
        lmp.commands_string(scene_setup(scene, size, grid))
        lmp.command("run 10 post no")
        c0 = counter.read()
        lmp.command("run 10 pre no post no")
        c1 = counter.read()
        lmp.command("run 30 pre no post no")
        c2 = counter.read()
        if sync:
            lmp.command("timer sync")
        # a setup (pre yes, not timed) resets LAMMPS's count of list builds
        lmp.command(f"run {steps} post yes")
        lmp.close()
        per_step = None
        if c0 is not None:
            mine = [((z - y) - (y - x)) / 20.0 for x, y, z in zip(c0, c1, c2)]
            allr = comm.gather(mine, root=0)
            if comm.rank == 0:
                per_step = {k: {"mean": sum(r[i] for r in allr) / len(allr), "max": max(r[i] for r in allr)}
                            for i, k in enumerate(COUNT_NAMES)}
        if comm.rank == 0:
            text = Path(log).read_text()
            res = parse_run_summary(text)
            res.update(scene=scene, size=size, grid=list(grid), ghost_cutoff=ghost_cutoff(text),
                       counts_per_step=per_step)
            Path(out).write_text(json.dumps(res, indent=1))


def pingpong(out: str, small_iters=2000, big_bytes=1 << 20, big_iters=50) -> None:
    """Latency (half the round trip of 8 bytes) and bandwidth (1 MiB messages)
    between two ranks of this machine: the model's network parameters here."""
    import time

    import numpy as np
    from mpi4py import MPI
    comm = MPI.COMM_WORLD
    other = 1 - comm.rank

    def rtt(buf, iters):
        comm.Barrier()
        t0 = time.perf_counter()
        for _ in range(iters):
            if comm.rank == 0:
                comm.Send(buf, other)
                comm.Recv(buf, other)
            else:
                comm.Recv(buf, other)
                comm.Send(buf, other)
        return (time.perf_counter() - t0) / iters

    small = np.zeros(1)
    big = np.zeros(big_bytes // 8)
    rtt(small, 100)
    lat = rtt(small, small_iters) / 2
    bw = big_bytes / (rtt(big, big_iters) / 2 - lat)
    if comm.rank == 0:
        Path(out).write_text(json.dumps({"latency_s": lat, "bandwidth_Bps": bw}))


# ---------------------------------------------------------------------------
# the driver: each measurement in its own process (under mpirun for P > 1)
# ---------------------------------------------------------------------------


def build_counter(folder: Path) -> str | None:
    """libmpicount.so from mpicount.c with mpicc; None without mpicc."""
    lib = folder / "libmpicount.so"
    try:
        subprocess.run(["mpicc", "-O2", "-shared", "-fPIC", "-o", str(lib), str(HERE / "mpicount.c")],
                       check=True, capture_output=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    return str(lib)


def launch(args: list, P: int, counter: str | None, timeout=900) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.json")
        cmd = [sys.executable, str(Path(__file__).resolve()), *map(str, args), "--child-out", out]
        e = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1",
                 OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        if counter:
            e["MAGISPH_MPICOUNT"] = counter
        if P > 1 or counter:
            pre = ["-x", f"LD_PRELOAD={counter}", "-x", "MAGISPH_MPICOUNT"] if counter else []
            cmd = ["mpirun", "-np", str(P), "--oversubscribe", "--bind-to", "none", *pre, *cmd]
        subprocess.run(cmd, check=True, env=e, timeout=timeout, capture_output=True, text=True)
        return json.loads(Path(out).read_text())


def run_scene(scene, size, grid, steps, counter, sync=False):
    P = grid[0] * grid[1] * grid[2]
    return launch(["_child", scene, size, *grid, steps, int(sync)], P, counter)


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def per_step(r: dict) -> dict:
    """Seconds per step of each timer (average over ranks), per build for Neigh."""
    t = {k: v["avg"] / r["steps"] for k, v in r["timers"].items()}
    t["Neigh_per_build"] = r["timers"]["Neigh"]["avg"] / max(r.get("builds", 0), 1)
    t["loop"] = r["loop_s"] / r["steps"]
    return t


def medians(rounds: list) -> dict:
    """The median over rounds of every per-step time; counts from the first."""
    out = dict(rounds[0])
    times = [per_step(r) for r in rounds]
    out["per_step"] = {k: median([t[k] for t in times]) for k in times[0]}
    out["per_step_range"] = {k: [min(t[k] for t in times), max(t[k] for t in times)] for k in times[0]}
    return out


def fit_costs(cubes: list) -> tuple[Costs, Scene]:
    """Least squares over the 1-rank cubes: Pair/step = a Neighs + b Nghost,
    Neigh/build = c Neighs + d Nghost, Modify/step = e Nlocal, Comm/step =
    f (ghost doubles packed per step). The cubes with a raised ghost cutoff
    (same atoms and pairs, 3-6 times the ghosts) separate a from b and c
    from d; the sizes alone nearly tie ghosts to pairs."""
    import numpy as np
    nb = np.array([r["Neighs"]["ave"] for r in cubes])
    ng = np.array([r["Nghost"]["ave"] for r in cubes])
    nl = np.array([r["Nlocal"]["ave"] for r in cubes])
    ps = [r["per_step"] for r in cubes]
    spb = float(np.mean([r["steps"] / r["builds"] for r in cubes]))
    d = doubles_per_ghost()
    packed = ng * (d["forward"] * (1 - 1 / spb) + d["reverse"] + d["border"] / spb)
    A = np.column_stack([nb, ng])

    def relative_lstsq(y):
        # residuals relative to each measurement: small cubes count as much
        y = np.asarray(y)
        return np.linalg.lstsq(A / y[:, None], np.ones_like(y), rcond=None)[0]

    a, b = relative_lstsq([p["Pair"] for p in ps])
    c, dd = relative_lstsq([p["Neigh_per_build"] for p in ps])
    e = float(np.dot(nl, [p["Modify"] for p in ps]) / np.dot(nl, nl))
    f = float(np.dot(packed, [p["Comm"] for p in ps]) / np.dot(packed, packed))
    costs = Costs(float(a), float(b), float(c), float(dd), e, f)
    cubes = [r for r in cubes if r["scene"] == "cube"]
    nb = np.array([r["Neighs"]["ave"] for r in cubes])
    nl = np.array([r["Nlocal"]["ave"] for r in cubes])
    scene = Scene(rc=cubes[0]["ghost_cutoff"], half_neighbours=float(np.mean(nb / nl)), steps_per_build=spb)
    return costs, scene


def do_measure(args, counter) -> dict:
    cubes, bench = [], []
    for scene, L in [("cube", L) for L in args.cubes] + [("cube/cut8", 12), ("cube/cut12", 12)]:
        cubes.append(medians([run_scene(scene, L, (1, 1, 1), args.steps, counter) for _ in range(args.rounds)]))
        print(f"{scene} {L}: {cubes[-1]['per_step']}", flush=True)
    for scene, size in (("gas", 150), ("gas", 300), ("rod2", 25.4), ("rod2", 50.8), ("rod4", 25.4)):
        bench.append(medians([run_scene(scene, size, (1, 1, 1), args.steps, counter) for _ in range(args.rounds)]))
        print(f"{scene} {size}: {bench[-1]['per_step']}", flush=True)
    costs, scene = fit_costs(cubes)
    return {"cubes": cubes, "bench": bench, "costs": asdict(costs), "scene": asdict(scene),
            "load": os.getloadavg()}


def do_weak(args, counter, fit) -> dict:
    pp = launch(["_pingpong"], 2, None)
    # the most cubic grid of each rank count, the larger counts first: 2x1x1, 2x2x1, 2x2x2
    grids = [tuple(sorted(proc_grid(P), reverse=True)) for P in args.ranks]
    runs = {}
    for rnd in range(args.rounds):
        for g in grids:
            for scene in ("cube", "cube_lj"):
                r = run_scene(scene, args.weak_size, g, args.steps, counter, sync=True)
                runs.setdefault(f"{scene} {g}", []).append(r)
                print(f"round {rnd} {scene} {g}: loop/step {r['loop_s'] / r['steps']:.4g} s", flush=True)
    out = {"pingpong": pp, "load": os.getloadavg(), "grids": [list(g) for g in grids], "size": args.weak_size,
           "runs": {k: medians(v) for k, v in runs.items()}}
    out["check"] = weak_check(out, fit)
    return out


def weak_check(weak: dict, fit: dict) -> list:
    """The model against the weak runs: ghosts, sends, bytes and reductions
    per step and rank, and the Comm timer, with this machine's ping-pong
    latency and bandwidth as the network (every rank on one node); the
    weak efficiency t(1)/t(P) of MAGI and of lj/cut in the same rounds."""
    costs, scene = Costs(**fit["costs"]), Scene(**fit["scene"])
    pp = weak["pingpong"]
    net = Network(latency_s=pp["latency_s"], bandwidth_Bps=pp["bandwidth_Bps"], ranks_per_node=64,
                  reduce_latency_s=pp["latency_s"])
    L = weak["size"]
    check = []
    for g in map(tuple, weak["grids"]):
        P = g[0] * g[1] * g[2]
        m = weak["runs"][f"cube {g}"]
        lj = weak["runs"][f"cube_lj {g}"]
        sc = Scene(**{**asdict(scene), "steps_per_build": m["steps"] / m["builds"]})
        box = (L * g[0], L * g[1], L * g[2])
        pred = step_time(sc, costs, net, P * L ** 3 * sc.density, P, grid=g, periodic=(True, True, True), box=box)
        tr = traffic(sc, pred)
        # lj/cut on atom_style atomic: x forward, f reverse, no fix reductions
        lj_sc = Scene(**{**asdict(sc), "doubles": LJ_DOUBLES, "reductions": 0.0, "exchange_doubles": 11})
        lj_tr = traffic(lj_sc, step_time(lj_sc, costs, net, P * L ** 3, P, grid=g, periodic=(True,) * 3, box=box))
        check.append({"grid": list(g), "P": P, "ghosts_model": pred["ghosts"], "ghosts_measured": m["Nghost"]["ave"],
                      "sends_model": tr["sends"], "bytes_model": tr["bytes"], "reductions_model": tr["reductions"],
                      "counts_measured": m["counts_per_step"], "comm_model_s": pred["comm"],
                      "pair_comm_model_s": pred["pair_comm"],
                      "comm_measured_s": m["per_step"]["Comm"], "comm_range_s": m["per_step_range"]["Comm"],
                      "pair_measured_s": m["per_step"]["Pair"], "pair_model_s": pred["pair"],
                      "sync_measured_s": m["per_step"].get("Sync", 0.0), "lj_sync_s": lj["per_step"].get("Sync", 0.0),
                      "magi_step_s": m["per_step"]["loop"], "lj_step_s": lj["per_step"]["loop"],
                      "lj_comm_s": lj["per_step"]["Comm"], "lj_counts": lj["counts_per_step"],
                      "lj_ghosts": lj["Nghost"]["ave"], "lj_sends_model": lj_tr["sends"],
                      "lj_bytes_model": lj_tr["bytes"]})
    t1, l1 = check[0]["magi_step_s"], check[0]["lj_step_s"]
    for c in check:
        c["magi_weak_eff"] = t1 / c["magi_step_s"]
        c["lj_weak_eff"] = l1 / c["lj_step_s"]
        c["magi_over_lj_eff"] = c["magi_weak_eff"] / c["lj_weak_eff"]
    return check


# ---------------------------------------------------------------------------
# the extrapolation
# ---------------------------------------------------------------------------


def model_scenes(fit: dict) -> dict:
    """The gas (the fitted cube: h = 2 dx, cubic kernel, support 4 dx) and
    the solid (the support-2 rod: h = dx, strength), each with its costs."""
    gas_costs, gas = Costs(**fit["costs"]), Scene(**fit["scene"])
    rod = [b for b in fit["bench"] if b["scene"] == "rod2"][-1]
    ps = rod["per_step"]
    per_pair = ps["Pair"] / rod["Neighs"]["ave"]
    rod_costs = Costs(per_pair, gas_costs.pair_per_ghost, ps["Neigh_per_build"] / rod["Neighs"]["ave"],
                      gas_costs.neigh_per_ghost, ps["Modify"] / rod["Nlocal"]["ave"], gas_costs.copy_per_double)
    solid = Scene(rc=rod["ghost_cutoff"] / 0.00038, half_neighbours=rod["Neighs"]["ave"] / rod["Nlocal"]["ave"],
                  steps_per_build=rod["steps"] / max(rod["builds"], 1), doubles=doubles_per_ghost(strength=True),
                  migrate_depth=0.1 * 2 * 0.5)
    return {"gas": (gas, gas_costs), "solid": (solid, rod_costs)}


def extrapolate(fit: dict, net: Network) -> list:
    rows = []
    for name, (scene, costs) in model_scenes(fit).items():
        for N in (1e8, 1e9):
            # powers of 2 (grids LAMMPS splits evenly) near 1e6 ... 1e3 atoms per rank
            for n in (1e6, 1e5, 1e4, 1e3):
                P = 2 ** round(math.log2(N / n))
                t = step_time(scene, costs, net, N, P)
                rows.append({"scene": name, "N": N, "P": P, "per_rank": N / P, "step_s": t["total"],
                             "comm_s": t["comm"] + t["pair_comm"] + t["reduce"],
                             "ghost_per_atom": t["ghosts"] / (N / P),
                             "efficiency": efficiency(scene, costs, net, N, P)})
    return rows


def print_table(rows):
    print(f"{'scene':6s} {'N':>7s} {'ranks':>8s} {'atoms/rank':>10s} {'ghosts/atom':>11s} "
          f"{'step (s)':>10s} {'comm (s)':>10s} {'efficiency':>10s}")
    for r in rows:
        print(f"{r['scene']:6s} {r['N']:7.0e} {r['P']:8d} {r['per_rank']:10.3g} {r['ghost_per_atom']:11.2f} "
              f"{r['step_s']:10.3g} {r['comm_s']:10.3g} {r['efficiency']:10.3f}")


def print_weak(weak: dict):
    pp = weak["pingpong"]
    print(f"ping-pong here: latency {pp['latency_s'] * 1e6:.2f} us, bandwidth {pp['bandwidth_Bps'] / 1e9:.2f} GB/s")
    print(f"{'grid':8s} {'ghosts m/meas':>17s} {'sends m/meas':>13s} {'kB m/meas':>15s} {'red m/meas':>11s} "
          f"{'Comm ms m/meas':>16s} {'Sync ms':>8s} {'eff magi':>8s} {'eff lj':>7s}")
    for c in weak["check"]:
        k = c["counts_measured"] or {}
        ms = k.get("sends", {}).get("mean", float("nan"))
        mb = k.get("send_bytes", {}).get("mean", float("nan")) / 1e3
        mr = k.get("allreduce", {}).get("mean", float("nan"))
        g = "x".join(map(str, c["grid"]))
        print(f"{g:8s} {c['ghosts_model']:8.0f}/{c['ghosts_measured']:<8.0f} {c['sends_model']:6.2f}/{ms:<6.2f} "
              f"{c['bytes_model'] / 1e3:7.1f}/{mb:<7.1f} {c['reductions_model']:5.2f}/{mr:<5.2f} "
              f"{c['comm_model_s'] * 1e3:7.3f}/{c['comm_measured_s'] * 1e3:<8.3f} "
              f"{c.get('sync_measured_s', 0.0) * 1e3:8.2f} {c['magi_weak_eff']:8.2f} "
              f"{c['lj_weak_eff']:7.2f}")


def plot(fit: dict, net: Network, path: Path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    scenes = model_scenes(fit)
    scene, costs = scenes["gas"]
    for N, c in zip((1e6, 1e7, 1e8, 1e9), ("C0", "C1", "C2", "C3")):
        Ps = [2 ** k for k in range(int(math.log2(N / 100)) + 1)]
        ax[0].loglog(Ps, [step_time(scene, costs, net, N, P)["total"] for P in Ps], c, label=f"N = {N:.0e}")
        ax[0].loglog(Ps, [compute_time(scene, costs, N) / P for P in Ps], c + ":", lw=0.8)
    ax[0].set_xlabel("ranks P")
    ax[0].set_ylabel("time per step (s)")
    ax[0].set_title("strong scaling, gas (dotted: ideal)")
    ax[0].legend()
    ns = np.logspace(2, 7, 40)
    for name, ls in (("gas", "-"), ("solid", "--")):
        sc, co = scenes[name]
        for P, c in ((64, "C0"), (4096, "C1"), (262144, "C2")):
            ax[1].semilogx(ns, [efficiency(sc, co, net, n * P, P) for n in ns], c + ls, label=f"{name}, P = {P}")
    ax[1].set_xlabel("atoms per rank")
    ax[1].set_ylabel("parallel efficiency")
    ax[1].set_title(f"weak scaling ({net.latency_s * 1e6:.1f} us, {net.bandwidth_Bps / 1e9:.1f} GB/s/node)")
    ax[1].set_ylim(0, 1.05)
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    print(f"figure: {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["measure", "weak", "model", "all", "_child", "_pingpong"])
    ap.add_argument("rest", nargs="*")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--steps", type=int, default=30)
    ap.add_argument("--cubes", type=int, nargs="+", default=[12, 16, 20, 24], help="1-rank cube sides")
    ap.add_argument("--weak-size", type=int, default=24, help="cube side per rank of the weak runs")
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    ap.add_argument("--out", default=str(ROOT / "runs" / "scaling"))
    ap.add_argument("--figure", default=str(ROOT / "docs" / "figures" / "scaling_model.png"))
    ap.add_argument("--latency", type=float, default=1.5e-6)
    ap.add_argument("--bandwidth", type=float, default=12.5e9)
    ap.add_argument("--ranks-per-node", type=int, default=64)
    ap.add_argument("--child-out")
    args = ap.parse_args()
    if args.what == "_child":
        scene, size, gx, gy, gz, steps, sync = args.rest
        return child(scene, float(size), (int(gx), int(gy), int(gz)), int(steps), args.child_out, sync == "1")
    if args.what == "_pingpong":
        return pingpong(args.child_out)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        counter = build_counter(Path(tmp))
        if counter is None:
            print("mpicc not found: no message counts", flush=True)
        if args.what in ("measure", "all"):
            fit = do_measure(args, counter)
            (out / "scaling_fit.json").write_text(json.dumps(fit, indent=1))
            print("costs:", fit["costs"], "\nscene:", fit["scene"], flush=True)
        fit = json.loads((out / "scaling_fit.json").read_text())
        if args.what in ("weak", "all"):
            weak = do_weak(args, counter, fit)
            (out / "scaling_weak.json").write_text(json.dumps(weak, indent=1))
            print_weak(weak)
    if args.what in ("model", "all"):
        net = Network(args.latency, args.bandwidth, args.ranks_per_node, args.latency)
        weak_file = out / "scaling_weak.json"
        if weak_file.exists():
            weak = json.loads(weak_file.read_text())
            weak["check"] = weak_check(weak, fit)
            weak_file.write_text(json.dumps(weak, indent=1))
            print_weak(weak)
        rows = extrapolate(fit, net)
        (out / "scaling_model.json").write_text(json.dumps({"network": asdict(net), "rows": rows}, indent=1))
        print_table(rows)
        plot(fit, net, Path(args.figure))


if __name__ == "__main__":
    main()
