"""The total-Lagrangian solid's images in mirror planes (fix magi/mirror
clamp and slip planes, src/pair_magi_tl_image.cpp), its quadratic fit
(formulation total fit quadratic, src/physics/tl_quadratic.h) and the
hourglass potential (hgform potential, src/physics/tl_hourglass.h); issue 17.

The quadratic fit's velocity gradient is exact for a quadratic motion at
every particle, corners included; one force evaluation with images keeps
sum f.v + sum m de = 0 (a wall at rest does no work); a half block on a
slip plane moves as the symmetric full block; 2 ranks agree with 1; runs
continue exactly; the reduced clamped beam vibrates at the period of the
linearised model (magisph.analysis.tl_modal, an independent transcription
of the equations), whose spectrum has flutter modes with the projected
hourglass term and none with the potential; the potential's energy error
is of the time step's order; the refused combinations stop with their
names.
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import continuation_runs, lammps_error, serial_and_two_ranks
from magisph import cli, env, io
from magisph.analysis import beam, tl_modal
from test_total_lagrangian import BLOCK, VIBRATE, assert_one_evaluation_balance, block, by_site, owned


def test_quadratic_fit_velocity_gradient_exact_for_a_quadratic_motion(lmp):
    """v = A X + H X X / 2 at t = 0: L = Fdot (F = I) of fit quadratic
    equals the exact gradient at every particle to round-off, corners and
    edges included; the linear fit (the corrected gradient) misses it at
    the surface by more than 1 % of the gradient's size."""
    A = np.array([[0.01, 0.004], [-0.003, 0.006]])
    H = 1e-3 * np.array([[[1.0, 0.5], [0.5, -2.0]], [[-0.7, 1.2], [1.2, 0.4]]])    # H[i] symmetric

    def grad_error(fit):
        inst = env.lammps_instance()
        try:
            block(inst, c0=1e-7, strength="", hg=f"fit {fit}")
            vx = f"{A[0, 0]}*x+{A[0, 1]}*y+0.5*({H[0, 0, 0]}*x*x+2*{H[0, 0, 1]}*x*y+{H[0, 1, 1]}*y*y)"
            vy = f"{A[1, 0]}*x+{A[1, 1]}*y+0.5*({H[1, 0, 0]}*x*x+2*{H[1, 0, 1]}*x*y+{H[1, 1, 1]}*y*y)"
            inst.commands_string(f"""
variable vx atom {vx}
variable vy atom {vy}
velocity all set v_vx v_vy 0.0 units box
fix step all magi/leapfrog cfl 0.3 account no
run 0
""")
            X = owned(inst, "x0")[:, :2]
            L = owned(inst, "vgrad").reshape(-1, 3, 3)[:, :2, :2]
            exact = A[None] + np.einsum("ijk,pk->pij", H, X)
            return np.abs(L - exact).max() / np.abs(exact).max()
        finally:
            inst.close()

    assert grad_error("quadratic") < 1e-12
    assert grad_error("linear") > 1e-2


@pytest.mark.parametrize("hgform", ["projected", "potential"])
def test_energy_identity_with_clamp_and_slip_images(lmp, hgform):
    """One evaluation of a displaced, stressed, moving block on a clamp
    plane (x = 0) and a slip plane (y = 0), fit quadratic, viscosity and
    hourglass on: sum f.v + sum m de = 0 to round-off (the images' forces
    are the real atoms' energy derivative; the heat and the hourglass
    potential's rate are booked); the images push (sum f is the walls'
    force, not zero)."""
    block(lmp, visc="0.5 1.0 0.1", hg=f"hourglass 10 hgform {hgform} fit quadratic")
    assert_one_evaluation_balance(lmp, walls="fix walls all magi/mirror xlo 0.0 clamp ylo 0.0")


@pytest.mark.parametrize("fit,hgform", [("linear", "projected"), ("quadratic", "potential")])
def test_half_block_on_a_slip_plane_moves_as_the_full_block(fit, hgform):
    """A block mirror-symmetric about x = 0 (v_x odd, v_y even in x) and
    its right half on fix magi/mirror xlo 0.0 (slip): after 200 steps of
    the TL solid with viscosity and hourglass control the half block's
    atoms are where the full block's are, to round-off; the step (the
    CFL law of the hourglass stiffness) is the same."""
    def run(half):
        inst = env.lammps_instance()
        try:
            lo = 0 if half else -6
            inst.commands_string(BLOCK.format(nx=6, ny=6, h=1.3, visc="0.5 1.0 0.1",
                                              hg=f"hourglass 10 hgform {hgform} fit {fit}",
                                              c0=1.0, strength="strength elastic shear 0.5", skin=0.4)
                                 .replace("region box block 0 {nx}".format(nx=6), f"region box block {lo} 6"))
            inst.commands_string(f"""
{"fix m all magi/mirror xlo 0.0" if half else ""}
variable vx atom 0.02*sin(PI*x/6.0)*cos(PI*y/6.0)
variable vy atom 0.01*cos(PI*x/12.0)
velocity all set v_vx v_vy 0.0 units box
fix step all magi/leapfrog cfl 0.3 account no
run 200
""")
            x0, x = owned(inst, "x0"), owned(inst, "x")
            keep = x0[:, 0] > 0
            order = np.lexsort((x0[keep, 1], x0[keep, 0]))
            return x[keep][order], inst.get_thermo("time")
        finally:
            inst.close()

    (xh, th), (xf, tf) = run(True), run(False)
    assert abs(th - tf) < 1e-12 * tf
    assert np.abs(xh - xf).max() < 1e-12
    assert np.abs(xf - np.round(xf - 0.5) - 0.5).max() > 1e-3    # it moved


CLAMPED = BLOCK.format(nx=12, ny=6, h=1.3, visc="0.5 1.0 0.1", hg="hourglass 10 hgform potential fit quadratic", c0=1.0,
                       strength="strength elastic shear 0.5", skin=0.4) + """
fix walls all magi/mirror xlo 0.0 clamp
"""


def test_two_ranks_agree_with_one_on_a_clamp(tmp_path):
    """The clamped block (images of ghosts near the cut, the reactions sent
    back by reverse communication) on 1 and 2 ranks: the same to
    round-off."""
    script = CLAMPED.replace("boundary s s p", "boundary s s p\nprocessors * 1 1") + VIBRATE.format(cfl=0.3) + """
compute r all property/atom x0x x0y
run 300
write_dump all custom final.dump c_r[1] c_r[2] x y vx vy modify format float %.17g
"""

    one, two, _ = serial_and_two_ranks(script, tmp_path, "final.dump", by_site)
    assert np.array_equal(one[:, :2], two[:, :2])
    assert np.abs(one[:, 2:4] - two[:, 2:4]).max() < 1e-12
    assert np.abs(one[:, 4:] - two[:, 4:]).max() < 1e-11 * np.abs(one[:, 4:]).max()
    assert np.abs(one[:, 4:]).max() > 1e-3


def test_clamped_strip_periodic_along_the_plane_stays_uniform(lmp):
    """A strip periodic in y on a clamp plane at x = 0, moving in a mode
    that does not depend on y: after 300 steps every row of atoms has the
    same displacement to round-off. The images of periodic ghosts need the
    reference of their own periodic copy (before, the strip inverted:
    det F < 0)."""
    lmp.commands_string(BLOCK.format(nx=10, ny=6, h=1.3, visc="0.5 1.0 0.1",
                                     hg="hourglass 10 hgform potential fit quadratic", c0=1.0,
                                     strength="strength elastic shear 0.5", skin=0.4)
                        .replace("boundary s s p", "boundary s p p"))
    lmp.commands_string("""
fix walls all magi/mirror xlo 0.0 clamp
variable vx atom 0.01*sin(PI*x/20.0)
variable vy atom 0.02*sin(PI*x/20.0)
velocity all set v_vx v_vy 0.0 units box
fix step all magi/leapfrog cfl 0.3 account no
run 300
""")
    x0, x = owned(lmp, "x0"), owned(lmp, "x")
    u = x - x0
    u[:, 1] -= np.round(u[:, 1] / 6.0) * 6.0          # the periodic wrap in y
    cols = {}
    for xi, ui in zip(x0[:, 0], u):
        cols.setdefault(round(xi, 6), []).append(ui)
    assert max(np.ptp(np.array(c), axis=0).max() for c in cols.values()) < 1e-12
    assert np.abs(u).max() > 0.05


def test_continuation_exact_on_a_clamp(lmp, tmp_path):
    """run N + run N = run 2N, and read_restart then run N (the fit and
    the hourglass form in the pair's settings, the plane from the input's
    fix magi/mirror)."""
    def setup(inst):
        inst.commands_string(CLAMPED)
        inst.commands_string(VIBRATE.format(cfl=0.3))

    def final(inst):
        return np.hstack([owned(inst, "x"), owned(inst, "v"), owned(inst, "rho")[:, None], owned(inst, "s")])

    ref, split, restarted, natoms = continuation_runs(
        lmp, setup, final, tmp_path / "clamp.restart",
        "fix walls all magi/mirror xlo 0.0 clamp\nfix step all magi/leapfrog cfl 0.3 account no")
    assert natoms == 72
    scale = np.abs(ref).max(axis=0) + 1e-300
    assert np.abs(split - ref).max(axis=0).max() < 1e-13 * scale.max()
    assert (np.abs(restarted - ref) / scale).max() < 1e-12


@pytest.mark.parametrize("fit,hgform", [("linear", "projected"), ("quadratic", "potential")])
def test_reduced_clamped_beam_period_is_the_linearised_models(tmp_path, fit, hgform):
    """examples/beam at N = 5 on a clamp plane, viscosity off, 1.2 periods:
    the first-mode period from the tip's zero crossings is the lowest
    eigenperiod of the linearised TL model of the same particles to 0.1 %
    (measured 0.01 % over 2 periods; the fits differ by 2.6 %, hourglass
    10 -> 11 moves it 1 %); the total energy within 2e-5 of the initial
    kinetic energy (the hourglass terms' drift, third order in dt: 4.9e-6
    (projected) and 1.2e-5 (potential, 1.5e-6 at cfl 0.15) over 2
    periods); no pairing."""
    out = tmp_path / fit
    over = {"N": "5", "periods": "1.2", "nframes": "4", "root": "mirror", "visc": "off",
            "formulation": f"total hourglass 10 hgform {hgform} fit {fit}"}
    cli.run("beam", out, 1, over, quiet=True)
    v = cli.default_vars(env.examples_dir() / "beam" / "in.beam")
    v.update(over)
    m = beam.metrics(io.read_thermo(out / "log.beam.lammps"), [], v)
    model = tl_modal.beam_periods(5, fit=fit, root="mirror", hourglass=10.0, hgform=hgform)[0]
    assert abs(m["period"] / model - 1.0) < 1e-3
    assert m["energy_error_max"] < 2e-5
    assert m["closest_pair_min"] > 0.9


def test_projected_hourglass_flutters_the_potential_does_not():
    """The linearised beam (N = 5, clamp plane, fit quadratic, hourglass
    10): with TL.7 (projected) its stiffness is not symmetric and some
    modes grow, at 0.043 per time unit (the inviscid run of in.beam stops
    after 0.6 periods); with TLH (potential) it is symmetric and every
    frequency is real."""
    for form, grows in (("projected", True), ("potential", False)):
        K, m = tl_modal.beam_stiffness(5, fit="quadratic", root="mirror", hourglass=10.0, hgform=form)
        A = (K / m).toarray()
        growth = np.abs(np.sqrt(np.linalg.eigvals(A).astype(complex)).imag).max()
        asym = np.abs(A - A.T).max() / np.abs(A).max()
        if grows:
            assert growth > 0.01 and asym > 1e-3
        else:
            assert growth < 1e-6 and asym < 1e-12


def test_potential_energy_error_of_the_time_step():
    """The free vibrating block of test_total_lagrangian with the hourglass
    potential and the quadratic fit, viscosity off: momentum to round-off,
    the total energy (the potential booked in e) within the time step's
    error, falling at least 4x per halving of the step (measured 1.7e-3,
    2.9e-4, 5.8e-5 at cfl 0.3, 0.15, 0.075; the projected form 3.8e-3,
    5.2e-4, 7.8e-5)."""
    from test_total_lagrangian import energy_drift

    e1, dp1, _ = energy_drift(0.3, hg="hourglass 10 hgform potential fit quadratic")
    e2, dp2, _ = energy_drift(0.15, hg="hourglass 10 hgform potential fit quadratic")
    assert e1 < 3e-3 and e2 < 5e-4
    assert e1 / e2 > 4.0
    assert max(dp1, dp2) < 1e-14


def test_refusals():
    base = BLOCK.format(nx=4, ny=4, h=1.3, visc="off", hg="", c0=1.0, strength="strength elastic shear 0.5",
                        skin=0.4)
    run = "fix step all magi/leapfrog cfl 0.3 account no\nrun 0\n"
    upd = base.replace("formulation total", "formulation updated")
    assert "clamp plane xlo needs pair_style magi formulation total" in lammps_error(
        upd + "fix m all magi/mirror xlo 0.0 clamp\n" + run)
    assert "a clamp plane cannot move (vel 0.1)" in lammps_error(base + "fix m all magi/mirror xlo 0.0 vel 0.1 clamp\n")
    assert "formulation total: a moving plane of fix magi/mirror (vel 0.1)" in lammps_error(
        base + "fix m all magi/mirror xlo 0.0 vel 0.1\n" + run)
    assert "fit is an option of formulation total" in lammps_error(
        base.replace("formulation total", "formulation updated fit quadratic"))
    assert "fit cubic: use linear or quadratic" in lammps_error(
        base.replace("formulation total", "formulation total fit cubic"))
    assert "hgform smooth: use projected or potential" in lammps_error(
        base.replace("formulation total", "formulation total hourglass 1 hgform smooth"))
    assert "hgform is an option of formulation total" in lammps_error(
        base.replace("formulation total", "formulation updated hgform potential"))
    assert "fit given twice" in lammps_error(
        base.replace("formulation total", "formulation total fit linear fit quadratic"))
    # two rows of particles do not span y^2
    thin = BLOCK.format(nx=6, ny=2, h=1.3, visc="off", hg="fit quadratic", c0=1.0, strength="", skin=0.4)
    msg = lammps_error(thin + run)
    assert "fit quadratic: atom" in msg and "do not span the quadratic fields" in msg
