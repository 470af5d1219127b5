/* ----------------------------------------------------------------------
   MAGI-SPH: pair style magi/omp.

   The same sums as pair style magi (same arguments, same restart data),
   with the force loop (block and scalar forms, mirror images included)
   and the summation density pass threaded over the owned atoms of the half
   list: each thread takes a contiguous range of them and adds i's and j's
   shares to its own copy of the accumulators (thread_accum.h, as LAMMPS's
   ThrData does for f), the copies are summed afterwards in thread order.
   The sums therefore differ from the serial ones only in the order of
   their additions (round-off); on one thread they are the serial ones, bit
   for bit. The integrator (fix magi/leapfrog) runs its per-atom updates on
   the same threads (PairMagi::threads()).

   Conventions of LAMMPS's OPENMP package (src/OPENMP/thr_omp.cpp): the
   style needs 'package omp N' (fix package_omp), which sets the threads
   per MPI rank (comm->nthreads; N = 0: OMP_NUM_THREADS); 'suffix omp' or
   '-sf omp' picks it for 'pair_style magi'.
------------------------------------------------------------------------- */

#include "pair_magi_omp.h"

#include "comm.h"
#include "error.h"
#include "modify.h"
#include "suffix.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairMagiOMP::PairMagiOMP(LAMMPS *lmp) : PairMagi(lmp)
{
  // fix package_omp then names this the last /omp style
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
  // ThrOMP's rule: the package sets the threads, so it comes first
  if (!modify->get_fix_by_id("package_omp"))
    error->all(FLERR, "pair_style magi/omp requires the 'package omp' command before it");
}

/* ---------------------------------------------------------------------- */

void PairMagiOMP::init_style()
{
  PairMagi::init_style();
  // package omp's threads; a later 'package omp N' changes them at the next run
  nthreads_run = comm->nthreads > 0 ? comm->nthreads : 1;
  if (comm->me != 0) return;
  // what stays on one thread: once per init, in the log
  std::string serial;
  if (total()) serial = "formulation total (both passes and its integration)";
  else {
    if (set.riemann) serial = "the gradient pass of viscosity riemann";
    if (set.gradient) serial += std::string(serial.empty() ? "" : ", ") + "the matrix pass of gradient corrected";
    if (selection) serial += std::string(serial.empty() ? "" : ", ") + "the integrator's updates (activity on)";
  }
  utils::logmesg(lmp, "pair_style magi/omp: {} OpenMP thread(s) per MPI rank{}\n", nthreads_run,
                 serial.empty() ? std::string() : "; serial: " + serial);
}
