#!/usr/bin/env bash
# Runs every benchmark in full from the release preset and writes one JSON file per executable to
# build/release/bench-results/. Extra arguments go to every benchmark (e.g. --benchmark_filter=Sphere).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
out=build/release/bench-results
mkdir -p "$out"
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}
echo "LP_NUM_THREADS=$LP_NUM_THREADS; $(nproc) cores; $(uname -srm)" | tee "$out/machine.txt"
for exe in build/release/benchmarks/*; do
    [ -x "$exe" ] || continue
    name=$(basename "$exe")
    echo "== $name"
    "$exe" --benchmark_out="$out/$name.json" --benchmark_out_format=json "$@"
done
echo "results in $out/"
