/* raytree.h — the ray tree of one pixel (--trace-pixel, .trace): the recorder the tracer calls and its text/JSON printers. */
#ifndef PRT_RAYTREE_H
#define PRT_RAYTREE_H

#include <stdio.h>
#include "render/trace.h"

/* A recorder hangs off RtThread.rec while one pixel is traced; every hook below is called as
 * `if (t->rec) rt_rec_...(t->rec, ...)`, so renders (rec == NULL) pay one test per event and
 * compute exactly what they computed before. The recorder only reads the tracer's values. */
typedef struct RtRecorder RtRecorder;

/* What a ray is. TIR: the reflected ray of a total internal reflection. */
typedef enum RtRecKind {
    RT_REC_CAMERA, RT_REC_REFLECTED, RT_REC_REFRACTED, RT_REC_TIR, RT_REC_SHADOW
} RtRecKind;

/* Why a branch ended. */
typedef enum RtRecEnd {
    RT_END_OPEN,            /* still being traced */
    RT_END_HIT,             /* hit an object and was shaded */
    RT_END_MISS,            /* nothing hit: the background / sky_sphere */
    RT_END_MAX_LEVEL,       /* max_trace_level reached: not traced */
    RT_END_ADC,             /* the ray's weight fell below adc_bailout: not traced */
    RT_END_LIGHT_CLEAR,     /* shadow ray: nothing between the point and the light */
    RT_END_LIGHT_FILTERED,  /* shadow ray: only transparent objects in the way */
    RT_END_BLOCKED,         /* shadow ray: an opaque object (or too little light left) */
    RT_END_TRUNCATED        /* the recorder was full: this ray's subtree is not shown */
} RtRecEnd;

/* The entries of a ray: its shading terms (the ones that add to its colour come first in this
 * list) and notes. */
typedef enum RtRecTerm {
    RT_T_AMBIENT, RT_T_EMISSION, RT_T_DIFFUSE, RT_T_PHONG, RT_T_SPECULAR, RT_T_REFLECTION,
    RT_T_TRANSMISSION, RT_T_TIR,
    RT_T__SUM,              /* the terms above sum to the ray's colour (without texture maps) */
    RT_T_PIGMENT = RT_T__SUM,   /* the pigment of a texture layer at the hit (rgbft) */
    RT_T_TEXMAP,            /* texture_map: the textures blended here and their weights */
    RT_T_FILTER,            /* shadow ray: a transparent object filtering the light */
    RT_T_LIGHT_NONE,        /* a light gives nothing here (spotlight cone, fade): no shadow ray */
    RT_T_LIGHT_BEHIND,      /* a light behind the surface (no diffuse back side) */
    RT_T_SHADOWLESS,        /* a shadowless light: no shadow ray */
    RT_T_NO_TEXTURE,        /* the object hit has no texture: black */
    RT_T__COUNT
} RtRecTerm;

/* One node of the tree: a ray or an entry of its parent ray, in the order the tracer made them. */
typedef struct RtRecNode {
    int is_ray;
    int parent, first, last, next;      /* tree links (indices, -1: none) */
    /* ray */
    RtRecKind kind;
    int level;                  /* POV-Ray's trace level of the ray (camera ray: 1) */
    int continued;              /* a straight-through transmission (same ior both sides) */
    double weight;              /* the weight compared with adc_bailout */
    V3 o, d;
    RtRecEnd end;
    const RgObject *obj;        /* hit object (the primitive), or a shadow ray's blocker */
    double t;                   /* hit distance (shadow ray: distance to the light) */
    V3 p, n, sn;                /* hit point, normal toward the ray, shading (perturbed) normal */
    int leaving;                /* the ray hit the inside of the surface */
    int interior_tex;           /* shaded with the object's interior_texture */
    double footprint;           /* --texture-filter beam width at the hit, else 0 */
    double blocker_t;           /* shadow ray: distance to its blocker */
    RtRGB colour;               /* the ray's colour (shadow ray: light arriving) */
    double transmit;
    RtRGB light_in;             /* shadow ray: the light's colour before the test */
    /* entry */
    RtRecTerm term;
    int layer, light;           /* 1-based texture layer / light, 0 when not for one */
    RtRGB weight3;              /* the term's factor (scalars as r = g = b) */
    RtRGB value;                /* what the term adds to the ray's colour (pigment: rgb) */
    double value2, value3;      /* pigment: filter, transmit; texmap: weights */
} RtRecNode;

struct RtRecorder {
    RtRecNode *nodes;
    int n, cap, limit;          /* limit: most nodes kept (the rest counted in dropped) */
    long dropped;
    int cur;                    /* the ray being traced, -1 */
    int pending_tir;            /* the next ray begun is a total internal reflection */
    int skip;                   /* rays begun after the recorder filled up, still open */
    /* filled by rt_trace_pixel */
    int px, py, width, height, antialias;
    int max_level;              /* max_trace_level and adc_bailout in force */
    double adc_bailout;
    RtSample lin;               /* the sample's linear colour, as the tracer returned it */
    float rgba[4];              /* the pixel as rt_render writes it (encoded, in [0,1]) */
};

RtRecorder *rt_rec_new(void);
void rt_rec_free(RtRecorder *r);
void rt_rec_clear(RtRecorder *r);

/* ---- hooks (render/trace.c, shade.c, light.c) ----------------------------------------- */
void rt_rec_ray_begin(RtRecorder *r, const RtTRay *ray, double weight, int level, bool continued);
/* A ray that is not traced (max_trace_level or adc_bailout): ends it. */
void rt_rec_ray_cut(RtRecorder *r, RtRecEnd why);
void rt_rec_hit(RtRecorder *r, const RtHit *h, V3 rawn, bool leaving, bool interior_tex);
void rt_rec_footprint(RtRecorder *r, double fp);
void rt_rec_miss(RtRecorder *r);
void rt_rec_ray_end(RtRecorder *r, const RtSample *out);
/* The next ray begun is the reflection of a total internal reflection. */
void rt_rec_next_is_tir(RtRecorder *r);
/* An entry of the current ray. */
void rt_rec_term(RtRecorder *r, RtRecTerm term, int layer, int light, RtRGB weight, RtRGB value);
void rt_rec_pigment(RtRecorder *r, int layer, RgColor pc, V3 sn);
void rt_rec_texmap(RtRecorder *r, double wa, double wb);
/* Shadow rays: begin (light index from 0), each filtering hit, end. */
void rt_rec_shadow_begin(RtRecorder *r, int light, V3 p, V3 dir, double dist, RtRGB col, int level);
void rt_rec_shadow_filter(RtRecorder *r, const RgObject *o, double t, RtRGB filt);
void rt_rec_shadow_end(RtRecorder *r, RtRecEnd why, const RgObject *blocker, double bt, RtRGB col);

/* ---- one pixel ------------------------------------------------------------------------- */

/* Traces the centre sample of pixel (px, py) (0-based, from the top left) of scene as rt_render
 * with opt would (same context, same sample, same arithmetic), recording its tree into rec
 * (NULL: not recorded). rec->rgba gets the pixel as rt_render writes it when anti-aliasing is
 * off. Returns 0, or -1 when the pixel is outside the image. */
int rt_trace_pixel(const RgScene *scene, const RtOptions *opt, int px, int py, RtRecorder *rec);

/* ---- printing --------------------------------------------------------------------------- */

/* The tree as indented text, or as one JSON object. src (may be NULL) turns object spans into
 * file:line:col; scene (may be NULL) names the top-level object a primitive belongs to. */
void rt_rec_print_text(FILE *f, const RtRecorder *r, const RgScene *scene, const SrcSet *src);
void rt_rec_print_json(FILE *f, const RtRecorder *r, const RgScene *scene, const SrcSet *src);

#endif
