#!/usr/bin/env python3
# tests/cubemaps/mkcube.py — writes the small images of the cube_*/sky_* scenes: a 4x3 cube net, its six faces apart, an equirectangular sky (no dependencies).
# Usage: python3 tests/cubemaps/mkcube.py [outdir]   (default: the directory of this script)
import os, struct, sys, zlib

def png(path, w, h, pix):
    """pix(x, y) -> (r, g, b) bytes, y = 0 the top row."""
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    raw = bytearray()
    for y in range(h):
        raw.append(0)
        for x in range(w):
            raw.extend(pix(x, y))
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    out += chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(out)

F = 48          # face size in pixels
# POV-Ray's box uv net (seen from outside): column, row (row 0 the top) of each face
NET = {"ymax": (1, 0), "xmin": (0, 1), "zmax": (1, 1), "xmax": (2, 1), "zmin": (3, 1), "ymin": (1, 2)}
BASE = {"xmin": (200, 60, 50), "xmax": (50, 170, 70), "ymin": (120, 90, 40),
        "ymax": (70, 120, 220), "zmin": (200, 180, 40), "zmax": (160, 60, 190)}

def face_pixel(name, x, y):
    """A face: its colour, brighter to the right, darker downwards, a grid every 8 pixels and an
    L-shaped mark in the top-left corner (so that a flip or a turn shows)."""
    r, g, b = BASE[name]
    k = 0.55 + 0.45 * x / (F - 1) - 0.25 * y / (F - 1)
    c = [min(255, int(v * k + 20)) for v in (r, g, b)]
    if x % 8 == 0 or y % 8 == 0:
        c = [min(255, v + 60) for v in c]
    if (3 <= x <= 6 and 3 <= y <= 20) or (3 <= x <= 14 and 17 <= y <= 20):
        c = [250, 250, 250]
    return bytes(c)

def cross_pixel(x, y):
    col, row = x // F, y // F
    for name, (c, r) in NET.items():
        if (c, r) == (col, row):
            return face_pixel(name, x - c * F, y - r * F)
    return b"\0\0\0"

def sky_pixel(x, y, w=128, h=64):
    """Equirectangular: u = x/w the longitude, v the latitude; a horizon-to-zenith gradient,
    coloured meridians every 45 degrees, a warm band below the horizon."""
    lat = 0.5 - (y + 0.5) / h         # +0.5 zenith .. -0.5 nadir
    if lat < 0:
        c = [90 + int(120 * -lat), 70, 40]
    else:
        c = [int(40 + 160 * (0.5 - lat)), int(90 + 120 * (0.5 - lat)), 230]
    if x % (w // 8) == 0:
        i = x // (w // 8)
        c = [(60 + 40 * i) % 256, (250 - 30 * i) % 256, (30 + 70 * i) % 256]
    if y % 8 == 0:
        c = [min(255, v + 40) for v in c]
    return bytes(c)

def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    png(os.path.join(out, "cross.png"), 4 * F, 3 * F, cross_pixel)
    for name in NET:
        png(os.path.join(out, "face_%s.png" % name), F, F, lambda x, y, n=name: face_pixel(n, x, y))
    png(os.path.join(out, "sky.png"), 128, 64, sky_pixel)

main()
