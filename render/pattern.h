/* pattern.h — POV-Ray 3.7 pattern value functions, wave forms and warps (pure, parser-independent). */
#ifndef PRT_PATTERN_H
#define PRT_PATTERN_H

#include "render/noise.h"
#include "render/scene.h"
#include "render/xform.h"

/* Builder notes (POV-Ray 3.7 parse-time facts this module relies on; all verified on renders):
 * - The pigment's/normal's own transforms AND the object transforms applied later go to
 *   RgPigment.xf / RgNormal.xf (POV composes them into the head transform of the warp list,
 *   which runs first). Warps are RtWarp entries in source order.
 * - `turbulence`/octaves/omega/lambda make ONE RT_WARP_TURB kept at the END of the list (POV's
 *   Check_Turb appends one unless the last warp is already the classic turbulence). marble and
 *   wood read it themselves; agate and spiral use it as a warp and as their own turbulence;
 *   agate without one uses the default turbulence (POV always adds one for agate).
 * - Sub-pigments of a pigment_map / list (and sub-normals of a normal_map): transforms given
 *   on the parent must also be composed into each sub-pigment's xf (POV transforms the map
 *   entries too); sub-pigments are evaluated at the world point.
 * - checker/hexagon/brick/square/triangular/cubic/object colour lists are colour maps (or sub
 *   pigment lists) indexed 0, 1, 2, ...; with no list the POV default map applies.
 * - noise_generator: the pattern's own or the global one (default 2) must be stored resolved.
 * - gradient vectors and mapping-warp orientations are normalised (done here too).
 * - black_hole with repeat: call rt_warp_black_hole_fixup() after parsing (and warn). */

typedef enum RtPatKind {
    RT_PAT_AGATE, RT_PAT_BOXED, RT_PAT_BOZO, RT_PAT_BRICK, RT_PAT_BUMPS, RT_PAT_CELLS,
    RT_PAT_CHECKER, RT_PAT_CRACKLE, RT_PAT_CUBIC, RT_PAT_CYLINDRICAL, RT_PAT_DENTS,
    RT_PAT_GRADIENT, RT_PAT_GRANITE, RT_PAT_HEXAGON, RT_PAT_LEOPARD,
    RT_PAT_MANDEL, RT_PAT_JULIA, RT_PAT_MAGNET,
    RT_PAT_MARBLE, RT_PAT_ONION, RT_PAT_PLANAR, RT_PAT_QUILTED, RT_PAT_RADIAL,
    RT_PAT_RIPPLES, RT_PAT_SPHERICAL, RT_PAT_SPIRAL1, RT_PAT_SPIRAL2, RT_PAT_SPOTTED,
    RT_PAT_SQUARE, RT_PAT_TRIANGULAR, RT_PAT_WAVES, RT_PAT_WOOD, RT_PAT_WRINKLES,
    RT_PAT_NOISE,           /* the plain noise value (POV's NoisePattern; bozo/spotted/bumps) */
    RT_PAT_CALLBACK,        /* function / pigment_pattern / object: value from p->cb */
    RT_PAT_PLAIN,           /* always 0 */
    RT_PAT_AVERAGE,         /* average: weighted mean of the sub-pigments (sub_value = weights) */
    RT_PAT_SLOPE,           /* slope: needs the surface normal (RtPatCtx) */
    RT_PAT_AOI,             /* aoi: angle between surface normal and ray (RtPatCtx) */
    RT_PAT_OBJECT,          /* object { }: discrete 0 outside / 1 inside, from p->cb (insideness) */
    RT_PAT_FACETS,          /* facets: normals only (value 0 as a pigment) */
    RT_PAT_IMAGE,           /* image_pattern / bump_map: value from p->image (render/image_map.h) */
    RT_PAT_TILING,          /* tiling N: p->tiling_type (render/pat_tiling.c) */
    RT_PAT_DENSITY,         /* density_file df3: p->extra (render/pat_density.c) */
    RT_PAT__COUNT
} RtPatKind;

typedef enum RtWave {
    RT_WAVE_RAMP, RT_WAVE_SINE, RT_WAVE_TRIANGLE, RT_WAVE_SCALLOP, RT_WAVE_CUBIC, RT_WAVE_POLY
} RtWave;

typedef enum RtWarpKind {
    RT_WARP_TRANSFORM,      /* point := inverse(xf) point */
    RT_WARP_TURB,           /* the pattern's own `turbulence` (classic; marble/wood use it themselves) */
    RT_WARP_EXTRA_TURB,     /* warp { turbulence ... } */
    RT_WARP_REPEAT,         /* warp { repeat V offset V flip V } */
    RT_WARP_BLACK_HOLE,     /* warp { black_hole C, R strength falloff inverse repeat turbulence } */
    RT_WARP_PLANAR,         /* warp { planar [V [, offset]] }: uses map.orientation, map.offset */
    RT_WARP_CYLINDRICAL,    /* warp { cylindrical orientation V dist_exp F } */
    RT_WARP_SPHERICAL,      /* warp { spherical orientation V dist_exp F } */
    RT_WARP_TOROIDAL,       /* warp { toroidal orientation V dist_exp F major_radius F } */
    RT_WARP_CUBIC           /* warp { cubic } */
} RtWarpKind;

typedef struct RtWarp {
    RtWarpKind kind;
    Xform xf;                                   /* TRANSFORM */
    RtTurb turb;                                /* TURB / EXTRA_TURB */
    struct {
        int axis;                               /* 0..2: the non-zero component of the repeat vector */
        double width;                           /* that component */
        V3 offset, flip;                        /* flip: 1 or -1 per axis (default <1,1,1>) */
    } repeat;
    struct {
        V3 center;
        double radius, strength, power;         /* strength 1, power (falloff) 2 */
        int inverse;
        int repeat;                             /* repeat V given */
        V3 repeat_vec;
        int uncertain;                          /* `turbulence V` inside black_hole given */
        V3 uncertainty;
    } bh;
    struct {                                    /* PLANAR / CYLINDRICAL / SPHERICAL / TOROIDAL */
        V3 orientation;                         /* <0,0,1> */
        double dist_exp;                        /* 0 */
        double offset;                          /* planar: 0 */
        double major_radius;                    /* toroidal: 1 */
    } map;
} RtWarp;

/* A warp of the given kind with POV's defaults (turbulence octaves 6 omega 0.5 lambda 2;
 * repeat flip <1,1,1>; black hole radius 1 strength 1 falloff 2; mapping orientation z). */
void rt_warp_init(RtWarp *w, RtWarpKind kind);

/* Value of a callback pattern (function, pigment_pattern, object) at pattern-space point p. */
typedef double (*RtPatternFn)(void *ctx, V3 p);

typedef struct RtPattern {
    RtPatKind kind;
    RtWave wave;            /* ramp (marble and wood: triangle, set by rt_pattern_init) */
    double frequency;       /* 1 */
    double phase;           /* 0 */
    double exponent;        /* poly_wave exponent, 1 */
    int noise_generator;    /* effective generator 1..3 (the builder resolves 0 to the global one) */
    const RtWarp *warps;    /* applied in order before the pattern (POV's Warp_EPoint) */
    int nwarps;

    V3 gradient;            /* gradient axis, <1,0,0> */
    double agate_turb;      /* agate_turb 1.0 */
    V3 brick_size;          /* <8,3,4.5> */
    double mortar;          /* 0.5 */
    double crackle_metric;  /* 2 */
    double crackle_offset;  /* 0 */
    int crackle_solid;      /* 0 */
    V3 crackle_form;        /* <-1,1,0> */
    double control0, control1; /* quilted: 1, 1 */
    int arms;               /* spiral1/2 */
    /* fractals */
    int max_iter;           /* mandel/julia/magnet ITERATIONS */
    int fractal_exponent;   /* 2, 3, 4 or more (mandel/julia); magnet: 1 or 2 (its type) */
    double julia_u, julia_v;/* julia / magnet julia complex constant */
    int magnet_julia;       /* magnet ... julia <u,v> given */
    int interior_type, exterior_type;   /* 0, 1 */
    double interior_factor, exterior_factor; /* 1, 1 */
    /* ripples / waves: number_of_waves (global setting, default 10) */
    int nwaves;
    /* callback */
    RtPatternFn cb;
    void *cb_ctx;
    int cb_raw;             /* 0: values > 1 wrap with fmod (function pattern); 1: as returned
                               (pigment_pattern's greyscale, object's 0/1) */
    /* slope (set with rt_pattern_slope_setup) */
    V3 slope_dir, alt_dir;          /* unit vectors (or 0) */
    double slope_len, alt_len;      /* relative weights, slope_len + alt_len = 1 */
    double slope_lo, slope_width;   /* low slope, high - low (0: unused) */
    double alt_lo, alt_width;       /* low altitude, high - low (0: unused) */
    int slope_point_at;
    /* added for the second textures session (lead, 2026-12-14) */
    int uv_mapping;         /* uv_mapping: the pattern is evaluated at <u, v, 0> of the hit */
    const void *image;      /* RT_PAT_IMAGE: an RtImageMap */
    int tiling_type;        /* RT_PAT_TILING: 1..27 */
    const void *extra;      /* RT_PAT_DENSITY and later kinds: their data */
    /* added by H20 */
    int interpolate;        /* RT_PAT_DENSITY: `interpolate N` (0 none, 1 trilinear, 2 tricubic) */
} RtPattern;

/* What some patterns need besides the point: the (perturbed, unit, world-space) surface
 * normal and intersection point for slope, the ray direction for aoi. May be NULL. */
typedef struct RtPatCtx {
    int has_normal;
    V3 normal;
    V3 ipoint;
    int has_ray;
    V3 ray_dir;
    /* added 2026-12-14: the hit being shaded (an RtHit, render/accel.h), for uv_mapping and
     * image maps; NULL when there is none (sky, media). footprint: world-space width of the
     * pixel's ray beam at the hit (0 unless texture filtering is on: --texture-filter). */
    const void *hit;
    double footprint;
    /* added by H20 for image maps' filtered lookups: the pigment's pattern -> world transform
     * (RgPigment.xf of an RG_PIG_IMAGE pigment being evaluated), NULL = identity / unknown */
    const Xform *pat_xf;
#define RT_PATCTX_PAT_XF 1
    int uv_mapped;          /* the pattern point is the hit's <u, v, 0> (inside a uv_mapping wrapper) */
#define RT_PATCTX_UV_MAPPED 1
} RtPatCtx;

/* slope { [point_at] V [, lo, hi] [altitude A [, alo, ahi]] } as POV's parser prepares it.
 * Pass alt = <0,0,0> when there is no altitude. Returns -1 when both vectors are zero
 * (POV: "Zero length for both slope and gradient."), 1 when lo == hi != 0 (POV warns
 * "Zero gradient range, ignoring." and ignores the range), else 0. */
int rt_pattern_slope_setup(RtPattern *p, V3 slope, double lo, double hi, V3 alt, double alo,
                           double ahi, int point_at);

/* Defaults for a pattern of the given kind (including POV's wave form defaults). */
void rt_pattern_init(RtPattern *p, RtPatKind kind);
/* Discrete patterns (checker, brick, hexagon, cubic, square, triangular, object) return an index and
 * ignore frequency/phase/wave; this says how many entries their list/map takes (0: continuous). */
int rt_pattern_discrete_count(RtPatKind kind);

/* POV's parse-time sanity check for a black hole with `repeat` (call after parsing it): on each
 * repeated axis the centre is raised to at least the radius and the repeat vector to at least
 * centre + radius + uncertainty. Returns a bit mask (1 x, 2 y, 4 z) of the axes whose repeat
 * vector was increased (POV warns "Black Hole repeat vector X too small ; increased to %g"). */
int rt_warp_black_hole_fixup(RtWarp *w);

/* tiling N (render/pat_tiling.c): the value of tiling pattern `type` at pattern-space point p
 * (the x-z plane); rt_tiling_supported says which types are implemented (all, 1..27). */
double rt_tiling_value(int type, V3 p);
int rt_tiling_supported(int type);

/* density_file df3 (render/pat_density.c): the voxels normalised to [0, 1]. */
typedef struct RtDensityFile {
    int nx, ny, nz;         /* grid size */
    int bytes;              /* 1, 2 or 4 bytes per voxel in the file */
    const double *v;        /* nx*ny*nz values, x fastest */
} RtDensityFile;
/* Reads a df3 file into *out with memory from alloc(actx, n); returns NULL or an error text. */
const char *rt_density_load(const char *path, void *(*alloc)(void *, size_t), void *actx,
                            RtDensityFile *out);
/* The value at pattern-space point p (0 outside the unit cube); interpolate 0 nearest voxel,
 * 1 trilinear, 2 tricubic (POV-Ray takes it modulo 10). */
double rt_density_value(const RtDensityFile *d, int interpolate, V3 p);

/* Apply the warp list to a pattern-space point (POV's Warp_EPoint). */
V3 rt_pattern_warp(const RtPattern *p, V3 point);
/* Raw pattern value at an already-warped point (no frequency/wave). */
double rt_pattern_raw(const RtPattern *p, V3 point);
/* frequency, phase and wave form (POV's ContinuousPattern::Evaluate tail). */
double rt_pattern_wave(const RtPattern *p, double value);
/* The full evaluation: warps, raw value, wave. Point is in pattern space (after the pigment's
 * own transform). Returns [0,1] for continuous patterns, the index for discrete ones. */
double rt_pattern_eval(const RtPattern *p, V3 point);
/* The same with the surface context (slope, aoi; others ignore it). */
double rt_pattern_eval_ctx(const RtPattern *p, V3 point, const RtPatCtx *ctx);

/* ---- pigments built on a pattern (RgPigment.kind == RG_PIG_PATTERN) ----------------- */

#include "render/colormap.h"

/* What RgPigment.pattern points to. Either a colour map (cmap; n == 0 means the pattern's
 * POV default map), or a list of sub-pigments with their map values (pigment_map; and the
 * checker/hexagon/brick/... pigment lists, which use values 0, 1, 2, ...). */
typedef struct RtPigmentPattern {
    RtPattern pat;
    RtBlendMap cmap;
    int nsub;
    const double *sub_value;        /* nsub ascending map values */
    const RgPigment *const *sub;    /* nsub sub-pigments (evaluated at the same world point) */
} RtPigmentPattern;

/* Colour of a pattern pigment at a world point: applies pig->xf's inverse, then the pattern. */
RgColor rt_pigment_pattern_color(const RgPigment *pig, V3 world_point);
/* Any pigment (solid or pattern). */
RgColor rt_pigment_color(const RgPigment *pig, V3 world_point);
/* The same with the surface context (needed by slope/aoi pigments, also inside maps). */
RgColor rt_pigment_color_ctx(const RgPigment *pig, V3 world_point, const RtPatCtx *ctx);

/* ---- normals built on a pattern (RgNormal.pattern) ---------------------------------- */

/* slope_map entry: [value, <height, slope>] */
typedef struct RtSlopeEntry {
    double value, height, slope;
} RtSlopeEntry;

/* What RgNormal.pattern points to. The bump amount is RgNormal.amount (POV default 0.5; the
 * builder applies bump_size / the `normal { pattern amount }` value there), RgNormal.xf is the
 * head transform (as RgPigment.xf). bumps, dents, ripples, waves, wrinkles, quilted, facets and
 * average use POV's dedicated normal functions; every other kind samples the pattern at four
 * tetrahedral offsets (accuracy `delta`) through the optional slope_map. A normal_map is the
 * list sub/sub_value (for average: weights). */
typedef struct RtNormalPattern {
    RtPattern pat;
    double delta;                       /* accuracy, 0.02 */
    int dont_scale_bumps;               /* no_bump_scale */
    int nslope;
    const RtSlopeEntry *slope_map;      /* nslope ascending entries, or NULL */
    int nsub;
    const double *sub_value;
    const RgNormal *const *sub;
    double facets_size;                 /* facets: size 0.1 */
    double facets_coords;               /* facets: coords F (0: off) */
    double facets_metric;               /* facets: metric 2 */
    /* added for the second textures session (H20) */
    int bump_map;                       /* pat.kind RT_PAT_IMAGE from bump_map {} (not image_pattern):
                                           rt_normal_perturb calls rt_bump_map_perturb */
    double bump_size;                   /* bump_map's bump_size: the builder passes the normal's
                                           amount in and stores what bld_bump_map leaves here
                                           back into RgNormal.amount */
    int uv_texture;                     /* a uv_mapping wrapper made by texture { uv_mapping }: POV
                                           turns the normal by the texture's transforms (RgNormal.xf
                                           here: the object transforms) around the perturbation
                                           (Warp_Normal / UnWarp_Normal); normal { uv_mapping } does not */
} RtNormalPattern;

void rt_normal_pattern_init(RtNormalPattern *np, RtPatKind kind);

/* Perturb the unit world-space normal n (already facing the ray) at world point p with one
 * normal layer; returns the new normal, normalised (POV's Perturb_Normal + the tracer's
 * normalisation). NULL or a normal without pattern data returns n unchanged. */
V3 rt_normal_perturb(const RgNormal *nrm, V3 world_point, V3 n, const RtPatCtx *ctx);
/* POV's Warp_Normal / UnWarp_Normal: a world normal into the normal pattern's space (through
 * nrm->xf and the transform warps, as M^T n) and back (inverse transpose), normalised unless
 * no_bump_scale. Shared by the pattern normals and bump_map (render/image_map.c). */
V3 rt_normal_to_pattern(const RgNormal *nrm, const RtNormalPattern *np, V3 n);
V3 rt_normal_from_pattern(const RgNormal *nrm, const RtNormalPattern *np, V3 n);

/* ---- texture maps (RgTexture.tmap; added by the textures builder) -------------------- */

/* texture_map and the checker/hexagon/brick/... texture lists: the pattern (with its head
 * transform xf, pattern space -> world) picks or blends the n textures (values ascending; the
 * lists use 0, 1, 2, ...). The textures are evaluated at the world point, as POV-Ray does. */
typedef struct RtTextureMap {
    RtPattern pat;
    Xform *xf;
    int n;
    const double *value;
    const RgTexture *const *tex;
} RtTextureMap;

#endif
