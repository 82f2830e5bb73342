/* pattern.c — POV-Ray 3.7 pattern functions, wave forms, warps and pattern pigments (rt_). */
#include "render/pattern.h"
#include "render/image_map.h"

#include <math.h>
#include <stdlib.h>
#include <threads.h>

#define PT_EPS RT_PAT_EPSILON
#define PT_TWO_PI 6.283185307179586476925286766559
#define PT_PI 3.1415926535897932384626
#define PT_PI_2 1.5707963267948966192313
#define PT_COORD_LIMIT 1.0e17
#define PT_MAX_WAVES 1024

/* ---- tables computed once, read-only afterwards ----------------------------------------- */

typedef struct PtTables {
    int crackle_cube[81][3];
    V3 wave_src[PT_MAX_WAVES];
    double wave_freq[PT_MAX_WAVES];
} PtTables;

static PtTables pt_tab;
static once_flag pt_once = ONCE_FLAG_INIT;

static void pt_build(void)
{
    int n = 0;
    for (int ax = -2; ax <= 2; ax++)
        for (int ay = -2; ay <= 2; ay++)
            for (int az = -2; az <= 2; az++)
                if ((abs(ax) == 2) + (abs(ay) == 2) + (abs(az) == 2) <= 1) {
                    pt_tab.crackle_cube[n][0] = ax;
                    pt_tab.crackle_cube[n][1] = ay;
                    pt_tab.crackle_cube[n][2] = az;
                    n++;
                }
    rt_wave_sources(PT_MAX_WAVES, pt_tab.wave_src, pt_tab.wave_freq);
}

static const PtTables *pt_tables(void)
{
    call_once(&pt_once, pt_build);
    return &pt_tab;
}

/* ---- set-up --------------------------------------------------------------------------- */

void rt_pattern_init(RtPattern *p, RtPatKind kind)
{
    RtPattern z = { 0 };
    *p = z;
    p->kind = kind;
    p->wave = (kind == RT_PAT_MARBLE || kind == RT_PAT_WOOD || kind == RT_PAT_SPIRAL1 || kind == RT_PAT_SPIRAL2)
              ? RT_WAVE_TRIANGLE : RT_WAVE_RAMP;
    p->frequency = 1.0;
    p->phase = 0.0;
    p->exponent = 1.0;
    p->noise_generator = RT_NOISE_RANGE_CORRECTED;
    p->gradient = v3(1, 0, 0);
    p->agate_turb = 1.0;
    p->brick_size = v3(8, 3, 4.5);
    p->mortar = 0.5;
    p->crackle_metric = 2.0;
    p->crackle_offset = 0.0;
    p->crackle_form = v3(-1, 1, 0);
    p->control0 = 1.0;
    p->control1 = 1.0;
    p->arms = 0;
    p->max_iter = 0;
    p->fractal_exponent = (kind == RT_PAT_MAGNET) ? 1 : 2;
    p->interior_type = 0;
    p->exterior_type = 1;
    p->interior_factor = 1.0;
    p->exterior_factor = 1.0;
    p->nwaves = 10;
}

int rt_pattern_slope_setup(RtPattern *p, V3 slope, double lo, double hi, V3 alt, double alo,
                           double ahi, int point_at)
{
    int ret = 0;
    p->slope_point_at = point_at;
    if (hi != 0.0 && hi == lo) {
        p->slope_lo = p->slope_width = 0.0;
        ret = 1;
    } else {
        p->slope_lo = lo;
        p->slope_width = hi - lo;
    }
    if (ahi != 0.0 && ahi == alo) {
        p->alt_lo = p->alt_width = 0.0;
        ret = 1;
    } else {
        p->alt_lo = alo;
        p->alt_width = ahi - alo;
    }
    if (point_at) {                     /* the vector is a point: kept as given */
        p->slope_dir = slope;
        p->slope_len = 1.0;
        p->alt_dir = v3(0, 0, 0);
        p->alt_len = 0.0;
        return ret;
    }
    p->slope_len = v3_len(slope);
    p->alt_len = v3_len(alt);
    p->slope_dir = p->slope_len != 0.0 ? v3_scale(slope, 1.0 / p->slope_len) : slope;
    p->alt_dir = p->alt_len != 0.0 ? v3_scale(alt, 1.0 / p->alt_len) : alt;
    float total = (float)(p->slope_len + p->alt_len);   /* POV keeps the sum in a float */
    if (total == 0.0f)
        return -1;
    p->slope_len /= total;
    p->alt_len = 1.0 - p->slope_len;
    return ret;
}

/* fold a slope/altitude value into [0,1) the way POV does (an exact 1 stays just below 1) */
static double pt_slope_wrap(double v, int exact_one_only)
{
    if (exact_one_only ? v == 1.0 : (v - 1.0 < PT_EPS && v >= 1.0))
        return v - PT_EPS;
    return v < 0.0 ? 1.0 + fmod(v, 1.0) : fmod(v, 1.0);
}

static double pt_slope(const RtPattern *p, V3 pt, const RtPatCtx *ctx)
{
    if (!ctx || !ctx->has_normal)
        return 0.0;
    double v1;
    if (p->slope_point_at)
        v1 = v3_dot(ctx->normal, v3_norm(v3_sub(p->slope_dir, ctx->ipoint)));
    else
        v1 = v3_dot(ctx->normal, p->slope_dir);
    v1 = d_min(d_max(v1, -1.0), 1.0);
    v1 = asin(v1) / PT_PI * 2;
    v1 = (v1 + 1.0) * 0.5;
    if (p->slope_width != 0.0)
        v1 = (v1 - p->slope_lo) / p->slope_width;
    if (p->alt_len == 0.0)
        return pt_slope_wrap(v1, 1);
    double v2 = v3_dot(pt, p->alt_dir);
    if (p->alt_width != 0.0)
        v2 = (v2 - p->alt_lo) / p->alt_width;
    return pt_slope_wrap(p->slope_len * v1 + p->alt_len * v2, 0);
}

static double pt_aoi(const RtPatCtx *ctx)
{
    if (!ctx || !ctx->has_normal || !ctx->has_ray)
        return 0.0;
    double c = v3_dot(v3_norm(ctx->normal), v3_norm(ctx->ray_dir));
    return acos(d_min(d_max(c, -1.0), 1.0)) / PT_PI;
}

int rt_pattern_discrete_count(RtPatKind kind)
{
    switch (kind) {
    case RT_PAT_CHECKER: case RT_PAT_BRICK: case RT_PAT_OBJECT: return 2;
    case RT_PAT_HEXAGON: return 3;
    case RT_PAT_SQUARE: return 4;
    case RT_PAT_CUBIC: case RT_PAT_TRIANGULAR: return 6;
    default: return 0;
    }
}

/* ---- warps ---------------------------------------------------------------------------- */

static V3 pt_vmul(V3 a, V3 b) { return v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static double pt_get(V3 a, int i) { return i == 0 ? a.x : i == 1 ? a.y : a.z; }
static void pt_set(V3 *a, int i, double v)
{
    if (i == 0) a->x = v; else if (i == 1) a->y = v; else a->z = v;
}

static V3 pt_repeat(const RtWarp *w, V3 p)
{
    int axis = w->repeat.axis;
    double width = w->repeat.width;
    float blk = (float)floor(pt_get(p, axis) / width);   /* POV keeps the block number in a float */
    V3 r = p;
    pt_set(&r, axis, pt_get(p, axis) - blk * width);
    if (((int)blk) & 1) {
        r = pt_vmul(r, w->repeat.flip);
        if (pt_get(w->repeat.flip, axis) < 0)
            pt_set(&r, axis, width + pt_get(r, axis));
    }
    return v3_add(r, v3_scale(w->repeat.offset, (double)blk));
}

static V3 pt_black_hole(const RtWarp *w, V3 p)
{
    V3 c = w->bh.center;
    if (w->bh.repeat) {
        int bx = 0, by = 0, bz = 0;
        if (w->bh.repeat_vec.x >= PT_EPS) bx = (int)floor(p.x / w->bh.repeat_vec.x);
        if (w->bh.repeat_vec.y >= PT_EPS) by = (int)floor(p.y / w->bh.repeat_vec.y);
        if (w->bh.repeat_vec.z >= PT_EPS) bz = (int)floor(p.z / w->bh.repeat_vec.z);
        if (w->bh.uncertain) {
            int seed = rt_hash3d(bx, by, bz);
            c.x += rt_pattern_rand((size_t)seed) * w->bh.uncertainty.x;
            c.y += rt_pattern_rand((size_t)seed + 1) * w->bh.uncertainty.y;
            c.z += rt_pattern_rand((size_t)seed + 2) * w->bh.uncertainty.z;
        }
        c.x += w->bh.repeat_vec.x * bx;
        c.y += w->bh.repeat_vec.y * by;
        c.z += w->bh.repeat_vec.z * bz;
    }
    V3 d = v3_sub(p, c);
    double len = v3_len(d);
    if (len >= w->bh.radius)
        return p;
    len = (w->bh.radius - len) / w->bh.radius;
    double strength = pow(len, w->bh.power) * w->bh.strength;
    if (strength > 1.0)
        strength = 1.0;
    d = v3_scale(d, w->bh.inverse ? -strength : strength);
    return v3_add(p, d);
}

void rt_warp_init(RtWarp *w, RtWarpKind kind)
{
    RtWarp z = { 0 };
    *w = z;
    w->kind = kind;
    xf_identity(&w->xf);
    rt_turb_default(&w->turb);
    w->repeat.axis = 0;
    w->repeat.flip = v3(1, 1, 1);
    w->bh.radius = 1.0;
    w->bh.strength = 1.0;
    w->bh.power = 2.0;
    w->map.orientation = v3(0, 0, 1);
    w->map.major_radius = 1.0;
}

/* The mapping warps' final step: (u, v, dist) placed along the orientation vector. */
static V3 pt_orient(V3 o, double x, double y, double z)
{
    o = v3_norm(o);                     /* POV normalises the orientation vector */
    if (o.x == 0.0 && o.y == 0.0 && o.z == 1.0)
        return v3(x, y, z);
    return v3(o.x * z + o.y * x + o.z * x,
              o.x * y + o.y * -z + o.z * y,
              o.x * -x + o.y * y + o.z * z);
}

/* angle of (x, z) from +x, 0..2pi, the way POV's image maps measure it */
static double pt_angle_xz(double x, double z, double len)
{
    if (z == 0.0)
        return x > 0 ? 0.0 : PT_PI;
    double th = acos(x / len);
    return z < 0.0 ? PT_TWO_PI - th : th;
}

static double pt_dist_scale(double dist_exp, double len)
{
    if (dist_exp == 1.0)
        return len;
    if (dist_exp != 0.0)
        return pow(len, dist_exp);
    return 1.0;
}

static V3 pt_warp_cylindrical(const RtWarp *w, V3 p)
{
    double len = sqrt(p.x * p.x + p.z * p.z);
    if (len == 0.0)
        return p;
    double th = pt_angle_xz(p.x, p.z, len) / PT_TWO_PI;
    th *= pt_dist_scale(w->map.dist_exp, len);
    return pt_orient(w->map.orientation, th, p.y, len);
}

static V3 pt_warp_spherical(const RtWarp *w, V3 p)
{
    double dist = v3_len(p);
    if (dist == 0.0)
        return p;
    double x = p.x / dist, y = p.y / dist, z = p.z / dist;
    double phi = 0.5 + asin(y) / PT_PI;
    double len = sqrt(x * x + z * z), th = 0.0;
    if (len != 0.0)
        th = pt_angle_xz(x, z, len) / PT_TWO_PI;
    double s = pt_dist_scale(w->map.dist_exp, dist);
    return pt_orient(w->map.orientation, th * s, phi * s, dist);
}

static V3 pt_warp_toroidal(const RtWarp *w, V3 p)
{
    double len = sqrt(p.x * p.x + p.z * p.z);
    if (len == 0.0)
        return p;
    double th = 0.0 - pt_angle_xz(p.x, p.z, len);
    double x = len - w->map.major_radius;
    len = sqrt(x * x + p.y * p.y);
    double phi = acos(-x / len);
    if (p.y > 0.0)
        phi = PT_TWO_PI - phi;
    th /= -PT_TWO_PI;
    phi /= PT_TWO_PI;
    double s = pt_dist_scale(w->map.dist_exp, len);
    return pt_orient(w->map.orientation, th * s, phi * s, len);
}

static V3 pt_warp_cubic(V3 p)
{
    double x = p.x, y = p.y, z = p.z, ax = fabs(x), ay = fabs(y), az = fabs(z);
    const double third = 1.0 / 3.0;
    if (x >= 0 && x >= ay && x >= az)
        return v3(0.75 - 0.25 * (z / x + 1.0) / 2.0, third + third * (y / x + 1.0) / 2.0, x);
    if (y >= 0 && y >= ax && y >= az)
        return v3(0.25 + 0.25 * (x / y + 1.0) / 2.0, 1.0 - third * (z / y + 1.0) / 2.0, y);
    if (z >= 0 && z >= ax && z >= ay)
        return v3(0.25 + 0.25 * (x / z + 1.0) / 2.0, third + third * (y / z + 1.0) / 2.0, z);
    if (x < 0 && x <= -ay && x <= -az) {
        x = -x;
        return v3(0.25 * (z / x + 1.0) / 2.0, third + third * (y / x + 1.0) / 2.0, x);
    }
    if (y < 0 && y <= -ax && y <= -az) {
        y = -y;
        return v3(0.25 + 0.25 * (x / y + 1.0) / 2.0, third * (z / y + 1.0) / 2.0, y);
    }
    z = -z;
    return v3(1.0 - 0.25 * (x / z + 1.0) / 2.0, third + third * (y / z + 1.0) / 2.0, z);
}

int rt_warp_black_hole_fixup(RtWarp *w)
{
    int grown = 0;
    if (w->kind != RT_WARP_BLACK_HOLE || !w->bh.repeat)
        return 0;
    for (int a = 0; a < 3; a++) {
        double rv = pt_get(w->bh.repeat_vec, a);
        if (rv <= 0.0)
            continue;
        if (pt_get(w->bh.center, a) < w->bh.radius)
            pt_set(&w->bh.center, a, w->bh.radius);
        double need = pt_get(w->bh.center, a) + w->bh.radius + pt_get(w->bh.uncertainty, a);
        if (rv < need) {
            pt_set(&w->bh.repeat_vec, a, need);
            grown |= 1 << a;
        }
    }
    return grown;
}

V3 rt_pattern_warp(const RtPattern *p, V3 pt)
{
    for (int i = 0; i < p->nwarps; i++) {
        const RtWarp *w = &p->warps[i];
        switch (w->kind) {
        case RT_WARP_TURB:
            if (p->kind == RT_PAT_MARBLE || p->kind == RT_PAT_WOOD)
                break;              /* these use their turbulence inside the pattern */
            /* fall through */
        case RT_WARP_EXTRA_TURB: {
            V3 t = rt_dturbulence(pt, &w->turb);
            pt = v3_add(pt, pt_vmul(t, w->turb.turbulence));
            break;
        }
        case RT_WARP_TRANSFORM:
            pt = xf_inv_point(&w->xf, pt);
            break;
        case RT_WARP_REPEAT:
            pt = pt_repeat(w, pt);
            break;
        case RT_WARP_BLACK_HOLE:
            pt = pt_black_hole(w, pt);
            break;
        case RT_WARP_PLANAR:
            pt = pt_orient(w->map.orientation, pt.x, pt.y, w->map.offset);
            break;
        case RT_WARP_CYLINDRICAL:
            pt = pt_warp_cylindrical(w, pt);
            break;
        case RT_WARP_SPHERICAL:
            pt = pt_warp_spherical(w, pt);
            break;
        case RT_WARP_TOROIDAL:
            pt = pt_warp_toroidal(w, pt);
            break;
        case RT_WARP_CUBIC:
            pt = pt_warp_cubic(pt);
            break;
        }
    }
    pt.x = d_min(d_max(pt.x, -PT_COORD_LIMIT), PT_COORD_LIMIT);
    pt.y = d_min(d_max(pt.y, -PT_COORD_LIMIT), PT_COORD_LIMIT);
    pt.z = d_min(d_max(pt.z, -PT_COORD_LIMIT), PT_COORD_LIMIT);
    return pt;
}

/* The pattern's own turbulence: the last warp when it is a classic one (POV's SearchForTurb). */
static const RtTurb *pt_own_turb(const RtPattern *p)
{
    if (p->nwarps > 0 && p->warps[p->nwarps - 1].kind == RT_WARP_TURB)
        return &p->warps[p->nwarps - 1].turb;
    return NULL;
}

/* ---- individual patterns -------------------------------------------------------------- */

/* density-style clip used by boxed, cylindrical, planar, spherical */
static double pt_clip_density(double r) { return r < 0.0 ? 1.0 : r > 1.0 ? 0.0 : 1.0 - r; }

static double pt_floor2(double x) { return x >= 0.0 ? floor(x) : (0.0 - floor(0.0 - x) - 1.0); }

static double pt_agate(const RtPattern *p, V3 pt)
{
    const RtTurb *t = pt_own_turb(p);
    RtTurb def;
    if (!t) {
        rt_turb_default(&def);
        t = &def;
    }
    double turb = p->agate_turb * rt_turbulence(pt, t, p->noise_generator);
    double n = 0.5 * (rt_cycloidal(1.3 * turb + 1.1 * pt.z) + 1.0);
    if (n < 0.0)
        return 0.0;
    return pow(d_min(1.0, n), 0.77);
}

/* fractional part the way POV's brick code takes it: truncate, then wrap negatives */
static double pt_brick_frac(double v)
{
    double f = v - (double)(int)v;
    return f < 0.0 ? f + 1.0 : f;
}

static double pt_brick(const RtPattern *p, V3 pt)
{
    double fudge = PT_EPS + p->mortar;
    double x = pt.x + fudge, y = pt.y + fudge, z = pt.z + fudge;
    V3 s = p->brick_size;
    double mw = p->mortar / s.x, mh = p->mortar / s.y, md = p->mortar / s.z;
    if (pt_brick_frac(y / s.y) <= mh)
        return 0.0;
    double by = pt_brick_frac((y / s.y) * 0.5);
    if (pt_brick_frac(x / s.x) <= mw && by <= 0.5)
        return 0.0;
    if (pt_brick_frac((x / s.x) + 0.5) <= mw && by > 0.5)
        return 0.0;
    if (pt_brick_frac(z / s.z) <= md && by > 0.5)
        return 0.0;
    if (pt_brick_frac((z / s.z) + 0.5) <= md && by <= 0.5)
        return 0.0;
    return 1.0;
}

static double pt_cells(V3 pt)
{
    int h = rt_hash3d((int)floor(pt.x + PT_EPS), (int)floor(pt.y + PT_EPS), (int)floor(pt.z + PT_EPS));
    return d_min(rt_pattern_rand((size_t)h), 1.0);
}

static double pt_checker(V3 pt)
{
    int v = (int)(floor(pt.x + PT_EPS) + floor(pt.y + PT_EPS) + floor(pt.z + PT_EPS));
    return (v & 1) ? 1.0 : 0.0;
}

static double pt_crackle_dist(const RtPattern *p, V3 d, int sq, int unity)
{
    if (sq)
        return v3_dot(d, d);
    if (unity)
        return fabs(d.x) + fabs(d.y) + fabs(d.z);
    double m = p->crackle_metric;
    return pow(fabs(d.x), m) + pow(fabs(d.y), m) + pow(fabs(d.z), m);
}

static double pt_crackle(const RtPattern *p, V3 pt)
{
    const PtTables *tb = pt_tables();
    int sq = p->crackle_metric == 2, unity = p->crackle_metric == 1;
    int fx = (int)floor(pt.x - PT_EPS), fy = (int)floor(pt.y - PT_EPS), fz = (int)floor(pt.z - PT_EPS);
    V3 nuc[81];
    for (int i = 0; i < 81; i++) {
        int cx = fx + tb->crackle_cube[i][0], cy = fy + tb->crackle_cube[i][1], cz = fz + tb->crackle_cube[i][2];
        size_t seed = (size_t)rt_hash3d(cx & 0xFFF, cy & 0xFFF, cz & 0xFFF);
        nuc[i] = v3(cx + rt_pattern_rand(seed), cy + rt_pattern_rand(seed + 1), cz + rt_pattern_rand(seed + 2));
    }
    double m1 = pt_crackle_dist(p, v3_sub(nuc[0], pt), sq, unity);
    double m2 = pt_crackle_dist(p, v3_sub(nuc[1], pt), sq, unity);
    double m3 = pt_crackle_dist(p, v3_sub(nuc[2], pt), sq, unity);
    int best = 0;
    double t;
    if (m2 < m1) { t = m1; m1 = m2; m2 = t; best = 1; }
    if (m3 < m1) { t = m1; m1 = m3; m3 = t; best = 2; }
    if (m3 < m2) { t = m2; m2 = m3; m3 = t; }
    for (int i = 3; i < 81; i++) {
        double s = pt_crackle_dist(p, v3_sub(nuc[i], pt), sq, unity);
        if (s < m1) { m3 = m2; m2 = m1; m1 = s; best = i; }
        else if (s < m2) { m3 = m2; m2 = s; }
        else if (s < m3) m3 = s;
    }
    double off = p->crackle_offset;
    if (off != 0.0) {
        double a = sq ? off * off : unity ? off : pow(off, p->crackle_metric);
        m1 += a; m2 += a; m3 += a;
    }
    V3 f = p->crackle_form;
    double v;
    if (p->crackle_solid)
        v = rt_noise(nuc[best], p->noise_generator);
    else if (sq)
        v = f.x * sqrt(m1) + f.y * sqrt(m2) + f.z * sqrt(m3);
    else if (unity)
        v = f.x * m1 + f.y * m2 + f.z * m3;
    else {
        double e = 1.0 / p->crackle_metric;
        v = f.x * pow(m1, e) + f.y * pow(m2, e) + f.z * pow(m3, e);
    }
    return d_max(d_min(v, 1.0), 0.0);
}

static double pt_cubic(V3 pt)
{
    double x = pt.x, y = pt.y, z = pt.z, ax = fabs(x), ay = fabs(y), az = fabs(z);
    if (x >= 0 && x >= ay && x >= az) return 0.0;
    if (y >= 0 && y >= ax && y >= az) return 1.0;
    if (z >= 0 && z >= ax && z >= ay) return 2.0;
    if (x < 0 && x <= -ay && x <= -az) return 3.0;
    if (y < 0 && y <= -ax && y <= -az) return 4.0;
    return 5.0;
}

static double pt_granite(const RtPattern *p, V3 pt)
{
    int gen = p->noise_generator;
    V3 base = v3_scale(pt, 4.0);
    double sum = 0.0, freq = 1.0;
    for (int i = 0; i < 6; freq *= 2.0, i++) {
        V3 q = v3_scale(base, freq);
        double t;
        if (gen == RT_NOISE_DEFAULT || gen == RT_NOISE_ORIGINAL)
            t = fabs(0.5 - rt_noise(q, gen));
        else {
            t = fabs(1.0 - 2.0 * rt_noise(q, gen));
            if (t > 0.5)
                t = 0.5;
        }
        sum += t / freq;
    }
    return sum;
}

/* POV's hexagon: a 6x6 grid of half-triangle blocks over the xz plane. */
static double pt_hexagon(V3 pt)
{
    const double xf = 0.5, zf = 0.866025404;
    double x = fabs(pt.x);
    double z = pt.z < 0.0 ? 5.196152424 - fabs(pt.z) : pt.z;
    double xs = x / xf, zs = z / zf;
    xs -= floor(xs / 6.0) * 6.0;
    zs -= floor(zs / 6.0) * 6.0;
    int xm = (int)pt_floor2(xs) % 6, zm = (int)pt_floor2(zs) % 6;
    static const signed char easy05[6] = { 0, 1, 1, 2, 2, 0 };
    static const signed char easy23[6] = { 2, 2, 0, 0, 1, 1 };
    static const signed char below[6] = { 0, 2, 1, 0, 2, 1 };
    static const signed char above[6] = { 2, 1, 0, 2, 1, 0 };
    double v = 0.0;
    switch (xm) {
    case 0: case 5: v = easy05[zm]; break;
    case 2: case 3: v = easy23[zm]; break;
    case 1: case 4: {
        double xl = xs - xm, zl = zs - zm;
        if (((xm + zm) % 2) == 1)
            xl = 1.0 - xl;
        if (xl == 0.0)
            xl = 0.0001;
        v = (zl / xl) < 1.0 ? below[zm] : above[zm];
        break;
    }
    default: break;
    }
    return fmod(v, 3.0);
}

static double pt_leopard(V3 pt)
{
    double s = (sin(pt.x) + sin(pt.y) + sin(pt.z)) / 3.0;
    return s * s;
}

static double pt_fractal_exterior(const RtPattern *p, int iters, double a, double b)
{
    double f = p->exterior_factor;
    switch (p->exterior_type) {
    case 0: return f;
    case 1: return (double)iters / (double)p->max_iter;
    case 2: return a * f;
    case 3: return b * f;
    case 4: return a * a * f;
    case 5: return b * b * f;
    case 6: return sqrt(a * a + b * b) * f;
    case 7: return (double)(iters % (unsigned)f) / f;
    case 8: return (double)(iters % (unsigned)(1 + f)) / f;
    default: return 0;
    }
}

static double pt_fractal_interior(const RtPattern *p, double a, double b, double mind2)
{
    double f = p->interior_factor;
    switch (p->interior_type) {
    case 0: return f;
    case 1: return sqrt(mind2) * f;
    case 2: return a * f;
    case 3: return b * f;
    case 4: return a * a * f;
    case 5: return b * b * f;
    case 6: return a * a + b * b * f;     /* sic: POV's precedence */
    default: return 0;
    }
}

static double pt_binom_signed(int n, int k)
{
    double c = 1.0;
    for (int i = 1; i <= k; i++)
        c = c * (n - k + i) / i;
    return (k & 2) ? -c : c;
}

/* z -> z^n + c for mandel (c = the point) and julia (c = the julia constant). */
static double pt_mandel_julia(const RtPattern *p, V3 pt, int julia)
{
    double a = pt.x, b = pt.y, a2 = a * a, b2 = b * b;
    double cr = julia ? p->julia_u : pt.x, ci = julia ? p->julia_v : pt.y;
    double mind2 = a2 + b2;
    int n = p->fractal_exponent, col;
    for (col = 0; col < p->max_iter; col++) {
        if (n <= 2) {
            b = 2.0 * a * b + ci;
            a = a2 - b2 + cr;
        } else if (n == 3) {
            b = 3.0 * a2 * b - b2 * b + ci;
            a = a2 * a - 3.0 * a * b2 + cr;
        } else if (n == 4) {
            b = 4.0 * (a2 * a * b - a * b2 * b) + ci;
            a = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + cr;
        } else {
            double na = pow(a, n), nb = 0.0;
            for (int k = 2; k <= n; k += 2)
                na += pt_binom_signed(n, k) * pow(a, n - k) * pow(b, k);
            for (int l = 1; l <= n; l += 2)
                nb += pt_binom_signed(n, l) * pow(a, n - l) * pow(b, l);
            a = na + cr;
            b = nb + ci;
        }
        a2 = a * a;
        b2 = b * b;
        double d2 = a2 + b2;
        if (d2 < mind2)
            mind2 = d2;
        if (d2 > 4.0)
            return pt_fractal_exterior(p, col, a, b);
    }
    return pt_fractal_interior(p, a, b, mind2);
}

static double pt_magnet(const RtPattern *p, V3 pt)
{
    int julia = p->magnet_julia, type2 = p->fractal_exponent == 2;
    double a, b, a2, b2, mind2, cr, ci;
    if (julia) {
        a = pt.x; b = pt.y; a2 = a * a; b2 = b * b; mind2 = a2 + b2;
        cr = p->julia_u; ci = p->julia_v;
    } else {
        a = a2 = b = b2 = 0.0; mind2 = 10000.0;
        cr = pt.x; ci = pt.y;
    }
    double c1r = cr - 1, c2r = cr - 2, c1c2r = c1r * c2r - ci * ci, c1c2i = (c1r + c2r) * ci;
    int col;
    for (col = 0; col < p->max_iter; col++) {
        double t1r, t1i, t2r, t2i;
        if (!type2) {
            t1r = a2 - b2 + cr - 1;
            t1i = 2 * a * b + ci;
            t2r = 2 * a + cr - 2;
            t2i = 2 * b + ci;
        } else {
            t1r = a2 * a - 3 * a * b2 + 3 * (a * c1r - b * ci) + c1c2r;
            t1i = 3 * a2 * b - b2 * b + 3 * (a * ci + b * c1r) + c1c2i;
            t2r = 3 * (a2 - b2) + 3 * (a * c2r - b * ci) + c1c2r + 1;
            t2i = 6 * a * b + 3 * (a * ci + b * c2r) + c1c2i;
        }
        double t = t2r * t2r + t2i * t2i;
        a = (t1r * t2r + t1i * t2i) / t;
        b = (t1i * t2r - t1r * t2i) / t;
        b2 = b * b;
        b = 2 * a * b;
        a = a * a - b2;
        a2 = a * a;
        b2 = b * b;
        double d2 = a2 + b2;
        if (d2 < mind2)
            mind2 = d2;
        double am1 = a - 1;
        if (d2 > 10000.0 || am1 * am1 + b2 < 1 / 10000.0)
            return pt_fractal_exterior(p, col, a, b);
    }
    return pt_fractal_interior(p, a, b, mind2);
}

static double pt_marble(const RtPattern *p, V3 pt)
{
    const RtTurb *t = pt_own_turb(p);
    double turb = t ? t->turbulence.x * rt_turbulence(pt, t, p->noise_generator) : 0.0;
    return pt.x + turb;
}

static double pt_quilt_cubic(double t, double p1, double p2)
{
    double it = 1 - t, it2 = it * it, t2 = t * t, t3 = t * t2;
    return (t3 + 3.0 * t * it2 * p1 + 3.0 * t2 * it * p2) * 1.154700538;
}

static double pt_quilted(const RtPattern *p, V3 pt)
{
    V3 v = v3(pt.x - pt_floor2(pt.x) - 0.5, pt.y - pt_floor2(pt.y) - 0.5, pt.z - pt_floor2(pt.z) - 0.5);
    double t = pt_quilt_cubic(v3_len(v), p->control0, p->control1);
    v = v3_scale(v, t);
    return (fabs(v.x) + fabs(v.y) + fabs(v.z)) / 3.0;
}

static double pt_radial(V3 pt)
{
    if (fabs(pt.x) < 0.001 && fabs(pt.z) < 0.001)
        return 0.25;
    return 0.25 + (atan2(pt.x, pt.z) + PT_PI) / PT_TWO_PI;
}

static double pt_ripples(const RtPattern *p, V3 pt)
{
    const PtTables *tb = pt_tables();
    int n = p->nwaves < PT_MAX_WAVES ? p->nwaves : PT_MAX_WAVES;
    if (n <= 0)
        return 0.5;
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        double len = v3_len(v3_sub(pt, tb->wave_src[i]));
        if (len == 0.0)
            len = 1.0;
        sum += rt_cycloidal(len * p->frequency + p->phase);
    }
    return 0.5 * (1.0 + sum / (double)n);
}

static double pt_waves(const RtPattern *p, V3 pt)
{
    const PtTables *tb = pt_tables();
    int n = p->nwaves < PT_MAX_WAVES ? p->nwaves : PT_MAX_WAVES;
    if (n <= 0)
        return 0.5;
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        double len = v3_len(v3_sub(pt, tb->wave_src[i]));
        if (len == 0.0)
            len = 1.0;
        double idx = len * p->frequency * tb->wave_freq[i] + p->phase;
        sum += rt_cycloidal(idx) / tb->wave_freq[i];
    }
    return 0.2 * (2.5 + sum / (double)n);
}

static double pt_spiral_core(const RtPattern *p, V3 pt, double *rad_out)
{
    const RtTurb *t = pt_own_turb(p);
    double turb = t ? t->turbulence.x * rt_turbulence(pt, t, p->noise_generator) : 0.0;
    double rad = sqrt(pt.x * pt.x + pt.y * pt.y), phi;
    if (rad == 0.0)
        phi = 0.0;
    else if (pt.x < 0.0)
        phi = 3.0 * PT_PI_2 - asin(pt.y / rad);
    else
        phi = PT_PI_2 + asin(pt.y / rad);
    *rad_out = rad;
    return pt.z + rad + (double)p->arms * phi / PT_TWO_PI + turb;
}

static double pt_square(V3 pt)
{
    int vx = (int)floor(pt.x), vz = (int)floor(pt.z);
    if (vx & 1)
        return (vz & 1) ? 2.0 : 3.0;
    return (vz & 1) ? 1.0 : 0.0;
}

static double pt_triangular(V3 pt)
{
    const double sqrt3 = 1.7320508075688772935274463415059, sqrt3_2 = 0.86602540378443864676372317075294;
    double xs = pt.x - 3.0 * floor(pt.x / 3.0);
    double zs = pt.z - sqrt3 * floor(pt.z / sqrt3);
    int a = (int)floor(xs);
    xs -= a;
    int b = zs < sqrt3_2 ? 0 : 1;
    if (b)
        zs = sqrt3 - zs;
    double k = 1.0 - xs, ans = 1.0;
    if (xs != 0.0 && k != 0.0) {
        double s1 = zs / xs, s2 = zs / k;
        switch ((s1 < sqrt3 ? 1 : 0) + (s2 < sqrt3 ? 2 : 0)) {
        case 3: ans = 0.0; break;
        case 2: ans = 1.0; break;
        case 1: ans = 3.0; break;
        default: break;
        }
    }
    int mask = (int)ans;
    ans = (mask & 1) ? fmod(ans + 2.0 * a, 6.0) : fmod(6.0 + ans - 2.0 * a, 6.0);
    return b ? 5.0 - ans : ans;
}

static double pt_wood(const RtPattern *p, V3 pt)
{
    const RtTurb *t = pt_own_turb(p);
    double px = 0.0, py = 0.0;
    if (t) {
        V3 wt = rt_dturbulence(pt, t);
        px = rt_cycloidal((pt.x + wt.x) * t->turbulence.x);
        py = rt_cycloidal((pt.y + wt.y) * t->turbulence.y);
    }
    px += pt.x;
    py += pt.y;
    return sqrt(px * px + py * py);
}

static double pt_wrinkles(const RtPattern *p, V3 pt)
{
    int gen = p->noise_generator;
    int classic = gen == RT_NOISE_DEFAULT || gen == RT_NOISE_ORIGINAL;
    double lambda = 2.0, omega = 0.5;
    double v = classic ? rt_noise(pt, gen) : d_min(d_max(rt_noise(pt, gen) * 2.0 - 0.5, 0.0), 1.0);
    for (int i = 1; i < 10; i++) {
        V3 q = v3_scale(pt, lambda);
        if (classic)
            v += omega * rt_noise(q, gen);
        else
            v += omega * d_min(d_max(rt_noise(q, gen) * 2.0 - 0.5, 0.0), 1.0);
        lambda *= 2.0;
        omega *= 0.5;
    }
    return v / 2.0;
}

static double pt_raw(const RtPattern *p, V3 pt, const RtPatCtx *ctx)
{
    double v, rad;
    switch (p->kind) {
    case RT_PAT_AGATE: return pt_agate(p, pt);
    case RT_PAT_BOXED: return pt_clip_density(d_max(fabs(pt.x), d_max(fabs(pt.y), fabs(pt.z))));
    case RT_PAT_BOZO: case RT_PAT_BUMPS: case RT_PAT_SPOTTED: case RT_PAT_NOISE:
        return rt_noise(pt, p->noise_generator);
    case RT_PAT_BRICK: return pt_brick(p, pt);
    case RT_PAT_CELLS: return pt_cells(pt);
    case RT_PAT_CHECKER: return pt_checker(pt);
    case RT_PAT_CRACKLE: return pt_crackle(p, pt);
    case RT_PAT_CUBIC: return pt_cubic(pt);
    case RT_PAT_CYLINDRICAL: return pt_clip_density(sqrt(pt.x * pt.x + pt.z * pt.z));
    case RT_PAT_DENTS: v = rt_noise(pt, p->noise_generator); return v * v * v;
    case RT_PAT_GRADIENT:
        v = v3_dot(pt, v3_norm(p->gradient));       /* POV normalises the axis */
        return v > 1.0 ? fmod(v, 1.0) : v;
    case RT_PAT_GRANITE: return pt_granite(p, pt);
    case RT_PAT_HEXAGON: return pt_hexagon(pt);
    case RT_PAT_LEOPARD: return pt_leopard(pt);
    case RT_PAT_MANDEL: return pt_mandel_julia(p, pt, 0);
    case RT_PAT_JULIA: return pt_mandel_julia(p, pt, 1);
    case RT_PAT_MAGNET: return pt_magnet(p, pt);
    case RT_PAT_MARBLE: return pt_marble(p, pt);
    case RT_PAT_ONION: return fmod(v3_len(pt), 1.0);
    case RT_PAT_PLANAR: return pt_clip_density(fabs(pt.y));
    case RT_PAT_QUILTED: return pt_quilted(p, pt);
    case RT_PAT_RADIAL: return pt_radial(pt);
    case RT_PAT_RIPPLES: return pt_ripples(p, pt);
    case RT_PAT_SPHERICAL: return pt_clip_density(v3_len(pt));
    case RT_PAT_SPIRAL1: return pt_spiral_core(p, pt, &rad);
    case RT_PAT_SPIRAL2:
        v = rt_triangle_wave(pt_spiral_core(p, pt, &rad));
        return rt_triangle_wave(rad) + v;
    case RT_PAT_SQUARE: return pt_square(pt);
    case RT_PAT_TRIANGULAR: return pt_triangular(pt);
    case RT_PAT_WAVES: return pt_waves(p, pt);
    case RT_PAT_WOOD: return pt_wood(p, pt);
    case RT_PAT_WRINKLES: return pt_wrinkles(p, pt);
    case RT_PAT_CALLBACK:
        if (!p->cb)
            return 0.0;
        v = p->cb(p->cb_ctx, pt);
        if (p->cb_raw)
            return v;
        return v > 1.0 ? fmod(v, 1.0) : v;     /* as POV's function pattern */
    case RT_PAT_OBJECT: return (p->cb && p->cb(p->cb_ctx, pt) != 0.0) ? 1.0 : 0.0;
    case RT_PAT_SLOPE: return pt_slope(p, pt, ctx);
    case RT_PAT_AOI: return pt_aoi(ctx);
    case RT_PAT_IMAGE: return p->image ? rt_image_map_value(p->image, pt, ctx) : 0.0;
    case RT_PAT_TILING: return rt_tiling_value(p->tiling_type, pt);
    case RT_PAT_DENSITY: return rt_density_value((const RtDensityFile *)p->extra, p->interpolate, pt);
    case RT_PAT_PLAIN:
    case RT_PAT_AVERAGE:
    case RT_PAT_FACETS:
    case RT_PAT__COUNT:
        break;
    }
    return 0.0;
}

double rt_pattern_raw(const RtPattern *p, V3 pt) { return pt_raw(p, pt, NULL); }

double rt_pattern_wave(const RtPattern *p, double v)
{
    if (p->frequency != 0.0)
        v = fmod(v * p->frequency + p->phase, 1.00001);
    if (v < 0.0)
        v -= floor(v);
    switch (p->wave) {
    case RT_WAVE_RAMP: break;
    case RT_WAVE_SINE: v = (1.0 + rt_cycloidal(v)) * 0.5; break;
    case RT_WAVE_TRIANGLE: v = rt_triangle_wave(v); break;
    case RT_WAVE_SCALLOP: v = fabs(rt_cycloidal(v * 0.5)); break;
    case RT_WAVE_CUBIC: v = v * v * ((-2.0 * v) + 3.0); break;
    case RT_WAVE_POLY: v = pow(v, p->exponent); break;
    }
    return v;
}

double rt_pattern_eval(const RtPattern *p, V3 point) { return rt_pattern_eval_ctx(p, point, NULL); }

/* uv_mapping: the pattern point is <u, v, 0> of the hit (POV's UV_MAP_PATTERN; objects
 * without uv coordinates give <0, 0, 0>); without a hit (shadow rays, sky) the 3-D point. */
static V3 pt_uv_point(const RtPattern *p, V3 point, const RtPatCtx *ctx)
{
    if (!p->uv_mapping || !ctx || !ctx->hit)
        return point;
    double u = 0.0, v = 0.0;
    if (!rt_hit_uv(ctx->hit, &u, &v))
        u = v = 0.0;
    return v3(u, v, 0.0);
}

double rt_pattern_eval_ctx(const RtPattern *p, V3 point, const RtPatCtx *ctx)
{
    V3 q = rt_pattern_warp(p, pt_uv_point(p, point, ctx));
    double v = pt_raw(p, q, ctx);
    if (rt_pattern_discrete_count(p->kind) > 0 || p->kind == RT_PAT_PLAIN || p->kind == RT_PAT_AVERAGE)
        return v;
    return rt_pattern_wave(p, v);
}

/* ---- pattern pigments ----------------------------------------------------------------- */

static RgColor pt_mix(RgColor a, double wa, RgColor b, double wb)
{
    RgColor c = { wa * a.r + wb * b.r, wa * a.g + wb * b.g, wa * a.b + wb * b.b,
                  wa * a.f + wb * b.f, wa * a.t + wb * b.t };
    return c;
}

static RgColor pt_pattern_color(const RgPigment *pig, V3 world_point, const RtPatCtx *ctx);

RgColor rt_pigment_color_ctx(const RgPigment *pig, V3 world_point, const RtPatCtx *ctx)
{
    if (!pig) {
        RgColor black = { 0, 0, 0, 0, 0 };
        return black;
    }
    if (pig->kind == RG_PIG_PATTERN)
        return pt_pattern_color(pig, world_point, ctx);
    if (pig->kind == RG_PIG_IMAGE && pig->pattern) {
        V3 q = pig->xf ? xf_inv_point(pig->xf, world_point) : world_point;
        if (!ctx)
            return rt_image_map_color((const RtImageMap *)pig->pattern, q, NULL);
        RtPatCtx ic = *ctx;
        ic.pat_xf = pig->xf;        /* the image's axes, for filtered lookups */
        return rt_image_map_color((const RtImageMap *)pig->pattern, q, &ic);
    }
    return pig->color;
}

RgColor rt_pigment_color(const RgPigment *pig, V3 world_point)
{
    return rt_pigment_color_ctx(pig, world_point, NULL);
}

RgColor rt_pigment_pattern_color(const RgPigment *pig, V3 world_point)
{
    return pt_pattern_color(pig, world_point, NULL);
}

static RgColor pt_pattern_color(const RgPigment *pig, V3 world_point, const RtPatCtx *ctx)
{
    const RtPigmentPattern *pp = (const RtPigmentPattern *)pig->pattern;
    RgColor black = { 0, 0, 0, 0, 0 };
    if (!pp)
        return pig->color;
    /* uv_mapping wrapper (one sub-pigment, evaluated at <u, v, 0>) */
    world_point = pt_uv_point(&pp->pat, world_point, ctx);
    RtPatCtx uvc;
    if (pp->pat.uv_mapping && ctx && ctx->hit) {
        uvc = *ctx;
        uvc.uv_mapped = 1;
        ctx = &uvc;
    }
    if (pp->pat.kind == RT_PAT_AVERAGE) {
        RgColor sum = black;
        double wsum = 0.0;
        if (pp->pat.nwarps > 0) {
            /* POV evaluates the averaged pigments at the average's warped point (Warp_EPoint);
             * they already carry the average's transforms, so go back to world space */
            V3 q = pig->xf ? xf_inv_point(pig->xf, world_point) : world_point;
            q = rt_pattern_warp(&pp->pat, q);
            world_point = pig->xf ? xf_point(pig->xf, q) : q;
        }
        for (int i = 0; i < pp->nsub; i++) {
            RgColor c = rt_pigment_color_ctx(pp->sub[i], world_point, ctx);
            sum = pt_mix(sum, 1.0, c, pp->sub_value[i]);
            wsum += pp->sub_value[i];
        }
        return wsum != 0.0 ? pt_mix(sum, 1.0 / wsum, black, 0.0) : black;
    }
    V3 p = pig->xf ? xf_inv_point(pig->xf, world_point) : world_point;
    double v = rt_pattern_eval_ctx(&pp->pat, p, ctx);
    int ndisc = rt_pattern_discrete_count(pp->pat.kind);

    if (pp->nsub > 0) {
        int ip, in;
        double wp, wn;
        if (ndisc > 0) {
            int i = (int)v;
            if (i >= pp->nsub) i = pp->nsub - 1;
            if (i < 0) i = 0;
            return rt_pigment_color_ctx(pp->sub[i], world_point, ctx);
        }
        rt_blend_search(pp->sub_value, pp->nsub, sizeof(double), v, &ip, &in, &wp, &wn);
        if (ip == in)
            return rt_pigment_color_ctx(pp->sub[in], world_point, ctx);
        return pt_mix(rt_pigment_color_ctx(pp->sub[ip], world_point, ctx), wp,
                      rt_pigment_color_ctx(pp->sub[in], world_point, ctx), wn);
    }
    const RtBlendMap *m = pp->cmap.n > 0 ? &pp->cmap : rt_colormap_default(pp->pat.kind);
    if (pp->pat.kind == RT_PAT_MANDEL && pp->cmap.n == 0 && pp->pat.fractal_exponent != 2)
        m = rt_colormap_default(RT_PAT_PLAIN);
    if (m->n <= 0)
        return black;
    if (ndisc > 0) {
        int i = (int)v;
        if (i >= m->n) i = m->n - 1;
        if (i < 0) i = 0;
        return m->e[i].color;
    }
    return rt_colormap_eval(m, v);
}

/* ---- pattern normals (POV's Perturb_Normal) -------------------------------------------- */

void rt_normal_pattern_init(RtNormalPattern *np, RtPatKind kind)
{
    RtNormalPattern z = { 0 };
    *np = z;
    rt_pattern_init(&np->pat, kind);
    np->delta = 0.02;
    np->facets_size = 0.1;
    np->facets_metric = 2.0;
}

/* POV keeps bump amounts, accuracy and average weights in floats */
static double pt_sngl(double v) { return (double)(float)v; }

/* M^T n: a world normal into the space before the transform (POV's MInvTransNormal) */
static V3 pt_xf_tmul(const Xform *t, V3 n)
{
    return v3(t->m[0][0] * n.x + t->m[1][0] * n.y + t->m[2][0] * n.z,
              t->m[0][1] * n.x + t->m[1][1] * n.y + t->m[2][1] * n.z,
              t->m[0][2] * n.x + t->m[1][2] * n.y + t->m[2][2] * n.z);
}

V3 rt_normal_to_pattern(const RgNormal *nrm, const RtNormalPattern *np, V3 n)
{
    if (!np->dont_scale_bumps)
        n = v3_norm(n);
    if (nrm->xf)
        n = pt_xf_tmul(nrm->xf, n);
    for (int i = 0; i < np->pat.nwarps; i++)
        if (np->pat.warps[i].kind == RT_WARP_TRANSFORM)
            n = pt_xf_tmul(&np->pat.warps[i].xf, n);
    if (!np->dont_scale_bumps)
        n = v3_norm(n);
    return n;
}

V3 rt_normal_from_pattern(const RgNormal *nrm, const RtNormalPattern *np, V3 n)
{
    if (!np->dont_scale_bumps)
        n = v3_norm(n);
    for (int i = np->pat.nwarps - 1; i >= 0; i--)
        if (np->pat.warps[i].kind == RT_WARP_TRANSFORM)
            n = xf_normal(&np->pat.warps[i].xf, n);
    if (nrm->xf)
        n = xf_normal(nrm->xf, n);
    if (!np->dont_scale_bumps)
        n = v3_norm(n);
    return n;
}

static V3 pt_normal_point(const RgNormal *nrm, const RtNormalPattern *np, V3 p)
{
    if (nrm->xf)
        p = xf_inv_point(nrm->xf, p);
    return rt_pattern_warp(&np->pat, p);
}

static double pt_hermite(double t, const RtSlopeEntry *a, const RtSlopeEntry *b)
{
    double tt = t * t, ttt = tt * t;
    double r = ttt * (a->slope + b->slope + 2.0 * (a->height - b->height));
    r += -tt * (2.0 * a->slope + b->slope + 3.0 * (a->height - b->height));
    r += t * a->slope + a->height;
    return r;
}

static double pt_slope_map(const RtNormalPattern *np, double v)
{
    if (np->nslope <= 0 || !np->slope_map)
        return v;
    int ip, in;
    double wp, wn;
    rt_blend_search(&np->slope_map[0].value, np->nslope, sizeof(RtSlopeEntry), v, &ip, &in, &wp, &wn);
    if (ip == in)
        return np->slope_map[in].height;
    const RtSlopeEntry *a = &np->slope_map[ip], *b = &np->slope_map[in];
    return pt_hermite((v - a->value) / (b->value - a->value), a, b);
}

static V3 pt_facets(const RtNormalPattern *np, V3 tp, V3 n)
{
    const PtTables *tb = pt_tables();
    double metric = np->facets_metric;
    int sq = metric == 2, unity = metric == 1;
    n = v3_norm(n);
    V3 tv = np->facets_coords != 0.0 ? tp : n;
    tv = v3_scale(tv, np->facets_size < 1e-6 ? 1e6 : 1.0 / np->facets_size);
    double best = 0.0;
    V3 nearest = v3(0, 0, 0);
    for (int i = 0; i < 81; i++) {
        V3 sv = v3_add(tv, v3(tb->crackle_cube[i][0], tb->crackle_cube[i][1], tb->crackle_cube[i][2]));
        V3 fl = v3(floor(sv.x - PT_EPS), floor(sv.y - PT_EPS), floor(sv.z - PT_EPS));
        size_t seed = (size_t)rt_hash3d((int)fl.x, (int)fl.y, (int)fl.z);
        V3 c = v3(fl.x + rt_pattern_rand(seed), fl.y + rt_pattern_rand(seed + 1), fl.z + rt_pattern_rand(seed + 2));
        V3 d = v3_sub(c, tv);
        double s;
        if (sq)
            s = v3_dot(d, d);
        else if (unity)
            s = d.x + d.y + d.z;            /* sic: POV sums without fabs here */
        else
            s = pow(fabs(d.x), metric) + pow(fabs(d.y), metric) + pow(fabs(d.z), metric);
        if (i == 0 || s < best) {
            best = s;
            nearest = c;
        }
    }
    if (np->facets_coords != 0.0) {
        V3 pert = rt_dnoise(nearest);
        double s = v3_dot(pert, n);
        pert = v3_sub(pert, v3_scale(n, s));
        return v3_madd(n, pert, np->facets_coords);
    }
    return nearest;
}

static V3 pt_perturb(const RgNormal *nrm, V3 ep, V3 n, const RtPatCtx *ctx, int depth);

static V3 pt_special_normal(const RgNormal *nrm, const RtNormalPattern *np, V3 tp, V3 n,
                            const RtPatCtx *ctx, int depth)
{
    const RtPattern *p = &np->pat;
    double amount = pt_sngl(nrm->amount);
    const PtTables *tb;
    int nw;
    switch (p->kind) {
    case RT_PAT_BUMPS:
        return v3_madd(n, rt_dnoise(tp), amount);
    case RT_PAT_DENTS: {
        double v = rt_noise(tp, p->noise_generator);
        return v3_madd(n, rt_dnoise(tp), v * v * v * amount);
    }
    case RT_PAT_RIPPLES: case RT_PAT_WAVES:
        tb = pt_tables();
        nw = p->nwaves < PT_MAX_WAVES ? p->nwaves : PT_MAX_WAVES;
        for (int i = 0; i < nw; i++) {
            V3 d = v3_sub(tp, tb->wave_src[i]);
            double len = v3_len(d);
            if (len == 0.0)
                len = 1.0;
            double s;
            if (p->kind == RT_PAT_RIPPLES)
                s = rt_cycloidal(len * p->frequency + p->phase) * amount;
            else
                s = rt_cycloidal(len * p->frequency * tb->wave_freq[i] + p->phase) * amount / tb->wave_freq[i];
            n = v3_madd(n, d, s / (len * (double)nw));
        }
        return n;
    case RT_PAT_WRINKLES: {
        V3 r = v3(0, 0, 0);
        double scale = 1.0;
        for (int i = 0; i < 10; scale *= 2.0, i++) {
            V3 d = rt_dnoise(v3_scale(tp, scale));
            r.x += fabs(d.x / scale);
            r.y += fabs(d.y / scale);
            r.z += fabs(d.z / scale);
        }
        return v3_madd(n, r, amount);
    }
    case RT_PAT_QUILTED: {
        V3 v = v3(tp.x - pt_floor2(tp.x) - 0.5, tp.y - pt_floor2(tp.y) - 0.5, tp.z - pt_floor2(tp.z) - 0.5);
        double t = pt_quilt_cubic(v3_len(v), p->control0, p->control1);
        return v3_madd(n, v3_scale(v, t), amount);
    }
    case RT_PAT_AVERAGE: {
        V3 acc = v3(0, 0, 0);
        float total = 0.0f;
        for (int i = 0; i < np->nsub; i++) {
            float w = (float)np->sub_value[i];
            acc = v3_madd(acc, pt_perturb(np->sub[i], tp, n, ctx, depth + 1), (double)w);
            total += w;
        }
        return total != 0.0f ? v3_scale(acc, 1.0 / (double)total) : n;
    }
    default:        /* facets */
        return pt_facets(np, tp, n);
    }
}

static int pt_normal_is_special(RtPatKind k)
{
    return k == RT_PAT_BUMPS || k == RT_PAT_DENTS || k == RT_PAT_RIPPLES || k == RT_PAT_WAVES ||
           k == RT_PAT_WRINKLES || k == RT_PAT_QUILTED || k == RT_PAT_FACETS || k == RT_PAT_AVERAGE;
}

static V3 pt_perturb(const RgNormal *nrm, V3 ep, V3 n, const RtPatCtx *ctx, int depth)
{
    static const V3 pyramid[4] = {
        { 0.942809041, -0.333333333, 0.0 }, { -0.471404521, -0.333333333, 0.816496581 },
        { -0.471404521, -0.333333333, -0.816496581 }, { 0.0, 1.0, 0.0 }
    };
    if (!nrm || !nrm->pattern || depth > 64)
        return n;
    const RtNormalPattern *np = (const RtNormalPattern *)nrm->pattern;
    const RtPattern *p = &np->pat;

    if (p->uv_mapping && np->nsub > 0) {        /* uv_mapping: the entry at <u, v, 0> */
        V3 uv = pt_uv_point(p, ep, ctx);
        RtPatCtx uvc;
        if (ctx && ctx->hit) {
            uvc = *ctx;
            uvc.uv_mapped = 1;
            ctx = &uvc;
        }
        if (!np->uv_texture)
            return v3_norm(pt_perturb(np->sub[0], uv, n, ctx, depth + 1));
        n = rt_normal_to_pattern(nrm, np, n);
        n = pt_perturb(np->sub[0], uv, n, ctx, depth + 1);
        return v3_norm(rt_normal_from_pattern(nrm, np, n));
    }
    if (p->kind == RT_PAT_IMAGE && np->bump_map)  /* bump_map (render/image_map.c) */
        return rt_bump_map_perturb(nrm, ep, n, ctx);
    if (np->nsub > 0 && p->kind != RT_PAT_AVERAGE) {        /* normal_map */
        V3 tp = pt_normal_point(nrm, np, ep);
        double v = rt_pattern_eval_ctx(p, tp, ctx);
        int ip, in;
        double wp, wn;
        rt_blend_search(np->sub_value, np->nsub, sizeof(double), v, &ip, &in, &wp, &wn);
        n = rt_normal_to_pattern(nrm, np, n);
        V3 p1 = n;
        n = pt_perturb(np->sub[in], tp, n, ctx, depth + 1);
        if (ip != in) {
            p1 = pt_perturb(np->sub[ip], tp, p1, ctx, depth + 1);
            double w2 = (v - np->sub_value[ip]) / (np->sub_value[in] - np->sub_value[ip]);
            n = v3_add(v3_scale(p1, 1.0 - w2), v3_scale(n, w2));
        }
        return v3_norm(rt_normal_from_pattern(nrm, np, n));
    }
    n = rt_normal_to_pattern(nrm, np, n);
    V3 tp = pt_normal_point(nrm, np, ep);
    if (pt_normal_is_special(p->kind)) {
        n = pt_special_normal(nrm, np, tp, n, ctx, depth);
    } else {
        double delta = pt_sngl(np->delta);
        double amount = pt_sngl(nrm->amount) * -5.0;
        amount *= 0.02 / delta;
        int disc = rt_pattern_discrete_count(p->kind) > 0;
        for (int i = 0; i < 4; i++) {
            V3 q = v3_madd(tp, pyramid[i], delta);
            double v = pt_raw(p, q, ctx);
            if (!disc)
                v = rt_pattern_wave(p, v);
            n = v3_madd(n, pyramid[i], pt_slope_map(np, v) * amount);
        }
    }
    return rt_normal_from_pattern(nrm, np, n);
}

V3 rt_normal_perturb(const RgNormal *nrm, V3 world_point, V3 n, const RtPatCtx *ctx)
{
    if (!nrm || !nrm->pattern)
        return n;
    return v3_norm(pt_perturb(nrm, world_point, n, ctx, 0));
}
