"""Dumps of compute magi/atom show the values of the dumped step and atom.

LAMMPS recomputes a per-atom compute for a dump only if no one invoked it
on this step (Compute::invoked_flag), and clears that flag only on thermo
steps and before step-based dumps. So (a) write_dump after atoms moved
between ranks (displace_atoms, balance) or were deleted, after the last
step, reuses the array of the old atom order; (b) a dump with dump_modify
every/time reuses the values of an earlier step. Stock computes (property/atom,
ke/atom) do so (docs/compute_magi_atom.md); compute magi/atom is told by its
helper fix when a step ends or atoms move and recomputes."""

from __future__ import annotations

import re

import numpy as np
import pytest

from conftest import lammps_error, run_lmp
from magisph import io

# an elastic-plastic solid, 8 x 4 x 4 atoms, periodic, with a velocity wave
# along x: rho, e, P, S and epsp change every step and differ per atom;
# {procs}: the processor grid, {columns}: compute magi/atom's keywords
SCENE = """units lj
dimension 3
boundary p p p
atom_style magi
atom_modify map array
processors {procs}
lattice sc 1.0
region box block 0 8 0 4 0 4 units box
create_box 1 box
create_atoms 1 box
variable vx atom 0.2*sin(2*PI*x/8)+0.05*cos(2*PI*y/4)
variable e0 atom 0.1+0.01*z
magi/set group all mass 1.0 rho 1.0 e v_e0 h 1.2
velocity all set v_vx 0 0 units box
pair_style magi
pair_coeff 1 1 eos linear rho0 1.0 c0 1.0 strength elastic/plastic shear 0.5 yield 0.01
fix step all magi/leapfrog cfl 0.3
compute m all magi/atom {columns}
"""
DERIVED = "p cs sigxx sigxy vonmises epsp"     # the compute's own quantities
FIELDS = "rho e sxx syz h active"               # stored fields of atom_style magi

FORMAT = "format float %.17g"


def compute_columns(frame) -> np.ndarray:
    """The c_m columns of a frame (one or several), rows by atom ID."""
    names = [n for n in frame.names if n.startswith("c_m")]
    return np.column_stack([frame[n] for n in names])


# (a) after a run on 2 ranks: the final state by a step dump (fresh), then
# an operation that moves or removes atoms, then write_dump
AFTER_RUN = [
    ("displace_atoms", "displace_atoms all move 4 0 0 units box"),
    ("balance", "balance 1.0 x 0.3"),
    ("delete_atoms", "region cut block 1 3 INF INF INF INF units box\ndelete_atoms region cut compress no"),
    ("displace_atoms then balance", "displace_atoms all move 2.5 0 0 units box\nbalance 1.0 x 0.7"),
]


@pytest.mark.parametrize("columns", [DERIVED, FIELDS, "vonmises"], ids=["derived", "fields", "one column"])
@pytest.mark.parametrize("op", [r[1] for r in AFTER_RUN], ids=[r[0] for r in AFTER_RUN])
def test_write_dump_after_atoms_moved_between_ranks(tmp_path, op, columns):
    script = SCENE.format(procs="2 1 1", columns=columns) + f"""
thermo 5
dump ref all custom 10 ref.dump id c_m[*]
dump_modify ref sort id {FORMAT}
run 10
undump ref
{op}
write_dump all custom after.dump id c_m[*] modify sort id {FORMAT}
"""
    if columns == "vonmises":
        script = script.replace("c_m[*]", "c_m")
    run_lmp(script, tmp_path, np_=2)
    ref = io.read_dump(tmp_path / "ref.dump")
    after = io.read_dump(tmp_path / "after.dump")
    assert ref.step == after.step == 10
    kept = np.isin(ref["id"], after["id"])
    assert np.array_equal(ref["id"][kept], after["id"])
    if "delete_atoms" in op:
        assert 0 < after.natoms < ref.natoms
    want, got = compute_columns(ref)[kept], compute_columns(after)
    assert np.ptp(want, axis=0).max() > 0.0     # the values differ between atoms
    wrong = np.flatnonzero((got != want).any(axis=1))
    assert wrong.size == 0, f"{wrong.size} of {len(got)} rows wrong, IDs {after['id'][wrong][:10]}"


@pytest.mark.parametrize("np_", [1, 2])
@pytest.mark.parametrize("columns", [DERIVED, FIELDS, "vonmises"], ids=["derived", "fields", "one column"])
def test_every_time_dump_shows_the_dumped_step(tmp_path, columns, np_):
    """The every/time dump is defined first, so on its steps it is written
    before the step dump (written every step, and so always current by
    LAMMPS's rules) that gives the reference; thermo only at the ends."""
    script = SCENE.format(procs="* * *", columns=columns) + f"""
thermo 1000
dump t all custom 1 time.dump id c_m[*]
dump_modify t sort id every/time 0.5 {FORMAT}
dump ref all custom 1 ref.dump id c_m[*]
dump_modify ref sort id {FORMAT}
run 30
"""
    if columns == "vonmises":
        script = script.replace("c_m[*]", "c_m")
    run_lmp(script, tmp_path, np_=np_)
    ref = {f.step: f for f in io.iter_dump(tmp_path / "ref.dump")}
    frames = list(io.iter_dump(tmp_path / "time.dump"))
    # written on the first step of each 0.5 of time: more than the thermo
    # steps 0 and 30, and not every step
    assert 6 < len(frames) < 31, [f.step for f in frames]
    for f in frames:
        want, got = compute_columns(ref[f.step]), compute_columns(f)
        assert np.array_equal(f["id"], ref[f.step]["id"])
        wrong = np.flatnonzero((got != want).any(axis=1))
        assert wrong.size == 0, f"step {f.step}: {wrong.size} of {len(got)} rows wrong"
    # the state changed between the dumped steps, so reused values would show
    first, last = compute_columns(frames[1]), compute_columns(frames[-2])
    assert (first != last).any()


# bad inputs of compute magi/atom: (id, commands after the scene's box and
# atoms, the error)
BASE = SCENE.format(procs="* * *", columns="p").split("compute m all")[0]
REFUSED = [
    ("unknown keyword", BASE + "compute f all magi/atom p pressure",
     r"compute magi/atom: unknown keyword pressure; valid are sigxx, .*vonmises and the fields of "
     r"atom_style magi: rho, .*sxx, .*epsp"),
    ("helper fix deleted", BASE + "compute f all magi/atom p\nunfix f_MAGI_ATOM_FRESH\nrun 0",
     r"compute magi/atom f: its fix f_MAGI_ATOM_FRESH was deleted"),
    ("not atom_style magi", "units lj\natom_style atomic\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\n"
     "compute f all magi/atom p",
     r"compute magi/atom requires atom_style magi, not atomic"),
]


@pytest.mark.parametrize("commands,message", [r[1:] for r in REFUSED], ids=[r[0] for r in REFUSED])
def test_refused(commands, message):
    err = lammps_error(commands)
    assert re.search(message, err), err


def test_write_dump_after_magi_set_shows_the_new_values(tmp_path):
    """magi/set between runs changes stored fields: a write_dump of
    compute magi/atom right after it shows them (magi/set marks every
    compute stale), no run 0 needed."""
    script = SCENE.format(procs="* * *", columns="epsp rho") + f"""
run 3
write_dump all custom before.dump id c_m[*] modify sort id {FORMAT}
magi/set group all epsp 0.5 rho 2.0
write_dump all custom after.dump id c_m[*] modify sort id {FORMAT}
"""
    run_lmp(script, tmp_path)
    before = compute_columns(io.read_dump(tmp_path / "before.dump"))
    after = compute_columns(io.read_dump(tmp_path / "after.dump"))
    assert not np.all(before[:, 0] == 0.5)
    assert np.all(after[:, 0] == 0.5) and np.all(after[:, 1] == 2.0), after[:3]
