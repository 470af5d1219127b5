"""Run under mpirun: particles stream across subdomain boundaries (and the
periodic box) while every atom_style magi field must stay attached to its atom,
on owners and on ghosts. Writes the gathered final state to an .npz file.

usage: mpirun -np N python mpi_fields.py OUT.npz
"""

import sys

import numpy as np
from mpi4py import MPI

import scenes  # tests/scenes.py: this script's folder is first on sys.path
from magisph import env

comm = MPI.COMM_WORLD
out = sys.argv[1]

lmp = env.lammps_instance(comm=comm)
scenes.build_lattice(lmp, n=6)
# every atom moves half a box length in x (and a little in y, z): all atoms
# change owner on 2 ranks; the fields must follow them.
lmp.commands_string("""
    variable vx atom 0.5+0.001*(id%7)
    variable vy atom 0.02*(id%5)-0.04
    velocity all set v_vx v_vy 0.0
    comm_modify cutoff 2.5 vel yes
    neighbor 0.3 bin
    neigh_modify every 1 delay 0 check no
    fix move all nve
    timestep 0.1
""")
owner0 = {int(t): comm.rank for t in lmp.numpy.extract_atom("id")}
lmp.command("run 60")

snap = scenes.snapshot(lmp, ghosts=True)
nlocal = lmp.extract_global("nlocal")
want = scenes.lattice_expected(snap["id"])
# owners carry every field; ghosts get what the pair sums read (borders)
owned = ("mass", "rho", "e", "h", "p", "cs", "epsp", "divv", "s", "vhalf", "active")
border = ("mass", "rho", "e", "h", "p", "cs", "divv", "s", "active")
bad = [name for name in owned if not np.array_equal(snap[name][:nlocal], want[name][:nlocal])]
bad += [name + " (ghost)" for name in border
        if not np.array_equal(snap[name][nlocal:], want[name][nlocal:])]
if bad:
    raise SystemExit(f"rank {comm.rank}: fields not following their atoms: {bad}")
nghost = len(snap["id"]) - nlocal

all_owner0 = {}
for d in comm.allgather(owner0):
    all_owner0.update(d)
moved = sum(1 for t in snap["id"][:nlocal] if all_owner0[int(t)] != comm.rank)
moved = comm.allreduce(moved)
nghost = comm.allreduce(nghost)

local = {k: v[:nlocal] for k, v in snap.items()}
parts = comm.gather(local, root=0)
if comm.rank == 0:
    merged = {k: np.concatenate([p[k] for p in parts]) for k in local}
    merged = scenes.sort_by_id(merged)
    np.savez(out, moved=moved, nghost=nghost, nprocs=comm.size, **merged)
lmp.close()
