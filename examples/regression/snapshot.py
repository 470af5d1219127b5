"""Before/after regression snapshot of the MAGI solver: the final state of
many small runs, written to 17 digits, compared atom by atom.

For a change that must not change results (a refactor, code moved between
files), record and run the cases on the old tree with the old plugin, do the
same on the new tree with the new plugin, and compare:

    # BEFORE: the old tree and its plugin (keep a copy of the old .so)
    export MAGISPH_PLUGIN_DIR=/path/old-plugin LAMMPS_PLUGIN_PATH=/path/old-plugin
    python examples/regression/snapshot.py record --root /path/old-tree --out snap/before
    python examples/regression/snapshot.py run snap/before
    # AFTER: the new tree and its plugin (build/magiplugin.so)
    export MAGISPH_PLUGIN_DIR=$PWD/build LAMMPS_PLUGIN_PATH=$PWD/build
    python examples/regression/snapshot.py record --root . --out snap/after
    python examples/regression/snapshot.py run snap/after
    python examples/regression/snapshot.py compare snap/before snap/after

Run it with the venv's python (.venv/bin/python): `run` uses the lmp beside
it (or $MAGISPH_LMP). `record` needs neither LAMMPS nor the plugin.

record --root ROOT --out DIR
    Writes DIR/inputs/in.CASE, one self-contained LAMMPS input per case,
    from the tree ROOT:
    ex-*     every MAGI example ROOT/examples/*/in.* (not the stock-LAMMPS
             ones) made tiny with the -var overrides of CASES in
             ROOT/tests/test_restart_examples.py (serial cases), plus
             variants (VARIANTS below); the input is `variable X index V`
             lines followed by the example's own text (an index variable
             keeps its first value), run to the example's tstop.
    stab-*   the scenes of ROOT/examples/stability/stability.py: each
             scene's builder is called with a stand-in for the lammps
             instance that records every command it issues; the commands are
             written out, followed by a short fixed run (SCENE_STEPS); the
             large scenes are made smaller (SCENE_VARS).
    bench-*  the MAGI set-ups of ROOT/examples/benchmark/bench.py (gas,
             solid2, solid4, the --terms variants), run as bench.py's
             measure() runs them: `run 10`, then `run N pre no post no`.
    Every input ends with a dump of the final state: id, type, x, v, f and
    every per-atom field of atom style magi (FIELDS), %.17g, sorted by id.
    Recording again removes DIR/runs (results of the previous inputs).

run DIR [--np N] [--only CASE ...]
    Runs each DIR/inputs/in.CASE with lmp in DIR/runs/CASE (emptied first):
    final.dump, log.lammps, screen.txt, status.json there; prints per case
    OK/FAILED, atoms, steps, wall time, and the log's tail for a failure.
    The plugin: $MAGISPH_PLUGIN_DIR, else the first folder of
    $LAMMPS_PLUGIN_PATH, else the build/ folder of the tree holding this
    script; LAMMPS_PLUGIN_PATH is set to that one folder, and each case's
    screen output must say LAMMPS loaded its plugins from there.
    DIR/runs/summary.json records the plugin and its sha256.

compare A B [--tol T]
    For each case in both A/runs and B/runs: `bit-for-bit` when the final
    dumps are identical; otherwise the largest difference of each column
    relative to the scale of its quantity in A (SCALE_GROUPS: the largest
    |value| of any component of that quantity, an offset held to the field
    it offsets), the worst 3 columns. Exit status 0 only if every case is
    within --tol (default 1e-12) and no case is missing or failed. Compare
    runs made with the same --np only: create_atoms numbers the atoms rank
    by rank, so on other ranks the same ID is another atom. A case whose
    two inputs differ (other than the header naming the tree: say the new
    tree changed an example or a scene) is flagged "the inputs differ".

All 47 cases run in about 75 s, serially, on 2 cores.

Python 3 and numpy only.
"""

from __future__ import annotations

import argparse
import ast
import contextlib
import hashlib
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import time
import types
from pathlib import Path

import numpy as np

from magisph import io

HERE = Path(__file__).resolve()

# every per-atom field of atom style magi, and the scale of each column's
# quantity in a comparison (magisph.io, the installed package: the same
# for every tree recorded)
FIELDS = list(io.ATOM_FIELDS)
BASE_COLUMNS = list(io.BASE_COLUMNS)
SCALE_GROUPS, GROUP_OF = io.SCALE_GROUPS, io.GROUP_OF


def final_dump(fields=FIELDS) -> str:
    """The closing commands of every case: the final state to 17 digits,
    with the fields' names in the dump header (dump_modify colname)."""
    names = [f"colname c_rs_all[{k + 1}] {f}" for k, f in enumerate(fields)]
    colnames = "".join(f"dump_modify rs_all {' '.join(names[k:k + 8])}\n" for k in range(0, len(names), 8))
    return (
        "\n# ---- regression snapshot: the final state ----\n"
        f"compute rs_all all property/atom {' '.join(fields)}\n"
        "dump rs_all all custom 1 final.dump id type x y z vx vy vz fx fy fz c_rs_all[*]\n"
        "dump_modify rs_all sort id format float %.17g\n"
        + colnames +
        "run 0 post no\n"
    )


# ------------------------------------------------------------------ examples

# variants of the tiny example cases: (name, base case, extra variables)
VARIANTS = [
    ("taylor-jc", "taylor", {"jc": "1"}),
    ("taylor-activity-near", "taylor-activity-threshold",
     {"act": "on vref 0 0 -221.0 threshold 1e-6 neighbors near"}),
    ("hvi-volume", "hvi", {"density": "continuity/volume"}),
    ("hvi-astress", "hvi", {"astress": "1.0 4"}),
    ("hvi-planar-volume", "hvi-planar", {"density": "continuity/volume"}),
    # `wallheat ${g1} ${g2}` becomes `wallheat off`
    ("noh2d-nowallheat", "noh2d", {"g1": "off", "g2": ""}),
    # (sod and shocktube with eq. 24, density continuity, stop with a
    # negative density at a free end at these resolutions: not cases)
    ("sod-volume", "sod", {"density": "continuity/volume"}),
    ("shocktube-volume", "shocktube", {"density": "continuity/volume"}),
]
# an example variable a variant sets must be one the input declares
STOCK = ("_stock", "_smd")


def module_assignments(path: Path, names) -> dict:
    """Top-level assignments NAME = <expression> of a Python file, evaluated
    without importing it (the expressions must need no imports)."""
    tree = ast.parse(path.read_text(), str(path))
    out = {}
    for node in tree.body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name):
            name = node.targets[0].id
            if name in names:
                code = compile(ast.Expression(node.value), str(path), "eval")
                try:
                    out[name] = eval(code, {"__builtins__": {"tuple": tuple, "dict": dict, "list": list}}, dict(out))
                except NameError:
                    # an expression that needs an import (FIELDS = io.ATOM_FIELDS): not a literal, skipped
                    continue
    return out


def declared_vars(text: str) -> set[str]:
    out = set()
    for line in text.splitlines():
        w = line.split()
        if len(w) >= 3 and w[0] == "variable" and w[2] == "index":
            out.add(w[1])
    return out


def var_line(name: str, value) -> str:
    value = str(value)
    if value == "":
        return f'variable {name} index ""\n'
    if any(c.isspace() for c in value) or '"' in value:
        return f'variable {name} index "{value}"\n'
    return f"variable {name} index {value}\n"


def example_cases(root: Path) -> dict[str, str]:
    test = root / "tests" / "test_restart_examples.py"
    got = module_assignments(test, {"CASES", "FIELDS"})
    if "FIELDS" in got and list(got["FIELDS"]) != FIELDS:
        print(f"warning: FIELDS of {test} differ from this script's; using this script's", file=sys.stderr)
    cases = {k: dict(v) for k, v in got["CASES"].items() if v.get("np", 1) == 1}
    for name, base, extra in VARIANTS:
        cases[name] = dict(cases[base], vars={**cases[base]["vars"], **extra})
    used = {c["example"] for c in cases.values()}
    for p in sorted((root / "examples").glob("*/in.*")):
        rel = p.relative_to(root / "examples").as_posix()
        if rel not in used and not any(s in p.name for s in STOCK):
            print(f"warning: {rel} has no tiny overrides in {test.name} CASES: not recorded", file=sys.stderr)
    out = {}
    for name, spec in cases.items():
        src = root / "examples" / spec["example"]
        text = src.read_text()
        missing = set(spec["vars"]) - declared_vars(text)
        if missing:
            print(f"warning: ex-{name}: {spec['example']} declares no {sorted(missing)}: not recorded",
                  file=sys.stderr)
            continue
        head = f"# regression snapshot case ex-{name}: examples/{spec['example']} of {root}\n"
        head += "".join(var_line(k, v) for k, v in spec["vars"].items())
        out[f"ex-{name}"] = head + f"# ---- examples/{spec['example']} ----\n" + text
    return out


# --------------------------------------------------------- stability scenes

# steps of the fixed run after each scene's set-up (default 50)
SCENE_STEPS = {"noh3d": 100, "hvi": 60, "hvi10": 60, "hvi_gamma": 60, "hvi_gamma04": 40,
               "hvi_gamma04_volume": 40, "taylor2x": 60}
DEFAULT_SCENE_STEPS = 100
# the large scenes made smaller: their index variables overridden (bumper
# radius Rb 15 -> 8 mm, Noh sphere R 40 -> 20)
SCENE_VARS = {"noh3d": {"R": 20}, "hvi": {"Rb": 8}, "hvi10": {"Rb": 8}, "hvi_gamma": {"Rb": 8},
              "hvi_gamma04": {"Rb": 8}, "hvi_gamma04_volume": {"Rb": 8}}


class _Stub(types.ModuleType):
    """Stands in for a module a script imports but its builders do not use."""

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)

        def unavailable(*a, **k):
            raise RuntimeError(f"{self.__name__}.{name} is stubbed out by snapshot.py")
        return unavailable


@contextlib.contextmanager
def tree_package(root: Path, stubs=()):
    """Import with ROOT's own magisph package (ROOT/python first on
    sys.path, any other tree's magisph modules set aside) and the modules
    in stubs stubbed (importing mpi4py would start MPI); sys.path and
    sys.modules are restored afterwards, so the script under ROOT neither
    picks up nor leaves behind another tree's magisph."""
    saved_path = list(sys.path)
    mine = lambda n: n == "magisph" or n.startswith("magisph.")
    saved = {n: m for n, m in sys.modules.items() if mine(n) or n in stubs}
    for n in saved:
        del sys.modules[n]
    sys.path.insert(0, str(root / "python"))
    for n in stubs:
        sys.modules[n] = _Stub(n)
    for n in stubs:
        if "." in n:
            parent, child = n.rsplit(".", 1)
            setattr(sys.modules[parent], child, sys.modules[n])
    try:
        yield
    finally:
        sys.path[:] = saved_path
        for n in [n for n in sys.modules if mine(n) or n in stubs]:
            del sys.modules[n]
        sys.modules.update(saved)


def load_script(path: Path, name: str, root: Path, stubs=()):
    with tree_package(root, stubs):
        spec = importlib.util.spec_from_file_location(name, path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
    return mod


class RecordingLammps:
    """A stand-in for a lammps instance: records every command issued through
    command, commands_string and commands_list. Anything else (extract_*,
    get_natoms, ...) starts a real instance (the MAGI plugin from
    $LAMMPS_PLUGIN_PATH), replays the commands recorded so far and forwards
    from then on, so a builder that needs values still works."""

    def __init__(self):
        self.chunks: list[str] = []
        self._real = None

    def command(self, cmd):
        self.chunks.append(str(cmd).strip("\n"))
        if self._real is not None:
            self._real.command(cmd)

    def commands_string(self, text):
        self.chunks.append(str(text).strip("\n"))
        if self._real is not None:
            self._real.commands_string(text)

    def commands_list(self, cmds):
        for c in cmds:
            self.command(c)

    def _start(self):
        plugin_path_from_env()
        from lammps import lammps
        self._real = lammps(cmdargs=["-screen", "none", "-log", "none", "-nocite"])
        for c in self.chunks:
            self._real.commands_string(c)
        return self._real

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self._real or self._start(), name)

    def close(self):
        if self._real is not None:
            self._real.close()
            self._real = None

    def text(self) -> str:
        return "\n".join(self.chunks) + "\n"


def stability_cases(root: Path) -> dict[str, str]:
    path = root / "examples" / "stability" / "stability.py"
    mod = load_script(path, "_snapshot_stability", root, ("mpi4py", "mpi4py.MPI"))
    out = {}
    for name, scene in mod.SCENES.items():
        spec = dict(scene)
        if name in SCENE_VARS:
            spec["vars"] = {**spec.get("vars", {}), **SCENE_VARS[name]}
        rec = RecordingLammps()
        try:
            mod.BUILD[spec["build"]](rec, spec)
        finally:
            rec.close()
        steps = SCENE_STEPS.get(name, DEFAULT_SCENE_STEPS)
        head = (f"# regression snapshot case stab-{name}: scene {name} of examples/stability/stability.py "
                f"of {root}\n# (the commands its builder issues; vars {spec.get('vars', {})})\n")
        out[f"stab-{name}"] = head + rec.text() + f"\n# ---- regression snapshot: a short fixed run ----\nrun {steps}\n"
    return out


# ---------------------------------------------------------- benchmark scenes

BENCH_WARMUP, BENCH_STEPS = 10, 10


def bench_cases(root: Path) -> dict[str, str]:
    path = root / "examples" / "benchmark" / "bench.py"
    mod = load_script(path, "_snapshot_bench", root, ("mpi4py", "mpi4py.MPI"))
    setups = {"gas": mod.GAS_MAGI, "solid2": mod.solid_magi(2), "solid4": mod.solid_magi(4)}
    slug = {"hydro only (no strength, no viscosity)": "hydro", "+ viscosity": "viscosity",
            "+ strength": "strength", "+ wall heating": "wallheat", "+ artificial stress": "astress"}
    for label, opts in getattr(mod, "TERMS", []):
        s = mod.solid_magi(4, **opts)
        name = "solid4-" + slug.get(label, "".join(c if c.isalnum() else "-" for c in label).strip("-"))
        dup = [k for k, v in setups.items() if v == s]
        if dup:
            print(f"note: bench --terms '{label}' is the set-up of bench-{dup[0]}: not recorded twice",
                  file=sys.stderr)
            continue
        setups[name] = s
    out = {}
    for name, s in setups.items():
        out[f"bench-{name}"] = (
            f"# regression snapshot case bench-{name}: examples/benchmark/bench.py of {root}\n"
            + s.strip("\n") + "\n"
            + f"# ---- as bench.py's measure(): warm-up, then the timed run ----\n"
            + f"run {BENCH_WARMUP}\nrun {BENCH_STEPS} pre no post no\n")
    return out


def cmd_record(args):
    root = Path(args.root).resolve()
    inputs, runs = Path(args.out) / "inputs", Path(args.out) / "runs"
    if inputs.exists():
        shutil.rmtree(inputs)
    if runs.exists():       # results of other inputs
        print(f"note: removing {runs} (results of the previous inputs)", file=sys.stderr)
        shutil.rmtree(runs)
    inputs.mkdir(parents=True)
    cases = {}
    cases.update(example_cases(root))
    cases.update(stability_cases(root))
    cases.update(bench_cases(root))
    for name, text in cases.items():
        (inputs / f"in.{name}").write_text(text + final_dump())
    commit = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True)
    dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True)
    (inputs / "record.json").write_text(json.dumps({
        "root": str(root), "commit": commit.stdout.strip() or None, "dirty": bool(dirty.stdout.strip()),
        "cases": list(cases), "fields": FIELDS, "recorded": time.strftime("%Y-%m-%d %H:%M:%S")}, indent=1))
    print(f"recorded {len(cases)} cases from {root} into {inputs}")
    for name in cases:
        print(f"  {name}")


# ---------------------------------------------------------------------- run

def plugin_path_from_env() -> Path:
    """The plugin folder (see the module docstring); puts it on
    LAMMPS_PLUGIN_PATH."""
    if os.environ.get("MAGISPH_PLUGIN_DIR"):
        folder = Path(os.environ["MAGISPH_PLUGIN_DIR"])
    elif os.environ.get("LAMMPS_PLUGIN_PATH"):
        folder = Path(os.environ["LAMMPS_PLUGIN_PATH"].split(os.pathsep)[0])
    else:
        folder = HERE.parents[2] / "build"
    # exactly this folder: LAMMPS loads the plugins of every folder on the
    # path, and two magiplugin.so would mix old and new code
    if os.environ.get("LAMMPS_PLUGIN_PATH", str(folder)) != str(folder):
        print(f"note: LAMMPS_PLUGIN_PATH={os.environ['LAMMPS_PLUGIN_PATH']} replaced by {folder}",
              file=sys.stderr)
    os.environ["LAMMPS_PLUGIN_PATH"] = str(folder)
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    return folder


def lmp_executable() -> Path:
    return Path(os.environ.get("MAGISPH_LMP", Path(sys.prefix) / "bin" / "lmp"))


def sha256(path: Path) -> str | None:
    if not path.exists():
        return None
    return hashlib.sha256(path.read_bytes()).hexdigest()


def dump_info(path: Path) -> tuple[int, int]:
    """(step, atoms) of a dump file."""
    lines = path.read_text().splitlines()[:4]
    return int(lines[1]), int(lines[3])


def cmd_run(args):
    base = Path(args.dir).resolve()
    inputs = sorted((base / "inputs").glob("in.*"))
    names = [p.name[3:] for p in inputs]
    if args.only:
        unknown = set(args.only) - set(names)
        if unknown:
            sys.exit(f"no such case(s) in {base / 'inputs'}: {' '.join(sorted(unknown))}")
        inputs = [p for p, n in zip(inputs, names) if n in args.only]
    folder = plugin_path_from_env()
    plugin = folder / "magiplugin.so"
    lmp = lmp_executable()
    if not plugin.exists():
        sys.exit(f"no plugin {plugin} (set MAGISPH_PLUGIN_DIR)")
    if not lmp.exists():
        sys.exit(f"no lmp {lmp} (run with the venv's python or set MAGISPH_LMP)")
    info = {"plugin": str(plugin), "plugin_sha256": sha256(plugin), "lmp": str(lmp), "np": args.np,
            "started": time.strftime("%Y-%m-%d %H:%M:%S")}
    print(f"plugin {plugin} (sha256 {info['plugin_sha256'][:12]}), lmp {lmp}, {args.np} rank(s), "
          f"{len(inputs)} case(s)", flush=True)
    runs = base / "runs"
    runs.mkdir(exist_ok=True)
    summary_path = runs / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.exists() else {}
    summary.setdefault("cases", {})
    if not args.only:       # a full run: no results of cases no longer recorded
        for d in runs.iterdir():
            if d.is_dir() and d.name not in names:
                shutil.rmtree(d)
        summary["cases"] = {}
    t_all = time.perf_counter()
    failed = []
    for inp in inputs:
        name = inp.name[3:]
        work = runs / name
        if work.exists():
            shutil.rmtree(work)
        work.mkdir()
        shutil.copy(inp, work / "in.lammps")
        cmd = [str(lmp), "-in", "in.lammps", "-log", "log.lammps", "-nocite"]
        if args.np > 1:
            cmd = [shutil.which("mpirun") or "mpirun", "-np", str(args.np), "--oversubscribe",
                   "--bind-to", "none"] + cmd
        t0 = time.perf_counter()
        try:
            with open(work / "screen.txt", "w") as out:
                proc = subprocess.run(cmd, cwd=work, stdout=out, stderr=subprocess.STDOUT,
                                      timeout=args.timeout, env=dict(os.environ))
            rc = proc.returncode
        except subprocess.TimeoutExpired:
            rc = "timeout"
        wall = time.perf_counter() - t0
        dump = work / "final.dump"
        ok = rc == 0 and dump.exists()
        # LAMMPS says where it loaded plugins from (rank 0, screen only)
        loaded = re.findall(r"^Loaded \d+ plugins? from (.*)$", (work / "screen.txt").read_text(errors="replace"),
                            re.M)
        if ok and [f.strip() for f in loaded] != [str(folder)]:
            ok, rc = False, f"plugins loaded from {loaded}, not (only) from {folder}"
        st = {"case": name, "ok": ok, "rc": rc, "wall_s": round(wall, 3), "np": args.np,
              "plugin": str(plugin), "plugin_sha256": info["plugin_sha256"]}
        if ok:
            st["step"], st["atoms"] = dump_info(dump)
        (work / "status.json").write_text(json.dumps(st, indent=1))
        summary["cases"][name] = st
        if ok:
            print(f"OK      {name:34s} {st['atoms']:6d} atoms {st['step']:5d} steps {wall:7.1f} s", flush=True)
        else:
            failed.append(name)
            print(f"FAILED  {name:34s} rc {rc} {wall:7.1f} s", flush=True)
            log = work / "log.lammps"
            src = log if log.exists() and log.stat().st_size else work / "screen.txt"
            tail = src.read_text(errors="replace").splitlines()[-args.tail:]
            print("\n".join("    | " + ln for ln in tail), flush=True)
    total = time.perf_counter() - t_all
    summary.update(info)
    summary["total_wall_s"] = round(total, 1)
    summary_path.write_text(json.dumps(summary, indent=1))
    print(f"{len(inputs) - len(failed)} OK, {len(failed)} FAILED{': ' + ' '.join(failed) if failed else ''}; "
          f"total {total:.1f} s")
    return 1 if failed else 0


# ------------------------------------------------------------------ compare

def read_dump(path: Path):
    """(step, box lines, column names, rows sorted by id)."""
    with open(path) as fh:
        head = [next(fh) for _ in range(9)]
    names = head[8].split()[2:]
    a = np.atleast_2d(np.loadtxt(path, skiprows=9, ndmin=2))
    if a.size == 0:
        a = np.zeros((0, len(names)))
    a = a[np.argsort(a[:, 0], kind="stable")]
    return int(head[1]), head[5:8], names, a


def case_status(run: Path):
    st = run / "status.json"
    if not st.exists():
        return {"ok": False, "rc": "not run"}
    return json.loads(st.read_text())


def compare_case(ra: Path, rb: Path):
    """(within-tolerance relative difference or None, message)."""
    sa, sb = case_status(ra), case_status(rb)
    if not sa.get("ok") or not sb.get("ok"):
        return None, f"FAILED run (A: rc {sa.get('rc')}, B: rc {sb.get('rc')})"
    if sa.get("np", 1) != sb.get("np", 1):
        # create_atoms numbers the atoms rank by rank: other ranks, other IDs
        return None, f"run on {sa.get('np', 1)} vs {sb.get('np', 1)} ranks: atom IDs not comparable"
    fa, fb = ra / "final.dump", rb / "final.dump"
    if fa.read_bytes() == fb.read_bytes():
        return 0.0, "bit-for-bit" + ("" if same_input(ra, rb) else " (the inputs differ)")
    step_a, box_a, cols_a, a = read_dump(fa)
    step_b, box_b, cols_b, b = read_dump(fb)
    if cols_a != cols_b:
        return None, f"different dump columns: {cols_a} vs {cols_b}"
    if step_a != step_b:
        return None, f"different final step: {step_a} vs {step_b}"
    if a.shape != b.shape or not np.array_equal(a[:, :2], b[:, :2]):
        return None, f"different atoms: {a.shape[0]} vs {b.shape[0]} (ids or types differ)"
    idx = {c: k for k, c in enumerate(cols_a)}
    err = {}
    for c, k in idx.items():
        if c in ("id", "type"):
            continue
        grp = [idx[g] for g in SCALE_GROUPS.get(GROUP_OF.get(c), (c,)) if g in idx]
        scale = np.nanmax(np.abs(a[:, grp])) if a.size else 0.0
        both_nan = np.isnan(a[:, k]) & np.isnan(b[:, k])
        d = np.where(both_nan, 0.0, np.abs(a[:, k] - b[:, k]))
        d = np.where(np.isnan(d), np.inf, d)
        diff = float(d.max()) if d.size else 0.0
        err[c] = diff / scale if scale > 0 and np.isfinite(scale) else (0.0 if diff == 0 else np.inf)
    worst = sorted(err, key=err.get, reverse=True)[:3]
    box = "" if box_a == box_b else "; box bounds differ"
    if not same_input(ra, rb):
        box += "; the inputs differ (see in.lammps)"
    if err[worst[0]] == 0.0:
        return 0.0, "equal values (text differs: signed zeros or the like)" + box
    return err[worst[0]], "max rel diff " + ", ".join(f"{c} {err[c]:.3g}" for c in worst) + box


def same_input(ra: Path, rb: Path) -> bool:
    """The two runs' inputs are the same but for the header naming the tree."""
    def body(p):
        f = p / "in.lammps"
        lines = f.read_text().splitlines() if f.exists() else []
        return [ln for ln in lines if not ln.startswith("# regression snapshot case")]
    return body(ra) == body(rb)


def cmd_compare(args):
    ra, rb = Path(args.a) / "runs", Path(args.b) / "runs"
    ca = {p.name for p in ra.iterdir() if p.is_dir()} if ra.is_dir() else set()
    cb = {p.name for p in rb.iterdir() if p.is_dir()} if rb.is_dir() else set()
    bad = []
    for name in sorted(ca | cb):
        if name not in ca or name not in cb:
            print(f"MISSING {name:34s} only in {'A' if name in ca else 'B'}")
            bad.append(name)
            continue
        rel, msg = compare_case(ra / name, rb / name)
        ok = rel is not None and rel <= args.tol
        if not ok:
            bad.append(name)
        print(f"{'ok  ' if ok else 'FAIL'}    {name:34s} {msg}")
    n = len(ca | cb)
    print(f"{n - len(bad)} of {n} cases within {args.tol:g}" + (f"; not: {' '.join(bad)}" if bad else ""))
    return 1 if bad or not n else 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("record", help="write DIR/inputs/in.CASE from the tree ROOT",
                       description="Write one self-contained LAMMPS input per case into DIR/inputs from the "
                                   "tree ROOT (examples, stability scenes, benchmark set-ups).")
    p.add_argument("--root", required=True, help="the source tree (examples/, tests/)")
    p.add_argument("--out", required=True, help="the snapshot folder DIR")
    p.set_defaults(func=cmd_record)
    p = sub.add_parser("run", help="run every DIR/inputs/in.CASE in DIR/runs/CASE",
                       description="Run the recorded inputs with lmp (plugin from MAGISPH_PLUGIN_DIR or "
                                   "LAMMPS_PLUGIN_PATH), one work folder per case.")
    p.add_argument("dir", help="the snapshot folder DIR")
    p.add_argument("--np", type=int, default=1, help="MPI ranks per case (mpirun --oversubscribe)")
    p.add_argument("--only", nargs="+", metavar="CASE", help="run only these cases")
    p.add_argument("--timeout", type=float, default=600, help="seconds per case (default 600)")
    p.add_argument("--tail", type=int, default=15, help="log lines shown for a failed case")
    p.set_defaults(func=cmd_run)
    p = sub.add_parser("compare", help="compare the final dumps of two snapshot folders",
                       description="Compare A/runs/CASE/final.dump with B/runs/CASE/final.dump atom by atom; "
                                   "exit 0 only if all cases are within --tol and none is missing or failed.")
    p.add_argument("a", help="snapshot folder A (the reference: its values set the scales)")
    p.add_argument("b", help="snapshot folder B")
    p.add_argument("--tol", type=float, default=1e-12, help="largest relative difference allowed (1e-12)")
    p.set_defaults(func=cmd_compare)
    args = ap.parse_args(argv)
    return args.func(args) or 0


if __name__ == "__main__":
    sys.exit(main())
