/* accel.h — ray/scene intersection: shapes, CSG and the BVH behind one nearest-hit query. */
#ifndef PRT_ACCEL_H
#define PRT_ACCEL_H

#include <stdint.h>
#include <stdbool.h>
#include "render/scene.h"

typedef struct RtRay {
    V3 o;       /* origin, world space */
    V3 d;       /* direction, world space, unit length */
} RtRay;

typedef struct RtHit {
    double t;               /* distance along the (unit) ray */
    V3 p;                   /* world-space hit point */
    V3 n;                   /* unit world-space normal of the solid's surface, pointing out of
                             * the solid (CSG and `inverse` already applied); NOT flipped toward
                             * the ray: the tracer decides entering versus leaving */
    const RgObject *obj;    /* the primitive hit: its tex/interior/flags are the ones to shade
                             * with (the builder has pushed CSG textures down to the leaves) */
    int sub;                /* added 2026-12-14: the part of obj that was hit as its shape
                             * reports it (mesh: triangle index; box: face), -1 when unknown */
    V3 lp;                  /* added 2026-12-14: the hit point in obj's own object space (before
                             * obj->xf and the transforms of every CSG node / union above it):
                             * what the shape's isect and normal saw */
} RtHit;

enum {
    RT_RAY_SHADOW = 1u << 0,   /* skip objects with RG_NO_SHADOW */
    RT_RAY_CAMERA = 1u << 1,   /* skip objects with RG_NO_IMAGE */
    RT_RAY_REFLECT = 1u << 2   /* skip objects with RG_NO_REFLECTION */
};

typedef struct RtAccel RtAccel;

/* Builds the acceleration structure over scene->objects (BVH over bounded objects, unbounded
 * ones such as planes tested separately). The scene must not change afterwards. */
RtAccel *rt_accel_build(const RgScene *scene);
void rt_accel_free(RtAccel *a);

/* Nearest hit with tmin < t < tmax, or false. Thread-safe (no shared mutable state). */
bool rt_intersect(const RtAccel *a, const RtRay *ray, double tmin, double tmax, unsigned flags,
                  RtHit *hit);

/* Whether rt_intersect would find a hit (same tmin, tmax, flags), stopping at the first one
 * found instead of looking for the nearest: for shadow rays when every object is opaque. */
bool rt_occluded(const RtAccel *a, const RtRay *ray, double tmin, double tmax, unsigned flags);

/* Whether world point p is inside object o (CSG semantics, inverse respected). */
bool rt_inside(const RgObject *o, V3 p);

/* Number of tests made, for --stats (summed per thread by the caller). */
typedef struct RtAccelStats { uint64_t rays, node_visits, prim_tests; } RtAccelStats;
void rt_accel_stats(const RtAccel *a, RtAccelStats *out);



/* World-space axis-aligned bounds of an object (infinite extents as +-HUGE_VAL), as used by
 * min_extent/max_extent and the BVH. Returns false when the object is unbounded. */
bool rt_object_bounds(const RgObject *o, V3 *lo, V3 *hi);
#endif
