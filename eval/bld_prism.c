/* bld_prism.c — prism { } blocks into RG_PRISM objects (render/sweep.h): the spline and sweep
 * keywords, the heights and points, POV-Ray 3.7's rules for closing the outlines (several
 * sub-outlines in one prism) with its warnings and errors, and the cubic spline segments. */
#include <math.h>
#include <string.h>
#include "eval/bld.h"
#include "render/sweep.h"

#define PR_EPS 1.0e-10          /* POV-Ray's EPSILON: two points are the same point */
#define PR_MAX_POINTS 10000000  /* a sanity bound on the announced count */

typedef struct Pt { double x, y; } Pt;

static int same(Pt a, Pt b)
{
    return fabs(a.x - b.x) < PR_EPS && fabs(a.y - b.y) < PR_EPS;
}

/* One point: a 2-D vector, or a float f meaning <f, f> (as POV-Ray's UV vectors). */
static Pt read_point(Ev *ev, EvCursor *c, int i, int n)
{
    const Ast *a = ev_next(ev, c);
    if (!a || !ev_is_expr(a))
        ev_error(ev, a ? a->span : c->block, "prism: %d points announced but only %d given", n, i);
    Value v;
    ev_eval(ev, a, &v);
    Pt p;
    if (v.kind == V_FLOAT) {
        p.x = p.y = v.u.f;
    } else if (v.kind == V_VECTOR && v.n == 2) {
        p.x = v.u.v[0];
        p.y = v.u.v[1];
    } else if (v.kind == V_VECTOR) {
        ev_error(ev, a->span, "prism point %d: expected a 2-D vector <x, z>, not a %d-component "
                 "vector", i + 1, v.n);
    } else {
        ev_error(ev, a->span, "prism point %d: expected a 2-D vector <x, z>, not a %s", i + 1,
                 ev_kind_name(v.kind));
    }
    if (!isfinite(p.x) || !isfinite(p.y))
        ev_error(ev, a->span, "prism point %d is not finite (NaN or infinity)", i + 1);
    return p;
}

/* POV-Ray's closing rule: whether every outline ends on its first point. For linear splines
 * *first gets the first point of the last outline (the point that closes it). */
static int outlines_closed(RgSplineType sp, const Pt *p, int n, Pt *first)
{
    int closed = 0;
    if (sp == RG_SPLINE_BEZIER) {
        /* segments of four points; an outline ends where a segment does not start on the end
         * of the one before, and must end on the first point of its first segment */
        int start = 0;
        for (int i = 4; i < n; i += 4) {
            if (same(p[i], p[i - 1]))
                continue;
            if (!same(p[i - 1], p[start]))
                return 0;
            start = i;
        }
        return same(p[n - 1], p[start]);
    }
    int i = sp == RG_SPLINE_LINEAR ? 1 : 2;
    int skip = sp == RG_SPLINE_LINEAR ? 1 : sp == RG_SPLINE_QUADRATIC ? 2 : 3;
    Pt f = p[i - 1];
    for (; i < n; i++) {
        closed = 0;
        if (same(f, p[i])) {
            i += skip;           /* the next outline starts after its leading control points */
            if (i < n) f = p[i];
            closed = 1;
        }
    }
    *first = f;
    return closed;
}

static double horner(const double c[4], double t)
{
    return ((c[0] * t + c[1]) * t + c[2]) * t + c[3];
}

/* The extrema of u(t) inside [0, 1] widen the box of a quadratic or cubic segment. */
static void widen(const double c[4], double *lo, double *hi)
{
    double a = 3.0 * c[0], b = 2.0 * c[1], k = c[2], r[2];
    int m = 0;
    if (fabs(a) >= 1e-10) {
        double d = b * b - 4.0 * a * k;
        if (d >= 0.0) {
            d = sqrt(d);
            r[m++] = (-b + d) / (2.0 * a);
            r[m++] = (-b - d) / (2.0 * a);
        }
    } else if (fabs(b) >= 1e-10) {
        r[m++] = -k / b;
    }
    for (int i = 0; i < m; i++)
        if (r[i] >= 0.0 && r[i] <= 1.0) {
            double x = horner(c, r[i]);
            *lo = fmin(*lo, x);
            *hi = fmax(*hi, x);
        }
}

/* Segment i of the spline through points q[0..3] (as many as the spline uses). */
static void make_seg(RgSplineType sp, const Pt *q, RgSweepSeg *s)
{
    for (int k = 0; k < 2; k++) {
        double p0 = k ? q[0].y : q[0].x, p1 = k ? q[1].y : q[1].x;
        double p2 = sp == RG_SPLINE_LINEAR ? 0 : k ? q[2].y : q[2].x;
        double p3 = sp == RG_SPLINE_LINEAR || sp == RG_SPLINE_QUADRATIC ? 0 : k ? q[3].y : q[3].x;
        double *c = k ? s->b : s->a, lo, hi;
        switch (sp) {
        case RG_SPLINE_LINEAR:          /* p0 -> p1 */
            c[0] = 0; c[1] = 0; c[2] = p1 - p0; c[3] = p0;
            lo = fmin(p0, p1); hi = fmax(p0, p1);
            break;
        case RG_SPLINE_QUADRATIC:       /* p1 -> p2, p0 shapes the start */
            c[0] = 0; c[1] = 0.5 * p0 - p1 + 0.5 * p2; c[2] = 0.5 * (p2 - p0); c[3] = p1;
            lo = fmin(p1, p2); hi = fmax(p1, p2);
            widen(c, &lo, &hi);
            break;
        case RG_SPLINE_CUBIC:           /* Catmull-Rom p1 -> p2 */
            c[0] = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3;
            c[1] = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3;
            c[2] = 0.5 * (p2 - p0);
            c[3] = p1;
            lo = fmin(p1, p2); hi = fmax(p1, p2);
            widen(c, &lo, &hi);
            break;
        default:                        /* Bezier, parameter running from p3 (t = 0) to p0 */
            c[0] = p0 - 3.0 * p1 + 3.0 * p2 - p3;
            c[1] = 3.0 * p1 - 6.0 * p2 + 3.0 * p3;
            c[2] = 3.0 * p2 - 3.0 * p3;
            c[3] = p3;
            lo = fmin(fmin(p0, p1), fmin(p2, p3)); hi = fmax(fmax(p0, p1), fmax(p2, p3));
            break;
        }
        s->lo[k] = lo;
        s->hi[k] = hi;
    }
}

/* The segments of the outlines (POV-Ray's Compute_Prism walk): returns the count. */
static int segments(Ev *ev, const Ast *block, RgSplineType sp, const Pt *p, int n, RgSweepSeg *out)
{
    int need = sp == RG_SPLINE_LINEAR ? 1 : sp == RG_SPLINE_QUADRATIC ? 2 : 3;
    int ns = 0;
    Pt first = sp == RG_SPLINE_LINEAR || sp == RG_SPLINE_BEZIER ? p[0] : p[1];
    for (int i = 0; i < n - 1; i++) {
        if (i + need >= n)
            ev_error(ev, block->span, sp == RG_SPLINE_BEZIER
                     ? "Too few points in prism. Prism not closed? Control points missing?"
                     : "Too few points in prism.");
        make_seg(sp, p + i, &out[ns++]);
        switch (sp) {
        case RG_SPLINE_LINEAR:
            if (same(p[i + 1], first)) {
                i++;
                if (i + 1 < n) first = p[i + 1];
            }
            break;
        case RG_SPLINE_QUADRATIC:
            if (same(p[i + 2], first)) {
                i += 2;
                if (i + 2 < n) first = p[i + 2];
            }
            break;
        case RG_SPLINE_CUBIC:
            if (same(p[i + 2], first)) {
                i += 3;
                if (i + 2 < n) first = p[i + 2];
            }
            break;
        default:
            i += 3;
            break;
        }
    }
    return ns;
}

static int is_prism_kw(int op)
{
    return op == K_linear_spline || op == K_quadratic_spline || op == K_cubic_spline
        || op == K_bezier_spline || op == K_linear_sweep || op == K_conic_sweep;
}

/* prism { [SPLINE] [SWEEP] H1, H2, N, <P1>, ... <PN> [open] }: the caller reads the object
 * modifiers (sturm among them). */
RgObject *bld_prism_shape(Ev *ev, const Ast *block, EvCursor *c)
{
    RgSplineType sp = RG_SPLINE_LINEAR;
    RgSweepType sw = RG_SWEEP_LINEAR;
    const Ast *it;
    while ((it = ev_peek(ev, c)) && it->kind == A_KW && is_prism_kw(it->op)) {
        ev_next(ev, c);
        switch (it->op) {
        case K_linear_spline: sp = RG_SPLINE_LINEAR; break;
        case K_quadratic_spline: sp = RG_SPLINE_QUADRATIC; break;
        case K_cubic_spline: sp = RG_SPLINE_CUBIC; break;
        case K_bezier_spline: sp = RG_SPLINE_BEZIER; break;
        case K_linear_sweep: sw = RG_SWEEP_LINEAR; break;
        default: sw = RG_SWEEP_CONIC; break;
        }
    }
    double h1 = ev_next_float(ev, c);
    if (!isfinite(h1)) ev_error(ev, c->last, "prism height is not finite (NaN or infinity)");
    double h2 = ev_next_float(ev, c);
    if (!isfinite(h2)) ev_error(ev, c->last, "prism height is not finite (NaN or infinity)");
    if (h1 > h2) { double t = h1; h1 = h2; h2 = t; }
    double fn = ev_next_float(ev, c);
    Span ns = c->last;
    if (!(fabs(fn) <= PR_MAX_POINTS))
        ev_error(ev, ns, "prism: invalid number of points %g", fn);
    int n = (int)fn;
    switch (sp) {
    case RG_SPLINE_LINEAR:
        if (n < 3) ev_error(ev, ns, "Prism with linear splines must have at least three points.");
        break;
    case RG_SPLINE_QUADRATIC:
        if (n < 5) ev_error(ev, ns, "Prism with quadratic splines must have at least five points.");
        break;
    case RG_SPLINE_CUBIC:
        if (n < 6) ev_error(ev, ns, "Prism with cubic splines must have at least six points.");
        break;
    default:
        if (n < 4 || (n & 3) != 0)
            ev_error(ev, ns, "Prism with Bezier splines must have four points per segment.");
        break;
    }
    Pt *p = bld_alloc(ev, sizeof *p * ((size_t)n + 1));
    for (int i = 0; i < n; i++)
        p[i] = read_point(ev, c, i, n);
    int open = 0;
    if ((it = ev_peek(ev, c)) && it->kind == A_KW && it->op == K_open) {
        ev_next(ev, c);
        open = 1;
    }
    RgSweep *s = bld_alloc(ev, sizeof *s);
    Pt first = p[0];
    if (!outlines_closed(sp, p, n, &first)) {
        if (sp == RG_SPLINE_LINEAR) {
            p[n++] = first;
            ev_warning(ev, block->span, "Linear prism not closed. Closing it.");
        } else {
            s->degenerate = 1;
            ev_warning(ev, block->span, "Prism not closed. Ignoring it.");
        }
    }
    RgSweepSeg *seg = bld_alloc(ev, sizeof *seg * (size_t)n);
    int nseg = segments(ev, block, sp, p, n, seg);
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    for (int i = 0; i < nseg; i++)
        for (int k = 0; k < 2; k++) {
            lo[k] = fmin(lo[k], seg[i].lo[k]);
            hi[k] = fmax(hi[k], seg[i].hi[k]);
        }
    /* the boxes the ray meets: a conic sweep scales the outline by the height */
    for (int i = -1; i < nseg; i++) {
        const double *l = i < 0 ? lo : seg[i].lo, *h = i < 0 ? hi : seg[i].hi;
        double *sl = i < 0 ? s->slo : seg[i].slo, *sh = i < 0 ? s->shi : seg[i].shi;
        for (int k = 0; k < 2; k++) {
            if (sw == RG_SWEEP_LINEAR) {
                sl[k] = l[k];
                sh[k] = h[k];
            } else {
                double v[4] = {l[k] * h1, l[k] * h2, h[k] * h1, h[k] * h2};
                sl[k] = fmin(fmin(v[0], v[1]), fmin(v[2], v[3]));
                sh[k] = fmax(fmax(v[0], v[1]), fmax(v[2], v[3]));
            }
        }
    }
    double *pts = bld_alloc(ev, sizeof *pts * 2 * (size_t)n);
    for (int i = 0; i < n; i++) { pts[2 * i] = p[i].x; pts[2 * i + 1] = p[i].y; }
    s->spline = sp;
    s->sweep = sw;
    s->h1 = h1;
    s->h2 = h2;
    s->open = open;
    s->nseg = nseg;
    s->seg = seg;
    s->npts = n;
    s->pts = pts;
    memcpy(s->lo, lo, sizeof lo);
    memcpy(s->hi, hi, sizeof hi);

    BldObj *b = bld_alloc(ev, sizeof *b);
    b->o.kind = RG_PRISM;
    b->o.span = block->span;
    if (open) b->o.flags |= RG_OPEN;
    b->o.u.sweep.s = s;
    return &b->o;
}
