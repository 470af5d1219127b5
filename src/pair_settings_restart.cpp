/* ----------------------------------------------------------------------
   MAGI-SPH: the settings of pair_style magi in restart files (see
   pair_settings.h): the layouts written by each version, read back.
------------------------------------------------------------------------- */

#include "pair_settings.h"

#include "comm.h"
#include "error.h"

#include <cstdio>

using namespace LAMMPS_NS;
using namespace magi;

// first word of the restart settings: this layout (with the
// formulation), the one before it (viscosity riemann, no formulation:
// read as updated), the one before that (the viscosity switch, no riemann: read as
// off), the one before that (conduction, no switch: read as off), the one
// before that (the smoothing length, no conduction: read as off), and
// the one before that (wall heating, no smoothing: read as fixed h)
static constexpr int RESTART_TAG = 0x4d414737;
static constexpr int RESTART_TAG_NO_FORMULATION = 0x4d414736;
static constexpr int RESTART_TAG_NO_RIEMANN = 0x4d414735;
static constexpr int RESTART_TAG_NO_SWITCH = 0x4d414734;
static constexpr int RESTART_TAG_NO_COND = 0x4d414733;
static constexpr int RESTART_TAG_FIXED_H = 0x4d414732;
// the kernel's share of the restart's kernel dimension word
static constexpr int KERNEL_CODE = 16;
// the restart settings' numbers of ints and doubles
static constexpr int NI = 16, ND = 13;
// each layout's tag and its numbers of ints (the tag's included) and doubles
struct RestartLayout {
  int tag, ni, nd;
};
static constexpr RestartLayout LAYOUTS[] = {{RESTART_TAG, NI, ND},
                                            {RESTART_TAG_NO_FORMULATION, 15, 12},
                                            {RESTART_TAG_NO_RIEMANN, 13, 11},
                                            {RESTART_TAG_NO_SWITCH, 10, 9},
                                            {RESTART_TAG_NO_COND, 8, 8},
                                            {RESTART_TAG_FIXED_H, 6, 7}};

/* ----------------------------------------------------------------------
   restart: a tag, then the switches and the constants
------------------------------------------------------------------------- */

void MagiPairSettings::write_restart(FILE *fp) const
{
  // ival[3]: the kernel dimension (0 or 1) plus KERNEL_CODE times the
  // kernel; files from before the kernel choice hold 0 or 1 there: cubic
  const int kcode = kernel_dim + KERNEL_CODE * static_cast<int>(kernel);
  const int ival[NI] = {RESTART_TAG, static_cast<int>(density), viscosity, kcode,   terms.astress_n,
                        wallheat,    smoothing,                   hclamp,    conduction, cond_signal,
                        visc_switch, balsara,                     terms.beta_scaled != 0.0 ? 1 : 0,
                        riemann | (gradient << 1), terms.riemann.limiter, formulation | (tl_fit << 1) | (hgform << 2)};
  const double dval[ND] = {terms.alpha, terms.beta, terms.eps_visc, terms.astress_eps, terms.g1,
                           terms.g2,    terms.eps_heat, eta,        terms.cond_alpha,  vswitch.alpha_min,
                           vswitch.decay, terms.riemann.shock, hourglass};
  fwrite(ival, sizeof(int), NI, fp);
  fwrite(dval, sizeof(double), ND, fp);
}

void MagiPairSettings::read_restart(FILE *fp)
{
  // the older layouts' missing values: fixed h, no conduction
  const magi::RiemannTerms rdef;
  int ival[NI] = {0, 0, 0, 0, 0, 0, FIXED, 0, COND_OFF, SIGNAL_PRESSURE, SWITCH_OFF, 0, 1, 0, rdef.limiter, UPDATED};
  const magi::ViscositySwitch vdef;
  double dval[ND] = {0, 0, 0, 0, 0, 0, 0, 0, 1.0, vdef.alpha_min, vdef.decay, rdef.shock, HOURGLASS_DEFAULT};
  if (comm->me == 0) utils::sfread(FLERR, ival, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(ival, 1, MPI_INT, 0, world);
  const RestartLayout *layout = nullptr;
  for (const RestartLayout &l : LAYOUTS)
    if (l.tag == ival[0]) layout = &l;
  if (!layout)
    error->all(FLERR,
               "pair_style magi: the restart file's pair settings are of an older MAGI-SPH (wall "
               "heating was a fix magi/leapfrog keyword); re-run from the input script");
  // a file of the layout before the smoothing length: fixed h
  legacy_restart = ival[0] == RESTART_TAG_FIXED_H;
  restart_without_switch =
      ival[0] != RESTART_TAG && ival[0] != RESTART_TAG_NO_FORMULATION && ival[0] != RESTART_TAG_NO_RIEMANN;
  restart_without_reference = ival[0] != RESTART_TAG;
  if (comm->me == 0) {
    utils::sfread(FLERR, ival + 1, sizeof(int), layout->ni - 1, fp, nullptr, error);
    utils::sfread(FLERR, dval, sizeof(double), layout->nd, fp, nullptr, error);
  }
  MPI_Bcast(ival, NI, MPI_INT, 0, world);
  MPI_Bcast(dval, ND, MPI_DOUBLE, 0, world);
  density = static_cast<DensityForm>(ival[1]);
  viscosity = ival[2];
  kernel_dim = ival[3] % KERNEL_CODE;
  const int k = ival[3] / KERNEL_CODE;
  if (k < 0 || k >= NKERNELS || kernel_dim < 0 || kernel_dim > 1)
    error->all(FLERR, "pair_style magi: the restart file's kernel code {} is unknown; re-run from the input script",
               ival[3]);
  kernel = static_cast<KernelType>(k);
  terms.astress_n = ival[4];
  wallheat = ival[5];
  smoothing = ival[6];
  terms.astress_dp_h = smoothing == DENSITY ? 1 : 0;
  hclamp = ival[7];
  terms.alpha = dval[0];
  terms.beta = dval[1];
  terms.eps_visc = dval[2];
  terms.astress_eps = dval[3];
  terms.g1 = dval[4];
  terms.g2 = dval[5];
  terms.eps_heat = dval[6];
  eta = dval[7];
  conduction = ival[8];
  cond_signal = ival[9];
  terms.cond_alpha = dval[8];
  terms.cond_wp = cond_signal == SIGNAL_VELOCITY ? 0.0 : 1.0;
  terms.cond_wv = cond_signal == SIGNAL_PRESSURE ? 0.0 : 1.0;
  visc_switch = ival[10];
  balsara = ival[11];
  terms.beta_scaled = ival[12] ? 1.0 : 0.0;
  vswitch.alpha_min = dval[9];
  vswitch.decay = dval[10];
  vswitch.alpha_max = terms.alpha;
  // ival[13]: riemann, and the gradient choice in its second and third
  // bits (files from before the gradient choice hold 0 or 1 there: plain;
  // from before corrected/forces 0 or 1 in the second bit)
  riemann = ival[13] & 1;
  gradient = (ival[13] >> 1) & 3;
  terms.riemann.limiter = ival[14];
  terms.riemann.shock = dval[11];
  // ival[15]: the formulation, and the fit of formulation total in its
  // second bit, the hourglass form in its third (files from before them
  // hold 0 or 1 there: linear, projected)
  formulation = ival[15] & 1;
  tl_fit = (ival[15] >> 1) & 1;
  hgform = (ival[15] >> 2) & 1;
  hourglass = dval[12];
}
