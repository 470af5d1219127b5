"""LAMMPS errors reach Python whole. The stock lammps module reads the
message through a 100-byte buffer (lammps.core: _lammps_exception), which
cuts most MAGI errors before their cause; magisph.lammps_instance() gives
instances whose command, commands_string, commands_list and file raise
magisph.LammpsError with the whole message (the plugin's
magi_last_error_length tells its length), and on several ranks an error of
one rank (error->one) arrives whole as MPIAbortException."""

from __future__ import annotations

import json
import re

import pytest

import scenes
from conftest import lammps_error, run_python_mpi
from magisph import LammpsError, env

# a 4 x 4 x 4 gas lattice of spacing 1 (tests/scenes.py), {e}, {pair},
# {fix} set by the rows below
SCENE = scenes.gas_lattice(e="{e}") + """{pair}
{fix}
run 0"""
GAS = "pair_style magi\npair_coeff 1 1 eos ideal/gas 1.4"
LEAPFROG = "fix step all magi/leapfrog"


def scene(e="1.0", pair=GAS, fix=LEAPFROG) -> str:
    return SCENE.format(e=e, pair=pair, fix=fix)


# the end of a whole message: the source location that LAMMPS appends, and
# after an error->all the input line on a line of its own
END = r"\(\S+\.cpp:\d+\)(\nLast input line: run 0)?$"

# (id, commands, the whole message)
LONG = [
    ("sound speed overflow (error->one)", scene(e="1e300"),
     r"^ERROR on proc 0: pair_style magi: atom 1 \(type 1\) has sound speed \S+ at rho 1 and e 1e\+300: "
     r"too large for the sums \(its 4th power overflows\); check e and the material " + END),
    ("fix nve (error->all)", scene(fix="fix move all nve"),
     r"^ERROR: pair_style magi: fix move \(nve\) moves atoms but leaves density, energy and stress "
     r"unintegrated: use fix magi/leapfrog " + END),
    # a density far from rho0 with c0 1e150: P = c0^2 (rho - rho0) overflows at setup
    ("eos overflow", scene(pair="pair_style magi\npair_coeff 1 1 eos linear rho0 1 c0 1e150").replace(
        "rho 1.0 e", "rho 1e300 e"),
     r"^ERROR on proc 0: pair_style magi: atom 1 \(type 1\) has pressure -?(inf|nan) and sound speed "
     r"\S+ at rho 1e\+300 and e 1: its material \(.*\) overflows there; check the input values " + END),
]


def raise_by(method: str, lmp, text: str, tmp_path):
    """Run the commands of text through one of the instance's entry points."""
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if method == "command":
        for ln in lines:
            lmp.command(ln)
    elif method == "commands_string":
        lmp.commands_string(text)
    elif method == "commands_list":
        lmp.commands_list(lines)
    elif method == "file":
        path = tmp_path / "in.error"
        path.write_text(text + "\n")
        lmp.file(str(path))


@pytest.mark.parametrize("method", ["command", "commands_string", "commands_list", "file"])
@pytest.mark.parametrize("commands,message", [r[1:] for r in LONG], ids=[r[0] for r in LONG])
def test_a_long_error_reaches_python_whole(method, commands, message, tmp_path):
    lmp = env.lammps_instance()
    try:
        with pytest.raises(LammpsError) as info:
            raise_by(method, lmp, commands, tmp_path)
    finally:
        lmp.close()
    text = str(info.value)
    assert len(text) > 100 and re.search(message, text), text
    assert info.value.message == text


def test_conftest_lammps_error_gets_the_whole_message():
    err = lammps_error(scene(e="1e300"))
    assert re.search(r"check e and the material " + END, err), err


def test_the_instance_goes_on_after_an_error():
    """The error is cleared as the stock module clears it: the next
    command runs and raises nothing; the instance's other methods work."""
    lmp = env.lammps_instance()
    try:
        with pytest.raises(LammpsError, match=r"check e and the material " + END):
            lmp.commands_string(scene(e="1e300"))
        lmp.command("magi/set group all e 1.0")
        lmp.command("run 0")
        assert lmp.get_natoms() == 64
        assert lmp.extract_global("ntimestep") == 0
        assert sorted(lmp.numpy.extract_atom("id")[:lmp.extract_global("nlocal")]) == list(range(1, 65))
    finally:
        lmp.close()


# on 2 ranks: error->all raises on every rank (LammpsError); error->one on
# every rank raises lammps.core.MPIAbortException; both with the whole text
MPI_SCRIPT = """
import json, sys
from mpi4py import MPI
from lammps.core import MPIAbortException
from magisph import env
comm = MPI.COMM_WORLD
out = {}
for name, text in json.load(open(sys.argv[1])).items():
    lmp = env.lammps_instance(comm=comm)
    try:
        lmp.commands_string(text)
        out[name] = ["none", ""]
    except MPIAbortException as exc:
        out[name] = ["MPIAbortException", exc.message]
    except Exception as exc:
        out[name] = [type(exc).__name__, str(exc)]
    lmp.close()
with open(f"result.{comm.rank}.json", "w") as fh:
    json.dump(out, fh)
"""


def test_errors_reach_python_whole_on_two_ranks(tmp_path):
    script = tmp_path / "errors_mpi.py"
    script.write_text(MPI_SCRIPT)
    scenes = tmp_path / "scenes.json"
    scenes.write_text(json.dumps({"all": scene(fix="fix move all nve"), "one": scene(e="1e300")}))
    run_python_mpi(script, 2, args=[scenes], cwd=tmp_path)
    for rank in (0, 1):
        out = json.loads((tmp_path / f"result.{rank}.json").read_text())
        kind, text = out["all"]
        assert kind == "LammpsError", out
        assert re.search(LONG[1][2], text), text
        kind, text = out["one"]
        assert kind == "MPIAbortException", out
        assert re.search(rf"^ERROR on proc {rank}: pair_style magi: atom \d+ \(type 1\) has sound speed .*"
                         r"check e and the material " + END, text), text
