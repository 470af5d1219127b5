// A particle state drawn at random for the pair-term tests
// (test_sph_pair.cpp, test_conduction.cpp, test_riemann_pair.cpp): one
// generator, the draws each test asks for, in one fixed order; and the
// pair constants those tests share.
#ifndef MAGI_TESTS_RANDOM_PARTICLE_H
#define MAGI_TESTS_RANDOM_PARTICLE_H

#include "physics/sph_pair.h"

#include <random>

namespace magi_test {

// the pair constants of the pair-term tests: viscosity alpha 0.75, beta
// 1.5, eps 0.1, wall heating g1 0.5, g2 1, eps 0.1, artificial stress
// astress_eps with n 4
inline magi::PairTerms test_terms(const magi::Kernel &k, double astress_eps = 0.0)
{
  magi::PairTerms t;
  t.kernel = &k;
  t.alpha = 0.75;
  t.beta = 1.5;
  t.eps_visc = 0.1;
  t.g1 = 0.5;
  t.g2 = 1.0;
  t.eps_heat = 0.1;
  t.astress_eps = astress_eps;
  t.astress_n = 4;
  return t;
}

struct Particle {
  double x[3], v[3], m, rho, p, c, e, h, divv, s[6], d[6], gp[3];
};

// What to draw beyond x, v, m, rho, c and e: the pressure p0 + pa u (u in
// [-1, 1]), h varied by 10 % or exactly h, divv, the deviatoric stress s
// (0.5 u), the Riemann solver's velocity-gradient d and pressure gradient gp (u).
struct Draw {
  double p0 = 0.0, pa = 1.0;
  bool vary_h = true, divv = true, s = false, gradients = false;
};

inline Particle random_particle(std::mt19937 &gen, double h, const Draw &w)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particle q{};
  for (double &k : q.x) k = 0.6 * h * u(gen);
  for (double &k : q.v) k = u(gen);
  q.m = 1.0 + 0.3 * u(gen);
  q.rho = 2.0 + 0.5 * u(gen);
  q.p = w.p0 + w.pa * u(gen);
  q.c = 1.5 + 0.5 * u(gen);
  q.e = 1.0 + 0.5 * u(gen);
  q.h = w.vary_h ? h * (1.0 + 0.1 * u(gen)) : h;
  if (w.divv) q.divv = u(gen);
  if (w.s)
    for (double &k : q.s) k = 0.5 * u(gen);
  if (w.gradients) {
    for (double &k : q.d) k = u(gen);
    for (double &k : q.gp) k = u(gen);
  }
  return q;
}

}    // namespace magi_test

#endif
