/* texfilter.h — texture filtering (--texture-filter=mipmap): the pixel footprint at a hit as two tangent vectors, uv derivatives, filtered image lookups in POV-Ray's image coordinates. */
#ifndef PRT_TEXFILTER_H
#define PRT_TEXFILTER_H

#include <stdbool.h>
#include "render/img.h"
#include "render/pattern.h"
#include "render/xform.h"

/* How an image map filters with --texture-filter=mipmap (docs/FILTERING.md):
 *   1. rt_footprint_axes: the ray beam's footprint on the surface, two vectors a and b, each
 *      one pixel step, in pattern space (through the pigment's transform);
 *   2. rt_uv_derivs: how far the map's image coordinates (u, v) move along a and b;
 *   3. rt_texfilter_lookup: OpenImageIO's anisotropic MIP-map lookup over that ellipse.
 * The image must be handed over linear (gamma decoded) with img_texture_new. */

/* The footprint of the pixel's ray beam on the surface at a hit, as two vectors in the tangent
 * plane, each spanning one pixel: *a across the view (length ctx->footprint), *b along the
 * view's projection onto the surface (length footprint / |cos incidence|, at most
 * RT_FOOTPRINT_MAX_STRETCH times footprint). When xf is non-NULL (pattern space -> world, as
 * RgPigment.xf) the vectors are given in pattern space. Returns false, both vectors zero, when
 * there is nothing to filter: ctx NULL, footprint 0 (filtering off), no normal or no ray. */
#define RT_FOOTPRINT_MAX_STRETCH 1000.0
bool rt_footprint_axes(const RtPatCtx *ctx, const Xform *xf, V3 *a, V3 *b);

/* The same footprint for a uv-mapped pigment (its pattern point is the hit's <u, v, 0>): the
 * world axes are carried into uv space by differences of the hit's uv (rt_hit_uv at the hit
 * point moved half an axis either way; the hit's part, a box face or a mesh triangle, is kept,
 * and a jump of more than half the uv square is taken as a seam and folded back), giving
 * *a = <du, dv, 0> along the first axis, *b along the second; then through xf's inverse as
 * above. False, both zero, when there is nothing to filter or the hit has no uv. */
bool rt_footprint_axes_uv(const RtPatCtx *ctx, const Xform *xf, V3 *a, V3 *b);

/* A map from pattern space to image coordinates (u to the right, v up, one image per unit, as
 * POV-Ray's map types compute them before they wrap or clip). False where it has none. */
typedef bool (*RtUvFn)(const void *self, V3 p, double *u, double *v);

/* The derivatives of the map's (u, v) along a and b at p, by central differences:
 * d = {du/da, dv/da, du/db, dv/db}. With seams set (spherical, cylindrical, torus maps, whose u
 * jumps from 1 to 0), a difference of more than half an image is taken as that jump and
 * folded back. Where the map has no coordinates d is all zero. */
void rt_uv_derivs(RtUvFn uv, const void *self, V3 p, V3 a, V3 b, bool seams, double d[4]);

/* Filtered lookup at POV-Ray image coordinates (u, v) with derivatives d (as rt_uv_derivs
 * gives them): converts to OpenImageIO's (s, t) = (u, 1 - v). wrap: IMG_WRAP_PERIODIC for
 * tiled maps, IMG_WRAP_CLAMP for `once`. Writes nchannels (1..4) floats to out; returns 0 or
 * -1 (out zeroed). */
int rt_texfilter_lookup(const ImgTexture *tex, int wrap, double u, double v, const double d[4],
                        int nchannels, float *out);

#endif
