/* shape_prism.c — the prism: a closed 2-D outline of cubic segments in the x-z plane swept
 * along y from h1 to h2 (linear sweep) or scaled by y from the origin (conic sweep), with
 * caps; each segment's polynomial solved against the ray, inside by crossing parity. */
#include "render/shape.h"
#include "render/roots.h"
#include "render/sweep.h"

#define PR_EPS 1.0e-10          /* POV-Ray's EPSILON (parallel rays, conic apex) */
#define PR_SMALL 1.0e-10        /* POV-Ray's SMALL_ENOUGH: a smaller leading coefficient is 0 */
#define PR_DEPTH_TOL 1.0e-4     /* POV-Ray 3.7 prism.cpp DEPTH_TOLERANCE */

enum { PR_BASE, PR_CAP, PR_SPLINE };    /* RtRoot.sub: PR_SPLINE + segment index */

/* Real roots of c[0] t^n + ... + c[n] (n <= 3) near [0, 1] (callers keep those in [0, 1]);
 * leading coefficients below PR_SMALL are dropped first, as POV-Ray does. */
static int seg_roots(const double *c, int n, double *r)
{
    while (n > 0 && fabs(c[0]) < PR_SMALL) { c++; n--; }
    switch (n) {
    case 0: return 0;
    case 1: r[0] = -c[1] / c[0]; return 1;
    case 2: return rt_solve_quadratic(c[0], c[1], c[2], r);
    default: return rt_solve_poly_sturm(c, 3, -1e-9, 1.0 + 1e-9, r);
    }
}

static double horner(const double c[4], double t)
{
    return ((c[0] * t + c[1]) * t + c[2]) * t + c[3];
}

static double dhorner(const double c[4], double t)
{
    return (3.0 * c[0] * t + 2.0 * c[1]) * t + c[2];
}

/* Whether (u, v) is inside the outline: crossings of the ray to +u, counted by parity. */
static bool in_curve(const RgSweep *s, double u, double v)
{
    if (!(u >= s->lo[0] && u <= s->hi[0] && v >= s->lo[1] && v <= s->hi[1]))
        return false;
    int nc = 0;
    for (int i = 0; i < s->nseg; i++) {
        const RgSweepSeg *g = &s->seg[i];
        if (!(v >= g->lo[1] && v <= g->hi[1] && u <= g->hi[0]))
            continue;
        double c[4] = {g->b[0], g->b[1], g->b[2], g->b[3] - v}, r[3];
        int n = seg_roots(c, 3, r);
        for (int k = 0; k < n; k++)
            if (r[k] >= 0.0 && r[k] <= 1.0 && horner(g->a, r[k]) - u >= 0.0)
                nc++;
    }
    return nc & 1;
}

/* Whether the 2-D ray P + k D can reach the box lo..hi (POV's modified Cohen-Sutherland). */
static bool reaches(const double lo[2], const double hi[2], V3 P, V3 D)
{
    return !((D.x >= 0.0 && P.x > hi[0]) || (D.x <= 0.0 && P.x < lo[0])
             || (D.z >= 0.0 && P.z > hi[1]) || (D.z <= 0.0 && P.z < lo[1]));
}

static int pr_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    const RgSweep *s = o->u.sweep.s;
    if (s->degenerate)
        return 0;
    double len = v3_len(rd);
    if (!(len > 0.0))
        return 0;
    V3 P = ro, D = v3_scale(rd, 1.0 / len);
    if (!reaches(s->slo, s->shi, P, D))
        return 0;
    int cnt = 0;
    bool conic = s->sweep == RG_SWEEP_CONIC;
    double h1 = s->h1, h2 = s->h2;
    if (fabs(D.y) < PR_EPS) {
        if (P.y < h1 || P.y > h2)
            return 0;
    } else if (!(o->flags & RG_OPEN)) {
        for (int w = 0; w < 2; w++) {       /* the cap (h2), then the base (h1) */
            double h = w ? h1 : h2;
            if (conic && !(fabs(h) > PR_EPS))
                continue;
            double k = (h - P.y) / D.y;
            if (!(k > PR_DEPTH_TOL))
                continue;
            double u = P.x + k * D.x, v = P.z + k * D.z;
            if (conic) { u /= h; v /= h; }
            double t = k / len;
            if (t > tmin && t < tmax && in_curve(s, u, v))
                rt_root_keep(out, &cnt, t, w ? PR_BASE : PR_CAP);
        }
    }
    if (!(fabs(D.x) > PR_EPS || fabs(D.z) > PR_EPS))
        return cnt;
    int deg = s->spline == RG_SPLINE_LINEAR ? 1 : s->spline == RG_SPLINE_QUADRATIC ? 2 : 3;
    double k1 = P.z * D.y - P.y * D.z, k2 = P.y * D.x - P.x * D.y, k3 = P.x * D.z - P.z * D.x;
    for (int j = 0; j < s->nseg; j++) {
        const RgSweepSeg *g = &s->seg[j];
        if (!reaches(g->slo, g->shi, P, D))
            continue;
        double x[4];
        for (int i = 0; i < 4; i++)
            x[i] = conic ? g->a[i] * k1 + g->b[i] * k2 : g->a[i] * D.z - g->b[i] * D.x;
        if (conic) x[3] += k3;
        else x[3] += P.z * D.x - P.x * D.z;
        double r[3];
        int n;
        if (deg == 1) {
            n = 0;
            if (fabs(x[2]) > PR_EPS) r[n++] = -x[3] / x[2];
        } else {
            n = seg_roots(x + 3 - deg, deg, r);
        }
        for (int q = 0; q < n; q++) {
            double w = r[q], k;
            if (!(w >= 0.0 && w <= 1.0))
                continue;
            if (!conic) {
                k = fabs(D.x) > PR_EPS ? (horner(g->a, w) - P.x) / D.x : (horner(g->b, w) - P.z) / D.z;
            } else {
                double uu = horner(g->a, w), den = D.x - uu * D.y;
                if (fabs(den) > PR_EPS) {
                    k = (uu * P.y - P.x) / den;
                } else {
                    double vv = horner(g->b, w);
                    den = D.z - vv * D.y;
                    if (!(fabs(den) > PR_EPS))
                        continue;
                    k = (vv * P.y - P.z) / den;
                }
            }
            double h = P.y + k * D.y, t = k / len;
            if (h >= h1 && h <= h2 && t > tmin && t < tmax)
                rt_root_keep(out, &cnt, t, PR_SPLINE + j);
        }
    }
    return cnt;
}

/* The parameter of segment g nearest to the outline point (u, v). */
static double seg_param(const RgSweepSeg *g, double u, double v)
{
    double best = 0.5, bd = HUGE_VAL;
    for (int k = 0; k < 2; k++) {
        const double *c = k ? g->b : g->a;
        double e[4] = {c[0], c[1], c[2], c[3] - (k ? v : u)}, r[3];
        int n = seg_roots(e, 3, r);
        for (int i = 0; i < n; i++) {
            double t = fmin(fmax(r[i], 0.0), 1.0);
            double du = horner(g->a, t) - u, dv = horner(g->b, t) - v, d = du * du + dv * dv;
            if (d < bd) { bd = d; best = t; }
        }
    }
    return best;
}

/* POV-Ray's normal, which the winding orients (not always outward): (v'(t), 0, -u'(t)) on the
 * sides (conic: with the y that makes it normal to the cone), +y on both caps. Only the choice
 * of interior_texture sees the difference; refraction follows the interior stack. */
static V3 pr_normal(const RgObject *o, V3 p, int sub)
{
    const RgSweep *s = o->u.sweep.s;
    if (sub < PR_SPLINE || sub - PR_SPLINE >= s->nseg) return v3(0, 1, 0);
    const RgSweepSeg *g = &s->seg[sub - PR_SPLINE];
    if (s->sweep == RG_SWEEP_CONIC) {
        if (!(fabs(p.y) > PR_EPS))
            return v3(0, 1, 0);
        double w = seg_param(g, p.x / p.y, p.z / p.y);
        double nx = dhorner(g->b, w), nz = -dhorner(g->a, w);
        V3 n = v3(nx, -(p.x * nx + p.z * nz) / p.y, nz);
        return v3_dot(n, n) > 0.0 ? n : v3(0, 1, 0);
    }
    double w = seg_param(g, p.x, p.z);
    V3 n = v3(dhorner(g->b, w), 0.0, -dhorner(g->a, w));
    return v3_dot(n, n) > 0.0 ? n : v3(0, 1, 0);
}

static bool pr_inside(const RgObject *o, V3 p)
{
    const RgSweep *s = o->u.sweep.s;
    if (!(p.y >= s->h1 && p.y < s->h2))
        return false;
    if (s->sweep == RG_SWEEP_CONIC) {
        if (!(fabs(p.y) > PR_EPS))
            return false;
        return in_curve(s, p.x / p.y, p.z / p.y);
    }
    return in_curve(s, p.x, p.z);
}

static bool pr_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    const RgSweep *s = o->u.sweep.s;
    *lo = v3(s->slo[0], s->h1, s->slo[1]);
    *hi = v3(s->shi[0], s->h2, s->shi[1]);
    return true;
}

const RtShapeOps rt_shape_prism = {pr_isect, pr_normal, pr_inside, pr_bounds, PR_DEPTH_TOL, NULL};
