"""Shock tubes (examples/shocktube): pair_style magi against LAMMPS's stock
SPH styles (sph/rhosum + sph/idealgas) on the same particles, both against
the exact Riemann solution.

Two problems, both gamma 1.4 with the gas at rest at t = 0:

* "sod": Sod's tube (G. A. Sod, J. Comput. Phys. 27, 1, 1978), left
  rho 1, p 1, right rho 0.125, p 0.1, diaphragm at x = 0, t = 0.2; the exact
  solution is riemann.sample.
* "lammps": LAMMPS's examples/PACKAGES/sph/shock_tube (left rho 1, p 1,
  right rho 0.25, p 0.25, t = 20), against the exact_solution.dat it ships
  (x from -50 to 50, computed for a diaphragm at x = 0; riemann.sample
  reproduces it to 1e-8). Its particles put the last left layer at x = 0
  and the first right one at x = dx, so the diaphragm of the particle set-up
  is at x0 = dx/2 = 0.5 (the script's variable x0); the table is compared
  shifted by x0.

The errors are L1 norms over a window that the rarefactions from the free
tube ends have not reached: the particles are binned along x (bins of 2.5
left spacings, about the widest layer spacing anywhere, in the left star
region of Sod), the mean |value - exact| of the particles in each bin is
averaged over the non-empty bins (a volume average: the dense left side does
not count more for having more particles).

`magisph analyze sod` (or shocktube) writes <case>.png (density, velocity and
pressure: exact line, MAGI, stock) and returns per style the L1 errors, the
star-region plateaus, particles, steps, wall time and ranks.

    python -m magisph.analysis.shocktube series PNG RUNDIR [RUNDIR ...]

plots L1 density error against wall time over a resolution series and prints
a markdown table.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .. import io, plots
from . import riemann

PROBLEMS = {"sod": riemann.SOD, "lammps": riemann.LAMMPS_TUBE}
# analysis windows (before the shift by x0): inside the tube for every
# resolution of the series, clear of the end rarefactions (checked below)
WINDOWS = {"sod": (-0.4, 0.5), "lammps": (-50.0, 50.0)}
BIN_SPACINGS = 2.5     # bin width in left lattice spacings
PLATEAU_MARGIN = 1.0   # star-region plateaus start this many h inside the waves
FIELDS = ("rho", "u", "p")


def exact(problem: str, x, t: float, x0: float = 0.0, table: Path | None = None):
    """Exact rho, u, p at positions x and time t. For "lammps" at its t = 20
    with a table given, LAMMPS's exact_solution.dat, shifted by x0 and
    interpolated (constant beyond its ends, where the gas is undisturbed)."""
    spec = PROBLEMS[problem]
    x = np.asarray(x, dtype=float)
    if problem == "lammps" and table is not None and abs(t - 20.0) < 1e-9:
        ex = io.read_table(table)
        return tuple(np.interp(x - x0, ex[:, 0], ex[:, c]) for c in (1, 2, 3))
    return riemann.sample(x, t, spec["left"], spec["right"], spec["gamma"], x0=x0)


def load(dump: Path, stock: bool, gamma: float = 1.4) -> dict:
    """x, rho, u, p (and e per mass) of the particles in a final dump of
    in.*_magi (rho, e per mass) or in.*_stock (LAMMPS SPH's esph is internal
    energy per particle: divided by the particle's mass)."""
    if stock:
        d = io.read_particles(dump, columns=("mass", "rho", "esph"))
        e = d["esph"] / d["mass"]
    else:
        d = io.read_particles(dump, columns=("mass", "rho", "e"))
        e = d["e"]
    return {"x": d["x"][:, 0].astype(float), "rho": d["rho"], "u": d["v"][:, 0].astype(float),
            "p": (gamma - 1.0) * d["rho"] * e, "e": e, "type": d["type"]}


def l1_binned(x, values: dict, exact_values: dict, window, width: float) -> dict:
    """L1 error of each field as a volume average: the mean |value - exact|
    of the particles in each bin of the window, averaged over the non-empty
    bins. (Differencing bin means instead would let a smeared jump's
    overshoot and undershoot cancel inside a bin, and depend on where the
    bin edges fall.)"""
    lo, hi = window
    sel = (x >= lo) & (x < hi)
    nbins = max(int(np.floor((hi - lo) / width)), 1)
    idx = np.minimum(((x[sel] - lo) / width).astype(int), nbins - 1)
    count = np.bincount(idx, minlength=nbins)
    full = count > 0
    out = {}
    for f in FIELDS:
        err = np.abs(values[f][sel] - exact_values[f][sel])
        out[f] = float(np.mean(np.bincount(idx, weights=err, minlength=nbins)[full] / count[full]))
    out["bins"] = int(full.sum())
    out["empty_bins"] = int((~full).sum())
    return out


def l1_particles(x, values: dict, exact_values: dict, window) -> dict:
    """Per-particle mean |error| over the window (the metric of the first
    shock-tube comparison, kept for continuity)."""
    sel = (x >= window[0]) & (x < window[1])
    return {f: float(np.mean(np.abs(values[f][sel] - exact_values[f][sel]))) for f in FIELDS}


def star_region(problem: str, t: float, x0: float) -> dict:
    """Positions at time t of the left wave's tail, the contact and the right
    shock, and the exact star values."""
    spec = PROBLEMS[problem]
    s = riemann.solve(spec["left"], spec["right"], spec["gamma"])
    return {"x_tail": x0 + s.left_tail * t, "x_contact": x0 + s.u * t, "x_shock": x0 + s.right_head * t,
            "rho_left": s.rho_left, "rho_right": s.rho_right, "u": s.u, "p": s.p}


def plateaus(x, values: dict, star: dict, margin_left: float, margin_right: float) -> dict:
    """Mean rho, u, p in the star region, a margin (about the smearing of
    each wave) inside its ends: u and p (continuous at the contact) between
    the rarefaction's tail and the shock; rho on each side of the contact.
    Relative errors against the exact star values."""
    out = {}
    regions = {
        "u": (star["x_tail"] + margin_left, star["x_shock"] - margin_right),
        "p": (star["x_tail"] + margin_left, star["x_shock"] - margin_right),
        "rho_left": (star["x_tail"] + margin_left, star["x_contact"] - margin_left),
        "rho_right": (star["x_contact"] + margin_right, star["x_shock"] - margin_right),
    }
    for name, (lo, hi) in regions.items():
        field = "rho" if name.startswith("rho") else name
        sel = (x > lo) & (x < hi)
        mean = float(np.mean(values[field][sel])) if sel.any() and hi > lo else float("nan")
        out[f"star_{name}"] = mean
        out[f"star_{name}_error"] = mean / star[name] - 1.0
        out[f"star_{name}_n"] = int(sel.sum())
    return out


def cpu_s(outdir: Path, run: dict) -> float | None:
    """Core-seconds of one script's run: recorded by `magisph run`, or read
    from its log for a folder written before that (None without a log)."""
    if run.get("cpu_s") is not None:
        return run["cpu_s"]
    log = outdir / run.get("log", "")
    return io.cpu_seconds(log) if log.is_file() else None


def style_of(script: str) -> str:
    """"in.sod_magi" -> "magi", "in.shocktube_stock" -> "stock"."""
    return script.rsplit("_", 1)[-1]


def analyze(case: str, outdir, info: dict, problem: str) -> dict:
    """`magisph analyze sod|shocktube`: L1 errors and plateaus of every run
    of the case (the MAGI script first, the stock one second), the overlay
    figure, and per style the particles, steps, wall time and ranks."""
    outdir = Path(outdir)
    spec = PROBLEMS[problem]
    out = {"problem": problem, "styles": {}}
    curves = {}
    for script, run in info["runs"].items():
        style = style_of(script)
        v = run["variables"]
        t = float(v["T"])
        dx = float(v["dx"])
        x0 = float(v.get("x0", 0.0))
        d = load(outdir / f"dump.{script[3:]}.final", stock=(style == "stock"), gamma=spec["gamma"])
        window = tuple(w + x0 for w in WINDOWS[problem])
        table = outdir / "exact_solution.dat" if problem == "lammps" else None
        if table is not None and not table.exists():
            table = Path(__file__).resolve().parents[3] / "examples" / "shocktube" / "exact_solution.dat"
        ex = dict(zip(FIELDS, exact(problem, d["x"], t, x0, table)))
        width = BIN_SPACINGS * dx
        l1 = l1_binned(d["x"], d, ex, window, width)
        lp = l1_particles(d["x"], d, ex, window)
        # the window must not see the rarefactions from the free ends, which
        # start at the outermost particles and move in at the sound speed
        c_l = np.sqrt(spec["gamma"] * spec["left"][2] / spec["left"][0])
        c_r = np.sqrt(spec["gamma"] * spec["right"][2] / spec["right"][0])
        xl, xr = (float(v["xl"]), float(v["xr"])) if "xl" in v else (-100.0, 150.0)
        clear = (xl + c_l * t < window[0]) and (xr - c_r * t > window[1])
        # the plateau margins: one smoothing length h of each side (the
        # scripts' h = hfac dx on the left, hratio times that on the right)
        h_left = float(v.get("hfac", 2.0)) * dx
        h_right = float(v.get("hratio", 1.0)) * h_left
        star = star_region(problem, t, x0)
        pl = plateaus(d["x"], d, star, PLATEAU_MARGIN * h_left, PLATEAU_MARGIN * h_right)
        s = {"script": script, "L1_rho": l1["rho"], "L1_u": l1["u"], "L1_p": l1["p"],
             "L1_particles_rho": lp["rho"], "L1_particles_u": lp["u"], "L1_particles_p": lp["p"],
             "bins": l1["bins"], "empty_bins": l1["empty_bins"], "bin_width": width, "window": list(window),
             "window_clear_of_ends": bool(clear), "natoms": run["natoms"], "steps": run["steps"],
             "wall_s": run["wall_s"], "cpu_s": cpu_s(outdir, run),
             "nprocs": run["nprocs"], "dx": dx, "T": t, "x0": x0,
             "h_left": h_left, "h_right": h_right,
             "command": run.get("command", ""), **pl}
        if style == "magi":
            s["density"] = v.get("density", "")
        out["styles"][style] = s
        curves[style] = d
        for f in FIELDS:      # flat keys for the CLI's summary line
            out[f"{style}_L1_{f}"] = l1[f]
        out[f"{style}_wall_s"] = run["wall_s"]
        out[f"{style}_steps"] = run["steps"]
    out["star_exact"] = {k: star[k] for k in ("rho_left", "rho_right", "u", "p")}
    out["star_positions"] = {k: star[k] for k in ("x_tail", "x_contact", "x_shock")}

    first = next(iter(out["styles"].values()))
    lo, hi = first["window"]
    xx = np.linspace(lo, hi, 3000)
    exx = exact(problem, xx, first["T"], first["x0"],
                table if problem == "lammps" else None)
    png = outdir / f"{case}.png"
    plots.shocktube_figure(png, out["styles"], curves, xx, exx,
                           {"sod": "Sod shock tube", "lammps": "LAMMPS's shock tube"}[problem])
    out["figures"] = [str(png)]
    out["summary"] = [k for k in out if k.endswith(("_L1_rho", "_L1_u", "_L1_p", "_wall_s", "_steps"))]
    return out


def series(rundirs, png: Path, case: str | None = None) -> str:
    """The cost plot (L1 density error against wall time, each style across
    the resolutions of the run folders) and a markdown table of the series."""
    import matplotlib

    matplotlib.use("Agg")
    rows = []
    for d in map(Path, rundirs):
        files = [d / f"{case}.json"] if case else sorted(d.glob("*.json"))
        for f in files:
            if f.name == "run.json" or not f.exists():
                continue
            m = json.loads(f.read_text())
            if "styles" in m:
                for style, s in m["styles"].items():
                    rows.append({"case": f.stem, "style": style, **s})
    lines = ["| case | style | dx | particles | steps | wall time (ranks) | CPU time | L1 rho | L1 u | L1 p |",
             "|------|-------|----|-----------|-------|-------------------|----------|--------|------|------|"]
    for r in sorted(rows, key=lambda r: (r["case"], r["style"], -r["dx"])):
        name = r["style"] + (f" ({r['density']})" if r.get("density") else "")
        cpu = f"{r['cpu_s']:.1f} s" if r.get("cpu_s") else "-"
        lines.append(f"| {r['case']} | {name} | {r['dx']:g} | {r['natoms']} | {r['steps']} | "
                     f"{r['wall_s']:.1f} s ({r['nprocs']}) | {cpu} | {r['L1_rho']:.4f} | {r['L1_u']:.4f} | "
                     f"{r['L1_p']:.4f} |")
    plots.shocktube_series_figure(rows, png)
    return "\n".join(lines)


def main(argv=None):
    import argparse

    ap = argparse.ArgumentParser(description="shock-tube resolution series: cost plot and table")
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("series")
    p.add_argument("png", type=Path)
    p.add_argument("rundirs", nargs="+")
    p.add_argument("--case", default=None, help="read RUNDIR/CASE.json (default: every *.json there)")
    args = ap.parse_args(argv)
    print(series(args.rundirs, args.png, args.case))


if __name__ == "__main__":
    main()
