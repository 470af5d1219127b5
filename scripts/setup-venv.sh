#!/usr/bin/env bash
# Create the repo's Python virtual environment (.venv, ignored by git) with the
# LAMMPS Python module of the cached LAMMPS build, mpi4py compiled against the
# system Open MPI, the analysis stack and this repo's magisph package
# (editable). Idempotent: a stamp records what the venv was built for.
source "$(dirname "$0")/common.sh"

PY="${MAGISPH_PYTHON:-python3}"
requirements="$MAGI_ROOT/scripts/requirements.txt"
want="$(cat "$requirements" "$MAGI_ROOT/python/pyproject.toml" "$0" | sha256sum | cut -c1-12)-$LAMMPS_CONFIG_KEY-$LAMMPS_PREFIX"
stamp="$VENV_DIR/.magisph-stamp"
if [[ -f $stamp && "$(cat "$stamp")" == "$want" && -x $VENV_DIR/bin/python ]]; then
  log "Python environment up to date: $VENV_DIR"
  exit 0
fi

[[ -x $LAMMPS_PREFIX/lib/liblammps.so || -f $LAMMPS_PREFIX/lib/liblammps.so ]] ||
  die "no liblammps.so in $LAMMPS_PREFIX/lib: build LAMMPS first (scripts/build-lammps.sh)"

log "creating Python environment in $VENV_DIR"
[[ -x $VENV_DIR/bin/python ]] || "$PY" -m venv "$VENV_DIR"
pip=("$VENV_DIR/bin/python" -m pip --disable-pip-version-check -q)
"${pip[@]}" install --upgrade pip setuptools wheel
# mpi4py from source, so that it uses the same Open MPI as LAMMPS
MPICC=mpicc "${pip[@]}" install --no-binary=mpi4py -r "$requirements"

# The LAMMPS Python module of the same source tree; its shared library is the
# cached one, linked into the package folder where lammps/core.py looks first,
# so no LD_LIBRARY_PATH is needed.
LAMMPS_VERSION_FILE="$LAMMPS_SRC_DIR/src/version.h" "${pip[@]}" install --force-reinstall --no-deps "$LAMMPS_SRC_DIR/python"
pkgdir="$("$VENV_DIR/bin/python" -c 'import importlib.util, os; print(os.path.dirname(importlib.util.find_spec("lammps").origin))')"
ln -sf "$LAMMPS_PREFIX/lib/liblammps.so" "$pkgdir/liblammps.so"

"${pip[@]}" install --no-deps -e "$MAGI_ROOT/python"

# lmp inside the venv: the cached binary with the plugin folder on
# LAMMPS_PLUGIN_PATH, so 'lmp -in file' auto-loads magiplugin.so.
cat >"$VENV_DIR/bin/lmp" <<LMP
#!/usr/bin/env bash
# an unset LAMMPS_PLUGIN_PATH means the repo build; set it empty to load nothing
export LAMMPS_PLUGIN_PATH="\${LAMMPS_PLUGIN_PATH-$PLUGIN_BUILD_DIR}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
exec "$LAMMPS_PREFIX/bin/lmp" "\$@"
LMP
chmod +x "$VENV_DIR/bin/lmp"
if ! grep -q LAMMPS_PLUGIN_PATH "$VENV_DIR/bin/activate"; then
  printf '\nexport LAMMPS_PLUGIN_PATH="%s"\n' "$PLUGIN_BUILD_DIR" >>"$VENV_DIR/bin/activate"
fi

"$VENV_DIR/bin/python" -c 'import lammps, mpi4py, numpy, scipy, matplotlib, tqdm, magisph' ||
  die "Python environment check failed"
echo "$want" >"$stamp"
log "Python environment ready: $VENV_DIR"
