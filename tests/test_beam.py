"""The clamped elastic beam in bending (examples/beam, issue 17): the
analysis on synthetic data, the theory against textbook numbers, and a
short run (a twentieth of a period) that checks the scene starts right:
the initial velocity is the Euler-Bernoulli mode, the clamp holds, the
clamp's reaction accounts for the momentum and the energy is kept.

The full measurements (2 periods, three resolutions, every option) are
examples/beam/measure.py and the validation series `beam`.
"""

from __future__ import annotations

import numpy as np
import pytest

from magisph import cli, env, io
from magisph.analysis import beam

SCRIPT = env.REPO_ROOT / "examples" / "beam" / "in.beam"


def test_beta1_and_textbook_frequency():
    """beta_1 is the first root of cos b cosh b = -1, and omega_1 L^2
    sqrt(rho A/(E I)) = 3.5160 (Blevins, Formulas for natural frequency,
    table 8-1: lambda_1^2 = 3.51601527)."""
    b = beam.BETA1
    assert np.cos(b) * np.cosh(b) == pytest.approx(-1.0, abs=1e-13)
    assert beam.euler_bernoulli_omega(1.0, 1.0, 1.0, 1.0, 1.0) == pytest.approx(3.51601527, rel=1e-8)
    # a steel strip 1 m long, 10 mm thick, per unit depth: E 200 GPa,
    # rho 7850: f_1 = 3.516/(2 pi) sqrt(E T^2/(12 rho))/L^2 = 3.51602 x 14.5709/(2 pi) = 8.1538 Hz
    I, A = beam.section(0.01)
    f1 = beam.euler_bernoulli_omega(200e9, I, 7850.0, A, 1.0) / (2 * np.pi)
    assert f1 == pytest.approx(8.1538, rel=1e-4)


def test_elastic_constants():
    """K = 1, G = 1/2: E = 9/7, nu = 2/7, E' = E/(1 - nu^2) = 7/5; and
    the isotropic identities G = E/(2 (1 + nu)), K = E/(3 (1 - 2 nu))."""
    c = beam.elastic_constants(1.0, 0.5)
    assert c["E"] == pytest.approx(9 / 7, rel=1e-15)
    assert c["nu"] == pytest.approx(2 / 7, rel=1e-15)
    assert c["E_plane_strain"] == pytest.approx(1.4, rel=1e-15)
    for K, G in ((1.0, 0.5), (160e9, 80e9), (2.0, 0.01)):
        c = beam.elastic_constants(K, G)
        assert c["E"] / (2 * (1 + c["nu"])) == pytest.approx(G, rel=1e-14)
        assert c["E"] / (3 * (1 - 2 * c["nu"])) == pytest.approx(K, rel=1e-14)


def test_mode_shape():
    """Clamped at 0 (w = w' = 0), free at L (w'' = w''' = 0), w(L) = 1."""
    L, eps = 7.0, 1e-3
    w = lambda x: beam.mode_shape(x, L)
    assert w(0.0) == pytest.approx(0.0, abs=1e-14) and w(L) == pytest.approx(1.0, rel=1e-14)
    assert beam.mode_shape(0.0, L, derivative=True) == pytest.approx(0.0, abs=1e-14)
    dw = lambda x: beam.mode_shape(x, L, derivative=True)
    assert dw(2.0) == pytest.approx((w(2.0 + eps) - w(2.0 - eps)) / (2 * eps), rel=1e-6)
    # w'' and w''' at the free end by differences of w'
    d2 = (dw(L) - dw(L - eps)) / eps
    assert abs(d2) < 1e-3 * abs(dw(L) / L)


def test_timoshenko_goes_to_euler_bernoulli():
    """Shear and rotary inertia lower the frequency by a relative amount
    proportional to (T/L)^2; the correction vanishes for a slender beam and
    is 0.83 % at the example's L/T = 10 (the reason for that choice)."""
    c = beam.elastic_constants(1.0, 0.5)
    corr = {}
    for LT in (10.0, 20.0, 40.0):
        w_eb = beam.euler_bernoulli_omega(c["E_plane_strain"], 1 / 12, 1.0, 1.0, LT)
        corr[LT] = beam.timoshenko_omega(c["E_plane_strain"], 0.5, 1.0, 1.0, LT) / w_eb - 1.0
    assert -0.0090 < corr[10.0] < -0.0080
    assert corr[20.0] / corr[40.0] == pytest.approx(4.0, rel=0.01)
    assert corr[10.0] / corr[20.0] == pytest.approx(4.0, rel=0.03)
    # shear rigid (G 1e9): rotary inertia alone, about 1/(1 + E'/(kappa G))
    # = 1/4.4 of the correction (the simply supported beam's split)
    w_eb = beam.euler_bernoulli_omega(c["E_plane_strain"], 1 / 12, 1.0, 1.0, 10.0)
    rot = beam.timoshenko_omega(c["E_plane_strain"], 1e9, 1.0, 1.0, 10.0) / w_eb - 1.0
    assert 3.5 < corr[10.0] / rot < 5.5


def test_period_and_loss_from_a_sine():
    """A sampled damped sine gives its period (zero crossings and fit) and
    its loss per period."""
    P, lam = 37.0, 0.004
    t = np.linspace(0.0, 2.3 * P, 3001)
    y = 0.8 * np.exp(-lam * t) * np.sin(2 * np.pi * t / P)
    assert beam.crossing_period(t, y) == pytest.approx(P, rel=1e-5)
    f = beam.fit_damped_sine(t, y, 1.1 * P)
    assert f["period"] == pytest.approx(P, rel=1e-9)
    assert f["loss_per_period"] == pytest.approx(1 - np.exp(-lam * P), rel=1e-7)
    tp, ap = beam.peak_amplitudes(t, y)
    assert len(ap) == 4 and ap[2] / ap[0] == pytest.approx(np.exp(-lam * P), rel=2e-3)
    # fewer than two crossings: no period
    assert np.isnan(beam.crossing_period(t[:500], 1.0 + y[:500]))


def test_pairing_metric_on_a_lattice():
    """A square lattice of spacing dx: closest pair 1 dx, nobody paired;
    one particle moved 0.6 dx towards its neighbour: closest 0.4 dx and
    two particles of 100 paired."""
    dx = 0.1
    g = np.arange(10) * dx
    x = np.array([(a, b) for a in g for b in g])
    p = beam.pairing(x, dx)
    assert p["closest"] == pytest.approx(1.0, rel=1e-12) and p["fraction"] == 0.0
    x[55, 0] += 0.6 * dx
    p = beam.pairing(x, dx)
    assert p["closest"] == pytest.approx(0.4, rel=1e-12) and p["fraction"] == pytest.approx(0.02)


def test_momentum_balance_exact_for_trapezoid():
    t = np.cumsum(np.r_[0.0, np.random.default_rng(1).uniform(0.5, 1.5, 50)])
    F = np.sin(t)
    p = np.r_[0.0, -np.cumsum(0.5 * (F[1:] + F[:-1]) * np.diff(t))] + 3.0
    assert beam.momentum_balance(t, p, F) < 1e-14
    assert beam.momentum_balance(t, p + 1e-3 * t, F) == pytest.approx(1e-3 * t[-1], rel=1e-9)


# the held clamp (root held) and the linear TL form: what these tests measure
SHORT = {"N": "5", "periods": "0.05", "thevery": "1", "nframes": "400", "root": "held",
         "formulation": "total hourglass 10"}


def tmp_path_factory_run(out, extra=None):
    """The short run (N 5, L/T 10: 275 particles, a twentieth of a period,
    thermo every step, about 20 dump frames) in out; returns out."""
    cli.run("beam", out, 1, dict(SHORT, **(extra or {})), quiet=True)
    return out


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("beam")
    info = cli.run("beam", out, 1, SHORT, quiet=True)
    return out, info


def test_short_run_starts_right(short_run):
    out, info = short_run
    assert info["natoms"] == 275
    first = io.read_dump(out / "dump.beam", frame=0)
    c = first.columns
    held = c["x"] < 0
    assert held.sum() == 25                                   # 5 columns of 5: 3 h = 4.5 dx, rounded up
    # 5 rows through the thickness, symmetric about y = 0 (odd N)
    np.testing.assert_allclose(np.unique(np.round(c["y"], 12)), [-0.4, -0.2, 0.0, 0.2, 0.4], atol=1e-12)
    assert np.all(c["x"][held] > -1.0) and np.all(c["x"][~held] < 10.0)
    vtip, L = 0.01, 10.0
    xb, yb = c["x"][~held], c["y"][~held]
    # v_y = vtip w(x), v_x = -y vtip w'(x) (plane sections turn with the mode)
    np.testing.assert_allclose(c["vy"][~held], vtip * beam.mode_shape(xb, L), rtol=1e-8, atol=1e-14)
    np.testing.assert_allclose(c["vx"][~held], -yb * vtip * beam.mode_shape(xb, L, derivative=True),
                               rtol=1e-8, atol=1e-14)
    assert np.all(c["vx"][held] == 0) and np.all(c["vy"][held] == 0)


def test_short_run_clamp_and_bookkeeping(short_run):
    out, info = short_run
    first = io.read_dump(out / "dump.beam", frame=0)
    last = io.read_dump(out / "dump.beam", frame=-1)      # the same format as the first
    assert last.time > 0.9 * 0.05 * 523.19
    held = first.columns["x"] < 0
    # the clamp holds: held particles do not move at all
    for k in ("x", "y"):
        assert np.array_equal(first.columns[k][held], last.columns[k][held])
    final = io.read_dump(out / "dump.beam.final")
    assert np.all(final.columns["vx"][held] == 0) and np.all(final.columns["vy"][held] == 0)
    th = io.read_thermo(out / "log.beam.lammps")
    assert th["holdv"].max() == 0.0
    # the beam moved: the tip rose by about vtip t (a twentieth of a period:
    # sin(0.1 pi)/(0.1 pi) = 0.984 of it)
    t = th["Time"]
    assert abs(th["tipy"][0]) < 1e-15
    assert th["tipy"][-1] == pytest.approx(0.01 * t[-1] * np.sin(0.1 * np.pi) / (0.1 * np.pi), rel=0.05)
    # momentum: the beam's py changes by the impulse of the clamp's
    # reaction (fix setforce's vector: the force it removed), step by step
    # (p^{n+1} - p^n = -dt (F^n + F^{n+1})/2 for the kick-drift-kick)
    scale = np.abs(th["py"]).max()
    assert beam.momentum_balance(t, th["py"], th["fhy"]) < 1e-9 * scale
    assert beam.momentum_balance(t, th["px"], th["fhx"]) < 1e-9 * scale
    # the clamp does no work (v = 0): total energy is the initial kinetic
    # energy, up to the time integration's error
    e = th["etot"]
    assert e[0] == pytest.approx(th["ke"][0], rel=1e-12)
    err = np.abs(e - e[0]).max() / e[0]
    assert err < 1e-5                    # measured 1.1e-6
    # and that error is the time integration's: half the step, at least
    # 4 times less (measured 6.6; 1.7e-7)
    half = tmp_path_factory_run(out.parent / "beam_cfl015", {"cfl": "0.15"})
    e2 = io.read_thermo(half / "log.beam.lammps")["etot"]
    assert e2[0] == e[0]
    assert np.abs(e2 - e2[0]).max() / e2[0] < err / 3.5
    # elastic energy appears as kinetic energy goes
    assert th["ie"][-1] > 0.05 * e[0]


def test_cantilever_3d_starts_right(tmp_path):
    """in.beam3d, 4 x 4 particles through the square section, a
    hundredth of a period: the mode's velocity field, the clamp at rest,
    the clamp's reaction balancing the momentum, the energy kept."""
    info = cli.run("beam3d", tmp_path, 1, {"N": "4", "periods": "0.01", "thevery": "1", "nframes": "2000",
                                           "root": "held", "formulation": "total hourglass 10"}, quiet=True)
    assert info["natoms"] == 16 * 40 + 16 * 5
    first = io.read_dump(tmp_path / "dump.beam3d", frame=0)
    last = io.read_dump(tmp_path / "dump.beam3d", frame=-1)
    c = first.columns
    held = c["x"] < 0
    np.testing.assert_allclose(np.unique(np.round(c["z"], 12)), [-0.375, -0.125, 0.125, 0.375], atol=1e-12)
    np.testing.assert_allclose(c["vy"][~held], 0.01 * beam.mode_shape(c["x"][~held], 10.0), rtol=1e-8, atol=1e-14)
    assert np.all(c["vz"] == 0)
    for k in ("x", "y", "z"):
        assert np.array_equal(c[k][held], last.columns[k][held])
    th = io.read_thermo(tmp_path / "log.beam3d.lammps")
    assert beam.momentum_balance(th["Time"], th["py"], th["fhy"]) < 1e-9 * np.abs(th["py"]).max()
    assert np.abs(th["etot"] - th["etot"][0]).max() < 1e-5 * th["etot"][0]
    # the 3-D theory: bending modulus E (free sides), I/A = T^2/12
    m = beam.theory(1.0, 0.5, 1.0, 1.0, 10.0, dim=3)
    assert m["period_eb"] == pytest.approx(2 * np.pi / (beam.BETA1 ** 2 * np.sqrt(9 / 7 / 12) / 100), rel=1e-14)
