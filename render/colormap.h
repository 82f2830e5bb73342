/* colormap.h — colour map / blend map lookup with POV-Ray 3.7's rules, and POV's default maps. */
#ifndef PRT_COLORMAP_H
#define PRT_COLORMAP_H

#include "render/scene.h"

typedef struct RtBlendEntry {
    double value;
    RgColor color;
} RtBlendEntry;

/* Entries sorted by value (ascending; equal values allowed for sharp steps). */
typedef struct RtBlendMap {
    int n;
    const RtBlendEntry *e;
} RtBlendMap;

/* POV's blend map search on ascending values v[0..n-1]: the two entries around `value` and
 * their weights (prev*wprev + next*wnext). At or beyond the ends, or on an exact entry value,
 * prev == next with wnext 1. */
void rt_blend_search(const double *values, int n, size_t stride, double value,
                     int *prev, int *next, double *wprev, double *wnext);

/* Interpolated colour (all five channels linear), POV's rules. n == 0 gives black. */
RgColor rt_colormap_eval(const RtBlendMap *m, double v);

/* POV's built-in default colour map for a pattern kind (an RtPatKind value, see pattern.h):
 * agate, bozo, brick, checker (and object), cubic, hexagon, mandel, marble, radial, square,
 * triangular, wood have their own; everything else the black-to-white ramp. Never NULL.
 * (mandel's applies to exponent 2 only; rt_pigment_pattern_color handles that.) */
const RtBlendMap *rt_colormap_default(int pattern_kind);

/* POV-Ray's greyscale of a colour (pigment_pattern, image maps): 0.297 r + 0.589 g + 0.114 b. */
double rt_color_grey(RgColor c);

#endif
