/* fog.h — POV-Ray's fog: the scene's fog description (struct RgFog, filled by eval/bld_fog.c) and its effect on a ray. */
#ifndef PRT_FOG_H
#define PRT_FOG_H

#include "render/scene.h"
#include "render/noise.h"

/* fog_type: 1 constant density, 2 ground fog (density 1 below fog_offset, falling off as
 * 1/(1+u^2) above it, u the height over fog_offset in units of fog_alt along `up`). POV-Ray
 * accepts other numbers with a warning and renders them as constant fog. */
enum { RG_FOG_CONSTANT = 1, RG_FOG_GROUND = 2 };

/* Depth POV-Ray gives a ray that hits nothing (its BOUND_HUGE): the fog over it is opaque
 * unless the colour's transmit leaves some light through. */
#define RT_FOG_MISS_DEPTH 2.0e10

struct RgFog {
    int type;               /* fog_type as given (default 1) */
    double distance;        /* distance at which 1/e of the light is left; |d| <= 1e-10: no effect */
    RgColor color;          /* rgb: the fog's colour; filter tints what is seen through it;
                             * transmit is the least fraction of light let through */
    double offset, alt;     /* fog_offset, fog_alt (ground fog; defaults 0, 0) */
    V3 up;                  /* unit `up` after the fog's rotate/scale/matrix (default y) */
    int turb_on;            /* turbulence, octaves, omega or lambda was given */
    RtTurb turb;            /* POV's TURB defaults: <0,0,0>, 6, 0.5, 2 */
    double turb_depth;      /* 0.5 */
};

/* All the fogs of a scene applied to the light coming back along a ray (origin o, unit
 * direction d) from depth `depth` (RT_FOG_MISS_DEPTH when it hit nothing): POV-Ray's
 * ComputeFog. rgb is changed in place; *transm (the alpha transmittance) is scaled. A shadow
 * ray's light is only attenuated (shadow != 0: the fog adds no colour of its own). */
void rt_fog_apply(const struct RgFog *const *fogs, int nfogs, int noise_generator,
                  V3 o, V3 d, double depth, int shadow, double rgb[3], double *transm);

#endif
