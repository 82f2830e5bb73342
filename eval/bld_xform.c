/* bld_xform.c — transform items (translate/rotate/scale/matrix/transform{}/inverse) and applying them. */
/* They apply to objects, textures, pigments, normals and lights (cameras: see bld_scene.c). */
#include <math.h>
#include <string.h>
#include "eval/bld.h"

Xform *bld_xf_dup(Ev *ev, const Xform *t)
{
    Xform *r = bld_alloc(ev, sizeof *r);
    if (t) *r = *t;
    else xf_identity(r);
    return r;
}

void bld_xf_apply(Ev *ev, Xform **slot, const Xform *t)
{
    Xform *r = bld_alloc(ev, sizeof *r);
    if (*slot) xf_compose(r, *slot, t);
    else *r = *t;
    *slot = r;
}

/* scale V: POV-Ray warns about each 0 component and takes it as 1 (xf_scale does the 1). */
static void read_scale(Ev *ev, EvCursor *c, Xform *out)
{
    V3 s = ev_next_vector(ev, c);
    static const char axis[3] = {'x', 'y', 'z'};
    for (int i = 0; i < 3; i++)
        if (v3_get(s, i) == 0.0)
            ev_warning(ev, c->last, "scale %c by 0 is changed to 1 (as POV-Ray does)", axis[i]);
    xf_scale(out, s);
}

/* matrix <v00, v01, v02, v10, v11, v12, v20, v21, v22, v30, v31, v32> */
static void read_matrix(Ev *ev, EvCursor *c, const Ast *kw, Xform *out)
{
    const Ast *e = ev_next(ev, c);
    if (!e || e->kind != A_VEC || e->nkids != 12)
        ev_error(ev, e ? e->span : kw->span, "matrix needs a vector of 12 floats");
    double v[12];
    for (int i = 0; i < 12; i++) v[i] = ev_float(ev, e->kids[i]);
    /* POV-Ray: a column that scales by 0 (all of its first three rows ~0) gets a 1 on the
     * diagonal, with a warning */
    for (int i = 0; i < 3; i++)
        if (fabs(v[i]) < 1e-10 && fabs(v[3 + i]) < 1e-10 && fabs(v[6 + i]) < 1e-10) {
            ev_warning(ev, e->span, "matrix column %d scales by 0: changed to 1 (as POV-Ray does)", i + 1);
            v[i * 3 + i] = 1.0;
        }
    if (xf_matrix(out, v) != 0)
        ev_error(ev, e->span, "matrix is singular");
}

/* transform Ident (after the A_KW) */
static void read_transform_ident(Ev *ev, EvCursor *c, const Ast *kw, Xform *out)
{
    const Ast *e = ev_next(ev, c);
    if (!e || !ev_is_expr(e))
        ev_error(ev, e ? e->span : kw->span, "expected a transform identifier after 'transform'");
    Value v;
    ev_eval(ev, e, &v);
    if (v.kind != V_TRANSFORM)
        ev_error(ev, e->span, "expected a transform, not a %s", ev_kind_name(v.kind));
    *out = *v.u.xf;
}

int bld_xform_item(Ev *ev, EvCursor *c, const Ast *it, Xform *out)
{
    if (it->kind == A_BLOCK && it->op == K_transform) {
        *out = *bld_transform_block(ev, it);
        return 1;
    }
    if (it->kind != A_KW) return 0;
    switch (it->op) {
    case K_translate: xf_translate(out, ev_next_vector(ev, c)); return 1;
    case K_rotate: xf_rotate(out, ev_next_vector(ev, c)); return 1;
    case K_scale: read_scale(ev, c, out); return 1;
    case K_matrix: read_matrix(ev, c, it, out); return 1;
    case K_transform: read_transform_ident(ev, c, it, out); return 1;
    default: return 0;
    }
}

/* transform { [TRANSFORM_IDENT] [translate|rotate|scale|matrix|transform ...] [inverse] }:
 * items compose in order; `inverse` anywhere inverts the whole block (as POV-Ray does). */
Xform *bld_transform_block(Ev *ev, const Ast *block)
{
    Xform acc, step;
    int inverse = 0;
    xf_identity(&acc);
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (bld_xform_item(ev, &c, it, &step)) {
            xf_compose(&acc, &acc, &step);
        } else if (it->kind == A_KW && it->op == K_inverse) {
            inverse = 1;
        } else if (ev_is_expr(it)) {
            Value v;
            ev_eval(ev, it, &v);
            if (v.kind != V_TRANSFORM)
                ev_error(ev, it->span, "expected a transform, not a %s", ev_kind_name(v.kind));
            xf_compose(&acc, &acc, v.u.xf);
        } else {
            bld_unexpected(ev, it, "transform");
        }
    }
    if (inverse) xf_invert(&acc, &acc);
    return bld_xf_dup(ev, &acc);
}

RgPigment *bld_xf_pigment(Ev *ev, const RgPigment *p, const Xform *t)
{
    return bld_pattern_xf_pigment(ev, p, t);   /* with the sub-pigments of maps and lists */
}

RgNormal *bld_xf_normal(Ev *ev, const RgNormal *n, const Xform *t)
{
    RgNormal *r = bld_alloc(ev, sizeof *r);
    *r = *n;
    bld_xf_apply(ev, &r->xf, t);
    return r;
}

/* A transform moves every layer's pigment and normal pattern (the finish is uniform). */
RgTexture *bld_xf_texture(Ev *ev, const RgTexture *tex, const Xform *t)
{
    if (!tex) return NULL;
    RgTexture *r = bld_alloc(ev, sizeof *r);
    *r = *tex;
    if (r->tmap) r->tmap = bld_pattern_xf_texmap(ev, r->tmap, t);   /* texture maps */
    if (r->pigment) r->pigment = bld_xf_pigment(ev, r->pigment, t);
    if (r->normal) r->normal = bld_xf_normal(ev, r->normal, t);
    r->next_layer = bld_xf_texture(ev, tex->next_layer, t);
    return r;
}

void bld_xf_light(Ev *ev, RgLight *l, const Xform *t)
{
    l->pos = xf_point(t, l->pos);
    l->point_at = xf_point(t, l->point_at);
    l->area_axis1 = xf_dir(t, l->area_axis1);   /* added 2026-12-20 (H33): area_light axes */
    l->area_axis2 = xf_dir(t, l->area_axis2);
    RgObject *ll = ((BldLight *)l)->looks_like;
    if (ll) bld_xf_object(ev, ll, t);
}

/* Moves the world-space parts of a subtree (textures, lights) without touching its xf. */
static void xf_world_parts(Ev *ev, RgObject *o, const Xform *t)
{
    BldObj *b = (BldObj *)o;
    if (o->tex) o->tex = bld_xf_texture(ev, o->tex, t);
    if (o->interior_tex) o->interior_tex = bld_xf_texture(ev, o->interior_tex, t);
    for (int i = 0; i < b->nlights; i++) bld_xf_light(ev, b->lights[i], t);
    for (int i = 0; i < o->nkids; i++) xf_world_parts(ev, o->kids[i], t);
}

void bld_xf_object(Ev *ev, RgObject *o, const Xform *t)
{
    if (o->xf) xf_compose(o->xf, o->xf, t);   /* an object's xf is private to it */
    else o->xf = bld_xf_dup(ev, t);
    xf_world_parts(ev, o, t);
    /* clipped_by / bounded_by objects live in the object's parent space */
    for (int i = 0; i < o->nclip; i++) bld_xf_object(ev, o->clip[i], t);
    if (o->bound != o->clip)
        for (int i = 0; i < o->nbound; i++) bld_xf_object(ev, o->bound[i], t);
}
