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


class LammpsError(Exception):
    """An error of a LAMMPS command, with its whole message (``str(exc)``;
    ``exc.message`` too). The stock ``lammps`` module raises a plain
    Exception cut at 99 characters, which loses the cause of most MAGI
    errors; instances from :func:`lammps_instance` raise this instead."""

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


def _last_error_length(handle) -> int | None:
    """Length of the instance's last error message, from the plugin's
    magi_last_error_length (None where the plugin is not loaded)."""
    import ctypes

    try:
        fn = ctypes.CDLL(None).magi_last_error_length
    except AttributeError:
        return None
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_void_p]
    return fn(handle)


_instance_class = None


def lammps_class():
    """The class of :func:`lammps_instance`'s instances: ``lammps.lammps``
    whose command, commands_string, commands_list, file (and every other
    call that raises LAMMPS errors) raise :class:`LammpsError` with the whole
    message (an abort on one MPI rank stays ``lammps.core.MPIAbortException``,
    with the whole message too). Everything else is lammps.lammps's own."""
    global _instance_class
    if _instance_class is None:
        import ctypes

        from lammps import lammps
        from lammps.core import MPIAbortException

        class Lammps(lammps):
            # lammps.core.ExceptionCheck raises this property after every
            # library call that failed; the stock one reads 100 bytes
            @property
            def _lammps_exception(self):
                n = _last_error_length(self.lmp)
                size = n + 1 if n is not None else 1 << 16
                buf = ctypes.create_string_buffer(size)
                kind = self.lib.lammps_get_last_error_message(self.lmp, buf, size)
                message = buf.value.decode(errors="replace").strip()
                return MPIAbortException(message) if kind == 2 else LammpsError(message)

        _instance_class = Lammps
    return _instance_class


def lammps_instance(cmdargs=None, comm=None, quiet=True):
    """A LAMMPS Python instance with the MAGI plugin auto-loaded; its errors
    raise :class:`LammpsError` with the whole message (:func:`lammps_class`).

    quiet: no screen output and no log file (errors still raise exceptions).
    """
    ensure_plugin_path()
    cls = lammps_class()

    args = list(cmdargs or [])
    if quiet:
        args = ["-screen", "none", "-log", "none", "-nocite"] + args
    if comm is not None:
        return cls(cmdargs=args, comm=comm)
    return cls(cmdargs=args)
