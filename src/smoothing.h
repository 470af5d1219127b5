/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the density-following smoothing length (pair_style magi
   smoothing density, formulation R of docs/theory.md). The law is
   physics/smoothing.h; this unit applies it to the atoms: each atom's eta,
   h after every density update with the bound policy, the neighbor radii
   of LAMMPS's size lists, and the reneighbor trigger for growing h.
   Fix magi/leapfrog owns one; pair_style magi resolves the per-type
   bounds with magi_smoothing_bounds() (the ghost cutoff follows them).
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_SMOOTHING_H
#define LMP_MAGI_SMOOTHING_H

#include "pointers.h"

#include "physics/kernel.h"
#include "physics/smoothing.h"

#include <cstdio>
#include <vector>

namespace LAMMPS_NS {

class MagiMaterials;

// pair_coeff h onto the owned atoms of its type (with variable h only onto
// atoms without an eta yet: there it is the initial h), and the largest h
// of each type's atoms over all ranks (index = type) into hmax.
void magi_type_smoothing(LAMMPS *lmp, const MagiMaterials &mat, bool variable, std::vector<double> &hmax);

// The largest h each type may reach (index = type): pair_coeff hmax where
// given, else the value already resolved (a previous run, a restart file),
// else the largest h of the type's atoms now (hmax_atoms), so that h can
// only shrink. Then every atom's h is checked to lie within the type's
// [hmin, hmax] (magi/set and restart files bypass the integrator): error
// naming the atom.
void magi_smoothing_bounds(LAMMPS *lmp, const MagiMaterials &mat, const std::vector<double> &hmax_atoms,
                           std::vector<double> &hcap);

// The resolved bounds in the pair's restart data (a derived hmax must
// survive a restart); legacy: a file written before smoothing existed, with
// no bounds and no eta per atom (the atom style then reads its atoms without)
void magi_write_h_bounds(LAMMPS *lmp, FILE *fp, const std::vector<double> &hcap);
std::vector<double> magi_read_h_bounds(LAMMPS *lmp, FILE *fp, bool legacy);

class MagiSmoothing : protected Pointers {
 public:
  explicit MagiSmoothing(class LAMMPS *lmp) : Pointers(lmp) {}

  // the law of each type: the kernel's dimension (and its support, for the
  // neighbor radii), eta of the settings (0 = initial), bounds (hmin from
  // the materials, hmax resolved by the pair), clamp (1) or error (0) at a
  // bound
  void init(const magi::Kernel &kernel, double eta, int clamp, const MagiMaterials &mat,
            const std::vector<double> &hcap);
  // eta of every atom of the group that has none (a fresh atom): the
  // setting, or h (rho/m)^(1/d) from its own h (initial: no jump at t = 0)
  void assign_eta(int groupbit);
  // h of atom i from its density (clamped to the bounds); the bound it hit
  int set_h(int i) const;
  // h of the group's atoms from their densities after an update; an atom
  // at a bound stops the run with its name unless the bounds clamp. Every
  // atom, updated or not: an atom that activity skipped kept its rho bit
  // for bit, so its h is the one it would get without activity (at the
  // first step too, where eta initial's round trip may move h by round-off)
  void update(int groupbit);
  // neighbor radius = half the support (h for the cubic) of every atom,
  // owned and ghost (before a build): a pair within radius_i + radius_j is
  // within its support 2 h_ij (support/2)
  void sync_radius();
  // positions and h of the owned atoms at a build (after it)
  void record_build();
  // does some atom's drift plus growth of its radius since the last build
  // reach skin/2? (then a pair may have come within its support unlisted)
  bool must_rebuild();
  // the builds that must_rebuild() forced, this run
  bigint forced() const { return nforced; }
  void reset_forced() { nforced = 0; }
  double memory_usage() const;

 private:
  std::vector<magi::SmoothingLaw> law;    // per type
  double eta_set = 0.0;
  int clamp = 0;
  double half_support = 1.0;    // of the kernel, in units of h
  std::vector<double> xbuild, hbuild;     // per owned atom at the last build
  int nbuild = 0;                          // owned atoms then
  bigint nforced = 0;
};

}    // namespace LAMMPS_NS

#endif
