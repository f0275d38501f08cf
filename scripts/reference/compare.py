#!/usr/bin/python3
"""Compares two renders of the same view (Lucerna's and three.js's, say).

    compare.py A.png B.png [--mask MASK.png] [--diff DIFF.png] [--tolerance 8] [--b-gamma 2.2] [--json]

Object pixels: alpha > 0 in both pictures, or (with --mask) the mask's non-zero pixels (its alpha if it has one,
else its luminance). Prints the mean absolute difference over the object pixels' RGB channels (0..255), the share
of object pixels whose largest channel difference is within the tolerance (default 8/255), the largest
difference, and the object pixel count; also the mean signed difference A - B (positive: A brighter).
--diff writes |A - B| x 4 (RGB, clamped) with non-object pixels dark blue, so the eye finds the regions.
--b-gamma G: B was encoded as linear^(1/G) (the Khronos Sample Viewer writes pow(c, 1/2.2), not sRGB): it is
re-encoded as sRGB first, so that the comparison is of shading, not of the output curve (dark pixels differ by up to
8/255 between the two curves).
"""
import argparse
import json
import sys

import numpy as np
from PIL import Image


def load(path):
    im = Image.open(path)
    return np.asarray(im.convert("RGBA"), dtype=np.int16)


def gamma_to_srgb(img, gamma):
    linear = (img[..., :3] / 255.0) ** gamma
    srgb = np.where(linear <= 0.0031308, linear * 12.92, 1.055 * linear ** (1 / 2.4) - 0.055)
    out = img.copy()
    out[..., :3] = np.clip(np.round(srgb * 255.0), 0, 255)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--mask")
    ap.add_argument("--diff")
    ap.add_argument("--tolerance", type=float, default=8)
    ap.add_argument("--b-gamma", type=float)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    a, b = load(args.a), load(args.b)
    if args.b_gamma:
        b = gamma_to_srgb(b, args.b_gamma)
    if a.shape != b.shape:
        sys.exit(f"compare.py: sizes differ: {args.a} {a.shape[1]}x{a.shape[0]}, {args.b} {b.shape[1]}x{b.shape[0]}")
    if args.mask:
        m = Image.open(args.mask)
        m = np.asarray(m.getchannel("A") if "A" in m.getbands() else m.convert("L")) > 0
        if m.shape != a.shape[:2]:
            sys.exit("compare.py: the mask's size differs")
    else:
        m = (a[..., 3] > 0) & (b[..., 3] > 0)
    d = np.abs(a[..., :3] - b[..., :3])
    dmax = d.max(axis=-1)
    n = int(m.sum())
    res = {
        "a": args.a, "b": args.b, "object_pixels": n,
        "mean_abs_diff": float(d[m].mean()) if n else float("nan"),
        "mean_signed_diff": float((a[..., :3] - b[..., :3])[m].mean()) if n else float("nan"),
        "within_tolerance": float((dmax[m] <= args.tolerance).mean()) if n else float("nan"),
        "max_diff": int(dmax[m].max()) if n else 0,
        "tolerance": args.tolerance,
        # pixels that are object in one picture only (silhouette disagreement)
        "alpha_only_in_one": int(((a[..., 3] > 0) ^ (b[..., 3] > 0)).sum()),
    }
    if args.diff:
        img = np.clip(d * 4, 0, 255).astype(np.uint8)
        img[~m] = (0, 0, 40)
        Image.fromarray(img, "RGB").save(args.diff)
    if args.json:
        print(json.dumps(res))
    else:
        print(f"mean |A-B| {res['mean_abs_diff']:.2f}/255  within {args.tolerance:g}/255: "
              f"{100 * res['within_tolerance']:.1f}%  max {res['max_diff']}  signed {res['mean_signed_diff']:+.2f}  "
              f"pixels {n}  silhouette-only {res['alpha_only_in_one']}")


if __name__ == "__main__":
    main()
