/* aa.c — anti-aliasing as POV-Ray 3.7 does it: method 1 (supersample pixels that differ from neighbours), method 2 (adaptive), deterministic jitter. */
#include <string.h>
#include "render/trace.h"
#include "render/focal_blur.h"

/* Sample coordinates are continuous image positions: pixel (i, j) covers [i, i+1) x [j, j+1)
 * and its centre is (i + 0.5, j + 0.5). */

/* POV-Ray keeps pixel and sample colours in single precision (its RGBTColour is float) and
 * averages them in float: doing the same keeps ties like 0.3 * 255 = 76.5 rounding its way. */
static float f32(double v)
{
    return (float)v;
}

static void sample(RtThread *t, double x, double y, RtSample *out)
{
    if (t->c->focal)    /* H43: camera aperture (render/focal_blur.c) */
        rt_focal_blur_sample(t, t->c->focal, x, y, out);
    else
        rt_trace_sample(t, x, y, out);
    out->c = rgb(f32(out->c.r), f32(out->c.g), f32(out->c.b));
    out->t = f32(out->t);
}

/* Deterministic jitter offsets in [-0.5, 0.5) from a hash of the sample position (POV-Ray uses
 * a fixed table indexed by position too; never rand()). */
static void jitter2d(double x, double y, double *rx, double *ry)
{
    int64_t ix = (int64_t)floor(x * 64.0), iy = (int64_t)floor(y * 64.0);
    uint64_t k = ((uint64_t)ix * 0x9E3779B97F4A7C15ULL) ^ ((uint64_t)iy * 0xC2B2AE3D27D4EB4FULL);
    *rx = rt_hash_unit(k) - 0.5;
    *ry = rt_hash_unit(k ^ 0xD6E8FEB86659FD93ULL) - 0.5;
}

/* POV's ColourDistanceRGBT on colours encoded by the anti-aliasing gamma. */
static double aa_enc(double v, double g)
{
    return v > 0.0 ? (g == 1.0 ? v : pow(v, g)) : 0.0;
}

static double aa_dist(const RtCtx *c, const RtSample *a, const RtSample *b)
{
    double g = c->aa_gamma;
    return fabs(aa_enc(a->c.r, g) - aa_enc(b->c.r, g)) + fabs(aa_enc(a->c.g, g) - aa_enc(b->c.g, g))
         + fabs(aa_enc(a->c.b, g) - aa_enc(b->c.b, g)) + fabs(a->t - b->t);
}

static void acc_add(RtSample *a, const RtSample *b)
{
    a->c = rgb(f32((float)a->c.r + (float)b->c.r), f32((float)a->c.g + (float)b->c.g),
               f32((float)a->c.b + (float)b->c.b));
    a->t = f32((float)a->t + (float)b->t);
}

/* a / k in single precision */
static void acc_div(RtSample *a, float k)
{
    a->c = rgb(f32((float)a->c.r / k), f32((float)a->c.g / k), f32((float)a->c.b / k));
    a->t = f32((float)a->t / k);
}

/* (a + b + c + d) / 4 in single precision, summed left to right */
static void avg4(RtSample *r, const RtSample *a, const RtSample *b, const RtSample *c, const RtSample *d)
{
    RtSample s = *a;
    acc_add(&s, b);
    acc_add(&s, c);
    acc_add(&s, d);
    acc_div(&s, 4.0f);
    *r = s;
}

/* ---- method 1 ---------------------------------------------------------------------------------- */

/* POV's SupersampleOnePixel: a depth x depth grid of (jittered) samples added to the one
 * already taken at the centre, averaged over depth^2 + 1. */
static void supersample(RtThread *t, int px, int py, RtSample *col)
{
    const RtOptions *o = t->c->opt;
    int depth = o->aa_depth < 1 ? 1 : o->aa_depth;
    double step = 1.0 / depth, range = 0.5 - step * 0.5;
    double js = (o->jitter && o->jitter_amount > 0.0) ? o->jitter_amount / depth : 0.0;
    double cx = px + 0.5, cy = py + 0.5;
    for (int j = 0; j < depth; j++) {
        double yy = -range + j * step;
        for (int i = 0; i < depth; i++) {
            double xx = -range + i * step;
            double sx = cx + xx, sy = cy + yy;
            if (js > 0.0) {
                double rx, ry;
                jitter2d(sx, sy, &rx, &ry);
                sx += rx * js;
                sy += ry * js;
            }
            RtSample s;
            sample(t, sx, sy, &s);
            t->aa_samples++;
            acc_add(col, &s);
        }
    }
    acc_div(col, (float)(depth * depth + 1));
}

static void tile_m1(RtThread *t, const RtTile *tl, double *out)
{
    const RtCtx *c = t->c;
    int w = tl->x1 - tl->x0, h = tl->y1 - tl->y0;
    int W = w + 1;                          /* index (x - x0 + 1, y - y0 + 1) */
    RtSample px[(RT_TILE + 1) * (RT_TILE + 1)];
    unsigned char done[(RT_TILE + 1) * (RT_TILE + 1)];
    double thr = c->opt->aa_threshold;
#define AT(x, y) (((y) - tl->y0 + 1) * W + ((x) - tl->x0 + 1))
    /* the row above the tile: compared with, never supersampled here */
    for (int x = tl->x0; x < tl->x1; x++) {
        sample(t, x + 0.5, tl->y0 - 1 + 0.5, &px[AT(x, tl->y0 - 1)]);
        done[AT(x, tl->y0 - 1)] = 1;
    }
    for (int y = tl->y0; y < tl->y1; y++) {
        sample(t, tl->x0 - 1 + 0.5, y + 0.5, &px[AT(tl->x0 - 1, y)]);
        done[AT(tl->x0 - 1, y)] = 1;
        for (int x = tl->x0; x < tl->x1; x++) {
            int ic = AT(x, y), il = AT(x - 1, y), it = AT(x, y - 1);
            sample(t, x + 0.5, y + 0.5, &px[ic]);
            done[ic] = 0;
            bool ldiff = aa_dist(c, &px[il], &px[ic]) >= thr;
            bool tdiff = aa_dist(c, &px[it], &px[ic]) >= thr;
            bool sl = !done[il] && ldiff, st = !done[it] && tdiff, sc = ldiff || tdiff;
            if (sl) {
                supersample(t, x - 1, y, &px[il]);
                done[il] = 1;
            }
            if (st) {
                supersample(t, x, y - 1, &px[it]);
                done[it] = 1;
            }
            if (sc) {
                supersample(t, x, y, &px[ic]);
                done[ic] = 1;
            }
        }
    }
    for (int y = tl->y0; y < tl->y1; y++)
        for (int x = tl->x0; x < tl->x1; x++) {
            const RtSample *s = &px[AT(x, y)];
            double *d = out + 4 * ((y - tl->y0) * w + (x - tl->x0));
            d[0] = s->c.r; d[1] = s->c.g; d[2] = s->c.b; d[3] = s->t;
        }
#undef AT
    (void)h;
}

/* ---- method 2 ---------------------------------------------------------------------------------- */

typedef struct Sub {
    RtThread *t;
    RtSample *buf;
    unsigned char *has;
    int size;               /* buffer is size x size */
    double js;              /* jitter scale */
} Sub;

static void sub_take(Sub *s, int bx, int by, double x, double y)
{
    int i = by * s->size + bx;
    if (s->has[i])
        return;
    if (s->js > 0.0) {
        double rx, ry;
        jitter2d(x, y, &rx, &ry);
        x += rx * s->js;
        y += ry * s->js;
    }
    sample(s->t, x, y, &s->buf[i]);
    s->has[i] = 1;
    s->t->aa_samples++;
}

/* POV's SubdivideOnePixel: (x, y) is the centre of the square of half-size d whose corners
 * are buffer entries (bx, by) .. (bx + bstep, by + bstep). */
static void subdivide(Sub *s, double x, double y, double d, int bx, int by, int bstep, RtSample *res, int level)
{
    const RtCtx *c = s->t->c;
    RtSample *c00 = &s->buf[by * s->size + bx], *c02 = &s->buf[(by + bstep) * s->size + bx];
    RtSample *c20 = &s->buf[by * s->size + bx + bstep], *c22 = &s->buf[(by + bstep) * s->size + bx + bstep];
    double thr = c->opt->aa_threshold;
    int half = bstep / 2;
    if (level > 0 && (aa_dist(c, c00, c02) >= thr || aa_dist(c, c00, c20) >= thr || aa_dist(c, c00, c22) >= thr
                      || aa_dist(c, c02, c20) >= thr || aa_dist(c, c02, c22) >= thr || aa_dist(c, c20, c22) >= thr)) {
        sub_take(s, bx, by + half, x - d, y);
        sub_take(s, bx + half, by, x, y - d);
        sub_take(s, bx + bstep, by + half, x + d, y);
        sub_take(s, bx + half, by + bstep, x, y + d);
        sub_take(s, bx + half, by + half, x, y);
        double d2 = d * 0.5;
        RtSample r00, r01, r10, r11;
        subdivide(s, x - d2, y - d2, d2, bx, by, half, &r00, level - 1);
        subdivide(s, x - d2, y + d2, d2, bx, by + half, half, &r01, level - 1);
        subdivide(s, x + d2, y - d2, d2, bx + half, by, half, &r10, level - 1);
        subdivide(s, x + d2, y + d2, d2, bx + half, by + half, half, &r11, level - 1);
        avg4(res, &r00, &r01, &r10, &r11);
    } else {
        avg4(res, c00, c02, c20, c22);
    }
}

static void tile_m2(RtThread *t, const RtTile *tl, double *out)
{
    const RtOptions *o = t->c->opt;
    int depth = o->aa_depth < 1 ? 1 : o->aa_depth;
    if (depth > 9)
        depth = 9;
    int subsize = 1 << depth;
    int w = tl->x1 - tl->x0, h = tl->y1 - tl->y0, W = w + 1;
    RtSample corners[(RT_TILE + 1) * (RT_TILE + 1)];
    for (int y = 0; y <= h; y++)
        for (int x = 0; x <= w; x++)
            sample(t, tl->x0 + x, tl->y0 + y, &corners[y * W + x]);
    Sub s = {t, t->aabuf, t->aaflag, subsize + 1,
             (o->jitter && o->jitter_amount > 0.0) ? o->jitter_amount / (subsize + 1) : 0.0};
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            memset(s.has, 0, (size_t)s.size * s.size);
            s.buf[0] = corners[y * W + x];
            s.buf[subsize * s.size] = corners[(y + 1) * W + x];
            s.buf[subsize] = corners[y * W + x + 1];
            s.buf[subsize * s.size + subsize] = corners[(y + 1) * W + x + 1];
            s.has[0] = s.has[subsize * s.size] = s.has[subsize] = s.has[subsize * s.size + subsize] = 1;
            RtSample r;
            subdivide(&s, tl->x0 + x + 0.5, tl->y0 + y + 0.5, 0.5, 0, 0, subsize, &r, depth - 1);
            double *d = out + 4 * (y * w + x);
            d[0] = r.c.r; d[1] = r.c.g; d[2] = r.c.b; d[3] = r.t;
        }
}

/* ---- entry ------------------------------------------------------------------------------------- */

int rt_aa_buffer_size(const RtOptions *o)
{
    if (!o->antialias || o->aa_method != 2)
        return 0;
    int depth = o->aa_depth < 1 ? 1 : (o->aa_depth > 9 ? 9 : o->aa_depth);
    return (1 << depth) + 1;
}

void rt_aa_tile(RtThread *t, const RtTile *tl, double *out)
{
    const RtOptions *o = t->c->opt;
    if (o->antialias && o->aa_method == 2 && t->aabuf) {
        tile_m2(t, tl, out);
        return;
    }
    if (o->antialias) {
        tile_m1(t, tl, out);
        return;
    }
    int w = tl->x1 - tl->x0;
    for (int y = tl->y0; y < tl->y1; y++)
        for (int x = tl->x0; x < tl->x1; x++) {
            RtSample s;
            sample(t, x + 0.5, y + 0.5, &s);
            double *d = out + 4 * ((y - tl->y0) * w + (x - tl->x0));
            d[0] = s.c.r; d[1] = s.c.g; d[2] = s.c.b; d[3] = s.t;
        }
}
