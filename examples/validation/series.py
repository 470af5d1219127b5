"""Accuracy against cost: run a validation case at several resolutions
through the magisph command line and record, per run, the error against
the case's reference, particles, steps, wall time and ranks.

    python examples/validation/series.py CASE [CASE ...] [--outdir runs/series] [--reuse]
    python examples/validation/series.py --plot [--data docs/data] [--out docs/figures/accuracy_cost.png]
    python examples/validation/series.py --table CASE     # markdown rows from the recorded data

Each finished series is written to docs/data/series_<CASE>.json (the
numbers behind docs/validation.md and its error-against-wall-time plot);
--plot redraws the figure from those files without rerunning anything.
"""

from __future__ import annotations

import argparse
import json
import shlex
from pathlib import Path

from magisph import cli, env

REPO = env.REPO_ROOT

# case -> the runs of its series (overrides of the input's index variables,
# ranks), the metric that is its error against the reference, and a label.
SERIES = {
    "noh1d": {
        "runs": [({"R": "100", "T": "60", "dx": dx}, 1) for dx in ("1.0", "0.5", "0.25")],
        "metric": "plateau_error", "reference": "exact plateau 4",
    },
    "noh2d": {
        "runs": [({"dx": "1.0"}, 1), ({"dx": "0.5"}, 1), ({"dx": "0.25"}, 2)],
        "metric": "plateau_error", "reference": "exact plateau 16",
    },
    # the variable smoothing length (pair_style magi smoothing density,
    # eta 1.3), drawn in the panel of the fixed-h series
    "noh2d-varh": {
        "runs": [("noh2d", {"dx": dx, "smoothing": "density", "hfac": "1.3"}, 1) for dx in ("1.0", "0.5")],
        "metric": "plateau_error", "reference": "exact plateau 16", "panel": "noh2d",
        "label": "MAGI-SPH, variable h (eta 1.3)",
    },
    "noh3d": {
        "runs": [({"R": "40", "T": "24", "dx": dx}, 1) for dx in ("1.333", "1.0", "0.8")],
        "metric": "plateau_error", "reference": "exact plateau 64",
    },
    # the wall-heating trough with wall heating on (the series above) and off
    "noh-nowallheat": {
        "runs": [("noh1d", {"R": "100", "T": "60", "dx": "1.0", "g1": "0", "g2": "0"}, 1),
                 ("noh2d", {"dx": "1.0", "g1": "0", "g2": "0"}, 1)],
        # (3-D without wall heating: the centre collapses, more than 2000
        # neighbors per atom at t = 16.5; docs/validation.md)
        "metric": "plateau_error", "reference": "exact plateau", "plot": False,
    },
    "taylor": {
        "runs": [({"dx": "0.76e-3"}, 1), ({"dx": "0.38e-3"}, 1), ({"dx": "0.253e-3"}, 1)],
        "metric": "L_error_vs_experiment", "reference": "experiment L/L0 = 0.78",
        "magi_only_after": 2,   # smd/ulsph at the two coarser resolutions only (8x the particles)
        "stock_metric": "smd_L_error_vs_experiment", "stock_cost": "smd_cpu_s", "stock_label": "smd/ulsph",
        "extra_metrics": [("D_error_vs_experiment", "experiment D/D0 = 1.80")],
    },
    "sod": {
        "runs": [({"dx": dx}, 1) for dx in ("0.01", "0.005", "0.0025", "0.00125")],
        "metric": "magi_L1_rho", "reference": "exact Riemann solution, L1 density",
        "stock_metric": "stock_L1_rho", "stock_cost": "stock_cpu_s", "stock_label": "sph/rhosum + sph/idealgas",
    },
    # 1-D Sod with variable h (h = 2 local spacings, summation), at the
    # particle numbers of the 3-D column's series (1320 at dx 0.000625);
    # drawn in the Sod panel
    "sod1d": {
        "runs": [({"dx": dx}, 1) for dx in ("0.00125", "0.000625", "0.0003125")],
        "metric": "magi_L1_rho", "reference": "exact Riemann solution, L1 density",
        "panel": "sod", "label": "1-D, variable h (eta 2, summation)",
    },
    # the same with eq. (19)'s continuity density, h = 1.5 spacings
    "sod1d-volume": {
        "runs": [("sod1d", {"dx": dx, "hfac": "1.5", "density": "continuity/volume"}, 1)
                 for dx in ("0.00125", "0.000625", "0.0003125")],
        "metric": "magi_L1_rho", "reference": "exact Riemann solution, L1 density",
        "panel": "sod", "label": "1-D, variable h (eta 1.5, eq. 19)",
    },
    # the same tube at fixed h, summation density, h 5 dx left, 10 dx right
    # (the best fixed-h set of a scan of hfac 3-5, hratio 2-8)
    "sod1d-fixed": {
        "runs": [("sod1d", {"dx": dx, "smoothing": "fixed", "hgrow": "0", "hfac": "5", "hratio": "2",
                            "density": "summation"}, 1)
                 for dx in ("0.00125", "0.000625", "0.0003125")],
        "metric": "magi_L1_rho", "reference": "exact Riemann solution, L1 density",
        "panel": "sod", "label": "1-D, fixed h (5 dx | 10 dx, summation)",
    },
    "shocktube": {
        "runs": [({"dx": dx}, 1) for dx in ("2", "1", "0.5")],
        "metric": "magi_L1_rho", "reference": "LAMMPS's exact_solution.dat, L1 density",
        "stock_metric": "stock_L1_rho", "stock_cost": "stock_cpu_s", "stock_label": "sph/rhosum + sph/idealgas",
    },
    "hvi": {
        "runs": [({"dx": dx}, 1) for dx in ("0.5", "0.4", "0.3", "0.25")],
        "metric": "u_free_surface_eos_error", "reference": "bumper free surface, its EOS's release isentrope 7.24 km/s",
    },
    # with Steinberg's Gruneisen gammas (thermal pressure on release), which
    # needs eq. (19)'s density rate with its consistent forces and energy
    # rate below dx 0.5
    "hvi-steinberg": {
        "runs": [("hvi", {"dx": dx, "gcu": "2.02", "gal": "1.97", "density": "continuity/volume"}, 1)
                 for dx in ("0.5", "0.4", "0.3", "0.25")],
        "metric": "u_free_surface_eos_error",
        "reference": "bumper free surface, its EOS's release isentrope 7.72 km/s (Al Gamma0 1.97)",
    },
    # the variable smoothing length (pair_style magi smoothing density, eta
    # initial: h = 2 dx at the start), default Gamma0 = 0 and eq. 24; hmax
    # 2 h0 with bound clamp (at dx 0.5 h stays within 0.91-1.34 h0 to 10 us:
    # the Gamma0 = 0 debris releases to about rho0; a larger hmax only
    # widens the ghost cutoff and the bins)
    "hvi-varh": {
        "runs": [("hvi", {"dx": dx, "smoothing": "density eta initial bound clamp",
                          "hbounds1": f"hmax {4 * float(dx):g}", "hbounds2": f"hmax {4 * float(dx):g}"}, 1)
                 for dx in ("0.4", "0.3")],
        "metric": "u_free_surface_eos_error", "panel": "hvi", "label": "MAGI-SPH, variable h (eta initial)",
        "reference": "bumper free surface, its EOS's release isentrope 7.24 km/s",
    },
    # the Tillotson EOS for both materials (eq. 19's density rate, which it
    # needs in 3-D, docs/validation.md), coarse resolutions; the reference
    # is the release of the bumper along Al's Tillotson isentrope
    "hvi-tillotson": {
        "runs": [("hvi", {"dx": dx, "eos": "tillotson", "density": "continuity/volume"}, 1)
                 for dx in ("0.5", "0.4")],
        "metric": "u_free_surface_eos_error", "panel": "hvi", "label": "MAGI-SPH, Tillotson (eq. 19)",
        "reference": "bumper free surface, Al's Tillotson release isentrope 7.73 km/s",
    },
    # failure and damage on (in.hvi -var damage floorjc: the spall floor
    # and Johnson-Cook damage of both materials), the default EOS; with
    # eq. 19's density rate: with eq. 24 a failed aluminium atom expands
    # through zero density (at about 1 us, dx 0.4, docs/validation.md)
    "hvi-damage": {
        "runs": [("hvi", {"dx": dx, "damage": "floorjc", "density": "continuity/volume"}, 1)
                 for dx in ("0.5", "0.4")],
        "metric": "u_free_surface_eos_error", "panel": "hvi", "label": "MAGI-SPH, failure floor + JC damage",
        "reference": "bumper free surface, its EOS's release isentrope 7.24 km/s",
        # not drawn: the rear layer spalls off, so the free-surface gauge
        # measures a flying layer, not the release (docs/validation.md)
        "plot": False,
    },
    # 1-D spall (examples/spall): the spall strength from the pull-back
    # (Stepanov's elastic-plastic formula) against the input 1.2 GPa
    "spall": {
        "runs": [({"dx": dx}, 1) for dx in ("0.02", "0.01", "0.005")],
        "metric": "error_vs_input", "reference": "input spall strength 1.2 GPa (failure pmin -1.2)",
    },
    # the clamped elastic beam in bending (examples/beam, issue 17): the
    # updated-Lagrangian solver at 5, 10, 20 particles through the
    # thickness, 2 periods
    "beam": {
        "runs": [({"N": n, "formulation": "updated", "root": "held"}, 1) for n in ("5", "10", "20")],
        "metric": "period_error", "reference": "Euler-Bernoulli first-mode period (plane strain)",
        "label": "MAGI-SPH, updated Lagrangian",
    },
    # the same at half the tip speed (0.005), where N 5 and 10 do not pair:
    # the solver's convergence without the tensile instability; drawn in
    # the beam panel
    "beam-linear": {
        "runs": [("beam", {"N": n, "vtip": "0.005", "formulation": "updated", "root": "held"}, 1) for n in ("5", "10", "20")],
        "metric": "period_error", "reference": "Euler-Bernoulli first-mode period (plane strain)",
        "panel": "beam", "label": "MAGI-SPH, updated Lagrangian, tip speed 0.005",
    },
    # the total-Lagrangian form (pair_style magi formulation total, its
    # default hourglass 10, viscosity on), and without viscosity (the
    # time-centred TL step keeps it bounded); drawn in the beam panel
    "beam-tl": {
        "runs": [("beam", {"N": n, "formulation": "total hourglass 10", "root": "held"}, 1) for n in ("5", "10", "20")],
        "metric": "period_error", "reference": "Euler-Bernoulli first-mode period (plane strain)",
        "panel": "beam", "label": "MAGI-SPH, total Lagrangian (hourglass 10)",
    },
    "beam-tl-inviscid": {
        "runs": [("beam", {"N": n, "formulation": "total hourglass 10", "visc": "off", "root": "held"}, 1) for n in ("5", "10")],
        "metric": "period_error", "reference": "Euler-Bernoulli first-mode period (plane strain)",
        "panel": "beam", "label": "MAGI-SPH, total Lagrangian (hourglass 10), viscosity off",
    },
    # the clamp as a mirror plane whose images carry the negated displacement
    # (fix magi/mirror clamp) and the quadratic fit of F (formulation total
    # fit quadratic): measured against the 2-D elastic solution (finite
    # elements, magisph.analysis.beam_fe); drawn in the beam panel
    "beam-tl-clamp": {
        "runs": [("beam", {"N": n, "root": "mirror", "formulation": "total hourglass 10 hgform potential fit quadratic"}, 1)
                 for n in ("5", "10", "20")],
        "metric": "period_error_elastic", "reference": "2-D plane-strain elastic first-mode period (finite elements)",
        "panel": "beam", "label": "TL, quadratic fit, clamp plane, hg potential (vs elasticity)",
    },
    "beam-tl-clamp-inviscid": {
        "runs": [("beam", {"N": n, "root": "mirror", "formulation": "total hourglass 10 hgform potential fit quadratic", "visc": "off"}, 1)
                 for n in ("5", "10")],
        "metric": "period_error_elastic", "reference": "2-D plane-strain elastic first-mode period (finite elements)",
        "panel": "beam", "label": "the same, viscosity off (vs elasticity)",
    },
    # the 3-D cantilever (examples/beam/in.beam3d, 1 period) with the same
    # options, against the 3-D elastic solution
    "beam3d-tl-clamp": {
        "runs": [("beam3d", {"N": n, "root": "mirror", "formulation": "total hourglass 10 hgform potential fit quadratic"}, 1)
                 for n in ("3", "5", "7")],
        "metric": "period_error_elastic", "reference": "3-D elastic first-mode period (finite elements)",
        "plot": False,
    },
    "beam3d-tl-clamp-inviscid": {
        "runs": [("beam3d", {"N": n, "root": "mirror", "formulation": "total hourglass 10 hgform potential fit quadratic",
                             "visc": "off"}, 1) for n in ("3", "5")],
        "metric": "period_error_elastic", "reference": "3-D elastic first-mode period (finite elements)",
        "plot": False,
    },
    # every current solver option on the same beam at N 10 (run by
    # examples/beam/measure.py, which records the runs the energy guard
    # stops and reruns them with guard off); not drawn
    "beam-options": {
        "runs": [("beam", dict(o, N="10", formulation="updated", root="held"), 1) for o in (
            {}, {"visc": "off"}, {"astress": "0.3 4"}, {"astress": "1.0 4"}, {"hfac": "2.0"},
            {"kernel": "wendland/c4"}, {"kernel": "wendland/c4", "hfac": "2.0"}, {"kernel": "quintic", "hfac": "1.2"},
            {"density": "continuity/volume"}, {"density": "summation"},
            # the checks of the scene itself: half the amplitude (linear
            # response), half the step (time error)
            {"vtip": "0.005"}, {"cfl": "0.15"})],
        "metric": "period_error", "reference": "Euler-Bernoulli first-mode period (plane strain)", "plot": False,
    },
}

KEEP = ("natoms", "steps", "wall_s", "cpu_s", "nprocs", "plateau_mean", "plateau_error", "shock_error_in_h",
        "e_post", "trough_depth", "trough_width", "L1_density", "L_over_L0", "D_over_D0",
        "L_error_vs_experiment", "D_error_vs_experiment", "energy_drift", "smd_L_over_L0",
        "smd_D_over_D0", "smd_L_error_vs_experiment", "smd_natoms", "smd_steps", "smd_wall_s", "smd_cpu_s",
        "magi_L1_rho", "magi_L1_u", "magi_L1_p", "stock_L1_rho", "stock_L1_u", "stock_L1_p", "stock_steps",
        "stock_wall_s", "stock_cpu_s", "hole_diameter", "cloud_front", "v_front_fit", "cloud_vz_mean",
        "u_free_surface", "u_free_surface_error", "u_free_surface_eos_error", "cloud_vz_error", "cu_front",
        "momentum_drift", "period", "period_error", "period_error_timoshenko", "period_error_elastic", "period_fit",
        "amplitude_loss_per_period", "peak_loss_per_period", "closest_pair_min", "closest_pair_final",
        "t_first_pair_periods", "pair_fraction_max", "pair_fraction_final", "energy_error_max",
        "energy_error_final", "ie_min", "periods_reached", "amplitude_ratio", "momentum_balance",
        "first_pair_frame_periods", "first_pair_x_over_L", "first_pair_y_over_T", "cu_failed_fraction",
        "al_failed_fraction", "al_front", "du", "sigma_stepanov", "error_vs_input", "failed", "energy_error",
        "momentum_error")


def run_series(case: str, outroot: Path, datadir: Path, reuse: bool = False) -> dict:
    spec = SERIES[case]
    rows = []
    for k, run in enumerate(spec["runs"]):
        # a run is (overrides, ranks) of the series' case, or (case, overrides, ranks)
        name, (overrides, nprocs) = (run[0], run[1:]) if len(run) == 3 else (case, run)
        tag = "_".join(f"{a}{b}" for a, b in overrides.items())
        outdir = outroot / case / (tag if name == case else f"{name}_{tag}")
        magi_only = k >= spec.get("magi_only_after", len(spec["runs"]))
        print(f"{case}: {overrides} on {nprocs} rank(s){' (MAGI only)' if magi_only else ''}", flush=True)
        done = outdir / "run.json"
        if reuse and done.exists() and all(json.loads(done.read_text())["variables"].get(a) == b
                                           for a, b in overrides.items()):
            info = json.loads(done.read_text())
            print("  (reusing the finished run in", outdir, ")")
        else:
            info = cli.run(name, outdir, nprocs, overrides, magi_only=magi_only)
        m = cli.analyze(name, outdir)
        # quoted, so that a value with spaces (smoothing=density ...) pastes into a shell
        row = {"case": name, "overrides": overrides, "command": f"magisph run {name} --np {nprocs} "
               + " ".join(f"--var {shlex.quote(f'{a}={b}')}" for a, b in overrides.items())
               + (" --magi-only" if magi_only else "") + " --analyze"}
        if "stock" in m.get("styles", {}):
            m["stock_cpu_s"] = m["styles"]["stock"].get("cpu_s")
        row.update({key: m[key] for key in KEEP if key in m and m[key] is not None})
        rows.append(row)
        print(f"  {spec['metric']} = {m.get(spec['metric'])}, {info['natoms']} particles, "
              f"{info['steps']} steps, {info['wall_s']:.1f} s", flush=True)
    out = {"case": case, "metric": spec["metric"], "reference": spec["reference"], "rows": rows}
    datadir.mkdir(parents=True, exist_ok=True)
    (datadir / f"series_{case}.json").write_text(json.dumps(out, indent=1))
    return out


def plot(datadir: Path, out: Path) -> None:
    from magisph import plots

    series = [json.loads(p.read_text()) for p in sorted(datadir.glob("series_*.json"))]
    order = list(SERIES)
    series.sort(key=lambda s: order.index(s["case"]) if s["case"] in order else len(order))
    out.parent.mkdir(parents=True, exist_ok=True)
    plots.accuracy_cost_figure(series, SERIES, out)
    print(f"figure: {out}")


def table(case: str, datadir: Path) -> None:
    s = json.loads((datadir / f"series_{case}.json").read_text())
    keys = [k for k in KEEP[5:] if any(k in r for r in s["rows"])]
    print("| run | particles | steps | wall time, ranks | core-s | " + " | ".join(keys) + " | command |")
    print("|" + "---|" * (len(keys) + 6))
    for r in s["rows"]:
        vals = " | ".join(f"{r[k]:.4g}" if k in r else "" for k in keys)
        print(f"| {r.get('case', case)} {r['overrides']} | {r['natoms']} | {r['steps']} | {r['wall_s']:.1f} s, "
              f"{r['nprocs']} | {r.get('cpu_s', float('nan')):.1f} | {vals} | `{r['command']}` |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cases", nargs="*", help="cases to run: " + ", ".join(sorted(SERIES)))
    ap.add_argument("--outdir", type=Path, default=Path("runs/series"))
    ap.add_argument("--data", type=Path, default=REPO / "docs" / "data")
    ap.add_argument("--plot", action="store_true")
    ap.add_argument("--reuse", action="store_true", help="analyse finished run folders instead of rerunning them")
    ap.add_argument("--out", type=Path, default=REPO / "docs" / "figures" / "accuracy_cost.png")
    ap.add_argument("--table", default=None)
    args = ap.parse_args()
    for case in args.cases:
        if case not in SERIES:
            ap.error(f"unknown case {case}: one of {', '.join(sorted(SERIES))}")
        run_series(case, args.outdir, args.data, args.reuse)
    if args.table:
        table(args.table, args.data)
    if args.plot:
        plot(args.data, args.out)


if __name__ == "__main__":
    main()
