"""Throughput of pair_style magi against stock LAMMPS SPH styles, on the same
particles, cutoffs and neighbor settings, in one process.

    python bench.py [--steps N] [--case gas|solid2|solid4|all]
    mpirun -np 2 python bench.py ...          (same, on 2 ranks)

gas    : the shock-tube lattice of examples/PACKAGES/sph/shock_tube/shock3d.lmp
         (16,064 particles, spacing 1, kernel support 4) with
         pair sph/rhosum + sph/idealgas + fix sph, against pair magi (ideal gas,
         continuity density, viscosity) + fix magi/leapfrog.
solid2 : ARMCO iron rod, radius 3.8 mm, length 25.4 mm, simple cubic 0.38 mm
solid4   (about 21,000 particles), support 2 or 4 spacings, moving at 221 m/s:
         pair smd/ulsph (linear EOS, linear-plastic strength) + fix
         smd/integrate_ulsph, against pair magi (linear EOS, elastic-plastic)
         + fix magi/leapfrog.
Both run with the same time step (the stock example's fixed step; MAGI's
CFL step capped to it with dtmax), so both rebuild neighbor lists equally
often. Prints katom-step/s of each and the ratio magi/stock.

    python bench.py --memory       bytes per atom of MAGI and the stock styles
                                   (LAMMPS's own memory count at two sizes)
    Each case also runs lj/cut on the same particles, cutoff and neighbor
    settings (--no-lj: not), its lists rebuilt no more often than MAGI's
    run rebuilt them, and prints MAGI's throughput over its and the list
    builds of each run.

    python bench.py --simd sse2,avx2,avx512 [--rounds 3]
                                   MAGI at each vector level of the pair
                                   loop's block form (pair_style magi simd),
                                   rounds alternating, medians of per-round
                                   ratios to stock and to lj/cut

    python bench.py --terms        the cost of each optional physics term:
                                   the solid4 rod with strength, viscosity
                                   wall heating and artificial stress switched on

    python bench.py --sections [--rounds 3] [--figure F.png]
                                   where each step's time goes: LAMMPS's
                                   timer sections (Pair, Neigh, Comm,
                                   Modify, Other) of stock, MAGI and lj/cut
                                   per case, and the Pair time MAGI would
                                   need for the case's target ratio to
                                   stock (TARGETS) with its other sections
                                   as measured, beside lj/cut's Pair time

    python bench.py --threads 2 [--rounds 5] [--case gas]
                                   each case with 'package omp T' and 'suffix
                                   omp' at T = 1 and T = 2 threads, in the same
                                   process: magi/omp, the stock styles (LAMMPS
                                   has no /omp variant of sph/rhosum,
                                   sph/idealgas or smd/ulsph: they stay serial,
                                   only their neighbor builds are threaded) and
                                   lj/cut/omp; rounds alternate the styles. A
                                   table of medians: each style's 1 -> T
                                   speed-up, MAGI against stock at 1 and T
                                   threads, the load average beside each round.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import time

# numpy's OpenBLAS threads spin on the cores LAMMPS runs on; the benchmark
# does no linear algebra
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

# Stock pair sph/idealgas (LAMMPS 4Feb2025) never sets viscosity[j][i] for
# types i < j: its init_one mirrors only the cutoff. In the stock gas a pair
# of a type-2 atom with a type-1 neighbor reads that uninitialised value
# (valgrind traces it to PairSPHIdealGas::allocate); in a process that has
# freed memory before (an earlier style or round of this bench) it was
# garbage, at times NaN, and the run stopped ("Non-numeric atom coords").
# The bench runs itself with glibc's fresh allocations zero-filled (malloc
# perturb 255), so those pairs read 0 in every run and round: the stock gas
# has no viscosity between a type-2 atom and its type-1 neighbors. Before
# MPI starts, so every rank does the same (docs/performance.md). Only when
# run as a script: scaling.py imports the scenes from here.
if __name__ == "__main__" and sys.platform.startswith("linux") and "MAGISPH_BENCH_ZEROED" not in os.environ:
    _env = dict(os.environ, MAGISPH_BENCH_ZEROED="1")
    _tun = _env.get("GLIBC_TUNABLES")
    _env["GLIBC_TUNABLES"] = (_tun + ":" if _tun else "") + "glibc.malloc.perturb=255"
    os.execve(sys.executable, [sys.executable] + sys.argv, _env)

from mpi4py import MPI

from magisph import env
from magisph.materials import ARMCO_IRON_BENCH as IRON
from magisph.materials import num

GAS_LATTICE = """
units lj
boundary s p p
{style}
region box block -100 150 -4 4 -4 4 units box
create_box 2 box
lattice sc 1.0
create_atoms 1 box
region right block 1 EDGE EDGE EDGE EDGE EDGE units box
set region right type 2
neighbor 0.5 bin
neigh_modify every 5 delay 0 check yes
"""

GAS_STOCK = GAS_LATTICE.format(style="atom_style sph") + """
mass 1 1
mass 2 0.25
set type 1 sph/e 2.5
set type 2 sph/e 0.625
set type 1 sph/rho 1.0
set type 2 sph/rho 0.25
pair_style hybrid/overlay sph/rhosum 1 sph/idealgas
pair_coeff * * sph/rhosum 4.0
pair_coeff * * sph/idealgas 0.75 4.0
fix integration_fix all sph
fix 1 all setforce NULL 0.0 0.0
timestep 0.05
"""

GAS_MAGI = GAS_LATTICE.format(style="atom_style magi\natom_modify map array") + """
magi/set type 1 mass 1.0 rho 1.0 e 2.5 h 2.0
magi/set type 2 mass 0.25 rho 0.25 e 2.5 h 2.0
pair_style magi density continuity viscosity 0.75 0.0 0.1
pair_coeff * * eos ideal/gas 1.4
fix 1 all setforce NULL 0.0 0.0
fix step all magi/leapfrog cfl 0.3 dtmax 0.05
"""

# ARMCO iron in SI units (magisph.materials.ARMCO_IRON_BENCH): rho0 7890
# kg/m^3, bulk sound speed 4569 m/s, G = 81.8 GPa, Y0 = 0.35 GPa (see
# docs/performance.md for sources)
ROD = """
units si
dimension 3
boundary s s s
{style}
atom_modify map array
lattice sc 0.00038
region rod cylinder z 0 0 0.0038 0 0.0254 units box
region box block -0.005 0.005 -0.005 0.005 -0.001 0.027 units box
create_box 1 box
create_atoms 1 region rod
neighbor {skin} bin
neigh_modify every 5 delay 0 check yes
velocity all set 0 0 -221.0 units box
"""


def solid_stock(support):
    d = support * 0.00038
    return ROD.format(style="atom_style smd\ncomm_modify vel yes", skin=0.1 * d) + f"""
set group all volume {0.00038 ** 3}
set group all smd/mass/density {num(IRON.rho0)}
set group all diameter {d}
set group all smd/contact/radius {0.00019}
pair_style smd/ulsph *DENSITY_CONTINUITY *VELOCITY_GRADIENT *NO_GRADIENT_CORRECTION
pair_coeff 1 1 *COMMON {num(IRON.rho0)} {num(IRON.c0)} 0.5 1.0 0.0 &
           *EOS_LINEAR &
           *STRENGTH_LINEAR_PLASTIC {num(IRON.G)} {num(IRON.Y0)} 0.0 &
           *END
fix integration_fix all smd/integrate_ulsph
timestep 1e-8
"""


def solid_magi(support, strength=True, viscosity=True, wallheat=False, astress=False, extra="", visc_opts=""):
    d = support * 0.00038
    visc = f"viscosity 0.5 1.0 0.1 {visc_opts}" if viscosity else "viscosity off"
    st = IRON.strength("elastic/plastic" if strength else "none")
    heat = "wallheat 0.5 1.0" if wallheat else ""
    if astress:
        visc += " artificial/stress 1.0 4"
    return ROD.format(style="atom_style magi", skin=0.1 * d) + f"""
magi/set group all mass {IRON.rho0 * 0.00038 ** 3} rho {num(IRON.rho0)} e 0 h {d / 2}
pair_style magi density continuity {visc} {heat} {extra}
pair_coeff 1 1 {IRON.eos("linear")} {st}
fix step all magi/leapfrog cfl 0.3 dtmax 1e-8
"""


TERMS = [
    ("hydro only (no strength, no viscosity)", dict(strength=False, viscosity=False)),
    ("+ viscosity", dict(strength=False, viscosity=True)),
    ("+ strength", dict(strength=True, viscosity=True)),
    ("+ wall heating", dict(strength=True, viscosity=True, wallheat=True)),
    ("+ artificial stress", dict(strength=True, viscosity=True, wallheat=True, astress=True)),
    # the options of issues 16 and 17, each on the viscosity + strength rod
    ("strength, kernel wendland/c4", dict(strength=True, viscosity=True, extra="kernel wendland/c4")),
    ("strength, kernel quintic (support 3h)", dict(strength=True, viscosity=True, extra="kernel quintic")),
    ("strength, viscosity switch morris", dict(strength=True, viscosity=True, visc_opts="switch morris")),
    ("strength, balsara", dict(strength=True, viscosity=True, visc_opts="balsara yes")),
    ("strength, gradient corrected", dict(strength=True, viscosity=True, extra="gradient corrected")),
    # the total-Lagrangian form (two passes, its own step); the step per
    # step is the same (dtmax), so this is the cost per step, not per time
    ("strength, formulation total hourglass 0", dict(strength=True, viscosity=True,
                                                     extra="formulation total hourglass 0")),
    ("strength, formulation total hourglass 10", dict(strength=True, viscosity=True, extra="formulation total")),
    ("strength, total hourglass 10 hgform potential", dict(strength=True, viscosity=True,
                                                           extra="formulation total hourglass 10 hgform potential")),
    ("strength, total hourglass 10 fit quadratic", dict(strength=True, viscosity=True,
                                                        extra="formulation total hourglass 10 fit quadratic")),
    ("strength, total hourglass 10 hgform potential fit quadratic",
     dict(strength=True, viscosity=True, extra="formulation total hourglass 10 hgform potential fit quadratic")),
]


def gas_magi(options: str) -> str:
    """The gas scene with other pair_style magi options (the density form
    and the viscosity included)."""
    return GAS_MAGI.replace("pair_style magi density continuity viscosity 0.75 0.0 0.1",
                            f"pair_style magi {options}")


# the gas options (gases only: conduction, the Riemann solver)
GAS_TERMS = [
    ("gas, viscosity (the bench's)", "density continuity viscosity 0.75 0.0 0.1"),
    ("gas, summation density", "density summation viscosity 0.75 0.0 0.1"),
    ("gas, conduction price", "density continuity viscosity 0.75 0.0 0.1 conduction price"),
    ("gas, switch morris", "density continuity viscosity 0.75 0.0 0.1 switch morris"),
    ("gas, viscosity riemann", "density continuity viscosity riemann"),
    ("gas, kernel wendland/c4", "density continuity viscosity 0.75 0.0 0.1 kernel wendland/c4"),
]


# lj/cut on the same particles, cutoff and neighbor settings: the floor of
# a pair loop that reads positions and writes forces (issue 19). epsilon
# is tiny, so nothing moves but what the scene's velocities move. The rod
# moves as a whole, so its lists are rebuilt as often as the SPH styles'
# are; the gas lattice has no velocities and would never rebuild its lists
# while the SPH gas rebuilds them every 5-6 steps: each lj/cut reference
# runs with its rebuilds forced no more often than MAGI's run of the same
# case rebuilt (lj_matched).
GAS_LJ = GAS_LATTICE.format(style="atom_style atomic\natom_modify map array") + """
mass * 1.0
pair_style lj/cut 4.0
pair_coeff * * 1e-12 1.0
fix integration_fix all nve
fix 1 all setforce NULL 0.0 0.0
timestep 0.05
"""


def solid_lj(support):
    d = support * 0.00038
    # the mass before the rod's velocity command, which needs it
    rod = ROD.format(style="atom_style atomic", skin=0.1 * d).replace(
        "velocity all set", f"mass * {IRON.rho0 * 0.00038 ** 3}\nvelocity all set")
    return rod + f"""
pair_style lj/cut {d}
pair_coeff * * 1e-30 0.00038
fix integration_fix all nve
timestep 1e-8
"""


def memory_mb(setup: str, comm) -> float:
    """LAMMPS's own count of its memory per rank (the 'Per MPI rank memory
    allocation' line, Mbytes, average over ranks) after the set-up of a run."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "log.lammps") if comm.rank == 0 else "none"
        lmp = env.lammps_instance(cmdargs=["-screen", "none", "-log", log, "-nocite"], comm=comm, quiet=False)
        lmp.commands_string(setup)
        lmp.command("run 0 post no")
        lmp.close()
        mb = None
        if comm.rank == 0:
            with open(log) as fh:
                for line in fh:
                    if line.startswith("Per MPI rank memory allocation"):
                        mb = float(line.split("=")[1].split("|")[1])
    return comm.bcast(mb, root=0)


def bytes_per_atom(setup_of, sizes, comm) -> float:
    """Bytes per atom: the difference of LAMMPS's memory count at two sizes
    over the difference of their atom counts (what grows with the atoms:
    atom arrays, per-atom records, neighbor lists; not the fixed part)."""
    out = []
    for s in (setup_of(z) for z in sizes):
        lmp = env.lammps_instance(comm=comm)
        lmp.commands_string(s)
        natoms = lmp.get_natoms()
        lmp.close()
        out.append((memory_mb(s, comm), natoms))
    (m1, a1), (m2, a2) = out
    return (m2 - m1) * 1024 * 1024 / (a2 - a1)


# issue 19's MAGI/stock targets per case
TARGETS = {"gas": 2.5, "gas_sum": 1.8, "solid2": 2.0, "solid4": 2.0}
STEP_SECTIONS = ("Pair", "Neigh", "Comm", "Modify", "Other")


def measure(setup: str, steps: int, comm, log: str | None = None) -> dict:
    """One timed run of `steps` steps after a 10-step warm-up: throughput,
    and the run's neighbor list builds (nbuild before and after: the run
    summary's count runs on from the warm-up's under pre no). log: the
    timed run logged to this file with its summary (post yes), whose timer
    sections come back under 'sections', in seconds per step (Pair, Neigh,
    Comm, Modify, Other; 'total': the loop time), read with
    scaling_model's reader."""
    lmp = env.lammps_instance(comm=comm)
    try:
        lmp.commands_string(setup)
        lmp.command("run 10")     # warm-up: neighbor lists, memory
        builds = lmp.get_thermo("nbuild")
        if log:
            lmp.command(f"log {log}")
        comm.Barrier()
        t0 = time.perf_counter()
        lmp.command(f"run {steps} pre no" + ("" if log else " post no"))
    except env.LammpsError as err:
        # which of a case's runs stopped: its pair style and threads
        what = "; ".join(line for line in setup.splitlines() if line.startswith(("pair_style", "package")))
        raise RuntimeError(f"the run of '{what}' stopped: {err}") from err
    comm.Barrier()
    wall = time.perf_counter() - t0
    if log:
        lmp.command("log none")
    natoms = lmp.get_natoms()
    out = {"natoms": natoms, "steps": steps, "wall_s": wall,
           "katom_step_per_s": natoms * steps / wall / 1e3,
           "builds": int(round(lmp.get_thermo("nbuild") - builds))}
    lmp.close()
    if log:
        sections = None
        if comm.rank == 0:
            from scaling_model import parse_run_summary
            with open(log) as fh:
                summary = parse_run_summary(fh.read())
            sections = {k: summary["timers"][k]["avg"] / steps for k in STEP_SECTIONS if k in summary["timers"]}
            sections["total"] = summary["loop_s"] / steps
        out["sections"] = comm.bcast(sections, root=0)
    return out

CASES = {
    "gas": (GAS_STOCK, GAS_MAGI, "sph/rhosum + sph/idealgas"),
    "gas_sum": (GAS_STOCK, gas_magi("density summation viscosity 0.75 0.0 0.1"), "sph/rhosum + sph/idealgas"),
    "solid2": (solid_stock(2), solid_magi(2), "smd/ulsph"),
    "solid4": (solid_stock(4), solid_magi(4), "smd/ulsph"),
}
# the lj/cut reference of each case (same particles, cutoff, neighbor settings)
LJ = {"gas": GAS_LJ, "gas_sum": GAS_LJ, "solid2": solid_lj(2), "solid4": solid_lj(4)}


def lj_matched(setup: str, steps: int, builds: int) -> str:
    """An lj/cut reference whose neighbor lists are rebuilt every k steps
    with k = ceil(steps / builds): at most as often as a run that rebuilt
    them `builds` times in `steps` steps (its measure()['builds']), so that
    the reference does no less neighbor work per step than the pair style
    it is the floor of. builds = 0: the scene's own neighbor settings."""
    if builds <= 0:
        return setup
    every = -(-steps // builds)
    return setup + f"neigh_modify every {every} delay 0 check no\n"


def sections_bench(args, comm) -> dict:
    """--sections: per case and round, stock, MAGI and lj/cut (rebuilding its
    lists as often as MAGI's run did) with their timer sections; medians of
    the rounds. 'pair_needed_ms': MAGI's Pair time per step that would give the
    case's target ratio with its other sections as measured (stock total /
    target - MAGI's non-pair time)."""
    import tempfile
    names = list(CASES) if args.case == "all" else [args.case]
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "run.log")
        for name in names:
            stock, magi, label = CASES[name]
            rounds = []
            for rnd in range(args.rounds):
                r = {}
                for style, setup in (("stock", stock), ("magi", magi), ("lj", LJ[name])):
                    if style == "lj":    # rebuilds no more often than MAGI's run (lj_matched)
                        setup = lj_matched(setup, args.steps, r["magi"]["builds"])
                    m = measure(setup, args.steps, comm, log)
                    r[style] = {**m["sections"], "builds": m["builds"]}
                rounds.append(r)
            med = {style: {k: median([r[style][k] for r in rounds]) for k in (*STEP_SECTIONS, "total", "builds")}
                   for style in ("stock", "magi", "lj")}
            magi_rest = med["magi"]["total"] - med["magi"]["Pair"]
            o = {"rounds": rounds, "median_ms": {s: {k: v * 1e3 if k != "builds" else v for k, v in d.items()}
                                                  for s, d in med.items()},
                 "target": TARGETS[name], "ratio": median([r["stock"]["total"] / r["magi"]["total"] for r in rounds]),
                 "pair_needed_ms": (med["stock"]["total"] / TARGETS[name] - magi_rest) * 1e3}
            out[name] = o
            if comm.rank == 0:
                print(f"\n{name} ({label}), {args.steps} steps, median of {args.rounds} round(s), ms per step:")
                print(f"  {'style':6s} " + " ".join(f"{k:>7s}" for k in (*STEP_SECTIONS, "total")) + "  builds")
                for style in ("stock", "magi", "lj"):
                    d = o["median_ms"][style]
                    print(f"  {style:6s} " + " ".join(f"{d[k]:7.2f}" for k in (*STEP_SECTIONS, "total")) +
                          f"  {d['builds']:6.0f}")
                print(f"  magi/stock {o['ratio']:.2f} (target {o['target']}); with MAGI's other sections as "
                      f"they are, the target needs its Pair at {o['pair_needed_ms']:.2f} ms "
                      f"(now {o['median_ms']['magi']['Pair']:.2f}; lj/cut's Pair {o['median_ms']['lj']['Pair']:.2f})",
                      flush=True)
    return out


def plot_sections(out: dict, path: str) -> None:
    """--sections --figure: per case, each style's step as stacked timer
    sections (ms per step, medians), and the Pair time MAGI's target needs
    as a line across MAGI's bar."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    styles = ("stock", "magi", "lj")
    labels = {"stock": "stock", "magi": "MAGI", "lj": "lj/cut"}
    fig, axes = plt.subplots(1, len(out), figsize=(3.2 * len(out), 4.0), squeeze=False)
    for ax, (name, o) in zip(axes[0], out.items()):
        med = o["median_ms"]
        bottom = [0.0] * len(styles)
        for k, sec in enumerate(STEP_SECTIONS):
            vals = [med[st][sec] for st in styles]
            ax.bar(range(len(styles)), vals, bottom=bottom, color=f"C{k}", label=sec)
            bottom = [b + v for b, v in zip(bottom, vals)]
        need = o["pair_needed_ms"]
        ax.plot([0.6, 1.4], [need, need], "k--", lw=1.2, label="MAGI Pair for target")
        ax.set_xticks(range(len(styles)), [labels[st] for st in styles])
        ax.set_title(f"{name}: MAGI/stock {o['ratio']:.2f} (target {o['target']})", fontsize=9)
        ax.set_ylabel("ms per step")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"figure: {path}", flush=True)


def gas_sized(setup: str, xmax: int) -> str:
    """The gas lattice with its box from -100 to xmax (sizes for the memory count)."""
    return setup.replace("region box block -100 150", f"region box block -100 {xmax}")


def rod_sized(setup: str, length_mm: float) -> str:
    """The rod with another length (sizes for the memory count)."""
    return setup.replace("0 0.0254 units box", f"0 {length_mm * 1e-3} units box").replace(
        "-0.001 0.027 units box", f"-0.001 {length_mm * 1e-3 + 0.0016} units box")


# bytes per atom of each style's set-up: the gas geometry, the support-2 rod
MEMORY = [
    ("gas, MAGI (atom_style magi, pair magi, fix magi/leapfrog)", lambda z: gas_sized(GAS_MAGI, z), (150, 400)),
    ("gas, stock (atom_style sph, sph/rhosum + sph/idealgas)", lambda z: gas_sized(GAS_STOCK, z), (150, 400)),
    ("gas, lj/cut (atom_style atomic)", lambda z: gas_sized(GAS_LJ, z), (150, 400)),
    ("rod support 2, MAGI", lambda z: rod_sized(solid_magi(2), z), (25.4, 50.8)),
    ("rod support 2, smd/ulsph (atom_style smd)", lambda z: rod_sized(solid_stock(2), z), (25.4, 50.8)),
]


def with_simd(setup: str, level: str) -> str:
    """setup with pair_style magi's vector level set (simd: auto, sse2, avx2, avx512)."""
    out, n = re.subn(r"^(pair_style magi\S*)( .*)?$", lambda m: f"{m.group(1)}{m.group(2) or ''} simd {level}",
                     setup, count=1, flags=re.M)
    assert n == 1, "no pair_style magi line"
    return out


def omp(setup: str, nthreads: int) -> str:
    """setup with LAMMPS's OPENMP package on nthreads threads: every style
    with an /omp variant takes it (pair magi/omp, lj/cut/omp, fix nve/omp,
    the neighbor builds); sph/rhosum, sph/idealgas, fix sph and smd/ulsph
    have none (LAMMPS 4Feb2025) and run serial."""
    return f"package omp {nthreads}\nsuffix omp\n" + setup


def median(values):
    v = sorted(values)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def threads_bench(args, comm) -> dict:
    """--threads N: rounds of every case's three styles at 1 and N threads;
    speed-ups and ratios are medians of per-round values (same round, same
    load), printed as a table."""
    names = list(CASES) if args.case == "all" else [args.case]
    nt = args.threads
    rows = {name: [] for name in names}
    for rnd in range(args.rounds):
        for name in names:
            stock, magi, _ = CASES[name]
            r = {}
            for t in (1, nt):
                m = {}
                for style, setup in (("stock", stock), ("magi", magi), ("lj", LJ[name])):
                    if style == "lj":    # rebuilds no more often than MAGI's run (lj_matched)
                        setup = lj_matched(setup, args.steps, m["magi"]["builds"])
                    m[style] = measure(omp(setup, t), args.steps, comm)
                    r[(style, t)] = m[style]["katom_step_per_s"]
            load = os.getloadavg()[0]
            rows[name].append({"load": load, **{f"{s}_{t}": v for (s, t), v in r.items()}})
            if comm.rank == 0:
                print(f"round {rnd + 1} {name:7s} load {load:4.2f}: " + ", ".join(
                    f"{s} {t}t {v:8.1f}" for (s, t), v in r.items()) + " katom-step/s", flush=True)
    out = {}
    if comm.rank == 0:
        print(f"\nthreads 1 -> {nt}, {comm.size} rank(s), {args.steps} steps, median of {args.rounds} round(s)"
              " (per-round ratios); katom-step/s at 1 and {nt} threads".replace("{nt}", str(nt)))
        print(f"{'case':8s} {'load':>9s} {'magi 1t':>9s} {'magi Nt':>9s} {'x magi':>7s} {'x stock':>7s} "
              f"{'x lj':>6s} {'x m/lj':>7s} {'m/s 1t':>7s} {'m/s Nt':>7s} {'m/lj 1t':>7s} {'m/lj Nt':>7s}")
    for name, rs in rows.items():
        med = lambda f: median([f(r) for r in rs])  # noqa: E731
        o = {
            "rounds": rs,
            "load_min": min(r["load"] for r in rs), "load_max": max(r["load"] for r in rs),
            "magi_1": med(lambda r: r["magi_1"]), f"magi_{nt}": med(lambda r: r[f"magi_{nt}"]),
            "speedup_magi": med(lambda r: r[f"magi_{nt}"] / r["magi_1"]),
            "speedup_stock": med(lambda r: r[f"stock_{nt}"] / r["stock_1"]),
            "speedup_lj": med(lambda r: r[f"lj_{nt}"] / r["lj_1"]),
            # the target's own quantity: MAGI's speed-up over lj/cut/omp's in the same round
            "speedup_magi_lj": med(lambda r: (r[f"magi_{nt}"] / r["magi_1"]) / (r[f"lj_{nt}"] / r["lj_1"])),
            "magi_stock_1": med(lambda r: r["magi_1"] / r["stock_1"]),
            f"magi_stock_{nt}": med(lambda r: r[f"magi_{nt}"] / r[f"stock_{nt}"]),
            "magi_lj_1": med(lambda r: r["magi_1"] / r["lj_1"]),
            f"magi_lj_{nt}": med(lambda r: r[f"magi_{nt}"] / r[f"lj_{nt}"]),
        }
        out[name] = o
        if comm.rank == 0:
            print(f"{name:8s} {o['load_min']:4.2f}-{o['load_max']:4.2f} {o['magi_1']:9.1f} {o[f'magi_{nt}']:9.1f} "
                  f"{o['speedup_magi']:7.2f} {o['speedup_stock']:7.2f} {o['speedup_lj']:6.2f} "
                  f"{o['speedup_magi_lj']:7.2f} "
                  f"{o['magi_stock_1']:7.2f} {o[f'magi_stock_{nt}']:7.2f} {o['magi_lj_1']:7.2f} "
                  f"{o[f'magi_lj_{nt}']:7.2f}", flush=True)
    if comm.rank == 0:
        print("x: speed-up 1 -> N threads; x m/lj: MAGI's over lj/cut/omp's (the same round); m/s: MAGI over stock "
              "(smd/ulsph: serial at N); m/lj: over lj/cut/omp")
    return out


def write_json(args, comm, results) -> None:
    """--json: the results to that file (rank 0)."""
    if comm.rank == 0 and args.json:
        with open(args.json, "w") as fh:
            json.dump(results, fh, indent=1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--case", default="all", choices=["all", *CASES])
    ap.add_argument("--json", help="write the results to this file")
    ap.add_argument("--terms", action="store_true", help="cost of each optional physics term")
    ap.add_argument("--memory", action="store_true", help="bytes per atom of each style (LAMMPS's count)")
    ap.add_argument("--no-lj", action="store_true", help="skip the lj/cut reference runs")
    ap.add_argument("--threads", type=int, default=0, help="package omp: 1 against this many threads")
    ap.add_argument("--rounds", type=int, default=3, help="rounds of --threads or --simd (medians)")
    ap.add_argument("--sections", action="store_true", help="timer sections of each style, and the Pair time "
                    "each case's target needs")
    ap.add_argument("--figure", help="with --sections: the sections as stacked bars to this file (png)")
    ap.add_argument("--simd", help="MAGI at each of these pair_style magi simd levels (e.g. sse2,avx2,avx512), "
                    "--rounds rounds, medians")
    args = ap.parse_args()
    comm = MPI.COMM_WORLD
    results = {}
    if args.sections:
        results = sections_bench(args, comm)
        if comm.rank == 0 and args.figure:
            plot_sections(results, args.figure)
        write_json(args, comm, results)
        return
    if args.threads:
        results = threads_bench(args, comm)
        write_json(args, comm, results)
        return
    if args.memory:
        for label, setup_of, sizes in MEMORY:
            b = bytes_per_atom(setup_of, sizes, comm)
            results[label] = b
            if comm.rank == 0:
                print(f"memory {label:58s} {b:8.0f} bytes/atom", flush=True)
        write_json(args, comm, results)
        return
    if args.terms:
        base = None
        for label, opts in TERMS:
            r = measure(solid_magi(4, **opts), args.steps, comm)
            base = base or r["katom_step_per_s"]
            results[label] = r
            if comm.rank == 0:
                print(f"solid4 {label:42s} {r['katom_step_per_s']:8.1f} katom-step/s, "
                      f"cost x{base / r['katom_step_per_s']:.2f}", flush=True)
        gbase = None
        for label, extra in GAS_TERMS:
            r = measure(gas_magi(extra), args.steps, comm)
            gbase = gbase or r["katom_step_per_s"]
            results[label] = r
            if comm.rank == 0:
                print(f"gas    {label:42s} {r['katom_step_per_s']:8.1f} katom-step/s, "
                      f"cost x{gbase / r['katom_step_per_s']:.2f}", flush=True)
        write_json(args, comm, results)
        return
    levels = args.simd.split(",") if args.simd else [None]
    rounds = args.rounds if args.simd else 1
    table = {}    # (case, level) -> per-round ratios to stock and to lj/cut
    for rnd in range(rounds):
        for name in CASES if args.case == "all" else [args.case]:
            stock, magi, label = CASES[name]
            a = measure(stock, args.steps, comm)
            c = None
            for level in levels:
                setup = with_simd(magi, level) if level else magi
                b = measure(setup, args.steps, comm)
                if c is None and not args.no_lj:
                    # after the first MAGI run: the reference rebuilds its
                    # lists at most as often (every level rebuilds alike)
                    c = measure(lj_matched(LJ[name], args.steps, b["builds"]), args.steps, comm)
                ratio = b["katom_step_per_s"] / a["katom_step_per_s"]
                key = name if level is None else f"{name} simd {level}"
                results.setdefault(key, []).append({"stock": a, "magi": b, "ratio": ratio, "ranks": comm.size})
                lj = ""
                if c:
                    results[key][-1]["lj"] = c
                    results[key][-1]["of_lj"] = b["katom_step_per_s"] / c["katom_step_per_s"]
                    lj = (f"; lj/cut {c['katom_step_per_s']:9.1f}, magi/lj {results[key][-1]['of_lj']:.2f}"
                          f"; list builds stock/magi/lj {a['builds']}/{b['builds']}/{c['builds']}")
                table.setdefault(key, []).append((ratio, results[key][-1].get("of_lj", float("nan"))))
                if comm.rank == 0:
                    tag = f" simd {level}" if level else ""
                    print(f"{name:7s} {a['natoms']:6d} atoms, {comm.size} rank(s): {label}: "
                          f"{a['katom_step_per_s']:9.1f} katom-step/s; magi{tag}: {b['katom_step_per_s']:9.1f} "
                          f"katom-step/s; ratio {ratio:.2f}{lj}", flush=True)
        if comm.rank == 0 and args.simd:
            print(f"round {rnd + 1}: load average {os.getloadavg()[0]:.2f}", flush=True)
    if comm.rank == 0 and args.simd:
        print(f"\nmedians of {rounds} round(s), per-round ratios:")
        for key, rows in table.items():
            print(f"  {key:22s} magi/stock {median([r[0] for r in rows]):.2f}  magi/lj "
                  f"{median([r[1] for r in rows]):.2f}")
    if not args.simd:
        results = {k: v[0] for k, v in results.items()}
    write_json(args, comm, results)


if __name__ == "__main__":
    main()
