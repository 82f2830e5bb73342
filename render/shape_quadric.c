/* shape_quadric.c — the general second-order surface (unbounded; normal from the gradient). */
#include "render/shape.h"
#include "render/roots.h"
#include "render/tolerance.h"

#define Q (o->u.quadric)

static double q_eval(const RgObject *o, V3 p)
{
    return Q.a * p.x * p.x + Q.b * p.y * p.y + Q.c * p.z * p.z + Q.d * p.x * p.y +
           Q.e * p.x * p.z + Q.f * p.y * p.z + Q.g * p.x + Q.h * p.y + Q.i * p.z + Q.j;
}

static V3 q_grad(const RgObject *o, V3 p)
{
    return v3(2 * Q.a * p.x + Q.d * p.y + Q.e * p.z + Q.g,
              2 * Q.b * p.y + Q.d * p.x + Q.f * p.z + Q.h,
              2 * Q.c * p.z + Q.e * p.x + Q.f * p.y + Q.i);
}

static int q_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    V3 d = rd;
    double A = Q.a * d.x * d.x + Q.b * d.y * d.y + Q.c * d.z * d.z + Q.d * d.x * d.y +
               Q.e * d.x * d.z + Q.f * d.y * d.z;
    double B = v3_dot(q_grad(o, ro), d);
    double C = q_eval(o, ro);
    double r[2];
    int nr;
    double scale = fabs(Q.a) + fabs(Q.b) + fabs(Q.c) + fabs(Q.d) + fabs(Q.e) + fabs(Q.f);
    if (fabs(A) <= TOL_EPSILON * scale * v3_dot(d, d)) {
        if (B == 0.0)
            return 0;
        r[0] = -C / B;
        nr = 1;
    } else {
        nr = rt_solve_quadratic(A, B, C, r);
    }
    int n = 0;
    for (int i = 0; i < nr; i++)
        if (r[i] > tmin && r[i] < tmax) {
            out[n].t = r[i];
            out[n].sub = 0;
            n++;
        }
    return n;
}

static V3 q_normal(const RgObject *o, V3 p, int sub)
{
    (void)sub;
    V3 g = q_grad(o, p);
    return v3_dot(g, g) > 0 ? g : v3(0, 1, 0);
}

static bool q_inside(const RgObject *o, V3 p)
{
    return q_eval(o, p) <= 0.0;     /* POV-Ray: the surface counts as inside */
}

static bool q_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    (void)o;
    *lo = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    *hi = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
    return false;
}

const RtShapeOps rt_shape_quadric = {q_isect, q_normal, q_inside, q_bounds, TOL_QUADRIC, NULL};
