#!/usr/bin/env bash
# Configure, build and install LAMMPS once per (version, configuration) into the
# cache, with ccache, so repeat runs and CI on the same machine rebuild nothing.
source "$(dirname "$0")/common.sh"

if [[ $LAMMPS_USER_INSTALL == 1 ]]; then
  [[ -x $LAMMPS_PREFIX/bin/lmp && -e $LAMMPS_PREFIX/lib/liblammps.so ]] ||
    die "LAMMPS_INSTALL_DIR=$LAMMPS_PREFIX has no bin/lmp and lib/liblammps.so"
  "$LAMMPS_PREFIX/bin/lmp" -h | grep -qw PLUGIN || die "the LAMMPS in $LAMMPS_PREFIX lacks the PLUGIN package"
  log "using LAMMPS from LAMMPS_INSTALL_DIR: $LAMMPS_PREFIX"
  exit 0
fi
stamp="$LAMMPS_PREFIX/.magisph-built"
if [[ -f $stamp && -x $LAMMPS_PREFIX/bin/lmp ]]; then
  log "LAMMPS present: $LAMMPS_PREFIX (config $LAMMPS_CONFIG_KEY)"
  exit 0
fi
bash "$(dirname "$0")/fetch-lammps.sh"

jobs="${MAGISPH_JOBS:-$(nproc)}"
log "configuring LAMMPS $LAMMPS_UPSTREAM (config $LAMMPS_CONFIG_KEY) in $LAMMPS_BUILD_DIR"
mkdir -p "$LAMMPS_BUILD_DIR"
cmake -S "$LAMMPS_SRC_DIR/cmake" -B "$LAMMPS_BUILD_DIR" \
  "${LAMMPS_CMAKE_OPTS[@]}" \
  -D CMAKE_INSTALL_PREFIX="$LAMMPS_PREFIX" \
  -D CMAKE_CXX_COMPILER_LAUNCHER=ccache -D CMAKE_C_COMPILER_LAUNCHER=ccache \
  >"$LAMMPS_BUILD_DIR/../configure.log" 2>&1 ||
  { tail -40 "$LAMMPS_BUILD_DIR/../configure.log"; die "LAMMPS configure failed"; }
log "building LAMMPS with $jobs jobs (log: $LAMMPS_BUILD_DIR/../build.log)"
start=$SECONDS
cmake --build "$LAMMPS_BUILD_DIR" -j "$jobs" >"$LAMMPS_BUILD_DIR/../build.log" 2>&1 ||
  { tail -40 "$LAMMPS_BUILD_DIR/../build.log"; die "LAMMPS build failed"; }
cmake --install "$LAMMPS_BUILD_DIR" >"$LAMMPS_BUILD_DIR/../install.log" 2>&1 ||
  { tail -40 "$LAMMPS_BUILD_DIR/../install.log"; die "LAMMPS install failed"; }
touch "$stamp"
log "LAMMPS built and installed in $((SECONDS - start)) s: $LAMMPS_PREFIX"
