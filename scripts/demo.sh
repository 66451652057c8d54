#!/usr/bin/env bash
# The README's main-job command: installs what is missing, builds the engine and the demo scene
# (release preset), and shows the solar system: in a window when a display is available, else
# rendered headless to build/release/demo.png (and says where).
#   scripts/demo.sh [ENGINE OPTIONS...]     e.g. scripts/demo.sh --time 30 --pause
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target engine demo-scene
engine=build/release/apps/engine/engine
scene=build/release/scenes/solar_system.xml

if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
    echo "demo: opening $scene (F1 menu, Esc quits; keys in docs/engine.md)"
    if "$engine" "$scene" "$@"; then
        exit 0
    fi
    echo "demo: the window did not open; rendering headless instead" >&2
fi

out=build/release/demo.png
"$engine" "$scene" --headless -o "$out" --time 10 "$@"
echo "demo: no display here; rendered the demo at t = 10 s to $(pwd)/$out"
