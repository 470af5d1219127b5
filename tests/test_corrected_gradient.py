"""pair_style magi gradient corrected: the velocity gradient L M^{-1}
(Randles & Libersky 1996; src/pair_magi_gradient.cpp,
src/physics/corrected_gradient.h).

* a linear velocity field v = A x on a solid block with free surfaces, in
  a disordered set and next to a mirror plane: L = A to round-off for
  every atom (the plain gradient is off by 30-50 % at the surfaces);
* 2 ranks = 1 rank; the keyword in restart files;
* momentum to round-off and the energy error second order in dt on a
  vibrating elastic ball;
* bad input.
"""

from __future__ import annotations

import numpy as np
import pytest

from magisph import env, extract_atom

import scenes
from conftest import lammps_error, run_lmp, serial_and_two_ranks

SOLID = "eos linear rho0 1.0 c0 1.0 strength elastic shear 0.5"
A3 = np.array([[0.03, -0.02, 0.01], [0.05, -0.04, 0.005], [-0.01, 0.02, 0.025]])


def block(n=6, jitter=0.0, seed=3):
    x = scenes.cubic_lattice((n, n, n), 1.0)
    if jitter:
        x = x + np.random.default_rng(seed).uniform(-jitter, jitter, x.shape)
    return x - x.mean(axis=0)


def gradient_after_run0(x, v, gradient, extra="", dim=3, boundary="s s s", box=None):
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(dimension=dim, boundary=boundary), x=x, v=v, mass=1.0, rho=1.0, e=0.0, h=1.3,
                box=box or ((-8, 8), (-8, 8), (-8, 8) if dim == 3 else (-0.5, 0.5)))
    lmp.commands_string(f"""pair_style magi gradient {gradient}
pair_coeff 1 1 {SOLID}
{extra}
fix step all magi/leapfrog
run 0""")
    n = lmp.extract_global("nlocal")
    ids = np.array(lmp.numpy.extract_atom("id")[:n])
    g = np.array(extract_atom(lmp, "vgrad"))[:n][np.argsort(ids)]
    lmp.close()
    return g.reshape(-1, 3, 3)


@pytest.mark.parametrize("jitter", [0.0, 0.3])
def test_linear_field_exact_at_free_surfaces(jitter):
    x = block(jitter=jitter)
    v = x @ A3.T
    plain = gradient_after_run0(x, v, "plain")
    corr = gradient_after_run0(x, v, "corrected")
    err_plain = np.abs(plain - A3).max(axis=(1, 2))
    err_corr = np.abs(corr - A3).max(axis=(1, 2))
    # measured: plain up to 0.5 |A| at the corners (and off in the bulk of
    # the disordered set); corrected to round-off everywhere
    assert err_plain.max() > 0.2 * np.abs(A3).max()
    assert err_corr.max() < 1e-12, err_corr.max()


def test_linear_field_exact_next_to_a_mirror_plane():
    # a 2-D half-block on the plane x = 0 (fix magi/mirror xlo 0): a field
    # that the reflection keeps (v_x odd in x, v_y even): A_xy = A_yx = 0
    x = scenes.cubic_lattice((6, 8, 1), 1.0, dim=2)
    x[:, 1] -= x[:, 1].mean()
    x[:, 2] = 0.0
    A = np.array([[0.03, 0.0, 0.0], [0.0, -0.02, 0.0], [0.0, 0.0, 0.0]])
    v = x @ A.T
    corr = gradient_after_run0(x, v, "corrected", extra="fix wall all magi/mirror xlo 0.0", dim=2,
                               boundary="f s p", box=((0.0, 10.0), (-8, 8), (-0.5, 0.5)))
    plain = gradient_after_run0(x, v, "plain", extra="fix wall all magi/mirror xlo 0.0", dim=2,
                                boundary="f s p", box=((0.0, 10.0), (-8, 8), (-0.5, 0.5)))
    assert np.abs(plain - A).max() > 0.2 * 0.03
    assert np.abs(corr - A).max() < 1e-12


def test_two_ranks_match_serial(tmp_path):
    x = block(n=8, jitter=0.2)
    v = 0.05 * x + 0.02 * np.cross([0.0, 0.0, 1.0], x)
    scenes.write_data(tmp_path / "b.data", x, mass=1.0, rho=1.0, e=0.0, h=1.3, v=v,
                      box=((-8, 8), (-8, 8), (-8, 8)))
    script = scenes.header(boundary="s s s", processors="* 1 1") + f"read_data {tmp_path / 'b.data'}\n" + f"""
pair_style magi gradient corrected
pair_coeff 1 1 {SOLID}
fix step all magi/leapfrog
run 20
compute q all property/atom rho e
dump d all custom 1 final.dump id x y z vx vy vz c_q[*]
dump_modify d sort id format float %.17g
run 0
"""
    a, b, text = serial_and_two_ranks(script, tmp_path, "final.dump", lambda f: np.loadtxt(f, skiprows=9))
    assert "2 by 1 by 1" in text
    scale = np.abs(a).max(axis=0) + 1e-300
    assert np.all(np.abs(a - b).max(axis=0) <= 1e-10 * scale)


def ball_energy(cfl, gradient, t=6.0):
    g0, g1, _ = scenes.ringing_ball(f"""pair_style magi gradient {gradient}
pair_coeff 1 1 {SOLID}
fix step all magi/leapfrog cfl {cfl}
compute g all magi/global""", t, expand=0.02, spin=0.01)
    return g0, g1


def test_momentum_round_off_and_energy_error():
    # the forces are the plain pair terms: momentum to round-off. The
    # stress rate takes the corrected L while the energy rate keeps the
    # plain pair form, so the energy is not conserved exactly in continuous
    # time; measured on the ringing ball, |dE|/E 5.16e-3 / 9.52e-4 /
    # 1.98e-4 at cfl 0.2 / 0.1 / 0.05, within 2 % of the plain gradient's
    # 5.20e-3 / 9.67e-4 / 2.02e-4: time-integration error, nothing left
    # of the inconsistency at this resolution
    errs = {}
    for cfl in (0.2, 0.1):
        g0, g1 = ball_energy(cfl, "corrected")
        assert np.max(np.abs(g1[3:] - g0[3:])) < 1e-12, (g0[3:], g1[3:])
        errs[cfl] = abs(g1[2] - g0[2]) / g0[2]
    assert errs[0.2] / errs[0.1] > 3.5, errs
    g0, g1 = ball_energy(0.1, "plain")
    plain = abs(g1[2] - g0[2]) / g0[2]
    assert errs[0.1] < 1.1 * plain, (errs, plain)


@pytest.mark.parametrize("commands,pattern", [
    ("pair_style magi gradient\n", r"Illegal pair_style magi gradient command: missing argument"),
    ("pair_style magi gradient foo\n", r"pair_style magi: unknown gradient foo; use plain, corrected or corrected/forces"),
    ("pair_style magi gradient corrected\npair_coeff 1 1 eos ideal/gas 1.4\nfix step all magi/leapfrog\nrun 0",
     r"pair_style magi gradient corrected needs a velocity gradient"),
])
def test_bad_input(commands, pattern):
    import re
    msg = lammps_error(commands, setup=lambda lmp: lmp.commands_string(scenes.gas_lattice()))
    assert re.search(pattern, msg), msg


def test_restart_keeps_the_choice(tmp_path):
    x = block(n=5)
    scenes.write_data(tmp_path / "b.data", x, mass=1.0, rho=1.0, e=0.0, h=1.3, v=0.02 * x,
                      box=((-8, 8), (-8, 8), (-8, 8)))
    first = scenes.header(boundary="s s s") + f"read_data {tmp_path / 'b.data'}\n" + f"""
pair_style magi gradient corrected
pair_coeff 1 1 {SOLID}
fix step all magi/leapfrog
run 5
write_restart {tmp_path / 'b.restart'}
"""
    run_lmp(first, tmp_path)
    second = f"read_restart {tmp_path / 'b.restart'}\nfix step all magi/leapfrog\nrun 5\n"
    (tmp_path / "second").mkdir()
    out = run_lmp(second, tmp_path / "second").stdout
    assert "velocity gradient: corrected" in out
