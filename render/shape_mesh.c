/* shape_mesh.c — mesh / mesh2 geometry: the per-mesh binned-SAH BVH, the watertight
 * (Woop–Benthin–Wald) ray–triangle test, smooth normals, inside_vector tests, shape ops. */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <stddef.h>
#include <sys/mman.h>
#include "render/mesh.h"
#include "render/shape.h"
#include "render/scene.h"

#define MESH_TOL 1.0e-6      /* POV-Ray 3.7 mesh.cpp DEPTH_TOLERANCE */
#define NBINS 16
#define LEAF_MAX 4
#define STACK 128

/* Scratch memory for the build: big blocks are fresh mappings advised as huge pages (a 1M-face
 * mesh needs 28 MB of prims; 4 KB page faults would cost more than binning them). */
static void *scratch_alloc(size_t n)
{
    if (n < ((size_t)4 << 20)) return malloc(n);
    void *p = mmap(NULL, n, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return NULL;
#ifdef MADV_HUGEPAGE
    madvise(p, n, MADV_HUGEPAGE);
#endif
    return p;
}

static void scratch_free(void *p, size_t n)
{
    if (!p) return;
    if (n < ((size_t)4 << 20)) free(p);
    else munmap(p, n);
}

/* the float next to f towards -inf / +inf (f finite) */
static float f_next(float f, int up)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    if ((b & 0x7fffffffu) == 0) b = up ? 1u : 0x80000001u;       /* +-0 */
    else if ((b >> 31) == (uint32_t)!up) b++;                      /* away from zero */
    else b--;                                                      /* towards zero */
    memcpy(&f, &b, sizeof f);
    return f;
}

static float f_down(double v)
{
    float f = (float)v;
    return (double)f > v ? f_next(f, 0) : f;
}

static float f_up(double v)
{
    float f = (float)v;
    return (double)f < v ? f_next(f, 1) : f;
}

/* ---- construction --------------------------------------------------------------------- */

/* Binned SAH over primitive boxes quantised to 16 bits over the mesh bounds (rounded outward,
 * so every box still holds its face): 16 bytes a face, integer binning. Partitioned by value
 * (no index array), so every pass over a node reads memory sequentially; a node costs two
 * passes over its faces: binning (which also yields both children's bounds) and the partition.
 * The centroid is never stored: lo + hi (twice the centroid) is what the splits compare. */
typedef struct Prim { uint16_t lo[3], hi[3]; uint32_t id; } Prim;
#define QMAX 65535

typedef struct Bld {
    Prim *pr;
    RtMeshNode *nodes;
    uint32_t nnodes;
    double org[3], top[3], inv[3], scale[3];  /* quantisation: x = org + q * inv */
} Bld;

static inline uint32_t cen(const Prim *p, int ax) { return (uint32_t)p->lo[ax] + p->hi[ax]; }

/* the coordinate of grid value q on axis a: exact at both ends, monotonic in between */
static inline double dq(const Bld *B, int a, uint32_t q)
{
    if (q == 0) return B->org[a];
    if (q >= QMAX) return B->top[a];
    return B->org[a] + (double)q * B->inv[a];
}

/* grid values at or below / at or above x */
static inline uint16_t q_lo(const Bld *B, int a, double x)
{
    double f = (x - B->org[a]) * B->scale[a];
    uint32_t q = f <= 0 ? 0 : f >= QMAX ? QMAX : (uint32_t)f;    /* truncation: floor */
    while (q > 0 && dq(B, a, q) > x) q--;
    return (uint16_t)q;
}

static inline uint16_t q_hi(const Bld *B, int a, double x)
{
    double f = (x - B->org[a]) * B->scale[a];
    uint32_t q = f <= 0 ? 0 : f >= QMAX ? QMAX : (uint32_t)f;
    if (q < QMAX && (double)q < f) q++;                            /* ceil */
    while (q < QMAX && dq(B, a, q) < x) q++;
    return (uint16_t)q;
}

/* Partial quickselect: pr[first..first+count) split at the median centroid on axis ax. */
static void median_split(Bld *B, int first, int count, int ax)
{
    int lo = first, hi = first + count - 1, k = first + count / 2;
    while (lo < hi) {
        uint32_t piv = cen(&B->pr[(lo + hi) / 2], ax);
        int i = lo, j = hi;
        while (i <= j) {
            while (cen(&B->pr[i], ax) < piv) i++;
            while (cen(&B->pr[j], ax) > piv) j--;
            if (i <= j) { Prim t = B->pr[i]; B->pr[i] = B->pr[j]; B->pr[j] = t; i++; j--; }
        }
        if (k <= j) hi = j;
        else if (k >= i) lo = i;
        else break;
    }
}

/* an integer box: lo[3] then hi[3] */
static inline void qempty(uint32_t *b)
{
    b[0] = b[1] = b[2] = UINT32_MAX;
    b[3] = b[4] = b[5] = 0;
}

static inline uint32_t umin(uint32_t a, uint32_t b) { return a < b ? a : b; }
static inline uint32_t umax(uint32_t a, uint32_t b) { return a > b ? a : b; }

static inline void qgrow_prim(uint32_t *b, const Prim *p)
{
    b[0] = umin(b[0], p->lo[0]); b[1] = umin(b[1], p->lo[1]); b[2] = umin(b[2], p->lo[2]);
    b[3] = umax(b[3], p->hi[0]); b[4] = umax(b[4], p->hi[1]); b[5] = umax(b[5], p->hi[2]);
}

static inline void qgrow(uint32_t *b, const uint32_t *c)
{
    b[0] = umin(b[0], c[0]); b[1] = umin(b[1], c[1]); b[2] = umin(b[2], c[2]);
    b[3] = umax(b[3], c[3]); b[4] = umax(b[4], c[4]); b[5] = umax(b[5], c[5]);
}

/* half the surface area, in scene units */
static inline double qarea(const Bld *B, const uint32_t *b)
{
    if (b[3] < b[0] || b[4] < b[1] || b[5] < b[2]) return 0.0;
    double x = (b[3] - b[0]) * B->inv[0], y = (b[4] - b[1]) * B->inv[1], z = (b[5] - b[2]) * B->inv[2];
    return x * y + y * z + z * x;
}

/* bin of centroid c in [lo, lo + ext]: ((c - lo) * k) >> 32 with k = floor(nb 2^32 / (ext + 1))
 * is below nb for every c in range (ext < 2^17, so the product fits in 64 bits) */
static inline int bin_of(uint32_t c, uint32_t lo, uint64_t k)
{
    return (int)(((uint64_t)(c - lo) * k) >> 32);
}

/* bounds of pr[first..first+count) */
static void range_bounds(const Bld *B, int first, int count, uint32_t *bb)
{
    qempty(bb);
    for (int i = first; i < first + count; i++) qgrow_prim(bb, &B->pr[i]);
}

typedef struct Bin { uint32_t bb[6]; int n; } Bin;

/* The bins of one node: on its widest axis (binning all three costs 3x, and measured on the
 * benchmark meshes the trees trace within 2 % of the three-axis ones). The centroids (lo + hi)
 * lie in [2 lo, 2 hi] of the node's bounds. */
typedef struct BinSet {
    int ax, nb;
    uint32_t clo;
    uint64_t k;                 /* 0: the node is flat on every axis (no split by bins) */
    Bin b[NBINS];
} BinSet;

static void binset_init(BinSet *s, const Bld *B, const uint32_t *bb, int count)
{
    s->nb = count < NBINS ? (count > 1 ? count : 1) : NBINS;
    s->ax = 0;
    double wext = -1;
    for (int a = 0; a < 3; a++) {
        double ext = (double)(bb[3 + a] - bb[a]) * B->inv[a];
        if (ext > wext) { wext = ext; s->ax = a; }
    }
    s->clo = 2 * bb[s->ax];
    uint32_t cext = 2 * (bb[3 + s->ax] - bb[s->ax]);
    s->k = cext > 0 ? ((uint64_t)s->nb << 32) / ((uint64_t)cext + 1) : 0;
    for (int b = 0; b < s->nb; b++) { qempty(s->b[b].bb); s->b[b].n = 0; }
}

static inline void binset_add(BinSet *s, const Prim *p)
{
    Bin *bn = &s->b[bin_of(cen(p, s->ax), s->clo, s->k)];
    bn->n++;
    qgrow_prim(bn->bb, p);
}

/* Node ni covers pr[first..first+count) with (grid) bounds bb; bs: its faces already binned
 * (by the parent's partition pass), or NULL. Each level costs one pass over its faces: the
 * partition, which bins every face into its child's bins on the way. */
static void build(Bld *B, uint32_t ni, int first, int count, const uint32_t *bb, BinSet *bs,
                  int depth)
{
    RtMeshNode *node = &B->nodes[ni];
    for (int a = 0; a < 3; a++) {
        node->lo[a] = f_down(dq(B, a, bb[a]));
        node->hi[a] = f_up(dq(B, a, bb[3 + a]));
    }
    if (count <= 3) {
        node->idx = (uint32_t)first;
        node->count = (uint32_t)count;
        return;
    }
    BinSet own;
    if (!bs) {
        bs = &own;
        binset_init(bs, B, bb, count);
        if (bs->k)
            for (int i = first; i < first + count; i++) binset_add(bs, &B->pr[i]);
    }
    int nb = bs->nb, ax = bs->ax;
    int best_split = -1;
    double best_cost = HUGE_VAL;
    if (bs->k) {
        double rarea[NBINS];
        int rcnt[NBINS];
        uint32_t acc[6];
        qempty(acc);
        int c = 0;
        for (int i = nb - 1; i > 0; i--) {
            qgrow(acc, bs->b[i].bb);
            c += bs->b[i].n;
            rarea[i] = qarea(B, acc);
            rcnt[i] = c;
        }
        qempty(acc);
        c = 0;
        for (int i = 0; i < nb - 1; i++) {
            qgrow(acc, bs->b[i].bb);
            c += bs->b[i].n;
            if (c == 0 || rcnt[i + 1] == 0) continue;
            double cost = qarea(B, acc) * c + rarea[i + 1] * rcnt[i + 1];
            if (cost < best_cost) { best_cost = cost; best_split = i; }
        }
    }
    double area = qarea(B, bb);
    double split_cost = area > 0 ? 0.3 + best_cost / area : HUGE_VAL;
    if (count <= LEAF_MAX && (best_split < 0 || (double)count <= split_cost)) {
        node->idx = (uint32_t)first;
        node->count = (uint32_t)count;
        return;
    }
    int mid;
    uint32_t lbb[6], rbb[6];
    BinSet *lbs = NULL, *rbs = NULL;
    BinSet L, R;
    if (best_split < 0 || depth > 60) {
        median_split(B, first, count, ax);
        mid = first + count / 2;
        range_bounds(B, first, mid - first, lbb);
        range_bounds(B, mid, first + count - mid, rbb);
    } else {
        qempty(lbb);
        qempty(rbb);
        int lcount = 0;
        for (int b = 0; b < nb; b++) {
            if (!bs->b[b].n) continue;
            qgrow(b <= best_split ? lbb : rbb, bs->b[b].bb);
            if (b <= best_split) lcount += bs->b[b].n;
        }
        binset_init(&L, B, lbb, lcount);
        binset_init(&R, B, rbb, count - lcount);
        uint64_t pk = bs->k;
        uint32_t pclo = bs->clo;
        int i = first, j = first + count - 1;
        while (i <= j) {
            if (bin_of(cen(&B->pr[i], ax), pclo, pk) <= best_split) {
                if (L.k) binset_add(&L, &B->pr[i]);
                i++;
            } else {
                Prim t = B->pr[i];
                B->pr[i] = B->pr[j];
                B->pr[j] = t;
                if (R.k) binset_add(&R, &B->pr[j]);
                j--;
            }
        }
        mid = i;
        lbs = &L;
        rbs = &R;
    }
    uint32_t left = B->nnodes;
    B->nnodes += 2;
    node->idx = left;
    node->count = 0;
    build(B, left, first, mid - first, lbb, lbs, depth + 1);
    build(B, left + 1, mid, first + count - mid, rbb, rbs, depth + 1);
}

bool rt_mesh_face_degenerate(const float *a, const float *b, const float *c)
{
    double e1[3], e2[3];
    for (int i = 0; i < 3; i++) { e1[i] = (double)b[i] - a[i]; e2[i] = (double)c[i] - a[i]; }
    double nx = e1[1] * e2[2] - e1[2] * e2[1];
    double ny = e1[2] * e2[0] - e1[0] * e2[2];
    double nz = e1[0] * e2[1] - e1[1] * e2[0];
    return nx == 0.0 && ny == 0.0 && nz == 0.0;
}

/* new[i] = old[ids[i]] for an n-face index array, through scratch of n entries */
static void gather3(uint32_t (*a)[3], const uint32_t *ids, uint32_t (*tmp)[3], uint32_t n)
{
    for (uint32_t i = 0; i < n; i++) memcpy(tmp[i], a[ids[i]], sizeof tmp[i]);
    memcpy(a, tmp, (size_t)n * sizeof *tmp);
}

int rt_mesh_build(RtMesh *m, void *(*alloc)(void *ctx, size_t n), void *ctx)
{
    uint32_t n = m->nf;
    m->nodes = NULL;
    m->nnodes = 0;
    m->lo = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
    m->hi = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    if (n == 0) return 0;
    Bld B;
    size_t prsize = (size_t)n * sizeof *B.pr;
    B.pr = scratch_alloc(prsize);
    /* nodes go straight into long-lived memory: a big arena block is a fresh mapping, so the
     * unused tail of the 2n + 2 worst case is never touched (no copy, no extra RSS) */
    B.nodes = alloc(ctx, (size_t)(2 * n + 2) * sizeof *B.nodes + 64);
    if (!B.pr || !B.nodes) goto oom;
    /* sibling pairs (even index, 2 x 32 bytes) on one 64-byte cache line */
    B.nodes = (RtMeshNode *)(void *)(((uintptr_t)B.nodes + 63) & ~(uintptr_t)63);
    float rlo[3] = {INFINITY, INFINITY, INFINITY}, rhi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t i = 0; i < n; i++)
        for (int c = 0; c < 3; c++) {
            const float *p = m->v[m->f[i][c]];
            for (int a = 0; a < 3; a++) {
                rlo[a] = p[a] < rlo[a] ? p[a] : rlo[a];
                rhi[a] = p[a] > rhi[a] ? p[a] : rhi[a];
            }
        }
    for (int a = 0; a < 3; a++) {
        double ext = (double)rhi[a] - rlo[a];
        B.org[a] = rlo[a];
        B.top[a] = rhi[a];
        B.inv[a] = ext / QMAX;
        B.scale[a] = ext > 0 ? QMAX / ext : 0.0;
    }
    for (uint32_t i = 0; i < n; i++) {
        const float *a = m->v[m->f[i][0]], *b = m->v[m->f[i][1]], *c = m->v[m->f[i][2]];
        for (int k = 0; k < 3; k++) {
            float lo = a[k] < b[k] ? a[k] : b[k], hi = a[k] > b[k] ? a[k] : b[k];
            if (c[k] < lo) lo = c[k];
            if (c[k] > hi) hi = c[k];
            B.pr[i].lo[k] = q_lo(&B, k, lo);
            B.pr[i].hi[k] = q_hi(&B, k, hi);
        }
        B.pr[i].id = i;
    }
    memset(&B.nodes[1], 0, sizeof B.nodes[1]);
    B.nnodes = 2;
    uint32_t bb[6];
    range_bounds(&B, 0, (int)n, bb);
    build(&B, 0, 0, (int)n, bb, NULL, 0);
    /* faces into leaf order (so no index indirection while tracing), without extra memory:
     * the ids are packed into the front of the prim array (entry i is written before prim
     * i's id is read... and never over a later prim), its other 12 bytes a face serve as the
     * scratch each index array is gathered through */
    {
        uint32_t *ids = (uint32_t *)(void *)B.pr;
        for (uint32_t i = 0; i < n; i++) ids[i] = B.pr[i].id;
        uint32_t (*tmp)[3] = (uint32_t (*)[3])(void *)(ids + n);
        if (m->fuv && m->fuv != m->f) gather3(m->fuv, ids, tmp, n);
        if (m->fn && m->fn != m->f) gather3(m->fn, ids, tmp, n);
        gather3(m->f, ids, tmp, n);
    }
    m->nodes = B.nodes;
    m->nnodes = B.nnodes;
    scratch_free(B.pr, prsize);
    for (uint32_t i = 0; i < m->nnodes; i++) {      /* round the float bounds outward */
        RtMeshNode *nd = &m->nodes[i];
        for (int k = 0; k < 3; k++) {
            double ext = fabs((double)nd->lo[k]) + fabs((double)nd->hi[k]);
            nd->lo[k] = f_down((double)nd->lo[k] - ext * 1e-7);
            nd->hi[k] = f_up((double)nd->hi[k] + ext * 1e-7);
        }
    }
    m->lo = v3(m->nodes[0].lo[0], m->nodes[0].lo[1], m->nodes[0].lo[2]);
    m->hi = v3(m->nodes[0].hi[0], m->nodes[0].hi[1], m->nodes[0].hi[2]);
    return 0;
oom:
    scratch_free(B.pr, prsize);
    return -1;
}

/* ---- traversal ---------------------------------------------------------------------------- */

typedef struct WRay {
    double o[3], inv[3];
    int kx, ky, kz;
    double sx, sy, sz;
    int nearx, neary, nearz;   /* 0: use lo as the near plane, 1: hi */
} WRay;

static void wray_init(WRay *r, V3 o, V3 d)
{
    double dd[3] = {d.x, d.y, d.z};
    r->o[0] = o.x; r->o[1] = o.y; r->o[2] = o.z;
    double ax = fabs(d.x), ay = fabs(d.y), az = fabs(d.z);
    int kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (dd[kz] < 0) { int t = kx; kx = ky; ky = t; }
    r->kx = kx; r->ky = ky; r->kz = kz;
    r->sx = dd[kx] / dd[kz];
    r->sy = dd[ky] / dd[kz];
    r->sz = 1.0 / dd[kz];
    for (int i = 0; i < 3; i++) {
        double v = dd[i] == 0.0 ? 1e-300 : dd[i];
        r->inv[i] = 1.0 / v;
    }
    r->nearx = dd[0] < 0; r->neary = dd[1] < 0; r->nearz = dd[2] < 0;
}

/* Entry distance of the node, or HUGE_VAL when the ray misses it within (tmin, tmax). */
static inline double wslab(const RtMeshNode *n, const WRay *r, double tmin, double tmax)
{
    const float *lo = n->lo, *hi = n->hi;
    double tnx = ((r->nearx ? hi[0] : lo[0]) - r->o[0]) * r->inv[0];
    double tfx = ((r->nearx ? lo[0] : hi[0]) - r->o[0]) * r->inv[0];
    double tny = ((r->neary ? hi[1] : lo[1]) - r->o[1]) * r->inv[1];
    double tfy = ((r->neary ? lo[1] : hi[1]) - r->o[1]) * r->inv[1];
    double tnz = ((r->nearz ? hi[2] : lo[2]) - r->o[2]) * r->inv[2];
    double tfz = ((r->nearz ? lo[2] : hi[2]) - r->o[2]) * r->inv[2];
    double t0 = tnx > tny ? tnx : tny;
    if (tnz > t0) t0 = tnz;
    if (tmin > t0) t0 = tmin;
    double t1 = tfx < tfy ? tfx : tfy;
    if (tfz < t1) t1 = tfz;
    if (tmax < t1) t1 = tmax;
    return t0 <= t1 ? t0 : HUGE_VAL;
}

/* Watertight test: edge functions of the triangle projected along the ray (shared edges give
 * exactly opposite values, so a ray cannot slip between two triangles). Returns t or -1. */
static inline double wtri(const WRay *r, const float *pa, const float *pb, const float *pc)
{
    int kx = r->kx, ky = r->ky, kz = r->kz;
    double az_ = pa[kz] - r->o[kz], bz_ = pb[kz] - r->o[kz], cz_ = pc[kz] - r->o[kz];
    double ax = (pa[kx] - r->o[kx]) - r->sx * az_, ay = (pa[ky] - r->o[ky]) - r->sy * az_;
    double bx = (pb[kx] - r->o[kx]) - r->sx * bz_, by = (pb[ky] - r->o[ky]) - r->sy * bz_;
    double cx = (pc[kx] - r->o[kx]) - r->sx * cz_, cy = (pc[ky] - r->o[ky]) - r->sy * cz_;
    double u = cx * by - cy * bx;
    double v = ax * cy - ay * cx;
    double w = bx * ay - by * ax;
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return -1.0;
    double det = u + v + w;
    if (det == 0.0) return -1.0;
    double tt = (u * az_ + v * bz_ + w * cz_) * r->sz;
    return tt / det;
}

/* The k (<= RT_SH_MAX_ROOTS) nearest hits with tmin < t < tmax, sorted; returns how many.
 * any: the first hit found ends the search (shadow rays: it need not be the nearest). */
static int mesh_hits(const RtMesh *m, V3 o, V3 d, double tmin, double tmax, int k, RtRoot *out,
                     int any)
{
    if (!m->nnodes) return 0;
    WRay r;
    wray_init(&r, o, d);
    const RtMeshNode *nodes = m->nodes;
    uint32_t stack[STACK];
    double stack_t[STACK];
    int sp = 0, n = 0;
    double lim = tmax;                 /* hits beyond this cannot enter the list */
    if (wslab(&nodes[0], &r, tmin, lim) == HUGE_VAL) return 0;
    uint32_t cur = 0;
    for (;;) {
        const RtMeshNode *nd = &nodes[cur];
        if (nd->count) {
            for (uint32_t i = nd->idx, e = nd->idx + nd->count; i < e; i++) {
                const uint32_t *f = m->f[i];
                double t = wtri(&r, m->v[f[0]], m->v[f[1]], m->v[f[2]]);
                if (!(t > tmin && t < lim)) continue;
                int j = n < k ? n++ : k - 1;           /* insertion into the sorted list */
                while (j > 0 && out[j - 1].t > t) { out[j] = out[j - 1]; j--; }
                out[j].t = t;
                out[j].sub = (int)i;
                if (any) return n;
                if (n == k) lim = out[k - 1].t;
            }
        } else {
            uint32_t l = nd->idx, rr = nd->idx + 1;
            double tl = wslab(&nodes[l], &r, tmin, lim), tr = wslab(&nodes[rr], &r, tmin, lim);
            if (tl != HUGE_VAL) {
                if (tr != HUGE_VAL) {
                    if (tr < tl) { uint32_t sw = l; l = rr; rr = sw; double st = tl; tl = tr; tr = st; }
                    if (sp < STACK) { stack[sp] = rr; stack_t[sp] = tr; sp++; }
                }
                cur = l;
                continue;
            }
            if (tr != HUGE_VAL) { cur = rr; continue; }
        }
        for (;;) {
            if (sp == 0) return n;
            sp--;
            if (stack_t[sp] <= lim) break;
        }
        cur = stack[sp];
    }
}

int rt_mesh_nearest(const RtMesh *m, V3 o, V3 d, double tmin, double tmax, double *tout)
{
    RtRoot h;
    if (!mesh_hits(m, o, d, tmin, tmax, 1, &h, 0)) return -1;
    *tout = h.t;
    return h.sub;
}

int rt_mesh_count(const RtMesh *m, V3 o, V3 d, double tmin)
{
    if (!m->nnodes) return 0;
    WRay r;
    wray_init(&r, o, d);
    uint32_t stack[STACK];
    int sp = 0, cnt = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        const RtMeshNode *n = &m->nodes[stack[--sp]];
        if (wslab(n, &r, tmin, HUGE_VAL) == HUGE_VAL) continue;
        if (n->count) {
            for (uint32_t i = n->idx, e = n->idx + n->count; i < e; i++) {
                const uint32_t *f = m->f[i];
                double t = wtri(&r, m->v[f[0]], m->v[f[1]], m->v[f[2]]);
                if (t > tmin) cnt++;
            }
        } else if (sp + 2 <= STACK) {
            stack[sp++] = n->idx;
            stack[sp++] = n->idx + 1;
        }
    }
    return cnt;
}

static V3 fv(const float *p) { return v3(p[0], p[1], p[2]); }

V3 rt_mesh_normal(const RtMesh *m, uint32_t face, V3 p)
{
    const uint32_t *f = m->f[face];
    V3 a = fv(m->v[f[0]]), b = fv(m->v[f[1]]), c = fv(m->v[f[2]]);
    V3 ng = v3_cross(v3_sub(b, a), v3_sub(c, a));
    if (!m->fn || m->fn[face][0] == RT_MESH_FLAT) return ng;
    double nn = v3_dot(ng, ng);
    if (!(nn > 0)) return ng;
    double l1 = v3_dot(v3_cross(v3_sub(c, b), v3_sub(p, b)), ng) / nn;   /* weight of a */
    double l2 = v3_dot(v3_cross(v3_sub(a, c), v3_sub(p, c)), ng) / nn;   /* weight of b */
    double l3 = 1.0 - l1 - l2;
    const uint32_t *fn = m->fn[face];
    V3 r = v3_add(v3_add(v3_scale(fv(m->vn[fn[0]]), l1), v3_scale(fv(m->vn[fn[1]]), l2)),
                  v3_scale(fv(m->vn[fn[2]]), l3));
    return v3_dot(r, r) > 0 ? r : ng;
}

/* ---- shape operations ---------------------------------------------------------------------- */

/* A mesh with an inside_vector is a solid that CSG may cut: it reports its RT_SH_MAX_ROOTS
 * nearest crossings (CSG keeps the ones inside/outside the other operands); an open mesh only
 * its nearest hit (all a nearest-hit query needs, and the cheapest traversal). */
static int mesh_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    const RtMesh *m = o->u.mesh.m;
    return mesh_hits(m, ro, rd, tmin, tmax, m->has_inside ? RT_SH_MAX_ROOTS : 1, out, 0);
}

int rt_mesh_isect_any(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    return mesh_hits(o->u.mesh.m, ro, rd, tmin, tmax, 1, out, 1);
}

static V3 mesh_normal(const RgObject *o, V3 p, int sub)
{
    return rt_mesh_normal(o->u.mesh.m, (uint32_t)sub, p);
}

static bool mesh_inside(const RgObject *o, V3 p)
{
    const RtMesh *m = o->u.mesh.m;
    if (!m->has_inside) return false;      /* POV-Ray: a mesh without inside_vector has no inside */
    const RtMesh *w = m->whole ? m->whole : m;
    return (rt_mesh_count(w, p, m->inside_vec, 0.0) & 1) != 0;
}

static bool mesh_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    const RtMesh *m = o->u.mesh.m;
    *lo = m->lo;
    *hi = m->hi;
    return m->nnodes > 0;
}

const RtShapeOps rt_shape_mesh = {mesh_isect, mesh_normal, mesh_inside, mesh_bounds, MESH_TOL,
                                  rt_mesh_isect_any};

/* ---- point location (per-vertex texture weights) --------------------------------------------- */

int rt_mesh_locate(const RtMesh *m, V3 p, double w[3])
{
    if (!m->nnodes) return -1;
    uint32_t stack[STACK];
    int sp = 0, best = -1;
    double best_d = HUGE_VAL;
    double q[3] = {p.x, p.y, p.z};
    double eps = 1e-6 * (1.0 + fabs(p.x) + fabs(p.y) + fabs(p.z));
    stack[sp++] = 0;
    while (sp > 0) {
        const RtMeshNode *n = &m->nodes[stack[--sp]];
        int in = 1;
        for (int k = 0; k < 3 && in; k++)
            in = q[k] >= n->lo[k] - eps && q[k] <= n->hi[k] + eps;
        if (!in) continue;
        if (!n->count) {
            if (sp + 2 <= STACK) { stack[sp++] = n->idx; stack[sp++] = n->idx + 1; }
            continue;
        }
        for (uint32_t i = n->idx; i < n->idx + n->count; i++) {
            const uint32_t *f = m->f[i];
            V3 a = fv(m->v[f[0]]), b = fv(m->v[f[1]]), c = fv(m->v[f[2]]);
            V3 ng = v3_cross(v3_sub(b, a), v3_sub(c, a));
            double nn = v3_dot(ng, ng);
            if (!(nn > 0)) continue;
            double l0 = v3_dot(v3_cross(v3_sub(c, b), v3_sub(p, b)), ng) / nn;
            double l1 = v3_dot(v3_cross(v3_sub(a, c), v3_sub(p, c)), ng) / nn;
            double l2 = 1.0 - l0 - l1;
            /* distance outside the triangle (in barycentric units) plus off the plane */
            double out = d_max(0.0, -l0) + d_max(0.0, -l1) + d_max(0.0, -l2);
            double dist = fabs(v3_dot(v3_sub(p, a), ng)) / sqrt(nn) + out * sqrt(sqrt(nn));
            if (dist < best_d) {
                best_d = dist;
                best = (int)i;
                w[0] = d_max(0.0, l0); w[1] = d_max(0.0, l1); w[2] = d_max(0.0, l2);
            }
        }
    }
    if (best >= 0) {
        double s = w[0] + w[1] + w[2];
        if (s > 0) { w[0] /= s; w[1] /= s; w[2] /= s; }
        else { w[0] = 1; w[1] = w[2] = 0; }
    }
    return best;
}

/* ---- uv coordinates (uv_mapping) ------------------------------------------------------------ */

bool rt_mesh_uv(const RgObject *o, int sub, V3 p, double *u, double *v)
{
    if (!o || o->kind != RG_MESH) return false;
    const RtMesh *m = o->u.mesh.m;
    if (sub < 0 || (uint32_t)sub >= m->nf) return false;
    if (!m->uv) { *u = *v = 0.0; return true; }
    const uint32_t *f = m->f[sub];
    const uint32_t *fu = m->fuv ? m->fuv[sub] : f;
    V3 a = fv(m->v[f[0]]), b = fv(m->v[f[1]]), c = fv(m->v[f[2]]);
    /* weight of each corner: the distance of p from the opposite edge over the corner's own
     * distance from it, measured in the triangle's plane */
    V3 ng = v3_cross(v3_sub(b, a), v3_sub(c, a));
    double nn = v3_dot(ng, ng);
    double w0 = 1.0, w1 = 0.0, w2 = 0.0;
    if (nn > 0) {
        w0 = v3_dot(v3_cross(v3_sub(c, b), v3_sub(p, b)), ng) / nn;
        w1 = v3_dot(v3_cross(v3_sub(a, c), v3_sub(p, c)), ng) / nn;
        w2 = v3_dot(v3_cross(v3_sub(b, a), v3_sub(p, a)), ng) / nn;
    }
    const double *ua = m->uv[fu[0]], *ub = m->uv[fu[1]], *uc = m->uv[fu[2]];
    *u = w0 * ua[0] + w1 * ub[0] + w2 * uc[0];
    *v = w0 * ua[1] + w1 * ub[1] + w2 * uc[1];
    return true;
}
