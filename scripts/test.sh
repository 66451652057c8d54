#!/usr/bin/env bash
# The README's test command: installs the missing Debian packages, then configures, builds and runs
# the whole suite (CPU; GL headless under auto = EGL when it gives 4.5 core, the goldens again under
# OSMesa; window under Xvfb; the install + consumer and .deb tests; benchmark smoke runs) with the ci
# preset.
#   scripts/test.sh            ci preset (RelWithDebInfo, warnings are errors)
#   scripts/test.sh PRESET     any workflow preset: dev, release, asan, geometry, scene, render, postfx
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/install-deps.sh
preset=${1:-ci}
exec cmake --workflow --preset "$preset"
