/* bicubic.h — the bicubic_patch (Bezier) shape's data: control points, POV-Ray's parameters
 * and the subdivision tree of flat pieces built once from them (render/shape_bicubic.c). */
#ifndef PRT_BICUBIC_H
#define PRT_BICUBIC_H

#include <stddef.h>
#include "render/vec.h"
#include "render/xform.h"

/* One node of the subdivision tree: a bounding sphere of the sub-patch's control points
 * (centre, squared radius); leaf >= 0 is an index into leaves, else kids[0..nkids). */
typedef struct RtBezNode {
    V3 c;
    double r2;
    int leaf;
    int nkids;
    int kids[4];
} RtBezNode;

/* A flat piece: its corners P00, P03, P33, P30 (patch index [u][v]), its (u, v) bounds and
 * the patch normal at those corners (unit, <1,0,0> where the derivatives vanish). It is two
 * triangles: (P00, P03, P33) and (P00, P33, P30). */
typedef struct RtBezLeaf {
    V3 p[4];
    V3 n[4];
    double u0, u1, v0, v1;
} RtBezLeaf;

typedef struct RgBicubic {
    int type;                   /* 0 or 1 (both give the same pieces in prt: see shape_bicubic.c) */
    double flatness, accuracy;  /* defaults 0 and 0.01 (accuracy is parsed, unused, as in POV) */
    int u_steps, v_steps;       /* defaults 0 */
    V3 cp[4][4];                /* cp[i][j]: the control points in the order given, i = u row */
    double st[4][2];            /* uv_vectors: texture (u, v) of the corners; default the unit square */
    /* built by rt_bicubic_build; when world is set, the tree is of the control points mapped
     * through w (object space -> world, the whole chain of transforms above the patch), as
     * POV-Ray transforms the points themselves (flatness is then measured in world units);
     * rays and hit points are mapped into that space by the shape */
    int world;
    Xform w;
    int nnodes, nleaves;
    const RtBezNode *nodes;     /* nodes[0] is the root */
    const RtBezLeaf *leaves;
    V3 lo, hi;                  /* box of the control points */
} RgBicubic;

/* The largest u_steps / v_steps prt subdivides to (2^9 x 2^9 pieces at most). */
#define RT_BEZ_MAX_STEPS 9

/* Builds b's tree from its control points (mapped through w unless w is NULL) and parameters;
 * alloc(ctx, n) gives the memory (never NULL). Returns false when the steps are beyond
 * RT_BEZ_MAX_STEPS. */
int rt_bicubic_build(RgBicubic *b, const Xform *w, void *(*alloc)(void *ctx, size_t n),
                     void *ctx);

/* The patch's (u, v) texture coordinates at the hit lp of piece `sub` (uv_vectors applied). */
void rt_bicubic_uv(const RgBicubic *b, int sub, V3 lp, double *u, double *v);

#endif
