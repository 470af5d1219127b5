#!/usr/bin/env bash
# Install the Debian build dependencies that are missing; nothing if all are there.
source "$(dirname "$0")/common.sh"

pkgs=(cmake make g++ ccache libopenmpi-dev openmpi-bin libeigen3-dev libgtest-dev
      python3-venv python3-dev curl xz-utils ca-certificates)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  log "Debian build dependencies present"
  exit 0
fi
sudo=()
if [[ $(id -u) != 0 ]]; then
  command -v sudo >/dev/null || die "need root or sudo to install: ${missing[*]}"
  sudo=(sudo)
fi
log "installing: ${missing[*]}"
"${sudo[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
