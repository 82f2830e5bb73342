/* cursor.c — item cursors: walk block items, running directives and expanding macro calls in place. */
#include <string.h>
#include <stdlib.h>
#include <math.h>
#include "eval/evcore.h"

/* When lv[] is full, its outer half moves to a heap block (a stack of them per cursor) and
 * comes back when the cursor has run out of inner levels: recursion depth is then bounded by
 * the macro depth limit, not by EV_CURSOR_DEPTH. */
#define SPILL_N (EV_CURSOR_DEPTH / 2)
#define LV_SIZE sizeof(((EvCursor *)0)->lv[0])
#define SPILL_MAX_BLOCKS 256

typedef struct EvSpill {
    struct EvSpill *prev;       /* next outer block of the same cursor */
    struct EvSpill *next_all;   /* EvCore.spill_all chain */
    int nblocks;                /* blocks in this cursor's stack, this one included */
    unsigned char lv[SPILL_N * LV_SIZE];
} EvSpill;

static void spill(Ev *ev, EvCursor *c)
{
    EvCore *core = ev->core;
    EvSpill *prev = c->spill;
    if (prev && prev->nblocks >= SPILL_MAX_BLOCKS) {
        ev_trim_trail(ev);
        ev_error(ev, c->block, "directives, includes and macro calls nested too deeply "
                 "(more than %d levels)", SPILL_MAX_BLOCKS * SPILL_N);
    }
    EvSpill *b = core->spill_free;
    if (b) core->spill_free = b->prev;
    else {
        b = malloc(sizeof *b);
        if (!b) abort();
        b->next_all = core->spill_all;
        core->spill_all = b;
    }
    memcpy(b->lv, &c->lv[0], SPILL_N * LV_SIZE);
    memmove(&c->lv[0], &c->lv[SPILL_N], (size_t)(c->depth - SPILL_N) * LV_SIZE);
    c->depth -= SPILL_N;
    b->prev = prev;
    b->nblocks = prev ? prev->nblocks + 1 : 1;
    c->spill = b;
}

/* c->depth == 0 and levels were spilled: bring the innermost block back. */
static void unspill(Ev *ev, EvCursor *c)
{
    EvSpill *b = c->spill;
    memcpy(&c->lv[0], b->lv, SPILL_N * LV_SIZE);
    c->depth = SPILL_N;
    c->spill = b->prev;
    b->prev = ev->core->spill_free;
    ev->core->spill_free = b;
}

void ev_spill_free_all(Ev *ev)
{
    for (EvSpill *b = ev->core->spill_all, *n; b; b = n) {
        n = b->next_all;
        free(b);
    }
    ev->core->spill_all = ev->core->spill_free = NULL;
}

int ev_cursor_has_level(const EvCursor *c, int mask)
{
    for (int i = c->depth - 1; i >= 0; i--) {
        if (c->lv[i].kind == LV_INCLUDE) return 0;
        if (mask & (1 << c->lv[i].kind)) return 1;
    }
    size_t off = (size_t)((const char *)&c->lv[0].kind - (const char *)&c->lv[0]);
    for (const EvSpill *b = c->spill; b; b = b->prev)
        for (int i = SPILL_N - 1; i >= 0; i--) {
            int kind;
            memcpy(&kind, b->lv + (size_t)i * LV_SIZE + off, sizeof kind);
            if (kind == LV_INCLUDE) return 0;
            if (mask & (1 << kind)) return 1;
        }
    return 0;
}

void ev_cursor_push(Ev *ev, EvCursor *c, const Ast *const *items, uint32_t n, int kind,
                    const Ast *node, int aux)
{
    /* tail position: an exhausted plain list below is dropped first */
    while (c->depth > 0 && c->lv[c->depth - 1].kind == LV_LIST &&
           c->lv[c->depth - 1].i >= c->lv[c->depth - 1].n)
        c->depth--;
    if (c->depth >= EV_CURSOR_DEPTH) spill(ev, c);
    c->lv[c->depth].items = items;
    c->lv[c->depth].n = n;
    c->lv[c->depth].i = 0;
    c->lv[c->depth].kind = kind;
    c->lv[c->depth].node = node;
    c->lv[c->depth].aux = aux;
    c->depth++;
}

void ev_cursor_start(EvCursor *c, Span block)
{
    c->depth = 0;
    c->spill = NULL;
    c->block = block;
    c->last = (Span){block.file, block.beg, block.beg};
}

void ev_cursor_init(Ev *ev, EvCursor *c, const Ast *b)
{
    ev_cursor_start(c, b->span);
    ev_cursor_push(ev, c, (const Ast *const *)b->kids, b->nkids, LV_LIST, NULL, 0);
}

static void include_leave(Ev *ev)
{
    evs_pop(ev);
    diag_pop_trail(ev->diag);
}

/* The level on top has run out (or a #break unwinds it): loop again, fall through or pop. */
static void level_end(Ev *ev, EvCursor *c)
{
    EvCore *core = ev->core;
    int top = c->depth - 1;
#define L (&c->lv[top])
    switch (L->kind) {
    case LV_WHILE:
        if (core->breaking) { core->breaking = 0; c->depth--; return; }
        ev_check_cancel(ev, L->node->span);
        if (ev_bool(ev, L->node->kids[0])) { L->i = 0; return; }
        c->depth--;
        return;
    case LV_FOR: {
        if (core->breaking) { core->breaking = 0; c->depth--; return; }
        ev_check_cancel(ev, L->node->span);
        const Ast *n = L->node;
        Value *v = ev_lookup(ev, n->str);
        if (!v || v->kind != V_FLOAT)
            ev_error(ev, n->span, "#for loop variable '%s' is no longer a float", n->str);
        double to = ev_float(ev, n->kids[1]);
        double step = n->kids[2] ? ev_float(ev, n->kids[2]) : 1.0;
        Value nv;
        ev_set_float(&nv, v->u.f + step);
        ev_declare(ev, n->str, &nv, 1);
        if (step > 0 ? nv.u.f <= to : nv.u.f >= to) { L->i = 0; return; }
        c->depth--;
        return;
    }
    case LV_SWITCH: {
        if (core->breaking) { core->breaking = 0; c->depth--; return; }
        const Ast *sw = L->node;
        uint32_t k = (uint32_t)L->aux + 1;   /* fall through into the next clause's body */
        if (k >= sw->nkids) { c->depth--; return; }
        const Ast *cl = sw->kids[k];
        const Ast *body = cl->op == 0 ? cl->kids[1] : cl->op == 1 ? cl->kids[2] : cl->kids[0];
        L->items = body ? (const Ast *const *)body->kids : NULL;
        L->n = body ? body->nkids : 0;
        L->i = 0;
        L->aux = (int)k;
        return;
    }
    case LV_MACRO:
        core->breaking = 0;
        c->depth--;
        if (!L->aux) ev_macro_leave(ev);
        return;
    case LV_INCLUDE:
        core->breaking = 0;
        c->depth--;
        include_leave(ev);
        return;
    default:
        c->depth--;
        return;
    }
#undef L
}

const Ast *ev_next(Ev *ev, EvCursor *c)
{
    EvCore *core = ev->core;
    for (;;) {
        if (c->depth == 0) {
            if (c->spill) { unspill(ev, c); continue; }
            core->breaking = 0;
            return NULL;
        }
        int top = c->depth - 1;
        if (core->breaking || c->lv[top].i >= c->lv[top].n) { level_end(ev, c); continue; }
        const Ast *it = c->lv[top].items[c->lv[top].i++];
        if (!it) continue;
        switch (it->kind) {
        case A_SEMI: continue;
        case A_DECLARE: case A_UNDEF: case A_IF: case A_IFDEF: case A_WHILE: case A_FOR:
        case A_SWITCH: case A_CASE: case A_BREAK: case A_MACRO: case A_INCLUDE: case A_VERSION:
        case A_MESSAGE: case A_DEFAULT: case A_DIRECTIVE:
            ev_directive(ev, c, it);
            continue;
        case A_CALL:
            if (it->str) {
                Value *v = ev_lookup(ev, it->str);
                if (v && v->kind == V_MACRO) {
                    const Ast *m = v->u.macro;
                    ev_macro_enter(ev, it, m);
                    const Ast *body = m->kids[m->op];
                    ev_cursor_push(ev, c, body ? (const Ast *const *)body->kids : NULL,
                                   body ? body->nkids : 0, LV_MACRO, it, 0);
                    continue;
                }
            }
            break;
        default:
            break;
        }
        c->last = it->span;
        return it;
    }
}

const Ast *ev_peek(Ev *ev, EvCursor *c)
{
    const Ast *it = ev_next(ev, c);
    if (it) c->lv[c->depth - 1].i--;
    return it;
}

static Span end_span(EvCursor *c)
{
    Span s = c->block;
    if (s.end > s.beg) s.beg = s.end - 1;
    return s;
}

static const Ast *need_expr(Ev *ev, EvCursor *c, const char *what)
{
    const Ast *it = ev_next(ev, c);
    if (!it) ev_error(ev, end_span(c), "expected %s before the end of the block", what);
    if (!ev_is_expr(it)) {
        if (it->kind == A_KW || it->kind == A_BLOCK)
            ev_error(ev, it->span, "expected %s, not '%s'", what, kw_name((KwId)it->op));
        ev_error(ev, it->span, "expected %s", what);
    }
    return it;
}

double ev_next_float(Ev *ev, EvCursor *c)
{
    const Ast *it = need_expr(ev, c, "a float");
    return ev_float(ev, it);
}

V3 ev_next_vector(Ev *ev, EvCursor *c)
{
    const Ast *it = need_expr(ev, c, "a vector");
    return ev_vector(ev, it);
}

static int tail_index(int kw)
{
    switch (kw) {
    case K_red: return 0;
    case K_green: return 1;
    case K_blue: return 2;
    case K_filter: return 3;
    case K_transmit: return 4;
    default: return -1;
    }
}

static void to_color5(Ev *ev, Span at, Value *v, int float_all)
{
    if (v->kind == V_COLOR) return;
    if (v->kind == V_FLOAT && float_all) {
        double f = v->u.f;
        v->kind = V_COLOR; v->n = 5;
        for (int i = 0; i < 5; i++) v->u.v[i] = f;
        return;
    }
    RgColor col = ev_value_to_color(ev, at, v);
    v->kind = V_COLOR; v->n = 5;
    v->u.v[0] = col.r; v->u.v[1] = col.g; v->u.v[2] = col.b; v->u.v[3] = col.f; v->u.v[4] = col.t;
}

/* `red 1 green 0.5 filter 0.2 ...` after a colour */
static void color_tail(Ev *ev, EvCursor *c, Value *v)
{
    for (;;) {
        const Ast *p = ev_peek(ev, c);
        if (!p || p->kind != A_KW) return;
        int idx = tail_index(p->op);
        if (idx < 0) return;
        ev_next(ev, c);
        double f = ev_next_float(ev, c);
        to_color5(ev, p->span, v, 0);
        v->u.v[idx] = f;
    }
}

/* A colour written with component keywords only (`blue 0.4 filter 0.2`), whose first keyword
 * item `kw` has already been taken from the cursor: black with those components set. */
static void color_from_components(Ev *ev, EvCursor *c, const Ast *kw, Value *v)
{
    v->kind = V_COLOR; v->n = 5;
    memset(v->u.v, 0, sizeof v->u.v);
    v->u.v[tail_index(kw->op)] = ev_next_float(ev, c);
    color_tail(ev, c, v);
}

/* After A_KW color/colour: an optional colour expression, then component keywords. */
static void color_kw(Ev *ev, EvCursor *c, Value *v)
{
    const Ast *p = ev_peek(ev, c);
    if (p && ev_is_expr(p)) {
        ev_next(ev, c);
        ev_eval(ev, p, v);
        to_color5(ev, p->span, v, 1);
    } else {
        v->kind = V_COLOR; v->n = 5;
        memset(v->u.v, 0, sizeof v->u.v);
    }
    color_tail(ev, c, v);
}

RgColor ev_next_color(Ev *ev, EvCursor *c)
{
    Value v;
    const Ast *it = ev_next(ev, c);
    if (!it) ev_error(ev, end_span(c), "expected a color before the end of the block");
    if (it->kind == A_KW && (it->op == K_color || it->op == K_colour)) color_kw(ev, c, &v);
    else if (it->kind == A_KW && tail_index(it->op) >= 0) color_from_components(ev, c, it, &v);
    else if (ev_is_expr(it)) {
        ev_eval(ev, it, &v);
        if (v.kind != V_FLOAT && v.kind != V_VECTOR && v.kind != V_COLOR)
            ev_error(ev, it->span, "expected a color, not %s", ev_value_desc(&v));
        color_tail(ev, c, &v);
    } else if (it->kind == A_KW || it->kind == A_BLOCK) {
        ev_error(ev, it->span, "expected a color, not '%s'", kw_name((KwId)it->op));
    } else {
        ev_error(ev, it->span, "expected a color");
    }
    return ev_value_to_color(ev, it->span, &v);
}

void ev_next_value(Ev *ev, EvCursor *c, Value *out)
{
    const Ast *it = ev_next(ev, c);
    if (!it) ev_error(ev, end_span(c), "expected a value before the end of the block");
    if (it->kind == A_BLOCK) { bld_block_value(ev, it, out); return; }
    if (it->kind == A_KW && (it->op == K_color || it->op == K_colour)) { color_kw(ev, c, out); return; }
    if (it->kind == A_KW && tail_index(it->op) >= 0) { color_from_components(ev, c, it, out); return; }
    if (it->kind == A_KW)
        ev_error(ev, it->span, "expected a value, not '%s'", kw_name((KwId)it->op));
    if (!ev_is_expr(it)) ev_error(ev, it->span, "expected a value");
    ev_eval(ev, it, out);
    if (out->kind == V_COLOR) color_tail(ev, c, out);
}

int ev_cursor_one_value(Ev *ev, EvCursor *c, Span at, const char *what, Value *out)
{
    int count = 0;
    Value v;
    v.kind = V_NONE;
    while (ev_peek(ev, c)) {
        if (count == 1)
            ev_error(ev, at, "%s used as a value produces more than one value", what);
        ev_next_value(ev, c, &v);
        count++;
    }
    *out = v;
    return count;
}

EvCursor *ev_vcursor_get(Ev *ev)
{
    EvCore *core = ev->core;
    if (core->vdepth == core->nvcur) {
        int n = core->nvcur ? core->nvcur * 2 : 16;
        EvCursor **nv = realloc(core->vcur, sizeof(EvCursor *) * (size_t)n);
        if (!nv) abort();
        for (int i = core->nvcur; i < n; i++) nv[i] = NULL;
        core->vcur = nv;
        core->nvcur = n;
    }
    EvCursor **slot = &core->vcur[core->vdepth];
    if (!*slot && !(*slot = malloc(sizeof(EvCursor)))) abort();
    core->vdepth++;
    (*slot)->depth = 0;
    (*slot)->spill = NULL;
    return *slot;
}

void ev_vcursor_put(Ev *ev)
{
    if (ev->core->vdepth > 0) ev->core->vdepth--;
}
