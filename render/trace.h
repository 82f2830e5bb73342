/* trace.h — private interface of the Whitted tracer: per-render context, per-thread state, colour helpers. */
#ifndef PRT_TRACE_H
#define PRT_TRACE_H

#include <stdint.h>
#include <stdbool.h>
#include "render/scene.h"
#include "render/accel.h"
#include "render/render.h"

/* POV-Ray's generic EPSILON (1e-10) for "is zero" tests in the shading code. */
#define RT_EPS          1.0e-10
/* POV-Ray SHADOW_TOLERANCE / SMALL_TOLERANCE: shadow rays ignore hits this close to either end. */
#define RT_SHADOW_TOL   1.0e-3
/* Deepest nesting of interiors a ray keeps track of, and most texture layers shaded. */
#define RT_MAX_INTERIORS 16
#define RT_MAX_LAYERS    16
/* Highest number of lights whose shadow test is cached per shading point. */
#define RT_LIGHT_CACHE   64

/* ---- linear RGB arithmetic ---------------------------------------------------------------- */

typedef struct RtRGB { double r, g, b; } RtRGB;

static inline RtRGB rgb(double r, double g, double b) { RtRGB c = {r, g, b}; return c; }
static inline RtRGB rgb1(double v) { return rgb(v, v, v); }
static inline RtRGB rgb_add(RtRGB a, RtRGB b) { return rgb(a.r + b.r, a.g + b.g, a.b + b.b); }
static inline RtRGB rgb_sub(RtRGB a, RtRGB b) { return rgb(a.r - b.r, a.g - b.g, a.b - b.b); }
static inline RtRGB rgb_mul(RtRGB a, RtRGB b) { return rgb(a.r * b.r, a.g * b.g, a.b * b.b); }
static inline RtRGB rgb_scale(RtRGB a, double s) { return rgb(a.r * s, a.g * s, a.b * s); }
static inline RtRGB rgb_of(RgColor c) { return rgb(c.r, c.g, c.b); }
/* POV-Ray 3.7's greyscale weights */
static inline double rgb_grey(RtRGB c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }
static inline double rgb_max(RtRGB c) { return d_max(c.r, d_max(c.g, c.b)); }
static inline double rgb_max_abs(RtRGB c) { return d_max(fabs(c.r), d_max(fabs(c.g), fabs(c.b))); }
static inline double rgb_avg_abs(RtRGB c) { return (fabs(c.r) + fabs(c.g) + fabs(c.b)) / 3.0; }
static inline bool rgb_near_zero(RtRGB c, double eps)
{
    return fabs(c.r) < eps && fabs(c.g) < eps && fabs(c.b) < eps;
}
static inline bool rgb_is_zero(RtRGB c) { return c.r == 0.0 && c.g == 0.0 && c.b == 0.0; }

/* ---- per-render context (read-only while tracing) ------------------------------------------ */

/* Per-light values computed once per render. */
typedef struct RtLightPre {
    V3 axis;                    /* unit vector from the light toward point_at (spot, parallel) */
    double cos_radius, cos_falloff;
} RtLightPre;

typedef struct RtCtx {
    const RgScene *scene;
    const RtAccel *accel;
    const RtOptions *opt;
    int width, height;
    int legacy;                 /* #version < 3.7: POV-Ray's 3.6 opacity and sky rules */
    int want_shadows;           /* some light casts shadows */
    int want_reflection;        /* some finish reflects */
    int want_refraction;        /* some pigment filters/transmits (transmitted rays possible) */
    int max_level;
    double adc_bailout;
    RtRGB ambient_light;
    const RgInterior *cam_interiors[RT_MAX_INTERIORS]; /* interiors containing the camera */
    const void *cam_interior_ids[RT_MAX_INTERIORS];
    int ncam_interiors;
    double aa_gamma;            /* exponent applied before AA colour comparisons (1/2.5) */
    const RtLightPre *lpre;     /* one per scene light */
    RtRGB irid_wl;              /* iridescence wavelengths */
    int noise_generator;
    int all_opaque;             /* every object is opaque: a shadow ray ends at its first hit */
    const struct RtFocalBlur *focal;    /* added 2026-12-20 (H43): render/focal_blur.c, NULL
                                         * without camera aperture */
} RtCtx;

/* Interiors a ray is currently inside (innermost last); id distinguishes objects that share the
 * default interior (RgObject.interior == NULL). */
typedef struct RtInteriors {
    int n;
    const void *id[RT_MAX_INTERIORS];
    const RgInterior *in[RT_MAX_INTERIORS];
} RtInteriors;

enum { RT_KIND_PRIMARY, RT_KIND_REFLECT, RT_KIND_REFRACT, RT_KIND_SHADOW };
/* POV-Ray's flags accumulate down a ray tree: a ray that was ever reflected is a reflection ray
 * (no_reflection objects hide from it); the camera ray and rays only ever refracted from it are
 * image rays (no_image objects hide from them). */
enum { RT_HIST_REFLECTED = 1u, RT_HIST_REFRACTED = 2u };

/* A ray being traced with POV's ticket: its level, its kind and the interiors it is in. */
typedef struct RtTRay {
    RtRay r;
    int kind;
    unsigned hist;              /* RT_HIST_*: what this ray's ancestry did (POV's ray flags) */
    int alpha_bg;               /* the background gives transparency (primary/transmitted rays, +UA) */
    RtInteriors ins;
    double path;                /* added 2026-12-14: distance travelled from the camera to r.o
                                 * through reflections and refractions; kept only when
                                 * RtOptions.texture_filter is on (else 0) */
} RtTRay;

/* Render tiles are this many pixels square: fixed, so AA decisions never depend on threads. */
#define RT_TILE 32

/* Per-thread state: counters and deterministic random stream. */
typedef struct RtThread {
    const RtCtx *c;
    int level;                  /* current trace level (POV's ticket traceLevel) */
    uint64_t camera_rays, shadow_rays, reflected_rays, refracted_rays, aa_samples;
    uint64_t rng;               /* for crand: reseeded per pixel from the pixel coordinates */
    struct RtSample *aabuf;     /* adaptive AA (method 2) sub-sample grid, allocated per thread */
    unsigned char *aaflag;
    int aasize;
    struct RtRecorder *rec;     /* added 2026-12-14: ray-tree recorder (render/raytree.h) for
                                 * --trace-pixel, NULL in renders (the hooks then cost a test) */
} RtThread;

/* The colour a ray brings back: rgb plus POV's transmittance toward the background (alpha). */
typedef struct RtSample { RtRGB c; double t; } RtSample;

/* camera.c */
/* Primary ray for continuous image coordinates (px, py): pixel (i, j) has its centre at
 * (i + 0.5, j + 0.5), y downward, as POV-Ray samples. Returns 0 (ray unset) where the camera
 * has no ray (outside the fisheye/omnimax circle): POV-Ray makes that point black, transmit 1. */
int rt_camera_ray(const RgCamera *cam, int width, int height, double px, double py, RtRay *ray);

/* trace.c */
void rt_trace_init_interiors(RtCtx *c);
/* render.c: everything a render sets up before tracing (the context's rules, what the scene
 * needs, light precomputations, the accel, the camera's interiors), shared by rt_render and the
 * ray tree (raytree.c); st (may be NULL) gets left_out and build_seconds. 0, or -1. */
int rt_ctx_init(RtCtx *c, const RgScene *scene, const RtOptions *opt, RtStats *st);
void rt_ctx_release(RtCtx *c);
/* POV's TraceRay: returns the depth of the hit or HUGE_VAL. continued: a straight-through
 * transmission that does not count as a new level. */
double rt_trace_ray(RtThread *t, RtTRay *ray, double weight, bool continued, RtSample *out);
void rt_interiors_for(const RgObject *o, const void **id, const RgInterior **in);
bool rt_interiors_has(const RtInteriors *s, const void *id);
bool rt_interiors_remove(RtInteriors *s, const void *id);
void rt_interiors_push(RtInteriors *s, const void *id, const RgInterior *in);
/* traces a pixel sample (one camera ray) */
void rt_trace_sample(RtThread *t, double px, double py, RtSample *out);
/* Traces camera ray `ray` (ray->r set) for the sample at image point (px, py): the primary-ray
 * state (kind, the camera's interiors, the alpha rule), the thread's crand stream seeded from
 * where the sample is (and salt, 0 for the plain sample; focal blur salts each lens ray), the
 * camera-ray count. Shared by rt_trace_sample and focal blur. */
void rt_trace_primary(RtThread *t, RtTRay *ray, double px, double py, uint64_t salt, RtSample *out);
/* added 2026-12-20 (H31): the fog over one segment of a shadow ray (length len from o along
 * dir, the ray inside the interiors ins) for a light with media_attenuation on, as POV-Ray's
 * ComputeShadowMedia does: col attenuated (no fog colour added); col itself otherwise. For
 * light.c's rt_shadow: each segment up to a transparent object, then the rest to the light. */
RtRGB rt_fog_shadow(const RtCtx *c, const RgLight *l, const RtInteriors *ins, V3 o, V3 dir,
                    double len, RtRGB col);

/* shade.c */
/* POV's ComputeLightedTexture for one texture at a hit: colour and transmittance. */
void rt_shade(RtThread *t, RtTRay *ray, const RtHit *hit, const RgTexture *tex, V3 rawn,
              double weight, RtSample *out);
/* Shadow filtering through one texture (ComputeShadowTexture); hit (the shadow ray's hit, for
 * uv_mapping) may be NULL. */
RtRGB rt_shadow_texture(const RgTexture *tex, const RgInterior *in, const void *in_id,
                        const RtInteriors *ray_ins, V3 ipoint, V3 rawn, V3 dir, double depth,
                        const RtHit *hit);
void rt_reflect(RtThread *t, RtTRay *ray, const RgFinish *f, V3 ipoint, V3 n, V3 rawn, double weight,
                RtRGB *out);

/* light.c */
/* Direction to, distance of, and attenuated colour of light l seen from p (POV's
 * ComputeOneLightRay). */
RtRGB rt_light_ray(const RgLight *l, const RtLightPre *pre, V3 p, V3 *dir, double *dist);
void rt_light_pre(const RgLight *l, RtLightPre *pre);
/* Light colour left after the shadow ray from p toward the light (TraceShadowRay). */
RtRGB rt_shadow(RtThread *t, const RgLight *l, const RtTRay *eye, V3 p, V3 dir, double dist, RtRGB col);
bool rt_object_opaque(const RgObject *o);

/* pigment.c */
/* What slope/aoi-like patterns need besides the point (NULL when unknown). */
typedef struct RtPigCtx {
    V3 normal; V3 ray_dir;
    const void *hit;        /* added 2026-12-14: the RtHit (uv_mapping), or NULL */
    double footprint;       /* pixel footprint at the hit (--texture-filter), or 0 */
} RtPigCtx;
/* Pigment colour at world point p. Returns false when no colour applies there. */
bool rt_pigment(const RgPigment *pg, V3 p, const RtPigCtx *ctx, RgColor *out);
bool rt_pigment_may_transmit(const RgPigment *pg);

/* aa.c */
typedef struct RtTile { int x0, y0, x1, y1; } RtTile;   /* [x0,x1) x [y0,y1) */
/* Renders one tile into linear RGBT samples (out: tile-sized, row-major, 4 floats). */
void rt_aa_tile(RtThread *t, const RtTile *tile, double *out);
/* Side of the per-thread sub-sample grid method 2 needs (0 when it is not used). */
int rt_aa_buffer_size(const RtOptions *o);

/* encode.c */
typedef struct RtEncode {
    int none;           /* pre-3.7 scene without assumed_gamma: values written as they are */
    double work_gamma;  /* assumed_gamma: working values decode with v^work_gamma */
    double file_gamma;  /* 0: sRGB transfer, else power 1/file_gamma */
} RtEncode;
void rt_encode_setup(const RgScene *s, const RtOptions *o, RtEncode *e);
double rt_encode(const RtEncode *e, double v);

/* deterministic hashing for jitter and crand */
static inline uint64_t rt_hash64(uint64_t x)
{
    x ^= x >> 33; x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33; x *= 0xc4ceb9fe1a85ec53ULL;
    x ^= x >> 33;
    return x;
}
static inline double rt_hash_unit(uint64_t x) { return (double)(rt_hash64(x) >> 11) * (1.0 / 9007199254740992.0); }

#endif
