/* bld_mesh.c — triangle, smooth_triangle, polygon, mesh { } and mesh2 { } blocks into
 * render-graph objects (render/mesh.h): fast list reading straight from the AST, validation
 * with located errors, per-face texture groups, and the once-per-declaration mesh BVH. */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include "eval/bld.h"
#include "render/mesh.h"
#include "render/pattern.h"
#include "parser/numlist.h"

/* ---- reading list blocks (vertex_vectors { n, <..>, ... } etc.) ----------------------------- */

/* A reader walks a block's items: straight over the AST kids when they are all literal numbers,
 * literal vectors and packed runs of them (A_NUMLIST: the usual exported mesh, decoded from the
 * source text here, no evaluator work at all), else via a cursor (packed runs the cursor meets
 * are decoded the same way). rd_fill puts the next item in `it` without consuming it. */
enum { RI_NONE, RI_NUM, RI_VEC, RI_AST };

typedef struct Rd {
    Ev *ev;
    const Ast *blk;
    int fast;
    uint32_t i;
    EvCursor c;
    Span last;
    int in_nl;                  /* decoding a packed run */
    PrsNumCursor nc;
    uint32_t nl_file, nl_beg;
    int have;                   /* `it` holds the next item */
    int kind;                   /* RI_*: what it is */
    PrsNumItem it;              /* RI_NUM / RI_VEC values */
    Span span;                  /* its span */
    const Ast *a;               /* RI_AST: the cursor's next item (not consumed yet) */
} Rd;

static int literal_vec(const Ast *a)
{
    if (a->kind != A_VEC) return 0;
    for (uint32_t k = 0; k < a->nkids; k++)
        if (a->kids[k]->kind != A_NUM) return 0;
    return 1;
}

static void rd_init(Ev *ev, Rd *r, const Ast *blk)
{
    r->ev = ev;
    r->blk = blk;
    r->i = 0;
    r->last = blk->span;
    r->fast = 1;
    r->in_nl = 0;
    r->have = 0;
    for (uint32_t k = 0; k < blk->nkids && r->fast; k++) {
        const Ast *a = blk->kids[k];
        if (a->kind != A_NUM && a->kind != A_NUMLIST && !literal_vec(a)) r->fast = 0;
    }
    if (!r->fast) ev_cursor_init(ev, &r->c, blk);
}

static void rd_nl_start(Rd *r, const Ast *a)
{
    r->in_nl = 1;
    r->nc.t = a->str;
    r->nc.pos = a->span.beg;
    r->nc.end = a->span.end;
    r->nl_file = a->span.file;
    r->nl_beg = a->span.beg;
}

/* Makes the next item current; returns 0 at the end of the block. */
static int rd_fill(Rd *r)
{
    if (r->have) return 1;
    for (;;) {
        if (r->in_nl) {
            if (prs_numlist_next(&r->nc, &r->it)) {
                r->kind = r->it.n ? RI_VEC : RI_NUM;
                r->span = (Span){ r->nl_file, r->it.beg, r->it.end };
                return r->have = 1;
            }
            r->in_nl = 0;
            /* decoded: a big mapped source drops those pages again (lexer/source.h) */
            src_release(r->ev->src, r->nl_file, r->nl_beg, r->nc.end);
        }
        const Ast *a;
        if (r->fast) {
            if (r->i >= r->blk->nkids) return 0;
            a = r->blk->kids[r->i++];
        } else {
            a = ev_peek(r->ev, &r->c);
            if (!a) return 0;
            if (a->kind == A_NUMLIST) { ev_next(r->ev, &r->c); rd_nl_start(r, a); continue; }
            r->kind = RI_AST;
            r->a = a;
            r->span = a->span;
            return r->have = 1;
        }
        if (a->kind == A_NUMLIST) { rd_nl_start(r, a); continue; }
        r->span = a->span;
        if (a->kind == A_NUM) {
            r->kind = RI_NUM;
            r->it.v[0] = a->num;
        } else {                                 /* a literal vector */
            r->kind = RI_VEC;
            r->it.n = (int)(a->nkids < 5 ? a->nkids : 5);
            for (int k = 0; k < r->it.n; k++) r->it.v[k] = a->kids[k]->num;
        }
        return r->have = 1;
    }
}

/* Whether there is a next item. */
static int rd_peek(Rd *r) { return rd_fill(r); }

static const char *blk_name(const Rd *r) { return kw_name(r->blk->op); }

static _Noreturn void rd_short(Rd *r, const char *what, uint32_t want, uint32_t got)
{
    ev_error(r->ev, r->blk->span, "%s: %u %s announced but only %u given", blk_name(r), want, what, got);
}

static double rd_float(Rd *r)
{
    rd_fill(r);
    r->have = 0;
    if (r->kind == RI_AST) {
        double f = ev_next_float(r->ev, &r->c);
        r->last = r->c.last;
        return f;
    }
    r->last = r->span;
    if (r->kind != RI_NUM) ev_error(r->ev, r->span, "%s: expected a float, not a vector", blk_name(r));
    return r->it.v[0];
}

static V3 rd_vec(Rd *r)
{
    rd_fill(r);
    r->have = 0;
    if (r->kind == RI_AST) {
        V3 v = ev_next_vector(r->ev, &r->c);
        r->last = r->c.last;
        return v;
    }
    r->last = r->span;
    const double *w = r->it.v;
    if (r->kind == RI_NUM) return v3(w[0], w[0], w[0]);
    return v3(w[0], w[1], r->it.n > 2 ? w[2] : 0.0);
}

/* Whether the next item is a float (an index after a face, as opposed to the next vector). */
static int rd_next_is_float(Rd *r)
{
    if (!rd_fill(r)) return 0;
    if (r->kind == RI_AST) return ev_is_expr(r->a) && r->a->kind != A_VEC;
    return r->kind == RI_NUM;
}

/* The leading count n of a list block. */
static uint32_t rd_count(Rd *r)
{
    if (!rd_peek(r)) ev_error(r->ev, r->blk->span, "%s needs a count first", blk_name(r));
    double n = rd_float(r);
    if (!(n >= 0) || n > 1e9 || n != floor(n))
        ev_error(r->ev, r->last, "%s: invalid count %g", blk_name(r), n);
    return (uint32_t)n;
}

static void rd_end(Rd *r, uint32_t n, const char *what)
{
    if (rd_fill(r)) ev_error(r->ev, r->span, "%s: more %s than the %u announced", blk_name(r), what, n);
}

static void check_finite(Ev *ev, Span at, V3 v, const char *what)
{
    if (!(isfinite(v.x) && isfinite(v.y) && isfinite(v.z)))
        ev_error(ev, at, "%s has a non-finite coordinate (NaN or infinity)", what);
}

/* ---- the shared mesh object ------------------------------------------------------------------ */

static void *arena_cb(void *ctx, size_t n) { return bld_alloc((Ev *)ctx, n); }

static RgObject *new_object(Ev *ev, RgKind kind, Span span)
{
    BldObj *b = bld_alloc(ev, sizeof *b);
    b->o.kind = kind;
    b->o.span = span;
    return &b->o;
}

/* Everything collected from a mesh or mesh2 block. Faces are valid and non-degenerate. */
typedef struct MeshIn {
    float (*v)[3];
    uint32_t nv;
    float (*vn)[3];
    uint32_t nn;
    uint32_t (*f)[3];
    uint32_t (*fn)[3];       /* NULL: all flat */
    int32_t *ftex;           /* per face texture group (-1: the mesh's own), or NULL */
    uint32_t nf;
    RgTexture **texs;        /* per group: its texture */
    struct VtxGroup **vgrp;  /* per group: its three-texture blend state, or NULL */
    int ntex;                /* number of groups */
    V3 inside;
    int has_inside;
    double (*uv)[2];         /* uv vectors (only when the scene gives them), or NULL */
    uint32_t nuv;
    uint32_t (*fuv)[3];      /* uv indices per face; NULL with uv: the face indices */
} MeshIn;

/* Three textures per face (mesh2 `<a,b,c>, ta, tb, tc`): POV-Ray blends the three shaded
 * textures with the barycentric weights of the hit point. prt expresses that as two nested
 * texture maps over a callback pattern evaluated in the mesh's own space (transforms of the
 * object move the maps with it): t_a .. [t_b .. t_c], weights from rt_mesh_locate. */
typedef struct VtxGroup { const RtMesh *part; } VtxGroup;   /* set once the part is built */
typedef struct VtxCtx { const VtxGroup *g; int inner; } VtxCtx;

static double vtx_weight(void *ctx, V3 p)
{
    const VtxCtx *c = ctx;
    double w[3];
    if (!c->g->part || rt_mesh_locate(c->g->part, p, w) < 0) return 0.0;
    if (!c->inner) return w[1] + w[2];                   /* t_a -> (t_b, t_c) */
    return w[1] + w[2] > 0 ? w[2] / (w[1] + w[2]) : 0.0; /* t_b -> t_c */
}

static RgTexture *blend_map(Ev *ev, const VtxGroup *g, int inner, const RgTexture *t0,
                            const RgTexture *t1)
{
    VtxCtx *ctx = bld_alloc(ev, sizeof *ctx);
    ctx->g = g;
    ctx->inner = inner;
    RtTextureMap *tm = bld_alloc(ev, sizeof *tm);
    rt_pattern_init(&tm->pat, RT_PAT_CALLBACK);
    tm->pat.frequency = 0.0;           /* the weight as it is: no wrap, ramp wave */
    tm->pat.cb = vtx_weight;
    tm->pat.cb_ctx = ctx;
    tm->pat.cb_raw = 1;
    tm->xf = NULL;                     /* pattern space = the mesh's space until transformed */
    tm->n = 2;
    double *val = bld_alloc(ev, 2 * sizeof *val);
    val[0] = 0.0;
    val[1] = 1.0;
    tm->value = val;
    const RgTexture **tx = bld_alloc(ev, 2 * sizeof *tx);
    tx[0] = t0;
    tx[1] = t1;
    tm->tex = tx;
    RgTexture *t = bld_alloc(ev, sizeof *t);
    *t = *t0;                          /* pigment/finish of the first, for what looks at them */
    t->next_layer = NULL;
    t->tmap = tm;
    return t;
}

static RgTexture *vertex_blend(Ev *ev, const VtxGroup *g, RgTexture *ta, RgTexture *tb, RgTexture *tc)
{
    return blend_map(ev, g, 0, ta, blend_map(ev, g, 1, tb, tc));
}

static RtMesh *mesh_part(Ev *ev, const MeshIn *in, uint32_t (*f)[3], uint32_t (*fn)[3],
                         uint32_t (*fuv)[3], uint32_t nf)
{
    RtMesh *m = bld_alloc(ev, sizeof *m);
    m->v = (const float (*)[3])in->v;
    m->nv = in->nv;
    m->vn = (const float (*)[3])in->vn;
    m->nn = in->nn;
    m->f = f;
    m->fn = fn;
    m->nf = nf;
    m->inside_vec = in->inside;
    m->has_inside = in->has_inside;
    m->uv = (const double (*)[2])in->uv;
    m->nuv = in->nuv;
    m->fuv = fuv;
    if (rt_mesh_build(m, arena_cb, ev) != 0) ev_error(ev, (Span){SRC_NONE, 0, 0}, "out of memory building a mesh");
    return m;
}

/* One RG_MESH, or (per-face textures) a union of RG_MESH parts, one per texture, sharing the
 * vertex arrays; inside tests of each part count crossings of the whole mesh. */
static RgObject *mesh_object(Ev *ev, Span span, MeshIn *in)
{
    int single = 1;
    if (in->ftex)
        for (uint32_t i = 1; i < in->nf && single; i++)
            if (in->ftex[i] != in->ftex[0]) single = 0;
    if (single) {
        RgObject *o = new_object(ev, RG_MESH, span);
        RtMesh *m = mesh_part(ev, in, in->f, in->fn, in->fuv, in->nf);
        o->u.mesh.m = m;
        if (in->ftex && in->ftex[0] >= 0) {
            o->tex = in->texs[in->ftex[0]];
            if (in->vgrp && in->vgrp[in->ftex[0]]) in->vgrp[in->ftex[0]]->part = m;
        }
        return o;
    }
    const RtMesh *whole = NULL;
    if (in->has_inside) {
        uint32_t (*wf)[3] = bld_alloc(ev, (size_t)in->nf * sizeof *wf);
        memcpy(wf, in->f, (size_t)in->nf * sizeof *wf);
        whole = mesh_part(ev, in, wf, NULL, NULL, in->nf);
    }
    int ng = in->ntex + 1;                      /* group 0: faces without their own texture */
    uint32_t *cnt = calloc((size_t)ng, sizeof *cnt);
    if (!cnt) ev_error(ev, span, "out of memory building a mesh");
    for (uint32_t i = 0; i < in->nf; i++) cnt[in->ftex[i] + 1]++;
    RgObject *u = new_object(ev, RG_UNION, span);
    int nk = 0;
    for (int g = 0; g < ng; g++) nk += cnt[g] > 0;
    u->kids = bld_alloc(ev, (size_t)(nk < 4 ? 4 : nk) * 2 * sizeof *u->kids);
    for (int g = 0; g < ng; g++) {
        if (!cnt[g]) continue;
        uint32_t (*f)[3] = bld_alloc(ev, (size_t)cnt[g] * sizeof *f);
        uint32_t (*fn)[3] = in->fn ? bld_alloc(ev, (size_t)cnt[g] * sizeof *fn) : NULL;
        uint32_t (*fu)[3] = in->fuv ? bld_alloc(ev, (size_t)cnt[g] * sizeof *fu) : NULL;
        uint32_t k = 0;
        for (uint32_t i = 0; i < in->nf; i++) {
            if (in->ftex[i] + 1 != g) continue;
            memcpy(f[k], in->f[i], sizeof f[k]);
            if (fn) memcpy(fn[k], in->fn[i], sizeof fn[k]);
            if (fu) memcpy(fu[k], in->fuv[i], sizeof fu[k]);
            k++;
        }
        RtMesh *m = mesh_part(ev, in, f, fn, fu, cnt[g]);
        m->whole = whole;
        if (g > 0 && in->vgrp && in->vgrp[g - 1]) in->vgrp[g - 1]->part = m;
        RgObject *o = new_object(ev, RG_MESH, span);
        o->u.mesh.m = m;
        if (g > 0) o->tex = in->texs[g - 1];
        u->kids[u->nkids++] = o;
    }
    free(cnt);
    return u;
}

static void store_f(float *d, V3 v) { d[0] = (float)v.x; d[1] = (float)v.y; d[2] = (float)v.z; }

/* A smooth face is kept smooth only when its vertex normals all lie on one side of the
 * geometric normal (POV-Ray's test); otherwise it is shaded flat. */
static int smooth_ok(const float *a, const float *b, const float *c, const float *na,
                     const float *nb, const float *nc)
{
    V3 pa = v3(a[0], a[1], a[2]), pb = v3(b[0], b[1], b[2]), pc = v3(c[0], c[1], c[2]);
    V3 ng = v3_cross(v3_sub(pa, pb), v3_sub(pc, pb));
    double x = ng.x * na[0] + ng.y * na[1] + ng.z * na[2];
    double y = ng.x * nb[0] + ng.y * nb[1] + ng.z * nb[2];
    double z = ng.x * nc[0] + ng.y * nc[1] + ng.z * nc[2];
    return (x < 0 && y < 0 && z < 0) || (x > 0 && y > 0 && z > 0);
}

/* ---- growable buffers (mesh { }: the face count is not known in advance) --------------------- */

typedef struct Buf { char *p; size_t n, cap, elem; } Buf;

static void *buf_push(Ev *ev, Buf *b, Span at)
{
    if (b->n == b->cap) {
        size_t nc = b->cap ? b->cap * 2 : 256;
        char *np = realloc(b->p, nc * b->elem);
        if (!np) ev_error(ev, at, "out of memory reading a mesh");
        b->p = np;
        b->cap = nc;
    }
    return b->p + b->elem * b->n++;
}

/* Copies a buffer into the arena (and frees it). */
static void *buf_to_arena(Ev *ev, Buf *b)
{
    void *r = bld_alloc(ev, b->n * b->elem);
    if (b->n) memcpy(r, b->p, b->n * b->elem);
    free(b->p);
    b->p = NULL;
    return r;
}

/* Per-mesh scratch buffers are malloc'd: on an error (longjmp) they leak. Errors end the
 * run, so that is accepted; the arena owns everything that survives. */

/* Vectors read from a cursor that may meet a packed run of literals (A_NUMLIST: the lexer packs
 * the leading vectors of triangle and smooth_triangle blocks): decoded from the source text,
 * with c->last set to each item's span as the cursor would. */
typedef struct Vr { int in_nl; PrsNumCursor nc; uint32_t file; } Vr;

static V3 vr_vector(Ev *ev, EvCursor *c, Vr *r)
{
    for (;;) {
        if (r->in_nl) {
            PrsNumItem it;
            if (prs_numlist_next(&r->nc, &it)) {
                c->last = (Span){ r->file, it.beg, it.end };
                if (it.n == 0) return v3(it.v[0], it.v[0], it.v[0]);
                return v3(it.v[0], it.v[1], it.n > 2 ? it.v[2] : 0.0);
            }
            r->in_nl = 0;
        }
        const Ast *a = ev_peek(ev, c);
        if (!a || a->kind != A_NUMLIST) return ev_next_vector(ev, c);
        ev_next(ev, c);
        r->in_nl = 1;
        r->nc = (PrsNumCursor){ a->str, a->span.beg, a->span.end };
        r->file = a->span.file;
    }
}

/* After the vectors of block kw: a packed item left over is as unexpected as any expression. */
static void vr_end(Ev *ev, Vr *r, int kw)
{
    PrsNumItem it;
    if (r->in_nl && prs_numlist_next(&r->nc, &it))
        ev_error(ev, (Span){ r->file, it.beg, it.end }, "unexpected expression in %s", kw_name(kw));
    r->in_nl = 0;
}

static V3 next_unit_vector(Ev *ev, EvCursor *c, Vr *r, const char *what)
{
    V3 v = r ? vr_vector(ev, c, r) : ev_next_vector(ev, c);
    check_finite(ev, c->last, v, what);
    double l = v3_len(v);
    return l > 0 ? v3_scale(v, 1.0 / l) : v;
}

/* ---- mesh { triangle {..} smooth_triangle {..} ... [inside_vector V] } ------------------------ */

static int tex_slot(Ev *ev, RgTexture ***texs, int *ntex, RgTexture *t)
{
    for (int i = *ntex - 1; i >= 0; i--)
        if ((*texs)[i] == t) return i;
    if ((*ntex & (*ntex - 1)) == 0) {
        RgTexture **nt = bld_alloc(ev, sizeof *nt * (size_t)(*ntex ? *ntex * 2 : 4));
        if (*ntex) memcpy(nt, *texs, sizeof *nt * (size_t)*ntex);
        *texs = nt;
    }
    (*texs)[*ntex] = t;
    return (*ntex)++;
}

static RgObject *mesh_block(Ev *ev, const Ast *block, EvCursor *c)
{
    Buf vb = {NULL, 0, 0, sizeof(float[3])}, nb = {NULL, 0, 0, sizeof(float[3])};
    Buf fb = {NULL, 0, 0, sizeof(uint32_t[3])}, fnb = {NULL, 0, 0, sizeof(uint32_t[3])};
    Buf tb = {NULL, 0, 0, sizeof(int32_t)};
    Buf ub = {NULL, 0, 0, sizeof(double[2])};   /* three uv vectors per face, once any is given */
    MeshIn in;
    memset(&in, 0, sizeof in);
    int any_smooth = 0, any_tex = 0;
    uint32_t ndegen = 0;
    const Ast *it;
    while ((it = ev_peek(ev, c))) {
        if (it->kind == A_KW && it->op == K_inside_vector) {
            ev_next(ev, c);
            in.inside = next_unit_vector(ev, c, NULL, "inside_vector");
            in.has_inside = v3_len(in.inside) > 0;
            continue;
        }
        if (it->kind != A_BLOCK || (it->op != K_triangle && it->op != K_smooth_triangle)) break;
        ev_next(ev, c);
        int smooth = it->op == K_smooth_triangle;
        EvCursor tc;
        ev_cursor_init(ev, &tc, it);
        V3 p[3], n[3];
        Vr vr = {0};
        for (int k = 0; k < 3; k++) {
            p[k] = vr_vector(ev, &tc, &vr);
            check_finite(ev, tc.last, p[k], "mesh triangle vertex");
            if (smooth) n[k] = next_unit_vector(ev, &tc, &vr, "mesh triangle normal");
        }
        vr_end(ev, &vr, it->op);
        int32_t tex = -1;
        double uvs[3][2] = {{0, 0}, {0, 0}, {0, 0}};
        int has_uv = 0;
        const Ast *ti;
        while ((ti = ev_next(ev, &tc))) {
            if (ti->kind == A_BLOCK && ti->op == K_texture) {
                RgTexture *t = bld_texture(ev, ti);
                tex = tex_slot(ev, &in.texs, &in.ntex, t);
                any_tex = 1;
            } else if (ti->kind == A_KW && ti->op == K_uv_vectors) {
                for (int k = 0; k < 3; k++) {
                    V3 q = ev_next_vector(ev, &tc);
                    check_finite(ev, tc.last, q, "mesh triangle uv vector");
                    uvs[k][0] = q.x;
                    uvs[k][1] = q.y;
                }
                has_uv = 1;
            } else {
                bld_unexpected(ev, ti, kw_name(it->op));
            }
        }
        float fp[3][3];
        for (int k = 0; k < 3; k++) store_f(fp[k], p[k]);
        if (rt_mesh_face_degenerate(fp[0], fp[1], fp[2])) { ndegen++; continue; }
        uint32_t base = (uint32_t)vb.n;
        uint32_t *f = buf_push(ev, &fb, it->span);
        uint32_t *fn = buf_push(ev, &fnb, it->span);
        for (int k = 0; k < 3; k++) {
            memcpy(buf_push(ev, &vb, it->span), fp[k], sizeof fp[k]);
            f[k] = base + (uint32_t)k;
            fn[k] = RT_MESH_FLAT;
        }
        if (smooth) {
            float fnv[3][3];
            for (int k = 0; k < 3; k++) store_f(fnv[k], n[k]);
            if (smooth_ok(fp[0], fp[1], fp[2], fnv[0], fnv[1], fnv[2])) {
                uint32_t nbase = (uint32_t)nb.n;
                for (int k = 0; k < 3; k++) {
                    memcpy(buf_push(ev, &nb, it->span), fnv[k], sizeof fnv[k]);
                    fn[k] = nbase + (uint32_t)k;
                }
                any_smooth = 1;
            }
        }
        *(int32_t *)buf_push(ev, &tb, it->span) = tex;
        if (has_uv && ub.n == 0)      /* the first face with uv: the earlier ones get <0, 0> */
            while (ub.n < 3 * (fb.n - 1)) memset(buf_push(ev, &ub, it->span), 0, sizeof(double[2]));
        if (has_uv || ub.n)
            for (int k = 0; k < 3; k++) memcpy(buf_push(ev, &ub, it->span), uvs[k], sizeof uvs[k]);
    }
    if (fb.n == 0) ev_error(ev, block->span, "No triangles in triangle mesh.");
    if (ndegen)
        ev_warning(ev, block->span, "mesh: %u degenerate triangle(s) dropped", ndegen);
    in.nv = (uint32_t)vb.n;
    in.v = buf_to_arena(ev, &vb);
    in.nn = (uint32_t)nb.n;
    in.vn = nb.n ? buf_to_arena(ev, &nb) : NULL;
    free(nb.p);
    in.nf = (uint32_t)fb.n;
    in.f = buf_to_arena(ev, &fb);
    if (any_smooth) in.fn = buf_to_arena(ev, &fnb);
    free(fnb.p);
    if (any_tex) in.ftex = buf_to_arena(ev, &tb);
    free(tb.p);
    if (ub.n) {                       /* uv vectors k of face i: 3i + k */
        in.nuv = (uint32_t)ub.n;
        in.uv = buf_to_arena(ev, &ub);
        in.fuv = bld_alloc(ev, (size_t)in.nf * sizeof *in.fuv);
        for (uint32_t i = 0; i < in.nf; i++)
            for (int k = 0; k < 3; k++) in.fuv[i][k] = 3 * i + (uint32_t)k;
    }
    return mesh_object(ev, block->span, &in);
}

/* ---- mesh2 { vertex_vectors normal_vectors uv_vectors texture_list face_indices
 *              normal_indices uv_indices inside_vector } -------------------------------------- */

static float (*read_vectors(Ev *ev, const Ast *blk, uint32_t *n, int unit))[3]
{
    Rd r;
    rd_init(ev, &r, blk);
    uint32_t cnt = rd_count(&r);
    float (*v)[3] = bld_alloc(ev, (size_t)(cnt ? cnt : 1) * sizeof *v);
    for (uint32_t i = 0; i < cnt; i++) {
        if (!rd_peek(&r)) rd_short(&r, "vectors", cnt, i);
        V3 p = rd_vec(&r);
        check_finite(ev, r.last, p, unit ? "mesh2 normal" : "mesh2 vertex");
        if (unit) {
            double l = v3_len(p);
            if (l > 0) p = v3_scale(p, 1.0 / l);
        }
        store_f(v[i], p);
    }
    rd_end(&r, cnt, "vectors");
    *n = cnt;
    return v;
}

/* face_indices / normal_indices: n triples (face_indices may carry 1 or 3 texture indices). */
static uint32_t (*read_indices(Ev *ev, const Ast *blk, uint32_t *n, uint32_t limit, int with_tex,
                               int ntex, int32_t **ftex, int *per_vertex, int *any_tex))[3]
{
    Rd r;
    rd_init(ev, &r, blk);
    uint32_t cnt = rd_count(&r);
    uint32_t (*f)[3] = bld_alloc(ev, (size_t)(cnt ? cnt : 1) * sizeof *f);
    int32_t *tex = NULL;        /* ta tb tc per face, allocated at the first texture index */
    int is_face = blk->op == K_face_indices, is_uv = blk->op == K_uv_indices;
    for (uint32_t i = 0; i < cnt; i++) {
        if (!rd_peek(&r)) rd_short(&r, "index triples", cnt, i);
        V3 p = rd_vec(&r);
        double c3[3] = {p.x, p.y, p.z};
        for (int k = 0; k < 3; k++) {
            double x = c3[k];
            if (!(x >= 0 && x < (double)limit) || x != floor(x)) {
                if (is_face)
                    ev_error(ev, r.last, "Mesh face index out of range: %g (vertex_vectors has %u)", x, limit);
                if (is_uv)
                    ev_error(ev, r.last, "Mesh UV index out of range: %g (uv_vectors has %u)", x, limit);
                ev_error(ev, r.last, "Mesh normal index out of range: %g (normal_vectors has %u)", x, limit);
            }
            f[i][k] = (uint32_t)x;
        }
        if (with_tex) {
            if (tex) tex[3 * i] = tex[3 * i + 1] = tex[3 * i + 2] = -1;
            if (rd_next_is_float(&r)) {
                if (!tex) {
                    tex = malloc((size_t)cnt * 3 * sizeof *tex);
                    if (!tex) ev_error(ev, blk->span, "out of memory reading a mesh");
                    for (uint32_t j = 0; j < 3 * (i + 1); j++) tex[j] = -1;
                }
                double t[3];
                int nt = 0;
                while (nt < 3 && rd_next_is_float(&r)) t[nt++] = rd_float(&r);
                if (nt == 2) ev_error(ev, r.last, "mesh2: a face takes one or three texture indices, not two");
                for (int k = 0; k < nt; k++)
                    if (!(t[k] >= 0 && t[k] < ntex) || t[k] != floor(t[k]))
                        ev_error(ev, r.last, "Texture index out of range in mesh2: %g (texture_list has %d)", t[k], ntex);
                for (int k = 0; k < 3; k++) tex[3 * i + k] = (int32_t)t[nt == 3 ? k : 0];
                *any_tex = 1;
                if (nt == 3 && (t[1] != t[0] || t[2] != t[0])) *per_vertex = 1;
            }
        }
    }
    rd_end(&r, cnt, "index triples");
    *n = cnt;
    if (ftex) *ftex = tex;
    return f;
}

/* Texture groups of the faces: group i < ntex is texture_list entry i; every distinct
 * (ta, tb, tc) triple with different textures gets a blended group of its own. */
static void face_groups(Ev *ev, MeshIn *in, const int32_t *tex3, uint32_t nf)
{
    in->ftex = bld_alloc(ev, (size_t)(nf ? nf : 1) * sizeof *in->ftex);
    size_t cap = 64, used = 0;
    uint64_t *keys = malloc(cap * sizeof *keys);
    int32_t *ids = malloc(cap * sizeof *ids);
    Buf gt = {NULL, 0, 0, sizeof(RgTexture *)}, gv = {NULL, 0, 0, sizeof(VtxGroup *)};
    if (!keys || !ids) ev_error(ev, (Span){SRC_NONE, 0, 0}, "out of memory reading a mesh");
    memset(keys, 0xff, cap * sizeof *keys);
    for (int i = 0; i < in->ntex; i++) {
        *(RgTexture **)buf_push(ev, &gt, (Span){SRC_NONE, 0, 0}) = in->texs[i];
        *(VtxGroup **)buf_push(ev, &gv, (Span){SRC_NONE, 0, 0}) = NULL;
    }
    for (uint32_t i = 0; i < nf; i++) {
        int32_t a = tex3[3 * i], b = tex3[3 * i + 1], c = tex3[3 * i + 2];
        if (a == b && b == c) { in->ftex[i] = a; continue; }
        uint64_t key = ((uint64_t)(uint32_t)a << 42) ^ ((uint64_t)(uint32_t)b << 21) ^ (uint64_t)(uint32_t)c;
        size_t h = (size_t)((key * 0x9E3779B97F4A7C15ull) >> 20) & (cap - 1);
        while (keys[h] != UINT64_MAX && keys[h] != key) h = (h + 1) & (cap - 1);
        if (keys[h] == UINT64_MAX) {
            VtxGroup *g = bld_alloc(ev, sizeof *g);
            keys[h] = key;
            ids[h] = (int32_t)gt.n;
            *(RgTexture **)buf_push(ev, &gt, (Span){SRC_NONE, 0, 0}) =
                vertex_blend(ev, g, in->texs[a], in->texs[b], in->texs[c]);
            *(VtxGroup **)buf_push(ev, &gv, (Span){SRC_NONE, 0, 0}) = g;
            if (++used * 2 > cap) {               /* grow and rehash */
                size_t nc = cap * 2;
                uint64_t *nk = malloc(nc * sizeof *nk);
                int32_t *ni = malloc(nc * sizeof *ni);
                if (!nk || !ni) ev_error(ev, (Span){SRC_NONE, 0, 0}, "out of memory reading a mesh");
                memset(nk, 0xff, nc * sizeof *nk);
                for (size_t j = 0; j < cap; j++) {
                    if (keys[j] == UINT64_MAX) continue;
                    size_t hh = (size_t)((keys[j] * 0x9E3779B97F4A7C15ull) >> 20) & (nc - 1);
                    while (nk[hh] != UINT64_MAX) hh = (hh + 1) & (nc - 1);
                    nk[hh] = keys[j];
                    ni[hh] = ids[j];
                }
                free(keys); free(ids);
                keys = nk; ids = ni; cap = nc;
                h = SIZE_MAX;
            }
        }
        if (h == SIZE_MAX) {                      /* after a rehash: find it again */
            h = (size_t)((key * 0x9E3779B97F4A7C15ull) >> 20) & (cap - 1);
            while (keys[h] != key) h = (h + 1) & (cap - 1);
        }
        in->ftex[i] = ids[h];
    }
    free(keys);
    free(ids);
    in->ntex = (int)gt.n;
    in->texs = buf_to_arena(ev, &gt);
    in->vgrp = buf_to_arena(ev, &gv);
}

static RgObject *mesh2_block(Ev *ev, const Ast *block, EvCursor *c)
{
    MeshIn in;
    memset(&in, 0, sizeof in);
    const Ast *fi = NULL, *ni = NULL, *ui = NULL;
    int have_v = 0, per_vertex = 0, any_tex = 0;
    const Ast *it;
    while ((it = ev_peek(ev, c))) {
        if (it->kind == A_KW && it->op == K_inside_vector) {
            ev_next(ev, c);
            in.inside = next_unit_vector(ev, c, NULL, "inside_vector");
            in.has_inside = v3_len(in.inside) > 0;
            continue;
        }
        if (it->kind != A_BLOCK) break;
        switch (it->op) {
        case K_vertex_vectors:
            in.v = read_vectors(ev, it, &in.nv, 0);
            have_v = 1;
            break;
        case K_normal_vectors: in.vn = read_vectors(ev, it, &in.nn, 1); break;
        case K_uv_vectors: {            /* kept as given (double, as POV-Ray stores them) */
            Rd r;
            rd_init(ev, &r, it);
            uint32_t n = rd_count(&r);
            in.uv = n ? bld_alloc(ev, (size_t)n * sizeof *in.uv) : NULL;
            for (uint32_t i = 0; i < n; i++) {
                if (!rd_peek(&r)) rd_short(&r, "vectors", n, i);
                V3 q = rd_vec(&r);
                check_finite(ev, r.last, q, "mesh2 uv vector");
                in.uv[i][0] = q.x;
                in.uv[i][1] = q.y;
            }
            rd_end(&r, n, "vectors");
            in.nuv = n;
            break;
        }
        case K_uv_indices: ui = it; break;
        case K_texture_list: {
            EvCursor tc;
            ev_cursor_init(ev, &tc, it);
            double n = ev_next_float(ev, &tc);
            if (!(n >= 0) || n != floor(n) || n > 1e7) ev_error(ev, tc.last, "texture_list: invalid count %g", n);
            in.ntex = (int)n;
            in.texs = bld_alloc(ev, sizeof *in.texs * (size_t)(in.ntex + 1));
            for (int i = 0; i < in.ntex; i++) {
                const Ast *t = ev_next(ev, &tc);
                if (!t) ev_error(ev, it->span, "texture_list: %d textures announced but only %d given", in.ntex, i);
                if (t->kind != A_BLOCK || t->op != K_texture) bld_unexpected(ev, t, "texture_list");
                in.texs[i] = bld_texture(ev, t);
            }
            const Ast *t = ev_next(ev, &tc);
            if (t) ev_error(ev, t->span, "texture_list: more textures than the %d announced", in.ntex);
            break;
        }
        case K_face_indices: fi = it; break;
        case K_normal_indices: ni = it; break;
        default:
            goto done;
        }
        ev_next(ev, c);
    }
done:
    if (!have_v) ev_error(ev, block->span, "mesh2 needs vertex_vectors");
    if (!fi) ev_error(ev, block->span, "mesh2 needs face_indices");
    uint32_t nf;
    int32_t *tex3 = NULL;
    uint32_t (*f)[3] = read_indices(ev, fi, &nf, in.nv, 1, in.ntex, &tex3, &per_vertex, &any_tex);
    if (any_tex) face_groups(ev, &in, tex3, nf);
    free(tex3);
    uint32_t (*fn)[3] = NULL;
    if (ni) {
        if (!in.vn) ev_error(ev, ni->span, "normal_indices without normal_vectors");
        uint32_t nni;
        fn = read_indices(ev, ni, &nni, in.nn, 0, 0, NULL, NULL, NULL);
        if (nni != nf)
            ev_error(ev, ni->span, "normal_indices has %u entries but face_indices has %u", nni, nf);
    } else if (in.vn) {
        if (in.nn < in.nv)          /* the face indices index the normals too */
            for (uint32_t i = 0; i < nf; i++)
                for (int k = 0; k < 3; k++)
                    if (f[i][k] >= in.nn)
                        ev_error(ev, fi->span, "Mesh normal index out of range: face %u uses normal %u "
                                 "but normal_vectors has %u (no normal_indices given)", i, f[i][k], in.nn);
        fn = f;
    }
    /* uv indices: uv_indices, else the face indices when there are as many uv vectors as
     * vertices, else all uv vector 0 when there is only one (POV-Ray's rules) */
    if (ui) {
        uint32_t nui;
        in.fuv = read_indices(ev, ui, &nui, in.uv ? in.nuv : 1, 0, 0, NULL, NULL, NULL);
        if (nui != nf)
            ev_error(ev, ui->span, "uv_indices has %u entries but face_indices has %u", nui, nf);
        if (!in.uv) in.fuv = NULL;     /* no uv vectors: POV-Ray takes the one uv <0, 0> */
    } else if (in.uv && in.nuv != in.nv) {
        if (in.nuv != 1)
            ev_error(ev, fi->span, "mesh2: uv_vectors has %u entries but vertex_vectors has %u: "
                     "uv_indices are needed", in.nuv, in.nv);
        in.fuv = bld_alloc(ev, (size_t)(nf ? nf : 1) * sizeof *in.fuv);   /* zeroed: all 0 */
    }
    /* drop degenerate faces (as POV-Ray does), keep the arrays parallel. Faces whose normals
     * fail POV-Ray's test are shaded flat (fn[i][0] = RT_MESH_FLAT): when the normal indices are
     * the face indices, they get an array of their own only if some face needs that mark. */
    if (fn && fn == f) {
        int any_flat = 0;
        for (uint32_t i = 0; i < nf && !any_flat; i++)
            any_flat = !rt_mesh_face_degenerate(in.v[f[i][0]], in.v[f[i][1]], in.v[f[i][2]]) &&
                       !smooth_ok(in.v[f[i][0]], in.v[f[i][1]], in.v[f[i][2]], in.vn[f[i][0]],
                                  in.vn[f[i][1]], in.vn[f[i][2]]);
        if (any_flat) {
            uint32_t (*ff)[3] = bld_alloc(ev, (size_t)nf * sizeof *ff);
            memcpy(ff, f, (size_t)nf * sizeof *ff);
            fn = ff;
        }
    }
    uint32_t k = 0, ndegen = 0;
    for (uint32_t i = 0; i < nf; i++) {
        if (rt_mesh_face_degenerate(in.v[f[i][0]], in.v[f[i][1]], in.v[f[i][2]])) { ndegen++; continue; }
        if (k != i) {
            memcpy(f[k], f[i], sizeof f[k]);
            if (fn && fn != f) memcpy(fn[k], fn[i], sizeof fn[k]);
            if (in.fuv) memcpy(in.fuv[k], in.fuv[i], sizeof in.fuv[k]);
            if (in.ftex) in.ftex[k] = in.ftex[i];
        }
        if (fn && fn != f && !smooth_ok(in.v[f[k][0]], in.v[f[k][1]], in.v[f[k][2]], in.vn[fn[k][0]],
                                         in.vn[fn[k][1]], in.vn[fn[k][2]]))
            fn[k][0] = RT_MESH_FLAT;
        k++;
    }
    if (k == 0) ev_error(ev, block->span, "No triangles in triangle mesh.");
    if (ndegen) ev_warning(ev, fi->span, "mesh2: %u degenerate triangle(s) dropped", ndegen);
    in.f = f;
    in.fn = fn;
    in.nf = k;
    return mesh_object(ev, block->span, &in);
}

/* ---- triangle { P1, P2, P3 }  smooth_triangle { P1, N1, P2, N2, P3, N3 } --------------------- */

static RgObject *triangle_block(Ev *ev, const Ast *block, EvCursor *c)
{
    int smooth = block->op == K_smooth_triangle;
    RtTri *t = bld_alloc(ev, sizeof *t);
    Vr vr = {0};
    for (int k = 0; k < 3; k++) {
        t->p[k] = vr_vector(ev, c, &vr);
        check_finite(ev, c->last, t->p[k], "triangle vertex");
        if (smooth) t->n[k] = next_unit_vector(ev, c, &vr, "smooth_triangle normal");
    }
    vr_end(ev, &vr, block->op);
    V3 ng = v3_cross(v3_sub(t->p[0], t->p[1]), v3_sub(t->p[2], t->p[1]));
    double len = v3_len(ng);
    t->smooth = smooth;
    if (len == 0.0) {
        t->smooth = -1;
        ev_warning(ev, block->span, "Degenerate triangle. Please remove.");
    } else {
        t->ng = v3_scale(ng, 1.0 / len);
        if (smooth) {
            double x = v3_dot(t->ng, t->n[0]), y = v3_dot(t->ng, t->n[1]), z = v3_dot(t->ng, t->n[2]);
            if (!((x < 0 && y < 0 && z < 0) || (x > 0 && y > 0 && z > 0))) {
                t->smooth = -1;       /* POV-Ray flags it degenerate: it is not rendered */
                ev_warning(ev, block->span, "Degenerate triangle. Please remove.");
            }
        }
    }
    RgObject *o = new_object(ev, smooth ? RG_SMOOTH_TRIANGLE : RG_TRIANGLE, block->span);
    o->u.tri.t = t;
    return o;
}

/* ---- polygon { N, P1, ..., PN }: sub-polygons close on their first point, even-odd rule ------ */

static RgObject *polygon_block(Ev *ev, const Ast *block, EvCursor *c)
{
    double dn = ev_next_float(ev, c);
    Span ns = c->last;
    if (!(dn == floor(dn)) || dn < 0 || dn > 1e8) ev_error(ev, ns, "polygon: invalid point count %g", dn);
    int n = (int)dn;
    if (n < 3) ev_error(ev, block->span, "Polygon needs at least three points.");
    V3 *p = bld_alloc(ev, sizeof *p * (size_t)(n + 1));
    for (int i = 0; i < n; i++) {
        const Ast *a = ev_peek(ev, c);
        if (!a || !ev_is_expr(a))
            ev_error(ev, a ? a->span : block->span, "polygon: %d points announced but only %d given", n, i);
        p[i] = ev_next_vector(ev, c);
        check_finite(ev, c->last, p[i], "polygon point");
    }
    /* the plane as POV-Ray picks it: u = the first point away from p0, w = u x v for the
     * first later point v not on that line; collinear or non-coplanar points (farther than
     * 1e-10 from the plane) make POV-Ray ignore the polygon silently: prt warns */
    RtPoly *pl = bld_alloc(ev, sizeof *pl);
    int bad = 0, i = 1;
    V3 u = v3(0, 0, 0), w = v3(0, 0, 0);
    for (; i < n; i++) {
        u = v3_sub(p[i], p[0]);
        if (v3_dot(u, u) > 1e-10) break;
    }
    for (i++; i < n; i++) {
        V3 v = v3_sub(p[i], p[0]);
        w = v3_cross(u, v);
        if (v3_dot(v, v) > 1e-10 && v3_dot(w, w) > 1e-10) break;
    }
    if (i >= n) {
        ev_warning(ev, block->span, "polygon points are collinear: the polygon is ignored (as POV-Ray does)");
        bad = 1;
        w = v3(0, 0, 1);
        u = v3(1, 0, 0);
    }
    V3 nz = v3_norm(w);
    V3 ex = v3_norm(u);
    pl->origin = p[0];
    pl->nz = nz;
    pl->ex = ex;
    pl->ey = v3_cross(nz, ex);
    for (int k = 0; k < n && !bad; k++)
        if (fabs(v3_dot(v3_sub(p[k], p[0]), nz)) > 1e-10) {
            ev_warning(ev, block->span, "polygon points are not coplanar: the polygon is ignored (as POV-Ray does)");
            bad = 1;
        }
    pl->pt = bld_alloc(ev, sizeof *pl->pt * (size_t)(2 * n + 2));
    int ne = 0, start = 0;
    pl->lo = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
    pl->hi = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    for (int i = 0; i < n; i++) {
        pl->lo = v3(d_min(pl->lo.x, p[i].x), d_min(pl->lo.y, p[i].y), d_min(pl->lo.z, p[i].z));
        pl->hi = v3(d_max(pl->hi.x, p[i].x), d_max(pl->hi.y, p[i].y), d_max(pl->hi.z, p[i].z));
    }
    double (*uv)[2] = bld_alloc(ev, sizeof *uv * (size_t)(n + 1));
    for (int i = 0; i < n; i++) {
        V3 q = v3_sub(p[i], p[0]);
        uv[i][0] = v3_dot(q, ex);
        uv[i][1] = v3_dot(q, pl->ey);
    }
    i = 0;
    while (i < n) {
        start = i;
        int closed = 0;
        for (i = start + 1; i < n; i++) {
            memcpy(pl->pt[2 * ne], uv[i - 1], sizeof uv[0]);
            memcpy(pl->pt[2 * ne + 1], uv[i], sizeof uv[0]);
            ne++;
            if (p[i].x == p[start].x && p[i].y == p[start].y && p[i].z == p[start].z) {
                closed = 1;
                i++;
                break;
            }
        }
        if (!closed) {
            ev_warning(ev, block->span, "Polygon not closed. Closing it.");
            memcpy(pl->pt[2 * ne], uv[n - 1], sizeof uv[0]);
            memcpy(pl->pt[2 * ne + 1], uv[start], sizeof uv[0]);
            ne++;
        }
    }
    pl->nedges = bad ? 0 : ne;
    RgObject *o = new_object(ev, RG_POLYGON, block->span);
    o->u.poly.p = pl;
    return o;
}

/* ---- entry ------------------------------------------------------------------------------------ */

int bld_is_mesh_kw(int kw)
{
    return kw == K_mesh || kw == K_mesh2 || kw == K_triangle || kw == K_smooth_triangle ||
           kw == K_polygon;
}

RgObject *bld_mesh_shape(Ev *ev, const Ast *block, EvCursor *c)
{
    switch (block->op) {
    case K_mesh: return mesh_block(ev, block, c);
    case K_mesh2: return mesh2_block(ev, block, c);
    case K_polygon: return polygon_block(ev, block, c);
    default: return triangle_block(ev, block, c);
    }
}
