/* MAGI-SPH physics unit (no LAMMPS dependency): the hourglass potential of
   the total-Lagrangian solid (formulation total hgform potential).

   TL.7 (physics/total_lagrangian.h) pushes each pair along its line by the
   error of its separation and books the work as heat. It is not the
   gradient of an energy: linearised, its stiffness is not symmetric, and
   some of the beam's short modes have complex frequencies (flutter). With
   the quadratic fit (physics/tl_quadratic.h) the inviscid 2-D beam at 5
   particles through the thickness grows at 0.043 per time unit
   (magisph.analysis.tl_modal, and the run). The potential here is the
   energy of the same error, taken whole:

     U_HG = 1/2 sum_ab k_ab |eps_ab|^2,
     eps_ab = x_b - x_a - (F_a + F_b) D / 2,   D = X_b - X_a,          (TLH.1)
     k_ab = G V0_a V0_b W_ab Ebar / |D|^2,  Ebar = (M_a + M_b)/2, M = rho0 c0^2 + 4 G_shear / 3

   (M the reference P-wave modulus of the type, so that U_HG depends on the
   positions only). eps is zero for a quadratic field when F is exact for
   it (the quadratic fit), and objective: a rigid rotation rotates it. The
   forces are -dU_HG/dx: on the pair directly

     f_a += k eps,  f_b -= k eps                                         (TLH.2)

   and through F (F_a depends on a's neighbours' positions): dU_HG/dF_a =
   T_a = -1/2 sum_b k_ab eps_ab (x) D_ab, which enters the forces as the
   first Piola-Kirchhoff stress does (TL.5, TLQ.2) with P_a + T_a / V0_a.
   The stiffness is symmetric, no mode flutters. Its energy is booked in e
   (it is recoverable, like the elastic energy): the rate sum k eps . (v_b -
   v_a) half to each atom of the pair, and T_a : Fdot_a to a, so that sum
   f . v + sum m de = 0 in every evaluation.

   For the time step (TL.9) a mode that F does not see has eps_ab = u_b -
   u_a: a spring k_ab in every direction, so the CFL speed is c sqrt(1 + k
   G) with k = h^2 tr(T_a)/2 (tr T = sum_b V0_b W_ab / R^2) where TL.7 has
   the largest eigenvalue of T. */
#ifndef MAGI_PHYSICS_TL_HOURGLASS_H
#define MAGI_PHYSICS_TL_HOURGLASS_H

namespace magi {

// eps = d - (Fa + Fb) D / 2 (TLH.1), F row major
inline void tlh_error(const double *Fa, const double *Fb, const double *D, const double *d, double *eps)
{
  for (int i = 0; i < 3; i++) {
    double s = 0.0;
    for (int j = 0; j < 3; j++) s += (Fa[3 * i + j] + Fb[3 * i + j]) * D[j];
    eps[i] = d[i] - 0.5 * s;
  }
}

// T += c eps (x) D (3 x 3, row major)
inline void tlh_add_tensor(const double *eps, const double *D, double c, double *T)
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) T[3 * i + j] += c * eps[i] * D[j];
}

}    // namespace magi

#endif
