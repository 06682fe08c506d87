#!/usr/bin/env bash
# Reproduces every ratio to GUDHI that README.md and benchmark/RESULTS.md
# quote, in one go: builds and runs the benchmarks (homology,
# tangential complex without and with the removal of inconsistencies, the
# tangential tool's whole run against GUDHI's whole process,
# witness complexes) through scripts/run_benchmarks.sh, keeps their whole
# output in build/compare_with_gudhi.log (and on stderr as it runs), and
# prints one table of the ratios on stdout. About 15 minutes on 2 cores.
# Usage: scripts/compare_with_gudhi.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
log="$root/build/compare_with_gudhi.log"
mkdir -p "$root/build"
{
  bash "$root/scripts/run_benchmarks.sh" homology
  bash "$root/scripts/run_benchmarks.sh" tangential
  bash "$root/scripts/run_benchmarks.sh" tangential --removal --gudhi-max-points 200000
  bash "$root/scripts/run_benchmarks.sh" whole
  bash "$root/scripts/run_benchmarks.sh" witness
} 2>&1 | grep --line-buffered -v '^\[' | tee "$log" >&2
grep -q "GUDHI not found" "$log" && { echo "compare_with_gudhi: GUDHI was not found, no ratio to print (see $log)" >&2; exit 1; }
# A case is the last line that starts without a space; its ratio lines follow.
echo "| benchmark input | ratio |"
echo "|---|---|"
awk '/^== /{next} /^(ours|GUDHI) /{next} /^ *ratio/{sub(/^ +/, ""); printf "| %s | %s |\n", name, $0; next} /^[^ ]/{name=$0}' "$log"
echo
echo "(ratios ours / GUDHI are times: below 1 is faster here; the homology line gives GUDHI / ours; whole output: $log)"
