/* fn_pattern.c — `function { }` used as a pigment/normal/texture pattern: its compiled program as an RT_PAT_CALLBACK. */
#include "eval/bld.h"
#include "eval/evcore.h"
#include "render/fnvm.h"

void bld_function_pattern(Ev *ev, EvCursor *c, const Ast *it, RtPattern *pat)
{
    (void)c;
    if (!it || it->kind != A_FUNCTION)
        ev_error(ev, it ? it->span : (Span){SRC_NONE, 0, 0}, "expected function { ... }");
    Value v;
    ev_make_function(ev, it, &v);
    const EvFunc *fn = v.u.fn;
    if (!fn->prog)
        ev_error(ev, fn->cerr ? fn->cerr_at : it->span, "function pattern: %s",
                 fn->cerr ? fn->cerr : "this function cannot be used as a pattern");
    if (fn->prog->ncomp != 1)
        ev_error(ev, it->span, "a function pattern must return a float (use a member such as .red)");
    /* the caller has reset pat to RT_PAT_CALLBACK, keeping earlier warps (bld_pattern.c) */
    pat->kind = RT_PAT_CALLBACK;
    pat->cb = rt_fn_pattern;
    pat->cb_ctx = (void *)fn->prog;
    pat->cb_raw = 0;
}
