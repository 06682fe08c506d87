#!/usr/bin/env bash
# Builds the libFuzzer harnesses of test/fuzz/ with clang (AddressSanitizer
# and UndefinedBehaviorSanitizer on, assertions on) in build-fuzz/ and fuzzes
# each for SECONDS (default 600), two at a time, from the seeds of
# test/fuzz/corpus/ (and, for the readers, the malformed-input corpus). Failing inputs land in build-fuzz/crashes/; copy each
# into the harness's corpus folder once fixed, so that CTest replays it.
# Usage: scripts/run_fuzzers.sh [SECONDS] [HARNESS...]   (off ply txt sc xyz reconstructions)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}
[ $# -gt 0 ] && shift
harnesses=${*:-off ply txt sc xyz reconstructions}
"$root/scripts/install_dependencies.sh" clang  # libFuzzer comes with it (libclang-common-14-dev)
out="$root/build-fuzz"
mkdir -p "$out/crashes"
flags=(-std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -I"$root/Simplicial_complex_d/include" -I"$root/Tangential_complex_reconstruction/include"
       -I"$root/Witness_complex/include" -I/usr/include/eigen3)
for h in $harnesses; do
  if [ "$h" = reconstructions ]; then
    src="$root/test/fuzz/fuzz_reconstructions.cpp"; defs=()
  else
    src="$root/test/fuzz/fuzz_readers.cpp"; defs=(-DFUZZ_EXTENSION="\".$h\"")
  fi
  # Rebuilt when the harness or any header of the packages is newer.
  if [ ! -e "$out/fuzz_$h" ] || [ -n "$(find "$src" "$root"/*/include -newer "$out/fuzz_$h" -type f | head -1)" ]; then
    clang++ "${flags[@]}" "${defs[@]}" "$src" -o "$out/fuzz_$h" -lgmp -lmpfr
  fi
done
run() {
  local h=$1 work="$out/corpus_$1"
  mkdir -p "$work"
  "$out/fuzz_$h" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/crashes/$h-" "$work" "$root/test/fuzz/corpus/$h" \
    $([ "$h" = reconstructions ] || echo "$root/test/Simplicial_complex_d/bad_input") >"$out/fuzz_$h.log" 2>&1
  echo "$h: exit $?, $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$out/fuzz_$h.log" | grep -o '[0-9]*$') runs, $(ls "$work" | wc -l) corpus inputs"
}
status=0
set -- $harnesses
while [ $# -gt 0 ]; do
  run "$1" & a=$!
  if [ $# -gt 1 ]; then run "$2" & b=$!; wait $b || status=1; shift; fi
  wait $a || status=1
  shift
done
ls "$out/crashes"
exit $status
