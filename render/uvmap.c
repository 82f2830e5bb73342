/* uvmap.c — uv coordinates of hits for uv_mapping, as POV-Ray 3.7's UVCoord per shape: sphere, box (4x3 cube net), torus, mesh/mesh2 (rt_). */
#include "render/image_map.h"
#include "render/accel.h"
#include "render/mesh.h"
#include "render/bicubic.h"     /* H41 */

#include <math.h>

/* Sphere: u = angle around y from +x towards +z over 2 pi, v = 0.5 + latitude / pi. */
static void sphere_uv(const RgObject *o, V3 lp, double *u, double *v)
{
    V3 d = v3_sub(lp, o->u.sphere.center);
    double len = v3_len(d);
    if (len == 0.0)
        return;
    double x = d.x / len, y = d.y / len, z = d.z / len;
    *v = 0.5 + asin(y) / M_PI;
    double l2 = x * x + z * z;
    double th = 0.0;
    if (l2 > 1.0e-10)
        th = rt_xz_angle(x, z, sqrt(l2)) / (2.0 * M_PI);
    *u = th;
}

/* Box: POV-Ray's cube net, four faces across the middle row (-x, +z, +x, -z from u = 0),
 * -y below and +y above the +z face. face: 0..5 = -x,+x,-y,+y,-z,+z (shape_box.c's sub). */
static void box_uv(const RgObject *o, int face, V3 lp, double *u, double *v)
{
    V3 lo = o->u.box.lo, hi = o->u.box.hi;
    V3 d = v3_sub(hi, lo);
    V3 p = v3(d.x != 0 ? (lp.x - lo.x) / d.x : 0, d.y != 0 ? (lp.y - lo.y) / d.y : 0,
              d.z != 0 ? (lp.z - lo.z) / d.z : 0);
    if (face < 0 || face > 5) {     /* not reported: the face nearest to the point */
        double best = HUGE_VAL;
        const double dist[6] = {fabs(lp.x - lo.x), fabs(lp.x - hi.x), fabs(lp.y - lo.y),
                                fabs(lp.y - hi.y), fabs(lp.z - lo.z), fabs(lp.z - hi.z)};
        for (int i = 0; i < 6; i++)
            if (dist[i] < best) {
                best = dist[i];
                face = i;
            }
    }
    switch (face) {
    case 0: *u = p.z / 4.0;             *v = 1.0 / 3.0 + p.y / 3.0; break;
    case 1: *u = 3.0 / 4.0 - p.z / 4.0; *v = 1.0 / 3.0 + p.y / 3.0; break;
    case 2: *u = 1.0 / 4.0 + p.x / 4.0; *v = p.z / 3.0; break;
    case 3: *u = 1.0 / 4.0 + p.x / 4.0; *v = 1.0 - p.z / 3.0; break;
    case 4: *u = 1.0 - p.x / 4.0;       *v = 1.0 / 3.0 + p.y / 3.0; break;
    default: *u = 1.0 / 4.0 + p.x / 4.0; *v = 1.0 / 3.0 + p.y / 3.0; break;
    }
}

/* Torus (in the y = 0 plane): u around the major radius, v around the minor one. */
static void torus_uv(const RgObject *o, V3 lp, double *u, double *v)
{
    double x = lp.x, y = lp.y, z = lp.z;
    *u = 1.0 - (atan2(z, x) + M_PI) / (2.0 * M_PI);
    double len = sqrt(x * x + z * z) - o->u.torus.major;
    *v = (atan2(y, len) + M_PI) / (2.0 * M_PI);
}

bool rt_object_uv(const RgObject *o, int sub, V3 lp, double *u, double *v)
{
    *u = *v = 0.0;
    if (!o)
        return false;
    switch (o->kind) {
    case RG_SPHERE: sphere_uv(o, lp, u, v); return true;
    case RG_BOX: box_uv(o, sub, lp, u, v); return true;
    case RG_TORUS: torus_uv(o, lp, u, v); return true;
    case RG_BICUBIC: rt_bicubic_uv(o->u.bicubic.p, sub, lp, u, v); return true;   /* H41 */
#ifdef PRT_WITH_MESH
    case RG_MESH: return rt_mesh_uv(o, sub, lp, u, v);
#endif
    default: return false;
    }
}

bool rt_hit_uv(const void *hitp, double *u, double *v)
{
    const RtHit *hit = hitp;
    *u = *v = 0.0;
    if (!hit || !hit->obj)
        return false;
    /* the hit point in the primitive's own space, as the geometry found it (also for a leaf
     * inside a transformed CSG) */
    V3 lp = hit->lp;
    if (rt_object_uv(hit->obj, hit->sub, lp, u, v))
        return true;
    /* Shapes without a uv mapping (plane, cylinder, cone, disc, quadric, triangles, polygon):
     * POV-Ray's ObjectBase::UVCoord, the world-space hit point's x and y (measured: a plane
     * with uv_mapping checker shows stripes across world x). */
    *u = hit->p.x;
    *v = hit->p.y;
    return true;
}
