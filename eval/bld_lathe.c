/* bld_lathe.c — lathe { [SPLINE_TYPE] N, <P>... } and sor { N, <P>... [open] [sturm] }: the
 * points with POV-Ray 3.7's rules and messages, and their spline segments (render/sweep.h). */
#include <math.h>
#include <stdbool.h>
#include <string.h>
#include "eval/bld.h"
#include "render/roots.h"
#include "render/sweep.h"

#define LB_EPSILON 1.0e-10     /* POV-Ray's EPSILON (sor: heights that must differ) */

typedef struct Pts { double *v; int n, cap; } Pts;

/* One point as POV-Ray's Parse_UV_Vect reads it: a 2-D vector, or a float f as <f, f>. */
static V3 next_uv(Ev *ev, EvCursor *c, Span *at)
{
    const Ast *it = ev_peek(ev, c);
    *at = c->block;
    if (!it || !ev_is_expr(it))
        return ev_next_vector(ev, c);           /* its "expected a vector" error */
    *at = it->span;
    Value v;
    ev_next_value(ev, c, &v);
    if (v.kind == V_FLOAT)
        return v3(v.u.f, v.u.f, 0.0);
    if (v.kind == V_VECTOR && v.n == 2)
        return v3(v.u.v[0], v.u.v[1], 0.0);
    if (v.kind == V_VECTOR || v.kind == V_COLOR)
        ev_error(ev, *at, "UV_Vector expected but vector or color expression found.");
    ev_error(ev, *at, "expected a 2-D vector, not a %s", ev_kind_name(v.kind));
}

/* Reads n points (x: radius, y: height) as POV-Ray's Parse_UV_Vect does; bad(p, i, n) rejects
 * point i with POV-Ray's message at its span. */
static void read_points(Ev *ev, EvCursor *c, int n, Pts *p, const char *what,
                        int (*bad)(const Pts *p, int i, int n))
{
    p->n = 0;
    p->cap = n < 256 ? n : 256;
    p->v = bld_alloc(ev, sizeof(double) * 2 * (size_t)p->cap);
    for (int i = 0; i < n; i++) {
        Span at;
        V3 q = next_uv(ev, c, &at);
        if (!isfinite(q.x) || !isfinite(q.y))
            ev_error(ev, at, "%s point %d is not finite", what, i + 1);
        if (p->n == p->cap) {
            p->cap *= 2;
            double *nv = bld_alloc(ev, sizeof(double) * 2 * (size_t)p->cap);
            memcpy(nv, p->v, sizeof(double) * 2 * (size_t)p->n);
            p->v = nv;
        }
        p->v[2 * i] = q.x;
        p->v[2 * i + 1] = q.y;
        p->n++;
        if (bad(p, i, n))
            ev_error(ev, at, "Incorrect point in %s.", what);
    }
}

static int lathe_bad(const Pts *p, int i, int n)
{
    return i > 0 && i < n - 1 && p->v[2 * i] < 0.0;
}

static int sor_bad(const Pts *p, int i, int n)
{
    return p->v[2 * i] < 0.0 || (i > 1 && i < n - 1 && p->v[2 * i + 1] <= p->v[2 * i - 1]);
}

static double cub(const double *c, double t)
{
    return ((c[0] * t + c[1]) * t + c[2]) * t + c[3];
}

/* Widens [lo, hi] by the values of the cubic c at t = 0, 1 and where its derivative vanishes
 * inside (0, 1). */
static void cubic_range(const double *c, double *lo, double *hi)
{
    double t[4] = {0.0, 1.0}, r[2];
    int n = 2;
    int k = rt_solve_quadratic(3.0 * c[0], 2.0 * c[1], c[2], r);
    for (int i = 0; i < k; i++)
        if (r[i] >= 0.0 && r[i] <= 1.0)
            t[n++] = r[i];
    for (int i = 0; i < n; i++) {
        double v = cub(c, t[i]);
        *lo = d_min(*lo, v);
        *hi = d_max(*hi, v);
    }
}

/* The segments of a lathe (POV-Ray's spline bases, t in [0, 1] per segment). */
static void lathe_segments(Ev *ev, RgSweep *s, const double *P)
{
    int n = s->npts;
    int nseg = s->spline == RG_SPLINE_LINEAR ? n - 1 : s->spline == RG_SPLINE_QUADRATIC ? n - 2
             : s->spline == RG_SPLINE_CUBIC ? n - 3 : n / 4;
    RgSweepSeg *seg = bld_alloc(ev, sizeof *seg * (size_t)(nseg > 0 ? nseg : 1));
    s->lo[0] = s->lo[1] = HUGE_VAL;
    s->hi[0] = s->hi[1] = -HUGE_VAL;
    for (int k = 0; k < nseg; k++) {
        RgSweepSeg *g = &seg[k];
        int i = s->spline == RG_SPLINE_BEZIER ? 4 * k : k;
        for (int d = 0; d < 2; d++) {           /* d = 0: radius (a), 1: height (b) */
            double *c = d == 0 ? g->a : g->b;
            double p0 = P[2 * i + d], p1 = P[2 * (i + 1) + d];
            double p2 = s->spline == RG_SPLINE_LINEAR ? 0.0 : P[2 * (i + 2) + d];
            double p3 = s->spline == RG_SPLINE_LINEAR || s->spline == RG_SPLINE_QUADRATIC
                        ? 0.0 : P[2 * (i + 3) + d];
            switch (s->spline) {
            case RG_SPLINE_LINEAR:        /* p0 -> p1 */
                c[0] = 0.0; c[1] = 0.0; c[2] = p1 - p0; c[3] = p0;
                break;
            case RG_SPLINE_QUADRATIC:     /* p1 -> p2, p0 sets the slope at p1 */
                c[0] = 0.0;
                c[1] = 0.5 * p0 - p1 + 0.5 * p2;
                c[2] = 0.5 * (p2 - p0);
                c[3] = p1;
                break;
            case RG_SPLINE_CUBIC:         /* Catmull-Rom p1 -> p2 */
                c[0] = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3;
                c[1] = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3;
                c[2] = 0.5 * (p2 - p0);
                c[3] = p1;
                break;
            case RG_SPLINE_BEZIER:        /* Bernstein p0 .. p3 */
                c[0] = p3 - 3.0 * p2 + 3.0 * p1 - p0;
                c[1] = 3.0 * p2 - 6.0 * p1 + 3.0 * p0;
                c[2] = 3.0 * (p1 - p0);
                c[3] = p0;
                break;
            }
            double lo = HUGE_VAL, hi = -HUGE_VAL;
            if (s->spline == RG_SPLINE_BEZIER) {   /* POV-Ray: the control points' box */
                lo = d_min(d_min(p0, p1), d_min(p2, p3));
                hi = d_max(d_max(p0, p1), d_max(p2, p3));
            } else {
                cubic_range(c, &lo, &hi);
            }
            g->lo[d] = lo;
            g->hi[d] = hi;
            s->lo[d] = d_min(s->lo[d], lo);
            s->hi[d] = d_max(s->hi[d], hi);
        }
    }
    s->nseg = nseg;
    s->seg = seg;
}

/* Solves the 4x4 system m x = k (partial pivoting); false when singular. */
static bool solve4(double m[4][4], double k[4], double x[4])
{
    for (int col = 0; col < 4; col++) {
        int piv = col;
        for (int r = col + 1; r < 4; r++)
            if (fabs(m[r][col]) > fabs(m[piv][col])) piv = r;
        if (fabs(m[piv][col]) < 1e-300) return false;
        if (piv != col) {
            for (int j = 0; j < 4; j++) { double t = m[col][j]; m[col][j] = m[piv][j]; m[piv][j] = t; }
            double t = k[col]; k[col] = k[piv]; k[piv] = t;
        }
        for (int r = col + 1; r < 4; r++) {
            double f = m[r][col] / m[col][col];
            for (int j = col; j < 4; j++) m[r][j] -= f * m[col][j];
            k[r] -= f * k[col];
        }
    }
    for (int r = 3; r >= 0; r--) {
        double v = k[r];
        for (int j = r + 1; j < 4; j++) v -= m[r][j] * x[j];
        x[r] = v / m[r][r];
    }
    return true;
}

/* The segments of a sor: per pair of points P[i+1], P[i+2], r^2 as the cubic of y through both
 * with the slopes POV-Ray takes from their neighbours. */
static void sor_segments(Ev *ev, RgSweep *s, const double *P, Span at)
{
    int nseg = s->npts - 3;
    RgSweepSeg *seg = bld_alloc(ev, sizeof *seg * (size_t)nseg);
    s->lo[0] = s->lo[1] = HUGE_VAL;
    s->hi[0] = s->hi[1] = -HUGE_VAL;
    for (int i = 0; i < nseg; i++) {
        const double *p0 = P + 2 * i, *p1 = p0 + 2, *p2 = p0 + 4, *p3 = p0 + 6;
        if (fabs(p2[1] - p0[1]) < LB_EPSILON || fabs(p3[1] - p1[1]) < LB_EPSILON)
            ev_error(ev, at, "Incorrect point in surface of revolution.");
        double k[4] = {p1[0] * p1[0], p2[0] * p2[0],
                       2.0 * p1[0] * (p2[0] - p0[0]) / (p2[1] - p0[1]),
                       2.0 * p2[0] * (p3[0] - p1[0]) / (p3[1] - p1[1])};
        double y1 = p1[1], y2 = p2[1];
        double m[4][4] = {
            {y1 * y1 * y1, y1 * y1, y1, 1.0},
            {y2 * y2 * y2, y2 * y2, y2, 1.0},
            {3.0 * y1 * y1, 2.0 * y1, 1.0, 0.0},
            {3.0 * y2 * y2, 2.0 * y2, 1.0, 0.0},
        };
        RgSweepSeg *g = &seg[i];
        if (!solve4(m, k, g->a))
            ev_error(ev, at, "Incorrect point in surface of revolution.");
        for (int j = 0; j < 4; j++)
            if (fabs(g->a[j]) < LB_EPSILON) g->a[j] = 0.0;
        double rlo = d_min(p1[0], p2[0]), rhi = d_max(p1[0], p2[0]), r[2];
        int nr = rt_solve_quadratic(3.0 * g->a[0], 2.0 * g->a[1], g->a[2], r);
        for (int j = 0; j < nr; j++) {
            if (!(r[j] >= y1 && r[j] <= y2)) continue;
            double v = cub(g->a, r[j]);
            double x = v > 0.0 ? sqrt(v) : 0.0;
            rlo = d_min(rlo, x);
            rhi = d_max(rhi, x);
        }
        g->lo[0] = rlo; g->hi[0] = rhi;
        g->lo[1] = y1; g->hi[1] = y2;
        s->lo[0] = d_min(s->lo[0], rlo);
        s->hi[0] = d_max(s->hi[0], rhi);
        s->lo[1] = d_min(s->lo[1], y1);
        s->hi[1] = d_max(s->hi[1], y2);
    }
    s->nseg = nseg;
    s->seg = seg;
    s->cap_r2 = d_max(0.0, cub(seg[nseg - 1].a, seg[nseg - 1].hi[1]));
    s->base_r2 = d_max(0.0, cub(seg[0].a, seg[0].lo[1]));
}

RgObject *bld_lathe_shape(Ev *ev, const Ast *block, EvCursor *c)
{
    int is_sor = block->op == K_sor;
    BldObj *b = bld_alloc(ev, sizeof *b);
    RgObject *o = &b->o;
    o->kind = is_sor ? RG_SOR : RG_LATHE;
    o->span = block->span;
    RgSweep *s = bld_alloc(ev, sizeof *s);
    s->spline = RG_SPLINE_LINEAR;
    const Ast *it;
    while (!is_sor && (it = ev_peek(ev, c)) && it->kind == A_KW
           && (it->op == K_linear_spline || it->op == K_quadratic_spline
               || it->op == K_cubic_spline || it->op == K_bezier_spline)) {
        ev_next(ev, c);
        s->spline = it->op == K_linear_spline ? RG_SPLINE_LINEAR
                  : it->op == K_quadratic_spline ? RG_SPLINE_QUADRATIC
                  : it->op == K_cubic_spline ? RG_SPLINE_CUBIC : RG_SPLINE_BEZIER;
    }
    double f = ev_next_float(ev, c);
    Span ns = c->last;
    int n = f >= 1e9 ? 1000000000 : f <= -1e9 ? -1000000000 : (int)f;   /* POV: (int) */
    if (is_sor) {
        if (n < 4)
            ev_error(ev, ns, "Surface of revolution must have at least four points.");
    } else if (s->spline == RG_SPLINE_LINEAR && n < 2) {
        ev_error(ev, ns, "Lathe with linear splines must have at least two points.");
    } else if (s->spline == RG_SPLINE_QUADRATIC && n < 3) {
        ev_error(ev, ns, "Lathe with quadratic splines must have at least three points.");
    } else if (s->spline == RG_SPLINE_CUBIC && n < 4) {
        /* POV-Ray 3.7 says "Prism with cubic splines ..." here (a slip in its text) */
        ev_error(ev, ns, "Lathe with cubic splines must have at least four points.");
    } else if (s->spline == RG_SPLINE_BEZIER && (n < 4 || (n & 3) != 0)) {
        ev_error(ev, ns, "Lathe with Bezier splines must have four points per segment.");
    }
    Pts p;
    read_points(ev, c, n, &p, is_sor ? "surface of revolution" : "lathe",
                is_sor ? sor_bad : lathe_bad);
    s->npts = n;
    s->pts = p.v;
    if (is_sor) {
        sor_segments(ev, s, p.v, block->span);
        /* POV-Ray reads open and sturm right after the points (sturm also as a modifier) */
        while ((it = ev_peek(ev, c)) && it->kind == A_KW && (it->op == K_open || it->op == K_sturm)) {
            ev_next(ev, c);
            if (it->op == K_open) {
                o->flags |= RG_OPEN;
                s->open = 1;
            } else {
                o->flags |= RG_STURM;
            }
        }
    } else {
        lathe_segments(ev, s, p.v);
    }
    o->u.sweep.s = s;
    return o;
}
