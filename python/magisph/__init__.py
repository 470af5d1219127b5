"""MAGI-SPH: SPH for high-strain dynamic material response, as a LAMMPS plugin.

The solver itself is the LAMMPS plugin ``magiplugin.so``; this package finds
it (:mod:`magisph.env`), reads and writes its per-atom fields from Python
(:mod:`magisph.atom`), and drives and analyses the scenes.
"""

from .env import LammpsError, lammps_instance, plugin_path  # noqa: F401
from .atom import extract_atom, field_names  # noqa: F401
