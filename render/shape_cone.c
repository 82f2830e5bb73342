/* shape_cone.c — cylinder and cone (base/cap points and radii), capped unless RG_OPEN. */
#include "render/shape.h"
#include "render/roots.h"
#include "render/tolerance.h"

/* sub: 0 side, 1 base cap, 2 top cap */

typedef struct Frame { V3 a; double len, r0, k; } Frame;   /* r(h) = r0 + k h, 0 <= h <= len */

static bool frame(const RgObject *o, Frame *f)
{
    V3 ax = v3_sub(o->u.cone.cap, o->u.cone.base);
    f->len = v3_len(ax);
    if (f->len == 0.0)
        return false;
    f->a = v3_scale(ax, 1.0 / f->len);
    f->r0 = o->u.cone.base_r;
    double r1 = o->kind == RG_CYLINDER ? o->u.cone.base_r : o->u.cone.cap_r;
    f->k = (r1 - f->r0) / f->len;
    return true;
}

static int cone_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    Frame f;
    if (!frame(o, &f))
        return 0;
    V3 q = v3_sub(ro, o->u.cone.base);
    double qa = v3_dot(q, f.a), da = v3_dot(rd, f.a);
    V3 qp = v3_madd(q, f.a, -qa), dp = v3_madd(rd, f.a, -da);
    int n = 0;
    /* side: |qp + t dp|^2 = (r0 + k (qa + t da))^2 */
    double rq = f.r0 + f.k * qa;
    double A = v3_dot(dp, dp) - f.k * f.k * da * da;
    double B = 2.0 * (v3_dot(qp, dp) - f.k * da * rq);
    double C = v3_dot(qp, qp) - rq * rq;
    double r[2];
    int nr = 0;
    double scale = v3_dot(rd, rd);
    if (fabs(A) > TOL_EPSILON * scale)
        nr = rt_solve_quadratic(A, B, C, r);
    else if (B != 0.0) {
        r[0] = -C / B;
        nr = 1;
    }
    for (int i = 0; i < nr; i++) {
        double t = r[i];
        if (!(t > tmin && t < tmax))
            continue;
        double h = qa + t * da;
        if (h < 0.0 || h > f.len)
            continue;
        if (f.r0 + f.k * h < 0.0)          /* the other nappe of the double cone */
            continue;
        out[n].t = t;
        out[n].sub = 0;
        n++;
    }
    if (!(o->flags & RG_OPEN) && da != 0.0) {
        for (int c = 0; c < 2; c++) {
            double h = c == 0 ? 0.0 : f.len;
            double rad = f.r0 + f.k * h;
            if (rad <= 0.0)
                continue;
            double t = (h - qa) / da;
            if (!(t > tmin && t < tmax))
                continue;
            V3 p = v3_madd(qp, dp, t);
            if (v3_dot(p, p) <= rad * rad) {
                out[n].t = t;
                out[n].sub = 1 + c;
                n++;
            }
        }
    }
    return n;
}

static V3 cone_normal(const RgObject *o, V3 p, int sub)
{
    Frame f;
    if (!frame(o, &f))
        return v3(0, 1, 0);
    if (sub == 1)
        return v3_neg(f.a);
    if (sub == 2)
        return f.a;
    V3 q = v3_sub(p, o->u.cone.base);
    double h = v3_dot(q, f.a);
    V3 rad = v3_madd(q, f.a, -h);
    double l = v3_len(rad);
    if (l == 0.0)
        return f.k > 0 ? v3_neg(f.a) : f.a;   /* the apex */
    /* gradient of |rad|^2 - r(h)^2 with |rad| = r(h): rad/|rad| - k a */
    return v3_madd(v3_scale(rad, 1.0 / l), f.a, -f.k);
}

static bool cone_inside(const RgObject *o, V3 p)
{
    Frame f;
    if (!frame(o, &f))
        return false;
    V3 q = v3_sub(p, o->u.cone.base);
    double h = v3_dot(q, f.a);
    if (h < 0.0 || h > f.len)
        return false;
    V3 rad = v3_madd(q, f.a, -h);
    double r = f.r0 + f.k * h;
    return r > 0.0 && v3_dot(rad, rad) < r * r;
}

static bool cone_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    Frame f;
    if (!frame(o, &f)) {
        *lo = *hi = o->u.cone.base;
        return true;
    }
    V3 e[2] = {o->u.cone.base, o->u.cone.cap};
    double rr[2] = {fabs(f.r0), fabs(f.r0 + f.k * f.len)};
    *lo = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
    *hi = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    for (int i = 0; i < 2; i++) {
        /* a disc of radius r with normal a extends r*sqrt(1 - a_i^2) along axis i */
        double ex = rr[i] * sqrt(d_max(0.0, 1.0 - f.a.x * f.a.x));
        double ey = rr[i] * sqrt(d_max(0.0, 1.0 - f.a.y * f.a.y));
        double ez = rr[i] * sqrt(d_max(0.0, 1.0 - f.a.z * f.a.z));
        *lo = v3(d_min(lo->x, e[i].x - ex), d_min(lo->y, e[i].y - ey), d_min(lo->z, e[i].z - ez));
        *hi = v3(d_max(hi->x, e[i].x + ex), d_max(hi->y, e[i].y + ey), d_max(hi->z, e[i].z + ez));
    }
    return true;
}

const RtShapeOps rt_shape_cone = {cone_isect, cone_normal, cone_inside, cone_bounds, TOL_CYLINDER, NULL};
