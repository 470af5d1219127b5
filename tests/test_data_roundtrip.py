"""Data files of atom_style magi after a real run: write_data, then read_data
into a fresh instance, gives every field back bit for bit, and every line
fits read_data's line buffer.

read_data reads at most 254 characters of a line (MAXLINE = 256 in
read_data.cpp, a fixed constant; longer lines are cut). An exact double
takes up to 24 characters (-1.2345678901234567e-300), so the 17 numbers of
an atom cannot share one line: the Atoms line holds
``atom-ID type mass rho e h epsp x y z [ix iy iz]`` and the Velocities line
``atom-ID vx vy vz sxx syy szz sxy sxz syz`` (docs/atom_style_magi.md). With
the deviatoric stress on the Atoms line (the layout before), a data file
written after a run had lines of 270-310 characters and read_data stopped
with "Incorrect format in Atoms section".
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from magisph import env, extract_atom
from magisph.materials import COPPER_TESTS, num

import scenes
from conftest import bits, lammps_error, run_lmp

MAXLINE = 254          # the longest line read_data reads whole
CARRIED = ["id", "type", "mass", "x", "v", "rho", "e", "h", "s", "epsp", "image"]
DOUBLES = ["mass", "x", "v", "rho", "e", "h", "s", "epsp"]

DX, N = 0.25, 6        # a periodic copper cube of N^3 atoms, spacing DX (mm, us, mg)


def solid_scene(lmp, seed: int = 7) -> None:
    """Copper in a periodic box with random velocities (km/s), positions,
    masses and smoothing lengths: after a few steps every field holds
    values that need 17 digits, S and epsp included (it yields), and atoms
    that crossed the box have image flags."""
    rng = np.random.default_rng(seed)
    x = scenes.cubic_lattice((N, N, N), DX) + rng.uniform(-0.02, 0.02, (N ** 3, 3))
    rho0 = COPPER_TESTS.rho0
    scenes.load(lmp, scenes.header(boundary="p p p"), x=x,
                mass=rho0 * DX ** 3 * rng.uniform(0.99, 1.01, N ** 3), rho=rho0,
                h=2 * DX * rng.uniform(0.99, 1.01, N ** 3), v=rng.normal(0.0, 0.8, (N ** 3, 3)),
                box=((0.0, N * DX),) * 3)
    lmp.commands_string(f"""
        pair_style magi
        pair_coeff 1 1 {scenes.CU}
        fix step all magi/leapfrog cfl 0.3
        thermo 0
        run 20
    """)


def carried(lmp) -> dict[str, np.ndarray]:
    """What a data file carries, of the owned atoms, sorted by ID."""
    n = lmp.extract_global("nlocal")
    out = {k: np.array(lmp.numpy.extract_atom(name)[:n])
           for k, name in (("id", "id"), ("type", "type"), ("mass", "rmass"), ("x", "x"), ("v", "v"),
                           ("image", "image"))}
    for name in ("rho", "e", "h", "s", "epsp"):
        out[name] = np.array(extract_atom(lmp, name))
    order = np.argsort(out["id"])
    return {k: a[order] for k, a in out.items()}


def assert_bit_for_bit(a: dict, b: dict) -> None:
    for name in CARRIED:
        assert a[name].shape == b[name].shape, name
        if a[name].dtype.kind == "f":
            assert np.array_equal(bits(a[name]), bits(b[name])), f"{name} differs"
        else:
            assert np.array_equal(a[name], b[name]), f"{name} differs"


def digits(value: float) -> int:
    """Significant digits of the shortest exact representation."""
    return len(repr(float(value)).lstrip("-").split("e")[0].replace(".", "").strip("0"))


def section(text: str, name: str) -> list[str]:
    """The lines of a data-file section (header up to the next blank line)."""
    lines = text.splitlines()
    start = next(k for k, line in enumerate(lines) if line.split("#")[0].strip() == name) + 2
    end = next((k for k in range(start, len(lines)) if not lines[k].strip()), len(lines))
    return lines[start:end]


def read_fresh(path, atom_modify: str = "map array") -> tuple:
    """read_data into a new instance; returns it with what it holds."""
    inst = env.lammps_instance()
    inst.commands_string(f"atom_style magi\natom_modify {atom_modify}\n")
    inst.command(f"read_data {path}")
    return inst, carried(inst)


# ---------------------------------------------------------------- after a run

def test_data_file_after_a_run_round_trips_bit_for_bit(lmp, tmp_path):
    solid_scene(lmp)
    path = tmp_path / "after.data"
    lmp.command(f"write_data {path}")
    # as written: write_data first puts atoms that left the periodic box back in
    before = carried(lmp)
    # the state is one a run reached: every double field has values at full
    # precision (16 or 17 digits: 16 suffice for all doubles in [8, 10)),
    # the solid yielded, atoms crossed the periodic box
    for name in DOUBLES:
        assert max(digits(v) for v in before[name].ravel()) >= 16, name
    assert max(digits(v) for name in DOUBLES for v in before[name].ravel()) == 17
    assert np.count_nonzero(before["epsp"]) > N ** 3 / 2 and np.abs(before["s"]).min() > 0.0
    assert np.any(before["image"] != before["image"][0])
    text = path.read_text()
    atoms, vels = section(text, "Atoms"), section(text, "Velocities")
    assert len(atoms) == len(vels) == N ** 3
    assert len(atoms[0].split()) == 13 and len(vels[0].split()) == 10
    assert max(len(line) for line in text.splitlines()) <= MAXLINE
    fresh, after = read_fresh(path)
    assert_bit_for_bit(before, after)
    # and the file it writes is the same file
    again = tmp_path / "again.data"
    fresh.command(f"write_data {again}")
    fresh.close()
    assert again.read_text().split("\n", 1)[1] == text.split("\n", 1)[1]


def test_data_file_written_on_two_ranks_reads_back_bit_for_bit(tmp_path):
    """The Velocities rows with S travel from rank 1 to the writer too."""
    x = scenes.cubic_lattice((N, N, N), DX) + np.random.default_rng(3).uniform(-0.02, 0.02, (N ** 3, 3))
    scenes.write_data(tmp_path / "start.data", x=x, mass=COPPER_TESTS.rho0 * DX ** 3, rho=COPPER_TESTS.rho0,
                      h=2 * DX, v=np.random.default_rng(4).normal(0.0, 0.8, (N ** 3, 3)),
                      box=((0.0, N * DX),) * 3)
    script = scenes.header(boundary="p p p") + f"""
read_data start.data
pair_style magi
pair_coeff 1 1 {scenes.CU}
fix step all magi/leapfrog cfl 0.3
compute q all property/atom rho e h sxx syy szz sxy sxz syz epsp
run 20
write_data two.data
write_dump all custom ref.dump id type mass x y z vx vy vz c_q[*] modify sort id format float %.17g
"""
    out = run_lmp(script, tmp_path, np_=2).stdout
    assert "1 by 1 by 2" in out or "1 by 2 by 1" in out or "2 by 1 by 1" in out
    ref = np.loadtxt(tmp_path / "ref.dump", skiprows=9)
    fresh, after = read_fresh(tmp_path / "two.data")
    fresh.close()
    got = np.column_stack([after["id"], after["type"], after["mass"], after["x"], after["v"], after["rho"],
                           after["e"], after["h"], after["s"], after["epsp"]])
    assert np.array_equal(bits(got), bits(ref))
    assert np.abs(after["s"]).min() > 0.0


def test_type_labels_round_trip_bit_for_bit(lmp, tmp_path):
    """write_data ... types labels: the labels in the type column, every
    double still exact."""
    solid_scene(lmp)
    lmp.command("labelmap atom 1 Cu")
    path = tmp_path / "labels.data"
    lmp.command(f"write_data {path} types labels")
    before = carried(lmp)
    atoms = section(path.read_text(), "Atoms")
    assert all(line.split()[1] == "Cu" for line in atoms)
    assert max(len(line) for line in path.read_text().splitlines()) <= MAXLINE
    fresh, after = read_fresh(path)
    fresh.close()
    assert_bit_for_bit(before, after)


# ---------------------------------------------------------------- the longest lines

def longest(value: float) -> float:
    """The double nearest value whose shortest exact text has 17 digits."""
    while digits(value) < 17:
        value = float(np.nextafter(value, np.inf))
    return value


def test_longest_lines_fit_read_data(tmp_path):
    """A 10-digit ID, image flags -512, and every double at 24 characters
    (negative, 17 digits, three-digit exponent) or 23 where it must be
    positive: the longest lines either section can have stay within the
    254 characters read_data reads."""
    neg = [-longest(1.2345678901234567e-300 * (1 + k / 7)) for k in range(9)]
    pos = [longest(1.2345678901234567e-300 * (1 + k / 5)) for k in range(4)]
    assert all(len(repr(v)) == 24 for v in neg) and all(len(repr(v)) == 23 for v in pos)
    tag = 2147483646   # the largest ID LAMMPS takes (below MAXTAGINT)
    mass, rho, h, epsp = pos
    e, xx, xy, xz, vx, vy, vz = neg[:7]
    s = [neg[7], neg[8], neg[0], neg[1], neg[2], neg[3]]
    lines = ["worst case", "", "1 atoms", "1 atom types", "", "-1 1 xlo xhi", "-1 1 ylo yhi",
             "-1 1 zlo zhi", "", "Atoms # magi", "",
             " ".join([str(tag), "1", *map(repr, [mass, rho, e, h, epsp, xx, xy, xz]), "-512", "-512", "-512"]),
             "", "Velocities", "", " ".join([str(tag), *map(repr, [vx, vy, vz, *s])])]
    src = tmp_path / "worst.data"
    src.write_text("\n".join(lines) + "\n")
    inst, first = read_fresh(src, atom_modify="map hash")
    out = tmp_path / "worst-out.data"
    inst.command(f"write_data {out}")
    inst.close()
    atoms, vels = section(out.read_text(), "Atoms"), section(out.read_text(), "Velocities")
    assert atoms == [lines[11]] and vels == [lines[15]]     # written as read, to the character
    assert len(atoms[0]) == 10 + 1 + 1 + 4 * 24 + 4 * 23 + 8 + 3 * 5
    assert len(vels[0]) == 10 + 9 * 25
    assert max(len(atoms[0]), len(vels[0])) <= MAXLINE
    again, second = read_fresh(out, atom_modify="map hash")
    again.close()
    assert_bit_for_bit(first, second)
    assert first["id"][0] == tag and first["e"][0] == e and first["s"][0][5] == s[5]


# ---------------------------------------------------------------- files without S, bad files

def test_no_velocities_section_gives_zero_v_and_s(tmp_path):
    """S comes with the Velocities section; without one it is 0, as v."""
    path = tmp_path / "plain.data"
    scenes.write_data(path, x=scenes.cubic_lattice((2, 2, 2), 1.0), mass=1.0, rho=1.0, e=0.5, h=1.2,
                      epsp=0.25, box=((0, 2),) * 3)
    assert "Velocities" not in path.read_text()
    inst = env.lammps_instance()
    # leftover memory shows up if read_data leaves S unset: fill a first set
    inst.commands_string("atom_style magi\natom_modify map array\n")
    inst.command(f"read_data {path}")
    extract_atom(inst, "s")[:] = 7.5
    inst.command("delete_atoms group all")
    inst.command(f"read_data {path} add append")
    got = carried(inst)
    inst.close()
    assert np.all(got["s"] == 0.0) and np.all(got["v"] == 0.0)
    assert np.all(got["epsp"] == 0.25) and np.all(got["e"] == 0.5)


def good_file(tmp_path) -> list[str]:
    path = tmp_path / "good.data"
    scenes.write_data(path, x=scenes.cubic_lattice((2, 2, 2), 1.0), mass=1.0, rho=1.0, e=0.5, h=1.2,
                      v=0.1, s=[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], box=((0, 2),) * 3)
    return path.read_text().splitlines()


def edit(lines: list[str], name: str, words) -> list[str]:
    """The first line of section name replaced by words(its words)."""
    lines = list(lines)
    k = next(k for k, line in enumerate(lines) if line.split("#")[0].strip() == name) + 2
    lines[k] = " ".join(words(lines[k].split()))
    return lines


def old_layout(words):
    """The layout before: id type mass rho e h sxx syy szz sxy sxz syz epsp x y z."""
    return words[:6] + ["0.0"] * 6 + words[6:]


BAD_DATA = [
    ("Atoms", lambda w: w[:6] + ["-0.5"] + w[7:], r"data file Atoms line of atom 1: epsp = -0.5 must be >= 0"),
    ("Atoms", lambda w: w[:5] + ["0"] + w[6:], r"data file Atoms line of atom 1: h = 0 must be > 0"),
    # LAMMPS refuses numbers that overflow (S now on the Velocities line)
    ("Velocities", lambda w: w[:4] + ["1e999"] + w[5:], r"Floating point number 1e999 .* out of range"),
    # the layout before: S on the Atoms line, or Velocities lines without S
    ("Atoms", old_layout, r"Incorrect format in Atoms section of data file: 1 1 1\.0 1\.0 0\.5 1\.2 0\.0 0\.0"),
    ("Velocities", lambda w: w[:4], r"Incorrect format in Velocities section of data file: 1 0\.1 0\.1 0\.1"),
]


@pytest.mark.parametrize("section_name,words,message", BAD_DATA, ids=[m[:60] for _, _, m in BAD_DATA])
def test_bad_data_file_gives_clear_error(tmp_path, section_name, words, message):
    bad = tmp_path / "bad.data"
    bad.write_text("\n".join(edit(good_file(tmp_path), section_name, words)) + "\n")
    err = lammps_error(["atom_style magi", "atom_modify map array", f"read_data {bad}"])
    assert re.search(message, err), err


def test_old_layout_file_is_refused_not_misread(tmp_path):
    """Every line of a data file in the layout before (S on the Atoms
    line) is refused, also with image flags: none is read as the new layout."""
    lines = good_file(tmp_path)
    k = lines.index("Atoms # magi") + 2
    for flags in ([], ["0", "0", "0"]):
        old = list(lines)
        for j in range(k, k + 8):
            old[j] = " ".join(old_layout(old[j].split()) + flags)
        bad = tmp_path / "old.data"
        bad.write_text("\n".join(old) + "\n")
        err = lammps_error(["atom_style magi", "atom_modify map array", f"read_data {bad}"])
        assert "Incorrect format in Atoms section of data file" in err, err


def test_documented_layout_is_the_one_read(tmp_path):
    """The worked example of docs/atom_style_magi.md reads as documented."""
    doc = (env.REPO_ROOT / "docs" / "atom_style_magi.md").read_text()
    example = next(block for block in doc.split("```")[1::2] if "Atoms # magi" in block)
    path = tmp_path / "doc.data"
    path.write_text(example.strip("\n") + "\n")
    inst, got = read_fresh(path)
    inst.close()
    assert list(got["id"]) == [1, 2] and list(got["type"]) == [1, 2]
    assert list(got["mass"]) == [0.13953125, 0.0421875] and list(got["rho"]) == [8.93, 2.7]
    assert list(got["e"]) == [0.0, 0.01] and list(got["h"]) == [0.5, 0.5]
    assert list(got["epsp"]) == [0.0, 0.002]
    assert got["x"].tolist() == [[0.125, 0.125, 1.125], [0.125, 0.125, 0.375]]
    assert got["v"].tolist() == [[0.0, 0.0, -5.55], [0.0, 0.0, 0.0]]
    assert got["s"].tolist() == [[0.0] * 6, [0.1, -0.05, -0.05, 0.02, 0.0, 0.0]]


MASS_ERRORS = [
    (["atom_style magi", "region b block 0 1 0 1 0 1", "create_box 1 b", "mass 1 1.0"],
     "Cannot set per-type atom mass for atom style magi"),
    (["atom_style magi", "read_data {masses}"], "Cannot set mass for atom style magi"),
]


@pytest.mark.parametrize("commands,message", MASS_ERRORS, ids=["mass command", "Masses section"])
def test_per_type_mass_error_is_the_documented_one(tmp_path, commands, message):
    """Per-type masses are refused by LAMMPS itself (the style has a mass
    per atom); the atom style page quotes each message with the way to
    set masses: magi/set ... mass."""
    masses = tmp_path / "masses.data"
    masses.write_text("with masses\n\n0 atoms\n1 atom types\n\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\n"
                      "Masses\n\n1 1.0\n")
    err = lammps_error([c.format(masses=masses) for c in commands])
    assert message in err, err
    doc = (env.REPO_ROOT / "docs" / "atom_style_magi.md").read_text()
    paragraphs = [" ".join(p.split()) for p in doc.split("\n\n")]
    hint = next((p.split(message)[1] for p in paragraphs if message in p), "")
    assert "magi/set" in hint and "mass" in hint, hint
