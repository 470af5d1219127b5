/* ----------------------------------------------------------------------
   MAGI-SPH: pair_style magi, its forward and reverse communication: what
   each comm_stage moves between owned atoms and ghosts. Kept apart from
   pair_magi.cpp to hold that file under the size limit.
------------------------------------------------------------------------- */

#include "pair_magi.h"

#include "atom_vec_magi.h"
#include "material.h"

using namespace LAMMPS_NS;

int PairMagi::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  if (comm_stage == COMM_GRAD) {
    const int ng = rgrad_size();
    for (int k = 0; k < n; k++)
      for (int c = 0; c < ng; c++) buf[m++] = rgrad[list[k]][c];
    return m;
  }
  if (comm_stage == COMM_MATRIX) {    // gradient corrected/forces: M^-1 (6, symmetric)
    for (int k = 0; k < n; k++)
      for (int c = 0; c < 6; c++) buf[m++] = mgrad[list[k]][c];
    return m;
  }
  if (comm_stage == COMM_TL_VH) {
    for (int k = 0; k < n; k++)
      for (int c = 0; c < 3; c++) buf[m++] = avec->vhalf[list[k]][c];
    return m;
  }
  if (comm_stage == COMM_TL_REF || comm_stage == COMM_TL_QF) {
    for (int k = 0; k < n; k++) {
      const int j = list[k];
      if (comm_stage == COMM_TL_QF) {
        const int nq = tl_nq();
        for (int c = 0; c < nq; c++) buf[m++] = tlqf[j][TQ_Q + c];
        for (int c = TQ_F; c < TL_QF; c++) buf[m++] = tlqf[j][c];
      }
      else
        for (int c = 0; c < 4; c++) buf[m++] = c < 3 ? avec->x0[j][c] : avec->v0[j];
    }
    return m;
  }
  const bool strength = material->count_strength() > 0;
  const bool sw = visc_switch() != 0, bal = balsara();
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    buf[m++] = avec->rho[j];
    buf[m++] = avec->e[j];
    buf[m++] = avec->p[j];
    buf[m++] = avec->cs[j];
    if (strength)
      for (int c = 0; c < 6; c++) buf[m++] = avec->s[j][c];
    if (set.wallheat) buf[m++] = avec->divv[j];
    if (set.smoothing) buf[m++] = avec->h[j];
    if (sw) buf[m++] = avec->alpha[j];
    if (bal) buf[m++] = avec->balsara[j];
  }
  return m;
}

void PairMagi::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_stage == COMM_GRAD) {
    const int ng = rgrad_size();
    for (int i = first; i < first + n; i++)
      for (int c = 0; c < ng; c++) rgrad[i][c] = buf[m++];
    return;
  }
  if (comm_stage == COMM_MATRIX) {
    for (int i = first; i < first + n; i++)
      for (int c = 0; c < 6; c++) mgrad[i][c] = buf[m++];
    return;
  }
  if (comm_stage == COMM_TL_VH) {
    for (int i = first; i < first + n; i++)
      for (int c = 0; c < 3; c++) avec->vhalf[i][c] = buf[m++];
    return;
  }
  if (comm_stage == COMM_TL_REF || comm_stage == COMM_TL_QF) {
    for (int i = first; i < first + n; i++) {
      if (comm_stage == COMM_TL_QF) {
        const int nq = tl_nq();
        for (int c = 0; c < nq; c++) tlqf[i][TQ_Q + c] = buf[m++];
        for (int c = TQ_F; c < TL_QF; c++) tlqf[i][c] = buf[m++];
      }
      else {
        for (int c = 0; c < 3; c++) avec->x0[i][c] = buf[m++];
        avec->v0[i] = buf[m++];
      }
    }
    return;
  }
  const bool strength = material->count_strength() > 0;
  const bool sw = visc_switch() != 0, bal = balsara();
  for (int i = first; i < first + n; i++) {
    avec->rho[i] = buf[m++];
    avec->e[i] = buf[m++];
    avec->p[i] = buf[m++];
    avec->cs[i] = buf[m++];
    if (strength)
      for (int c = 0; c < 6; c++) avec->s[i][c] = buf[m++];
    if (set.wallheat) avec->divv[i] = buf[m++];
    if (set.smoothing) avec->h[i] = buf[m++];
    if (sw) avec->alpha[i] = buf[m++];
    if (bal) avec->balsara[i] = buf[m++];
  }
}

int PairMagi::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  const int ng = set.riemann ? rgrad_size() : 0;
  for (int i = first; i < first + n; i++) {
    if (comm_stage == COMM_COUNT)
      buf[m++] = nneigh[i];
    else if (comm_stage == COMM_RHO)
      buf[m++] = avec->rho[i];
    else if (comm_stage == COMM_GRAD)
      for (int c = 0; c < ng; c++) buf[m++] = rgrad[i][c];
    else if (comm_stage == COMM_MATRIX)
      for (int c = 0; c < 6; c++) buf[m++] = mgrad[i][c];
    else if (comm_stage == COMM_TL_SUM)
      for (int c = 0; c < nsum_tl; c++) buf[m++] = tlsum[i][c];
    else if (comm_stage == COMM_TL_T)
      for (int c = 0; c < 9; c++) buf[m++] = tlaux[i][TX_T + c];
    else
      for (int c = 0; c < 9; c++) buf[m++] = avec->vgrad[i][c];
  }
  return m;
}

void PairMagi::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  const int ng = set.riemann ? rgrad_size() : 0;
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    if (comm_stage == COMM_COUNT)
      nneigh[j] += buf[m++];
    else if (comm_stage == COMM_RHO)
      avec->rho[j] += buf[m++];
    else if (comm_stage == COMM_GRAD)
      for (int c = 0; c < ng; c++) rgrad[j][c] += buf[m++];
    else if (comm_stage == COMM_MATRIX)
      for (int c = 0; c < 6; c++) mgrad[j][c] += buf[m++];
    else if (comm_stage == COMM_TL_SUM)
      for (int c = 0; c < nsum_tl; c++) tlsum[j][c] += buf[m++];
    else if (comm_stage == COMM_TL_T)
      for (int c = 0; c < 9; c++) tlaux[j][TX_T + c] += buf[m++];
    else
      for (int c = 0; c < 9; c++) avec->vgrad[j][c] += buf[m++];
  }
}
