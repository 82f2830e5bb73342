/* bld_dump.c — stable text dump of a render graph (RgScene) for --dump-graph and the tests. */
/* Format (one entity per line, two-space indentation for what belongs to the line above):
 *   camera KIND location V direction V right V up V      (the resolved RgCamera; KIND other
 *          than perspective/orthographic adds `angle F`, spherical `v_angle F`, and
 *          cylinder is `cylinder N`)
 *   globals max_trace_level N adc_bailout F ambient_light RGB [assumed_gamma F] ...
 *   background RGBFT [(default)]
 *   light KIND POS color RGB [point_at V radius F falloff F tightness F] [flags]
 *   SHAPE PARAMS [flags] [xf [ m00 m01 m02 m03; m10 ...; m20 ... ]]   per top-level object
 *     texture [layer N]      (top layer first; `pigment RGBFT [xf]`, `normal KW amount`,
 *                             `finish` with only the terms that differ from POV's defaults)
 *     interior_texture / interior ior F ... / clipped_by / bounded_by (objects below them)
 *     CSG children
 * Numbers are %.6g with -0 and |x| < 5e-13 printed as 0. */
#include <stdio.h>
#include <string.h>
#include <math.h>
#include "eval/eval.h"
#include "eval/bld.h"
#include "render/pattern.h"
#include "render/sweep.h"
#include "render/blob.h"
#include "render/bicubic.h"     /* H41 */
#include "render/julia.h"       /* H42 */

static void num(FILE *o, double d)
{
    if (d == 0) d = 0;   /* no -0 */
    if (fabs(d) < 5e-13) d = 0;
    fprintf(o, "%.6g", d);
}

/* <a, b, ...> */
static void tuple(FILE *o, const double *d, int n)
{
    fputc('<', o);
    for (int i = 0; i < n; i++) {
        if (i) fputs(", ", o);
        num(o, d[i]);
    }
    fputc('>', o);
}

static void vec(FILE *o, V3 v)
{
    const double d[3] = {v.x, v.y, v.z};
    tuple(o, d, 3);
}

/* label, then the value: " radius 1" */
static void put_num(FILE *o, const char *label, double d)
{
    fputs(label, o);
    num(o, d);
}

static void put_vec(FILE *o, const char *label, V3 v)
{
    fputs(label, o);
    vec(o, v);
}

static void rgb(FILE *o, RgColor c)
{
    const double d[3] = {c.r, c.g, c.b};
    tuple(o, d, 3);
}

static void rgbft(FILE *o, RgColor c)
{
    const double d[5] = {c.r, c.g, c.b, c.f, c.t};
    tuple(o, d, 5);
}

static void ind(FILE *o, int depth)
{
    for (int i = 0; i < depth; i++) fputs("  ", o);
}

static void xform(FILE *o, const Xform *t)
{
    if (!t || xf_is_identity(t)) return;
    fputs(" xf [", o);
    for (int i = 0; i < 3; i++) {
        if (i) fputs(";", o);
        for (int j = 0; j < 4; j++) {
            fputc(' ', o);
            num(o, t->m[i][j]);
        }
    }
    fputs(" ]", o);
}

static int col_eq(RgColor a, RgColor b)
{
    return a.r == b.r && a.g == b.g && a.b == b.b && a.f == b.f && a.t == b.t;
}

/* Only the terms that differ from POV-Ray's defaults ("default" when none). */
static void finish(FILE *o, const RgFinish *f)
{
    RgFinish d;
    memset(&d, 0, sizeof d);
    d.ambient = (RgColor){0.1, 0.1, 0.1, 0, 0};
    d.diffuse = 0.6; d.brilliance = 1; d.phong_size = 40; d.roughness = 0.05;
    d.reflection_falloff = 1; d.reflection_exponent = 1;
    int any = 0;
    fputs("finish", o);
#define FTERM(cond, name, v) do { if (cond) { fprintf(o, " %s ", (name)); num(o, v); any = 1; } } while (0)
    if (!col_eq(f->ambient, d.ambient)) { fputs(" ambient ", o); rgb(o, f->ambient); any = 1; }
    if (!col_eq(f->emission, d.emission)) { fputs(" emission ", o); rgb(o, f->emission); any = 1; }
    FTERM(f->diffuse != d.diffuse || f->diffuse_albedo, f->diffuse_albedo ? "diffuse albedo" : "diffuse", f->diffuse);
    FTERM(f->diffuse_back != 0, "diffuse_back", f->diffuse_back);
    FTERM(f->brilliance != 1, "brilliance", f->brilliance);
    FTERM(f->crand != 0, "crand", f->crand);
    FTERM(f->phong != 0 || f->phong_albedo, f->phong_albedo ? "phong albedo" : "phong", f->phong);
    FTERM(f->phong_size != 40, "phong_size", f->phong_size);
    FTERM(f->specular != 0 || f->specular_albedo, f->specular_albedo ? "specular albedo" : "specular", f->specular);
    FTERM(f->roughness != 0.05, "roughness", f->roughness);
    FTERM(f->metallic != 0, "metallic", f->metallic);
    if (!col_eq(f->reflection_min, d.reflection_min) || !col_eq(f->reflection_max, d.reflection_max)) {
        fputs(" reflection ", o); rgb(o, f->reflection_min);
        fputs(" ", o); rgb(o, f->reflection_max);
        any = 1;
    }
    FTERM(f->reflection_falloff != 1, "falloff", f->reflection_falloff);
    FTERM(f->reflection_exponent != 1, "exponent", f->reflection_exponent);
    if (f->reflection_fresnel) { fputs(" fresnel", o); any = 1; }
    FTERM(f->reflection_metallic != 0, "reflection_metallic", f->reflection_metallic);
    if (f->conserve_energy) { fputs(" conserve_energy", o); any = 1; }
    FTERM(f->irid_amount != 0, "irid", f->irid_amount);
    FTERM(f->irid_thickness != 0, "thickness", f->irid_thickness);
    FTERM(f->irid_turbulence != 0, "turbulence", f->irid_turbulence);
#undef FTERM
    if (!any) fputs(" default", o);
    fputc('\n', o);
}

static void texture(FILE *o, const char *what, const RgTexture *t, int depth)
{
    for (int layer = 0; t; t = t->next_layer, layer++) {
        ind(o, depth);
        fputs(what, o);
        if (layer) fprintf(o, " layer %d", layer);
        fputc('\n', o);
        ind(o, depth + 1);
        if (!t->pigment) fputs("pigment none\n", o);
        else {
            fputs("pigment ", o);
            if (t->pigment->kind == RG_PIG_SOLID) rgbft(o, t->pigment->color);
            else if (t->pigment->kind == RG_PIG_IMAGE) fputs("image", o);
            else {      /* pattern: RtPatKind, map entries, sub-pigments, warps */
                const RtPigmentPattern *pp = t->pigment->pattern;
                fputs("pattern", o);
                if (pp) fprintf(o, " kind %d map %d sub %d warps %d", (int)pp->pat.kind, pp->cmap.n,
                                pp->nsub, pp->pat.nwarps);
            }
            xform(o, t->pigment->xf);
            fputc('\n', o);
        }
        if (t->normal) {
            ind(o, depth + 1);
            fprintf(o, "normal %s ", t->normal->kind ? kw_name((KwId)t->normal->kind) : "none");
            num(o, t->normal->amount);
            xform(o, t->normal->xf);
            fputc('\n', o);
        }
        ind(o, depth + 1);
        if (t->finish) finish(o, t->finish);
        else fputs("finish none\n", o);
    }
}

static void interior(FILE *o, const RgInterior *in, int depth)
{
    ind(o, depth);
    fputs("interior ior ", o);
    num(o, in->ior);
    if (in->caustics != 0) put_num(o, " caustics ", in->caustics);
    if (in->dispersion != 1) put_num(o, " dispersion ", in->dispersion);
    if (in->dispersion_samples != 7) put_num(o, " dispersion_samples ", in->dispersion_samples);
    if (in->fade_distance != 0) put_num(o, " fade_distance ", in->fade_distance);
    if (in->fade_power != 0) put_num(o, " fade_power ", in->fade_power);
    if (in->fade_color.r != 0 || in->fade_color.g != 0 || in->fade_color.b != 0) {
        fputs(" fade_color ", o);
        rgb(o, in->fade_color);
    }
    fputc('\n', o);
}


static void object(FILE *o, const RgObject *ob, int depth)
{
    ind(o, depth);
    fputs(rg_kind_name(ob->kind), o);
    switch (ob->kind) {
    case RG_SPHERE:
        put_vec(o, " center ", ob->u.sphere.center);
        put_num(o, " radius ", ob->u.sphere.radius);
        break;
    case RG_BOX:
        put_vec(o, " ", ob->u.box.lo); put_vec(o, " ", ob->u.box.hi);
        break;
    case RG_PLANE:
        put_vec(o, " normal ", ob->u.plane.normal);
        put_num(o, " dist ", ob->u.plane.dist);
        break;
    case RG_CYLINDER:
        put_vec(o, " ", ob->u.cone.base); put_vec(o, " ", ob->u.cone.cap);
        put_num(o, " radius ", ob->u.cone.base_r);
        break;
    case RG_CONE:
        put_vec(o, " ", ob->u.cone.base); put_num(o, " ", ob->u.cone.base_r);
        put_vec(o, " ", ob->u.cone.cap); put_num(o, " ", ob->u.cone.cap_r);
        break;
    case RG_DISC:
        put_vec(o, " center ", ob->u.disc.center);
        put_vec(o, " normal ", ob->u.disc.normal);
        put_num(o, " radius ", ob->u.disc.radius);
        put_num(o, " hole ", ob->u.disc.hole);
        break;
    case RG_QUADRIC: {
        const double *q = &ob->u.quadric.a;
        fputs(" [", o);
        for (int i = 0; i < 10; i++) { fputc(' ', o); num(o, q[i]); }
        fputs(" ]", o);
        break;
    }
    case RG_TORUS:
        put_num(o, " major ", ob->u.torus.major);
        put_num(o, " minor ", ob->u.torus.minor);
        break;
    case RG_POLY_SURF: {
        int n = ob->u.psurf.order, cnt = (n + 1) * (n + 2) * (n + 3) / 6;
        fprintf(o, " order %d [", n);
        for (int i = 0; i < cnt; i++) { fputc(' ', o); num(o, ob->u.psurf.c[i]); }
        fputs(" ]", o);
        break;
    }
    case RG_BLOB: {             /* H36: the components as read (element space, xf to blob space) */
        const RgBlob *b = ob->u.blob.b;
        put_num(o, " threshold ", b->threshold);
        fputs(" [", o);
        for (int i = 0; i < b->ncomp; i++) {
            const RgBlobComp *c = &b->comp[i];
            fprintf(o, "%s %s", i ? ";" : "", c->cylinder ? "cylinder" : "sphere");
            if (c->cylinder) put_num(o, " len ", c->len);
            else put_vec(o, " ", c->o);
            put_num(o, " radius ", c->radius);
            put_num(o, " strength ", c->strength);
            xform(o, c->xf);
        }
        fputs(" ]", o);
        break;
    }
    case RG_BICUBIC: {          /* H41 */
        const RgBicubic *b = ob->u.bicubic.p;
        fprintf(o, " type %d", b->type);
        put_num(o, " flatness ", b->flatness);
        fprintf(o, " u_steps %d v_steps %d pieces %d", b->u_steps, b->v_steps, b->nleaves);
        for (int k = 0; k < 16; k++) put_vec(o, " ", b->cp[k / 4][k % 4]);
        break;
    }
    case RG_JULIA: {            /* H42 */
        const RgJulia *j = ob->u.julia.j;
        fputs(" c <", o);
        for (int k = 0; k < 4; k++) { if (k) fputs(", ", o); num(o, j->c[k]); }
        fprintf(o, "> %s %s", j->algebra == RG_JULIA_QUATERNION ? "quaternion" : "hypercomplex",
                rg_julia_func_name(j->func));
        if (j->func == RG_JF_PWR) { put_num(o, " (", j->pwr[0]); put_num(o, ", ", j->pwr[1]); fputs(")", o); }
        fprintf(o, " max_iteration %d", j->max_iter);
        put_num(o, " precision ", j->precision);
        fputs(" slice <", o);
        for (int k = 0; k < 4; k++) { if (k) fputs(", ", o); num(o, j->slice[k]); }
        put_num(o, ">, ", j->slice_dist);
        put_num(o, " radius2 ", j->radius2);
        put_num(o, " exit2 ", j->exit2);
        break;
    }
    case RG_SUPERELLIPSOID:     /* H37 */
        put_num(o, " e ", ob->u.superellipsoid.e);
        put_num(o, " n ", ob->u.superellipsoid.n);
        break;
    case RG_PRISM: {            /* H34: the points as used (a linear outline closed) */
        static const char *const spl[] = {"linear", "quadratic", "cubic", "bezier"};
        const RgSweep *s = ob->u.sweep.s;
        fprintf(o, " %s_spline %s_sweep", spl[s->spline & 3],
                s->sweep == RG_SWEEP_CONIC ? "conic" : "linear");
        put_num(o, " h1 ", s->h1);
        put_num(o, " h2 ", s->h2);
        fprintf(o, " segments %d%s [", s->nseg, s->degenerate ? " degenerate" : "");
        for (int i = 0; i < s->npts; i++) {
            fputs(" <", o); num(o, s->pts[2 * i]); fputc(',', o); num(o, s->pts[2 * i + 1]);
            fputc('>', o);
        }
        fputs(" ]", o);
        break;
    }
    case RG_LATHE: case RG_SOR: {   /* H35: the points as given, the segment count */
        static const char *const spl[] = {"linear", "quadratic", "cubic", "bezier"};
        const RgSweep *s = ob->u.sweep.s;
        if (ob->kind == RG_LATHE) fprintf(o, " %s_spline", spl[s->spline & 3]);
        fprintf(o, " segments %d [", s->nseg);
        for (int i = 0; i < s->npts; i++) {
            fputs(" <", o); num(o, s->pts[2 * i]); fputc(',', o); num(o, s->pts[2 * i + 1]);
            fputc('>', o);
        }
        fputs(" ]", o);
        break;
    }
    case RG_UNION: case RG_MERGE: case RG_INTERSECTION: case RG_DIFFERENCE:
        fprintf(o, " (%d)", ob->nkids);
        break;
    default:   /* meshes: their data is dumped by the meshes issue's tests */
        break;
    }
    static const struct { unsigned bit; const char *name; } flags[] = {
        {RG_NO_SHADOW, "no_shadow"}, {RG_HOLLOW, "hollow"}, {RG_INVERSE, "inverse"},
        {RG_OPEN, "open"}, {RG_NO_IMAGE, "no_image"}, {RG_NO_REFLECTION, "no_reflection"},
        {RG_DOUBLE_ILLUMINATE, "double_illuminate"}, {RG_STURM, "sturm"},
        {RG_HOLLOW_SET, "hollow_set"},
    };
    for (size_t i = 0; i < sizeof flags / sizeof flags[0]; i++)
        if (ob->flags & flags[i].bit) fprintf(o, " %s", flags[i].name);
    xform(o, ob->xf);
    fputc('\n', o);
    if (ob->tex) texture(o, "texture", ob->tex, depth + 1);
    if (ob->interior_tex) texture(o, "interior_texture", ob->interior_tex, depth + 1);
    if (ob->interior) interior(o, ob->interior, depth + 1);
    if (ob->nclip) {
        ind(o, depth + 1);
        fputs("clipped_by\n", o);
        for (int i = 0; i < ob->nclip; i++) object(o, ob->clip[i], depth + 2);
    }
    if (ob->nbound) {
        ind(o, depth + 1);
        fputs(ob->bound == ob->clip ? "bounded_by = clipped_by\n" : "bounded_by\n", o);
        if (ob->bound != ob->clip)
            for (int i = 0; i < ob->nbound; i++) object(o, ob->bound[i], depth + 2);
    }
    for (int i = 0; i < ob->nkids; i++) object(o, ob->kids[i], depth + 1);
}

static void light(FILE *o, const RgLight *l)
{
    static const char *const kinds[] = {"point", "spotlight", "parallel"};
    fprintf(o, "light %s ", kinds[l->kind]);
    vec(o, l->pos);
    fputs(" color ", o);
    rgb(o, l->color);
    if (l->kind != RG_LIGHT_POINT) put_vec(o, " point_at ", l->point_at);
    if (l->kind == RG_LIGHT_SPOT) {
        put_num(o, " radius ", l->radius);
        put_num(o, " falloff ", l->falloff);
        put_num(o, " tightness ", l->tightness);
    }
    if (l->shadowless) fputs(" shadowless", o);
    if (l->fade_distance != 0) put_num(o, " fade_distance ", l->fade_distance);
    if (l->fade_power != 0) put_num(o, " fade_power ", l->fade_power);
    if (!l->media_interaction) fputs(" media_interaction off", o);
    if (l->media_attenuation) fputs(" media_attenuation on", o);
    fputc('\n', o);
}

void bld_dump_scene(FILE *o, const RgScene *s)
{
    const RgCamera *c = &s->camera;
    static const char *const kinds[] = {
        [RG_CAM_PERSPECTIVE] = "perspective", [RG_CAM_ORTHOGRAPHIC] = "orthographic",
        [RG_CAM_FISHEYE] = "fisheye", [RG_CAM_ULTRA_WIDE_ANGLE] = "ultra_wide_angle",
        [RG_CAM_OMNIMAX] = "omnimax", [RG_CAM_PANORAMIC] = "panoramic",
        [RG_CAM_CYLINDER] = "cylinder", [RG_CAM_SPHERICAL] = "spherical"};
    fprintf(o, "camera %s", kinds[c->kind]);
    if (c->kind == RG_CAM_CYLINDER) fprintf(o, " %d", c->cyl_type);
    fputs(" location ", o);
    vec(o, c->location);
    put_vec(o, " direction ", c->direction);
    put_vec(o, " right ", c->right);
    put_vec(o, " up ", c->up);
    if (c->kind != RG_CAM_PERSPECTIVE && c->kind != RG_CAM_ORTHOGRAPHIC)
        put_num(o, " angle ", c->angle);
    if (c->kind == RG_CAM_SPHERICAL) put_num(o, " v_angle ", c->v_angle);
    fputc('\n', o);
    const RgGlobals *g = &s->globals;
    fprintf(o, "globals max_trace_level %d adc_bailout ", g->max_trace_level);
    num(o, g->adc_bailout);
    fputs(" ambient_light ", o); rgb(o, g->ambient_light);
    if (g->assumed_gamma_set) put_num(o, " assumed_gamma ", g->assumed_gamma);
    fprintf(o, " number_of_waves %d noise_generator %d", g->number_of_waves, g->noise_generator);
    fputc('\n', o);
    fputs("background ", o);
    rgbft(o, s->background);
    if (!s->background_set) fputs(" (default)", o);
    fputc('\n', o);
    for (int i = 0; i < s->nlights; i++) light(o, &s->lights[i]);
    for (int i = 0; i < s->nobjects; i++) object(o, s->objects[i], 0);
}
