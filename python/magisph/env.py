"""Where LAMMPS and the MAGI plugin are: the one place that knows.

Defaults follow the repo layout (``build/magiplugin.so`` beside ``python/``,
``lmp`` in the virtual environment made by ``scripts/setup-venv.sh``).
``MAGISPH_PLUGIN_DIR`` and ``MAGISPH_LMP`` override them for other installs.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]


def plugin_dir() -> Path:
    """Folder holding magiplugin.so."""
    return Path(os.environ.get("MAGISPH_PLUGIN_DIR", REPO_ROOT / "build"))


def plugin_path() -> Path:
    """Full path of magiplugin.so (for ``plugin load``)."""
    return plugin_dir() / "magiplugin.so"


def lmp_executable() -> Path:
    """The ``lmp`` binary to run input scripts with."""
    return Path(os.environ.get("MAGISPH_LMP", Path(sys.prefix) / "bin" / "lmp"))


def ensure_plugin_path() -> None:
    """Put the plugin folder on LAMMPS_PLUGIN_PATH so new LAMMPS instances
    auto-load it (LAMMPS reads the variable when an instance is created)."""
    folder = str(plugin_dir())
    parts = [p for p in os.environ.get("LAMMPS_PLUGIN_PATH", "").split(os.pathsep) if p]
    if folder not in parts:
        os.environ["LAMMPS_PLUGIN_PATH"] = os.pathsep.join([folder] + parts)
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")


def lammps_instance(cmdargs=None, comm=None, quiet=True):
    """A LAMMPS Python instance with the MAGI plugin auto-loaded.

    quiet: no screen output and no log file (errors still raise exceptions).
    """
    ensure_plugin_path()
    from lammps import lammps

    args = list(cmdargs or [])
    if quiet:
        args = ["-screen", "none", "-log", "none", "-nocite"] + args
    if comm is not None:
        return lammps(cmdargs=args, comm=comm)
    return lammps(cmdargs=args)
