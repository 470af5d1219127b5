"""magisph: run any MAGI input script with progress, and the validation cases.

    magisph run SCRIPT [--np N] [--var NAME=VALUE ...] [--outdir DIR] [--quiet]
    magisph run CASE [--np N] [--var NAME=VALUE ...] [--resolution DX] [--outdir DIR]
                     [--magi-only] [--analyze] [--quiet]
    magisph analyze CASE [--outdir DIR]

`run` runs an input script with the lmp of the project's LAMMPS (under
mpirun for --np > 1; the plugin auto-loaded) and shows how far it is: a bar
in simulated time where fix magi/leapfrog has a target time (tstop or
magi/run), else in steps of `run N`, with rate and ETA; plain lines every
10 % (or 30 s) when stderr is not a terminal; nothing with --quiet.
LAMMPS's warnings are shown, the rest of its output is in the log. A
failing run exits with LAMMPS's status, its last lines and the log path.

SCRIPT (a path to an existing file) runs in its own folder, as
`cd FOLDER && lmp -in in.file` would: the files it reads by relative names
are found, its output lands beside it, the log is log.<name>.lammps there.
With --outdir DIR it runs in DIR instead, with a copy of the script (a
record of what ran); relative file names then resolve from DIR.

CASE is a built-in validation case (list below): its input scripts from the
checkout's examples/ are copied into the run folder (default runs/CASE) and
run there; `analyze` (or run --analyze) reads the dumps and logs
(magisph.io), writes metrics JSON and PNG figures (magisph.analysis.<case>,
magisph.plots), and prints where they are.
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

from . import env, progress
from .io import CpuMeter, cpu_seconds

# Each case: the examples/ folder, its input scripts ("inputs", default
# in.<case>; a stock-LAMMPS comparison runs after the MAGI script, from the
# same driver and with the same --var overrides), the analysis module
# (python/magisph/analysis/<name>.py, whose analyze(case, outdir, info,
# **options) writes the figures and returns the metrics), the index
# variable that --resolution sets, and the one line of `--help`.
CASES = {
    "noh1d": {"folder": "noh", "analysis": "noh", "options": {"dim": 1}, "resolution": "dx",
              "about": "Noh implosion, planar (1-D SPH, one mirror plane)"},
    "noh2d": {"folder": "noh", "analysis": "noh", "options": {"dim": 2}, "resolution": "dx",
              "about": "Noh implosion, cylindrical: the report's Figure 1b"},
    "noh3d": {"folder": "noh", "analysis": "noh", "options": {"dim": 3}, "resolution": "dx",
              "about": "Noh implosion, spherical: the report's Figure 1a"},
    "hvi": {"folder": "hvi", "analysis": "hvi", "resolution": "dx",
            "about": "copper disk on an aluminium bumper at 5.55 km/s (Figure 3)"},
    "sod": {"folder": "shocktube", "inputs": ["in.sod_magi", "in.sod_stock"], "analysis": "shocktube",
            "options": {"problem": "sod"}, "resolution": "dx",
            "about": "Sod's shock tube, and stock sph/rhosum + sph/idealgas"},
    "sod1d": {"folder": "shocktube", "inputs": ["in.sod1d_magi"], "analysis": "shocktube",
              "options": {"problem": "sod"}, "resolution": "dx",
              "about": "Sod's shock tube in 1-D SPH, variable h (periodic, two interfaces)"},
    "shocktube": {"folder": "shocktube", "inputs": ["in.shocktube_magi", "in.shocktube_stock"],
                  "analysis": "shocktube", "options": {"problem": "lammps"}, "resolution": "dx",
                  "about": "LAMMPS's 3-D shock tube, and the stock styles on it"},
    "vacuum": {"folder": "vacuum", "analysis": "vacuum", "resolution": "dx",
               "about": "rarefaction into vacuum (1-D): the front against the escape speed"},
    "taylor": {"folder": "taylor", "inputs": ["in.taylor", "in.taylor_smd"], "analysis": "taylor",
               "resolution": "dx", "about": "Taylor impact, ARMCO iron at 221 m/s (Figure 2), and smd/ulsph"},
    "spall": {"folder": "spall", "analysis": "spall", "resolution": "dx",
              "about": "1-D spall, Al on Al at 0.4 km/s: the pull-back and the spall strength"},
    "beam": {"folder": "beam", "analysis": "beam", "resolution": "N",
             "about": "clamped elastic beam in bending (2-D): period vs elasticity and Euler-Bernoulli, pairing"},
    "beam3d": {"folder": "beam", "analysis": "beam", "options": {"dim": 3}, "resolution": "N",
               "about": "clamped elastic cantilever in bending (3-D, square section)"},
}

TAIL_LINES = 25      # LAMMPS output lines shown when a run fails


class RunFailed(RuntimeError):
    """A LAMMPS run that exited non-zero: returncode, log (its path) and
    tail (its last output lines) are attributes; str() says all three."""

    def __init__(self, script: str, returncode: int, log: Path, tail: list[str]):
        self.returncode, self.log, self.tail = returncode, log, tail
        super().__init__(f"magisph run: {script} failed (exit status {returncode}); log: {log}\n"
                         f"last lines of the LAMMPS output:\n" + "".join(tail).rstrip("\n"))


def case_list() -> str:
    """The built-in cases, one line each (for --help)."""
    return "\n".join(f"  {name:10s} {spec['about']}" for name, spec in CASES.items())


def default_vars(script: Path) -> dict[str, str]:
    """The index variables an input script declares, with their defaults."""
    out = {}
    for line in script.read_text().splitlines():
        # a value in quotes (visc index "0.5 1.0 0.1") is one value, as LAMMPS reads it
        m = re.match(r"""\s*variable\s+(\w+)\s+index\s+(?:"([^"]*)"|'([^']*)'|(\S+))""", line)
        if m:
            out[m.group(1)] = next(g for g in m.groups()[1:] if g is not None)
    return out


def _executables() -> Path:
    """The lmp binary, checked: it and the plugin must exist (else a clear
    error naming what to set)."""
    lmp = env.lmp_executable()
    if not lmp.is_file():
        raise env.NotFound(f"no lmp at {lmp}: set MAGISPH_LMP to the LAMMPS binary the plugin is built "
                           "against (or MAGISPH_ROOT to the checkout with its .venv)")
    plugin = env.plugin_path()
    if not plugin.is_file():
        raise env.NotFound(f"no magiplugin.so at {plugin}: build the plugin (make test or "
                           "scripts/build-plugin.sh), or set MAGISPH_PLUGIN_DIR to its folder")
    return lmp


def run_script(script: Path, outdir: Path, nprocs: int, overrides: dict[str, str], quiet: bool = False,
               label: str = "", every: float = 30.0) -> dict:
    """Run one input script in outdir with lmp (mpirun for nprocs > 1),
    following its screen output for the progress display (magisph.progress);
    the script is copied into outdir unless it is already there. Returns
    particles, steps, simulated time reached, wall and CPU time, the command
    and the log's name (in outdir); raises RunFailed if LAMMPS fails."""
    script = Path(script).resolve()
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    if script.parent != outdir.resolve():
        shutil.copy(script, outdir / script.name)
    lmp = _executables()
    variables = default_vars(script)
    variables.update(overrides)
    log = f"log.{script.name[3:]}.lammps" if script.name.startswith("in.") and len(script.name) > 3 else "log.lammps"
    # -echo both: the screen shows the run commands (after variable
    # substitution), the step targets of the progress display
    cmd = [str(lmp), "-in", script.name, "-log", log, "-echo", "both", "-nocite"]
    for k, v in overrides.items():
        cmd += ["-var", k, v]
    # LAMMPS's stdout into a pipe is block-buffered (without thermo_modify
    # flush yes the progress would come in lumps of 4 kB): line-buffered by
    # coreutils' stdbuf, inside mpirun so that it reaches the ranks
    stdbuf = shutil.which("stdbuf")
    if stdbuf:
        cmd = [stdbuf, "-oL"] + cmd
    if nprocs > 1:
        mpirun = shutil.which("mpirun")
        if mpirun is None:
            raise env.NotFound(f"--np {nprocs}: no mpirun on PATH")
        cmd = [mpirun, "-np", str(nprocs), "--oversubscribe", "--bind-to", "none"] + cmd
    env.ensure_plugin_path()
    show = progress.display(sys.stderr, f"magisph: {label or script.name}", quiet, every)
    follower = progress.ScreenFollower(show)
    meter = CpuMeter()
    start = time.time()
    tail: list[str] = []
    # env: Python's copy of the environment, not the C-level one, to which an
    # MPI_Init in this process (a LAMMPS instance) adds the singleton's
    # variables: mpirun started with those exits at once
    try:
        with subprocess.Popen(cmd, cwd=outdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              errors="replace", env=dict(os.environ)) as proc:
            for line in proc.stdout:
                tail = (tail + [line])[-TAIL_LINES:]
                meter.feed(line)
                follower.feed(line)
            rc = proc.wait()
    finally:
        show.close()
    wall = time.time() - start
    if rc != 0:
        raise RunFailed(script.name, rc, (outdir / log).resolve(), tail)
    reached = f", t = {follower.time:g}" if follower.time is not None else ""
    if not quiet:
        sys.stderr.write(f"magisph: {label or script.name} done: {follower.runs} run(s), {follower.steps} steps, "
                         f"{follower.natoms} particles{reached}, {wall:.1f} s; log {outdir / log}\n")
    return {"script": script.name, "variables": variables, "nprocs": nprocs, "steps": follower.steps,
            "natoms": follower.natoms, "time": follower.time, "wall_s": wall, "cpu_s": meter.total,
            "command": " ".join(cmd), "log": log}


def case_scripts(case: str, magi_only: bool = False) -> list[Path]:
    """The input scripts of a built-in case, from the checkout's examples/."""
    spec = CASES[case]
    folder = env.examples_dir() / spec["folder"]
    scripts = [folder / name for name in spec.get("inputs", [f"in.{case}"])]
    missing = [str(s) for s in scripts if not s.is_file()]
    if missing:
        raise env.NotFound(f"case {case}: no input script {missing[0]}: set MAGISPH_ROOT to the MAGI-SPH "
                           "checkout (or MAGISPH_EXAMPLES to its examples/)")
    return scripts[:1] if magi_only else scripts


def run(case: str, outdir: Path, nprocs: int, overrides: dict[str, str], quiet: bool = False,
        magi_only: bool = False) -> dict:
    """Run every input script of a case (the MAGI one first, then any stock
    LAMMPS comparison) in outdir and write outdir/run.json. The top-level
    natoms/steps/wall_s are those of the first script; "runs" has each."""
    scripts = case_scripts(case, magi_only)
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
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
    import importlib

    import matplotlib

    matplotlib.use("Agg")
    spec = CASES[case]
    info = json.loads((outdir / "run.json").read_text())
    module = importlib.import_module(f".analysis.{spec['analysis']}", __package__)
    m = module.analyze(case, outdir, info, **spec.get("options", {}))
    cpu = info.get("cpu_s")
    if cpu is None:      # a run folder written before run.json recorded it
        log = next(iter(info["runs"].values()))["log"] if "runs" in info else "log.lammps"
        cpu = cpu_seconds(outdir / log)
    m.update({"natoms": info["natoms"], "steps": info["steps"], "wall_s": info["wall_s"], "cpu_s": cpu,
              "nprocs": info["nprocs"], "variables": info["variables"]})
    (outdir / f"{case}.json").write_text(json.dumps(m, indent=1))
    return m


def parser() -> argparse.ArgumentParser:
    cases = f"built-in cases (CASE):\n{case_list()}"
    ap = argparse.ArgumentParser(prog="magisph", description=__doc__, epilog=cases,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("run", help="run an input script or a built-in case, with progress",
                       description="Run an input script (a path to a file) or a built-in case (a name) with "
                       "the lmp of the project's LAMMPS, showing progress on stderr.",
                       epilog=cases, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("target", metavar="SCRIPT_OR_CASE",
                   help="an input script (runs in its own folder, like cd FOLDER && lmp -in in.file, "
                   "so that its relative file names resolve) or a case name")
    p.add_argument("--outdir", type=Path, default=None,
                   help="run folder (default: the script's folder; runs/CASE for a case); a script is "
                   "copied there as the record of what ran, and its relative file names resolve from there")
    p.add_argument("--np", type=int, default=1, help="MPI ranks (mpirun)")
    p.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                   help="set an index variable of the script (lmp -var NAME VALUE); repeatable")
    p.add_argument("--resolution", default=None, metavar="VALUE",
                   help="case only: particle spacing (sets the case's resolution variable, e.g. dx)")
    p.add_argument("--magi-only", action="store_true", help="case only: skip the stock LAMMPS comparison run")
    p.add_argument("--analyze", action="store_true", help="case only: analyze after the run")
    p.add_argument("--quiet", action="store_true", help="no progress output (errors and the result line only)")
    a = sub.add_parser("analyze", help="analyze a finished run of a built-in case",
                       epilog=cases, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("case", choices=sorted(CASES), metavar="CASE")
    a.add_argument("--outdir", type=Path, default=None, help="run folder (default runs/CASE)")
    ap.run_parser = p       # for errors of run's arguments, under "magisph run"
    return ap


def _overrides(ap, items: list[str]) -> dict[str, str]:
    out = {}
    for item in items:
        name, eq, value = item.partition("=")
        if not eq or not re.fullmatch(r"\w+", name):
            ap.error(f"--var {item}: expected NAME=VALUE (NAME: letters, digits, underscores)")
        out[name] = value
    return out


def _run_command(ap, args) -> str | None:
    """magisph run: the case it ran (None for a script)."""
    overrides = _overrides(ap, args.var)
    if args.np < 1:
        ap.error(f"--np {args.np}: must be at least 1")
    target = Path(args.target)
    if target.is_file():
        for flag, given in (("--analyze", args.analyze), ("--resolution", args.resolution is not None),
                            ("--magi-only", args.magi_only)):
            if given:
                ap.error(f"{flag} is for the built-in cases only, not a script ({args.target})")
        outdir = args.outdir or target.resolve().parent
        info = run_script(target, outdir, args.np, overrides, quiet=args.quiet)
        print(f"{target.name}: {info['natoms']} particles, {info['steps']} steps, {info['wall_s']:.1f} s "
              f"on {args.np} rank(s); log {Path(outdir) / info['log']}")
        return None
    if args.target not in CASES:
        ap.error(f"{args.target}: no such input script, nor a built-in case ({', '.join(CASES)})")
    if args.resolution is not None:
        overrides[CASES[args.target]["resolution"]] = args.resolution
    outdir = args.outdir or Path("runs") / args.target
    info = run(args.target, outdir, args.np, overrides, quiet=args.quiet, magi_only=args.magi_only)
    print(f"{args.target}: {info['natoms']} particles, {info['steps']} steps, "
          f"{info['wall_s']:.1f} s on {args.np} rank(s); output in {outdir}")
    return args.target


def main(argv=None):
    ap = parser()
    args = ap.parse_args(argv)
    try:
        if args.command == "run":
            case = _run_command(ap.run_parser, args)
            if case is None or not args.analyze:
                return
            outdir = args.outdir or Path("runs") / case
        else:
            case, outdir = args.case, args.outdir or Path("runs") / args.case
        m = analyze(case, outdir)
    except RunFailed as exc:
        sys.stderr.write(f"{exc}\n")
        sys.exit(exc.returncode if 0 < exc.returncode < 256 else 1)
    except env.NotFound as exc:
        sys.stderr.write(f"magisph {args.command}: {exc}\n")
        sys.exit(2)
    except KeyboardInterrupt:     # lmp got the same SIGINT and stopped
        sys.stderr.write(f"\nmagisph {args.command}: interrupted\n")
        sys.exit(130)
    for k in m.get("summary", []):
        if isinstance(m.get(k), (int, float)):
            print(f"  {k:22s} {m[k]:.4g}")
    print(f"metrics: {outdir / (case + '.json')}")
    for fig in m.get("figures", []):
        print(f"figure:  {fig}")


if __name__ == "__main__":
    main()
