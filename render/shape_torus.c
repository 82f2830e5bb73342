/* shape_torus.c — the torus (major radius in the y = 0 plane, minor radius): quartic roots. */
#include "render/shape.h"
#include "render/roots.h"
#include "render/tolerance.h"

static int torus_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    double R = o->u.torus.major, r = o->u.torus.minor;
    double len = v3_len(rd);
    if (len == 0.0)
        return 0;
    V3 d = v3_scale(rd, 1.0 / len);
    /* clip the ray to the bounding sphere first (|p| <= R + r) and solve around its entry
     * point: the quartic is then well scaled (the origin may be far away) */
    double rb = fabs(R) + fabs(r);
    double tc = -v3_dot(ro, d);
    V3 pc = v3_madd(ro, d, tc);
    double h2 = rb * rb - v3_dot(pc, pc);
    if (h2 < 0.0)
        return 0;
    double h = sqrt(h2);
    double s0 = tc - h, s1 = tc + h;           /* unit-direction parameter */
    double lo = d_max(s0, tmin * len), hi = d_min(s1, tmax * len);
    if (!(lo < hi))
        return 0;
    double base = s0 < lo ? lo : s0;
    V3 p0 = v3_madd(ro, d, base);
    /* (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) = 0 along p0 + s d */
    double b = 2.0 * v3_dot(p0, d);
    double c = v3_dot(p0, p0) + R * R - r * r;
    double dxz = d.x * d.x + d.z * d.z, pxz = p0.x * d.x + p0.z * d.z;
    double oxz = p0.x * p0.x + p0.z * p0.z;
    double k = 4.0 * R * R;
    double co[5] = {1.0, 2.0 * b, b * b + 2.0 * c - k * dxz, 2.0 * b * c - 2.0 * k * pxz,
                    c * c - k * oxz};
    double roots[4];
    double eps = 1e-6 * rb;       /* roots right at the bounding sphere survive rounding */
    int nr = rt_solve_poly_sturm(co, 4, lo - base - eps, hi - base + eps, roots);
    int n = 0;
    for (int i = 0; i < nr && n < RT_SH_MAX_ROOTS; i++) {
        double t = (roots[i] + base) / len;
        if (t > tmin && t < tmax) {
            out[n].t = t;
            out[n].sub = 0;
            n++;
        }
    }
    return n;
}

static V3 torus_normal(const RgObject *o, V3 p, int sub)
{
    (void)sub;
    double R = o->u.torus.major;
    double l = sqrt(p.x * p.x + p.z * p.z);
    if (l == 0.0)
        return v3(0, p.y >= 0 ? 1 : -1, 0);
    V3 core = v3(p.x * R / l, 0.0, p.z * R / l);   /* nearest point of the core circle */
    return v3_sub(p, core);
}

static bool torus_inside(const RgObject *o, V3 p)
{
    double R = o->u.torus.major, r = o->u.torus.minor;
    double l = sqrt(p.x * p.x + p.z * p.z) - R;
    return l * l + p.y * p.y <= r * r;     /* POV-Ray: the surface counts as inside */
}

static bool torus_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    double R = fabs(o->u.torus.major), r = fabs(o->u.torus.minor);
    *lo = v3(-(R + r), -r, -(R + r));
    *hi = v3(R + r, r, R + r);
    return true;
}

const RtShapeOps rt_shape_torus = {torus_isect, torus_normal, torus_inside, torus_bounds, TOL_TORUS, NULL};
