/* shape_disc.c — the disc (centre, normal, radius, hole radius); flat, inside is behind it. */
#include "render/shape.h"
#include "render/tolerance.h"

static int disc_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    V3 n = v3_norm(o->u.disc.normal);
    double dn = v3_dot(n, rd);
    if (fabs(dn) <= TOL_EPSILON * v3_len(rd))
        return 0;
    V3 q = v3_sub(ro, o->u.disc.center);
    double t = -v3_dot(n, q) / dn;
    if (!(t > tmin && t < tmax))
        return 0;
    V3 p = v3_madd(q, rd, t);
    p = v3_madd(p, n, -v3_dot(p, n));      /* remove the residual off-plane component */
    double r2 = v3_dot(p, p);
    double ro2 = o->u.disc.radius * o->u.disc.radius, ri2 = o->u.disc.hole * o->u.disc.hole;
    if (r2 < ri2 || r2 > ro2)
        return 0;
    out[0].t = t;
    out[0].sub = 0;
    return 1;
}

static V3 disc_normal(const RgObject *o, V3 p, int sub)
{
    (void)p; (void)sub;
    return o->u.disc.normal;
}

/* POV-Ray's disc: inside is the half-space behind the normal (as for a plane). */
static bool disc_inside(const RgObject *o, V3 p)
{
    return v3_dot(o->u.disc.normal, v3_sub(p, o->u.disc.center)) < 0.0;
}

static bool disc_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    V3 a = v3_norm(o->u.disc.normal), c = o->u.disc.center;
    double r = fabs(o->u.disc.radius);
    double ex = r * sqrt(d_max(0.0, 1.0 - a.x * a.x)) + 1e-9 * r;
    double ey = r * sqrt(d_max(0.0, 1.0 - a.y * a.y)) + 1e-9 * r;
    double ez = r * sqrt(d_max(0.0, 1.0 - a.z * a.z)) + 1e-9 * r;
    *lo = v3(c.x - ex, c.y - ey, c.z - ez);
    *hi = v3(c.x + ex, c.y + ey, c.z + ez);
    return true;
}

const RtShapeOps rt_shape_disc = {disc_isect, disc_normal, disc_inside, disc_bounds, TOL_PLANE, NULL};
