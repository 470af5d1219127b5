"""Property-based test (hypothesis): random valid parameter sets (EOS and
its constants, strength, viscosity, density form, h/dx, CFL factor, scheme,
wall heating, activity) run a few steps of a disturbed periodic block
without a crash, a non-finite value or a non-positive density or sound
speed, and conserve momentum to round-off."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from magisph import env
from magisph.atom import extract_atom

import scenes

def NONNEG(hi):
    """0, or a value well inside [0.01, hi] (no denormals: LAMMPS rejects
    them as out of range, which is right but not what this test is about)"""
    return st.one_of(st.just(0.0), st.floats(0.01, hi))


EOS = st.one_of(
    st.builds(lambda g: f"eos ideal/gas {g:.4g}", st.floats(1.05, 3.0)),
    st.builds(lambda r, c, s, g: f"eos mie/gruneisen rho0 {r:.4g} c0 {c:.4g} s {s:.4g} gamma {g:.4g}",
              st.floats(0.5, 10.0), st.floats(0.5, 6.0), st.floats(1.0, 2.0), NONNEG(2.5)),
    st.builds(lambda r, c: f"eos linear rho0 {r:.4g} c0 {c:.4g}", st.floats(0.5, 10.0), st.floats(0.5, 6.0)),
)
STRENGTH = st.one_of(
    st.just(""),
    st.builds(lambda g: f"strength elastic shear {g:.4g}", st.floats(0.01, 2.0)),
    st.builds(lambda g, y: f"strength elastic/plastic shear {g:.4g} yield {y:.4g}",
              st.floats(0.01, 2.0), st.floats(0.001, 0.5)),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(eos=EOS, strength=STRENGTH,
       visc=st.one_of(st.just("viscosity off"),
                      st.builds(lambda a, b: f"viscosity {a:.3g} {b:.3g} 0.1", NONNEG(2.0), NONNEG(3.0))),
       density=st.sampled_from(["continuity", "continuity/volume", "summation"]),
       hfac=st.floats(1.2, 2.5), cfl=st.floats(0.05, 0.5),
       scheme=st.sampled_from(["centred", "report"]),
       wallheat=st.sampled_from(["", "wallheat 0.5 1.0"]),
       activity=st.sampled_from(["", "activity on", "activity on threshold 1e-6"]),
       amp=st.one_of(st.just(0.0), st.floats(1e-4, 0.2)), seed=st.integers(0, 2**31 - 1))
def test_random_valid_parameters_run(eos, strength, visc, density, hfac, cfl, scheme, wallheat, activity, amp,
                                     seed):
    rng = np.random.default_rng(seed)
    n = 5
    g = np.arange(n) + 0.5
    x = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3)
    rho0 = 1.0
    if "rho0" in eos:
        rho0 = float(eos.split("rho0 ")[1].split()[0])
    # velocities up to amp times a unit sound speed, density within 1 %
    v = amp * rng.uniform(-1.0, 1.0, x.shape)
    v -= v.mean(axis=0)
    rho = rho0 * (1.0 + 0.01 * rng.uniform(-1.0, 1.0, len(x)))
    lmp = env.lammps_instance()
    try:
        scenes.load(lmp, scenes.header(boundary="p p p"), x=x, mass=rho0, rho=rho, e=1.0, h=hfac, v=v,
                    box=((0, n), (0, n), (0, n)))
        lmp.commands_string(f"""
            pair_style magi density {density} {visc} {wallheat}
            pair_coeff 1 1 {eos} {strength}
            fix step all magi/leapfrog cfl {cfl} scheme {scheme} {activity} account no
            compute g all magi/global
            thermo_style custom step c_g[4] c_g[5] c_g[6]
            run 0
        """)
        p0 = np.array([lmp.extract_compute("g", 0, 1)[k] for k in (3, 4, 5)])
        lmp.command("run 10")
        p1 = np.array([lmp.extract_compute("g", 0, 1)[k] for k in (3, 4, 5)])
        xs = lmp.numpy.extract_atom("x")[: len(x)]
        vs = lmp.numpy.extract_atom("v")[: len(x)]
        r = extract_atom(lmp, "rho")
        e = extract_atom(lmp, "e")
        c = extract_atom(lmp, "cs")
        assert np.all(np.isfinite(xs)) and np.all(np.isfinite(vs))
        assert np.all(np.isfinite(r)) and np.all(np.isfinite(e)) and np.all(np.isfinite(c))
        assert np.all(r > 0.0)
        assert np.all(c >= 0.0)
        # momentum: pair forces are antisymmetric, the box periodic, so the
        # total changes by round-off only. Round-off of a sum of pair forces
        # scales with the pair forces, not with the velocities they leave
        # (a uniform lattice under pressure: forces of order m P/(rho h) per
        # atom that cancel): the scale is the larger of the momentum and the
        # pressure impulse over the run
        t_run = lmp.extract_global("atime") + (lmp.extract_global("ntimestep") - lmp.extract_global("atimestep")) \
            * lmp.extract_global("dt")
        p_atom, h_atom = extract_atom(lmp, "p"), extract_atom(lmp, "h")
        impulse = t_run * np.sum(rho0 * np.abs(p_atom) / (r * h_atom))
        mv = np.abs(vs).sum() * rho0
        assert np.all(np.abs(p1 - p0) < 1e-12 * max(mv, impulse, 1.0)), (p1 - p0, mv, impulse)
    finally:
        lmp.close()
