"""The beam's elastic reference by finite elements (magisph.analysis.beam_fe).

The element matrices have the rigid-body modes of the element and its
mass; the free-free beam's eigenvalue converges at the fourth power of the
element size (quadratic elements, a smooth field) to Euler-Bernoulli's for
a slender beam; the clamped beam's at a power near 1.4 (the clamp's
corners are singular), to Euler-Bernoulli's for a slender beam and to
+0.64 % on its period at L/T = 10 (the examples' reference).
"""

from __future__ import annotations

import numpy as np

from magisph.analysis import beam, beam_fe

K, G, RHO = 1.0, 0.5, 1.0


def test_element_matrices_rigid_modes_and_mass():
    for dim in (2, 3):
        size = (0.3, 0.2, 0.25)[:dim]
        ke, me = beam_fe.element_matrices(size, K - 2 * G / 3, G, RHO)
        ev = np.linalg.eigvalsh(ke)
        rigid = 3 if dim == 2 else 6
        assert np.all(np.abs(ev[:rigid]) < 1e-12 * ev[-1]) and ev[rigid] > 1e-6 * ev[-1]
        assert abs(me.sum() - RHO * np.prod(size)) < 1e-14


def test_free_free_beam_converges_at_the_fourth_power_to_euler_bernoulli():
    """L/T = 10 on 1, 2, 4 elements per thickness: differences fall by
    more than 12 (2^4 = 16; measured 15.1); at L/T = 200 (1 per
    thickness) the first free-free mode is Euler-Bernoulli's (beta L =
    4.7300) to 0.05 % (at L/T = 50 it is -0.15 %: shear and rotary inertia,
    about (beta T/L)^2 as for the clamped beam)."""
    ws = [beam_fe.beam_omegas(10.0, 1.0, K, G, RHO, 2, nx=10 * n, ny=n, clamped=False)[0] for n in (1, 2, 4)]
    assert (ws[0] - ws[1]) / (ws[1] - ws[2]) > 12.0
    c = beam.elastic_constants(K, G)
    I, A = beam.section(1.0, 2)
    w_eb = beam.euler_bernoulli_omega(c["E_plane_strain"], I, RHO, A, 200.0, beta=4.730040744862704)
    w = beam_fe.beam_omegas(200.0, 1.0, K, G, RHO, 2, nx=200, ny=1, clamped=False)[0]
    assert abs(w / w_eb - 1.0) < 5e-4


def test_clamped_beam_singular_convergence_and_reference():
    """The clamped beam converges at a power between 1.2 and 1.7 (measured
    1.46, 1.40); slender (L/T = 50) it is Euler-Bernoulli's to 0.1 %
    (measured +0.025 % on 2 elements per thickness); at L/T = 10 the
    extrapolated period is Euler-Bernoulli's +0.64 % (the clamp holds the
    section; Timoshenko's +0.84 % misses it), uncertain to 1e-4."""
    r = beam_fe.omega_extrapolated(10.0, 1.0, K, G, RHO, 2)
    assert 1.2 < r["order"] < 1.7
    th = beam.theory(K, G, RHO, 1.0, 10.0, 2)
    assert abs(th["period_elastic"] / th["period_eb"] - 1.00643) < 2e-4
    assert r["fe_error"] < 1e-4
    c = beam.elastic_constants(K, G)
    I, A = beam.section(1.0, 2)
    w_eb = beam.euler_bernoulli_omega(c["E_plane_strain"], I, RHO, A, 50.0)
    w = beam_fe.beam_omegas(50.0, 1.0, K, G, RHO, 2, nx=100, ny=2)[0]
    assert abs(w / w_eb - 1.0) < 1e-3
