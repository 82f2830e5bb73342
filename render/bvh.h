/* bvh.h — private to render/: a binned-SAH BVH2 over boxes with 32-byte nodes, sibling pairs DFS-ordered. */
#ifndef PRT_BVH_H
#define PRT_BVH_H

#include <stdint.h>
#include <stdbool.h>
#include "render/vec.h"
#ifdef __SSE2__
#include <emmintrin.h>
#endif

typedef struct RtBvhNode {
    float bb[6];            /* lo x y z, hi x y z: conservative (rounded outward) bounds */
    uint32_t idx;           /* leaf: first primitive in order[]; inner: first of the two children */
    uint32_t count;         /* leaf: number of primitives; inner: 0 */
} RtBvhNode;

/* added 2026-12-14: the two children of an inner node (nodes 2k and 2k + 1) side by side (their
 * float bounds), for the two-at-once slab test of rt_bvh_walk: 64 bytes, one cache line. */
typedef struct RtBvhPair {
    float b[2][3][2];       /* [lo, hi][axis][child] */
    uint32_t idx[2], count[2];
} RtBvhPair;

typedef struct RtBvh {
    RtBvhNode *nodes;
    int nnodes;
    uint32_t *order;        /* primitive indices in leaf order */
    int nprims;
    RtBvhPair *pairs;       /* added 2026-12-14: pairs[k] = nodes 2k, 2k + 1 (k >= 1) */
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

/* ---- added 2026-12-14: the traversal as an inline template, for callers that want their leaf
 * test inlined. It visits exactly the nodes, in exactly the order, rt_bvh_traverse does. ----- */

/* Per-ray slab data; sgn[i] = 1 when the far side of axis i is the low one. */
typedef struct RtBvhRay {
    double o[3], inv[3];
    int sgn[3];
} RtBvhRay;

static inline void rt_bvh_ray_init(RtBvhRay *r, V3 o, V3 d)
{
    double org[3] = {o.x, o.y, o.z};
    double dir[3] = {d.x, d.y, d.z};
    for (int i = 0; i < 3; i++) {
        double v = dir[i];
        if (v == 0.0) v = 1e-300;            /* keeps 0 * inf out of the slab test */
        r->o[i] = org[i];
        r->inv[i] = 1.0 / v;
        r->sgn[i] = v >= 0 ? 0 : 1;
    }
}

/* Leaf test: primitives order[first .. first + count); may lower *tmax; returns true to end the
 * walk at once (a first-hit query that found its hit). */
typedef bool (*RtBvhLeafRangeFn)(void *ctx, const uint32_t *prims, uint32_t count, double *tmax);

/* The slab test of one node's float box: the entry distance, or HUGE_VAL on a miss. The
 * comparisons are written so that NaNs settle as in the two-lane test below. */
static inline double rt_bvh_slab1(const RtBvhNode *n, const RtBvhRay *r, double tmin, double tmax)
{
    double tnx = (n->bb[3 * r->sgn[0] + 0] - r->o[0]) * r->inv[0];
    double tny = (n->bb[3 * r->sgn[1] + 1] - r->o[1]) * r->inv[1];
    double tnz = (n->bb[3 * r->sgn[2] + 2] - r->o[2]) * r->inv[2];
    double tfx = (n->bb[3 - 3 * r->sgn[0] + 0] - r->o[0]) * r->inv[0];
    double tfy = (n->bb[3 - 3 * r->sgn[1] + 1] - r->o[1]) * r->inv[1];
    double tfz = (n->bb[3 - 3 * r->sgn[2] + 2] - r->o[2]) * r->inv[2];
    double a = tnx > tny ? tnx : tny, b = tnz > tmin ? tnz : tmin;
    double c = tfx < tfy ? tfx : tfy, d = tfz < tmax ? tfz : tmax;
    double t0 = a > b ? a : b, t1 = c < d ? c : d;
    return t0 <= t1 ? t0 : HUGE_VAL;
}

/* The pair test's per-ray constants: for each axis the offsets (in floats, within
 * RtBvhPair.b) of the near and the far bound pair, and the origin and 1/d broadcast. */
typedef struct RtBvhPairRay {
    int nof[3], fof[3];
#ifdef __SSE2__
    __m128d o[3], inv[3];
#else
    double o[3], inv[3];
#endif
} RtBvhPairRay;

static inline void rt_bvh_pair_ray(RtBvhPairRay *pr, const RtBvhRay *r)
{
    for (int i = 0; i < 3; i++) {
        pr->nof[i] = 6 * r->sgn[i] + 2 * i;
        pr->fof[i] = 6 * (1 - r->sgn[i]) + 2 * i;
#ifdef __SSE2__
        pr->o[i] = _mm_set1_pd(r->o[i]);
        pr->inv[i] = _mm_set1_pd(r->inv[i]);
#else
        pr->o[i] = r->o[i];
        pr->inv[i] = r->inv[i];
#endif
    }
}

/* rt_bvh_slab1 for both children of a pair at once: bit k of the result says whether child k
 * is hit (rt_bvh_slab1 != HUGE_VAL), and t[k] is then its entry distance. */
#ifdef __SSE2__
/* _mm_max_pd(x, y) is x > y ? x : y and _mm_min_pd(x, y) is x < y ? x : y, lane by lane: each
 * lane computes rt_bvh_slab1 exactly, NaNs included. */
/* two floats widened (exactly) to two doubles */
static inline __m128d rt_bvh_ld2(const float *f)
{
    return _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64((const __m128i *)(const void *)f)));
}

static inline __attribute__((always_inline)) int
rt_bvh_slab2(const RtBvhPair *p, const RtBvhPairRay *r, __m128d tmin, double tmax, double t[2])
{
    const float *b = &p->b[0][0][0];
    __m128d tnx = _mm_mul_pd(_mm_sub_pd(rt_bvh_ld2(b + r->nof[0]), r->o[0]), r->inv[0]);
    __m128d tny = _mm_mul_pd(_mm_sub_pd(rt_bvh_ld2(b + r->nof[1]), r->o[1]), r->inv[1]);
    __m128d tnz = _mm_mul_pd(_mm_sub_pd(rt_bvh_ld2(b + r->nof[2]), r->o[2]), r->inv[2]);
    __m128d tfx = _mm_mul_pd(_mm_sub_pd(rt_bvh_ld2(b + r->fof[0]), r->o[0]), r->inv[0]);
    __m128d tfy = _mm_mul_pd(_mm_sub_pd(rt_bvh_ld2(b + r->fof[1]), r->o[1]), r->inv[1]);
    __m128d tfz = _mm_mul_pd(_mm_sub_pd(rt_bvh_ld2(b + r->fof[2]), r->o[2]), r->inv[2]);
    __m128d a = _mm_max_pd(tnx, tny), bb = _mm_max_pd(tnz, tmin);
    __m128d c = _mm_min_pd(tfx, tfy), d = _mm_min_pd(tfz, _mm_set1_pd(tmax));
    __m128d t0 = _mm_max_pd(a, bb), t1 = _mm_min_pd(c, d);
    __m128d m = _mm_and_pd(_mm_cmple_pd(t0, t1), _mm_cmplt_pd(t0, _mm_set1_pd(HUGE_VAL)));
    _mm_storeu_pd(t, t0);
    return _mm_movemask_pd(m);
}
#else
static inline int rt_bvh_slab2(const RtBvhPair *p, const RtBvhPairRay *r, double tmin,
                               double tmax, double t[2])
{
    const float *b = &p->b[0][0][0];
    int mask = 0;
    for (int k = 0; k < 2; k++) {
        double tnx = (b[r->nof[0] + k] - r->o[0]) * r->inv[0];
        double tny = (b[r->nof[1] + k] - r->o[1]) * r->inv[1];
        double tnz = (b[r->nof[2] + k] - r->o[2]) * r->inv[2];
        double tfx = (b[r->fof[0] + k] - r->o[0]) * r->inv[0];
        double tfy = (b[r->fof[1] + k] - r->o[1]) * r->inv[1];
        double tfz = (b[r->fof[2] + k] - r->o[2]) * r->inv[2];
        double a = tnx > tny ? tnx : tny, bb = tnz > tmin ? tnz : tmin;
        double c = tfx < tfy ? tfx : tfy, d = tfz < tmax ? tfz : tmax;
        double t0 = a > bb ? a : bb, t1 = c < d ? c : d;
        t[k] = t0;
        if (t0 <= t1 && t0 < HUGE_VAL)
            mask |= 1 << k;
    }
    return mask;
}
#endif

/* Walks the nodes the ray reaches (tmin < t < *tmax), nearer child first, calling leaf for each
 * leaf reached; returns the number of nodes visited. Inline so that a constant leaf is too. */
static inline __attribute__((always_inline)) uint64_t
rt_bvh_walk(const RtBvh *b, const RtBvhRay *r, double tmin, double *tmax, RtBvhLeafRangeFn leaf,
            void *ctx)
{
    if (b->nnodes == 0)
        return 0;
    const RtBvhPair *pairs = b->pairs;
    const uint32_t *order = b->order;
    uint32_t stack[128];
    double stack_t[128];
    int sp = 0;
    uint64_t visits = 1;
    if (rt_bvh_slab1(&b->nodes[0], r, tmin, *tmax) == HUGE_VAL)
        return visits;
    uint32_t idx = b->nodes[0].idx, count = b->nodes[0].count;
    RtBvhPairRay pr;
    if (!count)
        rt_bvh_pair_ray(&pr, r);
#ifdef __SSE2__
    __m128d vtmin = _mm_set1_pd(tmin);
#else
    double vtmin = tmin;
#endif
    for (;;) {
        if (count) {
            if (leaf(ctx, order + idx, count, tmax))
                return visits;
        } else {
            const RtBvhPair *p = &pairs[idx >> 1];
            double t[2];
            int hit = rt_bvh_slab2(p, &pr, vtmin, *tmax, t);
            visits += 2;
            if (hit == 3) {
                /* both: the nearer first (the left one on a tie), the other pushed */
                int k = t[1] < t[0];
                if (sp < 128) { stack[sp] = idx + 1 - k; stack_t[sp] = t[1 - k]; sp++; }
                count = p->count[k];
                idx = p->idx[k];
                continue;
            }
            if (hit) {
                int k = hit >> 1;
                count = p->count[k];
                idx = p->idx[k];
                continue;
            }
        }
        /* pop, skipping nodes now beyond the nearest hit */
        for (;;) {
            if (sp == 0)
                return visits;
            sp--;
            if (stack_t[sp] <= *tmax)
                break;
        }
        const RtBvhPair *p = &pairs[stack[sp] >> 1];
        idx = p->idx[stack[sp] & 1];
        count = p->count[stack[sp] & 1];
    }
}

#endif
