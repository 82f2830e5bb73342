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

/* Angle of (x, z) from +x towards +z, in [0, 2 pi), len = |(x, z)| > 0: the theta of the
 * spherical/cylindrical/torus image maps and of the sphere's uv. */
double rt_xz_angle(double x, double z, double len);

/* ---- added by H15 (images): the map data the builder (eval/bld_image.c) fills ----------- */
#include <stdint.h>
#include <stdatomic.h>

enum { RT_IMG_PLANAR = 0, RT_IMG_SPHERICAL = 1, RT_IMG_CYLINDRICAL = 2, RT_IMG_TORUS = 5 };
enum { RT_IMG_INTERP_NONE = 0, RT_IMG_BILINEAR = 2, RT_IMG_BICUBIC = 3, RT_IMG_NORM_DIST = 4 };
/* What image_pattern / bump_map values come from (POV's image->Use). */
enum { RT_IMG_USE_INDEX = 0, RT_IMG_USE_COLOR = 1, RT_IMG_USE_ALPHA = 2 };

struct ImgTexture;

/* POV-Ray 3.7's ImageData as prt keeps it. Built once per block; read-only while rendering
 * (except `tex`, made lazily for --texture-filter). The pixels are POV's decoded values: the
 * file's gamma undone (POV-Ray's rules for the file type and the scene's gamma mode) and
 * re-encoded for the working gamma, alpha straight unless `premul`. */
struct RtImageMap {
    int w, h;                   /* pixels (POV's iwidth, iheight) */
    double width, height;       /* POV's width, height: w, h times `repeat` (default w, h) */
    const float *pix;           /* w*h*4 floats: r g b alpha, top row first */
    int has_alpha;              /* the file had an alpha channel (or a palette with tRNS) */
    int premul;                 /* pix colours are premultiplied by alpha */
    const uint8_t *index;       /* palette images: the index of each pixel, else NULL */
    int npal;                   /* palette entries (index images) */
    const RgColor *pal;         /* npal decoded entries: rgb, filter, transmit (1 - alpha) */
    int map_type;               /* RT_IMG_PLANAR ... */
    int once;
    int interp;                 /* RT_IMG_INTERP_NONE ... */
    int use;                    /* RT_IMG_USE_*: image_map and bump_map: COLOR unless use_index */
    double all_filter, all_transmit;    /* `filter all F` / `transmit all T` (non-index images) */
    V3 gradient;                /* POV's image->Gradient: <1,-1,0> (planar u from x, v from y) */
    double torus_r0;            /* torus map major radius (POV: Gradient[X] = 1) */
    double off_u, off_v;        /* `offset`: already scaled by -w, -h as POV stores it */
    int material_n;             /* material_map: the number of textures (value = the index) */
    const char *path;           /* the file as found (for messages and H19's file lookups) */
    _Atomic(struct ImgTexture *) tex;   /* --texture-filter: the filtered copy (H19), or NULL */
    const RtPattern *warp;      /* image_map pigments: warps/turbulence given in the pigment
                                 * (the pattern's warps list and noise generator; its kind is
                                 * unused), applied before the lookup (POV's Warp_EPoint); NULL:
                                 * none. image_pattern/bump_map keep theirs in their RtPattern. */
};

/* Where point p (image space, after the pattern's transforms) falls on the image for the map's
 * map_type, once, repeat and offset: *x in [0, w), *y in [0, h) (row 0 at the top), in pixel
 * units. False when p is off the map (POV's map_pos returns 1). */
bool rt_image_map_pos(const RtImageMap *m, V3 p, double *x, double *y);
/* The (interpolated) colour and palette index at pixel coordinates x, y as rt_image_map_pos
 * gives them (POV's image_colour_at; *index -1 for images without a palette). */
RgColor rt_image_map_texel(const RtImageMap *m, double x, double y, int *index);

/* uvmap.c: the uv coordinates of a point on an object, in the object's own coordinates (before
 * its transform), as POV-Ray 3.7's UVCoord for that shape; sub as RtHit.sub. */
bool rt_object_uv(const RgObject *o, int sub, V3 local_p, double *u, double *v);
/* Note on rt_hit_uv (H15): shapes without their own uv (plane, cylinder, cone, disc, quadric,
 * triangle, polygon) get POV-Ray's default, the world-space hit point's <x, y>, and it returns
 * true for them too; false only without a hit (u = v = 0). */

#endif
