/* bld_tiles.c — texture { tiles { TEXTURE... tile2 TEXTURE... } }: a checker of two textures. */
#include "eval/bld.h"
#include "render/pattern.h"

/* TEXTURE... : texture blocks or identifiers, each layered over the ones before (POV-Ray's
 * Link_Textures); NULL when there is none. */
static const RgTexture *tile_textures(Ev *ev, EvCursor *c)
{
    RgTexture *top = NULL;
    const Ast *q;
    Value v;
    while ((q = ev_peek(ev, c))) {
        RgTexture *t;
        if (q->kind == A_BLOCK && q->op == K_texture) {
            ev_next(ev, c);
            t = bld_texture(ev, q);
        } else if (bld_peek_value_of(ev, c, V_TEXTURE, &v)) {
            t = bld_tex_copy_chain(ev, v.u.tex);
        } else {
            break;
        }
        if (top) {
            if (t->tmap || top->tmap)
                ev_error(ev, c->last, "cannot layer a patterned texture in tiles");
            RgTexture *last = t;
            while (last->next_layer) last = last->next_layer;
            last->next_layer = top;
        }
        top = t;
    }
    return top;
}

/* POV-Ray builds tiles as a texture checker whose entry 1 is the first tile and entry 0 the
 * tile2 one. */
void bld_tiles(Ev *ev, const Ast *block, RgTexture *t)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const RgTexture *first = tile_textures(ev, &c);
    if (!first)
        ev_error(ev, block->span, "tiles needs a texture first (tiles { texture {...} tile2 texture {...} })");
    const Ast *it = ev_next(ev, &c);
    if (!it || it->kind != A_KW || it->op != K_tile2)
        ev_error(ev, it ? it->span : c.block, "expected tile2 and the second texture in tiles");
    Span t2 = it->span;
    const RgTexture *second = tile_textures(ev, &c);
    if (!second)                        /* POV-Ray 3.7 crashes on this (measured) */
        ev_error(ev, t2, "tiles needs a texture after tile2");
    if ((it = ev_next(ev, &c)))
        bld_unexpected(ev, it, "tiles");
    RtTextureMap *tm = bld_alloc(ev, sizeof *tm);
    rt_pattern_init(&tm->pat, RT_PAT_CHECKER);
    tm->pat.noise_generator = 0;        /* bld_texture_pattern_done fills it in */
    static const double vals[2] = { 0.0, 1.0 };
    const RgTexture **subs = bld_alloc(ev, sizeof *subs * 2);
    subs[0] = second;
    subs[1] = first;
    tm->n = 2;
    tm->value = vals;
    tm->tex = subs;
    RgTexture *d = bld_default_texture(ev);
    t->pigment = d->pigment;            /* unused by the tracer; keeps the fields non-NULL */
    t->normal = NULL;
    t->finish = d->finish;
    t->next_layer = NULL;
    t->tmap = tm;
}
