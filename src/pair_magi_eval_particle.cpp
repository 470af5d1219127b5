/* ----------------------------------------------------------------------
   MAGI-SPH: pair style magi, the force evaluation with per-particle
   viscosity coefficients (a switch, the Balsara limiter;
   physics/viscosity_switch.h), instantiated apart from the constant
   viscosity's (pair_magi_eval.cpp) so that the two compile in parallel.
------------------------------------------------------------------------- */

#include "pair_magi_eval.h"

using namespace LAMMPS_NS;

void PairMagi::eval_dispatch_particle()
{
  const int v = set.visc_form();
  const int n = force->newton_pair ? 1 : 0;
  const int m = mirror.empty() ? 0 : 1;
  const int s = set.terms.astress_eps > 0.0 ? 2 : (material->count_strength() ? 1 : 0);
  MAGI_EVAL_D(VISC_PARTICLE)
  MAGI_EVAL_D(VISC_BALSARA)
  error->all(FLERR, "pair_style magi: internal error, no per-particle viscosity kernel for these options");
}
