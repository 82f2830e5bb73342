/* shape_polygon.c — polygon: a plane region bounded by one or more closed sub-polygons under
 * the even-odd rule (concave outlines and holes); ray roots, normal, bounds. */
#include <math.h>
#include "render/mesh.h"
#include "render/shape.h"

#define POLY_TOL 1.0e-8      /* POV-Ray 3.7 polygon.cpp DEPTH_TOLERANCE */

bool rt_poly_inside2d(const RtPoly *p, double u, double v)
{
    bool in = false;
    for (int k = 0; k < p->nedges; k++) {
        double x0 = p->pt[2 * k][0], y0 = p->pt[2 * k][1];
        double x1 = p->pt[2 * k + 1][0], y1 = p->pt[2 * k + 1][1];
        if ((y0 >= v) != (y1 >= v)) {           /* POV-Ray's tie rule: y >= v is above */
            double x = x0 + (v - y0) * (x1 - x0) / (y1 - y0);
            if (u <= x) in = !in;
        }
    }
    return in;
}

static int poly_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    const RtPoly *p = o->u.poly.p;
    double nd = v3_dot(p->nz, rd);
    if (fabs(nd) < 1e-10) return 0;
    double t = v3_dot(p->nz, v3_sub(p->origin, ro)) / nd;
    if (!(t > tmin && t < tmax)) return 0;
    V3 q = v3_sub(v3_madd(ro, rd, t), p->origin);
    if (!rt_poly_inside2d(p, v3_dot(q, p->ex), v3_dot(q, p->ey))) return 0;
    out[0].t = t;
    out[0].sub = 0;
    return 1;
}

static V3 poly_normal(const RgObject *o, V3 p, int sub)
{
    (void)p; (void)sub;
    return o->u.poly.p->nz;
}

static bool poly_inside(const RgObject *o, V3 p)
{
    (void)o; (void)p;
    return false;
}

static bool poly_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    *lo = o->u.poly.p->lo;
    *hi = o->u.poly.p->hi;
    return true;
}

const RtShapeOps rt_shape_polygon = {poly_isect, poly_normal, poly_inside, poly_bounds, POLY_TOL, NULL};
