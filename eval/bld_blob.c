/* bld_blob.c — blob { threshold, sphere { }, cylinder { }, component }: the components with
 * POV-Ray's rules for their transforms, into the RgBlob of render/blob.h. */
#include <string.h>
#include "eval/bld.h"
#include "render/blob.h"

typedef struct BlobRead {
    RgBlobComp *comp;
    int n, cap;
    int warned_tex;         /* the component-texture warning was given for this blob */
} BlobRead;

static RgBlobComp *add_comp(Ev *ev, BlobRead *r)
{
    if (r->n == r->cap) {
        int cap = r->cap ? r->cap * 2 : 8;
        RgBlobComp *v = bld_alloc(ev, sizeof *v * (size_t)cap);
        if (r->n) memcpy(v, r->comp, sizeof *v * (size_t)r->n);
        r->comp = v;
        r->cap = cap;
    }
    RgBlobComp *c = &r->comp[r->n++];
    memset(c, 0, sizeof *c);
    return c;
}

/* Whether t's linear part is s times an orthogonal matrix (a sphere stays a sphere); *s set. */
static int similarity(const Xform *t, double *s)
{
    double g[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            g[i][j] = t->m[0][i] * t->m[0][j] + t->m[1][i] * t->m[1][j] + t->m[2][i] * t->m[2][j];
    double s2 = g[0][0];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            if (fabs(g[i][j] - (i == j ? s2 : 0.0)) > 1e-12 * s2)
                return 0;
    *s = sqrt(s2);
    return s2 > 0.0;
}

/* A transform given in a component: a plain sphere moves (translate, rotate, uniform scale);
 * anything else becomes an ellipsoid mapped by its own transform, as in POV-Ray. */
static void comp_transform(Ev *ev, RgBlobComp *c, const Xform *t)
{
    double s;
    if (!c->cylinder && !c->xf && similarity(t, &s)) {
        c->o = xf_point(t, c->o);
        c->radius *= s;
        return;
    }
    Xform *x = bld_alloc(ev, sizeof *x);
    if (c->xf) xf_compose(x, c->xf, t);
    else *x = *t;
    c->xf = x;
}

/* The frame of a cylinder component: element z along base -> apex, origin at the base. */
static const Xform *cylinder_frame(Ev *ev, V3 base, V3 axis)
{
    V3 h = fabs(axis.x) <= fabs(axis.y) && fabs(axis.x) <= fabs(axis.z) ? v3(1, 0, 0)
         : fabs(axis.y) <= fabs(axis.z) ? v3(0, 1, 0) : v3(0, 0, 1);
    V3 ex = v3_norm(v3_cross(h, axis)), ey = v3_cross(axis, ex);
    double v[12] = {ex.x, ex.y, ex.z, ey.x, ey.y, ey.z, axis.x, axis.y, axis.z,
                    base.x, base.y, base.z};
    Xform *x = bld_alloc(ev, sizeof *x);
    xf_identity(x);
    (void)xf_matrix(x, v);      /* orthonormal: never singular */
    return x;
}

/* [strength] S */
static double read_strength(Ev *ev, EvCursor *c)
{
    const Ast *p = ev_peek(ev, c);
    if (p && p->kind == A_KW && p->op == K_strength)
        ev_next(ev, c);
    return ev_next_float(ev, c);
}

/* The modifiers of a sphere { } / cylinder { } component: transforms and textures. */
static void comp_modifiers(Ev *ev, EvCursor *c, BlobRead *r, RgBlobComp *comp, const char *what)
{
    const Ast *it;
    Xform xf;
    while ((it = ev_next(ev, c))) {
        if (bld_xform_item(ev, c, it, &xf)) {
            comp_transform(ev, comp, &xf);
            continue;
        }
        if (it->kind == A_BLOCK && (it->op == K_texture || it->op == K_pigment
                                    || it->op == K_normal || it->op == K_finish)) {
            /* read for its errors; the blob's own texture is used */
            if (it->op == K_texture) (void)bld_texture(ev, it);
            else if (it->op == K_pigment) (void)bld_pigment(ev, it, NULL);
            else if (it->op == K_normal) (void)bld_normal(ev, it, NULL);
            else (void)bld_finish_block(ev, it, NULL);
            if (!r->warned_tex)
                ev_warning(ev, it->span, "blob component textures are not supported yet: "
                           "the blob's own texture is used");
            r->warned_tex = 1;
            continue;
        }
        if (it->kind == A_KW || it->kind == A_BLOCK)
            ev_error(ev, it->span, "'%s' cannot be used in a blob %s component", kw_name(it->op),
                     what);
        bld_unexpected(ev, it, what);
    }
}

static void check_comp(Ev *ev, const RgBlobComp *c, Span at)
{
    if (c->strength == 0.0)
        ev_warning(ev, at, "blob component of strength 0 has no effect");
    else if (c->radius == 0.0)
        ev_warning(ev, at, "blob component of radius 0 has no effect");
}

/* sphere { <Center>, Radius, [strength] S [modifiers] } */
static void sphere_comp(Ev *ev, const Ast *block, BlobRead *r)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    RgBlobComp *comp = add_comp(ev, r);
    comp->o = ev_next_vector(ev, &c);
    comp->radius = ev_next_float(ev, &c);
    comp->strength = read_strength(ev, &c);
    check_comp(ev, comp, block->span);
    comp_modifiers(ev, &c, r, comp, "sphere");
}

/* cylinder { <Base>, <Apex>, Radius, [strength] S [modifiers] } */
static void cylinder_comp(Ev *ev, const Ast *block, BlobRead *r)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    RgBlobComp *comp = add_comp(ev, r);
    V3 base = ev_next_vector(ev, &c), apex = ev_next_vector(ev, &c);
    Span as = c.last;
    comp->cylinder = 1;
    comp->radius = ev_next_float(ev, &c);
    comp->strength = read_strength(ev, &c);
    V3 axis = v3_sub(apex, base);
    comp->len = v3_len(axis);
    if (comp->len < 1e-10)
        ev_error(ev, as, "degenerate cylinder component in blob: its end points are the same");
    comp->xf = cylinder_frame(ev, base, v3_scale(axis, 1.0 / comp->len));
    check_comp(ev, comp, block->span);
    comp_modifiers(ev, &c, r, comp, "cylinder");
}

/* The elements of the components (a cylinder is three), then the field data. */
static const RgBlob *make_blob(Ev *ev, const BlobRead *r, double threshold)
{
    int ne = 0;
    for (int i = 0; i < r->n; i++) ne += r->comp[i].cylinder ? 3 : 1;
    RgBlobElem *e = bld_alloc(ev, sizeof *e * (size_t)ne);
    memset(e, 0, sizeof *e * (size_t)ne);
    int k = 0;
    for (int i = 0; i < r->n; i++) {
        const RgBlobComp *c = &r->comp[i];
        static const RgBlobElemKind cyl[3] = {RG_BLOBE_CYLINDER, RG_BLOBE_BASE_HEMI,
                                              RG_BLOBE_APEX_HEMI};
        int parts = c->cylinder ? 3 : 1;
        for (int j = 0; j < parts; j++, k++) {
            e[k].kind = c->cylinder ? cyl[j] : c->xf ? RG_BLOBE_ELLIPSOID : RG_BLOBE_SPHERE;
            e[k].o = c->cylinder ? v3(0, 0, 0) : c->o;
            e[k].rad2 = c->radius * c->radius;
            e[k].len = c->len;
            e[k].c[2] = c->strength;
            e[k].xf = c->xf;
            e[k].comp = i;
        }
    }
    RgBlob *b = bld_alloc(ev, sizeof *b);
    memset(b, 0, sizeof *b);
    b->threshold = threshold;
    b->nelem = ne;
    b->ncomp = r->n;
    b->comp = r->comp;
    rt_blob_prepare(b, e);
    return b;
}

/* blob { [threshold T] COMPONENTS... } — the caller reads the object modifiers after it
 * (sturm, hierarchy, textures, transforms). */
RgObject *bld_blob_shape(Ev *ev, const Ast *block, EvCursor *c)
{
    BlobRead r = {0};
    double threshold = 1.0;
    const Ast *p;
    while ((p = ev_peek(ev, c))) {
        if (p->kind == A_KW && p->op == K_threshold) {
            ev_next(ev, c);
            threshold = ev_next_float(ev, c);
        } else if (p->kind == A_KW && p->op == K_component) {
            /* component Strength, Radius, <Center> (the old syntax) */
            ev_next(ev, c);
            Span at = p->span;
            RgBlobComp *comp = add_comp(ev, &r);
            comp->strength = ev_next_float(ev, c);
            comp->radius = ev_next_float(ev, c);
            comp->o = ev_next_vector(ev, c);
            check_comp(ev, comp, at);
        } else if (p->kind == A_BLOCK && p->op == K_sphere) {
            ev_next(ev, c);
            sphere_comp(ev, p, &r);
        } else if (p->kind == A_BLOCK && p->op == K_cylinder) {
            ev_next(ev, c);
            cylinder_comp(ev, p, &r);
        } else {
            break;
        }
    }
    if (r.n == 0)
        ev_error(ev, block->span, "blob needs at least one component (sphere, cylinder or component)");
    BldObj *bo = bld_alloc(ev, sizeof *bo);
    memset(bo, 0, sizeof *bo);
    bo->o.kind = RG_BLOB;
    bo->o.span = block->span;
    bo->o.u.blob.b = make_blob(ev, &r, threshold);
    return &bo->o;
}
