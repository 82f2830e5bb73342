/* rainbow.h — POV-Ray's rainbow: the scene's rainbow description (struct RgRainbow, filled by eval/bld_rainbow.c) and its effect on a ray. */
#ifndef PRT_RAINBOW_H
#define PRT_RAINBOW_H

#include "render/scene.h"
#include "render/colormap.h"

/* One rainbow, in the units the renderer uses (angles in radians, vectors unit). */
struct RgRainbow {
    V3 antisolar;           /* unit `direction` (towards the rainbow's centre) */
    V3 up, right;           /* unit, perpendicular to antisolar and to each other */
    double angle;           /* (angle - width/2) in radians: where the colour map's 0 is */
    double width;           /* width in radians: the colour map's 0..1 span */
    double distance;        /* 1/e attenuation distance of the background; 0: no effect */
    double jitter;          /* added to the map index, times a value in [-1, 1) */
    double arc_angle;       /* half of arc_angle, in radians (POV default: 180, i.e. no arc) */
    double falloff_angle;   /* half of falloff_angle, in radians (POV default 180) */
    double falloff_width;   /* arc_angle - falloff_angle: the fading band, 0 for none */
    RtBlendMap cmap;        /* colour_map; n == 0: the rainbow has none (no effect) */
};

/* POV's MAX_DISTANCE, a rainbow's default distance */
#define RT_RAINBOW_DEFAULT_DISTANCE 1.0e7

/* All the rainbows of a scene applied to the light coming back along a camera, reflected or
 * refracted ray (unit direction d) from depth `depth` (RT_FOG_MISS_DEPTH when it hit
 * nothing): POV-Ray's ComputeRainbow. rgb is changed in place, *transm scaled. POV-Ray's
 * jitter draws from its random stream; prt's comes from a hash of the ray's direction, so a
 * render is the same for any thread count (but not POV-Ray's noise, pixel for pixel). */
void rt_rainbow_apply(const struct RgRainbow *const *rbs, int n, V3 d, double depth,
                      double rgb[3], double *transm);

#endif
