/* macro.c — macro calls: argument binding (by reference for bare identifiers), frames, values. */
#include <string.h>
#include <stdio.h>
#include "eval/evcore.h"

/* Evaluates the arguments in the caller's scope, then opens the macro's frame. */
void ev_macro_enter(Ev *ev, const Ast *call, const Ast *m)
{
    EvCore *core = ev->core;
    int np = m->op;
    ev_check_cancel(ev, call->span);
    if ((int)call->nkids != np)
        ev_error(ev, call->span, "macro '%s' takes %d argument%s, not %u", m->str, np,
                 np == 1 ? "" : "s", call->nkids);
    if (core->macro_depth >= EV_MACRO_DEPTH_MAX) {
        ev_trim_trail(ev);
        ev_error(ev, call->span, "macro recursion too deep (more than %d nested calls)",
                 EV_MACRO_DEPTH_MAX);
    }
    Value vals[np > 0 ? np : 1];
    Value *refs[np > 0 ? np : 1];
    for (int i = 0; i < np; i++) {
        const Ast *a = call->kids[i];
        refs[i] = NULL;
        if (a->kind == A_IDENT) {               /* a bare identifier: by reference */
            Value *v = ev_lookup(ev, a->str);
            Sym *s = evs_find(ev, a->str);
            if (v && s && (s->ref == v || &s->v == v)) { refs[i] = v; continue; }
            if (!v)
                ev_error(ev, a->span, "cannot pass the undefined identifier '%s' to macro '%s' "
                         "(declare it first)", a->str, m->str);
        } else if (a->kind == A_INDEX) {        /* an array element: by reference too */
            const Ast *b = a;
            while (b->kind == A_INDEX) b = b->kids[0];
            if (b->kind == A_IDENT) {
                Value tmp;
                Value *slot = ev_index_slot(ev, a, &tmp);
                if (slot != &tmp) { refs[i] = slot; continue; }
            }
        }
        if (a->kind == A_BLOCK) bld_block_value(ev, a, &vals[i]);
        else ev_eval(ev, a, &vals[i]);
    }
    evs_push(ev, FR_MACRO);
    Frame *f = &core->frames[core->nframes - 1];
    for (int i = 0; i < np; i++) {
        Sym *s = evs_define(ev, f, m->kids[i]->str);
        if (refs[i]) s->ref = refs[i];
        else ev_value_copy(ev, &s->v, &vals[i]);
    }
    char text[160];
    snprintf(text, sizeof text, "in macro '%s' called from here", m->str);
    diag_push_trail(ev->diag, call->span, text);
    core->macro_depth++;
}

void ev_macro_leave(Ev *ev)
{
    evs_pop(ev);
    diag_pop_trail(ev->diag);
    ev->core->macro_depth--;
}

/* A macro called inside an expression: its body must produce exactly one value. */
void ev_macro_value(Ev *ev, const Ast *call, const Ast *m, Value *out)
{
    ev_macro_enter(ev, call, m);
    const Ast *body = m->kids[m->op];
    EvCursor *c = ev_vcursor_get(ev);
    c->block = body ? body->span : call->span;
    c->last = call->span;
    ev_cursor_push(ev, c, body ? (const Ast *const *)body->kids : NULL, body ? body->nkids : 0,
                   LV_MACRO, call, 1);
    char what[160];
    snprintf(what, sizeof what, "macro '%s'", m->str);
    int n = ev_cursor_one_value(ev, c, call->span, what, out);
    ev_vcursor_put(ev);
    ev_macro_leave(ev);
    if (n == 0) ev_error(ev, call->span, "%s used as a value produces no value", what);
}
