#!/usr/bin/env bash
# Renders a glTF/glb with three.js in headless Chromium (SwiftShader), as an outside reference for Lucerna's glTF
# shading and image-based lighting (issue 18).
#
#   scripts/reference/three_gltf.sh MODEL.glb OUT.png [--size WxH] [--camera ex,ey,ez:tx,ty,tz] [--fov 45]
#       [--near N --far F] [--environment FILE.hdr|none] [--environment-intensity F] [--environment-rotation DEG]
#       [--background transparent|environment|R,G,B] [--tonemap none|aces|khronos-neutral] [--exposure F]
#       [--light dx,dy,dz:r,g,b:lux]... [--raw-roughness] [--ao-specular] [--animation N --time T]
#       [--file-camera] [--sample-viewer]
#
# --sample-viewer renders with the Khronos glTF Sample Viewer's renderer (npm @khronosgroup/gltf-viewer 1.1.0,
# sv_page.mjs) instead of three.js, with the same camera, environment, tone map and clip (no --light: it draws only
# a file's own lights).
#
# Defaults: 256x256, camera 0,0,4:0,0,0, vertical fov 45, near/far as Lucerna's explicit camera, no environment,
# transparent background, khronos-neutral (three.js NeutralToneMapping), exposure 1, sRGB output. --light adds a
# three.js DirectionalLight (direction towards the light, intensity in lux as glTF's KHR_lights_punctual).
# --raw-roughness is a diagnostic: it patches three.js's lights_physical_fragment chunk to drop its minimum
# roughness (0.045) and its geometric specular anti-aliasing (roughness += |d(normal)/d(screen)|), so the material
# sees the file's roughness as Lucerna does; --ao-specular makes the occlusion map scale indirect specular by the
# occlusion (Lucerna's and the Khronos Sample Viewer's rule) instead of three.js's specular occlusion. The environment goes through HDRLoader (RGBELoader's successor) -> PMREMGenerator.fromEquirectangular ->
# scene.environment; materials are what GLTFLoader makes (MeshStandardMaterial / MeshPhysicalMaterial).
#
# Needs node (>= 18) and Debian's chromium (installed with apt-get when /usr/bin/chromium is missing). The npm
# packages of package.json (pinned three and puppeteer-core) are installed once into $LUCERNA_THREE_DIR (default
# build/reference/node, ignored by git), never into the repository's scripts folder.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
dir="${LUCERNA_THREE_DIR:-$root/build/reference/node}"

if [[ ! -x "${CHROMIUM:-/usr/bin/chromium}" ]]; then
    echo "three_gltf.sh: installing Debian's chromium" >&2
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium) >&2
fi
if ! cmp -s "$here/package.json" "$dir/package.json" || [[ ! -d "$dir/node_modules/three" ]]; then
    mkdir -p "$dir"
    cp "$here/package.json" "$dir/package.json"
    echo "three_gltf.sh: npm install into $dir" >&2
    (cd "$dir" && npm install --no-audit --no-fund --loglevel=error) >&2
fi
LUCERNA_THREE_MODULES="$dir/node_modules" exec node "$here/three_render.mjs" "$@"
