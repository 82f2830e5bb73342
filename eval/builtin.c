/* builtin.c — POV-Ray 3.7's built-in float, vector and string functions (A_CALL by keyword). */
#include <string.h>
#include <stdlib.h>
#include <ctype.h>
#include <math.h>
#include <time.h>
#include "eval/evcore.h"
#include "render/accel.h"
#include "render/noise.h"
#include "render/shape.h"
#include "render/tolerance.h"
#include "render/xform.h"

static void nargs(Ev *ev, const Ast *e, unsigned lo, unsigned hi)
{
    if (e->nkids >= lo && e->nkids <= hi) return;
    const char *nm = kw_name((KwId)e->op);
    if (lo == hi)
        ev_error(ev, e->span, "'%s' takes %u argument%s, not %u", nm, lo, lo == 1 ? "" : "s",
                 e->nkids);
    if (hi > 100)
        ev_error(ev, e->span, "'%s' takes at least %u argument%s, not %u", nm, lo,
                 lo == 1 ? "" : "s", e->nkids);
    ev_error(ev, e->span, "'%s' takes %u to %u arguments, not %u", nm, lo, hi, e->nkids);
}

static double A(Ev *ev, const Ast *e, int i) { return ev_float(ev, e->kids[i]); }

static V3 AV(Ev *ev, const Ast *e, int i)
{
    Value v;
    ev_eval(ev, e->kids[i], &v);
    return ev_value_to_vector(ev, e->kids[i]->span, &v);
}

/* Argument i into *v; it must be of kind k ("a string" etc. names it in the error). */
static void arg_of(Ev *ev, const Ast *e, int i, VKind k, const char *what, Value *v)
{
    ev_eval(ev, e->kids[i], v);
    if (v->kind != k)
        ev_error(ev, e->kids[i]->span, "expected %s, not %s", what, ev_value_desc(v));
}

static const EvString *AS(Ev *ev, const Ast *e, int i)
{
    Value v;
    arg_of(ev, e, i, V_STRING, "a string", &v);
    return v.u.s;
}

static RgObject *AO(Ev *ev, const Ast *e, int i)
{
    Value v;
    arg_of(ev, e, i, V_OBJECT, "an object", &v);
    return v.u.obj;
}

static EvArray *AA(Ev *ev, const Ast *e, int i)
{
    Value v;
    arg_of(ev, e, i, V_ARRAY, "an array", &v);
    return v.u.a;
}

static void set_vec(Value *out, V3 r)
{
    out->kind = V_VECTOR;
    out->n = 3;
    memset(out->u.v, 0, sizeof out->u.v);
    out->u.v[0] = r.x; out->u.v[1] = r.y; out->u.v[2] = r.z;
}

static void set_str(Ev *ev, Value *out, const char *s, size_t n)
{
    out->kind = V_STRING;
    out->n = 0;
    out->u.s = ev_str_new(ev, s, n);
}

/* str(F, W, P): W > 0 minimum width, W < 0 zero padded, P < 0 six decimals. */
static int fmt_num(char *buf, size_t cap, double f, int w, int p)
{
    if (p < 0) p = 6;
    if (p > 60) p = 60;
    if (w > 200) w = 200;
    if (w < -200) w = -200;
    if (w < 0) return snprintf(buf, cap, "%0*.*f", -w, p, f);
    return snprintf(buf, cap, "%*.*f", w, p, f);
}

static void b_str(Ev *ev, const Ast *e, Value *out)
{
    nargs(ev, e, 3, 3);
    double f = A(ev, e, 0);
    int w = (int)A(ev, e, 1), p = (int)A(ev, e, 2);
    char buf[512];
    int n = fmt_num(buf, sizeof buf, f, w, p);
    if (n < 0) n = 0;
    if ((size_t)n >= sizeof buf) n = sizeof buf - 1;
    set_str(ev, out, buf, (size_t)n);
}

static void b_vstr(Ev *ev, const Ast *e, Value *out)
{
    nargs(ev, e, 5, 5);
    int nc = (int)A(ev, e, 0);
    Value v;
    ev_eval(ev, e->kids[1], &v);
    if (v.kind != V_FLOAT && v.kind != V_VECTOR && v.kind != V_COLOR)
        ev_error(ev, e->kids[1]->span, "expected a vector, not %s", ev_value_desc(&v));
    const EvString *sep = AS(ev, e, 2);
    int w = (int)A(ev, e, 3), p = (int)A(ev, e, 4);
    if (nc < 2 || nc > 5) ev_error(ev, e->kids[0]->span, "vstr: number of components must be 2 to 5");
    double c[5] = {0, 0, 0, 0, 0};
    if (v.kind == V_FLOAT) c[0] = v.u.f;   /* POV-Ray: vstr(3, 7, ...) is "7, 0, 0" */
    else {
        int m = v.kind == V_COLOR ? 5 : v.n;
        for (int i = 0; i < m; i++) c[i] = v.u.v[i];
    }
    char buf[5 * 256 + 5 * 64];
    size_t len = 0;
    for (int i = 0; i < nc; i++) {
        char nb[256];
        int n = fmt_num(nb, sizeof nb, c[i], w, p);
        if (n < 0) n = 0;
        if ((size_t)n >= sizeof nb) n = sizeof nb - 1;
        if (i && sep->len) {
            size_t sl = sep->len < 64 ? sep->len : 64;
            memcpy(buf + len, sep->s, sl);
            len += sl;
        }
        memcpy(buf + len, nb, (size_t)n);
        len += (size_t)n;
    }
    set_str(ev, out, buf, len);
}

static void b_concat(Ev *ev, const Ast *e, Value *out)
{
    nargs(ev, e, 1, 100000);
    const EvString *parts[e->nkids];
    size_t total = 0;
    for (uint32_t i = 0; i < e->nkids; i++) {
        parts[i] = AS(ev, e, (int)i);
        total += parts[i]->len;
    }
    EvString *r = arena_alloc(ev->arena, sizeof(EvString) + total + 1);
    r->len = (uint32_t)total;
    size_t off = 0;
    for (uint32_t i = 0; i < e->nkids; i++) {
        memcpy(r->s + off, parts[i]->s, parts[i]->len);
        off += parts[i]->len;
    }
    r->s[total] = 0;
    out->kind = V_STRING;
    out->n = 0;
    out->u.s = r;
}

static void b_substr(Ev *ev, const Ast *e, Value *out)
{
    nargs(ev, e, 3, 3);
    const EvString *s = AS(ev, e, 0);
    double pf = A(ev, e, 1), lf = A(ev, e, 2);
    long p = (long)pf, l = (long)lf;
    if (p < 1 || l < 0 || p - 1 + l > (long)s->len)
        ev_error(ev, e->span, "substr: position %ld and length %ld are out of range for a "
                 "string of length %u", p, l, s->len);
    set_str(ev, out, s->s + p - 1, (size_t)l);
}

static void b_case(Ev *ev, const Ast *e, Value *out, int upper)
{
    nargs(ev, e, 1, 1);
    const EvString *s = AS(ev, e, 0);
    EvString *r = ev_str_new(ev, s->s, s->len);
    for (uint32_t i = 0; i < r->len; i++)
        r->s[i] = (char)(upper ? toupper((unsigned char)r->s[i]) : tolower((unsigned char)r->s[i]));
    out->kind = V_STRING;
    out->n = 0;
    out->u.s = r;
}

static void b_datetime(Ev *ev, const Ast *e, Value *out)
{
    nargs(ev, e, 1, 2);
    double days = A(ev, e, 0);
    const char *fmt = e->nkids > 1 ? AS(ev, e, 1)->s : "%Y-%m-%d %H:%M:%SZ";
    time_t t = (time_t)946684800 + (time_t)floor(days * 86400.0 + 0.5);
    struct tm tm;
    gmtime_r(&t, &tm);
    char buf[512];
    size_t n = strftime(buf, sizeof buf, fmt, &tm);
    set_str(ev, out, buf, n);
}

static long toint(double f) { return (long)f; }

/* defined(IDENT) / defined(A[i]) */
static int is_defined(Ev *ev, const Ast *a)
{
    if (a->kind == A_IDENT) return ev_lookup(ev, a->str) != NULL;
    if (a->kind == A_INDEX) {
        const Ast *b = a;
        while (b->kind == A_INDEX) b = b->kids[0];
        if (b->kind == A_IDENT && !ev_lookup(ev, b->str)) return 0;
        Value tmp;
        Value *s = ev_index_slot(ev, a, &tmp);
        return s->kind != V_NONE;
    }
    if (a->kind == A_CONST || a->kind == A_KW) return 1;
    ev_error(ev, a->span, "defined() needs an identifier");
}

/* POV-Ray's stream generator: a 32-bit LCG, x' = 1812433253 x + 12345, scaled to [0, 1]. */
static uint32_t rand_step(uint32_t *state)
{
    *state = *state * 1812433253u + 12345u;
    return *state;
}

double ev_rand_next(Ev *ev, int stream, Span at)
{
    EvCore *c = ev->core;
    if (stream < 0 || stream >= c->nrng)
        ev_error(ev, at, "rand: %d is not a random stream made by seed()", stream);
    return (double)rand_step(&c->rng[stream]) / 4294967295.0;
}

static int new_stream(Ev *ev, double seedf)
{
    EvCore *c = ev->core;
    if (c->nrng == c->caprng) {
        int nc = c->caprng ? c->caprng * 2 : 16;
        uint32_t *r = arena_alloc(ev->arena, sizeof(uint32_t) * (size_t)nc);
        if (c->nrng) memcpy(r, c->rng, sizeof(uint32_t) * (size_t)c->nrng);
        c->rng = r;
        c->caprng = nc;
    }
    c->rng[c->nrng] = (uint32_t)(int32_t)(long)seedf;
    return c->nrng++;
}

/* The float functions of one float that are the C library's. */
static const struct { KwId kw; double (*fn)(double); } libm1[] = {
    {K_abs, fabs}, {K_acos, acos}, {K_acosh, acosh}, {K_asin, asin}, {K_asinh, asinh},
    {K_atan, atan}, {K_atanh, atanh}, {K_ceil, ceil}, {K_cos, cos}, {K_cosh, cosh},
    {K_exp, exp}, {K_floor, floor}, {K_int, trunc}, {K_ln, log}, {K_log, log10},
    {K_sin, sin}, {K_sinh, sinh}, {K_sqrt, sqrt}, {K_tan, tan}, {K_tanh, tanh},
};

/* trace(Object, Start, Direction [, Normal]): the first hit of the ray with the object (its
 * transforms, CSG, clipped_by and bounded_by included), as POV-Ray: <0,0,0> and a <0,0,0>
 * normal when there is none; the normal is the solid's outward one, not turned to the ray. */
static void b_trace(Ev *ev, const Ast *e, Value *out)
{
    nargs(ev, e, 3, 4);
    RgObject *o = AO(ev, e, 0);
    V3 start = AV(ev, e, 1), dir = AV(ev, e, 2);
    Value *nslot = NULL, tmp;
    if (e->nkids == 4) {
        const Ast *n = e->kids[3];
        if (n->kind == A_IDENT) {
            nslot = ev_lookup(ev, n->str);
            if (!nslot)
                ev_error(ev, n->span, "trace: the normal argument '%s' must be a declared "
                         "identifier", n->str);
        } else if (n->kind == A_INDEX) {
            nslot = ev_index_slot(ev, n, &tmp);
        } else {
            ev_error(ev, n->span, "trace: the normal argument must be an identifier");
        }
    }
    V3 p = v3(0, 0, 0), nrm = v3(0, 0, 0);
    double len = v3_len(dir);
    if (len > 0) {
        V3 d = v3_scale(dir, 1.0 / len);
        RtIsect hit;
        uint64_t tests = 0;
        if (rt_obj_nearest(NULL, o, start, d, 0.0, TOL_MAX_DIST, 0, &hit, &tests)) {
            p = v3_madd(start, d, hit.t);
            nrm = v3_norm(hit.n);
        }
    }
    if (nslot) set_vec(nslot, nrm);
    set_vec(out, p);
}

/* vturbulence(Lambda, Omega, Octaves, V): POV's DTurbulence at V */
static void b_vturbulence(Ev *ev, const Ast *e, Value *out)
{
    nargs(ev, e, 4, 4);
    RtTurb t;
    rt_turb_default(&t);
    t.lambda = A(ev, e, 0);
    t.omega = A(ev, e, 1);
    t.octaves = (int)A(ev, e, 2);
    t.turbulence = v3(1, 1, 1);
    set_vec(out, rt_dturbulence(AV(ev, e, 3), &t));
}

void ev_builtin(Ev *ev, const Ast *e, Value *out)
{
    double r;
    for (size_t i = 0; i < sizeof libm1 / sizeof *libm1; i++)
        if (e->op == (int)libm1[i].kw) {
            nargs(ev, e, 1, 1);
            ev_set_float(out, libm1[i].fn(A(ev, e, 0)));
            return;
        }
    switch (e->op) {
    case K_atan2: nargs(ev, e, 2, 2); r = atan2(A(ev, e, 0), A(ev, e, 1)); break;
    case K_degrees: nargs(ev, e, 1, 1); r = A(ev, e, 0) / 3.1415926535897932384626 * 180.0; break;
    case K_radians: nargs(ev, e, 1, 1); r = A(ev, e, 0) * 3.1415926535897932384626 / 180.0; break;
    case K_pow: nargs(ev, e, 2, 2); r = pow(A(ev, e, 0), A(ev, e, 1)); break;
    case K_div: {
        nargs(ev, e, 2, 2);
        double a = A(ev, e, 0), b = A(ev, e, 1);
        if (b == 0) ev_warning(ev, e->span, "division by zero");
        r = trunc(a / b);
        break;
    }
    case K_mod: {
        nargs(ev, e, 2, 2);
        double a = A(ev, e, 0), b = A(ev, e, 1);
        if (b == 0) ev_warning(ev, e->span, "division by zero");
        r = fmod(a, b);
        break;
    }
    case K_max: case K_min: {
        nargs(ev, e, 1, 100000);
        r = A(ev, e, 0);
        for (uint32_t i = 1; i < e->nkids; i++) {
            double x = A(ev, e, (int)i);
            if (e->op == K_max ? x > r : x < r) r = x;
        }
        break;
    }
    case K_bitwise_and: case K_bitwise_or: case K_bitwise_xor: {
        nargs(ev, e, 2, 100000);
        long acc = toint(A(ev, e, 0));
        for (uint32_t i = 1; i < e->nkids; i++) {
            long x = toint(A(ev, e, (int)i));
            if (e->op == K_bitwise_and) acc &= x;
            else if (e->op == K_bitwise_or) acc |= x;
            else acc ^= x;
        }
        r = (double)(int)acc;
        break;
    }
    case K_select: {
        nargs(ev, e, 3, 4);
        double a = A(ev, e, 0);
        if (e->nkids == 3) { ev_eval(ev, e->kids[a < 0 ? 1 : 2], out); return; }
        ev_eval(ev, e->kids[a < 0 ? 1 : a == 0 ? 2 : 3], out);
        return;
    }
    case K_asc: {
        nargs(ev, e, 1, 1);
        const EvString *s = AS(ev, e, 0);
        r = s->len ? (unsigned char)s->s[0] : 0;
        break;
    }
    case K_strlen: nargs(ev, e, 1, 1); r = AS(ev, e, 0)->len; break;
    case K_strcmp: {
        nargs(ev, e, 2, 2);
        const unsigned char *a = (const unsigned char *)AS(ev, e, 0)->s;
        const unsigned char *b = (const unsigned char *)AS(ev, e, 1)->s;
        while (*a && *a == *b) a++, b++;
        r = (double)((int)*a - (int)*b);
        break;
    }
    case K_val: nargs(ev, e, 1, 1); r = strtod(AS(ev, e, 0)->s, NULL); break;
    case K_file_exists: {
        nargs(ev, e, 1, 1);
        const char *from = NULL;
        const SrcFile *sf = e->span.file != SRC_NONE ? src_get(ev->src, e->span.file) : NULL;
        if (sf) from = sf->path;
        char *p = src_find(ev->src, AS(ev, e, 0)->s, from);
        r = p != NULL;
        free(p);
        break;
    }
    case K_defined: nargs(ev, e, 1, 1); r = is_defined(ev, e->kids[0]); break;
    case K_dimensions: nargs(ev, e, 1, 1); r = AA(ev, e, 0)->ndims; break;
    case K_dimension_size: {
        nargs(ev, e, 2, 2);
        EvArray *a = AA(ev, e, 0);
        int d = (int)A(ev, e, 1);
        if (d < 1 || d > a->ndims)
            ev_error(ev, e->kids[1]->span, "dimension_size: the array has %d dimension%s, not %d",
                     a->ndims, a->ndims == 1 ? "" : "s", d);
        r = a->dims[d - 1];
        break;
    }
    case K_seed: nargs(ev, e, 1, 1); r = new_stream(ev, A(ev, e, 0)); break;
    case K_rand: nargs(ev, e, 1, 1); r = ev_rand_next(ev, (int)A(ev, e, 0), e->span); break;
    case K_vdot: nargs(ev, e, 2, 2); r = v3_dot(AV(ev, e, 0), AV(ev, e, 1)); break;
    case K_vlength: nargs(ev, e, 1, 1); r = v3_len(AV(ev, e, 0)); break;
    case K_inside: {
        nargs(ev, e, 2, 2);
        RgObject *o = AO(ev, e, 0);
        r = rt_inside(o, AV(ev, e, 1)) ? 1.0 : 0.0;
        break;
    }
    case K_vcross: nargs(ev, e, 2, 2); set_vec(out, v3_cross(AV(ev, e, 0), AV(ev, e, 1))); return;
    case K_vnormalize: {
        nargs(ev, e, 1, 1);
        V3 a = AV(ev, e, 0);
        double l = v3_len(a);
        if (l == 0) ev_error(ev, e->span, "vnormalize: cannot normalize a zero-length vector");
        set_vec(out, v3_scale(a, 1.0 / l));
        return;
    }
    case K_vrotate: {
        nargs(ev, e, 2, 2);
        V3 p = AV(ev, e, 0), ang = AV(ev, e, 1);
        Xform t;
        xf_identity(&t);
        xf_rotate(&t, ang);
        set_vec(out, xf_point(&t, p));
        return;
    }
    case K_vaxis_rotate: {
        nargs(ev, e, 3, 3);
        V3 p = AV(ev, e, 0), ax = AV(ev, e, 1);
        double deg = A(ev, e, 2);
        Xform t;
        xf_identity(&t);
        xf_axis_rotate(&t, ax, deg);
        set_vec(out, xf_point(&t, p));
        return;
    }
    case K_min_extent: case K_max_extent: {
        nargs(ev, e, 1, 1);
        RgObject *o = AO(ev, e, 0);
        V3 lo, hi;
        if (!rt_object_bounds(o, &lo, &hi)) {
            lo = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
            hi = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
        }
        set_vec(out, e->op == K_min_extent ? lo : hi);
        return;
    }
    case K_str: b_str(ev, e, out); return;
    case K_vstr: b_vstr(ev, e, out); return;
    case K_concat: b_concat(ev, e, out); return;
    case K_chr: {
        nargs(ev, e, 1, 1);
        int c = (int)A(ev, e, 0);
        char ch = (char)c;
        set_str(ev, out, &ch, 1);
        return;
    }
    case K_substr: b_substr(ev, e, out); return;
    case K_strupr: b_case(ev, e, out, 1); return;
    case K_strlwr: b_case(ev, e, out, 0); return;
    case K_datetime: b_datetime(ev, e, out); return;
    case K_trace: b_trace(ev, e, out); return;
    case K_vturbulence: b_vturbulence(ev, e, out); return;
    case K_internal:
        nargs(ev, e, 1, 1);
        ev_error(ev, e->span, "internal(%d) can only be the body of a function", (int)A(ev, e, 0));
    default:
        ev_error(ev, e->span, "'%s' is not supported yet", kw_name((KwId)e->op));
    }
    ev_set_float(out, r);
}
