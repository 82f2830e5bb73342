/* shape_plane.c — the infinite plane (normal . p = dist; inside is the side opposite the normal). */
#include "render/shape.h"
#include "render/tolerance.h"

static int pl_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    if (!rt_plane_root(o->u.plane.normal, o->u.plane.dist, ro, rd, tmin, tmax, &out[0].t))
        return 0;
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

const RtShapeOps rt_shape_plane = {pl_isect, pl_normal, pl_inside, pl_bounds, TOL_PLANE, NULL};
