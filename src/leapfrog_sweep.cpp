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

#include <type_traits>

using namespace LAMMPS_NS;

namespace {
// the flat arrays of a sweep over the local atoms (LAMMPS's per-atom
// 2-d arrays are one block each: x[i] = x[0] + 3 i)
magi::LeapfrogFields sweep_fields(Atom *atom, AtomVecMagi *avec, const MagiMaterials &mat)
{
  const bool any = atom->nlocal > 0;
  auto flat = [any](double **a) { return any ? a[0] : nullptr; };
  return {flat(atom->x),     flat(atom->v),   flat(avec->vhalf), flat(atom->f),
          atom->rmass,       atom->mask,      atom->type,        avec->active,
          avec->rho,         avec->e,         avec->rhoh,        avec->eh,
          avec->drho,        avec->de,        avec->damage,      flat(avec->s),
          flat(avec->sh),    flat(avec->vgrad), mat.shear_table(), mat.solid_table()};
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

// f(fields, lo, hi, RHO, STRENGTH) over the local atoms in nthr ranges,
// RHO and STRENGTH (std::bool_constant) the run's density form
// (continuity: rho advances) and whether a type has strength
template <class F>
void sweep_ranges(Atom *atom, AtomVecMagi *avec, const PairMagi *pair, int nthr, F &&f)
{
  const MagiMaterials &mat = pair->materials();
  const magi::LeapfrogFields a = sweep_fields(atom, avec, mat);
  const bool rho = pair->density_form() != magi::SUMMATION;
  const bool strength = mat.count_strength() > 0;
  using T = std::true_type;
  using N = std::false_type;
  over_ranges(atom->nlocal, nthr, [&](int lo, int hi) {
    if (rho)
      strength ? f(a, lo, hi, T(), T()) : f(a, lo, hi, T(), N());
    else
      strength ? f(a, lo, hi, N(), T()) : f(a, lo, hi, N(), N());
  });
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
  bigint nup = 0;
  sweep_ranges(atom, avec, pair, nthr, [&](const auto &a, int lo, int hi, auto rho, auto str) {
    constexpr bool RHO = decltype(rho)::value, STRENGTH = decltype(str)::value;
    const int n = magi::predict_centred<RHO, STRENGTH>(a, groupbit, lo, hi, dt);
#if defined(_OPENMP)
#pragma omp atomic
#endif
    nup += n;
  });
  return nup;
}

void FixMagiLeapfrog::sweep_correct(int nthr, double dt)
{
  sweep_ranges(atom, avec, pair, nthr, [&](const auto &a, int lo, int hi, auto rho, auto str) {
    constexpr bool RHO = decltype(rho)::value, STRENGTH = decltype(str)::value;
    magi::correct_centred<RHO, STRENGTH>(a, groupbit, lo, hi, dt);
  });
}
