#!/usr/bin/env bash
# A Slurm job array that renders one animation in shards: each array task renders its own
# consecutive frames with `engine --headless --first-frame K --frames N`, so the files (named by
# the frame's global index) never collide and together are the sequence rendered whole, byte for
# byte. Not run by the tests; docs/engine.md explains it. Submit, e.g. 1000 frames in 20 tasks:
#
#   FRAMES=1000 SHARD=50 sbatch --array=0-19 scripts/render-slurm.sh scenes/solar_system.xml out
#
# Arguments: SCENE.xml OUT_DIR (shared by every node). Environment:
#   FRAMES   frames in the whole sequence (required)      SHARD  frames per array task (required)
#   FPS      frames per second (default 25)               SIZE   WIDTHxHEIGHT (default: the scene's)
#   ENGINE   the engine program (default: engine on PATH, e.g. from the orrery .deb)
#   ORRERY_GL        egl (default here: a GPU when the node has one), osmesa or auto
#   ORRERY_EGL_DEVICE  the EGL device index (unset: the first GPU EGL lists); set it when a node
#                      runs several tasks on several GPUs and Slurm does not confine each task to
#                      its own device.
#SBATCH --job-name=orrery-render
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
#SBATCH --output=orrery-render-%A_%a.log
set -euo pipefail

if [ $# -ne 2 ]; then
    echo "usage: FRAMES=N SHARD=M sbatch --array=0-K scripts/render-slurm.sh SCENE.xml OUT_DIR" >&2
    exit 2
fi
scene=$1
out=$2
: "${FRAMES:?FRAMES (frames in the whole sequence) must be set}"
: "${SHARD:?SHARD (frames per array task) must be set}"
: "${SLURM_ARRAY_TASK_ID:?run this as a Slurm job array (sbatch --array=...)}"
engine=${ENGINE:-engine}
export ORRERY_GL=${ORRERY_GL:-egl}

first=$((SLURM_ARRAY_TASK_ID * SHARD))
if [ "$first" -ge "$FRAMES" ]; then
    echo "task $SLURM_ARRAY_TASK_ID: frame $first is past the last frame $((FRAMES - 1)): nothing to do"
    exit 0
fi
count=$((FRAMES - first < SHARD ? FRAMES - first : SHARD))
mkdir -p "$out"
size=()
if [ -n "${SIZE:-}" ]; then
    size=(--size "$SIZE")
fi
echo "task $SLURM_ARRAY_TASK_ID: frames $first..$((first + count - 1)) on $(hostname)"
exec "$engine" "$scene" --headless --fps "${FPS:-25}" "${size[@]}" \
    --first-frame "$first" --frames "$count" -o "$out/frame_%06d.png"
