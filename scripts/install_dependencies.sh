#!/usr/bin/env bash
# Installs the Debian 12 packages this project needs, only those missing.
# Usage: scripts/install_dependencies.sh [extra-package ...]
set -euo pipefail

packages=(
  build-essential cmake ninja-build libcgal-dev libeigen3-dev libboost-dev libboost-program-options-dev
  libtbb-dev libgmp-dev libmpfr-dev nlohmann-json3-dev libgtest-dev doxygen graphviz
  qt6-base-dev libqt6opengl6-dev xvfb xauth libgl1-mesa-dri fonts-dejavu-core  # the Qt6 demo and its tests (OpenGL under Xvfb)
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "Installing missing packages: ${missing[*]}" >&2
if [ "$(id -u)" -eq 0 ]; then sudo=(); elif command -v sudo >/dev/null; then sudo=(sudo); else
  echo "error: missing packages (${missing[*]}) and not root: install them and rerun" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
