/* csg.c — object-level queries over the render graph: transforms, CSG (union, merge,
 * intersection, difference, inverse), clipped_by and bounded_by, and object bounds. */
#include <stdlib.h>
#include <string.h>
#include "render/shape.h"
#include "render/tolerance.h"
#include "render/bvh.h"
#include "render/mesh.h"

/* The primitive kinds' operations by kind (NULL for CSG kinds); inline for the hot paths. */
static const RtShapeOps *const shape_table[RG__KIND_COUNT] = {
    [RG_SPHERE] = &rt_shape_sphere,
    [RG_BOX] = &rt_shape_box,
    [RG_PLANE] = &rt_shape_plane,
    [RG_CYLINDER] = &rt_shape_cone,
    [RG_CONE] = &rt_shape_cone,
    [RG_DISC] = &rt_shape_disc,
    [RG_QUADRIC] = &rt_shape_quadric,
    [RG_TORUS] = &rt_shape_torus,
    [RG_MESH] = &rt_shape_mesh,                  /* meshes issue (render/mesh.h) */
    [RG_TRIANGLE] = &rt_shape_triangle,
    [RG_SMOOTH_TRIANGLE] = &rt_shape_triangle,
    [RG_POLYGON] = &rt_shape_polygon,
    [RG_POLY_SURF] = &rt_shape_poly,
    [RG_BLOB] = &rt_shape_blob,                  /* H36: render/shape_blob.c */
    [RG_SUPERELLIPSOID] = &rt_shape_superellipsoid,   /* H37 */
    [RG_BICUBIC] = &rt_shape_bicubic,            /* H41: render/shape_bicubic.c */
    [RG_JULIA] = &rt_shape_julia,                /* H42: render/shape_julia.c */
    [RG_PRISM] = &rt_shape_prism,                /* H34: render/shape_prism.c */
    [RG_LATHE] = &rt_shape_lathe,                /* H35: render/shape_lathe.c */
    [RG_SOR] = &rt_shape_sor,                    /* H35: render/shape_sor.c */
};

static inline const RtShapeOps *shape_ops(RgKind k)
{
    return (unsigned)k < RG__KIND_COUNT ? shape_table[k] : NULL;
}

const RtShapeOps *rt_shape_ops(RgKind k)
{
    return shape_ops(k);
}

unsigned rt_skip_mask(unsigned ray_flags)
{
    unsigned m = 0;
    if (ray_flags & 1u) m |= RG_NO_SHADOW;       /* RT_RAY_SHADOW */
    if (ray_flags & 2u) m |= RG_NO_IMAGE;        /* RT_RAY_CAMERA */
    if (ray_flags & 4u) m |= RG_NO_REFLECTION;   /* RT_RAY_REFLECT */
    return m;
}

/* ---- a growable list of intersections (stack storage first) ---------------------------- */

typedef struct IsList { RtIsect *v; int n, cap; RtIsect buf[24]; } IsList;

static void il_init(IsList *l) { l->v = l->buf; l->n = 0; l->cap = (int)(sizeof l->buf / sizeof l->buf[0]); }
static void il_free(IsList *l) { if (l->v != l->buf) free(l->v); }
static void il_push(IsList *l, double t, V3 n, const RgObject *obj, int sub, V3 lp)
{
    if (l->n == l->cap) {
        int nc = l->cap * 2;
        RtIsect *nv = malloc((size_t)nc * sizeof *nv);
        if (!nv)
            return;                    /* out of memory: drop the hit rather than crash */
        memcpy(nv, l->v, (size_t)l->n * sizeof *nv);
        if (l->v != l->buf)
            free(l->v);
        l->v = nv;
        l->cap = nc;
    }
    RtIsect *h = &l->v[l->n++];
    h->t = t;
    h->n = n;
    h->obj = obj;
    h->sub = sub;
    h->lp = lp;
}

/* ---- per-scene BVHs over the children of big CSG nodes ---------------------------------- */

#define KID_INDEX_MIN 8       /* CSG nodes with at least this many children get a BVH */

typedef struct KidIndex {
    const RgObject *node;
    RtBvh bvh;                /* primitives: indices into node->kids (bounded children) */
    int *unb;                 /* unbounded children, tested always */
    int nunb;
} KidIndex;

struct RtGeomCtx {
    KidIndex **slot;          /* open addressing by node pointer */
    size_t mask;
    KidIndex *items;
    int nitems;
};

static size_t ptr_hash(const void *p)
{
    return (size_t)((((uintptr_t)p >> 4) * 0x9E3779B97F4A7C15ull) >> 17);
}

static const KidIndex *find_index(const RtGeomCtx *g, const RgObject *o)
{
    if (!g || o->nkids < KID_INDEX_MIN || !g->slot)
        return NULL;
    for (size_t h = ptr_hash(o) & g->mask; g->slot[h]; h = (h + 1) & g->mask)
        if (g->slot[h]->node == o)
            return g->slot[h];
    return NULL;
}

typedef struct PtrList { const RgObject **v; int n, cap; } PtrList;

static void collect_nodes(const RgObject *o, PtrList *l, int depth)
{
    if (!o || depth > 200)
        return;
    if (!shape_ops(o->kind) && o->nkids >= KID_INDEX_MIN) {
        if (l->n == l->cap) {
            int nc = l->cap ? l->cap * 2 : 16;
            const RgObject **nv = realloc(l->v, (size_t)nc * sizeof *nv);
            if (!nv)
                return;
            l->v = nv;
            l->cap = nc;
        }
        l->v[l->n++] = o;
    }
    for (int i = 0; i < o->nkids; i++)
        collect_nodes(o->kids[i], l, depth + 1);
    for (int i = 0; i < o->nclip; i++)
        collect_nodes(o->clip[i], l, depth + 1);
    if (o->bound != o->clip)
        for (int i = 0; i < o->nbound; i++)
            collect_nodes(o->bound[i], l, depth + 1);
}

static bool finite_box(V3 lo, V3 hi)
{
    return isfinite(lo.x) && isfinite(lo.y) && isfinite(lo.z) && isfinite(hi.x) &&
           isfinite(hi.y) && isfinite(hi.z);
}

RtGeomCtx *rt_geom_ctx_build(const RgScene *scene)
{
    RtGeomCtx *g = calloc(1, sizeof *g);
    if (!g)
        return NULL;
    PtrList l = {NULL, 0, 0};
    for (int i = 0; i < scene->nobjects; i++)
        collect_nodes(scene->objects[i], &l, 0);
    if (l.n == 0) {
        free(l.v);
        return g;
    }
    size_t cap = 16;
    while (cap < (size_t)l.n * 2)
        cap *= 2;
    g->slot = calloc(cap, sizeof *g->slot);
    g->items = calloc((size_t)l.n, sizeof *g->items);
    g->mask = cap - 1;
    if (!g->slot || !g->items) {
        free(l.v);
        rt_geom_ctx_free(g);
        return NULL;
    }
    for (int i = 0; i < l.n; i++) {
        const RgObject *o = l.v[i];
        size_t h = ptr_hash(o) & g->mask;
        while (g->slot[h] && g->slot[h]->node != o)
            h = (h + 1) & g->mask;
        if (g->slot[h])
            continue;                                  /* shared node: indexed once */
        KidIndex *k = &g->items[g->nitems];
        V3 *lo = malloc((size_t)o->nkids * sizeof *lo), *hi = malloc((size_t)o->nkids * sizeof *hi);
        int *map = malloc((size_t)o->nkids * sizeof *map);
        k->unb = malloc((size_t)o->nkids * sizeof *k->unb);
        int nb = 0;
        if (!lo || !hi || !map || !k->unb) {
            free(lo); free(hi); free(map); free(k->unb);
            k->unb = NULL;
            continue;
        }
        for (int j = 0; j < o->nkids; j++) {
            if (rt_obj_bounds_parent(o->kids[j], &lo[nb], &hi[nb]) && finite_box(lo[nb], hi[nb]))
                map[nb++] = j;
            else
                k->unb[k->nunb++] = j;
        }
        if (rt_bvh_build(&k->bvh, lo, hi, nb) == 0) {
            for (int j = 0; j < k->bvh.nprims; j++)      /* prim ids -> kid indices */
                k->bvh.order[j] = (uint32_t)map[k->bvh.order[j]];
            k->node = o;
            g->slot[h] = k;
            g->nitems++;
        } else {
            free(k->unb);
            k->unb = NULL;
            k->nunb = 0;
        }
        free(lo); free(hi); free(map);
    }
    free(l.v);
    return g;
}

void rt_geom_ctx_free(RtGeomCtx *g)
{
    if (!g)
        return;
    for (int i = 0; i < g->nitems; i++) {
        rt_bvh_free(&g->items[i].bvh);
        free(g->items[i].unb);
    }
    free(g->items);
    free(g->slot);
    free(g);
}

/* Candidate children of an indexed node for a ray or a point. */
typedef struct IntList { int *v; int n, cap; int buf[64]; } IntList;
static void int_init(IntList *l) { l->v = l->buf; l->n = 0; l->cap = 64; }
static void int_free(IntList *l) { if (l->v != l->buf) free(l->v); }
static void int_push(IntList *l, int x)
{
    if (l->n == l->cap) {
        int nc = l->cap * 2;
        int *nv = malloc((size_t)nc * sizeof *nv);
        if (!nv)
            return;
        memcpy(nv, l->v, (size_t)l->n * sizeof *nv);
        if (l->v != l->buf)
            free(l->v);
        l->v = nv;
        l->cap = nc;
    }
    l->v[l->n++] = x;
}
static void cand_fn(void *ctx, uint32_t prim, double *tmax) { (void)tmax; int_push(ctx, (int)prim); }

static void ray_candidates(const KidIndex *k, V3 ro, V3 rd, double tmin, double tmax, IntList *out)
{
    rt_bvh_traverse(&k->bvh, ro, rd, tmin, &tmax, cand_fn, out);
    for (int i = 0; i < k->nunb; i++)
        int_push(out, k->unb[i]);
}

typedef struct PointQ {
    const RtGeomCtx *g;
    const RgObject *node;
    bool if0, ir;
    V3 p;
    int except;
    unsigned skip;
} PointQ;

static bool point_fn(void *ctx, uint32_t prim)
{
    PointQ *q = ctx;
    int j = (int)prim;
    const RgObject *k = q->node->kids[j];
    if (j == q->except || (k->flags & q->skip))
        return false;
    return rt_obj_inside(q->g, k, j == 0 ? q->if0 : q->ir, q->p);
}

/* Whether p is inside any child of indexed node (except kid `except`, skipping flagged ones). */
static bool any_inside_indexed(const RtGeomCtx *g, const KidIndex *k, bool if0, bool ir, V3 p,
                               int except, unsigned skip)
{
    PointQ q = {g, k->node, if0, ir, p, except, skip};
    for (int i = 0; i < k->nunb; i++)
        if (point_fn(&q, (uint32_t)k->unb[i]))
            return true;
    return rt_bvh_point(&k->bvh, p, point_fn, &q);
}

/* ---- CSG modes: inverse is pushed down to the children (De Morgan), as POV-Ray does ------- */

enum { M_UNION, M_MERGE, M_ISECT };

/* Mode of CSG node o under total inversion inv; *inv_all / *inv_first give the inversion of
 * kids[1..] and kids[0]. */
static int csg_mode(const RgObject *o, bool inv, bool *inv_first, bool *inv_rest)
{
    switch (o->kind) {
    case RG_UNION:
    case RG_MERGE:
        *inv_first = *inv_rest = inv;
        return inv ? M_ISECT : (o->kind == RG_UNION ? M_UNION : M_MERGE);
    case RG_INTERSECTION:
        *inv_first = *inv_rest = inv;
        return inv ? M_MERGE : M_ISECT;
    default: /* RG_DIFFERENCE: A ∩ ¬B ∩ ¬C; inverted: ¬A ∪ B ∪ C (merge) */
        *inv_first = inv;
        *inv_rest = !inv;
        return inv ? M_MERGE : M_ISECT;
    }
}

static bool in_clip(const RtGeomCtx *g, const RgObject *o, V3 p)
{
    for (int i = 0; i < o->nclip; i++)
        if (!rt_obj_inside(g, o->clip[i], false, p))
            return false;
    return true;
}

bool rt_obj_inside(const RtGeomCtx *g, const RgObject *o, bool inv, V3 p)
{
    if (o->nclip && !in_clip(g, o, p))
        return false;
    if (o->xf)
        p = xf_inv_point(o->xf, p);
    inv = inv != ((o->flags & RG_INVERSE) != 0);
    const RtShapeOps *ops = shape_ops(o->kind);
    if (ops)
        return ops->inside(o, p) != inv;
    bool if0, ir;
    int mode = csg_mode(o, inv, &if0, &ir);
    if (mode != M_ISECT && !if0 && !ir) {     /* an inverted child's inside is unbounded */
        const KidIndex *k = find_index(g, o);
        if (k)
            return any_inside_indexed(g, k, if0, ir, p, -1, 0);
    }
    for (int i = 0; i < o->nkids; i++) {
        bool in = rt_obj_inside(g, o->kids[i], i == 0 ? if0 : ir, p);
        if (mode == M_ISECT) {
            if (!in)
                return false;
        } else if (in) {
            return true;
        }
    }
    return mode == M_ISECT && o->nkids > 0;
}

static void obj_all(const RtGeomCtx *g, const RgObject *o, bool inv, V3 ro, V3 rd, double tmin, double tmax,
                    unsigned skip, IsList *out, uint64_t *tests);

/* bounded_by: POV skips the object unless the ray hits every bound or starts inside it. */
static bool ray_in_bound(const RtGeomCtx *g, const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, uint64_t *tests)
{
    for (int i = 0; i < o->nbound; i++) {
        RtIsect h;
        if (rt_obj_nearest(g, o->bound[i], ro, rd, tmin, tmax, 0, &h, tests))
            continue;
        if (!rt_obj_inside(g, o->bound[i], false, v3_madd(ro, rd, tmin)))
            return false;
    }
    return true;
}

/* All hits of CSG node o's children, ray and result in o's local space. */
static void csg_collect(const RtGeomCtx *g, const RgObject *o, bool inv, V3 ro, V3 rd, double tmin,
                        double tmax, unsigned skip, IsList *out, uint64_t *tests)
{
    bool if0, ir;
    int mode = csg_mode(o, inv, &if0, &ir);
    /* the index answers "inside any child" only for children that are not inverted */
    const KidIndex *ki = mode != M_ISECT && !if0 && !ir ? find_index(g, o) : NULL;
    IntList cand;
    int_init(&cand);
    if (ki)
        ray_candidates(ki, ro, rd, tmin, tmax, &cand);
    int ncand = ki ? cand.n : o->nkids;
    IsList tmp;
    il_init(&tmp);
    for (int c = 0; c < ncand; c++) {
        int i = ki ? cand.v[c] : c;
        const RgObject *k = o->kids[i];
        bool kinv = i == 0 ? if0 : ir;
        if (mode == M_UNION) {
            if (!(k->flags & skip))
                obj_all(g, k, kinv, ro, rd, tmin, tmax, skip, out, tests);
            continue;
        }
        if (mode == M_MERGE && (k->flags & skip))
            continue;
        tmp.n = 0;
        obj_all(g, k, kinv, ro, rd, tmin, tmax, skip, &tmp, tests);
        for (int h = 0; h < tmp.n; h++) {
            V3 p = v3_madd(ro, rd, tmp.v[h].t);
            bool keep = true;
            if (ki) {
                keep = !any_inside_indexed(g, ki, if0, ir, p, i, skip);
            } else {
                for (int j = 0; j < o->nkids && keep; j++) {
                    if (j == i)
                        continue;
                    const RgObject *kj = o->kids[j];
                    bool jinv = j == 0 ? if0 : ir;
                    if (mode == M_ISECT)
                        keep = rt_obj_inside(g, kj, jinv, p);
                    else if (!(kj->flags & skip))
                        keep = !rt_obj_inside(g, kj, jinv, p);
                }
            }
            if (keep)
                il_push(out, tmp.v[h].t, tmp.v[h].n, tmp.v[h].obj, tmp.v[h].sub, tmp.v[h].lp);
        }
    }
    il_free(&tmp);
    int_free(&cand);
}

static V3 to_parent_normal(const RgObject *o, V3 n)
{
    return o->xf ? xf_normal(o->xf, n) : n;
}

static void obj_all(const RtGeomCtx *g, const RgObject *o, bool inv, V3 ro, V3 rd, double tmin, double tmax,
                    unsigned skip, IsList *out, uint64_t *tests)
{
    if (o->nbound && !ray_in_bound(g, o, ro, rd, tmin, tmax, tests))
        return;
    V3 lo = ro, ld = rd;
    if (o->xf) {
        lo = xf_inv_point(o->xf, ro);
        ld = xf_inv_dir(o->xf, rd);
    }
    inv = inv != ((o->flags & RG_INVERSE) != 0);
    const RtShapeOps *ops = shape_ops(o->kind);
    if (ops) {
        RtRoot r[RT_SH_MAX_ROOTS];
        double from = d_max(tmin, ops->tol);
        /* added (H35): lathe and sor report their RT_SH_MAX_ROOTS nearest roots; when the
         * buffer comes back full they are asked again beyond the farthest, so CSG sees every
         * crossing (bounded: at most 64 rounds) */
        bool more = o->kind == RG_LATHE || o->kind == RG_SOR;
        for (int round = 0; round < 64; round++) {
            (*tests)++;
            int n = ops->isect(o, lo, ld, from, tmax, r);
            double far = from;
            for (int i = 0; i < n; i++) {
                far = d_max(far, r[i].t);
                if (o->nclip && !in_clip(g, o, v3_madd(ro, rd, r[i].t)))
                    continue;
                V3 lp = v3_madd(lo, ld, r[i].t);
                V3 nn = to_parent_normal(o, ops->normal(o, lp, r[i].sub));
                il_push(out, r[i].t, inv ? v3_neg(nn) : nn, o, r[i].sub, lp);
            }
            if (!more || n < RT_SH_MAX_ROOTS || !(far > from))
                break;
            from = far;
        }
        return;
    }
    IsList loc;
    il_init(&loc);
    csg_collect(g, o, inv, lo, ld, tmin, tmax, skip, &loc, tests);
    for (int i = 0; i < loc.n; i++) {
        if (o->nclip && !in_clip(g, o, v3_madd(ro, rd, loc.v[i].t)))
            continue;
        il_push(out, loc.v[i].t, to_parent_normal(o, loc.v[i].n), loc.v[i].obj, loc.v[i].sub, loc.v[i].lp);
    }
    il_free(&loc);
}

/* ---- the nearest hit of a small CSG node over plain primitives, lazily ------------------
 * What csg_collect + the choice in rt_obj_nearest give, for a node whose children (fewer than
 * KID_INDEX_MIN, so never indexed) are primitives without clipped_by / bounded_by: the roots of
 * all children in the order csg_collect lists them, then, in increasing t (list order among
 * equal t), the first that csg_collect would keep and o's clip lets through. Only the roots up
 * to that one get inside tests, and only that one a normal. */

#define FLAT_MAX (KID_INDEX_MIN * RT_SH_MAX_ROOTS)
_Static_assert(FLAT_MAX <= 64, "flat_nearest's done mask is 64 bits");

static bool flat_kids(const RgObject *o)
{
    if (o->nkids <= 0 || o->nkids >= KID_INDEX_MIN)
        return false;
    for (int i = 0; i < o->nkids; i++) {
        const RgObject *k = o->kids[i];
        if (!shape_ops(k->kind) || k->nclip || k->nbound)
            return false;
        if (k->kind == RG_LATHE || k->kind == RG_SOR)   /* added (H35): may cross a ray more
                                                         * than RT_SH_MAX_ROOTS times (obj_all) */
            return false;
    }
    return true;
}

/* Whether csg_collect keeps kid i's hit at p (o's local space). */
static bool flat_keep(const RtGeomCtx *g, const RgObject *o, int mode, bool if0, bool ir,
                      unsigned skip, int i, V3 p)
{
    if (mode == M_UNION)
        return true;
    for (int j = 0; j < o->nkids; j++) {
        if (j == i)
            continue;
        const RgObject *kj = o->kids[j];
        bool jinv = j == 0 ? if0 : ir;
        if (mode != M_ISECT && (kj->flags & skip))
            continue;
        /* rt_obj_inside for a primitive without clipped_by */
        V3 q = kj->xf ? xf_inv_point(kj->xf, p) : p;
        bool in = shape_ops(kj->kind)->inside(kj, q) != (jinv != ((kj->flags & RG_INVERSE) != 0));
        if (in != (mode == M_ISECT))
            return false;
    }
    return true;
}

/* ro, rd: o's parent space; lo, ld: o's local space. */
static bool flat_nearest(const RtGeomCtx *g, const RgObject *o, int mode, bool if0, bool ir,
                         V3 ro, V3 rd, V3 lo, V3 ld, double tmin, double tmax, unsigned skip,
                         RtIsect *best, uint64_t *tests)
{
    double ts[FLAT_MAX];
    int kid[FLAT_MAX], sub[FLAT_MAX];
    int n = 0;
    for (int i = 0; i < o->nkids; i++) {
        const RgObject *k = o->kids[i];
        if (mode != M_ISECT && (k->flags & skip))
            continue;
        V3 klo = lo, kld = ld;
        if (k->xf) {
            klo = xf_inv_point(k->xf, lo);
            kld = xf_inv_dir(k->xf, ld);
        }
        const RtShapeOps *ops = shape_ops(k->kind);
        RtRoot r[RT_SH_MAX_ROOTS];
        (*tests)++;
        int nr;
        if (k->kind == RG_SPHERE) {        /* sph_isect, inline */
            double st[2];
            nr = rt_sphere_roots(k->u.sphere.center, k->u.sphere.radius, klo, kld,
                                 d_max(tmin, ops->tol), tmax, st);
            for (int j = 0; j < nr; j++) {
                r[j].t = st[j];
                r[j].sub = 0;
            }
        } else {
            nr = ops->isect(k, klo, kld, d_max(tmin, ops->tol), tmax, r);
        }
        for (int j = 0; j < nr; j++) {
            ts[n] = r[j].t;
            kid[n] = i;
            sub[n] = r[j].sub;
            n++;
        }
    }
    uint64_t done = 0;                 /* n <= FLAT_MAX <= 64 */
    for (;;) {
        int m = -1;
        for (int c = 0; c < n; c++)
            if (!(done & ((uint64_t)1 << c)) && (m < 0 || ts[c] < ts[m]))
                m = c;
        if (m < 0)
            return false;
        done |= (uint64_t)1 << m;
        if (!flat_keep(g, o, mode, if0, ir, skip, kid[m], v3_madd(lo, ld, ts[m])))
            continue;
        if (o->nclip && !in_clip(g, o, v3_madd(ro, rd, ts[m])))
            continue;
        const RgObject *k = o->kids[kid[m]];
        V3 klo = lo, kld = ld;
        if (k->xf) {
            klo = xf_inv_point(k->xf, lo);
            kld = xf_inv_dir(k->xf, ld);
        }
        bool kinv = (kid[m] == 0 ? if0 : ir) != ((k->flags & RG_INVERSE) != 0);
        V3 lp = v3_madd(klo, kld, ts[m]);
        V3 nn = to_parent_normal(k, shape_ops(k->kind)->normal(k, lp, sub[m]));
        best->t = ts[m];
        best->n = to_parent_normal(o, kinv ? v3_neg(nn) : nn);
        best->obj = k;
        best->sub = sub[m];
        best->lp = lp;
        return true;
    }
}

typedef struct NearQ {
    const RtGeomCtx *g;
    const RgObject *node;
    V3 ro, rd;
    double tmin;
    unsigned skip;
    RtIsect *best;
    bool found;
    uint64_t *tests;
} NearQ;

static void near_fn(void *ctx, uint32_t prim, double *tmax)
{
    NearQ *q = ctx;
    const RgObject *k = q->node->kids[prim];
    if (k->flags & q->skip)
        return;
    if (rt_obj_nearest(q->g, k, q->ro, q->rd, q->tmin, *tmax, q->skip, q->best, q->tests)) {
        *tmax = q->best->t;
        q->found = true;
    }
}

bool rt_obj_nearest(const RtGeomCtx *g, const RgObject *o, V3 ro, V3 rd, double tmin, double tmax,
                    unsigned skip, RtIsect *best, uint64_t *tests)
{
    if (o->nbound && !ray_in_bound(g, o, ro, rd, tmin, tmax, tests))
        return false;
    V3 lo = ro, ld = rd;
    if (o->xf) {
        lo = xf_inv_point(o->xf, ro);
        ld = xf_inv_dir(o->xf, rd);
    }
    bool inv = (o->flags & RG_INVERSE) != 0;
    const RtShapeOps *ops = shape_ops(o->kind);
    if (ops) {
        RtRoot r[RT_SH_MAX_ROOTS];
        (*tests)++;
        int n = ops->isect(o, lo, ld, d_max(tmin, ops->tol), tmax, r);
        for (int i = 1; i < n; i++)          /* insertion sort, n <= 4 */
            for (int j = i; j > 0 && r[j].t < r[j - 1].t; j--) {
                RtRoot t = r[j]; r[j] = r[j - 1]; r[j - 1] = t;
            }
        for (int i = 0; i < n; i++) {
            if (o->nclip && !in_clip(g, o, v3_madd(ro, rd, r[i].t)))
                continue;
            V3 lp = v3_madd(lo, ld, r[i].t);
            V3 nn = to_parent_normal(o, ops->normal(o, lp, r[i].sub));
            best->t = r[i].t;
            best->n = inv ? v3_neg(nn) : nn;
            best->obj = o;
            best->sub = r[i].sub;
            best->lp = lp;
            return true;
        }
        /* added (H35): a clipped lathe/sor whose nearest RT_SH_MAX_ROOTS roots (sorted) were
         * all clipped away is asked again beyond the farthest */
        if (o->nclip && n == RT_SH_MAX_ROOTS && (o->kind == RG_LATHE || o->kind == RG_SOR)
            && r[n - 1].t > tmin)
            return rt_obj_nearest(g, o, ro, rd, r[n - 1].t, tmax, skip, best, tests);
        return false;
    }
    bool if0, ir;
    int mode = csg_mode(o, inv, &if0, &ir);
    if (mode == M_UNION && !o->nclip) {
        const KidIndex *ki = find_index(g, o);
        if (ki) {
            NearQ q = {g, o, lo, ld, tmin, skip, best, false, tests};
            for (int i = 0; i < ki->nunb; i++)
                near_fn(&q, (uint32_t)ki->unb[i], &tmax);
            rt_bvh_traverse(&ki->bvh, lo, ld, tmin, &tmax, near_fn, &q);
            if (q.found)
                best->n = to_parent_normal(o, best->n);
            return q.found;
        }
        bool found = false;
        for (int i = 0; i < o->nkids; i++) {
            const RgObject *k = o->kids[i];
            if (k->flags & skip)
                continue;
            if (rt_obj_nearest(g, k, lo, ld, tmin, tmax, skip, best, tests)) {
                tmax = best->t;
                found = true;
            }
        }
        if (found)
            best->n = to_parent_normal(o, best->n);
        return found;
    }
    if (flat_kids(o))
        return flat_nearest(g, o, mode, if0, ir, ro, rd, lo, ld, tmin, tmax, skip, best, tests);
    IsList loc;
    il_init(&loc);
    csg_collect(g, o, inv, lo, ld, tmin, tmax, skip, &loc, tests);
    int bi = -1;
    for (int i = 0; i < loc.n; i++) {
        if (bi >= 0 && loc.v[i].t >= loc.v[bi].t)
            continue;
        if (o->nclip && !in_clip(g, o, v3_madd(ro, rd, loc.v[i].t)))
            continue;
        bi = i;
    }
    if (bi >= 0) {
        best->t = loc.v[bi].t;
        best->n = to_parent_normal(o, loc.v[bi].n);
        best->obj = loc.v[bi].obj;
        best->sub = loc.v[bi].sub;
        best->lp = loc.v[bi].lp;
    }
    il_free(&loc);
    return bi >= 0;
}

/* ---- bounds ---------------------------------------------------------------------------- */

void rt_xform_bounds(const Xform *xf, V3 *lo, V3 *hi)
{
    if (!xf)
        return;
    /* Arvo's method: each output axis is the translation plus the extreme of each term */
    double l[3], h[3];
    double a[3] = {lo->x, lo->y, lo->z}, b[3] = {hi->x, hi->y, hi->z};
    for (int i = 0; i < 3; i++) {
        l[i] = h[i] = xf->m[i][3];
        for (int j = 0; j < 3; j++) {
            double e = xf->m[i][j] * a[j], f = xf->m[i][j] * b[j];
            l[i] += d_min(e, f);
            h[i] += d_max(e, f);
        }
    }
    *lo = v3(l[0], l[1], l[2]);
    *hi = v3(h[0], h[1], h[2]);
}

static void box_union(V3 *lo, V3 *hi, V3 l, V3 h)
{
    *lo = v3(d_min(lo->x, l.x), d_min(lo->y, l.y), d_min(lo->z, l.z));
    *hi = v3(d_max(hi->x, h.x), d_max(hi->y, h.y), d_max(hi->z, h.z));
}

static void box_isect(V3 *lo, V3 *hi, V3 l, V3 h)
{
    *lo = v3(d_max(lo->x, l.x), d_max(lo->y, l.y), d_max(lo->z, l.z));
    *hi = v3(d_min(hi->x, h.x), d_min(hi->y, h.y), d_min(hi->z, h.z));
}

/* Bounds in o's local space (before o->xf). */
static bool local_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    if (o->flags & RG_INVERSE)
        return false;
    const RtShapeOps *ops = shape_ops(o->kind);
    if (ops)
        return ops->bounds(o, lo, hi);
    bool any = false;
    if (o->kind == RG_UNION || o->kind == RG_MERGE) {
        *lo = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
        *hi = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
        for (int i = 0; i < o->nkids; i++) {
            V3 l, h;
            if (!rt_obj_bounds_parent(o->kids[i], &l, &h))
                return false;
            box_union(lo, hi, l, h);
            any = true;
        }
        return any;
    }
    int n = o->kind == RG_DIFFERENCE ? (o->nkids > 0 ? 1 : 0) : o->nkids;
    *lo = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    *hi = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
    for (int i = 0; i < n; i++) {
        V3 l, h;
        if (rt_obj_bounds_parent(o->kids[i], &l, &h)) {
            box_isect(lo, hi, l, h);
            any = true;
        }
    }
    return any;
}

/* A sphere under a rotation/uniform scale keeps an exact box (centre +- r s), as POV-Ray's
 * does; under other transforms the transformed cube is used (POV's ellipsoid mode). */
static bool sphere_similarity_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    const double (*m)[4] = o->xf->m;
    double s2 = m[0][0] * m[0][0] + m[1][0] * m[1][0] + m[2][0] * m[2][0];
    for (int i = 0; i < 3; i++)
        for (int j = i; j < 3; j++) {
            double d = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j];
            if (fabs(d - (i == j ? s2 : 0.0)) > 1e-12 * s2)
                return false;
        }
    V3 c = xf_point(o->xf, o->u.sphere.center);
    double r = fabs(o->u.sphere.radius) * sqrt(s2);
    *lo = v3(c.x - r, c.y - r, c.z - r);
    *hi = v3(c.x + r, c.y + r, c.z + r);
    return true;
}

bool rt_obj_bounds_parent(const RgObject *o, V3 *lo, V3 *hi)
{
    bool ok = local_bounds(o, lo, hi);
    if (ok && o->kind == RG_SPHERE && o->xf && sphere_similarity_bounds(o, lo, hi)) {
        /* exact already */
    } else if (ok) {
        if (lo->x > hi->x || lo->y > hi->y || lo->z > hi->z) {
            *hi = *lo = v3(d_min(lo->x, hi->x), d_min(lo->y, hi->y), d_min(lo->z, hi->z));
        }
        rt_xform_bounds(o->xf, lo, hi);
    } else {
        *lo = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
        *hi = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
    }
    for (int pass = 0; pass < 2; pass++) {
        RgObject *const *list = pass == 0 ? o->clip : o->bound;
        int n = pass == 0 ? o->nclip : o->nbound;
        for (int i = 0; i < n; i++) {
            V3 l, h;
            if (rt_obj_bounds_parent(list[i], &l, &h)) {
                box_isect(lo, hi, l, h);
                ok = true;
            }
        }
    }
    if (ok && (lo->x > hi->x || lo->y > hi->y || lo->z > hi->z))
        *hi = *lo = v3(d_min(lo->x, hi->x), d_min(lo->y, hi->y), d_min(lo->z, hi->z));
    return ok;
}
