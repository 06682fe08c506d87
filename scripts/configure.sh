#!/usr/bin/env bash
# Configures build/ (Release, tests on); extra arguments go to cmake. A new
# build directory uses Ninja (installed by install_dependencies.sh), which
# keeps both cores busy across targets where make's per-target order leaves
# one idle; an existing one keeps its generator.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/generator.sh"
cmake -S "$root" -B "$root/build" $(generator_for "$root/build") -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON "$@" >/dev/null
