/* bld_material.c — pigment (colour forms), finish, normal, texture (layered), interior,
 * material and #default blocks, with POV-Ray 3.7's defaults. */
#include <string.h>
#include "eval/bld.h"

/* ---- colours ----------------------------------------------------------------------------- */

static int is_component_kw(int kw)
{
    return kw == K_red || kw == K_green || kw == K_blue || kw == K_filter || kw == K_transmit;
}

int bld_color_item(Ev *ev, const Ast *it)
{
    (void)ev;
    if (!it) return 0;
    if (ev_is_expr(it)) return 1;
    return it->kind == A_KW && (it->op == K_color || it->op == K_colour || is_component_kw(it->op));
}

/* COLOR: [color|colour] (expression [component tail] | red F green F blue F filter F ...)
 * The old keyword form starts from black: `color red 1` is rgbft <1,0,0,0,0>. */
RgColor bld_next_color(Ev *ev, EvCursor *c)
{
    const Ast *p = ev_peek(ev, c);
    if (p && p->kind == A_KW && (p->op == K_color || p->op == K_colour)) {
        ev_next(ev, c);
        p = ev_peek(ev, c);
    }
    if (p && p->kind == A_KW && is_component_kw(p->op)) {
        RgColor col = {0, 0, 0, 0, 0};
        while ((p = ev_peek(ev, c)) && p->kind == A_KW && is_component_kw(p->op)) {
            ev_next(ev, c);
            double v = ev_next_float(ev, c);
            switch (p->op) {
            case K_red: col.r = v; break;
            case K_green: col.g = v; break;
            case K_blue: col.b = v; break;
            case K_filter: col.f = v; break;
            default: col.t = v; break;      /* transmit */
            }
        }
        return col;
    }
    if (!p || !ev_is_expr(p))
        ev_error(ev, p ? p->span : c->last, "expected a color");
    return ev_next_color(ev, c);
}

/* ---- patterns (textures issue) -------------------------------------------------------------- */

static const int pattern_kws[] = {
    K_agate, K_aoi, K_average, K_boxed, K_bozo, K_brick, K_bumps, K_cells, K_checker,
    K_crackle, K_cylindrical, K_density_file, K_dents, K_facets, K_function, K_gradient,
    K_granite, K_hexagon, K_image_map, K_image_pattern, K_julia, K_leopard, K_magnet,
    K_mandel, K_marble, K_onion, K_pavement, K_pigment_pattern, K_planar, K_quilted,
    K_radial, K_ripples, K_slope, K_spherical, K_spiral1, K_spiral2, K_spotted, K_square,
    K_tiling, K_toroidal, K_triangular, K_waves, K_wood, K_wrinkles, K_object,
};

int bld_is_pattern_kw(int kw)
{
    for (size_t i = 0; i < sizeof pattern_kws / sizeof pattern_kws[0]; i++)
        if (pattern_kws[i] == kw) return 1;
    return 0;
}

/* Keywords that only make sense with a pattern (modifiers, maps). */
static int is_pattern_mod_kw(int kw)
{
    switch (kw) {
    case K_color_map: case K_colour_map: case K_pigment_map: case K_normal_map:
    case K_texture_map: case K_material_map: case K_slope_map: case K_turbulence:
    case K_octaves: case K_omega: case K_lambda: case K_frequency: case K_phase:
    case K_ramp_wave: case K_triangle_wave: case K_sine_wave: case K_scallop_wave:
    case K_cubic_wave: case K_poly_wave: case K_warp: case K_noise_generator:
    case K_tiles: case K_uv_mapping: case K_bump_map:
        return 1;
    default:
        return 0;
    }
}

/* A leading identifier (or array element, which has no side effects to evaluate twice) of
 * the given kind: consumed and returned in *out. */
const Ast *bld_peek_value_of(Ev *ev, EvCursor *c, VKind kind, Value *out)
{
    const Ast *p = ev_peek(ev, c);
    if (!p) return NULL;
    if (p->kind == A_IDENT) {
        Value *v = ev_lookup(ev, p->str);
        if (!v || v->kind != kind) return NULL;
        *out = *v;
    } else if (p->kind == A_INDEX) {
        Value v;
        ev_eval(ev, p, &v);
        if (v.kind != kind) return NULL;
        *out = v;
    } else {
        return NULL;
    }
    ev_next(ev, c);
    return p;
}

/* ---- pigment ------------------------------------------------------------------------------ */

static RgPigment *new_pigment(Ev *ev, const RgPigment *base)
{
    RgPigment *p = bld_alloc(ev, sizeof *p);
    if (base) *p = *base;
    else p->kind = RG_PIG_SOLID;      /* black */
    return p;
}

/* pigment { [PIGMENT_IDENT] [COLOR | PATTERN [list] [color_map|pigment_map] [modifiers]]
 *           [quick_color COLOR] [TRANSFORMS] } — patterns through eval/bld_pattern.c */
RgPigment *bld_pigment(Ev *ev, const Ast *block, const RgPigment *base)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    return bld_pigment_body(ev, &c, base);
}

RgPigment *bld_pigment_body(Ev *ev, EvCursor *cp, const RgPigment *base)
{
#define c (*cp)
    Value v;
    if (bld_peek_value_of(ev, &c, V_PIGMENT, &v)) base = v.u.pig;
    RgPigment *p = new_pigment(ev, base ? base : bld_default_texture(ev)->pigment);
    int owned = 0;       /* whether p->pattern is private to p */
    const Ast *it;
    Xform xf;
    while ((it = ev_peek(ev, &c))) {
        if (it->kind != A_FUNCTION && bld_color_item(ev, it)) {
            p->kind = RG_PIG_SOLID;
            p->pattern = NULL;
            p->color = bld_next_color(ev, &c);
            continue;
        }
        it = ev_next(ev, &c);
        if (bld_xform_item(ev, &c, it, &xf)) {
            p = bld_pattern_xf_pigment(ev, p, &xf);
        } else if (it->kind == A_KW && (it->op == K_quick_color || it->op == K_quick_colour)) {
            (void)bld_next_color(ev, &c);    /* quick_color: ignored, as POV-Ray at full quality */
        } else if (it->kind == A_BLOCK && it->op == K_pigment) {
            bld_pigment_pattern_done(ev, p, owned);
            p = bld_pigment(ev, it, p);
            owned = 0;
        } else if (bld_pigment_pattern_item(ev, &c, it, p, &owned)) {
            continue;
        } else if ((it->kind == A_KW || it->kind == A_BLOCK)
                   && (bld_is_pattern_kw(it->op) || is_pattern_mod_kw(it->op))) {
            ev_error(ev, it->span, "pigment pattern '%s' is not supported yet", kw_name(it->op));
        } else {
            bld_unexpected(ev, it, "pigment");
        }
    }
    bld_pigment_pattern_done(ev, p, owned);
    return p;
#undef c
}

/* ---- finish ------------------------------------------------------------------------------- */

RgFinish *bld_new_finish(Ev *ev, const RgFinish *base)
{
    BldFinish *b = bld_alloc(ev, sizeof *b);
    if (base) {
        *b = *(const BldFinish *)base;
        return &b->f;
    }
    RgFinish *f = &b->f;
    f->ambient = (RgColor){0.1, 0.1, 0.1, 0, 0};
    f->diffuse = 0.6;
    f->brilliance = 1;
    f->phong_size = 40;
    f->roughness = 0.05;
    f->reflection_falloff = 1;
    f->reflection_exponent = 1;
    b->old_ior = -1;
    b->old_caustics = -1;
    return f;
}

static int is_bool_next(Ev *ev, EvCursor *c)
{
    const Ast *p = ev_peek(ev, c);
    return p && ev_is_expr(p);
}

/* A finish colour: only red, green and blue matter (a float sets all five channels). */
static RgColor rgb_only(RgColor c)
{
    c.f = c.t = 0;
    return c;
}

/* reflection { [COLOR_MIN,] COLOR_MAX [fresnel B] [falloff F] [exponent F] [metallic [F]] }
 * One colour sets both min and max (a constant reflection, like the old `reflection C`). */
static void reflection_block(Ev *ev, const Ast *block, RgFinish *f)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const Ast *p = ev_peek(ev, &c);
    if (!bld_color_item(ev, p))
        ev_error(ev, p ? p->span : block->span, "reflection {} needs a color or float first");
    RgColor a = rgb_only(bld_next_color(ev, &c));
    f->reflection_min = f->reflection_max = a;
    int two = 0;
    if (bld_color_item(ev, ev_peek(ev, &c))) {
        f->reflection_max = rgb_only(bld_next_color(ev, &c));
        two = 1;
    }
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (it->kind != A_KW) bld_unexpected(ev, it, "reflection");
        switch (it->op) {
        case K_fresnel: f->reflection_fresnel = bld_opt_float(ev, &c, 1) != 0; break;
        case K_falloff: f->reflection_falloff = ev_next_float(ev, &c); break;
        case K_exponent: f->reflection_exponent = ev_next_float(ev, &c); break;
        case K_metallic: f->reflection_metallic = bld_opt_float(ev, &c, 1); break;
        default: bld_unexpected(ev, it, "reflection");
        }
    }
    /* POV-Ray: one colour with fresnel is the maximum, the minimum is 0 */
    if (!two && f->reflection_fresnel) f->reflection_min = (RgColor){0, 0, 0, 0, 0};
}

/* irid { Amount [thickness F] [turbulence F] } */
static void irid_block(Ev *ev, const Ast *block, RgFinish *f)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    f->irid_amount = ev_next_float(ev, &c);
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (it->kind == A_KW && it->op == K_thickness) f->irid_thickness = ev_next_float(ev, &c);
        else if (it->kind == A_KW && it->op == K_turbulence) f->irid_turbulence = ev_next_float(ev, &c);
        else bld_unexpected(ev, it, "irid");
    }
}

/* finish { [FINISH_IDENT] [FINISH_ITEMS...] } — items start from the base (the default
 * texture's finish when no identifier is given). */
RgFinish *bld_finish_block(Ev *ev, const Ast *block, const RgFinish *base)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    Value v;
    if (bld_peek_value_of(ev, &c, V_FINISH, &v)) base = v.u.fin;
    RgFinish *f = bld_new_finish(ev, base ? base : bld_default_texture(ev)->finish);
    BldFinish *bf = (BldFinish *)f;
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (it->kind == A_BLOCK) {
            switch (it->op) {
            case K_reflection: reflection_block(ev, it, f); continue;
            case K_irid: irid_block(ev, it, f); continue;
            case K_subsurface:
                ev_warning(ev, it->span, "subsurface light transport is not supported (ignored)");
                continue;
            case K_finish: f = bld_finish_block(ev, it, f); bf = (BldFinish *)f; continue;
            default: bld_unexpected(ev, it, "finish");
            }
        }
        if (it->kind != A_KW) bld_unexpected(ev, it, "finish");
        switch (it->op) {
        case K_ambient: f->ambient = rgb_only(bld_next_color(ev, &c)); break;
        case K_emission: f->emission = rgb_only(bld_next_color(ev, &c)); break;
        case K_diffuse: {
            const Ast *p = ev_peek(ev, &c);
            if (p && p->kind == A_KW && p->op == K_albedo) { ev_next(ev, &c); f->diffuse_albedo = 1; }
            f->diffuse = ev_next_float(ev, &c);
            if (is_bool_next(ev, &c)) f->diffuse_back = ev_next_float(ev, &c);
            break;
        }
        case K_brilliance: f->brilliance = ev_next_float(ev, &c); break;
        case K_crand: f->crand = ev_next_float(ev, &c); break;
        case K_phong: {
            const Ast *p = ev_peek(ev, &c);
            if (p && p->kind == A_KW && p->op == K_albedo) { ev_next(ev, &c); f->phong_albedo = 1; }
            f->phong = ev_next_float(ev, &c);
            break;
        }
        case K_phong_size: f->phong_size = ev_next_float(ev, &c); break;
        case K_specular: {
            const Ast *p = ev_peek(ev, &c);
            if (p && p->kind == A_KW && p->op == K_albedo) { ev_next(ev, &c); f->specular_albedo = 1; }
            f->specular = ev_next_float(ev, &c);
            break;
        }
        case K_roughness: f->roughness = ev_next_float(ev, &c); break;
        case K_metallic: f->metallic = bld_opt_float(ev, &c, 1); break;
        case K_reflection: {   /* old form: reflection COLOR — a constant reflection */
            RgColor r = rgb_only(bld_next_color(ev, &c));
            f->reflection_min = f->reflection_max = r;
            break;
        }
        case K_reflection_exponent: f->reflection_exponent = ev_next_float(ev, &c); break;
        case K_conserve_energy: f->conserve_energy = bld_opt_float(ev, &c, 1) != 0; break;
        case K_ior:
            bf->old_ior = ev_next_float(ev, &c);
            ev_warning(ev, it->span, "ior in a finish is deprecated: use interior { ior %g }",
                       bf->old_ior);
            break;
        case K_refraction:
            (void)ev_next_float(ev, &c);
            ev_warning(ev, it->span, "refraction in a finish is deprecated and ignored: "
                       "use interior { ior } and a transmit/filter pigment");
            break;
        case K_caustics:
            bf->old_caustics = ev_next_float(ev, &c);
            ev_warning(ev, it->span, "caustics in a finish is deprecated: use interior { caustics }");
            break;
        default: bld_unexpected(ev, it, "finish");
        }
    }
    return f;
}

/* ---- normal -------------------------------------------------------------------------------- */

/* normal { [NORMAL_IDENT] [PATTERN [amount]] [bump_size F] [accuracy F] [normal_map {}]
 *          [slope_map {}] [modifiers] [TRANSFORMS] } — patterns through eval/bld_pattern.c */
RgNormal *bld_normal(Ev *ev, const Ast *block, const RgNormal *base)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    return bld_normal_body(ev, &c, base);
}

RgNormal *bld_normal_body(Ev *ev, EvCursor *cp, const RgNormal *base)
{
#define c (*cp)
    Value v;
    if (bld_peek_value_of(ev, &c, V_NORMAL, &v)) base = v.u.nrm;
    RgNormal *n = bld_alloc(ev, sizeof *n);
    if (base) *n = *base;
    else if (bld_default_texture(ev)->normal) *n = *bld_default_texture(ev)->normal;
    else n->amount = 0.5;    /* POV-Ray's amount of a new normal */
    int owned = 0;
    const Ast *it;
    Xform xf;
    while ((it = ev_next(ev, &c))) {
        if (bld_xform_item(ev, &c, it, &xf)) {
            bld_xf_apply(ev, &n->xf, &xf);
            continue;
        }
        if (it->kind == A_BLOCK && it->op == K_normal) {
            bld_normal_pattern_done(ev, n, owned);
            n = bld_normal(ev, it, n);
            owned = 0;
            continue;
        }
        if (bld_normal_pattern_item(ev, &c, it, n, &owned)) continue;
        if ((it->kind == A_KW || it->kind == A_BLOCK)
            && (bld_is_pattern_kw(it->op) || is_pattern_mod_kw(it->op)))
            ev_error(ev, it->span, "normal pattern '%s' is not supported yet", kw_name(it->op));
        bld_unexpected(ev, it, "normal");
    }
    bld_normal_pattern_done(ev, n, owned);
    return n;
#undef c
}

/* ---- texture ------------------------------------------------------------------------------- */

RgTexture *bld_tex_copy_layer(Ev *ev, const RgTexture *t)
{
    RgTexture *r = bld_alloc(ev, sizeof *r);
    *r = *t;
    return r;
}

RgTexture *bld_tex_copy_chain(Ev *ev, const RgTexture *t)
{
    if (!t) return NULL;
    RgTexture *r = bld_tex_copy_layer(ev, t);
    r->next_layer = bld_tex_copy_chain(ev, t->next_layer);
    return r;
}

RgTexture *bld_default_texture(Ev *ev)
{
    return ev->bld->def_tex;
}

/* texture { [TEXTURE_IDENT] [pigment {}] [normal {}] [finish {}] [TRANSFORMS] } — a plain
 * texture starts from the #default texture; transforms move every layer given so far. */
RgTexture *bld_texture(Ev *ev, const Ast *block)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    return bld_texture_body(ev, &c);
}

RgTexture *bld_texture_body(Ev *ev, EvCursor *cp)
{
#define c (*cp)
    Value v;
    RgTexture *t;
    Span at = c.block;
    int owned = 0;
    if (bld_peek_value_of(ev, &c, V_TEXTURE, &v)) t = bld_tex_copy_chain(ev, v.u.tex);
    else t = bld_tex_copy_layer(ev, bld_default_texture(ev));
    const Ast *it;
    Xform xf;
    Xform after;                /* transforms given after this body's texture_map entries */
    xf_identity(&after);
    int entries = 0;            /* texture_map / list entries given in this body */
    while ((it = ev_next(ev, &c))) {
        if (bld_xform_item(ev, &c, it, &xf)) {
            t = bld_xf_texture(ev, t, &xf);
            owned = 0;
            if (entries) xf_compose(&after, &after, &xf);
            continue;
        }
        if (it->kind == A_BLOCK && !t->tmap) {
            switch (it->op) {
            case K_pigment: t->pigment = bld_pigment(ev, it, t->pigment); continue;
            case K_normal: t->normal = bld_normal(ev, it, t->normal); continue;
            case K_finish: t->finish = bld_finish_block(ev, it, t->finish); continue;
            default: break;
            }
        }
        if (bld_texture_pattern_item(ev, &c, it, t, &owned)) {
            const RtTextureMap *tm = t->tmap;
            if (tm && tm->n > 0 && (it->kind == A_KW || it->kind == A_BLOCK)
                && (it->op == K_texture_map || (bld_pattern_kind(it->op) >= 0
                                                && rt_pattern_discrete_count(tm->pat.kind) > 0))) {
                xf_identity(&after);
                entries = 1;
            }
            continue;
        }
        if ((it->kind == A_KW || it->kind == A_BLOCK)
            && (bld_is_pattern_kw(it->op) || is_pattern_mod_kw(it->op)))
            ev_error(ev, it->span, "texture pattern '%s' is not supported yet", kw_name(it->op));
        bld_unexpected(ev, it, "texture");
    }
    if (entries && t->tmap && ((const RtTextureMap *)t->tmap)->pat.kind != RT_PAT_AVERAGE) {
        /* the entries see the map's transformed and warped point (POV-Ray) */
        bld_texture_pattern_done(ev, t, owned, at);
        bld_texmap_push_point(ev, t, &after);
        return t;
    }
    bld_texture_pattern_done(ev, t, owned, at);
    return t;
#undef c
}

/* ---- interior ------------------------------------------------------------------------------ */

static RgInterior *new_interior(Ev *ev, const RgInterior *base)
{
    RgInterior *r = bld_alloc(ev, sizeof *r);
    if (base) { *r = *base; return r; }
    r->ior = 1;
    r->dispersion = 1;
    r->dispersion_samples = 7;
    return r;
}

/* interior { [INTERIOR_IDENT] ior F | caustics F | dispersion F | dispersion_samples N |
 *            fade_distance F | fade_power F | fade_color COLOR | media {...} }
 * Defaults (POV-Ray 3.7): ior 1, caustics 0, dispersion 1, dispersion_samples 7,
 * fade_distance 0, fade_power 0 (no fading unless both are > 0), fade_color black. */
RgInterior *bld_interior(Ev *ev, const Ast *block, const RgInterior *base)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    Value v;
    if (bld_peek_value_of(ev, &c, V_INTERIOR, &v)) base = v.u.inter;
    RgInterior *r = new_interior(ev, base);
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (it->kind == A_BLOCK && it->op == K_media) {
            bld_warn_once(ev, BLD_WARN_MEDIA, it->span, "media is not supported yet (ignored)");
            continue;
        }
        if (it->kind == A_BLOCK && it->op == K_interior) { r = bld_interior(ev, it, r); continue; }
        if (it->kind != A_KW) bld_unexpected(ev, it, "interior");
        switch (it->op) {
        case K_ior: r->ior = ev_next_float(ev, &c); break;
        case K_caustics: r->caustics = ev_next_float(ev, &c); break;
        case K_dispersion: r->dispersion = ev_next_float(ev, &c); break;
        case K_dispersion_samples: r->dispersion_samples = ev_next_float(ev, &c); break;
        case K_fade_distance: r->fade_distance = ev_next_float(ev, &c); break;
        case K_fade_power: r->fade_power = ev_next_float(ev, &c); break;
        case K_fade_color: case K_fade_colour: r->fade_color = bld_next_color(ev, &c); break;
        default: bld_unexpected(ev, it, "interior");
        }
    }
    return r;
}

/* ---- material ------------------------------------------------------------------------------ */

/* Puts layer chain `top` over `below` (a copy of top's chain ends in below). */
static RgTexture *link_layers(Ev *ev, RgTexture *top, RgTexture *below, Span at)
{
    if (!below) return top;
    /* POV-Ray 3.7's parse errors: a texture_map / texture list / average is a whole texture */
    if (top->tmap) ev_error(ev, at, "cannot layer a patterned texture over another");
    if (below->tmap) ev_error(ev, at, "cannot layer over a patterned texture");
    RgTexture *r = bld_tex_copy_chain(ev, top), *last = r;
    while (last->next_layer) last = last->next_layer;
    last->next_layer = below;
    return r;
}

/* material { [MATERIAL_IDENT] texture {...}... interior_texture {...} interior {...} TRANSFORMS }
 * On an object it starts from the object's texture, interior texture and interior (as in
 * POV-Ray: textures given in it are layered over the object's, interior items modify its). */
BldMaterial *bld_material(Ev *ev, const Ast *block, const BldMaterial *base)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    BldMaterial *m = bld_alloc(ev, sizeof *m);
    if (base) *m = *base;
    Value v;
    if (bld_peek_value_of(ev, &c, V_MATERIAL, &v)) *m = *(BldMaterial *)v.u.p;
    const Ast *it;
    Xform xf;
    while ((it = ev_next(ev, &c))) {
        if (bld_xform_item(ev, &c, it, &xf)) {
            m->tex = bld_xf_texture(ev, m->tex, &xf);
            m->itex = bld_xf_texture(ev, m->itex, &xf);
            continue;
        }
        if (it->kind == A_BLOCK && it->op == K_texture) {
            m->tex = link_layers(ev, bld_texture(ev, it), m->tex, it->span);
        } else if (it->kind == A_BLOCK && it->op == K_interior_texture) {
            m->itex = link_layers(ev, bld_texture(ev, it), m->itex, it->span);
        } else if (it->kind == A_BLOCK && it->op == K_interior) {
            m->inter = bld_interior(ev, it, m->inter);
        } else {
            bld_unexpected(ev, it, "material");
        }
    }
    return m;
}

/* ---- #default ------------------------------------------------------------------------------ */

/* #default { texture {...} | pigment {...} | normal {...} | finish {...} } — replaces the
 * default texture (never modified in place: placed objects keep the one they got). */
void bld_default(Ev *ev, const Ast *blocks)
{
    EvCursor c;
    ev_cursor_init(ev, &c, blocks);
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        BldState *b = ev->bld;
        if (it->kind == A_BLOCK && it->op == K_texture) {
            b->def_tex = bld_texture(ev, it);
            continue;
        }
        RgTexture *t = bld_tex_copy_layer(ev, b->def_tex);
        if (it->kind == A_BLOCK && it->op == K_pigment) t->pigment = bld_pigment(ev, it, t->pigment);
        else if (it->kind == A_BLOCK && it->op == K_finish) t->finish = bld_finish_block(ev, it, t->finish);
        else if (it->kind == A_BLOCK && it->op == K_normal) t->normal = bld_normal(ev, it, t->normal);
        else bld_unexpected(ev, it, "#default");
        b->def_tex = t;
    }
}

void bld_texture_layer(Ev *ev, Value *acc, const Value *top)
{
    Span none = { SRC_NONE, 0, 0 };     /* (unused: no caller; the checks need a span) */
    acc->u.tex = link_layers(ev, top->u.tex, acc->u.tex, none);
}

/* ---- sky_sphere ---------------------------------------------------------------------------- */

static void sky_items(Ev *ev, const Ast *block, RgScene *s, int depth)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const Ast *p = ev_peek(ev, &c);
    if (p && (p->kind == A_IDENT || p->kind == A_INDEX)) {     /* a declared sky_sphere */
        Value v;
        ev_next(ev, &c);
        ev_eval(ev, p, &v);
        if (v.kind != V_BUILDER || v.n != K_sky_sphere)
            ev_error(ev, p->span, "expected a sky_sphere identifier, not %s", ev_kind_name(v.kind));
        if (depth > 32) ev_error(ev, p->span, "sky_sphere identifiers nested too deeply");
        sky_items(ev, (const Ast *)v.u.p, s, depth + 1);
    }
    const Ast *it;
    Xform xf;
    while ((it = ev_next(ev, &c))) {
        if (bld_xform_item(ev, &c, it, &xf)) {
            bld_xf_apply(ev, &s->sky_xf, &xf);
        } else if (it->kind == A_BLOCK && it->op == K_pigment) {
            const RgPigment **np = bld_alloc(ev, sizeof *np * (size_t)(s->nsky + 1));
            for (int i = 0; i < s->nsky; i++) np[i] = s->sky[i];
            np[s->nsky++] = bld_pigment(ev, it, NULL);
            s->sky = np;
        } else if (it->kind == A_KW && it->op == K_emission) {
            s->sky_emission = bld_next_color(ev, &c);
        } else {
            bld_unexpected(ev, it, "sky_sphere");
        }
    }
}

/* sky_sphere { [SKY_SPHERE_IDENT] pigment {...}... [emission COLOR] [TRANSFORMS] } — the last
 * one in the scene is used (POV-Ray warns "Only one sky-sphere allowed"). */
void bld_sky_sphere(Ev *ev, const Ast *block)
{
    RgScene *s = ev->scene;
    if (s->nsky > 0) ev_warning(ev, block->span, "only one sky_sphere allowed (the last one is used)");
    s->sky = NULL;
    s->nsky = 0;
    s->sky_xf = NULL;
    s->sky_emission = (RgColor){1, 1, 1, 0, 0};
    sky_items(ev, block, s, 0);
}
