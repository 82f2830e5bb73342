/* scene_check.h — warnings about a finished scene that only the render side can judge: interiors that never act, objects out of reach. */
#ifndef PRT_SCENE_CHECK_H
#define PRT_SCENE_CHECK_H

#include "render/scene.h"

/* Called once per warning, with the object's span and the message (no trailing newline). */
typedef void (*RtCheckWarn)(void *ctx, Span at, const char *msg);

/* Looks the evaluated scene over for what was parsed but can never show (docs/TESTING.md):
 *  - an interior's ior (other than 1) or fade_distance on an object no pigment of which filters
 *    or transmits light: no ray ever enters it (a fresnel reflection still uses the ior);
 *  - an object lying entirely more than 1e7 units (TOL_MAX_DIST, POV-Ray's MAX_DISTANCE) from
 *    the camera: camera rays drop hits that far.
 * Returns the number of warnings given. */
int rt_scene_check(const RgScene *s, RtCheckWarn warn, void *ctx);

#endif
