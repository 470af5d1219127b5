"""Noh's implosion (J. Comput. Phys. 72, 78, 1987): exact solution and the
metrics the report's Figure 1 shows.

A gamma-law gas of density 1, zero energy, moving radially inward at speed 1
in d dimensions (1 planar, 2 cylindrical, 3 spherical). A shock moves out at
speed (gamma - 1)/2 (1/3 for gamma = 5/3); behind it the gas is at rest
with e = 1/2 and density ((gamma + 1)/(gamma - 1))^d (4, 16, 64); ahead of it
the density is (1 + t/r)^(d - 1).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import io, plots


def shock_radius(t: float, gamma: float = 5.0 / 3.0) -> float:
    return 0.5 * (gamma - 1.0) * t


def post_shock_density(d: int, gamma: float = 5.0 / 3.0) -> float:
    return ((gamma + 1.0) / (gamma - 1.0)) ** d


def density(r, t: float, d: int, gamma: float = 5.0 / 3.0) -> np.ndarray:
    """Exact density at radius r (array) and time t."""
    r = np.asarray(r, dtype=float)
    inside = r < shock_radius(t, gamma)
    ahead = (1.0 + t / np.maximum(r, 1e-300)) ** (d - 1)
    return np.where(inside, post_shock_density(d, gamma), ahead)


def energy(r, t: float, gamma: float = 5.0 / 3.0) -> np.ndarray:
    r = np.asarray(r, dtype=float)
    return np.where(r < shock_radius(t, gamma), 0.5, 0.0)


def metrics(r, rho, e, t: float, d: int, h: float, gamma: float = 5.0 / 3.0) -> dict:
    """Numbers to compare with the exact solution:

    plateau       mean and scatter of rho between 2h from the centre and 2h
                  inside the exact shock
    shock_radius  outermost radius where rho exceeds the midpoint between the
                  plateau and the pre-shock density at the shock
    trough        the wall-heating dip at the centre: the lowest density
                  within 2h of the origin relative to the exact plateau
                  (depth), and the radius where the density profile, binned
                  by h, first gets within 5 % of the measured plateau (width)
    e_post        mean specific energy in the plateau region (exact 1/2)
    """
    r, rho, e = (np.asarray(a, dtype=float) for a in (r, rho, e))
    rs = shock_radius(t, gamma)
    rho_post = post_shock_density(d, gamma)
    plateau = (r > 2 * h) & (r < rs - 2 * h)
    out = {"t": t, "d": d, "h": h, "exact_shock_radius": rs, "exact_plateau": rho_post}
    if plateau.any():
        out["plateau_mean"] = float(rho[plateau].mean())
        out["plateau_std"] = float(rho[plateau].std())
        out["plateau_error"] = out["plateau_mean"] / rho_post - 1.0
        out["e_post"] = float(e[plateau].mean())
        mid = 0.5 * (out["plateau_mean"] + float(density(rs, t, d, gamma)))
        above = r[rho > mid]
        out["shock_radius"] = float(above.max()) if above.size else 0.0
        out["shock_error_in_h"] = (out["shock_radius"] - rs) / h
        core = r < 2 * h
        if core.any():
            out["trough_depth"] = 1.0 - float(rho[core].min()) / rho_post
        # width: the density profile binned by h from the centre out; the
        # trough ends at the first bin whose mean is within 5 % of the plateau
        edges = np.arange(0.0, rs, h)
        width = float("nan")
        for lo, hi in zip(edges[:-1], edges[1:]):
            sel = (r >= lo) & (r < hi)
            if sel.any() and rho[sel].mean() >= 0.95 * out["plateau_mean"]:
                width = float(lo)
                break
        out["trough_width"] = width
    out["L1_density"] = float(np.mean(np.abs(rho - density(r, t, d, gamma))) / rho_post)
    return out


SUMMARY = ("plateau_mean", "plateau_error", "shock_radius", "exact_shock_radius", "shock_error_in_h",
           "e_post", "trough_depth", "trough_width", "L1_density")


def analyze(case: str, outdir, info: dict, dim: int) -> dict:
    """`magisph analyze noh<d>d`: metrics of the final dump and the report's
    Figure 1 (density of every particle against radius, with the exact curve)."""
    outdir = Path(outdir)
    variables = info["variables"]
    data = io.read_particles(outdir / f"dump.{case}.final", ("rho", "e"))
    r = np.linalg.norm(data["x"][:, :dim], axis=1)
    t = float(variables["T"])
    h = float(variables["hfac"]) * float(variables["dx"])
    m = metrics(r, data["rho"], data["e"], t, dim, h)

    png = outdir / f"{case}.png"
    plots.noh_figure(png, r, data["rho"], t, dim, lambda rr: density(rr, t, dim), post_shock_density(dim),
                     m.get("plateau_mean", float("nan")), info["natoms"])
    m["figures"] = [str(png)]
    m["summary"] = list(SUMMARY)
    return m
