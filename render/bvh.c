/* bvh.c — binned-SAH BVH2 construction and near-child-first traversal. */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include "render/bvh.h"
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#define NBINS 16
#define MAX_LEAF 4

typedef struct Box { double lo[3], hi[3]; } Box;

typedef struct Builder {
    const V3 *plo, *phi;
    double (*cen)[3];
    uint32_t *idx;
    RtBvhNode *nodes;
    int nnodes;
} Builder;

static void box_empty(Box *b)
{
    for (int i = 0; i < 3; i++) { b->lo[i] = HUGE_VAL; b->hi[i] = -HUGE_VAL; }
}

static void box_grow_prim(Box *b, const Builder *B, uint32_t p)
{
    double l[3] = {B->plo[p].x, B->plo[p].y, B->plo[p].z};
    double h[3] = {B->phi[p].x, B->phi[p].y, B->phi[p].z};
    for (int i = 0; i < 3; i++) {
        b->lo[i] = l[i] < b->lo[i] ? l[i] : b->lo[i];
        b->hi[i] = h[i] > b->hi[i] ? h[i] : b->hi[i];
    }
}

static void box_grow(Box *b, const Box *o)
{
    for (int i = 0; i < 3; i++) {
        b->lo[i] = o->lo[i] < b->lo[i] ? o->lo[i] : b->lo[i];
        b->hi[i] = o->hi[i] > b->hi[i] ? o->hi[i] : b->hi[i];
    }
}

static double box_area(const Box *b)
{
    double x = b->hi[0] - b->lo[0], y = b->hi[1] - b->lo[1], z = b->hi[2] - b->lo[2];
    if (x < 0 || y < 0 || z < 0)
        return 0.0;
    return x * y + y * z + z * x;
}

static float f_down(double v)
{
    float f = (float)v;
    if ((double)f > v) f = nextafterf(f, -INFINITY);
    return f;
}

static float f_up(double v)
{
    float f = (float)v;
    if ((double)f < v) f = nextafterf(f, INFINITY);
    return f;
}

static void set_node(RtBvhNode *n, const Box *b)
{
    for (int i = 0; i < 3; i++) {
        n->bb[i] = f_down(b->lo[i]);
        n->bb[3 + i] = f_up(b->hi[i]);
    }
}

/* Builds the subtree over idx[first .. first+count) at node slot ni (DFS order). */
/* Depth beyond which splits are forced to the median, so adversarial inputs (e.g. objects
 * spaced exponentially) cannot make the tree deeper than the traversal stack. */
#define MEDIAN_DEPTH 48

static void build(Builder *B, int ni, int first, int count, int depth)
{
    RtBvhNode *node = &B->nodes[ni];
    Box bb, cb;
    box_empty(&bb);
    box_empty(&cb);
    for (int i = first; i < first + count; i++) {
        uint32_t p = B->idx[i];
        box_grow_prim(&bb, B, p);
        for (int k = 0; k < 3; k++) {
            double c = B->cen[p][k];
            cb.lo[k] = c < cb.lo[k] ? c : cb.lo[k];
            cb.hi[k] = c > cb.hi[k] ? c : cb.hi[k];
        }
    }
    set_node(node, &bb);
    if (count <= 1) {
        node->idx = (uint32_t)first;
        node->count = (uint32_t)count;
        return;
    }
    /* binned SAH over the centroid bounds */
    int best_axis = -1, best_split = 0;
    double best_cost = HUGE_VAL;
    for (int ax = 0; ax < 3; ax++) {
        double ext = cb.hi[ax] - cb.lo[ax];
        if (!(ext > 0))
            continue;
        Box bins[NBINS];
        int cnt[NBINS] = {0};
        for (int i = 0; i < NBINS; i++)
            box_empty(&bins[i]);
        double k = NBINS / ext;
        for (int i = first; i < first + count; i++) {
            uint32_t p = B->idx[i];
            int b = (int)((B->cen[p][ax] - cb.lo[ax]) * k);
            b = b < 0 ? 0 : b >= NBINS ? NBINS - 1 : b;
            cnt[b]++;
            box_grow_prim(&bins[b], B, p);
        }
        double right_area[NBINS];
        int right_cnt[NBINS];
        Box acc;
        box_empty(&acc);
        int c = 0;
        for (int i = NBINS - 1; i > 0; i--) {
            box_grow(&acc, &bins[i]);
            c += cnt[i];
            right_area[i] = box_area(&acc);
            right_cnt[i] = c;
        }
        box_empty(&acc);
        c = 0;
        for (int i = 0; i < NBINS - 1; i++) {
            box_grow(&acc, &bins[i]);
            c += cnt[i];
            if (c == 0 || right_cnt[i + 1] == 0)
                continue;
            double cost = box_area(&acc) * c + right_area[i + 1] * right_cnt[i + 1];
            if (cost < best_cost) {
                best_cost = cost;
                best_axis = ax;
                best_split = i;
            }
        }
    }
    double area = box_area(&bb);
    double split_cost = area > 0 ? 0.5 + best_cost / area : HUGE_VAL;   /* traversal ~ half a test */
    int mid;
    if (depth >= MEDIAN_DEPTH && best_axis >= 0 && count > MAX_LEAF) {
        /* median split on the widest centroid axis (quickselect, no global state) */
        int ax = 0;
        for (int k = 1; k < 3; k++)
            if (cb.hi[k] - cb.lo[k] > cb.hi[ax] - cb.lo[ax])
                ax = k;
        mid = first + count / 2;
        int l = first, r = first + count - 1;
        while (l < r) {
            double pivot = B->cen[B->idx[(l + r) / 2]][ax];
            int i = l, j = r;
            while (i <= j) {
                while (B->cen[B->idx[i]][ax] < pivot) i++;
                while (B->cen[B->idx[j]][ax] > pivot) j--;
                if (i <= j) {
                    uint32_t t = B->idx[i]; B->idx[i] = B->idx[j]; B->idx[j] = t;
                    i++;
                    j--;
                }
            }
            if (mid <= j) r = j;
            else if (mid >= i) l = i;
            else break;
        }
        goto recurse;
    }
    if (best_axis < 0) {                 /* all centroids equal: leaf, or halve the list */
        if (count <= MAX_LEAF) {
            node->idx = (uint32_t)first;
            node->count = (uint32_t)count;
            return;
        }
        mid = first + count / 2;
        goto recurse;
    }
    if (count <= MAX_LEAF && (double)count <= split_cost) {
        node->idx = (uint32_t)first;
        node->count = (uint32_t)count;
        return;
    }
    {
        double ext = cb.hi[best_axis] - cb.lo[best_axis];
        double k = NBINS / ext;
        int i = first, j = first + count - 1;
        while (i <= j) {
            uint32_t p = B->idx[i];
            int b = (int)((B->cen[p][best_axis] - cb.lo[best_axis]) * k);
            b = b < 0 ? 0 : b >= NBINS ? NBINS - 1 : b;
            if (b <= best_split) {
                i++;
            } else {
                B->idx[i] = B->idx[j];
                B->idx[j] = p;
                j--;
            }
        }
        mid = i;
        if (mid == first || mid == first + count)
            mid = first + count / 2;
    }
recurse:
    /* the two children sit side by side (one 64-byte line) at idx, idx + 1; pairs are laid
     * out depth first */
    node->count = 0;
    int left = B->nnodes;
    B->nnodes += 2;
    B->nodes[ni].idx = (uint32_t)left;
    build(B, left, first, mid - first, depth + 1);
    build(B, left + 1, mid, first + count - mid, depth + 1);
}

int rt_bvh_build(RtBvh *b, const V3 *lo, const V3 *hi, int n)
{
    memset(b, 0, sizeof *b);
    if (n <= 0)
        return 0;
    Builder B;
    B.plo = lo;
    B.phi = hi;
    B.cen = malloc((size_t)n * sizeof *B.cen);
    B.idx = malloc((size_t)n * sizeof *B.idx);
    B.nodes = aligned_alloc(64, ((size_t)(2 * n + 2) * sizeof(RtBvhNode) + 63) / 64 * 64);
    if (!B.cen || !B.idx || !B.nodes) {
        free(B.cen); free(B.idx); free(B.nodes);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        B.idx[i] = (uint32_t)i;
        B.cen[i][0] = 0.5 * (lo[i].x + hi[i].x);
        B.cen[i][1] = 0.5 * (lo[i].y + hi[i].y);
        B.cen[i][2] = 0.5 * (lo[i].z + hi[i].z);
    }
    memset(&B.nodes[1], 0, sizeof B.nodes[1]);   /* slot 1 unused: pairs start at even slots */
    B.nnodes = 2;
    build(&B, 0, 0, n, 0);
    free(B.cen);
    b->nodes = B.nodes;
    b->nnodes = B.nnodes;
    b->order = B.idx;
    b->nprims = n;
    return 0;
}

void rt_bvh_free(RtBvh *b)
{
    free(b->nodes);
    free(b->order);
    memset(b, 0, sizeof *b);
}

/* Per-ray slab data: the near/far corner of each axis chosen once by the direction's sign. */
typedef struct SlabRay {
    double o[3], inv[3];
    int near[3], far[3];
#ifdef __SSE2__
    __m128d oxy, ixy, ozz, izz;     /* the same values packed for slab2 */
#endif
} SlabRay;

#ifdef __SSE2__
/* slab() computed two lanes at a time: the same six products (bb - o) * inv, and per axis the
 * smaller / larger of the two as near / far, which is what the sign choice in slab() picks
 * (lo <= hi and the rounding of (x - o) * inv is monotone in x). The maxima / minima of the
 * candidates do not depend on their order: no NaN can occur (inv is finite and non-zero, see
 * rt_bvh_traverse). Returns the same value as slab(). */
static inline double slab2(const RtBvhNode *n, const SlabRay *r, double tmin, double tmax)
{
    __m128 v0 = _mm_loadu_ps(&n->bb[0]);                /* lx ly lz hx */
    __m128 v1 = _mm_loadu_ps(&n->bb[2]);                /* lz hx hy hz */
    __m128d lxy = _mm_cvtps_pd(v0);
    __m128d hxy = _mm_cvtps_pd(_mm_shuffle_ps(v1, v1, _MM_SHUFFLE(3, 3, 2, 1)));
    __m128d lhz = _mm_cvtps_pd(_mm_shuffle_ps(v1, v1, _MM_SHUFFLE(3, 3, 3, 0)));
    __m128d a = _mm_mul_pd(_mm_sub_pd(lxy, r->oxy), r->ixy);
    __m128d b = _mm_mul_pd(_mm_sub_pd(hxy, r->oxy), r->ixy);
    __m128d z = _mm_mul_pd(_mm_sub_pd(lhz, r->ozz), r->izz);   /* t_lo_z, t_hi_z */
    __m128d zs = _mm_shuffle_pd(z, z, 1);
    __m128d nxy = _mm_min_pd(a, b), fxy = _mm_max_pd(a, b);
    __m128d nz = _mm_min_sd(z, zs), fz = _mm_max_sd(z, zs);
    __m128d n2 = _mm_max_pd(nxy, _mm_unpacklo_pd(nz, _mm_set_sd(tmin)));
    __m128d f2 = _mm_min_pd(fxy, _mm_unpacklo_pd(fz, _mm_set_sd(tmax)));
    double t0 = _mm_cvtsd_f64(_mm_max_sd(n2, _mm_unpackhi_pd(n2, n2)));
    double t1 = _mm_cvtsd_f64(_mm_min_sd(f2, _mm_unpackhi_pd(f2, f2)));
    return t0 <= t1 ? t0 : HUGE_VAL;
}
#endif

/* Returns the entry distance, or HUGE_VAL on a miss. */
static inline double slab(const RtBvhNode *n, const SlabRay *r, double tmin, double tmax)
{
    double tnx = (n->bb[r->near[0]] - r->o[0]) * r->inv[0];
    double tny = (n->bb[r->near[1]] - r->o[1]) * r->inv[1];
    double tnz = (n->bb[r->near[2]] - r->o[2]) * r->inv[2];
    double tfx = (n->bb[r->far[0]] - r->o[0]) * r->inv[0];
    double tfy = (n->bb[r->far[1]] - r->o[1]) * r->inv[1];
    double tfz = (n->bb[r->far[2]] - r->o[2]) * r->inv[2];
    double a = tnx > tny ? tnx : tny, b = tnz > tmin ? tnz : tmin;
    double c = tfx < tfy ? tfx : tfy, d = tfz < tmax ? tfz : tmax;
    double t0 = a > b ? a : b, t1 = c < d ? c : d;
    return t0 <= t1 ? t0 : HUGE_VAL;
}

static inline uint64_t walk(const RtBvh *b, const SlabRay *srp, double tmin, double *tmax,
                            RtBvhLeafFn fn, void *ctx, const int packed)
{
#ifdef __SSE2__
#define SLAB(nd) (packed ? slab2((nd), srp, tmin, *tmax) : slab((nd), srp, tmin, *tmax))
#else
#define SLAB(nd) slab((nd), srp, tmin, *tmax)
#endif
    const RtBvhNode *nodes = b->nodes;
    uint32_t stack[128];
    double stack_t[128];
    int sp = 0;
    uint64_t visits = 1;
    if (SLAB(&nodes[0]) == HUGE_VAL)
        return visits;
    uint32_t cur = 0;
    for (;;) {
        const RtBvhNode *n = &nodes[cur];
        if (n->count) {
            for (uint32_t i = 0; i < n->count; i++)
                fn(ctx, b->order[n->idx + i], tmax);
        } else {
            uint32_t l = n->idx, r = n->idx + 1;
            double tl = SLAB(&nodes[l]);
            double tr = SLAB(&nodes[r]);
            visits += 2;
            if (tl != HUGE_VAL) {
                if (tr != HUGE_VAL) {
                    if (tr < tl) { uint32_t s = l; l = r; r = s; double st = tl; tl = tr; tr = st; }
                    if (sp < 128) { stack[sp] = r; stack_t[sp] = tr; sp++; }
                }
                cur = l;
                continue;
            }
            if (tr != HUGE_VAL) {
                cur = r;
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
        cur = stack[sp];
    }
#undef SLAB
}

uint64_t rt_bvh_traverse(const RtBvh *b, V3 o, V3 d, double tmin, double *tmax,
                         RtBvhLeafFn fn, void *ctx)
{
    if (b->nnodes == 0)
        return 0;
    SlabRay sr;
    double org[3] = {o.x, o.y, o.z};
    double dir[3] = {d.x, d.y, d.z};
    for (int i = 0; i < 3; i++) {
        double v = dir[i];
        if (v == 0.0) v = 1e-300;            /* keeps 0 * inf out of the slab test */
        sr.o[i] = org[i];
        sr.inv[i] = 1.0 / v;
        sr.near[i] = v >= 0 ? i : 3 + i;
        sr.far[i] = v >= 0 ? 3 + i : i;
    }
#ifdef __SSE2__
    /* the packed test needs finite, non-zero 1/v on every axis (no 0 * inf): otherwise the
     * scalar one, whose comparisons settle NaNs in their own way */
    bool ok = isfinite(sr.o[0]) && isfinite(sr.o[1]) && isfinite(sr.o[2]) &&
              isfinite(sr.inv[0]) && isfinite(sr.inv[1]) && isfinite(sr.inv[2]) &&
              sr.inv[0] != 0.0 && sr.inv[1] != 0.0 && sr.inv[2] != 0.0;
    if (ok) {
        sr.oxy = _mm_set_pd(sr.o[1], sr.o[0]);
        sr.ixy = _mm_set_pd(sr.inv[1], sr.inv[0]);
        sr.ozz = _mm_set1_pd(sr.o[2]);
        sr.izz = _mm_set1_pd(sr.inv[2]);
        return walk(b, &sr, tmin, tmax, fn, ctx, 1);
    }
#endif
    return walk(b, &sr, tmin, tmax, fn, ctx, 0);
}

static inline bool contains(const RtBvhNode *n, const double p[3])
{
    return p[0] >= n->bb[0] && p[0] <= n->bb[3] && p[1] >= n->bb[1] && p[1] <= n->bb[4] &&
           p[2] >= n->bb[2] && p[2] <= n->bb[5];
}

bool rt_bvh_point(const RtBvh *b, V3 p, RtBvhPointFn fn, void *ctx)
{
    if (b->nnodes == 0)
        return false;
    double q[3] = {p.x, p.y, p.z};
    uint32_t stack[128];
    int sp = 0;
    if (!contains(&b->nodes[0], q))
        return false;
    stack[sp++] = 0;
    while (sp > 0) {
        const RtBvhNode *n = &b->nodes[stack[--sp]];
        if (n->count) {
            for (uint32_t i = 0; i < n->count; i++)
                if (fn(ctx, b->order[n->idx + i]))
                    return true;
            continue;
        }
        for (uint32_t c = n->idx; c < n->idx + 2; c++)
            if (contains(&b->nodes[c], q) && sp < 128)
                stack[sp++] = c;
    }
    return false;
}
