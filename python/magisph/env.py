"""Where LAMMPS, the MAGI plugin and the built-in cases are: the one place
that knows.

Everything is found from the MAGI-SPH checkout (:func:`checkout`): its
``build/magiplugin.so``, its ``examples/`` and the ``lmp`` of its ``.venv``
(made by ``scripts/setup-venv.sh``). The checkout is ``MAGISPH_ROOT`` if set,
else the one this file lives in (the repo's editable install), else the one
the package was pip-installed from (recorded at build time in
``magisph/_checkout.py`` by ``python/setup.py``). ``MAGISPH_PLUGIN_DIR``,
``MAGISPH_LMP`` and ``MAGISPH_EXAMPLES`` override the three parts one by one.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

_HERE = Path(__file__).resolve().parents[2]


class NotFound(RuntimeError):
    """A part of the install (checkout, plugin, lmp, examples) that is not
    where it should be; the message says what to set."""


def _is_checkout(path: Path) -> bool:
    return (path / "examples").is_dir() and (path / "python" / "magisph").is_dir()


def checkout() -> Path | None:
    """The MAGI-SPH checkout (see the module doc), None where there is none."""
    root = os.environ.get("MAGISPH_ROOT")
    if root:
        if not _is_checkout(Path(root)):
            raise NotFound(f"MAGISPH_ROOT={root} is not a MAGI-SPH checkout (no examples/ and python/magisph/ there)")
        return Path(root).resolve()
    if _is_checkout(_HERE):
        return _HERE
    try:
        from ._checkout import ROOT  # written by python/setup.py into installed copies
    except ImportError:
        return None
    return Path(ROOT) if _is_checkout(Path(ROOT)) else None


# The checkout (the folder above python/ where there is none: old callers
# build paths from it and get a clear "not found" from the file they open)
try:
    REPO_ROOT = checkout() or _HERE
except NotFound:            # a bad MAGISPH_ROOT: said where it is used
    REPO_ROOT = _HERE

_SET_ROOT = "set MAGISPH_ROOT to the MAGI-SPH checkout"


def _need_checkout(what: str, var: str) -> Path:
    root = checkout()
    if root is None:
        raise NotFound(f"{what} not found: {_SET_ROOT} (or {var}); this magisph is installed "
                       f"at {Path(__file__).resolve().parent} without one")
    return root


def plugin_dir() -> Path:
    """Folder holding magiplugin.so (MAGISPH_PLUGIN_DIR, else the checkout's
    build/)."""
    if os.environ.get("MAGISPH_PLUGIN_DIR"):
        return Path(os.environ["MAGISPH_PLUGIN_DIR"])
    root = checkout()
    return (root or _HERE) / "build"


def plugin_path() -> Path:
    """Full path of magiplugin.so (for ``plugin load``)."""
    return plugin_dir() / "magiplugin.so"


def examples_dir() -> Path:
    """The examples/ folder holding the built-in cases' input scripts
    (MAGISPH_EXAMPLES, else the checkout's)."""
    if os.environ.get("MAGISPH_EXAMPLES"):
        return Path(os.environ["MAGISPH_EXAMPLES"])
    return _need_checkout("the built-in cases' input scripts (examples/)", "MAGISPH_EXAMPLES") / "examples"


def lmp_executable() -> Path:
    """The ``lmp`` binary to run input scripts with: MAGISPH_LMP, else the
    ``lmp`` of this Python's environment (the repo venv's wrapper), else the
    checkout's ``.venv/bin/lmp`` (a package installed into another venv),
    else ``lmp`` on PATH. The plugin must be built against the same LAMMPS
    as that binary."""
    if os.environ.get("MAGISPH_LMP"):
        return Path(os.environ["MAGISPH_LMP"])
    candidates = [Path(sys.prefix) / "bin" / "lmp"]
    root = checkout()
    if root is not None:
        candidates.append(root / ".venv" / "bin" / "lmp")
    on_path = shutil.which("lmp")
    if on_path:
        candidates.append(Path(on_path))
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return c
    return candidates[0]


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
