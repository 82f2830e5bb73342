/* julia.h — the julia_fractal's data (RgObject.u.julia.j): 4-D Julia set, algebra, function. */
#ifndef PRT_JULIA_H
#define PRT_JULIA_H

#include "render/scene.h"

typedef enum RgJuliaAlgebra { RG_JULIA_QUATERNION, RG_JULIA_HYPERCOMPLEX } RgJuliaAlgebra;

/* The iterated function z -> f(z) + c. Quaternions take only sqr and cube; hypercomplex
 * numbers take all (the complex functions act on the two halves of the duplex form). */
typedef enum RgJuliaFunc {
    RG_JF_SQR, RG_JF_CUBE, RG_JF_RECIPROCAL,
    RG_JF_EXP, RG_JF_LN, RG_JF_SIN, RG_JF_ASIN, RG_JF_COS, RG_JF_ACOS, RG_JF_TAN, RG_JF_ATAN,
    RG_JF_SINH, RG_JF_ASINH, RG_JF_COSH, RG_JF_ACOSH, RG_JF_TANH, RG_JF_ATANH, RG_JF_PWR,
    RG_JF__COUNT
} RgJuliaFunc;

typedef struct RgJulia {
    double c[4];            /* the Julia parameter <x, y, z, t> */
    RgJuliaAlgebra algebra;
    RgJuliaFunc func;
    double pwr[2];          /* pwr(X, Y): the complex exponent */
    int max_iter;           /* >= 1 (default 20) */
    double precision;       /* as given (>= 1, default 20); the march's step is 1/precision */
    double slice[4];        /* unit 4-D normal of the slice (t component non-zero) */
    double slice_dist;      /* the slice is slice . p = slice_dist; 3-D p maps to w from it */
    double radius2;         /* bounding sphere (centred at the origin), squared radius */
    double exit2;           /* bailout: |z|^2 above this escapes */
} RgJulia;

/* "sqr", "cube", ... as the SDL spells the function (render/shape_julia.c). */
const char *rg_julia_func_name(RgJuliaFunc f);

/* Fills radius2 and exit2 from c and the algebra, as POV-Ray 3.7 does. */
void rg_julia_setup(RgJulia *j);

#endif
