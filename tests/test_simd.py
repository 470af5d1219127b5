"""pair_style magi simd (issue 19): the block loops compiled for plain
x86-64 (sse2), AVX2 and AVX-512 in one plugin, one chosen at run time. The
arithmetic is the same (IEEE doubles, no fused multiply-adds), so every
level the CPU runs must give the sse2 loop's final state bit for bit: a
gas with continuity density, viscosity and wall heating; the same with
summation density; a free copper-on-aluminium impact with strength (no
mirror planes: the block form), with activity flags on. A level the CPU
lacks is skipped, not compared with itself."""

from __future__ import annotations

import re

import numpy as np
import pytest

from conftest import run_lmp
from magisph import io
from scenes import impact
from test_omp import FINAL, gas


def cpu_levels(tmp_path) -> list[str]:
    """The levels this CPU runs, from the account's 'this CPU' line."""
    tmp_path.mkdir(exist_ok=True)
    out = run_lmp(gas(n=1).replace("pair_style magi", "pair_style magi simd sse2"), tmp_path).stdout
    m = re.search(r"block loops: sse2 vectors \(simd sse2; this CPU: (\w+)\)", out)
    assert m, out[-2000:]
    return ["sse2", "avx2", "avx512"][: ["sse2", "avx2", "avx512"].index(m.group(1)) + 1]


def free_impact(n=25):
    """The impact scene without its mirror planes (the block form covers
    strength; images keep the scalar loop), activity on."""
    script = impact("activity on").replace("fix walls all magi/mirror xlo 0.0 ylo 0.0\n", "")
    return script + FINAL.format(n=n)


SCENES = {
    "gas": lambda: gas(n=30),
    "gas summation": lambda: gas(pair="density summation viscosity 0.5 1.0 0.1 wallheat 0.5 1.0", n=30),
    "impact": free_impact,
}


@pytest.mark.parametrize("name", list(SCENES))
def test_every_level_gives_the_same_bits(name, tmp_path):
    levels = cpu_levels(tmp_path / "probe")
    if len(levels) == 1:
        pytest.skip("this CPU has no AVX2: one level only")
    states = {}
    for level in levels:
        d = tmp_path / level
        d.mkdir()
        script = re.sub(r"^pair_style magi\b", f"pair_style magi simd {level}", SCENES[name](), count=1,
                        flags=re.M)
        out = run_lmp(script, d).stdout
        assert f"block loops: {level} vectors (simd {level};" in out
        states[level] = io.dump_array(d / "dump.final")
    ref = states["sse2"]
    assert len(ref) > 100 and np.all(np.isfinite(ref))
    for level, s in states.items():
        assert np.array_equal(s, ref), f"{name}: simd {level} differs from sse2 by {np.abs(s - ref).max()}"


def test_auto_takes_the_widest_level(tmp_path):
    levels = cpu_levels(tmp_path / "probe")
    out = run_lmp(gas(n=1), tmp_path).stdout
    assert f"block loops: {levels[-1]} vectors (simd auto;" in out


def test_a_level_above_the_cpu_is_capped_and_a_bad_one_refused(tmp_path):
    levels = cpu_levels(tmp_path / "probe")
    out = run_lmp(gas(n=1).replace("pair_style magi", "pair_style magi simd avx512"), tmp_path).stdout
    assert f"block loops: {levels[-1]} vectors (simd avx512;" in out
    proc = run_lmp(gas(n=1).replace("pair_style magi", "pair_style magi simd avx9"), tmp_path, check=False)
    assert proc.returncode != 0
    assert "pair_style magi: unknown simd avx9; use auto, sse2, avx2 or avx512" in proc.stdout
