"""Per-atom outputs of compute magi/atom and the stock per-atom names of
atom_style magi (issue 14, items 2 and 3).

* temp = troom + e / cv of the atom's type (pair_coeff ... thermal cv C
  troom T0, or johnson-cook's own cv and troom), against e / cv computed
  here from the same atoms, for two types with different constants; the
  Johnson-Cook return at that temperature and at the output plastic strain
  rate lands exactly on the model's flow stress.
* epspdot, the equivalent plastic strain rate of the last step: the
  finite difference of epsp over one step, and in steady perfectly plastic
  uniaxial strain the equivalent deviatoric strain rate sqrt(2/3 D':D').
* the stock names rho, drho, eff_plastic_strain, eff_plastic_strain_rate:
  lmp.numpy.extract_atom() and the stock computes (sph/rho/atom,
  smd/plastic/strain, smd/plastic/strain/rate) see MAGI's fields, also
  after atoms are created (arrays grow) and re-sorted by a run; the names
  that mean something else (esph, cv, ...) are not aliased.
"""

from __future__ import annotations

import numpy as np
import pytest

from magisph import env, extract_atom, io

import scenes
from conftest import lammps_error, run_lmp
from scenes import cubic_lattice as lattice

ALIASES = {"rho": "rho", "drho": "drho", "eff_plastic_strain": "epsp",
           "eff_plastic_strain_rate": "epspdot"}


def by_id(lmp, values):
    n = lmp.extract_global("nlocal")
    tags = np.array(lmp.numpy.extract_atom("id")[:n])
    order = np.argsort(tags)
    return np.asarray(values)[:n][order]


def compute_array(lmp, cid, ncols):
    n = lmp.extract_global("nlocal")
    a = lmp.numpy.extract_compute(cid, 1, 2 if ncols > 1 else 1)
    return np.array(a[:n])


# ---------------------------------------------------------------- uniaxial strain

def squeeze(lmp, strength, rate=-1e-3, e0=0.0, extra="thermal cv 1.0 troom 0.0"):
    """A periodic 6^3 block in homogeneous uniaxial compression at the
    constant engineering rate `rate` (fix deform), as the yield test of
    tests/test_solver_3d.py."""
    n = 6
    x = lattice((n, n, n), 1.0)
    v = np.zeros_like(x)
    v[:, 0] = rate * (x[:, 0] - n / 2)
    scenes.load(lmp, scenes.header(boundary="p p p"), x=x, mass=1.0, rho=1.0, h=2.0, v=v, e=e0,
                box=((0, n), (0, n), (0, n)))
    lmp.commands_string(f"""
        pair_style magi viscosity off
        pair_coeff 1 1 eos linear rho0 1.0 c0 1.0 strength {strength} {extra}
        fix squeeze all deform 1 x erate {rate} remap v
        fix step all magi/leapfrog cfl 0.3
        compute f all magi/atom epsp epspdot e temp vonmises sxx
    """)


def equivalent_rate(L):
    """sqrt(2/3 D':D') of row-major velocity gradients (n, 9)."""
    L = L.reshape(-1, 3, 3)
    D = 0.5 * (L + L.transpose(0, 2, 1))
    Dd = D - np.trace(D, axis1=1, axis2=2)[:, None, None] * np.eye(3) / 3.0
    return np.sqrt(2.0 / 3.0 * (Dd * Dd).sum(axis=(1, 2)))


def test_plastic_strain_rate_is_the_step_increment_and_the_equivalent_strain_rate(tmp_path):
    """Perfect plasticity (elastic-plastic, G = 1, Y = 0.01) beyond yield,
    dumped every step of one run:
    * epspdot is the increment of epsp over the step divided by dt, on
      every atom (measured: 2e-14 relative);
    * at steady flow S stays on the yield surface, so the plastic strain
      rate is the whole equivalent deviatoric strain rate sqrt(2/3 D':D')
      that the step applied: the centred scheme's trial stress takes the
      mean of the velocity gradients of the step's two force evaluations,
      the dumped L of the two frames (measured: 4e-14). (The SPH gradient
      rings by about 10 % about the rate fix deform applies, so the box
      rate is no sharp reference for one step.)"""
    rate = -1e-3
    lmp = env.lammps_instance()
    squeeze(lmp, "elastic/plastic shear 1.0 yield 0.01", rate=rate)
    lmp.command("run 20")               # yield at strain Y/(2G) = 0.005 (t = 5); t = 7.9
    dump = tmp_path / "flow.dump"
    lmp.commands_string(f"""
        compute g all magi/atom epsp epspdot lxx lxy lxz lyx lyy lyz lzx lzy lzz
        dump d all custom 1 {dump} id c_g[*]
        dump_modify d sort id format float %.17g time yes
        run 8
    """)
    lmp.close()
    frames = io.read_dump_frames(dump)
    assert len(frames) == 9
    for a, b in zip(frames[:-1], frames[1:]):
        epsp_a, L_a = a.table[:, 1], a.table[:, 3:]
        epsp_b, epspdot, L_b = b.table[:, 1], b.table[:, 2], b.table[:, 3:]
        assert np.all(epsp_b > epsp_a)      # plastic flow in this step
        assert np.allclose(epspdot, (epsp_b - epsp_a) / (b.time - a.time), rtol=1e-9, atol=0.0)
        assert np.allclose(epspdot, equivalent_rate(0.5 * (L_a + L_b)), rtol=1e-9, atol=0.0)
        # the test can tell the step's mean from one force evaluation's
        assert np.all(np.abs(epspdot / equivalent_rate(L_b) - 1.0) > 1e-6)


def test_elastic_steps_have_zero_plastic_strain_rate(lmp):
    squeeze(lmp, "elastic/plastic shear 1.0 yield 0.01")
    lmp.command("run 5")                # strain 2e-3 < Y/(2G) = 0.005
    f = compute_array(lmp, "f", 6)
    assert np.all(f[:, 0] == 0.0) and np.all(f[:, 1] == 0.0)


# ---------------------------------------------------------------- temperature

JC = "johnson/cook shear 1.0 a 0.01 b 0.02 n 0.5 c 0.05 m 1.2 tmelt 1.0 epsdot0 1e-5"


def jc_yield(epsp, rate, T, troom=0.0):
    a, b, n, c, m, tmelt, epsdot0 = 0.01, 0.02, 0.5, 0.05, 1.2, 1.0, 1e-5
    tstar = np.clip((T - troom) / (tmelt - troom), 0.0, 1.0)
    visc = np.where(rate > epsdot0, 1.0 + c * np.log(np.maximum(rate, epsdot0) / epsdot0), 1.0)
    return (a + b * epsp ** n) * visc * (1.0 - tstar ** m)


@pytest.mark.parametrize("thermal", ["thermal cv 2.0 troom 0.0", "cv 2.0 troom 0.0"],
                         ids=["thermal-keyword", "johnson-cook-own"])
def test_johnson_cook_flows_at_the_output_temperature(thermal):
    """After plastic steps, the von Mises stress is the Johnson-Cook flow
    stress Y(epsp, epspdot, T) of the output epsp, epspdot and temp (the
    return solves sigma_trial - 3 G d = Y(epsp + d, d/dt, e) to 1e-12): the
    thermal softening uses T = troom + e/cv with the cv of pair_coeff,
    whether given by thermal or by johnson-cook itself."""
    lmp = env.lammps_instance()
    strength = f"{JC} {thermal}" if thermal.startswith("cv") else JC
    extra = "" if thermal.startswith("cv") else thermal
    squeeze(lmp, strength, e0=0.6, extra=extra)    # T = 0.3: softening 1 - 0.3^1.2 = 0.765
    lmp.command("run 200")
    f = compute_array(lmp, "f", 6)
    lmp.close()
    epsp, rate, e, T, seq = f[:, 0], f[:, 1], f[:, 2], f[:, 3], f[:, 4]
    assert np.all(rate > 10 * 1e-5)           # plastic, with the rate term on
    assert np.array_equal(T, 0.0 + e / 2.0)
    assert np.allclose(seq, jc_yield(epsp, rate, T), rtol=1e-9)
    # the test can tell: without the softening (or at T = troom) it is off
    assert np.all(np.abs(seq / jc_yield(epsp, rate, 0.0 * T) - 1.0) > 0.2)


def gas_pair(lmp, e=None, types=None):
    """A periodic 4^3 gas lattice of two types (alternate layers), e
    different on every atom."""
    n = 4
    x = lattice((n, n, n), 1.0)
    types = np.where(x[:, 2] < 2, 1, 2) if types is None else types
    e = 1.0 + 0.01 * np.arange(len(x)) if e is None else e
    scenes.load(lmp, scenes.header(boundary="p p p"), x=x, types=types, mass=1.0, rho=1.0, e=e,
                h=1.2, box=((0, n), (0, n), (0, n)))


def test_temperature_is_troom_plus_e_over_cv_per_type(tmp_path):
    """Two gas types with different cv and troom, e different on every atom
    and changed by a run: temp in a dump equals troom + e/cv of the same
    dump's e and type, exactly (the same floating-point operations)."""
    lmp = env.lammps_instance()
    gas_pair(lmp)
    dump = tmp_path / "t.dump"
    lmp.commands_string(f"""
        pair_style magi
        pair_coeff 1 1 eos ideal/gas 1.4 thermal cv 2.5 troom 300.0
        pair_coeff 2 2 thermal troom 10.0 cv 0.7 eos ideal/gas 1.6667
        fix step all magi/leapfrog
        compute f all magi/atom temp e
        dump d all custom 10 {dump} id type c_f[*]
        dump_modify d format float %.17g
        run 10
    """)
    lmp.close()
    frames = dump.read_text().split("ITEM: TIMESTEP")[1:]
    assert len(frames) == 2
    cv, troom = {1: 2.5, 2: 0.7}, {1: 300.0, 2: 10.0}
    last = None
    for frame in frames:
        rows = frame.split("ITEM: ATOMS id type c_f[1] c_f[2]\n")[1].split("\n")
        a = np.array([[float(w) for w in r.split()] for r in rows if r.strip()])
        t = a[:, 1].astype(int)
        want = np.array([troom[k] for k in t]) + a[:, 3] / np.array([cv[k] for k in t])
        assert np.array_equal(a[:, 2], want)
        assert set(t) == {1, 2}
        last = a
    # the run changed e (else the check would not see a stale temp)
    assert not np.array_equal(last[:, 3][np.argsort(last[:, 0])],
                              1.0 + 0.01 * np.arange(len(last)))


def test_temperature_of_a_type_without_cv_is_an_init_error():
    def setup(lmp):
        gas_pair(lmp)
        lmp.commands_string("""
            pair_style magi
            pair_coeff 1 1 eos ideal/gas 1.4 thermal cv 2.5 troom 300.0
            pair_coeff 2 2 eos ideal/gas 1.4
            fix step all magi/leapfrog
        """)
    msg = lammps_error(["compute t all magi/atom temp", "run 0"], setup=setup)
    assert "compute magi/atom temp: atom type 2 has no cv: add thermal cv C troom T0" in msg
    # a group without type 2 atoms needs no cv for it
    lmp = env.lammps_instance()
    setup(lmp)
    lmp.commands_string("""
        group one type 1
        compute t one magi/atom temp
        run 0
    """)
    n = lmp.extract_global("nlocal")
    t = np.array(lmp.numpy.extract_compute("t", 1, 1)[:n])
    types = np.array(lmp.numpy.extract_atom("type")[:n])
    e = np.array(extract_atom(lmp, "e"))    # a copy: the view dies with the instance
    lmp.close()
    assert np.array_equal(t[types == 1], 300.0 + e[types == 1] / 2.5)
    assert np.all(t[types == 2] == 0.0)


JC_NO_T = ("eos linear rho0 1 c0 1 strength johnson/cook shear 1 a 1 b 1 n 1 c 0 m 1 tmelt 2 "
           "epsdot0 1")


@pytest.mark.parametrize("coeff, message", [
    (f"{JC_NO_T} cv 1 troom 0 thermal cv 1 troom 0",
     "pair_coeff magi: cv given twice, in johnson/cook and in thermal; give it once"),
    (f"{JC_NO_T} troom 0 thermal cv 1 troom 0",
     "pair_coeff magi: troom given twice, in johnson/cook and in thermal"),
    (f"{JC_NO_T} cv 1", "pair_coeff magi: strength johnson/cook needs troom (or thermal cv C troom T0)"),
    (JC_NO_T, "pair_coeff magi: strength johnson/cook needs cv (or thermal cv C troom T0)"),
    (f"{JC_NO_T} thermal cv 1 troom 3", "johnson/cook tmelt = 2 must be above troom = 3"),
    ("eos ideal/gas 1.4 thermal cv 0 troom 1", "pair_coeff magi: thermal cv = 0 must be > 0"),
    ("eos ideal/gas 1.4 thermal cv 1", "pair_coeff magi: thermal needs troom: thermal cv C troom T0"),
    ("eos ideal/gas 1.4 thermal troom 1", "pair_coeff magi: thermal needs cv"),
    ("eos ideal/gas 1.4 thermal cv 1 cv 2 troom 1", "pair_coeff magi: thermal cv given twice"),
    ("eos ideal/gas 1.4 thermal cv 1 troom 1 thermal cv 1 troom 1", "pair_coeff magi: thermal given twice"),
    ("eos ideal/gas 1.4 thermal cv 1 tmelt 1", "unknown thermal parameter tmelt; expected cv, troom"),
    ("eos ideal/gas 1.4 thermal cv 1 troom", "pair_coeff magi: missing value for thermal troom"),
])
def test_thermal_keyword_errors(coeff, message):
    msg = lammps_error(["pair_style magi", f"pair_coeff 1 1 {coeff}"],
                       setup=lambda lmp: lmp.commands_string(scenes.gas_lattice()))
    assert message in msg, msg


def test_thermal_constants_survive_restart(tmp_path):
    """The thermal words are pair_coeff words: the pair's restart keeps
    them, and temp after read_restart is the same."""
    lmp = env.lammps_instance()
    gas_pair(lmp)
    lmp.commands_string(f"""
        pair_style magi
        pair_coeff 1 1 eos ideal/gas 1.4 thermal cv 2.5 troom 300.0
        pair_coeff 2 2 eos ideal/gas 1.6667 thermal cv 0.7 troom 10.0
        fix step all magi/leapfrog
        compute t all magi/atom temp
        run 5
        write_restart {tmp_path / 'r.restart'}
    """)
    t0 = by_id(lmp, compute_array(lmp, "t", 1))
    lmp.close()
    lmp = env.lammps_instance()
    lmp.commands_string(f"""
        read_restart {tmp_path / 'r.restart'}
        fix step all magi/leapfrog
        compute t all magi/atom temp
        run 0
    """)
    t1 = by_id(lmp, compute_array(lmp, "t", 1))
    lmp.close()
    assert np.array_equal(t0, t1)


# ---------------------------------------------------------------- stock names

def test_extract_atom_stock_names_are_the_magi_fields(lmp):
    """lmp.numpy.extract_atom of the aliased stock names gives MAGI's
    arrays (the same memory: a write through one is seen by the other),
    also after create_atoms grows the arrays and a run re-sorts the atoms."""
    scenes.build_lattice(lmp, n=3)
    n = lmp.extract_global("nlocal")
    for stock, name in ALIASES.items():
        a = lmp.numpy.extract_atom(stock)
        assert a is not None, stock
        assert np.array_equal(a[:n], extract_atom(lmp, name)), stock
        a[:n] = 0.5 + np.arange(n)
        assert np.array_equal(extract_atom(lmp, name), 0.5 + np.arange(n)), stock



def test_stock_names_follow_grown_and_sorted_arrays(lmp):
    """A 2-D gas fills half its box, runs (re-neighboring and sorting every
    step), then create_atoms fills the other half: 16900 atoms, more than
    the 16384 the arrays first hold, so every array is reallocated. The
    stock names still give MAGI's arrays: the same numbers as compute
    property/atom (which reads the style's own pointers) and magi/set's
    values, atom by atom."""
    n = 130
    lmp.commands_string(scenes.header(dimension=2, boundary="p p p") + f"""
        lattice sq 1.0 origin 0.5 0.5 0.0
        region box block 0 {n} 0 {n} -0.5 0.5 units box
        region low block 0 {n} 0 {n // 2} -0.5 0.5 units box
        region high block 0 {n} {n // 2} {n} -0.5 0.5 units box
        create_box 1 box
        create_atoms 1 region low
        variable r atom 1.0+1e-5*id
        variable ep atom 1e-4*id
        magi/set group all mass 1.0 rho v_r e 1.0 h 0.6 epsp v_ep
        atom_modify sort 1 2.0
        neigh_modify every 1 delay 0 check no
        pair_style magi
        pair_coeff * * eos ideal/gas 1.4
        fix step all magi/leapfrog
        compute pa all property/atom rho drho epsp epspdot
        run 2
    """)
    nmax0 = lmp.extract_global("nmax")
    lmp.commands_string("""
        group old region low
        create_atoms 1 region high
        group new subtract all old
        magi/set group new mass 1.0 rho v_r e 1.0 h 0.6 epsp v_ep
        run 2
    """)
    assert lmp.extract_global("nmax") > nmax0
    nlocal = lmp.extract_global("nlocal")
    assert nlocal == n * n
    tags = np.array(lmp.numpy.extract_atom("id")[:nlocal])
    pa = compute_array(lmp, "pa", 4)
    for k, (stock, name) in enumerate(ALIASES.items()):
        a = np.array(lmp.numpy.extract_atom(stock)[:nlocal])
        assert np.array_equal(a, extract_atom(lmp, name)), stock
        assert np.array_equal(a, pa[:, k]), stock
    # epsp of a gas stays what magi/set gave it, atom by atom after sorting
    assert np.array_equal(lmp.numpy.extract_atom("eff_plastic_strain")[:nlocal], 1e-4 * tags)
    assert not np.array_equal(pa[:, 0], 1.0 + 1e-5 * tags)      # rho evolved in the runs


def test_stock_computes_see_the_magi_fields():
    """compute sph/rho/atom, smd/plastic/strain and smd/plastic/strain/rate
    give compute magi/atom's rho, epsp and epspdot, in plastic flow; set
    sph/rho sets MAGI's rho."""
    lmp = env.lammps_instance()
    squeeze(lmp, "elastic/plastic shear 1.0 yield 0.01")
    lmp.commands_string("""
        compute m all magi/atom rho epsp epspdot
        compute r all sph/rho/atom
        compute ep all smd/plastic/strain
        compute epr all smd/plastic/strain/rate
        compute pa all property/atom rho epsp epspdot
        run 200
    """)
    m = compute_array(lmp, "m", 3)
    pa = compute_array(lmp, "pa", 3)
    stock = np.stack([compute_array(lmp, c, 1) for c in ("r", "ep", "epr")], axis=1)
    assert np.all(m[:, 1] > 0) and np.all(m[:, 2] > 0)
    assert np.array_equal(stock, m)
    assert np.array_equal(pa, m)
    lmp.command("set group all sph/rho 1.25")
    assert np.all(extract_atom(lmp, "rho") == 1.25)
    lmp.close()


@pytest.mark.parametrize("command, message", [
    ("compute t all sph/t/atom", "Compute sph/t/atom requires atom attributes energy and specific heat"),
    ("compute t all sph/e/atom", "Compute sph/e/atom requires atom attribute energy"),
    ("compute t all smd/damage", "compute smd/damage command requires atom_style with damage"),
    ("set group all sph/e 1.0", "Cannot set attribute sph/e for atom style magi"),
    ("set group all sph/cv 1.0", "Cannot set attribute sph/cv for atom style magi"),
])
def test_stock_names_of_other_meaning_are_not_aliased(command, message):
    """esph is energy per particle (MAGI's e is per mass), the SPH cv per
    particle, damage does not exist yet: the stock commands refuse the atom
    style instead of computing with another quantity."""
    msg = lammps_error([command], setup=lambda lmp: lmp.commands_string(scenes.gas_lattice()))
    assert message in msg, msg


def test_unaliased_stock_names_extract_as_none(lmp):
    lmp.commands_string(scenes.gas_lattice())
    for name in ("esph", "desph", "cv", "vest", "damage", "smd_stress"):
        assert lmp.extract_atom(name) is None, name


def test_plastic_strain_rate_travels_with_migrating_atoms(tmp_path):
    """On 2 ranks, atoms moved by half the box change rank (exchange):
    epspdot, and epsp under its stock name, stay with their atom (the
    scheme report books the plastic return before the step's exchange, so
    the rate must travel)."""
    script = scenes.gas_lattice() + f"""
        variable r atom 1e-3*id
        magi/set group all epspdot v_r epsp v_r
        displace_atoms all move 2.0 2.0 2.0 units box
        compute f all magi/atom epspdot epsp
        compute epr all smd/plastic/strain/rate
        pair_style magi
        pair_coeff 1 1 eos ideal/gas 1.4
        fix step all magi/leapfrog
        run 0 post no
        write_dump all custom {tmp_path / 'm.dump'} id proc c_f[1] c_f[2] c_epr modify sort id format float %.17g
    """
    run_lmp(script, tmp_path, np_=2)
    a = io.read_dump(tmp_path / "m.dump").table
    ids = a[:, 0]
    assert len(set(a[:, 1])) == 2       # both ranks hold atoms
    assert np.array_equal(a[:, 2], 1e-3 * ids)
    assert np.array_equal(a[:, 3], 1e-3 * ids)
    assert np.array_equal(a[:, 4], 1e-3 * ids)


def test_atoms_the_activity_flags_skip_have_zero_plastic_strain_rate(tmp_path):
    """The impact scene with activity flags: the plate far from the
    projectile is skipped (not integrated), so it has no plastic return in
    the step and its rate is 0, even where a stale value was set; the
    atoms that the step integrates get their own return's rate."""
    script = scenes.impact("activity on") + f"""
        magi/set group all epspdot 1.0
        compute f all magi/atom epspdot epsp active
        dump d all custom 1 {tmp_path / 'a.dump'} id c_f[*]
        dump_modify d sort id format float %.17g
        run 2
    """
    run_lmp(script, tmp_path)
    frames = io.read_dump_frames(tmp_path / "a.dump")
    assert np.all(frames[0].table[:, 1] == 1.0)       # the setup frame: as set
    last = frames[-1].table
    assert np.all(last[:, 1] != 1.0)                   # every atom's rate is this step's
    assert np.all(last[:, 1][last[:, 3] == 0] == 0.0)  # inactive atoms: none
    assert (last[:, 3] == 0).sum() > len(last) // 2    # most of the plate is at rest
