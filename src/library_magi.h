/* -*- c++ -*- ----------------------------------------------------------
   MAGI-SPH: C entry points of the plugin, for the magisph Python package.
   The stock Atom::extract() knows only LAMMPS's own per-atom names, so the
   plugin exports its own accessor for the fields of atom_style magi.
   The stock Python module reads error messages through a 100-byte buffer,
   which cuts most MAGI errors before their cause; the plugin tells the
   length, so magisph can read them whole.
------------------------------------------------------------------------- */

#ifndef LMP_LIBRARY_MAGI_H
#define LMP_LIBRARY_MAGI_H

extern "C" {

// Pointer to the first element of field NAME of atom_style magi in LAMMPS
// instance HANDLE (as returned by lammps_open()), laid out as nmax rows of
// *cols values (cols = 1 for a vector field), contiguous. *datatype is 0 for
// double, 1 for int. Returns nullptr (and *cols = 0) if the atom style is not
// magi or the name is unknown. The pointer is valid until per-atom arrays
// grow (atoms are created, or a run or reneighboring happens).
void *magi_extract_atom(void *handle, const char *name, int *datatype, int *cols);

// Comma-separated names accepted by magi_extract_atom(); empty if the atom
// style is not magi. Valid as long as the LAMMPS instance.
const char *magi_field_names(void *handle);

// Length in bytes (without the terminating NUL) of the last error message
// of LAMMPS instance HANDLE, as lammps_get_last_error_message() would copy
// it; 0 if there is none. Does not clear the error.
int magi_last_error_length(void *handle);
}

#endif
