/* bld_super.c — the superellipsoid { <E, N> } block's own items (render/shape_superellipsoid.c). */
#include "eval/bld.h"

/* superellipsoid { <E, N> [OBJECT_MODIFIERS...] }: a float gives both exponents (POV-Ray's
 * UV vector); E and N are kept as given — POV-Ray accepts 0 and negative ones and renders
 * them (2/0 is a box-like limit), so prt does too, with a warning. */
RgObject *bld_superellipsoid(Ev *ev, const Ast *block, EvCursor *c)
{
    const Ast *p = ev_peek(ev, c);
    if (!p || !ev_is_expr(p))
        ev_error(ev, p ? p->span : c->block, "superellipsoid needs its exponents <E, N> first");
    Value v;
    ev_next_value(ev, c, &v);
    Span at = p->span;
    double e, n;
    if (v.kind == V_FLOAT) {
        e = n = v.u.f;
    } else if (v.kind == V_VECTOR && v.n == 2) {
        e = v.u.v[0];
        n = v.u.v[1];
    } else if (v.kind == V_VECTOR) {
        ev_error(ev, at, "superellipsoid exponents must be a 2-D vector <E, N>, not a %d-D one",
                 v.n);
    } else {
        ev_error(ev, at, "superellipsoid exponents must be a 2-D vector <E, N>, not a %s",
                 ev_kind_name(v.kind));
    }
    if (!(e > 0.0) || !(n > 0.0))
        ev_warning(ev, at, "superellipsoid exponents should be greater than 0 (<%g, %g>): "
                   "rendered as POV-Ray does", e, n);
    BldObj *b = bld_alloc(ev, sizeof *b);
    b->o.kind = RG_SUPERELLIPSOID;
    b->o.span = block->span;
    b->o.u.superellipsoid.e = e;
    b->o.u.superellipsoid.n = n;
    return &b->o;
}
