#!/usr/bin/python3
"""Writes a smooth but asymmetric equirectangular environment as a Radiance .hdr (RGBE, flat scanlines).

    make_hdr.py OUT.hdr [--width 2048]

The map follows three.js's equirectangular convention (the one Lucerna documents): +Y up, the top row is the
zenith, u = 0.5 + atan2(d.z, d.x) / (2 pi). Contents (linear radiance, largest value about 40):

- a sky gradient (pale horizon to blue zenith) and a darker warm ground, blended smoothly across the horizon;
- three soft rectangular white panels (studio softboxes) at different azimuths and heights;
- one soft green panel on the -X side, low;
- one bright orange blob, off every axis, up and to the +X/+Z side: direction (0.55, 0.45, 0.70).

So a mirror sphere seen from +Z shows the orange blob up and to the right of its centre, the green panel on its
left rim; a mirrored (x -> -x) or turned map moves them.
"""
import argparse
import sys

import numpy as np

BLOB_DIRECTION = np.array([0.55, 0.45, 0.70])


def smoothstep(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def directions(width, height):
    u = (np.arange(width) + 0.5) / width
    v = (np.arange(height) + 0.5) / height
    phi = (u - 0.5) * 2.0 * np.pi  # azimuth: d.x = cos(phi) sin(theta), d.z = sin(phi) sin(theta)
    theta = v * np.pi  # from the zenith (row 0)
    st = np.sin(theta)[:, None]
    d = np.stack([np.cos(phi)[None, :] * st, np.broadcast_to(np.cos(theta)[:, None], (height, width)),
                  np.sin(phi)[None, :] * st], axis=-1)
    return d, phi, theta


def panel(d, azimuth_deg, elevation_deg, half_w_deg, half_h_deg, soft_deg):
    """A soft rectangle in the panel's own angular coordinates (azimuth offset x cos(elev), elevation)."""
    az = np.radians(azimuth_deg)
    elev_d = np.degrees(np.arcsin(np.clip(d[..., 1], -1, 1)))
    az_d = np.degrees(np.arctan2(d[..., 2], d[..., 0]))
    daz = (az_d - azimuth_deg + 180.0) % 360.0 - 180.0
    x = np.abs(daz * np.cos(np.radians(elev_d)))
    y = np.abs(elev_d - elevation_deg)
    del az
    return (1.0 - smoothstep(half_w_deg - soft_deg, half_w_deg + soft_deg, x)) * \
           (1.0 - smoothstep(half_h_deg - soft_deg, half_h_deg + soft_deg, y))


def build(width):
    height = width // 2
    d, _, _ = directions(width, height)
    y = d[..., 1]
    horizon = np.array([1.0, 0.97, 0.92]) * 0.9
    zenith = np.array([0.22, 0.40, 0.85]) * 1.1
    ground = np.array([0.30, 0.22, 0.15]) * 0.5
    t = np.sqrt(np.clip(y, 0, 1))[..., None]
    sky = horizon * (1 - t) + zenith * t
    g = smoothstep(-0.08, 0.04, y)[..., None]
    img = ground * (1 - g) + sky * g
    white = np.array([1.0, 1.0, 1.0])
    # azimuths in the map's atan2(z, x) degrees: 90 = +Z (towards a default camera), -90 = -Z, 0 = +X, 180 = -X
    img = img + white[None, None, :] * 8.0 * panel(d, -60.0, 40.0, 22.0, 12.0, 4.0)[..., None]   # behind-right, high
    img = img + white[None, None, :] * 5.0 * panel(d, 150.0, 25.0, 15.0, 20.0, 5.0)[..., None]   # front-left
    img = img + white[None, None, :] * 3.0 * panel(d, -150.0, 60.0, 30.0, 8.0, 5.0)[..., None]   # behind-left, top
    img = img + np.array([0.2, 1.0, 0.3])[None, None, :] * 4.0 * panel(d, 180.0, 5.0, 10.0, 10.0, 4.0)[..., None]
    b = BLOB_DIRECTION / np.linalg.norm(BLOB_DIRECTION)
    cosang = np.clip(d @ b, -1, 1)
    ang = np.degrees(np.arccos(cosang))
    blob = np.exp(-0.5 * (ang / 5.0) ** 2)
    img = img + np.array([1.0, 0.45, 0.08])[None, None, :] * 40.0 * blob[..., None]
    return img.astype(np.float32)


def to_rgbe(img):
    m = img.max(axis=-1)
    mant, expo = np.frexp(m)
    scale = np.where(m > 1e-32, mant * 256.0 / np.maximum(m, 1e-38), 0.0)
    rgbe = np.zeros(img.shape[:2] + (4,), np.uint8)
    rgbe[..., :3] = np.clip(img * scale[..., None], 0, 255).astype(np.uint8)
    rgbe[..., 3] = np.where(m > 1e-32, expo + 128, 0).astype(np.uint8)
    return rgbe


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--width", type=int, default=2048)
    a = ap.parse_args()
    img = build(a.width)
    rgbe = to_rgbe(img)
    h, w = img.shape[:2]
    with open(a.out, "wb") as f:
        f.write(b"#?RADIANCE\n# lucerna scripts/reference/make_hdr.py\nFORMAT=32-bit_rle_rgbe\n\n")
        f.write(f"-Y {h} +X {w}\n".encode())
        f.write(rgbe.tobytes())
    print(f"{a.out}: {w}x{h}, max radiance {img.max():.2f}, mean {img.mean():.3f}", file=sys.stderr)


if __name__ == "__main__":
    main()
