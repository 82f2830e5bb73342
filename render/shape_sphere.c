/* shape_sphere.c — the sphere primitive: ray roots, normal, inside, bounds. */
#include "render/shape.h"
#include "render/tolerance.h"

static int sph_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    V3 oc = v3_sub(ro, o->u.sphere.center);
    double a = v3_dot(rd, rd);
    if (a == 0.0)
        return 0;
    double tc = -v3_dot(oc, rd) / a;              /* closest approach */
    V3 pc = v3_madd(oc, rd, tc);                  /* no cancellation: measured at closest point */
    double r = o->u.sphere.radius;
    double h2 = (r * r - v3_dot(pc, pc)) / a;
    if (h2 < 0.0)
        return 0;
    double h = sqrt(h2);
    int n = 0;
    double t0 = tc - h, t1 = tc + h;
    if (t0 > tmin && t0 < tmax) { out[n].t = t0; out[n].sub = 0; n++; }
    if (t1 > tmin && t1 < tmax && h > 0.0) { out[n].t = t1; out[n].sub = 0; n++; }
    return n;
}

static V3 sph_normal(const RgObject *o, V3 p, int sub)
{
    (void)sub;
    V3 n = v3_sub(p, o->u.sphere.center);
    return o->u.sphere.radius < 0 ? v3_neg(n) : n;
}

static bool sph_inside(const RgObject *o, V3 p)
{
    V3 d = v3_sub(p, o->u.sphere.center);
    double r = o->u.sphere.radius;
    return v3_dot(d, d) < r * r;       /* POV: strictly inside */
}

static bool sph_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    double r = fabs(o->u.sphere.radius);
    V3 c = o->u.sphere.center;
    *lo = v3(c.x - r, c.y - r, c.z - r);
    *hi = v3(c.x + r, c.y + r, c.z + r);
    return true;
}

const RtShapeOps rt_shape_sphere = {sph_isect, sph_normal, sph_inside, sph_bounds, TOL_SPHERE};
