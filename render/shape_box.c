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

/* sub: face 0..5 = -x,+x,-y,+y,-z,+z. POV-Ray 3.7's slab order and rules, which decide what
 * happens at edges and corners: the axes are taken x, y, z; the segment starts at t = 0; a
 * direction component within TOL_EPSILON of 0 is parallel; for y and z an exit (entry) only
 * replaces the one found so far when it is nearer (farther) by more than TOL_BOX, and within
 * TOL_BOX the face met most squarely (larger |d| component) is kept, so edges get the right
 * normal; an entry beyond the exit misses only when it was taken. The entry is a root when
 * it lies beyond TOL_BOX, the exit always (equal ones included, as POV-Ray keeps both). */
static int box_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    double lo[3], hi[3];
    box_corners(o, lo, hi);
    const double org[3] = {ro.x, ro.y, ro.z}, dir[3] = {rd.x, rd.y, rd.z};
    double tn = 0.0, tf = HUGE_VAL;
    int fn = 0, ff = 0;
    for (int i = 0; i < 3; i++) {
        double d = dir[i];
        if (fabs(d) <= TOL_EPSILON) {
            if (org[i] < lo[i] || org[i] > hi[i])
                return 0;
            continue;
        }
        double ct = i ? TOL_BOX : 0.0;
        int up = d > 0;                     /* the exit is through hi */
        double t = ((up ? hi[i] : lo[i]) - org[i]) / d;
        if (t < tn)
            return 0;
        if (t <= tf - ct) {
            tf = t;
            ff = 2 * i + up;
        } else if (i && t <= tf + ct && fabs(d) > fabs(dir[ff >> 1])) {
            ff = 2 * i + up;
        }
        t = ((up ? lo[i] : hi[i]) - org[i]) / d;
        if (t >= tn + ct) {
            if (t > tf)
                return 0;
            tn = t;
            fn = 2 * i + !up;
        } else if (i && t >= tn - ct && fabs(d) > fabs(dir[fn >> 1])) {
            fn = 2 * i + !up;
        }
    }
    if (tf < TOL_BOX)
        return 0;
    int n = 0;
    if (tn > TOL_BOX && tn > tmin && tn < tmax) { out[n].t = tn; out[n].sub = fn; n++; }
    if (tf > tmin && tf < tmax) { out[n].t = tf; out[n].sub = ff; n++; }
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
