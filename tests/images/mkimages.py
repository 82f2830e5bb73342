#!/usr/bin/env python3
# tests/images/mkimages.py — writes the small test images the img_/uv_/bump_ scenes read (no dependencies).
# Usage: python3 tests/images/mkimages.py [outdir]   (default: the directory of this script)
import os, struct, sys, zlib

def png(path, w, h, ctype, rows, depth=8, plte=None, trns=None, gama=None, srgb=False):
    """rows: list of h lists of samples (ints), already in the PNG sample order."""
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    raw = b""
    for r in rows:
        raw += b"\0"
        if depth == 8:
            raw += bytes(r)
        elif depth == 16:
            raw += b"".join(struct.pack(">H", v) for v in r)
        else:                                   # 1, 2, 4 bits: pack big-endian
            per = 8 // depth
            for i in range(0, len(r), per):
                b = 0
                for k in range(per):
                    v = r[i + k] if i + k < len(r) else 0
                    b |= v << (8 - depth * (k + 1))
                raw += bytes([b])
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, ctype, 0, 0, 0))
    if srgb:
        out += chunk(b"sRGB", b"\0")
    if gama:
        out += chunk(b"gAMA", struct.pack(">I", int(round(gama * 100000))))
    if plte:
        out += chunk(b"PLTE", b"".join(bytes(c) for c in plte))
    if trns:
        out += chunk(b"tRNS", bytes(trns))
    out += chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")
    open(path, "wb").write(out)

def pnm(path, w, h, rows, gray=False):
    head = b"P5" if gray else b"P6"
    data = b"".join(bytes(r) for r in rows)
    open(path, "wb").write(head + b"\n%d %d\n255\n" % (w, h) + data)

def tga(path, w, h, rows, alpha=False):
    # uncompressed true colour, origin top-left (descriptor bit 5), BGR(A)
    hdr = struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, w, h, 32 if alpha else 24,
                      (8 if alpha else 0) | 0x20)
    data = b""
    n = 4 if alpha else 3
    for r in rows:
        for i in range(0, len(r), n):
            px = r[i:i + n]
            data += bytes([px[2], px[1], px[0]] + ([px[3]] if alpha else []))
    open(path, "wb").write(hdr + data)

def gif(path, w, h, idx, plte, trans=None):
    """8-bit GIF89a, global colour table, LZW with a clear code every 200 codes (9-bit codes)."""
    pal = list(plte) + [(0, 0, 0)] * (256 - len(plte))
    out = b"GIF89a" + struct.pack("<HHBBB", w, h, 0xF7, 0, 0)
    out += b"".join(bytes(c) for c in pal)
    if trans is not None:
        out += b"\x21\xf9\x04" + bytes([1, 0, 0, trans, 0])
    out += b"\x2c" + struct.pack("<HHHHB", 0, 0, w, h, 0)
    clear, end = 256, 257
    codes = [clear]
    n = 0
    for row in idx:
        for v in row:
            codes.append(v)
            n += 1
            if n % 200 == 0:
                codes.append(clear)
    codes.append(end)
    bits, nbits, data = 0, 0, bytearray()
    for c in codes:                      # no string table used: every code is one pixel, 9 bits
        bits |= c << nbits
        nbits += 9
        while nbits >= 8:
            data.append(bits & 255)
            bits >>= 8
            nbits -= 8
    if nbits:
        data.append(bits & 255)
    out += bytes([8])
    for i in range(0, len(data), 255):
        blk = data[i:i + 255]
        out += bytes([len(blk)]) + bytes(blk)
    out += b"\x00\x3b"
    open(path, "wb").write(out)

def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    W, H = 8, 6
    # colour test card: every pixel distinct; red grows to the right, green downwards,
    # blue marks the corners (so flips and off-by-one pixel centres show)
    def card(x, y):
        r = 20 + x * 30
        g = 20 + y * 40
        b = 250 if (x in (0, W - 1) and y in (0, H - 1)) else (120 if (x + y) % 2 else 40)
        return [r, g, b]
    rgb = [sum((card(x, y) for x in range(W)), []) for y in range(H)]
    png(os.path.join(out, "card.png"), W, H, 2, rgb)
    png(os.path.join(out, "card_srgb.png"), W, H, 2, rgb, srgb=True)
    png(os.path.join(out, "card_gama.png"), W, H, 2, rgb, gama=1 / 1.8)
    pnm(os.path.join(out, "card.ppm"), W, H, rgb)
    tga(os.path.join(out, "card.tga"), W, H, rgb)
    # 16-bit version of the card
    png(os.path.join(out, "card16.png"), W, H, 2, [[v * 257 for v in r] for r in rgb], depth=16)
    # alpha: the card with alpha falling from 255 at the left to 0 at the right
    rgba = [sum((card(x, y) + [255 - x * 36] for x in range(W)), []) for y in range(H)]
    png(os.path.join(out, "card_alpha.png"), W, H, 6, rgba)
    tga(os.path.join(out, "card_alpha.tga"), W, H, rgba, alpha=True)
    # grey ramp 8x6 (8-bit grey) for bump maps and image_pattern
    grey = [[(x * 32 + y * 8) % 256 for x in range(W)] for y in range(H)]
    png(os.path.join(out, "ramp.png"), W, H, 0, grey)
    pnm(os.path.join(out, "ramp.pgm"), W, H, grey, gray=True)
    # smooth height field 32x32 for bump maps: a dome and a ridge
    N = 32
    hf = []
    for y in range(N):
        row = []
        for x in range(N):
            dx, dy = (x - 11.5) / 8.0, (y - 13.5) / 8.0
            v = max(0.0, 1.0 - dx * dx - dy * dy) * 200 + (50 if 20 <= x <= 24 else 0)
            row.append(int(min(255, v)))
        hf.append(row)
    png(os.path.join(out, "bumps.png"), N, N, 0, hf)
    png(os.path.join(out, "bumps_rgb.png"), N, N, 2, [sum(([v, v // 2, 255 - v] for v in r), []) for r in hf])
    # palette image, 4 bits, 6 colours (index 2 partly transparent through tRNS)
    plte = [(255, 0, 0), (0, 160, 0), (0, 0, 255), (255, 255, 0), (255, 255, 255), (40, 40, 40)]
    idx = [[(x // 2 + y // 2 * 2) % 6 for x in range(W)] for y in range(H)]
    png(os.path.join(out, "pal.png"), W, H, 3, idx, depth=4, plte=plte)
    png(os.path.join(out, "pal_trns.png"), W, H, 3, idx, depth=4, plte=plte, trns=[255, 255, 96])
    gif(os.path.join(out, "pal.gif"), W, H, idx, plte)
    # material_map index image: 3 regions by index
    mm = [[(0 if x < 3 else 1 if x < 6 else 2) if y < 4 else 1 for x in range(W)] for y in range(H)]
    png(os.path.join(out, "matmap.png"), W, H, 3, mm, depth=8, plte=[(0, 0, 0), (128, 128, 128), (255, 255, 255)])
    # a PNG cut short in its image data (for the "cannot read" error test)
    data = open(os.path.join(out, "card.png"), "rb").read()
    open(os.path.join(out, "truncated.png"), "wb").write(data[:len(data) * 2 // 3])
    # 4x3 cube net for the skybox / uv box test (each face its own colour with a marker)
    CW = 8
    net = []
    faces = {(1, 2): (200, 60, 60), (0, 1): (60, 200, 60), (1, 1): (60, 60, 200), (2, 1): (200, 200, 60),
             (3, 1): (60, 200, 200), (1, 0): (200, 60, 200)}
    for y in range(3 * CW):
        row = []
        for x in range(4 * CW):
            fy = 2 - y // CW                    # v row of the net: 0 bottom .. 2 top
            f = faces.get((x // CW, fy), (0, 0, 0))
            lx, ly = x % CW, y % CW
            if lx < 2 and ly < 2:               # marker in each face's top-left corner
                f = (255, 255, 255)
            row += list(f)
        net.append(row)
    png(os.path.join(out, "cubenet.png"), 4 * CW, 3 * CW, 2, net)

if __name__ == "__main__":
    main()
