"""magisph: run and analyse the validation cases.

    magisph run CASE [--np N] [--resolution DX] [--outdir DIR] [--var NAME=VALUE ...] [--analyze]
    magisph analyze CASE [--outdir DIR]

CASE is one of the input scripts under examples/ (see CASES below).
`run` copies examples/<case>/in.<CASE> into the run folder and runs it with
the venv's lmp (under mpirun for --np > 1), showing simulated time and ETA;
`analyze` reads the dumps and logs (magisph.io), writes metrics JSON and
PNG figures (magisph.analysis.<case>, magisph.plots), and prints where
they are.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

from . import env
from .analysis import hvi, noh, shocktube, taylor
from .io import CpuMeter, cpu_seconds

# the analysis module of each case's "analysis" name
ANALYSES = {"hvi": hvi, "noh": noh, "shocktube": shocktube, "taylor": taylor}

# Each case: the examples/ folder, its input scripts ("inputs", default
# in.<case>; a stock-LAMMPS comparison runs after the MAGI script, from the
# same driver and with the same --var overrides), the analysis module
# (ANALYSES: python/magisph/analysis/<name>.py, whose analyze(case, outdir,
# info, **options) writes the figures and returns the metrics), the index variable
# that --resolution sets, and the metrics printed after a run.
CASES = {
    "noh1d": {"folder": "noh", "analysis": "noh", "options": {"dim": 1}, "resolution": "dx"},
    "noh2d": {"folder": "noh", "analysis": "noh", "options": {"dim": 2}, "resolution": "dx"},
    "noh3d": {"folder": "noh", "analysis": "noh", "options": {"dim": 3}, "resolution": "dx"},
    "hvi": {"folder": "hvi", "analysis": "hvi", "resolution": "dx"},
    "sod": {"folder": "shocktube", "inputs": ["in.sod_magi", "in.sod_stock"], "analysis": "shocktube",
            "options": {"problem": "sod"}, "resolution": "dx"},
    "shocktube": {"folder": "shocktube", "inputs": ["in.shocktube_magi", "in.shocktube_stock"],
                  "analysis": "shocktube", "options": {"problem": "lammps"}, "resolution": "dx"},
    "taylor": {"folder": "taylor", "inputs": ["in.taylor", "in.taylor_smd"], "analysis": "taylor",
               "resolution": "dx"},
}


def default_vars(script: Path) -> dict[str, str]:
    """The index variables an input script declares, with their defaults."""
    out = {}
    for line in script.read_text().splitlines():
        m = re.match(r"\s*variable\s+(\w+)\s+index\s+(\S+)", line)
        if m:
            out[m.group(1)] = m.group(2)
    return out


def progress(t: float, tend: float, start: float, width: int = 30) -> str:
    frac = min(max(t / tend, 0.0), 1.0) if tend > 0 else 0.0
    elapsed = time.time() - start
    eta = elapsed * (1 - frac) / frac if frac > 0 else float("nan")
    bar = "#" * int(frac * width) + "." * (width - int(frac * width))
    eta_s = f"{eta:6.0f} s" if eta == eta else "     ? s"
    return f"\r  t = {t:10.4g} / {tend:g} [{bar}] {100 * frac:5.1f} %  elapsed {elapsed:6.0f} s  ETA {eta_s}"


def run_script(script: Path, outdir: Path, nprocs: int, overrides: dict[str, str], quiet: bool = False,
               label: str = "") -> dict:
    """Run one input script in outdir with the venv's lmp (mpirun for
    nprocs > 1), following its thermo output for the progress bar; returns
    particles, steps, wall time and the command."""
    shutil.copy(script, outdir / script.name)
    variables = default_vars(script)
    variables.update(overrides)
    log = f"log.{script.name[3:]}.lammps" if script.name.startswith("in.") else "log.lammps"
    cmd = [str(env.lmp_executable()), "-in", script.name, "-log", log, "-nocite"]
    for k, v in overrides.items():
        cmd += ["-var", k, v]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe", "--bind-to", "none"] + cmd
    env.ensure_plugin_path()
    tend = float(variables.get("T", "0"))
    start = time.time()
    steps, natoms, in_thermo, cols = 0, 0, False, []
    meter = CpuMeter()
    if not quiet and label:
        sys.stderr.write(f"{label}\n")
    # env: Python's copy of the environment, not the C-level one, to which an
    # MPI_Init in this process (a LAMMPS instance) adds the singleton's
    # variables: mpirun started with those exits at once
    with subprocess.Popen(cmd, cwd=outdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          env=dict(os.environ)) as proc:
        tail = []
        for line in proc.stdout:
            tail = (tail + [line])[-40:]
            words = line.split()
            if words[:2] == ["Step", "Time"]:
                in_thermo, cols = True, words
                continue
            if line.startswith("Loop time"):
                in_thermo = False
                m = re.search(r"for (\d+) steps with (\d+) atoms", line)
                if m:
                    steps, natoms = steps + int(m.group(1)), int(m.group(2))
            if meter.feed(line):
                continue
            if in_thermo and len(words) == len(cols):
                try:
                    t = float(words[1])
                except ValueError:
                    continue
                if not quiet:
                    sys.stderr.write(progress(t, tend, start))
                    sys.stderr.flush()
        rc = proc.wait()
    if not quiet:
        sys.stderr.write("\n")
    if rc != 0:
        raise SystemExit(f"magisph run: {script.name} failed ({rc}):\n" + "".join(tail))
    return {"script": script.name, "variables": variables, "nprocs": nprocs, "steps": steps,
            "natoms": natoms, "wall_s": time.time() - start, "cpu_s": meter.total, "command": " ".join(cmd),
            "log": log}


def run(case: str, outdir: Path, nprocs: int, overrides: dict[str, str], quiet: bool = False,
        magi_only: bool = False) -> dict:
    """Run every input script of a case (the MAGI one first, then any stock
    LAMMPS comparison) in outdir and write outdir/run.json. The top-level
    natoms/steps/wall_s are those of the first script; "runs" has each."""
    spec = CASES[case]
    outdir.mkdir(parents=True, exist_ok=True)
    folder = env.REPO_ROOT / "examples" / spec["folder"]
    scripts = [folder / name for name in spec.get("inputs", [f"in.{case}"])]
    if magi_only:
        scripts = scripts[:1]
    runs = {}
    for script in scripts:
        label = f"{script.name} ({len(runs) + 1}/{len(scripts)})" if len(scripts) > 1 else ""
        runs[script.name] = run_script(script, outdir, nprocs, overrides, quiet, label)
    first = runs[scripts[0].name]
    info = {"case": case, "variables": first["variables"], "nprocs": nprocs, "steps": first["steps"],
            "natoms": first["natoms"], "wall_s": first["wall_s"], "cpu_s": first["cpu_s"],
            "command": first["command"], "runs": runs}
    (outdir / "run.json").write_text(json.dumps(info, indent=1))
    return info


def analyze(case: str, outdir: Path) -> dict:
    """Run the case's analysis on a finished run folder; metrics JSON is
    written to outdir/CASE.json and returned."""
    import matplotlib

    matplotlib.use("Agg")
    spec = CASES[case]
    info = json.loads((outdir / "run.json").read_text())
    m = ANALYSES[spec["analysis"]].analyze(case, outdir, info, **spec.get("options", {}))
    cpu = info.get("cpu_s")
    if cpu is None:      # a run folder written before run.json recorded it
        log = next(iter(info["runs"].values()))["log"] if "runs" in info else "log.lammps"
        cpu = cpu_seconds(outdir / log)
    m.update({"natoms": info["natoms"], "steps": info["steps"], "wall_s": info["wall_s"], "cpu_s": cpu,
              "nprocs": info["nprocs"], "variables": info["variables"]})
    (outdir / f"{case}.json").write_text(json.dumps(m, indent=1))
    return m


def main(argv=None):
    ap = argparse.ArgumentParser(prog="magisph", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    for name in ("run", "analyze"):
        p = sub.add_parser(name)
        p.add_argument("case", choices=sorted(CASES))
        p.add_argument("--outdir", type=Path, default=None, help="run folder (default runs/CASE)")
        if name == "run":
            p.add_argument("--np", type=int, default=1, help="MPI ranks")
            p.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                           help="override an index variable of the input script")
            p.add_argument("--resolution", default=None, metavar="VALUE",
                           help="particle spacing (sets the case's resolution variable, e.g. dx)")
            p.add_argument("--magi-only", action="store_true",
                           help="skip the stock LAMMPS comparison run of the case")
            p.add_argument("--analyze", action="store_true", help="analyze after the run")
    args = ap.parse_args(argv)
    outdir = args.outdir or Path("runs") / args.case
    if args.command == "run":
        overrides = {}
        for item in args.var:
            if "=" not in item:
                ap.error(f"--var {item}: expected NAME=VALUE")
            k, v = item.split("=", 1)
            overrides[k] = v
        if args.resolution is not None:
            overrides[CASES[args.case]["resolution"]] = args.resolution
        info = run(args.case, outdir, args.np, overrides, magi_only=args.magi_only)
        print(f"{args.case}: {info['natoms']} particles, {info['steps']} steps, "
              f"{info['wall_s']:.1f} s on {args.np} rank(s); output in {outdir}")
        if not args.analyze:
            return
    m = analyze(args.case, outdir)
    for k in m.get("summary", []):
        if isinstance(m.get(k), (int, float)):
            print(f"  {k:22s} {m[k]:.4g}")
    print(f"metrics: {outdir / (args.case + '.json')}")
    for fig in m.get("figures", []):
        print(f"figure:  {fig}")


if __name__ == "__main__":
    main()
