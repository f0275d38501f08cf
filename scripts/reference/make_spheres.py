#!/usr/bin/python3
"""Writes small test .glb files of UV spheres (POSITION + NORMAL, no textures).

    make_spheres.py mirror OUT.glb     # one unit sphere at the origin: metallic 1, roughness 0, base colour 1
    make_spheres.py grid OUT.glb       # 2 rows x 5 spheres, radius 0.45, 1.0 apart, centred at the origin:
                                       #   top row metal (base 0.95, 0.64, 0.54), bottom row dielectric (base 0.8,
                                       #   0.1, 0.1); roughness 0, 0.25, 0.5, 0.75, 1 from left (-x) to right (+x)
    make_spheres.py specular OUT.glb   # 2 rows x 4 dark blue dielectric spheres (roughness 0.3): top row
                                       #   KHR_materials_ior 1.0, 1.5, 2.0, 3.0; bottom row KHR_materials_specular
                                       #   factor 0, 0.5, colour (1, 0.3, 0.1), factor 0.5 + colour (0.2, 0.6, 1)
    make_spheres.py punctual OUT.glb   # KHR_lights_punctual: three spheres (radius 0.45: white dielectric rough 0.5,
                                       #   copper metal rough 0.35, red dielectric rough 0.2) on a 10 x 10 grey floor
                                       #   (y = -0.45, rough 0.6) under the file's own lights, nothing else: a warm
                                       #   point light without range (8 cd at -1.2, 1.2, 1.0), a blue spot with range 8
                                       #   (40 cd at 1.6, 2.2, 0.4, shining down, cone 0.3 / 0.6 rad)
"""
import json
import struct
import sys

import numpy as np


def uv_sphere(rows=64, cols=128):
    pos, idx = [], []
    for i in range(rows + 1):
        theta = np.pi * i / rows
        for j in range(cols + 1):
            phi = 2 * np.pi * j / cols
            pos.append((np.sin(theta) * np.cos(phi), np.cos(theta), -np.sin(theta) * np.sin(phi)))
    for i in range(rows):
        for j in range(cols):
            a = i * (cols + 1) + j
            b = a + cols + 1
            if i != 0:
                idx += [a, b, a + 1]
            if i != rows - 1:
                idx += [a + 1, b, b + 1]
    p = np.array(pos, np.float32)
    return p, p.copy(), np.array(idx, np.uint32)


def write_glb(path, materials, placements, floor=None, extras=None):
    """One sphere mesh per material, placed by (material, translation, scale); `floor` (a material index) adds a
    10 x 10 quad at y = -0.45 facing +Y; `extras` is merged into the JSON (lights, extensionsUsed)."""
    pos, nor, idx = uv_sphere()
    blob = pos.tobytes() + nor.tobytes() + idx.tobytes()
    n_v, n_i = len(pos), len(idx)
    gltf = {
        "asset": {"version": "2.0", "generator": "lucerna scripts/reference/make_spheres.py"},
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": pos.nbytes, "target": 34962},
            {"buffer": 0, "byteOffset": pos.nbytes, "byteLength": nor.nbytes, "target": 34962},
            {"buffer": 0, "byteOffset": pos.nbytes + nor.nbytes, "byteLength": idx.nbytes, "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": n_v, "type": "VEC3",
             "min": pos.min(0).tolist(), "max": pos.max(0).tolist()},
            {"bufferView": 1, "componentType": 5126, "count": n_v, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5125, "count": n_i, "type": "SCALAR"},
        ],
        "materials": materials,
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": m}]}
                   for m in range(len(materials))],
        "nodes": [{"mesh": m, "translation": t, "scale": [s, s, s]} for m, t, s in placements],
        "scenes": [{"nodes": list(range(len(placements)))}],
        "scene": 0,
    }
    if floor is not None:
        fp = np.array([[-5, -0.45, 5], [5, -0.45, 5], [5, -0.45, -5], [-5, -0.45, -5]], np.float32)
        fn = np.array([[0, 1, 0]] * 4, np.float32)
        fi = np.array([0, 1, 2, 0, 2, 3], np.uint32)
        views, acc = gltf["bufferViews"], gltf["accessors"]
        for arr, kind, target in ((fp, "VEC3", 34962), (fn, "VEC3", 34962), (fi, "SCALAR", 34963)):
            views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": arr.nbytes, "target": target})
            a = {"bufferView": len(views) - 1, "componentType": 5125 if kind == "SCALAR" else 5126,
                 "count": len(arr), "type": kind}
            if arr is fp:
                a["min"], a["max"] = fp.min(0).tolist(), fp.max(0).tolist()
            acc.append(a)
            blob += arr.tobytes()
        gltf["buffers"][0]["byteLength"] = len(blob)
        first = len(acc) - 3
        gltf["meshes"].append({"primitives": [{"attributes": {"POSITION": first, "NORMAL": first + 1},
                                               "indices": first + 2, "material": floor}]})
        gltf["nodes"].append({"mesh": len(gltf["meshes"]) - 1})
        gltf["scenes"][0]["nodes"].append(len(gltf["nodes"]) - 1)
    for key, value in (extras or {}).items():
        if key == "nodes":  # light nodes: appended to the scene's roots
            for n in value:
                gltf["nodes"].append(n)
                gltf["scenes"][0]["nodes"].append(len(gltf["nodes"]) - 1)
        else:
            gltf[key] = value
    js = json.dumps(gltf).encode()
    js += b" " * ((4 - len(js) % 4) % 4)
    blob += b"\0" * ((4 - len(blob) % 4) % 4)
    total = 12 + 8 + len(js) + 8 + len(blob)
    with open(path, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, total))
        f.write(struct.pack("<II", len(js), 0x4E4F534A) + js)
        f.write(struct.pack("<II", len(blob), 0x004E4942) + blob)


def main():
    kind, out = sys.argv[1], sys.argv[2]
    if kind == "mirror":
        mats = [{"name": "mirror", "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 1.0,
                                                             "roughnessFactor": 0.0}}]
        write_glb(out, mats, [(0, [0, 0, 0], 1.0)])
    elif kind == "grid":
        mats, places = [], []
        for row, (metal, base) in enumerate([(1.0, [0.95, 0.64, 0.54, 1]), (0.0, [0.8, 0.1, 0.1, 1])]):
            for k, r in enumerate([0.0, 0.25, 0.5, 0.75, 1.0]):
                mats.append({"name": f"{'metal' if metal else 'dielectric'}_r{r}",
                             "pbrMetallicRoughness": {"baseColorFactor": base, "metallicFactor": metal,
                                                      "roughnessFactor": r}})
                places.append((len(mats) - 1, [k - 2.0, 0.5 - row, 0.0], 0.45))
        write_glb(out, mats, places)
    elif kind == "specular":
        base = {"baseColorFactor": [0.05, 0.08, 0.2, 1], "metallicFactor": 0.0, "roughnessFactor": 0.3}
        exts = [{"KHR_materials_ior": {"ior": v}} for v in (1.0, 1.5, 2.0, 3.0)] + [
            {"KHR_materials_specular": {"specularFactor": 0.0}},
            {"KHR_materials_specular": {"specularFactor": 0.5}},
            {"KHR_materials_specular": {"specularColorFactor": [1.0, 0.3, 0.1]}},
            {"KHR_materials_specular": {"specularFactor": 0.5, "specularColorFactor": [0.2, 0.6, 1.0]}}]
        mats, places = [], []
        for k, e in enumerate(exts):
            mats.append({"name": f"specular_{k}", "pbrMetallicRoughness": base, "extensions": e})
            places.append((k, [(k % 4) - 1.5, 0.5 - k // 4, 0.0], 0.45))
        write_glb(out, mats, places)
        # extensionsUsed: written after the fact (write_glb is shared)
        data = open(out, "rb").read()
        jlen = struct.unpack("<I", data[12:16])[0]
        doc = json.loads(data[20:20 + jlen])
        doc["extensionsUsed"] = ["KHR_materials_ior", "KHR_materials_specular"]
        js = json.dumps(doc).encode()
        js += b" " * ((4 - len(js) % 4) % 4)
        rest = data[20 + jlen:]
        with open(out, "wb") as f:
            f.write(struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(js) + len(rest)))
            f.write(struct.pack("<II", len(js), 0x4E4F534A) + js)
            f.write(rest)
    elif kind == "punctual":
        mats = [{"name": "white", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1],
                                                           "metallicFactor": 0.0, "roughnessFactor": 0.5}},
                {"name": "copper", "pbrMetallicRoughness": {"baseColorFactor": [0.95, 0.64, 0.54, 1],
                                                            "metallicFactor": 1.0, "roughnessFactor": 0.35}},
                {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.1, 0.1, 1],
                                                         "metallicFactor": 0.0, "roughnessFactor": 0.2}},
                {"name": "floor", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1],
                                                           "metallicFactor": 0.0, "roughnessFactor": 0.6}}]
        places = [(0, [-1.1, 0, 0], 0.45), (1, [0, 0, 0], 0.45), (2, [1.1, 0, 0], 0.45)]
        s45 = 0.5 ** 0.5
        lights = {"lights": [
            {"name": "warm point", "type": "point", "color": [1.0, 0.85, 0.7], "intensity": 8.0},
            {"name": "blue spot", "type": "spot", "color": [0.6, 0.75, 1.0], "intensity": 40.0, "range": 8.0,
             "spot": {"innerConeAngle": 0.3, "outerConeAngle": 0.6}}]}
        write_glb(out, mats, places, floor=3, extras={
            "extensionsUsed": ["KHR_lights_punctual"],
            "extensions": {"KHR_lights_punctual": lights},
            # the spot's node turned -90 degrees about X: its -Z (the way a spot shines) points down
            "nodes": [{"name": "point", "translation": [-1.2, 1.2, 1.0], "extensions": {"KHR_lights_punctual": {"light": 0}}},
                      {"name": "spot", "translation": [1.6, 2.2, 0.4], "rotation": [-s45, 0, 0, s45],
                       "extensions": {"KHR_lights_punctual": {"light": 1}}}]})
    else:
        sys.exit("usage: make_spheres.py mirror|grid|specular|punctual OUT.glb")


if __name__ == "__main__":
    main()
