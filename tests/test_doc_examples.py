"""The examples of the doc pages and the example scripts, so that they
cannot rot (issue 14, items 5 and 7).

Convention (README, Styles): a code block of a page in docs/ fenced as
```` ```lammps ```` is a complete input script; a plain ```` ``` ```` block
is syntax or a fragment. Each complete script runs here as written, in a
fresh directory with the plugin auto-loaded (LAMMPS_PLUGIN_PATH), and must
finish its run with no error, no warning and no dangerous neighbor-list
build (a skin shorter than twice a step's motion: with checks every step
no pair is missed, but the lists are rebuilt every step; with checks less
often pairs would be missed). Its
thermo columns and dump columns are read back with magisph.io: Step and
Time first, every compute, fix and variable column named (no c_, f_ or v_
left), every dump frame with its time.

Every code block of an Examples section has a `units` line: in lj units a
lattice scale is a number density and the numbers mean nothing without
the unit system they are in.

The input scripts of examples/ name their columns the same way:
`thermo_modify colname` for every c_, f_ and v_ thermo column,
`dump_modify colname` for those of every custom dump, `dump_modify time
yes` for every dump, and `thermo_modify norm no` (totals, not per atom);
read from the script text (they run, at small size, in
tests/test_restart_examples.py, test_noh.py, test_taylor.py, ...).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from conftest import run_lmp
from magisph import io

ROOT = Path(__file__).resolve().parent.parent
DOCS = sorted((ROOT / "docs").glob("*.md"))
SCRIPTS = sorted(p for p in (ROOT / "examples").glob("*/in.*"))
REFERENCE = re.compile(r"^[cfv]_")


def blocks(page: Path):
    """(info string, text, section) of each fenced code block of a page."""
    out, info, lines, section = [], None, [], ""
    for line in page.read_text().splitlines():
        if info is None and line.startswith("## "):
            section = line[3:].strip()
        if line.startswith("```"):
            if info is None:
                info, lines = line[3:].strip(), []
            else:
                out.append((info, "\n".join(lines) + "\n", section))
                info = None
            continue
        if info is not None:
            lines.append(line)
    return out


COMPLETE = [(p.name, k, text) for p in DOCS for k, (info, text, _) in enumerate(blocks(p)) if info == "lammps"]


def test_doc_pages_have_complete_examples():
    pages = {name for name, _, _ in COMPLETE}
    assert {"atom_style_magi.md", "pair_magi.md", "compute_magi_global.md"} <= pages, pages
    # the 1-D example: dimension 1 is not a LAMMPS dimension (pair_magi.md)
    assert any("pair_style magi dimension 1" in text and "dimension 2" in text for _, _, text in COMPLETE)


@pytest.mark.parametrize("text", [c[2] for c in COMPLETE], ids=[f"{c[0]}#{c[1]}" for c in COMPLETE])
def test_doc_example_runs_and_names_its_output(text, tmp_path):
    proc = run_lmp(text, tmp_path)
    out = proc.stdout
    assert "ERROR" not in out and "Loop time" in out, out[-3000:]
    assert "WARNING" not in out, [line for line in out.splitlines() if "WARNING" in line]
    assert re.search(r"Dangerous builds = 0\b", out), out[-1500:]
    runs = io.read_log(tmp_path / "log.lammps")
    assert runs, out[-2000:]
    for run in runs:
        names = list(run)
        assert names[:2] == ["Step", "Time"], names
        assert not [n for n in names if REFERENCE.match(n)], names
    for dump in [p for p in tmp_path.iterdir() if ".dump" in p.name]:
        frames = io.read_dump_frames(dump)
        assert frames and all(f.time is not None for f in frames), dump.name
        assert not [n for n in frames[-1].names if REFERENCE.match(n)], frames[-1].names


def test_every_doc_example_has_units():
    missing = [f"{p.name}#{k}" for p in DOCS for k, (_, text, section) in enumerate(blocks(p))
               if section == "Examples" and not re.search(r"^units \w+", text, re.M)]
    assert not missing, missing


def commands(script: Path):
    """The script's commands, continuation lines (&) joined, comments cut."""
    text = re.sub(r"&\s*\n", " ", script.read_text())
    out = []
    for line in text.splitlines():
        words = line.split("#")[0].split()
        if words:
            out.append(words)
    return out


def colnames(words) -> set[str]:
    return {words[k + 1] for k, w in enumerate(words[:-1]) if w == "colname"}


@pytest.mark.parametrize("script", SCRIPTS, ids=[f"{p.parent.name}/{p.name}" for p in SCRIPTS])
def test_example_script_names_its_columns(script):
    cmds = commands(script)
    thermo = [c for c in cmds if c[:2] == ["thermo_style", "custom"]]
    assert thermo, "every example prints thermo output"
    for k, c in enumerate(cmds):
        if c[:2] == ["thermo_style", "custom"]:
            assert c[2:4] == ["step", "time"], c
            # the thermo_modify lines up to the next thermo_style (which resets them)
            nxt = next((j for j in range(k + 1, len(cmds)) if cmds[j][0] == "thermo_style"), len(cmds))
            mods = [w for m in cmds[k + 1:nxt] if m[0] == "thermo_modify" for w in m]
            assert "norm" in mods and mods[mods.index("norm") + 1] == "no", script.name
            unnamed = {w for w in c[2:] if REFERENCE.match(w)} - colnames(mods)
            assert not unnamed, f"thermo columns without colname: {sorted(unnamed)}"
        if c[0] == "dump" and c[3] == "custom":
            mods = [w for m in cmds if m[:2] == ["dump_modify", c[1]] for w in m]
            assert "time" in mods and mods[mods.index("time") + 1] == "yes", f"dump {c[1]} without time yes"
            unnamed = {w for w in c[6:] if REFERENCE.match(w)} - colnames(mods)
            assert not unnamed, f"dump {c[1]} columns without colname: {sorted(unnamed)}"
