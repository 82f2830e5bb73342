/* area_light.h — POV-Ray 3.7 area lights: the sample grid (circular, orient, jitter) and the adaptive soft shadow test. */
#ifndef PRT_AREA_LIGHT_H
#define PRT_AREA_LIGHT_H

#include "render/trace.h"

/* An area_light was given (the builder keeps both sizes >= 1; size 0 means a point light). */
static inline bool rt_is_area_light(const RgLight *l)
{
    return l->area_size1 > 0 && l->area_size2 > 0;
}

/* POV-Ray's default `adaptive` (100: every grid point is sampled); RgLight.adaptive is -1 when
 * the scene gave none. */
#define RT_AREA_ADAPTIVE_DEFAULT 100

/* The grid's two axes as seen from p: as given, or, with orient, turned to face p (both
 * perpendicular to the ray toward the light's centre and as long as axis1). */
void rt_area_axes(const RgLight *l, V3 p, V3 *a1, V3 *a2);

/* Offset from the light's centre of grid position (u, v), where u runs 0..size1-1 and v
 * 0..size2-1 (jitter already added to them): the axes span the grid from -1/2 to +1/2, a
 * circular light maps the square's shells onto circles. */
V3 rt_area_offset(const RgLight *l, V3 a1, V3 a2, double u, double v);

/* Direction (unit) and distance from p toward the light's centre moved by off, without the
 * light's colour (POV-Ray's ComputeOneWhiteLightRay with a jitter vector); a parallel light's
 * rays come from point_at toward the sample. */
void rt_area_ray(const RgLight *l, V3 p, V3 off, V3 *dir, double *dist);

/* The next jitter in [-0.5, 0.5) from the thread's stream (reseeded per pixel sample, so the
 * image is the same for any thread count; POV-Ray's own jitter is a different random stream,
 * so jittered images differ from POV-Ray's by noise). */
double rt_area_jitter(RtThread *t);

/* TraceAreaLightShadowRay: the light colour col left at p after shadow rays toward the grid's
 * corners, subdivided (quarters sharing edges) while the level is below `adaptive` or two
 * neighbouring corners differ by more than 0.1 (sum of |rgb| differences); each region returns
 * the mean of its four corners. dir and dist point at the centre: the ray tree records the test
 * as one shadow ray that way. */
RtRGB rt_area_shadow(RtThread *t, const RgLight *l, const RtTRay *eye, V3 p, V3 dir, double dist,
                     RtRGB col);

/* light.c: POV-Ray's Attenuate_Light (spotlight cone and tightness, fade) for a ray toward the
 * light: dir points from the surface to the light, dist is the distance along it. */
double rt_light_attenuate(const RgLight *l, const RtLightPre *pre, V3 dir, double dist);

#endif
