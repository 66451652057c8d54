#!/usr/bin/env bash
# Usage: cli_test.sh GENERATOR WORKDIR TEAPOT_PATCH
# Runs the generator on good and bad command lines and checks exit status, stderr and files.
set -u
gen=$1
work=$2
teapot=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0

fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}

# good NAME EXPECTED_FIRST_LINE ARGS...: exit 0, empty stderr, the file exists with that header.
good() {
    local out=$1 header=$2
    shift 2
    rm -f "$out"
    "$gen" "$@" >stdout.txt 2>stderr.txt
    local rc=$?
    [ $rc -eq 0 ] || fail "$* exited $rc: $(cat stderr.txt)"
    [ -s stderr.txt ] && fail "$* wrote to stderr: $(cat stderr.txt)"
    [ -f "$out" ] || fail "$* did not write $out"
    [ -f "$out" ] && [ "$(head -n 1 "$out" | tr -d '\r')" = "$header" ] ||
        fail "$* wrote $out with first line '$(head -n 1 "$out" 2>/dev/null)', expected '$header'"
}

# bad OUT EXPECTED_SUBSTRING ARGS...: exit 2, one stderr line `generator: error: ...` holding
# the substring, nothing on stdout, OUT not created and no temporary left in the folder. A run
# that hangs is stopped after 60 s (status 124) and fails.
bad() {
    local out=$1 expect=$2
    shift 2
    rm -f "$out"
    local before
    before=$(ls -A | grep -v -e '^stdout.txt$' -e '^stderr.txt$' | sort)
    timeout 60 "$gen" "$@" >stdout.txt 2>stderr.txt
    local rc=$?
    [ $rc -eq 2 ] || fail "'$*' exited $rc, expected 2"
    [ "$(wc -l <stderr.txt)" -eq 1 ] || fail "'$*' wrote $(wc -l <stderr.txt) stderr lines: $(cat stderr.txt)"
    grep -q '^generator: error: ' stderr.txt || fail "'$*' stderr lacks 'generator: error:': $(cat stderr.txt)"
    grep -qF -- "$expect" stderr.txt || fail "'$*' stderr lacks '$expect': $(cat stderr.txt)"
    [ -s stdout.txt ] && fail "'$*' wrote to stdout"
    [ -n "$out" ] && [ -e "$out" ] && fail "'$*' left $out behind"
    local after
    after=$(ls -A | grep -v -e '^stdout.txt$' -e '^stderr.txt$' | sort)
    [ "$before" = "$after" ] || fail "'$*' changed the folder: '$before' -> '$after'"
}

# The course's command lines (MANIFEST.md).
good plane_2_3.3d "orrery-3d 1" plane 2 3 plane_2_3.3d
good box_2_3.3d "orrery-3d 1" box 2 3 box_2_3.3d
good sphere_1_10_10.3d "orrery-3d 1" sphere 1 10 10 sphere_1_10_10.3d
good cone_1_2_4_3.3d "orrery-3d 1" cone 1 2 4 3 cone_1_2_4_3.3d
good cylinder.3d "orrery-3d 1" cylinder 1 2 8 2 cylinder.3d
good torus.3d "orrery-3d 1" torus 0.5 1.5 8 6 torus.3d
good torus.obj "# orrery geometry: 63 vertices, 96 triangles" torus 0.5 1.5 8 6 torus.obj
good tangents.3d "orrery-3d 1" sphere 1 4 3 tangents.3d --tangents
grep -q '^layout position normal uv tangent$' tangents.3d || fail "--tangents did not store tangents"
# --uv course: the plane's cells get their own corners (4 d^2 vertices), the rest as without it.
good plane_course.3d "orrery-3d 1" plane 2 3 plane_course.3d --uv course
grep -q '^vertices 36$' plane_course.3d || fail "plane 2 3 --uv course should have 36 vertices"
good plane_2021.3d "orrery-3d 1" plane 2 3 plane_2021.3d --uv course-2021
grep -q '^vertices 36$' plane_2021.3d || fail "plane 2 3 --uv course-2021 should have 36 vertices"
good box_uv.3d "orrery-3d 1" box 2 3 box_uv.3d --uv course
cmp -s box_uv.3d box_2_3.3d || fail "box --uv course should be the box without it"
good plane_orrery.3d "orrery-3d 1" plane 2 3 plane_orrery.3d --uv orrery
cmp -s plane_orrery.3d plane_2_3.3d || fail "--uv orrery should be the default mapping"
bad uv.3d "--uv: expected orrery, course or course-2021" plane 2 3 uv.3d --uv blender
bad uv.3d "--uv needs a value" plane 2 3 uv.3d --uv
bad uv.3d "cannot be combined with --tangents" plane 2 3 uv.3d --uv course --tangents
grep -q '^vertices 119$' sphere_1_10_10.3d || fail "sphere 1 10 10 should have 119 vertices"
grep -q '^triangles 180$' sphere_1_10_10.3d || fail "sphere 1 10 10 should have 180 triangles"

# glTF by extension (any case): GLB starts with the magic "glTF", version 2; .gltf is JSON.
for out in sphere.glb SPHERE.GLB; do
    rm -f "$out"
    "$gen" sphere 1 32 16 "$out" --tangents >stdout.txt 2>stderr.txt || fail "sphere $out exited $?"
    [ -s stderr.txt ] && fail "sphere $out wrote to stderr: $(cat stderr.txt)"
    [ "$(head -c 4 "$out" 2>/dev/null)" = glTF ] || fail "$out does not start with 'glTF'"
    [ "$(od -An -tu4 -j4 -N4 "$out" | tr -d ' ')" = 2 ] || fail "$out is not GLB version 2"
    [ "$(od -An -tu4 -j8 -N4 "$out" | tr -d ' ')" = "$(wc -c <"$out" | tr -d ' ')" ] ||
        fail "$out: the GLB header's length is not the file's size"
done
"$gen" sphere 1 4 3 sphere.gltf >stdout.txt 2>stderr.txt || fail "sphere sphere.gltf exited $?"
grep -q '^{"asset":{"version":"2.0","generator":"Orrery ' sphere.gltf || fail "sphere.gltf: bad asset"
grep -qF '"uri":"data:application/octet-stream;base64,' sphere.gltf || fail "sphere.gltf: no data URI"

# Help: exit 0 on stdout, for all and per primitive.
"$gen" --help >help.txt 2>&1 || fail "--help exited $?"
grep -q 'generator sphere RADIUS SLICES STACKS OUT' help.txt || fail "--help lacks the sphere line"
"$gen" sphere --help >help.txt 2>&1 || fail "sphere --help exited $?"
grep -q 'usage: generator sphere RADIUS SLICES STACKS OUT' help.txt || fail "sphere --help: $(cat help.txt)"
rm -f help.txt

# Bad input.
bad "" "missing PRIMITIVE"
bad x.3d "unknown primitive 'pyramid'" pyramid 1 2 x.3d
bad x.3d "sphere: expected 4 arguments, got 3" sphere 1 10 x.3d
bad x.3d "sphere: expected 4 arguments, got 5" sphere 1 10 10 10 x.3d
bad x.3d "sphere RADIUS must be a number, got 'one'" sphere one 10 10 x.3d
bad x.3d "sphere RADIUS must be > 0, got '0'" sphere 0 10 10 x.3d
bad x.3d "sphere RADIUS must be > 0, got '-1'" sphere -1 10 10 x.3d
bad x.3d "sphere RADIUS must be finite, got 'nan'" sphere nan 10 10 x.3d
bad x.3d "sphere RADIUS must be finite, got 'inf'" sphere inf 10 10 x.3d
bad x.3d "sphere SLICES must be >= 3, got 2" sphere 1 2 10 x.3d
bad x.3d "sphere SLICES must be a whole number, got '3.5'" sphere 1 3.5 10 x.3d
bad x.3d "sphere STACKS must be >= 2, got 1" sphere 1 10 1 x.3d
bad x.3d "cone STACKS must be >= 1, got 0" cone 1 2 4 0 x.3d
bad x.3d "plane DIVISIONS must be >= 1, got 0" plane 2 0 x.3d
bad x.3d "box LENGTH must be a number, got '2x'" box 2x 3 x.3d
bad x.3d "torus OUTER must be > INNER" torus 2 1 8 8 x.3d
bad x.3d "cylinder SLICES is too large" cylinder 1 1 99999999999 2 x.3d
bad x.3d "mesh too large" sphere 1 100000 100000 x.3d
bad x.3d "mesh too large" box 1 60000 x.3d
bad x.3d "unknown option '--fast'" sphere 1 4 4 x.3d --fast
bad x.3d "missing.patch: cannot open" patch missing.patch 10 x.3d
printf '1\n0, 1, 2\n' >broken.patch
bad x.3d "broken.patch:2: patch 1: expected 16 comma-separated values, got 3" patch broken.patch 10 x.3d
bad "" "no_such_dir/x.3d: cannot write" sphere 1 4 4 no_such_dir/x.3d
bad "" "no_such_dir/x.glb: cannot write" sphere 1 4 4 no_such_dir/x.glb
echo keep >keep.glb
bad "" "sphere SLICES must be >= 3" sphere 1 2 4 keep.glb
[ "$(cat keep.glb)" = keep ] || fail "a failed run changed an existing .glb"
rm -f keep.glb
mkdir -p adir
bad "" "adir: cannot write: it exists and is not a regular file" sphere 1 4 4 adir
rm -rf adir broken.patch

# Hostile input (issue 12).
# Inputs that are not regular files are refused, never opened for a blocking read.
mkfifo pipe.patch
bad x.3d "pipe.patch: is a named pipe (FIFO), not a regular file" patch pipe.patch 10 x.3d
rm -f pipe.patch
bad x.3d "/dev/zero: is a character device, not a regular file" patch /dev/zero 10 x.3d
# A patch set without patches would be an empty model.
printf '0\n0\n' >empty.patch
bad x.3d "empty.patch:1: the patch count is 0: a patch file needs at least one patch" patch empty.patch 10 x.3d
rm -f empty.patch
# The number rule of every reader, on the command line too; arguments are escaped and clipped.
bad x.3d "sphere RADIUS must be a number, got '+-1'" sphere +-1 10 10 x.3d
bad x.3d "sphere RADIUS must be a number, got '\xFF\x1B[1m'" sphere $'\xff\x1b[1m' 10 10 x.3d
bad x.3d "sphere RADIUS is out of the float range, got '1e39'" sphere 1e39 10 10 x.3d
bad x.3d "sphere RADIUS must be > 0, got '1e-50'" sphere 1e-50 10 10 x.3d
long=$(printf 'y%.0s' $(seq 100000))
bad x.3d "unknown primitive 'yyyyyyyyyyyyyyyyyyyyyyyy...' (expected" "$long" 1 2 x.3d
[ "$(wc -c <stderr.txt)" -lt 200 ] || fail "a 100 000 character argument was echoed whole"
bad x.3d "sphere SLICES must be a whole number, got 'yyyyyyyyyyyyyyyyyyyyyyyy...'" sphere 1 "$long" 4 x.3d
# Memory: the mesh size check honours the address-space limit of the process (ulimit -v), and a
# file too large to hold is an error naming it. Sanitizer builds reserve terabytes of address
# space and cannot run under ulimit -v: skipped there.
if (ulimit -v 400000 && "$gen" --help >/dev/null 2>&1); then
    (
        failures=0
        ulimit -v 400000
        bad x.3d "mesh too large: 4003999 vertices need about 0.9 GiB, more than the" sphere 1 2000 2000 x.3d
        grep -qF "that the address-space limit (ulimit -v) leaves this process" stderr.txt ||
            fail "the address-space limit is not named: $(cat stderr.txt)"
        truncate -s 60M big.patch
        ulimit -v 60000
        bad x.3d "big.patch: the file is 60 MiB: out of memory reading it" patch big.patch 1 x.3d
        rm -f big.patch
        exit $failures
    ) || failures=$((failures + 1))
else
    echo "SKIP: the generator does not start under ulimit -v (a sanitizer build)"
fi
# Output safety: a FIFO or a device is never replaced; a name of NAME_MAX (255) characters is
# written (the temporary file's name is short, not the name with a suffix); a folder that takes no
# files is named with the reason of creating a file there.
mkfifo out.fifo.3d
bad "" "out.fifo.3d: cannot write: it exists and is not a regular file" sphere 1 4 4 out.fifo.3d
[ -p out.fifo.3d ] || fail "the FIFO output was replaced"
rm -f out.fifo.3d
bad "" "/dev/null: cannot write: it exists and is not a regular file" sphere 1 4 4 /dev/null
[ -c /dev/null ] || fail "/dev/null was replaced"
longest=$(printf 'n%.0s' $(seq 252)).3d
good "$longest" "orrery-3d 1" sphere 1 4 3 "$longest"
[ "$(ls -A | grep -c '^\.orrery-')" -eq 0 ] || fail "a temporary file was left behind"
rm -f "$longest"
bad "" "/proc/x.3d: cannot write: cannot create a file in folder '/proc': " sphere 1 4 4 /proc/x.3d
bad "" "no_such_dir/x.3d: cannot write: the folder 'no_such_dir' does not exist" sphere 1 4 4 no_such_dir/x.3d
# An existing file survives a failed run untouched.
echo keep >keep.3d
bad "" "sphere SLICES must be >= 3" sphere 1 2 4 keep.3d
[ "$(cat keep.3d)" = keep ] || fail "a failed run changed an existing output file"

# The Utah teapot (the repository's data/teapot.patch).
good bezier_10.3d "orrery-3d 1" patch "$teapot" 10 bezier_10.3d
grep -q '^triangles 6400$' bezier_10.3d || fail "teapot at level 10 should have 6400 triangles"
good bezier_2.3d "orrery-3d 1" bezier "$teapot" 2 bezier_2.3d
bad x.3d "patch LEVEL must be >= 1, got 0" patch "$teapot" 0 x.3d
# A patch file cut short names the line where it ends.
head -c 2000 "$teapot" >cut.patch
bad x.3d "cut.patch:" patch cut.patch 10 x.3d
rm -f cut.patch

if [ $failures -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo "generator command line: all checks passed"
