/* ----------------------------------------------------------------------
   MAGI-SPH: plugin entry point. Registers every style of the plugin with
   a LAMMPS instance, and nothing else.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "compute_magi_account.h"
#include "compute_magi_atom.h"
#include "compute_magi_global.h"
#include "fix_magi_leapfrog.h"
#include "fix_magi_mirror.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "magi_run.h"
#include "magi_set.h"
#include "modify.h"
#include "pair_magi.h"
#include "pair_magi_omp.h"
#include "version.h"

using namespace LAMMPS_NS;

namespace {

template <class T> AtomVec *atom_creator(LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> Pair *pair_creator(LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> Command *command_creator(LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> Fix *fix_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> Compute *compute_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

// Register with the stock loader (so 'plugin list' shows the style), then
// make sure this instance's creator map has it: the loader keeps one
// process-wide list and skips a style that another instance loaded already.
// V2 = creators with (lmp, narg, arg), as fixes and computes have.
template <bool V2, class Map, class Creator>
void add_style(LAMMPS *lmp, void *handle, lammpsplugin_regfunc reg, const char *style,
               const char *name, const char *info, Map *map, Creator creator)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "MAGI-SPH developers";
  plugin.handle = handle;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  if constexpr (V2)
    plugin.creator.v2 = (lammpsplugin_factory2 *) creator;
  else
    plugin.creator.v1 = (lammpsplugin_factory1 *) creator;
  (*reg)(&plugin, lmp);
  if (map->count(name) == 0) (*map)[name] = creator;
}

}    // namespace

extern "C" void lammpsplugin_init(void *ptr, void *handle, void *regfunc)
{
  auto lmp = static_cast<LAMMPS *>(ptr);
  auto reg = (lammpsplugin_regfunc) regfunc;

  // The stock loader has no "atom" style category, so the atom style goes
  // straight into this instance's creator map (Atom::avec_map is public).
  (*lmp->atom->avec_map)["magi"] = &atom_creator<AtomVecMagi>;

  add_style<false>(lmp, handle, reg, "pair", "magi", "MAGI SPH sums (report eqs. 19-38)",
                   lmp->force->pair_map, &pair_creator<PairMagi>);
  add_style<false>(lmp, handle, reg, "pair", "magi/omp", "MAGI SPH sums on OpenMP threads",
                   lmp->force->pair_map, &pair_creator<PairMagiOMP>);
  add_style<true>(lmp, handle, reg, "fix", "magi/leapfrog", "MAGI leap-frog integrator with CFL step",
                  lmp->modify->fix_map, &fix_creator<FixMagiLeapfrog>);
  add_style<true>(lmp, handle, reg, "fix", "magi/mirror", "MAGI reflecting planes",
                  lmp->modify->fix_map, &fix_creator<FixMagiMirror>);
  add_style<true>(lmp, handle, reg, "compute", "magi/atom", "MAGI per-atom pressure, stress, ...",
                  lmp->modify->compute_map, &compute_creator<ComputeMagiAtom>);
  add_style<true>(lmp, handle, reg, "compute", "magi/account", "MAGI scene cost account",
                  lmp->modify->compute_map, &compute_creator<ComputeMagiAccount>);
  add_style<true>(lmp, handle, reg, "compute", "magi/global", "MAGI energies and momentum",
                  lmp->modify->compute_map, &compute_creator<ComputeMagiGlobal>);
  add_style<false>(lmp, handle, reg, "command", "magi/set", "set atom_style magi fields",
                   lmp->input->command_map, &command_creator<MagiSet>);
  add_style<false>(lmp, handle, reg, "command", "magi/run", "run to a simulated time",
                   lmp->input->command_map, &command_creator<MagiRun>);
}
