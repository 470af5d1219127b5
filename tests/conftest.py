"""Shared fixtures: LAMMPS instances with the plugin, and running lmp/mpirun."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from magisph import env

TESTS = Path(__file__).resolve().parent
env.ensure_plugin_path()


def mpirun_cmd(np_: int) -> list[str]:
    """mpirun prefix for np_ ranks; oversubscription allowed (2-core machines)."""
    exe = shutil.which("mpirun")
    if exe is None:
        pytest.skip("mpirun not found")
    return [exe, "-np", str(np_), "--oversubscribe", "--bind-to", "none"]


def run_lmp(script: str, cwd: Path, np_: int = 1, extra_env=None, check=True,
            timeout=300) -> subprocess.CompletedProcess:
    """Run an input script text with the venv's lmp (plugin auto-loaded)."""
    path = Path(cwd) / "in.test"
    path.write_text(script)
    cmd = [str(env.lmp_executable()), "-in", path.name, "-log", "log.lammps", "-nocite"]
    if np_ > 1:
        cmd = mpirun_cmd(np_) + cmd
    e = dict(os.environ)
    e.update(extra_env or {})
    proc = subprocess.run(cmd, cwd=cwd, env=e, capture_output=True, text=True, timeout=timeout)
    if check and proc.returncode != 0:
        raise AssertionError(f"lmp failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc


def serial_and_two_ranks(script: str, tmp_path: Path, dump: str = "dump.final", read=None):
    """Run script on 1 and on 2 ranks, each in its own folder under
    tmp_path; the dump each run wrote (read with io.dump_array unless read
    is given) and the 2-rank run's screen output."""
    from magisph import io

    read = read or io.dump_array
    out, text = {}, ""
    for np_ in (1, 2):
        d = Path(tmp_path) / f"np{np_}"
        d.mkdir()
        text = run_lmp(script, d, np_=np_).stdout
        out[np_] = read(d / dump)
    return out[1], out[2], text


def continuation_runs(lmp, setup, final, restart_file: Path, fix_line: str, n: int = 150):
    """The three ways of running 2n steps: one run of 2n on lmp; run n,
    write_restart, run n on a second instance; read_restart of that file
    and run n on a third, after the list settings and fix_line (the fix
    magi/leapfrog line). setup(inst) builds the scene, final(inst) reads
    the state compared; returns (one run, split, restarted, the restarted
    instance's atom count)."""
    setup(lmp)
    lmp.command(f"run {2 * n}")
    ref = final(lmp)
    two = env.lammps_instance()
    try:
        setup(two)
        two.command(f"run {n}")
        two.command(f"write_restart {restart_file}")
        two.command(f"run {n}")
        split = final(two)
    finally:
        two.close()
    rs = env.lammps_instance()
    try:
        rs.command(f"read_restart {restart_file}")
        rs.commands_string(f"""
neighbor 0.4 bin
neigh_modify every 1 delay 0 check yes
{fix_line}
""")
        natoms = rs.get_thermo("atoms")
        rs.command(f"run {n}")
        restarted = final(rs)
    finally:
        rs.close()
    return ref, split, restarted, natoms


def max_column_error(a: np.ndarray, b: np.ndarray) -> float:
    """The largest |a - b| of each column relative to that column's largest
    |a| (columns that are zero in a: absolute)."""
    scale = np.abs(a).max(axis=0)
    return float(np.max(np.abs(b - a) / np.where(scale > 0, scale, 1.0)))


def run_python_mpi(script: Path, np_: int, args=(), cwd=None, timeout=300):
    """Run a Python script under mpirun with the venv's interpreter."""
    cmd = mpirun_cmd(np_) + [sys.executable, str(script), *map(str, args)]
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout,
                          env=dict(os.environ))
    if proc.returncode != 0:
        raise AssertionError(f"mpirun failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc


@pytest.fixture
def lmp():
    """A fresh quiet LAMMPS instance with the plugin; closed afterwards."""
    inst = env.lammps_instance()
    yield inst
    inst.close()


def bits(a) -> np.ndarray:
    """Bit patterns of a float array, for bit-for-bit comparisons."""
    a = np.ascontiguousarray(a, dtype=np.float64)
    return a.view(np.uint64)


def lammps_error(commands, setup=None) -> str:
    """The message of the LAMMPS error that the commands (a list, or a text
    of lines) raise in a fresh instance; setup(lmp) runs first. Fails the
    test if nothing raises."""
    inst = env.lammps_instance()
    if isinstance(commands, str):
        commands = [c for c in commands.splitlines() if c.strip()]
    try:
        if setup:
            setup(inst)
        for c in commands:
            inst.command(c)
    except Exception as exc:  # LAMMPS raises a plain Exception with its message
        return str(exc)
    finally:
        inst.close()
    raise AssertionError(f"no error from {commands}")
