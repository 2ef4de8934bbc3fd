#!/usr/bin/env bash
# Installs every Debian package regrasp needs (idempotent; a no-op when all are present).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libgmp-dev libmpfr-dev libmpfi-dev libcgal-dev libeigen3-dev
  libboost-dev libboost-graph-dev libtbb-dev
  libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  librsvg2-bin  # rsvg-convert: PNG copies of the plan pictures
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
