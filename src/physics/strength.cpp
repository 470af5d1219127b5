/* MAGI-SPH physics unit (no LAMMPS dependency): deviatoric stress models. */
#include "strength.h"

#include <cmath>
#include <sstream>

using namespace magi;

double magi::von_mises(const double *s)
{
  return std::sqrt(1.5 * double_dot(s));
}

std::string ElasticStrength::describe() const
{
  std::ostringstream out;
  out << "elastic shear " << g;
  return out.str();
}

std::string ElasticPlasticStrength::describe() const
{
  std::ostringstream out;
  out << "elastic-plastic shear " << g << " yield " << y0;
  return out.str();
}
