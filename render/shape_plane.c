/* shape_plane.c — the infinite plane (normal . p = dist; inside is the side opposite the normal). */
#include "render/shape.h"
#include "render/tolerance.h"

static int pl_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    V3 n = o->u.plane.normal;
    double dn = v3_dot(n, rd);
    /* parallel (POV: |n.d| < EPSILON) when |dn| <= TOL_EPSILON * |n| |rd|. sqrt(x) <= max(x, 1)
     * holds after rounding too, and rounding is monotone: a |dn| above TOL_EPSILON times the
     * product of those bounds is above the exact test's threshold, without the two roots */
    double nn = v3_dot(n, n), dd = v3_dot(rd, rd);
    if (!(fabs(dn) > TOL_EPSILON * ((nn > 1.0 ? nn : 1.0) * (dd > 1.0 ? dd : 1.0)))) {
        double len = sqrt(nn) * sqrt(dd);
        if (fabs(dn) <= TOL_EPSILON * len)
            return 0;
    }
    double t = (o->u.plane.dist - v3_dot(n, ro)) / dn;
    if (!(t > tmin && t < tmax))
        return 0;
    out[0].t = t;
    out[0].sub = 0;
    return 1;
}

static V3 pl_normal(const RgObject *o, V3 p, int sub)
{
    (void)p; (void)sub;
    return o->u.plane.normal;
}

static bool pl_inside(const RgObject *o, V3 p)
{
    /* POV-Ray: n.p - d < EPSILON, so the plane itself counts as inside */
    return v3_dot(o->u.plane.normal, p) - o->u.plane.dist < TOL_EPSILON;
}

static bool pl_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    (void)o;
    *lo = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    *hi = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
    return false;
}

const RtShapeOps rt_shape_plane = {pl_isect, pl_normal, pl_inside, pl_bounds, TOL_PLANE};
