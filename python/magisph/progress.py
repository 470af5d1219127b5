"""Progress of a LAMMPS run, read from its screen output (``magisph run``).

:class:`ScreenFollower` reads the screen output line by line and knows,
for each ``run`` of the script, what it runs to and how far it is:

* in simulated time, where fix magi/leapfrog has a target time (its tstop,
  or magi/run): it prints ``fix magi/leapfrog: simulated time T0 -> TEND``
  at the setup of the run, and the thermo column named ``Time`` (LAMMPS's
  ``time`` keyword) is the current time;
* else in steps: the echoed ``run N`` (``run N upto``: to step N) from the
  ``Current step`` of the "Setting up Verlet run" block, and the thermo
  column named ``Step``;

* else no target (a minimize, a thermo without those columns): the run
  is still counted.

A run with setup ("Setting up Verlet run") forgets the last time target; a
run without setup (``run N pre no``, the further runs of magi/run) keeps
it, and starts from the last step seen; its header is recognised as the
previous header again (LAMMPS prints no memory line before it).

The thermo header is the line after "Per MPI rank memory allocation", so
columns renamed with thermo_modify colname are found by their new names.

:func:`display` gives a tqdm bar on a terminal, plain lines (every 10 % or
every 30 s, no carriage returns) otherwise, or nothing (quiet). LAMMPS's
warnings are passed on (not when quiet); the rest of its output is in the
log.
"""

from __future__ import annotations

import re
import shutil
import time
from dataclasses import dataclass

_RUN = re.compile(r"\s*run\s+(\S+)(.*)$")
_TARGET = re.compile(r"fix magi/leapfrog: simulated time (\S+) -> (\S+)\s*$")
_REACHED = re.compile(r"fix magi/leapfrog: reached (?:tstop|simulated time) (\S+)")
_LOOP = re.compile(r"Loop time of \S+ on \d+ procs for (\d+) steps with (\d+) atoms")


def _number(word: str):
    try:
        return float(word)
    except ValueError:
        return None


@dataclass
class Segment:
    """One run of the script: what it runs to ("time", "steps" or None),
    from where, and where it is now."""

    index: int
    kind: str | None = None
    start: float = 0.0
    end: float = 0.0
    value: float = 0.0

    @property
    def fraction(self) -> float | None:
        if self.kind is None or self.end <= self.start:
            return None
        return min(max((self.value - self.start) / (self.end - self.start), 0.0), 1.0)


class ScreenFollower:
    """Reads LAMMPS screen output (run with ``-echo screen`` or ``both``, so
    that the ``run`` commands are seen) and tells a display what happens."""

    def __init__(self, show):
        self.show = show              # a display: begin(seg), update(seg), end(seg)
        self.runs = 0
        self.steps = 0                # steps of all runs so far
        self.natoms = 0
        self.time = None              # the last simulated time seen
        self.segment: Segment | None = None
        self._run_cmd = None          # (N, upto) of the last echoed run command
        self._step0 = 0
        self._time_target = None
        self._header_next = False
        self._cols: list[str] | None = None
        self._last_header: list[str] | None = None
        self._last_step = None

    def feed(self, line: str) -> None:
        words = line.split()
        if line.startswith("WARNING"):
            self.show.message(line)
            return
        if self._header_next:
            self._header_next = False
            self._begin(words)
            return
        if (self._cols is not None and self.segment is not None and len(words) == len(self._cols)
                and _number(words[0]) is not None):
            self._row(words)
            return
        if self._cols is None and words and words == self._last_header:
            # a run without setup (run ... pre no, magi/run's further runs):
            # no memory line before its header, no new targets
            self._begin(words)
            return
        m = _RUN.match(line)
        if m and _number(m.group(1)) is not None:
            self._run_cmd = (int(float(m.group(1))), "upto" in m.group(2).split())
            return
        if line.startswith("Setting up Verlet run"):
            self._time_target = None
            return
        m = re.match(r"\s*Current step\s*:\s*(\d+)", line)
        if m:
            self._step0 = int(m.group(1))
            return
        m = _TARGET.match(line)
        if m and _number(m.group(1)) is not None and _number(m.group(2)) is not None:
            self._time_target = (float(m.group(1)), float(m.group(2)))
            return
        if line.startswith("Per MPI rank memory allocation"):
            self._header_next = True
            return
        m = _REACHED.match(line)
        if m and self.segment is not None and _number(m.group(1)) is not None:
            # the run stopped at tstop between thermo rows
            self.time = float(m.group(1))
            if self.segment.kind == "time":
                self.segment.value = self.time
                self.show.update(self.segment)
            return
        m = _LOOP.match(line)
        if m:
            self.steps += int(m.group(1))
            self.natoms = int(m.group(2))
            self._cols = None
            if self.segment is not None:
                self.show.end(self.segment)
            self.segment = None
            self._run_cmd = None
            if self._last_step is not None:
                self._step0 = self._last_step    # where a run without setup starts

    def _begin(self, cols: list[str]) -> None:
        self._cols = self._last_header = cols
        self.runs += 1
        seg = Segment(self.runs)
        self._time_col = cols.index("Time") if "Time" in cols else None
        self._step_col = cols.index("Step") if "Step" in cols else None
        if self._time_target is not None and self._time_col is not None:
            seg.kind, (seg.start, seg.end) = "time", self._time_target
        elif self._run_cmd is not None and self._step_col is not None:
            n, upto = self._run_cmd
            seg.kind, seg.start, seg.end = "steps", self._step0, (n if upto else self._step0 + n)
        seg.value = seg.start
        self.segment = seg
        self.show.begin(seg)

    def _row(self, words: list[str]) -> None:
        seg = self.segment
        if self._step_col is not None and _number(words[self._step_col]) is not None:
            self._last_step = int(float(words[self._step_col]))
        if self._time_col is not None:
            t = _number(words[self._time_col])
            if t is None:
                return
            self.time = t
        col = {"time": self._time_col, "steps": self._step_col}.get(seg.kind)
        if col is not None:
            v = _number(words[col])
            if v is None:
                return
            seg.value = v
        self.show.update(seg)


def _what(seg: Segment) -> str:
    if seg.kind == "time":
        return f"t {seg.start:g} -> {seg.end:g}"
    if seg.kind == "steps":
        return f"step {seg.start:g} -> {seg.end:g}"
    return "no target (no Time or Step column, or no run N seen)"


def _clock(s: float) -> str:
    s = int(round(s))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60:02d}:{s % 60:02d}"


class Quiet:
    def begin(self, seg):
        pass

    def update(self, seg):
        pass

    def end(self, seg):
        pass

    def message(self, line: str):
        """A line of LAMMPS's output the user should see (a warning)."""

    def close(self):
        pass


class Lines(Quiet):
    """Plain lines for a log file or pipe: one when a run begins, one at
    every 10 % of it or every `every` seconds, whichever comes first, one
    when it ends; no carriage returns."""

    def __init__(self, stream, label: str, every: float = 30.0):
        self.stream, self.label, self.every = stream, label, every

    def _say(self, text: str) -> None:
        self.stream.write(f"{self.label}: {text}\n")
        self.stream.flush()

    def message(self, line: str):
        self.stream.write(line)
        self.stream.flush()

    def begin(self, seg):
        self._t0 = self._last = time.monotonic()
        self._decile = 0
        if seg.fraction is not None:
            self._say(f"run {seg.index}: {_what(seg)}")

    def update(self, seg):
        frac = seg.fraction
        if frac is None:
            return
        now = time.monotonic()
        decile = int(frac * 10 + 1e-9)
        if decile > self._decile or now - self._last >= self.every:
            self._decile, self._last = max(decile, self._decile), now
            elapsed = now - self._t0
            eta = f"{_clock(elapsed * (1 - frac) / frac)}" if frac > 0 else "?"
            unit = "t" if seg.kind == "time" else "step"
            self._say(f"run {seg.index}: {unit} {seg.value:g} / {seg.end:g} ({100 * frac:.0f} %), "
                      f"elapsed {_clock(elapsed)}, ETA {eta}")

    def end(self, seg):
        if seg.fraction is not None:
            self._say(f"run {seg.index}: ended at {'t' if seg.kind == 'time' else 'step'} {seg.value:g} "
                      f"after {_clock(time.monotonic() - self._t0)}")


class Bar(Quiet):
    """A tqdm bar per run on a terminal, in simulated time or steps, with
    the rate and ETA."""

    def __init__(self, stream, label: str):
        self.stream, self.label, self.bar = stream, label, None

    def begin(self, seg):
        from tqdm import tqdm

        if seg.fraction is None:
            return
        unit = "t" if seg.kind == "time" else "step"
        # the size, with a fallback where a terminal reports 0 x 0 (tqdm
        # would hide a bar beyond 0 rows)
        size = shutil.get_terminal_size((100, 24))
        self.bar = tqdm(total=seg.end, initial=seg.start, file=self.stream, desc=f"{self.label} run {seg.index}",
                        unit=unit, ncols=size.columns, nrows=size.lines, leave=True,
                        bar_format="{desc}: {percentage:3.0f}%|{bar}| " + unit
                        + (" {n:.4g}/{total:.4g}" if seg.kind == "time" else " {n:.0f}/{total:.0f}")
                        + " [{elapsed}<{remaining}{postfix}]")
        self._t0 = self._shown = time.monotonic()
        self.bar.set_postfix_str("? " + unit + "/s", refresh=False)

    def update(self, seg, force: bool = False):
        if self.bar is None:
            return
        self.bar.n = min(seg.value, seg.end)
        now = time.monotonic()
        if not force and now - self._shown < 0.1:     # a terminal needs no more
            return
        self._shown = now
        elapsed = now - self._t0
        if elapsed > 0:
            unit = "t" if seg.kind == "time" else "step"
            self.bar.set_postfix_str(f"{(seg.value - seg.start) / elapsed:.3g} {unit}/s", refresh=False)
        self.bar.refresh()

    def end(self, seg):
        if self.bar is not None:
            self.update(seg, force=True)
            self.bar.close()
            self.bar = None

    def message(self, line: str):
        if self.bar is not None:
            self.bar.write(line.rstrip("\n"), file=self.stream)      # above the bar
        else:
            self.stream.write(line)
            self.stream.flush()

    def close(self):
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def display(stream, label: str, quiet: bool = False, every: float = 30.0):
    """The display for a run: nothing (quiet), a bar (stream is a terminal)
    or plain lines."""
    if quiet:
        return Quiet()
    isatty = getattr(stream, "isatty", None)
    if isatty is not None and isatty():
        return Bar(stream, label)
    return Lines(stream, label, every)
