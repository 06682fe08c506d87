#!/usr/bin/env bash
# Quick start, command 1: installs what is missing, builds, and runs the main
# job on bundled data.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_dependencies.sh"
"$root/scripts/configure.sh"
cmake --build "$root/build" --target analyze_complex -j "$(nproc)"
"$root/build/bin/analyze_complex" --input "$root/data/complexes/klein_bottle_R4.sc"
