#!/usr/bin/python3
"""Compares two folders of PNGs made by scripts/render_matrix.sh: per image, identical / max difference / share of
pixels that differ. Exit status 1 when any image is missing or differs by more than --tolerance (in 1/255 steps).
    scripts/compare_images.py BEFORE_DIR AFTER_DIR [--tolerance 0]"""
import argparse
import pathlib
import sys

from PIL import Image, ImageChops


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("before", type=pathlib.Path)
    parser.add_argument("after", type=pathlib.Path)
    parser.add_argument("--tolerance", type=int, default=0, help="largest allowed channel difference (0..255)")
    args = parser.parse_args()
    names = sorted(p.name for p in args.before.glob("*.png"))
    if not names:
        sys.exit(f"compare_images: no PNGs in {args.before}")
    identical = within = 0
    failures = []
    for name in names:
        other = args.after / name
        if not other.exists():
            failures.append(f"{name}: missing in {args.after}")
            continue
        a = Image.open(args.before / name).convert("RGBA")
        b = Image.open(other).convert("RGBA")
        if a.size != b.size:
            failures.append(f"{name}: size {a.size} vs {b.size}")
            continue
        diff = ImageChops.difference(a, b)
        worst = max(hi for _, hi in diff.getextrema())
        if worst == 0:
            identical += 1
            continue
        differing = sum(1 for px in diff.getdata() if max(px) > 0)
        line = f"{name}: max difference {worst}/255 on {differing} of {a.size[0] * a.size[1]} pixels"
        if worst <= args.tolerance:
            within += 1
            print(line)
        else:
            failures.append(line)
    print(f"compare_images: {len(names)} images, {identical} byte-identical, {within} within {args.tolerance}/255, "
          f"{len(failures)} failing")
    for f in failures:
        print("  FAIL " + f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
