#!/usr/bin/env bash
# Usage: gltfpack_test.sh GENERATOR WORKDIR TEAPOT_PATCH GLTFPACK
# gltfpack (meshoptimizer, an independent glTF reader) must load every glTF the generator writes
# and see the documented vertex and triangle counts. Exit 77 (skipped) without gltfpack.
set -u
gen=$1
work=$2
teapot=$3
gltfpack=${4:-}
if [ -z "$gltfpack" ] || [ ! -x "$gltfpack" ]; then
    echo "SKIP: gltfpack not installed (Debian package gltfpack; scripts/install-deps.sh installs it)"
    exit 77
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}

# check OUT TRIANGLES VERTICES GENERATOR_ARGS...: gltfpack -i OUT succeeds and reports the counts.
check() {
    local out=$1 triangles=$2 vertices=$3
    shift 3
    "$gen" "$@" "$out" || { fail "generator $* $out exited $?"; return; }
    "$gltfpack" -v -i "$out" -o "packed-$out.glb" >report.txt 2>&1 ||
        { fail "gltfpack -i $out failed: $(cat report.txt)"; return; }
    grep -qF "input: 1 mesh primitives ($triangles triangles, $vertices vertices)" report.txt ||
        fail "gltfpack read $out as: $(grep '^input' report.txt)"
    grep -qi -e warning -e error report.txt && fail "gltfpack complained about $out: $(cat report.txt)"
    [ -s "packed-$out.glb" ] || fail "gltfpack wrote no output for $out"
}

# Counts from the primitives' documented formulas (generator PRIMITIVE --help).
check sphere.glb 960 559 sphere 1 32 16
check sphere.gltf 960 559 sphere 1 32 16
check sphere-tangents.glb 960 559 sphere 1 32 16 --tangents
check box.gltf 108 96 box 2 3 --tangents
check torus.glb 192 117 torus 0.5 1.5 12 8
check plane-u32.glb 180000 90601 plane 2 300 # more than 65535 vertices: 32-bit indices
check teapot.glb 6400 3872 patch "$teapot" 10

if [ $failures -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo "gltfpack read every glTF the generator wrote"
