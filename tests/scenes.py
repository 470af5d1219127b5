"""Small scenes for the solver tests: particle sets written as data files,
and the state of a LAMMPS instance read back sorted by atom ID."""

from __future__ import annotations

import os
import tempfile

import numpy as np

from magisph import extract_atom


def write_data(path, x, *, types=None, mass, rho, e=0.0, h, v=None, box, s=None):
    """Data file for atom_style magi. x: (n, 3); scalars or per-atom arrays."""
    x = np.asarray(x, dtype=float)
    n = len(x)
    b = lambda a: np.broadcast_to(np.asarray(a, dtype=float), (n,))
    types = np.ones(n, dtype=int) if types is None else np.asarray(types, dtype=int)
    s = np.zeros((n, 6)) if s is None else np.broadcast_to(np.asarray(s, dtype=float), (n, 6))
    mass, rho, e, h = b(mass), b(rho), b(e), b(h)
    lines = ["magi scene", "", f"{n} atoms", f"{types.max()} atom types", "",
             f"{float(box[0][0])!r} {float(box[0][1])!r} xlo xhi", f"{float(box[1][0])!r} {float(box[1][1])!r} ylo yhi",
             f"{float(box[2][0])!r} {float(box[2][1])!r} zlo zhi", "", "Atoms # magi", ""]
    for i in range(n):
        cols = [i + 1, types[i], mass[i], rho[i], e[i], h[i], *s[i], 0.0, *x[i]]
        lines.append(" ".join(repr(float(c)) if k > 1 else str(c) for k, c in enumerate(cols)))
    if v is not None:
        v = np.broadcast_to(np.asarray(v, dtype=float), (n, 3))
        lines += ["", "Velocities", ""]
        lines += [f"{i + 1} {float(v[i][0])!r} {float(v[i][1])!r} {float(v[i][2])!r}" for i in range(n)]
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")


def load(lmp, header: str, **data) -> None:
    """Run the header commands, then read_data the particle set."""
    lmp.commands_string(header)
    fd, path = tempfile.mkstemp(suffix=".data")
    os.close(fd)
    try:
        write_data(path, **data)
        lmp.command(f"read_data {path}")
    finally:
        os.unlink(path)


def state(lmp) -> dict[str, np.ndarray]:
    """Owned atoms' state sorted by ID (serial runs)."""
    n = lmp.extract_global("nlocal")
    out = {
        "id": np.array(lmp.numpy.extract_atom("id")[:n]),
        "type": np.array(lmp.numpy.extract_atom("type")[:n]),
        "mass": np.array(lmp.numpy.extract_atom("rmass")[:n]),
        "x": np.array(lmp.numpy.extract_atom("x")[:n]),
        "v": np.array(lmp.numpy.extract_atom("v")[:n]),
    }
    for name in ("rho", "e", "s", "p", "cs", "epsp", "h"):
        out[name] = np.array(extract_atom(lmp, name))
    order = np.argsort(out["id"])
    return {k: a[order] for k, a in out.items()}


def line_1d(n: int, dx: float = 1.0):
    """n particles on the x axis of a periodic 1-D box of length n dx."""
    x = np.zeros((n, 3))
    x[:, 0] = (np.arange(n) + 0.5) * dx
    box = ((0.0, n * dx), (-1.0, 1.0), (-0.5, 0.5))
    return x, box


HEADER_1D = """
units lj
dimension 2
boundary p f p
atom_style magi
atom_modify map array
"""

HEADER_3D = """
units lj
dimension 3
boundary {b}
atom_style magi
atom_modify map array
"""
