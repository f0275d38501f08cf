#!/usr/bin/env bash
# Renders the project's image matrix with one lucerna binary into a folder, for before/after comparisons of a change
# that must not alter pictures (scripts/compare_images.py compares two such folders):
#   demo and Nanosuit x forward / deferred / scene modes x every view x both tangent methods, and 1..1024 seeded
#   lights in forward and deferred.
#   scripts/render_matrix.sh OUT_DIR [LUCERNA_BINARY]
# LUCERNA_SHADER_DIR picks the shaders the binary uses; LUCERNA_ASSETS the shared scenes (Nanosuit is skipped when
# absent). LUCERNA_MATRIX_SIZE sets the image size (default 480x270).
set -euo pipefail
out=${1:?usage: render_matrix.sh OUT_DIR [LUCERNA_BINARY]}
exe=${2:-build/release/src/lucerna}
size=${LUCERNA_MATRIX_SIZE:-480x270}
assets=${LUCERNA_ASSETS:-$(cd "$(dirname "$0")/../.." && pwd)/shared/assets}
mkdir -p "$out"
scenes=("demo:")
[ -f "$assets/nanosuit/nanosuit.obj" ] && scenes+=("nanosuit:$assets/nanosuit/nanosuit.obj")
render() { "$exe" render "$@" --size "$size" -q; }
for entry in "${scenes[@]}"; do
  name=${entry%%:*} file=${entry#*:}
  args=(); [ -n "$file" ] && args=("$file")
  for mode in forward deferred scene; do
    for view in final albedo normal specular depth position lightcount; do
      for tangents in derivative vertex; do
        render "${args[@]}" --mode "$mode" --view "$view" --tangents "$tangents" --lights 16 \
          -o "$out/${name}_${mode}_${view}_${tangents}.png"
      done
    done
  done
  for lights in 1 4 16 64 256 1024; do
    for mode in forward deferred; do
      render "${args[@]}" --mode "$mode" --lights "$lights" -o "$out/${name}_${mode}_lights${lights}.png"
    done
  done
done
echo "render_matrix: $(ls "$out" | wc -l) images in $out"
