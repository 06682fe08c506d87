#!/usr/bin/env bash
# Builds the benchmarks (with GUDHI alongside when libgudhi-dev is installed)
# and runs them; paste the output into benchmark/RESULTS.md with the machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_dependencies.sh" libgudhi-dev
"$root/scripts/configure.sh" -DMANIFOLD_RECONSTRUCTION_BUILD_BENCHMARKS=ON
cmake --build "$root/build" --target benchmark_homology -j "$(nproc)"
echo "== $(date -u +%F) on $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
"$root/build/bin/benchmark_homology" "$@"
