/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: the mirror planes in pair_style magi's restart files.
------------------------------------------------------------------------- */

#ifndef LMP_MAGI_MIRROR_RESTART_H
#define LMP_MAGI_MIRROR_RESTART_H

#include "physics/mirror.h"

#include <cstdio>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;

// write the planes (on the rank that writes the file)
void magi_write_planes(FILE *fp, const std::vector<magi::Plane> &planes);
// read them on rank 0 and give every rank the list; files written before
// planes of any orientation (axis-aligned planes only) read too
std::vector<magi::Plane> magi_read_planes(LAMMPS *lmp, FILE *fp);

}    // namespace LAMMPS_NS

#endif
