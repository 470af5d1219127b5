"""The dependency rules of src/ (docs/theory.md, the design layout): the
plain physics units include no LAMMPS header, the includes between the
plugin's own files form no circle (styles -> units -> physics; the
integrator reads the pair, never the reverse), and pair_style magi does
not know fix magi/leapfrog or the activity unit (it sees MagiSelection)."""

from __future__ import annotations

import re
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src"
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def own_files() -> dict[str, Path]:
    """Every header and source of the plugin by its path relative to src/."""
    return {str(p.relative_to(SRC)): p for p in SRC.rglob("*") if p.suffix in (".h", ".cpp")}


def resolve(name: str, including: str, files: dict[str, Path]) -> str | None:
    """The plugin file an #include names (relative to src/ or to the
    including file's folder), or None for a LAMMPS or system header."""
    for cand in (name, str(Path(including).parent / name)):
        cand = str(Path(cand))
        if cand in files:
            return cand
    return None


def graph() -> dict[str, set[str]]:
    """File -> the plugin files it includes; a .cpp and its .h are one node."""
    files = own_files()
    node = lambda f: str(Path(f).with_suffix(""))
    g: dict[str, set[str]] = {}
    for rel, path in files.items():
        deps = {resolve(n, rel, files) for n in INCLUDE.findall(path.read_text())}
        g.setdefault(node(rel), set()).update(node(d) for d in deps if d and node(d) != node(rel))
    return g


def test_physics_units_include_no_lammps_header():
    files = own_files()
    for rel, path in files.items():
        if not rel.startswith("physics/"):
            continue
        for name in INCLUDE.findall(path.read_text()):
            assert resolve(name, rel, files) is not None and resolve(name, rel, files).startswith("physics/"), \
                f"{rel} includes {name}"


def test_no_include_circle_between_plugin_files():
    g = graph()
    state: dict[str, int] = {}

    def visit(n, path):
        state[n] = 1
        for m in sorted(g.get(n, ())):
            assert state.get(m) != 1, "include circle: " + " -> ".join(path + [m])
            if m not in state:
                visit(m, path + [m])
        state[n] = 2

    for n in sorted(g):
        if n not in state:
            visit(n, [n])


def test_pair_does_not_know_the_integrator():
    g = graph()
    seen, todo = set(), ["pair_magi"]
    while todo:
        n = todo.pop()
        for m in g.get(n, ()):
            if m not in seen:
                seen.add(m)
                todo.append(m)
    assert "fix_magi_leapfrog" not in seen and "activity/activity" not in seen, sorted(seen)
