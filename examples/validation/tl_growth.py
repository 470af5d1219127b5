"""The inviscid energy growth of the free elastic block of
tests/test_total_lagrangian.py (docs/validation.md, "The TL option
finished", item 1): viscosity off, the run in chunks of one time unit to
t = 150 or until the energy error exceeds 10 initial kinetic energies.
Prints per cfl: the step at the end, the error over t < 5 (base), the
time it first exceeds 10 x base, the growth rate of log(error) while it is
between 1e-2 and 5, and the velocity's checkerboard content at the end.

    python examples/validation/tl_growth.py total "hourglass 0" 0.3 0.15 0.075
    python examples/validation/tl_growth.py updated "" 0.3 0.15
    python examples/validation/tl_growth.py staggered "" 0.3 0.15

(staggered: the updated-Lagrangian block with fix magi/leapfrog scheme
staggered, docs/validation.md "Time-centred step for updated-Lagrangian
solids".)
"""
import json
import sys

import numpy as np

from magisph import env

sys.path.insert(0, str(env.REPO_ROOT / "tests"))
from test_total_lagrangian import BLOCK, VIBRATE, owned  # noqa: E402

def run(form, hg, cfl, tmax=150.0, chunk=1.0):
    inst = env.lammps_instance()
    txt = BLOCK.format(nx=8, ny=6, h=1.3, visc="off", hg=hg, c0=1.0, strength="strength elastic shear 0.5", skin=0.4)
    if form in ("updated", "staggered"):
        txt = txt.replace("formulation total " + hg, "")
    scheme = " scheme staggered" if form == "staggered" else ""
    inst.commands_string(txt)
    inst.commands_string(VIBRATE.format(cfl=cfl).replace("account no", "account no guard off" + scheme))
    inst.command("run 0")
    e0 = inst.extract_compute("g", 0, 1)[2]
    ke0 = 0.5 * 48 * 0.01**2
    ts, es = [], []
    t = 0.0
    while t < tmax:
        try:
            inst.command(f"magi/run {t+chunk}")
        except Exception as ex:
            print("stopped", ex); break
        t += chunk
        e = inst.extract_compute("g", 0, 1)[2]
        ts.append(t); es.append((e - e0) / ke0)
        if abs(es[-1]) > 10: break
    v = owned(inst, "v")[:, :2]; x0 = owned(inst, "x0")[:, :2]
    # checkerboard content of the final velocity
    sgn = (-1.0) ** (np.round(x0[:, 0] - 0.5) + np.round(x0[:, 1] - 0.5))
    cb = np.abs((v * sgn[:, None]).sum(axis=0)).sum() / np.abs(v).sum(axis=0).sum()
    dt = inst.get_thermo("dt")
    inst.close()
    es = np.abs(np.array(es))
    # growth: first time the error exceeds 10x its level over the first 5 time units
    base = es[:5].max() if len(es) >= 5 else es.max()
    tg = next((ti for ti, ei in zip(ts, es) if ei > 10 * base and ei > 1e-3), None)
    # e-folding rate from the last decade of growth
    sel = (es > 1e-2) & (es < 5)
    rate = None
    if sel.sum() > 3:
        rate = np.polyfit(np.array(ts)[sel], np.log(es[sel]), 1)[0]
    return dict(form=form, hg=hg, cfl=cfl, dt=dt, base=base, t_growth=tg, rate=rate, final=es[-1], tend=ts[-1], checker=cb)

if __name__ == "__main__":
    form = sys.argv[1]; hg = sys.argv[2]
    for cfl in map(float, sys.argv[3:]):
        r = run(form, hg, cfl)
        print(json.dumps(r), flush=True)
