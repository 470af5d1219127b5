/* MAGI-SPH physics unit (no LAMMPS dependency): the quadratic fit of the
   total-Lagrangian solid (pair_style magi formulation total fit quadratic).

   The corrected gradient of TL.1-TL.2 is exact for linear fields only. At
   a free surface, where the kernel is cut, it gives a curved field's
   gradient at the centroid of the neighbourhood rather than at the
   particle: in bending the outer fibres' strain is underestimated and the
   beam is too soft (+24 % on the period of the 2-D beam at 5 particles
   through the thickness, docs/validation.md). The fit here is exact for
   quadratic fields at any particle whose neighbours span them: per atom a
   the weighted least squares fit of

     x_b - x_a = F_a D + H_a : D D / 2,   D = X_b - X_a,

   over its reference pairs with weights V0_b W_ab (W the kernel value).
   With the basis P(D) = (D_1..D_d, D_i D_j for i <= j), nb = d + d(d+1)/2
   (5 in 2-D, 9 in 3-D), the moment matrix M_a = sum_b V0_b W_ab P P^T and
   the first d rows C_a of M_a^{-1}:

     F_a = sum_b (x_b - x_a) (x) c_ab,   c_ab = V0_b W_ab C_a P(D_ab)    (TLQ.1)

   and Fdot alike from the velocities. The forces are the derivative of the
   elastic energy sum_a V0_a W(F_a), as TL.5 is for the corrected gradient:

     f_a = sum_b V0_a V0_b W_ab [R_a P(D_ab) - R_b P(D_ba)],  R = P C    (TLQ.2)

   (P the first Piola-Kirchhoff stress, 3 x d of it), equal and opposite per
   pair; sum_a f_a . v_a = -sum_a V0_a P_a : Fdot_a exactly, so the energy
   rate TL.6 balances them in every evaluation, and F of a rigid rotation is
   exact, so angular momentum is kept. */
#ifndef MAGI_PHYSICS_TL_QUADRATIC_H
#define MAGI_PHYSICS_TL_QUADRATIC_H

namespace magi {

constexpr int TLQ_NB = 9;      // basis size in 3-D (2-D: 5)
constexpr int TLQ_MSYM = 45;   // packed upper triangle of M in 3-D (2-D: 15)

inline int tlq_size(int dim) { return dim + dim * (dim + 1) / 2; }

// P(D) for dim 2 or 3 (D_i, then D_i D_j for i <= j); returns nb
inline int tlq_basis(const double *D, int dim, double *P)
{
  int k = 0;
  for (int i = 0; i < dim; i++) P[k++] = D[i];
  for (int i = 0; i < dim; i++)
    for (int j = i; j < dim; j++) P[k++] = D[i] * D[j];
  return k;
}

// P(-D) from P(D): the linear part changes sign
inline void tlq_reverse(const double *P, int dim, int nb, double *Pr)
{
  for (int k = 0; k < nb; k++) Pr[k] = k < dim ? -P[k] : P[k];
}

// M += w P P^T, packed upper triangle row by row
inline void tlq_add_moment(const double *P, int nb, double w, double *M)
{
  int c = 0;
  for (int i = 0; i < nb; i++) {
    const double wi = w * P[i];
    for (int j = i; j < nb; j++) M[c++] += wi * P[j];
  }
}

// A += w d (x) P (3 x nb, row major)
inline void tlq_add_outer(const double *d, const double *P, int nb, double w, double *A)
{
  for (int i = 0; i < 3; i++) {
    const double wd = w * d[i];
    for (int k = 0; k < nb; k++) A[i * nb + k] += wd * P[k];
  }
}

// C = the first dim rows of M^{-1} (dim x nb, row major) by Cholesky;
// false, C untouched, where M is not positive definite to round-off (the
// neighbours do not span the quadratic fields: fewer than nb of them, or
// all on a line or a conic)
bool tlq_fit_rows(const double *M, int nb, int dim, double *C);

// F = A C^T (3 x dim of it) with the identity in the dimensions the run
// does not have (plane strain in 2-D: F_zz = 1) when identity is set
void tlq_apply(const double *A, const double *C, int nb, int dim, bool identity, double *F);

// R = P[:, 0:dim] C (3 x nb, row major): TLQ.2's per-atom factor
void tlq_response(const double *P, const double *C, int nb, int dim, double *R);

// f_a of one pair (TLQ.2): vvw = V0_a V0_b W_ab, Pab = P(D_ab), Pba = P(D_ba)
inline void tlq_pair_force(const double *Ra, const double *Rb, const double *Pab, const double *Pba, int nb,
                           double vvw, double *f)
{
  for (int i = 0; i < 3; i++) {
    double s = 0.0;
    for (int k = 0; k < nb; k++) s += Ra[i * nb + k] * Pab[k] - Rb[i * nb + k] * Pba[k];
    f[i] = vvw * s;
  }
}

}    // namespace magi

#endif
