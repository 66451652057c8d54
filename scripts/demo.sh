#!/usr/bin/env bash
# The README's main-job command: installs what is missing, builds, and renders the headless GL test
# picture (until the engine's demo scene replaces it) to build/release/demo.png.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target orrery-glinfo
out=build/release/demo.png
build/release/apps/glinfo/orrery-glinfo "$out"
echo "demo: wrote $(pwd)/$out"
