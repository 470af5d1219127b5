/* ----------------------------------------------------------------------
   MAGI-SPH: compute magi/atom
   compute ID group magi/atom keyword [keyword ...]
     keyword = sigxx | sigyy | sigzz | sigxy | sigxz | sigyz | vonmises
               | a field of atom_style magi (p, cs, epsp, rho, e, sxx, ...)
   sigma = Cauchy stress -P I + S (tension positive)
------------------------------------------------------------------------- */

#include "compute_magi_atom.h"

#include "atom.h"
#include "error.h"
#include "fix_magi_atom_fresh.h"
#include "memory.h"
#include "modify.h"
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
      {"sigxz", SIGXZ}, {"sigyz", SIGYZ}, {"vonmises", VONMISES}};
  for (int iarg = 3; iarg < narg; iarg++) {
    auto it = derived.find(arg[iarg]);
    Column c{FIELD, nullptr, -1};
    if (it != derived.end())
      c.q = it->second;
    else if (!avec->find_component(arg[iarg], c.field, c.col))
      error->all(FLERR,
                 "compute magi/atom: unknown keyword {}; valid are sigxx, sigyy, sigzz, sigxy, sigxz, "
                 "sigyz, vonmises and the fields of atom_style magi: {}",
                 arg[iarg], avec->component_names());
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
