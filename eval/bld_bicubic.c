/* bld_bicubic.c — bicubic_patch { } blocks into RG_BICUBIC objects (render/bicubic.h): the
 * patch keywords (and POV-Ray's old float syntax), the 16 control points, POV-Ray's rules. */
#include <math.h>
#include "eval/bld.h"
#include "render/bicubic.h"

static void *bz_alloc(void *ctx, size_t n)
{
    return bld_alloc((Ev *)ctx, n ? n : 1);
}

static int is_patch_kw(int op)
{
    return op == K_type || op == K_flatness || op == K_u_steps || op == K_v_steps
        || op == K_accuracy || op == K_uv_vectors;
}

/* The next item as an int the way POV-Ray reads steps and types: (int) of a float. */
static int next_int(Ev *ev, EvCursor *c)
{
    double f = ev_next_float(ev, c);
    if (!(fabs(f) < 2.0e9))
        ev_error(ev, c->last, "bicubic_patch: %g is out of range here", f);
    return (int)f;
}

/* One uv_vectors corner: a 2-D vector (a float f gives <f, f>). */
static void next_uv(Ev *ev, EvCursor *c, double out[2])
{
    const Ast *a = ev_next(ev, c);
    if (!a || !ev_is_expr(a))
        ev_error(ev, a ? a->span : c->block, "bicubic_patch: uv_vectors needs 4 2-D vectors");
    Value v;
    ev_eval(ev, a, &v);
    if (v.kind == V_FLOAT) {
        out[0] = out[1] = v.u.f;
    } else if (v.kind == V_VECTOR && v.n == 2) {
        out[0] = v.u.v[0];
        out[1] = v.u.v[1];
    } else if (v.kind == V_VECTOR) {
        ev_error(ev, a->span, "bicubic_patch: uv_vectors needs 4 2-D vectors, not a %d-D one",
                 v.n);
    } else {
        ev_error(ev, a->span, "bicubic_patch: uv_vectors needs 4 2-D vectors, not a %s",
                 ev_kind_name(v.kind));
    }
}

RgObject *bld_bicubic_shape(Ev *ev, const Ast *block, EvCursor *c)
{
    RgBicubic *b = bld_alloc(ev, sizeof *b);
    *b = (RgBicubic){0};
    b->type = -1;
    b->accuracy = 0.01;
    static const double unit_st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int k = 0; k < 4; k++) { b->st[k][0] = unit_st[k][0]; b->st[k][1] = unit_st[k][1]; }
    Span type_at = c->block;
    int type_given = 0;

    const Ast *it;
    while ((it = ev_peek(ev, c))) {
        if (it->kind == A_KW && is_patch_kw(it->op)) {
            ev_next(ev, c);
            int stop = 0;
            switch (it->op) {
            case K_type: b->type = next_int(ev, c); type_at = it->span; type_given = 1; break;
            case K_flatness: b->flatness = ev_next_float(ev, c); break;
            case K_u_steps: b->u_steps = next_int(ev, c); break;
            case K_v_steps: b->v_steps = next_int(ev, c); break;
            case K_accuracy: b->accuracy = ev_next_float(ev, c); break;
            default:    /* uv_vectors: four corners, then the points (as POV-Ray) */
                for (int k = 0; k < 4; k++) next_uv(ev, c, b->st[k]);
                stop = 1;
                break;
            }
            if (stop) break;
            continue;
        }
        if (!ev_is_expr(it))
            break;
        /* POV-Ray's old syntax: type, [flatness,] u_steps, v_steps as plain floats */
        Value v;
        ev_next(ev, c);
        ev_eval(ev, it, &v);
        if (v.kind != V_FLOAT) {
            /* the first control point (not evaluated twice: rand() must not repeat) */
            if (v.kind != V_VECTOR)
                ev_error(ev, it->span, "bicubic_patch control point 1 must be a vector, not a %s",
                         ev_kind_name(v.kind));
            b->cp[0][0] = v3(v.u.v[0], v.n > 1 ? v.u.v[1] : 0.0, v.n > 2 ? v.u.v[2] : 0.0);
            goto points;
        }
        ev_warning(ev, it->span, "Should use keywords for bicubic parameters.");
        b->type = (int)v.u.f;
        type_at = it->span;
        type_given = 1;
        b->flatness = (b->type == 2 || b->type == 3) ? ev_next_float(ev, c) : 0.1;
        b->u_steps = next_int(ev, c);
        b->v_steps = next_int(ev, c);
        break;
    }
    {
        const Ast *a = ev_peek(ev, c);
        if (!a || !ev_is_expr(a))
            ev_error(ev, a ? a->span : c->block,
                     "bicubic_patch needs 16 control points, but 0 are given");
        a = ev_next(ev, c);
        b->cp[0][0] = ev_vector(ev, a);
    }
points:
    for (int k = 1; k < 16; k++) {
        const Ast *a = ev_peek(ev, c);
        if (!a || !ev_is_expr(a))
            ev_error(ev, a ? a->span : c->block,
                     "bicubic_patch needs 16 control points, but %d %s given", k,
                     k == 1 ? "is" : "are");
        a = ev_next(ev, c);
        b->cp[k / 4][k % 4] = ev_vector(ev, a);
    }
    {
        const Ast *a = ev_peek(ev, c);
        if (a && ev_is_expr(a))
            ev_error(ev, a->span, "bicubic_patch takes 16 control points; this is a 17th");
    }
    for (int k = 0; k < 16; k++) {
        V3 p = b->cp[k / 4][k % 4];
        if (!isfinite(p.x) || !isfinite(p.y) || !isfinite(p.z))
            ev_error(ev, block->span, "bicubic_patch control point %d is not finite", k + 1);
    }

    if (b->type > 1) {
        ev_warning(ev, type_at, "Patch type no longer supported. Using type 1.");
        b->type = 1;
    }
    if (!type_given) {
        Span kw = block->span;      /* the keyword only */
        if (kw.end - kw.beg > 13) kw.end = kw.beg + 13;
        ev_error(ev, kw, "bicubic_patch needs a type (type 0 or type 1)");
    }
    if (b->type < 0)
        ev_error(ev, type_at, "undefined bicubic patch type %d (use type 0 or type 1)", b->type);
    if (b->u_steps > RT_BEZ_MAX_STEPS || b->v_steps > RT_BEZ_MAX_STEPS) {
        ev_warning(ev, block->span, "bicubic_patch: u_steps/v_steps above %d are rendered as %d",
                   RT_BEZ_MAX_STEPS, RT_BEZ_MAX_STEPS);
        if (b->u_steps > RT_BEZ_MAX_STEPS) b->u_steps = RT_BEZ_MAX_STEPS;
        if (b->v_steps > RT_BEZ_MAX_STEPS) b->v_steps = RT_BEZ_MAX_STEPS;
    }
    /* the tree is built when the patch is placed (bld_bicubic_place), in world space */

    BldObj *bo = bld_alloc(ev, sizeof *bo);
    bo->o.kind = RG_BICUBIC;
    bo->o.span = block->span;
    bo->o.u.bicubic.p = b;
    return &bo->o;
}

/* The patches under o (o included) get their trees remade in world space: chain maps o's
 * parent space to the world (NULL: identity). Each placed patch gets its own copy of the
 * data (copies of one declared patch share it until here). */
static void place(Ev *ev, RgObject *o, const Xform *chain, int depth)
{
    Xform acc;
    const Xform *w = chain;
    if (o->xf) {
        if (chain) xf_compose(&acc, o->xf, chain);
        else acc = *o->xf;
        w = &acc;
    }
    if (o->kind == RG_BICUBIC && o->nclip > 0) {
        /* POV-Ray 3.7 never tests a patch's hits against its clipped_by (bezier.cpp keeps
         * every hit): the patch is rendered whole, so prt drops the clip */
        ev_warning(ev, o->span, "clipped_by has no effect on a bicubic_patch (POV-Ray 3.7 "
                   "renders the whole patch)");
        if (o->bound == o->clip) {
            o->bound = NULL;
            o->nbound = 0;
        }
        o->clip = NULL;
        o->nclip = 0;
    }
    if (o->kind == RG_BICUBIC && o->u.bicubic.p) {
        if (w && !xf_is_identity(w)) {
            RgBicubic *b = bld_alloc(ev, sizeof *b);
            *b = *o->u.bicubic.p;
            rt_bicubic_build(b, w, bz_alloc, ev);
            o->u.bicubic.p = b;
        } else if (!o->u.bicubic.p->nnodes) {
            /* untransformed: the shared data gets its object-space tree once */
            rt_bicubic_build((RgBicubic *)o->u.bicubic.p, NULL, bz_alloc, ev);
        }
    }
    if (depth > 200)
        return;
    for (int i = 0; i < o->nkids; i++) place(ev, o->kids[i], w, depth + 1);
    /* clipped_by / bounded_by objects live in o's parent space */
    for (int i = 0; i < o->nclip; i++) place(ev, o->clip[i], chain, depth + 1);
    if (o->bound != o->clip)
        for (int i = 0; i < o->nbound; i++) place(ev, o->bound[i], chain, depth + 1);
}

void bld_bicubic_place(Ev *ev, RgObject *o)
{
    place(ev, o, NULL, 0);
}
