#!/usr/bin/python3
"""Writes a big skinned glTF for measuring the deform step (docs/animation.md, "Cost"): a tube of RINGS x SEGMENTS
vertices along +Y (8 units long), skinned to a chain of 8 joints with linear blend weights between neighbours, and a
2 s clip "wave" that sways every joint (LINEAR rotations, 21 keys). No dependencies beyond Python 3.

    scripts/make_skinned_tube.py RINGS SEGMENTS OUT.gltf     # e.g. 400 256 tube.gltf: 102,400 vertices
    xvfb-run -a lucerna view tube.gltf --frames 40 --set play=on --set timing=sync   # per-pass times on exit
"""
import json, math, struct, base64, sys
RINGS, SEGS, JOINTS = int(sys.argv[1]), int(sys.argv[2]), 8
L = 8.0
pos, nrm, jnt, wgt, idx = [], [], [], [], []
for r in range(RINGS):
    y = L * r / (RINGS - 1)
    f = y / (L / (JOINTS - 1)); j0 = min(int(f), JOINTS - 2); t = f - j0
    for k in range(SEGS):
        a = 2 * math.pi * k / SEGS
        pos += [0.3 * math.cos(a), y, -0.3 * math.sin(a)]; nrm += [math.cos(a), 0, -math.sin(a)]
        jnt += [j0, j0 + 1, 0, 0]; wgt += [1 - t, t, 0, 0]
for r in range(RINGS - 1):
    for k in range(SEGS):
        a = r * SEGS + k; b = r * SEGS + (k + 1) % SEGS
        idx += [a, b, b + SEGS, a, b + SEGS, a + SEGS]
seg = L / (JOINTS - 1)
ibm = []
for j in range(JOINTS): ibm += [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,-seg*j,0,1]
times = [i / 10 for i in range(21)]
rots = []
for tm in times:
    ang = 0.25 * math.sin(2 * math.pi * tm / 2)
    rots += [0, 0, math.sin(ang / 2), math.cos(ang / 2)]
blobs = [struct.pack(f'<{len(pos)}f', *pos), struct.pack(f'<{len(nrm)}f', *nrm), struct.pack(f'<{len(jnt)}B', *jnt),
         struct.pack(f'<{len(wgt)}f', *wgt), struct.pack(f'<{len(idx)}I', *idx), struct.pack(f'<{len(ibm)}f', *ibm),
         struct.pack(f'<{len(times)}f', *times), struct.pack(f'<{len(rots)}f', *rots)]
buf = b''; views = []
for b in blobs:
    while len(buf) % 4: buf += b'\0'
    views.append({"buffer": 0, "byteOffset": len(buf), "byteLength": len(b)}); buf += b
n = RINGS * SEGS
acc = [{"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3", "min": [-0.3, 0, -0.3], "max": [0.3, L, 0.3]},
       {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
       {"bufferView": 2, "componentType": 5121, "count": n, "type": "VEC4"},
       {"bufferView": 3, "componentType": 5126, "count": n, "type": "VEC4"},
       {"bufferView": 4, "componentType": 5125, "count": len(idx), "type": "SCALAR"},
       {"bufferView": 5, "componentType": 5126, "count": JOINTS, "type": "MAT4"},
       {"bufferView": 6, "componentType": 5126, "count": len(times), "type": "SCALAR", "min": [0], "max": [2]},
       {"bufferView": 7, "componentType": 5126, "count": len(times), "type": "VEC4"}]
nodes = [{"mesh": 0, "skin": 0}, {"name": "j0", "children": [2]}]
for j in range(1, JOINTS):
    nodes.append({"name": f"j{j}", "translation": [0, seg, 0], **({"children": [j + 2]} if j + 1 < JOINTS else {})})
chans = [{"sampler": 0, "target": {"node": 1 + j, "path": "rotation"}} for j in range(JOINTS)]
doc = {"asset": {"version": "2.0"}, "scenes": [{"nodes": [0, 1]}], "scene": 0, "nodes": nodes,
       "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "JOINTS_0": 2, "WEIGHTS_0": 3}, "indices": 4}]}],
       "skins": [{"joints": list(range(1, JOINTS + 1)), "inverseBindMatrices": 5}],
       "animations": [{"name": "wave", "samplers": [{"input": 6, "output": 7}], "channels": chans}],
       "accessors": acc, "bufferViews": views,
       "buffers": [{"byteLength": len(buf), "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}]}
json.dump(doc, open(sys.argv[3], 'w'))
