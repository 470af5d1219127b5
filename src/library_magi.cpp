/* ----------------------------------------------------------------------
   MAGI-SPH: C entry points of the plugin, for the magisph Python package
------------------------------------------------------------------------- */

#include "library_magi.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "error.h"
#include "lammps.h"

#include <string>

using namespace LAMMPS_NS;

static AtomVecMagi *magi_avec(void *handle)
{
  if (!handle) return nullptr;
  auto lmp = static_cast<LAMMPS *>(handle);
  return lmp->atom ? dynamic_cast<AtomVecMagi *>(lmp->atom->avec) : nullptr;
}

void *magi_extract_atom(void *handle, const char *name, int *datatype, int *cols)
{
  *cols = 0;
  *datatype = -1;
  auto avec = magi_avec(handle);
  if (!avec || !name) return nullptr;
  const AtomVecMagi::Field *f = avec->find_field(name);
  if (!f) return nullptr;
  *datatype = (f->datatype == Atom::INT) ? 1 : 0;
  *cols = f->cols ? f->cols : 1;
  if (f->datatype == Atom::INT) return *static_cast<int **>(f->address);
  if (f->cols == 0) return *static_cast<double **>(f->address);
  double **array = *static_cast<double ***>(f->address);
  return array ? array[0] : nullptr;
}

const char *magi_field_names(void *handle)
{
  static thread_local std::string names;
  names.clear();
  auto avec = magi_avec(handle);
  if (avec)
    for (const auto &f : avec->field_table()) names += (names.empty() ? "" : ",") + f.name;
  return names.c_str();
}

int magi_last_error_length(void *handle)
{
  if (!handle) return 0;
  auto lmp = static_cast<LAMMPS *>(handle);
  return lmp->error ? static_cast<int>(lmp->error->get_last_error().size()) : 0;
}
