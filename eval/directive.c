/* directive.c — running directives met in item streams: #declare/#local, #undef, #if, #ifdef,
 * #while, #for, #switch, #break, #macro, #include, #version, #debug/#warning/#error, #default
 * (#fopen/#read/#write/#fclose: fileio.c). */
#include <string.h>
#include <stdlib.h>
#include <errno.h>
#include <math.h>
#include "eval/evcore.h"
#include "parser/parse.h"

/* slot: where the body pointer lives in the AST (so a lone node can be pushed as a list) */
static void push_list(Ev *ev, EvCursor *c, Ast *const *slot, int kind, const Ast *node, int aux)
{
    const Ast *list = slot ? *slot : NULL;
    if (!list) return;
    if (list->kind == A_LIST)
        ev_cursor_push(ev, c, (const Ast *const *)list->kids, list->nkids, kind, node, aux);
    else   /* a single node (e.g. an #elseif A_IF) */
        ev_cursor_push(ev, c, (const Ast *const *)slot, 1, kind, node, aux);
}

/* Puts the layer chain `top` over `below` without changing either (they may be shared):
 * the nodes of `top` are copied and the last copy points at `below`. */
static RgTexture *layer_texture(Ev *ev, RgTexture *below, const RgTexture *top)
{
    RgTexture *head = NULL, **link = &head;
    for (const RgTexture *t = top; t; t = t->next_layer) {
        RgTexture *n = arena_alloc(ev->arena, sizeof *n);
        *n = *t;
        *link = n;
        link = &n->next_layer;
    }
    *link = below;
    return head ? head : below;
}

/* #declare / #local: target = value */
void ev_do_declare(Ev *ev, const Ast *n)
{
    const Ast *target = n->kids[0], *val = n->kids[1];
    Value v;
    if (val->kind != A_LIST && (ev_is_expr(val) || val->kind == A_IF || val->kind == A_IFDEF ||
                                val->kind == A_SWITCH || val->kind == A_INCLUDE)) {
        /* the common case: one expression (or a directive yielding one value) */
        ev_eval(ev, val, &v);
        goto assign;
    }
    EvCursor c;
    ev_cursor_start(&c, val->span);
    if (val->kind == A_LIST)
        ev_cursor_push(ev, &c, (const Ast *const *)val->kids, val->nkids, LV_LIST, NULL, 0);
    else
        ev_cursor_push(ev, &c, (const Ast *const *)&n->kids[1], 1, LV_LIST, NULL, 0);
    ev_next_value(ev, &c, &v);
    const Ast *extra = ev_next(ev, &c);
    /* `#declare T = texture {A} texture {B} ...`: a layered texture, B on top of A */
    while (extra && v.kind == V_TEXTURE && extra->kind == A_BLOCK && extra->op == K_texture) {
        Value top;
        bld_block_value(ev, extra, &top);
        if (top.kind != V_TEXTURE) break;
        v.u.tex = layer_texture(ev, v.u.tex, top.u.tex);
        extra = ev_next(ev, &c);
    }
    if (extra) {
        if (extra->kind == A_KW || extra->kind == A_BLOCK)
            ev_error(ev, extra->span, "unexpected '%s' after the value of %s",
                     kw_name((KwId)extra->op), n->op ? "#local" : "#declare");
        ev_error(ev, extra->span, "unexpected item after the value of %s",
                 n->op ? "#local" : "#declare");
    }
assign:
    if (v.kind == V_NONE) ev_error(ev, val->span, "nothing to declare");
    if (target->kind == A_IDENT) {
        Sym *old = n->op == 1 ? evs_find_in(&ev->core->frames[ev->core->nframes - 1], target->str)
                              : evs_find(ev, target->str);
        if (old && evs_value(old)->kind == V_FUNCTION)   /* as POV-Ray */
            ev_error(ev, target->span, "redeclaring a function is not allowed (#undef '%s' first)",
                     target->str);
        ev_declare(ev, target->str, &v, n->op == 1);
        const Ast *flags = n->nkids > 2 ? n->kids[2] : NULL;
        if (flags && flags->nkids) {   /* `deprecated [once] ["message"]` */
            Sym *s = evs_find(ev, target->str);
            int depr = 0, once = 0;
            const char *msg = "";
            for (uint32_t i = 0; i < flags->nkids; i++) {
                const Ast *f = flags->kids[i];
                if (f->kind == A_KW && f->op == K_deprecated) depr = 1;
                else if (f->kind == A_KW && f->op == K_once) once = 1;
                else if (f->kind == A_STR) msg = f->str ? f->str : "";
                else ev_error(ev, f->span, "expected 'deprecated', 'once' or a message");
            }
            if (s && depr) {
                s->deprecated = arena_strdup(ev->arena, msg);
                s->depr_once = once;
                s->depr_warned = 0;
                ev->core->any_deprecated = 1;
            }
        }
        return;
    }
    if (target->kind == A_INDEX) {
        Value tmp;
        Value *slot = ev_index_slot(ev, target, &tmp);
        ev_value_copy(ev, slot, &v);
        return;
    }
    ev_error(ev, target->span, "cannot declare this");
}

Ast *ev_include_ast(Ev *ev, const Ast *n, uint32_t *file_out)
{
    const char *name = ev_string(ev, n->kids[0]);
    const SrcFile *from = n->span.file != SRC_NONE ? src_get(ev->src, n->span.file) : NULL;
    char *path = src_find(ev->src, name, from ? from->path : NULL);
    if (!path) ev_error(ev, n->kids[0]->span, "cannot find include file \"%s\"", name);
    uint32_t id;
    if (src_load(ev->src, path, &id) != 0) {
        int e = errno;
        free(path);
        ev_error(ev, n->kids[0]->span, "cannot read include file \"%s\": %s", name, strerror(e));
    }
    free(path);
    *file_out = id;
    diag_push_trail(ev->diag, n->span, "included from here");
    int incomplete = 0;
    Ast *ast = ev_parsed_file(ev, id, &incomplete);
    diag_pop_trail(ev->diag);
    if (!ast) {
        if (incomplete)
            ev_error(ev, n->span, "include file \"%s\" ends inside a block or directive", name);
        ev_abort(ev);
    }
    return ast;
}

static int ifdef_test(Ev *ev, const Ast *t)
{
    if (t->kind == A_IDENT) return ev_lookup(ev, t->str) != NULL;
    if (t->kind == A_INDEX) {
        const Ast *b = t;
        while (b->kind == A_INDEX) b = b->kids[0];
        if (b->kind == A_IDENT && !ev_lookup(ev, b->str)) return 0;
        Value tmp;
        return ev_index_slot(ev, t, &tmp)->kind != V_NONE;
    }
    if (t->kind == A_CONST || t->kind == A_KW) return 1;
    ev_error(ev, t->span, "#ifdef needs an identifier");
}

static int case_matches(Ev *ev, const Ast *cl, double v)
{
    if (cl->kind != A_CASE) ev_error(ev, cl->span, "expected #case, #range or #else");
    if (cl->op == 0) return fabs(ev_float(ev, cl->kids[0]) - v) < 1e-10;
    if (cl->op == 1) {
        double lo = ev_float(ev, cl->kids[0]), hi = ev_float(ev, cl->kids[1]);
        return lo <= v && v <= hi;
    }
    return 1;
}

static void message(Ev *ev, const Ast *n)
{
    Value v;
    ev_eval(ev, n->kids[0], &v);
    if (v.kind != V_STRING)
        ev_error(ev, n->kids[0]->span, "#%s needs a string, not %s", dir_name((DirId)n->op),
                 ev_value_desc(&v));
    if (n->op == D_render || n->op == D_statistics)   /* as POV-Ray 3.7 */
        ev_warning(ev, n->span, "#render and #statistics streams are no longer available; the "
                   "text goes to the #debug stream");
    if (n->op == D_debug || n->op == D_render || n->op == D_statistics) {
        if (!ev->opt.quiet && ev->opt.debug_out) {
            fwrite(v.u.s->s, 1, v.u.s->len, ev->opt.debug_out);
            fflush(ev->opt.debug_out);
        }
    } else if (n->op == D_warning) {
        ev_warning(ev, n->span, "%s", v.u.s->s);
    } else {
        ev_error(ev, n->span, "%s", v.u.s->s);
    }
}

int ev_is_directive(const Ast *n)
{
    return n->kind >= A_DECLARE && n->kind <= A_DIRECTIVE;
}

void ev_directive(Ev *ev, EvCursor *c, const Ast *n)
{
    EvCore *core = ev->core;
    switch (n->kind) {
    case A_DECLARE: ev_do_declare(ev, n); return;
    case A_UNDEF:
        if (!evs_undef(ev, n->str))
            ev_warning(ev, n->span, "#undef of '%s', which is not defined", n->str);
        return;
    case A_IF: {
        Ast *const *br = ev_bool(ev, n->kids[0]) ? &n->kids[1] : (n->nkids > 2 ? &n->kids[2] : NULL);
        push_list(ev, c, br, LV_LIST, n, 0);
        return;
    }
    case A_IFDEF: {
        int d = ifdef_test(ev, n->kids[0]);
        if (n->op == 1) d = !d;
        Ast *const *br = d ? &n->kids[1] : (n->nkids > 2 ? &n->kids[2] : NULL);
        push_list(ev, c, br, LV_LIST, n, 0);
        return;
    }
    case A_WHILE:
        if (ev_bool(ev, n->kids[0])) push_list(ev, c, &n->kids[1], LV_WHILE, n, 0);
        return;
    case A_FOR: {
        double from = ev_float(ev, n->kids[0]);
        double to = ev_float(ev, n->kids[1]);
        double step = n->kids[2] ? ev_float(ev, n->kids[2]) : 1.0;
        if (step == 0) ev_error(ev, n->kids[2]->span, "#for step must not be 0");
        Value v;
        ev_set_float(&v, from);
        ev_declare(ev, n->str, &v, 1);
        if (step > 0 ? from <= to : from >= to) push_list(ev, c, &n->kids[3], LV_FOR, n, 0);
        return;
    }
    case A_SWITCH: {
        double v = ev_float(ev, n->kids[0]);
        for (uint32_t k = 1; k < n->nkids; k++) {
            const Ast *cl = n->kids[k];
            if (!case_matches(ev, cl, v)) continue;
            Ast *const *body = cl->op == 0 ? &cl->kids[1] : cl->op == 1 ? &cl->kids[2] : &cl->kids[0];
            push_list(ev, c, body, LV_SWITCH, n, (int)k);
            return;
        }
        return;
    }
    case A_CASE: ev_error(ev, n->span, "#case, #range or #else outside #switch");
    case A_BREAK:
        if (!ev_cursor_has_level(c, 1 << LV_WHILE | 1 << LV_FOR | 1 << LV_SWITCH | 1 << LV_MACRO))
            ev_error(ev, n->span, "#break outside a loop, #switch or macro");
        core->breaking = 1;
        return;
    case A_MACRO: {
        Sym *s = evs_define(ev, &core->frames[0], n->str);
        s->ref = NULL;
        s->v.kind = V_MACRO;
        s->v.n = 0;
        s->v.u.macro = n;
        return;
    }
    case A_INCLUDE: {
        uint32_t id;
        Ast *ast = ev_include_ast(ev, n, &id);
        if (diag_trail_depth(ev->diag) - core->trail_base > 200)
            ev_error(ev, n->span, "include files nested too deeply (more than 200 levels)");
        diag_push_trail(ev->diag, n->span, "included from here");
        evs_push(ev, FR_INCLUDE);
        ev_cursor_push(ev, c, (const Ast *const *)ast->kids, ast->nkids, LV_INCLUDE, n, 0);
        return;
    }
    case A_VERSION:
        ev->scene->globals.version = ev_float(ev, n->kids[0]);
        ev->scene->globals.version_missing = 0;   /* one anywhere counts, even in an include */
        return;
    case A_MESSAGE: message(ev, n); return;
    case A_DEFAULT: bld_default(ev, n); return;
    case A_DIRECTIVE:
        if (n->op == D_fopen || n->op == D_fclose || n->op == D_read || n->op == D_write) {
            ev_fileio(ev, n);
            return;
        }
        if (n->op == D_render || n->op == D_statistics) { message(ev, n); return; }
        ev_error(ev, n->span, "#%s is not supported yet", dir_name((DirId)n->op));
    default:
        ev_error(ev, n->span, "not a directive");
    }
}
