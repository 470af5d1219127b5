"""The beam's measurements of every current solver option (issue 17): each
run of examples/validation/series.py's `beam-options` through the magisph
command line (core-seconds recorded). A run that fix magi/leapfrog's energy
guard stops is recorded (time, message) and rerun with `guard off`; a run
that stops otherwise is analysed up to where it stopped.

    python examples/beam/measure.py [--outdir runs/beam-options] [--only K ...] [--reuse]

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


def one(overrides: dict, outdir: Path) -> dict:
    """Run (or rerun with guard off) and analyse; the row of the table."""
    row = {"case": "beam", "overrides": overrides,
           "command": "magisph run beam " + " ".join(f"--var {shlex.quote(f'{a}={b}')}"
                                                     for a, b in overrides.items()) + " --analyze"}
    try:
        cli.run("beam", outdir, 1, overrides, quiet=True)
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
                cli.run("beam", outdir.with_name(outdir.name + "_guardoff"), 1, off, quiet=True)
                m = cli.analyze("beam", outdir.with_name(outdir.name + "_guardoff"))
            except cli.RunFailed as exc2:
                msg2 = next((STOP.search(line).group(0) for line in exc2.tail if STOP.search(line)), "?")
                row["stopped_guard_off"] = msg2[:300]
                m = partial(outdir.with_name(outdir.name + "_guardoff"), off)
        else:
            m = partial(outdir, overrides)
    row.update({k: m[k] for k in KEEP if k in m and m[k] is not None})
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--outdir", type=Path, default=Path("runs/beam-options"))
    ap.add_argument("--data", type=Path, default=env.REPO_ROOT / "docs" / "data")
    ap.add_argument("--only", type=int, nargs="*", default=None, help="indices of the runs to do")
    args = ap.parse_args()
    spec = SERIES["beam-options"]
    out_path = args.data / "series_beam-options.json"
    old = json.loads(out_path.read_text())["rows"] if out_path.exists() else []
    rows = {json.dumps(r["overrides"], sort_keys=True): r for r in old}
    for k, (_, overrides, _n) in enumerate(spec["runs"]):
        if args.only is not None and k not in args.only:
            continue
        tag = "_".join(f"{a}{b}" for a, b in overrides.items()).replace("/", "-").replace(" ", "-")
        print(f"beam-options [{k}]: {overrides}", flush=True)
        row = one(overrides, args.outdir / tag)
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
