#!/usr/bin/env bash
# Sets everything up, builds, and renders a scene headless to a PNG (the built-in demo scene when none is given).
#   scripts/run.sh                       -> lucerna.png of the demo scene
#   scripts/run.sh scene.obj -o out.png  -> any `lucerna render` arguments
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release >/dev/null
# Only what `lucerna render` needs (the executable and its libraries); scripts/test.sh builds the tests, fuzzers and
# benches.
cmake --build --preset release -j "$(nproc)" --target lucerna
if [ $# -eq 0 ]; then set -- -o lucerna.png; fi
exec ./build/release/src/lucerna render "$@"
