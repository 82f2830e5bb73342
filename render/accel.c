/* accel.c — rt_accel_build / rt_intersect / rt_inside / rt_object_bounds: the scene's top level
 * (plain unions flattened into it), a BVH over bounded entries, unbounded ones tested apart. */
#include <stdlib.h>
#include <string.h>
#include <stdatomic.h>
#include "render/accel.h"
#include "render/shape.h"
#include "render/bvh.h"
#include "render/tolerance.h"

#define RAY_FLAG_MASK (RG_NO_SHADOW | RG_NO_IMAGE | RG_NO_REFLECTION)
/* added (H45): an entry whose object lost its bounded_by to Remove_Bounds (place_top): rays
 * other than shadow rays must meet its cut box first. No RgObject flag (nor skip mask) uses
 * this bit. */
#define ENTRY_BOXCUT (1u << 30)
#define STAT_SLOTS 64

/* A top-level entry: object o placed by pxf (o's parent space -> world; NULL = identity);
 * flags: o's ray-visibility flags ORed with those of the unions it was flattened out of. */
enum { FAST_NONE, FAST_SPHERE, FAST_PLANE };

typedef struct Entry {
    const RgObject *o;
    const Xform *pxf;
    unsigned flags;
    int fast;               /* a direct sphere or plane: its roots computed inline */
    const RtShapeOps *ops;  /* a plain primitive (no xf, clip, bound): tested here
                             * directly, as rt_obj_nearest would; NULL: through rt_obj_nearest */
} Entry;                    /* 32 bytes: two per cache line */

/* What rt_obj_nearest does for a primitive without transform, clip or bound, inlined. */
static const RtShapeOps *direct_ops(const RgObject *o)
{
    if (o->xf || o->nclip || o->nbound)
        return NULL;
    switch (o->kind) {
    case RG_SPHERE: case RG_BOX: case RG_PLANE: case RG_CYLINDER: case RG_CONE: case RG_DISC:
    case RG_QUADRIC: case RG_TORUS: case RG_MESH: case RG_TRIANGLE: case RG_SMOOTH_TRIANGLE:
    case RG_POLYGON:
        return rt_shape_ops(o->kind);
    default:
        return NULL;
    }
}

typedef struct StatSlot {
    _Atomic uint64_t rays, node_visits, prim_tests;
    char pad[64 - 3 * sizeof(uint64_t)];
} StatSlot;

struct RtAccel {
    Entry *bounded;
    int nbounded, capb;
    Entry *unbounded;
    int nunbounded, capu;
    Xform **xfs;             /* composed transforms owned here */
    int nxfs, capx;
    RtBvh bvh;
    RtGeomCtx *geom;         /* BVHs over the children of big CSG nodes */
    RgObject *unb;           /* added (H45): copies, without bounded_by, of the top-level objects */
    const RgObject **unb_orig; /* whose bound POV-Ray removes (bound_removed), the originals, */
    V3 *unb_lo, *unb_hi;     /* and the boxes their bounds cut them to (place_top) */
    int nunb;
    StatSlot stats[STAT_SLOTS];
    int oom;
};

static void *grow(void *p, int *cap, int need, size_t sz)
{
    if (need <= *cap)
        return p;
    int nc = *cap ? *cap * 2 : 64;
    while (nc < need)
        nc *= 2;
    void *np = realloc(p, (size_t)nc * sz);
    if (!np)
        return NULL;
    *cap = nc;
    return np;
}

static bool entry_bounds(const Entry *e, V3 *lo, V3 *hi)
{
    if (!rt_obj_bounds_parent(e->o, lo, hi))
        return false;
    if (!(isfinite(lo->x) && isfinite(lo->y) && isfinite(lo->z) && isfinite(hi->x) &&
          isfinite(hi->y) && isfinite(hi->z)))
        return false;
    rt_xform_bounds(e->pxf, lo, hi);
    return true;
}

static void add_entry(RtAccel *a, const RgObject *o, const Xform *pxf, unsigned flags)
{
    Entry e = {o, pxf, flags | (o->flags & RAY_FLAG_MASK), FAST_NONE, direct_ops(o)};
    if (e.ops && o->kind == RG_SPHERE)
        e.fast = FAST_SPHERE;
    else if (e.ops && o->kind == RG_PLANE)
        e.fast = FAST_PLANE;
    V3 lo, hi;
    if (entry_bounds(&e, &lo, &hi)) {
        Entry *nb = grow(a->bounded, &a->capb, a->nbounded + 1, sizeof *nb);
        if (!nb) { a->oom = 1; return; }
        a->bounded = nb;
        a->bounded[a->nbounded++] = e;
    } else {
        Entry *nu = grow(a->unbounded, &a->capu, a->nunbounded + 1, sizeof *nu);
        if (!nu) { a->oom = 1; return; }
        a->unbounded = nu;
        a->unbounded[a->nunbounded++] = e;
    }
}

/* A plain union (no clip, bound or inverse) is equivalent to its children placed at top level:
 * RtHit.obj is the leaf either way and textures are already pushed down to the leaves. */
static void place(RtAccel *a, const RgObject *o, const Xform *pxf, unsigned flags)
{
    if (o->kind == RG_UNION && !o->nclip && !o->nbound && !(o->flags & RG_INVERSE)) {
        const Xform *cx = pxf;
        if (o->xf) {
            if (pxf) {
                Xform *x = malloc(sizeof *x);
                Xform **nx = grow(a->xfs, &a->capx, a->nxfs + 1, sizeof *nx);
                if (!x || !nx) { free(x); a->oom = 1; return; }
                a->xfs = nx;
                xf_compose(x, o->xf, pxf);
                a->xfs[a->nxfs++] = x;
                cx = x;
            } else {
                cx = o->xf;
            }
        }
        unsigned f = flags | (o->flags & RAY_FLAG_MASK);
        for (int i = 0; i < o->nkids; i++)
            place(a, o->kids[i], cx, f);
        return;
    }
    add_entry(a, o, pxf, flags);
}

/* added (H45): whether POV-Ray's Remove_Bounds (+UR, on by default) drops this top-level
 * object's bounded_by (Link_To_Frame in the 3.7 parser: any object but a CSG, a poly / cubic /
 * quartic, a text or a quadric keeps only the box of its bounds, cut at parse time). CSG
 * children keep their bounds: the rule looks at frame-level objects only. */
static bool bound_removed(const RgObject *o)
{
    if (!o->nbound)
        return false;
    switch (o->kind) {
    case RG_UNION: case RG_MERGE: case RG_INTERSECTION: case RG_DIFFERENCE:
    case RG_POLY_SURF: case RG_QUADRIC:
        return false;
    default:
        return true;
    }
}

/* added (H45): Remove_Bounds leaves the object its bounding box cut to the boxes of its bounds
 * (the 3.7 parser, at the end of the object's modifiers, when that is smaller in volume), and
 * the eye and reflected rays meet that box along the whole ray (objects.cpp Find_Intersection:
 * Intersect_BBox up to HUGE_VAL; not just up to the nearest hit so far), not the bound itself.
 * Shadow rays in POV-Ray mostly see the whole object: the light's shadow cache (trace.cpp
 * TracePointLightShadowRay) tests the object that last blocked the light first, and that test
 * passes where the cut box would not, so once the object has blocked the light through its box,
 * the rest of its shadow is whole. Which pixels come before that depends on POV-Ray's render
 * blocks and threads (a notch of light that moves with +BS, and between runs with several
 * threads), so prt takes the cache as filled: shadow rays test the whole object. The entry is a
 * copy of the object without bounded_by, placed by its own bounds; ENTRY_BOXCUT sends the other
 * rays through the cut box first (test_entry). */
static void place_top(RtAccel *a, const RgObject *o)
{
    if (!bound_removed(o)) {
        place(a, o, NULL, 0);
        return;
    }
    int k = a->nunb++;
    RgObject *c = &a->unb[k];
    *c = *o;
    c->bound = NULL;
    c->nbound = 0;
    a->unb_orig[k] = o;
    V3 olo, ohi, lo = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL), hi = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
    for (int i = 0; i < o->nbound; i++) {
        V3 l, h;
        if ((o->bound[i]->flags & RG_INVERSE) || !rt_obj_bounds_parent(o->bound[i], &l, &h))
            continue;
        lo = v3(d_max(lo.x, l.x), d_max(lo.y, l.y), d_max(lo.z, l.z));
        hi = v3(d_min(hi.x, h.x), d_min(hi.y, h.y), d_min(hi.z, h.z));
    }
    bool own = rt_obj_bounds_parent(c, &olo, &ohi);
    double vcut = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
    double vown = own ? (ohi.x - olo.x) * (ohi.y - olo.y) * (ohi.z - olo.z) : HUGE_VAL;
    unsigned f = 0;
    if (!(vcut < vown) || !isfinite(vcut)) {
        /* the object's own box stays: nothing to meet first */
    } else {
        a->unb_lo[k] = lo;
        a->unb_hi[k] = hi;
        f = ENTRY_BOXCUT;
    }
    add_entry(a, c, NULL, f);
}

/* added (H45): whether the ray meets box lo..hi beyond tmin (POV-Ray's Intersect_BBox). */
static bool ray_meets_box(V3 o, V3 d, double tmin, V3 lo, V3 hi)
{
    double t0 = tmin, t1 = HUGE_VAL;
    const double oo[3] = {o.x, o.y, o.z}, dd[3] = {d.x, d.y, d.z};
    const double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
    for (int i = 0; i < 3; i++) {
        double inv = 1.0 / dd[i];
        double ta = (l[i] - oo[i]) * inv, tb = (h[i] - oo[i]) * inv;
        if (ta > tb) { double t = ta; ta = tb; tb = t; }
        if (!(ta <= tb))            /* NaN: the ray runs in the slab's plane */
            return false;
        t0 = d_max(t0, ta);
        t1 = d_min(t1, tb);
        if (t0 > t1)
            return false;
    }
    return true;
}

RtAccel *rt_accel_build(const RgScene *scene)
{
    RtAccel *a = calloc(1, sizeof *a);
    if (!a)
        return NULL;
    int nrm = 0;
    for (int i = 0; i < scene->nobjects; i++)
        nrm += bound_removed(scene->objects[i]);
    a->unb = calloc((size_t)nrm + 1, sizeof *a->unb);
    a->unb_orig = calloc((size_t)nrm + 1, sizeof *a->unb_orig);
    a->unb_lo = calloc((size_t)nrm + 1, sizeof *a->unb_lo);
    a->unb_hi = calloc((size_t)nrm + 1, sizeof *a->unb_hi);
    if (!a->unb || !a->unb_orig || !a->unb_lo || !a->unb_hi)
        a->oom = 1;
    for (int i = 0; i < scene->nobjects && !a->oom; i++)
        place_top(a, scene->objects[i]);
    a->geom = rt_geom_ctx_build(scene);
    if (!a->geom)
        a->oom = 1;
    V3 *lo = malloc((size_t)(a->nbounded + 1) * sizeof *lo);
    V3 *hi = malloc((size_t)(a->nbounded + 1) * sizeof *hi);
    if (!lo || !hi || a->oom) {
        free(lo); free(hi);
        rt_accel_free(a);
        return NULL;
    }
    for (int i = 0; i < a->nbounded; i++)
        entry_bounds(&a->bounded[i], &lo[i], &hi[i]);
    int rc = rt_bvh_build(&a->bvh, lo, hi, a->nbounded);
    free(lo);
    free(hi);
    if (rc != 0) {
        rt_accel_free(a);
        return NULL;
    }
    /* store the entries in leaf order so a leaf's primitives are contiguous in memory */
    Entry *sorted = malloc((size_t)(a->nbounded + 1) * sizeof *sorted);
    if (sorted) {
        for (int i = 0; i < a->nbounded; i++) {
            sorted[i] = a->bounded[a->bvh.order[i]];
            a->bvh.order[i] = (uint32_t)i;
        }
        free(a->bounded);
        a->bounded = sorted;
    }
    return a;
}

void rt_accel_free(RtAccel *a)
{
    if (!a)
        return;
    for (int i = 0; i < a->nxfs; i++)
        free(a->xfs[i]);
    free(a->xfs);
    free(a->bounded);
    free(a->unbounded);
    free(a->unb);
    free(a->unb_orig);
    free(a->unb_lo);
    free(a->unb_hi);
    rt_bvh_free(&a->bvh);
    rt_geom_ctx_free(a->geom);
    free(a);
}

typedef struct Query {
    const RtAccel *a;
    V3 o, d;
    double tmin;
    unsigned skip;
    bool found;
    RtIsect best;
    const Xform *best_pxf;
    uint64_t tests;
    /* best came from a direct entry: its normal is computed at the end (from these) */
    const Entry *best_direct;
    V3 best_lo, best_ld;
    int best_sub;
    /* the ray in the space of the last entry transform met (entries of one flattened union
     * share it and sit side by side in leaf order) */
    const Xform *xf_last;
    V3 xo, xd;
} Query;

static inline void found_direct(Query *q, const Entry *e, V3 o, V3 d, double t, int sub,
                                double *tmax)
{
    *tmax = t;
    q->best.t = t;
    q->best.obj = e->o;
    q->best_pxf = e->pxf;
    q->best_direct = e;
    q->best_lo = o;
    q->best_ld = d;
    q->best_sub = sub;
    q->found = true;
}

/* Tests one entry, lowering *tmax on a nearer hit; returns whether it hit. */
static inline __attribute__((always_inline)) bool test_entry(Query *q, const Entry *e,
                                                             double *tmax, const bool any)
{
    if (e->flags & q->skip)
        return false;
    V3 o = q->o, d = q->d;
    if ((e->flags & ENTRY_BOXCUT) && !(q->skip & RG_NO_SHADOW)) {
        ptrdiff_t k = e->o - q->a->unb;     /* added (H45): see place_top */
        if (!ray_meets_box(o, d, q->tmin, q->a->unb_lo[k], q->a->unb_hi[k]))
            return false;
    }
    if (e->pxf) {
        if (e->pxf != q->xf_last) {
            q->xf_last = e->pxf;
            q->xo = xf_inv_point(e->pxf, o);
            q->xd = xf_inv_dir(e->pxf, d);
        }
        o = q->xo;
        d = q->xd;
    }
    if (e->fast) {
        /* what ops->isect computes, inline: the nearer root is the first one */
        double t[2];
        q->tests++;
        const RgObject *ob = e->o;
        int n = e->fast == FAST_SPHERE
                    ? rt_sphere_roots(ob->u.sphere.center, ob->u.sphere.radius, o, d,
                                      d_max(q->tmin, TOL_SPHERE), *tmax, t)
                    : rt_plane_root(ob->u.plane.normal, ob->u.plane.dist, o, d,
                                    d_max(q->tmin, TOL_PLANE), *tmax, t);
        if (n <= 0)
            return false;
        found_direct(q, e, o, d, t[0], 0, tmax);
        return true;
    }
    if (e->ops) {
        const RtShapeOps *ops = e->ops;
        RtRoot r[RT_SH_MAX_ROOTS];
        q->tests++;
        int n = (any && ops->isect_any ? ops->isect_any : ops->isect)(e->o, o, d,
                                                                     d_max(q->tmin, ops->tol),
                                                                     *tmax, r);
        if (n <= 0)
            return false;
        int k = 0;                  /* the first of the sorted roots: the smallest, the first
                                     * one listed among equals */
        for (int i = 1; i < n; i++)
            if (r[i].t < r[k].t)
                k = i;
        if (!(r[k].t < *tmax))
            return false;
        found_direct(q, e, o, d, r[k].t, r[k].sub, tmax);
        return true;
    }
    RtIsect h;
    if (rt_obj_nearest(q->a->geom, e->o, o, d, q->tmin, *tmax, q->skip, &h, &q->tests) && h.t < *tmax) {
        *tmax = h.t;
        q->best = h;
        q->best_pxf = e->pxf;
        q->best_direct = NULL;
        q->found = true;
        return true;
    }
    return false;
}

static inline __attribute__((always_inline)) bool leaf_nearest(void *ctx, const uint32_t *prims,
                                                               uint32_t count, double *tmax)
{
    Query *q = ctx;
    const Entry *b = q->a->bounded;
    for (uint32_t i = 0; i < count; i++)
        test_entry(q, &b[prims[i]], tmax, false);
    return false;
}

static inline __attribute__((always_inline)) bool leaf_any(void *ctx, const uint32_t *prims,
                                                           uint32_t count, double *tmax)
{
    Query *q = ctx;
    const Entry *b = q->a->bounded;
    for (uint32_t i = 0; i < count; i++)
        if (test_entry(q, &b[prims[i]], tmax, true))
            return true;            /* the first hit ends a first-hit query */
    return false;
}

static void count_query(const RtAccel *a, const Query *q, uint64_t visits)
{
    /* spread threads over slots by their stack address. Plain (relaxed) loads and stores, not
     * locked read-modify-writes: two threads meeting on one slot at the same moment may lose a
     * count, which these statistics can afford (a locked add per ray costs more than they are
     * worth); one thread alone counts exactly */
    int slot_i = (int)((((uintptr_t)q >> 14) * 0x9E3779B97F4A7C15ull) >> 58) % STAT_SLOTS;
    StatSlot *slot = (StatSlot *)&a->stats[slot_i];
    atomic_store_explicit(&slot->rays, atomic_load_explicit(&slot->rays, memory_order_relaxed) + 1,
                          memory_order_relaxed);
    atomic_store_explicit(&slot->node_visits,
                          atomic_load_explicit(&slot->node_visits, memory_order_relaxed) + visits,
                          memory_order_relaxed);
    atomic_store_explicit(&slot->prim_tests,
                          atomic_load_explicit(&slot->prim_tests, memory_order_relaxed) + q->tests,
                          memory_order_relaxed);
}

/* A query for ray within (tmin, ...). */
static inline void query_init(Query *q, const RtAccel *a, const RtRay *ray, double tmin,
                              unsigned flags)
{
    q->a = a;
    q->o = ray->o;
    q->d = ray->d;
    q->tmin = tmin;
    q->skip = rt_skip_mask(flags);
    q->found = false;
    q->best_pxf = NULL;
    q->tests = 0;
    q->best_direct = NULL;
    q->xf_last = NULL;
}

bool rt_occluded(const RtAccel *a, const RtRay *ray, double tmin, double tmax, unsigned flags)
{
    Query q;
    query_init(&q, a, ray, tmin, flags);
    if (tmax > TOL_MAX_DIST)
        tmax = TOL_MAX_DIST;
    uint64_t visits = 0;
    for (int i = 0; i < a->nunbounded && !q.found; i++)
        test_entry(&q, &a->unbounded[i], &tmax, true);
    if (!q.found) {
        RtBvhRay r;
        rt_bvh_ray_init(&r, ray->o, ray->d);
        visits = rt_bvh_walk(&a->bvh, &r, tmin, &tmax, leaf_any, &q);
    }
    count_query(a, &q, visits);
    return q.found;
}

bool rt_intersect(const RtAccel *a, const RtRay *ray, double tmin, double tmax, unsigned flags,
                  RtHit *hit)
{
    Query q;
    query_init(&q, a, ray, tmin, flags);
    if (tmax > TOL_MAX_DIST)
        tmax = TOL_MAX_DIST;       /* POV-Ray drops intersections beyond MAX_DISTANCE */
    for (int i = 0; i < a->nunbounded; i++)
        test_entry(&q, &a->unbounded[i], &tmax, false);
    RtBvhRay r;
    rt_bvh_ray_init(&r, ray->o, ray->d);
    uint64_t visits = rt_bvh_walk(&a->bvh, &r, tmin, &tmax, leaf_nearest, &q);
    count_query(a, &q, visits);

    if (!q.found)
        return false;
    if (q.best_direct) {
        /* rt_obj_nearest's normal for a primitive: outward, flipped by inverse */
        const Entry *e = q.best_direct;
        q.best.lp = v3_madd(q.best_lo, q.best_ld, q.best.t);
        V3 nn = e->ops->normal(e->o, q.best.lp, q.best_sub);
        q.best.n = (e->o->flags & RG_INVERSE) ? v3_neg(nn) : nn;
    }
    V3 n = q.best.n;
    if (q.best_pxf)
        n = xf_normal(q.best_pxf, n);
    hit->t = q.best.t;
    hit->p = v3_madd(ray->o, ray->d, q.best.t);
    hit->n = v3_norm(n);
    hit->obj = q.best.obj;
    if (a->nunb && hit->obj >= a->unb && hit->obj < a->unb + a->nunb)
        hit->obj = a->unb_orig[hit->obj - a->unb];    /* added (H45): the copy's original */
    hit->sub = q.best_direct ? q.best_sub : q.best.sub;
    hit->lp = q.best.lp;
    return true;
}

bool rt_inside(const RgObject *o, V3 p)
{
    return rt_obj_inside(NULL, o, false, p);
}

void rt_accel_stats(const RtAccel *a, RtAccelStats *out)
{
    memset(out, 0, sizeof *out);
    for (int i = 0; i < STAT_SLOTS; i++) {
        StatSlot *s = (StatSlot *)&a->stats[i];
        out->rays += atomic_load_explicit(&s->rays, memory_order_relaxed);
        out->node_visits += atomic_load_explicit(&s->node_visits, memory_order_relaxed);
        out->prim_tests += atomic_load_explicit(&s->prim_tests, memory_order_relaxed);
    }
}

bool rt_object_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    return rt_obj_bounds_parent(o, lo, hi) && isfinite(lo->x) && isfinite(hi->x) &&
           isfinite(lo->y) && isfinite(hi->y) && isfinite(lo->z) && isfinite(hi->z);
}
