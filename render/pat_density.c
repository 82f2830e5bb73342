/* pat_density.c — the `density_file df3 "file"` pattern: reading POV-Ray's df3 voxel files (stdio) and POV-Ray 3.7's lookups (none, trilinear, tricubic). */
#include "render/pattern.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* df3: three big-endian 16-bit sizes nx ny nz, then nx*ny*nz big-endian voxels of 1, 2 or 4
 * bytes (the width follows from the file size), x fastest, then y, then z. POV-Ray divides
 * each voxel by the largest value of its width (255, 65535, 4294967295). */
const char *rt_density_load(const char *path, void *(*alloc)(void *, size_t), void *actx,
                            RtDensityFile *out)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return "cannot open the file";
    unsigned char h[6];
    if (fread(h, 1, 6, f) != 6) {
        fclose(f);
        return "too short for the df3 header";
    }
    long nx = (h[0] << 8) | h[1], ny = (h[2] << 8) | h[3], nz = (h[4] << 8) | h[5];
    if (fseek(f, 0, SEEK_END) != 0) {
        fclose(f);
        return "cannot read the file";
    }
    long len = ftell(f) - 6;
    long n = nx * ny * nz;
    if (n <= 0) {
        fclose(f);
        return "empty voxel grid";
    }
    int width = len == n ? 1 : len == 2 * n ? 2 : len == 4 * n ? 4 : 0;
    if (!width) {
        fclose(f);
        return "size does not match the voxel grid (1, 2 or 4 bytes per voxel)";
    }
    unsigned char *raw = alloc(actx, (size_t)len);
    double *v = alloc(actx, sizeof *v * (size_t)n);
    if (fseek(f, 6, SEEK_SET) != 0 || fread(raw, 1, (size_t)len, f) != (size_t)len) {
        fclose(f);
        return "cannot read the file";
    }
    fclose(f);
    double maxv = width == 1 ? 255.0 : width == 2 ? 65535.0 : 4294967295.0;
    for (long i = 0; i < n; i++) {
        const unsigned char *b = raw + i * width;
        unsigned long u = 0;
        for (int k = 0; k < width; k++)
            u = (u << 8) | b[k];
        v[i] = (double)u / maxv;
    }
    out->nx = (int)nx;
    out->ny = (int)ny;
    out->nz = (int)nz;
    out->bytes = width;
    out->v = v;
    return NULL;
}

static double dn_at(const RtDensityFile *d, int x, int y, int z)
{
    return d->v[((long)z * d->ny + y) * d->nx + x];
}

/* Catmull-Rom segment between fb and fc (POV evaluates it in single precision) */
static float dn_cubic(float t, float fa, float fb, float fc, float fd)
{
    float b = (fc - fa) * 0.5f;
    float d = (fd - fb) * 0.5f;
    float e = 2.0f * (fb - fc) + b + d;
    float f = -3.0f * (fb - fc) - 2.0f * b - d;
    return ((e * t + f) * t + b) * t + fb;
}

/* neighbour index for the cubic: below 0 the last voxel, past the end wrapped */
static int dn_wrap(int i, int n) { return i < 0 ? n - 1 : i % n; }

double rt_density_value(const RtDensityFile *d, int interpolate, V3 p)
{
    if (!d || !d->v)
        return 0.0;
    if (!(p.x >= 0.0 && p.x < 1.0 && p.y >= 0.0 && p.y < 1.0 && p.z >= 0.0 && p.z < 1.0))
        return 0.0;
    int mode = interpolate % 10;
    double gx = p.x * d->nx, gy = p.y * d->ny, gz = p.z * d->nz;
    int x = (int)gx, y = (int)gy, z = (int)gz;
    if (mode == 0) {
        if (x < 0 || x >= d->nx || y < 0 || y >= d->ny || z < 0 || z >= d->nz)
            return 0.0;
        return dn_at(d, x, y, z);
    }
    double fx = gx - floor(gx), fy = gy - floor(gy), fz = gz - floor(gz);
    if (mode == 1) {            /* trilinear; the upper neighbour wraps to voxel 0 */
        int x2 = (x + 1) % d->nx, y2 = (y + 1) % d->ny, z2 = (z + 1) % d->nz;
        double ix = 1.0 - fx, iy = 1.0 - fy;
        double lo = (dn_at(d, x, y, z) * ix + dn_at(d, x2, y, z) * fx) * iy
                  + (dn_at(d, x, y2, z) * ix + dn_at(d, x2, y2, z) * fx) * fy;
        double hi = (dn_at(d, x, y, z2) * ix + dn_at(d, x2, y, z2) * fx) * iy
                  + (dn_at(d, x, y2, z2) * ix + dn_at(d, x2, y2, z2) * fx) * fy;
        return lo * (1.0 - fz) + hi * fz;
    }
    /* tricubic: along z first, then y, then x */
    int kz[4];
    for (int k = 0; k < 4; k++)
        kz[k] = dn_wrap(z - 1 + k, d->nz);
    float col[4];
    for (int i = 0; i < 4; i++) {
        int xi = dn_wrap(x - 1 + i, d->nx);
        float row[4];
        for (int j = 0; j < 4; j++) {
            int yj = dn_wrap(y - 1 + j, d->ny);
            row[j] = dn_cubic((float)fz, (float)dn_at(d, xi, yj, kz[0]), (float)dn_at(d, xi, yj, kz[1]),
                              (float)dn_at(d, xi, yj, kz[2]), (float)dn_at(d, xi, yj, kz[3]));
        }
        col[i] = dn_cubic((float)fy, row[0], row[1], row[2], row[3]);
    }
    double r = dn_cubic((float)fx, col[0], col[1], col[2], col[3]);
    return r < 0.0 ? 0.0 : r > 1.0 ? 1.0 : r;
}
