/* core.c — the evaluator context: lifecycle, error longjmp, running files and fragments. */
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>
#include <errno.h>
#include "eval/evcore.h"
#include "parser/parse.h"

_Noreturn void ev_abort(Ev *ev)
{
    if (ev->on_error) longjmp(*ev->on_error, 1);
    fprintf(stderr, "prt: internal error: evaluation error outside ev_run_*\n");
    exit(1);
}

void ev_trim_trail(Ev *ev)
{
    int keep = ev->core->trail_base + 4;
    if (diag_trail_depth(ev->diag) > keep) diag_truncate_trail(ev->diag, keep);
}

_Noreturn void ev_error(Ev *ev, Span at, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_verror(ev->diag, at, fmt, ap);
    va_end(ap);
    ev_abort(ev);
}

void ev_warning(Ev *ev, Span at, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    diag_warning(ev->diag, at, "%s", buf);
}

/* Name=value from the command line: a number, or a string (quotes optional). */
static void declare_option(Ev *ev, const char *nv)
{
    const char *eq = strchr(nv, '=');
    if (!eq || eq == nv) {
        diag_warning(ev->diag, (Span){SRC_NONE, 0, 0}, "ignoring declare option '%s'", nv);
        return;
    }
    char *name = arena_strndup(ev->arena, nv, (size_t)(eq - nv));
    const char *val = eq + 1;
    Value v;
    char *end;
    errno = 0;
    double f = strtod(val, &end);
    if (*val && *end == 0 && errno == 0) ev_set_float(&v, f);
    else {
        size_t n = strlen(val);
        if (n >= 2 && val[0] == '"' && val[n - 1] == '"') { val++; n -= 2; }
        v.kind = V_STRING;
        v.n = 0;
        v.u.s = ev_str_new(ev, val, n);
    }
    ev_declare(ev, name, &v, 0);
}

Ev *ev_new(SrcSet *src, Diag *diag, const EvOptions *opt)
{
    Ev *ev = calloc(1, sizeof *ev);
    if (!ev) return NULL;
    ev->src = src;
    ev->diag = diag;
    ev->arena = arena_new();
    if (opt) ev->opt = *opt;
    if (ev->opt.image_width <= 0) ev->opt.image_width = 320;
    if (ev->opt.image_height <= 0) ev->opt.image_height = 240;
    if (!ev->opt.debug_out) ev->opt.debug_out = stderr;
    ev->scene = arena_alloc(ev->arena, sizeof(RgScene));
    ev->scene->arena = ev->arena;
    ev->scene->globals.version = 3.7;
    ev->scene->globals.version_missing = 1;   /* until a #version runs (POV: legacy gamma) */
    ev->core = calloc(1, sizeof(EvCore));
    if (!ev->core) abort();
    evs_init(ev);
    jmp_buf jb;
    ev->on_error = &jb;
    if (setjmp(jb) == 0) {
        bld_init(ev);
        if (ev->scene->globals.version == 0) ev->scene->globals.version = 3.7;
        for (int i = 0; i < ev->opt.ndeclares; i++) declare_option(ev, ev->opt.declares[i]);
    }
    ev->on_error = NULL;
    return ev;
}

void ev_free(Ev *ev)
{
    if (!ev) return;
    ev_files_close(ev);
    evs_free(ev);
    ev_spill_free_all(ev);
    for (int i = 0; i < ev->core->nvcur; i++) free(ev->core->vcur[i]);
    free(ev->core->vcur);
    free(ev->core->inc);
    free(ev->core);
    arena_free(ev->arena);
    free(ev);
}

static void toplevel_item(Ev *ev, const Ast *it)
{
    if (it->kind == A_BLOCK) { bld_toplevel(ev, it); return; }
    if (it->kind == A_KW)
        ev_error(ev, it->span, "expected an object, light, camera or directive, not '%s'",
                 kw_name((KwId)it->op));
    if (it->kind == A_IDENT)
        ev_error(ev, it->span, "expected an object, light, camera or directive, not the "
                 "identifier '%s' (use object { %s })", it->str, it->str);
    ev_error(ev, it->span, "expected an object, light, camera or directive");
}

/* Runs top-level items. With out == NULL a bare expression is an error (a scene file); with
 * out set it is evaluated and its value printed there (REPL fragments). On an error every
 * frame, trail and depth opened since the call is unwound. */
int ev_run_items(Ev *ev, const Ast *list, FILE *out, int *nvalues, int *nother)
{
    EvCore *core = ev->core;
    jmp_buf jb, *saved = ev->on_error;
    int nframes = core->nframes, trail = diag_trail_depth(ev->diag);
    int mdepth = core->macro_depth, fdepth = core->fn_depth, vdepth = core->vdepth;
    volatile int rc = 0, nv = 0, no = 0;
    int saved_base = core->trail_base;
    core->trail_base = trail;
    ev->on_error = &jb;
    if (setjmp(jb) == 0) {
        EvCursor c;
        ev_cursor_init(ev, &c, list);
        const Ast *it;
        while ((it = ev_next(ev, &c)) != NULL) {
            if (out && ev_is_expr(it)) {
                Value v;
                ev_eval(ev, it, &v);
                ev_value_print(out, &v);
                fputc('\n', out);
                nv++;
            } else {
                toplevel_item(ev, it);
                no++;
            }
        }
    } else {
        rc = -1;
        evs_truncate(ev, nframes);
        diag_truncate_trail(ev->diag, trail);
        core->macro_depth = mdepth;
        core->fn_depth = fdepth;
        core->vdepth = vdepth;
        core->breaking = 0;
    }
    ev->on_error = saved;
    core->trail_base = saved_base;
    if (nvalues) *nvalues = nv;
    if (nother) *nother = no;
    return rc;
}

int ev_run_ast(Ev *ev, const Ast *list)
{
    return ev_run_items(ev, list, NULL, NULL, NULL);
}

Ast *ev_parsed_file(Ev *ev, uint32_t id, int *incomplete)
{
    EvCore *core = ev->core;
    for (int i = 0; i < core->ninc; i++)
        if (core->inc[i].file == id) return core->inc[i].ast;
    Ast *ast = NULL;
    PrsStatus st = prs_parse(ev->arena, ev->src, ev->diag, id, &ast);
    if (incomplete) *incomplete = st == PRS_INCOMPLETE;
    if (st != PRS_OK || !ast) return NULL;
    if (core->ninc == core->capinc) {
        core->capinc = core->capinc ? core->capinc * 2 : 16;
        EvInc *ni = realloc(core->inc, sizeof(EvInc) * (size_t)core->capinc);
        if (!ni) abort();
        core->inc = ni;
    }
    core->inc[core->ninc].file = id;
    core->inc[core->ninc].ast = ast;
    core->ninc++;
    return ast;
}

int ev_run_file(Ev *ev, const char *path)
{
    uint32_t id;
    if (src_load(ev->src, path, &id) != 0) {
        diag_error(ev->diag, (Span){SRC_NONE, 0, 0}, "cannot read \"%s\": %s", path,
                   strerror(errno));
        return -1;
    }
    int incomplete = 0;
    Ast *ast = ev_parsed_file(ev, id, &incomplete);
    if (!ast) {
        if (incomplete && diag_errors(ev->diag) == 0) {
            uint32_t end = (uint32_t)src_get(ev->src, id)->len;
            diag_error(ev->diag, (Span){id, end, end}, "unexpected end of file");
        }
        return -1;
    }
    return ev_run_ast(ev, ast);
}

const RgScene *ev_scene(Ev *ev)
{
    jmp_buf jb, *saved = ev->on_error;
    ev->on_error = &jb;
    if (setjmp(jb) == 0) bld_finish(ev);
    ev->on_error = saved;
    return ev->scene;
}
