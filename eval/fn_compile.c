/* fn_compile.c — compiles a `function { }` body (AST + identifiers resolved now) to an immutable RtFn program. */
#include <setjmp.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "eval/evcore.h"
#include "eval/bld.h"
#include "render/fnvm.h"
#include "render/pattern.h"
#include "render/xform.h"

/* POV-Ray compiles a function when it is declared: identifiers that are not parameters are
 * looked up then (floats become constants, functions are called by reference), so later
 * redeclarations do not change it. The program is a stack bytecode (render/fnvm.h) that
 * follows POV's VM where it matters for the numbers: comparisons are exact, a division by a
 * constant is a multiplication by its reciprocal, int() goes through a C int, radians() and
 * degrees() multiply by a constant factor. */

#define CC_MAX_LOCALS RT_FN_MAX_PARAMS

typedef struct Cc {
    Ev *ev;
    EvFunc *fn;
    RtFnInsn *code;
    int ncode, capcode;
    double *k;
    int nk, capk;
    const RtFn **subs;
    int nsubs, capsubs;
    int sp, maxsp;
    int barrier;                 /* no folding across a jump target */
    struct { const char *name; int slot; } loc[CC_MAX_LOCALS];
    int nbound;                  /* sum/prod variables in scope */
    int nslots, maxslots;
    jmp_buf fail;
    char msg[256];
    Span at;
} Cc;

static _Noreturn void fail(Cc *cc, Span at, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static _Noreturn void fail(Cc *cc, Span at, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cc->msg, sizeof cc->msg, fmt, ap);
    va_end(ap);
    cc->at = at;
    longjmp(cc->fail, 1);
}

/* Working arrays live in the arena (an evaluation error may longjmp out of the compiler at
 * any point, e.g. from a macro it calls, and nothing must leak then). */
#define grow(p, cap, need, el) grow_in(cc->ev, (p), (cap), (need), (el))
static void *grow_in(Ev *ev, void *p, int *cap, int need, size_t el)
{
    if (need <= *cap) return p;
    int nc = *cap ? *cap * 2 : 32;
    while (nc < need) nc *= 2;
    void *q = arena_alloc(ev->arena, el * (size_t)nc);
    if (p && *cap) memcpy(q, p, el * (size_t)*cap);
    *cap = nc;
    return q;
}

/* stack effect of each op (CALL handled apart) */
static int effect(int op)
{
    switch (op) {
    case RT_OP_CONST: case RT_OP_PARAM: case RT_OP_LOCAL: return 1;
    case RT_OP_NEG: case RT_OP_NOT: case RT_OP_F1: case RT_OP_JMP: case RT_OP_LOOP:
    case RT_OP_INC: return 0;
    default: return -1;   /* binary ops, conditional jumps, STLOC */
    }
}

static int emit(Cc *cc, int op, int a, int b)
{
    cc->code = grow(cc->code, &cc->capcode, cc->ncode + 1, sizeof *cc->code);
    cc->code[cc->ncode] = (RtFnInsn){op, a, b};
    cc->sp += effect(op);
    if (cc->sp > cc->maxsp) cc->maxsp = cc->sp;
    if (cc->maxsp > RT_FN_MAX_STACK) fail(cc, cc->fn->node->span, "function too complex");
    return cc->ncode++;
}

static int add_k(Cc *cc, double v)
{
    for (int i = 0; i < cc->nk; i++)
        if (memcmp(&cc->k[i], &v, sizeof v) == 0) return i;
    cc->k = grow(cc->k, &cc->capk, cc->nk + 1, sizeof *cc->k);
    cc->k[cc->nk] = v;
    return cc->nk++;
}

static void push_const(Cc *cc, double v) { emit(cc, RT_OP_CONST, add_k(cc, v), 0); }

static int label(Cc *cc) { cc->barrier = cc->ncode; return cc->ncode; }

/* index of the last instruction if it is a foldable constant, else -1 */
static int last_const(Cc *cc, int back)
{
    int i = cc->ncode - 1 - back;
    if (i < cc->barrier || i < 0 || cc->code[i].op != RT_OP_CONST) return -1;
    return i;
}

static double binop(int op, double a, double b)
{
    switch (op) {
    case RT_OP_ADD: return a + b;
    case RT_OP_SUB: return a - b;
    case RT_OP_MUL: return a * b;
    case RT_OP_DIV: return a / b;
    case RT_OP_EQ: return a == b;
    case RT_OP_NE: return a != b;
    case RT_OP_LT: return a < b;
    case RT_OP_LE: return a <= b;
    case RT_OP_GT: return a > b;
    case RT_OP_GE: return a >= b;
    case RT_OP_AND: return (a != 0.0) && (b != 0.0);
    case RT_OP_OR: return (a != 0.0) || (b != 0.0);
    case RT_OP_MIN: return b < a ? b : a;
    case RT_OP_MAX: return b > a ? b : a;
    default: return 0.0;
    }
}

/* binary op (or F2 with m) with constant folding */
static void emit_bin(Cc *cc, int op, int m)
{
    int i1 = last_const(cc, 0), i0 = last_const(cc, 1);
    if (i1 >= 0 && i0 >= 0) {
        double a = cc->k[cc->code[i0].a], b = cc->k[cc->code[i1].a];
        double r = op == RT_OP_F2 ? rt_fn_math2(m, a, b) : binop(op, a, b);
        cc->ncode -= 2;
        cc->sp -= 2;
        push_const(cc, r);
        return;
    }
    if (op == RT_OP_DIV && i1 >= 0 && cc->k[cc->code[i1].a] != 0.0) {
        cc->code[i1].a = add_k(cc, 1.0 / cc->k[cc->code[i1].a]);   /* as POV: x * (1/c) */
        op = RT_OP_MUL;
    }
    if (i1 >= 0 && (op == RT_OP_ADD || op == RT_OP_SUB || op == RT_OP_MUL)) {
        /* constant right operand: one instruction (same arithmetic) */
        cc->code[i1].op = op == RT_OP_ADD ? RT_OP_ADDK : op == RT_OP_SUB ? RT_OP_SUBK : RT_OP_MULK;
        cc->sp--;
        return;
    }
    emit(cc, op, m, 0);
}

static void emit_un(Cc *cc, int op, int m)
{
    int i = last_const(cc, 0);
    if (i >= 0) {
        double a = cc->k[cc->code[i].a];
        double r = op == RT_OP_NEG ? -a : op == RT_OP_NOT ? (a == 0.0) : rt_fn_math1(m, a);
        cc->code[i].a = add_k(cc, r);
        return;
    }
    emit(cc, op, m, 0);
}

/* ---- names -------------------------------------------------------------------------------- */

static const char *canon(const char *s)   /* u is x and v is y in function parameters */
{
    if (!strcmp(s, "u")) return "x";
    if (!strcmp(s, "v")) return "y";
    return s;
}

static int param_index(const EvFunc *fn, const char *name)
{
    const char *c = canon(name);
    for (int i = fn->nparams - 1; i >= 0; i--)
        if (!strcmp(canon(fn->params[i]), c)) return i;
    return -1;
}

static int local_slot(const Cc *cc, const char *name)
{
    for (int i = cc->nbound - 1; i >= 0; i--)
        if (!strcmp(cc->loc[i].name, name)) return cc->loc[i].slot;
    return -1;
}

static const char *node_name(const Ast *e)
{
    if (e->kind == A_IDENT) return e->str;
    if (e->kind == A_CONST) return kw_name((KwId)e->op);
    return NULL;
}

/* Whether the expression uses a parameter or an iteration variable (else it can be
 * evaluated now, once, as POV-Ray does with macros in functions). */
static int uses_vars(const Cc *cc, const Ast *e)
{
    if (!e) return 0;
    const char *nm = node_name(e);
    if (nm && (param_index(cc->fn, nm) >= 0 || local_slot(cc, nm) >= 0)) return 1;
    if (e->kind == A_BLOCK || e->kind == A_FUNCTION) return 0;
    for (uint32_t i = 0; i < e->nkids; i++)
        if (uses_vars(cc, e->kids[i])) return 1;
    return 0;
}

static int new_slot(Cc *cc, int n)
{
    int s = cc->nslots;
    cc->nslots += n;
    if (cc->nslots > cc->maxslots) cc->maxslots = cc->nslots;
    if (cc->nslots > CC_MAX_LOCALS) fail(cc, cc->fn->node->span, "too many local variables in function");
    return s;
}

/* ---- expressions -------------------------------------------------------------------------- */

static void expr(Cc *cc, const Ast *e);

static void eval_now(Cc *cc, const Ast *e)
{
    Value v;
    ev_eval(cc->ev, e, &v);
    if (v.kind != V_FLOAT)
        fail(cc, e->span, "functions work on floats, not %s", ev_value_desc(&v));
    push_const(cc, v.u.f);
}

static int sub_index(Cc *cc, const RtFn *g)
{
    for (int i = 0; i < cc->nsubs; i++)
        if (cc->subs[i] == g) return i;
    cc->subs = grow(cc->subs, &cc->capsubs, cc->nsubs + 1, sizeof *cc->subs);
    cc->subs[cc->nsubs] = g;
    return cc->nsubs++;
}

/* a call of a user function value: arguments, CALL with the component to keep */
static void user_call(Cc *cc, const Ast *e, const EvFunc *g, int comp)
{
    if (!g->prog)
        fail(cc, e->span, "function '%s' cannot be used inside another function%s%s",
             e->str ? e->str : "?", g->cerr ? ": " : "", g->cerr ? g->cerr : "");
    const RtFn *p = g->prog;
    if ((int)e->nkids != p->nparams)
        fail(cc, e->span, "function '%s' takes %d argument%s, not %u", e->str ? e->str : "?",
             p->nparams, p->nparams == 1 ? "" : "s", e->nkids);
    if (comp < 0) {
        if (p->ncomp > 1)
            fail(cc, e->span, "'%s' returns a %s: use a member (.x, .y, .z, .red, .gray, ...)",
                 e->str ? e->str : "?", p->ncomp == 5 ? "color" : "vector");
        comp = 0;
    }
    for (uint32_t i = 0; i < e->nkids; i++) expr(cc, e->kids[i]);
    emit(cc, RT_OP_CALL, sub_index(cc, p), comp);
    cc->sp += 1 - (int)e->nkids - effect(RT_OP_CALL);
    if (cc->sp > cc->maxsp) cc->maxsp = cc->sp;
}

static int member_index(const char *m)
{
    static const struct { const char *n; int i; } tab[] = {
        {"x", 0}, {"u", 0}, {"red", 0}, {"y", 1}, {"v", 1}, {"green", 1}, {"z", 2}, {"blue", 2},
        {"t", 3}, {"filter", 3}, {"transmit", 4}, {"gray", 5}, {"grey", 5},
    };
    for (size_t i = 0; i < sizeof tab / sizeof *tab; i++)
        if (!strcmp(tab[i].n, m)) return tab[i].i;
    return -1;
}

static void dot(Cc *cc, const Ast *e)
{
    int comp = member_index(e->str ? e->str : "");
    if (comp < 0)
        fail(cc, e->span, "invalid member '.%s' (valid are x, y, z, t, u, v, red, green, blue, "
             "gray, filter and transmit)", e->str ? e->str : "");
    const Ast *b = e->kids[0];
    if (b->kind == A_CALL && b->str) {
        Value *v = ev_lookup(cc->ev, b->str);
        if (v && v->kind == V_FUNCTION) { user_call(cc, b, v->u.fn, comp); return; }
    }
    if (uses_vars(cc, e)) fail(cc, e->span, "'.%s' needs a vector function call here", e->str);
    eval_now(cc, e);
}

static const struct { KwId kw; int m; } math1[] = {
    {K_sin, RT_M_SIN}, {K_cos, RT_M_COS}, {K_tan, RT_M_TAN}, {K_asin, RT_M_ASIN},
    {K_acos, RT_M_ACOS}, {K_atan, RT_M_ATAN}, {K_sinh, RT_M_SINH}, {K_cosh, RT_M_COSH},
    {K_tanh, RT_M_TANH}, {K_asinh, RT_M_ASINH}, {K_acosh, RT_M_ACOSH}, {K_atanh, RT_M_ATANH},
    {K_abs, RT_M_ABS}, {K_int, RT_M_INT}, {K_floor, RT_M_FLOOR}, {K_ceil, RT_M_CEIL},
    {K_sqrt, RT_M_SQRT}, {K_exp, RT_M_EXP}, {K_ln, RT_M_LN}, {K_log, RT_M_LOG},
    {K_sqr, RT_M_SQR}, {K_radians, RT_M_RADIANS}, {K_degrees, RT_M_DEGREES},
};
static const struct { KwId kw; int m; } math2[] = {
    {K_pow, RT_M_POW}, {K_atan2, RT_M_ATAN2}, {K_mod, RT_M_MOD}, {K_div, RT_M_DIVI},
};

static void nargs(Cc *cc, const Ast *e, unsigned lo, unsigned hi)
{
    if (e->nkids >= lo && e->nkids <= hi) return;
    const char *nm = kw_name((KwId)e->op);
    if (lo == hi)
        fail(cc, e->span, "'%s' takes %u argument%s, not %u", nm, lo, lo == 1 ? "" : "s", e->nkids);
    fail(cc, e->span, "'%s' takes %u to %u arguments, not %u", nm, lo, hi, e->nkids);
}

static void select_call(Cc *cc, const Ast *e)
{
    nargs(cc, e, 3, 4);
    int t = new_slot(cc, 1);
    expr(cc, e->kids[0]);
    emit(cc, RT_OP_STLOC, t, 0);
    int base = cc->sp;
    emit(cc, RT_OP_LOCAL, t, 0);
    int jneg = emit(cc, RT_OP_JLT0, 0, 0);
    int jpos = -1;
    if (e->nkids == 4) {
        emit(cc, RT_OP_LOCAL, t, 0);
        jpos = emit(cc, RT_OP_JGT0, 0, 0);
    }
    expr(cc, e->kids[2]);                    /* == 0 (three arguments: >= 0) */
    int jend1 = emit(cc, RT_OP_JMP, 0, 0);
    cc->sp = base;
    cc->code[jneg].a = label(cc);
    expr(cc, e->kids[1]);                    /* < 0 */
    int jend2 = -1;
    if (e->nkids == 4) {
        jend2 = emit(cc, RT_OP_JMP, 0, 0);
        cc->sp = base;
        cc->code[jpos].a = label(cc);
        expr(cc, e->kids[3]);                /* > 0 */
    }
    int end = label(cc);
    cc->code[jend1].a = end;
    if (jend2 >= 0) cc->code[jend2].a = end;
    cc->nslots--;
}

static void seq_call(Cc *cc, const Ast *e, int prod)
{
    nargs(cc, e, 4, 4);
    const Ast *var = e->kids[0];
    if (var->kind != A_IDENT && var->kind != A_CONST)
        fail(cc, var->span, "'%s' needs an iteration variable name first", kw_name((KwId)e->op));
    int s = new_slot(cc, 2);
    push_const(cc, prod ? 1.0 : 0.0);
    expr(cc, e->kids[1]);
    emit(cc, RT_OP_STLOC, s, 0);
    expr(cc, e->kids[2]);
    emit(cc, RT_OP_STLOC, s + 1, 0);
    if (cc->nbound >= CC_MAX_LOCALS) fail(cc, e->span, "too many local variables in function");
    cc->loc[cc->nbound].name = node_name(var);
    cc->loc[cc->nbound].slot = s;
    cc->nbound++;
    int top = label(cc);
    int test = emit(cc, RT_OP_LOOP, s, 0);
    expr(cc, e->kids[3]);
    emit(cc, prod ? RT_OP_MUL : RT_OP_ADD, 0, 0);
    emit(cc, RT_OP_INC, s, 0);
    emit(cc, RT_OP_JMP, top, 0);
    cc->code[test].b = label(cc);
    cc->nbound--;
    cc->nslots -= 2;
}

static void kw_call(Cc *cc, const Ast *e)
{
    for (size_t i = 0; i < sizeof math1 / sizeof *math1; i++)
        if (e->op == (int)math1[i].kw) {
            nargs(cc, e, 1, 1);
            expr(cc, e->kids[0]);
            emit_un(cc, RT_OP_F1, math1[i].m);
            return;
        }
    for (size_t i = 0; i < sizeof math2 / sizeof *math2; i++)
        if (e->op == (int)math2[i].kw) {
            nargs(cc, e, 2, 2);
            expr(cc, e->kids[0]);
            expr(cc, e->kids[1]);
            emit_bin(cc, RT_OP_F2, math2[i].m);
            return;
        }
    switch (e->op) {
    case K_min: case K_max:
        if (e->nkids < 1) nargs(cc, e, 2, 2);
        expr(cc, e->kids[0]);
        for (uint32_t i = 1; i < e->nkids; i++) {
            expr(cc, e->kids[i]);
            emit_bin(cc, e->op == K_min ? RT_OP_MIN : RT_OP_MAX, 0);
        }
        return;
    case K_select: select_call(cc, e); return;
    case K_sum: seq_call(cc, e, 0); return;
    case K_prod: seq_call(cc, e, 1); return;
    case K_internal:
        fail(cc, e->span, "internal() must be the whole body of a function");
    default:
        if (uses_vars(cc, e))
            fail(cc, e->span, "'%s' cannot be used in a function", kw_name((KwId)e->op));
        eval_now(cc, e);
    }
}

static void call(Cc *cc, const Ast *e)
{
    if (!e->str) { kw_call(cc, e); return; }
    Value *v = ev_lookup(cc->ev, e->str);
    if (!v) fail(cc, e->span, "undeclared identifier '%s'", e->str);
    if (v->kind == V_FUNCTION) { user_call(cc, e, v->u.fn, -1); return; }
    if (v->kind == V_MACRO) {           /* called once, now (POV-Ray) */
        if (uses_vars(cc, e))
            fail(cc, e->span, "function parameters cannot be passed to macro '%s'", e->str);
        eval_now(cc, e);
        return;
    }
    fail(cc, e->span, "'%s' is %s, not a function", e->str, ev_value_desc(v));
}

static void ident(Cc *cc, const Ast *e, const char *nm)
{
    int i = param_index(cc->fn, nm);
    if (i >= 0) { emit(cc, RT_OP_PARAM, i, 0); return; }
    int s = local_slot(cc, nm);
    if (s >= 0) { emit(cc, RT_OP_LOCAL, s, 0); return; }
    Value tmp, *v;
    if (e->kind == A_CONST) {
        if (!ev_const_value(cc->ev, e->op, &tmp))
            fail(cc, e->span, "'%s' cannot be used in a function", nm);
        v = &tmp;
    } else {
        v = ev_lookup(cc->ev, nm);
        if (!v) fail(cc, e->span, "undeclared identifier '%s'", nm);
    }
    if (v->kind == V_FLOAT) { push_const(cc, v->u.f); return; }
    if (v->kind == V_FUNCTION) fail(cc, e->span, "function '%s' needs its arguments", nm);
    fail(cc, e->span, "'%s' is %s; functions work on floats", nm, ev_value_desc(v));
}

static void cond(Cc *cc, const Ast *e)
{
    expr(cc, e->kids[0]);
    int jz = emit(cc, RT_OP_JZ, 0, 0);
    int base = cc->sp;
    expr(cc, e->kids[1]);
    int jend = emit(cc, RT_OP_JMP, 0, 0);
    cc->sp = base;
    cc->code[jz].a = label(cc);
    expr(cc, e->kids[2]);
    cc->code[jend].a = label(cc);
}

static void expr(Cc *cc, const Ast *e)
{
    switch (e->kind) {
    case A_NUM: push_const(cc, e->num); return;
    case A_IDENT: ident(cc, e, e->str); return;
    case A_CONST: ident(cc, e, kw_name((KwId)e->op)); return;
    case A_UNARY:
        expr(cc, e->kids[0]);
        if (e->op == '-') emit_un(cc, RT_OP_NEG, 0);
        else if (e->op == '!') emit_un(cc, RT_OP_NOT, 0);
        return;
    case A_BINARY: {
        int op;
        switch (e->op) {
        case '+': op = RT_OP_ADD; break;
        case '-': op = RT_OP_SUB; break;
        case '*': op = RT_OP_MUL; break;
        case '/': op = RT_OP_DIV; break;
        case '<': op = RT_OP_LT; break;
        case '>': op = RT_OP_GT; break;
        case AST_LE: op = RT_OP_LE; break;
        case AST_GE: op = RT_OP_GE; break;
        case AST_EQ: op = RT_OP_EQ; break;
        case AST_NE: op = RT_OP_NE; break;
        case '&': op = RT_OP_AND; break;
        case '|': op = RT_OP_OR; break;
        default: fail(cc, e->span, "unknown operator in function");
        }
        expr(cc, e->kids[0]);
        expr(cc, e->kids[1]);
        emit_bin(cc, op, 0);
        return;
    }
    case A_COND: cond(cc, e); return;
    case A_CALL: call(cc, e); return;
    case A_DOT: dot(cc, e); return;
    default:
        if (!ev_is_expr(e) && e->kind != A_IF && e->kind != A_IFDEF && e->kind != A_SWITCH)
            fail(cc, e->span, "expected a float expression in the function");
        if (uses_vars(cc, e)) fail(cc, e->span, "functions work on floats, not vectors or colors");
        eval_now(cc, e);
    }
}

/* ---- natives: pattern, pigment and transform functions ------------------------------------ */

static void native_pigment(const void *ctx, const double *a, double out[5])
{
    RgColor c = rt_pigment_color((const RgPigment *)ctx, v3(a[0], a[1], a[2]));
    out[0] = c.r; out[1] = c.g; out[2] = c.b; out[3] = c.f; out[4] = c.t;
}

static void native_pattern(const void *ctx, const double *a, double out[5])
{
    const RgPigment *p = ctx;
    V3 pt = v3(a[0], a[1], a[2]);
    if (p->kind != RG_PIG_PATTERN || !p->pattern) { out[0] = 0.0; return; }
    if (p->xf) pt = xf_inv_point(p->xf, pt);
    out[0] = rt_pattern_eval(&((const RtPigmentPattern *)p->pattern)->pat, pt);
}

static void native_transform(const void *ctx, const double *a, double out[5])
{
    V3 r = xf_point((const Xform *)ctx, v3(a[0], a[1], a[2]));
    out[0] = r.x; out[1] = r.y; out[2] = r.z;
}

static RtFn *new_fn(Ev *ev, RtFnKind kind, int nparams, int ncomp)
{
    RtFn *f = arena_alloc(ev->arena, sizeof *f);
    memset(f, 0, sizeof *f);
    f->kind = kind;
    f->nparams = nparams;
    f->ncomp = ncomp;
    return f;
}

/* ---- spline functions: function { spline { [linear_spline|quadratic_spline|cubic_spline|
 * natural_spline] T, V ... } } (POV-Ray 3.7's interpolation; no extrapolation) -------------- */

enum { SPL_LINEAR, SPL_QUADRATIC, SPL_NATURAL, SPL_CUBIC };

typedef struct FnSpline {
    int type, n, terms;
    double *par;        /* n ascending parameters */
    double (*vec)[5];   /* n values */
    double (*m)[5];     /* natural_spline: second derivatives */
} FnSpline;

static double spl_linear(const FnSpline *s, int i, int k, double p)
{
    double p1 = s->par[i], p2 = s->par[i + 1], v1 = s->vec[i][k], v2 = s->vec[i + 1][k];
    return (p - p1) * (v2 - v1) / (p2 - p1) + v1;
}

static double spl_quadratic(const FnSpline *s, int i, int k, double p)
{
    double p1 = s->par[i - 1], p2 = s->par[i], p3 = s->par[i + 1];
    double v1 = s->vec[i - 1][k], v2 = s->vec[i][k], v3 = s->vec[i + 1][k];
    double n = (p2 - p1) * (p3 - p1) * (p3 - p2);
    double a = (-p2 * v1 + p3 * v1 + p1 * v2 - p3 * v2 - p1 * v3 + p2 * v3) / n;
    double b = (p2 * p2 * v1 - p3 * p3 * v1 - p1 * p1 * v2 + p3 * p3 * v2 + p1 * p1 * v3 - p2 * p2 * v3) / n;
    double c = (-p2 * p2 * p3 * v1 + p2 * p3 * p3 * v1 + p1 * p1 * p3 * v2 - p1 * p3 * p3 * v2 -
                p1 * p1 * p2 * v3 + p1 * p2 * p2 * v3) / n;
    return (a * p + b) * p + c;
}

static double spl_natural(const FnSpline *s, int i, int k, double p)
{
    double h = s->par[i + 1] - s->par[i], d = p - s->par[i];
    double t = s->m[i][k] / 2.0 + (d * (s->m[i + 1][k] - s->m[i][k])) / (6.0 * h);
    t = -(h / 6.0) * (s->m[i + 1][k] + 2.0 * s->m[i][k]) + (s->vec[i + 1][k] - s->vec[i][k]) / h + d * t;
    return s->vec[i][k] + d * t;
}

static double spl_catmull_rom(const FnSpline *s, int i, int k, double p)
{
    const double *t = s->par;
    double dt = t[i + 1] - t[i], u = (p - t[i]) / dt;
    double v0 = s->vec[i - 1][k], v1 = s->vec[i][k], v2 = s->vec[i + 1][k], v3 = s->vec[i + 2][k];
    double d0 = ((v1 - v0) / (t[i] - t[i - 1]) + (v2 - v1) / (t[i + 1] - t[i])) / 2.0 * dt;
    double d1 = ((v3 - v2) / (t[i + 2] - t[i + 1]) + (v2 - v1) / (t[i + 1] - t[i])) / 2.0 * dt;
    return v1 * (2 * u * u * u - 3 * u * u + 1) + v2 * (3 * u * u - 2 * u * u * u) +
           d0 * (u * u * u - 2 * u * u + u) + d1 * (u * u * u - u * u);
}

/* the first entry with a parameter greater than t (0 before the first, n after the last) */
static int spl_find(const FnSpline *s, double t)
{
    if (t <= s->par[0]) return 0;
    if (t >= s->par[s->n - 1]) return s->n;
    int lo = 0, hi = s->n - 1;      /* par[lo] < t <= par[hi] */
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (t > s->par[mid]) lo = mid;
        else hi = mid;
    }
    return hi;
}

static void native_spline(const void *ctx, const double *a, double out[5])
{
    const FnSpline *s = ctx;
    double p = a[0];
    if (s->n == 1) { memcpy(out, s->vec[0], sizeof(double) * 5); return; }
    int i = spl_find(s, p);
    for (int k = 0; k < 5; k++) {
        double v;
        if (s->type == SPL_CUBIC) {
            if (s->n == 2) v = (s->vec[0][k] + s->vec[1][k]) / 2.0;
            else if (i < 2) v = s->vec[1][k];
            else if (i >= s->n - 1) v = s->vec[s->n - 2][k];
            else v = spl_catmull_rom(s, i - 1, k, p);
        } else if (i == 0) {
            v = s->vec[0][k];
        } else if (i >= s->n) {
            v = s->vec[s->n - 1][k];
        } else if (s->type == SPL_LINEAR || (s->type == SPL_QUADRATIC && s->n == 2)) {
            v = spl_linear(s, i - 1, k, p);
        } else if (s->type == SPL_QUADRATIC) {
            v = spl_quadratic(s, i > 1 ? i - 1 : i, k, p);
        } else {
            v = spl_natural(s, i - 1, k, p);
        }
        out[k] = v;
    }
}

static void spl_natural_setup(Ev *ev, FnSpline *s)
{
    int n = s->n;
    s->m = arena_alloc(ev->arena, sizeof *s->m * (size_t)n);
    memset(s->m, 0, sizeof *s->m * (size_t)n);
    if (n < 3) return;
    double h[n], b[n], u[n], v[n];
    for (int k = 0; k < 5; k++) {
        for (int i = 0; i <= n - 2; i++) {
            h[i] = s->par[i + 1] - s->par[i];
            b[i] = (s->vec[i + 1][k] - s->vec[i][k]) / h[i];
        }
        u[1] = 2 * (h[0] + h[1]);
        v[1] = 6 * (b[1] - b[0]);
        for (int i = 2; i <= n - 2; i++) {
            u[i] = 2 * (h[i] + h[i - 1]) - (h[i - 1] * h[i - 1]) / u[i - 1];
            v[i] = 6 * (b[i] - b[i - 1]) - (h[i - 1] * v[i - 1]) / u[i - 1];
        }
        s->m[n - 1][k] = 0;
        for (int i = n - 2; i > 0; i--) s->m[i][k] = (v[i] - h[i] * s->m[i + 1][k]) / u[i];
        s->m[0][k] = 0;
    }
}

static RtFn *compile_spline(Ev *ev, const Ast *b)
{
    FnSpline *s = arena_alloc(ev->arena, sizeof *s);
    memset(s, 0, sizeof *s);
    int cap = 16;
    s->par = arena_alloc(ev->arena, sizeof *s->par * (size_t)cap);
    s->vec = arena_alloc(ev->arena, sizeof *s->vec * (size_t)cap);
    s->terms = 2;
    EvCursor c;
    ev_cursor_init(ev, &c, b);
    const Ast *it;
    while ((it = ev_peek(ev, &c))) {
        if (it->kind == A_KW) {
            ev_next(ev, &c);
            switch (it->op) {
            case K_linear_spline: s->type = SPL_LINEAR; break;
            case K_quadratic_spline: s->type = SPL_QUADRATIC; break;
            case K_cubic_spline: s->type = SPL_CUBIC; break;
            case K_natural_spline: s->type = SPL_NATURAL; break;
            default: bld_unexpected(ev, it, "spline");
            }
            continue;
        }
        double t = ev_next_float(ev, &c);
        const Ast *vi = ev_peek(ev, &c);
        if (!vi) ev_error(ev, c.last, "spline: a parameter needs a value after it");
        Value v;
        ev_next_value(ev, &c, &v);
        double w[5] = {0, 0, 0, 0, 0};
        int terms;
        if (v.kind == V_FLOAT) {          /* a float is promoted to every component */
            for (int k = 0; k < 5; k++) w[k] = v.u.f;
            terms = 1;
        }
        else if (v.kind == V_VECTOR || v.kind == V_COLOR) {
            terms = v.kind == V_COLOR ? 5 : v.n;
            memcpy(w, v.u.v, sizeof w);
        } else {
            ev_error(ev, vi->span, "spline: expected a float or vector, not %s", ev_value_desc(&v));
        }
        if (terms > s->terms) s->terms = terms;
        /* sorted insert; an equal parameter replaces the entry */
        int i = 0;
        while (i < s->n && s->par[i] < t) i++;
        if (i < s->n && s->par[i] == t) { memcpy(s->vec[i], w, sizeof w); continue; }
        if (s->n == cap) {
            int nc = cap * 2;
            double *np = arena_alloc(ev->arena, sizeof *np * (size_t)nc);
            double (*nv)[5] = arena_alloc(ev->arena, sizeof *nv * (size_t)nc);
            memcpy(np, s->par, sizeof *np * (size_t)s->n);
            memcpy(nv, s->vec, sizeof *nv * (size_t)s->n);
            s->par = np;
            s->vec = nv;
            cap = nc;
        }
        memmove(&s->par[i + 1], &s->par[i], sizeof *s->par * (size_t)(s->n - i));
        memmove(&s->vec[i + 1], &s->vec[i], sizeof *s->vec * (size_t)(s->n - i));
        s->par[i] = t;
        memcpy(s->vec[i], w, sizeof w);
        s->n++;
    }
    if (s->n == 0) ev_error(ev, b->span, "spline: no entries");
    if (s->type == SPL_NATURAL) spl_natural_setup(ev, s);
    RtFn *f = new_fn(ev, RT_FN_NATIVE, 1, s->terms);
    f->native = native_spline;
    f->native_ctx = s;
    return f;
}

/* `function { pigment {...} }`, `function { pattern {...} }`, `function { transform {...} }` */
static void compile_block(Ev *ev, EvFunc *fn, const Ast *b)
{
    if (b->op == K_pigment || b->op == K_pattern) {
        RgPigment *pig = bld_pigment(ev, b, NULL);
        RtFn *f = new_fn(ev, RT_FN_NATIVE, 3, b->op == K_pigment ? 5 : 1);
        f->native = b->op == K_pigment ? native_pigment : native_pattern;
        f->native_ctx = pig;
        fn->prog = f;
        fn->nparams = 3;
        return;
    }
    if (b->op == K_transform && fn->xf) {
        RtFn *f = new_fn(ev, RT_FN_NATIVE, 3, 3);
        f->native = native_transform;
        f->native_ctx = fn->xf;
        fn->prog = f;
        fn->nparams = 3;
        return;
    }
    if (b->op == K_spline) {
        fn->prog = compile_spline(ev, b);
        fn->nparams = 1;
        return;
    }
    fn->cerr = "this kind of function is not supported yet";
    fn->cerr_at = b->span;
}

void ev_fn_compile(Ev *ev, EvFunc *fn)
{
    fn->prog = NULL;
    fn->cerr = NULL;
    const Ast *node = fn->node;
    int declared = node->op;
    const Ast *body = node->kids[declared == -2 ? 2 : declared < 0 ? 0 : declared];
    const Ast *e = fn->expr;
    if (!e) {
        if (body && body->kind == A_LIST && body->nkids == 1) body = body->kids[0];
        if (body && body->kind == A_BLOCK) compile_block(ev, fn, body);
        return;
    }
    if (fn->internal >= 0) {
        int n = fn->internal, np = rt_fn_internal_nparams(n);
        if (np < 0 || !rt_fn_internal_known(n)) {
            char buf[160];
            if (np < 0) snprintf(buf, sizeof buf, "there is no internal function %d", n);
            else snprintf(buf, sizeof buf, "internal function %d (%s) is not implemented yet", n,
                          rt_fn_internal_name(n));
            char *m = arena_alloc(ev->arena, strlen(buf) + 1);
            strcpy(m, buf);
            fn->cerr = m;
            fn->cerr_at = e->span;
            if (np >= 0) fn->nparams = np;
            return;
        }
        RtFn *f = new_fn(ev, RT_FN_INTERNAL, np, 1);
        f->internal = n;
        f->noise_generator = &ev->scene->globals.noise_generator;
        fn->prog = f;
        fn->nparams = np;
        return;
    }
    if (fn->nparams > RT_FN_MAX_PARAMS) {
        fn->cerr = "too many parameters (POV-Ray allows 56)";
        fn->cerr_at = node->span;
        return;
    }
    Cc cc_store;
    Cc *cc = &cc_store;
    memset(cc, 0, sizeof *cc);
    cc->ev = ev;
    cc->fn = fn;
    if (setjmp(cc->fail) == 0) {
        expr(cc, e);
        RtFn *f = new_fn(ev, RT_FN_CODE, fn->nparams, 1);
        RtFnInsn *code = arena_alloc(ev->arena, sizeof *code * (size_t)(cc->ncode ? cc->ncode : 1));
        memcpy(code, cc->code, sizeof *code * (size_t)cc->ncode);
        double *k = arena_alloc(ev->arena, sizeof *k * (size_t)(cc->nk ? cc->nk : 1));
        if (cc->nk) memcpy(k, cc->k, sizeof *k * (size_t)cc->nk);
        const RtFn **subs = arena_alloc(ev->arena, sizeof *subs * (size_t)(cc->nsubs ? cc->nsubs : 1));
        if (cc->nsubs) memcpy(subs, cc->subs, sizeof *subs * (size_t)cc->nsubs);
        f->code = code;
        f->ncode = cc->ncode;
        f->k = k;
        f->nk = cc->nk;
        f->subs = subs;
        f->nsubs = cc->nsubs;
        f->nlocals = cc->maxslots;
        f->maxstack = cc->maxsp + 1;
        fn->prog = f;
    } else {
        size_t n = strlen(cc->msg) + 1;
        char *m = arena_alloc(ev->arena, n);
        memcpy(m, cc->msg, n);
        fn->cerr = m;
        fn->cerr_at = cc->at;
    }
}
