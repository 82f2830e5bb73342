/* bld_stub.c — stand-in builders for testing the evaluator core alone (never in libprt). */
#include "eval/ev.h"
#include "render/accel.h"

void bld_init(Ev *ev) { ev->bld = NULL; }
void bld_toplevel(Ev *ev, const Ast *block) { (void)ev; (void)block; }
void bld_block_value(Ev *ev, const Ast *block, Value *out)
{
    (void)ev;
    out->kind = V_BUILDER;
    out->n = block->op;
    out->u.p = (void *)block;
}
void bld_default(Ev *ev, const Ast *blocks) { (void)ev; (void)blocks; }
void bld_finish(Ev *ev) { (void)ev; }
bool rt_inside(const RgObject *o, V3 p) { (void)o; (void)p; return false; }
bool rt_object_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    (void)o;
    *lo = v3(0, 0, 0);
    *hi = v3(0, 0, 0);
    return false;
}
