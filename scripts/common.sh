# Shared settings for the bootstrap scripts: sourced, never run.
# One place defines the pinned LAMMPS version, its configuration and where the
# cache lives, so that every script agrees on the cache key.
set -euo pipefail

MAGI_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
LAMMPS_DEB_VERSION="20250204+dfsg.1-2"
LAMMPS_DEB_SUITE="trixie"
LAMMPS_UPSTREAM="20250204"
LAMMPS_ORIG_TARBALL="lammps_20250204+dfsg.1.orig.tar.xz"
LAMMPS_ORIG_SHA256="3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7"

# The LAMMPS configuration: changing any of these changes the cache key.
LAMMPS_CMAKE_OPTS=(
  -D BUILD_SHARED_LIBS=on
  -D LAMMPS_INSTALL_RPATH=on
  -D BUILD_MPI=on
  -D BUILD_OMP=on
  -D PKG_PLUGIN=on
  -D PKG_SPH=on
  -D PKG_MACHDYN=on
  -D PKG_OPENMP=on
  -D DOWNLOAD_EIGEN3=off
  -D WITH_JPEG=off -D WITH_PNG=off -D WITH_FFMPEG=off -D WITH_GZIP=on
  -D CMAKE_BUILD_TYPE=Release
)

MAGI_CACHE="${MAGISPH_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/magisph}"
# A user's own LAMMPS: LAMMPS_SOURCE_DIR (a source tree; built here unless
# LAMMPS_INSTALL_DIR is given too) and LAMMPS_INSTALL_DIR (an install prefix
# with bin/lmp and lib/liblammps.so built from that tree with PKG_PLUGIN).
if [[ -n ${LAMMPS_SOURCE_DIR:-} ]]; then
  LAMMPS_SRC_DIR="$(cd "$LAMMPS_SOURCE_DIR" && pwd)"
  LAMMPS_USER_SOURCE=1
else
  LAMMPS_SRC_DIR="$MAGI_CACHE/src/lammps-$LAMMPS_UPSTREAM"
  LAMMPS_USER_SOURCE=0
fi
key_src=()
[[ $LAMMPS_USER_SOURCE == 1 ]] && key_src=("$LAMMPS_SRC_DIR")
LAMMPS_CONFIG_KEY="$(printf '%s\n' "$LAMMPS_DEB_VERSION" "${key_src[@]}" "${LAMMPS_CMAKE_OPTS[@]}" | sha256sum | cut -c1-12)"
LAMMPS_BUILD_DIR="$MAGI_CACHE/lammps-$LAMMPS_UPSTREAM-$LAMMPS_CONFIG_KEY/build"
if [[ -n ${LAMMPS_INSTALL_DIR:-} ]]; then
  [[ $LAMMPS_USER_SOURCE == 1 ]] || { echo "[magisph] error: LAMMPS_INSTALL_DIR needs LAMMPS_SOURCE_DIR (the tree it was built from)" >&2; exit 1; }
  LAMMPS_PREFIX="$(cd "$LAMMPS_INSTALL_DIR" && pwd)"
  LAMMPS_USER_INSTALL=1
else
  LAMMPS_PREFIX="$MAGI_CACHE/lammps-$LAMMPS_UPSTREAM-$LAMMPS_CONFIG_KEY/install"
  LAMMPS_USER_INSTALL=0
fi
VENV_DIR="$MAGI_ROOT/.venv"
PLUGIN_BUILD_DIR="$MAGI_ROOT/build"

export CCACHE_DIR="${CCACHE_DIR:-$MAGI_CACHE/ccache}" CCACHE_BASEDIR="$MAGI_CACHE"

log() { printf '[magisph] %s\n' "$*" >&2; }
die() { printf '[magisph] error: %s\n' "$*" >&2; exit 1; }

# Open MPI refuses to run as root unless told; CI and these machines run as root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
