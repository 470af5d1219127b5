#!/usr/bin/env bash
# Build magiplugin.so (and the C++ unit tests) from src/ against the LAMMPS
# source tree. Incremental: cmake/make rebuild only what changed.
source "$(dirname "$0")/common.sh"

if [[ ! -f $PLUGIN_BUILD_DIR/CMakeCache.txt ]] ||
   ! grep -q "^LAMMPS_SOURCE_DIR:PATH=$LAMMPS_SRC_DIR\$" "$PLUGIN_BUILD_DIR/CMakeCache.txt"; then
  rm -rf "$PLUGIN_BUILD_DIR"
  cmake -S "$MAGI_ROOT" -B "$PLUGIN_BUILD_DIR" -D LAMMPS_SOURCE_DIR="$LAMMPS_SRC_DIR" \
    -D CMAKE_CXX_COMPILER_LAUNCHER=ccache >"$MAGI_CACHE/plugin-configure.log" 2>&1 ||
    { tail -30 "$MAGI_CACHE/plugin-configure.log"; die "plugin configure failed"; }
fi
cmake --build "$PLUGIN_BUILD_DIR" -j "${MAGISPH_JOBS:-$(nproc)}" >"$MAGI_CACHE/plugin-build.log" 2>&1 ||
  { grep -E -A3 "error|Error" "$MAGI_CACHE/plugin-build.log" | head -60; die "plugin build failed"; }
log "plugin built: $PLUGIN_BUILD_DIR/magiplugin.so"
