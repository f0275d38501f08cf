#!/usr/bin/python3
"""A third opinion for the sphere grid under env.hdr: Monte-Carlo integrates the glTF BRDF (GGX, height-correlated
Smith, Schlick, Lambert with (1 - F(v.h)); spec appendix B) against make_hdr.py's exact radiance for chosen pixels
of sphere_grid.glb (camera 0,0,6.6 -> origin, fov 45, 384x192), then prints, tone mapped with Khronos PBR Neutral and
sRGB-encoded: single scattering only, + Lucerna's compensation (specular x (1 + f0 (1/Ess - 1))), + three.js's
(Fdez-Aguera: + Fms Ems x irradiance/pi, diffuse x (1 - Ess_total)), next to the two renders' pixels.

    mc_pixels.py LUCERNA.png THREE.png [--samples 200000] [--split-sum]

--split-sum adds Lucerna's split-sum approximation evaluated on the CPU (pre-filtered lobe around D, N = V = D) for
D = R (Lucerna now), D = mix(R, N, alpha) (Filament's dominant direction) and D = mix(R, N, roughness^4) (three.js).
"""
import argparse
import math
import os
import sys

import numpy as np
from PIL import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_hdr  # noqa: E402

W, H, EYE, FOV = 384, 192, np.array([0.0, 0.0, 6.6]), 45.0
rng = np.random.default_rng(1)


def env_lookup(env, d):
    h, w = env.shape[:2]
    u = 0.5 + np.arctan2(d[:, 2], d[:, 0]) / (2 * np.pi)
    v = 0.5 - np.arcsin(np.clip(d[:, 1], -1, 1)) / np.pi
    x = np.clip((u * w).astype(int), 0, w - 1)
    y = np.clip((v * h).astype(int), 0, h - 1)
    return env[y, x]


def frame(n):
    up = np.array([0.0, 0.0, 1.0]) if abs(n[2]) < 0.999 else np.array([1.0, 0.0, 0.0])
    t = np.cross(up, n)
    t /= np.linalg.norm(t)
    return t, np.cross(n, t)


def neutral(c):
    c = c.copy()
    x = c.min()
    c -= (x - 6.25 * x * x) if x < 0.08 else 0.04
    peak = c.max()
    s = 0.8 - 0.04
    if peak < s:
        return c
    d = 1 - s
    new_peak = 1 - d * d / (peak + d - s)
    c *= new_peak / peak
    g = 1 - 1 / (0.15 * (peak - new_peak) + 1)
    return c * (1 - g) + new_peak * g


def srgb8(c):
    c = np.clip(c, 0, 1)
    s = np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055)
    return np.round(s * 255).astype(int)


def integrate(env, n, v, base, metal, rough, count):
    f0 = 0.04 * (1 - metal) + base * metal
    alpha = max(rough * rough, 1e-4)
    a2 = alpha * alpha
    nv = max(n @ v, 1e-4)
    t, b = frame(n)
    xi = rng.random((count, 2))
    phi = 2 * np.pi * xi[:, 0]
    ct = np.sqrt((1 - xi[:, 1]) / (1 + (a2 - 1) * xi[:, 1]))
    st = np.sqrt(1 - ct * ct)
    h = (np.cos(phi) * st)[:, None] * t + (np.sin(phi) * st)[:, None] * b + ct[:, None] * n
    vh = h @ v
    l = 2 * vh[:, None] * h - v
    nl = l @ n
    ok = (nl > 0) & (vh > 0)
    nh = h @ n
    vis = 0.5 / (nl * np.sqrt(nv * nv * (1 - a2) + a2) + nv * np.sqrt(nl * nl * (1 - a2) + a2))
    fw = (1 - vh) ** 5
    w_spec = np.where(ok, vis * nl * 4 * vh / nh, 0.0)  # f_spec nl / pdf without F
    L = env_lookup(env, l)
    # single scattering specular with F = f0 + (1 - f0) fw
    spec = ((w_spec[:, None] * (f0[None, :] + (1 - f0[None, :]) * fw[:, None])) * L).mean(0)
    ess = w_spec.mean()  # white furnace, F = 1
    ess_a = (w_spec * (1 - fw)).mean()  # the f0 part (A) and f90 part (B): Ess(f0) = f0 A + B
    ess_b = (w_spec * fw).mean()
    # diffuse: cosine sampling, (1 - F(v.h)) base/pi (1 - metal)
    xi = rng.random((count, 2))
    phi = 2 * np.pi * xi[:, 0]
    r = np.sqrt(xi[:, 1])
    l = (r * np.cos(phi))[:, None] * t + (r * np.sin(phi))[:, None] * b + np.sqrt(1 - xi[:, 1])[:, None] * n
    hh = l + v
    hh /= np.linalg.norm(hh, axis=1, keepdims=True)
    F = f0[None, :] + (1 - f0[None, :]) * ((1 - np.clip(hh @ v, 0, 1)) ** 5)[:, None]
    Ld = env_lookup(env, l)
    diff = ((1 - F) * Ld).mean(0) * base * (1 - metal)
    irr_over_pi = Ld.mean(0)  # irradiance / pi
    single = spec + diff
    lucerna_model = spec * (1 + f0 * (1 / max(ess, 1e-4) - 1)) + diff
    fss_ess = f0 * ess_a + ess_b
    ems = 1 - (ess_a + ess_b)
    favg = f0 + (1 - f0) / 21
    fms = fss_ess * favg / (1 - ems * favg)
    three_model = spec + fms * ems * irr_over_pi + diff
    # Lucerna's split sum (pre-filtered radiance around a direction D, N = V = D, weights n.l) with its DFG albedo
    # and compensation, for D = the mirror direction R (what Lucerna does) and D bent towards N (Filament's
    # dominant direction mix(R, N, alpha), three.js's mix(R, N, roughness^4))
    R = 2 * nv * n - v
    split = {}
    for name, k in (("R", 0.0), ("alpha", alpha), ("r^4", rough ** 4)):
        D = (1 - k) * R + k * n
        D /= np.linalg.norm(D)
        split[name] = prefiltered(env, D, alpha, count) * fss_ess * (1 + f0 * (1 / max(ess, 1e-4) - 1)) + diff
    return single, lucerna_model, three_model, ess, split


def prefiltered(env, D, alpha, count):
    if alpha <= 1e-4:
        return env_lookup(env, D[None, :])[0]
    a2 = alpha * alpha
    t, b = frame(D)
    xi = rng.random((count, 2))
    phi = 2 * np.pi * xi[:, 0]
    ct = np.sqrt((1 - xi[:, 1]) / (1 + (a2 - 1) * xi[:, 1]))
    st = np.sqrt(1 - ct * ct)
    h = (np.cos(phi) * st)[:, None] * t + (np.sin(phi) * st)[:, None] * b + ct[:, None] * D
    l = 2 * (h @ D)[:, None] * h - D
    w = np.clip(l @ D, 0, None)
    return (env_lookup(env, l) * w[:, None]).sum(0) / w.sum()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("lucerna")
    ap.add_argument("three")
    ap.add_argument("--samples", type=int, default=200000)
    ap.add_argument("--split-sum", action="store_true", help="also Lucerna's split sum with and without a dominant direction")
    a = ap.parse_args()
    env = make_hdr.build(2048)
    Limg = np.asarray(Image.open(a.lucerna).convert("RGB")).astype(int)
    Timg = np.asarray(Image.open(a.three).convert("RGB")).astype(int)
    th = math.tan(math.radians(FOV / 2))
    print(f"{'sphere':14} {'where':6} {'single':>13} {'+Lucerna comp':>15} {'+three comp':>13} "
          f"{'Lucerna px':>13} {'three px':>13}")
    for row, (metal, base) in enumerate([(1.0, np.array([0.95, 0.64, 0.54])), (0.0, np.array([0.8, 0.1, 0.1]))]):
        for k, rough in enumerate([0.0, 0.25, 0.5, 0.75, 1.0]):
            c = np.array([k - 2.0, 0.5 - row, 0.0])
            for where, dy in (("centre", 0.0), ("up", 0.55), ("down", -0.55)):
                # the point on the sphere at height dy x radius from the centre, on the side facing the eye
                target = c + np.array([0.0, dy * 0.45, 0.45 * math.sqrt(1 - dy * dy)])
                dv = target - EYE
                ndc_x = (dv[0] / -dv[2]) / (th * W / H)
                ndc_y = (dv[1] / -dv[2]) / th
                px = int((ndc_x + 1) / 2 * W)
                py = int((1 - ndc_y) / 2 * H)
                # the ray through that pixel's centre, intersected with the sphere
                x = ((px + 0.5) / W * 2 - 1) * th * W / H
                y = (1 - (py + 0.5) / H * 2) * th
                d = np.array([x, y, -1.0])
                d /= np.linalg.norm(d)
                oc = EYE - c
                bq = oc @ d
                disc = bq * bq - (oc @ oc - 0.45 ** 2)
                if disc < 0:
                    continue
                p = EYE + d * (-bq - math.sqrt(disc))
                n = (p - c) / 0.45
                v = -d
                single, lm, tm, ess, split = integrate(env, n, v, base, metal, rough, a.samples)
                fmt = lambda col: "%3d,%3d,%3d" % tuple(srgb8(neutral(col)))  # noqa: E731
                print(f"{('metal' if metal else 'diel') + f' r{rough}':14} {where:6} {fmt(single):>13} "
                      f"{fmt(lm):>15} {fmt(tm):>13} {'%3d,%3d,%3d' % tuple(Limg[py, px]):>13} "
                      f"{'%3d,%3d,%3d' % tuple(Timg[py, px]):>13}" +
                      (" | split sum D=R %s, D=mix(R,N,alpha) %s, D=mix(R,N,r^4) %s" % tuple(fmt(split[k]) for k in ("R", "alpha", "r^4")) if a.split_sum else ""))


if __name__ == "__main__":
    main()
