"""The package pip-installed (not editable) into a fresh virtual
environment runs `magisph run noh2d --analyze`.

No network: the dependencies that pyproject.toml declares (and theirs) are
repacked as wheels from the distributions installed in this test's own
environment (their RECORD files), and the fresh venv installs with
--no-index from there. A dependency missing from pyproject.toml is then
missing in the fresh venv, and the run or the analysis fails on its import.
The project's LAMMPS is given by MAGISPH_LMP (this environment's lmp); the
plugin and the case's input script are found from the checkout the
package was built from (recorded by python/setup.py)."""

from __future__ import annotations

import base64
import hashlib
import os
import re
import subprocess
import sys
import tomllib
import zipfile
from importlib import metadata
from pathlib import Path

import pytest

from magisph import env

PYTHON_DIR = Path(env.__file__).resolve().parents[1]
CHECKOUT = PYTHON_DIR.parent
TINY = ["--var", "R=12", "--var", "T=3", "--var", "dx=1"]      # 112 particles, 25 steps

packaging = pytest.importorskip("packaging.requirements")
from packaging.utils import canonicalize_name  # noqa: E402


def closure(names) -> dict[str, metadata.Distribution]:
    """The installed distributions of names and of everything they require
    (markers evaluated here, no extras)."""
    seen, todo = {}, list(names)
    while todo:
        name = canonicalize_name(todo.pop())
        if name in seen:
            continue
        seen[name] = dist = metadata.distribution(name)
        for r in dist.requires or []:
            req = packaging.Requirement(r)
            if req.marker is None or req.marker.evaluate({"extra": ""}):
                todo.append(req.name)
    return seen


def repack(dist: metadata.Distribution, folder: Path) -> Path:
    """A wheel of an installed distribution: the files of its RECORD inside
    site-packages (no scripts, no bytecode), its tag from its WHEEL file, a
    RECORD with the hashes of what is packed."""
    tags = [t.split("-") for t in re.findall(r"^Tag: (\S+)$", dist.read_text("WHEEL"), re.M)]
    # the compressed tag set of the file name (py2.py3-none-any)
    tag = "-".join(".".join(dict.fromkeys(t[i] for t in tags)) for i in range(3))
    name = re.sub(r"[-_.]+", "_", dist.metadata["Name"])
    wheel = folder / f"{name}-{dist.version}-{tag}.whl"
    record, record_name = [], None
    with zipfile.ZipFile(wheel, "w", zipfile.ZIP_STORED) as zf:
        for f in dist.files:
            rel = f.as_posix()
            if rel.startswith("..") or "__pycache__" in f.parts:
                continue
            if len(f.parts) == 2 and f.parts[0].endswith(".dist-info"):
                if f.name == "RECORD":
                    record_name = rel
                if f.name in ("RECORD", "INSTALLER", "REQUESTED", "direct_url.json"):
                    continue     # written by the installer
            data = f.locate().read_bytes()
            zf.writestr(rel, data)
            digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
            record.append(f"{rel},sha256={digest},{len(data)}")
        zf.writestr(record_name, "\n".join(record + [f"{record_name},,"]) + "\n")
    return wheel


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    """A fresh venv with the package and its declared dependencies."""
    root = tmp_path_factory.mktemp("install")
    house = root / "wheels"
    house.mkdir()
    project = tomllib.loads((PYTHON_DIR / "pyproject.toml").read_text())
    declared = [packaging.Requirement(r).name for r in project["project"]["dependencies"]]
    build = [packaging.Requirement(r).name for r in project["build-system"]["requires"]]
    for dist in closure(declared + build).values():
        repack(dist, house)
    venv = root / "venv"
    subprocess.run([sys.executable, "-m", "venv", venv], check=True, timeout=120)
    had_build = (PYTHON_DIR / "build").exists()
    try:
        proc = subprocess.run([venv / "bin" / "python", "-m", "pip", "install", "--no-index", "--find-links", house,
                               "--no-compile", "--disable-pip-version-check", "-q", PYTHON_DIR],
                              capture_output=True, text=True, timeout=300, env=clean_env(venv))
    finally:
        if not had_build:      # setuptools' in-tree build folder (python/build, ignored)
            subprocess.run(["rm", "-rf", PYTHON_DIR / "build"], check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return venv


IMPORT_ALL = """
import ast, importlib, pathlib, sys, magisph
names = set()
for path in pathlib.Path(magisph.__file__).parent.rglob("*.py"):
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            names.add(node.module.split(".")[0])
for name in sorted(names - set(sys.stdlib_module_names) - {"magisph", "lammps", "mpi4py"}):
    importlib.import_module(name)
    print(name)
"""


def clean_env(venv: Path) -> dict[str, str]:
    """The environment of a user of the fresh venv: its bin first on PATH,
    none of this session's package, plugin or venv settings; the project's
    LAMMPS by MAGISPH_LMP."""
    e = {k: v for k, v in os.environ.items()
         if not k.startswith("MAGISPH_") and k not in ("PYTHONPATH", "LAMMPS_PLUGIN_PATH", "VIRTUAL_ENV")}
    e["PATH"] = os.pathsep.join([str(venv / "bin")] + [p for p in e.get("PATH", "").split(os.pathsep)
                                                       if Path(p).resolve() != Path(sys.prefix, "bin").resolve()])
    e["MAGISPH_LMP"] = str(env.lmp_executable())
    e["PIP_CONFIG_FILE"] = os.devnull      # only the wheels made here
    return e


def test_installed_package_runs_noh2d(fresh, tmp_path):
    e = clean_env(fresh)
    where = subprocess.run([fresh / "bin" / "python", "-c", "import magisph, magisph._checkout as c; "
                            "print(magisph.__file__); print(c.ROOT)"], capture_output=True, text=True, env=e,
                           cwd=tmp_path, check=True).stdout.split("\n")
    assert Path(where[0]).is_relative_to(fresh) and Path(where[1]) == CHECKOUT
    # every module the installed package imports anywhere (some only in a
    # function: tqdm on a terminal, scipy in the stability suite) imports
    proc = subprocess.run([fresh / "bin" / "python", "-c", IMPORT_ALL], capture_output=True, text=True, env=e,
                          cwd=tmp_path)
    assert proc.returncode == 0 and proc.stdout.split() == ["matplotlib", "numpy", "scipy", "tqdm"], \
        proc.stdout + proc.stderr
    out = tmp_path / "noh"
    proc = subprocess.run([fresh / "bin" / "magisph", "run", "noh2d", *TINY, "--outdir", out, "--analyze"], capture_output=True, text=True,
                          env=e, cwd=tmp_path, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "magisph: in.noh2d: run 1: t 0 -> 3\n" in proc.stderr
    log = (out / "log.noh2d.lammps").read_text()
    assert f"Loaded 1 plugins from {CHECKOUT / 'build'}\n" in log
    assert (out / "noh2d.json").is_file() and (out / "noh2d.png").is_file()
    assert f"metrics: {out / 'noh2d.json'}" in proc.stdout


def test_installed_package_says_what_to_set(fresh, tmp_path):
    e = clean_env(fresh)
    e["MAGISPH_ROOT"] = str(tmp_path)
    proc = subprocess.run([fresh / "bin" / "magisph", "run", "noh2d"], capture_output=True, text=True, env=e,
                          cwd=tmp_path, timeout=60)
    assert proc.returncode == 2
    assert proc.stderr == f"magisph run: MAGISPH_ROOT={tmp_path} is not a MAGI-SPH checkout " \
                          "(no examples/ and python/magisph/ there)\n"
    del e["MAGISPH_LMP"]
    e["MAGISPH_ROOT"] = str(CHECKOUT)
    # no lmp on PATH (the system folders hold none; the checkout venv's lmp
    # wrapper needs their bash)
    e["PATH"] = os.pathsep.join([str(fresh / "bin"), "/usr/bin", "/bin"])
    assert not any((Path(d) / "lmp").exists() for d in ("/usr/bin", "/bin"))
    proc = subprocess.run([fresh / "bin" / "magisph", "run", "noh2d", *TINY, "--outdir", tmp_path / "noh"],
                          capture_output=True, text=True, env=e, cwd=tmp_path, timeout=60)
    if (CHECKOUT / ".venv" / "bin" / "lmp").is_file():
        assert proc.returncode == 0, proc.stderr      # the checkout's venv has one
    else:
        assert proc.returncode == 2
        assert proc.stderr.startswith(f"magisph run: no lmp at {fresh / 'bin' / 'lmp'}: set MAGISPH_LMP ")
