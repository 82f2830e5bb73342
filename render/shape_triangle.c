/* shape_triangle.c — standalone triangle and smooth_triangle (double precision): ray roots,
 * flat or interpolated normals, bounds. */
#include <math.h>
#include "render/mesh.h"
#include "render/shape.h"

#define TRI_TOL 1.0e-6       /* POV-Ray 3.7 triangle.cpp DEPTH_TOLERANCE */

static int tri_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    const RtTri *tr = o->u.tri.t;
    if (tr->smooth < 0) return 0;                  /* degenerate: never hit (as POV-Ray) */
    double dd[3] = {rd.x, rd.y, rd.z}, oo[3] = {ro.x, ro.y, ro.z};
    double ax_ = fabs(rd.x), ay_ = fabs(rd.y), az_ = fabs(rd.z);
    int kz = ax_ > ay_ ? (ax_ > az_ ? 0 : 2) : (ay_ > az_ ? 1 : 2);
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (dd[kz] == 0.0) return 0;
    double sx = dd[kx] / dd[kz], sy = dd[ky] / dd[kz], sz = 1.0 / dd[kz];
    double P[3][3];
    for (int i = 0; i < 3; i++) {
        P[i][0] = tr->p[i].x; P[i][1] = tr->p[i].y; P[i][2] = tr->p[i].z;
    }
    double X[3], Y[3], Z[3];
    for (int i = 0; i < 3; i++) {
        Z[i] = P[i][kz] - oo[kz];
        X[i] = (P[i][kx] - oo[kx]) - sx * Z[i];
        Y[i] = (P[i][ky] - oo[ky]) - sy * Z[i];
    }
    double u = X[2] * Y[1] - Y[2] * X[1];
    double v = X[0] * Y[2] - Y[0] * X[2];
    double w = X[1] * Y[0] - Y[1] * X[0];
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return 0;
    double det = u + v + w;
    if (det == 0.0) return 0;
    double t = (u * Z[0] + v * Z[1] + w * Z[2]) * sz / det;
    if (!(t > tmin && t < tmax)) return 0;
    out[0].t = t;
    out[0].sub = 0;
    return 1;
}

static V3 tri_normal(const RgObject *o, V3 p, int sub)
{
    (void)sub;
    const RtTri *tr = o->u.tri.t;
    if (tr->smooth <= 0) return tr->ng;
    V3 a = tr->p[0], b = tr->p[1], c = tr->p[2];
    V3 ng = v3_cross(v3_sub(b, a), v3_sub(c, a));
    double nn = v3_dot(ng, ng);
    if (!(nn > 0)) return tr->ng;
    double l1 = v3_dot(v3_cross(v3_sub(c, b), v3_sub(p, b)), ng) / nn;
    double l2 = v3_dot(v3_cross(v3_sub(a, c), v3_sub(p, c)), ng) / nn;
    double l3 = 1.0 - l1 - l2;
    V3 r = v3_add(v3_add(v3_scale(tr->n[0], l1), v3_scale(tr->n[1], l2)), v3_scale(tr->n[2], l3));
    return v3_dot(r, r) > 0 ? r : tr->ng;
}

static bool tri_inside(const RgObject *o, V3 p)
{
    (void)o; (void)p;
    return false;                                   /* POV-Ray: triangles have no inside */
}

static bool tri_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    const RtTri *tr = o->u.tri.t;
    V3 a = tr->p[0], b = tr->p[1], c = tr->p[2];
    *lo = v3(d_min(a.x, d_min(b.x, c.x)), d_min(a.y, d_min(b.y, c.y)), d_min(a.z, d_min(b.z, c.z)));
    *hi = v3(d_max(a.x, d_max(b.x, c.x)), d_max(a.y, d_max(b.y, c.y)), d_max(a.z, d_max(b.z, c.z)));
    return true;
}

const RtShapeOps rt_shape_triangle = {tri_isect, tri_normal, tri_inside, tri_bounds, TRI_TOL, NULL};
