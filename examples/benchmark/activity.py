"""Activity flags: what they save and what they cost in accuracy.

Two scenes, each run with activity off, on (threshold 0, exact) on with
thresholds, and the same three with the pair's neighbor lists near the
active set (neighbors near); one rank, same process settings:

hvi    : the report's copper disk at 5.55 km/s on an aluminium bumper, but
         with a bumper of radius 30 mm (5.4 disk radii) so that most of it
         is still at rest at t = 1 us; quarter domain, dx = 0.4 mm, h = 2 dx,
         the report's Hugoniots, G and Y0, Steinberg's Gamma0
         (magisph.materials COPPER_HVI, ALUMINIUM_HVI).
taylor : examples/taylor/in.taylor (dx = 0.38 mm) to t = 2 us, while the
         elastic precursor has crossed half the rod; the rod flies at
         221 m/s, so "at rest" is vref = (0, 0, -221 m/s).

For each run: core-seconds (LAMMPS loop time x CPU use), the pair
interactions and atom updates skipped (the fix's account), the ratio of
the cost to the cost with activity off against the fraction of work kept,
and the largest difference from the run with activity off (velocity
relative to the impact speed, density relative).

    python examples/benchmark/activity.py [--scenes hvi taylor] [--np N] [--balance N] [--variants ...]
                                          [--out runs/activity]
    python examples/benchmark/activity.py --plot [--out runs/activity]

--plot draws docs/figures/activity_cost.png from the recorded runs: the
cost of each run against the fraction of the pair work it kept, with the
proportional line and the issue's 20 % band.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
from pathlib import Path

import numpy as np

from magisph import env, io
from magisph.materials import ALUMINIUM_HVI, COPPER_HVI, num

REPO = env.REPO_ROOT

HVI = """
# Cu disk on a wide Al bumper, quarter domain (mm, us, mg: g/cc, km/s, GPa)
variable dx index 0.4
variable T index 1.0
variable act index off
units lj
dimension 3
boundary s s s
atom_style magi
atom_modify map array
lattice sc $(1/v_dx^3) origin 0.5 0.5 0.5
region box block 0 31 0 31 -3.0 4.0 units box
create_box 2 box
region bumper cylinder z 0 0 30.0 -2.87 0 units box
region disk cylinder z 0 0 5.59 0 3.45 units box
create_atoms 2 region bumper
create_atoms 1 region disk
reset_atoms id sort yes
""" + f"""magi/set type 1 mass $({num(COPPER_HVI.rho0)}*v_dx^3) rho {num(COPPER_HVI.rho0)} e 0 h $(2*v_dx)
magi/set type 2 mass $({num(ALUMINIUM_HVI.rho0)}*v_dx^3) rho {num(ALUMINIUM_HVI.rho0)} e 0 h $(2*v_dx)
group disk type 1
velocity disk set 0 0 -5.55 units box
pair_style magi
pair_coeff 1 1 {COPPER_HVI.pair_coeff()}
pair_coeff 2 2 {ALUMINIUM_HVI.pair_coeff()}
""" + """fix walls all magi/mirror xlo 0.0 ylo 0.0
fix step all magi/leapfrog cfl 0.3 tstop ${T} activity ${act}
# skin: the disk moves 0.08 mm per step, so a skin of 0.2 dx would rebuild
# the lists every step (a cost activity cannot skip)
neighbor $(0.75*v_dx) bin
neigh_modify every 1 delay 0 check yes
# on several ranks the active material (the corner around the disk) sits on
# few of them: bal > 0 shifts the cuts every bal steps to even out the
# active atoms (weight 1.1) against those at rest (0.1); with activity off
# every atom is active and this balances the atom counts
variable bal index 0
compute act all property/atom active
variable w atom 0.1+(c_act>0)
if "${bal} > 0" then "fix bal all balance ${bal} 1.05 shift xy 10 1.05 weight var w"
compute g all magi/global
thermo_style custom step time dt c_g[3] f_step[4]
thermo_modify norm no
thermo 20
compute q all property/atom rho e
run 100000
write_dump all custom dump.final id x y z vx vy vz c_q[1] modify sort id format float %.17g
"""

SCENES = {
    "hvi": {"script": HVI, "vars": {}, "vref": "0 0 0", "v0": 5.55},
    "taylor": {"script": None, "vars": {"T": "2e-6"}, "vref": "0 0 -221.0", "v0": 221.0},
}
VARIANTS = ["off", "on", "on threshold 1e-6", "on threshold 1e-4", "on neighbors near",
            "on threshold 1e-6 neighbors near", "on threshold 1e-4 neighbors near"]


def run(scene: str, variant: str, outdir: Path, nprocs: int = 1, balance: int = 0) -> dict:
    spec = SCENES[scene]
    outdir.mkdir(parents=True, exist_ok=True)
    if spec["script"]:
        text = spec["script"]
    else:
        taylor = (REPO / "examples" / "taylor" / "in.taylor").read_text()
        # the benchmark needs the final state with full precision
        text = taylor.split("dump d all custom")[0] + (
            "run 100000000\nwrite_dump all custom dump.final id x y z vx vy vz c_q[1] "
            "modify sort id format float %.17g\n")
    script = "in.scene"
    (outdir / script).write_text(text)
    act = variant if variant == "off" else variant.replace("on", f"on vref {spec['vref']}", 1)
    cmd = [str(env.lmp_executable()), "-in", script, "-log", "log.lammps", "-nocite", "-screen", "none",
           "-var", "act", act]
    for k, v in spec["vars"].items():
        cmd += ["-var", k, v]
    if balance:
        cmd += ["-var", "bal", str(balance)]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe", "--bind-to", "none"] + cmd
    env.ensure_plugin_path()
    subprocess.run(cmd, cwd=outdir, check=True, env=dict(os.environ))
    log = (outdir / "log.lammps").read_text()
    p = [int(v) for v in re.findall(r"pair interactions \(neighbor-list pairs\): (\d+) computed, (\d+) skipped", log)[-1]]
    u = [int(v) for v in re.findall(r"atom updates: (\d+) done, (\d+) skipped", log)[-1]]
    steps = int(re.findall(r"for (\d+) steps with", log)[0])
    # LAMMPS's timing breakdown of the run: seconds in Pair and Neigh
    # (times CPU use, so that a run slowed by other jobs compares: core-seconds)
    cpu = float(re.findall(r"([\d.]+)% CPU use", log)[0]) / 100.0
    sect = {k: cpu * float(v) for k, v in re.findall(r"^(Pair|Neigh)\s+\|\s+\S+\s+\|\s+(\S+)", log, re.M)[:2]}
    builds = int(re.findall(r"Neighbor list builds = (\d+)", log)[-1])
    x = io.dump_array(outdir / "dump.final")
    return {"scene": scene, "variant": variant, "cpu_s": io.cpu_seconds(outdir / "log.lammps"),
            "pairs_computed": p[0], "pairs_skipped": p[1], "updates_done": u[0], "updates_skipped": u[1],
            "steps": steps, "natoms": len(x), "state": x, "pair_s": sect.get("Pair"),
            "neigh_s": sect.get("Neigh"), "builds": builds}


def plot(results: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    f = np.linspace(0.0, 1.0, 2)
    ax.fill_between(f, f, 1.2 * f, color="0.9", label="proportional to 1.2x (target)")
    ax.plot(f, f, color="0.4", lw=1)
    marks = {"hvi": "o", "taylor": "s"}
    names = {"hvi": "HVI, wide bumper", "taylor": "Taylor, 2 us"}
    for scene in marks:
        for near, color in ((False, "tab:blue"), (True, "tab:red")):
            rows = [r for r in results if r["scene"] == scene and r["variant"] != "off"
                    and ("neighbors near" in r["variant"]) == near]
            if not rows:
                continue
            lists = "neighbors near" if near else "LAMMPS's lists"
            ax.scatter([r["pairs_kept"] for r in rows], [r["cost_over_off"] for r in rows], marker=marks[scene],
                       color=color, label=f"{names[scene]}, {lists}", zorder=3)
            for r in rows:
                thr = re.search(r"threshold (\S+)", r["variant"])
                ax.annotate(thr.group(1) if thr else "exact", (r["pairs_kept"], r["cost_over_off"]),
                            textcoords="offset points", xytext=(5, -9), fontsize=7)
    ax.set_xlim(0.0, 1.02)
    ax.set_ylim(0.0, 1.05)
    ax.set_xlabel("pairs kept (fraction of the run without activity)")
    ax.set_ylabel("core-seconds / run without activity")
    ax.set_title("activity flags: cost against the work kept (1 rank)")
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    print(f"figure: {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", nargs="*", default=list(SCENES))
    ap.add_argument("--out", type=Path, default=Path("runs/activity"))
    ap.add_argument("--np", type=int, default=1, help="MPI ranks of every run (core-seconds count them all)")
    ap.add_argument("--balance", type=int, default=0,
                    help="hvi: shift the domain cuts every N steps by active atoms (fix balance; 0: never)")
    ap.add_argument("--variants", nargs="*", default=VARIANTS,
                    help="activity values to run (the first is the reference; default: all)")
    ap.add_argument("--plot", action="store_true", help="draw docs/figures/activity_cost.png from the recorded runs")
    args = ap.parse_args()
    if args.variants[0] != "off":
        ap.error("--variants: the first must be off (the reference of the ratios)")
    if args.plot:
        plot(json.loads((args.out / "activity.json").read_text()), REPO / "docs" / "figures" / "activity_cost.png")
        return
    results = []
    for scene in args.scenes:
        base = None
        print(f"\n{scene}:")
        print(f"  {'activity':28s} {'core-s':>8s} {'pairs kept':>10s} {'updates kept':>12s} {'cost/off':>9s} "
              f"{'pair/off':>9s} {'neigh s':>8s} {'builds':>6s} {'max dv/v0':>10s} {'max drho/rho':>12s}")
        for variant in args.variants:
            r = run(scene, variant, args.out / scene / variant.replace(" ", "_"), args.np, args.balance)
            if base is None:
                base = r
            # against the pairs of the run without activity (with include
            # the lists hold fewer pairs)
            kept_p = r["pairs_computed"] / (base["pairs_computed"] + base["pairs_skipped"])
            kept_u = r["updates_done"] / (r["updates_done"] + r["updates_skipped"])
            dv = np.max(np.abs(r["state"][:, 4:7] - base["state"][:, 4:7])) / SCENES[scene]["v0"]
            drho = np.max(np.abs(r["state"][:, 7] - base["state"][:, 7]) / base["state"][:, 7])
            ratio = r["cpu_s"] / base["cpu_s"]
            pratio = r["pair_s"] / base["pair_s"]
            print(f"  {variant:28s} {r['cpu_s']:8.2f} {kept_p:10.3f} {kept_u:12.3f} {ratio:9.3f} {pratio:9.3f} "
                  f"{r['neigh_s']:8.2f} {r['builds']:6d} {dv:10.2e} {drho:12.2e}", flush=True)
            results.append({k: v for k, v in r.items() if k != "state"} |
                           {"pairs_kept": kept_p, "updates_kept": kept_u, "cost_over_off": ratio,
                            "pair_time_over_off": pratio,
                            "max_dv_over_v0": float(dv), "max_drho_over_rho": float(drho)})
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "activity.json").write_text(json.dumps(results, indent=1))
    print(f"\nrecorded: {args.out / 'activity.json'}")


if __name__ == "__main__":
    main()
