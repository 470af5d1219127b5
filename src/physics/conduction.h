/* MAGI-SPH physics unit (no LAMMPS dependency): the artificial conductivity
   of Price (2008), beside the report's wall heating (physics/viscosity.h).

   Price, J. Comput. Phys. 227, 10040 (2008), eq. (28), in the form SWIFT's
   SPHENIX uses (Borrow et al. 2022, MNRAS 511, 2367):
     du_a/dt += -sum_b m_b alpha_u v_sig^u (u_a - u_b) |grad W_ab| / rho_ab,
   rho_ab = (rho_a + rho_b)/2, |grad W_ab| = -dW/dr (>= 0, at the pair's
   h_ab). The signal speed is Price's for gases,
     v_sig^u = sqrt(|P_a - P_b| / rho_ab),
   which is zero where the pressure is uniform: at a contact in pressure
   equilibrium it acts only where the SPH pressure is not smooth (the blip
   of the jump in u), and smooths u there until P is; or the velocity signal
   |v_ab . r_hat| (Wadsley et al. 2008, Price's choice with gravity), or
   their sum (SPHENIX). The pair term is antisymmetric in a, b: m_a du_a +
   m_b du_b = 0, so the total energy is conserved pair by pair. */
#ifndef MAGI_PHYSICS_CONDUCTION_H
#define MAGI_PHYSICS_CONDUCTION_H

#include <cmath>

namespace magi {

// The signal speed v_sig^u: wp sqrt(|P_a - P_b| / rho_ab) + wv |v_ab . r_ab| / r
// (wp, wv: 1 or 0, the run's choice of signal; pressure: 1 0, velocity:
// 0 1, both: 1 1). vdotr = v_ab . r_ab, inv_r = 1/|r_ab|.
inline double conduction_signal(double pa, double pb, double rhobar, double vdotr, double inv_r, double wp,
                                double wv)
{
  const double dp = pa > pb ? pa - pb : pb - pa;
  const double vr = vdotr < 0.0 ? -vdotr : vdotr;
  return std::sqrt(wp * dp / rhobar) + wv * vr * inv_r;
}

// The pair factor k of Price's eq. (28):
//   du_a/dt += m_b k (u_a - u_b),  du_b/dt += m_a k (u_b - u_a),
//   k = -alpha_u v_sig^u |grad W_ab| / rho_ab <= 0,
// so heat flows from the hotter particle to the colder one.
inline double conduction_pair(double alpha_u, double vsig, double rhobar, double gradw_abs)
{
  return -alpha_u * vsig * gradw_abs / rhobar;
}

}    // namespace magi

#endif
