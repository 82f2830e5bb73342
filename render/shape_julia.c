/* shape_julia.c — julia_fractal: 4-D quaternion/hypercomplex Julia sets cut by a 3-D slice,
 * marched along the ray as POV-Ray 3.7 does (distance estimate, bisection, its normals). */
#include <stdlib.h>
#include <string.h>
#include "render/shape.h"
#include "render/julia.h"

#define JL_TOL   1.0e-7     /* POV-Ray fractal.cpp's Fractal_Tolerance (march, refinement) */
#define JL_HTOL  1.0e-8     /* hcmplx.cpp's own tolerance (the step estimate) */
#define JL_EPS   1.0e-10    /* POV-Ray's EPSILON (bounding sphere) */
#define JL_STACK 128        /* iterations kept on the C stack; more are allocated */

typedef struct Q4 { double x, y, z, w; } Q4;

/* The orbit z0, z1, ... of one point (z0 the point on the slice). */
typedef struct Orbit { Q4 *z; Q4 buf[JL_STACK + 1]; } Orbit;

static void orbit_init(Orbit *ob, int n)
{
    ob->z = n <= JL_STACK ? ob->buf : malloc(sizeof(Q4) * (size_t)(n + 1));
}

static void orbit_free(Orbit *ob)
{
    if (ob->z != ob->buf)
        free(ob->z);
}

static const char *const func_names[RG_JF__COUNT] = {
    [RG_JF_SQR] = "sqr", [RG_JF_CUBE] = "cube", [RG_JF_RECIPROCAL] = "reciprocal",
    [RG_JF_EXP] = "exp", [RG_JF_LN] = "ln", [RG_JF_SIN] = "sin", [RG_JF_ASIN] = "asin",
    [RG_JF_COS] = "cos", [RG_JF_ACOS] = "acos", [RG_JF_TAN] = "tan", [RG_JF_ATAN] = "atan",
    [RG_JF_SINH] = "sinh", [RG_JF_ASINH] = "asinh", [RG_JF_COSH] = "cosh",
    [RG_JF_ACOSH] = "acosh", [RG_JF_TANH] = "tanh", [RG_JF_ATANH] = "atanh",
    [RG_JF_PWR] = "pwr",
};

const char *rg_julia_func_name(RgJuliaFunc f)
{
    return (unsigned)f < RG_JF__COUNT ? func_names[f] : "?";
}

/* Quaternions: the sphere of radius 1 + |c| (at most 2) holds the set; hypercomplex: 4. */
void rg_julia_setup(RgJulia *j)
{
    double r;
    if (j->algebra == RG_JULIA_QUATERNION) {
        r = 1.0 + sqrt(j->c[0] * j->c[0] + j->c[1] * j->c[1] + j->c[2] * j->c[2]
                       + j->c[3] * j->c[3]) + JL_TOL;
        if (r > 2.0)
            r = 2.0;
        j->exit2 = r * r + JL_TOL;
    } else {
        r = 4.0;
        j->exit2 = 16.0;
    }
    j->radius2 = r * r;
}

/* ---- complex functions (hypercomplex f(z)), with POV-Ray's formulas and branches ------- */

typedef struct Cx { double re, im; } Cx;

static Cx cx(double re, double im) { Cx r = {re, im}; return r; }
static Cx cx_mul(Cx a, Cx b) { return cx(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re); }

static Cx cx_div(Cx a, Cx b, Cx keep)
{
    double m = b.re * b.re + b.im * b.im;
    if (m == 0.0)
        return keep;
    double br = b.re / m, bi = -b.im / m;
    return cx(a.re * br - a.im * bi, a.re * bi + a.im * br);
}

static Cx cx_ln(Cx a) { return cx(log(sqrt(a.re * a.re + a.im * a.im)), atan2(a.im, a.re)); }

static Cx cx_sqrt(Cx a)
{
    if (a.re == 0.0 && a.im == 0.0)
        return cx(0.0, 0.0);
    double m = sqrt(sqrt(a.re * a.re + a.im * a.im)), th = atan2(a.im, a.re) / 2.0;
    return cx(m * cos(th), m * sin(th));
}

static Cx cx_atanh(Cx a)
{
    if (a.re == 0.0)
        return cx(0.0, atan(a.im));
    if (fabs(a.re) == 1.0 && a.im == 0.0)
        return cx(0.0, 0.0);                /* POV-Ray leaves its result unset here */
    if (fabs(a.re) < 1.0 && a.im == 0.0)
        return cx(log((1.0 + a.re) / (1.0 - a.re)) / 2.0, 0.0);
    Cx q = cx_ln(cx_div(cx(1.0 + a.re, a.im), cx(1.0 - a.re, -a.im), cx(0.0, 0.0)));
    return cx(0.5 * q.re, 0.5 * q.im);
}

static Cx cx_fn(const RgJulia *j, Cx a)
{
    switch (j->func) {
    case RG_JF_EXP: {
        double e = exp(a.re);
        return cx(e * cos(a.im), e * sin(a.im));
    }
    case RG_JF_LN:
        return cx_ln(a);
    case RG_JF_SIN:
        return cx(sin(a.re) * cosh(a.im), cos(a.re) * sinh(a.im));
    case RG_JF_SINH:
        return cx(sinh(a.re) * cos(a.im), cosh(a.re) * sin(a.im));
    case RG_JF_COS:
        return cx(cos(a.re) * cosh(a.im), -sin(a.re) * sinh(a.im));
    case RG_JF_COSH:
        return cx(cosh(a.re) * cos(a.im), sinh(a.re) * sin(a.im));
    case RG_JF_ASIN: {          /* -i ln(i a + sqrt(1 - a^2)) */
        Cx s = cx_mul(a, a);
        s = cx_sqrt(cx(1.0 - s.re, -s.im));
        Cx l = cx_ln(cx(s.re - a.im, s.im + a.re));
        return cx(l.im, -l.re);
    }
    case RG_JF_ACOS: {          /* -i ln(a + sqrt(a^2 - 1)) */
        Cx s = cx_mul(a, a);
        s = cx_sqrt(cx(s.re - 1.0, s.im));
        Cx l = cx_ln(cx(s.re + a.re, s.im + a.im));
        return cx(l.im, -l.re);
    }
    case RG_JF_ASINH: {         /* ln(a + sqrt(a^2 + 1)) */
        Cx s = cx_mul(a, a);
        s = cx_sqrt(cx(s.re + 1.0, s.im));
        return cx_ln(cx(s.re + a.re, s.im + a.im));
    }
    case RG_JF_ACOSH: {         /* ln(a + sqrt(a^2 - 1)) */
        Cx s = cx_mul(a, a);
        s = cx_sqrt(cx(s.re - 1.0, s.im));
        return cx_ln(cx(a.re + s.re, a.im + s.im));
    }
    case RG_JF_ATANH:
        return cx_atanh(a);
    case RG_JF_ATAN:            /* i/2 ln((1 - i a) / (1 + i a)), POV-Ray's special cases */
        if (a.re == 0.0 && a.im == 0.0)
            return cx(0.0, 0.0);
        if (a.im == 0.0)
            return cx(atan(a.re), 0.0);
        if (a.re == 0.0) {
            Cx h = cx_atanh(cx(a.im, 0.0));
            return cx(-h.im, h.re);
        } else {
            Cx ia = cx(-a.im, a.re);
            Cx q = cx_ln(cx_div(cx(1.0 - ia.re, -ia.im), cx(1.0 + ia.re, ia.im), cx(0.0, 0.0)));
            return cx(-0.5 * q.im, 0.5 * q.re);
        }
    case RG_JF_TAN: {
        double x = 2.0 * a.re, y = 2.0 * a.im, d = cos(x) + cosh(y);
        return d == 0.0 ? cx(0.0, 0.0) : cx(sin(x) / d, sinh(y) / d);
    }
    case RG_JF_TANH: {
        double x = 2.0 * a.re, y = 2.0 * a.im, d = cosh(x) + cos(y);
        return d == 0.0 ? cx(0.0, 0.0) : cx(sinh(x) / d, sin(y) / d);
    }
    case RG_JF_PWR: {           /* exp(ln(a) * exponent) */
        if (a.re == 0.0 && a.im == 0.0)
            return cx(0.0, 0.0);
        Cx t = cx_mul(cx_ln(a), cx(j->pwr[0], j->pwr[1]));
        double e = t.re < -690.0 ? 0.0 : exp(t.re);
        return cx(e * cos(t.im), e * sin(t.im));
    }
    default:
        return a;
    }
}

/* ---- hypercomplex arithmetic ------------------------------------------------------------ */

static Q4 h_mul(Q4 a, Q4 b)
{
    Q4 r = {a.x * b.x - a.y * b.y - a.z * b.z + a.w * b.w,
            a.y * b.x + a.x * b.y - a.w * b.z - a.z * b.w,
            a.z * b.x - a.w * b.y + a.x * b.z - a.y * b.w,
            a.w * b.x + a.z * b.y + a.y * b.z + a.x * b.w};
    return r;
}

static Q4 h_sqr(Q4 a)
{
    Q4 r = {a.x * a.x - a.y * a.y - a.z * a.z + a.w * a.w, 2.0 * (a.x * a.y - a.z * a.w),
            2.0 * (a.z * a.x - a.w * a.y), 2.0 * (a.w * a.x + a.z * a.y)};
    return r;
}

/* 1/a; keeps *r (POV-Ray leaves it) when a has no inverse. */
static void h_recip(Q4 a, Q4 *r)
{
    double det = ((a.x - a.w) * (a.x - a.w) + (a.y + a.z) * (a.y + a.z))
               * ((a.x + a.w) * (a.x + a.w) + (a.y - a.z) * (a.y - a.z));
    if (det == 0.0)
        return;
    double m = a.x * a.x + a.y * a.y + a.z * a.z + a.w * a.w, k = a.x * a.w - a.y * a.z;
    r->x = (a.x * m - 2.0 * a.w * k) / det;
    r->y = (-a.y * m - 2.0 * a.z * k) / det;
    r->z = (-a.z * m - 2.0 * a.y * k) / det;
    r->w = (a.w * m - 2.0 * a.x * k) / det;
}

/* f applied to both halves of the duplex form (x - w, y + z), (x + w, y - z). */
static Q4 h_fn(const RgJulia *j, Q4 a)
{
    Cx p = cx_fn(j, cx(a.x - a.w, a.y + a.z)), q = cx_fn(j, cx(a.x + a.w, a.y - a.z));
    Q4 r = {0.5 * (p.re + q.re), 0.5 * (p.im + q.im), 0.5 * (p.im - q.im), 0.5 * (q.re - p.re)};
    return r;
}

static double q_norm2(Q4 a) { return a.x * a.x + a.y * a.y + a.z * a.z + a.w * a.w; }

/* |z|^2 summed in the order POV-Ray's bailout test of each case sums it. */
static double bail_norm2(const RgJulia *j, Q4 a)
{
    if (j->algebra == RG_JULIA_QUATERNION)
        return (a.y * a.y + a.z * a.z + a.w * a.w) + a.x * a.x;
    if (j->func == RG_JF_SQR)
        return (a.x * a.x + a.w * a.w) + (a.y * a.y + a.z * a.z);
    return q_norm2(a);
}

/* The 4-D start of a 3-D point: w from the slice plane. */
static Q4 slice_point(const RgJulia *j, double x, double y, double z)
{
    Q4 r = {x, y, z, (j->slice_dist - j->slice[0] * x - j->slice[1] * y - j->slice[2] * z)
                     / j->slice[3]};
    return r;
}

/* One step z -> f(z) + c (hypercomplex); prev keeps POV-Ray's stale value for 1/0. */
static Q4 h_step(const RgJulia *j, Q4 a, Q4 *prev)
{
    Q4 r;
    switch (j->func) {
    case RG_JF_SQR: case RG_JF_CUBE:
        r = h_sqr(a);
        break;
    case RG_JF_RECIPROCAL:
        h_recip(a, prev);
        r = *prev;
        break;
    default:
        r = h_fn(j, a);
        break;
    }
    r.x += j->c[0]; r.y += j->c[1]; r.z += j->c[2]; r.w += j->c[3];
    return r;
}

static Q4 q_step(const RgJulia *j, Q4 a)
{
    double d = a.y * a.y + a.z * a.z + a.w * a.w, x2 = a.x * a.x;
    Q4 r;
    if (j->func == RG_JF_CUBE) {
        double k = 3.0 * x2 - d;
        r.x = a.x * (x2 - 3.0 * d) + j->c[0];
        r.y = a.y * k + j->c[1];
        r.z = a.z * k + j->c[2];
        r.w = a.w * k + j->c[3];
    } else {
        double x2a = 2.0 * a.x;
        r.x = x2 - d + j->c[0];
        r.y = x2a * a.y + j->c[1];
        r.z = x2a * a.z + j->c[2];
        r.w = x2a * a.w + j->c[3];
    }
    return r;
}

/* Iterates from z[0] (already set); returns 0 when the orbit stays bounded for max_iter
 * steps, else the step i (1..max_iter) at which |z[i-1]|^2 exceeded the bailout (z[0..i-1]
 * are then valid). */
static int orbit(const RgJulia *j, Q4 *z)
{
    int n = j->max_iter;
    double e2 = j->exit2;
    const double *c = j->c;
    if (j->algebra == RG_JULIA_QUATERNION && j->func == RG_JF_SQR) {    /* the hot cases, */
        for (int i = 1; i <= n; i++) {                                  /* written out */
            Q4 a = z[i - 1];
            double d = a.y * a.y + a.z * a.z + a.w * a.w, x2 = a.x * a.x, x2a = 2.0 * a.x;
            if (d + x2 > e2)
                return i;
            z[i].x = x2 - d + c[0];
            z[i].y = x2a * a.y + c[1];
            z[i].z = x2a * a.z + c[2];
            z[i].w = x2a * a.w + c[3];
        }
        return 0;
    }
    if (j->algebra == RG_JULIA_HYPERCOMPLEX && (j->func == RG_JF_SQR || j->func == RG_JF_CUBE)) {
        for (int i = 1; i <= n; i++) {
            Q4 a = z[i - 1];
            if (bail_norm2(j, a) > e2)
                return i;
            Q4 r = h_sqr(a);
            z[i].x = r.x + c[0];
            z[i].y = r.y + c[1];
            z[i].z = r.z + c[2];
            z[i].w = r.w + c[3];
        }
        return 0;
    }
    Q4 prev = {0.0, 0.0, 0.0, 0.0};
    for (int i = 1; i <= n; i++) {
        if (bail_norm2(j, z[i - 1]) > e2)
            return i;
        z[i] = j->algebra == RG_JULIA_QUATERNION ? q_step(j, z[i - 1]) : h_step(j, z[i - 1], &prev);
    }
    return 0;
}

/* Membership of a 3-D point. POV-Ray's plain (non-estimating) iteration for the hypercomplex
 * functions starts from z = y (its slip), and so does prt; the estimating one does not. */
static bool member(const RgJulia *j, V3 p, Q4 *z)
{
    bool slip = j->algebra == RG_JULIA_HYPERCOMPLEX && j->func >= RG_JF_EXP;
    z[0] = slice_point(j, p.x, p.y, slip ? p.y : p.z);
    return orbit(j, z) == 0;
}

/* ---- normals (the gradient of |z_n|^2 through the orbit, POV-Ray's per-case forms) ----- */

static V3 q_normal(const RgJulia *j, int n, const Q4 *z)
{
    double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    for (int i = 1; i <= n; i++) {
        Q4 a = z[i - 1];
        double s = a.y * a.y + a.z * a.z + a.w * a.w, x2 = a.x * a.x;
        for (int r = 0; r < 3; r++) {
            double *v = m[r];
            if (j->func == RG_JF_CUBE) {
                double p = 2.0 * (v[1] * a.y + v[2] * a.z + v[3] * a.w);
                double p2 = 6.0 * a.x * v[0] - p, k = 3.0 * x2 - s;
                v[0] = (v[0] * (x2 - s) - a.x * p) * 3.0;
                v[1] = v[1] * k + a.y * p2;
                v[2] = v[2] * k + a.z * p2;
                v[3] = v[3] * k + a.w * p2;
            } else {
                double t = v[0] * a.x - v[1] * a.y - v[2] * a.z - v[3] * a.w;
                v[1] = v[0] * a.y + a.x * v[1];
                v[2] = v[0] * a.z + a.x * v[2];
                v[3] = v[0] * a.w + a.x * v[3];
                v[0] = t;
            }
        }
    }
    Q4 e = z[n];
    return v3(m[0][0] * e.x + m[0][1] * e.y + m[0][2] * e.z + m[0][3] * e.w,
              m[1][0] * e.x + m[1][1] * e.y + m[1][2] * e.z + m[1][3] * e.w,
              m[2][0] * e.x + m[2][1] * e.y + m[2][2] * e.z + m[2][3] * e.w);
}

static V3 h_normal(const RgJulia *j, int n, const Q4 *z)
{
    Q4 d = z[0], prev = {0.0, 0.0, 0.0, 0.0};
    double scale = 2.0;
    for (int i = 1; i < n; i++) {
        switch (j->func) {
        case RG_JF_SQR: case RG_JF_CUBE:
            d = h_mul(z[i], d);
            scale *= 2.0;
            break;
        case RG_JF_RECIPROCAL: {
            h_recip(z[i], &prev);
            Q4 s = h_sqr(prev), ns = {-s.x, -s.y, -s.z, -s.w};
            d = h_mul(d, ns);
            break;
        }
        default:
            d = h_mul(h_fn(j, z[i]), d);
            break;
        }
    }
    if (j->func != RG_JF_SQR)
        scale = 1.0;
    Q4 e = {z[n].x * scale, z[n].y * scale, z[n].z * scale, z[n].w * scale};
    return v3(d.x * e.x + d.y * e.y + d.z * e.z + d.w * e.w,
              -d.y * e.x + d.x * e.y - d.w * e.z + d.z * e.w,
              -d.z * e.x - d.w * e.y + d.x * e.z + d.y * e.w);
}

static V3 orbit_normal(const RgJulia *j, int n, const Q4 *z)
{
    return j->algebra == RG_JULIA_QUATERNION ? q_normal(j, n, z) : h_normal(j, n, z);
}

/* Membership with the step to take along unit dir: POV-Ray's distance estimate for
 * quaternions, its gradient estimate for hypercomplex sets, 1/precision inside. */
static bool member_step(const RgJulia *j, V3 p, V3 dir, double *step, Q4 *z)
{
    double prec = 1.0 / j->precision;
    z[0] = slice_point(j, p.x, p.y, p.z);
    int i = orbit(j, z);
    *step = prec;
    if (i == 0)
        return true;
    double f = bail_norm2(j, z[i - 1]);
    if (j->algebra == RG_JULIA_QUATERNION) {
        Q4 d = z[0];                        /* dz_i/dz_0 up to the power factor */
        double pw = j->func == RG_JF_CUBE ? 1.0 / 3.0 : 0.5;
        for (int k = 1; k < i; k++) {
            Q4 a = z[k];
            Q4 r = {a.x * d.x - a.y * d.y - a.z * d.z - a.w * d.w,
                    a.x * d.y + a.y * d.x + a.z * d.w - a.w * d.z,
                    a.x * d.z + a.z * d.x + a.w * d.y - a.y * d.w,
                    a.x * d.w + a.w * d.x + a.y * d.z - a.z * d.y};
            d = r;
            pw /= j->func == RG_JF_CUBE ? 3.0 : 2.0;
        }
        *step = pw * sqrt(f / q_norm2(d)) * log(f);
        return false;
    }
    V3 g = h_normal(j, i - 1, z);
    double s = v3_dot(g, dir);
    if (s < -JL_HTOL) {
        s = -2.0 * s;
        if (f > prec * s && f < 30.0 * prec * s)
            *step = f / s;
    }
    return false;
}

/* ---- the march ---------------------------------------------------------------------------- */

typedef struct March {
    const RgJulia *j;
    V3 o, d;        /* origin and unit direction (object space) */
    Q4 *z;          /* the one orbit buffer of the whole march (POV-Ray's iteration stack) */
    V3 *norms;      /* NULL, or where each hit's normal goes (taken from z as POV-Ray does) */
} March;

static bool slips(const RgJulia *j)
{
    return j->algebra == RG_JULIA_HYPERCOMPLEX && j->func >= RG_JF_EXP;
}

/* Crossings of the set's surface along the ray as POV-Ray 3.7 finds them: from the bounding
 * sphere's entry, steps of the estimate (at least 1/precision) until membership changes,
 * then bisection to JL_TOL; each hit is the last point inside. Depths are along the unit
 * direction; at most max hits within [.., dmax] are kept, those <= dmin skipped. */
static int march(const March *m, double dmin, double dmax, double *hits, int max)
{
    const RgJulia *j = m->j;
    double prec = 1.0 / j->precision;
    V3 oc = v3_neg(m->o);
    double ocs = v3_dot(oc, oc), tca = v3_dot(oc, m->d);
    if (ocs >= j->radius2 && tca < JL_EPS)
        return 0;
    double h2 = j->radius2 - ocs + tca * tca;
    if (!(h2 > JL_EPS))
        return 0;
    double h = sqrt(h2), depth = tca - h, end = tca + h;
    if (end > dmax)
        end = dmax;
    if (end < JL_TOL)
        return 0;
    if (depth < JL_TOL)
        depth = JL_TOL;
    V3 p = v3_madd(m->o, m->d, depth);
    double step, step_next = 0.0;
    bool cur = member_step(j, p, m->d, &step, m->z), next = cur;
    if (cur) {                           /* starting inside: one nudge first */
        p = v3_madd(p, m->d, 2.0 * JL_TOL);
        depth += 2.0 * JL_TOL;
        if (depth > end)
            return 0;
        cur = member_step(j, p, m->d, &step, m->z);
    }
    int n = 0;
    while (depth < end && n < max) {
        V3 ip;
        double a;                        /* depth of ip */
        for (;;) {
            if (step < prec)
                step = prec;
            if (depth + step > end)
                return n;
            ip = p;
            a = depth;
            p = v3_madd(p, m->d, step);
            depth += step;
            next = member_step(j, p, m->d, &step_next, m->z);
            if (next != cur)
                break;
            step = step_next;
        }
        /* bisect [a, a + step] to the last point with the old membership */
        double dist = step;
        while (dist > JL_TOL) {
            dist *= 0.5;
            V3 mid = v3_madd(ip, m->d, dist);
            if (member(j, mid, m->z) == cur) {
                ip = mid;
                a += dist;
                if (a > end)
                    return n;
            }
        }
        if (!cur) {                      /* entering: the hit is the first point inside */
            a += dist;
            ip = v3_madd(ip, m->d, dist);
        }
        if (a > dmin) {
            if (m->norms) {              /* the orbit of ip over what the march left in z */
                member(j, ip, m->z);
                m->norms[n] = orbit_normal(j, j->max_iter, m->z);
            }
            hits[n++] = a;
        }
        cur = next;
        step = step_next;
    }
    return n;
}

static const RgJulia *jl(const RgObject *o) { return o->u.julia.j; }

/* With the hypercomplex functions POV-Ray's last point inside may be outside by its own
 * (slipped) iteration test, and its normal then reads what earlier iterations of the march
 * left in the stack. The march computes those normals; normal() finds them here by the exact
 * hit point (per thread; a point not found gets the normal of its own orbit). */
#define JL_CACHE 32
typedef struct JlNorm { const RgObject *o; V3 p, n; } JlNorm;
static _Thread_local JlNorm jl_cache[JL_CACHE];
static _Thread_local unsigned jl_cache_next;

static void cache_put(const RgObject *o, V3 p, V3 n)
{
    JlNorm *e = &jl_cache[jl_cache_next++ % JL_CACHE];
    e->o = o;
    e->p = p;
    e->n = n;
}

static bool cache_get(const RgObject *o, V3 p, V3 *n)
{
    for (int i = 0; i < JL_CACHE; i++) {
        const JlNorm *e = &jl_cache[i];
        if (e->o == o && e->p.x == p.x && e->p.y == p.y && e->p.z == p.z) {
            *n = e->n;
            return true;
        }
    }
    return false;
}

static int jl_find(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out, int max)
{
    double len2 = v3_dot(rd, rd);
    if (!(len2 > 0.0))
        return 0;
    double len = sqrt(len2);
    const RgJulia *j = jl(o);
    Orbit ob;
    orbit_init(&ob, j->max_iter);
    if (!ob.z)
        return 0;
    V3 norms[RT_SH_MAX_ROOTS];
    bool slip = slips(j);
    if (slip)                            /* deterministic leftovers (POV-Ray: earlier rays') */
        memset(ob.z, 0, sizeof(Q4) * (size_t)(j->max_iter + 1));
    March m = {j, ro, len2 == 1.0 ? rd : v3_scale(rd, 1.0 / len), ob.z, slip ? norms : NULL};
    double hits[RT_SH_MAX_ROOTS];
    int n = march(&m, tmin * len, tmax * len, hits, max);
    orbit_free(&ob);
    int k = 0;
    for (int i = 0; i < n; i++) {
        double t = hits[i] / len;
        if (t > tmin && t < tmax) {
            out[k].t = t;
            out[k].sub = 0;
            if (slip)
                cache_put(o, v3_madd(ro, rd, t), norms[i]);
            k++;
        }
    }
    return k;
}

/* POV-Ray reports every crossing of a CSG child, but only the first crossing of any other
 * julia_fractal: a ray leaving its surface (reflected, shadow) then meets only that exit,
 * which the depth tolerance drops, and so never sees the set again. */
static int jl_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    if (o->flags & RG_CSG_CHILD)
        return jl_find(o, ro, rd, tmin, tmax, out, RT_SH_MAX_ROOTS);
    return jl_find(o, ro, rd, -HUGE_VAL, tmax, out, 1) == 1 && out[0].t > tmin ? 1 : 0;
}

/* The normal from the orbit of the hit point (the last point inside); if rounding put it
 * just outside, from the part of the orbit that exists. */
static V3 jl_normal(const RgObject *o, V3 p, int sub)
{
    (void)sub;
    const RgJulia *j = jl(o);
    V3 cn;
    if (slips(j) && cache_get(o, p, &cn) && v3_dot(cn, cn) > 0.0 && isfinite(cn.x + cn.y + cn.z))
        return cn;
    Orbit ob;
    orbit_init(&ob, j->max_iter);
    if (!ob.z)
        return v3(0.0, 1.0, 0.0);
    bool slip = j->algebra == RG_JULIA_HYPERCOMPLEX && j->func >= RG_JF_EXP;
    ob.z[0] = slice_point(j, p.x, p.y, slip ? p.y : p.z);
    int i = orbit(j, ob.z);
    int n = i == 0 ? j->max_iter : i - 1;
    V3 nn = orbit_normal(j, n, ob.z);
    orbit_free(&ob);
    if (!(v3_dot(nn, nn) > 0.0) || !isfinite(nn.x + nn.y + nn.z))
        return v3(0.0, 1.0, 0.0);
    return nn;
}

static bool jl_inside(const RgObject *o, V3 p)
{
    const RgJulia *j = jl(o);
    Orbit ob;
    orbit_init(&ob, j->max_iter);
    if (!ob.z)
        return false;
    bool in = member(j, p, ob.z);
    orbit_free(&ob);
    return in;
}

static bool jl_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    double r = sqrt(jl(o)->radius2);
    *lo = v3(-r, -r, -r);
    *hi = v3(r, r, r);
    return true;
}

const RtShapeOps rt_shape_julia = {jl_isect, jl_normal, jl_inside, jl_bounds, JL_TOL, NULL};
