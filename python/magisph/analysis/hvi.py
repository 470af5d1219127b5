"""Hypervelocity impact (report Figure 3): a copper disk, 11.18 mm x 3.45 mm,
on a 2.87 mm aluminium bumper at 5.55 km/s (Piekutowski's test, Int. J.
Impact Engng 10, 453, 1990). Units: mm, microsecond, mg, so density g/cc,
velocity km/s, stress GPa, specific energy MJ/kg.

References the run is measured against:

* the 1-D impedance match of the two Hugoniots (planar impact, valid on the
  axis until the release from the disk's edge arrives): interface particle
  velocity and shock pressure; the shock breakout time at the bumper's rear
  face; the free-surface velocity after breakout (about 2 up of the bumper,
  the Riemann integral along the Hugoniot taken as the release isentrope,
  or, exactly for the solver's EOS with the run's gamma, the Riemann
  integral along that EOS's own isentrope: solver_eos, release_velocity);
* conservation: z-momentum to round-off, total energy to time-integration
  error;
* a momentum estimate of the debris cloud's mean velocity (projectile plus
  the bumper plug of its own diameter, moving together).

The Hugoniots are evaluated in two forms: the linear Us = C0 + S up of the
report ("linear"), and the cubic P_H(eta) that the solver's Mie-Gruneisen
EOS uses as its reference curve ("poly", eq. 32), which is what the solver
can reproduce at best.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

# The report's Hugoniots, shear moduli and yield stresses; densities and
# Gruneisen gammas (not printed in the report) from Steinberg (1996),
# UCRL-MA-106439. The default run uses Gamma0 = 0: with these gammas the
# 3-D quarter fails (examples/hvi/README.md).
MATERIALS = {
    "Cu": {"rho0": 8.93, "c0": 3.9, "s": 1.5, "gamma": 2.02, "G": 46.0, "Y0": 0.45},
    "Al": {"rho0": 2.70, "c0": 5.3, "s": 1.5, "gamma": 1.97, "G": 25.0, "Y0": 0.55},
}
V0, R_DISK, H_DISK, T_BUMPER = 5.55, 5.59, 3.45, 2.87
CU, AL = 1, 2          # atom types of in.hvi


# ---------------------------------------------------------------- Hugoniots

def bisect(f, lo: float, hi: float, n: int = 200) -> float:
    """Root of f in [lo, hi] (f(lo), f(hi) of opposite signs)."""
    flo = f(lo)
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return 0.5 * (lo + hi)


def poly_hugoniot(eta, rho0: float, c0: float, s: float):
    """The solver's reference curve P_H = a0 eta + b0 eta^2 + c0 eta^3
    (eta = rho/rho0 - 1 > 0), the linear Hugoniot to third order in eta."""
    a0 = rho0 * c0 * c0
    b0 = a0 * (1.0 + 2.0 * (s - 1.0))
    cc = a0 * (2.0 * (s - 1.0) + 3.0 * (s - 1.0) ** 2)
    eta = np.asarray(eta, dtype=float)
    return eta * (a0 + eta * (b0 + cc * eta))


def hugoniot_pressure(up: float, mat: dict, form: str = "linear") -> float:
    """Shock pressure at particle velocity up (material initially at rest).
    linear: P = rho0 (C0 + S up) up. poly: the state on P = P_H(eta) that
    satisfies the jump conditions, up^2 = P (1/rho0 - 1/rho)."""
    rho0, c0, s = mat["rho0"], mat["c0"], mat["s"]
    if form == "linear":
        return rho0 * (c0 + s * up) * up
    if up <= 0.0:
        return 0.0
    eta = bisect(lambda e: float(poly_hugoniot(e, rho0, c0, s)) * e / ((1.0 + e) * rho0) - up * up,
                 1e-12, 3.0)
    return float(poly_hugoniot(eta, rho0, c0, s))


def compression(up: float, mat: dict, form: str = "linear") -> float:
    """eta = rho/rho0 - 1 behind the shock: 1 - rho0/rho = up/Us."""
    if up <= 0.0:
        return 0.0
    us = hugoniot_pressure(up, mat, form) / (mat["rho0"] * up)   # P = rho0 Us up
    x = up / us
    return x / (1.0 - x)


def impedance_match(v0: float = V0, proj: dict = None, target: dict = None, form: str = "linear") -> dict:
    """Planar impact of proj (moving at v0) on target at rest: the interface
    particle velocity u (target frame), the shock pressure, both shock speeds
    and compressions, and the time the target's shock reaches a rear face
    T_BUMPER behind the impact face."""
    proj = proj or MATERIALS["Cu"]
    target = target or MATERIALS["Al"]
    u = bisect(lambda u: hugoniot_pressure(u, target, form) - hugoniot_pressure(v0 - u, proj, form),
               1e-9, v0 - 1e-9)
    p = hugoniot_pressure(u, target, form)
    us_t = p / (target["rho0"] * u)
    us_p = p / (proj["rho0"] * (v0 - u))
    return {"u": u, "P": p, "Us_target": us_t, "Us_proj": us_p,
            "eta_target": compression(u, target, form), "eta_proj": compression(v0 - u, proj, form),
            "t_breakout": T_BUMPER / us_t}


def free_surface_velocity(u: float, mat: dict, form: str = "linear", n: int = 4000) -> float:
    """Velocity of a free surface after a shock of particle velocity u
    breaks out: u + the integral of c/rho drho from rho0 to the shocked
    density along the Hugoniot taken as the release isentrope (exact, but
    for strength, for the solver's curve with Gamma0 = 0, where the EOS is
    P = P_H(rho); the 'free-surface approximation' 2u takes the release as
    the mirror of the shock)."""
    eta_h = compression(u, mat, form)
    eta = np.linspace(0.0, eta_h, n)
    rho0 = mat["rho0"]
    if form == "linear":
        x = eta / (1.0 + eta)
        p = rho0 * mat["c0"] ** 2 * x / (1.0 - mat["s"] * x) ** 2
    else:
        p = poly_hugoniot(eta, rho0, mat["c0"], mat["s"])
    dp_deta = np.gradient(p, eta)
    c = np.sqrt(np.maximum(dp_deta / rho0, 0.0))
    # drho/rho = deta/(1 + eta)
    f = c / (1.0 + eta)
    return u + float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(eta)))


def solver_eos(rho: float, e: float, mat: dict, gamma: float):
    """Pressure and squared sound speed of the solver's Mie-Gruneisen EOS
    (src/physics/eos.cpp, strength left out), the material's rho0, C0, S and
    the Gruneisen gamma given:

    * eta = rho/rho0 - 1 > 0: P = P_H(eta) (1 - gamma eta / (2 (1 + eta)))
      + gamma rho0 e, with the cubic P_H of poly_hugoniot: P = P_H exactly
      on the Hugoniot (e = e_H = P_H eta / (2 rho0 (1 + eta)));
    * eta <= 0 (expanded): P = rho0 C0^2 eta + gamma rho0 x (2 - x) e with
      x = rho/rho0 (Steinberg's cold curve; the thermal pressure falls with
      the density, P and c continuous at rho0).

    c^2 = dP/drho at fixed e + (P/rho^2) dP/de at fixed rho, the isentropic
    derivative, as the solver computes it."""
    rho0, c0, s = mat["rho0"], mat["c0"], mat["s"]
    a0 = rho0 * c0 * c0
    eta = rho / rho0 - 1.0
    if eta > 0.0:
        b0 = a0 * (1.0 + 2.0 * (s - 1.0))
        cc = a0 * (2.0 * (s - 1.0) + 3.0 * (s - 1.0) ** 2)
        ph = eta * (a0 + eta * (b0 + cc * eta))
        dph = a0 + eta * (2.0 * b0 + 3.0 * cc * eta)
        f = 1.0 - 0.5 * gamma * eta / (1.0 + eta)
        df = -0.5 * gamma / (1.0 + eta) ** 2
        p = ph * f + gamma * rho0 * e
        dpdrho = (dph * f + ph * df) / rho0
        dpde = gamma * rho0
    else:
        x = 1.0 + eta
        dpde = gamma * rho0 * x * (2.0 - x)
        p = a0 * eta + dpde * e
        dpdrho = a0 / rho0 + gamma * e * (2.0 - 2.0 * x)
    return p, dpdrho + p / (rho * rho) * dpde


def release_velocity(u: float, mat: dict, gamma: float, n: int = 1000) -> float:
    """Free-surface velocity of the solver's EOS: a shock of particle
    velocity u (on the cubic P_H, specific energy e_H = u^2 / 2) breaks out
    and the material releases along its own isentrope, de = P drho / rho^2,
    to P = 0; the surface moves at u + the integral of c/rho drho along it
    (the Riemann invariant of a simple rarefaction). With gamma = 0 the
    isentrope is P = P_H(rho) and this equals free_surface_velocity(u, mat,
    "poly"); with gamma > 0 the shocked material is hotter than the cold
    curve, ends at P = 0 below rho0 (expanded) and moves faster. RK4 in rho
    with n steps from the shocked density down to half of it; the last step
    is cut where P crosses zero (linear interpolation)."""
    rho0 = mat["rho0"]
    rho = rho0 * (1.0 + compression(u, mat, "poly"))
    e = 0.5 * u * u
    drho = -0.5 * rho / n

    def dedrho(r, en):
        return solver_eos(r, en, mat, gamma)[0] / (r * r)

    def integrand(r, en):
        return np.sqrt(max(solver_eos(r, en, mat, gamma)[1], 0.0)) / r

    total = 0.0
    p, _ = solver_eos(rho, e, mat, gamma)
    for _ in range(n):
        k1 = dedrho(rho, e)
        k2 = dedrho(rho + 0.5 * drho, e + 0.5 * drho * k1)
        k3 = dedrho(rho + 0.5 * drho, e + 0.5 * drho * k2)
        k4 = dedrho(rho + drho, e + drho * k3)
        e_new = e + drho * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0
        p_new, _ = solver_eos(rho + drho, e_new, mat, gamma)
        frac = 1.0 if p_new > 0.0 else p / (p - p_new)
        # trapezoidal rule for the Riemann integral over the (partial) step
        total += -0.5 * frac * drho * (integrand(rho, e) + integrand(rho + frac * drho, e + frac * (e_new - e)))
        if p_new <= 0.0:
            return u + total
        rho, e, p = rho + drho, e_new, p_new
    raise ValueError("release_velocity: P did not reach zero within half the shocked density")


def plug_velocity(v0: float = V0) -> float:
    """Mean velocity of the projectile and the bumper plug of its own
    diameter moving together (momentum conservation): a rough estimate of
    the centre-of-mass velocity of the debris (more bumper than the disk's
    footprint can join the cloud, which lowers it)."""
    m_p = MATERIALS["Cu"]["rho0"] * H_DISK
    m_b = MATERIALS["Al"]["rho0"] * T_BUMPER
    return m_p * v0 / (m_p + m_b)


def references(v0: float = V0, gamma_al: float = 0.0) -> dict:
    """Every analytic reference of the case, in both Hugoniot forms. The
    solver's EOS is exact on its cubic Hugoniot for any gamma, so the
    impedance match does not depend on the gammas; the bumper's release
    does: "u_free_surface_eos" is the release along the isentrope of the
    solver's EOS with the run's aluminium gamma (release_velocity)."""
    out = {}
    for form in ("linear", "poly"):
        im = impedance_match(v0, form=form)
        out[form] = dict(im, u_free_surface=free_surface_velocity(im["u"], MATERIALS["Al"], form),
                         u_free_surface_2u=2.0 * im["u"])
    out["poly"]["u_free_surface_eos"] = release_velocity(out["poly"]["u"], MATERIALS["Al"], gamma_al)
    out["gamma_al"] = gamma_al
    out["plug_velocity"] = plug_velocity(v0)
    out["v0"] = v0
    return out


# ---------------------------------------------------------------- particle metrics

def hole_radius(r_now, r_ref, dr: float, fill: float = 0.5, run: int = 4) -> float:
    """Radius of the hole in the bumper.

    r_now: radial distances of the aluminium particles now within the band
    around the bumper's original plane; r_ref: those of the bumper at t = 0.
    Per annulus of width dr the fill fraction n_now / n_ref is the share of
    the original plate still there. The hole ends at the first annulus from
    the axis that starts `run` consecutive annuli with fill >= `fill` (so that
    a stray fragment inside the hole does not end it); the radius is
    interpolated linearly between that annulus and the one inside it. Only
    annuli wholly inside the original plate are used."""
    r_now, r_ref = np.asarray(r_now, float), np.asarray(r_ref, float)
    edges = np.arange(0.0, r_ref.max() - dr + 1e-12, dr)
    if edges.size < 2:
        return float("nan")
    n_ref, _ = np.histogram(r_ref, edges)
    n_now, _ = np.histogram(r_now, edges)
    f = n_now / np.maximum(n_ref, 1)
    ok = f >= fill
    centres = 0.5 * (edges[1:] + edges[:-1])
    for k in range(len(ok) - run + 1):
        if ok[k:k + run].all():
            if k == 0:
                return 0.0
            # fill crosses the threshold between centres k-1 and k
            frac = (fill - f[k - 1]) / (f[k] - f[k - 1])
            return float(centres[k - 1] + frac * dr)
    return float("nan")


def extent(z, r, q: float = 0.005) -> dict:
    """Axial and radial extent of a set of particles (the cloud moves in -z):
    front and rear z, outer radius, each both as the extreme particle and as
    the quantile that leaves out a fraction q of the particles (stray single
    particles do not set it)."""
    z, r = np.asarray(z, float), np.asarray(r, float)
    if z.size == 0:
        nan = float("nan")
        return {"front": nan, "rear": nan, "radius": nan, "front_max": nan, "rear_max": nan, "radius_max": nan}
    return {"front": float(np.quantile(z, q)), "rear": float(np.quantile(z, 1.0 - q)),
            "radius": float(np.quantile(r, 1.0 - q)),
            "front_max": float(z.min()), "rear_max": float(z.max()), "radius_max": float(r.max())}


DEBRIS_SPEED = 1.0     # km/s: aluminium moving faster than this along the axis is debris


def frame_metrics(x, v, types, r_ref_band, dx: float, q: float = 0.005, masses=None) -> dict:
    """Metrics of one frame (quarter domain, axis z, bumper at -T_BUMPER < z < 0
    originally). Debris aluminium: behind the bumper's original rear face and
    moving along the impact faster than DEBRIS_SPEED (so the bumper's shocked
    rear layer joins the cloud as it breaks out, and the slow lip of the hole
    does not). The band for the hole: -2 T_BUMPER < z < T_BUMPER. With
    masses (per particle), also the cloud's centre-of-mass velocity."""
    x, v, types = np.asarray(x, float), np.asarray(v, float), np.asarray(types)
    r = np.hypot(x[:, 0], x[:, 1])
    z = x[:, 2]
    cu = types == CU
    al = types == AL
    debris_al = al & (z < -T_BUMPER) & (-v[:, 2] > DEBRIS_SPEED)
    band = al & (z > -2.0 * T_BUMPER) & (z < T_BUMPER)
    m = {"cu": extent(z[cu], r[cu], q), "al": extent(z[debris_al], r[debris_al], q)}
    m["al"]["fraction"] = float(debris_al.sum() / max(al.sum(), 1))
    cloud = cu | debris_al
    m["cloud"] = extent(z[cloud], r[cloud], q)
    m["hole_diameter"] = 2.0 * hole_radius(r[band], r_ref_band, dx)
    speed = -v[:, 2]
    m["v_fastest"] = float(speed.max())
    m["v_fast_q"] = float(np.quantile(speed, 1.0 - q))
    m["cu"]["vz_mean"] = float(speed[cu].mean())
    m["al"]["vz_mean"] = float(speed[debris_al].mean()) if debris_al.any() else float("nan")
    if masses is not None:
        w = np.asarray(masses, float)[cloud]
        m["cloud"]["vz_mean"] = float(np.sum(w * speed[cloud]) / np.sum(w))
        m["cloud"]["mass"] = float(np.sum(w))
    return m


def particle_masses(types, dx: float) -> np.ndarray:
    """Masses of in.hvi's particles: rho0 dx^2 dz, dz the layer spacing that
    fits whole layers into each thickness."""
    dz_cu = H_DISK / round(H_DISK / dx)
    dz_al = T_BUMPER / round(T_BUMPER / dx)
    return np.where(np.asarray(types) == CU, MATERIALS["Cu"]["rho0"] * dx * dx * dz_cu,
                    MATERIALS["Al"]["rho0"] * dx * dx * dz_al)


def front_velocity(t, front, t_from: float) -> float:
    """Leading-edge speed: least-squares slope of -front(t) for t >= t_from."""
    t, front = np.asarray(t, float), np.asarray(front, float)
    sel = (t >= t_from) & np.isfinite(front)
    if sel.sum() < 2:
        return float("nan")
    return float(-np.polyfit(t[sel], front[sel], 1)[0])


# ---------------------------------------------------------------- reading

HISTORY_COLUMNS = ("step", "t", "ke", "ie", "etot", "px", "py", "pz", "mass",
                   "vz_cuface", "vz_alface", "vz_alrear", "p_cuslab", "p_alslab")


def read_history(path) -> dict:
    """The per-step file of fix ave/time in in.hvi (columns HISTORY_COLUMNS)."""
    a = np.loadtxt(path, comments="#", ndmin=2)
    return {name: a[:, k] for k, name in enumerate(HISTORY_COLUMNS[:a.shape[1]])}


DUMP_COLUMNS = ("c_q[1]", "c_q[2]", "c_m[1]", "c_m[2]")
DUMP_NAMES = ("rho", "e", "p", "epsp")


def read_frames(path):
    """Every frame of a custom dump of in.hvi, read with MDAnalysis: a list of
    dicts with step, x, v, id, type and the extra columns by name.
    MDAnalysis moves the box's lower corner to the origin; the shrink-wrapped
    box of this case does not start at 0, so the corner is added back."""
    import warnings

    import MDAnalysis as mda

    from ..cli import box_lower_corners

    lows = np.array(box_lower_corners(path))

    with warnings.catch_warnings():
        # a dump has no masses or time unit; neither is used here
        warnings.simplefilter("ignore", UserWarning)
        u = mda.Universe(str(path), format="LAMMPSDUMP", additional_columns=list(DUMP_COLUMNS),
                         lammps_coordinate_convention="unscaled")
        ids = np.array(u.atoms.ids, dtype=int)
        types = np.array(u.atoms.types, dtype=int)
        frames = []
        for k, ts in enumerate(u.trajectory):
            f = {"step": int(ts.data["step"]), "x": np.array(ts.positions, dtype=float) + lows[k],
                 "v": np.array(ts.velocities, dtype=float), "id": ids, "type": types}
            for col, name in zip(DUMP_COLUMNS, DUMP_NAMES):
                f[name] = np.array(ts.data[col], dtype=float)
            frames.append(f)
    return frames


def window_mean(t, y, t0: float, t1: float) -> float:
    sel = (np.asarray(t) >= t0) & (np.asarray(t) <= t1)
    return float(np.mean(np.asarray(y)[sel])) if sel.any() else float("nan")


def early_time(hist: dict, refs: dict) -> dict:
    """The on-axis gauges of in.hvi against the 1-D impedance match.

    u_interface: mean velocity of the copper and the aluminium contact
    layers, averaged from 0.1 us (after the contact transient) to the shock
    breakout at the bumper's rear; p_interface: mean pressure of the 1 mm of
    each material next to the contact, from 0.15 us (when the shock has
    passed that millimetre, smeared over about 2h) to breakout;
    u_free_surface: the bumper's rear layer from 0.03 us after breakout for
    0.2 us (its velocity rings about the free-surface value with a period of
    about 0.1 us) and its peak before 1 us."""
    t = hist["t"]
    tb = refs["linear"]["t_breakout"]
    u_if = -0.5 * (hist["vz_cuface"] + hist["vz_alface"])
    p_if = 0.5 * (hist["p_cuslab"] + hist["p_alslab"])
    rear = -hist["vz_alrear"]
    return {"u_interface": window_mean(t, u_if, 0.1, tb),
            "p_interface": window_mean(t, p_if, 0.15, tb),
            "u_free_surface": window_mean(t, rear, tb + 0.03, tb + 0.23),
            "u_free_surface_peak": float(rear[t < 1.0].max())}


def early_errors(m: dict, refs: dict) -> dict:
    """Relative errors of the early-time gauges against the linear-Hugoniot
    impedance match (u, P) and the free-surface approximation 2u; and of
    the free surface against the release isentrope of the run's own EOS
    (u_free_surface_eos_error: 7.24 km/s with Gamma0 = 0, 7.72 with
    Steinberg's 1.97)."""
    lin = refs["linear"]
    return {"u_interface_error": m["u_interface"] / lin["u"] - 1.0,
            "p_interface_error": m["p_interface"] / lin["P"] - 1.0,
            "u_free_surface_error": m["u_free_surface"] / lin["u_free_surface_2u"] - 1.0,
            "u_free_surface_eos_error": m["u_free_surface"] / refs["poly"]["u_free_surface_eos"] - 1.0}


# ---------------------------------------------------------------- figures

def mirror_quarter(x):
    """The full body from the quarter x, y > 0: the four reflections."""
    sx = np.array([1, -1, 1, -1])
    sy = np.array([1, 1, -1, -1])
    return np.concatenate([x * np.array([a, b, 1.0]) for a, b in zip(sx, sy)])


COLOURS = {CU: "#d9541e", AL: "#2a6fb0"}


def side_view(frame, t: float, dx: float, png, title: str = ""):
    """The report's Figure 3a: the debris cloud seen from the side, coloured
    by material. Left: projection of the whole body onto the x-z plane (a
    radiograph's view); right: the slice |y| < 1.5 dx through the axis."""
    import matplotlib.pyplot as plt

    x, types = frame["x"], frame["type"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 6.5), sharey=True)
    for ax, slab in zip(axes, (False, True)):
        for typ, name in ((AL, "Al"), (CU, "Cu")):
            sel = types == typ
            if slab:
                sel &= x[:, 1] < 1.5 * dx
            pts = x[sel]
            xs = np.r_[pts[:, 0], -pts[:, 0]]
            zs = np.r_[pts[:, 2], pts[:, 2]]
            ax.scatter(xs, zs, s=1.0 if not slab else 3.0, c=COLOURS[typ], lw=0, label=name, rasterized=True)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_title("projection (radiograph view)" if not slab else f"slice |y| < {1.5 * dx:g} mm")
    axes[0].set_ylabel("z (mm), impact along -z")
    axes[0].legend(loc="upper right", markerscale=6)
    fig.suptitle(title or f"debris cloud at t = {t:.2f} us")
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    plt.close(fig)


def views_3d(frame, t: float, png, max_points: int = 60000):
    """The report's Figures 3c and 3d: perspective views of the aluminium
    particles only and of the copper particles only, mirrored to the full
    body (every k-th particle when there are more than max_points)."""
    import matplotlib.pyplot as plt

    x, types = frame["x"], frame["type"]
    fig = plt.figure(figsize=(12, 6))
    for k, (typ, name) in enumerate(((AL, "aluminium (bumper)"), (CU, "copper (projectile)"))):
        pts = mirror_quarter(x[types == typ])
        step = max(1, int(np.ceil(len(pts) / max_points)))
        pts = pts[::step]
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        ax.scatter(pts[:, 0], pts[:, 1], pts[:, 2], s=0.6, c=COLOURS[typ], lw=0, alpha=0.6, rasterized=True)
        ax.view_init(elev=20, azim=-60)
        lim = np.abs(x[:, :2]).max()
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_zlim(x[:, 2].min(), x[:, 2].max())
        ax.set_box_aspect((1, 1, (x[:, 2].max() - x[:, 2].min()) / (2 * lim)))
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.set_zlabel("z (mm)")
        shown = "" if step == 1 else f", 1 in {step} particles shown"
        ax.set_title(f"{name}{shown}")
    fig.suptitle(f"t = {t:.2f} us")
    fig.tight_layout(pad=2.5)
    fig.savefig(png, dpi=130)
    plt.close(fig)


def early_panels(av, ap, hist: dict, refs: dict, t_max: float = 1.0):
    """The on-axis gauges against the impedance match: velocities (contact
    layers, bumper rear layer) and the pressure next to the contact."""
    t = hist["t"]
    sel = t <= t_max
    lin, poly = refs["linear"], refs["poly"]
    av.plot(t[sel], -hist["vz_cuface"][sel], c=COLOURS[CU], lw=1, label="Cu contact layer")
    av.plot(t[sel], -hist["vz_alface"][sel], c=COLOURS[AL], lw=1, label="Al contact layer")
    av.plot(t[sel], -0.5 * (hist["vz_cuface"] + hist["vz_alface"])[sel], "k-", lw=1.5, label="interface (mean)")
    av.plot(t[sel], -hist["vz_alrear"][sel], "m-", lw=1.2, label="bumper rear layer")
    av.axhline(lin["u"], c="k", ls="--", lw=0.8, label=f"impedance match u = {lin['u']:.3f}")
    av.axhline(lin["u_free_surface_2u"], c="m", ls="--", lw=0.8, label=f"2u = {lin['u_free_surface_2u']:.2f}")
    av.axhline(poly["u_free_surface_eos"], c="m", ls=":", lw=0.8,
               label=f"release isentrope of the EOS (Al Gamma0 {refs['gamma_al']:g}): "
                     f"{poly['u_free_surface_eos']:.2f}")
    av.axvline(lin["t_breakout"], c="0.6", lw=0.6)
    av.set_ylim(0, 1.6 * refs["v0"])
    av.set_xlabel("t (us)")
    av.set_ylabel("km/s along the impact")
    av.set_title("early time, on the axis (r < Rp/3)")
    av.legend(fontsize=7)
    ap.plot(t[sel], hist["p_cuslab"][sel], c=COLOURS[CU], label="Cu, 1 mm at the contact")
    ap.plot(t[sel], hist["p_alslab"][sel], c=COLOURS[AL], label="Al, 1 mm at the contact")
    ap.axhline(lin["P"], c="k", ls="--", lw=0.8, label=f"impedance match {lin['P']:.1f} GPa")
    ap.axhline(poly["P"], c="k", ls=":", lw=0.8, label=f"with the solver's P_H {poly['P']:.1f} GPa")
    ap.axvline(lin["t_breakout"], c="0.6", lw=0.6)
    ap.set_xlabel("t (us)")
    ap.set_ylabel("pressure (GPa)")
    ap.set_title("early time: pressure next to the contact")
    ap.legend(fontsize=7)


def history_figure(series: dict, hist: dict, refs: dict, png, title: str = ""):
    """Metrics against time: extents, leading-edge velocities, hole diameter,
    energy and momentum drift."""
    import matplotlib.pyplot as plt

    t = np.asarray(series["t"])
    fig, ax = plt.subplots(2, 3, figsize=(17, 8.5))
    a = ax[0, 0]
    a.plot(t, series["cloud_front"], "k-o", ms=3, label="cloud front (z)")
    a.plot(t, series["cu_front"], "-o", c=COLOURS[CU], ms=3, label="Cu front")
    a.plot(t, series["cu_rear"], "--", c=COLOURS[CU], label="Cu rear")
    a.plot(t, series["al_front"], "-o", c=COLOURS[AL], ms=3, label="Al debris front")
    a.plot(t, series["cu_radius"], ":", c=COLOURS[CU], lw=2, label="Cu radius")
    a.plot(t, series["al_radius"], ":", c=COLOURS[AL], lw=2, label="Al debris radius")
    a.set_xlabel("t (us)")
    a.set_ylabel("mm")
    a.set_title("extent of the debris cloud (99.5 % of the particles)")
    a.legend(fontsize=8)
    a = ax[0, 1]
    a.plot(t, series["v_fastest"], "k-", label="fastest particle")
    a.plot(t, series["v_fast_q"], "k--", label="99.5 % quantile of -vz")
    tm = 0.5 * (t[1:] + t[:-1])
    a.plot(tm, -np.diff(series["cloud_front"]) / np.diff(t), "o-", c="0.4", ms=3, label="d(front)/dt")
    a.plot(t, series["cu_vz_mean"], "-", c=COLOURS[CU], label="Cu mean")
    a.axhline(refs["v0"], c="g", lw=0.8, ls="-", label=f"impact {refs['v0']:g}")
    a.axhline(refs["linear"]["u_free_surface_2u"], c="m", lw=0.8, ls="--",
              label=f"2 up(Al) = {refs['linear']['u_free_surface_2u']:.2f}")
    a.axhline(refs["plug_velocity"], c="c", lw=0.8, ls=":", label=f"disk + plug {refs['plug_velocity']:.2f}")
    a.set_ylim(0, 1.6 * refs["v0"])
    a.set_xlabel("t (us)")
    a.set_ylabel("km/s (along the impact)")
    a.set_title("leading-edge velocity")
    a.legend(fontsize=8)
    a = ax[0, 2]
    a.plot(t, series["hole_diameter"], "k-o", ms=3, label="bumper hole")
    a.axhline(2 * R_DISK, c="0.5", ls="--", lw=0.8, label="disk diameter")
    a.set_xlabel("t (us)")
    a.set_ylabel("mm")
    a.set_title("bumper hole diameter")
    a.legend(fontsize=8)
    early_panels(ax[1, 0], ax[1, 1], hist, refs)
    a = ax[1, 2]
    e0 = hist["etot"][0]
    pz0 = abs(hist["pz"][0])
    a.semilogy(hist["t"], np.abs(hist["etot"] - e0) / e0 + 1e-17, label="|E - E0| / E0")
    a.semilogy(hist["t"], np.abs(hist["pz"] - hist["pz"][0]) / pz0 + 1e-17, label="|pz - pz0| / |pz0|")
    a.set_xlabel("t (us)")
    a.set_title("conservation")
    a.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------- driver

SUMMARY = ("u_interface", "u_interface_error", "p_interface", "p_interface_error",
           "u_free_surface", "u_free_surface_error", "u_free_surface_eos_error", "u_free_surface_peak",
           "hole_diameter", "cloud_front", "cu_front", "cu_rear", "cu_radius", "al_front", "al_radius",
           "v_front_fit", "v_fastest", "v_fast_q", "cu_vz_mean", "cloud_vz_mean", "cloud_vz_error",
           "energy_drift", "momentum_drift")


def analyze(case: str, outdir, info: dict, **options) -> dict:
    """`magisph analyze hvi`: metrics of every dump frame, the energy and
    momentum history, the early-time gauges against the impedance match, and
    the figures (side view and 3-D views at the last frame, history)."""
    outdir = Path(outdir)
    variables = info["variables"]
    dx = float(variables["dx"])
    v0 = float(variables.get("v0", V0))
    # the run's aluminium gamma (in.hvi's gal) sets the bumper's release
    refs = references(v0, float(variables.get("gal", 0.0)))
    hist = read_history(outdir / "hvi.global")
    e0, pz0 = hist["etot"][0], hist["pz"][0]
    conservation = {"energy_drift": float((hist["etot"][-1] - e0) / e0),
                    "energy_drift_max": float(np.max(np.abs(hist["etot"] - e0)) / e0),
                    "momentum_drift": float(np.max(np.abs(hist["pz"] - pz0)) / abs(pz0)),
                    "internal_energy_fraction": float(hist["ie"][-1] / e0)}
    if int(float(variables.get("planar", 0))) == 1:
        # the periodic column: only the 1-D impact is measured
        import matplotlib.pyplot as plt

        m = {"dx": dx, "planar": 1, "references": refs, **conservation, **early_time(hist, refs)}
        m.update(early_errors(m, refs))
        fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
        early_panels(ax[0], ax[1], hist, refs, t_max=float(hist["t"][-1]))
        fig.suptitle(f"planar Cu on Al at {v0:g} km/s, periodic column, dx = {dx:g} mm")
        fig.tight_layout()
        png = outdir / "hvi_planar.png"
        fig.savefig(png, dpi=120)
        plt.close(fig)
        m["figures"] = [str(png)]
        m["summary"] = ["u_interface", "u_interface_error", "p_interface", "p_interface_error",
                        "u_free_surface", "u_free_surface_error", "u_free_surface_eos_error", "u_free_surface_peak",
                        "energy_drift", "momentum_drift"]
        return m
    frames = read_frames(outdir / "dump.hvi")
    final = read_frames(outdir / "dump.hvi.final")[-1]
    if frames[-1]["step"] != final["step"]:
        frames.append(final)
    # time of each frame from the per-step history (the dump holds steps)
    step_time = dict(zip(hist["step"].astype(int), hist["t"]))
    x0, t0 = frames[0]["x"], frames[0]["type"]
    band0 = (t0 == AL)
    r_ref = np.hypot(x0[band0, 0], x0[band0, 1])

    series = {k: [] for k in ("t", "cloud_front", "cu_front", "cu_rear", "cu_radius", "al_front", "al_radius",
                              "al_fraction", "hole_diameter", "v_fastest", "v_fast_q", "cu_vz_mean",
                              "al_vz_mean", "cloud_vz_mean", "cloud_front_max", "cu_radius_max",
                              "al_radius_max")}
    masses = particle_masses(t0, dx)
    for f in frames:
        fm = frame_metrics(f["x"], f["v"], f["type"], r_ref, dx, masses=masses)
        series["t"].append(float(step_time.get(f["step"], np.nan)))
        series["cloud_front"].append(fm["cloud"]["front"])
        series["cloud_front_max"].append(fm["cloud"]["front_max"])
        series["cu_front"].append(fm["cu"]["front"])
        series["cu_rear"].append(fm["cu"]["rear"])
        series["cu_radius"].append(fm["cu"]["radius"])
        series["cu_radius_max"].append(fm["cu"]["radius_max"])
        series["al_front"].append(fm["al"]["front"])
        series["al_radius"].append(fm["al"]["radius"])
        series["al_radius_max"].append(fm["al"]["radius_max"])
        series["al_fraction"].append(fm["al"]["fraction"])
        series["hole_diameter"].append(fm["hole_diameter"])
        series["v_fastest"].append(fm["v_fastest"])
        series["v_fast_q"].append(fm["v_fast_q"])
        series["cu_vz_mean"].append(fm["cu"]["vz_mean"])
        series["al_vz_mean"].append(fm["al"]["vz_mean"])
        series["cloud_vz_mean"].append(fm["cloud"]["vz_mean"])

    t_end = series["t"][-1]
    m = {"t_end": t_end, "dx": dx, "h": float(variables.get("hfac", 2.0)) * dx,
         "bumper_radius": float(variables.get("Rb", 15.0)), "references": refs, "series": series}
    for k in ("cloud_front", "cu_front", "cu_rear", "cu_radius", "al_front", "al_radius", "hole_diameter",
              "v_fastest", "v_fast_q", "cu_vz_mean", "al_vz_mean", "al_fraction", "cloud_vz_mean"):
        m[k] = series[k][-1]
    # the full disk's mass (four quarters) and the debris cloud's mean
    # velocity against the disk-plus-plug estimate
    m["disk_mass"] = 4.0 * float(masses[t0 == CU].sum())
    m["cloud_vz_error"] = m["cloud_vz_mean"] / refs["plug_velocity"] - 1.0
    m["v_front_fit"] = front_velocity(series["t"], series["cloud_front"], 0.5 * t_end)
    m["v_front_fit_cu"] = front_velocity(series["t"], series["cu_front"], 0.5 * t_end)
    m["v_front_fit_al"] = front_velocity(series["t"], series["al_front"], 0.5 * t_end)
    m.update(conservation)
    m.update(early_time(hist, refs))
    m.update(early_errors(m, refs))

    label = f"dx = {dx:g} mm, h = {m['h']:g} mm, {info['natoms']} particles (quarter)"
    side = outdir / "hvi_side.png"
    side_view(final, t_end, dx, side, f"Cu disk on Al bumper at {v0:g} km/s, t = {t_end:.2f} us; {label}")
    v3d = outdir / "hvi_3d.png"
    views_3d(final, t_end, v3d)
    hpng = outdir / "hvi_history.png"
    history_figure(series, hist, refs, hpng, label)
    m["figures"] = [str(side), str(v3d), str(hpng)]
    m["summary"] = list(SUMMARY)
    return m


if __name__ == "__main__":  # pragma: no cover
    print(json.dumps(references(), indent=1))
