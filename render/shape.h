/* shape.h — private to render/: the table of operations every primitive shape provides, and
 * the object-level (CSG-aware) queries csg.c gives accel.c. */
#ifndef PRT_SHAPE_H
#define PRT_SHAPE_H

#include <stdbool.h>
#include "render/scene.h"

/* Crossings a primitive reports per ray (the nearest ones): 8 covers every crossing of the
 * quadrics, tori and quartics, poly orders up to 8, and lathes/prisms/blobs of a few lumps. */
#define RT_SH_MAX_ROOTS 8

typedef struct RtRoot { double t; int sub; } RtRoot;   /* sub: which part (face, cap, ...) */

/* Adds root (t, sub) to out[0..*n), kept sorted by t and holding the RT_SH_MAX_ROOTS nearest
 * (a root farther than all of a full list is dropped). */
static inline void rt_root_keep(RtRoot *out, int *n, double t, int sub)
{
    int i = *n;
    if (i == RT_SH_MAX_ROOTS) {
        if (t >= out[i - 1].t)
            return;
        i--;
    } else {
        (*n)++;
    }
    while (i > 0 && out[i - 1].t > t) {
        out[i] = out[i - 1];
        i--;
    }
    out[i].t = t;
    out[i].sub = sub;
}

/* Everything is in the object's own coordinates (before o->xf). The ray direction is not unit:
 * t is the same parameter as along the caller's ray. */
typedef struct RtShapeOps {
    /* Roots with tmin < t < tmax (any order); returns count <= RT_SH_MAX_ROOTS. */
    int (*isect)(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out);
    V3 (*normal)(const RgObject *o, V3 p, int sub);     /* outward, not necessarily unit */
    bool (*inside)(const RgObject *o, V3 p);            /* without RG_INVERSE */
    bool (*bounds)(const RgObject *o, V3 *lo, V3 *hi);  /* false when unbounded */
    double tol;                                         /* POV's per-shape depth tolerance */
    /* added 2026-12-14 (H18): optional (NULL: isect); any one root with tmin < t < tmax, 0 or 1
     * of them, for first-hit (shadow) queries of top-level objects only, never CSG children */
    int (*isect_any)(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out);
} RtShapeOps;

extern const RtShapeOps rt_shape_sphere, rt_shape_box, rt_shape_plane, rt_shape_cone,
    rt_shape_disc, rt_shape_quadric, rt_shape_torus;
extern const RtShapeOps rt_shape_poly;      /* added 2026-12-14 (H24): RG_POLY_SURF */
extern const RtShapeOps rt_shape_blob;      /* added 2026-12-20 (H36): RG_BLOB */
extern const RtShapeOps rt_shape_superellipsoid;   /* added 2026-12-20 (H37) */
extern const RtShapeOps rt_shape_bicubic;   /* added 2026-12-20 (H41): RG_BICUBIC */
extern const RtShapeOps rt_shape_julia;     /* added 2026-12-20 (H42): RG_JULIA */
extern const RtShapeOps rt_shape_prism;     /* added 2026-12-20 (H34): RG_PRISM */
extern const RtShapeOps rt_shape_lathe, rt_shape_sor;  /* added 2026-12-20 (H35) */

/* NULL for CSG kinds. */
const RtShapeOps *rt_shape_ops(RgKind k);

/* One intersection as seen in some space: n is outward (after inverse flips), not unit.
 * sub (added 2026-12-14): the RtRoot.sub of the primitive obj that was hit (mesh triangle,
 * box face, ...); lp (added 2026-12-14): the hit point in obj's own space (what its isect and
 * normal saw). */
typedef struct RtIsect { double t; V3 n; const RgObject *obj; int sub; V3 lp; } RtIsect;

/* Maps ray flags (RT_RAY_*) to the object flags (RG_NO_*) that make an object invisible. */
unsigned rt_skip_mask(unsigned ray_flags);

/* Per-scene lookup from CSG nodes with many children to a BVH over those children, built once
 * (read-only afterwards, shared by all threads). NULL everywhere means "no index": linear. */
typedef struct RtGeomCtx RtGeomCtx;
RtGeomCtx *rt_geom_ctx_build(const RgScene *scene);
void rt_geom_ctx_free(RtGeomCtx *g);

/* Nearest hit of o (ray in o's parent space) with tmin < t < tmax; skip_mask from
 * rt_skip_mask applies to o's union/merge descendants (o itself is checked by the caller). */
bool rt_obj_nearest(const RtGeomCtx *g, const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, unsigned skip_mask,
                    RtIsect *best, uint64_t *tests);

/* Whether point p (o's parent space) is inside o; inv adds an extra inversion. */
bool rt_obj_inside(const RtGeomCtx *g, const RgObject *o, bool inv, V3 p);

/* Bounds of o in its parent space (false: unbounded). */
bool rt_obj_bounds_parent(const RgObject *o, V3 *lo, V3 *hi);

/* Bounds of the box lo..hi mapped through xf (lo/hi updated in place). */
void rt_xform_bounds(const Xform *xf, V3 *lo, V3 *hi);

/* ---- added 2026-12-14: the sphere and plane root arithmetic, shared by shape_sphere.c,
 * shape_plane.c and accel.c's inlined leaf tests (so both give bit-identical roots). ---- */

#include "render/tolerance.h"

/* Roots of the sphere (centre c, radius r) with tmin < t < tmax, nearer first; returns 0..2. */
static inline int rt_sphere_roots(V3 c, double r, V3 ro, V3 rd, double tmin, double tmax,
                                  double t[2])
{
    V3 oc = v3_sub(ro, c);
    double a = v3_dot(rd, rd);
    if (a == 0.0)
        return 0;
    if (fabs(a - 1.0) < 1e-12) {
        /* added (H45): a unit ray gets POV-Ray's own arithmetic (spheres.cpp Sphere::Intersect:
         * half chord squared = R2 - |C - O|2 + tca2, both roots when it exceeds EPSILON), so
         * hit points that land on a pattern's boundary (onion on a sphere of radius 1:
         * cantelop.pov) fall on POV-Ray's side of it */
        V3 otc = v3_sub(c, ro);
        double oc2 = v3_dot(otc, otc), tca = v3_dot(otc, rd), r2 = r * r;
        if (oc2 >= r2 && tca < TOL_EPSILON)
            return 0;
        double hh = r2 - oc2 + tca * tca;
        /* POV-Ray's threshold is EPSILON itself; scaled down for spheres smaller than 1, which
         * it would never hit (r2 <= EPSILON: tests/geom_test tiny spheres) */
        if (!(hh > TOL_EPSILON * (r2 < 1.0 ? r2 : 1.0)))
            return 0;
        double hc = sqrt(hh);
        int m = 0;
        double u0 = tca - hc, u1 = tca + hc;
        if (u0 > tmin && u0 < tmax) t[m++] = u0;
        if (u1 > tmin && u1 < tmax) t[m++] = u1;
        return m;
    }
    double tc = -v3_dot(oc, rd) / a;              /* closest approach */
    V3 pc = v3_madd(oc, rd, tc);                  /* no cancellation: measured at closest point */
    double h2 = (r * r - v3_dot(pc, pc)) / a;
    if (h2 < 0.0)
        return 0;
    double h = sqrt(h2);
    int n = 0;
    double t0 = tc - h, t1 = tc + h;
    if (t0 > tmin && t0 < tmax) t[n++] = t0;
    if (t1 > tmin && t1 < tmax && h > 0.0) t[n++] = t1;
    return n;
}

/* The root of the plane n . p = dist with tmin < t < tmax (0 or 1 of them). */
static inline int rt_plane_root(V3 n, double dist, V3 ro, V3 rd, double tmin, double tmax,
                                double *t)
{
    double dn = v3_dot(n, rd);
    /* parallel (POV: |n.d| < EPSILON) when |dn| <= TOL_EPSILON * |n| |rd|. sqrt(x) <= max(x, 1)
     * holds after rounding too, and rounding is monotone: a |dn| above TOL_EPSILON times the
     * product of those bounds is above the exact test's threshold, without the two roots */
    double nn = v3_dot(n, n), dd = v3_dot(rd, rd);
    if (!(fabs(dn) > TOL_EPSILON * ((nn > 1.0 ? nn : 1.0) * (dd > 1.0 ? dd : 1.0)))) {
        double len = sqrt(nn) * sqrt(dd);
        if (fabs(dn) <= TOL_EPSILON * len)
            return 0;
    }
    double tt = (dist - v3_dot(n, ro)) / dn;
    if (!(tt > tmin && tt < tmax))
        return 0;
    *t = tt;
    return 1;
}

#endif
