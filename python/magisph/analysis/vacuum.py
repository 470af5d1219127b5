"""Rarefaction into vacuum (1-D): exact solution and metrics.

A gamma-law gas at rest (rho0, p0) on x < 0 next to vacuum on x > 0
(Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics, 4.3.3): a
centred rarefaction from the head x = -c0 t to the vacuum front
x = 2 c0 t/(gamma - 1), the escape speed. Inside it

    u = 2/(gamma + 1) (c0 + x/t),  c = c0 - (gamma - 1)/2 u,
    rho = rho0 (c/c0)^(2/(gamma - 1)),  p = p0 (rho/rho0)^gamma.

SPH with a fixed smoothing length cannot follow the expansion to zero
density: the outermost particles lose their neighbours and freeze
(docs/stability.md). The metrics measure exactly that.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import io, plots


def sound_speed(rho0: float, p0: float, gamma: float) -> float:
    return float(np.sqrt(gamma * p0 / rho0))


def front_speed(rho0: float, p0: float, gamma: float) -> float:
    """The escape speed 2 c0/(gamma - 1): where the density reaches 0."""
    return 2.0 * sound_speed(rho0, p0, gamma) / (gamma - 1.0)


def exact(x, t: float, rho0: float = 1.0, p0: float = 1.0, gamma: float = 1.4) -> dict[str, np.ndarray]:
    """rho, u, p at positions x (array) and time t > 0."""
    x = np.asarray(x, dtype=float)
    c0 = sound_speed(rho0, p0, gamma)
    xi = x / t
    u = np.where(xi <= -c0, 0.0, 2.0 / (gamma + 1.0) * (c0 + xi))
    c = np.maximum(c0 - 0.5 * (gamma - 1.0) * u, 0.0)
    rho = rho0 * (c / c0) ** (2.0 / (gamma - 1.0))
    vac = xi >= front_speed(rho0, p0, gamma)
    rho = np.where(vac, 0.0, rho)
    u = np.where(vac, 0.0, u)
    return {"rho": rho, "u": u, "p": p0 * (rho / rho0) ** gamma}


def outer_particle(mass: float, t: float, rho0: float = 1.0, p0: float = 1.0, gamma: float = 1.4) -> float:
    """Where the exact solution puts the outermost particle of mass `mass`
    at time t: the point with mass/2 of gas beyond it (its centre of mass
    coordinate). The front itself holds no mass, so a particle method with
    particles of finite mass approaches it only as the mass goes to 0
    (here as mass^(1/k+1) = mass^((gamma-1)/(gamma+1))). With
    c(x) = 2/(gamma+1) (c0 - (gamma-1)/2 x/t) the mass beyond x is
    rho0 (gamma+1) t c^(k+1) / ((gamma-1) (k+1) c0^k), k = 2/(gamma-1)."""
    c0 = sound_speed(rho0, p0, gamma)
    k = 2.0 / (gamma - 1.0)
    c = (0.5 * mass * (gamma - 1.0) * (k + 1.0) * c0 ** k / (rho0 * (gamma + 1.0) * t)) ** (1.0 / (k + 1.0))
    return float(2.0 * t / (gamma - 1.0) * (c0 - 0.5 * (gamma + 1.0) * c))


def detached(x, h) -> np.ndarray:
    """The particles of a 1-D set with no other particle within their
    kernel support (|x_i - x_j| < h_i + h_j): they no longer interact."""
    x, h = np.asarray(x, dtype=float), np.asarray(h, dtype=float)
    order = np.argsort(x)
    xs, hs = x[order], h[order]
    gap_left = np.r_[np.inf, np.diff(xs)]
    gap_right = np.r_[np.diff(xs), np.inf]
    reach_left = np.r_[np.inf, hs[1:] + hs[:-1]]
    reach_right = np.r_[hs[:-1] + hs[1:], np.inf]
    alone = (gap_left >= reach_left) & (gap_right >= reach_right)
    out = np.zeros(x.size, dtype=bool)
    out[order] = alone
    return out


def front_history_speed(t, front, t_from: float) -> float:
    """The slope of a least-squares line through the front positions of
    times t >= t_from (the speed the front keeps, after its start)."""
    t, front = np.asarray(t, dtype=float), np.asarray(front, dtype=float)
    sel = t >= t_from
    if sel.sum() < 2:
        return float("nan")
    return float(np.polyfit(t[sel], front[sel], 1)[0])


def metrics(x, rho, u, h, t: float, rho0: float = 1.0, p0: float = 1.0, gamma: float = 1.4,
            history: dict | None = None, mass: float | None = None) -> dict:
    """Numbers against the exact solution:

    front            the outermost particle's position, against the exact
                     front 2 c0 t/(gamma - 1) (front_error: relative)
    front_speed      the speed of the outermost particle over the second
                     half of the run (from the thermo history's front
                     column), against the escape speed
    outer            (with the particle mass) the exact position of the
                     outermost particle (outer_particle), and its speed over
                     the second half: what the front can reach at this mass
    head             where the density first falls 1 % below rho0, against
                     the same point of the exact fan (just ahead of -c0 t)
    detached         particles with no neighbour within their support
    L1_density       mean |rho - exact| / rho0 over the particles of the
                     fan (between the exact head and front)
    L1_velocity      the same for u, relative to the escape speed
    """
    x, rho, u, h = (np.asarray(a, dtype=float) for a in (x, rho, u, h))
    c0 = sound_speed(rho0, p0, gamma)
    vf = front_speed(rho0, p0, gamma)
    ex = exact(x, t, rho0, p0, gamma)
    # where the exact density is 1 % below rho0: c/c0 = 0.99^((gamma-1)/2)
    u99 = 2.0 / (gamma - 1.0) * c0 * (1.0 - 0.99 ** (0.5 * (gamma - 1.0)))
    out = {"t": t, "exact_front": vf * t, "exact_head": (0.5 * (gamma + 1.0) * u99 - c0) * t, "escape_speed": vf,
           "front": float(x.max()), "natoms": int(x.size)}
    out["front_error"] = out["front"] / out["exact_front"] - 1.0
    low = x[rho < 0.99 * rho0]
    out["head"] = float(low.min()) if low.size else float("nan")
    out["head_error_in_h"] = (out["head"] - out["exact_head"]) / float(np.median(h))
    fan = (x > -c0 * t) & (x < vf * t)
    out["L1_density"] = float(np.mean(np.abs(rho[fan] - ex["rho"][fan]))) / rho0 if fan.any() else float("nan")
    out["L1_velocity"] = float(np.mean(np.abs(u[fan] - ex["u"][fan]))) / vf if fan.any() else float("nan")
    out["detached"] = int(detached(x, h).sum())
    if mass:
        out["outer"] = outer_particle(mass, t, rho0, p0, gamma)
        out["outer_error"] = out["front"] / out["outer"] - 1.0
        out["outer_speed"] = (out["outer"] - outer_particle(mass, 0.5 * t, rho0, p0, gamma)) / (0.5 * t)
    if history and "front" in history and "Time" in history:
        out["front_speed"] = front_history_speed(history["Time"], history["front"], 0.5 * t)
        out["front_speed_error"] = out["front_speed"] / vf - 1.0
        if mass:
            out["front_speed_vs_outer"] = out["front_speed"] / out["outer_speed"] - 1.0
    return out


SUMMARY = ("front", "exact_front", "front_error", "outer", "outer_error", "front_speed", "escape_speed",
           "front_speed_error", "outer_speed", "front_speed_vs_outer", "head",
           "exact_head", "detached", "L1_density", "L1_velocity")


def analyze(case: str, outdir, info: dict) -> dict:
    """`magisph analyze vacuum`: metrics of the final dump and the thermo
    history, and a figure of density and velocity against x with the exact
    solution, and the front against time."""
    outdir = Path(outdir)
    t = float(info["variables"]["T"])
    data = io.read_particles(outdir / "dump.vacuum.final", ("rho", "e", "h"))
    runs = info.get("runs", {})
    log = outdir / runs.get("in.vacuum", {}).get("log", "log.vacuum.lammps")
    history = io.read_thermo(log) if log.exists() else {}
    x, u = data["x"][:, 0], data["v"][:, 0]
    # equal masses: dx rho0 per particle (the example's magi/set)
    mass = float(info["variables"]["dx"]) * 1.0
    m = metrics(x, data["rho"], u, data["h"], t, history=history, mass=mass)
    png = outdir / "vacuum.png"
    plots.vacuum_figure(png, x, data["rho"], u, t, lambda xx: exact(xx, t), history, m)
    m["figures"] = [str(png)]
    m["summary"] = list(SUMMARY)
    return m
