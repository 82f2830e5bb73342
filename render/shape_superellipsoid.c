/* shape_superellipsoid.c — superellipsoid { <e, n> }: POV-Ray 3.7's sampled root search along
 * the ray (box and octant-plane samples, secant/bisection, a Newton-like probe), its normal. */
#include "render/shape.h"

/* POV-Ray 3.7 super.cpp's constants. SE_EPS is its EPSILON (parallel planes, inside test). */
#define SE_DEPTH_TOL 1.0e-4     /* smallest depth (also the ops' tolerance) */
#define SE_ZERO_TOL  1.0e-10    /* |f| below this is a root */
#define SE_EPS       1.0e-10
#define SE_BOX       1.01       /* the search box is [-1.01, 1.01]^3 */
#define SE_BOUND     1.0001     /* the bounding box */
#define SE_MAX_ITER  20
#define SE_NPLANES   9
#define SE_MAX_SAMPLES (SE_NPLANES + 2)

/* The planes through the origin that cut the shape into pieces where f is well behaved along
 * a ray: x = +-y, x = +-z, y = +-z and the three coordinate planes (normals, unnormalised). */
static const double se_planes[SE_NPLANES][3] = {
    {1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1},
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}
};

/* x^p for x >= 0, exact products for the integer powers 0..6 (as POV-Ray does; pow else). */
static double se_pow(double x, double p)
{
    if (p >= 0.0 && p <= 6.0 && p == (double)(int)p) {
        double x2 = x * x;
        switch ((int)p) {
        case 0: return 1.0;
        case 1: return x;
        case 2: return x2;
        case 3: return x2 * x;
        case 4: return x2 * x2;
        case 5: return x2 * x2 * x;
        default: return x2 * x2 * x2;
        }
    }
    return pow(x, p);
}

/* (a^p + b^p)^(1/p) for a, b >= 0, with the larger one factored out. */
static double se_g(double a, double b, double p)
{
    double hi = a > b ? a : b, lo = a > b ? b : a;
    if (!(a > b) && b == 0.0)
        return 0.0;
    double g = 1.0 + se_pow(lo / hi, p);
    if (g != 1.0)
        g = se_pow(g, 1.0 / p);
    return g * hi;
}

typedef struct SeShape { double px, pz; } SeShape;    /* 2/e and 2/n */

static SeShape se_shape(const RgObject *o)
{
    SeShape s = {2.0 / o->u.superellipsoid.e, 2.0 / o->u.superellipsoid.n};
    return s;
}

/* f = ((|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n))^(n/2) - 1: negative inside */
static double se_eval(SeShape s, V3 p)
{
    return se_g(se_g(fabs(p.x), fabs(p.y), s.px), fabs(p.z), s.pz) - 1.0;
}

static double se_at(SeShape s, V3 ro, V3 d, double t)
{
    return se_eval(s, v3_madd(ro, d, t));
}

/* The ray (unit d) against the search box, POV-Ray's slab test: false when it misses or the
 * box lies behind the origin. */
static bool se_box(V3 ro, V3 d, double *t1, double *t2)
{
    double o[3] = {ro.x, ro.y, ro.z}, dd[3] = {d.x, d.y, d.z};
    double lo = -HUGE_VAL, hi = HUGE_VAL;
    for (int a = 0; a < 3; a++) {
        if (fabs(dd[a]) > SE_EPS) {
            double ta = (-SE_BOX - o[a]) / dd[a], tb = (SE_BOX - o[a]) / dd[a];
            if (ta > tb) { double x = ta; ta = tb; tb = x; }
            if (ta > lo) lo = ta;
            if (tb < hi) hi = tb;
            if (hi < SE_EPS || lo > hi)
                return false;
        } else if (o[a] < -SE_BOX || o[a] > SE_BOX) {
            return false;
        }
    }
    *t1 = lo;
    *t2 = hi;
    return true;
}

/* Sorted sample depths: t1, t2 and where the ray crosses the cutting planes between them. */
static int se_samples(V3 ro, V3 d, double t1, double t2, double *ts)
{
    int n = 0;
    ts[n++] = t1;
    ts[n++] = t2;
    double pad = SE_EPS * (t2 - t1), lo = t1 - pad, hi = t2 + pad;
    for (int i = 0; i < SE_NPLANES; i++) {
        const double *pl = se_planes[i];
        double dn = d.x * pl[0] + d.y * pl[1] + d.z * pl[2];
        if (fabs(dn) < SE_EPS)
            continue;
        double t = -(ro.x * pl[0] + ro.y * pl[1] + ro.z * pl[2]) / dn;
        if (t >= lo && t <= hi)
            ts[n++] = t;
    }
    for (int i = 1; i < n; i++)             /* insertion sort: at most 11 */
        for (int j = i; j > 0 && ts[j - 1] > ts[j]; j--) {
            double x = ts[j]; ts[j] = ts[j - 1]; ts[j - 1] = x;
        }
    return n;
}

/* The root between depths a (value va) and b (value vb) of opposite signs: a secant step and
 * a bisection step each round, keeping whichever bracket is better (POV-Ray's solve_hit1). */
static double se_solve(SeShape s, V3 ro, V3 d, double a, double va, double b, double vb)
{
    for (int i = 0; i < SE_MAX_ITER; i++) {
        if (fabs(va) < SE_ZERO_TOL)
            return a;
        if (fabs(vb) < SE_ZERO_TOL)
            return b;
        double ts = a + fabs(va) / fabs(vb - va) * (b - a);
        double vs = se_at(s, ro, d, ts);
        double tm = a + 0.5 * (b - a);
        double vm = se_at(s, ro, d, tm);
        if (vs * vm < 0.0) {
            a = ts; va = vs;
            b = tm; vb = vm;
        } else if (fabs(vs) < fabs(vm)) {
            if (va * vs < 0.0) { b = ts; vb = vs; }
            else { a = ts; va = vs; }
        } else {
            if (va * vm < 0.0) { b = tm; vb = vm; }
            else { a = tm; va = vm; }
        }
    }
    return fabs(va) < fabs(vb) ? a : b;
}

/* No sign change between depths t0 (value v0) and t1: march secant steps from t0 to see
 * whether the ray still dips through the surface there (POV-Ray's check_hit2, which keeps t0
 * as the bracket's near end while v0 follows the march). */
static bool se_probe(SeShape s, V3 ro, V3 d, double t0, double v0, double t1, double *t)
{
    double a = t0, b = t0 + 0.0001 * (t1 - t0), maxstep = t1 - t0;
    for (int i = 0; a < t1 && i < SE_MAX_ITER; i++) {
        double v = se_at(s, ro, d, b);
        if (v0 * v < 0.0) {
            *t = se_solve(s, ro, d, t0, v0, b, v);
            return true;
        }
        if (fabs(v) < SE_ZERO_TOL) {
            *t = b;
            return true;
        }
        if ((v0 > 0.0 && v > v0) || (v0 < 0.0 && v < v0) || v == v0)
            return false;                        /* moving away from the surface */
        double step = v * (b - a) / (v - v0);
        if (!(fabs(step) <= maxstep))
            return false;
        v0 = v;
        a = b;
        b -= step;
    }
    return false;
}

/* All roots (nearest first, at most max) with tmin < t < tmax. */
static int se_roots(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out,
                    int max)
{
    double len = v3_len(rd);
    if (!(len > 0.0))
        return 0;
    V3 d = v3_scale(rd, 1.0 / len);
    double t1, t2;
    if (!se_box(ro, d, &t1, &t2) || t2 < SE_DEPTH_TOL)
        return 0;
    if (t1 < SE_DEPTH_TOL)
        t1 = SE_DEPTH_TOL;
    double ts[SE_MAX_SAMPLES];
    int ns = se_samples(ro, d, t1, t2, ts);
    SeShape s = se_shape(o);
    int n = 0;
#define SE_ADD(depth) do {                                           \
        double t_ = (depth) / len;                                   \
        if (t_ > tmin && t_ < tmax) {                                \
            out[n].t = t_; out[n].sub = 0;                           \
            if (++n == max) return n;                                \
        } else if (probing) {                                        \
            return n;                                                \
        }                                                            \
    } while (0)
    bool probing = false;
    double v0 = se_at(s, ro, d, ts[0]);
    if (fabs(v0) < SE_ZERO_TOL)
        SE_ADD(ts[0]);
    for (int i = 1; i < ns; i++) {
        double v1 = se_at(s, ro, d, ts[i]);
        if (fabs(v1) < SE_ZERO_TOL) {
            SE_ADD(ts[i]);
        } else if (v0 * v1 < 0.0) {
            SE_ADD(se_solve(s, ro, d, ts[i - 1], v0, ts[i], v1));
        } else {
            double t;
            if (se_probe(s, ro, d, ts[i - 1], v0, ts[i], &t)) {
                probing = true;             /* POV-Ray stops when a probed root is refused */
                SE_ADD(t);
                probing = false;
            }
        }
        v0 = v1;
    }
#undef SE_ADD
    return n;
}

static int se_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    return se_roots(o, ro, rd, tmin, tmax, out, RT_SH_MAX_ROOTS);
}

static int se_isect_any(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    return se_roots(o, ro, rd, tmin, tmax, out, 1);
}

/* POV-Ray's closed form of the gradient direction at a surface point. */
static V3 se_normal(const RgObject *o, V3 p, int sub)
{
    (void)sub;
    SeShape s = se_shape(o);
    double z2n = 0.0, nx = p.x, ny = p.y, nz = 0.0, r = 0.0;
    if (p.z != 0.0) {
        z2n = se_pow(fabs(p.z), s.pz);
        nz = z2n / p.z;
    }
    if (fabs(p.x) > fabs(p.y)) {
        r = se_pow(fabs(p.y / p.x), s.px);
        nx = (1.0 - z2n) / p.x;
        ny = p.y != 0.0 ? (1.0 - z2n) * r / p.y : 0.0;
    } else if (p.y != 0.0) {
        r = se_pow(fabs(p.x / p.y), s.px);
        nx = p.x != 0.0 ? (1.0 - z2n) * r / p.x : 0.0;
        ny = (1.0 - z2n) / p.y;
    }
    if (nz != 0.0)
        nz *= 1.0 + r;
    V3 n = v3(nx, ny, nz);
    double nn = v3_dot(n, n);
    if (!(nn > 0.0) || !isfinite(nn))     /* the centre, or exponents at their limits */
        return v3(0, 0, p.z >= 0.0 ? 1.0 : -1.0);
    return n;
}

static bool se_inside(const RgObject *o, V3 p)
{
    return se_eval(se_shape(o), p) < SE_EPS;
}

static bool se_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    (void)o;
    *lo = v3(-SE_BOUND, -SE_BOUND, -SE_BOUND);
    *hi = v3(SE_BOUND, SE_BOUND, SE_BOUND);
    return true;
}

const RtShapeOps rt_shape_superellipsoid = {se_isect, se_normal, se_inside, se_bounds,
                                            SE_DEPTH_TOL, se_isect_any};
