/* encode.c — output encoding as POV-Ray 3.7 writes a PNG: assumed_gamma, legacy scenes, sRGB. */
#include <stdint.h>
#include <string.h>
#include "render/trace.h"

/* Measured with povray 3.7.0 on a background of rgb <0.5,0.2,0.05> written to PNG:
 *   #version 3.7 (assumed_gamma 1 or not given)  -> 188 124 63  = sRGB(v)
 *   assumed_gamma G given (any #version)         -> sRGB(v^G)   (G 2.2: 128 48 5; 1.8: 146 66 14)
 *   no assumed_gamma and #version < 3.7 or none  -> 128 51 13   = v, no gamma at all */
void rt_encode_setup(const RgScene *s, const RtOptions *o, RtEncode *e)
{
    const RgGlobals *g = &s->globals;
    e->none = 0;
    e->work_gamma = 1.0;
    e->file_gamma = o->file_gamma;
    if (g->assumed_gamma_set && g->assumed_gamma > 0)
        e->work_gamma = g->assumed_gamma;
    else if (g->version < 3.7 - 1e-9 || g->version_missing)
        e->none = 1;
}

static double srgb(double v)
{
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

double rt_encode(const RtEncode *e, double v)
{
    if (!(v > 0.0))
        return 0.0;
    if (v > 1.0)
        v = 1.0;
    if (e->none)
        return v;
    if (e->work_gamma != 1.0)
        v = pow(v, e->work_gamma);
    if (e->file_gamma > 0.0)
        return e->file_gamma == 1.0 ? v : pow(v, 1.0 / e->file_gamma);
    return srgb(v);
}

/* ---- the sRGB curve to float, fast and exact ----------------------------------------------
 * On (0.0031308, 1) the input's binade 2^e (e = -9 .. -1) and the next RT_SRGB_SEG_BITS
 * mantissa bits pick a segment [lo, lo + 2h] with h = 2^e / 2^(SEG_BITS + 1); there the curve
 * g(v) = 1.055 v^(1/2.4) - 0.055 is interpolated at the 4 Chebyshev nodes. The interpolation
 * error is at most max|g(4)| h^4 / (4! 2^3) <= 1.055 |a(a-1)(a-2)(a-3)| v^a / (192 * 128^4)
 * = 2.03e-11 v^a (a = 1/2.4, v >= 2^e), and v^a <= 2.24 g on the domain: below 4.6e-11 g. With
 * E = 1e-10 g (rounding of the evaluation and of pow are some 1e-16), if no float rounding
 * boundary (midpoint between neighbouring floats) lies within E of the cubic's value A, the
 * exact double (within E of A) rounds to the same float as A; otherwise pow decides (about
 * 0.3 % of inputs). */

static double srgb_curve(double v)
{
    return 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

void rt_srgb_init(RtSrgbTable *t)
{
    const int per = 1 << RT_SRGB_SEG_BITS;
    const double pi = 3.14159265358979323846;
    for (int e = -9; e <= -1; e++)
        for (int k = 0; k < per; k++) {
            double lo = ldexp(1.0 + (double)k / per, e), h = ldexp(0.5 / per, e), mid = lo + h;
            double f[4], c[4];
            for (int i = 0; i < 4; i++)
                f[i] = srgb_curve(mid + h * cos((2 * i + 1) * pi / 8));
            for (int j = 0; j < 4; j++) {
                double s = 0;
                for (int i = 0; i < 4; i++)
                    s += f[i] * cos(j * (2 * i + 1) * pi / 8);
                c[j] = s / 2;
            }
            c[0] /= 2;
            double *o = t->seg[(e + 9) * per + k];
            /* c0 + c1 T1(s) + c2 T2(s) + c3 T3(s) in powers of s */
            o[0] = c[0] - c[2];
            o[1] = c[1] - 3 * c[3];
            o[2] = 2 * c[2];
            o[3] = 4 * c[3];
            o[4] = mid;
            o[5] = 1.0 / h;
        }
}

/* The float step floats away from f (f positive and normal), widened to double. */
static inline double float_step(float f, int step)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    b = step > 0 ? b + 1u : b - 1u;
    float g;
    memcpy(&g, &b, sizeof g);
    return (double)g;
}

float rt_srgb_float(const RtSrgbTable *t, double v)
{
    if (!(v > 0.0031308 && v < 1.0))
        return (float)srgb(v);
    uint64_t b;
    memcpy(&b, &v, sizeof b);
    int e = (int)((b >> 52) & 0x7ff) - 1023;
    int k = (int)((b >> (52 - RT_SRGB_SEG_BITS)) & ((1u << RT_SRGB_SEG_BITS) - 1));
    const double *c = t->seg[((e + 9) << RT_SRGB_SEG_BITS) + k];
    double s = (v - c[4]) * c[5];
    double a = ((c[3] * s + c[2]) * s + c[1]) * s + c[0];
    float f = (float)a;
    double err = 1e-10 * a;
    /* the midpoints to the neighbouring floats (exact in double) */
    double up = 0.5 * ((double)f + float_step(f, 1));
    double down = 0.5 * ((double)f + float_step(f, -1));
    if (a - err > down && a + err < up)
        return f;
    return (float)srgb_curve(v);
}
