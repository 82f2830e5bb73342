#!/usr/bin/env python3
# samples/gen_textures.py — makes the showcase's textures in samples/textures/: a 4x3 cube-net sky, floor tiles and their bump map, a uv planet, a uv die (python3 only).
# Usage: python3 samples/gen_textures.py [outdir]   (default: samples/textures beside this script)
# The PNGs are shipped too (small), so `./prt samples/showcase.pov` needs nothing else; run this
# to remake or change them. Deterministic: the same bytes on every run.
import math, os, struct, sys, zlib

# ---- PNG writer (8-bit grey or RGB; per-row Sub/Up filters so that gradients compress) --------
def png(path, w, h, ch, rows):
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    raw = bytearray()
    prev = bytes(w * ch)
    for r in rows:
        r = bytes(r)
        sub = bytes((r[i] - (r[i - ch] if i >= ch else 0)) & 255 for i in range(len(r)))
        up = bytes((r[i] - prev[i]) & 255 for i in range(len(r)))
        cost = lambda f: sum(v if v < 128 else 256 - v for v in f)
        if cost(sub) <= cost(up):
            raw += b"\1" + sub
        else:
            raw += b"\2" + up
        prev = r
    ctype = 0 if ch == 1 else 2
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, ctype, 0, 0, 0))
    out += chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(out)

def clamp8(v):
    return 0 if v <= 0 else 255 if v >= 1 else int(v * 255 + 0.5)

def srgb8(c):
    """linear [0,1] -> sRGB byte (POV-Ray decodes PNGs without a gAMA chunk as sRGB)."""
    out = []
    for v in c:
        v = max(0.0, min(1.0, v))
        out.append(clamp8(12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055))
    return out

def mix(a, b, t):
    return [x + (y - x) * t for x, y in zip(a, b)]

# ---- value noise (a fixed hash: deterministic) -------------------------------------------------
def h3(i, j, k):
    n = (i * 73856093) ^ (j * 19349663) ^ (k * 83492791)
    n = (n ^ (n >> 13)) * 1274126177 & 0xffffffff
    return ((n ^ (n >> 16)) & 0xffff) / 65535.0

def vnoise(x, y, z):
    i, j, k = math.floor(x), math.floor(y), math.floor(z)
    fx, fy, fz = x - i, y - j, z - k
    sx, sy, sz = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy), fz * fz * (3 - 2 * fz)
    def lerp(a, b, t): return a + (b - a) * t
    c = [[[h3(i + a, j + b, k + d) for d in (0, 1)] for b in (0, 1)] for a in (0, 1)]
    return lerp(lerp(lerp(c[0][0][0], c[0][0][1], sz), lerp(c[0][1][0], c[0][1][1], sz), sy),
                lerp(lerp(c[1][0][0], c[1][0][1], sz), lerp(c[1][1][0], c[1][1][1], sz), sy), sx)

def fbm(x, y, z, oct=5):
    s, a, f = 0.0, 0.5, 1.0
    for _ in range(oct):
        s += a * vnoise(x * f, y * f, z * f)
        a *= 0.5
        f *= 2.03
    return s

# ---- the environment: a sky at dusk over hills, as a function of the view direction -----------
SUN = (lambda v: [c / math.sqrt(sum(x * x for x in v)) for c in v])([-0.6, 0.16, 0.8])

def ground(x, y, z, hill):
    if y >= 0:                                      # the hills, hazy in the distance
        return mix([0.16, 0.12, 0.16], [0.07, 0.08, 0.06], min(1.0, y / hill))
    t = -y
    g = fbm(x / (t + 0.05) * 0.6, z / (t + 0.05) * 0.6, 3.1, 4)
    base = mix([0.05, 0.09, 0.04], [0.12, 0.1, 0.05], g)
    return mix(base, [0.02, 0.03, 0.02], min(1.0, t * 1.5))

def sky(x, y, z):
    h = max(0.0, y)
    c = mix([1.0, 0.55, 0.3], [0.25, 0.38, 0.75], min(1.0, h ** 0.6 * 1.6))
    c = mix(c, [0.06, 0.1, 0.3], min(1.0, max(0.0, h - 0.5) * 1.6))
    cs = x * SUN[0] + y * SUN[1] + z * SUN[2]
    glow = max(0.0, cs) ** 24 * 0.9 + max(0.0, cs) ** 4 * 0.25
    c = [v + glow * k for v, k in zip(c, [1.0, 0.7, 0.4])]
    if cs > 0.9993:
        c = [4.0, 3.4, 2.6]                         # the sun's disc (clipped to white)
    if 0.04 < y < 0.6:                              # clouds in a band above the horizon
        k = 1.0 / (y + 0.15)
        n = fbm(x * k * 1.3 + 11, z * k * 1.3, 7.7, 5)
        n = max(0.0, (n - 0.46) * 3.5) * min(1.0, (y - 0.04) * 12) * min(1.0, (0.6 - y) * 4)
        lit = mix([0.55, 0.4, 0.45], [1.0, 0.75, 0.55], max(0.0, cs))
        c = mix(c, lit, min(0.85, n))
    return c

def env(d, texel):
    """Colour seen in direction d; texel: the angular size of a texel, to antialias the
    hills' silhouette (their coverage of the texel, not a hard edge)."""
    x, y, z = d
    az = math.atan2(x, z)
    hill = 0.012 + 0.11 * fbm(math.cos(az) * 3.0 + 5, math.sin(az) * 3.0, 0.5, 5) ** 2 \
        + 0.05 * max(0.0, math.sin(az * 2 + 1)) ** 3
    cover = min(1.0, max(0.0, (hill - y) / (3 * texel) + 0.5))   # soft: 3 texels
    if cover >= 1.0:
        return ground(x, y, z, hill)
    if cover <= 0.0:
        return sky(x, y, z)
    return mix(sky(x, y, z), ground(x, y, z, hill), cover)

# POV-Ray's box uv net (4 x 3 cells, v up): face -> (column, row from the BOTTOM), and the
# direction of a face point (a, b in [-1, 1]: a to the cell's right, b up).
NET = {
    "xmin": (0, 1, lambda a, b: (-1, b, a)),
    "zmax": (1, 1, lambda a, b: (a, b, 1)),
    "xmax": (2, 1, lambda a, b: (1, b, -a)),
    "zmin": (3, 1, lambda a, b: (-a, b, -1)),
    "ymax": (1, 2, lambda a, b: (a, 1, -b)),
    "ymin": (1, 0, lambda a, b: (a, -1, b)),
}

def cross(F):
    rows = []
    for py in range(3 * F):
        row = []
        rfb = 2 - py // F                           # the cell's row counted from the bottom
        for px in range(4 * F):
            col = px // F
            cell = [f for (c, r, f) in NET.values() if c == col and r == rfb]
            if not cell:
                row += [0, 0, 0]
                continue
            a = ((px % F) + 0.5) / F * 2 - 1
            b = 1 - ((py % F) + 0.5) / F * 2
            v = cell[0](a, b)
            n = math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
            row += srgb8(env((v[0] / n, v[1] / n, v[2] / n), 2.0 / F / n))
        rows.append(row)
    return rows

# ---- floor tiles (colour) and their height map (bump_map) ---------------------------------------
def tiles(N, height=False):
    rows = []
    T = N // 4
    for y in range(N):
        row = []
        for x in range(N):
            tx, ty = x // T, y // T
            gx, gy = x % T, y % T
            edge = min(gx, gy, T - 1 - gx, T - 1 - gy)
            n = fbm(x * 0.05, y * 0.05, (tx * 4 + ty) * 1.7, 4)
            vein = abs(math.sin((x * 0.7 + y * 0.3) * 0.06 + n * 9))
            if height:
                hgt = 0.15 if edge < 2 else min(1.0, 0.55 + edge * 0.08) - 0.1 * n
                row.append(clamp8(hgt))
                continue
            if edge < 2:
                c = [0.08, 0.08, 0.07]
            elif (tx + ty) % 2 == 0:
                c = mix([0.78, 0.74, 0.66], [0.45, 0.42, 0.38], vein ** 8 * 0.7 + n * 0.3)
            else:
                c = mix([0.16, 0.2, 0.24], [0.5, 0.55, 0.6], vein ** 6 * 0.6 + n * 0.25)
            row += srgb8(c)
        rows.append(row)
    return rows

# ---- a banded planet (equirectangular, for a uv-mapped sphere) ---------------------------------
def planet(W, H):
    rows = []
    for y in range(H):
        lat = (0.5 - (y + 0.5) / H) * math.pi
        row = []
        for x in range(W):
            lon = (x + 0.5) / W * 2 * math.pi
            p = (math.cos(lat) * math.cos(lon), math.sin(lat), math.cos(lat) * math.sin(lon))
            t = fbm(p[0] * 2 + 3, p[1] * 2, p[2] * 2, 5)
            band = math.sin(lat * 7 + t * 5)
            c = mix([0.62, 0.35, 0.15], [0.95, 0.85, 0.62], band * 0.5 + 0.5)
            spot = math.exp(-((lat + 0.35) ** 2 / 0.01 + (lon - 2.0) ** 2 / 0.05))
            c = mix(c, [0.75, 0.2, 0.1], min(1.0, spot * 1.5))
            row += srgb8(c)
        rows.append(row)
    return rows

# ---- a die: the six faces on POV-Ray's box net --------------------------------------------------
PIPS = {1: [(0, 0)], 2: [(-1, -1), (1, 1)], 3: [(-1, -1), (0, 0), (1, 1)],
        4: [(-1, -1), (1, -1), (-1, 1), (1, 1)], 5: [(-1, -1), (1, -1), (0, 0), (-1, 1), (1, 1)],
        6: [(-1, -1), (1, -1), (-1, 0), (1, 0), (-1, 1), (1, 1)]}
DIE = {"zmin": 1, "xmax": 2, "ymax": 3, "ymin": 4, "xmin": 5, "zmax": 6}

def die(F):
    rows = []
    for py in range(3 * F):
        row = []
        rfb = 2 - py // F
        for px in range(4 * F):
            col = px // F
            face = [k for k, (c, r, _) in NET.items() if c == col and r == rfb]
            if not face:
                row += [0, 0, 0]
                continue
            a = ((px % F) + 0.5) / F * 2 - 1
            b = 1 - ((py % F) + 0.5) / F * 2
            c = [0.85, 0.05, 0.04]
            for (i, j) in PIPS[DIE[face[0]]]:
                if (a - i * 0.5) ** 2 + (b - j * 0.5) ** 2 < 0.03:
                    c = [0.95, 0.95, 0.9]
            if max(abs(a), abs(b)) > 0.93:
                c = [0.5, 0.03, 0.02]
            row += srgb8(c)
        rows.append(row)
    return rows

def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "textures")
    os.makedirs(out, exist_ok=True)
    F = 256
    png(os.path.join(out, "sky_cross.png"), 4 * F, 3 * F, 3, cross(F))
    png(os.path.join(out, "tiles.png"), 256, 256, 3, tiles(256))
    png(os.path.join(out, "tiles_bump.png"), 256, 256, 1, tiles(256, height=True))
    png(os.path.join(out, "planet.png"), 256, 128, 3, planet(256, 128))
    png(os.path.join(out, "die.png"), 256, 192, 3, die(64))

main()
