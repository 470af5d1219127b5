"""Reading what LAMMPS writes: the one place that parses its output files.

* Text dumps of ``dump custom`` (and ``write_dump ... custom``), with or
  without ``dump_modify time yes`` / ``units yes`` / ``sort id``, any
  number of frames: :func:`read_dump` (one frame), :func:`read_dump_frames`,
  :func:`iter_dump`; each :class:`Frame` holds the timestep (and time), the
  box and every column as a float64 array keyed by its name in the
  ``ITEM: ATOMS`` line (the ``dump_modify colname`` name where the
  examples set one: rho, e, p, epsp). MDAnalysis's LAMMPS dump reader
  does not read ``time yes`` dumps, guesses masses and stores float32:
  the reason for this one. :func:`dump_array` gives the frame as one 2-D array
  (rows sorted by atom ID), :func:`particles` the positions, velocities,
  IDs, types and chosen columns that the analyses use.
* LAMMPS logs: the thermo blocks (``thermo_style`` one-line output),
  :func:`read_log` one dict of columns per run, :func:`read_thermo` the
  runs with the first run's columns concatenated; :func:`cpu_seconds`, the
  core-seconds of the runs (loop time x % CPU x ranks).
* Whitespace tables with ``#`` comments (``fix ave/time`` files):
  :func:`read_table`.

``lammps.formats.LogFile`` reads thermo blocks as well, but it skips every
row with a letter in it, so a row holding ``nan`` or ``inf`` (a run going
bad) would vanish, and it needs the LAMMPS Python module; the parser here
keeps such rows and needs only numpy.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

import numpy as np


# ------------------------------------------------------------------ dumps

@dataclass
class Frame:
    """One frame of a custom dump.

    table: the per-atom rows (n x columns, float64), in file order or
    sorted by ID; columns: each column of table by name (views).
    box: (3, 2) lower and upper bounds along x, y, z as written (for a
    triclinic box the bounding box, with tilt = xy, xz, yz); boundary: the
    box's boundary flags, e.g. ("pp", "pp", "ss")."""

    step: int
    natoms: int
    box: np.ndarray
    boundary: tuple[str, ...]
    names: list[str]
    table: np.ndarray
    time: float | None = None
    units: str | None = None
    tilt: np.ndarray | None = None
    columns: dict[str, np.ndarray] = field(init=False, repr=False)

    def __post_init__(self):
        self.columns = {name: self.table[:, k] for k, name in enumerate(self.names)}

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    def __contains__(self, name: str) -> bool:
        return name in self.columns

    def sorted_by_id(self) -> "Frame":
        """The frame with its rows in ascending atom ID (stable)."""
        if "id" not in self.columns:
            return self
        order = np.argsort(self.columns["id"], kind="stable")
        return Frame(self.step, self.natoms, self.box, self.boundary, self.names, self.table[order],
                     self.time, self.units, self.tilt)


def _parse_rows(rows: list[str], ncols: int) -> np.ndarray:
    if not rows:
        return np.zeros((0, ncols))
    table = np.loadtxt(rows, dtype=np.float64, ndmin=2)
    if table.shape[1] != ncols:
        raise ValueError(f"dump rows have {table.shape[1]} values, the ATOMS line names {ncols} columns")
    return table


def iter_dump(path, sort: bool = True) -> Iterator[Frame]:
    """The frames of a text dump of dump custom, in file order (read one
    frame at a time); rows sorted by atom ID if sort (and the dump has an
    id column)."""
    step = natoms = None
    time = units = tilt = None
    box, boundary = None, ()
    with open(path) as fh:
        lineno = 0

        def value() -> str:
            nonlocal lineno
            lineno += 1
            return next(fh)

        for line in fh:
            lineno += 1
            if not line.strip():
                continue
            if not line.startswith("ITEM:"):
                raise ValueError(f"{path}:{lineno}: expected an ITEM: line, got {line[:60]!r}")
            item = line[5:].strip()
            if item == "UNITS":
                units = value().strip()
            elif item == "TIME":
                time = float(value())
            elif item == "TIMESTEP":
                step = int(value())
            elif item == "NUMBER OF ATOMS":
                natoms = int(value())
            elif item.startswith("BOX BOUNDS"):
                words = item.split()[2:]
                if "abc" in words:
                    raise ValueError(f"{path}: general triclinic boxes (BOX BOUNDS abc origin) are not supported")
                rows = np.array([[float(w) for w in value().split()] for _ in range(3)])
                triclinic = words[:3] == ["xy", "xz", "yz"]
                box = rows[:, :2].copy()
                tilt = rows[:, 2].copy() if triclinic else None
                boundary = tuple(words[3:] if triclinic else words)
            elif item.startswith("ATOMS"):
                if step is None or natoms is None or box is None:
                    raise ValueError(f"{path}:{lineno}: ATOMS before the frame's TIMESTEP, NUMBER OF ATOMS, "
                                     "BOX BOUNDS")
                names = item.split()[1:]
                rows = list(itertools.islice(fh, natoms))
                lineno += len(rows)
                if len(rows) != natoms:
                    raise ValueError(f"{path}: frame at step {step} has {len(rows)} of its {natoms} atoms")
                frame = Frame(step, natoms, box, boundary, names, _parse_rows(rows, len(names)), time, units, tilt)
                yield frame.sorted_by_id() if sort else frame
                step = natoms = time = None
                box, tilt = None, None
            else:
                raise ValueError(f"{path}:{lineno}: unknown dump item {item!r}")


def read_dump_frames(path, sort: bool = True) -> list[Frame]:
    """Every frame of a text dump (see iter_dump)."""
    return list(iter_dump(path, sort))


def read_dump(path, frame: int = -1, sort: bool = True) -> Frame:
    """One frame of a text dump (default the last)."""
    frames = read_dump_frames(path, sort)
    if not frames:
        raise ValueError(f"{path}: no frames")
    return frames[frame]


def dump_array(path, frame: int = -1, sort: bool = True) -> np.ndarray:
    """The rows of one frame of a dump as a 2-D float64 array (columns in
    the dump's order), sorted by atom ID: what np.loadtxt(path, skiprows=9)
    gives for a one-frame dump written with dump_modify sort id, for any dump."""
    return read_dump(path, frame, sort).table


def particles(frame: Frame, columns=(), names=None) -> dict:
    """The per-atom data the analyses use: x (n x 3) from x y z, v (n x 3)
    from vx vy vz (zeros if the dump has none), id and type as ints, step,
    time, and each further dump column of `columns` under its name in
    `names` (default the column names)."""
    names = tuple(columns) if names is None else tuple(names)
    out = {"x": np.column_stack([frame[c] for c in ("x", "y", "z")]),
           "v": (np.column_stack([frame[c] for c in ("vx", "vy", "vz")]) if "vx" in frame
                 else np.zeros((frame.natoms, 3))),
           "id": frame["id"].astype(int), "type": frame["type"].astype(int),
           "step": frame.step, "time": frame.time}
    for col, name in zip(columns, names):
        out[name] = np.array(frame[col])
    return out


def read_particles(path, columns=(), names=None, frame: int = -1) -> dict:
    """particles() of one frame of a dump (default the last)."""
    return particles(read_dump(path, frame), columns, names)


# ------------------------------------------------------------------ logs

def read_log(path) -> list[dict[str, np.ndarray]]:
    """The thermo blocks of a LAMMPS log file (parse_log)."""
    return parse_log(Path(path).read_text())


def parse_log(text: str) -> list[dict[str, np.ndarray]]:
    """The thermo blocks of a LAMMPS log's text, one dict per run: the
    header line (first word Step) names the columns, each following line
    with that many numbers is a row, until "Loop time" or a line of that
    many words that are not all numbers. Other lines (warnings, messages of
    fixes) inside a block are skipped. A log cut off inside a run gives its
    rows so far."""
    blocks, cols, rows = [], None, []

    def close():
        if cols is not None:
            a = np.array(rows, dtype=np.float64).reshape(len(rows), len(cols))
            blocks.append({name: a[:, k] for k, name in enumerate(cols)})

    for line in text.splitlines():
        words = line.split()
        if words[:1] == ["Step"]:
            close()
            cols, rows = words, []
            continue
        if cols is None:
            continue
        if line.startswith("Loop time"):
            close()
            cols = None
            continue
        if len(words) == len(cols):
            try:
                rows.append([float(w) for w in words])
            except ValueError:
                close()
                cols = None
    close()
    return blocks


def read_thermo(path) -> dict[str, np.ndarray]:
    """The thermo columns of a log's runs concatenated: every run whose
    columns are those of the first run ({} if there are no rows)."""
    blocks = read_log(path)
    if not blocks:
        return {}
    names = list(blocks[0])
    same = [b for b in blocks if list(b) == names]
    if sum(len(b[names[0]]) for b in same) == 0:
        return {}
    return {name: np.concatenate([b[name] for b in same]) for name in names}


class CpuMeter:
    """Cost in core-seconds, robust to a loaded machine: LAMMPS's loop time
    times its "% CPU use" times the ranks, summed over the runs of a log
    fed line by line. A run with `post no` prints its loop time without the
    CPU use (magi/run's runs before its last): it takes the CPU use of the
    next run that prints one, or 100 % if none follows."""

    def __init__(self):
        self._sum, self._pending = 0.0, []

    @property
    def total(self) -> float:
        return self._sum + sum(self._pending)

    def feed(self, line: str) -> bool:
        """Take one output line; True if it was a loop-time or CPU-use line."""
        m = re.match(r"Loop time of (\S+) on (\d+) procs", line)
        if m:
            self._pending.append(float(m.group(1)) * int(m.group(2)))
            return True
        m = re.match(r"\s*([\d.]+)% CPU use with", line)
        if m and self._pending:
            self._sum += sum(self._pending) * float(m.group(1)) / 100.0
            self._pending = []
            return True
        return False


def cpu_seconds(log) -> float:
    """Core-seconds of the runs in a LAMMPS log (loop time x % CPU x ranks);
    nan if there is no log."""
    log = Path(log)
    if not log.exists():
        return float("nan")
    meter = CpuMeter()
    for line in log.read_text().splitlines():
        meter.feed(line)
    return meter.total


# ------------------------------------------------------------------ tables

def read_table(path) -> np.ndarray:
    """A whitespace table with '#' comment lines (fix ave/time output) as a
    2-D float64 array."""
    return np.loadtxt(path, comments="#", ndmin=2)


# ------------------------------------------------------------ comparing states

# every per-atom field of atom style magi that compute property/atom gives
# (docs/atom_style_magi.md), besides id, type, x, v and f of a dump
ATOM_FIELDS = (
    "mass rho drho e de h sxx syy szz sxy sxz syz vhx vhy vhz rhoh eh "
    "shxx shyy shzz shxy shxz shyz voffx voffy voffz rhooff eoff divvoff "
    "soffxx soffyy soffzz soffxy soffxz soffyz "
    "lxx lxy lxz lyx lyy lyz lzx lzy lzz p cs epsp divv active"
).split()
BASE_COLUMNS = ["id", "type", "x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz"]

# Two final states are compared column by column, each column to the scale
# of its quantity: the largest |value| in the reference over all components
# of that quantity (vx to the largest velocity component, sxy to the largest
# deviatoric stress component, an offset to the field it offsets). A
# component that is zero in exact arithmetic holds only round-off; its own
# largest value is no scale.
SCALE_GROUPS = {
    "x": ("x", "y", "z"),
    "v": ("vx", "vy", "vz", "vhx", "vhy", "vhz", "voffx", "voffy", "voffz"),
    "f": ("fx", "fy", "fz"),
    "rho": ("rho", "rhoh", "rhooff"),
    "e": ("e", "eh", "eoff"),
    "s": tuple(f"{p}{c}" for p in ("s", "sh", "soff") for c in ("xx", "yy", "zz", "xy", "xz", "yz")),
    "L": tuple(f"l{a}{b}" for a in "xyz" for b in "xyz"),
    "divv": ("divv", "divvoff"),
}
GROUP_OF = {c: g for g, cols in SCALE_GROUPS.items() for c in cols}


def relative_differences(ref: np.ndarray, got: np.ndarray, columns: list[str]) -> dict[str, float]:
    """The largest difference of each column of got from ref (rows in the
    same order) relative to the scale of its quantity (SCALE_GROUPS, within
    the columns given); a quantity zero throughout must match exactly."""
    idx = {name: k for k, name in enumerate(columns)}
    out = {}
    for name, k in idx.items():
        cols = [idx[c] for c in SCALE_GROUPS.get(GROUP_OF.get(name), (name,)) if c in idx]
        scale = np.abs(ref[:, cols]).max() if len(ref) else 0.0
        diff = np.abs(ref[:, k] - got[:, k]).max() if len(ref) else 0.0
        out[name] = diff / scale if scale > 0 else (0.0 if diff == 0 else np.inf)
    return out
