#!/usr/bin/env bash
# The outside reference (issues 18, 22): renders each case with Lucerna, with three.js (three_gltf.sh) and, for the
# env cases, with the Khronos glTF Sample Viewer (three_gltf.sh --sample-viewer), compares them
# (compare.py) and prints a table. Everything goes to build/reference/ (ignored by git):
#   build/reference/assets/         the generated env.hdr, test spheres, Nanosuit converted by gltfpack
#   build/reference/CASE_lucerna.png, CASE_three.png, CASE_diff.png (|difference| x 4), CASE_montage.png (the three
#   side by side), CASE_three_diag.png + CASE_diff_diag.png (three.js with --raw-roughness --ao-specular: no 0.045
#   minimum roughness, no geometric specular anti-aliasing, occlusion on indirect specular as Lucerna does it),
#   results.jsonl
#
#   scripts/reference/run_all.sh [CASE_FILTER]        # a bash regex on case names, e.g. mirror or "punctual|back"
#
# Environment: LUCERNA (default build/release/src/lucerna), LUCERNA_ASSETS (default ../shared/assets),
# REFERENCE_TIMEOUT_S (seconds per outside picture, default 300; the Sample Viewer needs more on a busy machine).
# Every case is rendered twice where it says env+lights: with the .hdr environment (no lights) and with two
# directional lights and no environment (Lucerna: a scene .json wrapping the glTF, ambient 0). Both renderers get
# the same explicit camera (vertical fov 45), Khronos PBR Neutral, exposure 1, transparent background.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
lucerna="${LUCERNA:-$root/build/release/src/lucerna}"
shared="${LUCERNA_ASSETS:-$root/../shared/assets}"
out="$root/build/reference"
assets="$out/assets"
filter="${1:-}"
py=/usr/bin/python3
mkdir -p "$assets"

# --- inputs --------------------------------------------------------------------------------------------------------
[[ -f "$assets/env.hdr" ]] || $py "$here/make_hdr.py" "$assets/env.hdr"
[[ -f "$assets/mirror_sphere.glb" ]] || $py "$here/make_spheres.py" mirror "$assets/mirror_sphere.glb"
[[ -f "$assets/sphere_grid.glb" ]] || $py "$here/make_spheres.py" grid "$assets/sphere_grid.glb"
[[ -f "$assets/specular_spheres.glb" ]] || $py "$here/make_spheres.py" specular "$assets/specular_spheres.glb"
if [[ ! -f "$assets/nanosuit.gltf" ]]; then
    if ! command -v gltfpack > /dev/null; then
        (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq gltfpack) >&2
    fi
    # -noq: float attributes, the baseline the packed forms below are compared with. gltfpack keeps map_Kd only
    # (base colour textures, metallic 0, roughness 1 by default); the image URIs are bare file names, so link the
    # textures beside it.
    gltfpack -i "$shared/nanosuit/nanosuit.obj" -o "$assets/nanosuit.gltf" -noq >&2
fi
for f in "$shared"/nanosuit/*.png; do [[ -e "$assets/$(basename "$f")" ]] || ln -sf "$f" "$assets/$(basename "$f")"; done
# what other tools write (issue 22, item 5): gltfpack's default (KHR_mesh_quantization), gltfpack -c
# (EXT_meshopt_compression; .glb, as its fallback buffer has no uri) and Debian draco's transcoder (Draco)
[[ -f "$assets/nanosuit_q.gltf" ]] || gltfpack -i "$shared/nanosuit/nanosuit.obj" -o "$assets/nanosuit_q.gltf" >&2
[[ -f "$assets/nanosuit_meshopt.glb" ]] || gltfpack -i "$shared/nanosuit/nanosuit.obj" -o "$assets/nanosuit_meshopt.glb" -c >&2
if [[ ! -f "$assets/nanosuit_draco.gltf" ]]; then
    command -v draco_transcoder > /dev/null ||
        (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq draco) >&2
    draco_transcoder -i "$assets/nanosuit.gltf" -o "$assets/nanosuit_draco.gltf" >&2
fi
# KHR_lights_punctual (item 1): spheres on a floor under the file's own point and spot light
[[ -f "$assets/punctual.glb" ]] || $py "$here/make_spheres.py" punctual "$assets/punctual.glb"
env="$assets/env.hdr"

# Two directional lights for the no-environment cases (direction towards the light; lux).
key_dir=0.5,0.8,0.6;   key_col=1,0.96,0.9;  key_lux=3
fill_dir=-0.7,0.3,0.4; fill_col=0.8,0.9,1;  fill_lux=1

results="$out/results.jsonl"
: > "$results"

# run_case NAME MODEL SIZE CAMERA MODE [EXTRA...]   MODE: env | lights | env-rot90 | file-lights
# file-lights: the file's own KHR_lights_punctual lights and nothing else (Lucerna: --environment none --ambient 0
# --shadows off, as neither reference draws shadows of them); the Sample Viewer renders these too.
run_case() {
    local name="$1" model="$2" size="$3" camera="$4" mode="$5"
    shift 5
    [[ -z "$filter" || "$name" =~ $filter ]] || return 0
    local l="$out/${name}_lucerna.png" t="$out/${name}_three.png" d="$out/${name}_diff.png"
    local sv="$out/${name}_sample_viewer.png" dsv="$out/${name}_diff_sample_viewer.png"
    local tg="$out/${name}_three_diag.png" dg="$out/${name}_diff_diag.png"
    local diag=(--raw-roughness --ao-specular)
    local common=(--size "$size" --camera "$camera" --tonemap khronos-neutral --background transparent)
    # CAMERA "file": both draw the file's first camera
    [[ "$camera" == file ]] && common=(--size "$size" --tonemap khronos-neutral --background transparent)
    local three_camera=()
    [[ "$camera" == file ]] && three_camera=(--file-camera)
    case "$mode" in
    env | env-rot90)
        local rot=0
        [[ "$mode" == env-rot90 ]] && rot=90
        "$lucerna" render "$model" -o "$l" "${common[@]}" --environment "$env" --environment-rotation "$rot" -q "$@"
        "$here/three_gltf.sh" "$model" "$t" "${common[@]}" "${three_camera[@]}" --environment "$env" --environment-rotation "$rot" "$@" \
            2> "$out/${name}_three.log"
        "$here/three_gltf.sh" "$model" "$tg" "${common[@]}" --environment "$env" --environment-rotation "$rot" \
            "${three_camera[@]}" "${diag[@]}" "$@" 2>> "$out/${name}_three.log"
        # the Khronos Sample Viewer (env cases only: it draws no lights but a file's own)
        "$here/three_gltf.sh" "$model" "$sv" "${common[@]}" "${three_camera[@]}" --environment "$env" \
            --environment-rotation "$rot" --sample-viewer "$@" 2> "$out/${name}_sample_viewer.log" || rm -f "$sv"
        ;;
    file-lights)
        "$lucerna" render "$model" -o "$l" "${common[@]}" --environment none --ambient 0 --shadows off -q "$@"
        "$here/three_gltf.sh" "$model" "$t" "${common[@]}" "${three_camera[@]}" --environment none "$@" \
            2> "$out/${name}_three.log"
        "$here/three_gltf.sh" "$model" "$tg" "${common[@]}" "${three_camera[@]}" --environment none "${diag[@]}" "$@" \
            2>> "$out/${name}_three.log"
        "$here/three_gltf.sh" "$model" "$sv" "${common[@]}" "${three_camera[@]}" --environment none --sample-viewer \
            "$@" 2> "$out/${name}_sample_viewer.log" || rm -f "$sv"
        ;;
    lights)
        local scene="$out/${name}_scene.json"
        local key_dir=$key_dir fill_dir=$fill_dir
        if [[ -n "${LIGHTS_BEHIND:-}" ]]; then key_dir=-0.5,0.8,-0.6; fill_dir=0.7,0.3,-0.4; fi
        cat > "$scene" <<EOF
{
  "ambient": [0, 0, 0],
  "lights": [
    { "type": "directional", "direction": [$key_dir], "color": [$key_col], "intensity": $key_lux },
    { "type": "directional", "direction": [$fill_dir], "color": [$fill_col], "intensity": $fill_lux }
  ],
  "objects": [ { "gltf": "$model" } ]
}
EOF
        "$lucerna" render "$scene" -o "$l" "${common[@]}" --environment none -q "$@"
        "$here/three_gltf.sh" "$model" "$t" "${common[@]}" "${three_camera[@]}" --environment none "$@" \
            --light "$key_dir:$key_col:$key_lux" --light "$fill_dir:$fill_col:$fill_lux" 2> "$out/${name}_three.log"
        "$here/three_gltf.sh" "$model" "$tg" "${common[@]}" "${three_camera[@]}" --environment none "${diag[@]}" "$@" \
            --light "$key_dir:$key_col:$key_lux" --light "$fill_dir:$fill_col:$fill_lux" 2>> "$out/${name}_three.log"
        ;;
    esac
    {
        $py "$here/compare.py" "$l" "$t" --diff "$d" --json
        $py "$here/compare.py" "$l" "$tg" --diff "$dg" --json
        # the Sample Viewer encodes pow(c, 1/2.2), not sRGB: re-encoded before comparing (compare.py --b-gamma)
        if [[ -f "$sv" && "$mode" != lights ]]; then $py "$here/compare.py" "$l" "$sv" --b-gamma 2.2 --diff "$dsv" --json; else echo null; fi
    } | $py -c "import json,sys; a,b,c=[json.loads(x) for x in sys.stdin]; a['case']='$name'; a['diag']=b; a['sv']=c; print(json.dumps(a))" \
        >> "$results"
    $py "$here/montage.py" "$out/$name"
    echo "done: $name" >&2
}

gltf="$shared/gltf"
# orientation first: a mirror sphere seen from +Z (the orange blob must be up and right of centre, the green panel on
# the left rim, in both), then the same with the environment turned 90 degrees about +Y
run_case mirror_env "$assets/mirror_sphere.glb" 256x256 0,0,4:0,0,0 env
run_case mirror_env_rot90 "$assets/mirror_sphere.glb" 256x256 0,0,4:0,0,0 env-rot90
run_case spheres_env "$assets/sphere_grid.glb" 384x192 0,0,6.6:0,0,0 env
run_case spheres_lights "$assets/sphere_grid.glb" 384x192 0,0,6.6:0,0,0 lights
# KHR_materials_ior and KHR_materials_specular on dielectric spheres
run_case specular_spheres_env "$assets/specular_spheres.glb" 384x192 0,0,5.4:0,0,0 env
run_case specular_spheres_lights "$assets/specular_spheres.glb" 384x192 0,0,5.4:0,0,0 lights
for m in NormalTangentTest NormalTangentMirrorTest; do
    [[ -f "$gltf/$m.glb" ]] || { echo "skipped: $gltf/$m.glb missing" >&2; continue; }
    run_case "${m}_env" "$gltf/$m.glb" 256x256 0.5,0.25,3.9:0,-0.08,0 env
    run_case "${m}_lights" "$gltf/$m.glb" 256x256 0.5,0.25,3.9:0,-0.08,0 lights
done
# back faces of the double-sided, normal-mapped mirror test (item 2), seen from behind; under lights the key light
# is moved behind it too (LIGHTS_BEHIND), so the back faces are lit
if [[ -f "$gltf/NormalTangentMirrorTest.glb" ]]; then
    run_case NormalTangentMirrorTest_back_env "$gltf/NormalTangentMirrorTest.glb" 256x256 -0.5,0.25,-3.9:0,-0.08,0 env
    LIGHTS_BEHIND=1 run_case NormalTangentMirrorTest_back_lights "$gltf/NormalTangentMirrorTest.glb" 256x256 \
        -0.5,0.25,-3.9:0,-0.08,0 lights
fi
# KHR_lights_punctual: a point light without range and a spot with one, from the file (item 1)
run_case punctual_file_lights "$assets/punctual.glb" 384x256 0,1.6,4.2:0,0,0 file-lights
# skins, morph targets and animation (EXTRA goes to both renderers): assimp's test models (Debian assimp-testmodels)
am="${ASSIMP_MODELS:-/usr/share/assimp/models/glTF2}"
if [[ -d "$am" ]]; then
    # simple_skin has no material: glTF's default, metallic 1 roughness 1, where three.js r187's multiple-scattering
    # compensation of direct light (Lucerna: single scattering, as the spec) makes the lights case 1.7x brighter.
    for t in 0.5 1.0 1.5; do
        run_case "simple_skin_env_t$t" "$am/simple_skin/simple_skin.gltf" 256x256 0.5,1,4.5:0.5,1,0 env --animation 0 --time "$t"
    done
    run_case "simple_skin_lights_t1.0" "$am/simple_skin/simple_skin.gltf" 256x256 0.5,1,4.5:0.5,1,0 lights --animation 0 --time 1.0
    for t in 0.6 1.4 2.8; do
        run_case "AnimatedMorphCube_t$t" "$am/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf" \
            256x256 2.5,1.5,3.5:0,0,0 env --animation 0 --time "$t"
    done
    # KHR_materials_clearcoat: the Khronos ClearCoatTest (base, coated and coat-only columns; coat normal maps)
    run_case ClearCoatTest_env "$am/ClearCoat-glTF/ClearCoatTest.gltf" 256x320 0.4,0.3,17.5:0.4,0.3,0 env
    run_case ClearCoatTest_lights "$am/ClearCoat-glTF/ClearCoatTest.gltf" 256x320 0.4,0.3,17.5:0.4,0.3,0 lights
    # orthographic: assimp's Cameras.gltf with its orthographic camera (xmag = ymag = 1) moved first
    $py -c "import json,sys; d=json.load(open(sys.argv[1])); d['cameras'].reverse(); json.dump(d, open(sys.argv[2], 'w'))" \
        "$am/cameras/Cameras.gltf" "$assets/cameras_ortho.gltf"
    ln -sf "$am/cameras/simpleSquare.bin" "$assets/simpleSquare.bin"
    # (env only: the lights case wraps the file in a scene .json, which takes no camera from it)
    run_case "Cameras_orthographic_env" "$assets/cameras_ortho.gltf" 256x256 file env
    run_case "Cameras_orthographic_env_wide" "$assets/cameras_ortho.gltf" 384x192 file env
else
    echo "skipped: $am (apt-get install assimp-testmodels) for the animation and camera cases" >&2
fi
# vertex colours and TEXCOORD_1 (tests/support's vertex_colour_quad: the fuzz seeds colours.gltf, texcoord1.gltf)
seeds="$root/fuzz/corpus/gltf"
run_case colours_env "$seeds/colours.gltf" 256x256 0.3,0.2,1.6:0,0,0 env
run_case colours_lights "$seeds/colours.gltf" 256x256 0.3,0.2,1.6:0,0,0 lights
run_case texcoord1_env "$seeds/texcoord1.gltf" 256x256 0.3,0.2,1.6:0,0,0 env
# the skinned cylinder of tests/support (blended weights, normals, a material; the fuzz seed skin.glb)
for t in 0.4 1.0; do
    run_case "skinned_cylinder_bend_t$t" "$root/fuzz/corpus/gltf/skin.glb" 256x256 0,1.2,5:-0.3,1,0 env --animation 0 --time "$t"
done
run_case "skinned_cylinder_lights_t0.7" "$root/fuzz/corpus/gltf/skin.glb" 256x256 0,1.2,5:-0.3,1,0 lights --animation 0 --time 0.7
run_case "skinned_cylinder_lift_t1.3" "$root/fuzz/corpus/gltf/skin.glb" 256x256 0,1.2,5:-0.3,1,0 env --animation 1 --time 1.3
run_case nanosuit_env "$assets/nanosuit.gltf" 256x256 6,9.5,19:0,7.7,0 env
run_case nanosuit_lights "$assets/nanosuit.gltf" 256x256 6,9.5,19:0,7.7,0 lights
for v in q meshopt draco; do
    f="$assets/nanosuit_$v.gltf"
    [[ -f "$f" ]] || f="$assets/nanosuit_$v.glb"
    run_case "nanosuit_${v}_env" "$f" 256x256 6,9.5,19:0,7.7,0 env
    run_case "nanosuit_${v}_lights" "$f" 256x256 6,9.5,19:0,7.7,0 lights
done
# BoxTextured (item 7: texture filtering and anisotropy on magnified, slanted texels); assimp-testmodels' copy
box="${ASSIMP_MODELS:-/usr/share/assimp/models/glTF2}/BoxTextured-glTF/BoxTextured.gltf"
if [[ -f "$box" ]]; then
    run_case BoxTextured_env "$box" 256x256 1.1,0.9,1.5:0,0,0 env
    run_case BoxTextured_lights "$box" 256x256 1.1,0.9,1.5:0,0,0 lights
fi

$py - "$results" <<'EOF'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
print(f"{'':31}{'Lucerna vs three.js':^32} | {'vs three.js diagnostic':^25} | {'vs Sample Viewer':^20}")
print(f"{'case':30} {'mean|L-T|':>9} {'<=8/255':>8} {'max':>4} {'L-T':>6} | {'mean':>6} {'<=8/255':>8} {'max':>4} "
      f"| {'mean':>6} {'<=8/255':>8} {'max':>4} {'pixels':>7} {'edge-only':>9}")
for r in rows:
    g, s = r["diag"], r.get("sv")
    sv = f"{s['mean_abs_diff']:6.2f} {100*s['within_tolerance']:7.1f}% {s['max_diff']:4d}" if s else f"{'-':>6} {'-':>8} {'-':>4}"
    print(f"{r['case']:30} {r['mean_abs_diff']:9.2f} {100*r['within_tolerance']:7.1f}% {r['max_diff']:4d} "
          f"{r['mean_signed_diff']:+6.2f} | {g['mean_abs_diff']:6.2f} {100*g['within_tolerance']:7.1f}% {g['max_diff']:4d} "
          f"| {sv} {r['object_pixels']:7d} {r['alpha_only_in_one']:9d}")
print("mean|L-T|: mean absolute difference over object pixels' RGB (0..255); <=8/255: share of object pixels whose")
print("largest channel difference is within 8/255; L-T: mean signed difference (negative: Lucerna darker); edge-only:")
print("pixels covered in one picture only. Diagnostic: three.js with --raw-roughness --ao-specular.")
EOF
