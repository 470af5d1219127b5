/* ----------------------------------------------------------------------
   MAGI-SPH: the settings of pair_style magi (see pair_settings.h).
------------------------------------------------------------------------- */

#include "pair_settings.h"
#include "simd_level.h"

#include "comm.h"
#include "error.h"

#include <cmath>
#include <cstring>
#include <set>

using namespace LAMMPS_NS;
using namespace magi;

// the largest alpha_u: the run's CFL step bounds the explicit diffusion of
// the conductivity up to it (docs/pair_magi.md)
static constexpr double COND_ALPHA_MAX = 2.0;
/* ---------------------------------------------------------------------- */

void MagiPairSettings::reset()
{
  density = CONTINUITY;
  viscosity = 1;
  wallheat = 0;
  conduction = COND_OFF;
  cond_signal = SIGNAL_PRESSURE;
  kernel_dim = 0;
  kernel = KernelType::CUBIC;
  smoothing = FIXED;
  eta = 0.0;
  hclamp = 0;
  terms.kernel = nullptr;
  terms.alpha = 0.5;
  terms.beta = 1.0;
  terms.eps_visc = 0.1;
  terms.beta_scaled = 1.0;
  visc_switch = SWITCH_OFF;
  balsara = 0;
  vswitch = magi::ViscositySwitch();
  vswitch.alpha_max = terms.alpha;
  terms.g1 = 0.5;
  terms.g2 = 1.0;
  terms.eps_heat = 0.1;
  terms.cond_alpha = 1.0;
  terms.cond_wp = 1.0;
  terms.cond_wv = 0.0;
  terms.astress_eps = 0.0;
  terms.astress_n = 4;
  terms.astress_dp_h = 0;
  riemann = 0;
  terms.riemann = magi::RiemannTerms();
  gradient = 0;
  formulation = UPDATED;
  simd = magi::SIMD_AUTO;
  hourglass = HOURGLASS_DEFAULT;
}

/* ----------------------------------------------------------------------
   pair_style magi [density continuity|continuity/volume|summation]
                   [viscosity alpha beta eps [switch morris|cullen|off] [min A] [decay L]
                              [beta scaled|fixed] [balsara yes|no] | viscosity off
                    | viscosity riemann [limiter vanleer|minmod|off] [shock S]]
                   [wallheat g1 g2 [eps e] | wallheat off] [kernel cubic|quintic|wendland/c2|wendland/c4]
                   [conduction price [alpha A] [signal pressure|velocity|both] | conduction off]
                   [artificial/stress eps n | artificial/stress off] [dimension 1|auto]
                   [smoothing fixed | smoothing density [eta E|initial] [bound error|clamp]]
                   [formulation updated | formulation total [hourglass G] [hgform F] [fit linear|quadratic]]
                   [simd auto|sse2|avx2|avx512]
------------------------------------------------------------------------- */

void MagiPairSettings::parse(int narg, char **arg)
{
  reset();

  auto number = [&](int k) { return utils::numeric(FLERR, arg[k], false, lmp); };
  // a keyword given twice would silently keep the last value
  std::set<std::string> seen;
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (!seen.insert(key).second) error->all(FLERR, "pair_style magi: {} given twice", key);
    if (key == "density") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi density", error);
      const std::string mode = arg[iarg + 1];
      if (mode == "continuity")
        density = CONTINUITY;
      else if (mode == "continuity/volume")
        density = CONTINUITY_VOLUME;
      else if (mode == "summation")
        density = SUMMATION;
      else
        error->all(FLERR,
                   "pair_style magi: unknown density form {}; use continuity, continuity/volume "
                   "or summation",
                   mode);
      iarg += 2;
    } else if (key == "viscosity") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi viscosity", error);
      if (strcmp(arg[iarg + 1], "off") == 0) {
        viscosity = 0;
        iarg += 2;
        continue;
      }
      if (strcmp(arg[iarg + 1], "riemann") == 0) {
        viscosity = 0;
        riemann = 1;
        iarg = parse_riemann_options(narg, arg, iarg + 2);
        continue;
      }
      if (iarg + 4 > narg) error->all(FLERR, "pair_style magi viscosity needs alpha beta eps, riemann, or off");
      viscosity = 1;
      terms.alpha = number(iarg + 1);
      terms.beta = number(iarg + 2);
      terms.eps_visc = number(iarg + 3);
      if (terms.alpha < 0.0) error->all(FLERR, "pair_style magi viscosity alpha = {} must be >= 0", terms.alpha);
      if (terms.beta < 0.0) error->all(FLERR, "pair_style magi viscosity beta = {} must be >= 0", terms.beta);
      if (terms.eps_visc <= 0.0)
        error->all(FLERR, "pair_style magi viscosity eps = {} must be > 0", terms.eps_visc);
      iarg += 4;
      iarg = parse_viscosity_options(narg, arg, iarg);
    } else if (key == "wallheat") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi wallheat", error);
      if (strcmp(arg[iarg + 1], "off") == 0) {
        wallheat = 0;
        iarg += 2;
        continue;
      }
      if (iarg + 3 > narg) error->all(FLERR, "pair_style magi wallheat needs g1 g2, or off");
      wallheat = 1;
      terms.g1 = number(iarg + 1);
      terms.g2 = number(iarg + 2);
      if (terms.g1 < 0.0) error->all(FLERR, "pair_style magi: wallheat g1 = {} must be >= 0", terms.g1);
      if (terms.g2 < 0.0) error->all(FLERR, "pair_style magi: wallheat g2 = {} must be >= 0", terms.g2);
      iarg += 3;
      if (iarg < narg && strcmp(arg[iarg], "eps") == 0) {
        if (iarg + 2 > narg) error->all(FLERR, "pair_style magi: wallheat eps needs a value");
        terms.eps_heat = number(iarg + 1);
        if (!(terms.eps_heat > 0.0))
          error->all(FLERR, "pair_style magi: wallheat eps = {} must be > 0", terms.eps_heat);
        iarg += 2;
      }
    } else if (key == "conduction") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi conduction", error);
      const std::string form = arg[iarg + 1];
      iarg += 2;
      if (form == "off") {
        conduction = COND_OFF;
        continue;
      }
      if (form != "price")
        error->all(FLERR, "pair_style magi: unknown conduction {}; use price (Price 2008) or off", form);
      conduction = COND_PRICE;
      // its options follow it
      std::set<std::string> opts;
      while (iarg < narg && (strcmp(arg[iarg], "alpha") == 0 || strcmp(arg[iarg], "signal") == 0)) {
        const std::string opt = arg[iarg];
        if (!opts.insert(opt).second) error->all(FLERR, "pair_style magi: conduction {} given twice", opt);
        if (iarg + 2 > narg) error->all(FLERR, "pair_style magi conduction {} needs a value", opt);
        const std::string val = arg[iarg + 1];
        if (opt == "alpha") {
          terms.cond_alpha = number(iarg + 1);
          if (!(terms.cond_alpha > 0.0 && terms.cond_alpha <= COND_ALPHA_MAX))
            error->all(FLERR, "pair_style magi conduction alpha = {} must be in (0, {}] (Price: 1)", val,
                       COND_ALPHA_MAX);
        } else if (val == "pressure")
          cond_signal = SIGNAL_PRESSURE;
        else if (val == "velocity")
          cond_signal = SIGNAL_VELOCITY;
        else if (val == "both")
          cond_signal = SIGNAL_BOTH;
        else
          error->all(FLERR, "pair_style magi conduction signal {} unknown; use pressure, velocity or both", val);
        iarg += 2;
      }
      terms.cond_wp = cond_signal == SIGNAL_VELOCITY ? 0.0 : 1.0;
      terms.cond_wv = cond_signal == SIGNAL_PRESSURE ? 0.0 : 1.0;
    } else if (key == "switch" || key == "balsara" || key == "min" || key == "decay") {
      error->all(FLERR, "pair_style magi: {} is an option of viscosity: viscosity alpha beta eps {} ...", key, key);
    } else if (key == "limiter" || key == "shock") {
      error->all(FLERR, "pair_style magi: {} is an option of viscosity riemann: viscosity riemann {} ...", key, key);
    } else if (key == "alpha" || key == "signal") {
      error->all(FLERR, "pair_style magi: {} is an option of conduction price: conduction price {} ...", key, key);
    } else if (key == "gradient") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi gradient", error);
      if (strcmp(arg[iarg + 1], "plain") == 0)
        gradient = 0;
      else if (strcmp(arg[iarg + 1], "corrected") == 0)
        gradient = GRADIENT_CORRECTED;
      else if (strcmp(arg[iarg + 1], "corrected/forces") == 0)
        gradient = GRADIENT_FORCES;
      else
        error->all(FLERR, "pair_style magi: unknown gradient {}; use plain, corrected or corrected/forces",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (key == "formulation") {
      iarg = parse_formulation(narg, arg, iarg);    // pair_settings_total.cpp
    } else if (key == "hourglass") {
      error->all(FLERR, "pair_style magi: hourglass is an option of formulation total: formulation total hourglass G");
    } else if (key == "dimension") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi dimension", error);
      const std::string d = arg[iarg + 1];
      if (d != "1" && d != "auto")
        error->all(FLERR,
                   "pair_style magi: dimension {} not supported; use 1 (particles on a line "
                   "in a 2d box) or auto (the run's dimension)",
                   d);
      kernel_dim = d == "1" ? 1 : 0;
      iarg += 2;
    } else if (key == "artificial/stress") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi artificial/stress", error);
      if (strcmp(arg[iarg + 1], "off") == 0) {
        terms.astress_eps = 0.0;
        iarg += 2;
        continue;
      }
      if (iarg + 3 > narg) error->all(FLERR, "pair_style magi artificial/stress needs eps n, or off");
      terms.astress_eps = number(iarg + 1);
      terms.astress_n = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (terms.astress_eps <= 0.0 || terms.astress_eps > 1.0)
        error->all(FLERR, "pair_style magi artificial/stress eps = {} must be in (0, 1] (Gray et al.: 0.3)",
                   terms.astress_eps);
      if (terms.astress_n < 1 || terms.astress_n > 12)
        error->all(FLERR, "pair_style magi artificial/stress n = {} must be an integer in 1..12 (Gray et al.: 4)",
                   terms.astress_n);
      iarg += 3;
    } else if (key == "kernel") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi kernel", error);
      if (!Kernel::parse(arg[iarg + 1], kernel))
        error->all(FLERR, "pair_style magi: unknown kernel {}; use cubic, quintic, wendland/c2 or wendland/c4",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (key == "smoothing") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi smoothing", error);
      const std::string mode = arg[iarg + 1];
      iarg += 2;
      if (mode == "fixed") {
        smoothing = FIXED;
        terms.astress_dp_h = 0;
        continue;
      }
      if (mode != "density")
        error->all(FLERR, "pair_style magi: unknown smoothing {}; use fixed or density", mode);
      smoothing = DENSITY;
      terms.astress_dp_h = 1;
      // its options follow it
      std::set<std::string> opts;
      while (iarg < narg && (strcmp(arg[iarg], "eta") == 0 || strcmp(arg[iarg], "bound") == 0)) {
        const std::string opt = arg[iarg];
        if (!opts.insert(opt).second) error->all(FLERR, "pair_style magi: smoothing {} given twice", opt);
        if (iarg + 2 > narg) error->all(FLERR, "pair_style magi smoothing {} needs a value", opt);
        const std::string val = arg[iarg + 1];
        if (opt == "eta") {
          if (val == "initial")
            eta = 0.0;
          else {
            eta = number(iarg + 1);
            if (!(eta > 0.0) || !std::isfinite(eta))
              error->all(FLERR, "pair_style magi smoothing eta = {} must be > 0 (or initial)", val);
          }
        } else {
          if (val != "error" && val != "clamp")
            error->all(FLERR, "pair_style magi smoothing bound {} unknown; use error or clamp", val);
          hclamp = val == "clamp" ? 1 : 0;
        }
        iarg += 2;
      }
    } else if (key == "simd") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style magi simd", error);
      simd = magi::simd_parse(arg[iarg + 1]);
      if (simd == magi::SIMD_UNKNOWN)
        error->all(FLERR, "pair_style magi: unknown simd {}; use auto, sse2, avx2 or avx512", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "eta" || key == "bound") {
      error->all(FLERR, "pair_style magi: {} is an option of smoothing density: smoothing density {} ...", key, key);
    } else if (key == "artificial-stress") {
      error->all(FLERR, "pair_style magi: artificial-stress was renamed artificial/stress");
    } else {
      error->all(FLERR,
                 "pair_style magi: unknown keyword {}; valid keywords are density, viscosity, "
                 "wallheat, conduction, dimension, kernel, artificial/stress, smoothing, gradient, formulation, simd",
                 key);
    }
  }
  // (the artificial stress is for solids; conduction is for gases)
  if (conduction && terms.astress_eps > 0.0)
    error->all(FLERR, "pair_style magi: conduction price with artificial/stress is not supported: "
                      "conduction is for gases, the artificial stress for solids");
  check_total();    // pair_settings_total.cpp
}

/* ----------------------------------------------------------------------
   the options after viscosity alpha beta eps: switch morris|cullen|off,
   min A, decay L, beta scaled|fixed (with a switch), balsara yes|no.
   Returns the index of the first word after them.
------------------------------------------------------------------------- */

int MagiPairSettings::parse_viscosity_options(int narg, char **arg, int iarg)
{
  static const std::set<std::string> words = {"switch", "min", "decay", "beta", "balsara"};
  std::set<std::string> opts;
  bool switch_only = false;    // min, decay or beta given
  while (iarg < narg && words.count(arg[iarg])) {
    const std::string opt = arg[iarg];
    if (!opts.insert(opt).second) error->all(FLERR, "pair_style magi: viscosity {} given twice", opt);
    if (iarg + 2 > narg) error->all(FLERR, "pair_style magi viscosity {} needs a value", opt);
    const std::string val = arg[iarg + 1];
    if (opt == "switch") {
      if (val == "morris")
        visc_switch = SWITCH_MORRIS;
      else if (val == "cullen")
        visc_switch = SWITCH_CULLEN;
      else if (val == "off")
        visc_switch = SWITCH_OFF;
      else
        error->all(FLERR, "pair_style magi viscosity switch {} unknown; use morris, cullen or off", val);
    } else if (opt == "balsara") {
      if (val != "yes" && val != "no")
        error->all(FLERR, "pair_style magi viscosity balsara {} unknown; use yes or no", val);
      balsara = val == "yes" ? 1 : 0;
    } else if (opt == "beta") {
      if (val != "scaled" && val != "fixed")
        error->all(FLERR, "pair_style magi viscosity beta {} unknown; use scaled or fixed", val);
      terms.beta_scaled = val == "scaled" ? 1.0 : 0.0;
      switch_only = true;
    } else {
      const double x = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (opt == "min") {
        if (!(x >= 0.0) || !(x <= terms.alpha))
          error->all(FLERR, "pair_style magi viscosity min = {} must be in [0, alpha = {}]", val, terms.alpha);
        vswitch.alpha_min = x;
      } else {
        if (!(x > 0.0) || !std::isfinite(x))
          error->all(FLERR, "pair_style magi viscosity decay = {} must be > 0 (Morris & Monaghan: 0.2)", val);
        vswitch.decay = x;
      }
      switch_only = true;
    }
    iarg += 2;
  }
  if (switch_only && !visc_switch)
    error->all(FLERR, "pair_style magi viscosity min, decay and beta are options of a switch: add switch morris or cullen");
  vswitch.alpha_max = terms.alpha;
  // the floor's default may not exceed the ceiling
  if (visc_switch && !opts.count("min") && vswitch.alpha_min > terms.alpha) vswitch.alpha_min = terms.alpha;
  if (visc_switch && !(terms.alpha > 0.0))
    error->all(FLERR, "pair_style magi viscosity switch needs alpha (its alpha_max) > 0");
  return iarg;
}

/* ----------------------------------------------------------------------
   the options after viscosity riemann: limiter vanleer|minmod|off, shock S.
   Returns the index of the first word after them.
------------------------------------------------------------------------- */

int MagiPairSettings::parse_riemann_options(int narg, char **arg, int iarg)
{
  std::set<std::string> opts;
  while (iarg < narg && (strcmp(arg[iarg], "limiter") == 0 || strcmp(arg[iarg], "shock") == 0)) {
    const std::string opt = arg[iarg];
    if (!opts.insert(opt).second) error->all(FLERR, "pair_style magi: viscosity riemann {} given twice", opt);
    if (iarg + 2 > narg) error->all(FLERR, "pair_style magi viscosity riemann {} needs a value", opt);
    const std::string val = arg[iarg + 1];
    if (opt == "limiter") {
      if (val == "vanleer")
        terms.riemann.limiter = LIMITER_VANLEER;
      else if (val == "minmod")
        terms.riemann.limiter = LIMITER_MINMOD;
      else if (val == "off")
        terms.riemann.limiter = LIMITER_OFF;
      else
        error->all(FLERR, "pair_style magi viscosity riemann limiter {} unknown; use vanleer, minmod or off", val);
    } else {
      const double x = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(x >= 0.0) || !(x <= 10.0))
        error->all(FLERR, "pair_style magi viscosity riemann shock = {} must be in [0, 10] (ideal gas: (gamma+1)/2)",
                   val);
      terms.riemann.shock = x;
    }
    iarg += 2;
  }
  return iarg;
}

/* ----------------------------------------------------------------------
   The Riemann solver: with strength the contact of Parshikov & Medin
   (normal stress and shear traction, physics/riemann.h). Not built for it:
   the artificial stress (a term of the stress form the contact replaces),
   the activity's partial lists, and the
   corrected gradient with strength (the velocity gradient comes from the
   contact velocities in the force loop; M^-1 was not derived for it).
   Density continuity/volume takes eq. 19's energy form of the contact
   (physics/riemann.h).
------------------------------------------------------------------------- */

void MagiPairSettings::check_riemann(int nstrength, bool activity) const
{
  if (!riemann) return;
  if (terms.astress_eps > 0.0)
    error->all(FLERR, "pair_style magi viscosity riemann with artificial/stress is not supported (a solids' term)");
  if (activity)
    error->all(FLERR, "pair_style magi viscosity riemann with fix magi/leapfrog activity on is not supported");
  if (gradient && nstrength > 0)
    error->all(FLERR,
               "pair_style magi viscosity riemann with gradient corrected and strength ({} type(s)) is not "
               "supported: its velocity gradient is the contact's",
               nstrength);
}

/* ----------------------------------------------------------------------
   Price's signal speed sqrt(|P_a - P_b|/rho) is a gas's: in a solid at
   rest the deviatoric stress balances pressure differences (sigma_nn =
   -P + S_nn is continuous across a loaded contact while P jumps), and the
   term would conduct heat across a static, stressed body. Refused there;
   warned about with a continuity density.
------------------------------------------------------------------------- */

void MagiPairSettings::check_conduction(int nstrength) const
{
  if (conduction && nstrength > 0)
    error->all(FLERR,
               "pair_style magi conduction price: not for materials with strength ({} type(s)); "
               "Price's form is for gases: use wallheat, or conduction off",
               nstrength);
  // Price's argument is for summation density: u is smoothed as rho is, so
  // P is. With a continuity density rho stays sharp at a contact and the
  // conduction of u there moves P off equilibrium (a 1:8 contact in
  // pressure equilibrium, density continuity/volume: |dP|/P 0.02 without,
  // 1.0 with it; docs/pair_magi.md)
  if (conduction && density != SUMMATION && comm->me == 0)
    error->warning(FLERR,
                   "pair_style magi conduction price with density {}: conducting u across a sharp "
                   "density moves P off equilibrium at contacts; Price's form assumes density summation",
                   density == CONTINUITY ? "continuity" : "continuity/volume");
}

std::string MagiPairSettings::describe(int dimension) const
{
  const char *dens = density == CONTINUITY ? "continuity (eq. 24)"
      : density == CONTINUITY_VOLUME       ? "continuity/volume (eq. 19)"
                                           : "summation (eq. 23)";
  std::string out = fmt::format("  kernel: {}, {}-d\n  density: {}\n", Kernel::description(kernel), dimension, dens);
  if (riemann) {
    const int lim = terms.riemann.limiter;
    out += fmt::format("  viscosity: riemann (acoustic, two-shock impedance s {}), limiter {}\n", terms.riemann.shock,
                       lim == LIMITER_VANLEER ? "vanleer" : (lim == LIMITER_MINMOD ? "minmod" : "off"));
  } else
    out += viscosity ? fmt::format("  viscosity: alpha {} beta {} eps {}\n", terms.alpha, terms.beta, terms.eps_visc)
                     : std::string("  viscosity: off\n");
  // (no switch, no limiter: no line, the account is as it was)
  if (viscosity && visc_switch)
    out += fmt::format("  viscosity switch: {}, alpha in [{}, {}], decay {}, beta {}\n",
                       visc_switch == SWITCH_MORRIS ? "morris (Morris & Monaghan 1997)" : "cullen (Cullen & Dehnen 2010)",
                       vswitch.alpha_min, vswitch.alpha_max, vswitch.decay, terms.beta_scaled != 0.0 ? "scaled" : "fixed");
  if (viscosity && balsara) out += "  viscosity limiter: balsara (Balsara 1995)\n";
  if (formulation == TOTAL)
    out += fmt::format("  formulation: total Lagrangian (reference configuration), hourglass {} {}, fit {}\n",
                       hourglass, hgform == HG_POTENTIAL ? "potential" : "projected",
                       tl_fit == FIT_QUADRATIC ? "quadratic" : "linear");
  if (gradient == GRADIENT_CORRECTED) out += "  velocity gradient: corrected, L M^-1 (Randles & Libersky 1996)\n";
  if (gradient == GRADIENT_FORCES)
    out += "  kernel gradient: corrected, M^-1 grad W in every pair term (Bonet & Lok 1999)\n";
  out += wallheat ? fmt::format("  wall heating: g1 {} g2 {} eps {}\n", terms.g1, terms.g2, terms.eps_heat)
                  : std::string("  wall heating: off\n");
  // (off: no line, the account of runs without it is as it was)
  if (conduction) {
    const char *sig = cond_signal == SIGNAL_PRESSURE ? "pressure, sqrt(|dP|/rho)"
        : cond_signal == SIGNAL_VELOCITY             ? "velocity, |v . r_hat|"
                                                     : "pressure + velocity";
    out += fmt::format("  conduction: price (Price 2008), alpha {}, signal {}\n", terms.cond_alpha, sig);
  }
  // (fixed h: no line, the account of fixed-h runs is as it was)
  if (smoothing == DENSITY)
    out += fmt::format("  smoothing length: density, h = eta (m/rho)^(1/{}), eta {}, bound {}\n", dimension,
                       eta > 0.0 ? fmt::format("{}", eta) : std::string("initial"), hclamp ? "clamp" : "error");
  return out;
}
