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

bool ElasticPlasticStrength::plastic_return(double *s, double &epsp) const
{
  // compare squares first: most calls are elastic and need no sqrt
  const double seq2 = 1.5 * double_dot(s);
  if (seq2 <= y0 * y0) return false;
  const double seq = std::sqrt(seq2);
  const double scale = y0 / seq;
  for (int k = 0; k < 6; ++k) s[k] *= scale;
  epsp += (seq - y0) / (3.0 * g);
  return true;
}

std::string ElasticPlasticStrength::describe() const
{
  std::ostringstream out;
  out << "elastic-plastic shear " << g << " yield " << y0;
  return out.str();
}
