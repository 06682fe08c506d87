#!/usr/bin/env bash
# Quick start, command 2: installs what is missing, builds everything, and runs
# the whole test suite. Extra arguments go to ctest (e.g. -L fast).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_dependencies.sh"
"$root/scripts/configure.sh"
cmake --build "$root/build" -j "$(nproc)"
cd "$root/build"
ctest --output-on-failure -j "$(nproc)" "$@"
