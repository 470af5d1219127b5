/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the settings of pair_style magi (the keywords of the
   pair_style command): which density form, viscosity, wall heating,
   conduction, artificial stress, kernel and its dimension and smoothing length, with their
   constants. Parsed
   from the command, stored in restart files, described in the account.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_PAIR_SETTINGS_H
#define LMP_MAGI_PAIR_SETTINGS_H

#include "pointers.h"

#include "physics/sph_pair.h"
#include "physics/viscosity_switch.h"

#include <cstdio>
#include <string>

namespace LAMMPS_NS {

class MagiPairSettings : protected Pointers {
 public:
  explicit MagiPairSettings(class LAMMPS *lmp) : Pointers(lmp) { reset(); }

  magi::DensityForm density;
  int viscosity, wallheat;
  int kernel_dim;           // 0 = the run's dimension, 1 = 1-D
  magi::KernelType kernel;  // the kernel keyword (physics/kernel.h)
  // artificial conductivity (physics/conduction.h): off or price, and its
  // signal speed; its constants are terms.cond_*
  enum { COND_OFF = 0, COND_PRICE = 1 };
  enum { SIGNAL_PRESSURE = 0, SIGNAL_VELOCITY = 1, SIGNAL_BOTH = 2 };
  int conduction, cond_signal;
  // the viscosity's per-particle options (physics/viscosity_switch.h): a
  // time-dependent alpha (off, Morris & Monaghan, Cullen & Dehnen) with its
  // floor and decay (vswitch.alpha_max = terms.alpha), and the Balsara
  // limiter; terms.beta_scaled says how beta follows alpha
  enum { SWITCH_OFF = 0, SWITCH_MORRIS = 1, SWITCH_CULLEN = 2 };
  int visc_switch, balsara;
  magi::ViscositySwitch vswitch;
  // the restart file read was written before the switch (its per-atom
  // data have no alpha)
  bool restart_without_switch = false;
  // viscosity riemann: the pairwise Riemann solver in place of Pi
  // (physics/riemann.h; its constants are terms.riemann); viscosity is 0
  int riemann = 0;
  // the velocity gradient: plain (eq. 36) or corrected, L M^{-1}
  // (physics/corrected_gradient.h), or the corrected kernel gradient
  // M^{-1} grad W in every pair term (corrected/forces: the forces, the
  // density and energy rates and L; pair_magi_gradient.cpp)
  enum { GRADIENT_PLAIN = 0, GRADIENT_CORRECTED = 1, GRADIENT_FORCES = 2 };
  int gradient = GRADIENT_PLAIN;
  // smoothing length: fixed (h as set) or density (h = eta (m/rho)^(1/d),
  // physics/smoothing.h); eta 0 = initial (each atom's from its h at the
  // first run); at a bound hmin/hmax: stop with an error or clamp
  enum { FIXED = 0, DENSITY = 1 };
  int smoothing;
  double eta;
  int hclamp;
  // the restart file read was written before smoothing existed (its
  // per-atom data have no eta)
  bool legacy_restart = false;
  magi::PairTerms terms;    // the constants (terms.kernel: set by the pair)
  // the solid's formulation: updated (the Jaumann SPH of the report) or
  // total (reference configuration, physics/total_lagrangian.h), with the
  // hourglass coefficient G of Ganzenmueller 2015; the restart file read
  // was written before the choice (its atoms have no reference fields)
  enum { UPDATED = 0, TOTAL = 1 };
  int formulation = UPDATED;
  double hourglass = 0.0;
  // formulation total: the deformation gradient from the corrected kernel
  // gradient (linear, TL.1-TL.2) or the quadratic fit (physics/tl_quadratic.h)
  enum { FIT_LINEAR = 0, FIT_QUADRATIC = 1 };
  int tl_fit = FIT_LINEAR;
  // formulation total: the hourglass term TL.7 (projected on the pair, its
  // work booked as heat) or the potential of physics/tl_hourglass.h
  enum { HG_PROJECTED = 0, HG_POTENTIAL = 1 };
  int hgform = HG_PROJECTED;
  // the block loops' vectors (simd_level.h): auto (the CPU's widest) or
  // at most sse2, avx2, avx512; a machine choice, not in restart files
  int simd = -1;
  bool restart_without_reference = false;

  // the options that follow viscosity alpha beta eps (from arg[iarg]);
  // returns the index after them
  int parse_viscosity_options(int narg, char **arg, int iarg);
  // the options that follow viscosity riemann; returns the index after them
  int parse_riemann_options(int narg, char **arg, int iarg);
  // the defaults (the report's viscosity, nothing else)
  void reset();
  // the words after pair_style magi; every setting not given is its default
  void parse(int narg, char **arg);
  // the template flag VISC of the pair loop (magi::ViscosityForm)
  int visc_form() const
  {
    if (riemann) return magi::VISC_RIEMANN;
    if (!viscosity) return magi::VISC_OFF;
    if (balsara) return magi::VISC_BALSARA;
    return visc_switch ? magi::VISC_PARTICLE : magi::VISC_CONST;
  }
  // the heat terms on, the template flag HEAT of the pair loop (magi::HeatTerms bits)
  int heat_terms() const
  {
    return (wallheat ? magi::HEAT_WALL : 0) | (conduction ? magi::HEAT_CONDUCTION : 0);
  }
  // before a run: conduction is refused on a scene with strength (nstrength:
  // the types that have it), and warned about with a continuity density
  void check_conduction(int nstrength) const;
  // before a run: viscosity riemann is refused with strength, the artificial
  // stress, density continuity/volume and activity (nstrength: the types
  // with strength; activity: fix magi/leapfrog's activity is on)
  void check_riemann(int nstrength, bool activity) const;
  // at parse: formulation total refuses the terms it was not built with
  // (summation and continuity/volume, smoothing density, viscosity riemann,
  // its switch and Balsara limiter, the artificial stress, the corrected
  // gradient, wall heating, conduction)
  void check_total() const;
  // formulation updated | total [hourglass G] from arg[iarg]; returns the
  // index of the first word after it (pair_settings_total.cpp)
  int parse_formulation(int narg, char **arg, int iarg);
  // formulation total: the default hourglass coefficient G (docs/validation.md,
  // "Total-Lagrangian solids")
  static constexpr double HOURGLASS_DEFAULT = 10.0;
  void write_restart(FILE *fp) const;
  void read_restart(FILE *fp);
  // one line per term, for the account; dimension: the kernel's
  std::string describe(int dimension) const;
};

}    // namespace LAMMPS_NS

#endif
