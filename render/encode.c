/* encode.c — output encoding as POV-Ray 3.7 writes a PNG: assumed_gamma, legacy scenes, sRGB. */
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
