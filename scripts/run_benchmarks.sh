#!/usr/bin/env bash
# Builds the benchmarks (with GUDHI alongside when libgudhi-dev is installed)
# and runs them; paste the output into benchmark/RESULTS.md with the machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_dependencies.sh" libgudhi-dev
"$root/scripts/configure.sh" -DMANIFOLD_RECONSTRUCTION_BUILD_BENCHMARKS=ON
# Usage: scripts/run_benchmarks.sh [homology|tangential|whole|witness] [arguments of that benchmark]
# (whole: the tangential tool's whole run on a point file against GUDHI's whole process)
which=${1:-all}
[ $# -gt 0 ] && shift
echo "== $(date -u +%F) on $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
if [ "$which" = all ] || [ "$which" = homology ]; then
  cmake --build "$root/build" --target benchmark_homology -j "$(nproc)"
  "$root/build/bin/benchmark_homology" "$@"
fi
if [ "$which" = all ] || [ "$which" = tangential ]; then
  cmake --build "$root/build" --target benchmark_tangential_complex -j "$(nproc)"
  "$root/build/bin/benchmark_tangential_complex" "$@"
fi
if [ "$which" = all ] || [ "$which" = whole ]; then
  cmake --build "$root/build" --target benchmark_whole_process -j "$(nproc)"
  "$root/build/bin/benchmark_whole_process" "$@"
fi
if [ "$which" = all ] || [ "$which" = witness ]; then
  cmake --build "$root/build" --target benchmark_witness_complex -j "$(nproc)"
  "$root/build/bin/benchmark_witness_complex" "$@"
fi
