#!/usr/bin/python3
"""Puts CASE_lucerna.png | CASE_three.png | CASE_diff.png side by side on grey (scaled by --scale), for looking.

    montage.py build/reference/CASE [--scale 2] [-o OUT.png]      # default OUT: build/reference/CASE_montage.png
"""
import argparse

from PIL import Image

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--scale", type=int, default=2)
ap.add_argument("-o")
a = ap.parse_args()
ims = [Image.open(f"{a.case}_{k}.png").convert("RGBA") for k in ("lucerna", "three", "diff")]
w, h = ims[0].size
s = a.scale
out = Image.new("RGBA", (3 * w * s + 8, h * s), (96, 96, 96, 255))
for i, im in enumerate(ims):
    bg = Image.new("RGBA", im.size, (96, 96, 96, 255))
    bg.alpha_composite(im)
    out.paste(bg.resize((w * s, h * s), Image.NEAREST), (i * (w * s + 4), 0))
out.convert("RGB").save(a.o or f"{a.case}_montage.png")
