"""Python access to the per-atom fields of ``atom_style magi``.

LAMMPS's own ``lammps.numpy.extract_atom`` knows only built-in names (of
MAGI's fields: rho, drho, and epsp and epspdot as eff_plastic_strain and
eff_plastic_strain_rate), so the plugin exports ``magi_extract_atom``; this
module wraps it in numpy views. Mass is the stock per-atom mass:
``lmp.numpy.extract_atom("rmass")``.
"""

from __future__ import annotations

import ctypes

import numpy as np

_lib = None


def _plugin():
    global _lib
    if _lib is None:
        # LAMMPS loads plugins with RTLD_GLOBAL, so the symbols of the copy that
        # this LAMMPS uses are visible in the process's global namespace.
        lib = ctypes.CDLL(None)
        try:
            fn = lib.magi_extract_atom
        except AttributeError as exc:
            raise RuntimeError(
                "magiplugin.so is not loaded: create the LAMMPS instance with "
                "magisph.lammps_instance() or run 'plugin load' first"
            ) from exc
        fn.restype = ctypes.c_void_p
        fn.argtypes = [ctypes.c_void_p, ctypes.c_char_p,
                       ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_int)]
        names = lib.magi_field_names
        names.restype = ctypes.c_char_p
        names.argtypes = [ctypes.c_void_p]
        _lib = lib
    return _lib


def field_names(lmp) -> list[str]:
    """Names accepted by :func:`extract_atom` for this LAMMPS instance."""
    raw = _plugin().magi_field_names(lmp.lmp)
    return [n for n in raw.decode().split(",") if n]


def extract_atom(lmp, name: str, ghosts: bool = False) -> np.ndarray:
    """A writable numpy view of field ``name`` of the owned atoms (and the
    ghosts after them if ``ghosts``): shape (n,) for scalar fields, (n, k)
    for k-component fields (``s``: xx yy zz xy xz yz; ``vhalf``: 3;
    ``vgrad``: 9, row-major dv^a/dx^b).

    The view is valid until LAMMPS reallocates per-atom arrays (atoms are
    created or a run happens); extract again after that.
    """
    dtype = ctypes.c_int()
    cols = ctypes.c_int()
    ptr = _plugin().magi_extract_atom(lmp.lmp, name.encode(), ctypes.byref(dtype), ctypes.byref(cols))
    if not ptr:
        known = field_names(lmp)
        if not known:
            raise ValueError("the atom style of this LAMMPS instance is not magi")
        raise KeyError(f"unknown atom_style magi field {name!r}; known fields: {', '.join(known)}")
    n = lmp.extract_global("nlocal")
    if ghosts:
        n += lmp.extract_global("nghost")
    ctype = ctypes.c_int if dtype.value == 1 else ctypes.c_double
    count = n * cols.value
    if count == 0:
        shape = (0,) if cols.value == 1 else (0, cols.value)
        return np.zeros(shape, dtype=np.int32 if dtype.value == 1 else np.float64)
    arr = np.ctypeslib.as_array(ctypes.cast(ptr, ctypes.POINTER(ctype)), shape=(count,))
    return arr if cols.value == 1 else arr.reshape(n, cols.value)
