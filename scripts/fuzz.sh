#!/usr/bin/env bash
# Builds the libFuzzer targets (in the asan preset's build, clang: the sanitizer tests and the fuzzers share one build)
# and runs each for SECONDS (default 20), seeded with a copy of the
# shared OBJ fixtures (OBJ, differential and MTL targets), of fuzz/corpus/image plus the shared textures under 16 KiB
# (image target), of fuzz/corpus/gltf (files our test glTF writer makes; regenerate with LUCERNA_GLTF_SEED_DIR, see
# tests/unit/gltf_seeds_test.cpp) for fuzz_gltf, of fuzz/corpus/scene (scene .json files, resolved against the
# shared OBJ fixtures) for fuzz_scene and of fuzz/corpus/hdr (tiny flat and run-length .hdr files from
# stbi_write_hdr; regenerate with LUCERNA_HDR_SEED_DIR, see tests/unit/hdr_seeds_test.cpp) for fuzz_hdr; the shared
# folder is read-only. Exits non-zero if a target crashes, trips a sanitizer or (fuzz_obj_differential) finds a
# mismatch with tinyobjloader outside the listed differences; the input is kept in build/asan/fuzz-artifacts/.
# `scripts/fuzz.sh 600` is the long run (docs/performance.md "Fuzzing figures" has the executions it reaches); the two
# OBJ targets need longer for 1M executions: `LUCERNA_FUZZ_TARGETS=fuzz_obj scripts/fuzz.sh 3000` and
# `LUCERNA_FUZZ_TARGETS=fuzz_obj_differential scripts/fuzz.sh 1200`.
# Run one fuzz.sh at a time per build folder: two at once race in the build step.
#   usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
seconds="${1:-20}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
assets="${LUCERNA_ASSETS:-$root/../shared/assets}"

cmake --preset asan >/dev/null
targets=(fuzz_obj fuzz_obj_differential fuzz_mtl fuzz_image fuzz_gltf fuzz_scene fuzz_hdr)
# LUCERNA_FUZZ_TARGETS="fuzz_obj fuzz_mtl" runs only those.
if [ -n "${LUCERNA_FUZZ_TARGETS:-}" ]; then read -r -a targets <<<"$LUCERNA_FUZZ_TARGETS"; fi
cmake --build --preset asan --target "${targets[@]}"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
artifacts="$root/build/asan/fuzz-artifacts"
mkdir -p "$artifacts"

status=0
for target in "${targets[@]}"; do
    corpus="$work/$target"
    mkdir -p "$corpus"
    max_len=65536
    case "$target" in
        fuzz_mtl) seeds=("$assets"/obj_fixtures/*.mtl) ;;
        fuzz_gltf) seeds=("$root"/fuzz/corpus/gltf/*) ;;
        fuzz_scene) seeds=("$root"/fuzz/corpus/scene/*.json); max_len=16384 ;;
        fuzz_hdr) seeds=("$root"/fuzz/corpus/hdr/*.hdr); max_len=16384 ;;
        fuzz_image)
            # Small pictures decode in microseconds: fuzz/corpus/image (16 x 16 and smaller PNG, raw and RLE TGA,
            # JPG, written with stb_image_write) and the shared textures under 16 KiB. stb_image itself is Debian's
            # uninstrumented library, so big seeds add decoding time, not coverage.
            seeds=("$root"/fuzz/corpus/image/*)
            while IFS= read -r f; do seeds+=("$f"); done < <(find "$assets/textures" "$assets/nanosuit_tga" \
                -maxdepth 1 -size -16k \( -name '*.tga' -o -name '*.png' -o -name '*.jpg' \) 2>/dev/null)
            max_len=16384 ;;
        *) seeds=("$assets"/obj_fixtures/*.obj) ;;
    esac
    cp "${seeds[@]}" "$corpus"/ 2>/dev/null || echo "fuzz.sh: no seeds for $target ($assets); starting empty" >&2
    echo "fuzz.sh: $target for ${seconds}s ($(ls "$corpus" | wc -l) seeds)"
    if ! "build/asan/fuzz/$target" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
            -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$artifacts/$target-" 2>"$work/$target.log"; then
        tail -n 60 "$work/$target.log" >&2
        echo "fuzz.sh: $target FAILED; inputs in $artifacts" >&2
        status=1
    else
        grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb" "$work/$target.log" || true
    fi
done
exit "$status"
