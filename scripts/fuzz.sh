#!/usr/bin/env bash
# Builds the fuzz preset (clang-14, libFuzzer, ASan + UBSan) and runs every fuzz target of its
# manifest for SECONDS seconds each (default 60), one after the other.
#   scripts/fuzz.sh [SECONDS]
# Seeds: tests/fuzz/seeds/<target>/, tests/data/regressions/<reader>/, the repository's scenes and
# the course's files of the target's kind (../shared/conformance), copied into
# build/fuzz/seeds/<target>/. The corpus each run grows is kept in build/fuzz/corpus/<target>/.
# Crashes are written to build/fuzz/artifacts/<target>/; the script then exits with status 1 and
# says how to minimise a crash into a regression input under tests/data/regressions/<reader>/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds=${1:-60}
if ! [[ $seconds =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
    echo "usage: scripts/fuzz.sh [SECONDS]   (SECONDS: a whole number >= 1, default 60)" >&2
    exit 2
fi
scripts/install-deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
build=$PWD/build/fuzz
manifest=$build/fuzzers.tsv
[ -s "$manifest" ] || { echo "fuzz: no targets in $manifest" >&2; exit 1; }

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=()
while IFS=$'\t' read -r name exe dict pattern seed_dirs; do
    [ -n "$name" ] || continue
    seeds=$build/seeds/$name
    corpus=$build/corpus/$name
    artifacts=$build/artifacts/$name
    rm -rf "$seeds"
    mkdir -p "$seeds" "$corpus" "$artifacts"
    IFS=';' read -r -a dirs <<<"$seed_dirs"
    for dir in "${dirs[@]}"; do
        [ -d "$dir" ] || continue
        prefix=$(basename "$dir")
        # Small files only: the largest seed sets libFuzzer's input size.
        find "$dir" -maxdepth 1 -type f -name "$pattern" -size -256k -print0 |
            while IFS= read -r -d '' file; do cp "$file" "$seeds/$prefix-$(basename "$file")"; done
    done
    options=(-max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1
        -artifact_prefix="$artifacts/")
    [ "$dict" != "-" ] && options+=(-dict="$dict")
    echo "fuzz: $name for ${seconds}s ($(ls "$seeds" | wc -l) seeds, corpus $(ls "$corpus" | wc -l))"
    if "$exe" "${options[@]}" "$corpus" "$seeds" >"$build/$name.log" 2>&1; then
        grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$build/$name.log" | tail -2 || true
    else
        echo "fuzz: $name FAILED (log: $build/$name.log)"
        tail -n 30 "$build/$name.log"
        failed+=("$name")
    fi
done <"$manifest"

if [ ${#failed[@]} -gt 0 ]; then
    cat >&2 <<MSG
fuzz: crashes in: ${failed[*]}. Each crash input is in build/fuzz/artifacts/<target>/. Minimise it:
  build/fuzz/fuzz/fuzz_<target> -minimize_crash=1 -runs=100000 -exact_artifact_path=MIN CRASH
fix the reader, and add MIN under tests/data/regressions/<reader>/ (the normal suite then runs it).
MSG
    exit 1
fi
echo "fuzz: every target ran ${seconds}s without a crash"
