"""Interleaved A/B throughput of the MAGI benchmark set-ups of two trees,
each with its own plugin: the old code against the new one, on the same
machine in one sitting. Each measurement runs in its own process (a plugin
cannot be loaded twice); the order of A and B alternates per round; the
medians over the rounds are printed. For a change that must not cost speed
(a refactor), compare the medians, and with a noisy machine the
instruction counts too (docs/performance.md).

    python examples/benchmark/ab.py --old-root OLD --old-plugin OLD/build \\
        --new-root . --new-plugin build [--rounds 9] [--steps 100] [--case gas ...]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys

CASES = ["gas", "solid2", "solid4"]

# one measurement: the tree's bench.py, its MAGI set-up, measure()
CODE = r'''
import importlib.util, json, sys
sys.path.insert(0, {root!r} + "/python")
spec = importlib.util.spec_from_file_location("bench", {root!r} + "/examples/benchmark/bench.py")
bench = importlib.util.module_from_spec(spec)
spec.loader.exec_module(bench)
from mpi4py import MPI
stock, magi, label = bench.CASES[{case!r}]
print(json.dumps(bench.measure(magi, {steps}, MPI.COMM_WORLD)))
'''


def measure(root: str, plugin: str, case: str, steps: int) -> float:
    env = dict(os.environ, MAGISPH_PLUGIN_DIR=plugin, LAMMPS_PLUGIN_PATH=plugin, PYTHONPATH=root + "/python",
               OPENBLAS_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    out = subprocess.run([sys.executable, "-c", CODE.format(root=root, case=case, steps=steps)], env=env,
                         capture_output=True, text=True, check=True)
    return json.loads([ln for ln in out.stdout.splitlines() if ln.startswith("{")][-1])["katom_step_per_s"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--old-root", required=True)
    ap.add_argument("--old-plugin", required=True, help="folder of the old magiplugin.so")
    ap.add_argument("--new-root", required=True)
    ap.add_argument("--new-plugin", required=True, help="folder of the new magiplugin.so")
    ap.add_argument("--rounds", type=int, default=9)
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--case", nargs="*", default=CASES, choices=CASES)
    ap.add_argument("--json", help="write every measurement to this file")
    args = ap.parse_args()
    trees = {"old": (os.path.abspath(args.old_root), os.path.abspath(args.old_plugin)),
             "new": (os.path.abspath(args.new_root), os.path.abspath(args.new_plugin))}
    res = {t: {c: [] for c in args.case} for t in trees}
    for r in range(args.rounds):
        order = ["old", "new"] if r % 2 == 0 else ["new", "old"]
        for c in args.case:
            for t in order:
                res[t][c].append(measure(*trees[t], c, args.steps))
        print(f"round {r + 1}: " + ", ".join(f"{c} {res['old'][c][-1]:.1f}/{res['new'][c][-1]:.1f}"
                                              for c in args.case), flush=True)
    for c in args.case:
        mo, mn = statistics.median(res["old"][c]), statistics.median(res["new"][c])
        ratios = [b / a for a, b in zip(res["old"][c], res["new"][c])]
        print(f"{c:7s} median katom-step/s: old {mo:9.1f}  new {mn:9.1f}  new/old {mn / mo:.3f} "
              f"(single rounds {min(ratios):.2f}-{max(ratios):.2f})")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(res, fh, indent=1)


if __name__ == "__main__":
    main()
