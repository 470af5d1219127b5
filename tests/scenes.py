"""Scenes of the solver tests: the one place for the input headers and the
particle sets that several tests share.

* header(): the commands before the box (magisph.scene.header): units,
  dimension, boundary, atom_style magi, atom_modify map array;
* write_data() / load(): a particle set as a data file (magisph.scene);
  state(): the owned atoms' fields read back sorted by ID;
* line_1d(), cubic_lattice(): particle positions;
* impact(): the copper block on an aluminium plate of the activity,
  unphysical-state and MPI tests (materials COPPER_TESTS, ALUMINIUM_TESTS);
  impact_varh(): the same with pair_style magi smoothing density;
* stability_scene(), tension(): the stability suite's scenes
  (magisph.stability) with changes, the free bar in tension, and
  assert_tension_cured(), what a cure of its tensile instability shows;
* ringing_ball(): a 3-D elastic ball, expanding and spinning, and its
  totals at the start and the end (the energy-convergence tests);
* the field lattice (build_lattice, lattice_expected, snapshot, ...): every
  atom_style magi field filled with values that are a pure function of the
  atom ID, so that any lost, swapped or stale value shows up (the atom
  style tests and mpi_fields.py).
"""

from __future__ import annotations

import decimal
import os
import tempfile

import numpy as np

from magisph import env, extract_atom, stability
from magisph.materials import ALUMINIUM_TESTS, COPPER_TESTS, num
from magisph.scene import header, load, write_data  # noqa: F401  (the tests' scene builders)

# pair_coeff of the impact scenes' materials (mm, us, mg units)
CU = COPPER_TESTS.pair_coeff()
AL = ALUMINIUM_TESTS.pair_coeff()

HEADER_1D = header(dimension=2, boundary="p f p")


def state(lmp) -> dict[str, np.ndarray]:
    """Owned atoms' state sorted by ID (serial runs)."""
    n = lmp.extract_global("nlocal")
    out = {
        "id": np.array(lmp.numpy.extract_atom("id")[:n]),
        "type": np.array(lmp.numpy.extract_atom("type")[:n]),
        "mass": np.array(lmp.numpy.extract_atom("rmass")[:n]),
        "x": np.array(lmp.numpy.extract_atom("x")[:n]),
        "v": np.array(lmp.numpy.extract_atom("v")[:n]),
    }
    for name in ("rho", "e", "s", "p", "cs", "epsp", "h"):
        out[name] = np.array(extract_atom(lmp, name))
    order = np.argsort(out["id"])
    return {k: a[order] for k, a in out.items()}


# ------------------------------------------------------------ positions

def line_1d(n: int, dx: float = 1.0):
    """n particles on the x axis of a periodic 1-D box of length n dx."""
    x = np.zeros((n, 3))
    x[:, 0] = (np.arange(n) + 0.5) * dx
    box = ((0.0, n * dx), (-1.0, 1.0), (-0.5, 0.5))
    return x, box


def cubic_lattice(n, dx, origin=(0.0, 0.0, 0.0), dim=3):
    """Simple cubic (or square) lattice, n = (nx, ny, nz), cell centres."""
    idx = np.stack(np.meshgrid(*[np.arange(k) for k in n], indexing="ij"), -1).reshape(-1, 3)
    x = (idx + 0.5) * dx + np.asarray(origin)
    if dim == 2:
        x[:, 2] = 0.0
    return x


# ------------------------------------------------------------ the impact scene

# a quarter of a small copper block hitting a wide aluminium plate at rest
# (rho = rho0, e = 0: P = 0), mm-us-mg units, h = 2 dx; {L}, {L1}: the
# plate's and the box's width, {vz} the block's velocity, {act} fix
# magi/leapfrog's activity keywords
IMPACT = header(boundary="s s s") + """lattice sc 64 origin 0.5 0.5 0.5
region box block 0 {L1} 0 {L1} 0 2.5 units box
create_box 2 box
region plate block 0 {L} 0 {L} 0 0.75 units box
region proj block 0 0.75 0 0.75 0.75 1.5 units box
create_atoms 2 region plate
create_atoms 1 region proj
reset_atoms id sort yes
""" + f"""magi/set type 1 mass $({num(COPPER_TESTS.rho0)}*0.25^3) rho {num(COPPER_TESTS.rho0)} e 0 h 0.5
magi/set type 2 mass $({num(ALUMINIUM_TESTS.rho0)}*0.25^3) rho {num(ALUMINIUM_TESTS.rho0)} e 0 h 0.5
""" + """group proj type 1
velocity proj set 0 0 {vz} units box
pair_style magi
""" + f"""pair_coeff 1 1 {CU}
pair_coeff 2 2 {AL}
""" + """fix walls all magi/mirror xlo 0.0 ylo 0.0
fix step all magi/leapfrog cfl 0.3 {act}
compute g all magi/global
# the scene's cost account as numbers (pairs computed and skipped, updates
# done and skipped, listed atoms, near-list builds: compute magi/account)
compute acc all magi/account
thermo_style custom step time c_g[3] f_step[4] c_acc[1] c_acc[2] c_acc[3] c_acc[4] c_acc[6] c_acc[7]
thermo_modify norm no
thermo 1
compute q all property/atom rho e p cs sxx syy szz sxy sxz syz epsp
"""

# the end of an impact run: n steps, then the final state with 17 digits
FINAL = """
run {n}
write_dump all custom dump.final id x y z vx vy vz c_q[*] modify sort id format float %.17g
"""


def impact(act: str = "activity off", L: float = 6.0, vz: float = -5.55) -> str:
    """The impact scene's input up to its run (IMPACT filled in)."""
    return IMPACT.format(L=L, L1=L + 1, vz=vz, act=act)


def impact_varh(act: str, hmax: float = 0.55) -> str:
    """The impact scene with pair_style magi smoothing density: the block
    compresses the plate, whose h then shrinks (and grows a little at the
    free edges: hmax above the initial 0.5); ghost cutoff and hops grow with
    hmax, the supports do not"""
    script = impact(act).replace("pair_style magi\n", "pair_style magi smoothing density\n")
    script = script.replace(f"pair_coeff 1 1 {CU}", f"pair_coeff 1 1 {CU} hmax {hmax}")
    return script.replace(f"pair_coeff 2 2 {AL}", f"pair_coeff 2 2 {AL} hmax {hmax}")


# ------------------------------------------------------------ the stability suite's scenes

def stability_scene(name, history=False, **changes) -> dict:
    """A scene of magisph.stability run with its spec changed."""
    spec = dict(stability.SCENES[name])
    spec.update(changes)
    return stability.run_scene(name, spec=spec, history=history)


def tension(hfac, **changes) -> dict:
    """The free elastic bar (24 x 4 x 4) stretched to about 8 % and let go,
    to t = 40, with its history."""
    spec = dict(nx=24, ny=4, hfac=hfac, T=40.0, run_through=True)
    spec.update(changes)
    return stability_scene("tension", history=True, **spec)


def assert_tension_cured(r: dict) -> None:
    """The bar's tensile instability cured: finite, momentum to round-off,
    energy within 1e-3, no pairing (nearest neighbour > 0.7 dx), stretched
    by more than 3 and back past its rest length, and its stored elastic
    energy back as motion (KE/KE0 > 0.5 after t = 20)."""
    assert r["finite"] and r["bad_atom"] is None and r["momentum_drift"] < 1e-10, r
    assert r["outcome"] == "completed" and abs(r["energy_drift"]) < 1e-3, r
    assert r["nn_min"] > 0.7, r
    assert r["length_max"] > r["initial"]["length"] + 3.0
    assert r["final"]["length"] < r["initial"]["length"], r["final"]
    back = max(x["ke_over_ke0"] for x in r["history"] if x["time"] > 20.0)
    assert back > 0.5, back


# ------------------------------------------------------------ a small gas lattice

def gas_lattice(h="1.2", e="1.0", rho="1.0") -> str:
    """A 4 x 4 x 4 simple cubic lattice of spacing 1 in a periodic box
    (create_atoms: no data file), every atom with mass 1 and the given rho,
    e and h: the commands before pair_style. For checks of input and setup
    errors."""
    return header(boundary="p p p") + f"""lattice sc 1.0
region box block 0 4 0 4 0 4 units box
create_box 1 box
create_atoms 1 box
magi/set group all mass 1.0 rho {rho} e {e} h {h}
"""


# ------------------------------------------------------------ a ringing elastic ball

def ringing_ball(commands: str, t: float, expand: float, spin: float, drift=(0.0, 0.0, 0.0),
                 fields=()):
    """A 3-D ball of radius 3.6 cut from the unit lattice (208 particles,
    mass 1, rho 1, e 0, h 1.3, free boundaries) with the velocity
    expand x + spin z x x + drift, run to t under the pair, fix and compute
    commands given (they define a compute magi/global g): its six totals
    (compute magi/global) at the start and at t, and the owned atoms'
    fields named, sorted by ID."""

    x = cubic_lattice((8, 8, 8), 1.0)
    x -= x.mean(axis=0)
    x = x[np.linalg.norm(x, axis=1) < 3.6]
    v = expand * x + spin * np.cross([0.0, 0.0, 1.0], x) + np.asarray(drift)
    lmp = env.lammps_instance()
    load(lmp, header(boundary="s s s"), x=x, v=v, mass=1.0, rho=1.0, e=0.0, h=1.3,
         box=((-30, 30), (-30, 30), (-30, 30)))
    lmp.commands_string(commands + "\nrun 0")
    g0 = np.array([lmp.extract_compute("g", 0, 1)[k] for k in range(6)])
    lmp.command(f"magi/run {t}")
    g1 = np.array([lmp.extract_compute("g", 0, 1)[k] for k in range(6)])
    n = lmp.extract_global("nlocal")
    order = np.argsort(np.array(lmp.numpy.extract_atom("id")[:n]))
    out = {name: np.array(extract_atom(lmp, name))[order] for name in fields}
    lmp.close()
    return g0, g1, out


# ------------------------------------------------------------ the field lattice

LATTICE_SETUP = header(boundary="p p p", processors="* 1 1")


def lattice_data_file(n: int) -> str:
    """A simple cubic lattice of n^3 atoms, spacing 1, in an n^3 periodic box;
    IDs in x-fastest order and type 2 in the lower half (z < n/2), so that the
    set does not depend on how many ranks create it."""
    lines = ["magi lattice", "", f"{n ** 3} atoms", "2 atom types", "",
             f"0 {n} xlo xhi", f"0 {n} ylo yhi", f"0 {n} zlo zhi", "", "Atoms # magi", ""]
    tag = 0
    for k in range(n):
        for j in range(n):
            for i in range(n):
                tag += 1
                typ = 2 if k < n / 2 else 1
                lines.append(f"{tag} {typ} 1 1 0 1 0 {i} {j} {k}")
    return "\n".join(lines) + "\n"


LATTICE_SCALARS = ("rho", "e", "h", "p", "cs", "epsp", "divv")
LATTICE_ARRAYS = {"s": 6, "vhalf": 3}


def _correctly_rounded(fn, t: np.ndarray) -> np.ndarray:
    """fn of each value to 60 digits (decimal), rounded once to a double: the
    same bits on every machine, where numpy's cbrt and log are not (its
    SIMD or libm versions differ by an ulp between CPUs; the restart file
    in tests/data holds the correctly rounded values)."""
    with decimal.localcontext() as ctx:
        ctx.prec = 60
        return np.array([float(fn(decimal.Decimal(float(x)))) for x in t], dtype=np.float64)


def _cbrt(d: decimal.Decimal) -> decimal.Decimal:
    return d ** (decimal.Decimal(1) / decimal.Decimal(3))


def lattice_expected(tags: np.ndarray) -> dict[str, np.ndarray]:
    """Field values as a function of atom ID (exactly representable inputs,
    but irrational-looking outputs: every bit matters)."""
    t = tags.astype(np.float64)
    out = {
        "mass": 1.0 + 0.25 * np.sqrt(t),
        "rho": 1.0 + np.sqrt(t) / 7.0,
        "e": _correctly_rounded(_cbrt, t) / 3.0 - 0.5,
        "h": 1.2 + 0.01 * _correctly_rounded(lambda d: d.ln(), t),
        "p": np.sqrt(t + 0.5),
        "cs": 2.0 + 1.0 / t,
        "epsp": 0.001 * np.sqrt(2.0 * t),
        "divv": -np.sqrt(3.0 * t) / 17.0,
        "active": (tags % 3 != 0).astype(np.int32),
    }
    out["s"] = np.stack([np.sqrt(t + k) * (-1.0) ** k / 11.0 for k in range(6)], axis=1)
    out["vhalf"] = np.stack([np.sqrt(t + 10 + k) / 13.0 for k in range(3)], axis=1)
    return out


def lattice_data_path(n: int) -> str:
    """The lattice data file, written atomically under a name that every MPI
    rank computes alike (read_data reads it on rank 0)."""
    path = os.path.join(tempfile.gettempdir(), f"magi-lattice-{n}.data")
    text = lattice_data_file(n)
    if not os.path.exists(path) or open(path).read() != text:
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), suffix=".part")
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        os.replace(tmp, path)
    return path


def build_lattice(lmp, n: int = 6) -> None:
    """Create the lattice and fill every field from lattice_expected()."""
    lmp.commands_string(LATTICE_SETUP)
    lmp.command(f"read_data {lattice_data_path(n)}")
    lmp.command(f"region half block 0 {n} 0 {n} 0 {n / 2 - 0.5}")  # = type 2
    fill_lattice(lmp)


def fill_lattice(lmp) -> None:
    tags = lmp.numpy.extract_atom("id")[: lmp.extract_global("nlocal")]
    want = lattice_expected(tags)
    lmp.numpy.extract_atom("rmass")[: len(tags)] = want["mass"]
    for name in LATTICE_SCALARS + tuple(LATTICE_ARRAYS) + ("active",):
        extract_atom(lmp, name)[:] = want[name]


def snapshot(lmp, ghosts: bool = False) -> dict[str, np.ndarray]:
    """All fields of owned (and optionally ghost) atoms, keyed by name."""
    n = lmp.extract_global("nlocal") + (lmp.extract_global("nghost") if ghosts else 0)
    snap = {
        "id": np.array(lmp.numpy.extract_atom("id", nelem=n)[:n]),
        "type": np.array(lmp.numpy.extract_atom("type", nelem=n)[:n]),
        "mass": np.array(lmp.numpy.extract_atom("rmass", nelem=n)[:n]),
        "x": np.array(lmp.numpy.extract_atom("x", nelem=n)[:n]),
        "v": np.array(lmp.numpy.extract_atom("v", nelem=n)[:n]),
    }
    for name in ("rho", "drho", "e", "de", "h", "s", "vhalf", "vgrad", "p", "cs", "epsp", "divv", "active"):
        snap[name] = np.array(extract_atom(lmp, name, ghosts=ghosts))
    return snap


def sort_by_id(snap: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    order = np.argsort(snap["id"], kind="stable")
    return {k: v[order] for k, v in snap.items()}
