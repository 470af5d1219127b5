#!/usr/bin/env bash
# Everything 'make test' and 'make demo' need, set up on first use and only
# checked afterwards: Debian packages, LAMMPS (cached outside the repo), the
# plugin, and the Python environment.
source "$(dirname "$0")/common.sh"
here="$(dirname "$0")"
bash "$here/install-deps.sh"
bash "$here/build-lammps.sh"
bash "$here/build-plugin.sh"
bash "$here/setup-venv.sh"
