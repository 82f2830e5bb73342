/* bld_fog.c — the fog builder: fog { } blocks (top level and #declare'd) into the scene's RgFog list, POV-Ray 3.7's Parse_Fog rules. */
#include <string.h>
#include "eval/bld.h"
#include "render/fog.h"
#include "render/accel.h"

static void fog_defaults(struct RgFog *f)
{
    memset(f, 0, sizeof *f);
    f->type = RG_FOG_CONSTANT;
    f->up = v3(0, 1, 0);
    rt_turb_default(&f->turb);
    f->turb_depth = 0.5;
}

/* The turbulence keywords switch turbulence on with POV-Ray's TURB defaults. */
static RtTurb *turb(struct RgFog *f)
{
    f->turb_on = 1;
    return &f->turb;
}

static void fog_items(Ev *ev, const Ast *block, struct RgFog *f, int depth)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const Ast *base = bld_inherited_block(ev, &c, K_fog, depth);     /* fog { FOG_IDENT ... } */
    if (base)
        fog_items(ev, base, f, depth + 1);
    const Ast *it;
    Xform xf;
    while ((it = ev_peek(ev, &c))) {
        if (ev_is_expr(it)) {
            Value v;
            ev_eval(ev, it, &v);
            if (v.kind == V_FLOAT) {                        /* POV-Ray's old form */
                ev_next(ev, &c);
                ev_warning(ev, it->span, "should use the distance keyword");
                f->distance = v.u.f;
                continue;
            }
        }
        if (bld_color_item(ev, it)) {
            f->color = bld_next_color(ev, &c);
            continue;
        }
        it = ev_next(ev, &c);
        if (it->kind == A_KW && it->op == K_translate) {
            (void)ev_next_vector(ev, &c);
            ev_warning(ev, it->span, "a fog's up vector can't be translated: translate ignored");
            continue;
        }
        if (bld_xform_item(ev, &c, it, &xf)) {     /* rotate, scale, matrix, transform: up only */
            f->up = xf_dir(&xf, f->up);
            continue;
        }
        if (it->kind != A_KW) bld_unexpected(ev, it, "fog");
        switch (it->op) {
        case K_distance: f->distance = ev_next_float(ev, &c); break;
        case K_fog_type: {
            double t = ev_next_float(ev, &c);
            f->type = (int)t;
            if (f->type < RG_FOG_CONSTANT || f->type > RG_FOG_GROUND)
                ev_warning(ev, c.last, "unknown fog_type %g (1 constant, 2 ground): rendered as constant fog", t);
            break;
        }
        case K_fog_alt: f->alt = ev_next_float(ev, &c); break;
        case K_fog_offset: f->offset = ev_next_float(ev, &c); break;
        case K_turb_depth: f->turb_depth = ev_next_float(ev, &c); break;
        case K_up: f->up = ev_next_vector(ev, &c); break;
        case K_turbulence: turb(f)->turbulence = ev_next_vector(ev, &c); break;
        case K_octaves: {
            int n = (int)ev_next_float(ev, &c);
            turb(f)->octaves = n < 1 ? 1 : n > 10 ? 10 : n;
            break;
        }
        case K_omega: turb(f)->omega = ev_next_float(ev, &c); break;
        case K_lambda: turb(f)->lambda = ev_next_float(ev, &c); break;
        default: bld_unexpected(ev, it, "fog");
        }
    }
}

void bld_fog(Ev *ev, const Ast *block)
{
    struct RgFog *f = bld_alloc(ev, sizeof *f);
    fog_defaults(f);
    fog_items(ev, block, f, 0);
    if (f->distance < 0.0)
        ev_error(ev, block->span, "fog distance %g is negative: it must be greater than 0", f->distance);
    if (f->distance == 0.0)
        ev_warning(ev, block->span, "fog without a distance has no effect");
    if (f->type == RG_FOG_GROUND && f->alt == 0.0 && f->distance != 0.0)
        ev_warning(ev, block->span, "ground fog without fog_alt (0): no fog above fog_offset");
    double len = v3_len(f->up);
    if (len == 0.0)
        ev_error(ev, block->span, "fog up vector is <0, 0, 0>: it must have a direction");
    f->up = v3_scale(f->up, 1.0 / len);
    RgScene *s = ev->scene;
    const struct RgFog **nf = bld_alloc(ev, sizeof *nf * (size_t)(s->nfogs + 1));
    for (int i = 0; i < s->nfogs; i++) nf[i] = s->fogs[i];
    nf[s->nfogs++] = f;
    s->fogs = nf;
}

