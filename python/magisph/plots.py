"""The figures of the validation cases (magisph analyze): every plot in one
place, apart from the metrics (magisph.analysis.*), which compute what is
drawn here. The functions take the data and the reference values they draw
as arguments and import nothing from the analysis modules (matplotlib is
imported where a figure is made, so importing this module costs nothing).
"""

from __future__ import annotations

import numpy as np


# ---------------------------------------------------------------- hvi

def mirror_quarter(x):
    """The full body from the quarter x, y > 0: the four reflections."""
    sx = np.array([1, -1, 1, -1])
    sy = np.array([1, 1, -1, -1])
    return np.concatenate([x * np.array([a, b, 1.0]) for a, b in zip(sx, sy)])


HVI_COLOURS = {"Cu": "#d9541e", "Al": "#2a6fb0"}


def hvi_side_view(frame, t: float, dx: float, png, types: dict, title: str = ""):
    """The report's Figure 3a: the debris cloud seen from the side, coloured
    by material. Left: projection of the whole body onto the x-z plane (a
    radiograph's view); right: the slice |y| < 1.5 dx through the axis.
    types: atom type of each material, {"Cu": 1, "Al": 2}."""
    import matplotlib.pyplot as plt

    x, atom_types = frame["x"], frame["type"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 6.5), sharey=True)
    for ax, slab in zip(axes, (False, True)):
        for name in ("Al", "Cu"):
            sel = atom_types == types[name]
            if slab:
                sel &= x[:, 1] < 1.5 * dx
            pts = x[sel]
            xs = np.r_[pts[:, 0], -pts[:, 0]]
            zs = np.r_[pts[:, 2], pts[:, 2]]
            ax.scatter(xs, zs, s=1.0 if not slab else 3.0, c=HVI_COLOURS[name], lw=0, label=name, rasterized=True)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_title("projection (radiograph view)" if not slab else f"slice |y| < {1.5 * dx:g} mm")
    axes[0].set_ylabel("z (mm), impact along -z")
    axes[0].legend(loc="upper right", markerscale=6)
    fig.suptitle(title or f"debris cloud at t = {t:.2f} us")
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    plt.close(fig)


def hvi_damage_view(frame, t: float, dx: float, png, types: dict, title: str = ""):
    """The debris cloud from the side coloured by damage D (0 intact, 1
    failed): the slice |y| < 1.5 dx through the axis, mirrored to the full
    x-z plane, aluminium (left) and copper (right) in their own panels."""
    import matplotlib.pyplot as plt

    x, atom_types, d = frame["x"], frame["type"], frame["damage"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 6.5), sharey=True)
    for ax, name in zip(axes, ("Al", "Cu")):
        sel = (atom_types == types[name]) & (x[:, 1] < 1.5 * dx)
        order = np.argsort(d[sel])          # the failed drawn on top
        pts, dd = x[sel][order], d[sel][order]
        sc = ax.scatter(np.r_[pts[:, 0], -pts[:, 0]], np.r_[pts[:, 2], pts[:, 2]], s=4.0, c=np.r_[dd, dd],
                        cmap="viridis", vmin=0.0, vmax=1.0, lw=0, rasterized=True)
        failed = float(np.mean(d[atom_types == types[name]] >= 1.0))
        ax.set_title(f"{name}: slice |y| < {1.5 * dx:g} mm; {100 * failed:.1f} % of all failed")
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
    axes[0].set_ylabel("z (mm), impact along -z")
    fig.colorbar(sc, ax=axes, shrink=0.8, label="damage D")
    fig.suptitle(title or f"damage at t = {t:.2f} us")
    fig.savefig(png, dpi=130)
    plt.close(fig)


def hvi_views_3d(frame, t: float, png, types: dict, max_points: int = 60000):
    """The report's Figures 3c and 3d: perspective views of the aluminium
    particles only and of the copper particles only, mirrored to the full
    body (every k-th particle when there are more than max_points)."""
    import matplotlib.pyplot as plt

    x, atom_types = frame["x"], frame["type"]
    fig = plt.figure(figsize=(12, 6))
    for k, (name, label) in enumerate((("Al", "aluminium (bumper)"), ("Cu", "copper (projectile)"))):
        pts = mirror_quarter(x[atom_types == types[name]])
        step = max(1, int(np.ceil(len(pts) / max_points)))
        pts = pts[::step]
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        ax.scatter(pts[:, 0], pts[:, 1], pts[:, 2], s=0.6, c=HVI_COLOURS[name], lw=0, alpha=0.6, rasterized=True)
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
        ax.set_title(f"{label}{shown}")
    fig.suptitle(f"t = {t:.2f} us")
    fig.tight_layout(pad=2.5)
    fig.savefig(png, dpi=130)
    plt.close(fig)


def hvi_early_panels(av, ap, hist: dict, refs: dict, t_max: float = 1.0):
    """The on-axis gauges against the impedance match: velocities (contact
    layers, bumper rear layer) and the pressure next to the contact."""
    t = hist["t"]
    sel = t <= t_max
    lin, poly = refs["linear"], refs["poly"]
    av.plot(t[sel], -hist["vz_cuface"][sel], c=HVI_COLOURS["Cu"], lw=1, label="Cu contact layer")
    av.plot(t[sel], -hist["vz_alface"][sel], c=HVI_COLOURS["Al"], lw=1, label="Al contact layer")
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
    ap.plot(t[sel], hist["p_cuslab"][sel], c=HVI_COLOURS["Cu"], label="Cu, 1 mm at the contact")
    ap.plot(t[sel], hist["p_alslab"][sel], c=HVI_COLOURS["Al"], label="Al, 1 mm at the contact")
    ap.axhline(lin["P"], c="k", ls="--", lw=0.8, label=f"impedance match {lin['P']:.1f} GPa")
    ap.axhline(poly["P"], c="k", ls=":", lw=0.8, label=f"with the solver's P_H {poly['P']:.1f} GPa")
    ap.axvline(lin["t_breakout"], c="0.6", lw=0.6)
    ap.set_xlabel("t (us)")
    ap.set_ylabel("pressure (GPa)")
    ap.set_title("early time: pressure next to the contact")
    ap.legend(fontsize=7)


def hvi_history_figure(series: dict, hist: dict, refs: dict, png, disk_diameter: float, title: str = ""):
    """Metrics against time: extents, leading-edge velocities, hole diameter,
    energy and momentum drift; disk_diameter: the hole panel's reference line."""
    import matplotlib.pyplot as plt

    t = np.asarray(series["t"])
    fig, ax = plt.subplots(2, 3, figsize=(17, 8.5))
    a = ax[0, 0]
    a.plot(t, series["cloud_front"], "k-o", ms=3, label="cloud front (z)")
    a.plot(t, series["cu_front"], "-o", c=HVI_COLOURS["Cu"], ms=3, label="Cu front")
    a.plot(t, series["cu_rear"], "--", c=HVI_COLOURS["Cu"], label="Cu rear")
    a.plot(t, series["al_front"], "-o", c=HVI_COLOURS["Al"], ms=3, label="Al debris front")
    a.plot(t, series["cu_radius"], ":", c=HVI_COLOURS["Cu"], lw=2, label="Cu radius")
    a.plot(t, series["al_radius"], ":", c=HVI_COLOURS["Al"], lw=2, label="Al debris radius")
    a.set_xlabel("t (us)")
    a.set_ylabel("position (mm)")
    a.set_title("extent of the debris cloud (99.5 % of the particles)")
    a.legend(fontsize=8)
    a = ax[0, 1]
    a.plot(t, series["v_fastest"], "k-", label="fastest particle")
    a.plot(t, series["v_fast_q"], "k--", label="99.5 % quantile of -vz")
    tm = 0.5 * (t[1:] + t[:-1])
    a.plot(tm, -np.diff(series["cloud_front"]) / np.diff(t), "o-", c="0.4", ms=3, label="d(front)/dt")
    a.plot(t, series["cu_vz_mean"], "-", c=HVI_COLOURS["Cu"], label="Cu mean")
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
    a.axhline(disk_diameter, c="0.5", ls="--", lw=0.8, label="disk diameter")
    a.set_xlabel("t (us)")
    a.set_ylabel("position (mm)")
    a.set_title("bumper hole diameter")
    a.legend(fontsize=8)
    hvi_early_panels(ax[1, 0], ax[1, 1], hist, refs)
    a = ax[1, 2]
    e0 = hist["etot"][0]
    pz0 = abs(hist["pz"][0])
    a.semilogy(hist["t"], np.abs(hist["etot"] - e0) / e0 + 1e-17, label="|E - E0| / E0")
    a.semilogy(hist["t"], np.abs(hist["pz"] - hist["pz"][0]) / pz0 + 1e-17, label="|pz - pz0| / |pz0|")
    a.set_xlabel("t (us)")
    a.set_ylabel("relative change (-)")
    a.set_title("conservation")
    a.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def hvi_planar_figure(hist: dict, refs: dict, png, title: str):
    """The planar column's gauges over the whole run (in.hvi -var planar 1)."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    hvi_early_panels(ax[0], ax[1], hist, refs, t_max=float(hist["t"][-1]))
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------- noh

def noh_figure(png, r, rho, t: float, dim: int, exact_density, plateau_exact: float, plateau_mean: float,
               natoms: int):
    """The report's Figure 1: the density of every particle against radius,
    with the exact curve (exact_density(r))."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(r, rho, ".", ms=2, alpha=0.5, label=f"MAGI-SPH, {natoms} particles")
    rr = np.linspace(1e-3, r.max(), 2000)
    ax.plot(rr, exact_density(rr), "k-", lw=1.2, label="exact (Noh)")
    ax.set_xlabel("radius (lj units)")
    ax.set_ylabel("density (lj units)")
    ax.set_title(f"Noh implosion, {dim}-D, t = {t:g}: plateau {plateau_mean:.2f} "
                 f"(exact {plateau_exact:g})")
    ax.set_ylim(0, 1.25 * plateau_exact)
    ax.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def vacuum_figure(png, x, rho, u, t: float, exact, history: dict, m: dict):
    """Rarefaction into vacuum: density and velocity of every particle
    against x with the exact curves (exact(xx) -> dict of rho, u), and the
    outermost particle's position against time with the exact front."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), layout="constrained")
    xx = np.linspace(min(x.min(), m["exact_head"]) - 0.05, 1.05 * max(x.max(), m["exact_front"]), 2000)
    ex = exact(xx)
    for ax, name, data, label in ((axes[0], "rho", rho, "density"), (axes[1], "u", u, "velocity")):
        ax.plot(xx, ex[name], "k-", lw=1.2, label="exact")
        ax.plot(x, data, ".", ms=2.5, label=f"MAGI-SPH, {m['natoms']} particles")
        ax.set_xlabel("x (lj units)")
        ax.set_ylabel(f"{label} (lj units)")
        ax.axvline(m["exact_front"], color="0.6", ls=":", lw=1)
    axes[0].legend(loc="upper right", fontsize=8)
    axes[0].set_title(f"t = {t:g}: density", fontsize=10)
    axes[1].set_title(f"velocity (escape speed {m['escape_speed']:.2f})", fontsize=10)
    ax = axes[2]
    if history and "front" in history:
        ax.plot(history["Time"], history["front"], "-", label="outermost particle")
    tt = np.linspace(0.0, t, 50)
    ax.plot(tt, m["escape_speed"] * tt, "k--", lw=1, label="exact front")
    if "outer" in m:
        ax.axhline(m["outer"], color="C3", ls=":", lw=1, label="exact outermost particle at t")
    ax.set_xlabel("time (lj units)")
    ax.set_ylabel("front position (lj units)")
    speed = m.get("front_speed", float("nan"))
    ax.set_title(f"front speed {speed:.2f}, {m['detached']} particles detached", fontsize=10)
    ax.legend(loc="upper left", fontsize=8)
    fig.savefig(png, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------- shock tubes

SHOCKTUBE_FIELDS = ("rho", "u", "p")


def shocktube_figure(png, styles: dict, curves: dict, xx, exact_fields, name: str):
    """Density, velocity and pressure: the exact line (exact_fields at xx,
    over the first style's window), and the particles of each style
    (curves[style]: x, rho, u, p; styles[style]: its metrics)."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(7, 8.5), sharex=True)
    first = next(iter(styles.values()))
    lo, hi = first["window"]
    marks = {"magi": ("o", "C0"), "stock": ("x", "C3")}
    for style, d in curves.items():
        s = styles[style]
        label = (f"pair magi ({s.get('density', '')} density)" if style == "magi"
                 else "sph/rhosum + sph/idealgas")
        label += f", L1 rho {s['L1_rho']:.4f}"
        mk, col = marks.get(style, (".", "C2"))
        sel = (d["x"] > lo - 0.05 * (hi - lo)) & (d["x"] < hi + 0.05 * (hi - lo))
        for ax, f in zip(axes, SHOCKTUBE_FIELDS):
            ax.plot(d["x"][sel], d[f][sel], mk, ms=2.5, mfc="none", color=col, alpha=0.5, label=label)
    for ax, f, label, e in zip(axes, SHOCKTUBE_FIELDS, ("density", "velocity", "pressure"), exact_fields):
        ax.plot(xx, e, "k-", lw=1.1, label="exact")
        ax.set_ylabel(f"{label} (lj units)")
    axes[-1].set_xlabel("x (lj units)")
    axes[-1].set_xlim(lo, hi)
    axes[0].set_title(f"{name}, t = {first['T']:g}, dx = {first['dx']:g}, {first['natoms']} particles")
    axes[0].legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def shocktube_series_figure(rows: list[dict], png):
    """The cost plot of a shock-tube resolution series: L1 density error
    against wall time and against CPU time, each style across the
    resolutions (rows: one per run and style)."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    groups = {}
    for r in rows:
        groups.setdefault((r["case"], r["style"]), []).append(r)
    for ax, key, xlabel in zip(axes, ("wall_s", "cpu_s"), ("wall time, 1 rank [s]", "CPU time of the run loops [s]")):
        for (c, style), rs in sorted(groups.items()):
            rs = [r for r in sorted(rs, key=lambda r: -r["dx"]) if r.get(key)]
            if not rs:
                continue
            label = f"{c}: " + ("pair magi" if style == "magi" else "sph/rhosum + sph/idealgas")
            ax.loglog([r[key] for r in rs], [r["L1_rho"] for r in rs], "o-" if style == "magi" else "s--",
                      label=label)
            for r in rs:
                ax.annotate(f"dx {r['dx']:g}", (r[key], r["L1_rho"]), fontsize=7,
                            textcoords="offset points", xytext=(4, 3))
        ax.set_xlabel(xlabel)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("L1 density error (-)")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------- taylor

def taylor_profile(ax, x, eps, dx, mirror_x: bool, title: str, vmax: float, L0: float, D0: float,
                   experiment: dict):
    """Side view of the rod: the particles of the slice next to the x-z
    plane, mirrored to the full profile if the run holds the quarter rod."""
    near = np.abs(x[:, 1]) < dx
    px, pz, pe = x[near, 0], x[near, 2], eps[near]
    if mirror_x:
        px, pz, pe = np.concatenate([px, -px]), np.concatenate([pz, pz]), np.concatenate([pe, pe])
    sc = ax.scatter(1e3 * px, 1e3 * pz, c=pe, s=6, cmap="viridis", vmin=0, vmax=vmax)
    ax.plot(1e3 * np.array([-D0, -D0, D0, D0]) / 2, 1e3 * np.array([0, L0, L0, 0]), "k:", lw=0.8,
            label="initial rod")
    ax.axhline(1e3 * experiment["L_over_L0"] * L0, color="r", lw=0.8, ls="--", label="experiment L, D")
    for s in (-1, 1):
        ax.plot([s * 1e3 * experiment["D_over_D0"] * D0 / 2] * 2, [0, 2.5], "r--", lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_title(title, fontsize=9)
    return sc


def taylor_figure(png, m: dict, last: dict, smd: dict | None, th: dict, sth: dict, dx: float,
                  experiment: dict, report: dict):
    """The report's Figure 2: the final profiles of pair magi (and of
    smd/ulsph if it ran), coloured by plastic strain, and L/L0 against time
    (th, sth: the thermo columns of the two logs), against the experiment
    and the report."""
    import matplotlib.pyplot as plt

    vmax = max(m["epsp_max"], m.get("smd_epsp_max", 0.0))
    panels = 2 if smd is not None else 1
    # the rod panels hold an equal-aspect profile (about 1.6 high for 1
    # wide): the figure's height follows it, titles on three short lines
    fig, axes = plt.subplots(1, panels + 1, figsize=(3.4 * panels + 4.6, 5.0), layout="constrained",
                             gridspec_kw={"width_ratios": [1] * panels + [1.4]})
    L0, D0 = m["L0"], m["D0"]
    sc = taylor_profile(axes[0], last["x"], last["epsp"], dx, True,
                        f"pair magi\n(quarter rod, 3 mirror planes)\nL/L0 = {m['L_over_L0']:.3f}, "
                        f"D/D0 = {m['D_over_D0']:.2f}",
                        vmax, L0, D0, experiment)
    if smd is not None:
        taylor_profile(axes[1], smd["x"], smd["epsp"], dx, False,
                       f"pair smd/ulsph\n(full rod on its mirror image)\nL/L0 = {m['smd_L_over_L0']:.3f}, "
                       f"D/D0 = {m['smd_D_over_D0']:.2f}",
                       vmax, m["smd_L0"], m["smd_D0"], experiment)
    for ax in axes[:panels]:
        ax.set_ylim(-0.5, 1e3 * L0 * 1.02)
        ax.set_xlim(-1e3 * D0 * 1.2, 1e3 * D0 * 1.2)
    axes[0].legend(loc="upper right", fontsize=7)
    fig.colorbar(sc, ax=axes[:panels], label="equivalent plastic strain (-)", shrink=0.8)
    ax = axes[-1]
    if th:
        ax.plot(1e6 * th["Time"], (th["zmax"] + 0.5 * dx) / L0, label="pair magi")
    if smd is not None and sth:
        ax.plot(1e6 * sth["Time"], (sth["zmax"] + 0.5 * dx) / m["smd_L0"], "--", label="pair smd/ulsph")
    ax.axhline(experiment["L_over_L0"], color="r", lw=0.8, ls="--", label="experiment")
    ax.axhline(report["L_over_L0"], color="gray", lw=0.8, ls=":", label="report (MAGI 1993)")
    ax.set_xlabel("time (µs)")
    ax.set_ylabel("L / L0 (-)")
    ax.set_title(f"Taylor impact, ARMCO iron, 221 m/s, dx = {1e3 * dx:g} mm\n"
                 "experiment L/L0 0.78, D/D0 1.80; report 0.79, 1.55", fontsize=9)
    ax.legend(fontsize=8)
    fig.savefig(png, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------- accuracy against cost

# panel titles and what the error is, per series case
ACCURACY_PANELS = {
    "noh1d": "Noh 1-D: plateau vs 4",
    "noh2d": "Noh 2-D: plateau vs 16",
    "noh3d": "Noh 3-D (R 40, t 24): plateau vs 64",
    "sod": "Sod: L1 density vs exact",
    "shocktube": "LAMMPS shock tube: L1 density",
    "taylor": "Taylor: L/L0 and D/D0 vs experiment",
    "hvi": "HVI: free surface vs isentrope",
    "hvi-steinberg": "HVI, Steinberg gammas: free surface",
    "beam": "Beam in bending: period vs EB (or elasticity)",
    "spall": "1-D spall: strength from pull-back vs input",
}


def accuracy_cost_figure(series: list[dict], spec: dict, png, machine: str = "2-core AMD EPYC VM"):
    """Small multiples, one panel per case: the relative error of its
    metric against core-seconds for each resolution (labels: particles),
    MAGI-SPH solid, the stock LAMMPS style of the same case dashed in the
    same panel, extra metrics (Taylor's D/D0) dotted. series: the
    docs/data/series_CASE.json contents; spec: examples/validation/series.py
    SERIES (metric names, stock keys)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import ticker

    series = [s for s in series if spec.get(s["case"], {}).get("plot", True)
              and any(s["metric"] in r for r in s["rows"])]
    # series drawn in another case's panel (a variant of the method: its
    # "panel" and "label" in the spec), beside that case's own line
    guests = {}
    for s in [s for s in series if spec.get(s["case"], {}).get("panel")]:
        guests.setdefault(spec[s["case"]]["panel"], []).append(s)
    series = [s for s in series if not spec.get(s["case"], {}).get("panel")]
    ncol = 4
    nrow = (len(series) + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.6 * ncol, 3.1 * nrow), squeeze=False)
    for ax in axes.flat[len(series):]:
        ax.set_visible(False)
    for ax, s in zip(axes.flat, series):
        sp = spec.get(s["case"], {})
        rows = [r for r in s["rows"] if s["metric"] in r]
        cost = [r["cpu_s"] for r in rows]
        err = [abs(r[s["metric"]]) for r in rows]
        # Taylor's metrics are L/L0 and D/D0: name them when there are two
        ratio = lambda key: f"{key.split('_')[0]}/{key.split('_')[0]}0"  # noqa: E731
        main = sp.get("label", "MAGI-SPH" + (f", {ratio(s['metric'])}" if sp.get("extra_metrics") else ""))
        ax.loglog(cost, err, "o-", color="C0", label=main)
        for r, c, e in zip(rows, cost, err):
            ax.annotate(f"{r['natoms']}", (c, e), textcoords="offset points", xytext=(3, 3), fontsize=6.5,
                        color="C0")
        for k, g in enumerate(guests.get(s["case"], [])):
            grows = [r for r in g["rows"] if g["metric"] in r]
            ax.loglog([r["cpu_s"] for r in grows], [abs(r[g["metric"]]) for r in grows], "D-", color=f"C{4 + k}",
                      label=spec[g["case"]].get("label", g["case"]))
            for r in grows:
                ax.annotate(f"{r['natoms']}", (r["cpu_s"], abs(r[g["metric"]])), textcoords="offset points",
                            xytext=(3, -8), fontsize=6.5, color=f"C{4 + k}")
        for key, ref in sp.get("extra_metrics", []):
            ex = [r for r in rows if key in r]
            ax.loglog([r["cpu_s"] for r in ex], [abs(r[key]) for r in ex], "^:", color="C2",
                      label=f"MAGI-SPH, {ratio(key)}")
        if "stock_metric" in sp:
            st = [r for r in s["rows"] if sp["stock_metric"] in r and sp["stock_cost"] in r]
            if st:
                ax.loglog([r[sp["stock_cost"]] for r in st], [abs(r[sp["stock_metric"]]) for r in st], "s--",
                          color="C3", label=sp["stock_label"])
        ax.set_title(ACCURACY_PANELS.get(s["case"], s["case"]), fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        # 1-2-5 labels on both log axes, none on the minor ticks (they
        # overlap when an axis spans less than a decade)
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_locator(ticker.LogLocator(base=10.0, subs=(1.0, 2.0, 5.0)))
            axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
            axis.set_minor_formatter(ticker.NullFormatter())
        ax.tick_params(labelsize=7)
        # a panel with many variants: a smaller legend that stays inside
        many = len(ax.get_legend_handles_labels()[0]) > 4
        ax.legend(fontsize=5.0 if many else 6.5, loc="upper right" if many else "best", framealpha=0.85)
    for ax in axes[:, 0]:
        ax.set_ylabel("relative error (-)", fontsize=8)
    for ax in axes.flat[max(0, len(series) - ncol):len(series)]:
        ax.set_xlabel("cost (core-seconds, s)", fontsize=8)
    fig.suptitle(f"Accuracy against cost across resolutions (labels: particles; {machine})", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------- spall

def spall_figure(png, t, ufs, ulast, m: dict, others: dict | None = None):
    """1-D spall: the free-surface velocity against time (the rear layer's
    mass average and the last atom's), with the peak and the pull-back
    minimum marked and the spall strength from it; others: more histories
    to draw, label -> (t, u) (e.g. the run without failure)."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0), layout="constrained")
    ax.plot(t, ufs, "-", lw=1.4, label="free surface (rear layer)")
    ax.plot(t, ulast, "-", lw=0.7, alpha=0.6, label="last atom")
    for label, (tt, uu) in (others or {}).items():
        ax.plot(tt, uu, "--", lw=1.0, label=label)
    if np.isfinite(m.get("t_min", float("nan"))):
        ax.plot([m["t_max"], m["t_min"]], [m["u_max"], m["u_min"]], "ko", ms=4)
        ax.axhline(m["u_min"], color="0.6", ls=":", lw=1)
    ax.set_xlabel("time (us)")
    ax.set_ylabel("free-surface velocity (km/s)")
    ax.set_title(f"pull-back {m.get('du', float('nan')):.4f} km/s: sigma = {m.get('sigma_stepanov', float('nan')):.3f} GPa"
                 f" (input {m.get('input_strength', float('nan')):.3f})", fontsize=10)
    ax.legend(loc="lower right", fontsize=8)
    fig.savefig(png, dpi=120)
    plt.close(fig)
