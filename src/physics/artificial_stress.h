/* MAGI-SPH physics unit (no LAMMPS dependency): the artificial stress that
   removes SPH's tensile instability (Monaghan, J. Comput. Phys. 159 (2000)
   290; Gray, Monaghan and Swift, Comput. Methods Appl. Mech. Engrg. 190
   (2001) 6641). Not in the report: its solids clump in tension at small h
   (docs/stability.md). Symmetric tensors are stored xx, yy, zz, xy, xz, yz,
   as the deviatoric stress S of the rest of the code. */
#ifndef MAGI_PHYSICS_ARTIFICIAL_STRESS_H
#define MAGI_PHYSICS_ARTIFICIAL_STRESS_H

namespace magi {

// Eigenvalues lambda[k] and unit eigenvectors q[k] (q[k][0..2]) of the
// symmetric tensor a, by cyclic Jacobi rotations (converges quadratically;
// exact to round-off for any input, no special cases).
void eigen_sym3(const double a[6], double lambda[3], double q[3][3]);

// Gray et al.'s per-particle artificial stress R for the Cauchy stress
// sigma = -p I + s (tension positive) at density rho: in the principal
// frame R_k = -eps sigma_k / rho^2 where sigma_k > 0, else 0; rotated back.
// Returns false, with R = 0, when no principal stress is tensile (checked
// first by a Gershgorin bound, so compressed material costs no rotation).
bool artificial_stress(const double s[6], double p, double rho, double eps, double r[6]);

}    // namespace magi

#endif
