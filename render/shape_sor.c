/* shape_sor.c — the surface of revolution: r^2 a cubic of y per segment (a cubic along the ray,
 * Sturm roots), with base and cap discs unless open. */
#include "render/shape.h"
#include "render/roots.h"
#include "render/sweep.h"

#define SO_DEPTH_TOL 1.0e-4    /* POV-Ray 3.7 sor.cpp: minimal depth of a hit, smallest disc */
#define SO_EPSILON 1.0e-10     /* POV-Ray's EPSILON: rays parallel to the discs */
#define SO_SMALL 1.0e-10       /* leading coefficients below this drop the degree (POV-Ray) */

enum { SO_BASE = 0, SO_CAP = 1, SO_CURVE = 2 };   /* RtRoot.sub: SO_CURVE + segment */

static double cub(const double *c, double t)
{
    return ((c[0] * t + c[1]) * t + c[2]) * t + c[3];
}

static bool hit_ok(double t, double tmin, double tmax)
{
    return t > tmin && t > SO_DEPTH_TOL && t < tmax && t < TOL_MAX_DIST;
}

/* The interval of the unit ray P + k D inside the ring box of height [y1, y2] and radius rm
 * (padded); false when empty. */
static bool ring_interval(V3 P, V3 D, double a, double m, double pp, double y1, double y2,
                          double rm, double *ka, double *kb)
{
    double pad = 1e-7 * (1.0 + fabs(y1) + fabs(y2));
    double lo = -HUGE_VAL, hi = HUGE_VAL;
    if (D.y != 0.0) {
        double k1 = (y1 - pad - P.y) / D.y, k2 = (y2 + pad - P.y) / D.y;
        lo = d_min(k1, k2);
        hi = d_max(k1, k2);
    } else if (P.y < y1 - pad || P.y > y2 + pad) {
        return false;
    }
    rm = rm * (1.0 + 1e-7) + 1e-9;
    if (a > 0.0) {
        double kk[2];
        if (rt_solve_quadratic(a, 2.0 * m, pp - rm * rm, kk) < 2)
            return false;
        double pk = 1e-7 * (1.0 + fabs(kk[0]) + fabs(kk[1]));
        lo = d_max(lo, kk[0] - pk);
        hi = d_min(hi, kk[1] + pk);
    } else if (pp > rm * rm) {
        return false;
    }
    *ka = lo;
    *kb = hi;
    return lo < hi;
}

/* The nearest RT_SH_MAX_ROOTS hits, sorted; with any set, stops at the first one found. */
static int sor_hits(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out,
                   bool any)
{
    const RgSweep *s = o->u.sweep.s;
    V3 D, P = ro;
    double len, a;
    if (!rt_revolution_reaches(s, ro, rd, &D, &len, &a))
        return 0;
    double H1 = s->lo[1], H2 = s->hi[1];
    int n = 0;
    if (!(o->flags & RG_OPEN) && fabs(D.y) > SO_EPSILON) {
        const double hy[2] = {H1, H2}, hr2[2] = {s->base_r2, s->cap_r2};
        for (int q = 0; q < 2; q++) {
            if (!(hr2[q] > SO_DEPTH_TOL))
                continue;
            double k = (hy[q] - P.y) / D.y;
            double u = P.x + k * D.x, v = P.z + k * D.z;
            if (u * u + v * v <= hr2[q] && hit_ok(k / len, tmin, tmax)) {
                rt_root_keep(out, &n, k / len, q);
                if (any)
                    return n;
            }
        }
    }
    double m = P.x * D.x + P.z * D.z, pp = P.x * P.x + P.z * P.z;
    for (int i = 0; i < s->nseg; i++) {
        const RgSweepSeg *g = &s->seg[i];
        double ka, kb;
        if (!ring_interval(P, D, a, m, pp, g->lo[1], g->hi[1], g->hi[0], &ka, &kb))
            continue;
        /* hits outside (tmin, tmax), or beyond a full list, are dropped anyway */
        double kfar = n == RT_SH_MAX_ROOTS ? out[n - 1].t * len : tmax * len;
        ka = d_max(ka, tmin * len * (1.0 - 1e-9));
        kb = d_min(kb, kfar * (1.0 + 1e-9));
        if (!(ka < kb))
            continue;
        const double *f = g->a;   /* r^2 = f(y) */
        /* f(P.y + k D.y) - |(P + k D).xz|^2 = 0, a cubic in k */
        double c[4] = {
            f[0] * D.y * D.y * D.y,
            D.y * D.y * (3.0 * f[0] * P.y + f[1]) - a,
            D.y * (P.y * (3.0 * f[0] * P.y + 2.0 * f[1]) + f[2]) - 2.0 * m,
            cub(f, P.y) - pp,
        };
        int lead = 0;
        while (lead < 3 && fabs(c[lead]) < SO_SMALL)
            lead++;
        double kr[3];
        int nk = rt_solve_poly_sturm(c + lead, 3 - lead, ka, kb, kr);
        for (int q = 0; q < nk; q++) {
            double h = P.y + kr[q] * D.y;
            if (h >= g->lo[1] && h <= g->hi[1] && hit_ok(kr[q] / len, tmin, tmax)) {
                rt_root_keep(out, &n, kr[q] / len, SO_CURVE + i);
                if (any)
                    return n;
            }
        }
    }
    return n;
}

static V3 sor_normal(const RgObject *o, V3 p, int sub)
{
    const RgSweep *s = o->u.sweep.s;
    if (sub == SO_BASE)
        return v3(0, -1, 0);
    if (sub == SO_CAP || sub - SO_CURVE >= s->nseg || sub < 0)
        return v3(0, 1, 0);
    const double *f = s->seg[sub - SO_CURVE].a;
    double k = 0.5 * ((3.0 * f[0] * p.y + 2.0 * f[1]) * p.y + f[2]);
    V3 n = v3(p.x, -k, p.z);
    return v3_dot(n, n) > 0.0 ? n : v3(0, 1, 0);
}

/* POV-Ray's rule: within the bounding cylinder, inside the first segment whose height range
 * holds p when r^2 <= f(y) there (open or not). */
static bool sor_inside(const RgObject *o, V3 p)
{
    const RgSweep *s = o->u.sweep.s;
    if (!(p.y >= s->lo[1] && p.y <= s->hi[1]))
        return false;
    double r2 = p.x * p.x + p.z * p.z;
    if (!(r2 <= s->hi[0] * s->hi[0]))
        return false;
    for (int i = 0; i < s->nseg; i++) {
        const RgSweepSeg *g = &s->seg[i];
        if (p.y >= g->lo[1] && p.y <= g->hi[1])
            return r2 <= cub(g->a, p.y);
    }
    return false;
}

static bool sor_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    const RgSweep *s = o->u.sweep.s;
    double R = d_max(s->hi[0], 0.0);   /* all radii < 0: never hit, keep the box well formed */
    *lo = v3(-R, s->lo[1], -R);
    *hi = v3(R, s->hi[1], R);
    return true;
}

static int sor_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    return sor_hits(o, ro, rd, tmin, tmax, out, false);
}

static int sor_isect_any(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    return sor_hits(o, ro, rd, tmin, tmax, out, true);
}

const RtShapeOps rt_shape_sor = {sor_isect, sor_normal, sor_inside, sor_bounds, SO_DEPTH_TOL,
                                 sor_isect_any};
