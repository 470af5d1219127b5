/* ----------------------------------------------------------------------
   MAGI-SPH: plugin entry point. Registers every style of the plugin with
   a LAMMPS instance, and nothing else.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "input.h"
#include "lammps.h"
#include "magi_set.h"
#include "version.h"

using namespace LAMMPS_NS;

static AtomVec *atom_vec_magi_creator(LAMMPS *lmp)
{
  return new AtomVecMagi(lmp);
}

static Command *magi_set_creator(LAMMPS *lmp)
{
  return new MagiSet(lmp);
}

extern "C" void lammpsplugin_init(void *ptr, void *handle, void *regfunc)
{
  auto lmp = static_cast<LAMMPS *>(ptr);
  auto register_plugin = (lammpsplugin_regfunc) regfunc;

  // The stock loader has no "atom" style category, so the atom style goes
  // straight into this instance's creator map (Atom::avec_map is public).
  (*lmp->atom->avec_map)["magi"] = &atom_vec_magi_creator;

  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "MAGI-SPH developers";
  plugin.handle = handle;

  plugin.style = "command";
  plugin.name = "magi/set";
  plugin.info = "magi/set command: set atom_style magi fields";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &magi_set_creator;
  (*register_plugin)(&plugin, lmp);
  // The loader keeps one process-wide list and ignores a style that another
  // LAMMPS instance already loaded; make sure this instance has it anyway.
  if (lmp->input->command_map->count("magi/set") == 0)
    (*lmp->input->command_map)["magi/set"] = (Input::CommandCreator) &magi_set_creator;
}
