/* ----------------------------------------------------------------------
   MAGI-SPH: the mirror planes in pair_style magi's restart files.

   Format: the int -1 (marks the general form), the int count, then each
   plane as Plane::PACKED doubles (physics/mirror.h). Files written before
   the general form hold the count (>= 0), then per plane the ints axis and
   side and the double coord.
------------------------------------------------------------------------- */

#include "mirror_restart.h"

#include "comm.h"
#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <mpi.h>

using namespace LAMMPS_NS;
using magi::Plane;

void LAMMPS_NS::magi_write_planes(FILE *fp, const std::vector<Plane> &planes)
{
  const int head[2] = {-1, static_cast<int>(planes.size())};
  fwrite(head, sizeof(int), 2, fp);
  std::vector<double> buf(Plane::PACKED * planes.size());
  for (size_t k = 0; k < planes.size(); k++) planes[k].pack(&buf[Plane::PACKED * k]);
  fwrite(buf.data(), sizeof(double), buf.size(), fp);
}

std::vector<Plane> LAMMPS_NS::magi_read_planes(LAMMPS *lmp, FILE *fp)
{
  Error *error = lmp->error;
  const bool me0 = lmp->comm->me == 0;
  int head[2] = {0, 0};
  if (me0) utils::sfread(FLERR, head, sizeof(int), 1, fp, nullptr, error);
  if (me0 && head[0] == -1) utils::sfread(FLERR, head + 1, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(head, 2, MPI_INT, 0, lmp->world);
  const bool general = head[0] == -1;
  const int n = general ? head[1] : head[0];
  std::vector<double> buf(Plane::PACKED * n, 0.0);
  for (int k = 0; k < n && me0; k++) {
    double *b = &buf[Plane::PACKED * k];
    if (general) {
      utils::sfread(FLERR, b, sizeof(double), Plane::PACKED, fp, nullptr, error);
    } else {
      int iv[2];
      double coord;
      utils::sfread(FLERR, iv, sizeof(int), 2, fp, nullptr, error);
      utils::sfread(FLERR, &coord, sizeof(double), 1, fp, nullptr, error);
      Plane::axis_aligned(iv[0], iv[1], coord).pack(b);
    }
  }
  MPI_Bcast(buf.data(), Plane::PACKED * n, MPI_DOUBLE, 0, lmp->world);
  std::vector<Plane> planes;
  for (int k = 0; k < n; k++) planes.push_back(Plane::unpack(&buf[Plane::PACKED * k]));
  return planes;
}
