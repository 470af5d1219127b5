"""A small particle set with every atom_style magi field filled with values
that are distinct per atom and a pure function of the atom ID, so that any
lost, swapped or stale value shows up. Used by tests and by mpi_fields.py."""

from __future__ import annotations

import numpy as np

from magisph import extract_atom

SETUP = """
units lj
dimension 3
boundary p p p
processors * 1 1
atom_style magi
atom_modify map array
"""


def data_file(n: int) -> str:
    """A simple cubic lattice of n^3 atoms, spacing 1, in an n^3 periodic box;
    IDs in x-fastest order and type 2 in the lower half (z < n/2), so that the
    set does not depend on how many ranks create it."""
    lines = ["magi lattice", "", f"{n ** 3} atoms", "2 atom types", "",
             f"0 {n} xlo xhi", f"0 {n} ylo yhi", f"0 {n} zlo zhi", "", "Atoms # magi", ""]
    tag = 0
    for k in range(n):
        for j in range(n):
            for i in range(n):
                tag += 1
                typ = 2 if k < n / 2 else 1
                lines.append(f"{tag} {typ} 1 1 0 1 0 0 0 0 0 0 0 {i} {j} {k}")
    return "\n".join(lines) + "\n"


SCALARS = ("rho", "e", "h", "p", "cs", "epsp", "divv")
ARRAYS = {"s": 6, "vhalf": 3}


def expected(tags: np.ndarray) -> dict[str, np.ndarray]:
    """Field values as a function of atom ID (exactly representable inputs,
    but irrational-looking outputs: every bit matters)."""
    t = tags.astype(np.float64)
    out = {
        "mass": 1.0 + 0.25 * np.sqrt(t),
        "rho": 1.0 + np.sqrt(t) / 7.0,
        "e": np.cbrt(t) / 3.0 - 0.5,
        "h": 1.2 + 0.01 * np.log(t),
        "p": np.sqrt(t + 0.5),
        "cs": 2.0 + 1.0 / t,
        "epsp": 0.001 * np.sqrt(2.0 * t),
        "divv": -np.sqrt(3.0 * t) / 17.0,
        "active": (tags % 3 != 0).astype(np.int32),
    }
    out["s"] = np.stack([np.sqrt(t + k) * (-1.0) ** k / 11.0 for k in range(6)], axis=1)
    out["vhalf"] = np.stack([np.sqrt(t + 10 + k) / 13.0 for k in range(3)], axis=1)
    return out


def data_path(n: int) -> str:
    """The lattice data file, written atomically under a name that every MPI
    rank computes alike (read_data reads it on rank 0)."""
    import os
    import tempfile

    path = os.path.join(tempfile.gettempdir(), f"magi-lattice-{n}.data")
    text = data_file(n)
    if not os.path.exists(path) or open(path).read() != text:
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), suffix=".part")
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        os.replace(tmp, path)
    return path


def build(lmp, n: int = 6) -> None:
    """Create the lattice and fill every field from expected()."""
    lmp.commands_string(SETUP)
    lmp.command(f"read_data {data_path(n)}")
    lmp.command(f"region half block 0 {n} 0 {n} 0 {n / 2 - 0.5}")  # = type 2
    fill(lmp)


def fill(lmp) -> None:
    tags = lmp.numpy.extract_atom("id")[: lmp.extract_global("nlocal")]
    want = expected(tags)
    lmp.numpy.extract_atom("rmass")[: len(tags)] = want["mass"]
    for name in SCALARS + tuple(ARRAYS) + ("active",):
        extract_atom(lmp, name)[:] = want[name]


def snapshot(lmp, ghosts: bool = False) -> dict[str, np.ndarray]:
    """All fields of owned (and optionally ghost) atoms, keyed by name."""
    n = lmp.extract_global("nlocal") + (lmp.extract_global("nghost") if ghosts else 0)
    snap = {
        "id": np.array(lmp.numpy.extract_atom("id", nelem=n)[:n]),
        "type": np.array(lmp.numpy.extract_atom("type", nelem=n)[:n]),
        "mass": np.array(lmp.numpy.extract_atom("rmass", nelem=n)[:n]),
        "x": np.array(lmp.numpy.extract_atom("x", nelem=n)[:n]),
        "v": np.array(lmp.numpy.extract_atom("v", nelem=n)[:n]),
    }
    for name in ("rho", "drho", "e", "de", "h", "s", "vhalf", "vgrad", "p", "cs", "epsp", "divv", "active"):
        snap[name] = np.array(extract_atom(lmp, name, ghosts=ghosts))
    return snap


def sort_by_id(snap: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    order = np.argsort(snap["id"], kind="stable")
    return {k: v[order] for k, v in snap.items()}
