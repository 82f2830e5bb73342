/* shape_poly.c — polynomial surfaces (quartic, cubic, poly of order 2..6): unbounded, roots by
 * Sturm sequences along the unit ray, normal = gradient, inside = value below a tolerance. */
#include "render/shape.h"
#include "render/roots.h"

#define PS_MAX_ORDER 6     /* render/roots.c solves up to degree 6 */
#define PS_DEPTH_TOL 1.0e-4     /* POV-Ray 3.7 poly.cpp: depth and inside tolerance */
#define PS_INSIDE_TOL 1.0e-4

/* Calls f(i, j, k, m) for each term m of an order-n polynomial in POV-Ray's term order. */
#define PS_FOR_TERMS(n, i, j, k, m)                                   \
    for (int i = (n), m = 0; i >= 0; i--)                             \
        for (int j = (n) - i; j >= 0; j--)                            \
            for (int k = (n) - i - j; k >= 0; k--, m++)

static double ipow(double x, int e)
{
    double r = 1.0;
    while (e-- > 0) r *= x;
    return r;
}

static double ps_eval(const RgObject *o, V3 p)
{
    const double *c = o->u.psurf.c;
    double v = 0.0;
    PS_FOR_TERMS(o->u.psurf.order, i, j, k, m)
        if (c[m] != 0.0)
            v += c[m] * ipow(p.x, i) * ipow(p.y, j) * ipow(p.z, k);
    return v;
}

/* (a + s b)^e as coefficients of s^0..s^e */
static void lin_pow(double a, double b, int e, double *out)
{
    out[0] = 1.0;
    for (int d = 1; d <= e; d++) {
        out[d] = 0.0;
        for (int q = d; q >= 1; q--)
            out[q] = out[q] * a + out[q - 1] * b;
        out[0] *= a;
    }
}

static int ps_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    int n = o->u.psurf.order;
    const double *c = o->u.psurf.c;
    if (n < 1 || n > PS_MAX_ORDER)
        return 0;
    double len = v3_len(rd);
    if (len == 0.0)
        return 0;
    V3 d = v3_scale(rd, 1.0 / len);
    /* px[i][q]: coefficient of s^q in (ro.x + s d.x)^i, same for y, z */
    double px[PS_MAX_ORDER + 1][PS_MAX_ORDER + 1], py[PS_MAX_ORDER + 1][PS_MAX_ORDER + 1],
        pz[PS_MAX_ORDER + 1][PS_MAX_ORDER + 1];
    for (int e = 0; e <= n; e++) {
        lin_pow(ro.x, d.x, e, px[e]);
        lin_pow(ro.y, d.y, e, py[e]);
        lin_pow(ro.z, d.z, e, pz[e]);
    }
    double s[PS_MAX_ORDER + 1] = {0};     /* s[q]: coefficient of s^q */
    PS_FOR_TERMS(n, i, j, k, m) {
        if (c[m] == 0.0)
            continue;
        double xy[2 * PS_MAX_ORDER + 1] = {0};
        for (int a = 0; a <= i; a++)
            for (int b = 0; b <= j; b++)
                xy[a + b] += px[i][a] * py[j][b];
        for (int a = 0; a <= i + j; a++)
            for (int b = 0; b <= k; b++)
                s[a + b] += c[m] * xy[a] * pz[k][b];
    }
    /* drop vanishing leading terms (POV-Ray's limit is 1e-20) */
    int deg = n;
    while (deg > 0 && fabs(s[deg]) < 1e-20)
        deg--;
    if (deg == 0)
        return 0;
    double co[PS_MAX_ORDER + 1];
    double bound = 0.0;
    for (int q = 0; q <= deg; q++) {
        co[q] = s[deg - q];
        if (q > 0)
            bound = d_max(bound, fabs(co[q] / co[0]));
    }
    bound += 1.0;                          /* Cauchy: every root has |s| < bound */
    double lo = d_max(tmin * len, 0.0), hi = d_min(tmax * len, bound);
    if (!(lo < hi))
        return 0;
    double roots[PS_MAX_ORDER];
    /* ascending roots: orders 5 and 6 keep the RT_SH_MAX_ROOTS nearest (exact for first hits,
     * CSG with more crossings than that along one ray loses the far ones) */
    int nr = rt_solve_poly_sturm(co, deg, lo, hi, roots);
    int cnt = 0;
    for (int q = 0; q < nr && cnt < RT_SH_MAX_ROOTS; q++) {
        double t = roots[q] / len;
        if (roots[q] > PS_DEPTH_TOL && t > tmin && t < tmax) {
            out[cnt].t = t;
            out[cnt].sub = 0;
            cnt++;
        }
    }
    return cnt;
}

static V3 ps_normal(const RgObject *o, V3 p, int sub)
{
    (void)sub;
    const double *c = o->u.psurf.c;
    V3 g = v3(0, 0, 0);
    PS_FOR_TERMS(o->u.psurf.order, i, j, k, m) {
        if (c[m] == 0.0)
            continue;
        double xi = ipow(p.x, i), yj = ipow(p.y, j), zk = ipow(p.z, k);
        if (i) g.x += c[m] * i * ipow(p.x, i - 1) * yj * zk;
        if (j) g.y += c[m] * j * xi * ipow(p.y, j - 1) * zk;
        if (k) g.z += c[m] * k * xi * yj * ipow(p.z, k - 1);
    }
    return v3_dot(g, g) > 0 ? g : v3(0, 1, 0);
}

static bool ps_inside(const RgObject *o, V3 p)
{
    return ps_eval(o, p) < PS_INSIDE_TOL;
}

static bool ps_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    (void)o;
    *lo = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    *hi = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
    return false;
}

const RtShapeOps rt_shape_poly = {ps_isect, ps_normal, ps_inside, ps_bounds, 0.0, NULL};
