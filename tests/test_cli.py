"""magisph run on a user's input script: progress lines when stderr is not
a terminal, the run folder and log, the case list in --help, failing runs;
and the package's declared dependencies against its imports."""

from __future__ import annotations

import ast
import os
import re
import subprocess
import sys
import time
import tomllib
from importlib import metadata
from pathlib import Path

import pytest

from magisph import cli, env

PACKAGE = Path(cli.__file__).resolve().parent
PYPROJECT = PACKAGE.parent / "pyproject.toml"
# modules the package imports that are documented optional in pyproject.toml
# (the LAMMPS Python module of the LAMMPS build; mpi4py, extra "mpi")
OPTIONAL = {"lammps", "mpi4py"}

# A 10 x 10 gas square expanding into vacuum, 2-D.
SCENE = """\
units lj
dimension 2
boundary s s p
atom_style magi
atom_modify map array
lattice sq 1.0 origin 0.5 0.5 0.0
region box block 0 10 0 10 -0.5 0.5 units box
create_box 1 box
create_atoms 1 region box
magi/set group all mass 1.0 rho 1.0 e 1.0 h 1.0
pair_style magi
pair_coeff 1 1 eos ideal/gas 1.6666667
"""


def magisph(*args, cwd=None, timeout=120) -> subprocess.CompletedProcess:
    """`magisph ARGS` with this Python (stdout and stderr pipes: not a tty)."""
    return subprocess.run([sys.executable, "-m", "magisph.cli", *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, timeout=timeout, env=dict(os.environ))


def thermo_rows(log: Path) -> list[dict[str, float]]:
    """The thermo rows of a LAMMPS log, as {column: value}."""
    rows, cols = [], None
    lines = log.read_text().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("Per MPI rank memory allocation"):
            cols = lines[i + 1].split()
            continue
        if line.startswith("Loop time"):
            cols = None
        words = line.split()
        if cols and len(words) == len(cols) and words != cols:
            try:
                rows.append(dict(zip(cols, map(float, words))))
            except ValueError:
                pass
    return rows


def progress_lines(stderr: str, label: str) -> list[str]:
    """The lines of stderr that start with label, without it ("run ...",
    "done: ...")."""
    return [re.sub(r"^:? ", "", ln[len(label):]) for ln in stderr.splitlines() if ln.startswith(label)]


def test_user_script_in_time_with_progress_lines(tmp_path):
    (tmp_path / "params.in").write_text("variable T index 5.0\n")
    # T from an included file, read by a relative name: the script runs in
    # its own folder. The thermo columns are not in the examples' order and
    # dt is renamed: the progress finds Time by its name.
    (tmp_path / "in.gas").write_text("include params.in\n" + SCENE + """\
fix step all magi/leapfrog cfl 0.3 tstop ${T}
thermo_style custom step dt time
thermo_modify colname dt Dt_now
thermo 2
run 100000
run 0 post no
""")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    proc = magisph("run", tmp_path / "in.gas", "--var", "T=20", cwd=elsewhere)
    assert proc.returncode == 0, proc.stderr
    assert "\r" not in proc.stderr
    # the run folder is the script's: the log is there, nothing in the cwd
    log = tmp_path / "log.gas.lammps"
    assert log.is_file() and not list(elsewhere.iterdir())
    rows = thermo_rows(log)
    times = [r["Time"] for r in rows]
    assert times[-1] == pytest.approx(20.0, rel=1e-12)      # --var T=20 beat the included 5.0
    lines = progress_lines(proc.stderr, "magisph: in.gas")
    assert lines[0] == "run 1: t 0 -> 20"
    updates = [re.match(r"run 1: t (\S+) / 20 \((\d+) %\), elapsed \S+, ETA \S+$", ln) for ln in lines[1:-2]]
    assert all(updates), lines
    # one line per 10 % of simulated time (the thermo rows come every 2 steps,
    # several per 10 %): the first row past each tenth, then 100 %
    shown = [float(m.group(1)) for m in updates]
    expect = []
    for t in times[1:]:
        if int(t / 20 * 10 + 1e-9) > int((expect[-1] if expect else 0) / 20 * 10 + 1e-9):
            expect.append(t)
    assert [f"{t:g}" for t in shown] == [f"{t:g}" for t in expect]
    assert len(shown) == 10 and int(updates[-1].group(2)) == 100
    assert lines[-2].startswith("run 1: ended at t 20 after ")
    steps = sum(int(m) for m in re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps", log.read_text()))
    assert steps > 20
    assert re.fullmatch(rf"done: 2 run\(s\), {steps} steps, 100 particles, t = 20, \S+ s; log {re.escape(str(log))}",
                        lines[-1])
    assert proc.stdout.startswith(f"in.gas: 100 particles, {steps} steps, ")


def test_user_script_in_steps_without_time_column(tmp_path):
    # no Time column (renamed), no tstop: the run N targets, in steps, also
    # "run N upto" from the step the first run ended at, and a run without
    # setup; a line at each
    # tenth of a run's steps (run 2: the first row past 50 + 7 k)
    (tmp_path / "in.steps").write_text(SCENE + """\
fix step all magi/leapfrog cfl 0.3
thermo_style custom step time dt
thermo_modify colname time simtime
thermo 5
run 50
run 120 upto
run 30 pre no post no
""")
    out = tmp_path / "out"
    proc = magisph("run", tmp_path / "in.steps", "--outdir", out)
    assert proc.returncode == 0, proc.stderr
    # --outdir: the run happens there, with a copy of the script
    assert (out / "in.steps").read_text() == (tmp_path / "in.steps").read_text()
    assert (out / "log.steps.lammps").is_file() and not (tmp_path / "log.steps.lammps").exists()
    lines = progress_lines(proc.stderr, "magisph: in.steps")
    assert lines[0] == "run 1: step 0 -> 50"
    assert [re.match(r"run 1: step (\d+) / 50", ln).group(1) for ln in lines[1:11]] == \
           [str(s) for s in range(5, 51, 5)]
    assert lines[11].startswith("run 1: ended at step 50 after ")
    assert lines[12] == "run 2: step 50 -> 120"
    assert [re.match(r"run 2: step (\d+) / 120", ln).group(1) for ln in lines[13:-10]] == \
           ["60", "65", "75", "80", "85", "95", "100", "110", "115", "120"]
    assert lines[-10].startswith("run 2: ended at step 120 after ")
    # a run without setup: no memory line before its header, no Current step
    assert lines[-9] == "run 3: step 120 -> 150"
    assert [re.match(r"run 3: step (\d+) / 150", ln).group(1) for ln in lines[-8:-2]] == \
           [str(s) for s in range(125, 151, 5)]
    assert lines[-2].startswith("run 3: ended at step 150 after ")
    assert lines[-1].startswith("done: 3 run(s), 150 steps, 100 particles, ")


def test_user_script_steps_then_magi_run(tmp_path):
    # run N in steps, then magi/run in simulated time, from where it is
    (tmp_path / "in.mix").write_text(SCENE + """\
fix step all magi/leapfrog cfl 0.3
thermo_style custom step time dt
thermo 5
run 20
magi/run 2.0
magi/run 8.0 upto
""")
    proc = magisph("run", tmp_path / "in.mix")
    assert proc.returncode == 0, proc.stderr
    rows = thermo_rows(tmp_path / "log.mix.lammps")
    t20 = next(r["Time"] for r in rows if r["Step"] == 20)
    lines = progress_lines(proc.stderr, "magisph: in.mix")
    assert lines[0] == "run 1: step 0 -> 20"
    assert [re.sub(r"\d\d:\d\d", "MM:SS", ln) for ln in lines[1:6]] == \
           [f"run 1: step {s} / 20 ({5 * s} %), elapsed MM:SS, ETA MM:SS" for s in (5, 10, 15, 20)] + \
           ["run 1: ended at step 20 after MM:SS"]
    targets = [(int(m.group(1)), float(m.group(2)), float(m.group(3)))
               for m in map(re.compile(r"run (\d+): t (\S+) -> (\S+)$").match, lines) if m]
    assert [k for k, _, _ in targets] == [2, 3]
    assert targets[0][1:] == pytest.approx((t20, t20 + 2.0), rel=1e-5)
    assert targets[1][1:] == pytest.approx((t20 + 2.0, 8.0), rel=1e-5)
    ended = [float(m.group(1)) for m in map(re.compile(r"run [23]: ended at t (\S+) after").match, lines) if m]
    assert ended == pytest.approx([t20 + 2.0, 8.0], rel=1e-5)
    assert rows[-1]["Time"] == pytest.approx(8.0, rel=1e-12)


def test_progress_arrives_while_lammps_runs(tmp_path):
    # no thermo_modify flush: LAMMPS's stdout to a pipe is block-buffered
    # unless magisph run makes it line-buffered; the first run's lines must
    # arrive while the shell command after it still sleeps
    (tmp_path / "in.slow").write_text(SCENE + """\
fix step all magi/leapfrog cfl 0.3
thermo 5
run 20
shell sleep 3
run 5
""")
    cmd = [sys.executable, "-m", "magisph.cli", "run", str(tmp_path / "in.slow")]
    with subprocess.Popen(cmd, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True) as proc:
        arrived = [(line, time.monotonic()) for line in proc.stderr]
    end = time.monotonic()
    assert proc.returncode == 0
    ended = [t for line, t in arrived if line.startswith("magisph: in.slow: run 1: ended at step 20 after ")]
    assert len(ended) == 1 and end - ended[0] > 2.0, arrived


def test_lammps_warnings_are_shown(tmp_path):
    # h = 0.6 of the spacing: 4 neighbours within 2h inside, fewer at the
    # edges, below the 2-d kernel's 4 on average: the setup check warns
    (tmp_path / "in.thin").write_text(SCENE.replace("h 1.0", "h 0.6") + """\
fix step all magi/leapfrog cfl 0.3
thermo 1
run 2
""")
    proc = magisph("run", tmp_path / "in.thin")
    assert proc.returncode == 0, proc.stderr
    warnings = [ln for ln in proc.stderr.splitlines() if ln.startswith("WARNING")]
    assert len(warnings) == 1
    assert warnings[0].startswith("WARNING: pair_style magi: atoms of type 1 have 3.6 neighbors within 2h")
    assert warnings[0] in (tmp_path / "log.thin.lammps").read_text()
    assert proc.stderr.splitlines().index(warnings[0]) == 0      # at the setup, before the run's lines
    proc = magisph("run", tmp_path / "in.thin", "--quiet")
    assert proc.returncode == 0 and proc.stderr == ""


def test_user_script_on_two_ranks_and_quiet(tmp_path):
    (tmp_path / "in.gas").write_text("variable T index 4.0\n" + SCENE + """\
fix step all magi/leapfrog cfl 0.3 tstop ${T}
thermo_style custom step time
thermo 1
run 100000
""")
    proc = magisph("run", tmp_path / "in.gas", "--np", "2", "--quiet")
    assert proc.returncode == 0, proc.stderr
    assert "magisph:" not in proc.stderr
    log = (tmp_path / "log.gas.lammps").read_text()
    assert "on 2 procs" in log and thermo_rows(tmp_path / "log.gas.lammps")[-1]["Time"] == pytest.approx(4.0)
    assert proc.stdout.startswith("in.gas: 100 particles, ") and "on 2 rank(s)" in proc.stdout


def test_failing_script_exit_status_tail_and_log(tmp_path):
    (tmp_path / "in.bad").write_text(SCENE.replace("eos ideal/gas", "eos idealgas") + "run 10\n")
    proc = magisph("run", tmp_path / "in.bad")
    assert proc.returncode == 1
    log = tmp_path / "log.bad.lammps"
    assert log.is_file()
    err = proc.stderr.splitlines()
    assert err[0] == f"magisph run: in.bad failed (exit status 1); log: {log}"
    assert err[1] == "last lines of the LAMMPS output:"
    assert any(ln.startswith("ERROR: pair_coeff magi: unknown eos idealgas") for ln in err[2:])
    assert err[-1] == "Last input line: pair_coeff 1 1 eos idealgas 1.6666667"
    assert len(err) - 2 == cli.TAIL_LINES
    assert proc.stdout == ""


def test_bad_arguments(tmp_path):
    (tmp_path / "in.x").write_text("print hello\n")
    for args, message in [((tmp_path / "in.x", "--analyze"), "--analyze is for the built-in cases only"),
                          ((tmp_path / "in.x", "--resolution", "1"), "--resolution is for the built-in cases only"),
                          (("nosuchcase",), "nosuchcase: no such input script, nor a built-in case (noh1d, "),
                          (("noh2d", "--var", "dx"), "--var dx: expected NAME=VALUE")]:
        proc = magisph("run", *args)
        assert proc.returncode == 2, args
        assert f"magisph run: error: {message}" in proc.stderr, proc.stderr


def test_help_lists_every_case():
    for args in (["--help"], ["run", "--help"]):
        proc = magisph(*args)
        assert proc.returncode == 0
        listed = re.findall(r"^  (\w+) +(.+)$", proc.stdout.split("built-in cases (CASE):\n")[1], re.M)
        assert listed == [(name, spec["about"]) for name, spec in cli.CASES.items()]
    # every case's scripts exist
    for case in cli.CASES:
        assert all(p.is_file() for p in cli.case_scripts(case))


def _third_party_imports() -> dict[str, set[str]]:
    """{top-level module: {files}} of every import in the package that is
    neither the standard library nor the package itself."""
    out: dict[str, set[str]] = {}
    for path in PACKAGE.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                names = [node.module]
            else:
                continue
            for name in names:
                top = name.split(".")[0]
                if top not in sys.stdlib_module_names and top != "magisph":
                    out.setdefault(top, set()).add(path.name)
    return out


def _name(requirement: str) -> str:
    return re.match(r"[A-Za-z0-9._-]+", requirement).group(0).lower().replace("_", "-")


def test_pyproject_lists_every_runtime_dependency():
    project = tomllib.loads(PYPROJECT.read_text())["project"]
    declared = {_name(r) for r in project["dependencies"]}
    optional = {_name(r) for extra in project["optional-dependencies"].values() for r in extra}
    to_dist = metadata.packages_distributions()
    imported = {}
    for module, files in _third_party_imports().items():
        if module in OPTIONAL:
            continue
        for dist in to_dist.get(module, [module]):
            imported.setdefault(dist.lower().replace("_", "-"), set()).update(files)
    missing = {d: sorted(f) for d, f in imported.items() if d not in declared}
    assert not missing, f"imported but not in pyproject.toml's dependencies: {missing}"
    assert declared == set(imported), f"declared but never imported: {declared - set(imported)}"
    # the optional ones are documented: mpi4py an extra, lammps a comment
    assert "mpi4py" in optional and "(`lammps`) is not on PyPI" in PYPROJECT.read_text()
    # the repo venv installs the package without its dependencies
    # (scripts/setup-venv.sh: pip install --no-deps -e), from requirements.txt
    reqs = {_name(r) for r in (PACKAGE.parents[1] / "scripts" / "requirements.txt").read_text().split()}
    assert declared <= reqs


def test_env_error_names_what_to_set(tmp_path, monkeypatch):
    monkeypatch.setenv("MAGISPH_ROOT", str(tmp_path))
    with pytest.raises(env.NotFound, match=rf"^MAGISPH_ROOT={re.escape(str(tmp_path))} is not a MAGI-SPH checkout"):
        env.checkout()
    monkeypatch.delenv("MAGISPH_ROOT")
    monkeypatch.setenv("MAGISPH_EXAMPLES", str(tmp_path))
    with pytest.raises(env.NotFound, match=r"^case noh2d: no input script .*/noh/in.noh2d: set MAGISPH_ROOT"):
        cli.case_scripts("noh2d")


def test_env_finds_the_parts_in_the_checkout(tmp_path, monkeypatch):
    # a checkout elsewhere (MAGISPH_ROOT) with its venv's lmp; this Python's
    # environment without one: the checkout's lmp, plugin folder, examples
    root = tmp_path / "checkout"
    for d in ("examples/noh", "python/magisph", ".venv/bin", "build"):
        (root / d).mkdir(parents=True)
    lmp = root / ".venv" / "bin" / "lmp"
    lmp.write_text("#!/bin/sh\n")
    lmp.chmod(0o755)
    for var in ("MAGISPH_LMP", "MAGISPH_PLUGIN_DIR", "MAGISPH_EXAMPLES"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("MAGISPH_ROOT", str(root))
    monkeypatch.setattr(sys, "prefix", str(tmp_path / "other-venv"))
    assert env.lmp_executable() == lmp
    assert env.plugin_dir() == root / "build"
    assert env.examples_dir() == root / "examples"
    # no checkout at all (an installed copy without a record): what to set
    monkeypatch.delenv("MAGISPH_ROOT")
    monkeypatch.setattr(env, "_HERE", tmp_path / "site-packages")
    assert env.checkout() is None
    with pytest.raises(env.NotFound, match=r"^the built-in cases' input scripts \(examples/\) not found: "
                                           r"set MAGISPH_ROOT to the MAGI-SPH checkout \(or MAGISPH_EXAMPLES\)"):
        env.examples_dir()
