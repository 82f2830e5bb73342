/* expr.c — expression evaluation: literals, identifiers, operators, dot access, indexing, calls. */
/* Operators follow POV's promotion rules; also colour prefixes and array literals. */
#include <string.h>
#include <math.h>
#include <time.h>
#include "eval/evcore.h"

#define EV_EPSILON 1e-10

int ev_is_expr(const Ast *n)
{
    switch (n->kind) {
    case A_NUM: case A_STR: case A_IDENT: case A_CONST: case A_VEC: case A_UNARY:
    case A_BINARY: case A_COND: case A_CALL: case A_INDEX: case A_DOT: case A_PREFIX:
    case A_ARRAY: case A_INIT: case A_FUNCTION:
        return 1;
    default:
        return 0;
    }
}

/* ---- constants ---------------------------------------------------------------------- */

int ev_const_value(Ev *ev, int kw, Value *out)
{
    double f;
    out->kind = V_VECTOR;
    out->n = 3;
    memset(out->u.v, 0, sizeof out->u.v);
    switch (kw) {
    case K_x: out->u.v[0] = 1; return 1;
    case K_y: out->u.v[1] = 1; return 1;
    case K_z: out->u.v[2] = 1; return 1;
    case K_u: out->n = 2; out->u.v[0] = 1; return 1;
    case K_v: out->n = 2; out->u.v[1] = 1; return 1;
    case K_t: out->n = 4; out->u.v[3] = 1; return 1;
    case K_pi: f = 3.1415926535897932384626; break;
    case K_true: case K_yes: case K_on: f = 1; break;
    case K_false: case K_no: case K_off: f = 0; break;
    case K_clock: f = ev->opt.clock; break;
    case K_clock_delta: f = ev->opt.clock_delta; break;   /* the animation words: the CLI */
    case K_clock_on: f = ev->opt.clock_on; break;         /* fills them (cli/anim.c) */
    case K_initial_clock: f = ev->opt.initial_clock; break;
    case K_final_clock: f = ev->opt.final_clock; break;
    case K_initial_frame: f = ev->opt.initial_frame; break;
    case K_final_frame: f = ev->opt.final_frame; break;
    case K_frame_number: f = ev->opt.frame_number; break;
    case K_image_width: f = ev->opt.image_width; break;
    case K_image_height: f = ev->opt.image_height; break;
    case K_version: f = ev->scene->globals.version; break;
    case K_now: f = ((double)time(NULL) - 946684800.0) / 86400.0; break;
    default: return 0;
    }
    ev_set_float(out, f);
    return 1;
}

/* ---- promotion and arithmetic ------------------------------------------------------- */

static int is_num(const Value *v)
{
    return v->kind == V_FLOAT || v->kind == V_VECTOR || v->kind == V_COLOR;
}

static void need_num(Ev *ev, const Ast *at, const Value *v, const char *what)
{
    if (!is_num(v))
        ev_error(ev, at->span, "%s needs a number, not %s", what, ev_value_desc(v));
}

/* Expands a float/vector/colour to n components (floats to all, vectors padded with 0). */
static void widen(const Value *v, int n, double out[5])
{
    for (int i = 0; i < 5; i++) out[i] = 0;
    if (v->kind == V_FLOAT) {
        for (int i = 0; i < n; i++) out[i] = v->u.f;
        return;
    }
    int m = v->kind == V_COLOR ? 5 : v->n;
    for (int i = 0; i < m && i < 5; i++) out[i] = v->u.v[i];
}

/* The common kind of a binary operation on a vector or colour: both operands widened into x
 * and y, out's kind and size set (a colour wins, else the longer vector); returns the size. */
static int promote(const Value *a, const Value *b, double x[5], double y[5], Value *out)
{
    int n;
    VKind k;
    if (a->kind == V_COLOR || b->kind == V_COLOR) { k = V_COLOR; n = 5; }
    else {
        k = V_VECTOR;
        int na = a->kind == V_VECTOR ? a->n : 0, nb = b->kind == V_VECTOR ? b->n : 0;
        n = na > nb ? na : nb;
    }
    widen(a, n, x);
    widen(b, n, y);
    out->kind = k;
    out->n = n;
    return n;
}

static void arith(Ev *ev, const Ast *e, int op, const Value *a, const Value *b, Value *out)
{
    const char *opname = op == '+' ? "'+'" : op == '-' ? "'-'" : op == '*' ? "'*'" : "'/'";
    need_num(ev, e, a, opname);
    need_num(ev, e, b, opname);
    if (a->kind == V_FLOAT && b->kind == V_FLOAT) {
        double x = a->u.f, y = b->u.f, r;
        switch (op) {
        case '+': r = x + y; break;
        case '-': r = x - y; break;
        case '*': r = x * y; break;
        default:
            if (y == 0) ev_warning(ev, e->span, "division by zero");
            r = x / y;
            break;
        }
        ev_set_float(out, r);
        return;
    }
    double x[5], y[5];
    int n = promote(a, b, x, y, out);
    int warned = 0;
    for (int i = 0; i < 5; i++) {
        double r = 0;
        if (i < n) {
            switch (op) {
            case '+': r = x[i] + y[i]; break;
            case '-': r = x[i] - y[i]; break;
            case '*': r = x[i] * y[i]; break;
            default:
                if (y[i] == 0 && !warned) { ev_warning(ev, e->span, "division by zero"); warned = 1; }
                r = x[i] / y[i];
                break;
            }
        }
        out->u.v[i] = r;
    }
}

/* ---- comparisons and logic ---------------------------------------------------------- */

static const char *op_name(int op)
{
    switch (op) {
    case '<': return "'<'";
    case '>': return "'>'";
    case AST_LE: return "'<='";
    case AST_GE: return "'>='";
    case AST_EQ: return "'='";
    case AST_NE: return "'!='";
    case '&': return "'&'";
    default: return "'|'";
    }
}

/* One relational or logical operator on two numbers, as POV-Ray: `=`, `!=`, `<=` and `>=`
 * treat values within 1e-10 as equal, `<` and `>` are exact. */
static double rel1(int op, double x, double y)
{
    int eq = fabs(x - y) <= EV_EPSILON;
    switch (op) {
    case '<': return x < y;
    case '>': return x > y;
    case AST_LE: return x <= y || eq;
    case AST_GE: return x >= y || eq;
    case AST_EQ: return eq;
    case AST_NE: return !eq;
    case '&': return fabs(x) > EV_EPSILON && fabs(y) > EV_EPSILON;
    default: return fabs(x) > EV_EPSILON || fabs(y) > EV_EPSILON;
    }
}

/* Comparisons and & | on numbers: floats give 0 or 1; vectors and colours are compared
 * component by component with arithmetic's promotion (POV-Ray: (2 < <1,2,3>) is <0,0,1>). */
static void componentwise(Ev *ev, const Ast *e, const Value *a, const Value *b, Value *out)
{
    (void)ev;
    if (a->kind == V_FLOAT && b->kind == V_FLOAT) {
        ev_set_float(out, rel1(e->op, a->u.f, b->u.f));
        return;
    }
    double x[5], y[5];
    int n = promote(a, b, x, y, out);
    for (int i = 0; i < 5; i++) out->u.v[i] = i < n ? rel1(e->op, x[i], y[i]) : 0;
}

/* POV-Ray 3.7 compares two strings with = != < <= > >= (byte order, as strcmp; 0 or 1); a
 * string is compared only with a string. */
static void str_compare(Ev *ev, const Ast *e, const Value *a, const Value *b, Value *out)
{
    const char *op = op_name(e->op);
    if (a->kind != V_STRING)
        ev_error(ev, e->kids[1]->span, "%s compares a number only with a number, not %s", op,
                 ev_value_desc(b));
    if (b->kind != V_STRING)
        ev_error(ev, e->kids[1]->span, "%s compares a string only with a string, not %s", op,
                 ev_value_desc(b));
    const EvString *x = a->u.s, *y = b->u.s;
    uint32_t m = x->len < y->len ? x->len : y->len;
    int c = memcmp(x->s, y->s, m);
    if (c == 0) c = x->len < y->len ? -1 : x->len > y->len ? 1 : 0;
    int r;
    switch (e->op) {
    case '<': r = c < 0; break;
    case '>': r = c > 0; break;
    case AST_LE: r = c <= 0; break;
    case AST_GE: r = c >= 0; break;
    case AST_EQ: r = c == 0; break;
    default: r = c != 0; break;
    }
    ev_set_float(out, r);
}

/* ---- dot access -------------------------------------------------------------------- */

static void dot(Ev *ev, const Ast *e, const Value *a, Value *out)
{
    const char *m = e->str ? e->str : "";
    int idx = -1;
    if (!strcmp(m, "x") || !strcmp(m, "u") || !strcmp(m, "red")) idx = 0;
    else if (!strcmp(m, "y") || !strcmp(m, "v") || !strcmp(m, "green")) idx = 1;
    else if (!strcmp(m, "z") || !strcmp(m, "blue")) idx = 2;
    else if (!strcmp(m, "t") || !strcmp(m, "filter")) idx = 3;
    else if (!strcmp(m, "transmit")) idx = 4;
    else if (!strcmp(m, "gray") || !strcmp(m, "grey")) idx = 5;
    else ev_error(ev, e->span, "unknown member '.%s' (expected x, y, z, t, u, v, red, green, "
                  "blue, filter, transmit or gray)", m);
    if (a->kind != V_VECTOR && a->kind != V_COLOR)
        ev_error(ev, e->span, "'.%s' needs a vector or color, not %s", m, ev_value_desc(a));
    int n = a->kind == V_COLOR ? 5 : a->n;
    if (idx == 5) {
        if (n < 3) ev_error(ev, e->span, "'.%s' needs at least 3 components", m);
        ev_set_float(out, a->u.v[0] * 0.297 + a->u.v[1] * 0.589 + a->u.v[2] * 0.114);
        return;
    }
    if (idx >= n)
        ev_error(ev, e->span, "'.%s' is out of range for a %d-component vector", m, n);
    ev_set_float(out, a->u.v[idx]);
}

/* ---- colour prefixes --------------------------------------------------------------- */

static double srgb_decode(double c)
{
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

static void prefix(Ev *ev, const Ast *e, Value *out)
{
    Value a;
    ev_eval(ev, e->kids[0], &a);
    int k = e->op;
    if (k == K_color || k == K_colour) {
        RgColor c = ev_value_to_color(ev, e->kids[0]->span, &a);
        if (a.kind == V_FLOAT) c.f = c.t = a.u.f;   /* POV: `color 0.5` sets all five */
        out->kind = V_COLOR; out->n = 5;
        out->u.v[0] = c.r; out->u.v[1] = c.g; out->u.v[2] = c.b; out->u.v[3] = c.f; out->u.v[4] = c.t;
        return;
    }
    int want, srgb = 0, fpos = -1, tpos = -1;
    switch (k) {
    case K_rgb: want = 3; break;
    case K_rgbf: want = 4; fpos = 3; break;
    case K_rgbt: want = 4; tpos = 3; break;
    case K_rgbft: want = 5; fpos = 3; tpos = 4; break;
    case K_srgb: want = 3; srgb = 1; break;
    case K_srgbf: want = 4; fpos = 3; srgb = 1; break;
    case K_srgbt: want = 4; tpos = 3; srgb = 1; break;
    case K_srgbft: want = 5; fpos = 3; tpos = 4; srgb = 1; break;
    default: ev_error(ev, e->span, "unknown color prefix");
    }
    if (!is_num(&a))
        ev_error(ev, e->kids[0]->span, "'%s' needs a float or vector, not %s",
                 kw_name((KwId)k), ev_value_desc(&a));
    double w[5];
    if (a.kind == V_COLOR) widen(&a, 5, w);
    else widen(&a, want, w);
    if (a.kind == V_VECTOR && a.n > want)
        ev_warning(ev, e->kids[0]->span, "'%s' uses %d components; the rest are ignored",
                   kw_name((KwId)k), want);
    out->kind = V_COLOR; out->n = 5;
    for (int i = 0; i < 3; i++) out->u.v[i] = srgb ? srgb_decode(w[i]) : w[i];
    out->u.v[3] = fpos >= 0 ? w[fpos] : (a.kind == V_COLOR ? w[3] : 0);
    out->u.v[4] = tpos >= 0 ? w[tpos] : (a.kind == V_COLOR ? w[4] : 0);
}

/* ---- arrays ------------------------------------------------------------------------ */

EvArray *ev_array_new(Ev *ev, int ndims, const int *dims, Span at)
{
    EvArray *a = arena_alloc(ev->arena, sizeof *a);
    uint64_t total = 1;
    if (ndims < 1 || ndims > 5) ev_error(ev, at, "arrays have 1 to 5 dimensions");
    a->ndims = ndims;
    for (int i = 0; i < ndims; i++) {
        if (dims[i] < 1) ev_error(ev, at, "array dimension must be at least 1, not %d", dims[i]);
        a->dims[i] = dims[i];
        total *= (uint64_t)dims[i];
        if (total > 100000000u) ev_error(ev, at, "array too large");
    }
    a->total = (uint32_t)total;
    a->el = arena_alloc(ev->arena, sizeof(Value) * a->total);
    return a;
}

static void init_elems(Ev *ev, EvArray *a, int d, uint32_t base, const Ast *init)
{
    if (!init || init->kind != A_INIT)
        ev_error(ev, init ? init->span : (Span){SRC_NONE, 0, 0},
                 "expected an array initializer '{ ... }' for dimension %d", d + 1);
    if ((int)init->nkids != a->dims[d])
        ev_error(ev, init->span, "array initializer has %u elements; dimension %d has size %d",
                 init->nkids, d + 1, a->dims[d]);
    uint32_t stride = 1;
    for (int i = d + 1; i < a->ndims; i++) stride *= (uint32_t)a->dims[i];
    for (uint32_t i = 0; i < init->nkids; i++) {
        const Ast *k = init->kids[i];
        if (d + 1 < a->ndims) init_elems(ev, a, d + 1, base + i * stride, k);
        else {
            Value v;
            if (k->kind == A_INIT)
                ev_error(ev, k->span, "too many nested initializers for a %d-dimensional array",
                         a->ndims);
            if (k->kind == A_BLOCK) bld_block_value(ev, k, &v);
            else ev_eval(ev, k, &v);
            ev_value_copy(ev, &a->el[base + i], &v);
        }
    }
}

static void array_lit(Ev *ev, const Ast *e, Value *out)
{
    int dims[5];
    int nd = e->op;
    if (nd < 1 || nd > 5) ev_error(ev, e->span, "arrays have 1 to 5 dimensions");
    for (int i = 0; i < nd; i++) {
        double f = ev_float(ev, e->kids[i]);
        dims[i] = (int)f;
        if (f < 1 || f > 1e8)
            ev_error(ev, e->kids[i]->span, "array dimension must be at least 1, not %g", f);
    }
    EvArray *a = ev_array_new(ev, nd, dims, e->span);
    const Ast *init = e->kids[nd];   /* kids[op]: A_INIT or NULL (ast.h) */
    if (init) init_elems(ev, a, 0, 0, init);
    out->kind = V_ARRAY;
    out->n = 0;
    out->u.a = a;
}

/* An A_INDEX chain: returns the element slot (may be uninitialised). */
static Value *index_slot(Ev *ev, const Ast *e, Value *tmp)
{
    const Ast *chain[6];
    int n = 0;
    const Ast *b = e;
    while (b->kind == A_INDEX && n < 6) { chain[n++] = b; b = b->kids[0]; }
    Value *base;
    if (b->kind == A_IDENT) {
        base = ev_lookup(ev, b->str);
        if (!base) ev_undeclared(ev, b->span, b->str);
    } else {
        ev_eval(ev, b, tmp);
        base = tmp;
    }
    if (base->kind != V_ARRAY)
        ev_error(ev, e->span, "indexing needs an array, not %s", ev_value_desc(base));
    EvArray *a = base->u.a;
    if (n != a->ndims)
        ev_error(ev, e->span, "array has %d dimension%s but %d ind%s given", a->ndims,
                 a->ndims == 1 ? "" : "s", n, n == 1 ? "ex is" : "ices are");
    uint32_t off = 0;
    for (int d = 0; d < n; d++) {
        const Ast *ix = chain[n - 1 - d];
        double f = ev_float(ev, ix->kids[1]);
        int i = (int)f;
        if (f < 0 || i >= a->dims[d])
            ev_error(ev, ix->kids[1]->span, "array index %d out of range (size %d)", (int)floor(f),
                     a->dims[d]);
        off = off * (uint32_t)a->dims[d] + (uint32_t)i;
    }
    return &a->el[off];
}

Value *ev_index_slot(Ev *ev, const Ast *e, Value *tmp) { return index_slot(ev, e, tmp); }

/* ---- the evaluator ----------------------------------------------------------------- */

static void ident(Ev *ev, const Ast *e, Value *out)
{
    Value *v = ev_lookup(ev, e->str);
    if (!v) ev_undeclared(ev, e->span, e->str);
    if (ev->core->any_deprecated) {
        Sym *s = evs_find(ev, e->str);
        if (s && s->deprecated && !(s->depr_once && s->depr_warned)) {
            s->depr_warned = 1;
            if (*s->deprecated) ev_warning(ev, e->span, "%s", s->deprecated);
            else ev_warning(ev, e->span, "'%s' is deprecated", e->str);
        }
    }
    if (v->kind == V_MACRO)
        ev_error(ev, e->span, "macro '%s' must be called with ( )", e->str);
    *out = *v;
}

static void call(Ev *ev, const Ast *e, Value *out)
{
    if (!e->str) { ev_builtin(ev, e, out); return; }
    Value *v = ev_lookup(ev, e->str);
    if (!v) ev_undeclared(ev, e->span, e->str);
    if (v->kind == V_MACRO) { ev_macro_value(ev, e, v->u.macro, out); return; }
    if (v->kind == V_FUNCTION) { ev_call_function(ev, e, v->u.fn, out); return; }
    ev_error(ev, e->span, "'%s' is %s, not a macro or function", e->str, ev_value_desc(v));
}

/* `( #if (C) A #else B #end )`, `#declare X = #include "f"`: the one value it yields */
static void directive_value(Ev *ev, const Ast *e, Value *out)
{
    const Ast *one = e;
    EvCursor *c = ev_vcursor_get(ev);
    c->block = e->span;
    c->last = e->span;
    ev_cursor_push(ev, c, &one, 1, LV_LIST, NULL, 0);
    const char *what = e->kind == A_INCLUDE ? "#include" : e->kind == A_SWITCH ? "#switch" :
                       e->kind == A_IF ? "#if" : e->op ? "#ifndef" : "#ifdef";
    int n = ev_cursor_one_value(ev, c, e->span, what, out);
    ev_vcursor_put(ev);
    if (n == 0) ev_error(ev, e->span, "%s used as a value produces no value", what);
}

void ev_eval(Ev *ev, const Ast *e, Value *out)
{
    Value a, b;
    if (!e) ev_error(ev, (Span){SRC_NONE, 0, 0}, "internal error: a missing expression");
    switch (e->kind) {
    case A_NUM: ev_set_float(out, e->num); return;
    case A_STR:
        out->kind = V_STRING; out->n = 0;
        out->u.s = ev_str_new(ev, e->str ? e->str : "", e->str ? (size_t)e->num : 0);
        return;
    case A_IDENT: ident(ev, e, out); return;
    case A_CONST:
        if (ev->core->fn_depth > 0) {  /* x, y, z ... may be function parameters */
            Frame *f = &ev->core->frames[ev->core->nframes - 1];
            if (f->kind == FR_FUNC) {
                const char *nm = kw_name((KwId)e->op);
                for (int i = 0; i < f->np; i++)
                    if (!strcmp(f->pnames[i], nm)) { *out = f->pvals[i]; return; }
            }
        }
        if (!ev_const_value(ev, e->op, out))
            ev_error(ev, e->span, "'%s' is not supported yet", kw_name((KwId)e->op));
        return;
    case A_VEC: {
        if (e->nkids < 2 || e->nkids > 5)
            ev_error(ev, e->span, "a vector has 2 to 5 components, not %u", e->nkids);
        out->kind = V_VECTOR;
        out->n = (int)e->nkids;
        double w[5] = {0, 0, 0, 0, 0};
        for (uint32_t i = 0; i < e->nkids; i++) w[i] = ev_float(ev, e->kids[i]);
        memcpy(out->u.v, w, sizeof w);
        return;
    }
    case A_UNARY:
        ev_eval(ev, e->kids[0], &a);
        if (e->op == '!') {
            need_num(ev, e->kids[0], &a, "'!'");
            *out = a;      /* POV-Ray: component-wise on vectors and colours */
            if (a.kind == V_FLOAT) out->u.f = fabs(a.u.f) <= EV_EPSILON ? 1.0 : 0.0;
            else for (int i = 0; i < 5; i++) out->u.v[i] = fabs(a.u.v[i]) <= EV_EPSILON ? 1.0 : 0.0;
            return;
        }
        need_num(ev, e, &a, e->op == '-' ? "unary '-'" : "unary '+'");
        *out = a;
        if (e->op == '-') {
            if (a.kind == V_FLOAT) out->u.f = -a.u.f;
            else for (int i = 0; i < 5; i++) out->u.v[i] = -a.u.v[i];
        }
        return;
    case A_BINARY:
        ev_eval(ev, e->kids[0], &a);
        if (e->op == '&' || e->op == '|') {
            /* POV-Ray evaluates both operands (no short-circuit): macro calls on the right
             * run and its errors are reported even when the left decides the result. */
            need_num(ev, e->kids[0], &a, e->op == '&' ? "'&'" : "'|'");
            ev_eval(ev, e->kids[1], &b);
            need_num(ev, e->kids[1], &b, e->op == '&' ? "'&'" : "'|'");
            componentwise(ev, e, &a, &b, out);
            return;
        }
        ev_eval(ev, e->kids[1], &b);
        switch (e->op) {
        case '+': case '-': case '*': case '/': arith(ev, e, e->op, &a, &b, out); return;
        default: break;
        }
        if (a.kind == V_STRING || b.kind == V_STRING) { str_compare(ev, e, &a, &b, out); return; }
        need_num(ev, e->kids[0], &a, op_name(e->op));
        need_num(ev, e->kids[1], &b, op_name(e->op));
        componentwise(ev, e, &a, &b, out);
        return;
    case A_COND:
        if (ev_bool(ev, e->kids[0])) ev_eval(ev, e->kids[1], out);
        else ev_eval(ev, e->kids[2], out);
        return;
    case A_CALL: call(ev, e, out); return;
    case A_INDEX: {
        Value *s = index_slot(ev, e, &a);
        if (s->kind == V_NONE)
            ev_error(ev, e->span, "array element has not been initialized");
        *out = *s;
        return;
    }
    case A_DOT:
        ev_eval(ev, e->kids[0], &a);
        dot(ev, e, &a, out);
        return;
    case A_PREFIX: prefix(ev, e, out); return;
    case A_ARRAY: array_lit(ev, e, out); return;
    case A_INIT: ev_error(ev, e->span, "an array initializer needs 'array[N]' before it");
    case A_FUNCTION: ev_make_function(ev, e, out); return;
    case A_BLOCK: bld_block_value(ev, e, out); return;
    case A_IF: case A_IFDEF: case A_SWITCH: case A_INCLUDE: directive_value(ev, e, out); return;
    case A_KW:
        ev_error(ev, e->span, "expected an expression, not '%s'", kw_name((KwId)e->op));
    default:
        ev_error(ev, e->span, "expected an expression");
    }
}

double ev_float(Ev *ev, const Ast *e)
{
    Value v;
    ev_eval(ev, e, &v);
    if (v.kind != V_FLOAT) ev_error(ev, e->span, "expected a float, not %s", ev_value_desc(&v));
    return v.u.f;
}

V3 ev_vector(Ev *ev, const Ast *e)
{
    Value v;
    ev_eval(ev, e, &v);
    if (v.kind == V_COLOR) ev_error(ev, e->span, "expected a vector, not a color");
    return ev_value_to_vector(ev, e->span, &v);
}

RgColor ev_color(Ev *ev, const Ast *e)
{
    Value v;
    ev_eval(ev, e, &v);
    return ev_value_to_color(ev, e->span, &v);
}

int ev_bool(Ev *ev, const Ast *e)
{
    return fabs(ev_float(ev, e)) > EV_EPSILON;
}

const char *ev_string(Ev *ev, const Ast *e)
{
    Value v;
    ev_eval(ev, e, &v);
    if (v.kind != V_STRING) ev_error(ev, e->span, "expected a string, not %s", ev_value_desc(&v));
    return v.u.s->s;
}
