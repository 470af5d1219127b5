"""A run killed at any moment resumes from its last complete restart file
and reaches the state of the run that was never interrupted (to round-off).

The recipe (docs/fix_magi_leapfrog.md, "Restarting after a crash"): the run
writes its restart files in turn to two files (`restart 10 crash.a
crash.b`), so that while one is being written the other is complete.
After a crash, `lmp -restart2info` on each file gives its step, or the
error `Incomplete or corrupted LAMMPS restart file` for the file that was
being written (LAMMPS checks the magic string at the end of the file).
The run goes on from the complete file with the larger step: read_restart,
the fixes again with their IDs (the pair style and its materials, the
groups and the per-atom state are in the file), the restart command with
the two names swapped (its first write then goes to the other file, never
to the one the run resumed from) and `run N upto`. Without a complete file
the run starts again from the beginning.

The lmp process is killed for real, at seeded moments, several times over
one run: by SIGKILL at a seeded step (wherever in that step the signal
lands), and inside a restart write by the file size limit set on the
running process (RLIMIT_FSIZE: the kernel stops the process with SIGXFSZ
at the first write past the limit, so the file is cut at a seeded byte,
which a timed SIGKILL cannot hit reliably in a write of a few hundred
microseconds), once in the very first write (no complete file yet). Every
resumed run ends in a state equal to the uninterrupted run's to 1e-10 of
the scale of each column, the bound of tests/test_restart_examples.py
(the resumed run builds its neighbor lists again, so its sums add in
another order).
"""

from __future__ import annotations

import fcntl
import os
import re
import resource
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from magisph import env, io

import scenes

# the file size limit of a running process and the pipe size are Linux's
pytestmark = pytest.mark.skipif(not hasattr(resource, "prlimit") or not sys.platform.startswith("linux"),
                                reason="needs Linux (prlimit, F_SETPIPE_SZ)")

NSTEPS, EVERY = 300, 10
FILES = ("crash.a", "crash.b")

# The impact scene (a copper block on an aluminium plate, strength, mirror
# planes, 459 atoms); one thermo line per step, flushed, tells the test
# which step the run is at.
START = scenes.impact(L=3.0) + f"""thermo_modify flush yes
restart {EVERY} {FILES[0]} {FILES[1]}
"""
# the same scene with a variable smoothing length (pair_style magi smoothing
# density): h, eta and the bounds come back from the file, h from the
# continuation's density. The plate breaks up and its fragments expand: h
# is clamped at hmax 0.6 there (initial h 0.5)
START_VARH = START.replace("pair_style magi\n", "pair_style magi smoothing density bound clamp\n").replace(
    f"pair_coeff 1 1 {scenes.CU}", f"pair_coeff 1 1 {scenes.CU} hmax 0.6").replace(
    f"pair_coeff 2 2 {scenes.AL}", f"pair_coeff 2 2 {scenes.AL} hmax 0.6")
STARTS = {"fixed h": START, "variable h": START_VARH}
FINAL = scenes.FINAL.format(n=f"{NSTEPS} upto")

# the continuation: what a restart file does not store, and nothing else
RESUME = """read_restart {file}
fix walls all magi/mirror xlo 0.0 ylo 0.0
fix step all magi/leapfrog cfl 0.3 activity off
compute q all property/atom rho e p cs sxx syy szz sxy sxz syz epsp
thermo 1
thermo_modify flush yes
restart {every} {other} {file}
"""

STEP = re.compile(r"^\s*(\d+)(\s+[-+0-9.eE]+)+\s*$")   # a thermo line


def start(script: str, cwd: Path) -> subprocess.Popen:
    """lmp on the script, its output on a pipe of one page (no core dumps).
    lmp blocks when the pipe is full, so it is never more than a page of
    thermo lines (some 50 steps) ahead of the test reading them."""
    (cwd / "in.run").write_text(script)
    proc = subprocess.Popen([str(env.lmp_executable()), "-in", "in.run", "-log", "none", "-nocite"], cwd=cwd,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, bufsize=0,
                            preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_CORE, (0, 0)),
                            env=dict(os.environ))
    fcntl.fcntl(proc.stdout.fileno(), getattr(fcntl, "F_SETPIPE_SZ", 1031), 4096)
    return proc


def limit_file_size(pid: int, size: int) -> None:
    """The kernel stops the process with SIGXFSZ at its first write past size."""
    resource.prlimit(pid, resource.RLIMIT_FSIZE, (size, resource.RLIM_INFINITY))


# the limit set from the script itself, after MPI_Init (which needs files of
# its own) and before the run: `shell exec` makes Python a child of lmp
LIMIT_SELF = """import os, resource, sys
resource.prlimit(os.getppid(), resource.RLIMIT_FSIZE, (int(sys.argv[1]), resource.RLIM_INFINITY))
"""


def wait_for_step(proc: subprocess.Popen, step: int) -> int:
    """Read the output up to the thermo line of the first step >= step;
    returns that step. Small reads: no buffer of the test's own runs ahead."""
    rest = b""
    while chunk := os.read(proc.stdout.fileno(), 256):
        *lines, rest = (rest + chunk).split(b"\n")
        for line in lines:
            m = STEP.match(line.decode(errors="replace"))
            if m and int(m.group(1)) >= step:
                return int(m.group(1))
    raise AssertionError(f"the run ended before step {step} (exit {proc.wait()})")


def finish(proc: subprocess.Popen) -> int:
    proc.stdout.read()
    return proc.wait(timeout=120)


def restart_step(path: Path) -> int | None:
    """What read_restart makes of one file (lmp -restart2info): its step,
    None for a file that is missing or incomplete."""
    if not path.exists():
        return None
    out = subprocess.run([str(env.lmp_executable()), "-restart2info", path.name, "-log", "none", "-nocite"],
                         cwd=path.parent, capture_output=True, text=True, env=dict(os.environ), timeout=60)
    m = re.search(r"Current timestep number = (\d+)", out.stdout)
    if out.returncode == 0 and m:
        return int(m.group(1))
    assert re.search(r"Incomplete or corrupted LAMMPS restart file|Invalid LAMMPS restart file"
                     r"|Unexpected end of file", out.stdout + out.stderr), out.stdout[-2000:]
    return None


def documented_probe() -> str:
    """The shell lines of docs/fix_magi_leapfrog.md that print the newer
    complete restart file and its step."""
    doc = (env.REPO_ROOT / "docs" / "fix_magi_leapfrog.md").read_text()
    return next(block for block in doc.split("```")[1::2] if "-restart2info" in block)


def resume_script(cwd: Path, start_script: str = START) -> tuple[str, str | None, int | None]:
    """The recipe: the documented probe picks the file; the other file
    first in the restart command; the start script without one."""
    e = dict(os.environ)
    e["PATH"] = f"{env.lmp_executable().parent}{os.pathsep}{e.get('PATH', '')}"
    out = subprocess.run(["bash", "-c", documented_probe()], cwd=cwd, capture_output=True, text=True, env=e,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    if not out.stdout.strip():
        return start_script + FINAL, None, None
    newest, step = out.stdout.split()
    # the probe agrees with read_restart on each file
    steps = {name: restart_step(cwd / name) for name in FILES}
    assert int(step) == max(k for k in steps.values() if k is not None) == steps[newest], (out.stdout, steps)
    other = FILES[1 - FILES.index(newest)]
    return RESUME.format(file=newest, other=other, every=EVERY) + FINAL, newest, int(step)


@pytest.mark.parametrize("smoothing", list(STARTS))
def test_killed_run_resumes_to_the_uninterrupted_state(tmp_path, smoothing):
    START = STARTS[smoothing]
    assert "smoothing density" in START or smoothing == "fixed h"
    ref = tmp_path / "ref"
    ref.mkdir()
    assert finish(start(START + FINAL, ref)) == 0
    want = io.dump_array(ref / "dump.final")
    full = (ref / FILES[0]).stat().st_size     # every restart file of the run has this size

    rng = np.random.default_rng(20250216)
    run = tmp_path / "run"
    run.mkdir()
    log = []

    # 1. killed in its first restart write (step 10): nothing to resume from
    cut = int(rng.integers(1, full))
    (tmp_path / "limit.py").write_text(LIMIT_SELF)
    proc = start(START + f"shell exec {sys.executable} {tmp_path / 'limit.py'} {cut}\n" + FINAL, run)
    assert finish(proc) == -signal.SIGXFSZ
    assert (run / FILES[0]).stat().st_size == cut and not (run / FILES[1]).exists()
    script, _, step = resume_script(run, START)
    assert step is None and restart_step(run / FILES[0]) is None
    log.append(("write", 10, cut, None, step))

    # 2. SIGKILL at a seeded step; 3. inside a restart write, cut at a seeded
    # byte; 4. SIGKILL again. Each run is the recipe's continuation of the
    # last; each target lies in its own window of steps, past the step the
    # run resumed from.
    for kind, window in (("kill", (40, 80)), ("write", (110, 150)), ("kill", (180, 220))):
        proc = start(script, run)
        target = int(rng.integers(*window))
        at = wait_for_step(proc, target)
        if kind == "kill":
            os.kill(proc.pid, signal.SIGKILL)
            assert finish(proc) == -signal.SIGKILL
        else:
            cut = int(rng.integers(1, full))
            limit_file_size(proc.pid, cut)
            assert finish(proc) == -signal.SIGXFSZ
            # cut at the limit (beyond it if the write was under way when
            # the limit came: the test may read the thermo lines late)
            sizes = sorted((run / name).stat().st_size for name in FILES)
            assert cut <= sizes[0] < full and sizes[1] == full, (cut, sizes)
        script, newest, step = resume_script(run, START)
        log.append((kind, at, cut if kind == "write" else None, newest, step))
        assert step is not None and step % EVERY == 0
        # the file being written was refused, the run resumes from the other
        assert (run / newest).stat().st_size == full
    assert not (run / "dump.final").exists()

    # the last continuation runs to the end
    assert finish(start(script, run)) == 0, log
    got = io.dump_array(run / "dump.final")
    assert got.shape == want.shape
    assert np.array_equal(got[:, 0], want[:, 0])
    scale = np.abs(want).max(axis=0) + 1e-300
    assert np.all(np.abs(got - want).max(axis=0) <= 1e-10 * scale), (log, np.abs(got - want).max(axis=0) / scale)
    # the impact did something: the solids yielded (columns: id x y z vx vy vz
    # rho e p cs sxx syy szz sxy sxz syz epsp)
    assert want[:, 17].max() > 0.0 and np.abs(want[:, 11:17]).max() > 0.0
