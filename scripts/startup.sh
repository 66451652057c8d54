#!/usr/bin/env bash
# The first picture's cost: the whole `engine SCENE --headless -o OUT.png --size 1280x720`
# process, start to exit (parse, models, textures, context, shaders, one frame, PNG), run
# RUNS times (default 5) after one untimed warm-up run (page cache), wall and CPU seconds each
# and the median. The lead's figures in docs/PERFORMANCE.md come from this script.
#
#   scripts/startup.sh [BUILD_DIR] [SCENE]      defaults: build/release, its solar_system.xml
#   RUNS=9 LP_NUM_THREADS=2 scripts/startup.sh
#   PERF=1 scripts/startup.sh                   also records `perf record -g` of one run
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build/release}
scene=${2:-$build/scenes/solar_system.xml}
runs=${RUNS:-5}
engine="$build/apps/engine/engine"
[ -x "$engine" ] || { echo "startup.sh: no $engine (build the engine target first)" >&2; exit 2; }
[ -f "$scene" ] || { echo "startup.sh: no $scene (build the demo-scene target first)" >&2; exit 2; }
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cmd=("$engine" "$scene" --headless -o "$out/x.png" --size 1280x720)
"${cmd[@]}" # warm-up, untimed
echo "LP_NUM_THREADS=$LP_NUM_THREADS; $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"
walls=()
for ((i = 0; i < runs; ++i)); do
    /usr/bin/time -f '%e %U %S' -o "$out/time" "${cmd[@]}"
    read -r wall user sys <"$out/time"
    cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN {printf "%.2f", u + s}')
    echo "run $((i + 1)): ${wall} s wall, ${cpu} s CPU"
    walls+=("$wall")
done
median=$(printf '%s\n' "${walls[@]}" | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
echo "median wall: ${median} s"
if [ "${PERF:-0}" = 1 ]; then
    perf record -g -o "$build/startup.perf.data" -- "${cmd[@]}"
    echo "profile: perf report -i $build/startup.perf.data"
fi
