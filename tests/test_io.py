"""magisph.io against LAMMPS itself: a multi-frame dump written with
dump_modify time yes, units yes and sort id reads back as the instance's own
state (bit for bit at %.17g), with the steps, times and box of each frame;
the log's thermo blocks read back as the runs' rows."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

import scenes
from magisph import env, extract_atom, io


# 64 gas atoms, thermal velocities, the integrator, per-atom fields and totals
GAS = """
            lattice sc 1.0 origin 0.5 0.5 0.5
            region box block 0 4 0 4 0 4 units box
            create_box 1 box
            create_atoms 1 box
            magi/set group all mass 1.0 rho 1.0 e 1.0 h 1.2
            velocity all create 0.1 4928459 dist gaussian
            pair_style magi
            pair_coeff 1 1 eos ideal/gas 1.4
            fix step all magi/leapfrog cfl 0.3 account no
            compute q all property/atom rho e
            compute g all magi/global
"""


def test_dump_and_log_read_back(tmp_path):
    dump, log = tmp_path / "dump.t", tmp_path / "log.t"
    lmp = env.lammps_instance()
    try:
        lmp.command(f"log {log}")
        lmp.commands_string(scenes.header(boundary="p p s") + GAS + """
            thermo_style custom step time dt c_g[3]
            thermo 1
        """)
        lmp.commands_string(f"""
            dump d all custom 2 {dump} id type x y z vx vy vz c_q[1] c_q[2]
            dump_modify d time yes units yes sort id format float %.17g
            run 4
            run 2
        """)
        n = lmp.extract_global("nlocal")
        ids = np.array(lmp.numpy.extract_atom("id")[:n])
        order = np.argsort(ids)
        x = np.array(lmp.numpy.extract_atom("x")[:n])[order]
        v = np.array(lmp.numpy.extract_atom("v")[:n])[order]
        rho = np.array(extract_atom(lmp, "rho"))[order]
        t_end = lmp.get_thermo("time")
        box = lmp.extract_box()
        lmp.command("undump d")
        lmp.command("log none")
    finally:
        lmp.close()

    frames = io.read_dump_frames(dump)
    # run 4 writes steps 0, 2, 4, the second run (not step 4 again) 6
    assert [f.step for f in frames] == [0, 2, 4, 6]
    assert all(f.units == "lj" for f in frames)
    assert frames[0].time == 0.0 and frames[-1].time == pytest.approx(t_end, rel=1e-15)   # 16 digits
    last = io.read_dump(dump)
    assert last.names == ["id", "type", "x", "y", "z", "vx", "vy", "vz", "c_q[1]", "c_q[2]"]
    assert last.table.dtype == np.float64 and last.natoms == 64
    assert np.array_equal(last["id"], np.sort(ids))
    p = io.particles(last, ("c_q[1]",), ("rho",))
    assert np.array_equal(p["x"], x) and np.array_equal(p["v"], v)
    assert np.array_equal(p["id"], np.sort(ids)) and p["step"] == 6 and p["time"] == frames[-1].time
    assert np.array_equal(p["rho"], rho)
    assert last.boundary == ("pp", "pp", "ss")
    assert np.array_equal(last.box[:2], np.array([box[0][:2], box[1][:2]]).T)   # x, y: the periodic box
    assert np.array_equal(io.dump_array(dump, frame=2), frames[2].table)

    blocks = io.read_log(log)
    assert len(blocks) == 2
    assert list(blocks[0]) == ["Step", "Time", "Dt", "c_g[3]"]
    assert np.array_equal(blocks[0]["Step"], np.arange(5)) and np.array_equal(blocks[1]["Step"], [4, 5, 6])
    assert blocks[1]["Time"][-1] == pytest.approx(t_end, rel=1e-5)     # thermo prints 6 digits
    thermo = io.read_thermo(log)
    assert np.array_equal(thermo["Step"], [0, 1, 2, 3, 4, 4, 5, 6])
    # loop time x CPU use x ranks of each run (two microsecond runs: on a
    # loaded machine LAMMPS may print 0.0 % CPU use, so compare, not > 0)
    text = Path(log).read_text()
    loops = [float(v) for v in re.findall(r"Loop time of (\S+) on 1 procs", text)]
    cpu = [float(v) for v in re.findall(r"([\d.]+)% CPU use", text)]
    assert len(loops) == len(cpu) == 2
    assert io.cpu_seconds(log) == pytest.approx(sum(a * b / 100 for a, b in zip(loops, cpu)), rel=1e-12, abs=1e-15)


def test_log_keeps_rows_with_nan_and_ends_blocks(tmp_path):
    """A row holding nan or inf is a row (lammps.formats.LogFile drops it);
    a line of as many words as the header that are not all numbers ends the
    block; other lines inside it are skipped."""
    log = tmp_path / "log.lammps"
    log.write_text("LAMMPS (4 Feb 2025)\n"
                   "   Step   Time   c_g[3]\n"
                   "        0    0    1.5\n"
                   "WARNING: a fix says something (src/x.cpp:1)\n"
                   "        1    0.1   nan\n"
                   "        2    0.2   inf\n"
                   "Loop time of 0.5 on 2 procs for 2 steps with 8 atoms\n\n"
                   "99.0% CPU use with 2 MPI tasks x 1 OpenMP threads\n"
                   "   Step   Time   c_g[3]\n"
                   "        2    0.2   3.0\n"
                   "ERROR: run stopped\n"
                   "        3    0.3   4.0\n")
    blocks = io.read_log(log)
    assert [list(b["Step"]) for b in blocks] == [[0, 1, 2], [2]]
    assert np.isnan(blocks[0]["c_g[3]"][1]) and np.isinf(blocks[0]["c_g[3]"][2])
    from lammps.formats import LogFile

    assert LogFile(str(log)).runs[0]["Step"] == [0.0]       # why magisph.io has its own parser
    assert list(io.read_thermo(log)["Time"]) == [0.0, 0.1, 0.2, 0.2]
    assert io.cpu_seconds(log) == pytest.approx(0.5 * 2 * 0.99)


def test_named_columns_time_and_totals_read_back(tmp_path):
    """The examples' output form (issue 14, item 5): dump columns renamed by
    dump_modify colname, the simulated time in every frame (time yes),
    thermo columns renamed by thermo_modify colname with global totals
    (norm no; in lj units norm yes would print them divided by the 64
    atoms). The names read back as written, the values as float64, the
    time as the run's, and the thermo total energy is the instance's
    sum of m (v^2/2 + e)."""
    dump, log = tmp_path / "dump.t", tmp_path / "log.t"
    lmp = env.lammps_instance()
    try:
        lmp.command(f"log {log}")
        lmp.commands_string(scenes.header(boundary="p p p") + GAS + """
            thermo_style custom step time dt c_g[1] c_g[3]
            thermo_modify norm no colname c_g[1] ke colname c_g[3] etot
            thermo 1
        """)
        lmp.commands_string(f"""
            dump d all custom 3 {dump} id type x y z vx vy vz c_q[1] c_q[2]
            dump_modify d time yes sort id format float %.17g colname c_q[1] rho colname c_q[2] e
            run 3
        """)
        n = lmp.extract_global("nlocal")
        order = np.argsort(np.array(lmp.numpy.extract_atom("id")[:n]))
        v = np.array(lmp.numpy.extract_atom("v")[:n])[order]
        m = np.array(lmp.numpy.extract_atom("rmass")[:n])[order]
        e = np.array(extract_atom(lmp, "e"))[order]
        t_end = lmp.get_thermo("time")
        lmp.command("undump d")
        lmp.command("log none")
    finally:
        lmp.close()

    frames = io.read_dump_frames(dump)
    assert [f.step for f in frames] == [0, 3]
    assert frames[0].time == 0.0 and frames[1].time == pytest.approx(t_end, rel=1e-15) and t_end > 0
    last = frames[1]
    assert last.names == ["id", "type", "x", "y", "z", "vx", "vy", "vz", "rho", "e"]
    assert last.table.dtype == np.float64 and last["e"].dtype == np.float64
    p = io.particles(last, ("rho", "e"))
    assert p["time"] == last.time
    assert np.array_equal(p["v"], v) and np.array_equal(p["e"], e)

    block = io.read_log(log)[-1]
    assert list(block) == ["Step", "Time", "Dt", "ke", "etot"]
    etot = float(np.sum(m * (0.5 * np.sum(v * v, axis=1) + e)))
    assert etot > 60.0                                  # 64 atoms of e = 1: a total, not per atom
    assert block["etot"][-1] == pytest.approx(etot, rel=1e-5)     # thermo prints 6 digits


def test_cpu_meter_counts_runs_without_statistics():
    """magi/run's runs before its last are `post no`: a loop time without a
    CPU-use line. They count, with the CPU use of the run that prints one."""
    m = io.CpuMeter()
    for line in ("Loop time of 2.0 on 1 procs for 10 steps with 8 atoms",
                 "Loop time of 3.0 on 1 procs for 12 steps with 8 atoms",
                 "50.0% CPU use with 1 MPI tasks x 1 OpenMP threads",
                 "Loop time of 1.0 on 2 procs for 5 steps with 8 atoms"):
        m.feed(line)
    # (2 + 3) x 50 %, and the last run without a CPU-use line at 100 %
    assert m.total == pytest.approx(2.5 + 2.0)
