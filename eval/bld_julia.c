/* bld_julia.c — the julia_fractal { <c> ... } block's own items (render/shape_julia.c), with
 * POV-Ray 3.7's defaults, clamps and messages. */
#include <math.h>
#include "eval/bld.h"
#include "render/julia.h"

#define JB_EPSILON  1.0e-10     /* POV-Ray's EPSILON (slice checks) */
#define JB_MAX_ITER 100000      /* prt's limit: each ray step keeps the whole orbit */

/* A 4-D vector as POV-Ray's Parse_Vector4D reads it: a float fills every component, a
 * shorter vector is padded with zeros. */
static void next_v4(Ev *ev, EvCursor *c, const char *what, double out[4], Span *at)
{
    const Ast *p = ev_peek(ev, c);
    if (!p || !ev_is_expr(p))
        ev_error(ev, p ? p->span : c->block, "julia_fractal needs %s (a 4-D vector)", what);
    *at = p->span;
    Value v;
    ev_next_value(ev, c, &v);
    if (v.kind == V_FLOAT) {
        out[0] = out[1] = out[2] = out[3] = v.u.f;
    } else if (v.kind == V_VECTOR && v.n <= 4) {
        for (int i = 0; i < 4; i++)
            out[i] = i < v.n ? v.u.v[i] : 0.0;
    } else if (v.kind == V_VECTOR) {
        ev_error(ev, *at, "julia_fractal %s must be a 4-D vector, not a %d-D one", what, v.n);
    } else {
        ev_error(ev, *at, "julia_fractal %s must be a 4-D vector, not a %s", what,
                 ev_kind_name(v.kind));
    }
    for (int i = 0; i < 4; i++)
        if (!isfinite(out[i]))
            ev_error(ev, *at, "julia_fractal %s is not finite", what);
}

static double next_finite(Ev *ev, EvCursor *c, const char *what)
{
    double f = ev_next_float(ev, c);
    if (!isfinite(f))
        ev_error(ev, c->last, "julia_fractal %s is not finite", what);
    return f;
}

/* The function keywords (a bare word each; pwr is the call pwr(X, Y)). */
static int func_of_kw(int op)
{
    switch (op) {
    case K_sqr: return RG_JF_SQR;
    case K_cube: return RG_JF_CUBE;
    case K_reciprocal: return RG_JF_RECIPROCAL;
    case K_exp: return RG_JF_EXP;
    case K_ln: return RG_JF_LN;
    case K_sin: return RG_JF_SIN;
    case K_asin: return RG_JF_ASIN;
    case K_cos: return RG_JF_COS;
    case K_acos: return RG_JF_ACOS;
    case K_tan: return RG_JF_TAN;
    case K_atan: return RG_JF_ATAN;
    case K_sinh: return RG_JF_SINH;
    case K_asinh: return RG_JF_ASINH;
    case K_cosh: return RG_JF_COSH;
    case K_acosh: return RG_JF_ACOSH;
    case K_tanh: return RG_JF_TANH;
    case K_atanh: return RG_JF_ATANH;
    default: return -1;
    }
}

/* julia_fractal { <X, Y, Z, T> [quaternion | hypercomplex] [FUNCTION] [max_iteration N]
 *                 [precision P] [slice <4-D normal>, DISTANCE] [OBJECT_MODIFIERS...] }
 * (the parameters in any order, the last of each kind counting, as POV-Ray reads them) */
RgObject *bld_julia_shape(Ev *ev, const Ast *block, EvCursor *c)
{
    RgJulia *j = bld_alloc(ev, sizeof *j);
    Span at;
    next_v4(ev, c, "parameter <x, y, z, t>", j->c, &at);
    j->algebra = RG_JULIA_QUATERNION;
    j->func = RG_JF_SQR;
    j->max_iter = 20;
    j->precision = 20.0;
    j->slice[3] = 1.0;
    Span fspan = block->span;               /* where the function was given */
    for (;;) {
        const Ast *it = ev_peek(ev, c);
        if (!it)
            break;
        if (it->kind == A_CALL && it->op == K_pwr) {
            ev_next(ev, c);
            if (it->nkids != 2)
                ev_error(ev, it->span, "pwr in julia_fractal takes two floats, pwr(X, Y)");
            j->pwr[0] = ev_float(ev, it->kids[0]);
            j->pwr[1] = ev_float(ev, it->kids[1]);
            if (!isfinite(j->pwr[0]) || !isfinite(j->pwr[1]))
                ev_error(ev, it->span, "julia_fractal pwr exponent is not finite");
            j->func = RG_JF_PWR;
            fspan = it->span;
            continue;
        }
        if (it->kind != A_KW)
            break;
        int f = func_of_kw(it->op);
        if (f >= 0) {
            ev_next(ev, c);
            j->func = (RgJuliaFunc)f;
            fspan = it->span;
        } else if (it->op == K_quaternion || it->op == K_hypercomplex) {
            ev_next(ev, c);
            j->algebra = it->op == K_quaternion ? RG_JULIA_QUATERNION : RG_JULIA_HYPERCOMPLEX;
        } else if (it->op == K_max_iteration) {
            ev_next(ev, c);
            double n = floor(next_finite(ev, c, "max_iteration"));
            if (n > JB_MAX_ITER)
                ev_error(ev, c->last, "julia_fractal max_iteration %g is more than prt's limit %d",
                         n, JB_MAX_ITER);
            j->max_iter = n <= 0.0 ? 1 : (int)n;     /* POV-Ray: at least 1 */
        } else if (it->op == K_precision) {
            ev_next(ev, c);
            double p = next_finite(ev, c, "precision");
            j->precision = p < 1.0 ? 1.0 : p;        /* POV-Ray: at least 1 */
        } else if (it->op == K_slice) {
            ev_next(ev, c);
            double s[4];
            Span ss;
            next_v4(ev, c, "slice normal", s, &ss);
            j->slice_dist = next_finite(ev, c, "slice distance");
            double d = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3];
            if (fabs(d) < JB_EPSILON)
                ev_error(ev, ss, "Slice vector is zero.");
            if (fabs(s[3]) < JB_EPSILON)
                ev_error(ev, ss, "Slice t component is zero.");
            d = sqrt(d);
            for (int i = 0; i < 4; i++)
                j->slice[i] = s[i] / d;
        } else {
            break;
        }
    }
    if (j->algebra == RG_JULIA_QUATERNION && j->func != RG_JF_SQR && j->func != RG_JF_CUBE)
        ev_error(ev, fspan, "Illegal function: quaternion only supports sqr and cube");
    rg_julia_setup(j);
    BldObj *b = bld_alloc(ev, sizeof *b);
    b->o.kind = RG_JULIA;
    b->o.span = block->span;
    b->o.u.julia.j = j;
    return &b->o;
}
