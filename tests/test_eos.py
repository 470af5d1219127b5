"""The Python copy of the solver's Mie-Gruneisen EOS
(magisph.analysis.shock.solver_eos, which the hvi analysis integrates along
the release isentrope) against the plugin's own (src/physics/eos.cpp),
reached through LAMMPS: one atom per state, far apart (no neighbours), no
strength, `run 0`, pressure and sound speed read back. Compressed and
expanded states (eta = rho/rho0 - 1 from -0.6 to 1.5, both sides of and at
rho0), cold and hot, with and without a Gruneisen gamma."""

from __future__ import annotations

import numpy as np

import scenes
from magisph import env
from magisph.analysis import shock
from magisph.materials import ALUMINIUM_HVI, COPPER_HVI, COPPER_TESTS

ETAS = (-0.6, -0.35, -0.1, -1e-3, -1e-9, 0.0, 1e-9, 1e-3, 0.05, 0.3, 0.54, 0.9, 1.5)
ENERGIES = (0.0, 0.5, 2.0, 5.0, 40.0)
# (material, gamma): one atom type each
MATERIALS = [(ALUMINIUM_HVI, 0.0), (ALUMINIUM_HVI, 1.97), (COPPER_HVI, 2.02), (COPPER_TESTS, 2.0)]


def plugin_states(types, rho, e):
    """p and cs of the plugin for atoms of the given types and states."""
    n = len(rho)
    spacing = 10.0           # 2h = 2: no pairs
    x = np.zeros((n, 3))
    x[:, 0] = (np.arange(n) + 0.5) * spacing
    lmp = env.lammps_instance()
    try:
        scenes.load(lmp, scenes.header(boundary="f p p"), x=x, types=types, mass=1.0, rho=rho, e=e, h=1.0,
                    box=((0.0, n * spacing), (-5.0, 5.0), (-5.0, 5.0)))
        lmp.command("pair_style magi")
        for k, (mat, gamma) in enumerate(MATERIALS):
            lmp.command(f"pair_coeff {k + 1} {k + 1} {mat.eos(gamma=gamma)}")
        lmp.commands_string("fix step all magi/leapfrog\nrun 0")
        st = scenes.state(lmp)
    finally:
        lmp.close()
    # the atoms are created in order: ID i + 1 is state i
    assert np.array_equal(st["id"], np.arange(1, n + 1))
    assert np.array_equal(st["rho"], rho) and np.array_equal(st["e"], e)
    return st["p"], st["cs"]


def test_solver_eos_matches_the_plugin():
    types, rho, e = [], [], []
    for k, (mat, _) in enumerate(MATERIALS):
        for eta in ETAS:
            for en in ENERGIES:
                types.append(k + 1)
                rho.append(mat.rho0 * (1.0 + eta))
                e.append(en)
    types, rho, e = np.array(types), np.array(rho), np.array(e)
    p, cs = plugin_states(types, rho, e)
    expanded = 0
    for i in range(len(rho)):
        mat, gamma = MATERIALS[types[i] - 1]
        p_py, c2_py = shock.solver_eos(rho[i], e[i], mat, gamma)
        c_py = np.sqrt(max(c2_py, 0.0))
        # relative to the state's own value, with a floor of 1e-12 of the
        # material's pressure scale rho0 c0^2 where P or c crosses zero
        scale_p = mat.rho0 * mat.c0 ** 2
        assert abs(p_py - p[i]) <= 1e-12 * max(abs(p[i]), scale_p), (i, rho[i], e[i], p_py, p[i])
        assert abs(c_py - cs[i]) <= 1e-12 * max(cs[i], mat.c0), (i, rho[i], e[i], c_py, cs[i])
        expanded += rho[i] <= mat.rho0
    # both branches and a spread of states were compared
    assert expanded >= len(MATERIALS) * 6 * len(ENERGIES)
    assert np.any(p < 0.0) and np.any(p > 100.0)
