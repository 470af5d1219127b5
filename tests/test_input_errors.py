"""Input that used to be taken silently and go wrong later ends in an error
that names it: a keyword given twice (the last value was kept without a
word), a pair_coeff without its eos (the form is shown), numbers and
constants derived from them that overflow (checked where they are read),
a CFL step that is 0 because |v|^2 overflows (the time froze), and the
hyphenated names of before the rename to LAMMPS's slashes (the message
gives the new name)."""

from __future__ import annotations

import re

import pytest

import scenes
from conftest import lammps_error

# a 4 x 4 x 4 gas lattice of spacing 1; the rows add the commands to check
LATTICE = scenes.gas_lattice()
PAIR = "pair_style magi\npair_coeff 1 1 eos ideal/gas 1.4\n"
FIX = PAIR + "fix step all magi/leapfrog "
JC = "strength johnson/cook shear 1 a 1 b 1 n 0.3 c 0.1 m 1 tmelt 2 troom 1 cv 1 epsdot0 1"

# every keyword of every parser, given twice
REPEATED = [
    ("pair_style magi density summation density continuity", r"pair_style magi: density given twice"),
    ("pair_style magi viscosity off viscosity 0.5 1 0.1", r"pair_style magi: viscosity given twice"),
    ("pair_style magi wallheat 0.5 1 wallheat off", r"pair_style magi: wallheat given twice"),
    ("pair_style magi artificial/stress 0.3 4 artificial/stress off",
     r"pair_style magi: artificial/stress given twice"),
    ("pair_style magi dimension auto dimension 1", r"pair_style magi: dimension given twice"),
    ("pair_style magi kernel cubic kernel cubic", r"pair_style magi: kernel given twice"),
    ("pair_style magi\npair_coeff 1 1 eos ideal/gas 1.4 eos ideal/gas 1.6", r"pair_coeff magi: eos given twice"),
    ("pair_style magi\npair_coeff 1 1 h 1 eos ideal/gas 1.4 h 2", r"pair_coeff magi: h given twice"),
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1 c0 1 strength elastic shear 1 strength none",
     r"pair_coeff magi: strength given twice"),
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1 rho0 2 c0 1", r"pair_coeff magi: eos linear rho0 given twice"),
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1 c0 1 c0 2", r"pair_coeff magi: eos linear c0 given twice"),
    ("pair_style magi\npair_coeff 1 1 eos mie/gruneisen rho0 1 c0 1 s 1 s 2 gamma 1",
     r"pair_coeff magi: eos mie/gruneisen s given twice"),
    ("pair_style magi\npair_coeff 1 1 eos mie/gruneisen rho0 1 c0 1 s 1 gamma 1 gamma 2",
     r"pair_coeff magi: eos mie/gruneisen gamma given twice"),
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1 c0 1 strength elastic shear 1 shear 2",
     r"pair_coeff magi: strength elastic shear given twice"),
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1 c0 1 strength elastic/plastic shear 1 yield 1 yield 2",
     r"pair_coeff magi: strength elastic/plastic yield given twice"),
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1 c0 1 " + JC + " a 2",
     r"pair_coeff magi: strength johnson/cook a given twice"),
    (FIX + "cfl 0.3 cfl 0.2", r"fix magi/leapfrog: cfl given twice"),
    (FIX + "signal viscous signal report", r"fix magi/leapfrog: signal given twice"),
    (FIX + "scheme report scheme centred", r"fix magi/leapfrog: scheme given twice"),
    (FIX + "tstop 1 tstop 2", r"fix magi/leapfrog: tstop given twice"),
    (FIX + "dtmin 1e-6 dtmin 1e-5", r"fix magi/leapfrog: dtmin given twice"),
    (FIX + "dtmax 1 dtmax 2", r"fix magi/leapfrog: dtmax given twice"),
    (FIX + "account no account yes", r"fix magi/leapfrog: account given twice"),
    (FIX + "activity off activity on", r"fix magi/leapfrog: activity given twice"),
    (FIX + "activity on vref 0 0 0 vref 1 0 0", r"fix magi/leapfrog: activity vref given twice"),
    (FIX + "activity on threshold 0 threshold 1e-3", r"fix magi/leapfrog: activity threshold given twice"),
    (FIX + "activity on neighbors near threshold 0 neighbors all",
     r"fix magi/leapfrog: activity neighbors given twice"),
    ("magi/set group all e 1 rho 1 e 2", r"magi/set: e given twice"),
]

# pair_coeff without an eos: what is missing, and the form
MISSING = [
    ("pair_style magi\npair_coeff 1 1 h 1.2",
     r"pair_coeff magi: no eos given: pair_coeff I I \[h H\] eos STYLE ARGS \[strength STYLE ARGS\]"),
    ("pair_style magi\npair_coeff * * strength elastic shear 1",
     r"pair_coeff magi: no eos given: pair_coeff I I \[h H\] eos STYLE ARGS \[strength STYLE ARGS\]"),
    ("pair_style magi\npair_coeff 1 1",
     r"pair_coeff magi: no eos given: pair_coeff I I \[h H\] eos STYLE ARGS \[strength STYLE ARGS\]"),
    ("pair_style magi\npair_coeff * *",
     r"pair_coeff magi: no eos given: pair_coeff I I \[h H\] eos STYLE ARGS \[strength STYLE ARGS\]"),
    ("pair_style magi\npair_coeff 1 1 h", r"pair_coeff magi: missing value for h"),
]

# constants derived from the inputs that overflow, refused at pair_coeff
# naming the values (utils::numeric itself refuses 1e400)
OVERFLOW = [
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1e300 c0 1e300",
     r"pair_coeff magi: eos linear c0\^2 = 1e\+300\^2 overflows"),
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1e300 c0 1e10",
     r"pair_coeff magi: eos linear rho0 c0\^2 = 1e\+300 \* 1e\+10\^2 overflows"),
    ("pair_style magi\npair_coeff 1 1 eos mie/gruneisen rho0 1e10 c0 1e150 s 1.5 gamma 2",
     r"pair_coeff magi: eos mie/gruneisen rho0 c0\^2 = 1e\+10 \* 1e\+150\^2 overflows"),
    ("pair_style magi\npair_coeff 1 1 eos mie/gruneisen rho0 1 c0 1e150 s 1e10 gamma 2",
     r"pair_coeff magi: eos mie/gruneisen s = 1e\+10: rho0 c0\^2 \(s - 1\)\^2 overflows"),
    ("pair_style magi\npair_coeff 1 1 eos mie/gruneisen rho0 1e200 c0 1e-100 s 1.5 gamma 1e200",
     r"pair_coeff magi: eos mie/gruneisen gamma rho0 = 1e\+200 \* 1e\+200 overflows"),
    ("pair_style magi\npair_coeff 1 1 eos ideal/gas 1e200",
     r"pair_coeff magi: eos ideal/gas gamma \(gamma - 1\) with gamma 1e\+200 overflows"),
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1 c0 1 strength elastic shear 1.7e308",
     r"pair_coeff magi: strength elastic 4 shear/3 with shear 1.7e\+308 overflows"),
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1 c0 1 " + JC.replace("shear 1", "shear 1.7e308"),
     r"pair_coeff magi: strength johnson/cook 4 shear/3 with shear 1.7e\+308 overflows"),
    ("pair_style magi\npair_coeff 1 1 h 1e300 eos ideal/gas 1.4",
     r"pair_coeff magi: h = 1e300: its kernel support \(2h\)\^2 overflows"),
    # refused at setup (setup_checks.cpp), here so that this table lists
    # every overflow at input
    (FIX + "\nmagi/set group all e 1e300\nrun 0", r"atom 1 \(type 1\) has sound speed"),
    (FIX + "\nmagi/set group all h 1e300\nrun 0", r"atom 1 has h = 1e\+300: its kernel support \(2h\)\^2 overflows"),
]

# the hyphenated names before LAMMPS's slashes (issue 14, item 8): refused
# with the new name (restart files of the old names still read:
# tests/test_names.py)
RENAMED = [
    ("pair_style magi\npair_coeff 1 1 eos ideal-gas 1.4", r"pair_coeff magi: eos ideal-gas was renamed ideal/gas"),
    ("pair_style magi\npair_coeff 1 1 eos mie-gruneisen rho0 1 c0 1 s 1.5 gamma 2",
     r"pair_coeff magi: eos mie-gruneisen was renamed mie/gruneisen"),
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1 c0 1 strength elastic-plastic shear 1 yield 1",
     r"pair_coeff magi: strength elastic-plastic was renamed elastic/plastic"),
    ("pair_style magi\npair_coeff 1 1 eos linear rho0 1 c0 1 " + JC.replace("johnson/cook", "johnson-cook"),
     r"pair_coeff magi: strength johnson-cook was renamed johnson/cook"),
    ("pair_style magi artificial-stress 0.3 4", r"pair_style magi: artificial-stress was renamed artificial/stress"),
]

# the smoothing length (pair_style magi smoothing, pair_coeff hmin/hmax)
VAR = "pair_style magi smoothing density\npair_coeff 1 1 eos ideal/gas 1.4"
SMOOTHING = [
    ("pair_style magi smoothing", r"Illegal pair_style magi smoothing command: missing argument"),
    ("pair_style magi smoothing adaptive", r"pair_style magi: unknown smoothing adaptive; use fixed or density"),
    ("pair_style magi smoothing density eta 0", r"pair_style magi smoothing eta = 0 must be > 0 \(or initial\)"),
    ("pair_style magi smoothing density eta -1.2", r"pair_style magi smoothing eta = -1.2 must be > 0"),
    ("pair_style magi smoothing density eta", r"pair_style magi smoothing eta needs a value"),
    ("pair_style magi smoothing density bound wrap", r"pair_style magi smoothing bound wrap unknown; use error or clamp"),
    ("pair_style magi smoothing density eta 1.2 eta 1.3", r"pair_style magi: smoothing eta given twice"),
    ("pair_style magi smoothing fixed smoothing density", r"pair_style magi: smoothing given twice"),
    ("pair_style magi eta 1.2", r"pair_style magi: eta is an option of smoothing density"),
    ("pair_style magi bound clamp", r"pair_style magi: bound is an option of smoothing density"),
    ("pair_style magi smoothing fixed eta 1.2", r"pair_style magi: eta is an option of smoothing density"),
    ("pair_style magi\npair_coeff 1 1 hmax 0 eos ideal/gas 1.4", r"pair_coeff magi: hmax = 0 must be > 0"),
    ("pair_style magi\npair_coeff 1 1 hmin 2 hmax 1 eos ideal/gas 1.4", r"pair_coeff magi: hmin 2 must be below hmax 1"),
    ("pair_style magi\npair_coeff 1 1 hmax 1 hmax 2 eos ideal/gas 1.4", r"pair_coeff magi: hmax given twice"),
    ("pair_style magi\npair_coeff 1 1 hmax 1e300 eos ideal/gas 1.4",
     r"pair_coeff magi: hmax = 1e\+300: its kernel support \(2 hmax\)\^2 overflows"),
    ("pair_style magi\npair_coeff 1 1 hmax 2 eos ideal/gas 1.4\nfix step all magi/leapfrog\nrun 0",
     r"pair_coeff magi 1 1 hmin/hmax need pair_style magi smoothing density"),
    (VAR + "\nrun 0", r"pair_style magi smoothing density needs fix magi/leapfrog"),
    ("pair_style magi smoothing density\npair_coeff 1 1 hmax 1.0 eos ideal/gas 1.4\nfix step all magi/leapfrog\n"
     "run 0", r"atom 1 \(type 1\) has h 1.2 above the type's hmax 1; give pair_coeff 1 1 hmax"),
    # the artificial stress's spacing h/eta must lie inside the support 2h
    ("pair_style magi smoothing density eta 0.4 artificial/stress 0.3 4\npair_coeff 1 1 eos ideal/gas 1.4\n"
     "fix step all magi/leapfrog\nrun 0", r"artificial/stress: atom 1 \(type 1\) has eta 0.4 <= 1/2"),
    # the default hmax is the largest h of the type's atoms
    ("pair_style magi smoothing density\npair_coeff 1 1 hmin 1.5 eos ideal/gas 1.4\nfix step all magi/leapfrog\n"
     "run 0", r"pair_coeff magi 1 1 hmin 1.5 must be below the type's hmax 1.2"),
    ("pair_style magi smoothing density\npair_coeff 1 1 hmin 1.5 hmax 2 eos ideal/gas 1.4\n"
     "fix step all magi/leapfrog\nrun 0",
     r"pair_style magi smoothing density: atom 1 \(type 1\) has h 1.2 below pair_coeff hmin 1.5"),
]

TABLE = [("repeated", *r) for r in REPEATED] + [("missing", *r) for r in MISSING] + \
    [("overflow", *r) for r in OVERFLOW] + [("renamed", *r) for r in RENAMED] + \
    [("smoothing", *r) for r in SMOOTHING]


@pytest.mark.parametrize("kind,commands,message", TABLE, ids=[f"{t[0]}: " + " / ".join(t[1].splitlines()) for t in TABLE])
def test_bad_input_is_refused_naming_it(kind, commands, message):
    err = lammps_error(LATTICE + commands)
    assert re.search(message, err), err


def test_time_step_zero_from_overflowing_speed_is_an_error():
    """A force of 1e200 from step 1 on (0 at setup, so the first drift is
    the CFL step's) gives |v| = dt/2 * 1e200 at the end of step 1: |v|^2
    overflows, h/(c + |v|) is exactly 0, and the run would do its other
    steps with the time frozen. The step of step 1 is the setup's (from c
    alone): |v| = 0.3 h/(2 c) * 1e200 with c = sqrt(1.4 * 0.4 * 1)."""
    err = lammps_error(LATTICE + FIX + "\nvariable f equal step*1e200\nfix push all addforce v_f 0 0\nrun 5")
    m = re.search(r"fix magi/leapfrog: time step 0 from atom \d+ \(\|v\| (\S+), h 1.2, c ([\d.]+)\): "
                  r"\|v\|\^2 = inf", err)
    assert m, err
    c = (1.4 * 0.4) ** 0.5
    # the message's 4 digits
    assert m.group(2) == f"{c:.4g}"
    assert m.group(1) == f"{0.3 * 1.2 / c / 2 * 1e200:.4g}"
