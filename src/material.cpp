/* ----------------------------------------------------------------------
   MAGI-SPH: the per-type material table (see material.h).
------------------------------------------------------------------------- */

#include "material.h"

#include "comm.h"
#include "error.h"
#include "physics/tillotson.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void MagiMaterials::allocate(int ntypes)
{
  eos.resize(ntypes + 1);
  strength.resize(ntypes + 1);
  words.resize(ntypes + 1);
  htype.resize(ntypes + 1, 0.0);
  hmin_type.resize(ntypes + 1, 0.0);
  hmax_type.resize(ntypes + 1, 0.0);
  cv.resize(ntypes + 1, 0.0);
  troom.resize(ntypes + 1, 0.0);
  pmin_type.resize(ntypes + 1, 0.0);
  jcdamage.resize(ntypes + 1);
  jc_epsdot0.resize(ntypes + 1, 0.0);
  jc_tmelt.resize(ntypes + 1, 0.0);
  gkdamage.resize(ntypes + 1);
  gk_cg.resize(ntypes + 1, 0.0);
  gk_young.resize(ntypes + 1, 0.0);
}

double MagiMaterials::number(const std::vector<std::string> &args, size_t k, const std::string &what)
{
  if (k >= args.size()) error->all(FLERR, "pair_coeff magi: missing value for {}", what);
  return utils::numeric(FLERR, args[k], false, lmp);
}

// a keyword or parameter given twice would silently keep the last value
static void once(Error *error, std::set<std::string> &seen, const std::string &what)
{
  if (!seen.insert(what).second) error->all(FLERR, "pair_coeff magi: {} given twice", what);
}

// a constant derived from the inputs that overflows makes every pressure
// inf or NaN at the first step: refused here, naming the inputs
static void finite(Error *error, double v, const std::string &what)
{
  if (!std::isfinite(v)) error->all(FLERR, "pair_coeff magi: {} overflows", what);
}

static double positive(Error *error, double v, const std::string &what)
{
  if (!(v > 0.0)) error->all(FLERR, "pair_coeff magi: {} = {} must be > 0", what, v);
  return v;
}

// the hyphenated EOS and strength names before they took LAMMPS's slashes
// (as in sph/idealgas): input refuses them with the new name; restart files
// written before the rename store them, and they read as the new names
static const std::map<std::string, std::string> &renamed_styles()
{
  static const std::map<std::string, std::string> names = {{"ideal-gas", "ideal/gas"},
                                                           {"mie-gruneisen", "mie/gruneisen"},
                                                           {"elastic-plastic", "elastic/plastic"},
                                                           {"johnson-cook", "johnson/cook"}};
  return names;
}

static void refuse_renamed(Error *error, const std::string &what, const std::string &style)
{
  const auto it = renamed_styles().find(style);
  if (it != renamed_styles().end())
    error->all(FLERR, "pair_coeff magi: {} {} was renamed {}", what, style, it->second);
}

// the keywords that open a section of pair_coeff: the parameters of an eos
// or strength style run up to the next one
bool MagiMaterials::section(const std::string &word)
{
  return word == "h" || word == "hmin" || word == "hmax" || word == "eos" || word == "strength" ||
      word == "thermal" || word == "failure" || word == "damage";
}

// the johnson/cook parameters that the thermal keyword can give instead
static bool thermal_word(const std::string &word)
{
  return word == "cv" || word == "troom";
}

/* ----------------------------------------------------------------------
   [h value] eos STYLE args [strength STYLE args] [thermal cv C troom T0],
   in any order
------------------------------------------------------------------------- */

void MagiMaterials::parse(int itype, const std::vector<std::string> &args)
{
  std::unique_ptr<magi::Eos> neweos;
  std::unique_ptr<magi::Strength> newstrength;
  double hval = 0.0, hminval = 0.0, hmaxval = 0.0;
  double cvval = 0.0, t0 = 0.0, pminval = 0.0, epsdot0 = 0.0, cg = 0.0;
  std::unique_ptr<magi::JohnsonCookDamage> newdamage;
  std::unique_ptr<magi::GradyKippDamage> newgk;

  std::set<std::string> seen;
  size_t k = 0;
  while (k < args.size()) {
    const std::string &key = args[k];
    if (section(key)) once(error, seen, key);
    if (key == "h") {
      hval = positive(error, number(args, k + 1, "h"), "h");
      // as the setup check of the atoms' own h (the neighbor cutoff)
      const double sh = support * hval;
      if (!std::isfinite(sh * sh))
        error->all(FLERR, "pair_coeff magi: h = {}: its kernel support ({}h)^2 overflows", args[k + 1], support);
      k += 2;
    } else if (key == "hmin" || key == "hmax") {
      (key == "hmin" ? hminval : hmaxval) = positive(error, number(args, k + 1, key), key);
      k += 2;
    } else if (key == "eos") {
      neweos = parse_eos(args, k);
    } else if (key == "strength") {
      newstrength = parse_strength(args, k);
    } else if (key == "thermal") {
      parse_thermal(args, k, cvval, t0);
    } else if (key == "failure") {
      pminval = parse_failure(args, k);
    } else if (key == "damage") {
      parse_damage(args, k, newdamage, newgk, epsdot0, cg);
    } else {
      error->all(FLERR,
                 "pair_coeff magi: unknown keyword {}; valid keywords are h, hmin, hmax, eos, strength, thermal, "
                 "failure, damage",
                 key);
    }
  }
  // the form, as "missing argument(s)" alone does not say what is missing
  if (!neweos)
    error->all(FLERR, "pair_coeff magi: no eos given: "
                      "pair_coeff I I [h H] eos STYLE ARGS [strength STYLE ARGS] [thermal cv C troom T0]");
  resolve_thermal(newstrength.get(), seen.count("thermal") > 0, cvval, t0);
  // a gas has no tension: a floor on it would never act
  if (pminval < 0.0 && dynamic_cast<magi::IdealGasEos *>(neweos.get()))
    error->all(FLERR, "pair_coeff magi: failure pmin with eos ideal/gas: a gas has no tension to fail in");
  pmin_type[itype] = pminval;
  resolve_damage(itype, neweos.get(), newstrength.get(), std::move(newdamage), std::move(newgk), epsdot0, cg);

  eos[itype] = std::move(neweos);
  cv[itype] = cvval;
  troom[itype] = t0;
  strength[itype] = std::move(newstrength);
  htype[itype] = hval;
  if (hminval > 0.0 && hmaxval > 0.0 && !(hminval < hmaxval))
    error->all(FLERR, "pair_coeff magi: hmin {} must be below hmax {}", hminval, hmaxval);
  const double shmax = support * hmaxval;
  if (!std::isfinite(shmax * shmax))
    error->all(FLERR, "pair_coeff magi: hmax = {}: its kernel support ({} hmax)^2 overflows", hmaxval, support);
  hmin_type[itype] = hminval;
  hmax_type[itype] = hmaxval;
  std::string joined;
  for (const auto &a : args) joined += (joined.empty() ? "" : " ") + a;
  words[itype] = joined;
}

/* ----------------------------------------------------------------------
   eos ideal/gas gamma | mie/gruneisen rho0 R c0 C s S gamma G | linear rho0 R c0 C |
       tillotson ... (parse_tillotson)
   k: at "eos" on entry, after the EOS's words on return
------------------------------------------------------------------------- */

std::unique_ptr<magi::Eos> MagiMaterials::parse_eos(const std::vector<std::string> &args, size_t &k)
{
  if (k + 1 >= args.size()) error->all(FLERR, "pair_coeff magi: eos needs a style");
  const std::string style = args[k + 1];
  refuse_renamed(error, "eos", style);
  k += 2;
  if (style == "ideal/gas") {
    const double gamma = number(args, k, "ideal/gas gamma");
    if (!(gamma > 1.0)) error->all(FLERR, "pair_coeff magi: ideal/gas gamma = {} must be > 1", gamma);
    // c^2 = gamma (gamma - 1) e
    finite(error, gamma * (gamma - 1.0),
           fmt::format("eos ideal/gas gamma (gamma - 1) with gamma {:.6g}", gamma));
    k += 1;
    return std::make_unique<magi::IdealGasEos>(gamma);
  }
  if (style == "tillotson") return parse_tillotson(args, k);
  if (style != "mie/gruneisen" && style != "linear")
    error->all(FLERR, "pair_coeff magi: unknown eos {}; available: ideal/gas, mie/gruneisen, linear, tillotson",
               style);
  const bool mg = style == "mie/gruneisen";
  double rho0 = -1, c0 = -1, s = -1, gamma = -1;
  std::set<std::string> seen;
  while (k < args.size() && !section(args[k])) {
    const std::string &p = args[k];
    if (p == "rho0" || p == "c0" || (mg && (p == "s" || p == "gamma")))
      once(error, seen, "eos " + style + " " + p);
    if (p == "rho0")
      rho0 = positive(error, number(args, k + 1, "rho0"), "rho0");
    else if (p == "c0")
      c0 = positive(error, number(args, k + 1, "c0"), "c0");
    else if (mg && p == "s") {
      s = number(args, k + 1, "s");
      if (s < 0.0) error->all(FLERR, "pair_coeff magi: mie/gruneisen s = {} must be >= 0", s);
    } else if (mg && p == "gamma") {
      gamma = number(args, k + 1, "gamma");
      if (gamma < 0.0) error->all(FLERR, "pair_coeff magi: mie/gruneisen gamma = {} must be >= 0", gamma);
    } else
      error->all(FLERR, "pair_coeff magi: unknown {} parameter {}; expected {}", style, p,
                 mg ? "rho0, c0, s, gamma" : "rho0, c0");
    k += 2;
  }
  if (rho0 < 0) error->all(FLERR, "pair_coeff magi: eos {} needs rho0", style);
  if (c0 < 0) error->all(FLERR, "pair_coeff magi: eos {} needs c0", style);
  // the bulk modulus rho0 c0^2 (linear: c0^2 times rho - rho0)
  finite(error, c0 * c0, fmt::format("eos {} c0^2 = {:.6g}^2", style, c0));
  finite(error, rho0 * c0 * c0, fmt::format("eos {} rho0 c0^2 = {:.6g} * {:.6g}^2", style, rho0, c0));
  if (!mg) return std::make_unique<magi::LinearEos>(rho0, c0);
  if (s < 0) error->all(FLERR, "pair_coeff magi: eos mie/gruneisen needs s");
  if (gamma < 0) error->all(FLERR, "pair_coeff magi: eos mie/gruneisen needs gamma");
  // the Hugoniot's coefficients (eos.h) and the thermal term
  const double a0 = rho0 * c0 * c0, sm1 = s - 1.0;
  finite(error, std::fabs(a0 * (1.0 + 2.0 * sm1)) + std::fabs(a0 * (2.0 * sm1 + 3.0 * sm1 * sm1)),
         fmt::format("eos mie/gruneisen s = {:.6g}: rho0 c0^2 (s - 1)^2", s));
  finite(error, gamma * rho0, fmt::format("eos mie/gruneisen gamma rho0 = {:.6g} * {:.6g}", gamma, rho0));
  return std::make_unique<magi::MieGruneisenEos>(rho0, c0, s, gamma);
}

/* ----------------------------------------------------------------------
   eos tillotson rho0 R A A B B a a b b E0 E alpha AL beta BE Eiv E1 Ecv E2,
   the keys in any order, each required once (tillotson.h)
   k: after the style on entry, after the EOS's words on return
------------------------------------------------------------------------- */

std::unique_ptr<magi::Eos> MagiMaterials::parse_tillotson(const std::vector<std::string> &args, size_t &k)
{
  static const char *keys[] = {"rho0", "A", "B", "a", "b", "E0", "alpha", "beta", "Eiv", "Ecv"};
  std::map<std::string, double> v;
  while (k < args.size() && !section(args[k])) {
    const std::string &p = args[k];
    if (std::find(std::begin(keys), std::end(keys), p) == std::end(keys))
      error->all(FLERR, "pair_coeff magi: unknown tillotson parameter {}; expected rho0, A, B, a, b, E0, alpha, "
                 "beta, Eiv, Ecv", p);
    if (v.count(p)) error->all(FLERR, "pair_coeff magi: eos tillotson {} given twice", p);
    v[p] = number(args, k + 1, "tillotson " + p);
    if (!std::isfinite(v[p])) error->all(FLERR, "pair_coeff magi: tillotson {} = {} is not finite", p, v[p]);
    k += 2;
  }
  for (const char *key : keys)
    if (!v.count(key)) error->all(FLERR, "pair_coeff magi: eos tillotson needs {}", key);
  for (const char *key : {"rho0", "A", "E0", "Eiv"}) positive(error, v[key], std::string("tillotson ") + key);
  for (const char *key : {"B", "a", "b", "alpha", "beta"})
    if (v[key] < 0.0) error->all(FLERR, "pair_coeff magi: tillotson {} = {} must be >= 0", key, v[key]);
  if (!(v["Ecv"] > v["Eiv"]))
    error->all(FLERR, "pair_coeff magi: tillotson Ecv = {} must be above Eiv = {}", v["Ecv"], v["Eiv"]);
  // A/rho0: the reference sound speed squared (and its floor)
  finite(error, v["A"] / v["rho0"], fmt::format("eos tillotson A/rho0 = {:.6g}/{:.6g}", v["A"], v["rho0"]));
  return std::make_unique<magi::TillotsonEos>(v["rho0"], v["A"], v["B"], v["a"], v["b"], v["E0"], v["alpha"],
                                              v["beta"], v["Eiv"], v["Ecv"]);
}

/* ----------------------------------------------------------------------
   strength none | elastic shear G | elastic/plastic shear G yield Y |
            johnson/cook shear G a A b B n N c C m M tmelt TM troom TR cv CV epsdot0 E0
   k: at "strength" on entry, after the model's words on return
------------------------------------------------------------------------- */

std::unique_ptr<magi::Strength> MagiMaterials::parse_strength(const std::vector<std::string> &args,
                                                              size_t &k)
{
  if (k + 1 >= args.size()) error->all(FLERR, "pair_coeff magi: strength needs a style");
  const std::string style = args[k + 1];
  refuse_renamed(error, "strength", style);
  k += 2;
  auto more = [&]() { return k < args.size() && !section(args[k]); };
  if (style == "none") return nullptr;
  if (style == "elastic" || style == "elastic/plastic") {
    const bool plastic = style == "elastic/plastic";
    double shear = -1, yield = -1;
    std::set<std::string> seen;
    while (more()) {
      const std::string &p = args[k];
      if (p == "shear" || (plastic && p == "yield"))
        once(error, seen, "strength " + style + " " + p);
      if (p == "shear")
        shear = positive(error, number(args, k + 1, "shear"), "shear");
      else if (plastic && p == "yield")
        yield = positive(error, number(args, k + 1, "yield"), "yield");
      else
        error->all(FLERR, "pair_coeff magi: unknown {} parameter {}; expected {}", style, p,
                   plastic ? "shear, yield" : "shear");
      k += 2;
    }
    if (shear < 0) error->all(FLERR, "pair_coeff magi: strength {} needs shear", style);
    finite(error, 4.0 * shear / 3.0,
           fmt::format("strength {} 4 shear/3 with shear {:.6g}", style, shear));
    if (!plastic) return std::make_unique<magi::ElasticStrength>(shear);
    if (yield < 0) error->all(FLERR, "pair_coeff magi: strength elastic/plastic needs yield");
    return std::make_unique<magi::ElasticPlasticStrength>(shear, yield);
  }
  if (style != "johnson/cook")
    error->all(FLERR,
               "pair_coeff magi: unknown strength {}; available: none, elastic, elastic/plastic, "
               "johnson/cook",
               style);
  // every parameter named, none defaulted: their units are the run's
  static const char *names[] = {"shear", "a", "b", "n", "c", "m", "tmelt", "troom", "cv", "epsdot0"};
  std::map<std::string, double> v;
  while (more()) {
    const std::string &p = args[k];
    if (std::find(std::begin(names), std::end(names), p) == std::end(names))
      error->all(FLERR,
                 "pair_coeff magi: unknown johnson/cook parameter {}; expected shear, a, b, n, c, m, "
                 "tmelt, troom, cv, epsdot0",
                 p);
    if (v.count(p)) error->all(FLERR, "pair_coeff magi: strength johnson/cook {} given twice", p);
    v[p] = number(args, k + 1, p);
    k += 2;
  }
  for (const char *name : names)
    if (!v.count(name) && !thermal_word(name))
      error->all(FLERR, "pair_coeff magi: strength johnson/cook needs {}", name);
  // cv and troom may come from the thermal keyword instead: resolve_thermal
  for (const char *name : {"cv", "troom"})
    if (!v.count(name)) v[name] = std::nan("");
  for (const char *name : {"shear", "a", "n", "m", "epsdot0"}) positive(error, v[name], name);
  finite(error, 4.0 * v["shear"] / 3.0,
         fmt::format("strength johnson/cook 4 shear/3 with shear {:.6g}", v["shear"]));
  if (v["b"] < 0.0) error->all(FLERR, "pair_coeff magi: johnson/cook b = {} must be >= 0", v["b"]);
  if (v["c"] < 0.0) error->all(FLERR, "pair_coeff magi: johnson/cook c = {} must be >= 0", v["c"]);
  return std::make_unique<magi::JohnsonCookStrength>(v["shear"], v["a"], v["b"], v["n"], v["c"], v["m"],
                                                     v["tmelt"], v["troom"], v["cv"], v["epsdot0"]);
}

/* ----------------------------------------------------------------------
   thermal cv C troom T0: the specific heat capacity (energy per mass and
   temperature) and the temperature at e = 0, both needed
   k: at "thermal" on entry, after its words on return
------------------------------------------------------------------------- */

void MagiMaterials::parse_thermal(const std::vector<std::string> &args, size_t &k, double &c,
                                  double &t0)
{
  k += 1;
  bool has_cv = false, has_t0 = false;
  while (k < args.size() && !section(args[k])) {
    const std::string &p = args[k];
    if ((p == "cv" && has_cv) || (p == "troom" && has_t0))
      error->all(FLERR, "pair_coeff magi: thermal {} given twice", p);
    if (p == "cv") {
      c = positive(error, number(args, k + 1, "thermal cv"), "thermal cv");
      has_cv = true;
    } else if (p == "troom") {
      t0 = number(args, k + 1, "thermal troom");
      if (!std::isfinite(t0)) error->all(FLERR, "pair_coeff magi: thermal troom = {} must be finite", t0);
      has_t0 = true;
    } else {
      error->all(FLERR, "pair_coeff magi: unknown thermal parameter {}; expected cv, troom", p);
    }
    k += 2;
  }
  if (!has_cv) error->all(FLERR, "pair_coeff magi: thermal needs cv: thermal cv C troom T0");
  if (!has_t0) error->all(FLERR, "pair_coeff magi: thermal needs troom: thermal cv C troom T0");
}

/* ----------------------------------------------------------------------
   one source for the thermal constants of a type: Johnson-Cook's thermal
   softening and the temperature output use the same cv and troom. They
   come from thermal, or from johnson/cook's own cv and troom (the form of
   inputs and restart files written before thermal existed); given in both,
   they are refused, whatever the values, so that no run has two.
   given: thermal was given with (c, t0); on return (c, t0) are the type's
   constants (c = 0: none)
------------------------------------------------------------------------- */

void MagiMaterials::resolve_thermal(magi::Strength *model, bool given, double &c, double &t0)
{
  auto *jc = dynamic_cast<magi::JohnsonCookStrength *>(model);
  if (!given) c = t0 = 0.0;
  if (!jc) return;
  for (const auto &[name, value] : {std::pair<const char *, double>{"cv", jc->cv}, {"troom", jc->troom}}) {
    if (given && !std::isnan(value))
      error->all(FLERR, "pair_coeff magi: {} given twice, in johnson/cook and in thermal; give it once", name);
    if (!given && std::isnan(value))
      error->all(FLERR, "pair_coeff magi: strength johnson/cook needs {} (or thermal cv C troom T0)", name);
  }
  if (given) {
    jc->cv = c;
    jc->troom = t0;
  } else {
    c = positive(error, jc->cv, "cv");
    t0 = jc->troom;
  }
  if (jc->tmelt <= jc->troom)
    error->all(FLERR, "pair_coeff magi: johnson/cook tmelt = {} must be above troom = {}", jc->tmelt,
               jc->troom);
}

/* ---------------------------------------------------------------------- */

void MagiMaterials::init()
{
  avec = dynamic_cast<AtomVecMagi *>(atom->avec);
  const int ntypes = atom->ntypes;
  allocate(ntypes);
  std::vector<bigint> count(ntypes + 1, 0), total(ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++) count[atom->type[i]]++;
  MPI_Allreduce(count.data(), total.data(), ntypes + 1, MPI_LMP_BIGINT, MPI_SUM, world);
  for (int t = 1; t <= ntypes; t++)
    if (total[t] > 0 && !eos[t])
      error->all(FLERR, "pair_style magi: atom type {} has {} atoms but no pair_coeff material", t, total[t]);
  nstrength = 0;
  nfailure = 0;
  for (int t = 1; t <= ntypes; t++)
    if (eos[t] && (pmin_type[t] < 0.0 || jcdamage[t] || gkdamage[t])) nfailure++;
  shear.assign(ntypes + 1, 0.0);
  strength_c2.assign(ntypes + 1, 0.0);
  solid = std::make_unique<bool[]>(ntypes + 1);
  for (int t = 1; t <= ntypes; t++)
    if (strength[t]) {
      solid[t] = true;
      nstrength++;
      shear[t] = strength[t]->shear_modulus();
      strength_c2[t] = 4.0 * shear[t] / 3.0;
    }
}

/* ---------------------------------------------------------------------- */

// the first int of a material table that atom restart records with damage
// follow (an older table began with type 1's word count, >= -1)
static constexpr int RESTART_TAG_DAMAGE = -2;

namespace {
// f(lo, hi) over the atoms [0, n) in chunks of CHUNK, the chunks on nthr
// threads; a run of one type ends at a chunk's end
constexpr int CHUNK = 1024;
template <class F> void for_chunks(int n, int nthr, F &&f)
{
  const int nchunk = (n + CHUNK - 1) / CHUNK;
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthr) schedule(static) if (nthr > 1)
#endif
  for (int ch = 0; ch < nchunk; ch++) f(ch * CHUNK, std::min(n, (ch + 1) * CHUNK));
}
}    // namespace

/* ----------------------------------------------------------------------
   update_eos in passes: per run of consecutive atoms of one type in the
   group, the EOS over the run, the solids' sound speed, the damaged
   tension (update_eos's steps, in its order for each atom)
------------------------------------------------------------------------- */

void MagiMaterials::update_eos_group(int n, int groupbit, int nthr) const
{
  const int *type = atom->type, *mask = atom->mask;
  const double *rho = avec->rho, *e = avec->e, *damage = avec->damage;
  double *p = avec->p, *c = avec->cs;
  for_chunks(n, nthr, [&](int lo, int hi) {
    for (int a = lo; a < hi;) {
      if (!(mask[a] & groupbit)) {
        a++;
        continue;
      }
      const int t = type[a];
      int b = a + 1;
      while (b < hi && type[b] == t && (mask[b] & groupbit)) b++;
      eos[t]->evaluate_n(b - a, rho + a, e + a, p + a, c + a);
      if (strength[t]) {
        const double sc2 = strength_c2[t];
        for (int i = a; i < b; i++) c[i] = std::sqrt(c[i] * c[i] + sc2 / rho[i]);
      }
      const bool gk = gkdamage[t] != nullptr;
      for (int i = a; i < b; i++) p[i] = damaged_pressure(p[i], damage[i], gk);
      a = b;
    }
  });
}

/* ----------------------------------------------------------------------
   plastic_return in passes: per run of consecutive undamaged atoms of one
   type in the group, the model's return over the run, then the rates; a
   damaged atom, or one without strength, takes plastic_return(i) alone
------------------------------------------------------------------------- */

void MagiMaterials::plastic_return_group(int n, int groupbit, int nthr, double dt, bool book) const
{
  const int *type = atom->type, *mask = atom->mask;
  const double *e = avec->e, *damage = avec->damage;
  double *epsp = avec->epsp, *rate = avec->epspdot;
  double *s = n ? avec->s[0] : nullptr;
  for_chunks(n, nthr, [&](int lo, int hi) {
    double before[CHUNK], after[CHUNK];
    for (int a = lo; a < hi;) {
      if (!(mask[a] & groupbit)) {
        a++;
        continue;
      }
      const int t = type[a];
      const magi::Strength *m = strength[t].get();
      if (!m || damage[a] != 0.0) {
        double scratch = epsp[a];
        plastic_return(a, s + 6 * a, book ? epsp[a] : scratch, dt);
        a++;
        continue;
      }
      int b = a + 1;
      while (b < hi && type[b] == t && (mask[b] & groupbit) && damage[b] == 0.0) b++;
      const int nr = b - a;
      for (int k = 0; k < nr; k++) before[k] = after[k] = epsp[a + k];
      m->plastic_return_n(nr, s + 6 * a, after, e + a, dt);
      if (book)
        for (int k = 0; k < nr; k++) epsp[a + k] = after[k];
      for (int k = 0; k < nr; k++) rate[a + k] = plastic_rate(after[k], before[k], dt);
      a = b;
    }
  });
}

/* ---------------------------------------------------------------------- */

void MagiMaterials::write_restart(FILE *fp) const
{
  const int tag = RESTART_TAG_DAMAGE;
  fwrite(&tag, sizeof(int), 1, fp);
  for (int t = 1; t < static_cast<int>(eos.size()); t++) {
    const int len = eos[t] ? static_cast<int>(words[t].size()) : -1;
    fwrite(&len, sizeof(int), 1, fp);
    if (len > 0) fwrite(words[t].data(), 1, len, fp);
  }
}

void MagiMaterials::read_restart(FILE *fp)
{
  allocate(atom->ntypes);
  int first = 0;
  if (comm->me == 0) utils::sfread(FLERR, &first, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&first, 1, MPI_INT, 0, world);
  const bool tagged = first == RESTART_TAG_DAMAGE;
  // a file written before damage existed: its atoms have no damage field
  if (auto *av = dynamic_cast<AtomVecMagi *>(atom->avec)) av->restart_without_damage = !tagged;
  for (int t = 1; t <= atom->ntypes; t++) {
    int len = first;
    if (tagged || t > 1) {
      if (comm->me == 0) utils::sfread(FLERR, &len, sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&len, 1, MPI_INT, 0, world);
    }
    if (len < 0) continue;
    std::string text(len, ' ');
    if (comm->me == 0 && len > 0) utils::sfread(FLERR, text.data(), 1, len, fp, nullptr, error);
    MPI_Bcast(text.data(), len, MPI_CHAR, 0, world);
    // a restart of the hyphenated names (before the rename) reads as the new ones
    auto words = utils::split_words(text);
    for (auto &w : words) {
      const auto it = renamed_styles().find(w);
      if (it != renamed_styles().end()) w = it->second;
    }
    parse(t, words);
  }
}

/* ---------------------------------------------------------------------- */

std::string MagiMaterials::describe() const
{
  std::string out;
  for (int t = 1; t < static_cast<int>(eos.size()); t++) {
    if (!eos[t]) continue;
    out += fmt::format("  type {}: eos {}, strength {}{}{}{}{}{}{}\n", t, eos[t]->describe(),
                       strength[t] ? strength[t]->describe() : "none",
                       htype[t] > 0.0 ? fmt::format(", h {}", htype[t]) : "",
                       hmin_type[t] > 0.0 ? fmt::format(", hmin {}", hmin_type[t]) : "",
                       hmax_type[t] > 0.0 ? fmt::format(", hmax {}", hmax_type[t]) : "",
                       cv[t] > 0.0 ? fmt::format(", thermal cv {} troom {}", cv[t], troom[t]) : "",
                       pmin_type[t] < 0.0 ? fmt::format(", failure pmin {}", pmin_type[t]) : "",
                       jcdamage[t] ? ", damage " + jcdamage[t]->describe()
                                   : gkdamage[t] ? fmt::format(", damage {} cg {}", gkdamage[t]->describe(), gk_cg[t])
                                                 : "");
  }
  return out;
}
