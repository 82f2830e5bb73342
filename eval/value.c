/* value.c — evaluator values: kinds, strings, copying, conversions and printing. */
#include <string.h>
#include <math.h>
#include "eval/evcore.h"

const char *ev_kind_name(VKind k)
{
    static const char *const names[V__COUNT] = {
        [V_NONE] = "nothing", [V_FLOAT] = "float", [V_VECTOR] = "vector", [V_COLOR] = "color",
        [V_STRING] = "string", [V_ARRAY] = "array", [V_OBJECT] = "object",
        [V_PIGMENT] = "pigment", [V_NORMAL] = "normal", [V_FINISH] = "finish",
        [V_TEXTURE] = "texture", [V_INTERIOR] = "interior", [V_MATERIAL] = "material",
        [V_TRANSFORM] = "transform", [V_CAMERA] = "camera", [V_LIGHT] = "light",
        [V_FUNCTION] = "function", [V_MACRO] = "macro", [V_BUILDER] = "block",
    };
    if ((unsigned)k >= V__COUNT) return "value";
    return names[k];
}

const char *ev_value_desc(const Value *v)
{
    switch (v->kind) {
    case V_NONE: return "nothing";
    case V_FLOAT: return "a float";
    case V_VECTOR: return "a vector";
    case V_COLOR: return "a color";
    case V_STRING: return "a string";
    case V_ARRAY: return "an array";
    case V_OBJECT: return "an object";
    case V_PIGMENT: return "a pigment";
    case V_NORMAL: return "a normal";
    case V_FINISH: return "a finish";
    case V_TEXTURE: return "a texture";
    case V_INTERIOR: return "an interior";
    case V_MATERIAL: return "a material";
    case V_TRANSFORM: return "a transform";
    case V_CAMERA: return "a camera";
    case V_LIGHT: return "a light";
    case V_FUNCTION: return "a function";
    case V_MACRO: return "a macro";
    case V_BUILDER:
        if (v->n == EV_FILE_TAG) return "a file identifier";
        return (v->n >= 0 && v->n < K__COUNT) ? kw_name((KwId)v->n) : "a block";
    default: return "a value";
    }
}

EvString *ev_str_new(Ev *ev, const char *s, size_t n)
{
    EvString *r = arena_alloc(ev->arena, sizeof(EvString) + n + 1);
    r->len = (uint32_t)n;
    if (n) memcpy(r->s, s, n);
    r->s[n] = 0;
    return r;
}

void ev_set_float(Value *v, double f)
{
    v->kind = V_FLOAT;
    v->n = 1;
    v->u.f = f;
}

void ev_value_copy(Ev *ev, Value *dst, const Value *src)
{
    *dst = *src;
    if (src->kind == V_ARRAY && src->u.a) {
        const EvArray *a = src->u.a;
        EvArray *b = arena_alloc(ev->arena, sizeof *b);
        *b = *a;
        b->el = arena_alloc(ev->arena, sizeof(Value) * (a->total ? a->total : 1));
        for (uint32_t i = 0; i < a->total; i++) ev_value_copy(ev, &b->el[i], &a->el[i]);
        dst->u.a = b;
    }
}

int ev_value_ncomp(const Value *v)
{
    switch (v->kind) {
    case V_FLOAT: return 1;
    case V_VECTOR: return v->n;
    case V_COLOR: return 5;
    default: return 0;
    }
}

double ev_value_to_float(Ev *ev, Span at, const Value *v)
{
    if (v->kind == V_FLOAT) return v->u.f;
    ev_error(ev, at, "expected a float, not %s", ev_value_desc(v));
}

V3 ev_value_to_vector(Ev *ev, Span at, const Value *v)
{
    switch (v->kind) {
    case V_FLOAT: return v3(v->u.f, v->u.f, v->u.f);
    case V_VECTOR:
        return v3(v->u.v[0], v->u.v[1], v->n >= 3 ? v->u.v[2] : 0.0);
    case V_COLOR: return v3(v->u.v[0], v->u.v[1], v->u.v[2]);
    default: ev_error(ev, at, "expected a vector, not %s", ev_value_desc(v));
    }
}

RgColor ev_value_to_color(Ev *ev, Span at, const Value *v)
{
    RgColor c = {0, 0, 0, 0, 0};
    switch (v->kind) {
    case V_FLOAT:   /* POV-Ray: a float where a colour is expected sets all five */
        c.r = c.g = c.b = c.f = c.t = v->u.f;
        return c;
    case V_VECTOR:
    case V_COLOR: {
        double w[5] = {0, 0, 0, 0, 0};
        int n = v->kind == V_COLOR ? 5 : v->n;
        for (int i = 0; i < n && i < 5; i++) w[i] = v->u.v[i];
        c.r = w[0]; c.g = w[1]; c.b = w[2]; c.f = w[3]; c.t = w[4];
        return c;
    }
    default: ev_error(ev, at, "expected a color, not %s", ev_value_desc(v));
    }
}

static void print_num(FILE *out, double d)
{
    if (d == floor(d) && fabs(d) < 1e15) fprintf(out, "%.0f", d);
    else fprintf(out, "%.10g", d);
}

void ev_value_print(FILE *out, const Value *v)
{
    switch (v->kind) {
    case V_FLOAT: print_num(out, v->u.f); break;
    case V_VECTOR:
    case V_COLOR: {
        int n = v->kind == V_COLOR ? 5 : v->n;
        fputs(v->kind == V_COLOR ? "rgbft <" : "<", out);
        for (int i = 0; i < n; i++) {
            if (i) fputs(", ", out);
            print_num(out, v->u.v[i]);
        }
        fputc('>', out);
        break;
    }
    case V_STRING: {
        fputc('"', out);
        for (uint32_t i = 0; i < v->u.s->len; i++) {
            unsigned char ch = (unsigned char)v->u.s->s[i];
            if (ch == '"' || ch == '\\') fprintf(out, "\\%c", ch);
            else if (ch == '\n') fputs("\\n", out);
            else if (ch == '\t') fputs("\\t", out);
            else if (ch < 32) fprintf(out, "\\x%02x", ch);
            else fputc(ch, out);
        }
        fputc('"', out);
        break;
    }
    case V_ARRAY: {
        const EvArray *a = v->u.a;
        fputs("array", out);
        for (int i = 0; i < a->ndims; i++) fprintf(out, "[%d]", a->dims[i]);
        if (a->ndims == 1 && a->total <= 16) {
            fputs(" {", out);
            for (uint32_t i = 0; i < a->total; i++) {
                fputs(i ? ", " : "", out);
                if (a->el[i].kind == V_NONE) fputs("?", out);
                else ev_value_print(out, &a->el[i]);
            }
            fputs("}", out);
        }
        break;
    }
    case V_MACRO: fprintf(out, "macro %s", v->u.macro && v->u.macro->str ? v->u.macro->str : "?"); break;
    case V_BUILDER:
        fprintf(out, "%s {...}", (v->n >= 0 && v->n < K__COUNT) ? kw_name((KwId)v->n) : "block");
        break;
    default: fprintf(out, "%s {...}", ev_kind_name(v->kind)); break;
    }
}
