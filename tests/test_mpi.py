"""atom_style magi under MPI: fields follow migrating atoms and reach ghosts."""

from pathlib import Path

import numpy as np

from conftest import TESTS, bits, run_python_mpi


def run(np_, tmp_path):
    out = tmp_path / f"np{np_}.npz"
    run_python_mpi(TESTS / "mpi_fields.py", np_, args=[out], cwd=tmp_path)
    return dict(np.load(out))


def test_fields_follow_atoms_across_ranks(tmp_path):
    serial = run(1, tmp_path)
    par = run(2, tmp_path)
    assert par["nprocs"] == 2
    # the scene really migrates atoms and makes ghosts
    assert par["moved"] > 0.9 * len(par["id"])
    assert par["nghost"] > 0
    for name in ("id", "type", "mass", "x", "v", "rho", "e", "h", "s", "vhalf", "p", "cs", "epsp", "divv", "active"):
        a, b = serial[name], par[name]
        if a.dtype.kind == "f":
            assert np.array_equal(bits(a), bits(b)), name
        else:
            assert np.array_equal(a, b), name
