"""Free-surface breakout of a shock (issue 18): an aluminium flyer hits an
aluminium target at rest (symmetric impact: the particle velocity behind
the shock is up = v0/2 exactly), and the shock breaks out at the target's
free rear surface. The last layers' velocity history against the exact
release of the solver's own EOS (Mie-Gruneisen, Gamma0 0 by default:
magisph.analysis.shock.release_velocity) and against 2 up, with the last
layer's state (rho, e, P) at its densest and at its fastest, the incident
shock inside the target before breakout (its front spike above up and its
plateau), the step at breakout and the conservation of the run
(docs/validation.md, "Free-surface breakout of a strong shock").

    python examples/validation/breakout.py                        # weak, medium, strong; 1-D
    python examples/validation/breakout.py --v0 8 --geom 3d       # one case, 3-D column
    python examples/validation/breakout.py --v0 8 --pair "viscosity riemann limiter off"
    python examples/validation/breakout.py --json out.json        # the numbers, for docs/validation.md

1-D: SPH on a line (pair_style magi dimension 1), as examples/spall. 3-D:
a column 4 dx wide, periodic across. The flyer is d thick, the target 2d
(the release from the flyer's rear reaches the target's rear after the
breakout). Units mm, us, mg (velocity km/s, stress GPa, e MJ/kg).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from magisph import env, io
from magisph.analysis import shock
from magisph.materials import ALUMINIUM_HVI as AL

NLAYERS = 4      # the last layers recorded, 1 = the free-surface layer


def script(v0: float, dx: float, geom: str, hfac: float, d: float, t_end: float, cfl: float,
           gamma: float, strength: bool, pair: str, coeff: str, dump: float = 0.0) -> str:
    """The input script of one run; hist.txt: time, dt, then per recorded
    layer (last first) vx, rho, e, P; then the totals KE, IE, E, px."""
    ntar, nfly = round(2 * d / dx), round(d / dx)
    xlo, xhi = -nfly * dx, ntar * dx
    w = 4 * dx
    if geom == "1d":
        head = f"""dimension 2
boundary s f p
atom_style magi
atom_modify map array
lattice sq {1.0 / dx ** 2} origin 0.5 0.5 0.0
region box block {xlo - dx} {xhi + dx} 0 {dx} -0.5 0.5 units box
create_box 1 box
region target block 0 {xhi} 0 {dx} EDGE EDGE units box
region flyer block {xlo} 0 0 {dx} EDGE EDGE units box
"""
        mass, dim = AL.rho0 * dx, "dimension 1"
    else:
        head = f"""dimension 3
boundary s p p
atom_style magi
atom_modify map array
lattice sc {1.0 / dx ** 3} origin 0.5 0.5 0.5
region box block {xlo - dx} {xhi + dx} 0 {w} 0 {w} units box
create_box 1 box
region target block 0 {xhi} 0 {w} 0 {w} units box
region flyer block {xlo} 0 0 {w} 0 {w} units box
"""
        mass, dim = AL.rho0 * dx ** 3, ""
    st = f"strength elastic/plastic shear {AL.G} yield {AL.Y0}" if strength else ""
    layers, cols = [], []
    for k in range(1, NLAYERS + 1):
        layers.append(f"variable in{k} atom (x>{xhi - k * dx})&&(x<{xhi - (k - 1) * dx})\n"
                      f"group l{k} variable in{k}\n"
                      f"compute v{k} l{k} reduce ave vx\n"
                      f"compute q{k} l{k} magi/atom rho e p\n"
                      f"compute s{k} l{k} reduce ave c_q{k}[1] c_q{k}[2] c_q{k}[3]\n")
        cols.append(f"c_v{k} c_s{k}[1] c_s{k}[2] c_s{k}[3]")
    dumpcmd = ""
    if dump > 0.0:
        # every atom's state every `dump` us (compute magi/atom refreshes
        # itself on every/time steps, docs/compute_magi_atom.md)
        dumpcmd = (f"compute qa all magi/atom rho e p\n"
                   f"dump d all custom 1 dump.breakout id x vx c_qa[1] c_qa[2] c_qa[3]\n"
                   f"dump_modify d sort id every/time {dump} time yes format float %.9g "
                   f"colname c_qa[1] rho colname c_qa[2] e colname c_qa[3] p\n")
    return f"""units lj
{head}create_atoms 1 region target
create_atoms 1 region flyer
group flyer region flyer
magi/set group all mass {mass} rho {AL.rho0} e 0.0 h {hfac * dx}
velocity flyer set {v0} 0.0 0.0 units box
pair_style magi {dim} {pair}
pair_coeff 1 1 eos mie/gruneisen rho0 {AL.rho0} c0 {AL.c0} s {AL.s} gamma {gamma} {st} {coeff}
neighbor {0.5 * dx} bin
neigh_modify every 1 delay 0 check yes
fix step all magi/leapfrog cfl {cfl}
{''.join(layers)}compute g all magi/global
variable t equal time
variable dt equal dt
fix hist all ave/time 1 1 1 v_t v_dt {' '.join(cols)} c_g[1] c_g[2] c_g[3] c_g[4] file hist.txt format " %.16g"
thermo_style custom step time dt c_g[3] c_g[4]
thermo_modify norm no flush yes
thermo 1000
{dumpcmd}magi/run {t_end} upto
"""


def run(v0: float, dx: float = 0.01, geom: str = "1d", hfac: float = 1.5, d: float = 1.0,
        cfl: float = 0.3, gamma: float = 0.0, strength: bool = False, pair: str = "", coeff: str = "",
        workdir: Path | None = None) -> dict:
    """Run one breakout and return its numbers (velocities km/s)."""
    up = 0.5 * v0
    us = AL.c0 + AL.s * up
    t_b = 2 * d / us                        # shock at the free surface (linear Hugoniot)
    t_end = t_b + 0.5 * d / us              # before the flyer's release arrives there
    u_rel = shock.release_velocity(up, AL, gamma)
    with tempfile.TemporaryDirectory() as tmp:
        wd = Path(workdir) if workdir else Path(tmp)
        wd.mkdir(parents=True, exist_ok=True)
        (wd / "in.breakout").write_text(script(v0, dx, geom, hfac, d, t_end, cfl, gamma, strength, pair, coeff,
                                                dump=0.6 * t_b))
        proc = subprocess.run([str(env.lmp_executable()), "-in", "in.breakout", "-log", "log.lammps",
                               "-nocite", "-screen", "none"], cwd=wd, capture_output=True, text=True)
        if proc.returncode != 0:
            raise RuntimeError(f"lmp failed: {proc.stdout[-2000:]}{proc.stderr[-2000:]}")
        h = np.loadtxt(wd / "hist.txt", comments="#")
        frames = io.read_dump_frames(wd / "dump.breakout")
    t, dt = h[:, 1], h[:, 2]
    lay = [h[:, 3 + 4 * k: 7 + 4 * k] for k in range(NLAYERS)]     # vx, rho, e, P
    tot = h[:, 3 + 4 * NLAYERS:]
    v1 = lay[0][:, 0]
    i_pk = int(np.argmax(v1))
    # breakout: the last layer first moves at up (half its final speed)
    i_b = int(np.argmax(v1 > up))
    late = t > t_b + 0.25 * (t_end - t_b)
    out = {"v0": v0, "up": up, "dx": dx, "geom": geom, "hfac": hfac, "pair": pair, "strength": strength,
           "u_release": u_rel, "u_2up": 2 * up, "t_breakout_est": t_b,
           "peak": [float(l[:, 0].max()) for l in lay],
           "peak_error": float(v1.max() / u_rel - 1.0),
           "late_mean": [float(l[late, 0].mean()) for l in lay],
           "t_peak": float(t[i_pk]),
           "dt_at_breakout": float(dt[i_b]), "dt_median": float(np.median(dt)),
           "steps": int(len(t))}
    # the last layer's state when the shock reaches it (its peak density)
    # and at its peak velocity: rho, e, P
    j = int(np.argmax(lay[0][:, 1]))
    out["last_at_rho_max"] = {"t": float(t[j]), "v": float(lay[0][j, 0]), "rho": float(lay[0][j, 1]),
                              "e": float(lay[0][j, 2]), "P": float(lay[0][j, 3])}
    out["last_at_peak"] = {"t": float(t[i_pk]), "v": float(v1[i_pk]), "rho": float(lay[0][i_pk, 1]),
                           "e": float(lay[0][i_pk, 2]), "P": float(lay[0][i_pk, 3])}
    # the incident shock inside the target, before any release (0.6 t_b):
    # its largest velocity over up (the front's spike) and the mean of the
    # plateau from 0.1 to 0.4 d behind the front
    f = min(frames, key=lambda fr: abs(fr.time - 0.6 * t_b))
    x, vx = f["x"], f["vx"]
    front = x[vx > 0.5 * up].max()
    plateau = (x < front - 0.1 * d) & (x > front - 0.4 * d)
    near = (x > front - 0.1 * d) & (x <= front)
    out["shock"] = {"t": float(f.time), "spike": float(vx[near].max() / up - 1.0),
                    "plateau": float(vx[plateau].mean() / up - 1.0)}
    out["energy_drift"] = float((tot[-1, 2] - tot[0, 2]) / tot[0, 2])
    out["momentum_drift"] = float((tot[-1, 3] - tot[0, 3]) / tot[0, 3])
    out["history"] = {"t": t.tolist(), "v": [l[:, 0].tolist() for l in lay]}
    return out


def report(r: dict) -> str:
    lines = [f"v0 {r['v0']} km/s ({r['geom']}, dx {r['dx']}, h {r['hfac']} dx, pair '{r['pair']}'"
             f"{', strength' if r['strength'] else ''}): up {r['up']:.4f}, exact release "
             f"{r['u_release']:.4f}, 2 up {r['u_2up']:.4f}",
             "  layer (1 = free surface): peak, late mean: " + "; ".join(
                 f"{k + 1}: {p:.4f} ({p / r['u_release'] - 1:+.1%}), {m:.4f}"
                 for k, (p, m) in enumerate(zip(r["peak"], r["late_mean"]))),
             f"  incident shock at t {r['shock']['t']:.4f}: front spike {r['shock']['spike']:+.1%} of up, "
             f"plateau {r['shock']['plateau']:+.2%}",
             f"  last layer at max rho: {r['last_at_rho_max']}",
             f"  last layer at peak v:  {r['last_at_peak']}",
             f"  dt at breakout {r['dt_at_breakout']:.3e} (median {r['dt_median']:.3e}), steps {r['steps']}, "
             f"energy drift {r['energy_drift']:.2e}, momentum drift {r['momentum_drift']:.2e}"]
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--v0", type=float, nargs="*", default=[0.8, 4.0, 8.0],
                    help="impact speeds (km/s); up = v0/2")
    ap.add_argument("--dx", type=float, default=None, help="spacing (mm); default 0.01 (1-D), 0.04 (3-D)")
    ap.add_argument("--geom", choices=("1d", "3d"), default="1d")
    ap.add_argument("--hfac", type=float, default=1.5)
    ap.add_argument("--d", type=float, default=None, help="flyer thickness (mm); default 1 (1-D), 0.8 (3-D)")
    ap.add_argument("--cfl", type=float, default=0.3)
    ap.add_argument("--gamma", type=float, default=0.0)
    ap.add_argument("--strength", action="store_true", help="elastic/plastic (G 25, Y 0.55)")
    ap.add_argument("--pair", default="", help="extra pair_style magi keywords")
    ap.add_argument("--coeff", default="", help="extra pair_coeff keywords")
    ap.add_argument("--history", action="store_true", help="print the last layer's history")
    ap.add_argument("--json", help="write the results here")
    a = ap.parse_args()
    dx = a.dx or (0.01 if a.geom == "1d" else 0.04)
    d = a.d or (1.0 if a.geom == "1d" else 0.8)
    res = []
    for v0 in a.v0:
        r = run(v0, dx, a.geom, a.hfac, d, a.cfl, a.gamma, a.strength, a.pair, a.coeff)
        print(report(r), flush=True)
        if a.history:
            t, v = np.array(r["history"]["t"]), np.array(r["history"]["v"])
            for i in range(0, len(t), max(1, len(t) // 60)):
                print(f"    t {t[i]:.4f}  " + "  ".join(f"{x:.4f}" for x in v[:, i]))
        res.append({k: val for k, val in r.items() if k != "history"})
    if a.json:
        Path(a.json).write_text(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
