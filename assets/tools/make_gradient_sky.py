#!/usr/bin/env python3
"""Generate an environment map: assets/gradient_sky.hdr.

An equirectangular sky (row 0 straight up, as docs/GLTF.md's environment maps) of 256 x 128 texels: above the
horizon a blue sky that brightens towards the horizon, radiance (0.6, 0.65, 0.7) - t (0.3, 0.15, -0.3) with
t = sqrt(cos(zenith angle)); below it a grey ground of radiance 0.15. No sun: the scene's own lights stay its
direct light, and the map's light is smooth enough that neither renderer needs to sample it (the path tracer finds
it by BSDF sampling alone). Written as Radiance RGBE (flat scanlines), which both renderers read through the image
layer; the stored values are RGBE's rounding of these, the same for both.

Run from the repository root (standard library only, deterministic output):

    python3 assets/tools/make_gradient_sky.py
"""

import math
import os

OUT_PATH = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "gradient_sky.hdr"))
WIDTH, HEIGHT = 256, 128
GROUND = 0.15


def radiance(row):
    up = math.cos((row + 0.5) / HEIGHT * math.pi)
    if up <= 0.0:
        return (GROUND, GROUND, GROUND)
    t = math.sqrt(up)
    return (0.6 - 0.3 * t, 0.65 - 0.15 * t, 0.7 + 0.3 * t)


def rgbe(colour):
    largest = max(colour)
    if largest < 1e-32:
        return bytes(4)
    mantissa, exponent = math.frexp(largest)  # largest = mantissa * 2^exponent, mantissa in [0.5, 1)
    scale = mantissa * 256.0 / largest
    return bytes([int(c * scale) for c in colour] + [exponent + 128])


def main():
    header = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (HEIGHT, WIDTH)
    rows = [rgbe(radiance(row)) * WIDTH for row in range(HEIGHT)]
    with open(OUT_PATH, "wb") as f:
        f.write(header + b"".join(rows))
    print("%s: %d x %d, zenith %s, horizon %s, ground %.2f" %
          (OUT_PATH, WIDTH, HEIGHT, radiance(0), radiance(HEIGHT // 2 - 1), GROUND))


if __name__ == "__main__":
    main()
