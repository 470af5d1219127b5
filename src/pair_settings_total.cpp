/* ----------------------------------------------------------------------
   MAGI-SPH: the settings of pair_style magi formulation total
   (pair_settings.h; the style in pair_magi_tl.cpp): its keyword and the
   terms it refuses.
------------------------------------------------------------------------- */

#include "pair_settings.h"

#include "error.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace magi;

/* ----------------------------------------------------------------------
   formulation updated | formulation total [hourglass G] [hgform projected|potential]
   [fit linear|quadratic], G in [0, 1000]
------------------------------------------------------------------------- */

int MagiPairSettings::parse_formulation(int narg, char **arg, int iarg)
{
  if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi formulation", error);
  const std::string form = arg[iarg + 1];
  if (form != "updated" && form != "total")
    error->all(FLERR, "pair_style magi: unknown formulation {}; use updated or total", form);
  formulation = form == "total" ? TOTAL : UPDATED;
  iarg += 2;
  // its options, in any order, each once
  bool seen_hg = false, seen_fit = false, seen_form = false;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "hourglass") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "pair_style magi formulation total hourglass needs a value G");
      if (formulation != TOTAL) error->all(FLERR, "pair_style magi: hourglass is an option of formulation total");
      if (seen_hg) error->all(FLERR, "pair_style magi formulation total: hourglass given twice");
      hourglass = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(hourglass >= 0.0) || !(hourglass <= 1000.0))
        error->all(FLERR, "pair_style magi formulation total hourglass G = {} must be in [0, 1000]", arg[iarg + 1]);
      seen_hg = true;
      iarg += 2;
    } else if (strcmp(arg[iarg], "hgform") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "pair_style magi formulation total hgform needs projected or potential");
      if (formulation != TOTAL) error->all(FLERR, "pair_style magi: hgform is an option of formulation total");
      if (seen_form) error->all(FLERR, "pair_style magi formulation total: hgform given twice");
      const std::string form = arg[iarg + 1];
      if (form != "projected" && form != "potential")
        error->all(FLERR, "pair_style magi formulation total hgform {}: use projected or potential", form);
      hgform = form == "potential" ? HG_POTENTIAL : HG_PROJECTED;
      seen_form = true;
      iarg += 2;
    } else if (strcmp(arg[iarg], "fit") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "pair_style magi formulation total fit needs linear or quadratic");
      if (formulation != TOTAL) error->all(FLERR, "pair_style magi: fit is an option of formulation total");
      if (seen_fit) error->all(FLERR, "pair_style magi formulation total: fit given twice");
      const std::string fit = arg[iarg + 1];
      if (fit != "linear" && fit != "quadratic")
        error->all(FLERR, "pair_style magi formulation total fit {}: use linear or quadratic", fit);
      tl_fit = fit == "quadratic" ? FIT_QUADRATIC : FIT_LINEAR;
      seen_fit = true;
      iarg += 2;
    } else
      break;
  }
  return iarg;
}

/* ----------------------------------------------------------------------
   formulation total: continuity density (drho = -rho tr L of its own L),
   fixed h (the reference kernel), the constant Monaghan viscosity; the UL
   cures of the tensile instability (artificial stress, corrected gradient)
   have no meaning there, and the heat terms were not built for it
------------------------------------------------------------------------- */

void MagiPairSettings::check_total() const
{
  if (formulation != TOTAL) return;
  auto refuse = [&](const char *what, const char *why) {
    error->all(FLERR, "pair_style magi formulation total with {} is not supported: {}", what, why);
  };
  if (density == SUMMATION) refuse("density summation", "use density continuity");
  if (density == CONTINUITY_VOLUME) refuse("density continuity/volume", "use density continuity");
  if (smoothing == DENSITY) refuse("smoothing density", "the reference kernel needs a fixed h");
  if (riemann) refuse("viscosity riemann", "use viscosity alpha beta eps or off");
  if (viscosity && (visc_switch || balsara)) refuse("a viscosity switch or balsara", "use a constant alpha, beta");
  if (terms.astress_eps > 0.0) refuse("artificial/stress", "a cure of the updated form, not needed");
  if (gradient) refuse("gradient corrected", "its gradient is corrected already");
  if (wallheat) refuse("wallheat", "use wallheat off");
  if (conduction) refuse("conduction", "use conduction off");
}

