/* shape_sphere.c — the sphere primitive: ray roots, normal, inside, bounds. */
#include "render/shape.h"
#include "render/tolerance.h"

static int sph_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    double t[2];
    int n = rt_sphere_roots(o->u.sphere.center, o->u.sphere.radius, ro, rd, tmin, tmax, t);
    for (int i = 0; i < n; i++) {
        out[i].t = t[i];
        out[i].sub = 0;
    }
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

const RtShapeOps rt_shape_sphere = {sph_isect, sph_normal, sph_inside, sph_bounds, TOL_SPHERE, NULL};
