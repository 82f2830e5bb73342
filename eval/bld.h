/* bld.h — private to the builders (eval/bld_*.c): builder state, wrappers and shared helpers. */
#ifndef PRT_BLD_H
#define PRT_BLD_H

#include "eval/ev.h"

/* Conventions shared by the builder files
 * - Every RgObject the builders make is the first member of a BldObj (so a light_source
 *   inside a CSG can travel with it), every RgFinish the first member of a BldFinish (old
 *   `finish { ior }` forms). Only the builders create these, so the casts are safe.
 * - Transforms are applied eagerly, as POV-Ray does: a transform composes into RgObject.xf
 *   (object space -> parent space) and into the xf of every texture layer (pigment/normal
 *   pattern space -> world) already attached anywhere in the object's subtree, into the
 *   clipped_by/bounded_by objects (which live in the same space as the object itself, i.e.
 *   the object's parent space: their xf maps to that space) and into lights inside CSG
 *   (kept in world coordinates). Things given after a transform are not moved by it.
 * - Textures, pigments, normals, finishes and interiors reachable from a value are shared
 *   and never changed in place: every modification copies first (copy on write). Objects
 *   are private to their owner: `object { S }` deep-copies S.
 * - The default texture (#default) is applied when a top-level object is placed (POV's
 *   Post_Process), so it is the default in force at placement time. */

typedef struct BldObj {
    RgObject o;
    RgLight **lights;       /* light_sources inside this CSG (world coordinates) */
    int nlights;
} BldObj;

/* Every RgLight the builders make is the first member of a BldLight. */
typedef struct BldLight {
    RgLight l;
    RgObject *looks_like;   /* looks_like object (moved with the light, no_shadow), or NULL */
} BldLight;

typedef struct BldFinish {
    RgFinish f;
    double old_ior;         /* `finish { ior }` (deprecated): -1 when not given */
    double old_caustics;    /* -1 when not given */
} BldFinish;

typedef struct BldMaterial {
    RgTexture *tex;         /* NULL when not given */
    RgTexture *itex;
    RgInterior *inter;
} BldMaterial;

/* Camera as POV-Ray 3.7 keeps it while parsing (see bld_scene.c for the rules). */
enum { BLD_CAM_PERSPECTIVE, BLD_CAM_ORTHOGRAPHIC,
       /* added 2026-12-20 (camera types), the order of RgCameraKind */
       BLD_CAM_FISHEYE, BLD_CAM_ULTRA_WIDE_ANGLE, BLD_CAM_OMNIMAX, BLD_CAM_PANORAMIC,
       BLD_CAM_CYLINDER, BLD_CAM_SPHERICAL };
typedef struct BldCamera {
    int type;
    V3 location, direction, up, right, sky, look_at;
    double angle;
    const RgNormal *normal;     /* added by H20: camera normal {}, or NULL */
    double h_angle, v_angle;    /* added 2026-12-20: spherical angle H V (360, 180) */
    int cyl_type;               /* added 2026-12-20: cylinder 1..4 */
    /* added 2026-12-20 (H43): focal blur; focal_point is applied at the end of the block
     * (#version < 3.5: at once), focal_dist < 0 until then */
    double aperture, focal_dist, confidence, variance;
    int blur_samples, blur_samples_min, had_focal_point;
    V3 focal_point;
} BldCamera;

enum {
    BLD_WARN_NORMAL = 1u << 0,
    BLD_WARN_AREA = 1u << 1,
    BLD_WARN_MEDIA = 1u << 2,
    BLD_WARN_PHOTONS = 1u << 4,
    BLD_WARN_IRID = 1u << 5,
    BLD_WARN_MAP_ORDER = 1u << 6    /* bld_pattern.c: a blend map not in ascending order */
};

struct BldState {
    RgTexture *def_tex;     /* #default texture (pigment black, finish POV defaults) */
    BldCamera cam;          /* the scene camera (each camera block starts from the default) */
    int cam_given;
    unsigned warned;        /* BLD_WARN_* given once */
    void *images;           /* eval/bld_image.c: images read so far (cache) */
};

/* ---- bld_object.c ---- */
int bld_is_object_kw(int kw);
/* Builds an object block (shape, CSG, object{}, light_source) into a V_OBJECT or V_LIGHT. */
void bld_object_value(Ev *ev, const Ast *block, Value *out);
RgObject *bld_obj_copy(Ev *ev, const RgObject *o);
RgLight *bld_light_copy(Ev *ev, const RgLight *l);   /* with its looks_like object */
/* Places a built object at top level: push-down, default texture, lights to the scene. */
void bld_place_object(Ev *ev, RgObject *o);
void bld_place_light(Ev *ev, const RgLight *l);

/* ---- bld_mesh.c (meshes issue): triangle, smooth_triangle, polygon, mesh, mesh2 ---- */
int bld_is_mesh_kw(int kw);
/* Reads the shape's own items from c (the caller then reads the object modifiers). */
RgObject *bld_mesh_shape(Ev *ev, const Ast *block, EvCursor *c);

/* ---- bld_bicubic.c (added 2026-12-20, H41): bicubic_patch { }; the caller reads the modifiers ---- */
RgObject *bld_bicubic_shape(Ev *ev, const Ast *block, EvCursor *c);
/* At placement: the patches in o's tree are subdivided in world space, as POV-Ray does. */
void bld_bicubic_place(Ev *ev, RgObject *o);

/* ---- bld_julia.c (added 2026-12-20, H42): julia_fractal { }; the caller reads the modifiers ---- */
RgObject *bld_julia_shape(Ev *ev, const Ast *block, EvCursor *c);

/* ---- bld_blob.c (added 2026-12-20, H36): blob { }; the caller reads the modifiers ---- */
RgObject *bld_blob_shape(Ev *ev, const Ast *block, EvCursor *c);

/* ---- bld_super.c (H37): superellipsoid { <E, N> }; reads the shape's own items from c ---- */
RgObject *bld_superellipsoid(Ev *ev, const Ast *block, EvCursor *c);
/* ---- bld_tiles.c (H37): texture { tiles { TEXTURE tile2 TEXTURE } } makes t a checker map ---- */
void bld_tiles(Ev *ev, const Ast *block, RgTexture *t);

/* ---- bld_prism.c (H34): prism { }; the caller reads the modifiers (sturm among them) ---- */
RgObject *bld_prism_shape(Ev *ev, const Ast *block, EvCursor *c);

/* ---- bld_lathe.c (H35): lathe { } and sor { } (sor's open/sturm too); the caller reads the
 * modifiers ---- */
RgObject *bld_lathe_shape(Ev *ev, const Ast *block, EvCursor *c);

/* ---- bld_material.c ---- */
RgFinish *bld_new_finish(Ev *ev, const RgFinish *base);   /* NULL base: POV defaults */
RgPigment *bld_pigment(Ev *ev, const Ast *block, const RgPigment *base);
RgFinish *bld_finish_block(Ev *ev, const Ast *block, const RgFinish *base);
RgNormal *bld_normal(Ev *ev, const Ast *block, const RgNormal *base);
/* texture { ... }: a layer chain (top first). */
RgTexture *bld_texture(Ev *ev, const Ast *block);
RgInterior *bld_interior(Ev *ev, const Ast *block, const RgInterior *base);
BldMaterial *bld_material(Ev *ev, const Ast *block, const BldMaterial *base);
RgTexture *bld_tex_copy_layer(Ev *ev, const RgTexture *t);  /* one layer, next kept */
RgTexture *bld_tex_copy_chain(Ev *ev, const RgTexture *t);
RgTexture *bld_default_texture(Ev *ev);                     /* the #default texture (shared) */
int bld_color_item(Ev *ev, const Ast *it);    /* whether `it` starts a colour */
RgColor bld_next_color(Ev *ev, EvCursor *c);  /* reads a colour (with a leading color kw) */
/* A leading identifier or array element of that kind: consumed, its value in *out; else NULL
 * and nothing consumed. */
const Ast *bld_peek_value_of(Ev *ev, EvCursor *c, VKind kind, Value *out);
/* A keyword naming a pattern (checker, bumps, gradient, ...). */
int bld_is_pattern_kw(int kw);

/* ---- bld_pattern.c (textures issue): patterns, modifiers, warps, blend maps ---- */
int bld_pattern_kind(int kw);          /* RtPatKind of a pattern keyword, or -1 */
/* One pigment/normal item (pattern keyword with its operands and list, color_map,
 * pigment_map, normal_map, slope_map, bump_size, accuracy, pattern modifier): handled and 1,
 * else 0. *owned says whether the pattern data is already private to p / n. */
int bld_pigment_pattern_item(Ev *ev, EvCursor *c, const Ast *it, RgPigment *p, int *owned);
void bld_pigment_pattern_done(Ev *ev, RgPigment *p, int owned);
int bld_normal_pattern_item(Ev *ev, EvCursor *c, const Ast *it, RgNormal *n, int *owned);
void bld_normal_pattern_done(Ev *ev, RgNormal *n, int owned);
/* The items of a pigment / normal body read from a cursor (map entries: [v BODY]). */
RgPigment *bld_pigment_body(Ev *ev, EvCursor *c, const RgPigment *base);
RgNormal *bld_normal_body(Ev *ev, EvCursor *c, const RgNormal *base);
RgTexture *bld_texture_body(Ev *ev, EvCursor *c);
void bld_sky_sphere(Ev *ev, const Ast *block);   /* sky_sphere {} at top level (bld_material.c) */
/* texture patterns: texture_map, checker/hexagon/... texture lists (RgTexture.tmap) */
int bld_texture_pattern_item(Ev *ev, EvCursor *c, const Ast *it, RgTexture *t, int *owned);
void bld_texture_pattern_done(Ev *ev, RgTexture *t, int owned, Span at);
const void *bld_pattern_xf_texmap(Ev *ev, const void *tmap, const Xform *t);
/* A copy of p moved by t, sub-pigments (pigment_map, lists) moved too. */
RgPigment *bld_pattern_xf_pigment(Ev *ev, const RgPigment *p, const Xform *t);

/* ---- bld_xform.c ---- */
/* If `it` (just returned by ev_next) is translate/rotate/scale/matrix/transform, reads its
 * operand and stores the transform in *out, returning 1; else returns 0. */
int bld_xform_item(Ev *ev, EvCursor *c, const Ast *it, Xform *out);
Xform *bld_transform_block(Ev *ev, const Ast *block);   /* transform { ... } */
Xform *bld_xf_dup(Ev *ev, const Xform *t);
/* *slot = t ∘ *slot (allocating when *slot is NULL = identity). */
void bld_xf_apply(Ev *ev, Xform **slot, const Xform *t);
void bld_xf_object(Ev *ev, RgObject *o, const Xform *t);
RgTexture *bld_xf_texture(Ev *ev, const RgTexture *tex, const Xform *t);  /* copies */
void bld_xf_light(Ev *ev, RgLight *l, const Xform *t);   /* and its looks_like */
RgPigment *bld_xf_pigment(Ev *ev, const RgPigment *p, const Xform *t);   /* copies */
RgNormal *bld_xf_normal(Ev *ev, const RgNormal *n, const Xform *t);      /* copies */

/* ---- bld_scene.c ---- */
void bld_camera(Ev *ev, const Ast *block, BldCamera *cam);
RgLight *bld_light(Ev *ev, const Ast *block);
void bld_resolve_camera(const BldCamera *in, RgCamera *out);

/* ---- bld_fog.c (added 2026-12-20, H31) ---- */
void bld_fog(Ev *ev, const Ast *block);     /* fog {} at top level: appended to scene->fogs */

/* ---- bld_rainbow.c (added 2026-12-20, H44) ---- */
void bld_rainbow(Ev *ev, const Ast *block);     /* rainbow {} at top level: scene->rainbows */

/* ---- helpers (bld_scene.c) ---- */
/* A block that may start with an identifier declared as the same kind of block (kw: K_fog in
 * `fog { F ... }`, K_rainbow): that declared block, consumed from c, or NULL when the block
 * starts otherwise (a number, vector or colour stays for the items). Any other identifier is
 * "expected a <kw> identifier, not <kind>"; more than 32 levels "... nested too deeply". */
const Ast *bld_inherited_block(Ev *ev, EvCursor *c, int kw, int depth);
void *bld_alloc(Ev *ev, size_t n);
/* "unexpected 'foo' in sphere" style error for any item. */
_Noreturn void bld_unexpected(Ev *ev, const Ast *it, const char *where);
/* Optional value after a flag keyword (hollow [bool], metallic [amount]): when the next item
 * is an expression, reads it as a float; else returns dflt. */
double bld_opt_float(Ev *ev, EvCursor *c, double dflt);
void bld_warn_once(Ev *ev, unsigned bit, Span at, const char *msg);

/* ---- bld_image.c (textures issue, images): the block's items are read here ---- */
#include "render/pattern.h"
/* pigment { image_map { ... } }: turns p into an RG_PIG_IMAGE pigment (p->pattern). */
void bld_image_map_pigment(Ev *ev, const Ast *block, RgPigment *p);
/* image_pattern { ... }: pat->kind = RT_PAT_IMAGE, pat->image. */
void bld_image_pattern(Ev *ev, const Ast *block, RtPattern *pat);
/* normal { bump_map { ... } }: np->pat.kind = RT_PAT_IMAGE, np->pat.image, bump_size in np. */
void bld_bump_map(Ev *ev, const Ast *block, RtNormalPattern *np);
/* texture { material_map { ... } }: t becomes an image-indexed texture list (t->tmap). */
void bld_material_map(Ev *ev, const Ast *block, RgTexture *t);

/* ---- fn_pattern.c (textures issue, functions): `function { ... }` as a pattern ---- */
/* it is the A_FUNCTION item (already consumed from c); pat has been reset to RT_PAT_CALLBACK by
 * the caller (warps and noise generator given before it kept): sets pat->kind = RT_PAT_CALLBACK with
 * a compiled, thread-safe cb/cb_ctx (cb_raw 0: POV's wrap of values outside [0,1]). */
void bld_function_pattern(Ev *ev, EvCursor *c, const Ast *it, RtPattern *pat);

/* ---- bld_pattern.c (added by H20) ---- */
/* A copy of texture chain t with uv_mapping applied to every layer, as `texture { uv_mapping
 * ... }` does (pigments and normals wrapped, texture maps evaluated at <u, v, 0>). For the
 * object-level `uv_mapping` modifier. */
RgTexture *bld_uv_map_texture(Ev *ev, const RgTexture *t);
/* End of a texture body with a texture_map / list given in it: rewrites the patterns of its
 * textures so that they see the map's transformed and warped point, as POV-Ray evaluates them
 * (after: the transforms given in the body after the entries, already composed into them). */
void bld_texmap_push_point(Ev *ev, RgTexture *t, const Xform *after);

#endif
