"""magisph: run and analyse the validation cases.

    magisph run CASE [--np N] [--outdir DIR] [--var NAME=VALUE ...]
    magisph analyze CASE [--outdir DIR]

CASE is one of the input scripts under examples/ (noh1d, noh2d, noh3d).
`run` copies examples/<case>/in.<CASE> into the run folder and runs it with
the venv's lmp (under mpirun for --np > 1), showing simulated time and ETA;
`analyze` reads the final dump with MDAnalysis, writes metrics JSON and a
PNG figure, and prints where they are.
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

CASES = {
    "noh1d": ("noh", 1),
    "noh2d": ("noh", 2),
    "noh3d": ("noh", 3),
}


def case_input(case: str) -> Path:
    folder, _ = CASES[case]
    return env.REPO_ROOT / "examples" / folder / f"in.{case}"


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


def run(case: str, outdir: Path, nprocs: int, overrides: dict[str, str], quiet: bool = False) -> dict:
    script = case_input(case)
    outdir.mkdir(parents=True, exist_ok=True)
    shutil.copy(script, outdir / script.name)
    variables = default_vars(script)
    variables.update(overrides)
    cmd = [str(env.lmp_executable()), "-in", script.name, "-log", "log.lammps", "-nocite"]
    for k, v in overrides.items():
        cmd += ["-var", k, v]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe", "--bind-to", "none"] + cmd
    env.ensure_plugin_path()
    tend = float(variables.get("T", "0"))
    start = time.time()
    steps, natoms, in_thermo, cols = 0, 0, False, []
    with subprocess.Popen(cmd, cwd=outdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True) as proc:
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
        raise SystemExit(f"magisph run {case}: lmp failed ({rc}):\n" + "".join(tail))
    info = {"case": case, "variables": variables, "nprocs": nprocs, "steps": steps,
            "natoms": natoms, "wall_s": time.time() - start, "command": " ".join(cmd)}
    (outdir / "run.json").write_text(json.dumps(info, indent=1))
    return info


def read_dump(path: Path):
    """Positions, velocities, rho and e of a LAMMPS custom dump (MDAnalysis)."""
    import warnings

    import MDAnalysis as mda
    import numpy as np

    with warnings.catch_warnings():
        # a dump has no masses or time unit; neither is used here
        warnings.simplefilter("ignore", UserWarning)
        u = mda.Universe(str(path), format="LAMMPSDUMP", additional_columns=["c_q[1]", "c_q[2]"],
                         lammps_coordinate_convention="unscaled")
        ts = u.trajectory[-1]
    return {"x": np.array(ts.positions, dtype=float), "v": np.array(ts.velocities, dtype=float),
            "rho": np.array(ts.data["c_q[1]"], dtype=float), "e": np.array(ts.data["c_q[2]"], dtype=float)}


def analyze(case: str, outdir: Path) -> dict:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from .analysis import noh

    info = json.loads((outdir / "run.json").read_text())
    variables = info["variables"]
    _, dim = CASES[case]
    data = read_dump(outdir / f"dump.{case}.final")
    r = np.linalg.norm(data["x"][:, :dim], axis=1)
    t = float(variables["T"])
    h = float(variables["hfac"]) * float(variables["dx"])
    m = noh.metrics(r, data["rho"], data["e"], t, dim, h)
    m.update({"natoms": info["natoms"], "steps": info["steps"], "wall_s": info["wall_s"],
              "nprocs": info["nprocs"]})
    (outdir / f"{case}.json").write_text(json.dumps(m, indent=1))

    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(r, data["rho"], ".", ms=2, alpha=0.5, label=f"MAGI-SPH, {info['natoms']} particles")
    rr = np.linspace(1e-3, r.max(), 2000)
    ax.plot(rr, noh.density(rr, t, dim), "k-", lw=1.2, label="exact (Noh)")
    ax.set_xlabel("radius")
    ax.set_ylabel("density")
    ax.set_title(f"Noh implosion, {dim}-D, t = {t:g}: plateau {m.get('plateau_mean', float('nan')):.2f} "
                 f"(exact {noh.post_shock_density(dim):g})")
    ax.set_ylim(0, 1.25 * noh.post_shock_density(dim))
    ax.legend(loc="upper right")
    fig.tight_layout()
    png = outdir / f"{case}.png"
    fig.savefig(png, dpi=120)
    plt.close(fig)
    m["figure"] = str(png)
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
        info = run(args.case, outdir, args.np, overrides)
        print(f"{args.case}: {info['natoms']} particles, {info['steps']} steps, "
              f"{info['wall_s']:.1f} s on {args.np} rank(s); output in {outdir}")
        if not args.analyze:
            return
    m = analyze(args.case, outdir)
    keys = ("plateau_mean", "plateau_error", "shock_radius", "exact_shock_radius", "shock_error_in_h",
            "e_post", "trough_depth", "trough_width", "L1_density")
    for k in keys:
        if k in m:
            print(f"  {k:20s} {m[k]:.4g}")
    print(f"metrics: {outdir / (args.case + '.json')}\nfigure:  {m['figure']}")


if __name__ == "__main__":
    main()
