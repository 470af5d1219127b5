/* MAGI-SPH physics unit (no LAMMPS dependency): deviatoric stress models. */
#include "strength.h"

#include <cmath>
#include <sstream>

using namespace magi;

double magi::von_mises(const double *s)
{
  return std::sqrt(1.5 * double_dot(s));
}

void magi::jaumann_rate(const double *L, const double *s, double shear, double *ds)
{
  // full symmetric S
  const double S[3][3] = {{s[0], s[3], s[4]}, {s[3], s[1], s[5]}, {s[4], s[5], s[2]}};
  double D[3][3], W[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      D[a][b] = 0.5 * (L[3 * a + b] + L[3 * b + a]);
      W[a][b] = 0.5 * (L[3 * a + b] - L[3 * b + a]);
    }
  const double trd3 = (D[0][0] + D[1][1] + D[2][2]) / 3.0;
  // WS - SW is symmetric for symmetric S and antisymmetric W
  auto rot = [&](int a, int b) {
    double r = 0.0;
    for (int c = 0; c < 3; ++c) r += W[a][c] * S[c][b] - S[a][c] * W[c][b];
    return r;
  };
  const int ia[6] = {0, 1, 2, 0, 0, 1}, ib[6] = {0, 1, 2, 1, 2, 2};
  for (int k = 0; k < 6; ++k) {
    const int a = ia[k], b = ib[k];
    ds[k] = 2.0 * shear * (D[a][b] - (a == b ? trd3 : 0.0)) + rot(a, b);
  }
}

std::string ElasticStrength::describe() const
{
  std::ostringstream out;
  out << "elastic shear " << g;
  return out.str();
}

bool ElasticPlasticStrength::plastic_return(double *s, double &epsp) const
{
  const double seq = von_mises(s);
  if (seq <= y0) return false;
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
