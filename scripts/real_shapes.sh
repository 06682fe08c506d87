#!/usr/bin/env bash
# The real-shapes benchmark (benchmark/real_shapes/): CGAL's test meshes from
# Debian's libcgal-demo, sampled by area (seeded), reconstructed by the
# tangential tool with its defaults and, side by side on the same samples, by
# GUDHI's tangential complex and CGAL's Advancing Front; right / partial /
# wrong per shape against each mesh's own truth, and the times.
# With --witness first: the witness tool on its development meshes and seeded
# surfaces, judged against the mesh and what the sample resolves.
# Usage: scripts/real_shapes.sh [--witness] [run_real_shapes.py options] [mesh names]
#        (default: the development set of 21 meshes, 10^4 points, seed 1)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
witness=false
if [ "${1:-}" = --witness ]; then witness=true; shift; fi
"$root/scripts/install_dependencies.sh" libgudhi-dev libcgal-demo python3-numpy python3-scipy python3-gudhi
"$root/scripts/configure.sh" -DMANIFOLD_RECONSTRUCTION_BUILD_BENCHMARKS=ON
if $witness; then
  cmake --build "$root/build" --target reconstruct_with_witness_complex -j "$(nproc)"
else
  cmake --build "$root/build" --target reconstruct_with_tangential_complex benchmark_real_shape_peers -j "$(nproc)"
fi
data="$root/build/cgal_data"
if [ ! -d "$data/data/meshes" ]; then
  mkdir -p "$data"
  tar -xzf "$(dpkg -L libcgal-demo libcgal-dev 2>/dev/null | grep -m1 '/data.tar.gz$')" -C "$data"
fi
echo "== $(date -u +%F) on $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
if $witness; then
  exec /usr/bin/python3 "$root/benchmark/real_shapes/run_real_shapes.py" --tool "$root/build/bin/reconstruct_with_witness_complex" \
    --meshes "$data/data/meshes" --work "$root/build/real_shapes_witness" "$@"
fi
/usr/bin/python3 "$root/benchmark/real_shapes/run_real_shapes.py" --tool "$root/build/bin/reconstruct_with_tangential_complex" \
  --peers "$root/build/bin/benchmark_real_shape_peers" --meshes "$data/data/meshes" --work "$root/build/real_shapes" "$@"
