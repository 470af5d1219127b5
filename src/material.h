/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the per-type material table (equation of state + strength).
   pair_style magi parses it from pair_coeff and stores it in restart files;
   fix magi/leapfrog applies it to the atoms it advances.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_MATERIAL_H
#define LMP_MAGI_MATERIAL_H

#include "atom.h"
#include "atom_vec_magi.h"
#include "pointers.h"

#include "physics/damage.h"
#include "physics/eos.h"
#include "physics/strength.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class MagiMaterials : protected Pointers {
 public:
  explicit MagiMaterials(class LAMMPS *lmp) : Pointers(lmp) {}

  // size the table for types 1..ntypes (keeps what is set)
  void allocate(int ntypes);
  // pair_coeff I I [h value] [hmin a] [hmax b] eos STYLE args [strength
  // STYLE args] [thermal cv C troom T0] [failure pmin P] [damage johnson/cook
  // d1 D1 ... d5 D5 [epsdot0 E0] | damage grady/kipp k K m M flaws N seed S
  // [cg C]]: the material of type itype from the words
  // after the type pair
  void parse(int itype, const std::vector<std::string> &args);
  // the kernel's support in units of h (pair_style magi kernel), for the
  // overflow checks of h and hmax
  void set_support(double s) { support = s; }
  // each type's pair_coeff words, re-parsed on reading
  void write_restart(FILE *fp) const;
  void read_restart(FILE *fp);
  // one line per type with a material
  std::string describe() const;

  // before a run: every type with atoms has a material; the per-type
  // values the hot loops read; the atom style's arrays
  void init();

  bool defined(int type) const { return eos[type] != nullptr; }
  // pair_coeff h of the type (0: the atoms' own h)
  double h(int type) const { return htype[type]; }
  // pair_coeff hmin / hmax of the type, the bounds of smoothing density
  // (0: not given)
  double hmin(int type) const { return hmin_type[type]; }
  double hmax(int type) const { return hmax_type[type]; }
  // the pair_coeff words of the type, for messages
  const std::string &words_of(int type) const { return words[type]; }
  double reference_density(int type) const { return eos[type]->reference_density(); }
  bool has_strength(int type) const { return strength[type] != nullptr; }
  // the thermal constants of the type (from thermal, or from johnson-cook's
  // own cv and troom): T = troom + e / cv, e the specific internal energy
  // from the reference state (the Johnson-Cook convention, all of it heat)
  bool has_thermal(int type) const { return cv[type] > 0.0; }
  double temperature(int type, double e) const { return troom[type] + e / cv[type]; }
  int count_strength() const { return nstrength; }
  // G of the type (0 without strength), after init()
  double shear_modulus(int type) const { return shear[type]; }
  // the per-type tables of the integrator's sweeps (physics/leapfrog_sweep.h),
  // types 0..ntypes, after init(): G (0 without strength), has strength
  const double *shear_table() const { return shear.data(); }
  const bool *solid_table() const { return solid.get(); }
  // rho0 c^2 of the type in its reference state (rho0, e = 0), K + 4G/3 of
  // a solid; 0 where the EOS has no reference density
  double reference_modulus(int type) const
  {
    const double r0 = eos[type]->reference_density();
    if (!(r0 > 0.0)) return 0.0;
    double p, c;
    eos[type]->evaluate(r0, 0.0, p, c);
    return r0 * c * c + (strength[type] ? strength_c2[type] : 0.0);
  }

  // Pressure and sound speed of atom i from its EOS (the sound speed
  // includes the elastic part for solids: c^2 = c_eos^2 + 4G/(3 rho)).
  void update_eos(int i) const
  {
    const int t = atom->type[i];
    double p, c;
    eos[t]->evaluate(avec->rho[i], avec->e[i], p, c);
    if (strength[t]) c = std::sqrt(c * c + strength_c2[t] / avec->rho[i]);
    avec->p[i] = damaged_pressure(p, avec->damage[i], gkdamage[t] != nullptr);
    avec->cs[i] = c;
  }
  // a failed atom (damage d = 1) carries no tension; a damaged one of a
  // grady/kipp type (gk) (1 - d) of it
  static double damaged_pressure(double p, double d, bool gk)
  {
    if (!(p < 0.0 && d > 0.0)) return p;
    return d >= 1.0 ? 0.0 : (gk ? p * (1.0 - d) : p);
  }
  // the same for atoms 0..n-1
  void update_eos_all(int n) const
  {
    for (int i = 0; i < n; i++) update_eos(i);
  }
  // update_eos(i) for the atoms i < n whose mask has groupbit, in passes
  // over runs of atoms of one type (Eos::evaluate_n: one virtual call per
  // run), on nthr threads: the same operations per atom, the same values
  void update_eos_group(int n, int groupbit, int nthr) const;
  // Jaumann rate dS/dt of atom i for deviatoric stress s (eqs. 35-38
  // corrected) from its velocity gradient; zero for types without strength.
  void stress_rate(int i, const double *s, double *ds) const
  {
    const int t = atom->type[i];
    // a failed atom's S stays zero (check_failure zeroed it); S of a
    // damaged grady/kipp atom is (1 - D) times the intact one's: its rate
    // has the shear modulus (1 - D) G (the Jaumann rate is linear in S)
    const double d = avec->damage[i];
    if (strength[t] && d < 1.0)
      magi::jaumann_rate(avec->vgrad[i], s, gkdamage[t] ? (1.0 - d) * shear[t] : shear[t], ds);
    else
      for (int k = 0; k < 6; k++) ds[k] = 0.0;
  }
  // Plastic return of eq. (39) for atom i's material, adding to epsp.
  // dt: the step the trial stress was integrated over (rate-dependent yield)
  // Sets atom i's plastic strain rate to this return's increment of epsp
  // over dt: the integrator's last return of a step is the booked one (the
  // corrector's in the centred scheme), so the rate left is the step's.
  void plastic_return(int i, double *s, double &epsp, double dt) const
  {
    const magi::Strength *m = strength[atom->type[i]].get();
    const double before = epsp;
    if (avec->damage[i] >= 1.0) {
      // failed: no deviatoric stress, no plastic flow
      for (int k = 0; k < 6; k++) s[k] = 0.0;
    } else if (m && gkdamage[atom->type[i]] && avec->damage[i] > 0.0) {
      // the return of the intact stress S / (1 - D) to the yield surface
      const double f = 1.0 - avec->damage[i];
      for (int k = 0; k < 6; k++) s[k] /= f;
      m->plastic_return(s, epsp, dt, avec->e[i]);
      for (int k = 0; k < 6; k++) s[k] *= f;
    } else if (m)
      m->plastic_return(s, epsp, dt, avec->e[i]);
    avec->epspdot[i] = plastic_rate(epsp, before, dt);
  }
  // the plastic strain rate of a return that took epsp from before to after over dt
  static double plastic_rate(double after, double before, double dt)
  {
    return dt > 0.0 ? (after - before) / dt : 0.0;
  }
  // plastic_return(i, s[i], epsp[i], dt) for the atoms i < n whose mask
  // has groupbit, in passes over runs of one type (Strength::
  // plastic_return_n), on nthr threads; book false: epsp stays, only the
  // rate is set (the centred predictor's return). The same values.
  void plastic_return_group(int n, int groupbit, int nthr, double dt, bool book) const;
  // Failure and damage of atom i (pair_coeff failure, damage): an atom
  // whose EOS pressure is below its type's pmin fails; Johnson-Cook damage
  // grows by the plastic strain increment depsp of the step (dt) over the
  // fracture strain and fails the atom at 1; Grady-Kipp damage grows with
  // the flaws its tensile strain activates and scales its tension and S
  // by 1 - D (physics/damage.h). A failed atom (damage 1) has p >= 0
  // (update_eos) and S = 0 (stress_rate, plastic_return). The integrator
  // calls it on the predicted state of a step, after update_eos, with the
  // predictor's plastic increment: the state the next force sees. Damage
  // changing only there, never at the corrector, a continuation
  // (continuation.h) puts back a predicted state whose damage is the one
  // its force saw.
  void check_failure(int i, double depsp, double dt) const;
  // does any type have a failure floor or damage (the integrator skips check_failure if not)
  bool any_failure() const { return nfailure > 0; }
  // does atom i's EOS describe its state (a gas: e >= 0)?
  bool admissible(int i) const { return eos[atom->type[i]]->admissible(avec->rho[i], avec->e[i]); }

 private:
  std::vector<std::unique_ptr<magi::Eos>> eos;              // per type, 1..ntypes
  std::vector<std::unique_ptr<magi::Strength>> strength;    // nullptr = none
  std::vector<std::string> words;                           // pair_coeff words, for restart
  std::vector<double> htype;                                // pair_coeff h (0 = per-atom h)
  std::vector<double> hmin_type, hmax_type;                 // pair_coeff hmin, hmax (0 = none)
  std::vector<double> shear, strength_c2;                   // per type: G and 4G/3
  std::unique_ptr<bool[]> solid;                            // per type: strength[t] set
  std::vector<double> cv, troom;                            // per type; cv 0 = none
  std::vector<double> pmin_type;                            // failure pmin (< 0; 0 = none)
  // damage johnson/cook (nullptr = none), its reference rate and melting
  // temperature (tmelt 0: no temperature term)
  std::vector<std::unique_ptr<magi::JohnsonCookDamage>> jcdamage;
  std::vector<double> jc_epsdot0, jc_tmelt;
  // damage grady/kipp (nullptr = none), its crack speed and Young's modulus
  std::vector<std::unique_ptr<magi::GradyKippDamage>> gkdamage;
  std::vector<double> gk_cg, gk_young;
  int nstrength = 0, nfailure = 0;
  double support = 2.0;    // of the kernel, in units of h (cubic until set)
  AtomVecMagi *avec = nullptr;

  std::unique_ptr<magi::Eos> parse_eos(const std::vector<std::string> &args, size_t &k);
  std::unique_ptr<magi::Eos> parse_tillotson(const std::vector<std::string> &args, size_t &k);
  std::unique_ptr<magi::Strength> parse_strength(const std::vector<std::string> &args, size_t &k);
  double number(const std::vector<std::string> &args, size_t k, const std::string &what);
  void parse_thermal(const std::vector<std::string> &args, size_t &k, double &c, double &t0);
  void resolve_thermal(magi::Strength *model, bool given, double &c, double &t0);
  // the keywords that open a section of pair_coeff (material.cpp)
  static bool section(const std::string &word);
  // failure and damage (material_failure.cpp)
  double parse_failure(const std::vector<std::string> &args, size_t &k);
  void parse_damage(const std::vector<std::string> &args, size_t &k, std::unique_ptr<magi::JohnsonCookDamage> &jc,
                    std::unique_ptr<magi::GradyKippDamage> &gk, double &epsdot0, double &cg);
  void resolve_damage(int itype, magi::Eos *model_eos, magi::Strength *model,
                      std::unique_ptr<magi::JohnsonCookDamage> jc,
                      std::unique_ptr<magi::GradyKippDamage> gk, double epsdot0, double cg);
};

}    // namespace LAMMPS_NS

#endif
