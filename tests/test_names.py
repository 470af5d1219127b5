"""The EOS and strength names and the artificial/stress keyword take
LAMMPS's slashes (issue 14, item 8; LAMMPS writes ideal/gas, sph/idealgas):

    ideal-gas -> ideal/gas          mie-gruneisen -> mie/gruneisen
    elastic-plastic -> elastic/plastic    johnson-cook -> johnson/cook
    pair_style magi artificial-stress -> artificial/stress

Input with an old name is refused naming the new one
(tests/test_input_errors.py, RENAMED). Restart files keep each type's
pair_coeff words as text, so those written before the rename hold the old
names; they still read. tests/data/old_names.restart was written by the
plugin of the commit before the rename from tests/data/in.old_names (four
types: ideal-gas; mie-gruneisen with elastic-plastic; linear with
johnson-cook; linear with elastic and a per-type h; pair_style magi
artificial-stress 0.3 4; 2 steps run, so the state is not the lattice's).
Here it is read by this plugin, and the forces, rates, pressures and sound
speeds of its first force evaluation and of one step on must be those of
the same state with the materials given again by pair_coeff in the new
names, bit for bit (the same state, the same code, the same summation
order).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from conftest import bits, run_lmp
from magisph import io

DATA = Path(__file__).resolve().parent / "data"
RESTART = DATA / "old_names.restart"

# in.old_names's materials in the new names
NEW_COEFFS = """
pair_coeff 1 1 eos ideal/gas 1.4
pair_coeff 2 2 eos mie/gruneisen rho0 1.0 c0 1.0 s 1.5 gamma 2.0 strength elastic/plastic shear 0.5 yield 0.05
pair_coeff 3 3 eos linear rho0 1.0 c0 1.0 strength johnson/cook shear 0.5 a 0.01 b 0.02 n 0.3 c 0.01 m 1.0 tmelt 10 troom 1 cv 1 epsdot0 1
pair_coeff 4 4 h 1.2 eos linear rho0 1.0 c0 1.0 strength elastic shear 0.4
"""
COLUMNS = "id type x y z fx fy fz c_f[*]"
FIELDS = "p cs drho de"


def evaluate(tmp_path: Path, name: str, coeffs: str):
    """Read the old restart, optionally give the materials again, run 1
    (the fix keeps its restart ID), dump forces and per-atom fields at
    steps 2 and 3; the frames and the run's output (with the scene
    account)."""
    out = tmp_path / name
    out.mkdir()
    script = f"""
read_restart {RESTART}
{coeffs}
compute f all property/atom {FIELDS}
fix int all magi/leapfrog
dump d all custom 1 state.dump {COLUMNS}
dump_modify d sort id format float %.17g
run 1
"""
    proc = run_lmp(script, out)
    return io.read_dump_frames(out / "state.dump"), proc.stdout


def test_old_names_restart_reads_as_the_new_names(tmp_path):
    assert RESTART.stat().st_size < 20000, "the fixture stays small"
    olds, log = evaluate(tmp_path, "restart", "")
    # the scene account names the materials in the new names
    for line in ("type 1: eos ideal/gas gamma 1.4, strength none",
                 "type 2: eos mie/gruneisen rho0 1 c0 1 s 1.5 gamma 2, strength elastic/plastic shear 0.5 yield 0.05",
                 "type 3: eos linear rho0 1 c0 1, strength johnson/cook shear 0.5 a 0.01 b 0.02 n 0.3 c 0.01 m 1 "
                 "tmelt 10 troom 1 cv 1 epsdot0 1",
                 "type 4: eos linear rho0 1 c0 1, strength elastic shear 0.4, h 1.2",
                 "artificial stress: eps 0.3 n 4"):
        assert line in log, log[-3000:]
    assert [f.step for f in olds] == [2, 3] and olds[0].natoms == 28
    old = olds[0]
    assert sorted(set(old["type"].astype(int))) == [1, 2, 3, 4]

    news, _ = evaluate(tmp_path, "new", NEW_COEFFS)
    for old_frame, new_frame in zip(olds, news, strict=True):
        assert old_frame.names == new_frame.names
        np.testing.assert_array_equal(bits(old_frame.table), bits(new_frame.table))
    # the state is not trivial: pressures and forces differ between types
    assert np.ptp(old["c_f[1]"]) > 0 and np.abs(old["fz"]).max() > 0

    # and the comparison can fail: another gamma for the gas changes its
    # pressure (p = (gamma - 1) rho e)
    other = evaluate(tmp_path, "other", NEW_COEFFS.replace("ideal/gas 1.4", "ideal/gas 1.6"))[0][0]
    gas = old["type"] == 1
    np.testing.assert_allclose(other["c_f[1]"][gas], old["c_f[1]"][gas] * 0.6 / 0.4, rtol=1e-14)
