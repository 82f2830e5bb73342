#!/usr/bin/env python3
# tests/mkdf3.py — writes the small df3 voxel files of tests/scenes/tex_density_file.pov (16- and 32-bit voxels).
# Usage: mkdf3.py OUT16.df3 OUT32.df3
# df3: three big-endian 16-bit sizes nx ny nz, then the voxels (x fastest), big-endian.
import math
import struct
import sys


def field(x, y, z, nx, ny, nz):
    # a blob and a ripple: smooth enough to show the interpolation modes apart
    u, v, w = (x + 0.5) / nx - 0.5, (y + 0.5) / ny - 0.5, (z + 0.5) / nz - 0.5
    r = math.sqrt(u * u + v * v + w * w)
    f = 0.5 + 0.5 * math.cos(9.0 * r) * math.exp(-2.0 * r)
    f += 0.15 * math.sin(7.0 * u + 3.0 * w)
    return min(1.0, max(0.0, f))


def write(path, nx, ny, nz, width):
    top = (1 << (8 * width)) - 1
    fmt = {2: ">H", 4: ">I"}[width]
    with open(path, "wb") as f:
        f.write(struct.pack(">HHH", nx, ny, nz))
        for z in range(nz):
            for y in range(ny):
                for x in range(nx):
                    f.write(struct.pack(fmt, int(round(field(x, y, z, nx, ny, nz) * top))))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: mkdf3.py OUT16.df3 OUT32.df3")
    write(sys.argv[1], 12, 10, 8, 2)
    write(sys.argv[2], 7, 6, 5, 4)
