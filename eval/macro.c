/* macro.c — macro calls: argument binding (by reference for bare identifiers), frames, values. */
#include <string.h>
#include <stdio.h>
#include "eval/evcore.h"

static int is_number(const Value *v)
{
    return v->kind == V_FLOAT || v->kind == V_VECTOR || v->kind == V_COLOR;
}

/* Commas between macro arguments are optional, and POV-Ray ends an argument at a value that is
 * not a number: `M(Obj -y, 0)` passes Obj and -y, where the parser made one `Obj - y` of them.
 * When a call is short of arguments, an `A +/- B` argument whose A is an object (texture, ...) is
 * split so: A's value goes to *left, B's (negated for '-') to *right. Returns 1 if it split. */
static int split_arg(Ev *ev, const Ast *a, Value *left, Value *right)
{
    if (a->kind != A_BINARY || (a->op != '+' && a->op != '-')) return 0;
    const Ast *l = a->kids[0];
    if (l->kind != A_CALL && l->kind != A_IDENT && l->kind != A_BLOCK) return 0;
    if (l->kind == A_BLOCK) bld_block_value(ev, l, left);
    else ev_eval(ev, l, left);
    if (is_number(left)) return 0;
    ev_eval(ev, a->kids[1], right);
    if (a->op == '-') {
        if (right->kind == V_FLOAT) right->u.f = -right->u.f;
        else if (right->kind == V_VECTOR || right->kind == V_COLOR)
            for (int k = 0; k < (right->kind == V_COLOR ? 5 : right->n); k++)
                right->u.v[k] = -right->u.v[k];
        else
            ev_error(ev, a->kids[1]->span, "cannot negate %s", ev_value_desc(right));
    }
    return 1;
}

static _Noreturn void arity_error(Ev *ev, const Ast *call, const Ast *m, unsigned n)
{
    int np = m->op;
    ev_error(ev, call->span, "macro '%s' takes %d argument%s, not %u", m->str, np,
             np == 1 ? "" : "s", n);
}

/* Evaluates the arguments in the caller's scope, then opens the macro's frame. */
void ev_macro_enter(Ev *ev, const Ast *call, const Ast *m)
{
    EvCore *core = ev->core;
    int np = m->op;
    ev_check_cancel(ev, call->span);
    if ((int)call->nkids > np) arity_error(ev, call, m, call->nkids);
    int missing = np - (int)call->nkids;   /* > 0: some `Obj -y` argument may hold two */
    if (missing > 0) {
        int cand = 0;
        for (uint32_t i = 0; i < call->nkids; i++) {
            const Ast *a = call->kids[i];
            if (a->kind == A_BINARY && (a->op == '+' || a->op == '-') &&
                (a->kids[0]->kind == A_CALL || a->kids[0]->kind == A_IDENT ||
                 a->kids[0]->kind == A_BLOCK))
                cand++;
        }
        if (cand < missing) arity_error(ev, call, m, call->nkids);
    }
    if (core->macro_depth >= EV_MACRO_DEPTH_MAX) {
        ev_trim_trail(ev);
        ev_error(ev, call->span, "macro recursion too deep (more than %d nested calls)",
                 EV_MACRO_DEPTH_MAX);
    }
    Value vals[np > 0 ? np : 1];
    Value *refs[np > 0 ? np : 1];
    for (int i = 0, k = 0; i < np; i++, k++) {
        if (k >= (int)call->nkids) arity_error(ev, call, m, call->nkids);
        const Ast *a = call->kids[k];
        refs[i] = NULL;
        if (missing > 0 && i + 1 < np && split_arg(ev, a, &vals[i], &vals[i + 1])) {
            refs[++i] = NULL;
            missing--;
            continue;
        }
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
