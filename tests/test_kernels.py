"""The kernels of pair_style magi (kernel cubic | quintic | wendland/c2 |
wendland/c4): each conserves momentum to round-off and energy to
time-integration error in 3-D and 1-D; the neighbor cutoff, the size lists
of variable h and the mirror images reach the kernel's support (3h for the
quintic); the choice survives a restart; an unknown kernel is refused."""

from __future__ import annotations

import numpy as np
import pytest

from magisph import env

import scenes
from conftest import lammps_error

KERNELS = ["cubic", "quintic", "wendland/c2", "wendland/c4"]
# h of the 3-D lattice per kernel: the same support (neighbour number),
# 2.4 spacings, as the cubic's h = 1.2
H_EQUAL_N = {"cubic": 1.2, "quintic": 0.8, "wendland/c2": 1.2, "wendland/c4": 1.2}


def globals_(lmp):
    return np.array([lmp.extract_compute("g", 0, 1)[k] for k in range(8)])


def gas_box_3d(kernel, cfl, steps=60):
    """A periodic ideal-gas box with a velocity wave and a uniform drift
    (momentum != 0), viscosity and wall heating on."""
    n = 6
    x = scenes.cubic_lattice((n, n, n), 1.0)
    v = np.zeros_like(x)
    v[:, 0] = 0.3 + 0.1 * np.sin(2 * np.pi * x[:, 0] / n)
    v[:, 1] = 0.05 * np.sin(2 * np.pi * x[:, 2] / n)
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(boundary="p p p"), x=x, mass=1.0, rho=1.0, e=1.0, h=H_EQUAL_N[kernel],
                v=v, box=((0, n), (0, n), (0, n)))
    lmp.commands_string(f"""
        pair_style magi kernel {kernel} viscosity 0.5 1.0 0.1 wallheat 0.5 1.0
        pair_coeff 1 1 eos ideal/gas 1.6667
        fix step all magi/leapfrog cfl {cfl} tstop 3.0
        compute g all magi/global
        thermo_style custom step time c_g[3]
        run 0
    """)
    g0 = globals_(lmp)
    lmp.command("run 100000")
    g1 = globals_(lmp)
    lmp.close()
    return g0, g1


@pytest.mark.parametrize("kernel", KERNELS)
def test_3d_conserves_momentum_and_energy(kernel):
    g0, g1 = gas_box_3d(kernel, 0.2)
    _, g2 = gas_box_3d(kernel, 0.1)
    p0 = np.abs(g0[3:6]).max()
    assert p0 > 10.0
    assert np.all(np.abs(g1[3:6] - g0[3:6]) < 1e-12 * p0)
    # the wave did work: kinetic energy became heat
    assert g1[1] - g0[1] > 1e-3 * g0[0]
    err1, err2 = abs(g1[2] - g0[2]) / g0[0], abs(g2[2] - g0[2]) / g0[0]
    assert err1 < 5e-4      # measured 0.8e-4 to 2.1e-4
    assert err1 / err2 > 3.0    # time-integration error: dt^2


def line_1d(kernel, cfl):
    """A periodic line (dimension 1) with a compression wave and a drift."""
    n, dx = 80, 1.0
    h = {"cubic": 1.5, "quintic": 1.0, "wendland/c2": 1.5, "wendland/c4": 1.5}[kernel]
    x, box = scenes.line_1d(n, dx)
    v = np.zeros((n, 3))
    v[:, 0] = 0.2 + 0.2 * np.sin(2 * np.pi * x[:, 0] / (n * dx))
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.HEADER_1D, x=x, mass=dx, rho=1.0, e=1.0, h=h, v=v, box=box)
    lmp.commands_string(f"""
        pair_style magi dimension 1 kernel {kernel}
        pair_coeff 1 1 eos ideal/gas 1.4
        fix step all magi/leapfrog cfl {cfl} tstop 40.0
        compute g all magi/global
        thermo_style custom step time c_g[3]
        run 0
    """)
    g0 = globals_(lmp)
    lmp.command("run 100000")
    g1 = globals_(lmp)
    lmp.close()
    return g0, g1


@pytest.mark.parametrize("kernel", KERNELS)
def test_1d_conserves_momentum_and_energy(kernel):
    g0, g1 = line_1d(kernel, 0.2)
    _, g2 = line_1d(kernel, 0.1)
    p0 = abs(g0[3])
    assert p0 > 10.0
    assert abs(g1[3] - g0[3]) < 1e-12 * p0
    assert np.all(g1[4:6] == 0.0)
    assert g1[1] - g0[1] > 1e-3 * g0[0]    # the wave steepened into shocks
    err1, err2 = abs(g1[2] - g0[2]) / g0[0], abs(g2[2] - g0[2]) / g0[0]
    assert err1 < 1e-4      # measured 5e-6 to 1.3e-5
    assert err1 / err2 > 3.0


# ------------------------------------------------ the support reaches 3h

def pair_force(kernel, r, smoothing="", mirror=None):
    """|force| on the first of two particles r apart (h = 1): the pair
    (or, with mirror, one particle and its image at distance r)."""
    pts = [[5.0, 5.0, 5.0]] if mirror else [[5.0, 5.0, 5.0], [5.0 + r, 5.0, 5.0]]
    x = np.array(pts)
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(boundary="f f f"), x=x, mass=1.0, rho=1.0, e=1.0, h=1.0,
                box=((0, 12), (0, 12), (0, 12)))
    hmax = "hmax 1.5" if smoothing else ""
    lmp.commands_string(f"""
        pair_style magi kernel {kernel} {smoothing}
        pair_coeff 1 1 {hmax} eos ideal/gas 1.4
        fix step all magi/leapfrog
    """)
    if mirror:
        lmp.command(f"fix wall all magi/mirror xhi {5.0 + 0.5 * r}")
    lmp.command("run 0")
    f = np.array(lmp.numpy.extract_atom("f")[:1])[0]
    lmp.close()
    return float(np.linalg.norm(f))


@pytest.mark.parametrize("case", [dict(), dict(smoothing="smoothing density"), dict(mirror=True)],
                         ids=["fixed-h", "variable-h", "mirror"])
def test_quintic_reaches_3h(case):
    # 2.6h: inside the quintic's support only; 3.05h: outside every support
    assert pair_force("quintic", 2.6, **case) > 0.0
    assert pair_force("cubic", 2.6, **case) == 0.0
    assert pair_force("wendland/c4", 2.6, **case) == 0.0
    assert pair_force("quintic", 3.05, **case) == 0.0
    assert pair_force("wendland/c2", 1.9, **case) > 0.0


# ---------------------------------------------------- restart, bad input

def forces_by_id(lmp):
    n = lmp.extract_global("nlocal")
    ids = np.array(lmp.numpy.extract_atom("id")[:n])
    return np.array(lmp.numpy.extract_atom("f")[:n])[np.argsort(ids)]


@pytest.mark.parametrize("kernel", ["quintic", "wendland/c4"])
def test_kernel_survives_restart(kernel, tmp_path):
    """The rates after read_restart are those of the run that wrote it, bit
    for bit (with the cubic instead they differ)."""
    restart = str(tmp_path / "k.restart")
    n = 5
    x = scenes.cubic_lattice((n, n, n), 1.0)
    v = np.zeros_like(x)
    v[:, 0] = 0.1 * np.sin(2 * np.pi * x[:, 1] / n)
    lmp = env.lammps_instance()
    scenes.load(lmp, scenes.header(boundary="p p p"), x=x, mass=1.0, rho=1.0, e=1.0, h=H_EQUAL_N[kernel],
                v=v, box=((0, n), (0, n), (0, n)))
    lmp.commands_string(f"""
        pair_style magi kernel {kernel}
        pair_coeff 1 1 eos ideal/gas 1.4
        fix step all magi/leapfrog
        run 3
        write_restart {restart}
        run 0
    """)
    f_ref = forces_by_id(lmp)
    lmp.close()
    lmp = env.lammps_instance()
    lmp.commands_string(f"""
        read_restart {restart}
        fix step all magi/leapfrog
        run 0
    """)
    f_new = forces_by_id(lmp)
    lmp.close()
    assert np.abs(f_ref).max() > 1e-4
    assert np.array_equal(f_new, f_ref)


def test_unknown_kernel_names_the_value_and_the_choices():
    msg = lammps_error("units lj\npair_style magi kernel foo")
    assert "unknown kernel foo" in msg
    for k in KERNELS:
        assert k in msg
    assert "pair_style magi kernel" in lammps_error("units lj\npair_style magi kernel")
