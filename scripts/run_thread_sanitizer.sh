#!/usr/bin/env bash
# ThreadSanitizer on the parallel paths: a build in build-tsan/ of the
# tangential and witness complex tests and tools only, then the tests that
# run them on several threads; any data race reported
# fails the run. The parallel loops run on std::threads there
# (CGAL_SIMPLICIAL_COMPLEX_D_STD_THREADS): libtbb is not instrumented, and
# TSan would report each hand-over of work through its scheduler as a race.
# Extra arguments go to ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_dependencies.sh"
flags="-O1 -g -fsanitize=thread -fno-omit-frame-pointer -DCGAL_SIMPLICIAL_COMPLEX_D_STD_THREADS"
cmake -S "$root" -B "$root/build-tsan" -DCMAKE_BUILD_TYPE=None -DBUILD_TESTING=ON -DMANIFOLD_RECONSTRUCTION_BUILD_DEMO=OFF \
      "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread" >/dev/null
cmake --build "$root/build-tsan" -j "$(nproc)" --target test_tangential_complex_reconstruction \
      reconstruct_with_tangential_complex test_witness_complex reconstruct_with_witness_complex
cd "$root/build-tsan"
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1"
ctest --output-on-failure -j 1 \
      -R 'Parallel|ThreeSphere|tangential_tool_(one|two|four)_thread|tangential_tool_(four_)?threads_give|witness_tool_threads' "$@"
