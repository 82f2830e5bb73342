/* shape_lathe.c — the lathe: a 2-D spline (radius, y) turned about the y axis; per segment the
 * ray's equation in the spline parameter (degree 2, 4 or 6) solved by Sturm sequences. */
#include "render/shape.h"
#include "render/roots.h"
#include "render/sweep.h"

#define LA_DEPTH_TOL 1.0e-4    /* POV-Ray 3.7 lathe.cpp: minimal depth of a hit */
#define LA_EPSILON 1.0e-10     /* POV-Ray's EPSILON: horizontal rays, the axis, inside slabs */
#define LA_SMALL 1.0e-10       /* leading coefficients below this drop the degree (POV-Ray) */
#define LA_WPAD 1.0e-7         /* the parameter range searched beyond [0, 1] (then clamped) */

/* c[0] t^3 + c[1] t^2 + c[2] t + c[3] */
static double cub(const double *c, double t)
{
    return ((c[0] * t + c[1]) * t + c[2]) * t + c[3];
}

static double cub_d(const double *c, double t)
{
    return (3.0 * c[0] * t + 2.0 * c[1]) * t + c[2];
}

/* Roots in (lo, hi) of c[0] t^n + ... + c[n], ascending, after dropping small leading terms. */
static int solve_in(const double *c, int n, double lo, double hi, double *out)
{
    int i = 0;
    while (i < n && fabs(c[i]) < LA_SMALL)
        i++;
    if (n - i < 1)
        return 0;
    return rt_solve_poly_sturm(c + i, n - i, lo, hi, out);
}

/* The roots of p(t) = v with 0 <= t <= 1 for the cubic p. */
static int cub_roots01(const double *p, double v, double *out)
{
    double c[4] = {p[0], p[1], p[2], p[3] - v};
    double r[3];
    int n = solve_in(c, 3, -LA_WPAD, 1.0 + LA_WPAD, r), m = 0;
    for (int i = 0; i < n; i++)
        if (r[i] >= 0.0 && r[i] <= 1.0)
            out[m++] = r[i];
    return m;
}

/* Whether the unit ray P + k D can meet the segment's ring box: its slab in y and, there, its
 * radius (a conservative cull; POV-Ray's bounding cylinders do the same job). */
static bool seg_possible(const RgSweepSeg *g, V3 P, V3 D, double r, double m, double pp)
{
    double pad = 1e-7 * (1.0 + fabs(g->lo[1]) + fabs(g->hi[1]));
    double ka = -HUGE_VAL, kb = HUGE_VAL;
    if (D.y != 0.0) {
        double k1 = (g->lo[1] - pad - P.y) / D.y, k2 = (g->hi[1] + pad - P.y) / D.y;
        ka = d_min(k1, k2);
        kb = d_max(k1, k2);
    } else if (P.y < g->lo[1] - pad || P.y > g->hi[1] + pad) {
        return false;
    }
    double q = pp;
    if (r > 0.0) {
        double k = -m / r;
        k = k < ka ? ka : k > kb ? kb : k;
        q = (r * k + 2.0 * m) * k + pp;
    }
    double rm = d_max(fabs(g->lo[0]), fabs(g->hi[0]));
    rm = rm * (1.0 + 1e-7) + 1e-9;
    return q <= rm * rm;
}

/* The nearest RT_SH_MAX_ROOTS hits, sorted; with any set, stops at the first one found. */
static int lathe_hits(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out,
                   bool any)
{
    const RgSweep *s = o->u.sweep.s;
    V3 D, P = ro;
    double len, r;
    if (!rt_revolution_reaches(s, ro, rd, &D, &len, &r))
        return 0;
    double m = D.x * P.x + D.z * P.z, pp = P.x * P.x + P.z * P.z, Dy2 = D.y * D.y;
    bool flat = fabs(D.y) <= LA_EPSILON;
    int n = 0;
    for (int j = 0; j < s->nseg; j++) {
        const RgSweepSeg *g = &s->seg[j];
        if (!seg_possible(g, P, D, r, m, pp))
            continue;
        double F[4] = {g->b[0], g->b[1], g->b[2], g->b[3] - P.y};   /* y(t) - P.y */
        const double *G = g->a;                                     /* radius(t) */
        double w[6];
        int nw;
        if (flat) {
            /* the ray stays at height P.y: the segment's parameters at that height */
            nw = cub_roots01(g->b, P.y, w);
        } else {
            /* r F^2 + 2 Dy m F + Dy^2 (pp - G^2) = 0, a polynomial of degree 6 in t */
            double c[7] = {0};
            for (int a = 0; a < 4; a++)
                for (int b = 0; b < 4; b++)
                    c[a + b] += r * F[a] * F[b] - Dy2 * G[a] * G[b];
            for (int a = 0; a < 4; a++)
                c[a + 3] += 2.0 * D.y * m * F[a];
            c[6] += Dy2 * pp;
            double rr[6];
            int k = solve_in(c, 6, -LA_WPAD, 1.0 + LA_WPAD, rr);
            nw = 0;
            for (int i = 0; i < k; i++)
                if (rr[i] >= 0.0 && rr[i] <= 1.0)
                    w[nw++] = rr[i];
        }
        for (int i = 0; i < nw; i++) {
            if (!flat) {
                double t = cub(F, w[i]) / D.y / len;
                if (t > tmin && t > LA_DEPTH_TOL && t < tmax && t < TOL_MAX_DIST) {
                    rt_root_keep(out, &n, t, j);
                    if (any)
                        return n;
                }
                continue;
            }
            double rad = cub(G, w[i]), kk[2];
            int nk = rt_solve_quadratic(r, 2.0 * m, pp - rad * rad, kk);
            for (int q = 0; q < nk; q++) {
                double t = kk[q] / len;
                if (t > tmin && t > LA_DEPTH_TOL && t < tmax && t < TOL_MAX_DIST) {
                    rt_root_keep(out, &n, t, j);
                    if (any)
                        return n;
                }
            }
        }
    }
    return n;
}

/* The spline parameter of the point p of segment g: the candidates where the height or the
 * radius matches, the nearest in the (radius, y) plane. */
static double seg_param(const RgSweepSeg *g, double rad, double y)
{
    double c[8];
    int n = cub_roots01(g->b, y, c);
    n += cub_roots01(g->a, rad, c + n);
    c[n++] = 0.0;
    c[n++] = 1.0;
    double best = 0.0, bd = HUGE_VAL;
    for (int i = 0; i < n; i++) {
        double du = fabs(cub(g->a, c[i])) - rad, dv = cub(g->b, c[i]) - y;
        double d = du * du + dv * dv;
        if (d < bd) {
            bd = d;
            best = c[i];
        }
    }
    return best;
}

static V3 lathe_normal(const RgObject *o, V3 p, int sub)
{
    const RgSweep *s = o->u.sweep.s;
    double r2 = p.x * p.x + p.z * p.z;
    if (sub < 0 || sub >= s->nseg || r2 <= LA_EPSILON)
        return v3(0, 1, 0);
    const RgSweepSeg *g = &s->seg[sub];
    double r = sqrt(r2);
    double w = seg_param(g, r, p.y);
    double dx = cub_d(g->a, w), dy = cub_d(g->b, w);
    V3 n = v3(dy * p.x, -dx * r, dy * p.z);
    return v3_dot(n, n) > 0.0 ? n : v3(0, 1, 0);
}

/* POV-Ray's rule: count the segments crossing the horizontal line through p outside p's
 * radius; odd is inside. */
static bool lathe_inside(const RgObject *o, V3 p)
{
    const RgSweep *s = o->u.sweep.s;
    if (!(p.y >= s->lo[1] && p.y <= s->hi[1]))
        return false;
    double r = sqrt(p.x * p.x + p.z * p.z);
    if (!(r >= s->lo[0] && r <= s->hi[0]))
        return false;
    int nc = 0;
    for (int i = 0; i < s->nseg; i++) {
        const RgSweepSeg *g = &s->seg[i];
        if (!(p.y >= g->lo[1] - LA_EPSILON && p.y <= g->hi[1] + LA_EPSILON))
            continue;
        double w[3];
        int n = cub_roots01(g->b, p.y, w);
        for (int k = 0; k < n; k++)
            if (cub(g->a, w[k]) - r >= 0.0)
                nc++;
    }
    return (nc & 1) != 0;
}

static bool lathe_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    const RgSweep *s = o->u.sweep.s;
    double R = d_max(s->hi[0], 0.0);   /* all radii < 0: never hit, keep the box well formed */
    *lo = v3(-R, s->lo[1], -R);
    *hi = v3(R, s->hi[1], R);
    return true;
}

static int lathe_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    return lathe_hits(o, ro, rd, tmin, tmax, out, false);
}

static int lathe_isect_any(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    return lathe_hits(o, ro, rd, tmin, tmax, out, true);
}

const RtShapeOps rt_shape_lathe = {lathe_isect, lathe_normal, lathe_inside, lathe_bounds,
                                   LA_DEPTH_TOL, lathe_isect_any};
