#!/usr/bin/env bash
# Fetch the pinned LAMMPS source (Debian source package, suite trixie) into the
# cache and unpack it. The deb-src entry reuses the URIs of this machine's own
# Debian sources, so no mirror is named here. Idempotent: a verified, unpacked
# tree is left alone.
source "$(dirname "$0")/common.sh"

if [[ $LAMMPS_USER_SOURCE == 1 ]]; then
  [[ -f $LAMMPS_SRC_DIR/src/lammps.h ]] || die "LAMMPS_SOURCE_DIR=$LAMMPS_SRC_DIR is not a LAMMPS source tree"
  log "using LAMMPS source from LAMMPS_SOURCE_DIR: $LAMMPS_SRC_DIR"
  exit 0
fi
if [[ -f "$LAMMPS_SRC_DIR/.magisph-verified" ]]; then
  log "LAMMPS source present: $LAMMPS_SRC_DIR"
  exit 0
fi

dl="$MAGI_CACHE/download"
mkdir -p "$dl"
tarball="$dl/$LAMMPS_ORIG_TARBALL"

verify() { [[ -f "$tarball" ]] && echo "$LAMMPS_ORIG_SHA256  $tarball" | sha256sum -c --status; }

if ! verify; then
  sources=/etc/apt/sources.list.d/debian.sources
  [[ -r $sources ]] || die "cannot read $sources to find this machine's Debian mirror"
  uris=$(sed -n 's/^URIs:[[:space:]]*//p' "$sources" | tr ' ' '\n' | grep -v -- '-security' | sort -u)
  [[ -n $uris ]] || die "no URIs in $sources"
  apt_dir="$MAGI_CACHE/apt"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/archives/partial" "$apt_dir/sources.list.d"
  : >"$apt_dir/sources.list"
  for u in $uris; do
    echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] $u $LAMMPS_DEB_SUITE main" >>"$apt_dir/sources.list"
  done
  apt_opts=(-o "Dir::Etc::sourcelist=$apt_dir/sources.list"
            -o "Dir::Etc::sourceparts=$apt_dir/sources.list.d"
            -o "Dir::State::Lists=$apt_dir/lists"
            -o "Dir::Cache::Archives=$apt_dir/archives"
            -o "APT::Get::List-Cleanup=0")
  log "updating private apt index for deb-src $LAMMPS_DEB_SUITE"
  apt-get "${apt_opts[@]}" update -qq
  (
    cd "$dl"
    log "apt-get source --download-only lammps=$LAMMPS_DEB_VERSION"
    # The mirror may answer 404 for the .dsc while serving the tarball, so a
    # failing apt-get is judged by the checksum of what it fetched.
    apt-get "${apt_opts[@]}" source --download-only "lammps=$LAMMPS_DEB_VERSION" >apt-source.log 2>&1 ||
      log "apt-get source reported errors (see $dl/apt-source.log); checking the orig tarball"
    if ! verify; then
      tmp=$(mktemp -d)
      uri=$(cd "$tmp" && apt-get "${apt_opts[@]}" source --print-uris "lammps=$LAMMPS_DEB_VERSION" 2>/dev/null |
            awk -v f="$LAMMPS_ORIG_TARBALL" '$2 == f {gsub(/\047/, "", $1); print $1}')
      rm -rf "$tmp"
      [[ -n $uri ]] || die "apt knows no URI for $LAMMPS_ORIG_TARBALL"
      curl -fsSL --retry 3 -o "$LAMMPS_ORIG_TARBALL.part" "$uri"
      mv "$LAMMPS_ORIG_TARBALL.part" "$LAMMPS_ORIG_TARBALL"
    fi
  )
  verify || die "sha256 mismatch for $tarball (expected $LAMMPS_ORIG_SHA256)"
fi
log "orig tarball verified (sha256 $LAMMPS_ORIG_SHA256)"

rm -rf "$LAMMPS_SRC_DIR.tmp"
mkdir -p "$LAMMPS_SRC_DIR.tmp"
tar -xJf "$tarball" -C "$LAMMPS_SRC_DIR.tmp" --strip-components=1
[[ -f "$LAMMPS_SRC_DIR.tmp/cmake/CMakeLists.txt" ]] || die "unpacked tree has no cmake/CMakeLists.txt"
rm -rf "$LAMMPS_SRC_DIR"
mv "$LAMMPS_SRC_DIR.tmp" "$LAMMPS_SRC_DIR"
touch "$LAMMPS_SRC_DIR/.magisph-verified"
log "LAMMPS source unpacked: $LAMMPS_SRC_DIR"
