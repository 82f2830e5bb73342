/* shape_blob.c — blobs: the summed field of sphere/ellipsoid/cylinder elements against a
 * threshold; roots by a quartic per interval of constant active elements, POV-Ray 3.7's way. */
#include <stdlib.h>
#include "render/blob.h"
#include "render/shape.h"
#include "render/roots.h"

#define BL_DEPTH_TOL 1.0e-2     /* POV-Ray 3.7 blob.cpp: minimal depth of a hit */
#define BL_INSIDE_TOL 1.0e-6    /* inside when field > threshold - this */
#define BL_EPSILON 1.0e-10      /* POV-Ray's EPSILON: tangent element hits, merged bounds */
#define BL_SMALL_TOL 1.0e-3     /* POV-Ray's SMALL_TOLERANCE: rays starting near the first bound */
#define BL_ROOT_ELIM 1.0e-11   /* POV-Ray: |c4 / c3| below this is a root at the start */
#define BL_STACK_ELEMS 128      /* elements handled without a heap buffer */

typedef struct BlEvent { double at; int elem; int exit; } BlEvent;

/* ---- element geometry ------------------------------------------------------------------ */

/* Sphere of squared radius r2 at c against the unit-direction line p + s d: s0 < s1. */
static int ball_span(V3 c, double r2, V3 p, V3 d, double *s0, double *s1)
{
    V3 v = v3_sub(p, c);
    double b = v3_dot(v, d);
    double disc = b * b - v3_dot(v, v) + r2;
    if (disc < BL_EPSILON)
        return 0;
    disc = sqrt(disc);
    *s0 = -b - disc;
    *s1 = -b + disc;
    return 1;
}

/* The span of the line where element e is active, in the units of the unit blob-space
 * direction d (unclipped; the caller clips to the ray). */
static int elem_span(const RgBlobElem *e, V3 p, V3 d, double *s0, double *s1)
{
    if (e->kind == RG_BLOBE_SPHERE)
        return ball_span(e->o, e->rad2, p, d, s0, s1);
    V3 pp = xf_inv_point(e->xf, p), dd = xf_inv_dir(e->xf, d);
    double l = v3_len(dd);
    if (l == 0.0)
        return 0;
    dd = v3_scale(dd, 1.0 / l);
    double a, b;
    switch (e->kind) {
    case RG_BLOBE_ELLIPSOID:
        if (!ball_span(e->o, e->rad2, pp, dd, &a, &b))
            return 0;
        break;
    case RG_BLOBE_BASE_HEMI:
    case RG_BLOBE_APEX_HEMI: {
        V3 c = v3(0, 0, e->kind == RG_BLOBE_APEX_HEMI ? e->len : 0.0);
        if (!ball_span(c, e->rad2, pp, dd, &a, &b))
            return 0;
        /* keep the half beyond the plane z = c.z (below it for the base) */
        double sg = e->kind == RG_BLOBE_BASE_HEMI ? 1.0 : -1.0;
        double z0 = sg * (pp.z + a * dd.z - c.z), z1 = sg * (pp.z + b * dd.z - c.z);
        if (z0 >= 0.0 && z1 >= 0.0)
            return 0;
        if (!(z0 < 0.0 && z1 < 0.0)) {
            double t = (c.z - pp.z) / dd.z;
            if (z0 >= 0.0) a = t; else b = t;
        }
        break;
    }
    default: {      /* RG_BLOBE_CYLINDER: side within 0 <= z <= len, and the end discs */
        a = HUGE_VAL;
        b = -HUGE_VAL;
        double qa = dd.x * dd.x + dd.y * dd.y;
        if (qa > BL_EPSILON) {
            double qb = pp.x * dd.x + pp.y * dd.y, qc = pp.x * pp.x + pp.y * pp.y - e->rad2;
            double disc = qb * qb - qa * qc;
            if (disc > BL_EPSILON) {
                disc = sqrt(disc);
                for (int k = -1; k <= 1; k += 2) {
                    double t = (-qb + k * disc) / qa, w = pp.z + t * dd.z;
                    if (w >= 0.0 && w <= e->len) { a = d_min(a, t); b = d_max(b, t); }
                }
            }
        }
        if (fabs(dd.z) > BL_EPSILON)
            for (int k = 0; k < 2; k++) {
                double t = ((k ? e->len : 0.0) - pp.z) / dd.z;
                double u = pp.x + t * dd.x, v = pp.y + t * dd.y;
                if (u * u + v * v <= e->rad2) { a = d_min(a, t); b = d_max(b, t); }
            }
        if (!(a < b))
            return 0;
        break;
    }
    }
    *s0 = a / l;
    *s1 = b / l;
    return *s0 < *s1;
}

/* Coefficients (t^4 first) of element e's field along p + t d (d not unit). */
static void elem_coeffs(const RgBlobElem *e, V3 p, V3 d, double out[5])
{
    V3 v, w;
    if (e->kind == RG_BLOBE_SPHERE) {
        v = v3_sub(p, e->o);
        w = d;
    } else {
        v = xf_inv_point(e->xf, p);
        w = xf_inv_dir(e->xf, d);
        if (e->kind == RG_BLOBE_ELLIPSOID) v = v3_sub(v, e->o);
        else if (e->kind == RG_BLOBE_APEX_HEMI) v.z -= e->len;
        else if (e->kind == RG_BLOBE_CYLINDER) v.z = w.z = 0.0;
    }
    /* r^2(t) = q0 + 2 q1 t + q2 t^2; field = c0 r^4 + c1 r^2 + c2 */
    double q0 = v3_dot(v, v), q1 = v3_dot(v, w), q2 = v3_dot(w, w);
    double c0 = e->c[0], c1 = e->c[1], c2 = e->c[2];
    out[0] = c0 * q2 * q2;
    out[1] = 4.0 * c0 * q1 * q2;
    out[2] = 2.0 * c0 * (2.0 * q1 * q1 + q0 * q2) + c1 * q2;
    out[3] = 2.0 * q1 * (2.0 * c0 * q0 + c1);
    out[4] = q0 * (c0 * q0 + c1) + c2;
}

/* The squared distance that drives element e at blob-space point p, or -1 where it is idle. */
static double elem_r2(const RgBlobElem *e, V3 p, V3 *grad_dir)
{
    V3 q;
    double r2;
    if (e->kind == RG_BLOBE_SPHERE) {
        q = v3_sub(p, e->o);
        r2 = v3_dot(q, q);
        *grad_dir = q;
        return r2 <= e->rad2 ? r2 : -1.0;
    }
    q = xf_inv_point(e->xf, p);
    switch (e->kind) {
    case RG_BLOBE_ELLIPSOID: q = v3_sub(q, e->o); break;
    case RG_BLOBE_BASE_HEMI: if (q.z > 0.0) return -1.0; break;
    case RG_BLOBE_APEX_HEMI: q.z -= e->len; if (q.z < 0.0) return -1.0; break;
    default:
        if (q.z < 0.0 || q.z > e->len) return -1.0;
        q.z = 0.0;
        break;
    }
    r2 = v3_dot(q, q);
    if (r2 > e->rad2)
        return -1.0;
    *grad_dir = xf_normal(e->xf, q);
    return r2;
}

static double field(const RgBlob *b, V3 p)
{
    double f = 0.0;
    for (int i = 0; i < b->nelem; i++) {
        const RgBlobElem *e = &b->e[i];
        V3 dv = v3_sub(p, e->bc), g;
        if (v3_dot(dv, dv) > e->br2)
            continue;
        double r2 = elem_r2(e, p, &g);
        if (r2 >= 0.0)
            f += r2 * (r2 * e->c[0] + e->c[1]) + e->c[2];
    }
    return f;
}

/* ---- intersection ---------------------------------------------------------------------- */

static int ev_cmp(const void *pa, const void *pb)
{
    const BlEvent *a = pa, *b = pb;
    if (a->at != b->at) return a->at < b->at ? -1 : 1;
    if (a->elem != b->elem) return a->elem < b->elem ? -1 : 1;   /* a stable, total order */
    return a->exit - b->exit;
}

/* Whether the quartic c (t^4 first) may vanish on [l, l + w]: its Bernstein coefficients on
 * that interval do not all have one sign (the convex hull test). */
static int may_vanish(const double c[5], double l, double w)
{
    /* a[k]: coefficient of v^k in c(l + w v) */
    double a[5], wk = 1.0;
    double p[5] = {c[4], c[3], c[2], c[1], c[0]};          /* p[k]: coefficient of t^k */
    static const double binom[5][5] = {{1}, {1, 1}, {1, 2, 1}, {1, 3, 3, 1}, {1, 4, 6, 4, 1}};
    for (int k = 0; k <= 4; k++) {
        double s = 0.0, lp = 1.0;
        for (int j = k; j <= 4; j++) {
            s += p[j] * binom[j][k] * lp;
            lp *= l;
        }
        a[k] = s * wk;
        wk *= w;
    }
    int pos = 0, neg = 0;
    for (int i = 0; i <= 4; i++) {
        double bi = 0.0;
        for (int k = 0; k <= i; k++)
            bi += binom[i][k] / binom[4][k] * a[k];
        pos |= bi > 0.0;
        neg |= bi < 0.0;
        if (bi == 0.0) pos = neg = 1;
    }
    return pos && neg;
}

/* Roots of the summed field minus the threshold, ascending, at most max of them. */
static int bl_hits(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out, int max)
{
    const RgBlob *b = o->u.blob.b;
    double len = v3_len(rd);
    if (!b || b->nelem == 0 || len == 0.0)
        return 0;
    V3 d = v3_scale(rd, 1.0 / len);
    BlEvent evs_stack[2 * BL_STACK_ELEMS];
    double co_stack[5 * BL_STACK_ELEMS];
    BlEvent *evs = evs_stack;
    double *eco = co_stack;
    if (b->nelem > BL_STACK_ELEMS) {
        evs = malloc(sizeof *evs * 2 * (size_t)b->nelem);
        eco = malloc(sizeof *eco * 5 * (size_t)b->nelem);
        if (!evs || !eco) { free(evs); free(eco); return 0; }
    }
    int cnt = 0;
    for (int i = 0; i < b->nelem; i++) {
        const RgBlobElem *e = &b->e[i];
        V3 v = v3_sub(e->bc, ro);
        double bb = v3_dot(v, d);
        if (v3_dot(v, v) - bb * bb > e->br2)
            continue;
        double s0, s1;
        if (!elem_span(e, ro, d, &s0, &s1))
            continue;
        if (s0 < 0.0) s0 = 0.0;         /* behind the origin: POV-Ray starts it at 0 */
        if (!(s1 > s0))
            continue;
        evs[cnt++] = (BlEvent){s0, i, 0};
        evs[cnt++] = (BlEvent){s1, i, 1};
    }
    int n = 0;
    if (cnt == 0)
        goto done;
    qsort(evs, (size_t)cnt, sizeof *evs, ev_cmp);
    /* numerics as POV-Ray: start at the first bound, scale so that the last one is 1 */
    double start = evs[0].at < BL_SMALL_TOL ? 0.0 : evs[0].at, scale = 0.0;
    for (int i = 0; i < cnt; i++) {
        evs[i].at -= start;
        scale = d_max(scale, evs[i].at);
    }
    if (scale == 0.0) scale = 1.0;
    for (int i = 0; i < cnt; i++)
        evs[i].at /= scale;
    V3 p = v3_madd(ro, d, start), dv = v3_scale(d, scale);
    double co[5] = {0, 0, 0, 0, -b->threshold};
    int active = 0;
    for (int i = 0; i < cnt && n < max; i++) {
        double *ec = &eco[5 * evs[i].elem];
        if (!evs[i].exit) {
            elem_coeffs(&b->e[evs[i].elem], p, dv, ec);
            for (int k = 0; k < 5; k++) co[k] += ec[k];
            active++;
        } else {
            for (int k = 0; k < 5; k++) co[k] -= ec[k];
            if (--active == 0)
                continue;
        }
        if (i + 1 < cnt && fabs(evs[i].at - evs[i + 1].at) < BL_EPSILON)
            continue;
        double lo = evs[i].at, hi = evs[i + 1].at;
        if (!may_vanish(co, lo, hi - lo))
            continue;
        /* drop leading terms that cannot matter on [0, 1] */
        double big = 0.0;
        for (int k = 0; k < 5; k++) big = d_max(big, fabs(co[k]));
        int lead = 0;
        while (lead < 4 && fabs(co[lead]) <= 1e-12 * big) lead++;
        if (lead == 4)
            continue;
        /* a root at the interval start (a ray leaving the surface) is dropped and the rest of
         * the polynomial solved, as POV-Ray's Solve_Polynomial does (epsilon 1e-11) */
        int deg = 4 - lead;
        if (co[4] == 0.0 || (co[3] != 0.0 && fabs(co[4] / co[3]) < BL_ROOT_ELIM))
            deg--;
        if (deg == 0)
            continue;
        double roots[4];
        int nr = rt_solve_poly_sturm(co + lead, deg, lo, hi, roots);
        for (int k = 0; k < nr && n < max; k++) {
            double t = (roots[k] * scale + start) / len;
            if (t > tmin && t < tmax) {
                out[n].t = t;
                out[n].sub = 0;
                n++;
            }
        }
    }
done:
    if (evs != evs_stack) { free(evs); free(eco); }
    return n;
}

static int bl_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    return bl_hits(o, ro, rd, tmin, tmax, out, RT_SH_MAX_ROOTS);
}

static int bl_isect_any(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    return bl_hits(o, ro, rd, tmin, tmax, out, 1);
}

static V3 bl_normal(const RgObject *o, V3 p, int sub)
{
    (void)sub;
    const RgBlob *b = o->u.blob.b;
    V3 n = v3(0, 0, 0);
    for (int i = 0; b && i < b->nelem; i++) {
        const RgBlobElem *e = &b->e[i];
        V3 dv = v3_sub(p, e->bc), g;
        if (v3_dot(dv, dv) > e->br2)
            continue;
        double r2 = elem_r2(e, p, &g);
        if (r2 >= 0.0)
            n = v3_madd(n, g, -2.0 * e->c[0] * r2 - e->c[1]);
    }
    return v3_dot(n, n) > 0.0 ? n : v3(1, 0, 0);
}

static bool bl_inside(const RgObject *o, V3 p)
{
    const RgBlob *b = o->u.blob.b;
    return b && field(b, p) > b->threshold - BL_INSIDE_TOL;
}

static bool bl_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    const RgBlob *b = o->u.blob.b;
    if (!b || !b->has_bounds) {
        *lo = *hi = v3(0, 0, 0);
        return true;
    }
    *lo = b->lo;
    *hi = b->hi;
    return true;
}

const RtShapeOps rt_shape_blob = {bl_isect, bl_normal, bl_inside, bl_bounds, BL_DEPTH_TOL,
                                  bl_isect_any};

/* ---- preparation (called by the builder) ----------------------------------------------- */

/* Box around the ball of radius r at element-space c, mapped by xf (NULL: identity). */
static void ball_box(const Xform *xf, V3 c, double r, V3 *lo, V3 *hi)
{
    V3 w = xf ? xf_point(xf, c) : c, h = v3(r, r, r);
    if (xf)
        h = v3(r * sqrt(xf->m[0][0] * xf->m[0][0] + xf->m[0][1] * xf->m[0][1] + xf->m[0][2] * xf->m[0][2]),
               r * sqrt(xf->m[1][0] * xf->m[1][0] + xf->m[1][1] * xf->m[1][1] + xf->m[1][2] * xf->m[1][2]),
               r * sqrt(xf->m[2][0] * xf->m[2][0] + xf->m[2][1] * xf->m[2][1] + xf->m[2][2] * xf->m[2][2]));
    *lo = v3_sub(w, h);
    *hi = v3_add(w, h);
}

static void elem_box(const RgBlobElem *e, V3 *lo, V3 *hi)
{
    double r = sqrt(e->rad2);
    switch (e->kind) {
    case RG_BLOBE_SPHERE: case RG_BLOBE_ELLIPSOID:
        ball_box(e->xf, e->o, r, lo, hi);
        break;
    case RG_BLOBE_BASE_HEMI:
        ball_box(e->xf, v3(0, 0, 0), r, lo, hi);
        break;
    case RG_BLOBE_APEX_HEMI:
        ball_box(e->xf, v3(0, 0, e->len), r, lo, hi);
        break;
    default: {      /* inside the hull of the balls at both ends */
        V3 l2, h2;
        ball_box(e->xf, v3(0, 0, 0), r, lo, hi);
        ball_box(e->xf, v3(0, 0, e->len), r, &l2, &h2);
        *lo = v3(d_min(lo->x, l2.x), d_min(lo->y, l2.y), d_min(lo->z, l2.z));
        *hi = v3(d_max(hi->x, h2.x), d_max(hi->y, h2.y), d_max(hi->z, h2.z));
        break;
    }
    }
}

void rt_blob_prepare(RgBlob *b, RgBlobElem *e)
{
    int any = 0;
    for (int i = 0; i < b->nelem; i++) {
        RgBlobElem *x = &e[i];
        double s = x->c[2], r2 = x->rad2;
        if (r2 > 0.0) {
            x->c[0] = s / (r2 * r2);
            x->c[1] = -2.0 * s / r2;
        } else {
            x->c[0] = x->c[1] = x->c[2] = 0.0;    /* never active (its span is empty) */
        }
        V3 lo, hi;
        elem_box(x, &lo, &hi);
        x->bc = v3_scale(v3_add(lo, hi), 0.5);
        V3 h = v3_scale(v3_sub(hi, lo), 0.5);
        x->br2 = v3_dot(h, h) * (1.0 + 1e-9) + BL_EPSILON;
        if (s > 0.0 && r2 > 0.0) {
            if (!any) { b->lo = lo; b->hi = hi; any = 1; }
            b->lo = v3(d_min(b->lo.x, lo.x), d_min(b->lo.y, lo.y), d_min(b->lo.z, lo.z));
            b->hi = v3(d_max(b->hi.x, hi.x), d_max(b->hi.y, hi.y), d_max(b->hi.z, hi.z));
        }
    }
    b->has_bounds = any;
    b->e = e;
}
