/* image_map.c — POV-Ray 3.7 image mapping: map types, once, interpolation, palette/alpha colours for image_map, image_pattern, bump_map and material_map (rt_). */
#include "render/image_map.h"
#include "render/img.h"
#include "render/texfilter.h"

#include <math.h>
#include <stdatomic.h>

/* POV-Ray's EPSILON (frame.h), added to the image coordinates by map_pos. */
#define IMG_EPS 1.0e-10

/* POV's wrap(): val modulo lim in [0, lim). */
static double wrap(double val, double lim)
{
    double t = fmod(val, lim);
    if (t < 0.0) {
        t += lim;
        if (t >= lim)
            t = nextafter(lim, 0.0);
    }
    return t;
}

double rt_xz_angle(double x, double z, double len)
{
    if (z == 0.0)
        return x > 0 ? 0.0 : M_PI;
    double th = acos(x / len);
    if (z < 0.0)
        th = 2.0 * M_PI - th;
    return th;
}

/* The map types' image coordinates before offsets and wrapping (POV's *_image_map). */
static bool planar_map(const RtImageMap *m, V3 p, double *u, double *v)
{
    const double c[3] = {p.x, p.y, p.z}, g[3] = {m->gradient.x, m->gradient.y, m->gradient.z};
    for (int i = 0; i < 3; i++) {
        if (g[i] == 0.0)
            continue;
        if (m->once && (c[i] < 0.0 || c[i] > 1.0))
            return false;
        if (g[i] > 0)
            *u = fmod(c[i] * m->width, m->width);
        else
            *v = fmod(c[i] * m->height, m->height);
    }
    return true;
}

static bool spherical_map(const RtImageMap *m, V3 p, double *u, double *v)
{
    double len = sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (len == 0.0)
        return false;
    double x = p.x / len, y = p.y / len, z = p.z / len;
    double phi = 0.5 + asin(y) / M_PI;
    double lxz = sqrt(x * x + z * z);
    double th = lxz == 0.0 ? 0.0 : rt_xz_angle(x, z, lxz) / (2.0 * M_PI);
    *u = th * m->width;
    *v = phi * m->height;
    return true;
}

static bool cylindrical_map(const RtImageMap *m, V3 p, double *u, double *v)
{
    if (m->once && (p.y < 0.0 || p.y > 1.0))
        return false;
    *v = fmod(p.y * m->height, m->height);
    double len = sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (len == 0.0)
        return false;
    double x = p.x / len, z = p.z / len;
    double lxz = sqrt(x * x + z * z);
    if (lxz == 0.0)
        return false;
    *u = rt_xz_angle(x, z, lxz) / (2.0 * M_PI) * m->width;
    return true;
}

static bool torus_map(const RtImageMap *m, V3 p, double *u, double *v)
{
    double len = sqrt(p.x * p.x + p.z * p.z);
    if (len == 0.0)
        return false;
    double th = rt_xz_angle(p.x, p.z, len);
    double x = len - m->torus_r0;
    double l2 = sqrt(x * x + p.y * p.y);
    if (l2 == 0.0)
        return false;               /* on the core circle: no direction */
    double phi = acos(-x / l2);
    if (p.y > 0.0)
        phi = 2.0 * M_PI - phi;
    *u = th / (2.0 * M_PI) * m->width;
    *v = phi / (2.0 * M_PI) * m->height;
    return true;
}

static bool map_uv(const RtImageMap *m, V3 p, double *u, double *v)
{
    *u = *v = 0.0;
    switch (m->map_type) {
    case RT_IMG_SPHERICAL: return spherical_map(m, p, u, v);
    case RT_IMG_CYLINDRICAL: return cylindrical_map(m, p, u, v);
    case RT_IMG_TORUS: return torus_map(m, p, u, v);
    default: return planar_map(m, p, u, v);
    }
}

bool rt_image_map_pos(const RtImageMap *m, V3 p, double *x, double *y)
{
    double u, v;
    if (!map_uv(m, p, &u, &v) || !isfinite(u) || !isfinite(v))
        return false;               /* NaN/inf points (singular transforms) never index pixels */
    u += m->off_u + IMG_EPS;
    v += m->off_v + IMG_EPS;
    if (m->once && (u >= m->w || v >= m->h || u < 0.0 || v < 0.0))
        return false;
    *x = wrap(u, (double)m->w);
    *y = wrap(-v, (double)m->h);     /* images are stored top row first */
    return true;
}

/* ---- texels -------------------------------------------------------------------------- */

/* One pixel (POV's no_interpolation): coordinates clamp for `once`, wrap otherwise. */
static RgColor pixel(const RtImageMap *m, double x, double y, int *index)
{
    int ix, iy;
    if (m->once) {
        ix = x < 0.0 ? 0 : x >= m->w ? m->w - 1 : (int)x;
        iy = y < 0.0 ? 0 : y >= m->h ? m->h - 1 : (int)y;
    } else {
        ix = (int)wrap(x, (double)m->w);
        iy = (int)wrap(y, (double)m->h);
        if (ix >= m->w) ix = m->w - 1;
        if (iy >= m->h) iy = m->h - 1;
    }
    size_t k = (size_t)iy * (size_t)m->w + (size_t)ix;
    RgColor c;
    if (m->index) {
        int i = m->index[k];
        *index = i;
        if (i < m->npal)
            return m->pal[i];
        c.r = c.g = c.b = c.f = c.t = 0.0;
        return c;
    }
    *index = -1;
    const float *px = m->pix + k * 4;
    c.r = px[0];
    c.g = px[1];
    c.b = px[2];
    c.f = 0.0;
    c.t = m->has_alpha ? 1.0 - px[3] : 0.0;
    c.t += m->all_transmit;      /* transmit all supplements the alpha channel */
    c.f += m->all_filter;
    return c;
}

static void add_scaled(RgColor *acc, RgColor c, double w)
{
    acc->r += c.r * w;
    acc->g += c.g * w;
    acc->b += c.b * w;
    acc->f += c.f * w;
    acc->t += c.t * w;
}

RgColor rt_image_map_texel(const RtImageMap *m, double x, double y, int *index)
{
    RgColor acc = {0, 0, 0, 0, 0};
    if (m->interp == RT_IMG_INTERP_NONE || m->w <= 0 || m->h <= 0) {
        if (m->w <= 0 || m->h <= 0) {
            *index = -1;
            return acc;
        }
        return pixel(m, x, y, index);
    }
    x += 0.5;
    y += 0.5;
    int ix = (int)x, iy = (int)y;
    double tidx = 0.0;
    if (m->interp == RT_IMG_BICUBIC) {
        double fx[4], fy[4];
        double px = x - ix, qx = 1 - px, py = y - iy, qy = 1 - py;
        fx[0] = -0.5 * px * qx * qx;
        fx[1] = 0.5 * qx * (qx * (3 * px + 1) + 1);
        fx[2] = 0.5 * px * (px * (3 * qx + 1) + 1);
        fx[3] = -0.5 * qx * px * px;
        fy[0] = -0.5 * py * qy * qy;
        fy[1] = 0.5 * qy * (qy * (3 * py + 1) + 1);
        fy[2] = 0.5 * py * (py * (3 * qy + 1) + 1);
        fy[3] = -0.5 * qy * py * py;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                int ci;
                RgColor c = pixel(m, (double)ix + i - 2, (double)iy + j - 2, &ci);
                double f = fx[i] * fy[j];
                add_scaled(&acc, c, f);
                tidx += ci * f;
            }
        *index = (int)tidx;
        return acc;
    }
    double p = x - ix, q = y - iy, fac[4];
    if (m->interp == RT_IMG_NORM_DIST) {
        double w[4];
        if (p == 0.0 && q == 0.0) {
            w[0] = w[1] = w[2] = 0.0;
            w[3] = 1.0;
        } else {
            w[0] = 1.0 / ((1 - p) * (1 - p) + (1 - q) * (1 - q));
            w[1] = 1.0 / (p * p + (1 - q) * (1 - q));
            w[2] = 1.0 / ((1 - p) * (1 - p) + q * q);
            w[3] = 1.0 / (p * p + q * q);
            if (isinf(w[3])) { w[0] = w[1] = w[2] = 0.0; w[3] = 1.0; }
        }
        double sum = w[0] + w[1] + w[2] + w[3];
        for (int i = 0; i < 4; i++)
            fac[i] = w[i] / sum;
    } else {
        fac[0] = p * q;
        fac[1] = (1 - p) * q;
        fac[2] = p * (1 - q);
        fac[3] = (1 - p) * (1 - q);
    }
    const int dx[4] = {0, -1, 0, -1}, dy[4] = {0, 0, -1, -1};
    for (int i = 0; i < 4; i++) {
        int ci;
        RgColor c = pixel(m, (double)(ix + dx[i]), (double)(iy + dy[i]), &ci);
        add_scaled(&acc, c, fac[i]);
        tidx += ci * fac[i];
    }
    *index = (int)tidx;
    return acc;
}

/* The texel as POV's image_colour_at with non-premultiplied output. */
static RgColor colour_at(const RtImageMap *m, double x, double y, int *index)
{
    RgColor c = rt_image_map_texel(m, x, y, index);
    if (m->premul && !m->index) {
        double a = 1.0 - c.f - c.t;
        if (a > 0.0) {
            c.r /= a;
            c.g /= a;
            c.b /= a;
        }
    }
    return c;
}

/* ---- filtered lookups (--texture-filter=mipmap, H19's TextureSystem) -------------------- */

static bool uv_of(const void *self, V3 p, double *u, double *v)
{
    const RtImageMap *m = self;
    if (!map_uv(m, p, u, v))
        return false;
    *u = (*u + m->off_u) / m->w;    /* image units: one image per unit, v up */
    *v = (*v + m->off_v) / m->h;
    return true;
}

/* Stored in `tex` when the filtered copy cannot be made, so that no later lookup retries (and
 * takes the module's lock) again: the exact path is used instead. */
static char tex_failed_mark;
#define TEX_FAILED ((ImgTexture *)(void *)&tex_failed_mark)

static const ImgTexture *filtered_tex(const RtImageMap *m)
{
    RtImageMap *mm = (RtImageMap *)m;      /* only the lazily made `tex` changes */
    ImgTexture *t = atomic_load_explicit(&mm->tex, memory_order_acquire);
    if (t == TEX_FAILED)
        return NULL;
    if (t || m->index || m->w <= 0 || m->h <= 0)
        return t;
    ImgBuf lin = {m->w, m->h, 4, (float *)m->pix};
    char err[256];
    ImgTexture *n = img_texture_new(&lin, err, sizeof err);
    if (!n) {
        ImgTexture *none = NULL;
        atomic_compare_exchange_strong(&mm->tex, &none, TEX_FAILED);
        return NULL;
    }
    ImgTexture *expect = NULL;
    if (atomic_compare_exchange_strong(&mm->tex, &expect, n))
        return n;
    img_texture_free(n);
    return expect == TEX_FAILED ? NULL : expect;
}

/* FILTERED LOOKUP CALL SITE (H19): used only when ctx->footprint > 0. Palette images are not
 * filtered (their colours come from indices). Returns false to fall back to the exact path. */
static bool filtered_colour(const RtImageMap *m, V3 p, const RtPatCtx *ctx, RgColor *out)
{
    const ImgTexture *t = filtered_tex(m);
    if (!t)
        return false;
    V3 a, b;
    /* The footprint must be measured in pattern space, through the pigment's transform, which
     * RtPatCtx carries once pattern.h defines RT_PATCTX_PAT_XF (asked of H20). Without it there
     * is no filtering (a world-space footprint would blur transformed maps wrongly). */
#if defined RT_PATCTX_PAT_XF && defined RT_PATCTX_UV_MAPPED
    /* under uv_mapping the point is <u, v, 0>: the footprint as uv steps (H19) */
    if (ctx->uv_mapped ? !rt_footprint_axes_uv(ctx, ctx->pat_xf, &a, &b)
                       : !rt_footprint_axes(ctx, ctx->pat_xf, &a, &b))
        return false;
#elif defined RT_PATCTX_PAT_XF
    if (!rt_footprint_axes(ctx, ctx->pat_xf, &a, &b))
        return false;
#else
    (void)a;
    (void)b;
    return false;
#endif
    double u, v, d[4];
    if (!uv_of(m, p, &u, &v))
        return false;
    if (m->once && (u < 0.0 || u > 1.0 || v < 0.0 || v > 1.0))
        return false;
    if (m->map_type == RT_IMG_PLANAR) {
        double sx = m->width / m->w, sy = m->height / m->h;
        d[0] = a.x * sx; d[1] = a.y * sy; d[2] = b.x * sx; d[3] = b.y * sy;
    } else {
        rt_uv_derivs(uv_of, m, p, a, b, true, d);
    }
    float c[4];
    if (rt_texfilter_lookup(t, m->once ? IMG_WRAP_CLAMP : IMG_WRAP_PERIODIC, u, v, d, 4, c) != 0)
        return false;
    out->r = c[0];
    out->g = c[1];
    out->b = c[2];
    out->f = m->all_filter;
    out->t = (m->has_alpha ? 1.0 - c[3] : 0.0) + m->all_transmit;
    if (m->premul && c[3] > 0.0f) {
        out->r /= c[3];
        out->g /= c[3];
        out->b /= c[3];
    }
    return true;
}

/* ---- the entry points ------------------------------------------------------------------- */

RgColor rt_image_map_color(const RtImageMap *m, V3 p, const RtPatCtx *ctx)
{
    RgColor clear = {1.0, 1.0, 1.0, 0.0, 1.0};
    if (!m)
        return clear;
    if (m->warp && m->warp->nwarps > 0)
        p = rt_pattern_warp(m->warp, p);
    double x, y;
    if (!rt_image_map_pos(m, p, &x, &y))
        return clear;       /* POV: off the map (once) -> clear; the pigment then has no colour */
    RgColor c;
    if (ctx && ctx->footprint > 0.0 && filtered_colour(m, p, ctx, &c))
        return c;
    int idx;
    return colour_at(m, x, y, &idx);
}

double rt_image_map_value(const RtImageMap *m, V3 p, const RtPatCtx *ctx)
{
    (void)ctx;
    if (!m)
        return 0.0;
    double x, y;
    int idx = -1;
    if (m->material_n > 0) {        /* material_map: the texture number */
        int k = 0;
        if (rt_image_map_pos(m, p, &x, &y)) {
            RgColor c = colour_at(m, x, y, &idx);
            k = idx == -1 ? (int)(c.r * 255.0) : idx;
        }
        if (k < 0)
            k = 0;
        if (k > m->material_n)      /* POV-Ray 3.7: modulo only past the count; equal to */
            k %= m->material_n;     /* the count picks the last texture (measured) */
        if (k >= m->material_n)
            k = m->material_n - 1;
        return (double)k;
    }
    if (!rt_image_map_pos(m, p, &x, &y))
        return 0.0;
    RgColor c = colour_at(m, x, y, &idx);
    double v;
    if (idx == -1 || m->use != RT_IMG_USE_INDEX) {
        if (m->use == RT_IMG_USE_ALPHA)
            v = m->has_alpha ? c.t : c.r;
        else
            v = 0.297 * c.r + 0.589 * c.g + 0.114 * c.b;
    } else {
        v = idx / 255.0;
    }
    return v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v;
}

/* POV-Ray's bump_map(): the heights at the pixel and at (-1, +1) and (+1, +1) pixels from it
 * make a triangle whose normal tilts the surface normal in the frame built from it. */
static V3 bump(const RtImageMap *m, double amount, V3 p, V3 n)
{
    double x, y;
    if (!rt_image_map_pos(m, p, &x, &y))
        return n;
    int i1, i2, i3;
    RgColor c1 = colour_at(m, x, y, &i1);
    x -= 1.0;
    y += 1.0;
    if (x < 0.0) x += m->w; else if (x >= m->w) x -= m->w;
    if (y < 0.0) y += m->h; else if (y >= m->h) y -= m->h;
    RgColor c2 = colour_at(m, x, y, &i2);
    x += 2.0;
    if (x < 0.0) x += m->w; else if (x >= m->w) x -= m->w;
    RgColor c3 = colour_at(m, x, y, &i3);
    double h1, h2, h3;
    if (m->use != RT_IMG_USE_INDEX || i1 == -1 || i2 == -1 || i3 == -1) {
        h1 = 0.297 * c1.r + 0.589 * c1.g + 0.114 * c1.b;
        h2 = 0.297 * c2.r + 0.589 * c2.g + 0.114 * c2.b;
        h3 = 0.297 * c3.r + 0.589 * c3.g + 0.114 * c3.b;
    } else {
        h1 = i1;
        h2 = i2;
        h3 = i3;
    }
    V3 p1 = v3(0, amount * h1, 0), p2 = v3(-1, amount * h2, 1), p3 = v3(1, amount * h3, 1);
    V3 bn = v3_norm(v3_cross(v3_sub(p3, p2), v3_sub(p1, p2)));
    V3 yp = n, xp = v3_cross(yp, v3(0, 1, 0));
    double len = v3_len(xp);
    if (len < IMG_EPS) {
        yp = fabs(n.y - 1.0) < IMG_EPS ? v3(0, 1, 0) : v3(0, -1, 0);
        xp = v3(1, 0, 0);
        len = 1.0;
    }
    xp = v3_scale(xp, 1.0 / len);
    V3 zp = v3_norm(v3_cross(xp, yp));
    return v3_sub(v3_add(v3_scale(xp, bn.x), v3_scale(yp, bn.y)), v3_scale(zp, bn.z));
}

V3 rt_bump_map_perturb(const RgNormal *nrm, V3 world_point, V3 n, const RtPatCtx *ctx)
{
    (void)ctx;
    if (!nrm || !nrm->pattern)
        return n;
    const RtNormalPattern *np = nrm->pattern;
    const RtImageMap *m = np->pat.image;
    if (!m || m->w <= 0 || m->h <= 0)
        return n;
    V3 p = nrm->xf ? xf_inv_point(nrm->xf, world_point) : world_point;
    p = rt_pattern_warp(&np->pat, p);
    double amount = (float)nrm->amount;     /* POV keeps the amount in single precision */
    V3 r = rt_normal_from_pattern(nrm, np, bump(m, amount, p, rt_normal_to_pattern(nrm, np, n)));
    return v3_norm(r);
}
