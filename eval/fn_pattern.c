/* fn_pattern.c — `function { }` used as a pigment/normal/texture pattern (stub until the function compiler lands). */
#include "eval/bld.h"

void bld_function_pattern(Ev *ev, EvCursor *c, const Ast *it, RtPattern *pat)
{
    (void)c; (void)pat;
    ev_error(ev, it->span, "function patterns are not supported yet");
}
