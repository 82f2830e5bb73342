/* fnvm.h — compiled user functions (`function { }`): the immutable program and its evaluator (pure, thread-safe). */
#ifndef PRT_FNVM_H
#define PRT_FNVM_H

#include <stdint.h>
#include "render/vec.h"

/* A compiled function. eval/fn_compile.c makes them at declaration (as POV-Ray compiles
 * functions); they never change afterwards and hold no evaluator state, so the tracer may
 * call them from any thread. Three kinds:
 *   RT_FN_CODE      a float expression compiled to a stack bytecode over doubles;
 *   RT_FN_INTERNAL  POV-Ray's internal(N) (render/fn_internal.c), functions.inc's f_sphere ...;
 *   RT_FN_NATIVE    a render-side callback: pigment functions (a colour), pattern functions
 *                   (a float), transform functions (a vector). */
typedef enum RtFnKind { RT_FN_CODE, RT_FN_INTERNAL, RT_FN_NATIVE } RtFnKind;

typedef enum RtFnOp {
    RT_OP_CONST,        /* push k[a] */
    RT_OP_PARAM,        /* push args[a] */
    RT_OP_LOCAL,        /* push loc[a] (sum/prod iteration variable) */
    RT_OP_ADD, RT_OP_SUB, RT_OP_MUL, RT_OP_DIV, RT_OP_NEG,
    RT_OP_EQ, RT_OP_NE, RT_OP_LT, RT_OP_LE, RT_OP_GT, RT_OP_GE,   /* exact, as POV's VM */
    RT_OP_AND, RT_OP_OR, RT_OP_NOT,
    RT_OP_MIN, RT_OP_MAX,
    RT_OP_F1,           /* a = RtFnMath1: one argument */
    RT_OP_F2,           /* a = RtFnMath2: two arguments (first pushed first) */
    RT_OP_JMP,          /* pc = a */
    RT_OP_JLT0,         /* pop c; if c < 0: pc = a */
    RT_OP_JGT0,         /* pop c; if c > 0: pc = a */
    RT_OP_JZ,           /* pop c; if c == 0: pc = a */
    RT_OP_CALL,         /* subs[a]: pops its nparams arguments, pushes component b
                         * (0..4; 5 = grey: POV's 0.297 r + 0.589 g + 0.114 b) */
    RT_OP_STLOC,        /* pop into loc[a] */
    RT_OP_LOOP,         /* if loc[a] > loc[a+1]: pc = b (sum/prod loop test) */
    RT_OP_INC,          /* loc[a] += 1 */
    RT_OP_ADDK, RT_OP_SUBK, RT_OP_MULK,   /* top op= k[a] (a constant right operand) */
    RT_OP__COUNT
} RtFnOp;

typedef enum RtFnMath1 {
    RT_M_SIN, RT_M_COS, RT_M_TAN, RT_M_ASIN, RT_M_ACOS, RT_M_ATAN, RT_M_SINH, RT_M_COSH,
    RT_M_TANH, RT_M_ASINH, RT_M_ACOSH, RT_M_ATANH, RT_M_ABS, RT_M_INT, RT_M_FLOOR, RT_M_CEIL,
    RT_M_SQRT, RT_M_EXP, RT_M_LN, RT_M_LOG, RT_M_SQR, RT_M_RADIANS, RT_M_DEGREES,
    RT_M1__COUNT
} RtFnMath1;

typedef enum RtFnMath2 { RT_M_POW, RT_M_ATAN2, RT_M_MOD, RT_M_DIVI, RT_M2__COUNT } RtFnMath2;

typedef struct RtFnInsn { int32_t op, a, b; } RtFnInsn;

typedef struct RtFn RtFn;
/* A native function: args (nparams of them) to up to five components in out. */
typedef void (*RtFnNative)(const void *ctx, const double *args, double out[5]);

#define RT_FN_MAX_PARAMS 56
#define RT_FN_MAX_STACK 512

struct RtFn {
    RtFnKind kind;
    int nparams;
    int ncomp;                  /* 1: float; 3: vector; 5: colour */
    /* RT_FN_CODE */
    const RtFnInsn *code;
    int ncode;
    const double *k;
    int nk;
    const RtFn *const *subs;    /* the functions it calls (compiled before it: no cycles) */
    int nsubs;
    int nlocals;
    int maxstack;
    /* RT_FN_INTERNAL */
    int internal;
    const int *noise_generator;     /* f_noise3d: the scene's global noise_generator (0: 2) */
    /* RT_FN_NATIVE */
    RtFnNative native;
    const void *native_ctx;
};

/* Evaluates f on nparams arguments; all components into out (unused ones 0). */
void rt_fn_eval_vec(const RtFn *f, const double *args, double out[5]);
/* The first component (the value of a float function). */
double rt_fn_eval(const RtFn *f, const double *args);
/* RtPatternFn (render/pattern.h) over a const RtFn * (ctx): f(p.x, p.y, p.z), extra
 * parameters 0. */
double rt_fn_pattern(void *ctx, V3 p);
/* One RtFnMath1 / RtFnMath2 operation (also used by the compiler's constant folding). */
double rt_fn_math1(int m, double a);
double rt_fn_math2(int m, double a, double b);

/* ---- render/fn_internal.c: POV-Ray 3.7's internal(N), numbered as functions.inc does ---- */

/* The number of parameters internal(n) takes (x, y, z and its extras), or -1 when n is not
 * one of POV-Ray's internal functions. */
int rt_fn_internal_nparams(int n);
/* functions.inc's name of internal(n) ("f_sphere"), or NULL. */
const char *rt_fn_internal_name(int n);
/* Whether prt implements internal(n). */
int rt_fn_internal_known(int n);
/* Evaluates internal(n) (implemented) on its rt_fn_internal_nparams(n) arguments;
 * noise_generator: the scene's (f_noise3d), may be NULL. */
double rt_fn_internal_eval(int n, const double *args, const int *noise_generator);

#endif
