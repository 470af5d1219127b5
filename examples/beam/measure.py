"""The beam's measurements of every current solver option (issue 17): each
run of examples/validation/series.py's `beam-options` through the magisph
command line (core-seconds recorded). A run that fix magi/leapfrog's energy
guard stops is recorded (time, message) and rerun with `guard off`; a run
that stops otherwise is analysed up to where it stopped.

    python examples/beam/measure.py [--outdir runs/beam-options] [--only K ...] [--reuse]
    python examples/beam/measure.py --plot    # docs/figures/beam_options.png, beam_convergence.png
    python examples/beam/measure.py --table   # markdown tables of the recorded data

Writes docs/data/series_beam-options.json (rows as the validation series').
"""

from __future__ import annotations

import argparse
import json
import re
import shlex
import sys
from pathlib import Path

from magisph import cli, env, io
from magisph.analysis import beam

sys.path.insert(0, str(env.REPO_ROOT / "examples" / "validation"))
from series import KEEP, SERIES  # noqa: E402

STOP = re.compile(r"ERROR.*")


def partial(outdir: Path, overrides: dict) -> dict:
    """Metrics of a run that stopped: the log's thermo rows and the dump
    frames written so far."""
    v = cli.default_vars(env.examples_dir() / "beam" / "in.beam")
    v.update(overrides)
    log = outdir / "log.beam.lammps"
    frames = io.read_dump_frames(outdir / "dump.beam") if (outdir / "dump.beam").exists() else []
    m = beam.metrics(io.read_thermo(log), frames, v)
    m["cpu_s"] = io.cpu_seconds(log)
    return m


def _run(outdir: Path, overrides: dict, reuse: bool) -> None:
    """cli.run, or with reuse a finished run folder of the same variables
    (a folder whose log ends in an ERROR raises RunFailed as the run did)."""
    if reuse and (outdir / "run.json").exists():
        if all(json.loads((outdir / "run.json").read_text())["variables"].get(a) == b for a, b in overrides.items()):
            return
    log = outdir / "log.beam.lammps"
    if reuse and log.exists() and not (outdir / "run.json").exists():
        tail = log.read_text().splitlines(keepends=True)[-25:]
        if any("ERROR" in line for line in tail):
            raise cli.RunFailed("in.beam", 1, log, tail)
    cli.run("beam", outdir, 1, overrides, quiet=True)


def one(overrides: dict, outdir: Path, reuse: bool = False) -> dict:
    """Run (or rerun with guard off) and analyse; the row of the table."""
    row = {"case": "beam", "overrides": overrides,
           "command": "magisph run beam " + " ".join(f"--var {shlex.quote(f'{a}={b}')}"
                                                     for a, b in overrides.items()) + " --analyze"}
    try:
        _run(outdir, overrides, reuse)
        m = cli.analyze("beam", outdir)
    except cli.RunFailed as exc:
        msg = next((STOP.search(line).group(0) for line in exc.tail if STOP.search(line)), "?")
        row["stopped"] = msg[:300]
        row["stopped_at_periods"] = partial(outdir, overrides)["periods_reached"]
        if "guard" in msg.lower() or "energy" in msg.lower():
            # guard off, and a step floor of a tenth of the initial CFL
            # step, so that a blow-up ends when its step has collapsed
            # (without it the step falls while the particles fly apart)
            v = cli.default_vars(env.examples_dir() / "beam" / "in.beam")
            v.update(overrides)
            dt0 = float(v["cfl"]) * float(v["hfac"]) / float(v["N"]) / (1 + 4 * float(v["G"]) / 3) ** 0.5
            off = dict(overrides, guard="off", dtmin=f"{0.1 * dt0:.6g}")
            row["rerun"] = f"guard off dtmin {off['dtmin']}"
            try:
                _run(outdir.with_name(outdir.name + "_guardoff"), off, reuse)
                m = cli.analyze("beam", outdir.with_name(outdir.name + "_guardoff"))
            except cli.RunFailed as exc2:
                msg2 = next((STOP.search(line).group(0) for line in exc2.tail if STOP.search(line)), "?")
                row["stopped_guard_off"] = msg2[:300]
                m = partial(outdir.with_name(outdir.name + "_guardoff"), off)
        else:
            m = partial(outdir, overrides)
    row.update({k: m[k] for k in KEEP if k in m and m[k] is not None})
    return row


def label(o: dict) -> str:
    """A short name of a run's options."""
    o = {k: v for k, v in o.items() if k != "N"}
    return ", ".join(f"{k} {v}" for k, v in o.items()) or "default"


def plot(data: Path, figdir: Path) -> None:
    """docs/figures/beam_options.png (each option at N 10) and, if the
    series `beam` is there, beam_convergence.png (period error against dx)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    figdir.mkdir(parents=True, exist_ok=True)
    rows = json.loads((data / "series_beam-options.json").read_text())["rows"]
    names = [label(r["overrides"]) + (" (guard stop)" if "stopped" in r else "") for r in rows]
    panels = [("period_error", "period error vs Euler-Bernoulli (%)", 100, 2.0),
              ("amplitude_loss_per_period", "amplitude loss per period (%)", 100, None),
              ("closest_pair_min", "closest pair over the run (dx)", 1, PAIR := beam.PAIR_LIMIT),
              ("pair_fraction_max", "largest fraction paired (< 0.7 dx) (%)", 100, None)]
    fig, axes = plt.subplots(1, 4, figsize=(15, 0.42 * len(rows) + 1.6), sharey=True)
    yy = np.arange(len(rows))
    for ax, (key, title, f, target) in zip(axes, panels):
        vals = [r.get(key, np.nan) * f if r.get(key) is not None else np.nan for r in rows]
        vals = [v if np.isfinite(v) else np.nan for v in vals]
        ax.barh(yy, vals, color=["C3" if "stopped" in r else "C0" for r in rows])
        for y, v in zip(yy, vals):
            if np.isfinite(v):
                ax.annotate(f"{v:.3g}", (v, y), xytext=(2, -3), textcoords="offset points", fontsize=7)
        if target is not None:
            ax.axvline(target, color="k", ls="--", lw=0.8)
        ax.set_title(title, fontsize=9)
        ax.grid(True, axis="x", alpha=0.3)
    axes[0].set_yticks(yy, names, fontsize=8)
    axes[0].invert_yaxis()
    fig.suptitle("Clamped beam, N = 10 through the thickness, L/T = 10, 2 periods (red: stopped by the "
                 "energy guard, rerun with guard off)", fontsize=10)
    fig.tight_layout()
    fig.savefig(figdir / "beam_options.png", dpi=110)
    plt.close(fig)
    print(f"figure: {figdir / 'beam_options.png'}")
    sp = data / "series_beam.json"
    if sp.exists():
        rows = json.loads(sp.read_text())["rows"]
        dx = np.array([1.0 / float(r["overrides"]["N"]) for r in rows])
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.6))
        for key, lab in (("period_error", "vs Euler-Bernoulli"), ("period_error_timoshenko", "vs Timoshenko")):
            a1.loglog(dx, [abs(r[key]) for r in rows], "o-", label=lab)
        for p, ls in ((1, ":"), (2, "--")):
            a1.loglog(dx, abs(rows[-1]["period_error"]) * (dx / dx[-1]) ** p, "k" + ls, lw=0.7,
                      label=f"order {p}")
        a1.axhline(0.02, color="r", lw=0.7, label="target 2 %")
        a1.set_xlabel("dx / T (-)")
        a1.set_ylabel("|period error| (-)")
        a1.legend(fontsize=7)
        a2.plot(1 / dx, [r["closest_pair_min"] for r in rows], "o-", label="closest pair (min over run)")
        a2.plot(1 / dx, [r.get("pair_fraction_max", np.nan) for r in rows], "s-", label="largest fraction paired")
        a2.axhline(PAIR, color="r", lw=0.7, ls="--", label="0.7 dx")
        a2.set_xlabel("N through the thickness (-)")
        a2.set_ylabel("dx, or fraction (-)")
        a2.legend(fontsize=7)
        fig.suptitle("Clamped beam, default solver: convergence over N = 5, 10, 20", fontsize=10)
        fig.tight_layout()
        fig.savefig(figdir / "beam_convergence.png", dpi=110)
        plt.close(fig)
        print(f"figure: {figdir / 'beam_convergence.png'}")


def table(data: Path) -> None:
    """Markdown rows of the options (and of the series `beam`, if there)."""
    def fmt(r, key, f=1.0, spec=".3g"):
        v = r.get(key)
        return "" if v is None or v != v else format(v * f, spec)

    for name in ("series_beam-options.json", "series_beam.json"):
        if not (data / name).exists():
            continue
        rows = json.loads((data / name).read_text())["rows"]
        print(f"\n{name}\n")
        print("| run | particles | steps | core-s | period err EB (%) | err Timoshenko (%) | loss/period (%) "
              "| closest pair (dx) | at end | paired max (%) | 1st pair (P) | energy err | guard |")
        print("|" + "---|" * 13)
        for r in rows:
            guard = (f"stopped at {r['stopped_at_periods']:.2f} P; guard off: "
                     + ("ran to 2 P" if "stopped_guard_off" not in r else
                        f"stopped at {r['periods_reached']:.2f} P ({r['stopped_guard_off'][:60]})")
                     if "stopped" in r else "")
            print(f"| {label(r['overrides'])} N {r['overrides'].get('N', 10)} | {r.get('natoms', '')} | "
                  f"{r.get('steps', '')} | {fmt(r, 'cpu_s', spec='.1f')} | {fmt(r, 'period_error', 100)} | "
                  f"{fmt(r, 'period_error_timoshenko', 100)} | {fmt(r, 'amplitude_loss_per_period', 100)} | "
                  f"{fmt(r, 'closest_pair_min')} | {fmt(r, 'closest_pair_final')} | "
                  f"{fmt(r, 'pair_fraction_max', 100)} | {fmt(r, 't_first_pair_periods', spec='.2f')} | "
                  f"{fmt(r, 'energy_error_max', spec='.2g')} | {guard} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--outdir", type=Path, default=Path("runs/beam-options"))
    ap.add_argument("--data", type=Path, default=env.REPO_ROOT / "docs" / "data")
    ap.add_argument("--only", type=int, nargs="*", default=None, help="indices of the runs to do")
    ap.add_argument("--reuse", action="store_true", help="analyse finished run folders instead of rerunning them")
    ap.add_argument("--plot", action="store_true", help="only draw the figures from the data")
    ap.add_argument("--figures", type=Path, default=env.REPO_ROOT / "docs" / "figures")
    ap.add_argument("--table", action="store_true", help="only print the markdown tables from the data")
    args = ap.parse_args()
    if args.table:
        table(args.data)
        return
    if args.plot:
        plot(args.data, args.figures)
        return
    spec = SERIES["beam-options"]
    out_path = args.data / "series_beam-options.json"
    old = json.loads(out_path.read_text())["rows"] if out_path.exists() else []
    rows = {json.dumps(r["overrides"], sort_keys=True): r for r in old}
    for k, (_, overrides, _n) in enumerate(spec["runs"]):
        if args.only is not None and k not in args.only:
            continue
        tag = "_".join(f"{a}{b}" for a, b in overrides.items()).replace("/", "-").replace(" ", "-")
        print(f"beam-options [{k}]: {overrides}", flush=True)
        row = one(overrides, args.outdir / tag, args.reuse)
        rows[json.dumps(overrides, sort_keys=True)] = row
        print("  " + ", ".join(f"{key} {row[key]:.4g}" for key in ("period_error", "amplitude_loss_per_period",
                                                                   "closest_pair_min", "pair_fraction_max",
                                                                   "energy_error_max", "cpu_s") if key in row)
              + (f"; stopped: {row['stopped'][:100]}" if "stopped" in row else ""), flush=True)
        order = [json.dumps(o, sort_keys=True) for _, o, _n in spec["runs"]]
        args.data.mkdir(parents=True, exist_ok=True)
        out_path.write_text(json.dumps({"case": "beam-options", "metric": spec["metric"],
                                        "reference": spec["reference"],
                                        "rows": sorted(rows.values(), key=lambda r: order.index(
                                            json.dumps(r["overrides"], sort_keys=True))
                                            if json.dumps(r["overrides"], sort_keys=True) in order else 99)},
                                       indent=1))


if __name__ == "__main__":
    main()
