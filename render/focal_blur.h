/* focal_blur.h — POV-Ray 3.7's focal blur (camera aperture): the per-render sample set and the
 * per-sample loop that replaces the single camera ray. */
#ifndef PRT_FOCAL_BLUR_H
#define PRT_FOCAL_BLUR_H

#include "render/trace.h"

typedef struct RtFocalBlur RtFocalBlur;

/* The aperture sample grid, the confidence thresholds and the lens axes for cam; NULL when the
 * camera has no focal blur (aperture 0 or no blur_samples) or on no memory. */
RtFocalBlur *rt_focal_blur_new(const RgCamera *cam);
void rt_focal_blur_free(RtFocalBlur *fb);

/* One image sample at (px, py) (continuous pixel coordinates, as rt_trace_sample) traced
 * through the lens: up to blur_samples rays, stopped early by the confidence test. */
void rt_focal_blur_sample(RtThread *t, const RtFocalBlur *fb, double px, double py, RtSample *out);

/* chdtri(df, y): the x where the chi-square distribution with df degrees of freedom has upper
 * tail probability y (exposed for the unit tests). */
double rt_chi2_upper_inv(double df, double y);

#endif
