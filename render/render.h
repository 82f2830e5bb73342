/* render.h — the tracer's entry point: options, statistics, rendering a scene into pixels. */
#ifndef PRT_RENDER_H
#define PRT_RENDER_H

#include <stdint.h>
#include "render/scene.h"

typedef struct RtOptions {
    int width, height;          /* 320 x 240 like POV-Ray's default */
    int antialias;              /* +A */
    double aa_threshold;        /* 0.3 */
    int aa_method;              /* 1 or 2 (+AM) */
    int aa_depth;               /* +R, 3 */
    int jitter;                 /* +J (default on when antialiasing, as POV) */
    double jitter_amount;       /* 1.0 */
    int threads;                /* 0: one per core */
    int quiet;
    int progress;               /* print a progress line on stderr */
    double display_gamma;       /* 2.2 */
    double file_gamma;          /* 0: the format's default (sRGB for PNG as POV-Ray 3.7 does) */
    int alpha;                  /* +UA: background pixels get alpha 0 */
    volatile int *cancel;       /* set non-zero from another thread/signal to stop; may be NULL */
    int texture_filter;         /* added 2026-12-14: --texture-filter=mipmap (1), 0 off (default) */
} RtOptions;

void rt_options_default(RtOptions *o);

typedef struct RtStats {
    uint64_t camera_rays, shadow_rays, reflected_rays, refracted_rays, aa_samples;
    double build_seconds, trace_seconds;
    int threads_used;
    char left_out[256];         /* e.g. "shadow rays (no light casts shadows), refraction (no ior != 1)" */
} RtStats;

/* Renders into out: width*height*4 floats (RGBA, top row first), already gamma-encoded for
 * the output file as POV-Ray would write it, each in [0,1] ready to quantise. Deterministic:
 * the same bytes for any thread count. Returns 0, or -1 when cancelled. */
int rt_render(const RgScene *scene, const RtOptions *opt, float *out, RtStats *stats);

/* added 2026-12-14: the sRGB transfer rounded to float, fast and exact. rt_srgb_float(t, v)
 * returns exactly (float)(1.055 * pow(v, 1.0 / 2.4) - 0.055) for 0.0031308 < v < 1 (what
 * rt_render writes for such a value under the sRGB rule), from a piecewise cubic whose
 * rounding is checked, with pow for the rare undecided cases; other v as the sRGB rule. */
#define RT_SRGB_SEG_BITS 6
typedef struct RtSrgbTable {
    double seg[9 << RT_SRGB_SEG_BITS][6];  /* per segment: cubic in s, centre, 1 / half-width */
} RtSrgbTable;
void rt_srgb_init(RtSrgbTable *t);
float rt_srgb_float(const RtSrgbTable *t, double v);

#endif
