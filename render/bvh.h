/* bvh.h — private to render/: a binned-SAH BVH2 over boxes with 32-byte nodes, sibling pairs DFS-ordered. */
#ifndef PRT_BVH_H
#define PRT_BVH_H

#include <stdint.h>
#include <stdbool.h>
#include "render/vec.h"

typedef struct RtBvhNode {
    float bb[6];            /* lo x y z, hi x y z: conservative (rounded outward) bounds */
    uint32_t idx;           /* leaf: first primitive in order[]; inner: first of the two children */
    uint32_t count;         /* leaf: number of primitives; inner: 0 */
} RtBvhNode;

typedef struct RtBvh {
    RtBvhNode *nodes;
    int nnodes;
    uint32_t *order;        /* primitive indices in leaf order */
    int nprims;
} RtBvh;

/* Builds over n boxes (lo[i], hi[i]); returns 0, or -1 on allocation failure. */
int rt_bvh_build(RtBvh *b, const V3 *lo, const V3 *hi, int n);
void rt_bvh_free(RtBvh *b);

/* Called for each primitive whose leaf the ray reaches; may lower *tmax. */
typedef void (*RtBvhLeafFn)(void *ctx, uint32_t prim, double *tmax);

/* Walks the nodes the ray o + t d (tmin < t < *tmax) reaches, nearest child first.
 * Returns the number of nodes visited. */
uint64_t rt_bvh_traverse(const RtBvh *b, V3 o, V3 d, double tmin, double *tmax,
                         RtBvhLeafFn fn, void *ctx);

/* Calls fn for each primitive whose leaf box contains p, until fn returns true (then returns
 * true). */
typedef bool (*RtBvhPointFn)(void *ctx, uint32_t prim);
bool rt_bvh_point(const RtBvh *b, V3 p, RtBvhPointFn fn, void *ctx);

#endif
