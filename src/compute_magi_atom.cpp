/* ----------------------------------------------------------------------
   MAGI-SPH: compute magi/atom
   compute ID group magi/atom keyword [keyword ...]
     keyword = p | cs | sigxx | sigyy | sigzz | sigxy | sigxz | sigyz | vonmises | epsp
   sigma = Cauchy stress -P I + S (tension positive)
------------------------------------------------------------------------- */

#include "compute_magi_atom.h"

#include "atom.h"
#include "atom_vec_magi.h"
#include "error.h"
#include "memory.h"
#include "update.h"

#include "physics/strength.h"

#include <map>

using namespace LAMMPS_NS;

ComputeMagiAtom::ComputeMagiAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), vector(nullptr), array(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "compute magi/atom", error);
  static const std::map<std::string, Quantity> names = {
      {"p", PRESSURE},  {"cs", SOUND},    {"sigxx", SIGXX},       {"sigyy", SIGYY},
      {"sigzz", SIGZZ}, {"sigxy", SIGXY}, {"sigxz", SIGXZ},       {"sigyz", SIGYZ},
      {"vonmises", VONMISES}, {"epsp", EPSP}};
  for (int iarg = 3; iarg < narg; iarg++) {
    auto it = names.find(arg[iarg]);
    if (it == names.end())
      error->all(FLERR,
                 "compute magi/atom: unknown keyword {}; valid keywords are p, cs, sigxx, sigyy, "
                 "sigzz, sigxy, sigxz, sigyz, vonmises, epsp",
                 arg[iarg]);
    columns.push_back(it->second);
  }
  peratom_flag = 1;
  size_peratom_cols = columns.size() == 1 ? 0 : static_cast<int>(columns.size());
}

ComputeMagiAtom::~ComputeMagiAtom()
{
  memory->destroy(vector);
  memory->destroy(array);
}

void ComputeMagiAtom::init()
{
  if (!dynamic_cast<AtomVecMagi *>(atom->avec))
    error->all(FLERR, "compute magi/atom requires atom_style magi, not {}", atom->get_style());
}

double ComputeMagiAtom::value(int i, Quantity q) const
{
  const auto avec = static_cast<AtomVecMagi *>(atom->avec);
  const double *s = avec->s[i];
  switch (q) {
    case PRESSURE: return avec->p[i];
    case SOUND: return avec->cs[i];
    case SIGXX: return -avec->p[i] + s[0];
    case SIGYY: return -avec->p[i] + s[1];
    case SIGZZ: return -avec->p[i] + s[2];
    case SIGXY: return s[3];
    case SIGXZ: return s[4];
    case SIGYZ: return s[5];
    case VONMISES: return magi::von_mises(s);
    case EPSP: return avec->epsp[i];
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
