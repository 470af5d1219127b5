/* ----------------------------------------------------------------------
   MAGI-SPH: pair style magi, the force evaluation's dispatch over the
   run's options (pair_magi_eval.h): no viscosity or the report's constant
   one here, the per-particle viscosity in pair_magi_eval_particle.cpp,
   the Riemann solver in pair_magi_eval_riemann.cpp.
------------------------------------------------------------------------- */

#include "pair_magi_eval.h"

using namespace LAMMPS_NS;

void PairMagi::eval_dispatch()
{
  if (set.gradient == MagiPairSettings::GRADIENT_FORCES) return eval_dispatch_corrected();
  const int v = set.visc_form();
  if (v == VISC_RIEMANN) return eval_dispatch_riemann();
  if (v >= VISC_PARTICLE) return eval_dispatch_particle();
  const int n = force->newton_pair ? 1 : 0;
  const int m = mirror.empty() ? 0 : 1;
  // 2: the stress path with the artificial stress (also for a scene without
  // strength: its tensile pressure clumps particles too)
  const int s = set.terms.astress_eps > 0.0 ? 2 : (material->count_strength() ? 1 : 0);
  MAGI_EVAL_D(VISC_OFF)
  MAGI_EVAL_D(VISC_CONST)
  error->all(FLERR, "pair_style magi: internal error, no kernel for this combination of options");
}
