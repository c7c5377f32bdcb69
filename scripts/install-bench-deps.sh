#!/usr/bin/env bash
# Optional packages for `make bench` only: Open3D, the tracking peer (tests/bench/peer).
# Kept out of install-deps.sh: libopen3d-dev pulls a large tree (filament, embree, VTK-free
# but with librealsense, assimp, ...), which `make test` does not need. Idempotent.
set -euo pipefail
PACKAGES=(libopen3d-dev)
missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then missing+=("$p"); fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-bench-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
