#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz preset, clang) and runs each for SECONDS (default 20), seeded with a copy of the
# shared OBJ fixtures (the shared folder is read-only) for fuzz_obj/fuzz_mtl and with fuzz/corpus/gltf (files our
# test glTF writer makes; regenerate with LUCERNA_GLTF_SEED_DIR, see tests/unit/gltf_seeds_test.cpp) for fuzz_gltf. Exits non-zero if a target crashes; the crashing input is
# kept in build/fuzz/artifacts/.
#   usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
seconds="${1:-20}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
assets="${LUCERNA_ASSETS:-$root/../shared/assets}"

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target fuzz_obj fuzz_mtl fuzz_gltf

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
artifacts="$root/build/fuzz/artifacts"
mkdir -p "$artifacts"

status=0
for target in fuzz_obj fuzz_mtl fuzz_gltf; do
    ext="${target#fuzz_}"
    corpus="$work/$target"
    mkdir -p "$corpus"
    if [ "$target" = fuzz_gltf ]; then
        cp "$root"/fuzz/corpus/gltf/* "$corpus"/
    elif [ -d "$assets/obj_fixtures" ]; then
        cp "$assets"/obj_fixtures/*."$ext" "$corpus"/ 2>/dev/null || true
    else
        echo "fuzz.sh: no seed corpus ($assets/obj_fixtures missing); starting empty" >&2
    fi
    echo "fuzz.sh: $target for ${seconds}s ($(ls "$corpus" | wc -l) seeds)"
    if ! "build/fuzz/fuzz/$target" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
            -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/$target-" 2>"$work/$target.log"; then
        tail -n 60 "$work/$target.log" >&2
        echo "fuzz.sh: $target FAILED; inputs in $artifacts" >&2
        status=1
    else
        grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$work/$target.log" || true
    fi
done
exit "$status"
