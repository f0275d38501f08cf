#!/usr/bin/python3
"""Lists the regions where two renders differ by more than a tolerance, for describing a diff image.

    regions.py A.png B.png [--tolerance 8] [--min-pixels 6] [--edge 2]

Object pixels as compare.py (alpha > 0 in both). Pixels within --edge pixels of the silhouette are counted apart
(rasterisation of the outline, not shading). The rest are grouped into connected regions (8-connected, after one
dilation so speckle joins); each is printed with its bounding box (x0,y0-x1,y1), pixel count, mean and largest
|A-B|, the mean signed A-B per channel (positive: A brighter) and A's and B's mean colour there.
"""
import argparse

import numpy as np
from PIL import Image
from scipy import ndimage

ap = argparse.ArgumentParser()
ap.add_argument("a")
ap.add_argument("b")
ap.add_argument("--tolerance", type=float, default=8)
ap.add_argument("--min-pixels", type=int, default=6)
ap.add_argument("--edge", type=int, default=2)
args = ap.parse_args()
A = np.asarray(Image.open(args.a).convert("RGBA")).astype(int)
B = np.asarray(Image.open(args.b).convert("RGBA")).astype(int)
obj = (A[..., 3] > 0) & (B[..., 3] > 0)
inner = ndimage.binary_erosion(obj, iterations=args.edge)
d = A[..., :3] - B[..., :3]
bad = (np.abs(d).max(-1) > args.tolerance) & obj
edge_bad = bad & ~inner
print(f"object pixels {obj.sum()}, over {args.tolerance:g}/255: {bad.sum()} "
      f"({edge_bad.sum()} within {args.edge} px of the silhouette)")
lab, n = ndimage.label(ndimage.binary_dilation(bad & inner), structure=np.ones((3, 3)))
rows = []
for k in range(1, n + 1):
    m = (lab == k) & bad & inner
    c = int(m.sum())
    if c < args.min_pixels:
        continue
    ys, xs = np.nonzero(m)
    dd = d[m]
    rows.append((c, xs.min(), ys.min(), xs.max(), ys.max(), np.abs(dd).mean(), np.abs(dd).max(), dd.mean(0),
                 A[..., :3][m].mean(0), B[..., :3][m].mean(0)))
rows.sort(key=lambda r: -r[0])
for c, x0, y0, x1, y1, mean, mx, sgn, ca, cb in rows[:15]:
    print(f"  box {x0:3d},{y0:3d}-{x1:3d},{y1:3d}  px {c:5d}  mean {mean:5.1f} max {mx:3d}  "
          f"A-B ({sgn[0]:+6.1f},{sgn[1]:+6.1f},{sgn[2]:+6.1f})  A ({ca[0]:3.0f},{ca[1]:3.0f},{ca[2]:3.0f}) "
          f"B ({cb[0]:3.0f},{cb[1]:3.0f},{cb[2]:3.0f})")
if len(rows) > 15:
    print(f"  ... {len(rows) - 15} smaller regions")
