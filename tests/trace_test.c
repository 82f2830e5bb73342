/* trace_test.c — the tracer against POV-Ray 3.7: hand-built scenes whose 64x48 renders must equal povray's bytes. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>
#include "render/render.h"
#include "render/trace.h"
#include "render/pattern.h"
#include "render/raytree.h"

/* ---- building scenes by hand (what the evaluator will produce) ----------------------------- */

typedef struct Pool { void *p[256]; int n; } Pool;
static Pool pool;

static void *alloc(size_t n)
{
    void *p = calloc(1, n);
    assert_non_null(p);
    assert_true(pool.n < 256);
    pool.p[pool.n++] = p;
    return p;
}

static void pool_free(void)
{
    for (int i = 0; i < pool.n; i++)
        free(pool.p[i]);
    pool.n = 0;
}

static RgColor col(double r, double g, double b, double f, double t)
{
    RgColor c = {r, g, b, f, t};
    return c;
}

static RgFinish deffin(void)
{
    RgFinish f;
    memset(&f, 0, sizeof f);
    f.ambient = col(0.1, 0.1, 0.1, 0, 0);
    f.diffuse = 0.6;
    f.brilliance = 1;
    f.phong_size = 40;
    f.roughness = 0.05;
    f.reflection_falloff = 1;
    f.reflection_exponent = 1;
    return f;
}

static RgTexture *tex(RgColor c, RgFinish f)
{
    RgTexture *t = alloc(sizeof *t);
    t->pigment = alloc(sizeof *t->pigment);
    t->pigment->kind = RG_PIG_SOLID;
    t->pigment->color = c;
    t->finish = alloc(sizeof *t->finish);
    *t->finish = f;
    return t;
}

static RgObject *sphere(V3 c, double r, RgTexture *t)
{
    RgObject *o = alloc(sizeof *o);
    o->kind = RG_SPHERE;
    o->u.sphere.center = c;
    o->u.sphere.radius = r;
    o->tex = t;
    return o;
}

static RgObject *plane(V3 n, double d, RgTexture *t)
{
    RgObject *o = alloc(sizeof *o);
    o->kind = RG_PLANE;
    o->u.plane.normal = n;
    o->u.plane.dist = d;
    o->tex = t;
    return o;
}

static RgInterior *interior(double ior)
{
    RgInterior *in = alloc(sizeof *in);
    in->ior = ior;
    return in;
}

typedef struct Built {
    RgScene s;
    RgLight lights[2];
    RgObject *objs[8];
    RtOptions o;
} Built;

/* The scenes: "#version 3.7; global_settings { assumed_gamma 1.0 } camera { location <0,0,-5>
 * look_at 0 } light_source { <5,5,-5> rgb 1 } background { rgb <0.1,0.2,0.3> }" plus what each
 * case says (the .pov text is in the comment). */
static void build(Built *b, const char *name)
{
    memset(b, 0, sizeof *b);
    RgScene *s = &b->s;
    s->camera.kind = RG_CAM_PERSPECTIVE;
    s->camera.location = v3(0, 0, -5);
    s->camera.direction = v3(0, 0, 1);
    s->camera.right = v3(1.33, 0, 0);
    s->camera.up = v3(0, 1, 0);
    s->globals.max_trace_level = 5;
    s->globals.adc_bailout = 1.0 / 255;
    s->globals.ambient_light = col(1, 1, 1, 0, 0);
    s->globals.assumed_gamma = 1;
    s->globals.assumed_gamma_set = 1;
    s->globals.version = 3.7;
    s->background = col(0.1, 0.2, 0.3, 0, 0);
    RgLight *L = b->lights;
    L[0].kind = RG_LIGHT_POINT;
    L[0].pos = v3(5, 5, -5);
    L[0].color = col(1, 1, 1, 0, 0);
    s->lights = L;
    s->nlights = 1;
    RgObject **ob = b->objs;
    int n = 0;
    RgFinish f = deffin();
    RgColor red = col(1, 0.3, 0.2, 0, 0), grey = col(0.8, 0.8, 0.8, 0, 0), blue = col(0.2, 0.6, 0.9, 0, 0);
    rt_options_default(&b->o);
    b->o.width = 64;
    b->o.height = 48;
    b->o.threads = 1;
#define FLOOR plane(v3(0, 1, 0), -1, tex(grey, f))
#define BACKW plane(v3(0, 0, -1), -3, tex(blue, f))
    if (!strcmp(name, "s1") || !strcmp(name, "m1") || !strcmp(name, "m2")) {
        /* sphere { 0, 1 pigment { rgb <1,0.3,0.2> } } plane { y, -1 pigment { rgb 0.8 } } */
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, f));
        ob[n++] = FLOOR;
        if (name[0] == 'm') {
            /* +A0.3 -J +AM1 +R3 and +A0.1 -J +AM2 +R3 */
            b->o.antialias = 1;
            b->o.jitter = 0;
            b->o.aa_method = name[1] == '1' ? 1 : 2;
            b->o.aa_threshold = name[1] == '1' ? 0.3 : 0.1;
        }
    } else if (!strcmp(name, "s2")) {       /* finish { phong 0.8 phong_size 30 } */
        f.phong = 0.8;
        f.phong_size = 30;
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, f));
    } else if (!strcmp(name, "s3")) {       /* finish { specular 0.7 roughness 0.02 } */
        f.specular = 0.7;
        f.roughness = 0.02;
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, f));
    } else if (!strcmp(name, "s4")) {       /* finish { phong 0.9 metallic brilliance 3 } */
        f.phong = 0.9;
        f.metallic = 1;
        f.brilliance = 3;
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, f));
    } else if (!strcmp(name, "s5")) {       /* finish { reflection 0.5 } */
        RgFinish g = f;
        g.reflection_max = g.reflection_min = col(0.5, 0.5, 0.5, 0, 0);
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, g));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s6")) {
        /* rgbt <1,1,1,0.9>, finish { ambient 0 diffuse 0 phong 0.5 } interior { ior 1.5 },
         * plane { -z, -3 pigment { rgb <0.2,0.6,0.9> } } */
        RgFinish g = f;
        g.ambient = col(0, 0, 0, 0, 0);
        g.diffuse = 0;
        g.phong = 0.5;
        RgObject *sp = sphere(v3(0, 0, 0), 1, tex(col(1, 1, 1, 0, 0.9), g));
        sp->interior = interior(1.5);
        ob[n++] = sp;
        ob[n++] = FLOOR;
        ob[n++] = BACKW;
    } else if (!strcmp(name, "s7")) {
        /* spotlight at <0,5,-2> point_at <0,-1,0> radius 10 falloff 20 tightness 5 */
        L[0].kind = RG_LIGHT_SPOT;
        L[0].pos = v3(0, 5, -2);
        L[0].point_at = v3(0, -1, 0);
        L[0].radius = 10;
        L[0].falloff = 20;
        L[0].tightness = 5;
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, f));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s8")) {
        /* fade_distance 3 fade_power 2; ambient_light rgb <0.5,0.7,1> */
        L[0].fade_distance = 3;
        L[0].fade_power = 2;
        s->globals.ambient_light = col(0.5, 0.7, 1, 0, 0);
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, f));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s9")) {       /* parallel point_at 0 */
        L[0].kind = RG_LIGHT_PARALLEL;
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, f));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s10") || !strcmp(name, "s19")) {
        /* sphere { <0,0.2,-1.5>, 0.6 pigment { rgbft <0.3,1,0.3,0.6,0.2> } } (no interior);
         * s19: #version 3.6 and no assumed_gamma (legacy opacity, no gamma) */
        if (name[2] == '9') {
            s->globals.version = 3.6;
            s->globals.assumed_gamma_set = 0;
            s->globals.assumed_gamma = 0;
        }
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, f));
        ob[n++] = sphere(v3(0, 0.2, -1.5), 0.6, tex(col(0.3, 1, 0.3, 0.6, 0.2), f));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s27")) {
        /* no #version, no assumed_gamma: POV-Ray renders it as a 3.6 scene (no gamma, filter
         * opacity 1 - (f*max + t)); sphere { <0,0.2,-1.5>, 0.6 rgbft <0.3,0.5,0.3,0.6,0.2> } */
        s->globals.version_missing = 1;
        s->globals.assumed_gamma_set = 0;
        s->globals.assumed_gamma = 0;
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, f));
        ob[n++] = sphere(v3(0, 0.2, -1.5), 0.6, tex(col(0.3, 0.5, 0.3, 0.6, 0.2), f));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s26")) {
        /* mirror plane { -z, -3 } reflection 0.9; red ball no_image (seen in the mirror only),
         * green ball no_reflection, a clear ball (rgbt 0.9) in front of the red one */
        RgFinish g = f;
        g.reflection_min = g.reflection_max = col(0.9, 0.9, 0.9, 0, 0);
        ob[n++] = plane(v3(0, 0, -1), -3, tex(col(0.2, 0.2, 0.2, 0, 0), g));
        RgObject *a = sphere(v3(-1.5, 0, 0), 0.7, tex(red, f));
        a->flags |= RG_NO_IMAGE;
        ob[n++] = a;
        RgObject *c = sphere(v3(1.5, 0, 0), 0.7, tex(col(0.2, 0.9, 0.3, 0, 0), f));
        c->flags |= RG_NO_REFLECTION;
        ob[n++] = c;
        ob[n++] = sphere(v3(-1.3, 0, -2.5), 0.5, tex(col(1, 1, 1, 0, 0.9), f));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s29")) {
        /* difference { sphere { <-1.2,0,0>, 1 red phong 0.6 } cylinder { <-1.2,0,-2>,
         * <-1.2,0,2>, 0.5 yellow phong 0.6 } } intersection { box { <0.4,-0.8,-0.8>,
         * <2,0.8,0.8> } sphere { <1.2,0,0>, 1 } rgb <0.3,0.5,1> reflection 0.4 }
         * quadric { <4,16,4>, <0,0,0>, <0,-51.2,0>, 39.96 green phong 0.6 } */
        RgFinish g = f, m = f;
        g.phong = 0.6;
        m.reflection_min = m.reflection_max = col(0.4, 0.4, 0.4, 0, 0);
        RgObject *d = alloc(sizeof *d);
        d->kind = RG_DIFFERENCE;
        d->nkids = 2;
        d->kids = alloc(2 * sizeof *d->kids);
        d->kids[0] = sphere(v3(-1.2, 0, 0), 1, tex(red, g));
        RgObject *cy = alloc(sizeof *cy);
        cy->kind = RG_CYLINDER;
        cy->u.cone.base = v3(-1.2, 0, -2);
        cy->u.cone.cap = v3(-1.2, 0, 2);
        cy->u.cone.base_r = cy->u.cone.cap_r = 0.5;
        cy->tex = tex(col(0.9, 0.9, 0.2, 0, 0), g);
        d->kids[1] = cy;
        ob[n++] = d;
        RgObject *is = alloc(sizeof *is);
        is->kind = RG_INTERSECTION;
        is->nkids = 2;
        is->kids = alloc(2 * sizeof *is->kids);
        RgObject *bx = alloc(sizeof *bx);
        bx->kind = RG_BOX;
        bx->u.box.lo = v3(0.4, -0.8, -0.8);
        bx->u.box.hi = v3(2, 0.8, 0.8);
        bx->tex = tex(col(0.3, 0.5, 1, 0, 0), m);
        is->kids[0] = bx;
        is->kids[1] = sphere(v3(1.2, 0, 0), 1, tex(col(0.3, 0.5, 1, 0, 0), m));
        ob[n++] = is;
        RgObject *q = alloc(sizeof *q);
        q->kind = RG_QUADRIC;
        q->u.quadric.a = 4;
        q->u.quadric.b = 16;
        q->u.quadric.c = 4;
        q->u.quadric.h = -51.2;
        q->u.quadric.j = 16 * 1.6 * 1.6 - 1;
        q->tex = tex(col(0.2, 0.9, 0.3, 0, 0), g);
        ob[n++] = q;
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s30")) {
        /* sphere pigment { gradient y color_map { [0 rgb <1,0.3,0.2>] [1 rgbt <0,0,1,0.7>] } }
         * plane pigment { checker rgb 0.9, rgb <0.1,0.3,0.1> } */
        static double vals[2] = {0, 1};
        static const RgPigment *subs[2];
        static RtBlendEntry ents[2];
        RtPigmentPattern *cp = alloc(sizeof *cp);
        rt_pattern_init(&cp->pat, RT_PAT_CHECKER);
        RgPigment *pa = alloc(sizeof *pa), *pb = alloc(sizeof *pb);
        pa->color = col(0.9, 0.9, 0.9, 0, 0);
        pb->color = col(0.1, 0.3, 0.1, 0, 0);
        subs[0] = pa;
        subs[1] = pb;
        cp->nsub = 2;
        cp->sub_value = vals;
        cp->sub = subs;
        RgTexture *ft = tex(grey, f);
        ft->pigment->kind = RG_PIG_PATTERN;
        ft->pigment->pattern = cp;
        RtPigmentPattern *gp = alloc(sizeof *gp);
        rt_pattern_init(&gp->pat, RT_PAT_GRADIENT);
        gp->pat.gradient = v3(0, 1, 0);
        ents[0].value = 0;
        ents[0].color = col(1, 0.3, 0.2, 0, 0);
        ents[1].value = 1;
        ents[1].color = col(0, 0, 1, 0, 0.7);
        gp->cmap.n = 2;
        gp->cmap.e = ents;
        RgTexture *st = tex(red, f);
        st->pigment->kind = RG_PIG_PATTERN;
        st->pigment->pattern = gp;
        ob[n++] = sphere(v3(0, 0, 0), 1, st);
        ob[n++] = plane(v3(0, 1, 0), -1, ft);
    } else if (!strcmp(name, "s31") || !strcmp(name, "s32")) {
        /* pigment { rgb 0.7 } finish { irid { 0.5 thickness 0.3 [turbulence 0.4] } phong 0.5
         * reflection 0.3 } */
        RgFinish g = f;
        g.irid_amount = 0.5;
        g.irid_thickness = 0.3;
        g.irid_turbulence = name[2] == '2' ? 0.4 : 0;
        g.phong = 0.5;
        g.reflection_min = g.reflection_max = col(0.3, 0.3, 0.3, 0, 0);
        s->globals.noise_generator = 2;
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(col(0.7, 0.7, 0.7, 0, 0), g));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s13")) {
        /* diffuse albedo 0.7 brilliance 2 | phong albedo 0.6 phong_size 20 |
         * specular albedo 0.5 roughness 0.1 */
        RgFinish a = f, c = f, d = f;
        a.diffuse = 0.7;
        a.diffuse_albedo = 1;
        a.brilliance = 2;
        c.phong = 0.6;
        c.phong_albedo = 1;
        c.phong_size = 20;
        d.specular = 0.5;
        d.specular_albedo = 1;
        d.roughness = 0.1;
        ob[n++] = sphere(v3(-1.8, 0, 0), 0.8, tex(red, a));
        ob[n++] = sphere(v3(0, 0, 0), 0.8, tex(red, c));
        ob[n++] = sphere(v3(1.8, 0, 0), 0.8, tex(red, d));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s14")) {
        /* reflection { 0.1, 0.9 falloff 2 exponent 1.5 metallic 0.5 } + green ball */
        RgFinish g = f;
        g.reflection_min = col(0.1, 0.1, 0.1, 0, 0);
        g.reflection_max = col(0.9, 0.9, 0.9, 0, 0);
        g.reflection_falloff = 2;
        g.reflection_exponent = 1.5;
        g.reflection_metallic = 0.5;
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, g));
        ob[n++] = sphere(v3(1.5, 0.5, -1), 0.4, tex(col(0.2, 0.9, 0.3, 0, 0), f));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s15")) {
        /* rgbft <0.9,0.9,1,0.3,0.5> reflection { 0, 1 fresnel } conserve_energy ior 1.5 */
        RgFinish g = f;
        g.reflection_max = col(1, 1, 1, 0, 0);
        g.reflection_fresnel = 1;
        g.conserve_energy = 1;
        RgObject *sp = sphere(v3(0, 0, 0), 1, tex(col(0.9, 0.9, 1, 0.3, 0.5), g));
        sp->interior = interior(1.5);
        ob[n++] = sp;
        ob[n++] = FLOOR;
        ob[n++] = BACKW;
    } else if (!strcmp(name, "s16")) {
        /* texture { red } texture { pigment { rgbf <0,0,1,0.5> } finish { phong 0.7 } } */
        RgFinish g = f;
        g.phong = 0.7;
        RgTexture *top = tex(col(0, 0, 1, 0.5, 0), g);
        top->next_layer = tex(red, f);
        ob[n++] = sphere(v3(0, 0, 0), 1, top);
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s17")) {
        /* rgbt 1, ambient 0 diffuse 0.1, ior 1.3 fade_distance 0.5 fade_power 2
         * fade_color <1,0.2,0.2> (also shadows through it) */
        RgFinish g = f;
        g.ambient = col(0, 0, 0, 0, 0);
        g.diffuse = 0.1;
        RgObject *sp = sphere(v3(0, 0, 0), 1, tex(col(1, 1, 1, 0, 1), g));
        RgInterior *in = interior(1.3);
        in->fade_distance = 0.5;
        in->fade_power = 2;
        in->fade_color = col(1, 0.2, 0.2, 0, 0);
        sp->interior = in;
        ob[n++] = sp;
        ob[n++] = FLOOR;
        ob[n++] = BACKW;
    } else if (!strcmp(name, "s18")) {
        /* emission <0.3,0,0> ambient <0.3,0.1,0.1> diffuse 0.6, 0.3; second light behind */
        RgFinish g = f;
        g.emission = col(0.3, 0, 0, 0, 0);
        g.ambient = col(0.3, 0.1, 0.1, 0, 0);
        g.diffuse_back = 0.3;
        L[1].kind = RG_LIGHT_POINT;
        L[1].pos = v3(-3, 1, 6);
        L[1].color = col(0.3, 0.5, 1, 0, 0);
        s->nlights = 2;
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(col(0.9, 0.9, 0.9, 0, 0), g));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s20") || !strcmp(name, "s34") || !strcmp(name, "s35")) {
        /* max_trace_level 3, two facing mirrors (reflection 0.8), camera at z = -2.5;
         * s35: max_trace_level 20; s34: max_trace_level 20, adc_bailout 0.1, reflection 0.5 */
        RgFinish g = f;
        g.reflection_min = g.reflection_max = col(0.8, 0.8, 0.8, 0, 0);
        s->globals.max_trace_level = name[2] == '0' ? 3 : 20;
        if (name[2] == '4') {
            s->globals.adc_bailout = 0.1;
            g.reflection_min = g.reflection_max = col(0.5, 0.5, 0.5, 0, 0);
        }
        s->camera.location = v3(0, 0, -2.5);
        ob[n++] = plane(v3(0, 0, 1), 3, tex(col(0.5, 0.5, 0.5, 0, 0), g));
        ob[n++] = plane(v3(0, 0, -1), 3, tex(col(0.5, 0.5, 0.5, 0, 0), g));
        ob[n++] = sphere(v3(0, 0, 0), 0.7, tex(red, f));
    } else if (!strcmp(name, "s21")) {
        /* second light shadowless; sphere no_shadow */
        L[1].kind = RG_LIGHT_POINT;
        L[1].pos = v3(-4, 3, -3);
        L[1].color = col(0.4, 0.4, 0.8, 0, 0);
        L[1].shadowless = 1;
        s->nlights = 2;
        RgObject *sp = sphere(v3(0, 0, 0), 1, tex(red, f));
        sp->flags |= RG_NO_SHADOW;
        ob[n++] = sp;
        ob[n++] = sphere(v3(1.2, 1, -1), 0.3, tex(red, f));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s22")) {      /* orthographic right 4*x up 3*y */
        s->camera.kind = RG_CAM_ORTHOGRAPHIC;
        s->camera.right = v3(4, 0, 0);
        s->camera.up = v3(0, 3, 0);
        ob[n++] = sphere(v3(0, 0, 0), 1, tex(red, f));
        ob[n++] = FLOOR;
    } else if (!strcmp(name, "s23") || !strcmp(name, "s24")) {
        /* big glass ball (ior 1.5, rgbt 0.95); s23: the camera inside it at z = -1;
         * s24: a second glass ball (ior 1.2) nested inside */
        RgFinish g = f;
        g.ambient = col(0, 0, 0, 0, 0);
        g.diffuse = 0;
        g.phong = 0.5;
        if (name[2] == '3')
            s->camera.location = v3(0, 0, -1);
        RgObject *sp = sphere(v3(0, 0, 0), 2, tex(col(1, 1, 1, 0, 0.95), g));
        sp->interior = interior(1.5);
        ob[n++] = sp;
        if (name[2] == '4') {
            RgObject *s2 = sphere(v3(0.3, 0, 0), 1, tex(col(1, 0.9, 0.8, 0, 0.9), g));
            s2->interior = interior(1.2);
            ob[n++] = s2;
        }
        ob[n++] = plane(v3(0, 1, 0), -2.5, tex(grey, f));
        ob[n++] = plane(v3(0, 0, -1), -4, tex(blue, f));
        ob[n++] = sphere(v3(-1, 0.5, 3), 0.5, tex(red, f));
    } else if (!strcmp(name, "tir")) {
        /* the camera at z = -1 inside a dense ball (radius 2, ior 2.5, rgbt 0.95) with a wide
         * view (right 4*x up 3*y): rays toward the image's sides meet the surface beyond the
         * critical angle (asin 0.4) */
        RgFinish g = f;
        g.ambient = col(0, 0, 0, 0, 0);
        g.diffuse = 0;
        s->camera.location = v3(0, 0, -1);
        s->camera.right = v3(4, 0, 0);
        s->camera.up = v3(0, 3, 0);
        RgObject *sp = sphere(v3(0, 0, 0), 2, tex(col(1, 1, 1, 0, 0.95), g));
        sp->interior = interior(2.5);
        ob[n++] = sp;
        ob[n++] = plane(v3(0, 1, 0), -2.5, tex(grey, f));
    } else {
        fail_msg("unknown scene %s", name);
    }
    s->objects = ob;
    s->nobjects = n;
#undef FLOOR
#undef BACKW
}

static float *render(Built *b, RtStats *st)
{
    float *px = malloc(sizeof(float) * 4 * (size_t)b->o.width * b->o.height);
    assert_non_null(px);
    assert_int_equal(rt_render(&b->s, &b->o, px, st), 0);
    return px;
}

static int q8(float v)
{
    return (int)(v * 255.0f + 0.5f);
}

/* ---- against povray: full-image checksums of the 8-bit PNG povray 3.7.0 wrote ------------- */

typedef struct Ref { const char *name; long sum; uint32_t hash; } Ref;
static const Ref refs[] = {
    {"s1", 1256032, 0x9e3b16b8u}, {"s2", 1097719, 0x6e18e7ebu}, {"s3", 1099658, 0x5dcd677eu},
    {"s4", 1078379, 0x8267b143u}, {"s5", 1296858, 0x55b7f928u}, {"s6", 1428242, 0x61faeedau},
    {"s7", 965232, 0x3f954900u}, {"s8", 953860, 0xebe31a02u}, {"s9", 1258257, 0x58d5180bu},
    {"s10", 1222493, 0x01af1d53u}, {"s13", 1239628, 0x29362228u}, {"s14", 1266295, 0x56ccf085u},
    {"s15", 1436760, 0xa967747au}, {"s16", 1203396, 0x5828e81eu}, {"s17", 1383701, 0x1b2f0aafu},
    {"s18", 1362636, 0xe7a765ccu}, {"s19", 607506, 0x27247100u}, {"s20", 830480, 0x694ffb00u},
    {"s21", 1388343, 0x318ef7c1u}, {"s22", 1060037, 0xe2f14de1u}, {"s23", 1327527, 0x272bc4dfu},
    {"s24", 1354972, 0xe8e75a66u}, {"m1", 1257394, 0x814d8528u}, {"m2", 1258553, 0x98abaf15u},
    {"s26", 1405242, 0x9884666cu}, {"s27", 606197, 0x03418251u}, {"s29", 1254702, 0x1de25290u},
    {"s30", 1092543, 0x52dd6e19u}, {"s31", 1299280, 0x6402e28eu}, {"s32", 1301414, 0x917dc0acu},
    {"s34", 742064, 0xc1bce900u}, {"s35", 1110464, 0xa6a1b400u},
};

static void test_povray_bytes(void **state)
{
    (void)state;
    int failed = 0;
    for (size_t k = 0; k < sizeof refs / sizeof refs[0]; k++) {
        Built b;
        build(&b, refs[k].name);
        RtStats st;
        float *px = render(&b, &st);
        long sum = 0;
        uint32_t h = 0;
        for (int i = 0; i < 64 * 48; i++)
            for (int c = 0; c < 3; c++) {
                int v = q8(px[4 * i + c]);
                sum += v;
                h = h * 31u + (uint32_t)v;
            }
        if (sum != refs[k].sum || h != refs[k].hash) {
            fprintf(stderr, "%s: sum %ld hash 0x%08x, povray %ld 0x%08x\n", refs[k].name, sum, h,
                    refs[k].sum, refs[k].hash);
            failed++;
        }
        free(px);
        pool_free();
    }
    assert_int_equal(failed, 0);
}

/* Anti-aliasing at 100x70 (partial tiles), -J: sums and hashes of povray's PNGs.
 * s19 (#version 3.6, no gamma) +A0.1 +AM1 +R3 and +AM2 +R3; s1 with assumed_gamma 2.2
 * +A0.03 +AM1 +R3 (the comparison gamma follows assumed_gamma). */
static void test_povray_aa(void **state)
{
    (void)state;
    static const struct { const char *name; int method; double thr; double gamma; long sum; uint32_t hash; } cases[] = {
        {"s19", 1, 0.1, 0, 1384400, 0x28104a60u},
        {"s19", 2, 0.1, 0, 1385338, 0xb44d580cu},
        {"s1", 1, 0.03, 2.2, 1396943, 0xffb871e3u},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        Built b;
        build(&b, cases[k].name);
        b.o.width = 100;
        b.o.height = 70;
        b.o.antialias = 1;
        b.o.jitter = 0;
        b.o.aa_method = cases[k].method;
        b.o.aa_threshold = cases[k].thr;
        b.o.aa_depth = 3;
        if (cases[k].gamma > 0)
            b.s.globals.assumed_gamma = cases[k].gamma;
        RtStats st;
        float *px = render(&b, &st);
        long sum = 0;
        uint32_t h = 0;
        for (int i = 0; i < 100 * 70; i++)
            for (int c = 0; c < 3; c++) {
                int v = q8(px[4 * i + c]);
                sum += v;
                h = h * 31u + (uint32_t)v;
            }
        assert_true(st.aa_samples > 0);
        assert_int_equal(sum, cases[k].sum);
        assert_int_equal(h, cases[k].hash);
        free(px);
        pool_free();
    }
}

/* Single pixels of povray's renders (x, y, r, g, b): readable spot checks. */
static void test_povray_pixels(void **state)
{
    (void)state;
    static const struct { const char *name; int px[3][5]; } spots[] = {
        {"s1", {{32, 24, 169, 97, 79}, {10, 40, 168, 168, 168}, {50, 10, 89, 124, 149}}},
        {"s6", {{32, 24, 84, 141, 170}, {50, 10, 101, 168, 202}, {20, 20, 91, 151, 182}}},
        {"s7", {{32, 24, 120, 67, 55}, {10, 40, 80, 80, 80}, {45, 35, 175, 175, 175}}},
        {"s19", {{32, 24, 23, 30, 7}, {50, 10, 26, 51, 77}, {33, 13, 13, 67, 21}}},
        {"s20", {{32, 24, 89, 48, 39}, {10, 40, 98, 98, 98}, {50, 10, 98, 98, 98}}},
    };
    for (size_t k = 0; k < sizeof spots / sizeof spots[0]; k++) {
        Built b;
        build(&b, spots[k].name);
        float *px = render(&b, NULL);
        for (int j = 0; j < 3; j++) {
            const int *e = spots[k].px[j];
            const float *p = px + 4 * (e[1] * 64 + e[0]);
            assert_int_equal(q8(p[0]), e[2]);
            assert_int_equal(q8(p[1]), e[3]);
            assert_int_equal(q8(p[2]), e[4]);
        }
        free(px);
        pool_free();
    }
}

/* ---- pieces ---------------------------------------------------------------------------------- */

static void test_options_default(void **state)
{
    (void)state;
    RtOptions o;
    rt_options_default(&o);
    assert_int_equal(o.width, 320);
    assert_int_equal(o.height, 240);
    assert_int_equal(o.aa_method, 1);
    assert_int_equal(o.aa_depth, 3);
    assert_true(o.jitter);
    assert_true(o.aa_threshold == 0.3);
    assert_true(o.display_gamma == 2.2);
}

static void test_camera_pixel_centres(void **state)
{
    (void)state;
    RgCamera cam = {.kind = RG_CAM_ORTHOGRAPHIC, .location = {0, 0, -10}, .direction = {0, 0, 1},
                    .right = {8, 0, 0}, .up = {0, 6, 0}};
    RtRay r;
    /* 8x6 image over 8x6 units: pixel (4,2) has its centre at world (0.5, 0.5) */
    rt_camera_ray(&cam, 8, 6, 4.5, 2.5, &r);
    assert_true(fabs(r.o.x - 0.5) < 1e-12 && fabs(r.o.y - 0.5) < 1e-12);
    assert_true(fabs(r.d.z - 1.0) < 1e-12);
    cam.kind = RG_CAM_PERSPECTIVE;
    cam.right = v3(1.33, 0, 0);
    cam.up = v3(0, 1, 0);
    rt_camera_ray(&cam, 64, 48, 0.0, 0.0, &r);      /* top-left corner of the image */
    V3 e = v3_norm(v3(-0.665, 0.5, 1));
    assert_true(fabs(r.d.x - e.x) < 1e-12 && fabs(r.d.y - e.y) < 1e-12 && fabs(r.d.z - e.z) < 1e-12);
}

static void test_encode(void **state)
{
    (void)state;
    RgScene s;
    memset(&s, 0, sizeof s);
    RtOptions o;
    rt_options_default(&o);
    RtEncode e;
    /* values povray 3.7.0 wrote for background rgb <0.5,0.2,0.05> */
    s.globals.version = 3.7;
    rt_encode_setup(&s, &o, &e);
    assert_int_equal((int)(rt_encode(&e, 0.5) * 255 + 0.5), 188);
    assert_int_equal((int)(rt_encode(&e, 0.2) * 255 + 0.5), 124);
    assert_int_equal((int)(rt_encode(&e, 0.05) * 255 + 0.5), 63);
    s.globals.version = 3.6;
    rt_encode_setup(&s, &o, &e);
    assert_int_equal((int)(rt_encode(&e, 0.5) * 255 + 0.5), 128);
    assert_int_equal((int)(rt_encode(&e, 0.2) * 255 + 0.5), 51);
    assert_int_equal((int)(rt_encode(&e, 0.05) * 255 + 0.5), 13);
    s.globals.version = 3.7;
    s.globals.version_missing = 1;
    rt_encode_setup(&s, &o, &e);
    assert_int_equal((int)(rt_encode(&e, 0.5) * 255 + 0.5), 128);
    s.globals.assumed_gamma = 2.2;
    s.globals.assumed_gamma_set = 1;
    rt_encode_setup(&s, &o, &e);
    assert_int_equal((int)(rt_encode(&e, 0.5) * 255 + 0.5), 128);
    assert_int_equal((int)(rt_encode(&e, 0.2) * 255 + 0.5), 48);
    s.globals.assumed_gamma = 1.8;
    rt_encode_setup(&s, &o, &e);
    assert_int_equal((int)(rt_encode(&e, 0.5) * 255 + 0.5), 146);
    assert_int_equal((int)(rt_encode(&e, 0.2) * 255 + 0.5), 66);
    assert_int_equal((int)(rt_encode(&e, 2.0) * 255 + 0.5), 255);
    assert_int_equal((int)(rt_encode(&e, -1.0) * 255 + 0.5), 0);
}

static void test_threads_identical(void **state)
{
    (void)state;
    const char *names[] = {"s6", "m1", "m2", "s15"};
    for (size_t k = 0; k < 4; k++) {
        float *img[3];
        for (int t = 0; t < 3; t++) {
            Built b;
            build(&b, names[k]);
            b.o.width = 100;        /* tiles that do not divide the image */
            b.o.height = 70;
            b.o.threads = t + 1;
            if (b.o.antialias)
                b.o.jitter = 1;     /* jitter must be deterministic too */
            img[t] = render(&b, NULL);
            pool_free();
        }
        size_t bytes = sizeof(float) * 4 * 100 * 70;
        assert_memory_equal(img[0], img[1], bytes);
        assert_memory_equal(img[0], img[2], bytes);
        for (int t = 0; t < 3; t++)
            free(img[t]);
    }
}

static void test_left_out(void **state)
{
    (void)state;
    Built b;
    RtStats st;
    build(&b, "s1");
    free(render(&b, &st));
    assert_non_null(strstr(st.left_out, "reflection"));
    assert_non_null(strstr(st.left_out, "refraction"));
    assert_null(strstr(st.left_out, "shadow"));
    assert_int_equal(st.reflected_rays, 0);
    assert_int_equal(st.refracted_rays, 0);
    assert_true(st.shadow_rays > 0);
    assert_int_equal(st.camera_rays, 64 * 48);
    pool_free();

    build(&b, "s21");
    b.lights[0].shadowless = 1;
    free(render(&b, &st));
    assert_non_null(strstr(st.left_out, "shadow rays"));
    assert_int_equal(st.shadow_rays, 0);
    pool_free();

    build(&b, "s6");
    free(render(&b, &st));
    assert_null(strstr(st.left_out, "refraction"));
    assert_true(st.refracted_rays > 0);
    pool_free();
}

static void test_alpha(void **state)
{
    (void)state;
    /* +UA with background { rgbt <0.1,0.2,0.3,1> }: povray writes 0,0,0,0 for the background
     * and full alpha where the filtering ball lies over the opaque one */
    Built b;
    build(&b, "s10");
    b.o.alpha = 1;
    b.s.background = col(0.1, 0.2, 0.3, 0, 1);
    b.s.nobjects = 2;       /* no floor */
    float *px = render(&b, NULL);
    const float *bg = px;
    assert_int_equal(q8(bg[3]), 0);
    const float *mid = px + 4 * (24 * 64 + 32);
    assert_int_equal(q8(mid[0]), 85);
    assert_int_equal(q8(mid[1]), 96);
    assert_int_equal(q8(mid[2]), 46);
    assert_int_equal(q8(mid[3]), 255);
    free(px);
    pool_free();
}

static void test_cancel(void **state)
{
    (void)state;
    Built b;
    build(&b, "s1");
    volatile int stop = 1;
    b.o.cancel = &stop;
    float *px = malloc(sizeof(float) * 4 * 64 * 48);
    assert_int_equal(rt_render(&b.s, &b.o, px, NULL), -1);
    free(px);
    pool_free();
}

static void test_adc_and_levels(void **state)
{
    (void)state;
    /* mirrors: more trace levels give more rays; a high adc_bailout cuts them */
    Built b;
    RtStats a, c, d;
    build(&b, "s20");
    free(render(&b, &a));
    pool_free();
    build(&b, "s20");
    b.s.globals.max_trace_level = 6;
    free(render(&b, &c));
    pool_free();
    build(&b, "s20");
    b.s.globals.max_trace_level = 6;
    b.s.globals.adc_bailout = 0.7;
    free(render(&b, &d));
    pool_free();
    assert_true(c.reflected_rays > a.reflected_rays);
    assert_true(d.reflected_rays < c.reflected_rays);
}


/* ---- the ray tree (render/raytree.h) --------------------------------------------------------- */

/* The first child ray of node i of the given kind, or -1. */
static int child_ray(const RtRecorder *r, int i, RtRecKind kind)
{
    for (int c = r->nodes[i].first; c >= 0; c = r->nodes[c].next)
        if (r->nodes[c].is_ray && r->nodes[c].kind == kind)
            return c;
    return -1;
}

static void assert_v3_near(V3 a, V3 b, double eps)
{
    if (!(fabs(a.x - b.x) < eps && fabs(a.y - b.y) < eps && fabs(a.z - b.z) < eps))
        fail_msg("<%.12g, %.12g, %.12g> != <%.12g, %.12g, %.12g>", a.x, a.y, a.z, b.x, b.y, b.z);
}

/* Snell's law by hand: d (unit) meets a surface of unit normal n (pointing against d) going
 * from index n1 to n2; returns false on total internal reflection. */
static bool snell(V3 d, V3 n, double n1, double n2, V3 *out)
{
    double eta = n1 / n2, ci = -v3_dot(d, n);
    double k = 1.0 - eta * eta * (1.0 - ci * ci);
    if (k < 0.0)
        return false;
    *out = v3_add(v3_scale(d, eta), v3_scale(n, eta * ci - sqrt(k)));
    return true;
}

static V3 mirror(V3 d, V3 n)
{
    return v3_sub(d, v3_scale(n, 2.0 * v3_dot(d, n)));
}

/* Tracing one pixel with the recorder gives the very pixel rt_render writes, for every pixel. */
static void test_trace_pixel_same_as_render(void **state)
{
    (void)state;
    const char *names[] = {"s1", "s5", "s6", "s10", "s15", "s16", "s17", "s20", "s21", "s23",
                           "s24", "s26", "s29", "s30", "s31", "tir"};
    RtRecorder *rec = rt_rec_new();
    assert_non_null(rec);
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        Built b;
        build(&b, names[k]);
        b.o.width = 32;
        b.o.height = 24;
        float *px = render(&b, NULL);
        for (int y = 0; y < 24; y++)
            for (int x = 0; x < 32; x++) {
                assert_int_equal(rt_trace_pixel(&b.s, &b.o, x, y, rec), 0);
                const float *e = px + 4 * (y * 32 + x);
                for (int c = 0; c < 4; c++)
                    if (rec->rgba[c] != e[c])
                        fail_msg("%s pixel %d,%d channel %d: traced %.9g, rendered %.9g", names[k], x,
                                 y, c, rec->rgba[c], e[c]);
            }
        assert_int_equal(rt_trace_pixel(&b.s, &b.o, 32, 0, rec), -1);
        free(px);
        pool_free();
    }
    rt_rec_free(rec);
}

/* The terms that add to a ray's colour add up to it (no texture maps in these scenes). */
static void check_sums(const RtRecorder *r)
{
    for (int i = 0; i < r->n; i++) {
        const RtRecNode *nd = &r->nodes[i];
        if (!nd->is_ray || nd->kind == RT_REC_SHADOW || nd->end != RT_END_HIT)
            continue;
        RtRGB sum = rgb1(0);
        for (int c = nd->first; c >= 0; c = r->nodes[c].next)
            if (!r->nodes[c].is_ray && r->nodes[c].term < RT_T__SUM)
                sum = rgb_add(sum, r->nodes[c].value);
        if (!(fabs(sum.r - nd->colour.r) < 1e-9 && fabs(sum.g - nd->colour.g) < 1e-9 &&
              fabs(sum.b - nd->colour.b) < 1e-9))
            fail_msg("ray %d: terms sum to <%g, %g, %g>, colour <%g, %g, %g>", i, sum.r, sum.g,
                     sum.b, nd->colour.r, nd->colour.g, nd->colour.b);
    }
}

/* s6: the glass ball (ior 1.5, radius 1 at the origin) seen from <0,0,-5>: both refractions
 * of the camera ray through it follow Snell's law, computed here from the hit points. */
static void test_trace_glass_snell(void **state)
{
    (void)state;
    Built b;
    build(&b, "s6");
    RtRecorder *rec = rt_rec_new();
    assert_int_equal(rt_trace_pixel(&b.s, &b.o, 40, 20, rec), 0);
    const RtRecNode *cam = &rec->nodes[0];
    assert_true(cam->is_ray);
    assert_int_equal(cam->kind, RT_REC_CAMERA);
    assert_int_equal(cam->level, 1);
    assert_int_equal(cam->end, RT_END_HIT);
    assert_ptr_equal(cam->obj, b.objs[0]);
    /* the camera ray through pixel centre (40.5, 20.5) */
    V3 d = v3_norm(v3(1.33 * (40.5 / 64 - 0.5), 0.5 - 20.5 / 48, 1));
    assert_v3_near(cam->d, d, 1e-12);
    /* its hit on the unit sphere: |o + t d| = 1 */
    V3 o = v3(0, 0, -5);
    double bq = v3_dot(o, d), t = -bq - sqrt(bq * bq - (v3_dot(o, o) - 1));
    assert_true(fabs(cam->t - t) < 1e-9);
    V3 p = v3_add(o, v3_scale(d, t));
    assert_v3_near(cam->p, p, 1e-9);
    assert_v3_near(cam->n, p, 1e-9);            /* the outward normal faces the ray */
    assert_false(cam->leaving);
    /* into the glass: air 1 -> 1.5 */
    int in = child_ray(rec, 0, RT_REC_REFRACTED);
    assert_true(in > 0);
    V3 e;
    assert_true(snell(d, p, 1.0, 1.5, &e));
    assert_v3_near(rec->nodes[in].d, e, 1e-9);
    assert_int_equal(rec->nodes[in].level, 2);
    assert_true(fabs(rec->nodes[in].weight - 0.9) < 1e-12);    /* transmit 0.9 */
    /* out of it at the far side: 1.5 -> 1, the normal there pointing inward (toward the ray) */
    const RtRecNode *r2 = &rec->nodes[in];
    assert_true(r2->leaving);
    assert_ptr_equal(r2->obj, b.objs[0]);
    double t2 = -2.0 * v3_dot(p, e);           /* chord of the unit sphere from p along e */
    assert_true(fabs(r2->t - t2) < 1e-9);
    V3 q = v3_add(p, v3_scale(e, t2));
    assert_v3_near(r2->n, v3_neg(q), 1e-9);
    int out = child_ray(rec, in, RT_REC_REFRACTED);
    assert_true(out > 0);
    V3 e2;
    assert_true(snell(e, v3_neg(q), 1.5, 1.0, &e2));
    assert_v3_near(rec->nodes[out].d, e2, 1e-9);
    /* the inner reflection at the far side (the ball has phong but no reflection: none) and
     * the refracted ray lands on the back wall (plane -z, -3: z = 3) */
    assert_int_equal(rec->nodes[out].end, RT_END_HIT);
    assert_ptr_equal(rec->nodes[out].obj, b.objs[2]);
    assert_true(fabs(rec->nodes[out].p.z - 3.0) < 1e-9);
    check_sums(rec);
    rt_rec_free(rec);
    pool_free();
}

/* tir: from inside the dense ball, a ray toward the image's left edge meets the surface past
 * the critical angle: a total internal reflection ray, mirrored about the normal, and no
 * refracted one. */
static void test_trace_tir(void **state)
{
    (void)state;
    Built b;
    build(&b, "tir");
    RtRecorder *rec = rt_rec_new();
    assert_int_equal(rt_trace_pixel(&b.s, &b.o, 0, 24, rec), 0);
    const RtRecNode *cam = &rec->nodes[0];
    V3 d = v3_norm(v3(4 * (0.5 / 64 - 0.5), 3 * (0.5 - 24.5 / 48), 1));
    assert_v3_near(cam->d, d, 1e-12);
    assert_ptr_equal(cam->obj, b.objs[0]);
    assert_true(cam->leaving);
    /* the hit on the radius-2 sphere from <0,0,-1> */
    V3 o = v3(0, 0, -1);
    double bq = v3_dot(o, d), t = -bq + sqrt(bq * bq - (v3_dot(o, o) - 4));
    V3 p = v3_add(o, v3_scale(d, t));
    assert_v3_near(cam->p, p, 1e-9);
    V3 n = v3_scale(p, -0.5);                  /* toward the ray */
    assert_v3_near(cam->n, n, 1e-9);
    double sin_i = sqrt(1.0 - v3_dot(d, n) * v3_dot(d, n));
    assert_true(sin_i * 2.5 > 1.0);            /* past the critical angle */
    V3 e;
    assert_false(snell(d, n, 2.5, 1.0, &e));
    assert_int_equal(child_ray(rec, 0, RT_REC_REFRACTED), -1);
    int tr = child_ray(rec, 0, RT_REC_TIR);
    assert_true(tr > 0);
    assert_v3_near(rec->nodes[tr].d, mirror(d, n), 1e-9);
    assert_v3_near(rec->nodes[tr].o, p, 1e-12);
    /* its term */
    int found = 0;
    for (int c = cam->first; c >= 0; c = rec->nodes[c].next)
        if (!rec->nodes[c].is_ray && rec->nodes[c].term == RT_T_TIR)
            found = 1;
    assert_true(found);
    /* a ray toward the middle leaves the ball: refracted, no TIR */
    assert_int_equal(rt_trace_pixel(&b.s, &b.o, 32, 24, rec), 0);
    assert_true(child_ray(rec, 0, RT_REC_REFRACTED) > 0);
    assert_int_equal(child_ray(rec, 0, RT_REC_TIR), -1);
    check_sums(rec);
    rt_rec_free(rec);
    pool_free();
}

/* s5: the mirror ball (reflection 0.5): the reflected ray mirrors the camera ray about the
 * normal and carries half its weight; its term adds 0.5 times its colour. */
static void test_trace_mirror(void **state)
{
    (void)state;
    Built b;
    build(&b, "s5");
    RtRecorder *rec = rt_rec_new();
    assert_int_equal(rt_trace_pixel(&b.s, &b.o, 36, 28, rec), 0);
    const RtRecNode *cam = &rec->nodes[0];
    assert_ptr_equal(cam->obj, b.objs[0]);
    V3 n = cam->p;                              /* unit sphere at the origin */
    assert_v3_near(cam->n, n, 1e-9);
    int rf = child_ray(rec, 0, RT_REC_REFLECTED);
    assert_true(rf > 0);
    assert_v3_near(rec->nodes[rf].d, mirror(cam->d, n), 1e-12);
    assert_true(fabs(rec->nodes[rf].weight - 0.5) < 1e-12);
    assert_int_equal(rec->nodes[rf].level, 2);
    const RtRecNode *term = NULL;
    for (int c = cam->first; c >= 0; c = rec->nodes[c].next)
        if (!rec->nodes[c].is_ray && rec->nodes[c].term == RT_T_REFLECTION)
            term = &rec->nodes[c];
    assert_non_null(term);
    assert_true(term->weight3.r == 0.5 && term->weight3.g == 0.5 && term->weight3.b == 0.5);
    assert_true(fabs(term->value.r - 0.5 * rec->nodes[rf].colour.r) < 1e-15);
    check_sums(rec);
    rt_rec_free(rec);
    pool_free();
}

/* s1: the floor point <-1,-1,1> lies in the ball's shadow (light <5,5,-5> through the centre):
 * its shadow ray is blocked by the ball; a floor point in the open gets the light. */
static void test_trace_shadow(void **state)
{
    (void)state;
    Built b;
    build(&b, "s1");
    RtRecorder *rec = rt_rec_new();
    /* <-1,-1,1> seen from <0,0,-5>: direction ~ <-1/6,-1/6,1>, sx = -1/(6*1.33), sy = -1/6 */
    int px = (int)((-1.0 / (6 * 1.33) + 0.5) * 64), py = (int)((0.5 + 1.0 / 6) * 48);
    assert_int_equal(px, 23);
    assert_int_equal(py, 32);
    assert_int_equal(rt_trace_pixel(&b.s, &b.o, px, py, rec), 0);
    const RtRecNode *cam = &rec->nodes[0];
    assert_ptr_equal(cam->obj, b.objs[1]);      /* the floor */
    int sh = child_ray(rec, 0, RT_REC_SHADOW);
    assert_true(sh > 0);
    const RtRecNode *s = &rec->nodes[sh];
    assert_int_equal(s->light, 1);
    assert_int_equal(s->end, RT_END_BLOCKED);
    assert_ptr_equal(s->obj, b.objs[0]);        /* by the ball */
    assert_true(s->blocker_t > 0 && s->blocker_t < s->t);
    assert_v3_near(s->d, v3_norm(v3_sub(v3(5, 5, -5), cam->p)), 1e-12);
    assert_true(rgb_is_zero(s->colour));
    /* no diffuse term for that light then: only ambient */
    for (int c = cam->first; c >= 0; c = rec->nodes[c].next)
        if (!rec->nodes[c].is_ray)
            assert_true(rec->nodes[c].term == RT_T_AMBIENT || rec->nodes[c].term == RT_T_PIGMENT);
    /* the image's bottom-right floor corner is lit */
    assert_int_equal(rt_trace_pixel(&b.s, &b.o, 60, 46, rec), 0);
    sh = child_ray(rec, 0, RT_REC_SHADOW);
    assert_true(sh > 0);
    assert_int_equal(rec->nodes[sh].end, RT_END_LIGHT_CLEAR);
    check_sums(rec);
    rt_rec_free(rec);
    pool_free();
}

/* s20 (two mirrors, max_trace_level 3) and s34 (adc_bailout 0.1): why branches end. */
static void test_trace_ends(void **state)
{
    (void)state;
    Built b;
    build(&b, "s20");
    RtRecorder *rec = rt_rec_new();
    assert_int_equal(rt_trace_pixel(&b.s, &b.o, 5, 5, rec), 0);
    int i = 0, depth = 1;
    while ((i = child_ray(rec, i, RT_REC_REFLECTED)) > 0 && rec->nodes[i].end != RT_END_MAX_LEVEL)
        depth++;
    assert_true(i > 0);
    assert_int_equal(rec->nodes[i].level, 4);
    assert_int_equal(depth, 3);
    check_sums(rec);
    pool_free();
    build(&b, "s34");
    assert_int_equal(rt_trace_pixel(&b.s, &b.o, 5, 5, rec), 0);
    i = 0;
    while ((i = child_ray(rec, i, RT_REC_REFLECTED)) > 0 && rec->nodes[i].end == RT_END_HIT)
        ;
    assert_true(i > 0);
    assert_int_equal(rec->nodes[i].end, RT_END_ADC);
    assert_true(rec->nodes[i].weight < 0.1);
    /* a small recorder keeps what fits and counts the rest */
    rec->limit = 5;
    assert_int_equal(rt_trace_pixel(&b.s, &b.o, 5, 5, rec), 0);
    assert_int_equal(rec->n, 5);
    assert_true(rec->dropped > 0);
    assert_int_equal(rec->cur, -1);
    rt_rec_free(rec);
    pool_free();
}

/* --texture-filter: the footprint grows with the distance travelled (through reflections). */
static void test_trace_footprint(void **state)
{
    (void)state;
    Built b;
    build(&b, "s5");
    b.o.texture_filter = 1;
    RtRecorder *rec = rt_rec_new();
    assert_int_equal(rt_trace_pixel(&b.s, &b.o, 36, 28, rec), 0);
    const RtRecNode *cam = &rec->nodes[0];
    double ang = 1.33 / 64;                     /* |right| / width / |direction| */
    assert_true(fabs(cam->footprint - cam->t * ang) < 1e-12);
    int rf = child_ray(rec, 0, RT_REC_REFLECTED);
    assert_true(rf > 0 && rec->nodes[rf].end == RT_END_HIT);
    assert_true(fabs(rec->nodes[rf].footprint - (cam->t + rec->nodes[rf].t) * ang) < 1e-9);
    b.o.texture_filter = 0;
    assert_int_equal(rt_trace_pixel(&b.s, &b.o, 36, 28, rec), 0);
    assert_true(rec->nodes[0].footprint == 0.0);
    rt_rec_free(rec);
    pool_free();
}
int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_options_default),
        cmocka_unit_test(test_camera_pixel_centres),
        cmocka_unit_test(test_encode),
        cmocka_unit_test(test_povray_bytes),
        cmocka_unit_test(test_povray_pixels),
        cmocka_unit_test(test_povray_aa),
        cmocka_unit_test(test_threads_identical),
        cmocka_unit_test(test_left_out),
        cmocka_unit_test(test_alpha),
        cmocka_unit_test(test_cancel),
        cmocka_unit_test(test_adc_and_levels),
        cmocka_unit_test(test_trace_pixel_same_as_render),
        cmocka_unit_test(test_trace_glass_snell),
        cmocka_unit_test(test_trace_tir),
        cmocka_unit_test(test_trace_mirror),
        cmocka_unit_test(test_trace_shadow),
        cmocka_unit_test(test_trace_ends),
        cmocka_unit_test(test_trace_footprint),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
