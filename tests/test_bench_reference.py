"""examples/benchmark/bench.py's lj/cut reference (issue 19): the floor of
a pair loop on the same list must do no less neighbor work per step than
the SPH run it is compared with. The gas lattice starts at rest, so an
lj/cut gas with the scene's own settings never rebuilt its list while the
SPH gas rebuilt it every 5-6 steps; lj_matched forces rebuilds no more
often than a given count."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from mpi4py import MPI

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "examples" / "benchmark"))
import bench  # noqa: E402


def timed_builds(setup: str, steps: int) -> int:
    """The list builds of bench.measure's timed run (after its warm-up)."""
    return bench.measure(setup, steps, MPI.COMM_WORLD)["builds"]


def test_lj_gas_at_rest_never_rebuilds_its_list():
    """What the reference was before: the scene's settings, no motion."""
    assert timed_builds(bench.GAS_LJ, 20) == 0


@pytest.mark.parametrize("builds", [1, 3, 4, 7, 20])
def test_matched_reference_rebuilds_at_most_as_often(builds):
    """every k = ceil(20 / builds) steps: in 20 steps floor(20 / k) or
    ceil(20 / k) builds (by the phase the warm-up left), and ceil(20 / k)
    <= builds: never more than the SPH run's."""
    k = -(-20 // builds)
    got = timed_builds(bench.lj_matched(bench.GAS_LJ, 20, builds), 20)
    assert 20 // k <= got <= builds


def test_no_builds_keeps_the_scene_settings():
    assert bench.lj_matched(bench.GAS_LJ, 60, 0) == bench.GAS_LJ
