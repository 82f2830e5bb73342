/* bld_object.c — object blocks: shapes, CSG, object { } copies, object modifiers, and the
 * placement of built objects (texture/interior/flag push-down, lights out of CSG). */
#include <string.h>
#include "eval/bld.h"
#include "render/mesh.h"


static int is_csg(RgKind k)
{
    return k == RG_UNION || k == RG_MERGE || k == RG_INTERSECTION || k == RG_DIFFERENCE;
}

/* Meshes (triangle, smooth_triangle, polygon, mesh, mesh2) are built by eval/bld_mesh.c (the
 * meshes issue). It is linked once render/mesh.am is part of the build; that fragment defines
 * PRT_WITH_MESH (AM_CPPFLAGS += -DPRT_WITH_MESH) to route the mesh keywords to it. */
#ifdef PRT_WITH_MESH
static int is_mesh_kw(int kw) { return bld_is_mesh_kw(kw); }
#else
static int is_mesh_kw(int kw) { (void)kw; return 0; }
#endif

/* Shapes POV-Ray 3.7 has that prt does not build yet (a located error, never silence). */
static int is_unsupported_shape_kw(int kw)
{
    if (is_mesh_kw(kw)) return 0;
    switch (kw) {
    case K_height_field: case K_isosurface:
    case K_parametric:              /* (julia_fractal: H42, eval/bld_julia.c) */
    case K_polynomial:
    case K_sphere_sweep: case K_text: case K_ovus:
    case K_mesh: case K_mesh2: case K_triangle: case K_smooth_triangle: case K_polygon:
        return 1;
    default:
        return 0;
    }
}

int bld_is_object_kw(int kw)
{
    switch (kw) {
    case K_sphere: case K_box: case K_plane: case K_cylinder: case K_cone: case K_disc:
    case K_quadric: case K_torus: case K_union: case K_merge: case K_intersection:
    case K_difference: case K_object: case K_light_source:
    case K_quartic: case K_cubic: case K_poly:
    case K_superellipsoid:          /* eval/bld_super.c (H37) */
    case K_bicubic_patch:           /* eval/bld_bicubic.c (H41) */
    case K_julia_fractal:           /* eval/bld_julia.c (H42) */
    case K_blob:                    /* eval/bld_blob.c (H36) */
    case K_prism:                   /* eval/bld_prism.c (H34) */
    case K_lathe: case K_sor:       /* eval/bld_lathe.c (H35) */
        return 1;
    default:
        return is_mesh_kw(kw) || is_unsupported_shape_kw(kw);
    }
}

/* Arena arrays grow by doubling: room for element n is made when n is 0 or a power of two
 * (capacity is then the next power of two, at least 4), so appending is amortised O(1). */
static void *grow(Ev *ev, void *v, int n, size_t elem)
{
    if (n >= 4 && (n & (n - 1)) != 0) return v;
    if (n > 0 && n < 4) return v;
    size_t cap = n ? (size_t)n * 2 : 4;
    void *r = bld_alloc(ev, elem * cap);
    if (n) memcpy(r, v, elem * (size_t)n);
    return r;
}

/* The capacity grow() assumes for an array of n elements made elsewhere (copies). */
static size_t cap_for(int n)
{
    size_t c = 4;
    while (c < (size_t)n) c *= 2;
    return c;
}

static RgObject *new_obj(Ev *ev, RgKind kind, Span span)
{
    BldObj *b = bld_alloc(ev, sizeof *b);
    b->o.kind = kind;
    b->o.span = span;
    return &b->o;
}

static void add_light(Ev *ev, RgObject *o, RgLight *l)
{
    BldObj *b = (BldObj *)o;
    b->lights = grow(ev, b->lights, b->nlights, sizeof *b->lights);
    b->lights[b->nlights++] = l;
}

RgLight *bld_light_copy(Ev *ev, const RgLight *l)
{
    BldLight *r = bld_alloc(ev, sizeof *r);
    *r = *(const BldLight *)l;
    if (r->looks_like) r->looks_like = bld_obj_copy(ev, r->looks_like);
    return &r->l;
}

static RgObject **objs_copy(Ev *ev, RgObject *const *v, int n)
{
    if (!n) return NULL;
    RgObject **r = bld_alloc(ev, sizeof *r * cap_for(n));
    for (int i = 0; i < n; i++) r[i] = bld_obj_copy(ev, v[i]);
    return r;
}

/* Deep copy of the object tree (textures are shared: they are copied on write). */
RgObject *bld_obj_copy(Ev *ev, const RgObject *o)
{
    const BldObj *src = (const BldObj *)o;
    BldObj *b = bld_alloc(ev, sizeof *b);
    *b = *src;
    RgObject *r = &b->o;
    if (o->xf) r->xf = bld_xf_dup(ev, o->xf);
    r->kids = objs_copy(ev, o->kids, o->nkids);
    r->clip = objs_copy(ev, o->clip, o->nclip);
    if (o->bound == o->clip) r->bound = r->clip;
    else r->bound = objs_copy(ev, o->bound, o->nbound);
    if (src->nlights) {
        b->lights = bld_alloc(ev, sizeof *b->lights * cap_for(src->nlights));
        for (int i = 0; i < src->nlights; i++) b->lights[i] = bld_light_copy(ev, src->lights[i]);
    }
    return r;
}

/* ---- object modifiers --------------------------------------------------------------------- */

/* The texture layer that pigment{}/normal{}/finish{} given directly on an object modify: a
 * copy of the object's top layer (POV-Ray modifies a plain texture in place, layered or not;
 * only a texture_map/material_map top gets a new default layer, with the textures issue),
 * or a copy of the default texture when the object has none. */
static RgTexture *plain_layer(Ev *ev, RgObject *o, Span at)
{
    if (!o->tex) o->tex = bld_tex_copy_layer(ev, bld_default_texture(ev));
    else {
        /* POV-Ray: "Cannot layer over a patterned texture." (measured) */
        if (o->tex->tmap) ev_error(ev, at, "cannot layer over a patterned texture");
        o->tex = bld_tex_copy_layer(ev, o->tex);
    }
    return o->tex;
}

/* A texture over the ones an object has. A texture_map / texture list / average is a whole
 * texture: POV-Ray layers nothing over it nor it over anything (its messages, measured). */
static RgTexture *layer_over(Ev *ev, RgTexture *top, RgTexture *below, Span at)
{
    if (!below) return top;
    if (top->tmap) ev_error(ev, at, "cannot layer a patterned texture over another");
    if (below->tmap) ev_error(ev, at, "cannot layer over a patterned texture");
    RgTexture *r = bld_tex_copy_chain(ev, top), *last = r;
    while (last->next_layer) last = last->next_layer;
    last->next_layer = below;
    return r;
}

static int has_texture(const RgObject *o)
{
    if (o->tex || o->interior_tex) return 1;
    for (int i = 0; i < o->nkids; i++)
        if (has_texture(o->kids[i])) return 1;
    return 0;
}

/* clipped_by { OBJECTS... [TRANSFORMS...] } | clipped_by { bounded_by } (and the converse for
 * bounded_by): returns the list; *link is set when the other list is named instead. The
 * objects must be untextured (as in POV-Ray); transforms after them move them all. */
static RgObject **clip_bound_list(Ev *ev, const Ast *block, int other_kw, int *n, int *link)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const Ast *it;
    RgObject **v = NULL;
    int cnt = 0;
    Xform xf;
    *link = 0;
    while ((it = ev_next(ev, &c))) {
        if (it->kind == A_KW && it->op == other_kw && cnt == 0) {
            *link = 1;
            continue;
        }
        if (cnt && bld_xform_item(ev, &c, it, &xf)) {
            for (int i = 0; i < cnt; i++) bld_xf_object(ev, v[i], &xf);
            continue;
        }
        Value val;
        if (it->kind == A_BLOCK && bld_is_object_kw(it->op)) {
            bld_object_value(ev, it, &val);
        } else if (ev_is_expr(it)) {
            ev_eval(ev, it, &val);
            if (val.kind == V_OBJECT) val.u.obj = bld_obj_copy(ev, val.u.obj);
        } else {
            bld_unexpected(ev, it, kw_name(block->op));
        }
        if (val.kind != V_OBJECT)
            ev_error(ev, it->span, "%s needs objects, not a %s", kw_name(block->op),
                     ev_kind_name(val.kind));
        if (has_texture(val.u.obj))
            ev_error(ev, it->span, "%s objects must not have a texture", kw_name(block->op));
        v = grow(ev, v, cnt, sizeof *v);
        v[cnt++] = val.u.obj;
    }
    if (!cnt && !*link) ev_error(ev, block->span, "%s needs at least one object", kw_name(block->op));
    *n = cnt;
    return v;
}

static RgObject **append_objs(Ev *ev, RgObject **a, int na, RgObject **b, int nb)
{
    RgObject **r = bld_alloc(ev, sizeof *r * (size_t)(na + nb));
    if (na) memcpy(r, a, sizeof *r * (size_t)na);
    if (nb) memcpy(r + na, b, sizeof *r * (size_t)nb);
    return r;
}

/* POV-Ray's Set_CSG_Tree_Flag: the flag is forced on the whole subtree. */
static void tree_flag(RgObject *o, unsigned f, int on)
{
    if (on) o->flags |= f;
    else o->flags &= ~f;
    for (int i = 0; i < o->nkids; i++) tree_flag(o->kids[i], f, on);
}

static int flag_bool(Ev *ev, EvCursor *c)
{
    return bld_opt_float(ev, c, 1) > 0.0;
}

static void set_flag(RgObject *o, unsigned f, int on)
{
    if (on) o->flags |= f;
    else o->flags &= ~f;
}

/* POV-Ray's patch objects: surfaces without an inside (triangles, a mesh without
 * inside_vector). POV-Ray does not invert them ("Cannot invert a patch object."). */
static int is_patch(const RgObject *o)
{
    if (o->kind == RG_TRIANGLE || o->kind == RG_SMOOTH_TRIANGLE) return 1;
    if (o->kind == RG_MESH) return !(o->u.mesh.m && o->u.mesh.m->has_inside);
    if (o->kind == RG_BICUBIC) return 1;      /* H41 */
    return 0;
}

/* The first patch object in o's tree (o itself included), or NULL. */
static const RgObject *find_patch(const RgObject *o, int depth)
{
    if (is_patch(o)) return o;
    if (depth > 200) return NULL;
    for (int i = 0; i < o->nkids; i++) {
        const RgObject *p = find_patch(o->kids[i], depth + 1);
        if (p) return p;
    }
    return NULL;
}

/* Modifiers parsed but without any effect on the object they modify: warned where they stand
 * (docs/TESTING.md lists them). */
static void modifier_inverse(Ev *ev, const Ast *it, RgObject *o)
{
    const RgObject *p = find_patch(o, 0);
    if (p == o) {
        /* as POV-Ray, the patch is left as it is */
        ev_warning(ev, it->span, "cannot invert a patch object: inverse has no effect on a %s "
                   "(it has no inside%s)", rg_kind_name(o->kind),
                   o->kind == RG_MESH ? "; give the mesh an inside_vector" : "");
        return;
    }
    if (p)
        ev_warning(ev, it->span, "cannot invert a patch object: inverse has no effect on the %s "
                   "in this %s", rg_kind_name(p->kind), rg_kind_name(o->kind));
    o->flags ^= RG_INVERSE;
}

/* A texture given after the object's uv_mapping is uv-mapped (every layer; layers already
 * wrapped are left alone, so applying it again after each modifier is harmless). */
static RgTexture *uv_after(Ev *ev, const RgObject *o, RgTexture *t)
{
    if (!t || !(o->flags & RG_UV_MAPPING)) return t;
    return bld_uv_map_texture(ev, t);
}

/* OBJECT_MODIFIER (any object): returns 0 when `it` is not one. */
static int object_modifier(Ev *ev, EvCursor *c, const Ast *it, RgObject *o)
{
    Xform xf;
    if (bld_xform_item(ev, c, it, &xf)) {
        bld_xf_object(ev, o, &xf);
        return 1;
    }
    if (it->kind == A_BLOCK) {
        switch (it->op) {
        case K_texture:
            o->tex = uv_after(ev, o, layer_over(ev, bld_texture(ev, it), o->tex, it->span));
            return 1;
        case K_interior_texture:
            o->interior_tex = uv_after(ev, o, layer_over(ev, bld_texture(ev, it), o->interior_tex,
                                                         it->span));
            return 1;
        case K_pigment: {
            RgTexture *t = plain_layer(ev, o, it->span);
            t->pigment = bld_pigment(ev, it, t->pigment);
            o->tex = uv_after(ev, o, o->tex);
            return 1;
        }
        case K_normal: {
            RgTexture *t = plain_layer(ev, o, it->span);
            t->normal = bld_normal(ev, it, t->normal);
            o->tex = uv_after(ev, o, o->tex);
            return 1;
        }
        case K_finish: {
            RgTexture *t = plain_layer(ev, o, it->span);
            t->finish = bld_finish_block(ev, it, t->finish);
            return 1;
        }
        case K_interior:
            o->interior = bld_interior(ev, it, o->interior);
            return 1;
        case K_material: {
            BldMaterial base = {o->tex, o->interior_tex, o->interior};
            BldMaterial *m = bld_material(ev, it, &base);
            o->tex = uv_after(ev, o, m->tex);
            o->interior_tex = uv_after(ev, o, m->itex);
            o->interior = m->inter;
            return 1;
        }
        case K_clipped_by: {
            int n, link;
            if (o->clip && o->clip == o->bound)
                ev_error(ev, it->span, "cannot add clipped_by objects after linking bounds and clips");
            RgObject **v = clip_bound_list(ev, it, K_bounded_by, &n, &link);
            if (link) {
                if (o->clip) ev_error(ev, it->span, "cannot link bounds with previous clips");
                o->clip = o->bound;
                o->nclip = o->nbound;
            } else {
                o->clip = append_objs(ev, v, n, o->clip, o->nclip);
                o->nclip += n;
            }
            return 1;
        }
        case K_bounded_by: {
            int n, link;
            if (o->bound && o->clip == o->bound)
                ev_error(ev, it->span, "cannot add bounded_by objects after linking bounds and clips");
            RgObject **v = clip_bound_list(ev, it, K_clipped_by, &n, &link);
            if (link) {
                if (o->bound) ev_error(ev, it->span, "cannot link clips with previous bounds");
                o->bound = o->clip;
                o->nbound = o->nclip;
            } else {
                o->bound = append_objs(ev, v, n, o->bound, o->nbound);
                o->nbound += n;
            }
            return 1;
        }
        case K_photons:
            bld_warn_once(ev, BLD_WARN_PHOTONS, it->span, "photons are not supported (ignored)");
            return 1;
        case K_radiosity:
            ev_warning(ev, it->span, "object radiosity settings are not supported (ignored)");
            return 1;
        default:
            return 0;
        }
    }
    if (it->kind != A_KW) return 0;
    switch (it->op) {
    case K_no_shadow: o->flags |= RG_NO_SHADOW; return 1;
    case K_no_image: set_flag(o, RG_NO_IMAGE, flag_bool(ev, c)); return 1;
    case K_no_reflection: set_flag(o, RG_NO_REFLECTION, flag_bool(ev, c)); return 1;
    case K_no_radiosity: (void)flag_bool(ev, c); return 1;      /* no radiosity in prt */
    case K_double_illuminate: {
        int on = flag_bool(ev, c);
        set_flag(o, RG_DOUBLE_ILLUMINATE, on);
        for (int i = 0; i < o->nkids; i++) tree_flag(o->kids[i], RG_DOUBLE_ILLUMINATE, on);
        return 1;
    }
    case K_cutaway_textures:
        if (o->kind != RG_INTERSECTION && o->kind != RG_DIFFERENCE)
            ev_error(ev, it->span, "cutaway_textures can only be used with intersection and difference");
        ev_warning(ev, it->span, "cutaway_textures is not supported yet (ignored)");
        return 1;

    case K_hollow: {
        int on = flag_bool(ev, c);
        if (on && is_patch(o))
            ev_warning(ev, it->span, "hollow has no effect on a %s: it has no inside",
                       rg_kind_name(o->kind));
        set_flag(o, RG_HOLLOW, on);
        o->flags |= RG_HOLLOW_SET;
        return 1;
    }
    case K_inverse: modifier_inverse(ev, it, o); return 1;
    case K_sturm: {
        int on = flag_bool(ev, c);
        /* of prt's shapes only the torus solves its equation with Sturm sequences; POV-Ray
         * stops with "Keyword 'sturm' cannot be used with this object." elsewhere */
        if (on && o->kind != RG_TORUS && o->kind != RG_POLY_SURF && o->kind != RG_BLOB
            && o->kind != RG_PRISM && o->kind != RG_LATHE && o->kind != RG_SOR)
            ev_warning(ev, it->span, "sturm has no effect on a %s: only torus uses it "
                       "(POV-Ray rejects it here)", rg_kind_name(o->kind));
        set_flag(o, RG_STURM, on);
        return 1;
    }
    case K_hierarchy: (void)flag_bool(ev, c); return 1;
    case K_uv_mapping:
        /* POV-Ray: the textures given after it are uv-mapped; one given before is an error
         * ("uv_mapping must be specified before texture.", measured) */
        if (o->tex || o->interior_tex)
            ev_error(ev, it->span, "uv_mapping must be given before the texture");
        o->flags |= RG_UV_MAPPING;
        return 1;
    default: return 0;
    }
}

/* After the modifiers: the deprecated finish { ior / caustics } move into the interior. */
static void finish_object(Ev *ev, RgObject *o)
{
    if (!o->tex || !o->tex->finish) return;
    const BldFinish *bf = (const BldFinish *)o->tex->finish;
    if (bf->old_ior < 0 && bf->old_caustics < 0) return;
    RgInterior *in = bld_alloc(ev, sizeof *in);
    if (o->interior) *in = *o->interior;
    else { in->ior = 1; in->dispersion = 1; in->dispersion_samples = 7; }
    if (bf->old_ior >= 0) in->ior = bf->old_ior;
    if (bf->old_caustics >= 0) in->caustics = bf->old_caustics;
    o->interior = in;
}

static void modifiers(Ev *ev, EvCursor *c, RgObject *o, const char *kind)
{
    const Ast *it;
    while ((it = ev_peek(ev, c))) {
        if (it->kind == A_PREFIX
            || (it->kind == A_KW && (it->op == K_color || it->op == K_colour))) {
            Span at = it->span;
            (void)bld_next_color(ev, c);
            ev_warning(ev, at, "a quick color belongs in a texture: color ignored (as POV-Ray does)");
            continue;
        }
        it = ev_next(ev, c);
        if (it->kind == A_KW && (it->op == K_open)
            && (o->kind == RG_CYLINDER || o->kind == RG_CONE)) {
            o->flags |= RG_OPEN;
            continue;
        }
        if (it->kind == A_KW && it->op == K_split_union && o->kind == RG_UNION) {
            (void)flag_bool(ev, c);
            continue;
        }
        if (!object_modifier(ev, c, it, o)) {
            if (it->kind == A_KW || it->kind == A_BLOCK)
                ev_error(ev, it->span, "'%s' is not a modifier of %s", kw_name(it->op), kind);
            bld_unexpected(ev, it, kind);
        }
    }
    if (o->interior_tex && !o->tex)
        ev_error(ev, o->span, "interior_texture requires an exterior texture");
    finish_object(ev, o);
}

/* ---- shapes ------------------------------------------------------------------------------- */

/* quartic { <35 coefficients> }  cubic { <20 coefficients> }  poly { Order, <coefficients> }:
 * the coefficients in POV-Ray's term order; poly orders 2..6 (POV-Ray allows up to 35) */
static RgObject *poly_surface(Ev *ev, const Ast *block, EvCursor *c)
{
    int order = block->op == K_quartic ? 4 : block->op == K_cubic ? 3 : 0;
    if (block->op == K_poly) {
        double f = ev_next_float(ev, c);
        Span os = c->last;
        if (!(f >= 2 && f <= 35) || f != (double)(int)f)
            ev_error(ev, os, "poly order must be an integer from 2 to 35, not %g", f);
        if (f > 6)
            ev_error(ev, os, "poly of order %d is not supported yet (orders 2 to 6 are)", (int)f);
        order = (int)f;
    }
    int want = (order + 1) * (order + 2) * (order + 3) / 6;
    const Ast *v = ev_next(ev, c);
    if (!v)
        ev_error(ev, c->block, "%s needs a vector of %d coefficients", kw_name(block->op), want);
    if (v->kind != A_VEC)
        ev_error(ev, v->span, "%s needs its %d coefficients as a vector < ... >",
                 kw_name(block->op), want);
    if ((int)v->nkids != want)
        ev_error(ev, v->span, "%s of order %d needs %d coefficients, not %d",
                 kw_name(block->op), order, want, (int)v->nkids);
    RgObject *o = new_obj(ev, RG_POLY_SURF, block->span);
    double *co = bld_alloc(ev, sizeof(double) * (size_t)want);
    for (int i = 0; i < want; i++)
        co[i] = ev_float(ev, v->kids[i]);
    o->u.psurf.order = order;
    o->u.psurf.c = co;
    return o;
}

/* sphere { <Center>, Radius }  box { <C1>, <C2> }  plane { <Normal>, Distance }
 * cylinder { <Base>, <Cap>, Radius [open] }  cone { <Base>, Rb, <Cap>, Rc [open] }
 * disc { <Center>, <Normal>, Radius [, Hole] }  quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }
 * torus { Major, Minor [sturm] } */
static RgObject *shape(Ev *ev, const Ast *block, EvCursor *c)
{
    RgObject *o;
    switch (block->op) {
    case K_sphere:
        o = new_obj(ev, RG_SPHERE, block->span);
        o->u.sphere.center = ev_next_vector(ev, c);
        o->u.sphere.radius = ev_next_float(ev, c);
        break;
    case K_box: {
        o = new_obj(ev, RG_BOX, block->span);
        V3 a = ev_next_vector(ev, c), b = ev_next_vector(ev, c);
        o->u.box.lo = v3(d_min(a.x, b.x), d_min(a.y, b.y), d_min(a.z, b.z));
        o->u.box.hi = v3(d_max(a.x, b.x), d_max(a.y, b.y), d_max(a.z, b.z));
        break;
    }
    case K_plane: {
        o = new_obj(ev, RG_PLANE, block->span);
        V3 n = ev_next_vector(ev, c);
        Span ns = c->last;
        double len = v3_len(n);
        if (len < 1e-10) ev_error(ev, ns, "plane normal is a zero vector");
        o->u.plane.normal = v3_scale(n, 1.0 / len);
        o->u.plane.dist = ev_next_float(ev, c);
        break;
    }
    case K_cylinder: {
        o = new_obj(ev, RG_CYLINDER, block->span);
        o->u.cone.base = ev_next_vector(ev, c);
        o->u.cone.cap = ev_next_vector(ev, c);
        Span cs = c->last;
        o->u.cone.base_r = o->u.cone.cap_r = ev_next_float(ev, c);
        if (v3_len(v3_sub(o->u.cone.cap, o->u.cone.base)) < 1e-10)
            ev_error(ev, cs, "degenerate cylinder: base and cap points are the same");
        break;
    }
    case K_cone: {
        o = new_obj(ev, RG_CONE, block->span);
        o->u.cone.base = ev_next_vector(ev, c);
        o->u.cone.base_r = ev_next_float(ev, c);
        o->u.cone.cap = ev_next_vector(ev, c);
        Span cs = c->last;
        o->u.cone.cap_r = ev_next_float(ev, c);
        if (v3_len(v3_sub(o->u.cone.cap, o->u.cone.base)) < 1e-10)
            ev_error(ev, cs, "degenerate cone: base and cap points are the same");
        break;
    }
    case K_disc: {
        o = new_obj(ev, RG_DISC, block->span);
        o->u.disc.center = ev_next_vector(ev, c);
        V3 n = ev_next_vector(ev, c);
        Span ns = c->last;
        double len = v3_len(n);
        if (len < 1e-10) ev_error(ev, ns, "disc normal is a zero vector");
        o->u.disc.normal = v3_scale(n, 1.0 / len);
        o->u.disc.radius = ev_next_float(ev, c);
        const Ast *p = ev_peek(ev, c);
        if (p && ev_is_expr(p)) o->u.disc.hole = ev_next_float(ev, c);
        break;
    }
    case K_quadric: {
        o = new_obj(ev, RG_QUADRIC, block->span);
        V3 a = ev_next_vector(ev, c), d = ev_next_vector(ev, c), g = ev_next_vector(ev, c);
        o->u.quadric.a = a.x; o->u.quadric.b = a.y; o->u.quadric.c = a.z;
        o->u.quadric.d = d.x; o->u.quadric.e = d.y; o->u.quadric.f = d.z;
        o->u.quadric.g = g.x; o->u.quadric.h = g.y; o->u.quadric.i = g.z;
        o->u.quadric.j = ev_next_float(ev, c);
        break;
    }
    case K_torus:
        o = new_obj(ev, RG_TORUS, block->span);
        o->u.torus.major = ev_next_float(ev, c);
        o->u.torus.minor = ev_next_float(ev, c);
        break;
    case K_quartic: case K_cubic: case K_poly:
        o = poly_surface(ev, block, c);
        break;
    case K_superellipsoid:
        o = bld_superellipsoid(ev, block, c);     /* eval/bld_super.c (H37) */
        break;
    case K_bicubic_patch:
        o = bld_bicubic_shape(ev, block, c);      /* eval/bld_bicubic.c (H41) */
        break;
    case K_julia_fractal:
        o = bld_julia_shape(ev, block, c);        /* eval/bld_julia.c (H42) */
        break;
    case K_blob:
        o = bld_blob_shape(ev, block, c);         /* eval/bld_blob.c (H36) */
        break;
    case K_prism:
        o = bld_prism_shape(ev, block, c);        /* eval/bld_prism.c (H34) */
        break;
    case K_lathe: case K_sor:
        o = bld_lathe_shape(ev, block, c);        /* eval/bld_lathe.c (H35) */
        break;
    default:
        ev_error(ev, block->span, "'%s' is not supported yet", kw_name(block->op));
    }
    return o;
}

/* Adds a CSG child value (object or light). An all-lights CSG child hands its lights up. */
static void csg_add(Ev *ev, RgObject *o, Value *v, const Ast *it)
{
    if (v->kind == V_LIGHT) {
        add_light(ev, o, (RgLight *)v->u.p);
        return;
    }
    if (v->kind != V_OBJECT)
        ev_error(ev, it->span, "expected an object in %s, not a %s", rg_kind_name(o->kind),
                 ev_kind_name(v->kind));
    RgObject *k = v->u.obj;
    BldObj *kb = (BldObj *)k;
    for (int i = 0; i < kb->nlights; i++) add_light(ev, o, kb->lights[i]);
    kb->lights = NULL;
    kb->nlights = 0;
    if (is_csg(k->kind) && k->nkids == 0) return;
    o->kids = grow(ev, o->kids, o->nkids, sizeof *o->kids);
    o->kids[o->nkids++] = k;
    if (k->kind == RG_JULIA) k->flags |= RG_CSG_CHILD;     /* H42: render/shape_julia.c */
}

/* union|merge|intersection|difference { OBJECTS... [OBJECT_MODIFIERS...] } */
static RgObject *csg(Ev *ev, const Ast *block, EvCursor *c)
{
    RgKind kind = block->op == K_union ? RG_UNION : block->op == K_merge ? RG_MERGE
                : block->op == K_intersection ? RG_INTERSECTION : RG_DIFFERENCE;
    RgObject *o = new_obj(ev, kind, block->span);
    const Ast *p;
    while ((p = ev_peek(ev, c)) && p->kind == A_BLOCK && bld_is_object_kw(p->op)) {
        ev_next(ev, c);
        Value v;
        bld_object_value(ev, p, &v);
        csg_add(ev, o, &v, p);
    }
    return o;
}

/* light_source value: only transforms may follow in object { L ... } */
static void light_modifiers(Ev *ev, EvCursor *c, RgLight *l)
{
    const Ast *it;
    Xform xf;
    while ((it = ev_next(ev, c))) {
        if (bld_xform_item(ev, c, it, &xf)) { bld_xf_light(ev, l, &xf); continue; }
        if (it->kind == A_KW || it->kind == A_BLOCK)
            ev_error(ev, it->span, "'%s' cannot be used with a light_source", kw_name(it->op));
        bld_unexpected(ev, it, "object");
    }
}

/* object { OBJECT_IDENT | OBJECT [OBJECT_MODIFIERS...] } */
static void object_block(Ev *ev, const Ast *block, Value *out)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const Ast *it = ev_next(ev, &c);
    Value v;
    if (!it) ev_error(ev, block->span, "object {} needs an object identifier or an object");
    if (it->kind == A_BLOCK && bld_is_object_kw(it->op)) {
        bld_object_value(ev, it, &v);
    } else if (ev_is_expr(it)) {
        ev_eval(ev, it, &v);
        if (v.kind == V_OBJECT) v.u.obj = bld_obj_copy(ev, v.u.obj);
        else if (v.kind == V_LIGHT) v.u.p = bld_light_copy(ev, (RgLight *)v.u.p);
        else ev_error(ev, it->span, "expected an object identifier, not a %s", ev_kind_name(v.kind));
    } else {
        ev_error(ev, it->span, "object {} needs an object identifier or an object first");
    }
    if (v.kind == V_LIGHT) {
        light_modifiers(ev, &c, (RgLight *)v.u.p);
    } else {
        v.u.obj->span = block->span;
        modifiers(ev, &c, v.u.obj, "object");
    }
    *out = v;
}

void bld_object_value(Ev *ev, const Ast *block, Value *out)
{
    if (block->op == K_object) {
        object_block(ev, block, out);
        return;
    }
    if (block->op == K_light_source) {
        out->kind = V_LIGHT;
        out->n = 0;
        out->u.p = bld_light(ev, block);
        return;
    }
    if (is_unsupported_shape_kw(block->op))
        ev_error(ev, block->span, "'%s' objects are not supported yet", kw_name(block->op));
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    RgObject *o;
    /* SHAPE { SHAPE_IDENT [modifiers] } copies an object, as POV-Ray allows */
    Value iv;
    if (bld_peek_value_of(ev, &c, V_OBJECT, &iv)) {
        o = bld_obj_copy(ev, iv.u.obj);
    } else if (block->op == K_union || block->op == K_merge || block->op == K_intersection
               || block->op == K_difference) {
        o = csg(ev, block, &c);
#ifdef PRT_WITH_MESH
    } else if (bld_is_mesh_kw(block->op)) {
        o = bld_mesh_shape(ev, block, &c);     /* eval/bld_mesh.c (meshes issue) */
#endif
    } else {
        o = shape(ev, block, &c);
    }
    modifiers(ev, &c, o, rg_kind_name(o->kind));
    if (block->op == K_julia_fractal && o->kind == RG_JULIA)
        o->flags &= ~RG_INVERSE;    /* H42: POV-Ray's fractal set-up, after the modifiers, undoes inverse */
    out->kind = V_OBJECT;
    out->n = 0;
    out->u.obj = o;
}

/* ---- placement (POV-Ray's Post_Process) ---------------------------------------------------- */

typedef struct Inherit {
    RgTexture *tex, *itex;
    RgInterior *inter;
    unsigned flags;          /* no_shadow, no_image, no_reflection from ancestors */
    int hollow;              /* -1: not set by an ancestor */
} Inherit;

static void post(Ev *ev, RgObject *o, Inherit in)
{
    if (!o->tex) o->tex = in.tex ? in.tex : bld_default_texture(ev);
    if (!o->interior_tex) o->interior_tex = in.itex;
    if (!o->interior) o->interior = in.inter;
    o->flags |= in.flags;
    if (!(o->flags & RG_HOLLOW_SET) && in.hollow >= 0) set_flag(o, RG_HOLLOW, in.hollow);
    Inherit kid = {o->tex, o->interior_tex, o->interior,
                   o->flags & (RG_NO_SHADOW | RG_NO_IMAGE | RG_NO_REFLECTION),
                   (o->flags & RG_HOLLOW_SET) ? !!(o->flags & RG_HOLLOW) : in.hollow};
    for (int i = 0; i < o->nkids; i++) post(ev, o->kids[i], kid);
}

static void take_lights(Ev *ev, RgObject *o)
{
    BldObj *b = (BldObj *)o;
    for (int i = 0; i < b->nlights; i++) bld_place_light(ev, b->lights[i]);
    b->lights = NULL;
    b->nlights = 0;
    for (int i = 0; i < o->nkids; i++) take_lights(ev, o->kids[i]);
}

/* A placed light goes to scene->lights; its looks_like object (if any) is placed as an object. */
void bld_place_light(Ev *ev, const RgLight *l)
{
    RgScene *s = ev->scene;
    s->lights = grow(ev, s->lights, s->nlights, sizeof *s->lights);
    s->lights[s->nlights++] = *l;
    RgObject *ll = ((const BldLight *)l)->looks_like;
    if (ll) bld_place_object(ev, ll);
}

void bld_place_object(Ev *ev, RgObject *o)
{
    take_lights(ev, o);
    if (is_csg(o->kind) && o->nkids == 0) return;   /* lights only */
    Inherit none = {NULL, NULL, NULL, 0, -1};
    post(ev, o, none);
    bld_bicubic_place(ev, o);       /* H41: patches are subdivided in world space */
    RgScene *s = ev->scene;
    s->objects = grow(ev, s->objects, s->nobjects, sizeof *s->objects);
    s->objects[s->nobjects++] = o;
}
