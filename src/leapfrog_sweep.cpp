/* ----------------------------------------------------------------------
   MAGI-SPH: fix magi/leapfrog, the centred scheme's per-atom sweeps in
   their plain-array form (physics/leapfrog_sweep.h) where a run allows
   them: the options the general loop of fix_magi_leapfrog.cpp tests per
   atom are decided here once per sweep. Kept apart from that file to hold
   it under the size limit.
------------------------------------------------------------------------- */

#include "fix_magi_leapfrog.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "material.h"
#include "pair_magi.h"

#include "physics/leapfrog_sweep.h"

using namespace LAMMPS_NS;

namespace {
// the flat arrays of a sweep over the local atoms (LAMMPS's per-atom
// 2-d arrays are one block each: x[i] = x[0] + 3 i)
magi::LeapfrogFields sweep_fields(Atom *atom, AtomVecMagi *avec, const MagiMaterials &mat)
{
  const bool any = atom->nlocal > 0;
  auto flat = [any](double **a) { return any ? a[0] : nullptr; };
  return {flat(atom->x), flat(atom->v),     flat(avec->vhalf), flat(atom->f),    atom->rmass,
          atom->mask,    atom->type,        avec->active,      avec->rho,        avec->e,
          avec->rhoh,    avec->eh,          avec->drho,        avec->de,         avec->damage,
          flat(avec->s), flat(avec->sh),    flat(avec->vgrad), mat.shear_table(), mat.solid_table()};
}

// f(lo, hi) over nthr contiguous ranges of [0, n) on nthr threads (the
// atoms are independent: any split gives the same values)
template <class F> void over_ranges(int n, int nthr, F &&f)
{
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthr) schedule(static) if (nthr > 1)
#endif
  for (int t = 0; t < nthr; t++) f(int(bigint(n) * t / nthr), int(bigint(n) * (t + 1) / nthr));
}
}    // namespace

/* ----------------------------------------------------------------------
   the sweeps apply to the centred scheme with every atom updated, no
   failure models, no mirror planes and the updated-Lagrangian pair
------------------------------------------------------------------------- */

bool FixMagiLeapfrog::sweeps_apply() const
{
  return set.centred && !set.staggered && !activity && !mirror && !pair->total_lagrangian() &&
      !pair->materials().any_failure();
}

bigint FixMagiLeapfrog::sweep_predict(int nthr, double dt)
{
  const MagiMaterials &mat = pair->materials();
  const magi::LeapfrogFields a = sweep_fields(atom, avec, mat);
  const bool rho = pair->density_form() != magi::SUMMATION, strength = mat.count_strength() > 0;
  bigint nup = 0;
  over_ranges(atom->nlocal, nthr, [&](int lo, int hi) {
    int n;
    if (rho)
      n = strength ? magi::predict_centred<true, true>(a, groupbit, lo, hi, dt)
                   : magi::predict_centred<true, false>(a, groupbit, lo, hi, dt);
    else
      n = strength ? magi::predict_centred<false, true>(a, groupbit, lo, hi, dt)
                   : magi::predict_centred<false, false>(a, groupbit, lo, hi, dt);
#if defined(_OPENMP)
#pragma omp atomic
#endif
    nup += n;
  });
  return nup;
}

void FixMagiLeapfrog::sweep_correct(int nthr, double dt)
{
  const MagiMaterials &mat = pair->materials();
  const magi::LeapfrogFields a = sweep_fields(atom, avec, mat);
  const bool rho = pair->density_form() != magi::SUMMATION, strength = mat.count_strength() > 0;
  over_ranges(atom->nlocal, nthr, [&](int lo, int hi) {
    if (rho) {
      if (strength)
        magi::correct_centred<true, true>(a, groupbit, lo, hi, dt);
      else
        magi::correct_centred<true, false>(a, groupbit, lo, hi, dt);
    } else if (strength)
      magi::correct_centred<false, true>(a, groupbit, lo, hi, dt);
    else
      magi::correct_centred<false, false>(a, groupbit, lo, hi, dt);
  });
}
