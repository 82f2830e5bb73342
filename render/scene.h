/* scene.h — the render graph: the immutable scene the evaluator builds and every tracer thread reads. */
#ifndef PRT_SCENE_H
#define PRT_SCENE_H

#include <stdbool.h>
#include <stdint.h>
#include "lexer/source.h"
#include "render/vec.h"
#include "render/xform.h"

/* Colours are 5 floats: red, green, blue, filter, transmit (POV's rgbft). */
typedef struct RgColor { double r, g, b, f, t; } RgColor;

/* ---- materials ------------------------------------------------------------------------ */

typedef enum RgPigmentKind {
    RG_PIG_SOLID,       /* colour */
    RG_PIG_PATTERN,     /* a pattern with a colour map / pigment map: textures issue */
    RG_PIG_IMAGE        /* image_map: pattern points to an RtImageMap (render/image_map.h) */
} RgPigmentKind;

typedef struct RgPigment {
    RgPigmentKind kind;
    RgColor color;          /* RG_PIG_SOLID */
    Xform *xf;              /* pattern space -> world, or NULL (identity) */
    void *pattern;          /* pattern data, owned by render/pattern*.c (textures issue) */
} RgPigment;

typedef struct RgNormal {    /* perturbation: textures issue; the foundation keeps it NULL */
    int kind;
    double amount;
    Xform *xf;
    void *pattern;
} RgNormal;

/* POV-Ray 3.7 finish; defaults are POV's (see eval's finish builder). */
typedef struct RgFinish {
    RgColor ambient;            /* rgb used; default 0.1 */
    RgColor emission;           /* default 0 */
    double diffuse, diffuse_back; /* 0.6, 0 */
    int diffuse_albedo;         /* `diffuse albedo` given */
    double brilliance;          /* 1 */
    double crand;               /* 0 */
    double phong, phong_size;   /* 0, 40 */
    int phong_albedo;
    double specular, roughness; /* 0, 0.05 */
    int specular_albedo;
    double metallic;            /* 0 (1 when `metallic` given alone) */
    RgColor reflection_min;     /* reflection { min max }: default 0 */
    RgColor reflection_max;
    double reflection_falloff;  /* 1 */
    double reflection_exponent; /* 1 */
    int reflection_fresnel;     /* `fresnel` inside reflection {} */
    double reflection_metallic; /* `metallic` inside reflection {} (0 = off) */
    int conserve_energy;
    double irid_amount, irid_thickness, irid_turbulence; /* parsed; iridescence later */
} RgFinish;

typedef struct RgTexture RgTexture;
struct RgTexture {
    RgPigment *pigment;     /* never NULL once built (default: black) */
    RgNormal *normal;       /* NULL: no perturbation */
    RgFinish *finish;       /* never NULL once built */
    RgTexture *next_layer;  /* layered textures: the layer below this one, or NULL */
    const void *tmap;       /* texture_map / texture list (an RtTextureMap, render/pattern.h):
                             * when set, this texture is that map and the other fields are unused */
};

typedef struct RgInterior {
    double ior;             /* 1: no refraction */
    double caustics, dispersion, dispersion_samples; /* parsed; T2 */
    double fade_distance;   /* 0: off */
    double fade_power;      /* POV default 0 -> treated as 2 when fade_distance is set? see eval */
    RgColor fade_color;     /* default black */
} RgInterior;

/* ---- objects ------------------------------------------------------------------------- */

typedef enum RgKind {
    RG_SPHERE, RG_BOX, RG_PLANE, RG_CYLINDER, RG_CONE, RG_DISC, RG_QUADRIC, RG_TORUS,
    RG_UNION, RG_MERGE, RG_INTERSECTION, RG_DIFFERENCE,
    RG_MESH, RG_TRIANGLE, RG_SMOOTH_TRIANGLE, RG_POLYGON,   /* meshes issue: render/mesh.h */
    RG_POLY_SURF,   /* added 2026-12-14 (H24): quartic, cubic, poly { ORDER, <...> } */
    /* added 2026-12-20 (seams for the T2 shapes; each shape's owner fills its struct) */
    RG_PRISM, RG_LATHE, RG_SOR,         /* sweeps: render/shape_sweep*.c (struct RgSweep) */
    RG_BLOB,                            /* render/shape_blob.c (struct RgBlob) */
    RG_SUPERELLIPSOID,                  /* render/shape_superellipsoid.c */
    RG_BICUBIC,                         /* render/shape_bicubic.c (H41; struct RgBicubic) */
    RG_JULIA,                           /* render/shape_julia.c (H42; struct RgJulia) */
    RG__KIND_COUNT
} RgKind;

enum {
    RG_NO_SHADOW    = 1u << 0,
    RG_HOLLOW       = 1u << 1,
    RG_INVERSE      = 1u << 2,   /* inside and outside swapped */
    RG_OPEN         = 1u << 3,   /* cylinder/cone without caps */
    RG_NO_IMAGE     = 1u << 4,
    RG_NO_REFLECTION = 1u << 5,
    RG_DOUBLE_ILLUMINATE = 1u << 6,
    RG_STURM        = 1u << 7,
    RG_HOLLOW_SET   = 1u << 8,   /* hollow was given explicitly (on or off) */
    RG_UV_MAPPING   = 1u << 9,   /* added 2026-12-14 (H17): object-level uv_mapping given: the
                                  * textures given after it are uv-mapped (eval only) */
    RG_CSG_CHILD    = 1u << 10   /* added 2026-12-20 (H42): set on a julia_fractal made a CSG
                                  * child (POV-Ray then reports all its crossings, else the first) */
};

typedef struct RgObject RgObject;

/* "sphere", "box", ... as the SDL spells the kind; "object" for a value outside the enum
 * (render/scene.c: the one table; a new kind adds its name there). */
const char *rg_kind_name(RgKind k);

struct RgObject {
    RgKind kind;
    unsigned flags;
    Xform *xf;              /* object space -> world (for CSG: -> parent space); NULL = identity */
    RgTexture *tex;         /* NULL only for CSG nodes whose children all carry their own */
    RgTexture *interior_tex;
    RgInterior *interior;   /* NULL: ior 1, no fade */
    RgObject **kids;        /* CSG children (for RG_DIFFERENCE: kids[0] minus the rest) */
    int nkids;
    RgObject **clip;        /* clipped_by objects (intersection of all), or NULL */
    int nclip;
    RgObject **bound;       /* bounded_by objects, or NULL */
    int nbound;
    Span span;              /* the block that made it, for messages and signatures */
    union {
        struct { V3 center; double radius; } sphere;
        struct { V3 lo, hi; } box;
        struct { V3 normal; double dist; } plane;           /* normal . p = dist */
        struct { V3 base, cap; double base_r, cap_r; } cone; /* cylinder: base_r == cap_r */
        struct { V3 center, normal; double radius, hole; } disc;
        /* quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }:
         * A x2 + B y2 + C z2 + D xy + E xz + F yz + G x + H y + I z + J = 0 */
        struct { double a, b, c, d, e, f, g, h, i, j; } quadric;
        struct { double major, minor; } torus;               /* in the y = 0 plane */
        struct { const struct RtMesh *m; } mesh;             /* shared by copies (mesh.h) */
        struct { const struct RtTri *t; } tri;               /* triangle, smooth_triangle */
        struct { const struct RtPoly *p; } poly;
        /* added 2026-12-14 (H24): the polynomial surface sum c[m] x^i y^j z^k = 0 of the given
         * order (2..6), terms in POV-Ray's order (i, then j, then k descending; i+j+k <= order),
         * C(order+3, 3) of them; shared by copies */
        struct { int order; const double *c; } psurf;
        /* added 2026-12-20: prism, lathe, sor (the type is the owner's; shared by copies) */
        struct { const struct RgSweep *s; } sweep;
        struct { const struct RgBlob *b; } blob;                /* shared by copies */
        struct { double e, n; } superellipsoid;                 /* east-west, north-south exponents */
        struct { const struct RgBicubic *p; } bicubic;          /* H41: render/bicubic.h; shared by copies */
        struct { const struct RgJulia *j; } julia;              /* H42: render/julia.h; shared by copies */
    } u;
};

/* ---- lights and camera ------------------------------------------------------------------ */

typedef enum RgLightKind { RG_LIGHT_POINT, RG_LIGHT_SPOT, RG_LIGHT_PARALLEL } RgLightKind;

typedef struct RgLight {
    RgLightKind kind;
    V3 pos;
    RgColor color;
    V3 point_at;            /* spot and parallel */
    double radius, falloff, tightness;  /* degrees as written; spot defaults 30, 45, 0 */
    int shadowless;
    double fade_distance, fade_power;   /* 0: off */
    int media_interaction, media_attenuation;
    Span span;
    /* added 2026-12-20: area_light AXIS1, AXIS2, SIZE1, SIZE2 (size1 == 0: a point light) */
    V3 area_axis1, area_axis2;
    int area_size1, area_size2;
    int adaptive;               /* adaptive N; -1 when not given (POV: every sample) */
    int jitter, circular, orient;
    int area_illumination;
} RgLight;

typedef enum RgCameraKind {
    RG_CAM_PERSPECTIVE, RG_CAM_ORTHOGRAPHIC,
    /* added 2026-12-20 (camera types; render/camera.c) */
    RG_CAM_FISHEYE, RG_CAM_ULTRA_WIDE_ANGLE, RG_CAM_OMNIMAX, RG_CAM_PANORAMIC,
    RG_CAM_CYLINDER, RG_CAM_SPHERICAL
} RgCameraKind;

/* Fully resolved by the evaluator (look_at, sky, angle, right/up handedness already applied):
 * the primary ray through image coordinates (sx, sy) in [-0.5, 0.5] (sx to the right, sy up)
 * is, for perspective, origin = location, dir = direction + sx*right + sy*up; for orthographic,
 * origin = location + sx*right + sy*up, dir = direction. */
typedef struct RgCamera {
    RgCameraKind kind;
    V3 location, direction, right, up;
    const RgNormal *normal;     /* added by H20: camera normal {} perturbing the primary rays, or NULL */
    /* added 2026-12-20 (camera types): the angle as given (degrees; horizontal, and vertical
     * for spherical), cylinder type 1..4; render/camera.c has each type's mapping */
    double angle, v_angle;
    int cyl_type;
    /* added 2026-12-20 (H43, focal blur; render/focal_blur.c): on when aperture != 0 and
     * blur_samples > 0; focal_distance along direction (already defaulted by eval) */
    double aperture, focal_distance, confidence, variance;
    int blur_samples, blur_samples_min;
} RgCamera;

/* ---- the scene ------------------------------------------------------------------------- */

typedef struct RgGlobals {
    int max_trace_level;        /* 5 */
    double adc_bailout;         /* 1/255 */
    RgColor ambient_light;      /* 1,1,1 */
    double assumed_gamma;       /* 0 when not given */
    int assumed_gamma_set;
    double version;             /* #version in force at the end of parsing (3.7 default) */
    double max_intersections;   /* parsed, unused */
    int number_of_waves;
    int noise_generator;        /* 2 */
    int version_missing;        /* the scene had no #version directive: POV-Ray 3.7 then renders
                                 * it as a pre-3.7 scene (measured: no gamma unless assumed_gamma
                                 * is given, rgb 0.5 written as 128 not 188; 3.6 filter opacity).
                                 * Set by eval (or eval sets version to 3.62 instead). */
    RgColor irid_wavelength;    /* global_settings irid_wavelength; all 0 = POV-Ray 3.7's default <0.70,0.52,0.48> */
} RgGlobals;

typedef struct RgScene {
    RgCamera camera;
    RgLight *lights;
    int nlights;
    RgObject **objects;         /* top-level objects placed in the scene, in source order */
    int nobjects;
    RgColor background;         /* default black, transmit 1? see eval */
    int background_set;
    RgGlobals globals;
    void *arena;                /* owner of everything above (freed with the scene) */
    const RgPigment *const *sky;    /* sky_sphere pigments in source order (the last is in front), or NULL */
    int nsky;
    Xform *sky_xf;                  /* sky_sphere transforms (ray direction -> pigment space), or NULL */
    RgColor sky_emission;           /* sky_sphere emission (POV-Ray default rgb 1) */
    /* added 2026-12-20: fogs in source order (render/fog.c owns struct RgFog), or NULL */
    const struct RgFog *const *fogs;
    int nfogs;
    /* added 2026-12-20 (H44): rainbows in source order (render/rainbow.c owns struct RgRainbow), or NULL */
    const struct RgRainbow *const *rainbows;
    int nrainbows;
    /* added 2026-12-20: the interior identities (RtInteriors ids, render/trace.h: the interior,
     * or the object itself when it has none) of the scene's objects that are not hollow, sorted;
     * built by eval only when the scene has fog or a rainbow (POV-Ray applies neither on a ray
     * inside such an object). rt_scene_is_solid (render/scene.c) looks one up. */
    const void *const *solid_ids;
    int nsolid;
} RgScene;

/* Whether interior identity id is in s->solid_ids (render/scene.c). */
bool rg_scene_is_solid(const RgScene *s, const void *id);

#endif
