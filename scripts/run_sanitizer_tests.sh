#!/usr/bin/env bash
# A second build, with AddressSanitizer and UndefinedBehaviorSanitizer, in
# build-sanitizers/, that runs the fast tests (CTest label `fast`) but the
# repeats of a run on other thread counts (label `thread_count`: they check
# determinism, which the release run does); any report fails the run. Extra
# arguments go to ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_dependencies.sh"
flags="-O1 -g1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
source "$root/scripts/generator.sh"
cmake -S "$root" -B "$root/build-sanitizers" $(generator_for "$root/build-sanitizers") -DCMAKE_BUILD_TYPE=None -DBUILD_TESTING=ON -DMANIFOLD_RECONSTRUCTION_BUILD_DEMO=OFF \
      "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" \
      "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined" "-DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
cmake --build "$root/build-sanitizers" -j "$(nproc)"
cd "$root/build-sanitizers"
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --output-on-failure -j "$(nproc)" -L fast -LE thread_count "$@"
