/* bld_pattern.c — pattern keywords, pattern modifiers, warps and blend maps (color_map, pigment_map, normal_map, slope_map) for the pigment and normal builders. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "eval/bld.h"
#include "render/accel.h"
#include "render/pattern.h"
#include "render/image_map.h"

#define BLD_MAX_MAP 256      /* POV-Ray's limit on blend map entries */

/* ---- pattern keywords ---------------------------------------------------------------------- */

int bld_pattern_kind(int kw)
{
    switch (kw) {
    case K_agate: return RT_PAT_AGATE;
    case K_aoi: return RT_PAT_AOI;
    case K_average: return RT_PAT_AVERAGE;
    case K_boxed: return RT_PAT_BOXED;
    case K_bozo: return RT_PAT_BOZO;
    case K_brick: return RT_PAT_BRICK;
    case K_bumps: return RT_PAT_BUMPS;
    case K_cells: return RT_PAT_CELLS;
    case K_checker: return RT_PAT_CHECKER;
    case K_crackle: return RT_PAT_CRACKLE;
    case K_cubic: return RT_PAT_CUBIC;
    case K_cylindrical: return RT_PAT_CYLINDRICAL;
    case K_dents: return RT_PAT_DENTS;
    case K_facets: return RT_PAT_FACETS;
    case K_gradient: return RT_PAT_GRADIENT;
    case K_granite: return RT_PAT_GRANITE;
    case K_hexagon: return RT_PAT_HEXAGON;
    case K_leopard: return RT_PAT_LEOPARD;
    case K_mandel: return RT_PAT_MANDEL;
    case K_julia: return RT_PAT_JULIA;
    case K_magnet: return RT_PAT_MAGNET;
    case K_marble: return RT_PAT_MARBLE;
    case K_onion: return RT_PAT_ONION;
    case K_planar: return RT_PAT_PLANAR;
    case K_quilted: return RT_PAT_QUILTED;
    case K_radial: return RT_PAT_RADIAL;
    case K_ripples: return RT_PAT_RIPPLES;
    case K_slope: return RT_PAT_SLOPE;
    case K_spherical: return RT_PAT_SPHERICAL;
    case K_spiral1: return RT_PAT_SPIRAL1;
    case K_spiral2: return RT_PAT_SPIRAL2;
    case K_spotted: return RT_PAT_SPOTTED;
    case K_square: return RT_PAT_SQUARE;
    case K_triangular: return RT_PAT_TRIANGULAR;
    case K_waves: return RT_PAT_WAVES;
    case K_wood: return RT_PAT_WOOD;
    case K_wrinkles: return RT_PAT_WRINKLES;
    case K_pigment_pattern: return RT_PAT_CALLBACK;
    case K_tiling: return RT_PAT_TILING;
    case K_density_file: return RT_PAT_DENSITY;
    case K_object: return RT_PAT_OBJECT;
    default: return -1;
    }
}

/* ---- small helpers ------------------------------------------------------------------------ */

static int next_is_expr(Ev *ev, EvCursor *c)
{
    const Ast *p = ev_peek(ev, c);
    return p && ev_is_expr(p);
}

static const Ast *peek_kw(Ev *ev, EvCursor *c, int kw)
{
    const Ast *p = ev_peek(ev, c);
    return (p && p->kind == A_KW && p->op == kw) ? p : NULL;
}

static RtWarp *warp_append(Ev *ev, RtPattern *pat, RtWarpKind kind)
{
    RtWarp *w = bld_alloc(ev, sizeof *w * (size_t)(pat->nwarps + 1));
    if (pat->nwarps) memcpy(w, pat->warps, sizeof *w * (size_t)pat->nwarps);
    pat->warps = w;
    rt_warp_init(&w[pat->nwarps], kind);
    return &w[pat->nwarps++];
}

/* POV's Check_Turb: the classic turbulence is the last warp, appended when the last warp is
 * something else. Returns a private (copied) entry. */
static RtTurb *classic_turb(Ev *ev, RtPattern *pat)
{
    if (pat->nwarps > 0 && pat->warps[pat->nwarps - 1].kind == RT_WARP_TURB) {
        RtWarp *w = bld_alloc(ev, sizeof *w * (size_t)pat->nwarps);
        memcpy(w, pat->warps, sizeof *w * (size_t)pat->nwarps);
        pat->warps = w;
        return &w[pat->nwarps - 1].turb;
    }
    return &warp_append(ev, pat, RT_WARP_TURB)->turb;
}

static int axis_of(V3 v)
{
    if (v.x != 0) return 0;
    if (v.y != 0) return 1;
    return 2;
}

static double v_get(V3 v, int i) { return i == 0 ? v.x : i == 1 ? v.y : v.z; }

/* turbulence V|F, octaves, omega, lambda inside a warp {} or black hole */
static int turb_item(Ev *ev, EvCursor *c, const Ast *it, RtTurb *t)
{
    if (it->kind != A_KW) return 0;
    switch (it->op) {
    case K_turbulence: t->turbulence = ev_next_vector(ev, c); return 1;
    case K_octaves: {
        int o = (int)ev_next_float(ev, c);
        if (o < 1) o = 1;
        if (o > 10) o = 10;   /* POV clamps octaves to 1..10 */
        t->octaves = o;
        return 1;
    }
    case K_omega: t->omega = ev_next_float(ev, c); return 1;
    case K_lambda: t->lambda = ev_next_float(ev, c); return 1;
    default: return 0;
    }
}

/* warp { turbulence ... | repeat V [offset V] [flip V] | black_hole C, R ... |
 *        planar [V [, F]] | cylindrical/spherical/toroidal [orientation V] [dist_exp F]
 *        [major_radius F] | cubic } */
static void warp_block(Ev *ev, const Ast *block, RtPattern *pat)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const Ast *it = ev_next(ev, &c);
    if (!it) ev_error(ev, block->span, "empty warp {}");
    if (it->kind != A_KW) bld_unexpected(ev, it, "warp");
    RtWarp *w;
    switch (it->op) {
    case K_turbulence: case K_octaves: case K_omega: case K_lambda:
        w = warp_append(ev, pat, RT_WARP_EXTRA_TURB);
        turb_item(ev, &c, it, &w->turb);
        while ((it = ev_next(ev, &c)))
            if (!turb_item(ev, &c, it, &w->turb)) bld_unexpected(ev, it, "warp turbulence");
        return;
    case K_repeat: {
        w = warp_append(ev, pat, RT_WARP_REPEAT);
        V3 r = ev_next_vector(ev, &c);
        w->repeat.axis = axis_of(r);
        w->repeat.width = v_get(r, w->repeat.axis);
        while ((it = ev_next(ev, &c))) {
            if (it->kind == A_KW && it->op == K_offset) w->repeat.offset = ev_next_vector(ev, &c);
            else if (it->kind == A_KW && it->op == K_flip) {
                V3 f = ev_next_vector(ev, &c);
                w->repeat.flip = v3(f.x != 0 ? -1 : 1, f.y != 0 ? -1 : 1, f.z != 0 ? -1 : 1);
            } else bld_unexpected(ev, it, "warp repeat");
        }
        return;
    }
    case K_black_hole: {
        Span at = it->span;
        w = warp_append(ev, pat, RT_WARP_BLACK_HOLE);
        w->bh.center = ev_next_vector(ev, &c);
        w->bh.radius = ev_next_float(ev, &c);
        while ((it = ev_next(ev, &c))) {
            if (it->kind != A_KW) bld_unexpected(ev, it, "black_hole");
            switch (it->op) {
            case K_strength: w->bh.strength = ev_next_float(ev, &c); break;
            case K_falloff: w->bh.power = ev_next_float(ev, &c); break;
            case K_inverse: w->bh.inverse = 1; break;
            case K_repeat: w->bh.repeat = 1; w->bh.repeat_vec = ev_next_vector(ev, &c); break;
            case K_turbulence: w->bh.uncertain = 1; w->bh.uncertainty = ev_next_vector(ev, &c); break;
            default: bld_unexpected(ev, it, "black_hole");
            }
        }
        if (w->bh.repeat) {
            int m = rt_warp_black_hole_fixup(w);
            for (int i = 0; i < 3; i++)
                if (m & (1 << i))
                    ev_warning(ev, at, "black_hole repeat vector %c too small; increased to %g",
                               "XYZ"[i], v_get(w->bh.repeat_vec, i));
        }
        return;
    }
    case K_planar:
        w = warp_append(ev, pat, RT_WARP_PLANAR);
        if (next_is_expr(ev, &c)) {
            w->map.orientation = v3_norm(ev_next_vector(ev, &c));
            if (next_is_expr(ev, &c)) w->map.offset = ev_next_float(ev, &c);
        }
        if ((it = ev_next(ev, &c))) bld_unexpected(ev, it, "warp planar");
        return;
    case K_cylindrical: case K_spherical: case K_toroidal: {
        int kw = it->op;
        w = warp_append(ev, pat, kw == K_cylindrical ? RT_WARP_CYLINDRICAL
                        : kw == K_spherical ? RT_WARP_SPHERICAL : RT_WARP_TOROIDAL);
        while ((it = ev_next(ev, &c))) {
            if (it->kind == A_KW && it->op == K_orientation)
                w->map.orientation = v3_norm(ev_next_vector(ev, &c));
            else if (it->kind == A_KW && it->op == K_dist_exp) w->map.dist_exp = ev_next_float(ev, &c);
            else if (it->kind == A_KW && it->op == K_major_radius && kw == K_toroidal)
                w->map.major_radius = ev_next_float(ev, &c);
            else bld_unexpected(ev, it, "warp");
        }
        return;
    }
    case K_cubic:
        warp_append(ev, pat, RT_WARP_CUBIC);
        if ((it = ev_next(ev, &c))) bld_unexpected(ev, it, "warp cubic");
        return;
    default:
        ev_error(ev, it->span, "unknown warp '%s'", kw_name(it->op));
    }
}

/* warp {} in POV-Ray's order (measured): the point goes through the items of the pattern in
 * reverse source order — the transforms given after the last warp (RgPigment.xf) first, then
 * the last warp, the transforms before it, ... — with the classic turbulence always last.
 * The warp array is in that evaluation order: a new warp goes in front, preceded by the
 * transforms gathered in *xfslot so far (which then restarts from identity). */
static void warp_insert(Ev *ev, const Ast *block, RtPattern *pat, Xform **xfslot)
{
    RtPattern tmp = *pat;
    tmp.warps = NULL;
    tmp.nwarps = 0;
    warp_block(ev, block, &tmp);
    int hasxf = xfslot && *xfslot;
    int n = pat->nwarps + 1 + hasxf;
    RtWarp *w = bld_alloc(ev, sizeof *w * (size_t)n);
    w[0] = tmp.warps[0];
    if (hasxf) {
        rt_warp_init(&w[1], RT_WARP_TRANSFORM);
        w[1].xf = **xfslot;
        *xfslot = NULL;
    }
    if (pat->nwarps) memcpy(w + 1 + hasxf, pat->warps, sizeof *w * (size_t)pat->nwarps);
    pat->warps = w;
    pat->nwarps = n;
}

/* Pattern modifiers common to pigments and normals. Returns 1 when `it` was one. */
static int pattern_mod(Ev *ev, EvCursor *c, const Ast *it, RtPattern *pat, Xform **xfslot)
{
    if (it->kind == A_BLOCK && it->op == K_warp) { warp_insert(ev, it, pat, xfslot); return 1; }
    if (it->kind != A_KW) return 0;
    switch (it->op) {
    case K_frequency: pat->frequency = ev_next_float(ev, c); return 1;
    case K_phase: pat->phase = ev_next_float(ev, c); return 1;
    case K_ramp_wave: pat->wave = RT_WAVE_RAMP; return 1;
    case K_sine_wave: pat->wave = RT_WAVE_SINE; return 1;
    case K_triangle_wave: pat->wave = RT_WAVE_TRIANGLE; return 1;
    case K_scallop_wave: pat->wave = RT_WAVE_SCALLOP; return 1;
    case K_cubic_wave: pat->wave = RT_WAVE_CUBIC; return 1;
    case K_poly_wave:
        pat->wave = RT_WAVE_POLY;
        pat->exponent = next_is_expr(ev, c) ? ev_next_float(ev, c) : 1.0;
        return 1;
    case K_turbulence: case K_octaves: case K_omega: case K_lambda:
        turb_item(ev, c, it, classic_turb(ev, pat));
        return 1;
    case K_noise_generator: {
        int n = (int)ev_next_float(ev, c);
        if (n < 1 || n > 3) ev_error(ev, c->last, "noise_generator must be 1, 2 or 3");
        pat->noise_generator = n;
        return 1;
    }
    case K_agate_turb: pat->agate_turb = ev_next_float(ev, c); return 1;
    case K_brick_size: pat->brick_size = ev_next_vector(ev, c); return 1;
    case K_mortar: pat->mortar = ev_next_float(ev, c); return 1;
    case K_metric: pat->crackle_metric = ev_next_float(ev, c); return 1;
    case K_offset: pat->crackle_offset = ev_next_float(ev, c); return 1;
    case K_solid: pat->crackle_solid = 1; return 1;
    case K_form: pat->crackle_form = ev_next_vector(ev, c); return 1;
    case K_control0: pat->control0 = ev_next_float(ev, c); return 1;
    case K_control1: pat->control1 = ev_next_float(ev, c); return 1;
    case K_exponent: {
        int e = (int)ev_next_float(ev, c);
        if (e < 2) e = 2;
        if (e > 33) e = 33;
        pat->fractal_exponent = e;
        return 1;
    }
    case K_interior:
        pat->interior_type = (int)ev_next_float(ev, c);
        pat->interior_factor = ev_next_float(ev, c);
        return 1;
    case K_exterior:
        pat->exterior_type = (int)ev_next_float(ev, c);
        pat->exterior_factor = ev_next_float(ev, c);
        return 1;
    case K_max_iteration: pat->max_iter = (int)ev_next_float(ev, c); return 1;
    case K_interpolate:
        if (pat->kind != RT_PAT_DENSITY) return 0;
        pat->interpolate = (int)ev_next_float(ev, c);
        return 1;
    default: return 0;
    }
}

/* pigment_pattern's value: the greyscale of its pigment at the pattern point */
static double pigment_pattern_value(void *ctx, V3 p)
{
    return rt_color_grey(rt_pigment_color((const RgPigment *)ctx, p));
}

static double object_pattern_value(void *ctx, V3 p)
{
    return rt_inside((const RgObject *)ctx, p) ? 1.0 : 0.0;
}

static void *density_alloc(void *ctx, size_t n) { return bld_alloc((Ev *)ctx, n); }

/* density_file df3 "file": read once per scene (files are found as written, beside the file
 * the item is in, then on the include path). */
static const RtDensityFile *density_file(Ev *ev, EvCursor *c, Span at)
{
    const Ast *k = ev_next(ev, c);
    if (!k || k->kind != A_KW || k->op != K_df3)
        ev_error(ev, k ? k->span : at, "density_file needs the file type df3");
    Value v;
    const Ast *ns = ev_peek(ev, c);
    if (!ns || !ev_is_expr(ns)) ev_error(ev, ns ? ns->span : at, "density_file needs a file name");
    ev_next_value(ev, c, &v);
    if (v.kind != V_STRING) ev_error(ev, ns->span, "expected a file name string, not %s", ev_kind_name(v.kind));
    const char *name = v.u.s->s;
    char *path = NULL;
    if (access(name, R_OK) == 0) path = strdup(name);
    else {
        const SrcFile *from = ns->span.file != SRC_NONE ? src_get(ev->src, ns->span.file) : NULL;
        path = src_find(ev->src, name, from ? from->path : NULL);
    }
    if (!path) ev_error(ev, ns->span, "cannot find density file \"%s\"", name);
    RtDensityFile *d = bld_alloc(ev, sizeof *d);
    const char *err = rt_density_load(path, density_alloc, ev, d);
    free(path);
    if (err) ev_error(ev, ns->span, "density file \"%s\": %s", name, err);
    return d;
}

/* The pattern keyword `it` and its own operands (gradient V, mandel N, julia V, N, ...).
 * Keeps the warps and noise generator given before it. */
static void pattern_start(Ev *ev, EvCursor *c, const Ast *it, RtPattern *pat)
{
    int kind = bld_pattern_kind(it->op);
    if (kind < 0)
        ev_error(ev, it->span, "pattern '%s' is not supported yet", kw_name(it->op));
    const RtWarp *warps = pat->warps;
    int nwarps = pat->nwarps, ng = pat->noise_generator;
    rt_pattern_init(pat, (RtPatKind)kind);
    pat->warps = warps;
    pat->nwarps = nwarps;
    pat->noise_generator = ng;
    switch (it->op) {
    case K_gradient: pat->gradient = ev_next_vector(ev, c); break;
    case K_density_file: pat->extra = density_file(ev, c, it->span); break;
    case K_tiling: {
        int n = (int)ev_next_float(ev, c);
        if (n < 1 || n > 27) ev_error(ev, c->last, "tiling pattern type must be 1 to 27, not %d", n);
        if (!rt_tiling_supported(n)) ev_error(ev, c->last, "tiling %d is not supported yet", n);
        pat->tiling_type = n;
        break;
    }
    case K_spiral1: case K_spiral2: pat->arms = (int)ev_next_float(ev, c); break;
    case K_mandel: pat->max_iter = (int)ev_next_float(ev, c); break;
    case K_julia: {
        V3 uv = ev_next_vector(ev, c);
        pat->julia_u = uv.x;
        pat->julia_v = uv.y;
        pat->max_iter = (int)ev_next_float(ev, c);
        break;
    }
    case K_magnet: {
        int type = (int)ev_next_float(ev, c);
        if (type != 1 && type != 2) ev_error(ev, c->last, "magnet type must be 1 or 2");
        pat->fractal_exponent = type;
        const Ast *p = ev_next(ev, c);
        if (p && p->kind == A_KW && p->op == K_mandel) {
            pat->max_iter = (int)ev_next_float(ev, c);
        } else if (p && p->kind == A_KW && p->op == K_julia) {
            V3 uv = ev_next_vector(ev, c);
            pat->julia_u = uv.x;
            pat->julia_v = uv.y;
            pat->magnet_julia = 1;
            pat->max_iter = (int)ev_next_float(ev, c);
        } else {
            ev_error(ev, p ? p->span : it->span, "magnet needs 'mandel' or 'julia'");
        }
        break;
    }
    case K_pigment_pattern: {   /* pigment_pattern { PIGMENT_BODY } */
        if (it->kind != A_BLOCK) ev_error(ev, it->span, "pigment_pattern needs { pigment items }");
        pat->cb = pigment_pattern_value;
        pat->cb_ctx = bld_pigment(ev, it, NULL);
        pat->cb_raw = 1;
        break;
    }
    case K_slope: {
        V3 s, alt = v3(0, 0, 0);
        double lo = 0, hi = 0, alo = 0, ahi = 0;
        int point_at = 0;
        EvCursor sc, *cc = c;
        if (it->kind == A_BLOCK) { ev_cursor_init(ev, &sc, it); cc = &sc; }
        if (peek_kw(ev, cc, K_point_at)) { ev_next(ev, cc); point_at = 1; }
        s = ev_next_vector(ev, cc);
        if (it->kind == A_BLOCK && next_is_expr(ev, cc)) {
            lo = ev_next_float(ev, cc);
            hi = ev_next_float(ev, cc);
        }
        if (peek_kw(ev, cc, K_altitude)) {
            ev_next(ev, cc);
            alt = ev_next_vector(ev, cc);
            if (next_is_expr(ev, cc)) {
                alo = ev_next_float(ev, cc);
                ahi = ev_next_float(ev, cc);
            }
        }
        if (it->kind == A_BLOCK) {
            const Ast *x;
            if ((x = ev_next(ev, cc))) bld_unexpected(ev, x, "slope");
        }
        int r = rt_pattern_slope_setup(pat, s, lo, hi, alt, alo, ahi, point_at);
        if (r < 0) ev_error(ev, it->span, "zero length for both slope and altitude");
        if (r > 0) ev_warning(ev, it->span, "zero gradient range in slope, ignoring it");
        break;
    }
    default: break;
    }
}

/* A pattern of the given kind that keeps the warps and noise generator given before it (for
 * the patterns whose items are read elsewhere: function, image_pattern, bump_map). */
static void pattern_reset(RtPattern *pat, RtPatKind kind)
{
    const RtWarp *warps = pat->warps;
    int nwarps = pat->nwarps, ng = pat->noise_generator;
    rt_pattern_init(pat, kind);
    pat->warps = warps;
    pat->nwarps = nwarps;
    pat->noise_generator = ng;
}

static RgColor value_color(Ev *ev, Span at, const Value *v)
{
    RgColor c = {0, 0, 0, 0, 0};
    if (v->kind == V_FLOAT) { c.r = c.g = c.b = v->u.f; return c; }
    if (v->kind != V_VECTOR && v->kind != V_COLOR)
        ev_error(ev, at, "expected a color, not %s", ev_kind_name(v->kind));
    int n = v->kind == V_COLOR ? 5 : v->n;
    double *d = &c.r;
    for (int i = 0; i < n && i < 5; i++) d[i] = v->u.v[i];
    return c;
}

/* ---- blend maps ----------------------------------------------------------------------------- */

enum { MAP_COLOR, MAP_PIGMENT, MAP_NORMAL, MAP_SLOPE, MAP_TEXTURE };

typedef struct MapAcc {
    int what, n;
    double value[BLD_MAX_MAP];
    RgColor color[BLD_MAX_MAP];
    const void *sub[BLD_MAX_MAP];
    V3 slope[BLD_MAX_MAP];
    const char *name;
    int weights;        /* average: the values are weights (any order, default 1) */
} MapAcc;

static void map_add(Ev *ev, MapAcc *m, Span at, double v)
{
    if (m->n >= BLD_MAX_MAP)
        ev_error(ev, at, "%s has more than %d entries", m->name, BLD_MAX_MAP);
    if (m->n > 0 && v < m->value[m->n - 1] && !m->weights) {
        /* POV-Ray accepts these (woods.inc has some) and searches the entries in order */
        char msg[160];
        snprintf(msg, sizeof msg, "%s entries are not in ascending order (%g after %g)", m->name,
                 v, m->value[m->n - 1]);
        bld_warn_once(ev, BLD_WARN_MAP_ORDER, at, msg);
    }
    m->value[m->n] = v;
}

static int map_is_kw(int kw, int what)
{
    switch (what) {
    case MAP_COLOR: return kw == K_color_map || kw == K_colour_map;
    case MAP_PIGMENT: return kw == K_pigment_map;
    case MAP_NORMAL: return kw == K_normal_map;
    case MAP_TEXTURE: return kw == K_texture_map;
    default: return kw == K_slope_map;
    }
}

static void map_block(Ev *ev, const Ast *block, MapAcc *m, int depth)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const Ast *p = ev_peek(ev, &c);
    if (p && (p->kind == A_IDENT || p->kind == A_INDEX)) {
        Value v;
        ev_next(ev, &c);
        ev_eval(ev, p, &v);
        if (v.kind != V_BUILDER || !map_is_kw(v.n, m->what))
            ev_error(ev, p->span, "expected a %s identifier, not %s", m->name, ev_kind_name(v.kind));
        if (depth > 32) ev_error(ev, p->span, "%s identifiers nested too deeply", m->name);
        map_block(ev, (const Ast *)v.u.p, m, depth + 1);
    }
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (it->kind != A_BRACKET)
            ev_error(ev, it->span, "expected a [ ] entry in %s", m->name);
        EvCursor e;
        ev_cursor_init(ev, &e, it);
        const Ast *first = ev_peek(ev, &e);
        int no_weight = m->weights && (!first || !ev_is_expr(first) || first->kind == A_FUNCTION);
        double v = no_weight ? 1.0 : ev_next_float(ev, &e);
        Value x;
        map_add(ev, m, it->span, v);
        switch (m->what) {
        case MAP_COLOR:
            ev_next_value(ev, &e, &x);
            if (x.kind == V_FLOAT && ev_peek(ev, &e)) {
                /* old form: [v1 v2 color C1 color C2] */
                double v2 = x.u.f;
                RgColor c1 = bld_next_color(ev, &e), c2 = bld_next_color(ev, &e);
                m->color[m->n++] = c1;
                map_add(ev, m, it->span, v2);
                m->color[m->n++] = c2;
            } else {
                m->color[m->n++] = value_color(ev, it->span, &x);
            }
            break;
        case MAP_PIGMENT:   /* [v PIGMENT_BODY] */
            m->sub[m->n++] = bld_pigment_body(ev, &e, NULL);
            break;
        case MAP_NORMAL:    /* [v NORMAL_BODY] */
            m->sub[m->n++] = bld_normal_body(ev, &e, NULL);
            break;
        case MAP_TEXTURE:   /* [v TEXTURE_BODY] */
            m->sub[m->n++] = bld_texture_body(ev, &e);
            break;
        default: {
            V3 s = ev_next_vector(ev, &e);
            m->slope[m->n++] = s;
            break;
        }
        }
        const Ast *extra;
        if ((extra = ev_next(ev, &e))) bld_unexpected(ev, extra, m->name);
    }
}

static RtBlendMap color_map(Ev *ev, const Ast *block)
{
    MapAcc *m = bld_alloc(ev, sizeof *m);
    m->what = MAP_COLOR;
    m->name = "color_map";
    map_block(ev, block, m, 0);
    RtBlendEntry *e = bld_alloc(ev, sizeof *e * (size_t)(m->n ? m->n : 1));
    for (int i = 0; i < m->n; i++) { e[i].value = m->value[i]; e[i].color = m->color[i]; }
    RtBlendMap r = { m->n, e };
    return r;
}

/* pigment_map / normal_map: values and sub-pigments or sub-normals */
static int sub_map(Ev *ev, const Ast *block, int what, const double **values, const void ***subs,
                   int weights)
{
    MapAcc *m = bld_alloc(ev, sizeof *m);
    m->what = what;
    m->weights = weights;
    m->name = what == MAP_PIGMENT ? "pigment_map" : what == MAP_NORMAL ? "normal_map" : "texture_map";
    map_block(ev, block, m, 0);
    double *v = bld_alloc(ev, sizeof *v * (size_t)(m->n ? m->n : 1));
    const void **s = bld_alloc(ev, sizeof *s * (size_t)(m->n ? m->n : 1));
    for (int i = 0; i < m->n; i++) { v[i] = m->value[i]; s[i] = m->sub[i]; }
    *values = v;
    *subs = s;
    return m->n;
}

/* ---- pigments ------------------------------------------------------------------------------- */

static RtPigmentPattern *pig_pattern_own(Ev *ev, RgPigment *p, int *owned)
{
    if (p->kind == RG_PIG_PATTERN && p->pattern && *owned) return p->pattern;
    RtPigmentPattern *pp = bld_alloc(ev, sizeof *pp);
    if (p->kind == RG_PIG_PATTERN && p->pattern) {
        *pp = *(const RtPigmentPattern *)p->pattern;
    } else {
        rt_pattern_init(&pp->pat, RT_PAT_PLAIN);
        pp->pat.noise_generator = 0;
    }
    p->kind = RG_PIG_PATTERN;
    p->pattern = pp;
    *owned = 1;
    return pp;
}

/* The list after checker/hexagon/brick/...: colours or pigment {} blocks, up to `max`. */
static void pigment_list(Ev *ev, EvCursor *c, RtPigmentPattern *pp, int max)
{
    RgColor cols[8];
    const RgPigment *pigs[8];
    int n = 0, any_pig = 0;
    const Ast *p;
    while (n < max && (p = ev_peek(ev, c))) {
        Value v;
        if (p->kind == A_BLOCK && p->op == K_pigment) {
            ev_next(ev, c);
            pigs[n] = bld_pigment(ev, p, NULL);
            any_pig = 1;
            n++;
        } else if (bld_peek_value_of(ev, c, V_PIGMENT, &v)) {
            pigs[n++] = v.u.pig;
            any_pig = 1;
        } else if (bld_color_item(ev, p)) {
            cols[n] = bld_next_color(ev, c);
            pigs[n] = NULL;
            n++;
        } else {
            break;
        }
    }
    if (n == 0) return;
    const RtBlendMap *dm = rt_colormap_default(pp->pat.kind);
    if (any_pig) {
        double *vals = bld_alloc(ev, sizeof *vals * (size_t)max);
        const RgPigment **subs = bld_alloc(ev, sizeof *subs * (size_t)max);
        for (int i = 0; i < max; i++) {
            vals[i] = i;
            if (i < n && pigs[i]) { subs[i] = pigs[i]; continue; }
            RgPigment *s = bld_alloc(ev, sizeof *s);
            s->kind = RG_PIG_SOLID;
            s->color = i < n ? cols[i] : (i < dm->n ? dm->e[i].color : (RgColor){0, 0, 0, 0, 0});
            subs[i] = s;
        }
        pp->nsub = max;
        pp->sub_value = vals;
        pp->sub = subs;
        pp->cmap.n = 0;
        return;
    }
    RtBlendEntry *e = bld_alloc(ev, sizeof *e * (size_t)max);
    for (int i = 0; i < max; i++) {
        e[i].value = i;
        e[i].color = i < n ? cols[i] : (i < dm->n ? dm->e[i].color : (RgColor){0, 0, 0, 0, 0});
    }
    pp->cmap.n = max;
    pp->cmap.e = e;
    pp->nsub = 0;
}

/* ---- uv_mapping ---------------------------------------------------------------------------- */

/* POV-Ray turns `uv_mapping` into a pattern of its own whose one map entry is the rest of the
 * body: the entry is evaluated at <u, v, 0> of the hit (its own transforms apply to that point;
 * object transforms applied later do not move it — measured). The wrappers below are a PLAIN
 * pattern with uv_mapping set and one sub-pigment / sub-normal. */
static const double uv_zero[1] = { 0.0 };

static RgPigment *uv_wrap_pigment(Ev *ev, const RgPigment *inner)
{
    RtPigmentPattern *pp = bld_alloc(ev, sizeof *pp);
    rt_pattern_init(&pp->pat, RT_PAT_PLAIN);
    pp->pat.noise_generator = RT_NOISE_RANGE_CORRECTED;
    pp->pat.uv_mapping = 1;
    const RgPigment **sub = bld_alloc(ev, sizeof *sub);
    sub[0] = inner;
    pp->nsub = 1;
    pp->sub_value = uv_zero;
    pp->sub = sub;
    RgPigment *w = bld_alloc(ev, sizeof *w);
    w->kind = RG_PIG_PATTERN;
    w->pattern = pp;
    return w;
}

static int pig_is_uv(const RgPigment *p)
{
    return p && p->kind == RG_PIG_PATTERN && p->pattern
           && ((const RtPigmentPattern *)p->pattern)->pat.uv_mapping;
}

static RgNormal *uv_wrap_normal(Ev *ev, const RgNormal *inner)
{
    RtNormalPattern *np = bld_alloc(ev, sizeof *np);
    rt_normal_pattern_init(np, RT_PAT_PLAIN);
    np->pat.noise_generator = RT_NOISE_RANGE_CORRECTED;
    np->pat.uv_mapping = 1;
    const RgNormal **sub = bld_alloc(ev, sizeof *sub);
    sub[0] = inner;
    np->nsub = 1;
    np->sub_value = uv_zero;
    np->sub = sub;
    RgNormal *w = bld_alloc(ev, sizeof *w);
    w->kind = K_uv_mapping;
    w->amount = inner->amount;
    w->pattern = np;
    return w;
}

/* texture { uv_mapping BODY }: the tracer evaluates a texture's pigments and normals at the
 * world point, so the uv mapping is pushed down into every layer's pigment and normal, and
 * into texture maps (their pattern evaluated at <u, v, 0>, their head transform moved into
 * the warp list, their textures pushed down too). */
static RgTexture *uv_push_texture(Ev *ev, const RgTexture *t, Span at, int depth)
{
    if (!t) return NULL;
    if (depth > 32) ev_error(ev, at, "texture maps nested too deeply for uv_mapping");
    RgTexture *r = bld_tex_copy_layer(ev, t);
    if (r->tmap) {
        const RtTextureMap *om = r->tmap;
        RtTextureMap *tm = bld_alloc(ev, sizeof *tm);
        *tm = *om;
        tm->pat.uv_mapping = 1;
        if (tm->xf) {
            RtWarp *w = bld_alloc(ev, sizeof *w * (size_t)(tm->pat.nwarps + 1));
            rt_warp_init(&w[0], RT_WARP_TRANSFORM);
            w[0].xf = *tm->xf;
            if (tm->pat.nwarps) memcpy(w + 1, tm->pat.warps, sizeof *w * (size_t)tm->pat.nwarps);
            tm->pat.warps = w;
            tm->pat.nwarps++;
            tm->xf = NULL;
        }
        const RgTexture **subs = bld_alloc(ev, sizeof *subs * (size_t)(om->n ? om->n : 1));
        for (int i = 0; i < om->n; i++) subs[i] = uv_push_texture(ev, om->tex[i], at, depth + 1);
        tm->tex = subs;
        r->tmap = tm;
    } else {
        if (r->pigment && !pig_is_uv(r->pigment)) r->pigment = uv_wrap_pigment(ev, r->pigment);
        if (r->normal && r->normal->pattern
            && !((const RtNormalPattern *)r->normal->pattern)->pat.uv_mapping)
        {
            RgNormal *w = uv_wrap_normal(ev, r->normal);
            ((RtNormalPattern *)w->pattern)->uv_texture = 1;
            r->normal = w;
        }
    }
    r->next_layer = uv_push_texture(ev, t->next_layer, at, depth + 1);
    return r;
}

/* A copy of pigment p moved by t, with its sub-pigments (which are evaluated at the world
 * point) moved too. */
RgPigment *bld_pattern_xf_pigment(Ev *ev, const RgPigment *p, const Xform *t)
{
    RgPigment *r = bld_alloc(ev, sizeof *r);
    *r = *p;
    if (pig_is_uv(p)) return r;     /* uv_mapping: object transforms do not move it (POV) */
    bld_xf_apply(ev, &r->xf, t);    /* RG_PIG_IMAGE too: its xf is the image's head transform */
    if (r->kind == RG_PIG_PATTERN && r->pattern) {
        const RtPigmentPattern *op = r->pattern;
        if (op->nsub > 0) {
            RtPigmentPattern *pp = bld_alloc(ev, sizeof *pp);
            *pp = *op;
            const RgPigment **subs = bld_alloc(ev, sizeof *subs * (size_t)op->nsub);
            for (int i = 0; i < op->nsub; i++) subs[i] = bld_pattern_xf_pigment(ev, op->sub[i], t);
            pp->sub = subs;
            r->pattern = pp;
        }
    }
    return r;
}

int bld_pigment_pattern_item(Ev *ev, EvCursor *c, const Ast *it, RgPigment *p, int *owned)
{
    if (it->kind == A_FUNCTION) {           /* function { } pattern (eval/fn_pattern.c) */
        RtPigmentPattern *pp = pig_pattern_own(ev, p, owned);
        pattern_reset(&pp->pat, RT_PAT_CALLBACK);
        bld_function_pattern(ev, c, it, &pp->pat);
        return 1;
    }
    if (it->kind == A_BLOCK && it->op == K_image_pattern) {     /* eval/bld_image.c */
        RtPigmentPattern *pp = pig_pattern_own(ev, p, owned);
        pattern_reset(&pp->pat, RT_PAT_IMAGE);
        bld_image_pattern(ev, it, &pp->pat);
        return 1;
    }
    if (it->kind == A_BLOCK && it->op == K_image_map) {         /* p becomes RG_PIG_IMAGE */
        bld_image_map_pigment(ev, it, p);
        *owned = 0;
        return 1;
    }
    if (it->kind == A_KW && it->op == K_uv_mapping) {           /* the rest of the body, uv mapped */
        bld_pigment_pattern_done(ev, p, *owned);
        RgPigment *inner = bld_pigment_body(ev, c, p);
        *p = *uv_wrap_pigment(ev, inner);
        *owned = 0;
        return 1;
    }
    if ((it->kind == A_KW || it->kind == A_BLOCK) && bld_pattern_kind(it->op) >= 0
        && !(it->kind == A_BLOCK && it->op != K_pigment_pattern && it->op != K_object
             && it->op != K_slope)) {
        RtPigmentPattern *pp = pig_pattern_own(ev, p, owned);
        if (it->op == K_object) {
            if (it->kind != A_BLOCK) ev_error(ev, it->span, "object pattern needs { OBJECT ... }");
            EvCursor oc;
            ev_cursor_init(ev, &oc, it);
            Value v;
            RgObject *obj;
            const Ast *b = ev_peek(ev, &oc);
            if (bld_peek_value_of(ev, &oc, V_OBJECT, &v)) obj = v.u.obj;
            else if (b && b->kind == A_BLOCK && bld_is_object_kw(b->op)) {
                ev_next(ev, &oc);
                bld_object_value(ev, b, &v);
                if (v.kind != V_OBJECT) ev_error(ev, b->span, "expected an object");
                obj = v.u.obj;
            } else {
                ev_error(ev, b ? b->span : it->span, "object pattern needs an object");
            }
            pattern_start(ev, c, it, &pp->pat);
            pp->pat.cb = object_pattern_value;
            pp->pat.cb_ctx = obj;
            pp->cmap.n = 0;
            pp->nsub = 0;
            pigment_list(ev, &oc, pp, 2);
            const Ast *x;
            if ((x = ev_next(ev, &oc))) bld_unexpected(ev, x, "object pattern");
            return 1;
        }
        pattern_start(ev, c, it, &pp->pat);
        int nd = rt_pattern_discrete_count(pp->pat.kind);
        if (nd > 0) pigment_list(ev, c, pp, nd);
        return 1;
    }
    if (it->kind == A_BLOCK && (it->op == K_color_map || it->op == K_colour_map)) {
        RtPigmentPattern *pp = pig_pattern_own(ev, p, owned);
        pp->cmap = color_map(ev, it);
        pp->nsub = 0;
        return 1;
    }
    if (it->kind == A_BLOCK && it->op == K_pigment_map) {
        RtPigmentPattern *pp = pig_pattern_own(ev, p, owned);
        const void **subs;
        pp->nsub = sub_map(ev, it, MAP_PIGMENT, &pp->sub_value, &subs,
                           pp->pat.kind == RT_PAT_AVERAGE);
        pp->sub = (const RgPigment *const *)subs;
        pp->cmap.n = 0;
        return 1;
    }
    if (p->kind == RG_PIG_IMAGE && p->pattern && (it->kind == A_KW || it->kind == A_BLOCK)) {
        /* warps and turbulence on an image_map: a copy of the map with its own warp list
         * (render/image_map.c applies it before the lookup) */
        const RtImageMap *om = p->pattern;
        RtPattern *wp = bld_alloc(ev, sizeof *wp);
        if (om->warp) *wp = *om->warp;
        else {
            rt_pattern_init(wp, RT_PAT_PLAIN);
            wp->noise_generator = 0;
        }
        if (!pattern_mod(ev, c, it, wp, &p->xf)) return 0;
        if (wp->noise_generator == 0) wp->noise_generator = ev->scene->globals.noise_generator;
        if (wp->noise_generator == 0) wp->noise_generator = RT_NOISE_RANGE_CORRECTED;
        RtImageMap *m = bld_alloc(ev, sizeof *m);
        *m = *om;
        atomic_init(&m->tex, NULL);
        m->warp = wp;
        p->pattern = m;
        return 1;
    }
    if (it->kind == A_KW || it->kind == A_BLOCK) {
        /* pattern modifiers: a copy first (the pattern may be shared) */
        RtPigmentPattern tmp;
        RtPattern *pat;
        if (p->kind == RG_PIG_PATTERN && p->pattern) {
            if (*owned) pat = &((RtPigmentPattern *)p->pattern)->pat;
            else { tmp = *(const RtPigmentPattern *)p->pattern; pat = &tmp.pat; }
        } else {
            rt_pattern_init(&tmp.pat, RT_PAT_PLAIN);
            pat = &tmp.pat;
        }
        if (!pattern_mod(ev, c, it, pat, &p->xf)) return 0;
        if (p->kind == RG_PIG_PATTERN && p->pattern && !*owned) {
            RtPigmentPattern *pp = pig_pattern_own(ev, p, owned);
            *pp = tmp;
        }
        return 1;   /* a modifier on a solid pigment: no effect (as POV-Ray) */
    }
    return 0;
}

void bld_pigment_pattern_done(Ev *ev, RgPigment *p, int owned)
{
    if (p->kind != RG_PIG_PATTERN || !p->pattern || !owned) return;
    RtPigmentPattern *pp = p->pattern;
    if (pp->pat.noise_generator == 0) pp->pat.noise_generator = ev->scene->globals.noise_generator;
    if (pp->pat.noise_generator == 0) pp->pat.noise_generator = RT_NOISE_RANGE_CORRECTED;
    pp->pat.nwaves = ev->scene->globals.number_of_waves > 0 ? ev->scene->globals.number_of_waves : 10;
}

/* ---- normals -------------------------------------------------------------------------------- */

static RtNormalPattern *nrm_pattern_own(Ev *ev, RgNormal *n, int *owned)
{
    if (n->pattern && *owned) return n->pattern;
    RtNormalPattern *np = bld_alloc(ev, sizeof *np);
    if (n->pattern) *np = *(const RtNormalPattern *)n->pattern;
    else {
        rt_normal_pattern_init(np, RT_PAT_PLAIN);
        np->pat.noise_generator = 0;
    }
    n->pattern = np;
    *owned = 1;
    return np;
}

int bld_normal_pattern_item(Ev *ev, EvCursor *c, const Ast *it, RgNormal *n, int *owned)
{
    if (it->kind == A_FUNCTION || (it->kind == A_BLOCK && it->op == K_image_pattern)) {
        RtNormalPattern *np = nrm_pattern_own(ev, n, owned);
        if (it->kind == A_FUNCTION) {
            pattern_reset(&np->pat, RT_PAT_CALLBACK);
            bld_function_pattern(ev, c, it, &np->pat);
            n->kind = K_function;
        } else {
            pattern_reset(&np->pat, RT_PAT_IMAGE);
            bld_image_pattern(ev, it, &np->pat);
            n->kind = K_image_pattern;
        }
        np->bump_map = 0;
        if (next_is_expr(ev, c)) n->amount = ev_next_float(ev, c);
        return 1;
    }
    if (it->kind == A_BLOCK && it->op == K_bump_map) {          /* eval/bld_image.c */
        RtNormalPattern *np = nrm_pattern_own(ev, n, owned);
        pattern_reset(&np->pat, RT_PAT_IMAGE);
        np->bump_map = 1;
        np->bump_size = n->amount;
        bld_bump_map(ev, it, np);
        n->amount = np->bump_size;
        n->kind = K_bump_map;
        return 1;
    }
    if (it->kind == A_KW && it->op == K_uv_mapping) {           /* the rest of the body, uv mapped */
        bld_normal_pattern_done(ev, n, *owned);
        RgNormal *inner = bld_normal_body(ev, c, n);
        *n = *uv_wrap_normal(ev, inner);
        *owned = 0;
        return 1;
    }
    if ((it->kind == A_KW || (it->kind == A_BLOCK && (it->op == K_slope || it->op == K_pigment_pattern)))
        && bld_pattern_kind(it->op) >= 0 && it->op != K_object) {
        RtNormalPattern *np = nrm_pattern_own(ev, n, owned);
        pattern_start(ev, c, it, &np->pat);
        n->kind = it->op;
        if (it->op == K_facets) {
            const Ast *q;
            while ((q = ev_peek(ev, c)) && q->kind == A_KW
                   && (q->op == K_coords || q->op == K_size || q->op == K_metric)) {
                ev_next(ev, c);
                double v = ev_next_float(ev, c);
                if (q->op == K_coords) np->facets_coords = v;
                else if (q->op == K_size) np->facets_size = v;
                else np->facets_metric = v;
            }
        }
        if (next_is_expr(ev, c)) n->amount = ev_next_float(ev, c);   /* else kept (0.5 when new) */
        /* normal lists (checker normal {..} normal {..}) */
        int nd = rt_pattern_discrete_count(np->pat.kind);
        if (nd > 0) {
            const RgNormal *subs[8];
            int k = 0;
            const Ast *q;
            Value v;
            while (k < nd && (q = ev_peek(ev, c))) {
                if (q->kind == A_BLOCK && q->op == K_normal) {
                    ev_next(ev, c);
                    subs[k++] = bld_normal(ev, q, NULL);
                } else if (bld_peek_value_of(ev, c, V_NORMAL, &v)) {
                    subs[k++] = v.u.nrm;
                } else break;
            }
            if (k > 0) {
                double *vals = bld_alloc(ev, sizeof *vals * (size_t)nd);
                const RgNormal **s = bld_alloc(ev, sizeof *s * (size_t)nd);
                for (int i = 0; i < nd; i++) {
                    vals[i] = i;
                    s[i] = i < k ? subs[i] : bld_alloc(ev, sizeof(RgNormal));
                }
                np->nsub = nd;
                np->sub_value = vals;
                np->sub = s;
            }
        }
        return 1;
    }
    if (it->kind == A_BLOCK && it->op == K_normal_map) {
        RtNormalPattern *np = nrm_pattern_own(ev, n, owned);
        const void **subs;
        np->nsub = sub_map(ev, it, MAP_NORMAL, &np->sub_value, &subs,
                           np->pat.kind == RT_PAT_AVERAGE);
        np->sub = (const RgNormal *const *)subs;
        return 1;
    }
    if (it->kind == A_BLOCK && it->op == K_slope_map) {
        RtNormalPattern *np = nrm_pattern_own(ev, n, owned);
        MapAcc *m = bld_alloc(ev, sizeof *m);
        m->what = MAP_SLOPE;
        m->name = "slope_map";
        map_block(ev, it, m, 0);
        RtSlopeEntry *e = bld_alloc(ev, sizeof *e * (size_t)(m->n ? m->n : 1));
        for (int i = 0; i < m->n; i++) {
            e[i].value = m->value[i];
            e[i].height = m->slope[i].x;
            e[i].slope = m->slope[i].y;
        }
        np->nslope = m->n;
        np->slope_map = e;
        return 1;
    }
    if (it->kind == A_KW && it->op == K_bump_size) { n->amount = ev_next_float(ev, c); return 1; }
    if (it->kind == A_KW && it->op == K_accuracy) {
        nrm_pattern_own(ev, n, owned)->delta = ev_next_float(ev, c);
        return 1;
    }
    if (it->kind == A_KW && it->op == K_no_bump_scale) {
        nrm_pattern_own(ev, n, owned)->dont_scale_bumps = bld_opt_float(ev, c, 1) != 0;
        return 1;
    }
    if (it->kind == A_KW || it->kind == A_BLOCK) {
        RtNormalPattern tmp;
        RtPattern *pat;
        if (n->pattern && *owned) pat = &((RtNormalPattern *)n->pattern)->pat;
        else if (n->pattern) { tmp = *(const RtNormalPattern *)n->pattern; pat = &tmp.pat; }
        else { rt_normal_pattern_init(&tmp, RT_PAT_PLAIN); pat = &tmp.pat; }
        if (!pattern_mod(ev, c, it, pat, &n->xf)) return 0;
        if (n->pattern && !*owned) *nrm_pattern_own(ev, n, owned) = tmp;
        return 1;
    }
    return 0;
}

void bld_normal_pattern_done(Ev *ev, RgNormal *n, int owned)
{
    if (!n->pattern || !owned) return;
    RtNormalPattern *np = n->pattern;
    if (np->pat.noise_generator == 0) np->pat.noise_generator = ev->scene->globals.noise_generator;
    if (np->pat.noise_generator == 0) np->pat.noise_generator = RT_NOISE_RANGE_CORRECTED;
    np->pat.nwaves = ev->scene->globals.number_of_waves > 0 ? ev->scene->globals.number_of_waves : 10;
    if (np->pat.kind == RT_PAT_PLAIN && np->nsub == 0) n->pattern = NULL;   /* modifiers only */
}

/* ---- textures (texture_map, texture lists) ------------------------------------------------- */

static RtTextureMap *tex_map_own(Ev *ev, RgTexture *t, int *owned)
{
    if (t->tmap && *owned) return (RtTextureMap *)t->tmap;
    RtTextureMap *tm = bld_alloc(ev, sizeof *tm);
    if (t->tmap) *tm = *(const RtTextureMap *)t->tmap;
    else {
        rt_pattern_init(&tm->pat, RT_PAT_PLAIN);
        tm->pat.noise_generator = 0;
        RgTexture *d = bld_default_texture(ev);
        t->pigment = d->pigment;     /* unused by the tracer; keeps the fields non-NULL */
        t->normal = NULL;
        t->finish = d->finish;
        t->next_layer = NULL;
    }
    t->tmap = tm;
    *owned = 1;
    return tm;
}

int bld_texture_pattern_item(Ev *ev, EvCursor *c, const Ast *it, RgTexture *t, int *owned)
{
    if (it->kind == A_FUNCTION || (it->kind == A_BLOCK && it->op == K_image_pattern)) {
        RtTextureMap *tm = tex_map_own(ev, t, owned);
        if (it->kind == A_FUNCTION) {
            pattern_reset(&tm->pat, RT_PAT_CALLBACK);
            bld_function_pattern(ev, c, it, &tm->pat);
        } else {
            pattern_reset(&tm->pat, RT_PAT_IMAGE);
            bld_image_pattern(ev, it, &tm->pat);
        }
        return 1;
    }
    if (it->kind == A_BLOCK && it->op == K_material_map) {      /* eval/bld_image.c */
        bld_material_map(ev, it, t);
        *owned = 0;
        return 1;
    }
    if (it->kind == A_BLOCK && it->op == K_tiles) {             /* eval/bld_tiles.c (H37) */
        bld_tiles(ev, it, t);
        *owned = 1;
        return 1;
    }
    if (it->kind == A_KW && it->op == K_uv_mapping) {           /* the rest of the body, uv mapped */
        bld_texture_pattern_done(ev, t, *owned, it->span);
        RgTexture *inner = bld_texture_body(ev, c);
        *t = *uv_push_texture(ev, inner, it->span, 0);
        *owned = 0;
        return 1;
    }
    if ((it->kind == A_KW || (it->kind == A_BLOCK && (it->op == K_slope || it->op == K_pigment_pattern)))
        && bld_pattern_kind(it->op) >= 0 && it->op != K_object) {
        RtTextureMap *tm = tex_map_own(ev, t, owned);
        pattern_start(ev, c, it, &tm->pat);
        int nd = rt_pattern_discrete_count(tm->pat.kind);
        if (nd > 0) {
            const RgTexture **subs = bld_alloc(ev, sizeof *subs * (size_t)nd);
            double *vals = bld_alloc(ev, sizeof *vals * (size_t)nd);
            int k = 0;
            const Ast *q;
            Value v;
            while (k < nd && (q = ev_peek(ev, c))) {
                if (q->kind == A_BLOCK && q->op == K_texture) {
                    ev_next(ev, c);
                    subs[k++] = bld_texture(ev, q);
                } else if (bld_peek_value_of(ev, c, V_TEXTURE, &v)) {
                    subs[k++] = v.u.tex;
                } else break;
            }
            if (k > 0) {
                for (int i = 0; i < nd; i++) {
                    vals[i] = i;
                    if (i >= k) subs[i] = bld_default_texture(ev);
                }
                tm->n = nd;
                tm->value = vals;
                tm->tex = subs;
            }
        }
        return 1;
    }
    if (it->kind == A_BLOCK && it->op == K_texture_map) {
        RtTextureMap *tm = tex_map_own(ev, t, owned);
        const void **subs;
        tm->n = sub_map(ev, it, MAP_TEXTURE, &tm->value, &subs, tm->pat.kind == RT_PAT_AVERAGE);
        tm->tex = (const RgTexture *const *)subs;
        return 1;
    }
    if (t->tmap && (it->kind == A_KW || it->kind == A_BLOCK)) {
        RtTextureMap *tm = tex_map_own(ev, t, owned);
        return pattern_mod(ev, c, it, &tm->pat, &tm->xf);
    }
    return 0;
}

/* texture { average texture_map { [w T]... } }: POV-Ray shades every texture and takes the
 * weighted mean. The tracer blends two textures of a map by their weights, so the average
 * becomes a chain of two-entry maps on a constant pattern: node k blends T_k (weight
 * w_k / (w_k + ... + w_n)) with node k+1. */
static double const_pattern_value(void *ctx, V3 p)
{
    (void)p;
    return *(const double *)ctx;
}

static const RgTexture *average_chain(Ev *ev, const RtTextureMap *avg, int k, double rest)
{
    if (k == avg->n - 1) return avg->tex[k];
    double w = avg->value[k];
    RtTextureMap *tm = bld_alloc(ev, sizeof *tm);
    rt_pattern_init(&tm->pat, RT_PAT_CALLBACK);
    tm->pat.noise_generator = RT_NOISE_RANGE_CORRECTED;
    tm->pat.nwaves = 10;
    double *c = bld_alloc(ev, sizeof *c);
    *c = rest != 0.0 ? 1.0 - w / rest : 0.0;    /* weight of entry 0 is 1 - c */
    if (*c >= 1.0) *c = 1.0 - 1e-12;            /* (the wave folds values >= 1.00001) */
    tm->pat.cb = const_pattern_value;
    tm->pat.cb_ctx = c;
    tm->pat.cb_raw = 1;
    static const double vals[2] = { 0.0, 1.0 };
    const RgTexture **subs = bld_alloc(ev, sizeof *subs * 2);
    subs[0] = avg->tex[k];
    subs[1] = average_chain(ev, avg, k + 1, rest - w);
    tm->n = 2;
    tm->value = vals;
    tm->tex = subs;
    RgTexture *node = bld_tex_copy_layer(ev, bld_default_texture(ev));
    node->normal = NULL;
    node->next_layer = NULL;
    node->tmap = tm;
    return node;
}

void bld_texture_pattern_done(Ev *ev, RgTexture *t, int owned, Span at)
{
    if (t->tmap && ((const RtTextureMap *)t->tmap)->pat.kind == RT_PAT_AVERAGE) {
        /* (also when not owned: transforms after the map copied it; the chain is new data) */
        const RtTextureMap *avg = t->tmap;
        if (avg->n == 0) ev_error(ev, at, "texture average needs a texture_map");
        double total = 0.0;
        for (int i = 0; i < avg->n; i++) total += avg->value[i];
        const RgTexture *r = average_chain(ev, avg, 0, total);
        t->tmap = r->tmap;      /* n == 1: the one texture's map (or none) */
        if (!r->tmap) *t = *r;
        return;
    }
    if (!t->tmap || !owned) return;
    RtTextureMap *tm = (RtTextureMap *)t->tmap;
    if (tm->pat.noise_generator == 0) tm->pat.noise_generator = ev->scene->globals.noise_generator;
    if (tm->pat.noise_generator == 0) tm->pat.noise_generator = RT_NOISE_RANGE_CORRECTED;
    tm->pat.nwaves = ev->scene->globals.number_of_waves > 0 ? ev->scene->globals.number_of_waves : 10;
    if (tm->n == 0) ev_error(ev, at, "a texture pattern needs a texture_map or a texture list");
}

/* A texture map moved by t: its pattern and every texture in it. */
const void *bld_pattern_xf_texmap(Ev *ev, const void *tmap, const Xform *t)
{
    const RtTextureMap *om = tmap;
    if (om->pat.uv_mapping) return om;      /* uv_mapping: object transforms do not move it */
    RtTextureMap *tm = bld_alloc(ev, sizeof *tm);
    *tm = *om;
    bld_xf_apply(ev, &tm->xf, t);
    const RgTexture **subs = bld_alloc(ev, sizeof *subs * (size_t)(om->n ? om->n : 1));
    for (int i = 0; i < om->n; i++) subs[i] = bld_xf_texture(ev, om->tex[i], t);
    tm->tex = subs;
    return tm;
}

/* The object-level `uv_mapping` modifier (bld_object.c): POV-Ray 3.7 renders it as
 * `texture { uv_mapping ... }` on every layer (measured byte-identical). */
RgTexture *bld_uv_map_texture(Ev *ev, const RgTexture *t)
{
    Span none = { SRC_NONE, 0, 0 };
    return uv_push_texture(ev, t, none, 0);
}

/* ---- texture maps: the textures see the map's warped point ---------------------------------- */

/* POV-Ray evaluates the textures of a texture_map (or list) at the map pattern's point after
 * its transforms AND warps (tpoint), while the tracer evaluates them at the world point with
 * the transforms applied after the map composed into them. That agrees as long as the map has
 * no warp and no transform given before its entries; otherwise every pattern inside the
 * entries is rewritten to start from the map's point: head transform = the map's, then the
 * map's warps, then its own transform (what it had, minus the transforms composed after the
 * map: `after`), then its own warps. */
typedef struct PushCtx {
    const Xform *head;          /* the map's head transform (NULL: identity) */
    const RtWarp *warps;        /* the map's warps */
    int nwarps;
    Xform inv_after;            /* inverse of the transforms composed into the entries */
} PushCtx;

static Xform *push_head(Ev *ev, const PushCtx *pc)
{
    return pc->head ? bld_xf_dup(ev, pc->head) : NULL;
}

/* the map's warps, then TRANSFORM(own), then the pattern's own warps; own = inv_after ∘ xf */
static void push_pattern(Ev *ev, const PushCtx *pc, RtPattern *pat, const Xform *xf)
{
    Xform own;
    if (xf) xf_compose(&own, xf, &pc->inv_after);
    else own = pc->inv_after;
    int hasown = !xf_is_identity(&own);
    int n = pc->nwarps + hasown + pat->nwarps;
    RtWarp *w = bld_alloc(ev, sizeof *w * (size_t)(n ? n : 1));
    for (int i = 0; i < pc->nwarps; i++) {
        w[i] = pc->warps[i];
        /* the map's classic turbulence is a plain warp for the entries (marble and wood would
         * otherwise take it as their own) */
        if (w[i].kind == RT_WARP_TURB) w[i].kind = RT_WARP_EXTRA_TURB;
    }
    if (hasown) {
        rt_warp_init(&w[pc->nwarps], RT_WARP_TRANSFORM);
        w[pc->nwarps].xf = own;
    }
    if (pat->nwarps) memcpy(w + pc->nwarps + hasown, pat->warps, sizeof *w * (size_t)pat->nwarps);
    pat->warps = w;
    pat->nwarps = n;
}

static const RgPigment *push_pigment(Ev *ev, const PushCtx *pc, const RgPigment *p, int depth)
{
    if (!p || !p->pattern || p->kind == RG_PIG_SOLID || pig_is_uv(p) || depth > 32) return p;
    RgPigment *r = bld_alloc(ev, sizeof *r);
    *r = *p;
    if (p->kind == RG_PIG_IMAGE) {
        const RtImageMap *om = p->pattern;
        RtImageMap *m = bld_alloc(ev, sizeof *m);
        *m = *om;
        atomic_init(&m->tex, NULL);
        RtPattern *wp = bld_alloc(ev, sizeof *wp);
        if (om->warp) *wp = *om->warp;
        else rt_pattern_init(wp, RT_PAT_PLAIN);
        push_pattern(ev, pc, wp, p->xf);
        m->warp = wp;
        r->pattern = m;
        r->xf = push_head(ev, pc);
        return r;
    }
    const RtPigmentPattern *op = p->pattern;
    if (op->pat.kind == RT_PAT_AVERAGE) return p;   /* (its pigments are evaluated at its point) */
    RtPigmentPattern *pp = bld_alloc(ev, sizeof *pp);
    *pp = *op;
    push_pattern(ev, pc, &pp->pat, p->xf);
    if (op->nsub > 0) {     /* map entries carry the same transforms: rewritten the same way */
        const RgPigment **subs = bld_alloc(ev, sizeof *subs * (size_t)op->nsub);
        for (int i = 0; i < op->nsub; i++) subs[i] = push_pigment(ev, pc, op->sub[i], depth + 1);
        pp->sub = subs;
    }
    r->pattern = pp;
    r->xf = push_head(ev, pc);
    return r;
}

static RgNormal *push_normal(Ev *ev, const PushCtx *pc, RgNormal *n)
{
    if (!n || !n->pattern) return n;
    const RtNormalPattern *onp = n->pattern;
    if (onp->pat.uv_mapping || onp->bump_map) return n;
    RgNormal *r = bld_alloc(ev, sizeof *r);
    *r = *n;
    RtNormalPattern *np = bld_alloc(ev, sizeof *np);
    *np = *onp;
    push_pattern(ev, pc, &np->pat, n->xf);      /* (its normal_map entries use its point) */
    r->pattern = np;
    r->xf = push_head(ev, pc);
    return r;
}

static const RgTexture *push_texture(Ev *ev, const PushCtx *pc, const RgTexture *t, int depth)
{
    if (!t || depth > 32) return t;
    RgTexture *r = bld_tex_copy_layer(ev, t);
    if (r->tmap) {
        const RtTextureMap *om = r->tmap;
        if (!om->pat.uv_mapping) {
            RtTextureMap *tm = bld_alloc(ev, sizeof *tm);
            *tm = *om;
            push_pattern(ev, pc, &tm->pat, om->xf);
            tm->xf = push_head(ev, pc);
            const RgTexture **subs = bld_alloc(ev, sizeof *subs * (size_t)(om->n ? om->n : 1));
            for (int i = 0; i < om->n; i++) subs[i] = push_texture(ev, pc, om->tex[i], depth + 1);
            tm->tex = subs;
            r->tmap = tm;
        }
    } else {
        r->pigment = (RgPigment *)push_pigment(ev, pc, r->pigment, 0);
        r->normal = push_normal(ev, pc, r->normal);
    }
    r->next_layer = (RgTexture *)push_texture(ev, pc, t->next_layer, depth + 1);
    return r;
}

void bld_texmap_push_point(Ev *ev, RgTexture *t, const Xform *after)
{
    if (!t->tmap) return;
    const RtTextureMap *om = t->tmap;
    if (om->pat.uv_mapping || om->pat.kind == RT_PAT_AVERAGE || om->n == 0) return;
    int warped = 0;
    for (int i = 0; i < om->pat.nwarps; i++)
        if (om->pat.warps[i].kind != RT_WARP_TRANSFORM) warped = 1;
    /* the head transform beyond what the entries carry: transforms given before the entries */
    Xform before;
    xf_invert(&before, after);
    if (om->xf) xf_compose(&before, om->xf, &before);
    if (!warped && om->pat.nwarps == 0 && xf_is_identity(&before)) return;
    PushCtx pc;
    pc.head = om->xf;
    pc.warps = om->pat.warps;
    pc.nwarps = om->pat.nwarps;
    xf_invert(&pc.inv_after, after);
    RtTextureMap *tm = bld_alloc(ev, sizeof *tm);
    *tm = *om;
    const RgTexture **subs = bld_alloc(ev, sizeof *subs * (size_t)om->n);
    for (int i = 0; i < om->n; i++) subs[i] = push_texture(ev, &pc, om->tex[i], 0);
    tm->tex = subs;
    t->tmap = tm;
}
