/* shape_box.c — the axis-aligned box primitive (corners lo/hi in object space). */
#include "render/shape.h"
#include "render/tolerance.h"

static void box_corners(const RgObject *o, double lo[3], double hi[3])
{
    V3 a = o->u.box.lo, b = o->u.box.hi;
    lo[0] = d_min(a.x, b.x); hi[0] = d_max(a.x, b.x);
    lo[1] = d_min(a.y, b.y); hi[1] = d_max(a.y, b.y);
    lo[2] = d_min(a.z, b.z); hi[2] = d_max(a.z, b.z);
}

/* sub: face 0..5 = -x,+x,-y,+y,-z,+z. Where two faces are hit within TOL_BOX of each other
 * (an edge), the face the ray meets most squarely (largest |d| component) is chosen, as
 * POV-Ray's box does with its CLOSE_TOLERANCE, so edges do not get a wrong normal. */
static int box_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    double lo[3], hi[3];
    box_corners(o, lo, hi);
    double org[3] = {ro.x, ro.y, ro.z}, dir[3] = {rd.x, rd.y, rd.z};
    double t0[3], t1[3];
    int f0[3], f1[3], live[3];
    double tn = -HUGE_VAL, tf = HUGE_VAL;
    for (int i = 0; i < 3; i++) {
        live[i] = dir[i] != 0.0;
        if (!live[i]) {
            if (org[i] < lo[i] || org[i] > hi[i])
                return 0;
            continue;
        }
        double inv = 1.0 / dir[i];
        double a = (lo[i] - org[i]) * inv, b = (hi[i] - org[i]) * inv;
        f0[i] = 2 * i;
        f1[i] = 2 * i + 1;
        if (a > b) { double t = a; a = b; b = t; f0[i] = 2 * i + 1; f1[i] = 2 * i; }
        t0[i] = a;
        t1[i] = b;
        tn = a > tn ? a : tn;
        tf = b < tf ? b : tf;
    }
    if (tn > tf || tn == -HUGE_VAL)
        return 0;
    double dl = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    double tol = TOL_BOX / dl;             /* TOL_BOX in object units, as a ray parameter */
    int fn = -1, ff = -1;
    double bn = -1, bf = -1;
    for (int i = 0; i < 3; i++) {
        if (!live[i])
            continue;
        double w = fabs(dir[i]);
        if (t0[i] >= tn - tol && w > bn) { bn = w; fn = f0[i]; }
        if (t1[i] <= tf + tol && w > bf) { bf = w; ff = f1[i]; }
    }
    int n = 0;
    if (tn > tmin && tn < tmax) { out[n].t = tn; out[n].sub = fn; n++; }
    if (tf > tmin && tf < tmax && tf > tn) { out[n].t = tf; out[n].sub = ff; n++; }
    return n;
}

static V3 box_normal(const RgObject *o, V3 p, int sub)
{
    (void)o; (void)p;
    double s = (sub & 1) ? 1.0 : -1.0;
    switch (sub >> 1) {
    case 0: return v3(s, 0, 0);
    case 1: return v3(0, s, 0);
    default: return v3(0, 0, s);
    }
}

static bool box_inside(const RgObject *o, V3 p)
{
    double lo[3], hi[3];
    box_corners(o, lo, hi);
    /* POV-Ray's Inside_Box: outside only when beyond a face (faces count as inside) */
    return !(p.x < lo[0] || p.x > hi[0] || p.y < lo[1] || p.y > hi[1] || p.z < lo[2] || p.z > hi[2]);
}

static bool box_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    double l[3], h[3];
    box_corners(o, l, h);
    *lo = v3(l[0], l[1], l[2]);
    *hi = v3(h[0], h[1], h[2]);
    return true;
}

const RtShapeOps rt_shape_box = {box_isect, box_normal, box_inside, box_bounds, TOL_BOX, NULL};
