/* fnvm.c — the evaluator of compiled user functions (render/fnvm.h): a stack machine over doubles. */
#include <math.h>
#include <string.h>
#include "render/fnvm.h"

/* POV-Ray's luminance weights of `.gray` (kRedIntensity ...) */
#define RT_FN_GREY_R 0.297
#define RT_FN_GREY_G 0.589
#define RT_FN_GREY_B 0.114

double rt_fn_math1(int m, double a)
{
    switch (m) {
    case RT_M_SIN: return sin(a);
    case RT_M_COS: return cos(a);
    case RT_M_TAN: return tan(a);
    case RT_M_ASIN: return asin(a);
    case RT_M_ACOS: return acos(a);
    case RT_M_ATAN: return atan(a);
    case RT_M_SINH: return sinh(a);
    case RT_M_COSH: return cosh(a);
    case RT_M_TANH: return tanh(a);
    case RT_M_ASINH: return asinh(a);
    case RT_M_ACOSH: return acosh(a);
    case RT_M_ATANH: return atanh(a);
    case RT_M_ABS: return fabs(a);
    case RT_M_INT:      /* POV's VM: through a C int */
        return (a >= 2147483648.0 || a <= -2147483649.0 || a != a) ? trunc(a) : (double)(int)a;
    case RT_M_FLOOR: return floor(a);
    case RT_M_CEIL: return ceil(a);
    case RT_M_SQRT: return sqrt(a);
    case RT_M_EXP: return exp(a);
    case RT_M_LN: return log(a);
    case RT_M_LOG: return log10(a);
    case RT_M_SQR: return a * a;
    case RT_M_RADIANS: return a * (3.14159265358979323846 / 180.0);
    case RT_M_DEGREES: return a * (180.0 / 3.14159265358979323846);
    default: return 0.0;
    }
}

double rt_fn_math2(int m, double a, double b)
{
    switch (m) {
    case RT_M_POW: return pow(a, b);
    case RT_M_ATAN2: return atan2(a, b);
    case RT_M_MOD: return fmod(a, b);
    case RT_M_DIVI: {
        double q = a / b;
        return (q >= 2147483648.0 || q <= -2147483649.0 || q != q) ? trunc(q) : (double)(int)q;
    }
    default: return 0.0;
    }
}

static void run(const RtFn *f, const double *args, double out[5]);

static double component(const double v[5], int comp)
{
    if (comp == 5) return v[0] * RT_FN_GREY_R + v[1] * RT_FN_GREY_G + v[2] * RT_FN_GREY_B;
    return comp >= 0 && comp < 5 ? v[comp] : 0.0;
}

static void run_code(const RtFn *f, const double *args, double out[5])
{
    double st[f->maxstack > 0 ? f->maxstack : 1];
    double loc[f->nlocals > 0 ? f->nlocals : 1];
    const RtFnInsn *code = f->code;
    const double *k = f->k;
    int sp = 0;
    for (int pc = 0; pc < f->ncode; pc++) {
        const RtFnInsn *in = &code[pc];
        double a, b;
        switch ((RtFnOp)in->op) {
        case RT_OP_CONST: st[sp++] = k[in->a]; break;
        case RT_OP_PARAM: st[sp++] = args[in->a]; break;
        case RT_OP_LOCAL: st[sp++] = loc[in->a]; break;
        case RT_OP_ADD: sp--; st[sp - 1] += st[sp]; break;
        case RT_OP_SUB: sp--; st[sp - 1] -= st[sp]; break;
        case RT_OP_MUL: sp--; st[sp - 1] *= st[sp]; break;
        case RT_OP_DIV: sp--; st[sp - 1] /= st[sp]; break;
        case RT_OP_NEG: st[sp - 1] = -st[sp - 1]; break;
        case RT_OP_EQ: sp--; st[sp - 1] = st[sp - 1] == st[sp]; break;
        case RT_OP_NE: sp--; st[sp - 1] = st[sp - 1] != st[sp]; break;
        case RT_OP_LT: sp--; st[sp - 1] = st[sp - 1] < st[sp]; break;
        case RT_OP_LE: sp--; st[sp - 1] = st[sp - 1] <= st[sp]; break;
        case RT_OP_GT: sp--; st[sp - 1] = st[sp - 1] > st[sp]; break;
        case RT_OP_GE: sp--; st[sp - 1] = st[sp - 1] >= st[sp]; break;
        case RT_OP_AND: sp--; st[sp - 1] = (st[sp - 1] != 0.0) && (st[sp] != 0.0); break;
        case RT_OP_OR: sp--; st[sp - 1] = (st[sp - 1] != 0.0) || (st[sp] != 0.0); break;
        case RT_OP_NOT: st[sp - 1] = st[sp - 1] == 0.0; break;
        case RT_OP_MIN:
            sp--; a = st[sp - 1]; b = st[sp];
            st[sp - 1] = b < a ? b : a;
            break;
        case RT_OP_MAX:
            sp--; a = st[sp - 1]; b = st[sp];
            st[sp - 1] = b > a ? b : a;
            break;
        case RT_OP_F1: st[sp - 1] = rt_fn_math1(in->a, st[sp - 1]); break;
        case RT_OP_F2: sp--; st[sp - 1] = rt_fn_math2(in->a, st[sp - 1], st[sp]); break;
        case RT_OP_JMP: pc = in->a - 1; break;
        case RT_OP_JLT0: if (st[--sp] < 0.0) pc = in->a - 1; break;
        case RT_OP_JGT0: if (st[--sp] > 0.0) pc = in->a - 1; break;
        case RT_OP_JZ: if (st[--sp] == 0.0) pc = in->a - 1; break;
        case RT_OP_CALL: {
            const RtFn *g = f->subs[in->a];
            double r[5];
            sp -= g->nparams;
            run(g, &st[sp], r);
            st[sp++] = component(r, in->b);
            break;
        }
        case RT_OP_STLOC: loc[in->a] = st[--sp]; break;
        case RT_OP_LOOP: if (loc[in->a] > loc[in->a + 1]) pc = in->b - 1; break;
        case RT_OP_INC: loc[in->a] += 1.0; break;
        case RT_OP_ADDK: st[sp - 1] += k[in->a]; break;
        case RT_OP_SUBK: st[sp - 1] -= k[in->a]; break;
        case RT_OP_MULK: st[sp - 1] *= k[in->a]; break;
        case RT_OP__COUNT: break;
        }
    }
    out[0] = sp > 0 ? st[sp - 1] : 0.0;
}

static void run(const RtFn *f, const double *args, double out[5])
{
    out[0] = out[1] = out[2] = out[3] = out[4] = 0.0;
    switch (f->kind) {
    case RT_FN_CODE: run_code(f, args, out); break;
    case RT_FN_INTERNAL: out[0] = rt_fn_internal_eval(f->internal, args, f->noise_generator); break;
    case RT_FN_NATIVE: if (f->native) f->native(f->native_ctx, args, out); break;
    }
}

void rt_fn_eval_vec(const RtFn *f, const double *args, double out[5]) { run(f, args, out); }

double rt_fn_eval(const RtFn *f, const double *args)
{
    double r[5];
    run(f, args, r);
    return r[0];
}

double rt_fn_pattern(void *ctx, V3 p)
{
    const RtFn *f = ctx;
    double args[RT_FN_MAX_PARAMS];
    args[0] = p.x;
    args[1] = p.y;
    args[2] = p.z;
    for (int i = 3; i < f->nparams; i++) args[i] = 0.0;
    return rt_fn_eval(f, args);
}
