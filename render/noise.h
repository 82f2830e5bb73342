/* noise.h — POV-Ray 3.7-compatible solid noise, vector noise, turbulence and helper tables. */
#ifndef PRT_NOISE_H
#define PRT_NOISE_H

#include <stddef.h>
#include "render/vec.h"

/* POV's EPSILON (frame.h) used by the pattern code. */
#define RT_PAT_EPSILON 1.0e-10

/* noise_generator values (global_settings / per-pattern). 0 = use the scene default. */
enum { RT_NOISE_DEFAULT = 0, RT_NOISE_ORIGINAL = 1, RT_NOISE_RANGE_CORRECTED = 2, RT_NOISE_PERLIN = 3 };

/* Turbulence parameters: POV's TURB (defaults: turbulence <0,0,0>, octaves 6, omega 0.5, lambda 2). */
typedef struct RtTurb {
    V3 turbulence;
    int octaves;
    double omega, lambda;
} RtTurb;

void rt_turb_default(RtTurb *t);

/* Build the tables (idempotent, thread-safe; every function below calls it on first use). */
void rt_noise_init(void);

/* Scalar noise in [0,1]; noise_generator 1, 2 or 3 (0 is treated as 2). */
double rt_noise(V3 p, int noise_generator);
/* Vector noise (POV's DNoise), each component roughly in [-1,1]. */
V3 rt_dnoise(V3 p);
/* fBm turbulence (POV's Turbulence): scalar, uses the noise generator. */
double rt_turbulence(V3 p, const RtTurb *t, int noise_generator);
/* Vector turbulence (POV's DTurbulence). */
V3 rt_dturbulence(V3 p, const RtTurb *t);

/* POV's cycloidal (sine of 2*pi*v, quantised as POV does) and Triangle_Wave. */
double rt_cycloidal(double v);
double rt_triangle_wave(double v);

/* POV's Hash3d on the 4096-entry permutation table (arguments masked to 12 bits). */
int rt_hash3d(int a, int b, int c);
/* POV's pattern random table (32768 uniform doubles in [0,1) from MT19937, default seed). */
double rt_pattern_rand(size_t index);

/* The ripples/waves sources and frequencies for `number_of_waves` n (POV's Initialize_Waves).
 * src and freq must have room for n entries. */
void rt_wave_sources(int n, V3 *src, double *freq);

#endif
