#!/usr/bin/env bash
# Smoke test of `lucerna view` in a real window: starts a private Xvfb when DISPLAY is unset, draws the demo scene
# for a few scripted frames (checking for GL errors), measures the frame rate, and with --docs re-renders the README
# screenshot of the viewer with its interface (docs/images/viewer.png).
#   usage: scripts/viewer_smoke.sh [--docs] [LUCERNA_EXECUTABLE]
# The picture-for-picture comparison with `lucerna render` is in tests/app/viewer_test.cpp (ctest -L app).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
docs=0
if [ "${1:-}" = "--docs" ]; then docs=1; shift; fi
exe="${1:-$root/build/release/src/lucerna}"
[ -x "$exe" ] || { echo "viewer_smoke.sh: $exe not found (build first: cmake --build --preset release)" >&2; exit 1; }

work="$(mktemp -d)"
xvfb_pid=""
cleanup() {
    if [ -n "$xvfb_pid" ]; then kill "$xvfb_pid" 2>/dev/null || true; wait "$xvfb_pid" 2>/dev/null || true; fi
    rm -rf "$work"
}
trap cleanup EXIT

if [ -z "${DISPLAY:-}" ]; then
    command -v Xvfb >/dev/null || { echo "viewer_smoke.sh: no DISPLAY and no Xvfb (apt-get install xvfb)" >&2; exit 1; }
    # -displayfd: the server picks a free display and writes its number once it accepts connections.
    exec 3<> "$work/display"
    Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp 2>/dev/null &
    xvfb_pid=$!
    for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
    [ -s "$work/display" ] || { echo "viewer_smoke.sh: Xvfb did not start" >&2; exit 1; }
    export DISPLAY=":$(head -n1 "$work/display")"
fi
echo "viewer_smoke.sh: DISPLAY=$DISPLAY"

"$exe" view --frames 5 --debug-gl --screenshot "$work/demo.png" -q
"$exe" view --frames 5 --debug-gl --show-ui --set markers=on --set normal_maps=off --mode deferred \
    --screenshot "$work/ui.png" -q
echo "viewer_smoke.sh: demo scene and interface drawn without GL errors"
# Frame rate without vsync at the default 1280x720 (the first frame, which compiles shaders, is not counted).
"$exe" view --frames 60 --set vsync=off

if [ "$docs" = 1 ]; then
    mkdir -p "$root/docs/images"
    "$exe" view --frames 40 --show-ui --set markers=on --set vsync=off --screenshot "$root/docs/images/viewer.png" -q
    echo "viewer_smoke.sh: wrote docs/images/viewer.png"
fi
