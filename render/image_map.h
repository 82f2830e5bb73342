/* image_map.h — image-based pigments, patterns and bump maps (image_map, image_pattern, bump_map) and uv coordinates of hits. */
#ifndef PRT_IMAGE_MAP_H
#define PRT_IMAGE_MAP_H

#include <stdbool.h>
#include "render/pattern.h"

/* Defined in render/image_map.c (the image data, map_type, once, interpolate, gamma,
 * filter/transmit tables). RgPigment.pattern for RG_PIG_IMAGE; RtPattern.image for RT_PAT_IMAGE. */
typedef struct RtImageMap RtImageMap;

/* Colour of an image_map pigment at pattern-space point p (after the pigment's transforms). */
RgColor rt_image_map_color(const RtImageMap *m, V3 p, const RtPatCtx *ctx);
/* The [0,1] value of image_pattern / a bump_map height at pattern-space point p (use_index,
 * use_color / intensity as the map says). */
double rt_image_map_value(const RtImageMap *m, V3 p, const RtPatCtx *ctx);
/* bump_map: the perturbed unit world-space normal (nrm->pattern is an RtNormalPattern with
 * pat.kind == RT_PAT_IMAGE). */
V3 rt_bump_map_perturb(const RgNormal *nrm, V3 world_point, V3 n, const RtPatCtx *ctx);

/* uv coordinates of a hit (an RtHit) for uv_mapping: sphere, box (POV's 4x3 net), torus,
 * mesh/mesh2 uv_vectors, ... false when the object has none (POV then uses <0,0>). */
bool rt_hit_uv(const void *hit, double *u, double *v);

#endif
