/* sweep.h — the shared data of the sweep shapes (prism: render/shape_prism.c, H34; lathe and
 * sor: H35): a 2-D outline made of cubic segments, with the sweep parameters; the lathe/sor
 * ray pre-test. */
#ifndef PRT_SWEEP_H
#define PRT_SWEEP_H

#include <math.h>
#include <stdbool.h>
#include "render/vec.h"

typedef enum RgSplineType {
    RG_SPLINE_LINEAR, RG_SPLINE_QUADRATIC, RG_SPLINE_CUBIC, RG_SPLINE_BEZIER
} RgSplineType;

typedef enum RgSweepType { RG_SWEEP_LINEAR, RG_SWEEP_CONIC } RgSweepType;

/* One segment of the outline, t in [0, 1]:
 *   u(t) = a[0] t^3 + a[1] t^2 + a[2] t + a[3]
 *   v(t) = b[0] t^3 + b[1] t^2 + b[2] t + b[3]
 * prism: (u, v) = (x, z) in the profile plane; lathe: (u, v) = (radius, y).
 * lo/hi: the segment's bounding box in (u, v). */
typedef struct RgSweepSeg {
    double a[4], b[4];
    double lo[2], hi[2];
    double slo[2], shi[2];      /* prism: the box the ray test uses (conic sweep: lo/hi scaled
                                 * by both heights) */
} RgSweepSeg;

typedef struct RgSweep {
    RgSplineType spline;
    RgSweepType sweep;          /* prism only */
    double h1, h2;              /* prism: the heights as given (y of the two caps, h1 <= h2 after
                                 * the builder sorted them) */
    int open;                   /* prism: no caps (the object also has RG_OPEN) */
    int nseg;
    const RgSweepSeg *seg;      /* nseg of them */
    int npts;
    const double *pts;          /* the points as given, 2 per point (u, v), for dumps/export */
    double lo[2], hi[2];        /* the outline's bounding box in (u, v) */
    double slo[2], shi[2];      /* prism: lo/hi, scaled by the heights for a conic sweep */
    int degenerate;             /* prism: an unclosed outline POV-Ray ignores (never hit) */
    /* added (H35) for sor: each segment's a[] is r^2 = a0 y^3 + a1 y^2 + a2 y + a3 (b[] unused)
     * for y in [lo[1], hi[1]]; the squared radii of the base (y = lo[1]) and cap (y = hi[1])
     * discs (0: none). Lathe uses the fields above only ((u, v) = (radius, y)). */
    double base_r2, cap_r2;
} RgSweep;

/* Lathe and sor (both turn the outline about y): the unit direction *D of rd and its length
 * *len, and whether the ray can meet the bounding cylinder |xz| <= hi[0], lo[1] <= y <= hi[1]
 * at all (POV-Ray's quick rejections: moving away from a side of the box, or passing farther
 * from the axis than the largest radius). *dxz2 is D.x^2 + D.z^2. */
static inline bool rt_revolution_reaches(const RgSweep *s, V3 ro, V3 rd, V3 *D, double *len,
                                         double *dxz2)
{
    *len = v3_len(rd);
    if (*len == 0.0 || s->nseg <= 0)
        return false;
    V3 d = v3_scale(rd, 1.0 / *len);
    double R2 = s->hi[0], H1 = s->lo[1], H2 = s->hi[1];
    if ((d.y >= 0.0 && ro.y > H2) || (d.y <= 0.0 && ro.y < H1)
        || (d.x >= 0.0 && ro.x > R2) || (d.x <= 0.0 && ro.x < -R2))
        return false;
    double a = d.x * d.x + d.z * d.z;
    double r0 = fabs(ro.x * d.z - ro.z * d.x);
    if (a > 0.0)
        r0 /= sqrt(a);
    *D = d;
    *dxz2 = a;
    return !(r0 > R2);
}

#endif
