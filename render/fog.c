/* fog.c — POV-Ray 3.7's fog (constant and ground, with turbulence) applied to the light a ray brings back. */
#include <math.h>
#include <stdint.h>
#include "render/fog.h"

/* POV-Ray's EPSILON: fogs with a smaller distance are ignored */
#define FOG_EPS 1.0e-10

/* Turbulence thins the fog along a segment: the segment's optical length is shortened by up to
 * turb_depth times the turbulence at point p (the midpoint scaled by the turbulence vector),
 * less so the longer the segment. */
static double turb_width(const struct RgFog *f, int gen, V3 mid, double width)
{
    V3 p = v3_mul(mid, f->turb.turbulence);
    double k = exp(-width / f->distance);
    double tv = rt_turbulence(p, &f->turb, gen) * f->turb_depth;
    return width * (1.0 - k * (tv < 1.0 ? tv : 1.0));
}

/* Fraction of light left after `width` of constant fog along the ray from o. */
static double constant_att(const struct RgFog *f, int gen, V3 o, V3 d, double width)
{
    if (f->turb_on)
        width = turb_width(f, gen, v3_madd(o, d, width / 2.0), width);
    return exp(-width / f->distance);
}

/* Ground fog: the mean density over the segment from its heights in fog_alt units above
 * fog_offset (density 1 at or below 0, 1/(1+u^2) above, whose integral is atan). */
static double ground_att(const struct RgFog *f, int gen, V3 o, V3 d, double width)
{
    V3 p2 = v3_madd(o, d, width);
    double s = (v3_dot(o, f->up) - f->offset) / f->alt;
    double e = (v3_dot(p2, f->up) - f->offset) / f->alt;
    double dens;
    if (s <= 0.0)
        dens = e <= 0.0 ? 1.0 : (atan(e) - s) / (e - s);
    else if (e <= 0.0)
        dens = (atan(s) - e) / (s - e);
    else if (fabs(s - e) > FOG_EPS)
        dens = (atan(s) - atan(e)) / (s - e);
    else
        dens = 1.0 / (s * s + 1.0);
    if (f->turb_on)
        width = turb_width(f, gen, v3_scale(v3_add(o, p2), 0.5), width);
    return exp(-width * dens / f->distance);
}

void rt_fog_apply(const struct RgFog *const *fogs, int nfogs, int gen, V3 o, V3 d, double depth,
                  int shadow, double rgb[3], double *transm)
{
    double att_sum[3] = {1.0, 1.0, 1.0}, col_sum[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < nfogs; i++) {
        const struct RgFog *f = fogs[i];
        if (fabs(f->distance) <= FOG_EPS)
            continue;
        double att = f->type == RG_FOG_GROUND ? ground_att(f, gen, o, d, depth)
                                              : constant_att(f, gen, o, d, depth);
        if (att < f->color.t)
            att = f->color.t;
        const double c[3] = {f->color.r, f->color.g, f->color.b};
        for (int k = 0; k < 3; k++) {
            att_sum[k] *= att * ((1.0 - f->color.f) + f->color.f * c[k]);
            if (!shadow)
                col_sum[k] += (1.0 - att) * c[k];
        }
    }
    for (int k = 0; k < 3; k++)
        rgb[k] = col_sum[k] + att_sum[k] * rgb[k];
    *transm *= 0.297 * att_sum[0] + 0.589 * att_sum[1] + 0.114 * att_sum[2];
}
