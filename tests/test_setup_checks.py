"""Scenes that cannot give correct physics stop before they run, with an
error naming the input (src/setup_checks.cpp), or run with a warning:
pair_style magi inside pair_style hybrid, a moving fix without fix
magi/leapfrog, a smoothing length far below the spacing or too small for
the kernel, an artificial stress whose spacing is beyond the support, a
smoothing length or a state whose numbers overflow."""

from __future__ import annotations

import re

import pytest

import scenes
from conftest import lammps_error
from magisph import env

# a 4 x 4 x 4 gas lattice of spacing 1 (tests/scenes.py), h set by the rows
LATTICE = scenes.gas_lattice(h="{h}")


def scene(h=1.2, pair="pair_style magi\npair_coeff 1 1 eos ideal/gas 1.4", fix="fix step all magi/leapfrog",
          run=1):
    return LATTICE.format(h=h) + pair + "\n" + fix + f"\nrun {run}\n"


REFUSED = [
    ("hybrid", LATTICE.format(h=1.2).replace("create_box 1 box", "create_box 2 box") +
     "set type 1 type/fraction 2 0.5 4321\npair_style hybrid magi lj/cut 1.0\npair_coeff 1 1 magi eos ideal/gas 1.4\n"
     "pair_coeff 2 2 lj/cut 1.0 1.0\npair_coeff 1 2 lj/cut 1.0 1.0\nrun 0",
     r"pair_style magi cannot be a sub-style of pair_style hybrid"),
    ("fix nve", scene(fix="fix move all nve"), r"fix move \(nve\) moves atoms but leaves density, energy and stress"),
    ("h far below the spacing", scene(h=0.1), r"none of the 64 atoms of type 1 has a neighbor within 2h"),
    ("artificial stress spacing", scene(h=0.45, pair="pair_style magi artificial/stress 0.3 4\n"
                                       "pair_coeff 1 1 eos linear rho0 1.0 c0 1.0 strength elastic shear 1.0"),
     r"artificial/stress: atom 1 \(type 1\) has spacing 1 >= 2h = 0.9: W = 0 there"),
    ("h overflow", scene(h=1e300), r"atom 1 has h = 1e\+300: its kernel support \(2h\)\^2 overflows"),
    ("energy overflow", scene().replace("e 1.0 h", "e 1e300 h"), r"atom 1 \(type 1\) has sound speed"),
    ("eos overflow", scene(pair="pair_style magi\npair_coeff 1 1 eos linear rho0 1 c0 1e150").replace("rho 1.0 e", "rho 1e300 e"),
     r"atom 1 \(type 1\) has pressure -?(inf|nan)"),
]


@pytest.mark.parametrize("commands,message", [r[1:] for r in REFUSED], ids=[r[0] for r in REFUSED])
def test_refused_before_the_run(commands, message):
    err = lammps_error(commands)
    assert re.search(message, err), err


def warnings_of(commands, tmp_path):
    """The WARNING lines of the log these commands write."""
    log = tmp_path / "log.lammps"
    lmp = env.lammps_instance(quiet=False, cmdargs=["-screen", "none", "-log", str(log), "-nocite"])
    try:
        lmp.commands_string(commands)
    finally:
        lmp.close()
    return [ln for ln in log.read_text().splitlines() if ln.startswith("WARNING")]


def test_too_few_neighbors_is_warned(tmp_path):
    # h = 0.55 of the spacing: each atom sees its 6 face neighbors only
    # (2h = 1.1), below the 13 a 3-d kernel needs
    warn = warnings_of(scene(h=0.55), tmp_path)
    assert any(re.search(r"atoms of type 1 have 6 neighbors within 2h on average; the 3-d kernel needs 13", w)
               for w in warn), warn


def test_a_good_scene_gives_no_warning(tmp_path):
    assert warnings_of(scene(h=1.2), tmp_path) == []


def test_run_0_may_evaluate_isolated_atoms(tmp_path):
    # one atom per state, as an EOS table is made: no neighbors by design
    assert warnings_of(scene(h=0.1, run=0), tmp_path) == []
