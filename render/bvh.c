/* bvh.c — binned-SAH BVH2 construction and near-child-first traversal. */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include "render/bvh.h"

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
    /* the children pairs in doubles for rt_bvh_walk (pairs[0] is unused: the root has none) */
    int npairs = B.nnodes / 2;
    b->pairs = aligned_alloc(64, ((size_t)npairs * sizeof(RtBvhPair) + 63) / 64 * 64);
    if (!b->pairs) {
        free(B.idx); free(B.nodes);
        return -1;
    }
    memset(&b->pairs[0], 0, sizeof b->pairs[0]);
    for (int k = 1; k < npairs; k++) {
        RtBvhPair *p = &b->pairs[k];
        memset(p, 0, sizeof *p);
        for (int c = 0; c < 2; c++) {
            const RtBvhNode *n = &B.nodes[2 * k + c];
            for (int ax = 0; ax < 3; ax++) {
                p->b[0][ax][c] = n->bb[ax];
                p->b[1][ax][c] = n->bb[3 + ax];
            }
            p->idx[c] = n->idx;
            p->count[c] = n->count;
        }
    }
    b->nodes = B.nodes;
    b->nnodes = B.nnodes;
    b->order = B.idx;
    b->nprims = n;
    return 0;
}

void rt_bvh_free(RtBvh *b)
{
    free(b->pairs);
    free(b->nodes);
    free(b->order);
    memset(b, 0, sizeof *b);
}

/* rt_bvh_traverse's leaf: the caller's function for each primitive of the leaf. */
typedef struct CbCtx { RtBvhLeafFn fn; void *ctx; } CbCtx;

static bool cb_leaf(void *ctx, const uint32_t *prims, uint32_t count, double *tmax)
{
    const CbCtx *c = ctx;
    for (uint32_t i = 0; i < count; i++)
        c->fn(c->ctx, prims[i], tmax);
    return false;
}

uint64_t rt_bvh_traverse(const RtBvh *b, V3 o, V3 d, double tmin, double *tmax,
                         RtBvhLeafFn fn, void *ctx)
{
    if (b->nnodes == 0)
        return 0;
    RtBvhRay r;
    rt_bvh_ray_init(&r, o, d);
    CbCtx c = {fn, ctx};
    return rt_bvh_walk(b, &r, tmin, tmax, cb_leaf, &c);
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
