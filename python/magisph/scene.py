"""Building small scenes for atom_style magi: the input header every scene
starts with, and particle sets written as data files.

    lmp.commands_string(header(dimension=2, boundary="s f p"))
    load(lmp, header(boundary="p p p"), x=x, mass=1.0, rho=1.0, h=1.2, box=((0, n), (0, n), (0, n)))

Used by magisph.stability and the tests (tests/scenes.py).
"""

from __future__ import annotations

import os
import tempfile

import numpy as np


def header(dimension: int = 3, boundary: str = "p p p", units: str = "lj", processors: str | None = None,
           atom_modify: str = "map array") -> str:
    """The commands before the box: units, dimension, boundary, processors
    (if given), atom_style magi and atom_modify (atom IDs mapped to local
    indices: the pair and the fixes look atoms up by ID)."""
    lines = [f"units {units}", f"dimension {dimension}", f"boundary {boundary}"]
    if processors:
        lines.append(f"processors {processors}")
    lines += ["atom_style magi", f"atom_modify {atom_modify}"]
    return "\n" + "\n".join(lines) + "\n"


def write_data(path, x, *, types=None, mass, rho, e=0.0, h, v=None, box, s=None, epsp=0.0):
    """Data file for atom_style magi. x: (n, 3); scalars or per-atom arrays.
    Every number is written so that it reads back as the same double.
    The layout of docs/atom_style_magi.md: Atoms lines
    ``atom-ID atom-type mass rho e h epsp x y z``, Velocities lines
    ``atom-ID vx vy vz sxx syy szz sxy sxz syz`` (written when v or s is given)."""
    x = np.asarray(x, dtype=float)
    n = len(x)
    b = lambda a: np.broadcast_to(np.asarray(a, dtype=float), (n,))  # noqa: E731
    types = np.ones(n, dtype=int) if types is None else np.asarray(types, dtype=int)
    mass, rho, e, h, epsp = b(mass), b(rho), b(e), b(h), b(epsp)
    lines = ["magi scene", "", f"{n} atoms", f"{types.max()} atom types", "",
             f"{float(box[0][0])!r} {float(box[0][1])!r} xlo xhi", f"{float(box[1][0])!r} {float(box[1][1])!r} ylo yhi",
             f"{float(box[2][0])!r} {float(box[2][1])!r} zlo zhi", "", "Atoms # magi", ""]
    r = lambda values: " ".join(repr(float(c)) for c in values)  # noqa: E731
    for i in range(n):
        lines.append(f"{i + 1} {types[i]} {r([mass[i], rho[i], e[i], h[i], epsp[i], *x[i]])}")
    if v is not None or s is not None:
        v = np.zeros((n, 3)) if v is None else np.broadcast_to(np.asarray(v, dtype=float), (n, 3))
        s = np.zeros((n, 6)) if s is None else np.broadcast_to(np.asarray(s, dtype=float), (n, 6))
        lines += ["", "Velocities", ""]
        lines += [f"{i + 1} {r([*v[i], *s[i]])}" for i in range(n)]
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")


def load(lmp, header_text: str, **data) -> None:
    """Run the header commands, then read_data the particle set (the
    arguments of write_data)."""
    lmp.commands_string(header_text)
    fd, path = tempfile.mkstemp(suffix=".data")
    os.close(fd)
    try:
        write_data(path, **data)
        lmp.command(f"read_data {path}")
    finally:
        os.unlink(path)
