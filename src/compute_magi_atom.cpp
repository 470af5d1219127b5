/* ----------------------------------------------------------------------
   MAGI-SPH: compute magi/atom
   compute ID group magi/atom keyword [keyword ...]
     keyword = sigxx | sigyy | sigzz | sigxy | sigxz | sigyz | vonmises | temp
               | a field of atom_style magi (p, cs, epsp, epspdot, rho, e, sxx, ...)
   sigma = Cauchy stress -P I + S (tension positive)
   temp = troom + e / cv of the atom's type (pair_coeff thermal, or johnson/cook)
------------------------------------------------------------------------- */

#include "compute_magi_atom.h"

#include "atom.h"
#include "error.h"
#include "fix_magi_atom_fresh.h"
#include "force.h"
#include "material.h"
#include "memory.h"
#include "modify.h"
#include "pair_magi.h"
#include "update.h"

#include "physics/strength.h"

#include <map>

using namespace LAMMPS_NS;

namespace {

Fix *fresh_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixMagiAtomFresh(lmp, narg, arg);
}

constexpr const char *FRESH_STYLE = "MAGI/ATOM/FRESH";

}    // namespace

ComputeMagiAtom::ComputeMagiAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), vector(nullptr), array(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "compute magi/atom", error);
  auto avec = dynamic_cast<AtomVecMagi *>(atom->avec);
  if (!avec) error->all(FLERR, "compute magi/atom requires atom_style magi, not {}", atom->get_style());
  static const std::map<std::string, Quantity> derived = {
      {"sigxx", SIGXX}, {"sigyy", SIGYY}, {"sigzz", SIGZZ},      {"sigxy", SIGXY},
      {"sigxz", SIGXZ}, {"sigyz", SIGYZ}, {"vonmises", VONMISES}, {"temp", TEMP}};
  for (int iarg = 3; iarg < narg; iarg++) {
    auto it = derived.find(arg[iarg]);
    Column c{FIELD, nullptr, -1};
    if (it != derived.end())
      c.q = it->second;
    else if (!avec->find_component(arg[iarg], c.field, c.col))
      error->all(FLERR,
                 "compute magi/atom: unknown keyword {}; valid are sigxx, sigyy, sigzz, sigxy, sigxz, "
                 "sigyz, temp, vonmises and the fields of atom_style magi: {}",
                 arg[iarg], avec->component_names());
    if (c.q == TEMP) need_thermal = true;
    columns.push_back(c);
  }
  peratom_flag = 1;
  size_peratom_cols = columns.size() == 1 ? 0 : static_cast<int>(columns.size());
  create_attribute = 1;

  // the helper style is internal (upper case, as LAMMPS's STORE/ATOM), so
  // it is not registered with the plugin loader
  if (modify->fix_map->count(FRESH_STYLE) == 0) (*modify->fix_map)[FRESH_STYLE] = &fresh_creator;
  id_fresh = std::string(id) + "_MAGI_ATOM_FRESH";
  auto fix = dynamic_cast<FixMagiAtomFresh *>(
      modify->add_fix(fmt::format("{} all {}", id_fresh, FRESH_STYLE)));
  if (!fix) error->all(FLERR, "compute magi/atom {}: could not create its fix {}", id, id_fresh);
  fix->owner = this;
  fix->on_stale = [this]() { mark_stale(); };
}

ComputeMagiAtom::~ComputeMagiAtom()
{
  if (copymode) return;
  // LAMMPS deletes all fixes before all computes when it ends; an uncompute
  // finds the helper fix still there
  if (modify->get_fix_by_id(id_fresh)) modify->delete_fix(id_fresh);
  memory->destroy(vector);
  memory->destroy(array);
}

void ComputeMagiAtom::init()
{
  if (!dynamic_cast<AtomVecMagi *>(atom->avec))
    error->all(FLERR, "compute magi/atom requires atom_style magi, not {}", atom->get_style());
  auto fix = dynamic_cast<FixMagiAtomFresh *>(modify->get_fix_by_id(id_fresh));
  if (!fix || fix->owner != this)
    error->all(FLERR, "compute magi/atom {}: its fix {} was deleted; without it dumps can show stale values",
               id, id_fresh);
  if (need_thermal) thermal_materials(true);
}

/* ----------------------------------------------------------------------
   the materials whose cv and troom give temp. Every type with atoms in the
   group must have them (all_types, at init: checked over all ranks), not
   a silent T = troom or 0; between init and an output atoms can be created,
   so each output checks its own atoms again.
------------------------------------------------------------------------- */

const MagiMaterials *ComputeMagiAtom::thermal_materials(bool all_types)
{
  auto pair = dynamic_cast<PairMagi *>(force->pair_match("magi", 1, 0));
  if (!pair)
    error->all(FLERR, "compute magi/atom temp needs pair_style magi: cv and troom are pair_coeff constants");
  const MagiMaterials &mat = pair->materials();
  if (!all_types) return &mat;
  const int ntypes = atom->ntypes;
  std::vector<int> seen(ntypes + 1, 0), any(ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) seen[atom->type[i]] = 1;
  MPI_Allreduce(seen.data(), any.data(), ntypes + 1, MPI_INT, MPI_MAX, world);
  for (int t = 1; t <= ntypes; t++)
    if (any[t] && (!mat.defined(t) || !mat.has_thermal(t)))
      error->all(FLERR,
                 "compute magi/atom temp: atom type {} has no cv: add thermal cv C troom T0 to its "
                 "pair_coeff",
                 t);
  return &mat;
}

void ComputeMagiAtom::mark_stale()
{
  invoked_flag &= ~Compute::INVOKED_PERATOM;
  invoked_peratom = -1;
}

void ComputeMagiAtom::set_arrays(int)
{
  // atoms created by create_atoms, read_data or read_dump have no value yet
  mark_stale();
}

double ComputeMagiAtom::value(int i, const Column &c) const
{
  const auto avec = static_cast<AtomVecMagi *>(atom->avec);
  const double *s = avec->s[i];
  switch (c.q) {
    case FIELD:
      if (c.field->datatype == Atom::INT) return (*static_cast<int **>(c.field->address))[i];
      if (c.col < 0) return (*static_cast<double **>(c.field->address))[i];
      return (*static_cast<double ***>(c.field->address))[i][c.col];
    case SIGXX: return -avec->p[i] + s[0];
    case SIGYY: return -avec->p[i] + s[1];
    case SIGZZ: return -avec->p[i] + s[2];
    case SIGXY: return s[3];
    case SIGXZ: return s[4];
    case SIGYZ: return s[5];
    case VONMISES: return magi::von_mises(s);
    case TEMP: {
      const int t = atom->type[i];
      if (!materials->defined(t) || !materials->has_thermal(t))
        error->one(FLERR,
                   "compute magi/atom temp: atom {} of type {} has no cv: add thermal cv C troom T0 to "
                   "its pair_coeff",
                   atom->tag[i], t);
      return materials->temperature(t, avec->e[i]);
    }
  }
  return 0.0;
}

void ComputeMagiAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    if (size_peratom_cols == 0) {
      memory->destroy(vector);
      memory->create(vector, nmax, "magi/atom:vector");
      vector_atom = vector;
    } else {
      memory->destroy(array);
      memory->create(array, nmax, size_peratom_cols, "magi/atom:array");
      array_atom = array;
    }
  }
  if (need_thermal) materials = thermal_materials(false);
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    const bool in = mask[i] & groupbit;
    if (size_peratom_cols == 0)
      vector[i] = in ? value(i, columns[0]) : 0.0;
    else
      for (size_t c = 0; c < columns.size(); c++) array[i][c] = in ? value(i, columns[c]) : 0.0;
  }
}

double ComputeMagiAtom::memory_usage()
{
  return static_cast<double>(nmax) * (size_peratom_cols ? size_peratom_cols : 1) * sizeof(double);
}
