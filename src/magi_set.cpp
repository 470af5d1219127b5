/* ----------------------------------------------------------------------
   MAGI-SPH: command magi/set
   magi/set style ID keyword value [keyword value ...]
     style = atom | type | group | region, as in the stock set command
     keyword = mass or any field component of atom_style magi
     value = number or v_name (atom-style variable)
------------------------------------------------------------------------- */

#include "magi_set.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "region.h"
#include "variable.h"

#include <cstring>
#include <set>
#include <string>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void MagiSet::command(int narg, char **arg)
{
  if (domain->box_exist == 0) error->all(FLERR, "magi/set command before simulation box is defined");
  if (atom->natoms == 0) error->all(FLERR, "magi/set command on system without atoms");
  auto avec = dynamic_cast<AtomVecMagi *>(atom->avec);
  if (!avec) error->all(FLERR, "magi/set requires atom_style magi, not {}", atom->get_style());
  if (narg < 4) utils::missing_cmd_args(FLERR, "magi/set", error);
  if ((narg - 2) % 2) error->all(FLERR, "magi/set: keyword {} has no value", arg[narg - 1]);

  // a keyword given twice would silently keep the last value: refused
  // before anything is set
  std::set<std::string> seen;
  for (int iarg = 2; iarg < narg; iarg += 2)
    if (!seen.insert(arg[iarg]).second) error->all(FLERR, "magi/set: {} given twice", arg[iarg]);

  const std::vector<int> chosen = select(arg[0], arg[1]);
  const int nlocal = atom->nlocal;

  if (comm->me == 0) utils::logmesg(lmp, "Setting atom_style magi values ...\n");

  double *varvalues = nullptr;
  for (int iarg = 2; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    const char *value = arg[iarg + 1];

    const AtomVecMagi::Field *field = nullptr;
    int col = -1;
    if (key != "mass" && !avec->find_component(key, field, col))
      error->all(FLERR, "magi/set: unknown keyword {}; valid keywords are mass, {}", key,
                 avec->component_names());

    // value: a constant, checked once for everybody, or an atom-style variable
    bool isvar = false;
    double constant = 0.0;
    if (utils::strmatch(value, "^v_")) {
      const int ivar = input->variable->find(value + 2);
      if (ivar < 0) error->all(FLERR, "magi/set: variable {} for keyword {} does not exist", value + 2, key);
      if (!input->variable->atomstyle(ivar))
        error->all(FLERR, "magi/set: variable {} for keyword {} is not atom-style", value + 2, key);
      memory->destroy(varvalues);
      memory->create(varvalues, nlocal > 0 ? nlocal : 1, "magi/set:varvalues");
      input->variable->compute_atom(ivar, 0, varvalues, 1, 0);
      isvar = true;
    } else {
      constant = utils::numeric(FLERR, value, false, lmp);
      const std::string why = AtomVecMagi::check_value(key, constant);
      if (!why.empty()) error->all(FLERR, "magi/set: {} = {} {}", key, value, why);
    }

    int count = 0;
    for (int i = 0; i < nlocal; ++i) {
      if (!chosen[i]) continue;
      const double v = isvar ? varvalues[i] : constant;
      if (isvar) {
        const std::string why = AtomVecMagi::check_value(key, v);
        if (!why.empty())
          error->one(FLERR, "magi/set: variable {} gives {} = {} for atom {}: {}", value + 2, key,
                     v, atom->tag[i], why);
      }
      if (key == "mass")
        atom->rmass[i] = v;
      else if (field->datatype == Atom::INT)
        (*static_cast<int **>(field->address))[i] = static_cast<int>(v);
      else if (col < 0)
        (*static_cast<double **>(field->address))[i] = v;
      else
        (*static_cast<double ***>(field->address))[i][col] = v;
      ++count;
    }

    int allcount = 0;
    MPI_Allreduce(&count, &allcount, 1, MPI_INT, MPI_SUM, world);
    if (comm->me == 0) utils::logmesg(lmp, "  {} settings made for {}\n", allcount, key);
  }
  memory->destroy(varvalues);
  // the values changed: a dump or write_dump before the next run must not
  // show per-atom computes from before them
  modify->clearstep_compute();
}

/* ----------------------------------------------------------------------
   flag owned atoms chosen by style and ID, as the stock set command does
------------------------------------------------------------------------- */

std::vector<int> MagiSet::select(const char *style, const char *id)
{
  const int nlocal = atom->nlocal;
  std::vector<int> chosen(nlocal, 0);

  if (strcmp(style, "atom") == 0) {
    if (atom->tag_enable == 0) error->all(FLERR, "magi/set atom requires atom IDs");
    bigint lo, hi;
    utils::bounds(FLERR, id, 1, MAXTAGINT, lo, hi, error);
    for (int i = 0; i < nlocal; ++i) chosen[i] = atom->tag[i] >= lo && atom->tag[i] <= hi;
  } else if (strcmp(style, "type") == 0) {
    int lo, hi;
    utils::bounds_typelabel(FLERR, id, 1, atom->ntypes, lo, hi, lmp, Atom::ATOM);
    for (int i = 0; i < nlocal; ++i) chosen[i] = atom->type[i] >= lo && atom->type[i] <= hi;
  } else if (strcmp(style, "group") == 0) {
    const int igroup = group->find(id);
    if (igroup < 0) error->all(FLERR, "magi/set: group {} does not exist", id);
    const int bit = group->bitmask[igroup];
    for (int i = 0; i < nlocal; ++i) chosen[i] = (atom->mask[i] & bit) != 0;
  } else if (strcmp(style, "region") == 0) {
    auto region = domain->get_region_by_id(id);
    if (!region) error->all(FLERR, "magi/set: region {} does not exist", id);
    region->prematch();
    for (int i = 0; i < nlocal; ++i)
      chosen[i] = region->match(atom->x[i][0], atom->x[i][1], atom->x[i][2]);
  } else {
    error->all(FLERR, "magi/set: unknown selection style {}; use atom, type, group or region", style);
  }
  return chosen;
}
