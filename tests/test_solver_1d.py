"""1-D checks of the solver (pair_style magi dimension 1): elastic wave
speed, second-order convergence of the time integrator, heat conduction."""

from __future__ import annotations

import numpy as np
import pytest

from magisph import env

import scenes

N, DX, H = 200, 1.0, 2.0  # 2 particles per h: the kernel sums are exact on the lattice
L = N * DX
K_WAVE = 2 * np.pi / L


def elastic_line(lmp, shear, amplitude, fix_opts="", material=None):
    x, box = scenes.line_1d(N, DX)
    v = np.zeros((N, 3))
    v[:, 0] = amplitude * np.sin(K_WAVE * x[:, 0])
    scenes.load(lmp, scenes.HEADER_1D, x=x, mass=1.0 * DX, rho=1.0, h=H, v=v, box=box)
    strength = f"strength elastic shear {shear}" if shear > 0 else "strength none"
    lmp.commands_string(f"""
        pair_style magi dimension 1 viscosity off
        pair_coeff 1 1 eos {material or 'linear rho0 1.0 c0 1.0'} {strength}
        fix step all magi/leapfrog {fix_opts}
    """)


def mode_amplitude(lmp) -> float:
    st = scenes.state(lmp)
    s = np.sin(K_WAVE * st["x"][:, 0])
    return float(np.dot(st["v"][:, 0], s) / np.dot(s, s))


@pytest.mark.parametrize("shear", [0.0, 0.75])
def test_elastic_wave_speed(shear):
    """A standing wave's first node in time is at T/4 = L/(4 c_L),
    c_L = sqrt((K + 4G/3)/rho) with K = rho c0^2 (uniaxial strain)."""
    lmp = env.lammps_instance()
    elastic_line(lmp, shear, 1e-3)
    c_exact = np.sqrt((1.0 + 4.0 * shear / 3.0) / 1.0)
    times, amps = [0.0], [mode_amplitude(lmp)]
    lmp.command("run 0")
    while amps[-1] > 0.0:
        lmp.command("run 5 pre no post no")
        times.append(lmp.get_thermo("time"))
        amps.append(mode_amplitude(lmp))
        assert times[-1] < L / c_exact, "no node within a period"
    t0 = times[-2] + (times[-1] - times[-2]) * amps[-2] / (amps[-2] - amps[-1])
    c_measured = L / (4.0 * t0)
    lmp.close()
    assert c_measured == pytest.approx(c_exact, rel=0.02)
    # in fact much closer than the 2 % the issue asks for
    assert abs(c_measured / c_exact - 1.0) < 0.005


def final_state(cfl, scheme, tstop):
    lmp = env.lammps_instance()
    elastic_line(lmp, 0.75, 0.02, fix_opts=f"cfl {cfl} scheme {scheme} tstop {tstop}",
                 material="mie/gruneisen rho0 1.0 c0 1.0 s 1.5 gamma 1.5")
    lmp.command("run 100000")
    t = lmp.get_thermo("time")
    st = scenes.state(lmp)
    lmp.close()
    assert t == pytest.approx(tstop, rel=1e-12)
    return st


@pytest.mark.parametrize("scheme,order", [("centred", 2), ("report", 1)])
def test_time_convergence(scheme, order):
    """Error against a fine-step reference at t = T/8 falls as dt^order
    (nonlinear EOS, finite amplitude: a smooth elastic problem)."""
    tstop = L / np.sqrt(2.0) / 8.0
    ref = final_state(0.0125, "centred", tstop)
    errs = []
    for cfl in (0.4, 0.2, 0.1):
        st = final_state(cfl, scheme, tstop)
        errs.append(max(np.abs(st["rho"] - ref["rho"]).max() / 0.02,
                        np.abs(st["v"][:, 0] - ref["v"][:, 0]).max() / 0.02))
    rates = [np.log2(errs[k] / errs[k + 1]) for k in range(2)]
    assert all(abs(r - order) < 0.3 for r in rates), (errs, rates)


def test_heat_conduction_spreads_gaussian():
    """With v = 0, xi = g1 h c is a constant diffusivity: a Gaussian energy
    profile's variance grows as sigma0^2 + 2 xi t, and sum m e is conserved."""
    x, box = scenes.line_1d(N, DX)
    x0, sigma0, g1, t_end = L / 2, 8.0, 0.5, 40.0
    e = 1.0 + 0.5 * np.exp(-((x[:, 0] - x0) ** 2) / (2 * sigma0 ** 2))
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.HEADER_1D, x=x, mass=1.0, rho=1.0, e=e, h=H, box=box)
    # Gamma = 0: pressure does not depend on e, so nothing moves; c = c0
    lmp.commands_string(f"""
        pair_style magi dimension 1 viscosity off wallheat {g1} 1.0 eps 0.01
        pair_coeff 1 1 eos mie/gruneisen rho0 1.0 c0 1.0 s 1.5 gamma 0.0
        fix step all magi/leapfrog tstop {t_end}
        run 100000
    """)
    st = scenes.state(lmp)
    lmp.close()
    de = st["e"] - 1.0
    xs = st["x"][:, 0]
    var = np.sum(de * (xs - x0) ** 2) / np.sum(de)
    xi = g1 * H * 1.0
    assert np.max(np.abs(st["v"])) == 0.0
    assert np.sum(st["mass"] * st["e"]) == pytest.approx(np.sum(e), rel=1e-13)
    assert var - sigma0 ** 2 == pytest.approx(2 * xi * t_end, rel=0.03)
