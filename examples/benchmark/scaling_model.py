"""The scaling model of pair_style magi past one machine (issue 19, item
3): pure functions, no LAMMPS or MPI. examples/benchmark/scaling.py fits
its constants on this machine and extrapolates; docs/performance.md,
"Scaling model (issue 19)", states the assumptions.

* what MAGI sends per ghost and phase (doubles_per_ghost, from the pack
  functions), the reductions per step;
* the ghost shell of a subdomain as LAMMPS's brick communication builds it
  (ghost_slabs), the swaps and sends per phase, the processor grid;
* the time per step of the slowest rank by term (step_time) and the
  parallel efficiency (efficiency);
* reading LAMMPS's run summary (parse_run_summary, ghost_cutoff).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

# ---------------------------------------------------------------------------
# what MAGI communicates: doubles per ghost atom and per phase, counted from
# the pack functions (src/atom_vec_magi.cpp; PairMagi::forward_size and
# reverse_size in src/pair_magi.cpp, the packing in src/pair_magi_comm.cpp).
# Comm timer: LAMMPS's own forward (x and v: pair magi sets
# comm->ghost_velocity), reverse (f + atom_style magi's fields_reverse drho,
# de) and borders (x, tag, type, mask, v + fields_border: rmass, rho, e, h,
# s[6], p, cs, divv, active, x0[3], v0). Pair timer: the pair's own forward
# of the state (rho, e, p, c [+ S 6, divv, h, alpha, balsara]) and, with
# strength, the reverse of the velocity gradient (9).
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
                box=None, interior=True):
    """Per-rank counts for a subdomain of n_local atoms on grid (px, py,
    pz): ghosts (all, and those that arrive by MPI messages), point-to-point
    sends per comm phase, listed pairs; with ranks_per_node, the ghost
    shell of the node's block (ranks_per_node subdomains, cbrt of it along
    each side), what the node's link carries in. box: the global domain's
    sides (the subdomain is box / grid); without it, the global domain is
    the cube that makes the subdomain a cube on a cubic grid, i.e. the
    subdomain is a cube of n_local atoms."""
    if box is None:
        side = (n_local / scene.density) ** (1.0 / 3.0)
        L = (side, side, side)
    else:
        L = tuple(box[d] / grid[d] for d in range(3))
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
    need = [swaps_needed(L[d], scene.rc) for d in range(3)]
    # one send per swap and direction with ghosts across a split dimension;
    # the exchange sends to one neighbour per side (Comm::exchange: one on a
    # grid of 2, whose two sides are the same rank)
    sends = sum(need[d] * sides[d] for d in range(3) if split[d])
    exch = sum(1 if grid[d] == 2 else 2 for d in range(3) if split[d])
    node = 0.0
    if ranks_per_node:
        k = ranks_per_node ** (1.0 / 3.0)
        node = scene.density * ghost_shell_volume(tuple(k * x for x in L), scene.rc, sides)
    # the face area through which atoms migrate, per split dimension
    area = sum(L[(d + 1) % 3] * L[(d + 2) % 3] for d in range(3) if split[d])
    return {"side": float(min(L)), "L": list(L), "ghosts": ghosts, "ghosts_messaged": messaged, "node_ghosts": node,
            "sends_per_phase": sends, "exchange_sends": exch, "split_dims": sum(split), "face_area": area,
            "pairs": n_local * scene.half_neighbours}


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
    mig = scene.density * scene.migrate_depth * c["face_area"]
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
              periodic=(False, False, False), box=None) -> dict:
    """Predicted seconds per step on the slowest (interior) rank, by term:
    'comm' is what LAMMPS's Comm timer holds, 'pair_comm' the pair's own
    messages (inside the Pair timer), 'reduce' the global reductions
    (inside Modify). Each message phase costs a latency per send, the
    wire time of its bytes, and the pack and unpack of every ghost double
    (the measured copy cost); on more ranks than a node holds, the wire
    time is that of the node's link carrying the node block's ghost shell
    (every rank of the node waits for it), within a node that of the
    rank's own bytes at the same bandwidth (the pair's phases: latency and
    wire only, their copies being in costs.pair_per_ghost). 'latency',
    'wire' and 'pack' split comm + pair_comm by that cause. box: the global domain (default:
    a cube of N atoms, on LAMMPS's grid for it)."""
    if box is None:
        lg = (N / scene.density) ** (1.0 / 3.0)
        box = (lg, lg, lg)
    grid = grid or proc_grid(P, box)
    c = rank_counts(scene, N / P, grid, periodic, net.ranks_per_node if P > net.ranks_per_node else 0, box)
    t = {"pair": costs.pair_per_pair * c["pairs"] + costs.pair_per_ghost * c["ghosts"],
         "neigh": (costs.neigh_per_pair * c["pairs"] + costs.neigh_per_ghost * c["ghosts"]) / scene.steps_per_build,
         "modify": costs.modify_per_atom * N / P, "comm": 0.0, "pair_comm": 0.0}
    part = {"latency": 0.0, "wire": 0.0, "pack": 0.0}
    for name, timer, freq, n, dpg, g, gm, gn in comm_phases(scene, c):
        # the pair's own phases: their pack and unpack are in the fitted
        # per-ghost pair cost already (on 1 rank the Pair timer holds them)
        pack = costs.copy_per_double * dpg * g if timer == "Comm" else 0.0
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
