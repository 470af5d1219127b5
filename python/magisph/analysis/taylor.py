"""Taylor cylinder impact (the report's Figure 2): final length and foot
diameter of an ARMCO iron rod after hitting a rigid anvil at 221 m/s.

References: experiment (Johnson & Holmquist's ARMCO iron test, the report's
ref. 19) L/L0 = 0.78, D/D0 = 1.80; the report's SPH 0.79, 1.55.

Measured on particle positions with the same definition at t = 0 and at the
end, so the lattice's rounding of the rod's ends cancels in the ratios:
L = max z + dx/2 (the anvil is the plane z = 0), D = 2 (max r + dx/2).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import io, plots

EXPERIMENT = {"L_over_L0": 0.78, "D_over_D0": 1.80}
REPORT = {"L_over_L0": 0.79, "D_over_D0": 1.55}

SUMMARY = ("L_over_L0", "D_over_D0", "L_error_vs_experiment", "D_error_vs_experiment",
           "energy_drift", "t_stop_us", "smd_L_over_L0", "smd_D_over_D0", "smd_wall_s")


def shape(x: np.ndarray, dx: float) -> tuple[float, float]:
    """Length and largest diameter of a rod standing on the plane z = 0
    (x: positions, n x 3; the rod's axis is the z axis)."""
    r = np.hypot(x[:, 0], x[:, 1])
    return float(x[:, 2].max() + 0.5 * dx), float(2.0 * (r.max() + 0.5 * dx))


def stop_time(t: np.ndarray, ke: np.ndarray, frac: float = 0.01) -> float:
    """First time the kinetic energy falls below frac of its initial value."""
    below = np.nonzero(ke < frac * ke[0])[0]
    return float(t[below[0]]) if below.size else float("nan")


def _style_metrics(prefix: str, x0, x1, dx, thermo, ke_col, ei_cols) -> dict:
    L0, D0 = shape(x0, dx)
    L1, D1 = shape(x1, dx)
    out = {f"{prefix}L0": L0, f"{prefix}D0": D0, f"{prefix}L": L1, f"{prefix}D": D1,
           f"{prefix}L_over_L0": L1 / L0, f"{prefix}D_over_D0": D1 / D0}
    if thermo:
        ke = thermo[ke_col]
        etot = ke + sum(thermo[c] for c in ei_cols)
        out[f"{prefix}energy_drift"] = float((etot[-1] - etot[0]) / etot[0])
        out[f"{prefix}t_stop_us"] = 1e6 * stop_time(thermo["Time"], ke)
        out[f"{prefix}ke_final_over_ke0"] = float(ke[-1] / ke[0])
    for key, ref in EXPERIMENT.items():
        out[f"{prefix}{key[0]}_error_vs_experiment"] = out[f"{prefix}{key}"] / ref - 1.0
    return out


def analyze(case: str, outdir, info: dict) -> dict:
    """`magisph analyze taylor`: the rod's final shape and energy against
    the experiment and the report, of pair magi and (if it ran) smd/ulsph,
    and the figure."""
    outdir = Path(outdir)
    v = info["variables"]
    dx = float(v["dx"])
    cols = ("rho", "epsp")    # the dump_modify colname names of in.taylor
    first = io.read_particles(outdir / "dump.taylor.0", cols)
    last = io.read_particles(outdir / "dump.taylor.final", cols)
    runs = info.get("runs", {})
    log = outdir / runs.get("in.taylor", {}).get("log", "log.taylor.lammps")
    th = io.read_thermo(log) if log.exists() else {}
    m = _style_metrics("", first["x"], last["x"], dx, th, "ke", ["ie"])
    m["epsp_max"] = float(last["epsp"].max())
    m["reference_experiment"] = EXPERIMENT
    m["reference_report"] = REPORT

    smd = None
    if (outdir / "dump.taylor_smd.final").exists():
        scols = ("rho", "epsp")
        s0 = io.read_particles(outdir / "dump.taylor_smd.0", scols)
        s1 = io.read_particles(outdir / "dump.taylor_smd.final", scols)
        slog = outdir / runs.get("in.taylor_smd", {}).get("log", "log.taylor_smd.lammps")
        sth = io.read_thermo(slog) if slog.exists() else {}
        m.update(_style_metrics("smd_", s0["x"], s1["x"], dx, sth, "KinEng", ["ie"]))
        m["smd_epsp_max"] = float(s1["epsp"].max())
        if "in.taylor_smd" in runs:
            m["smd_natoms"] = runs["in.taylor_smd"]["natoms"]
            m["smd_steps"] = runs["in.taylor_smd"]["steps"]
            m["smd_wall_s"] = runs["in.taylor_smd"]["wall_s"]
            m["smd_cpu_s"] = runs["in.taylor_smd"].get("cpu_s") or io.cpu_seconds(slog)
        smd = s1

    png = outdir / "taylor.png"
    plots.taylor_figure(png, m, last, smd, th, sth if smd is not None else {}, dx, EXPERIMENT, REPORT)
    m["figures"] = [str(png)]
    m["summary"] = list(SUMMARY)
    return m
