/* ----------------------------------------------------------------------
   MAGI-SPH: pair style magi, the force evaluation with the corrected
   kernel gradient in every pair term (gradient corrected/forces, Bonet &
   Lok 1999; physics/sph_pair.h, CORR), instantiated apart from the plain
   ones so that it compiles in parallel and costs the other runs nothing.
   Only the options it supports: strength without the artificial stress,
   continuity densities, no or the constant or per-particle viscosity, wall
   heating or none, no mirror planes (PairMagi::check_gradient and
   corrected_inverse refuse the rest by name).
------------------------------------------------------------------------- */

#include "pair_magi_eval.h"

using namespace LAMMPS_NS;

#define MAGI_EVAL_C(D, V, H, N) \
  if (set.density == D && v == V && set.heat_terms() == H && n == N) return eval<D, V, H, 1, N, 0, 1>();
#define MAGI_EVAL_C_HN(D, V) \
  MAGI_EVAL_C(D, V, 0, 0) MAGI_EVAL_C(D, V, 0, 1) MAGI_EVAL_C(D, V, 1, 0) MAGI_EVAL_C(D, V, 1, 1)
#define MAGI_EVAL_C_D(V) MAGI_EVAL_C_HN(CONTINUITY, V) MAGI_EVAL_C_HN(CONTINUITY_VOLUME, V)

void PairMagi::eval_dispatch_corrected()
{
  const int v = set.visc_form();
  const int n = force->newton_pair ? 1 : 0;
  // the planes are known only now (fix magi/mirror's init follows the pair's)
  if (!mirror.empty())
    error->all(FLERR, "pair_style magi gradient corrected/forces with fix magi/mirror is not supported "
                      "(M^-1 of the images is not derived); use gradient corrected");
  if (set.terms.astress_eps > 0.0 || !material->count_strength())
    error->all(FLERR, "pair_style magi gradient corrected/forces: internal error, options not refused at init");
  MAGI_EVAL_C_D(VISC_OFF)
  MAGI_EVAL_C_D(VISC_CONST)
  MAGI_EVAL_C_D(VISC_PARTICLE)
  MAGI_EVAL_C_D(VISC_BALSARA)
  error->all(FLERR, "pair_style magi gradient corrected/forces is not built for these options (heat: {})",
             set.heat_terms() & HEAT_CONDUCTION ? "conduction" : "?");
}
