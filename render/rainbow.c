/* rainbow.c — POV-Ray 3.7's rainbow (colour-mapped bands around an antisolar direction, arcs with falloff) applied to the light a ray brings back. */
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "render/rainbow.h"

/* POV-Ray's EPSILON: the colour map is read on [0, 1 - EPSILON] */
#define RB_EPS 1.0e-10

/* A value in [0, 1) fixed by the direction's bits (splitmix64 over the three doubles). */
static double dir_random(V3 d)
{
    double c[3] = {d.x, d.y, d.z};
    uint64_t h = 0x9e3779b97f4a7c15u;
    for (int i = 0; i < 3; i++) {
        uint64_t b;
        memcpy(&b, &c[i], sizeof b);
        h ^= b;
        h += 0x9e3779b97f4a7c15u;
        h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9u;
        h = (h ^ (h >> 27)) * 0x94d049bb133111ebu;
        h ^= h >> 31;
    }
    return (double)(h >> 11) * (1.0 / 9007199254740992.0);
}

/* The angle of d around the antisolar axis, measured from `up` (0 to pi): what arc_angle and
 * falloff_angle limit. */
static double arc_position(const struct RgRainbow *r, V3 d)
{
    double x = v3_dot(d, r->right), y = v3_dot(d, r->up);
    double l = x * x + y * y;
    if (l > 0.0)
        y /= sqrt(l);
    if (y > 1.0) y = 1.0;
    if (y < -1.0) y = -1.0;
    return fabs(acos(y));
}

void rt_rainbow_apply(const struct RgRainbow *const *rbs, int n, V3 d, double depth,
                      double rgb[3], double *transm)
{
    double sum[3] = {0.0, 0.0, 0.0}, tsum = 1.0;
    int used = 0;
    for (int i = 0; i < n; i++) {
        const struct RgRainbow *r = rbs[i];
        if (r->cmap.n == 0 || r->distance == 0.0 || r->width == 0.0)
            continue;
        double arc = arc_position(r, d);
        if (arc > r->arc_angle)
            continue;
        double cosa = v3_dot(d, r->antisolar);
        if (cosa < 0.0)
            continue;
        if (cosa > 1.0) cosa = 1.0;
        double index = (acos(cosa) - r->angle) / r->width;
        if (r->jitter > 0.0)
            index += (2.0 * dir_random(d) - 1.0) * r->jitter;
        if (index < 0.0 || index > 1.0 - RB_EPS)
            continue;
        RgColor cr = rt_colormap_eval(&r->cmap, index);
        double fade = 0.0;
        if (r->falloff_width > 0.0 && arc > r->falloff_angle) {
            fade = (arc - r->falloff_angle) / r->falloff_width;
            fade = (3.0 - 2.0 * fade) * fade * fade;
        }
        /* the background shows through as exp(-depth/distance), and at least as much as the
         * colour's transmit (raised towards 1 in the falloff band) */
        double k = exp(-depth / r->distance);
        double kmin = fade * (1.0 - cr.t) + cr.t;
        if (k < kmin)
            k = kmin;
        double ki = 1.0 - k, f = cr.f * ki;
        const double c[3] = {cr.r, cr.g, cr.b};
        for (int j = 0; j < 3; j++)
            sum[j] += k * rgb[j] * ((1.0 - f) + f * c[j]) + ki * c[j];
        tsum *= k * cr.t;
        used++;
    }
    if (used == 0)
        return;
    for (int j = 0; j < 3; j++)
        rgb[j] = sum[j] / used;
    *transm *= tsum;
}
