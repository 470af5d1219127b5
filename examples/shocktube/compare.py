"""LAMMPS's 3-D shock tube with the stock SPH styles and with pair_style magi,
from one driver: L1 errors of density, velocity and pressure against the
exact solution LAMMPS ships (exact_solution.dat, t = 20), wall times, and an
overlay plot.

    python compare.py [--outdir DIR] [--forms summation continuity]
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np

from magisph import env

HERE = Path(__file__).resolve().parent
GAMMA = 1.4


def run(script: str, outdir: Path, extra=()):
    env.ensure_plugin_path()
    t0 = time.time()
    subprocess.run([str(env.lmp_executable()), "-in", script, "-log", "none", "-nocite", *extra],
                   cwd=outdir, check=True, stdout=subprocess.DEVNULL)
    return time.time() - t0


def load(dump: Path, stock: bool):
    d = np.loadtxt(dump, skiprows=9)
    typ, x, vx, rho, e = d[:, 1], d[:, 2], d[:, 5], d[:, 8], d[:, 9]
    if stock:    # LAMMPS SPH stores energy per particle; masses 1 and 0.25
        e = e / np.where(typ == 2, 0.25, 1.0)
    return x, rho, vx, (GAMMA - 1.0) * rho * e


def l1(x, values, exact):
    sel = (x > exact[0, 0]) & (x < exact[-1, 0])
    return [float(np.mean(np.abs(v[sel] - np.interp(x[sel], exact[:, 0], exact[:, c]))))
            for c, v in ((1, values[0]), (2, values[1]), (3, values[2]))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--outdir", type=Path, default=Path("runs/shocktube"))
    ap.add_argument("--forms", nargs="+", default=["summation", "continuity"])
    args = ap.parse_args()
    out = args.outdir
    out.mkdir(parents=True, exist_ok=True)
    for f in ("in.shocktube_stock", "in.shocktube_magi", "exact_solution.dat"):
        shutil.copy(HERE / f, out / f)
    exact = np.loadtxt(out / "exact_solution.dat")
    results = {}
    wall = run("in.shocktube_stock", out)
    x, *vals = load(out / "dump.shocktube_stock.final", True)
    results["stock sph/rhosum + sph/idealgas"] = {"L1": l1(x, vals, exact), "wall_s": wall, "data": (x, vals)}
    for form in args.forms:
        wall = run("in.shocktube_magi", out, ["-var", "density", form])
        x, *vals = load(out / "dump.shocktube_magi.final", False)
        results[f"magi, density {form}"] = {"L1": l1(x, vals, exact), "wall_s": wall, "data": (x, vals)}

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for (label, r), mk in zip(results.items(), ("o", ".", "x")):
        x, vals = r["data"]
        for ax, v in zip(axes, vals):
            ax.plot(x, v, mk, ms=2, alpha=0.5, label=label)
    for ax, c, name in zip(axes, (1, 2, 3), ("density", "velocity", "pressure")):
        ax.plot(exact[:, 0], exact[:, c], "k-", lw=1, label="exact")
        ax.set_ylabel(name)
    axes[-1].set_xlabel("x")
    axes[-1].set_xlim(-60, 60)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "shocktube.png", dpi=120)
    summary = {k: {"L1_rho": v["L1"][0], "L1_v": v["L1"][1], "L1_p": v["L1"][2], "wall_s": v["wall_s"]}
               for k, v in results.items()}
    (out / "shocktube.json").write_text(json.dumps(summary, indent=1))
    for k, v in summary.items():
        print(f"{k:36s} L1 rho {v['L1_rho']:.4f}  v {v['L1_v']:.4f}  p {v['L1_p']:.4f}  wall {v['wall_s']:6.1f} s")
    print(f"figure: {out / 'shocktube.png'}")


if __name__ == "__main__":
    main()
