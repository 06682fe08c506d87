#!/usr/bin/env bash
# Quick start, command 1: installs what is missing, builds, and runs the main
# job on bundled data.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_dependencies.sh"
"$root/scripts/configure.sh"
cmake --build "$root/build" --target reconstruct_with_tangential_complex -j "$(nproc)"
"$root/build/bin/reconstruct_with_tangential_complex" --input "$root/data/gudhi/tore3D_1307.off" \
  --intrinsic-dimension 2 --output "$root/build/torus_reconstruction.off" --report "$root/build/torus_reconstruction.json"
