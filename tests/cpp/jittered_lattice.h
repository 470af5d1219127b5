// A disordered lattice for the total-Lagrangian tests (test_total_lagrangian.cpp,
// test_tl_quadratic.cpp, test_tl_hourglass.cpp): a square (dim 2) or cube
// (dim 3) lattice of spacing 1, n points per side, each jittered by up to
// 0.2; point 0 sits at a corner (a free surface).
#ifndef MAGI_TESTS_JITTERED_LATTICE_H
#define MAGI_TESTS_JITTERED_LATTICE_H

#include <array>
#include <random>
#include <vector>

namespace magi_test {

inline std::vector<std::array<double, 3>> jittered_lattice(int dim, int n, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  std::vector<std::array<double, 3>> X;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      for (int k = 0; k < (dim == 3 ? n : 1); k++) X.push_back({i + u(gen), j + u(gen), dim == 3 ? k + u(gen) : 0.0});
  return X;
}

}    // namespace magi_test

#endif
