/* MAGI-SPH physics unit (no LAMMPS dependency): pair terms of the
   artificial viscosity and the artificial heat conduction. */
#ifndef MAGI_PHYSICS_VISCOSITY_H
#define MAGI_PHYSICS_VISCOSITY_H

namespace magi {

// Monaghan-Gingold viscosity, report eqs. (25)-(27):
//   Pi_ij = (-alpha cbar mu + beta mu^2) / rhobar   if v_ij . r_ij < 0, else 0,
//   mu = h v_ij . r_ij / (r^2 + eps h^2).
inline double monaghan_pi(double vdotr, double r2, double h, double cbar, double rhobar,
                          double alpha, double beta, double eps)
{
  if (vdotr >= 0.0) return 0.0;
  const double mu = h * vdotr / (r2 + eps * h * h);
  return (-alpha * cbar * mu + beta * mu * mu) / rhobar;
}

// Noh/Monaghan artificial heat conduction ("wall heating"), eq. (29):
//   xi_i = g1 h c_i + g2 h^2 (|div v_i| - div v_i),
// which switches the second term on only in compression (div v < 0).
inline double heat_diffusivity(double h, double c, double divv, double g1, double g2)
{
  const double adiv = divv < 0.0 ? -divv : divv;
  return g1 * h * c + g2 * h * h * (adiv - divv);
}

// The pair factor of eq. (28) with the missing m_j restored (physics notes):
//   H_i += m_j * heat_pair(...) * (e_i - e_j), H_j += m_i * heat_pair(...) * (e_j - e_i),
//   heat_pair = 2 (xibar / rhobar) r_ij . grad_i W_ij / (r^2 + eps h^2).
// r_ij . grad_i W_ij < 0, so heat flows from hot to cold, and the pair
// terms cancel in sum_i m_i H_i: energy is conserved.
inline double heat_pair(double xibar, double rhobar, double rdotgrad, double r2, double h, double eps)
{
  return 2.0 * (xibar / rhobar) * rdotgrad / (r2 + eps * h * h);
}

}    // namespace magi

#endif
