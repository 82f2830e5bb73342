/* func.c — user `function` values: making them from A_FUNCTION (compiled at once) and calling them. */
#include <string.h>
#include "eval/evcore.h"
#include "render/fnvm.h"
#include "render/xform.h"

#define EV_FN_DEPTH_MAX 1000

static int has_name(const char *const *names, int n, const char *s)
{
    for (int i = 0; i < n; i++)
        if (!strcmp(names[i], s)) return 1;
    return 0;
}

/* Collects the free identifiers of the body that are defined now. */
static void collect(Ev *ev, EvFunc *fn, const Ast *e, const char ***names, Value **vals,
                    int *n, int *cap)
{
    if (!e) return;
    const char *nm = NULL;
    if (e->kind == A_IDENT || (e->kind == A_CALL && e->str)) nm = e->str;
    if (nm && !has_name(fn->params, fn->nparams, nm) && !has_name(*names, *n, nm)) {
        Value *v = ev_lookup(ev, nm);
        if (v && v->kind != V_MACRO) {
            if (*n == *cap) {
                int nc = *cap ? *cap * 2 : 8;
                const char **nn = arena_alloc(ev->arena, sizeof(char *) * (size_t)nc);
                Value *nv = arena_alloc(ev->arena, sizeof(Value) * (size_t)nc);
                if (*n) {
                    memcpy(nn, *names, sizeof(char *) * (size_t)*n);
                    memcpy(nv, *vals, sizeof(Value) * (size_t)*n);
                }
                *names = nn;
                *vals = nv;
                *cap = nc;
            }
            (*names)[*n] = nm;
            ev_value_copy(ev, &(*vals)[*n], v);
            (*n)++;
        }
    }
    if (e->kind == A_BLOCK || e->kind == A_FUNCTION) return;
    for (uint32_t i = 0; i < e->nkids; i++) collect(ev, fn, e->kids[i], names, vals, n, cap);
}

static void capture(Ev *ev, EvFunc *fn)
{
    const char **names = NULL;
    Value *vals = NULL;
    int n = 0, cap = 0;
    if (fn->expr) collect(ev, fn, fn->expr, &names, &vals, &n, &cap);
    fn->ncaptured = n;
    fn->captured = vals;
    fn->names = arena_alloc(ev->arena, sizeof(char *) * (size_t)(fn->nparams + n + 1));
    for (int i = 0; i < fn->nparams; i++) fn->names[i] = fn->params[i];
    for (int i = 0; i < n; i++) fn->names[fn->nparams + i] = names[i];
}

void ev_make_function(Ev *ev, const Ast *node, Value *out)
{
    EvFunc *fn = arena_alloc(ev->arena, sizeof *fn);
    int declared = node->op;
    fn->node = node;
    fn->internal = -1;
    if (declared < 0) {
        static const char *const xyz[3] = {"x", "y", "z"};
        fn->nparams = 3;
        fn->params = arena_alloc(ev->arena, sizeof(char *) * 3);
        for (int i = 0; i < 3; i++) fn->params[i] = xyz[i];
    } else {
        fn->nparams = declared;
        fn->params = arena_alloc(ev->arena, sizeof(char *) * (size_t)(declared ? declared : 1));
        for (int i = 0; i < declared; i++) {
            const Ast *p = node->kids[i];
            fn->params[i] = p->kind == A_IDENT ? p->str
                          : p->kind == A_CONST ? kw_name((KwId)p->op) : "?";
        }
    }
    /* op -1: `function { body }`; op -2: `function W, H { body }` (image-sized pattern) */
    const Ast *body = node->kids[declared == -2 ? 2 : declared < 0 ? 0 : declared];
    const Ast *e = NULL;
    if (body && body->kind == A_LIST) {
        if (body->nkids == 1) e = body->kids[0];
    } else {
        e = body;
    }
    if (e && ev_is_expr(e)) {
        fn->expr = e;
        if (e->kind == A_CALL && !e->str && e->op == K_internal && e->nkids == 1 &&
            e->kids[0]->kind == A_NUM)
            fn->internal = (int)e->kids[0]->num;
    } else if (!(e && e->kind == A_BLOCK)) {
        ev_error(ev, body ? body->span : node->span, "a function body must be one expression");
    }
    if (!fn->expr && e && e->kind == A_BLOCK && e->op == K_transform) {
        Value tv;
        bld_block_value(ev, e, &tv);
        if (tv.kind == V_TRANSFORM) fn->xf = tv.u.xf;
    }
    capture(ev, fn);
    ev_fn_compile(ev, fn);
    out->kind = V_FUNCTION;
    out->n = 0;
    out->u.fn = fn;
}

/* A call of a compiled function: the same program the renderer runs. */
static void call_compiled(Ev *ev, const Ast *call, const RtFn *p, Value *out)
{
    if ((int)call->nkids != p->nparams)
        ev_error(ev, call->span, "function '%s' takes %d argument%s, not %u",
                 call->str ? call->str : "?", p->nparams, p->nparams == 1 ? "" : "s",
                 call->nkids);
    double args[RT_FN_MAX_PARAMS];
    for (int i = 0; i < p->nparams; i++) {
        Value v;
        ev_eval(ev, call->kids[i], &v);
        if (v.kind != V_FLOAT)
            ev_error(ev, call->kids[i]->span, "function arguments must be floats, not %s",
                     ev_value_desc(&v));
        args[i] = v.u.f;
    }
    double r[5];
    rt_fn_eval_vec(p, args, r);
    if (p->ncomp == 1) { ev_set_float(out, r[0]); return; }
    out->kind = p->ncomp == 5 ? V_COLOR : V_VECTOR;
    out->n = p->ncomp;
    memcpy(out->u.v, r, sizeof r);
}

void ev_call_function(Ev *ev, const Ast *call, EvFunc *fn, Value *out)
{
    EvCore *core = ev->core;
    if (fn->prog) { call_compiled(ev, call, fn->prog, out); return; }
    if (fn->internal >= 0 || (!fn->expr && !fn->xf))
        ev_error(ev, call->span, "%s", fn->cerr ? fn->cerr : "this function cannot be called");
    if ((int)call->nkids != fn->nparams)
        ev_error(ev, call->span, "function '%s' takes %d argument%s, not %u",
                 call->str ? call->str : "?", fn->nparams, fn->nparams == 1 ? "" : "s",
                 call->nkids);
    if (core->fn_depth >= EV_FN_DEPTH_MAX)
        ev_error(ev, call->span, "function recursion too deep (more than %d nested calls)",
                 EV_FN_DEPTH_MAX);
    int np = fn->nparams, nc = fn->ncaptured;
    Value vals[np + nc + 1];
    for (int i = 0; i < np; i++) {
        ev_eval(ev, call->kids[i], &vals[i]);
        if (vals[i].kind != V_FLOAT)
            ev_error(ev, call->kids[i]->span, "function arguments must be floats, not %s",
                     ev_value_desc(&vals[i]));
    }
    if (fn->xf) {   /* transform function: the transformed point */
        V3 p = xf_point(fn->xf, v3(vals[0].u.f, vals[1].u.f, vals[2].u.f));
        out->kind = V_VECTOR;
        out->n = 3;
        memset(out->u.v, 0, sizeof out->u.v);
        out->u.v[0] = p.x; out->u.v[1] = p.y; out->u.v[2] = p.z;
        return;
    }
    for (int i = 0; i < nc; i++) vals[np + i] = fn->captured[i];
    evs_push(ev, FR_FUNC);
    Frame *f = &core->frames[core->nframes - 1];
    f->pnames = fn->names;
    f->pvals = vals;
    f->np = np + nc;
    core->fn_depth++;
    ev_eval(ev, fn->expr, out);
    core->fn_depth--;
    evs_pop(ev);
}
