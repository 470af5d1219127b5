"""A scaling model of pair_style magi past one machine (issue 19, item 3).

    python scaling.py measure [--rounds 3]   fit the per-rank costs on 1 rank
    python scaling.py weak [--rounds 3]      1, 2, 4 ranks at constant atoms per rank,
                                             MAGI and lj/cut, against the model
    python scaling.py model [--fit FILE]     time per step and efficiency for
                                             N = 1e6..1e9 on P ranks; table and plot
    python scaling.py all                    the three in turn

Results go to runs/scaling/scaling_*.json (--out), the figure to
docs/figures/scaling_model.png. The model's functions (ghost shell, message
counts, time per step, efficiency) are pure and importable; the
measurements import bench.py's scenes.

Where the numbers come from:
* times: LAMMPS's timer breakdown of the run (Pair, Neigh, Comm, Modify,
  Other, average over ranks), read from the log (parse_run_summary);
* ghosts and listed neighbours: the run summary's Nghost and Neighs;
* messages, bytes and collective calls: a PMPI counter (mpicount.c, built
  here with mpicc and preloaded into every rank), as the difference of two
  runs of different lengths (what a run costs once cancels);
* the doubles each ghost carries: the pack functions' field counts
  (DOUBLES_PER_GHOST, from src/atom_vec_magi.cpp and src/pair_magi.cpp).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import re
import subprocess
import sys
import tempfile
from dataclasses import asdict, dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent

# ---------------------------------------------------------------------------
# what MAGI communicates: doubles per ghost atom and per phase (counted from
# the pack functions). Comm timer: LAMMPS's own forward (x and v: pair magi
# sets comm->ghost_velocity), reverse (f + atom_style magi's fields_reverse
# drho, de) and borders (x, tag, type, mask, v + fields_border: rmass, rho,
# e, h, s[6], p, cs, divv, active, x0[3], v0). Pair timer: the pair's own
# forward of the state (PairMagi::forward_size: rho, e, p, c [+ S 6, divv,
# h, alpha, balsara]) and, with strength, the reverse of the velocity
# gradient (9).
# ---------------------------------------------------------------------------


def doubles_per_ghost(strength=False, wallheat=False, var_h=False) -> dict:
    pair_fwd = 4 + (6 if strength else 0) + (1 if wallheat else 0) + (1 if var_h else 0)
    return {"forward": 6, "reverse": 5, "border": 9 + 18,
            "pair_forward": pair_fwd, "pair_reverse": 9 if strength else 0}


# lj/cut on atom_style atomic: x forward, f reverse, x tag type mask borders
LJ_DOUBLES = {"forward": 3, "reverse": 3, "border": 6, "pair_forward": 0, "pair_reverse": 0}

# global reductions per step of fix magi/leapfrog with its defaults: the CFL
# step (MINLOC, step_control.cpp), the energy guard (guard energy 0.1 on by
# default, energy_guard.cpp), the state check (setup_checks.cpp); LAMMPS's
# neighbor distance check every `every` steps (Neighbor::check_distance)
MAGI_REDUCTIONS = 3.0


# ---------------------------------------------------------------------------
# the model: geometry
# ---------------------------------------------------------------------------


def ghost_slabs(L, rc, sides=(2, 2, 2)):
    """Volumes of the ghost slabs LAMMPS's brick communication builds, per
    dimension, for a subdomain of sides L = (Lx, Ly, Lz) and ghost cutoff rc:
    x first (sides[0] slabs rc x Ly x Lz), then y over the x-extended box,
    then z over the x- and y-extended one. sides[d] is the number of faces
    with ghosts in d: 2 (interior or periodic), 1 (one face at the outer
    boundary), 0 (nothing across d)."""
    Lx, Ly, Lz = L
    sx, sy, sz = sides
    ex, ey = Lx + sx * rc, Ly + sy * rc
    return (sx * rc * Ly * Lz, sy * rc * ex * Lz, sz * rc * ex * ey)


def ghost_shell_volume(L, rc, sides=(2, 2, 2)) -> float:
    """Volume of the ghost shell (the extended box less the subdomain)."""
    return float(sum(ghost_slabs(L, rc, sides)))


def swaps_needed(Ld: float, rc: float) -> int:
    """Swaps per direction in one dimension: LAMMPS's maxneed, the number
    of neighbouring subdomains the cutoff reaches (1 unless rc > L)."""
    return max(1, math.ceil(rc / Ld - 1e-12))


def proc_grid(P: int, box=(1.0, 1.0, 1.0)):
    """The processor grid LAMMPS's default (procs2box) picks: the
    factorisation of P with the least subdomain surface."""
    divs = [k for k in range(1, int(math.isqrt(P)) + 1) if P % k == 0]
    divs = sorted(set(divs + [P // k for k in divs]))
    best, grid = None, (P, 1, 1)
    for px in divs:
        for py in divs:
            if (P // px) % py:
                continue
            pz = P // px // py
            a, b, c = box[0] / px, box[1] / py, box[2] / pz
            s = a * b + b * c + a * c
            if best is None or s < best - 1e-12:
                best, grid = s, (px, py, pz)
    return grid


@dataclass
class Network:
    """The interconnect, as parameters (defaults: a typical InfiniBand or
    Slingshot cluster): latency per message, injection bandwidth per node,
    ranks per node (arranged as a cube, so 1/cbrt(ranks) of a rank's face
    traffic leaves the node), latency of a small allreduce per tree level."""
    latency_s: float = 1.5e-6
    bandwidth_Bps: float = 12.5e9
    ranks_per_node: int = 64
    reduce_latency_s: float = 1.5e-6


@dataclass
class Scene:
    """A scene as the model sees it, per unit of volume (lattice units):
    number density, ghost cutoff (support * h_max + skin), listed half-list
    neighbours per atom, steps per neighbour build, doubles per ghost."""
    density: float = 1.0
    rc: float = 4.5
    half_neighbours: float = 191.0
    steps_per_build: float = 5.0
    doubles: dict = field(default_factory=doubles_per_ghost)
    reductions: float = MAGI_REDUCTIONS
    neigh_every: int = 5
    # atom_style magi's exchange record (size, x, v, tag, type, mask, image
    # and the 51 doubles of fields_exchange); the depth of the layer at a
    # face that migrates per build (the most it can move: skin / 2)
    exchange_doubles: int = 62
    migrate_depth: float = 0.25


@dataclass
class Costs:
    """Per-rank costs fitted on 1 rank (seconds): pair per listed pair and
    per ghost, neighbour build per listed pair and per ghost (per build),
    integrator per atom and step, pack and unpack per ghost double."""
    pair_per_pair: float
    pair_per_ghost: float
    neigh_per_pair: float
    neigh_per_ghost: float
    modify_per_atom: float
    copy_per_double: float


def rank_counts(scene: Scene, n_local: float, grid, periodic=(False, False, False), ranks_per_node=0,
                interior=True):
    """Per-rank counts for a cubic subdomain of n_local atoms on grid
    (px, py, pz): ghosts (all, and those that arrive by MPI messages),
    point-to-point sends per comm phase, listed pairs; with ranks_per_node,
    the ghost shell of the node's block (ranks_per_node subdomains as a
    cube), what the node's link carries in."""
    side = (n_local / scene.density) ** (1.0 / 3.0)
    L = (side, side, side)
    sides, split = [], []
    for d in range(3):
        p = grid[d]
        if p == 1:
            sides.append(2 if periodic[d] else 0)
            split.append(False)
        else:
            sides.append(2 if (periodic[d] or interior and p > 2) else 1)
            split.append(True)
    slabs = ghost_slabs(L, scene.rc, sides)
    ghosts = scene.density * sum(slabs)
    messaged = scene.density * sum(s for s, sp in zip(slabs, split) if sp)
    need = [swaps_needed(side, scene.rc) for _ in range(3)]
    # one send per swap and direction with ghosts across a split dimension;
    # the exchange sends to one neighbour per side (Comm::exchange: one on a
    # grid of 2, whose two sides are the same rank)
    sends = sum(need[d] * sides[d] for d in range(3) if split[d])
    exch = sum(1 if grid[d] == 2 else 2 for d in range(3) if split[d])
    node = 0.0
    if ranks_per_node:
        ln = side * ranks_per_node ** (1.0 / 3.0)
        node = scene.density * ghost_shell_volume((ln, ln, ln), scene.rc, sides)
    return {"side": side, "ghosts": ghosts, "ghosts_messaged": messaged, "node_ghosts": node, "sends_per_phase": sends,
            "exchange_sends": exch, "split_dims": sum(split), "pairs": n_local * scene.half_neighbours}


def comm_phases(scene: Scene, c: dict) -> list:
    """The communication phases of a step, per rank: (name, timer, times
    per step, sends, doubles per ghost, ghosts packed (self copies of
    periodic images included), ghosts that travel by message, ghosts that
    cross the node's link). Forward x,v on steps without a build, borders
    and exchange on build steps, reverse every step (LAMMPS's Verlet); the
    pair's own forward and reverse every step."""
    d, b = scene.doubles, 1.0 / scene.steps_per_build
    g, gm, gn, s = c["ghosts"], c["ghosts_messaged"], c["node_ghosts"], c["sends_per_phase"]
    ph = [("forward", "Comm", 1.0 - b, s, d["forward"], g, gm, gn),
          ("reverse", "Comm", 1.0, s, d["reverse"], g, gm, gn),
          ("borders", "Comm", b, 2 * s, d["border"], g, gm, gn)]
    # exchange: a count and a data message to each neighbour across a split
    # dimension; the migrants, those within a build's motion of a face
    mig = scene.density * scene.migrate_depth * c["side"] ** 2 * c["split_dims"]
    ph.append(("exchange", "Comm", b, 2 * c["exchange_sends"], scene.exchange_doubles, 0.0, mig,
               mig * gn / gm if gm else 0.0))
    for name in ("pair_forward", "pair_reverse"):
        if d[name]:
            ph.append((name, "Pair", 1.0, s, d[name], g, gm, gn))
    return ph


def traffic(scene: Scene, c: dict) -> dict:
    """Point-to-point sends, bytes sent and global reductions per step and
    rank (the border and exchange counts are one int per send)."""
    sends = bytes_ = 0.0
    for name, _, freq, n, dpg, _, gm, _ in comm_phases(scene, c):
        sends += freq * n
        bytes_ += freq * 8.0 * dpg * gm
        if name in ("borders", "exchange"):
            bytes_ += freq * 4.0 * n / 2
    return {"sends": sends, "bytes": bytes_, "reductions": scene.reductions + 1.0 / scene.neigh_every}


def step_time(scene: Scene, costs: Costs, net: Network, N: float, P: int, grid=None,
              periodic=(False, False, False)) -> dict:
    """Predicted seconds per step on the slowest (interior) rank, by term:
    'comm' is what LAMMPS's Comm timer holds, 'pair_comm' the pair's own
    messages (inside the Pair timer), 'reduce' the global reductions
    (inside Modify). Each message phase costs a latency per send, the
    wire time of its bytes, and the pack and unpack of every ghost double
    (the measured copy cost); on more ranks than a node holds, the wire
    time is that of the node's link carrying the node block's ghost shell
    (every rank of the node waits for it), within a node that of the
    rank's own bytes at the same bandwidth. 'latency', 'wire' and 'pack'
    split comm + pair_comm by that cause."""
    grid = grid or proc_grid(P)
    c = rank_counts(scene, N / P, grid, periodic, net.ranks_per_node if P > net.ranks_per_node else 0)
    t = {"pair": costs.pair_per_pair * c["pairs"] + costs.pair_per_ghost * c["ghosts"],
         "neigh": (costs.neigh_per_pair * c["pairs"] + costs.neigh_per_ghost * c["ghosts"]) / scene.steps_per_build,
         "modify": costs.modify_per_atom * N / P, "comm": 0.0, "pair_comm": 0.0}
    part = {"latency": 0.0, "wire": 0.0, "pack": 0.0}
    for name, timer, freq, n, dpg, g, gm, gn in comm_phases(scene, c):
        pack = costs.copy_per_double * dpg * g
        lat = n * net.latency_s if P > 1 else 0.0
        wire = 8.0 * dpg * (gn if P > net.ranks_per_node else gm) / net.bandwidth_Bps if P > 1 else 0.0
        t["comm" if timer == "Comm" else "pair_comm"] += freq * (pack + lat + wire)
        for k, v in (("latency", lat), ("wire", wire), ("pack", pack)):
            part[k] += freq * v
    nred = traffic(scene, c)["reductions"]
    t["reduce"] = nred * net.reduce_latency_s * math.ceil(math.log2(P)) if P > 1 else 0.0
    t["total"] = sum(t.values())
    t.update(part)
    t.update(c)
    t["grid"] = list(grid)
    return t


def compute_time(scene: Scene, costs: Costs, N: float) -> float:
    """Seconds per step of the same atoms on one rank without ghosts or
    messages: the work the ranks share."""
    pairs = N * scene.half_neighbours
    return (costs.pair_per_pair * pairs + costs.neigh_per_pair * pairs / scene.steps_per_build
            + costs.modify_per_atom * N)


def efficiency(scene: Scene, costs: Costs, net: Network, N: float, P: int) -> float:
    """Parallel efficiency T_1(N) / (P T_P(N)), T_1 the ghost-free one-rank time."""
    return compute_time(scene, costs, N) / (P * step_time(scene, costs, net, N, P)["total"])


# ---------------------------------------------------------------------------
# reading LAMMPS's run summary
# ---------------------------------------------------------------------------

SECTIONS = ("Pair", "Bond", "Kspace", "Neigh", "Comm", "Output", "Modify", "Sync", "Other")


def parse_run_summary(text: str) -> dict:
    """The last run's summary in a LAMMPS log: loop time, procs, steps,
    atoms, the timer breakdown (min/avg/max per section; Other: avg), the
    Nlocal/Nghost/Neighs statistics, total neighbours and list builds."""
    starts = [m.start() for m in re.finditer(r"^Loop time of", text, re.M)]
    if not starts:
        raise ValueError("no 'Loop time of' line: not a LAMMPS run summary")
    block = text[starts[-1]:]
    m = re.match(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", block)
    out = {"loop_s": float(m.group(1)), "procs": int(m.group(2)), "steps": int(m.group(3)),
           "atoms": int(m.group(4)), "timers": {}}
    for line in block.splitlines():
        parts = [p.strip() for p in line.split("|")]
        if len(parts) >= 5 and parts[0] in SECTIONS:
            vals = [float(p) if p else None for p in parts[1:4]]
            out["timers"][parts[0]] = {"min": vals[0], "avg": vals[1], "max": vals[2]}
    for key in ("Nlocal", "Nghost", "Neighs"):
        mm = re.search(rf"^{key}:\s+(\S+) ave\s+(\S+) max\s+(\S+) min", block, re.M)
        if mm:
            out[key] = {"ave": float(mm.group(1)), "max": float(mm.group(2)), "min": float(mm.group(3))}
    for key, pat in (("total_neighbors", r"Total # of neighbors = (\d+)"),
                     ("builds", r"Neighbor list builds = (\d+)")):
        mm = re.search(pat, block)
        if mm:
            out[key] = int(mm.group(1))
    if "Pair" not in out["timers"]:
        raise ValueError("no timer breakdown in the run summary")
    return out


def ghost_cutoff(text: str) -> float | None:
    """The ghost atom cutoff LAMMPS reports at the first neighbor setup."""
    m = re.search(r"ghost atom cutoff = (\S+)", text)
    return float(m.group(1)) if m else None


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
    b = _bench()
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


def child(scene: str, size: float, grid, steps: int, out: str) -> None:
    """One measurement (run under mpirun with prod(grid) ranks): warm-up,
    two counted runs of 10 and 30 steps (per step: their difference over 20
    steps), then the timed run with LAMMPS's summary (its own setup, so
    that the summary counts this run's list builds)."""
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


def run_scene(scene, size, grid, steps, counter):
    P = grid[0] * grid[1] * grid[2]
    return launch(["_child", scene, size, *grid, steps], P, counter)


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
    f (ghost doubles packed per step)."""
    import numpy as np
    nb = np.array([r["Neighs"]["ave"] for r in cubes])
    ng = np.array([r["Nghost"]["ave"] for r in cubes])
    nl = np.array([r["Nlocal"]["ave"] for r in cubes])
    ps = [r["per_step"] for r in cubes]
    spb = float(np.mean([r["steps"] / r["builds"] for r in cubes]))
    d = doubles_per_ghost()
    packed = ng * (d["forward"] * (1 - 1 / spb) + d["reverse"] + d["border"] / spb)
    A = np.column_stack([nb, ng])
    a, b = np.linalg.lstsq(A, np.array([p["Pair"] for p in ps]), rcond=None)[0]
    c, dd = np.linalg.lstsq(A, np.array([p["Neigh_per_build"] for p in ps]), rcond=None)[0]
    e = float(np.dot(nl, [p["Modify"] for p in ps]) / np.dot(nl, nl))
    f = float(np.dot(packed, [p["Comm"] for p in ps]) / np.dot(packed, packed))
    costs = Costs(float(a), float(b), float(c), float(dd), e, f)
    scene = Scene(rc=cubes[0]["ghost_cutoff"], half_neighbours=float(np.mean(nb / nl)), steps_per_build=spb)
    return costs, scene


def do_measure(args, counter) -> dict:
    cubes, bench = [], []
    for L in args.cubes:
        cubes.append(medians([run_scene("cube", L, (1, 1, 1), args.steps, counter) for _ in range(args.rounds)]))
        print(f"cube {L}: {cubes[-1]['per_step']}", flush=True)
    for scene, size in (("gas", 150), ("gas", 300), ("rod2", 25.4), ("rod2", 50.8), ("rod4", 25.4)):
        bench.append(medians([run_scene(scene, size, (1, 1, 1), args.steps, counter) for _ in range(args.rounds)]))
        print(f"{scene} {size}: {bench[-1]['per_step']}", flush=True)
    costs, scene = fit_costs(cubes)
    return {"cubes": cubes, "bench": bench, "costs": asdict(costs), "scene": asdict(scene),
            "load": os.getloadavg()}


def do_weak(args, counter, fit) -> dict:
    pp = launch(["_pingpong"], 2, None)
    grids = [(1, 1, 1), (2, 1, 1), (2, 2, 1)][: len(args.ranks)]
    runs = {}
    for rnd in range(args.rounds):
        for g in grids:
            for scene in ("cube", "cube_lj"):
                r = run_scene(scene, args.weak_size, g, args.steps, counter)
                runs.setdefault(f"{scene} {g}", []).append(r)
                print(f"round {rnd} {scene} {g}: loop/step {r['loop_s'] / r['steps']:.4g} s", flush=True)
    out = {"pingpong": pp, "load": os.getloadavg(), "runs": {k: medians(v) for k, v in runs.items()}}
    costs, scene = Costs(**fit["costs"]), Scene(**fit["scene"])
    net = Network(latency_s=pp["latency_s"], bandwidth_Bps=pp["bandwidth_Bps"], ranks_per_node=64,
                  reduce_latency_s=pp["latency_s"])
    L = args.weak_size
    check = []
    for g in grids:
        P = g[0] * g[1] * g[2]
        m = out["runs"][f"cube {g}"]
        lj = out["runs"][f"cube_lj {g}"]
        sc = Scene(**{**asdict(scene), "steps_per_build": m["steps"] / m["builds"]})
        pred = step_time(sc, costs, net, P * L ** 3 * sc.density, P, grid=g, periodic=(True, True, True))
        tr = traffic(sc, pred)
        check.append({"grid": list(g), "P": P, "ghosts_model": pred["ghosts"], "ghosts_measured": m["Nghost"]["ave"],
                      "sends_model": tr["sends"], "bytes_model": tr["bytes"], "reductions_model": tr["reductions"],
                      "counts_measured": m["counts_per_step"], "comm_model_s": pred["comm"],
                      "comm_measured_s": m["per_step"]["Comm"], "comm_range_s": m["per_step_range"]["Comm"],
                      "magi_step_s": m["per_step"]["loop"], "lj_step_s": lj["per_step"]["loop"],
                      "lj_comm_s": lj["per_step"]["Comm"], "lj_counts": lj["counts_per_step"]})
    t1, l1 = check[0]["magi_step_s"], check[0]["lj_step_s"]
    for c in check:
        c["magi_weak_eff"] = t1 / c["magi_step_s"]
        c["lj_weak_eff"] = l1 / c["lj_step_s"]
    out["check"] = check
    return out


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
            for n in (1e6, 1e5, 3e4, 1e4, 3e3):
                P = int(round(N / n))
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


def plot(fit: dict, net: Network, path: Path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    scenes = model_scenes(fit)
    scene, costs = scenes["gas"]
    for N, c in zip((1e6, 1e7, 1e8, 1e9), ("C0", "C1", "C2", "C3")):
        Ps = [int(p) for p in np.unique(np.logspace(0, np.log10(N / 100), 40).astype(int))]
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
    ap.add_argument("--cubes", type=int, nargs="+", default=[16, 20, 24, 28], help="1-rank cube sides")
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
        scene, size, gx, gy, gz, steps = args.rest
        return child(scene, float(size), (int(gx), int(gy), int(gz)), int(steps), args.child_out)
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
            for c in weak["check"]:
                print(json.dumps(c), flush=True)
    if args.what in ("model", "all"):
        net = Network(args.latency, args.bandwidth, args.ranks_per_node, args.latency)
        rows = extrapolate(fit, net)
        (out / "scaling_model.json").write_text(json.dumps({"network": asdict(net), "rows": rows}, indent=1))
        print_table(rows)
        plot(fit, net, Path(args.figure))


if __name__ == "__main__":
    main()
