/* mesh.h — shared triangle-mesh data (vertices, normals, faces) with its own binned-SAH BVH,
 * plus the standalone triangle / smooth_triangle and polygon data. Built once per declared
 * shape by eval/bld_mesh.c; every placed copy points at the same read-only data. */
#ifndef PRT_MESH_H
#define PRT_MESH_H

#include <stdint.h>
#include <stdbool.h>
#include <stddef.h>
#include "render/vec.h"

#define RT_MESH_FLAT UINT32_MAX      /* normal index of a face without smooth normals */

/* 32-byte BVH node: float bounds rounded outward; leaf: faces [idx, idx+count);
 * inner: children at idx and idx+1. */
typedef struct RtMeshNode {
    float lo[3], hi[3];
    uint32_t idx, count;
} RtMeshNode;

typedef struct RtMesh {
    const float (*v)[3];       /* vertices (float, as POV-Ray stores mesh vertices) */
    uint32_t nv;
    const float (*vn)[3];      /* normals, or NULL */
    uint32_t nn;
    uint32_t (*f)[3];          /* vertex indices per face (BVH leaf order after rt_mesh_build) */
    uint32_t (*fn)[3];         /* normal indices per face, or NULL (all flat); fn[i][0] ==
                                * RT_MESH_FLAT: face i is flat */
    uint32_t nf;
    RtMeshNode *nodes;
    uint32_t nnodes;
    V3 lo, hi;                 /* bounds */
    V3 inside_vec;             /* inside_vector (unit), valid when has_inside */
    int has_inside;
    const struct RtMesh *whole; /* for inside tests: the complete mesh when this one holds a
                                 * subset of its faces (one texture group), else NULL */
    /* added 2026-12-14 (uv_mapping): uv coordinates, kept only when the scene gives them */
    const double (*uv)[2];     /* NULL: every uv is <0, 0> (POV-Ray's default) */
    uint32_t nuv;
    uint32_t (*fuv)[3];        /* uv indices per face (BVH leaf order); NULL with uv != NULL: f */
} RtMesh;

/* Sorts m->f/m->fn into BVH order and builds m->nodes (binned SAH, O(n log n)). Degenerate
 * faces must already be removed. alloc(ctx, n) provides zeroed long-lived memory (the scene
 * arena); temporaries are malloc'd. Returns 0, or -1 when out of memory. */
int rt_mesh_build(RtMesh *m, void *(*alloc)(void *ctx, size_t n), void *ctx);

/* Whether face (a, b, c) has zero area in float vertex coordinates (POV drops those). */
bool rt_mesh_face_degenerate(const float *a, const float *b, const float *c);

/* Nearest hit of the ray o + t d with tmin < t < tmax: returns the face index or -1, *t set. */
int rt_mesh_nearest(const RtMesh *m, V3 o, V3 d, double tmin, double tmax, double *t);

/* Number of faces the ray o + t d (t > tmin) crosses (all of them, for inside tests). */
int rt_mesh_count(const RtMesh *m, V3 o, V3 d, double tmin);

/* The face of m that object-space point p lies on (nearest when it is on none exactly), with
 * the barycentric weights of its vertices f[0], f[1], f[2] in w (clamped to the face, summing
 * to 1); -1 for an empty mesh. Used for mesh2's three-texture (per-vertex) interpolation. */
int rt_mesh_locate(const RtMesh *m, V3 p, double w[3]);

/* Normal of face `face` at p (object space): the geometric one for flat faces, else the
 * vertex normals interpolated barycentrically (not unit). */
V3 rt_mesh_normal(const RtMesh *m, uint32_t face, V3 p);

typedef struct RgObject RgObject;

/* uv coordinates of a hit on an RG_MESH object for uv_mapping (added 2026-12-14): sub = the
 * face index the hit reports (RtHit.sub), local_p = the hit point in the object's own space.
 * The face's three uv vectors are interpolated barycentrically, as POV-Ray 3.7 does; a mesh
 * without uv_vectors has uv <0, 0> everywhere. Returns false for other kinds (standalone
 * triangle/smooth_triangle take no uv_vectors in POV-Ray: their uv is POV's default, the
 * world-space hit point's x and y) and for an invalid sub. */
bool rt_mesh_uv(const RgObject *o, int sub, V3 local_p, double *u, double *v);

/* Shadow-ray form of the RG_MESH shape's isect (added 2026-12-14): some hit of the mesh with
 * tmin < t < tmax (the first the traversal meets, not necessarily the nearest) as out[0];
 * returns 0 or 1. Same signature as RtShapeOps.isect (render/shape.h). */
struct RtRoot;
int rt_mesh_isect_any(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, struct RtRoot *out);

/* Standalone triangle / smooth_triangle (double precision, POV's Compute_Triangle). */
typedef struct RtTri {
    V3 p[3];
    V3 n[3];                   /* smooth only */
    V3 ng;                     /* unit geometric normal */
    int smooth;
} RtTri;

/* polygon: the points mapped to the plane's 2D frame; sub-polygon edges for even-odd. */
typedef struct RtPoly {
    V3 origin, ex, ey, nz;     /* plane frame: p = origin + u ex + v ey, nz unit normal */
    double (*pt)[2];           /* edge k runs pt[2k] -> pt[2k+1] */
    int nedges;
    V3 lo, hi;                 /* object-space bounds */
} RtPoly;

/* Even-odd test of (u, v) against the polygon's edges. */
bool rt_poly_inside2d(const RtPoly *p, double u, double v);

/* Shape operations (render/shape.h), registered in rt_shape_ops. */
extern const struct RtShapeOps rt_shape_mesh, rt_shape_triangle, rt_shape_polygon;

#endif
