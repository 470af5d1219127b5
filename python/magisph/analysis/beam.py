"""Clamped elastic beam in bending vibration (examples/beam, issue 17): the
first-mode period against Euler-Bernoulli and Timoshenko theory, the
amplitude loss per period, particle pairing and the energy error.

Theory (per unit depth in 2-D, plane strain). From the linear EOS's bulk
modulus K = rho0 c0^2 and the shear modulus G:

    E = 9 K G/(3 K + G),  nu = (3 K - 2 G)/(2 (3 K + G)),
    E' = E/(1 - nu^2)  (plane strain: the bending modulus of a plate strip; 3-D: E' = E)
    I = T^3/12, A = T  (2-D, per unit depth; 3-D square section: I = T^4/12, A = T^2)
    omega_1 = beta_1^2 sqrt(E' I/(rho A L^4)),  beta_1 = 1.8751040687 (cos b cosh b = -1)

The Timoshenko beam (shear deformation with coefficient kappa = 5/6 and
rotary inertia rho I) lowers omega_1 by a relative 0.83 (T/L)^2 for these
moduli (nu = 2/7): -0.83 % at L/T = 10, the example's default.
:func:`timoshenko_omega` solves its clamped-free frequency equation.

The tip is the mean y of the particles within dx of the free end (thermo
column tipy, every thermo step); the closest pair is compute pair/local's
smallest distance over all pairs (column dmin, in dx); the fraction of
particles with a neighbour closer than 0.7 dx comes from the dump frames.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import io
from . import beam_fe

BETA1 = 1.8751040687119611      # first root of cos(b) cosh(b) = -1
PAIR_LIMIT = 0.7                # a particle with a neighbour closer than this (in dx) is paired
KAPPA = 5.0 / 6.0               # shear coefficient of a rectangular section

SUMMARY = ("period_error", "period_error_timoshenko", "period_error_elastic", "amplitude_loss_per_period", "closest_pair_min",
           "pair_fraction_max", "energy_error_max", "periods_reached")


# ------------------------------------------------------------------ theory

def elastic_constants(K: float, G: float) -> dict:
    """Young's modulus, Poisson's ratio and the plane-strain modulus E' =
    E/(1 - nu^2) of an isotropic solid of bulk modulus K and shear modulus G."""
    E = 9.0 * K * G / (3.0 * K + G)
    nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G))
    return {"E": E, "nu": nu, "E_plane_strain": E / (1.0 - nu * nu)}


def section(T: float, dim: int = 2) -> tuple[float, float]:
    """Second moment I and area A of the section: per unit depth in 2-D
    (a strip of thickness T), a square of side T in 3-D."""
    return (T ** 3 / 12.0, T) if dim == 2 else (T ** 4 / 12.0, T * T)


def euler_bernoulli_omega(E: float, I: float, rho: float, A: float, L: float, beta: float = BETA1) -> float:
    """Angular frequency of the clamped-free mode with beta L = beta."""
    return beta ** 2 * np.sqrt(E * I / (rho * A * L ** 4))


def mode_shape(x, L: float, derivative: bool = False):
    """The first clamped-free mode w(x) = cosh z - cos z - s (sinh z - sin z),
    z = beta_1 x/L, normalised to w(L) = 1 (or its slope dw/dx)."""
    b = BETA1
    s = (np.cosh(b) + np.cos(b)) / (np.sinh(b) + np.sin(b))
    wl = np.cosh(b) - np.cos(b) - s * (np.sinh(b) - np.sin(b))
    z = b * np.asarray(x, float) / L
    if derivative:
        return (b / L) * (np.sinh(z) + np.sin(z) - s * (np.cosh(z) - np.cos(z))) / wl
    return (np.cosh(z) - np.cos(z) - s * (np.sinh(z) - np.sin(z))) / wl


def timoshenko_omega(E: float, G: float, rho: float, T: float, L: float, dim: int = 2,
                     kappa: float = KAPPA) -> float:
    """First clamped-free angular frequency of a Timoshenko beam (bending
    modulus E, shear modulus G with coefficient kappa, rotary inertia).

    With W = sum C_k exp(s x): rho A w_tt = kGA (w'' - phi'), rho I phi_tt
    = E I phi'' + kGA (w' - phi) give kGA EI l^2 + w^2 (kGA rho I + rho A EI) l
    + rho A w^2 (rho I w^2 - kGA) = 0 for l = s^2; below the cut-off
    sqrt(kGA/(rho I)) one root is a^2 > 0 and one -b^2 < 0. W = C1 cosh ax
    + C2 sinh ax + C3 cos bx + C4 sin bx, phi' = W'' + q W (q = rho A w^2/kGA);
    clamped at 0 (W = phi = 0), free at L (phi' = 0, W' = phi)."""
    from scipy.optimize import brentq

    I, A = section(T, dim)
    kga, ei = kappa * G * A, E * I

    def det(w):
        c2, c1, c0 = kga * ei, w * w * (kga * rho * I + rho * A * ei), rho * A * w * w * (rho * I * w * w - kga)
        disc = np.sqrt(c1 * c1 - 4.0 * c2 * c0)
        a, b = np.sqrt((-c1 + disc) / (2 * c2)), np.sqrt((c1 + disc) / (2 * c2))
        q = rho * A * w * w / kga
        ka, kb = (a * a + q) / a, (q - b * b) / b
        ch, sh, co, si = np.cosh(a * L), np.sinh(a * L), np.cos(b * L), np.sin(b * L)
        m = np.array([[1.0, 0.0, 1.0, 0.0],                                  # W(0)
                      [0.0, ka, 0.0, -kb],                                   # phi(0)
                      [ka * a * ch, ka * a * sh, kb * b * co, kb * b * si],  # phi'(L)
                      [a * sh - ka * sh, a * ch - ka * ch, -b * si - kb * si, b * co + kb * co]])  # W'(L) - phi(L)
        return np.linalg.det(m / np.abs(m).max(axis=1)[:, None])

    w0 = euler_bernoulli_omega(E, I, rho, A, L)
    ws = np.linspace(0.3 * w0, 1.05 * w0, 300)
    d = np.array([det(w) for w in ws])
    k = np.nonzero(np.sign(d[:-1]) != np.sign(d[1:]))[0]
    if not k.size:
        raise ValueError(f"timoshenko_omega: no root below 1.05 omega_EB (L/T = {L / T:g})")
    return float(brentq(det, ws[k[0]], ws[k[0] + 1], xtol=1e-15 * w0))


def theory(K: float, G: float, rho: float, T: float, L: float, dim: int = 2) -> dict:
    """Both theories' first-mode frequency and period for the scene."""
    c = elastic_constants(K, G)
    Eb = c["E_plane_strain"] if dim == 2 else c["E"]
    I, A = section(T, dim)
    w_eb = euler_bernoulli_omega(Eb, I, rho, A, L)
    w_t = timoshenko_omega(Eb, G, rho, T, L, dim)
    w_el, el_err = beam_fe.elastic_omega(float(L), float(T), float(K), float(G), float(rho), dim)
    return dict(c, E_bending=Eb, I=I, A=A, omega_eb=w_eb, period_eb=2 * np.pi / w_eb, omega_timoshenko=w_t,
                period_timoshenko=2 * np.pi / w_t, timoshenko_correction=w_t / w_eb - 1.0, omega_elastic=w_el,
                period_elastic=2 * np.pi / w_el, elastic_correction=w_el / w_eb - 1.0, elastic_uncertainty=el_err)


# ------------------------------------------------------------------ metrics

def zero_crossings(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Times where y changes sign (linear interpolation between samples);
    a start at exactly 0 is not a crossing."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    k = np.nonzero((y[:-1] * y[1:] < 0) | ((y[1:] == 0) & (y[:-1] != 0)))[0]
    return t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])


def crossing_period(t, y) -> float:
    """Period from the zero crossings, including the start where the
    history starts at 0 (to 1e-9 of its largest value): the slope of the least-squares line crossing time against
    index is half the period. NaN with fewer than two crossings."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    tc = zero_crossings(t, y)
    if abs(y[0]) <= 1e-9 * np.abs(y).max():      # starts at 0 (to round-off)
        tc = np.concatenate([[t[0]], tc[tc > t[1]]])
    if tc.size < 2:
        return float("nan")
    return float(2.0 * np.polyfit(np.arange(tc.size), tc, 1)[0])


def fit_damped_sine(t, y, period_guess: float) -> dict:
    """Least-squares y = a exp(-lam t) sin(2 pi (t - t0)/P): period P,
    amplitude a, decay rate lam; loss per period 1 - exp(-lam P)."""
    from scipy.optimize import curve_fit

    t, y = np.asarray(t, float), np.asarray(y, float)

    def f(t, a, lam, p, t0):
        return a * np.exp(-lam * t) * np.sin(2 * np.pi * (t - t0) / p)

    a0 = float(np.abs(y).max()) or 1.0
    # converged to round-off (curve_fit's default tolerances, 1.5e-8, leave the
    # period's last digits to the machine's BLAS)
    (a, lam, p, t0), _ = curve_fit(f, t, y, p0=(a0, 0.0, period_guess, 0.0), maxfev=20000, xtol=1e-14, ftol=1e-14)
    rms = float(np.sqrt(np.mean((f(t, a, lam, p, t0) - y) ** 2)) / abs(a))
    return {"period": float(p), "amplitude": float(abs(a)), "decay_rate": float(lam),
            "loss_per_period": float(1.0 - np.exp(-lam * p)), "t0": float(t0), "residual_rms": rms}


def peak_amplitudes(t, y) -> tuple[np.ndarray, np.ndarray]:
    """The largest |y| between successive zero crossings (half-cycle peaks);
    the last, unfinished half cycle is left out, and so is a "half cycle"
    shorter than a quarter of the median one (the straight start's round-off
    crossing zero at t ~ 0, whose peak of 1e-13 made the loss meaningless)."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    edges = np.concatenate([[t[0]], zero_crossings(t, y)])
    if edges.size > 2:
        dur = np.diff(edges)
        keep = np.concatenate([[True], dur > 0.25 * np.median(dur)])
        edges = edges[keep]
    tp, ap = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (t >= lo) & (t <= hi)
        if sel.any():
            k = np.argmax(np.abs(y[sel]))
            tp.append(t[sel][k]), ap.append(abs(y[sel][k]))
    return np.array(tp), np.array(ap)


def nearest_distances(x: np.ndarray) -> np.ndarray:
    """Each particle's distance to its nearest other particle (x: n x d)."""
    from scipy.spatial import cKDTree

    d, _ = cKDTree(x).query(x, k=2)
    return d[:, 1]


def pairing(x: np.ndarray, dx: float, limit: float = PAIR_LIMIT) -> dict:
    """The closest pair in dx and the fraction of particles with a
    neighbour closer than limit dx."""
    d = nearest_distances(x) / dx
    return {"closest": float(d.min()), "fraction": float(np.mean(d < limit))}


def momentum_balance(t, p, force) -> float:
    """Largest |p(t) - p(0) + int_0^t F dt| (trapezoidal rule over the
    samples), F the force on the held particles: the clamp's reaction
    takes the beam's momentum; exact per step for the leap-frog when every
    step is a sample."""
    t, p, force = (np.asarray(a, float) for a in (t, p, force))
    impulse = np.concatenate([[0.0], np.cumsum(0.5 * (force[1:] + force[:-1]) * np.diff(t))])
    return float(np.abs(p - p[0] + impulse).max())


# ------------------------------------------------------------------ a run

def metrics(thermo: dict, frames: list, v: dict, dim: int = 2) -> dict:
    """All metrics of one run: thermo columns (Time, tipy, dmin, etot, ke,
    py, fhy) and the dump frames (io.Frame), v the script's variables."""
    N, LT = int(float(v["N"])), float(v["LT"])
    T = 1.0
    dx, L = T / N, LT * T
    G = float(v.get("G", 0.5))
    th = theory(1.0, G, 1.0, T, L, dim)
    t, y = thermo["Time"], thermo["tipy"]
    p_eb = th["period_eb"]
    m = {k: th[k] for k in ("E", "nu", "E_bending", "period_eb", "period_timoshenko", "timoshenko_correction",
                            "period_elastic", "elastic_correction", "elastic_uncertainty")}
    m.update({"N": N, "dx": dx, "L": L, "t_end": float(t[-1]), "periods_reached": float(t[-1] / p_eb)})
    period = crossing_period(t, y)
    m["period"] = period
    m["period_error"] = period / p_eb - 1.0
    m["period_error_timoshenko"] = period / th["period_timoshenko"] - 1.0
    m["period_error_elastic"] = period / th["period_elastic"] - 1.0
    if np.isfinite(period) and t[-1] > 0.75 * period:
        fit = fit_damped_sine(t, y, period)
        m.update({"period_fit": fit["period"], "amplitude": fit["amplitude"],
                  "amplitude_loss_per_period": fit["loss_per_period"], "fit_residual_rms": fit["residual_rms"]})
        # the initial tip speed over the measured omega: the amplitude of a
        # linear response
        m["amplitude_ratio"] = fit["amplitude"] / (float(v["vtip"]) * fit["period"] / (2 * np.pi))
    tp, ap = peak_amplitudes(t, y)
    if ap.size >= 3:
        m["peak_loss_per_period"] = float(1.0 - (ap[-1] / ap[0]) ** (1.0 / ((ap.size - 1) / 2.0)))
    d = thermo["dmin"]
    m["closest_pair_min"] = float(np.nanmin(d))
    m["closest_pair_final"] = float(d[-1])
    below = np.nonzero(d < PAIR_LIMIT)[0]
    m["t_first_pair_periods"] = float(t[below[0]] / p_eb) if below.size else None
    if frames:
        xs = [f.table[:, [f.names.index(c) for c in ("x", "y", "z")[:dim]]] for f in frames]
        pf = [pairing(x, dx) for x in xs]
        m["pair_fraction_max"] = max(p["fraction"] for p in pf)
        m["pair_fraction_final"] = pf[-1]["fraction"]
        # where pairing starts: the paired particles of the first frame with any
        first = next((k for k, p in enumerate(pf) if p["fraction"] > 0), None)
        if first is not None:
            x = xs[first]
            sel = nearest_distances(x) / dx < PAIR_LIMIT
            m["first_pair_frame_periods"] = float((frames[first].time or 0.0) / p_eb)
            m["first_pair_x_over_L"] = float(np.mean(x[sel, 0]) / L)
            m["first_pair_y_over_T"] = float(np.mean(x[sel, 1]) / T)
    e = thermo["etot"]
    scale = float(np.abs(e[0])) or float(thermo["ke"].max())
    m["energy_error_max"] = float(np.abs(e - e[0]).max() / scale)
    m["energy_error_final"] = float((e[-1] - e[0]) / scale)
    m["ie_min"] = float(thermo["ie"].min())
    if "fhy" in thermo:
        m["momentum_balance"] = momentum_balance(t, thermo["py"], thermo["fhy"]) / float(np.abs(thermo["py"]).max())
    if "holdv" in thermo:
        m["clamp_speed_max"] = float(np.abs(thermo["holdv"]).max())
    return m


def analyze(case: str, outdir, info: dict, dim: int = 2) -> dict:
    """`magisph analyze beam`: metrics JSON and the figure beam.png."""
    outdir = Path(outdir)
    v = info["variables"]
    runs = info.get("runs", {})
    name = "beam" if dim == 2 else "beam3d"
    log = outdir / runs.get(f"in.{name}", {}).get("log", f"log.{name}.lammps")
    thermo = io.read_thermo(log)
    frames = io.read_dump_frames(outdir / f"dump.{name}") if (outdir / f"dump.{name}").exists() else []
    m = metrics(thermo, frames, v, dim)
    final = outdir / f"dump.{name}.final"
    png = outdir / f"{name}.png"
    figure(png, m, thermo, io.read_dump(final) if final.exists() else (frames[-1] if frames else None), dim)
    m["figures"] = [str(png)]
    m["summary"] = list(SUMMARY)
    return m


def figure(png, m: dict, thermo: dict, last, dim: int = 2) -> None:
    """Tip history with the theories' periods marked, the closest pair over
    time, and the last frame coloured by sigma_xx with paired particles ringed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(11, 6.5))
    ax1, ax2 = fig.add_subplot(2, 2, 1), fig.add_subplot(2, 2, 2)
    ax3 = fig.add_subplot(2, 1, 2)
    t, y, pe = thermo["Time"], thermo["tipy"], m["period_eb"]
    ax1.plot(t / pe, y, lw=1.2, label=f"SPH, N = {m['N']}: P = {m['period']:.4g}")
    if "amplitude" in m:
        ax1.plot(t / pe, m["amplitude"] * np.sin(2 * np.pi * t / pe), "k--", lw=0.8,
                 label=f"Euler-Bernoulli P = {pe:.4g}")
    for k in range(1, int(t[-1] / pe * 2) + 1):
        ax1.axvline(k / 2, color="k", lw=0.4, alpha=0.5)
        ax1.axvline(k / 2 * m["period_timoshenko"] / pe, color="tab:red", lw=0.4, ls=":")
    ax1.set_xlabel("t / P_EB (-)")
    ax1.set_ylabel("tip displacement (T)")
    ax1.set_title(f"tip: period error {m['period_error'] * 100:+.2f} % (EB), "
                  f"{m['period_error_timoshenko'] * 100:+.2f} % (Timoshenko, dotted)", fontsize=9)
    ax1.legend(fontsize=7)
    ax2.plot(t / pe, thermo["dmin"], lw=1)
    ax2.axhline(PAIR_LIMIT, color="r", ls="--", lw=0.8, label=f"{PAIR_LIMIT} dx")
    ax2.set_xlabel("t / P_EB (-)")
    ax2.set_ylabel("closest pair (dx)")
    ax2.set_title(f"closest pair: min {m['closest_pair_min']:.3g} dx", fontsize=9)
    ax2.legend(fontsize=7)
    if last is not None:
        x = last.table[:, [last.names.index(c) for c in ("x", "y", "z")[:dim]]]
        s = last.columns.get("sigxx", np.zeros(len(x)))
        lim = float(np.abs(s).max()) or 1.0
        sc = ax3.scatter(x[:, 0], x[:, 1], c=s, s=4, cmap="coolwarm", vmin=-lim, vmax=lim)
        paired = nearest_distances(x) / m["dx"] < PAIR_LIMIT
        ax3.scatter(x[paired, 0], x[paired, 1], s=16, facecolors="none", edgecolors="k", lw=0.6,
                    label=f"paired (< {PAIR_LIMIT} dx): {paired.mean() * 100:.1f} %")
        fig.colorbar(sc, ax=ax3, label="sigma_xx (pressure units)")
        ax3.set_aspect("equal")
        ax3.set_xlabel("x (T)")
        ax3.set_ylabel("y (T)")
        ax3.set_title(f"t = {last.time if last.time is not None else t[-1]:.4g} "
                      f"({m['periods_reached']:.2f} P_EB)", fontsize=9)
        ax3.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
