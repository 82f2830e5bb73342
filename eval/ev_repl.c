/* ev_repl.c — REPL support in the evaluator: scene snapshots/restore, fragments that print values, .show. */
#include <stdlib.h>
#include <string.h>
#include "eval/evcore.h"
#include "eval/bld.h"

struct EvSnapshot {
    Frame global;           /* frame 0: its own table, its own Sym copies */
    RgScene scene;          /* by value; objects/lights below are private copies */
    RgObject **objects;
    RgLight *lights;
    BldState bld;
    uint32_t *rng;
    int nrng;
    int any_deprecated;
};

static void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) { fprintf(stderr, "prt: out of memory\n"); abort(); }
    return p;
}

/* A copy of a symbol table frame (Sym structs duplicated, values copied deep). */
static void frame_copy(Ev *ev, Frame *dst, const Frame *src)
{
    *dst = *src;
    dst->tab = NULL;
    if (!src->tab) return;
    dst->tab = calloc(src->cap, sizeof(Sym *));
    if (!dst->tab) abort();
    for (uint32_t i = 0; i < src->cap; i++) {
        const Sym *s = src->tab[i];
        if (!s) continue;
        Sym *c = xmalloc(sizeof *c);
        *c = *s;
        ev_value_copy(ev, &c->v, &s->v);
        c->ref = NULL;
        dst->tab[i] = c;
    }
}

static void frame_drop(Frame *f)
{
    if (f->tab) {
        for (uint32_t i = 0; i < f->cap; i++) free(f->tab[i]);
        free(f->tab);
    }
    f->tab = NULL;
    f->cap = f->n = 0;
}

EvSnapshot *ev_snapshot(Ev *ev)
{
    EvCore *core = ev->core;
    EvSnapshot *s = calloc(1, sizeof *s);
    if (!s) abort();
    frame_copy(ev, &s->global, &core->frames[0]);
    s->scene = *ev->scene;
    RgScene *sc = ev->scene;
    s->objects = xmalloc(sizeof *s->objects * (size_t)(sc->nobjects + 1));
    if (sc->nobjects) memcpy(s->objects, sc->objects, sizeof *s->objects * (size_t)sc->nobjects);
    s->lights = xmalloc(sizeof *s->lights * (size_t)(sc->nlights + 1));
    if (sc->nlights) memcpy(s->lights, sc->lights, sizeof *s->lights * (size_t)sc->nlights);
    s->bld = *ev->bld;
    s->nrng = core->nrng;
    s->rng = xmalloc(sizeof *s->rng * (size_t)(core->nrng + 1));
    if (core->nrng) memcpy(s->rng, core->rng, sizeof *s->rng * (size_t)core->nrng);
    s->any_deprecated = core->any_deprecated;
    return s;
}

void ev_snapshot_free(EvSnapshot *s)
{
    if (!s) return;
    frame_drop(&s->global);
    free(s->objects);
    free(s->lights);
    free(s->rng);
    free(s);
}

/* Capacity the builders' append (doubling from 4) assumes for an array of n elements. */
static size_t cap_for(int n)
{
    size_t c = 4;
    while (c < (size_t)n) c *= 2;
    return c;
}

void ev_restore(Ev *ev, EvSnapshot *s)
{
    EvCore *core = ev->core;
    /* leave any half-done evaluation: frames, trail, depths */
    evs_truncate(ev, 1);
    diag_truncate_trail(ev->diag, 0);
    core->macro_depth = 0;
    core->fn_depth = 0;
    core->vdepth = 0;
    core->breaking = 0;
    core->trail_base = 0;
    ev->on_error = NULL;

    frame_drop(&core->frames[0]);
    core->frames[0] = s->global;          /* the snapshot's table moves in */
    s->global.tab = NULL;

    RgScene *sc = ev->scene;
    void *arena = sc->arena;
    *sc = s->scene;
    sc->arena = arena;
    /* fresh arrays: the fragment may have appended into the old ones' spare room */
    sc->objects = NULL;
    sc->lights = NULL;
    if (s->scene.nobjects) {
        sc->objects = arena_alloc(ev->arena, sizeof *sc->objects * cap_for(s->scene.nobjects));
        memcpy(sc->objects, s->objects, sizeof *sc->objects * (size_t)s->scene.nobjects);
    }
    if (s->scene.nlights) {
        sc->lights = arena_alloc(ev->arena, sizeof *sc->lights * cap_for(s->scene.nlights));
        memcpy(sc->lights, s->lights, sizeof *sc->lights * (size_t)s->scene.nlights);
    }
    *ev->bld = s->bld;
    if (s->nrng <= core->caprng) {
        if (s->nrng) memcpy(core->rng, s->rng, sizeof *s->rng * (size_t)s->nrng);
        core->nrng = s->nrng;
    }
    core->any_deprecated = s->any_deprecated;
    ev_snapshot_free(s);
}

int ev_item_is_expr(const Ast *item)
{
    return ev_is_expr(item);
}

int ev_run_fragment(Ev *ev, const Ast *list, FILE *out, int *nvalues, int *nother)
{
    return ev_run_items(ev, list, out, nvalues, nother);
}

static void print_loc(Ev *ev, FILE *out, Span sp)
{
    const SrcFile *f = sp.file != SRC_NONE ? src_get(ev->src, sp.file) : NULL;
    if (!f) { fputs("(built in)", out); return; }
    int line, col;
    src_linecol(ev->src, sp.file, sp.beg, &line, &col);
    fprintf(out, "%s:%d:%d", f->path, line, col);
}

int ev_show(Ev *ev, const char *name, FILE *out)
{
    Value *v = ev_lookup(ev, name);
    if (!v) return -1;
    fprintf(out, "%s = ", name);
    switch (v->kind) {
    case V_OBJECT:
        if (v->u.obj) {
            const RgObject *o = v->u.obj;
            fprintf(out, "object { %s", rg_kind_name(o->kind));
            if (o->nkids) fprintf(out, " of %d", o->nkids);
            fputs(" }, made at ", out);
            print_loc(ev, out, o->span);
        } else fputs("object", out);
        break;
    case V_LIGHT:
        fputs("light_source {...}, made at ", out);
        print_loc(ev, out, ((const RgLight *)v->u.p)->span);
        break;
    case V_MACRO:
        ev_value_print(out, v);
        if (v->u.macro) { fputs(", defined at ", out); print_loc(ev, out, v->u.macro->span); }
        break;
    case V_FUNCTION:
        fputs("function", out);
        if (v->u.fn && v->u.fn->node) { fputs(", defined at ", out); print_loc(ev, out, v->u.fn->node->span); }
        break;
    case V_BUILDER:
        ev_value_print(out, v);
        if (v->u.p) { fputs(", at ", out); print_loc(ev, out, ((const Ast *)v->u.p)->span); }
        break;
    default:
        ev_value_print(out, v);
        break;
    }
    fprintf(out, "  (%s)\n", ev_kind_name(v->kind));
    return 0;
}

int ev_is_macro_name(Ev *ev, const char *name)
{
    Value *v = ev_lookup(ev, name);
    return v && v->kind == V_MACRO;
}
