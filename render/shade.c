/* shade.c — POV-Ray 3.7's finish model: layers, ambient/emission, diffuse, phong, specular, metallic, reflection, refraction. */
#include "render/trace.h"
#include "render/raytree.h"
#include "render/pattern.h"
#include "render/tolerance.h"
#include "render/noise.h"
#include "render/area_light.h"

/* ---- finish terms ---------------------------------------------------------------------------- */

/* POV's empirical metallic tint: interpolates between white and the surface colour by an
 * approximate Fresnel curve of the angle. */
static RtRGB metallic(RtRGB c, double amount, RtRGB surf, double cosang)
{
    if (amount == 0.0)
        return c;
    double x = fabs(acos(d_max(-1.0, d_min(1.0, cosang)))) / (M_PI / 2.0);
    double f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
    f = d_min(1.0, d_max(0.0, f));
    double k = amount * (1.0 - f);
    return rgb(c.r * (1.0 + k * (surf.r - 1.0)), c.g * (1.0 + k * (surf.g - 1.0)),
               c.b * (1.0 + k * (surf.b - 1.0)));
}

/* Unpolarised Fresnel reflectance blended between rmin and rmax; ior is n2/n1. */
static RtRGB fresnel(RtRGB rmax, RtRGB rmin, double cosang, double ior)
{
    double sqx = ior * ior + cosang * cosang - 1.0;
    if (!(sqx > 0.0))
        return rmax;
    double g = sqrt(sqx);
    double a = (g - cosang) / (g + cosang);
    double f = 0.5 * a * a;
    double b1 = cosang * (g + cosang) - 1.0, b2 = cosang * (g - cosang) + 1.0;
    f *= 1.0 + (b1 * b1) / (b2 * b2);
    f = d_min(1.0, d_max(0.0, f));
    return rgb_add(rgb_scale(rmax, f), rgb_scale(rmin, 1.0 - f));
}

/* Reflectivity of a layer and the weight its reflected ray carries (ComputeReflectivity). */
static RtRGB reflectivity(const RgFinish *fi, double *weight, double cosang, double rel_ior)
{
    RtRGB rmax = rgb_of(fi->reflection_max), rmin = rgb_of(fi->reflection_min);
    if (fi->reflection_fresnel) {
        RtRGB r = fresnel(rmax, rmin, cosang, rel_ior);
        *weight *= rgb_max(r);
        return r;
    }
    *weight *= d_max(rgb_max(rmax), rgb_max(rmin));
    double frac = fabs(fi->reflection_falloff - 1.0) > RT_EPS ? pow(1.0 - cosang, fi->reflection_falloff)
                                                             : 1.0 - cosang;
    if (fabs(frac) < RT_EPS)
        return rmin;
    if (fabs(frac - 1.0) < RT_EPS)
        return rmax;
    return rgb_add(rgb_scale(rmax, frac), rgb_scale(rmin, 1.0 - frac));
}

/* Finish values as POV-Ray uses them after parsing (albedo adjustments, 1/roughness). */
typedef struct Fin {
    const RgFinish *f;
    double diffuse_adj;     /* BrillianceAdjust */
    double phong;
    double spec, rough_exp;
} Fin;

static void fin_setup(Fin *d, const RgFinish *f, int legacy)
{
    d->f = f;
    (void)legacy;
    d->diffuse_adj = f->diffuse_albedo ? (f->brilliance + 1.0) / 2.0 : 1.0;
    d->phong = f->phong_albedo ? f->phong * (f->phong_size + 1.0) / 2.0 : f->phong;
    d->rough_exp = f->roughness != 0.0 ? 1.0 / f->roughness : 0.0;
    d->spec = f->specular;
    if (f->specular_albedo)
        d->spec *= (d->rough_exp + 2.0) / (4.0 * (2.0 - pow(2.0, -d->rough_exp / 2.0)));
}

/* POV-Ray 3.7's iridescence (thin-film interference): scales c channel by channel. */
static RtRGB irid(const RtCtx *c, const RgFinish *f, V3 ldir, V3 eye, V3 n, V3 p, RtRGB col)
{
    double thick = f->irid_thickness;
    if (f->irid_turbulence != 0.0) {
        RtTurb tb;
        rt_turb_default(&tb);
        tb.omega = 0.5;
        tb.lambda = 2.0;
        tb.octaves = 5;
        double nz = rt_turbulence(p, &tb, c->noise_generator);
        thick *= 1.0 + (2.0 * nz - 1.0) * f->irid_turbulence;
    }
    double cl = fabs(v3_dot(n, ldir)), ce = fabs(v3_dot(n, eye));
    double in = 2.0 * M_PI * thick * (cl + ce);
    return rgb(col.r * (1.0 + f->irid_amount * cos(in / c->irid_wl.r)),
               col.g * (1.0 + f->irid_amount * cos(in / c->irid_wl.g)),
               col.b * (1.0 + f->irid_amount * cos(in / c->irid_wl.b)));
}

/* x^e for the highlight exponents: small whole exponents (the usual phong_size 40 and the like)
 * by repeated squaring, anything else by pow. */
static double pow_fast(double x, double e)
{
    if (e >= 1.0 && e <= 256.0 && e == (double)(int)e) {
        unsigned n = (unsigned)e;
        double r = 1.0, b = x;
        while (n) {
            if (n & 1u)
                r *= b;
            b *= b;
            n >>= 1;
        }
        return r;
    }
    return pow(x, e);
}

/* ---- lights on one layer --------------------------------------------------------------------- */

typedef struct LightSlot {
    int ray_done, shadow_done;
    V3 dir;
    double dist;
    RtRGB col;          /* attenuated colour; after shadow_done, what reaches the point */
} LightSlot;

/* The three light terms add to *acc and return their intensity (what multiplies the light and
 * pigment colours), diffuse -1 when it does not apply. Inlined into both callers (the point
 * light path and area lightlets), as they were when there was one. */
static inline __attribute__((always_inline)) double
diffuse_one(const Fin *fd, V3 ldir, V3 n, RtRGB lc, RtRGB pig, double att, bool back,
                          RtThread *t, RtRGB *acc)
{
    const RgFinish *f = fd->f;
    double k = (back ? f->diffuse_back : f->diffuse) * fd->diffuse_adj;
    if (k <= 0.0)
        return -1.0;
    double ca = v3_dot(n, ldir);
    double in = f->brilliance != 1.0 ? pow(fabs(ca), f->brilliance) : fabs(ca);
    in *= k * att;
    if (f->crand > 0.0) {
        t->rng = rt_hash64(t->rng + 0x9e3779b97f4a7c15ULL);
        in -= (double)(t->rng >> 11) * (1.0 / 9007199254740992.0) * f->crand;
    }
    *acc = rgb_add(*acc, rgb_scale(rgb_mul(pig, lc), in));
    return in;
}

static inline __attribute__((always_inline)) double
phong_one(const Fin *fd, V3 ldir, V3 eye, V3 n, RtRGB lc, RtRGB pig, RtRGB *acc)
{
    const RgFinish *f = fd->f;
    V3 refl = v3_madd(eye, n, -2.0 * v3_dot(eye, n));
    double ca = v3_dot(refl, ldir);
    if (!(ca > 0.0))
        return 0.0;
    if (!(f->phong_size < 60 || ca > 0.0008))
        return 0.0;
    double in = fd->phong * pow_fast(ca, f->phong_size);
    RtRGB cs = metallic(rgb1(1.0), f->metallic, pig, v3_dot(n, ldir));
    *acc = rgb_add(*acc, rgb_scale(rgb_mul(lc, cs), in));
    return in;
}

static inline __attribute__((always_inline)) double
specular_one(const Fin *fd, V3 ldir, V3 reye, V3 n, RtRGB lc, RtRGB pig, RtRGB *acc)
{
    const RgFinish *f = fd->f;
    V3 h = v3_scale(v3_add(reye, ldir), 0.5);
    double hl = v3_len(h);
    if (!(hl > 0.0))
        return 0.0;
    double ca = v3_dot(h, n) / hl;
    if (!(ca > 0.0))
        return 0.0;
    double in = fd->spec * pow_fast(ca, fd->rough_exp);
    RtRGB cs = metallic(rgb1(1.0), f->metallic, pig, v3_dot(h, ldir) / hl);
    *acc = rgb_add(*acc, rgb_scale(rgb_mul(lc, cs), in));
    return in;
}

/* The ray tree's entries for one light on one layer: each term's share of `one` (the light's
 * diffuse, phong and specular sum, d and p the running sums after the first two), as it
 * reaches the ray's colour (iridescence and the filter of the layers above applied). */
static void record_light(RtThread *t, const RgFinish *f, int layer, int light, RtRGB fil, V3 ldir,
                         V3 eye, V3 n, V3 p, double wd, double wp, double ws, RtRGB d, RtRGB ph,
                         RtRGB all)
{
    RtRGB k = fil;
    if (f->irid_amount > 0.0)
        k = rgb_mul(k, irid(t->c, f, ldir, eye, n, p, rgb1(1.0)));
    if (wd >= 0.0)
        rt_rec_term(t->rec, RT_T_DIFFUSE, layer, light, rgb1(wd), rgb_mul(d, k));
    if (wp >= 0.0)
        rt_rec_term(t->rec, RT_T_PHONG, layer, light, rgb1(wp), rgb_mul(rgb_sub(ph, d), k));
    if (ws >= 0.0)
        rt_rec_term(t->rec, RT_T_SPECULAR, layer, light, rgb1(ws), rgb_mul(rgb_sub(all, ph), k));
}

/* ComputeFullAreaDiffuseLight (area_illumination on): the diffuse, phong and specular terms of
 * every grid point of an area light, each with 1/(size1*size2) of the shadowed colour lc and its
 * own direction and attenuation; the grid points are drawn again (jitter) for each layer. The
 * three sums go to d, ph and sp, their intensities to the w* (-1 when a term never applied). */
static void lightlets(RtThread *t, const RgLight *l, const RtLightPre *pre, const Fin *fd, V3 p,
                      V3 n, V3 eye, RtRGB pig, double att, bool dbl, RtRGB lc, RtRGB *d, RtRGB *ph,
                      RtRGB *sp, double *wd, double *wp, double *ws)
{
    V3 a1, a2;
    rt_area_axes(l, p, &a1, &a2);
    RtRGB each = rgb_scale(lc, 1.0 / ((double)l->area_size1 * (double)l->area_size2));
    for (int v = 0; v < l->area_size2; v++)
        for (int u = 0; u < l->area_size1; u++) {
            double ju = u, jv = v;
            if (l->jitter) {
                ju += rt_area_jitter(t);
                jv += rt_area_jitter(t);
            }
            V3 dir;
            double dist;
            rt_area_ray(l, p, rt_area_offset(l, a1, a2, ju, jv), &dir, &dist);
            RtRGB c = rgb_scale(each, rt_light_attenuate(l, pre, dir, dist));
            bool back = false;
            if (!dbl && v3_dot(n, dir) < RT_EPS) {
                if (fd->f->diffuse_back == 0.0)
                    continue;
                back = true;
            }
            double w = diffuse_one(fd, dir, n, c, pig, att, back, t, d);
            if (w >= 0.0)
                *wd = d_max(*wd, 0.0) + w;
            if (l->shadowless || back)
                continue;
            if (fd->phong > 0.0)
                *wp = d_max(*wp, 0.0) + phong_one(fd, dir, eye, n, c, pig, ph);
            if (fd->spec > 0.0)
                *ws = d_max(*ws, 0.0) + specular_one(fd, dir, v3_neg(eye), n, c, pig, sp);
        }
}

/* Light i on one layer (ComputeDiffuseLight's body for one light): the light ray (shared by the
 * layers through the slot), the behind-the-surface test, the shadow, then diffuse, phong and
 * specular. area_path: the light has an area_light or area_illumination — the grid's shadow
 * (area_light.c) and, with area_illumination, lightlets instead of the centre; as in POV-Ray,
 * area_illumination also drops the behind test (even on a point light, where it changes nothing
 * else). Always inlined, so that for ordinary lights (area_path false) the area code folds away. */
static inline __attribute__((always_inline)) void one_light(RtThread *t, RtTRay *ray,
                                                             const RtHit *hit, const Fin *fd, V3 n,
                                                             RtRGB pig, double att, LightSlot *sl,
                                                             int i, int layer, RtRGB fil,
                                                             bool area_path, RtRGB *acc)
{
    const RtCtx *c = t->c;
    const RgLight *l = &c->scene->lights[i];
    const RgFinish *f = fd->f;
    bool area = area_path && rt_is_area_light(l), full = area && l->area_illumination;
    bool illum = area_path && l->area_illumination;
    if (!sl->ray_done) {
        sl->col = rt_light_ray(l, &c->lpre[i], hit->p, &sl->dir, &sl->dist);
        if (full)   /* attenuated per grid point instead */
            sl->col = rgb_of(l->color);
        sl->ray_done = 1;
    }
    if (rgb_near_zero(sl->col, RT_EPS)) {
        if (t->rec)
            rt_rec_term(t->rec, RT_T_LIGHT_NONE, layer, i + 1, rgb1(0), rgb1(0));
        return;
    }
    bool back = false;
    if (!illum && !(hit->obj->flags & RG_DOUBLE_ILLUMINATE) && v3_dot(n, sl->dir) < RT_EPS) {
        if (f->diffuse_back == 0.0) {
            if (t->rec)
                rt_rec_term(t->rec, RT_T_LIGHT_BEHIND, layer, i + 1, rgb1(0), rgb1(0));
            return;
        }
        back = true;
    }
    if (!sl->shadow_done) {
        if (c->want_shadows && !l->shadowless)
            sl->col = area ? rt_area_shadow(t, l, ray, hit->p, sl->dir, sl->dist, sl->col)
                           : rt_shadow(t, l, ray, hit->p, sl->dir, sl->dist, sl->col);
        else if (t->rec)
            rt_rec_term(t->rec, RT_T_SHADOWLESS, layer, i + 1, rgb1(0), rgb1(0));
        sl->shadow_done = 1;
    }
    RtRGB lc = sl->col;
    if (rgb_near_zero(lc, RT_EPS))
        return;
    RtRGB one = rgb1(0), after_d, after_p;
    double wd = -1.0, wp = -1.0, ws = -1.0;
    if (full) {
        RtRGB d = rgb1(0), ph = rgb1(0), sp = rgb1(0);
        bool dbl = (hit->obj->flags & RG_DOUBLE_ILLUMINATE) != 0;
        lightlets(t, l, &c->lpre[i], fd, hit->p, n, ray->r.d, pig, att, dbl, lc, &d, &ph, &sp,
                  &wd, &wp, &ws);
        after_d = d;
        after_p = rgb_add(d, ph);
        one = rgb_add(after_p, sp);
    } else {
        wd = diffuse_one(fd, sl->dir, n, lc, pig, att, back, t, &one);
        after_d = after_p = one;
        if (!l->shadowless && !back) {
            if (fd->phong > 0.0)
                wp = phong_one(fd, sl->dir, ray->r.d, n, lc, pig, &one);
            after_p = one;
            if (fd->spec > 0.0)
                ws = specular_one(fd, sl->dir, v3_neg(ray->r.d), n, lc, pig, &one);
        }
    }
    if (t->rec)
        record_light(t, f, layer, i + 1, fil, sl->dir, ray->r.d, n, hit->p, wd, wp, ws, after_d,
                     after_p, one);
    if (f->irid_amount > 0.0)
        one = irid(c, f, sl->dir, ray->r.d, n, hit->p, one);
    *acc = rgb_add(*acc, one);
}

/* Area lights and area_illumination, kept out of line: ordinary lights pay one test. */
static __attribute__((noinline)) void area_on_layer(RtThread *t, RtTRay *ray, const RtHit *hit,
                                                    const Fin *fd, V3 n, RtRGB pig, double att,
                                                    LightSlot *sl, int i, int layer, RtRGB fil,
                                                    RtRGB *acc)
{
    one_light(t, ray, hit, fd, n, pig, att, sl, i, layer, fil, true, acc);
}

/* ComputeDiffuseLight: every light on one layer; light rays and shadow tests are shared by the
 * layers of one hit through slots. */
static RtRGB lights_on_layer(RtThread *t, RtTRay *ray, const RtHit *hit, const Fin *fd, V3 n,
                             RtRGB pig, double att, LightSlot *slots, int layer, RtRGB fil)
{
    const RgScene *s = t->c->scene;
    RtRGB acc = rgb1(0);
    for (int i = 0; i < s->nlights; i++) {
        const RgLight *l = &s->lights[i];
        LightSlot tmp, *sl = i < RT_LIGHT_CACHE ? &slots[i] : &tmp;
        if (i >= RT_LIGHT_CACHE)
            tmp.ray_done = tmp.shadow_done = 0;
        if (l->area_size1 > 0 || l->area_illumination)
            area_on_layer(t, ray, hit, fd, n, pig, att, sl, i, layer, fil, &acc);
        else
            one_light(t, ray, hit, fd, n, pig, att, sl, i, layer, fil, false, &acc);
    }
    return acc;
}

/* ---- texture filtering ------------------------------------------------------------------------ */

/* --texture-filter: the world-space width of the pixel's ray beam at a hit, the distance the ray
 * has travelled from the camera (through reflections and refractions) times the angle one pixel
 * subtends (|right| / width seen at |direction|); an orthographic camera's beam keeps the width
 * of one pixel on its image plane. Not divided by the cosine of incidence: the filter gets the
 * beam's width, the surface's slant is its business. */
static double footprint(const RtCtx *c, const RtTRay *ray, double t)
{
    const RgCamera *cam = &c->scene->camera;
    double pw = v3_len(cam->right) / (double)c->width;
    if (cam->kind == RG_CAM_ORTHOGRAPHIC)
        return pw;
    double dl = v3_len(cam->direction);
    return dl > 0.0 ? (ray->path + t) * pw / dl : 0.0;
}

/* The path length of a ray spawned at ipoint by ray (only when texture filtering needs it). */
static double path_to(const RtThread *t, const RtTRay *ray, V3 ipoint)
{
    return t->c->opt->texture_filter ? ray->path + v3_len(v3_sub(ipoint, ray->r.o)) : 0.0;
}

/* ---- secondary rays --------------------------------------------------------------------------- */

void rt_reflect(RtThread *t, RtTRay *ray, const RgFinish *f, V3 ipoint, V3 n, V3 rawn, double weight, RtRGB *out)
{
    V3 d = ray->r.d;
    V3 nd = v3_madd(d, n, -2.0 * v3_dot(d, n));
    double m = v3_dot(nd, rawn);
    if (m < 0.0) {
        /* a perturbed normal sent the ray into the surface: mirror it with the true normal */
        if (v3_dot(nd, n) < 0.0)
            nd = v3_madd(d, rawn, -2.0 * v3_dot(d, rawn));
        else
            nd = v3_madd(nd, rawn, -2.0 * m);
    }
    RtTRay nr = *ray;
    nr.r.o = ipoint;
    nr.path = path_to(t, ray, ipoint);
    nr.r.d = v3_norm(nd);
    nr.kind = RT_KIND_REFLECT;
    nr.hist |= RT_HIST_REFLECTED;
    nr.alpha_bg = 0;
    t->reflected_rays++;
    RtSample s;
    rt_trace_ray(t, &nr, weight, false, &s);
    *out = (f && f->irid_amount > 0.0) ? irid(t->c, f, nr.r.d, ray->r.d, n, ipoint, s.c) : s.c;
}

/* ComputeRefraction + TraceRefractionRay. Returns true on total internal reflection (then out
 * holds the reflected colour). */
static bool refract(RtThread *t, RtTRay *ray, const RgFinish *f, const void *id, const RgInterior *in,
                    V3 ipoint, V3 n, V3 rawn, double weight, RtSample *out)
{
    RtTRay nr = *ray;
    nr.kind = RT_KIND_REFRACT;
    nr.hist |= RT_HIST_REFRACTED;
    nr.r.o = ipoint;
    nr.path = path_to(t, ray, ipoint);
    double ior_here = in ? in->ior : 1.0;
    double ratio;
    RtInteriors *s = &nr.ins;
    if (s->n == 0) {
        rt_interiors_push(s, id, in);
        ratio = 1.0 / ior_here;
    } else if (s->id[s->n - 1] == id) {
        s->n--;
        ratio = s->n == 0 ? ior_here : ior_here / (s->in[s->n - 1] ? s->in[s->n - 1]->ior : 1.0);
    } else if (rt_interiors_remove(s, id)) {
        ratio = 1.0;
    } else {
        ratio = (s->in[s->n - 1] ? s->in[s->n - 1]->ior : 1.0) / ior_here;
        rt_interiors_push(s, id, in);
    }
    out->c = rgb1(0);
    out->t = 0.0;
    if (fabs(ratio - 1.0) < RT_EPS) {
        nr.r.d = ray->r.d;
        t->refracted_rays++;
        rt_trace_ray(t, &nr, weight, true, out);
        return false;
    }
    double cn = v3_dot(ray->r.d, n);
    V3 ln;
    if (cn <= 0.0) {
        ln = n;
        cn = -cn;
    } else
        ln = v3_neg(n);
    double k = 1.0 + ratio * ratio * (cn * cn - 1.0);
    if (k < 0.0) {
        if (t->rec)
            rt_rec_next_is_tir(t->rec);
        rt_reflect(t, ray, f, ipoint, n, rawn, weight, &out->c);
        return true;
    }
    k = ratio * cn - sqrt(k);
    nr.r.d = v3_norm(v3_add(v3_scale(ray->r.d, ratio), v3_scale(ln, k)));
    t->refracted_rays++;
    rt_trace_ray(t, &nr, weight, false, out);
    return false;
}

/* ---- the lighted texture ---------------------------------------------------------------------- */

/* POV's ComputeRelativeIOR: n(object)/n(outside) as seen by this ray. */
static double relative_ior(const RtInteriors *s, const void *id, const RgInterior *in)
{
    double ior = in ? in->ior : 1.0;
    if (s->n == 0)
        return ior;
    if (rt_interiors_has(s, id)) {
        if (s->n == 1)
            return 1.0 / ior;
        return (s->in[s->n - 1] ? s->in[s->n - 1]->ior : 1.0) / ior;
    }
    return ior / (s->in[s->n - 1] ? s->in[s->n - 1]->ior : 1.0);
}

/* Distance fade of light travelling depth inside an interior (POV's fade_distance/fade_power). */
static RtRGB fade(const RgInterior *in, double depth, int need_power)
{
    RtRGB a = rgb1(1.0);
    if (!in || !(fabs(in->fade_distance) > RT_EPS))
        return a;
    if (need_power && !(in->fade_power > 0.0))
        return a;
    RtRGB fc = rgb_of(in->fade_color);
    if (in->fade_power >= 1000) {
        double d = depth / in->fade_distance;
        return rgb(exp(-(1.0 - fc.r) * d), exp(-(1.0 - fc.g) * d), exp(-(1.0 - fc.b) * d));
    }
    double k = 1.0 + pow(depth / in->fade_distance, in->fade_power);
    return rgb(fc.r + (1.0 - fc.r) / k, fc.g + (1.0 - fc.g) / k, fc.b + (1.0 - fc.b) / k);
}

typedef struct LayerRefl { double weight; RtRGB reflec; double reflex; const RgFinish *f; } LayerRefl;

/* texture_map / texture list: the one or two textures at p and their weights (POV's
 * Determine_Textures for a pattern texture). Returns how many. */
static int tmap_pick(const RgTexture *tex, const RtHit *hit, V3 p, V3 n, V3 dir, double fp,
                     const RgTexture **a, const RgTexture **b, double *wa, double *wb)
{
    const RtTextureMap *m = tex->tmap;
    V3 q = m->xf ? xf_inv_point(m->xf, p) : p;
    RtPatCtx pc = {1, n, p, 1, dir, hit, fp, NULL, 0};
    double v = rt_pattern_eval_ctx(&m->pat, q, &pc);
    if (rt_pattern_discrete_count(m->pat.kind) > 0) {
        int i = (int)v;
        i = i < 0 ? 0 : i >= m->n ? m->n - 1 : i;
        *a = m->tex[i];
        return 1;
    }
    int ip, in;
    rt_blend_search(m->value, m->n, sizeof(double), v, &ip, &in, wa, wb);
    if (ip == in) {
        *a = m->tex[in];
        return 1;
    }
    *a = m->tex[ip];
    *b = m->tex[in];
    return 2;
}

void rt_shade(RtThread *t, RtTRay *ray, const RtHit *hit, const RgTexture *tex, V3 rawn,
              double weight, RtSample *out)
{
    if (tex && tex->tmap) {
        const RgTexture *ta, *tb;
        double wa = 1, wb = 0;
        double fp = t->c->opt->texture_filter ? footprint(t->c, ray, hit->t) : 0.0;
        if (tmap_pick(tex, hit, hit->p, rawn, ray->r.d, fp, &ta, &tb, &wa, &wb) == 1) {
            rt_shade(t, ray, hit, ta, rawn, weight, out);
            return;
        }
        RtSample sa = {rgb1(0), 0}, sb = {rgb1(0), 0};
        if (t->rec)
            rt_rec_texmap(t->rec, wa, wb);
        rt_shade(t, ray, hit, ta, rawn, weight * wa, &sa);
        rt_shade(t, ray, hit, tb, rawn, weight * wb, &sb);
        out->c = rgb_add(out->c, rgb_add(rgb_scale(sa.c, wa), rgb_scale(sb.c, wb)));
        out->t += wa * sa.t + wb * sb.t;
        return;
    }
    const RtCtx *c = t->c;
    const RgObject *o = hit->obj;
    const void *id;
    const RgInterior *in;
    rt_interiors_for(o, &id, &in);
    double rel_ior = relative_ior(&ray->ins, id, in);
    LightSlot slots[RT_LIGHT_CACHE];
    int nl = c->scene->nlights < RT_LIGHT_CACHE ? c->scene->nlights : RT_LIGHT_CACHE;
    for (int i = 0; i < nl; i++)
        slots[i].ray_done = slots[i].shadow_done = 0;

    LayerRefl lr[RT_MAX_LAYERS];
    int nlayers = 0;
    RtRGB res = rgb1(0), fil = rgb1(1.0);
    double trans = 1.0, res_t = 0.0;
    bool one_found = false;
    V3 top_n = rawn;
    bool lit = c->scene->nlights > 0;
    double fp = c->opt->texture_filter ? footprint(c, ray, hit->t) : 0.0;
    if (t->rec && fp > 0.0)
        rt_rec_footprint(t->rec, fp);

    for (const RgTexture *ly = tex; ly && trans > c->adc_bailout && nlayers < RT_MAX_LAYERS;
         ly = ly->next_layer) {
        V3 n = rawn;
        if (ly->normal && ly->normal->pattern) {     /* POV's Perturb_Normal, per layer */
            RtPatCtx nctx = {1, rawn, hit->p, 1, ray->r.d, hit, fp, NULL, 0};
            n = rt_normal_perturb(ly->normal, hit->p, rawn, &nctx);
        }
        if (nlayers == 0)
            top_n = n;
        const RgFinish *f = ly->finish;
        double new_w = weight * trans;
        RgColor pc;
        RtPigCtx pctx = {n, ray->r.d, hit, fp};
        bool found = rt_pigment(ly->pigment, hit->p, &pctx, &pc);
        one_found = one_found || found;
        RtRGB pig = rgb_of(pc);
        if (t->rec)
            rt_rec_pigment(t->rec, nlayers + 1, pc, n);

        LayerRefl *L = &lr[nlayers++];
        L->f = f;
        L->weight = new_w;
        L->reflex = f->reflection_exponent != 0.0 ? 1.0 / f->reflection_exponent : 1.0;
        double cos_in = -v3_dot(ray->r.d, n);
        L->reflec = reflectivity(f, &L->weight, cos_in, rel_ior);
        L->reflec = metallic(L->reflec, f->reflection_metallic, pig, cos_in);

        double att = c->legacy ? 1.0 - (pc.f * rgb_max(pig) + pc.t) : 1.0 - pc.f - pc.t;
        RtRGB tmp = rgb_scale(rgb_mul(rgb_mul(pig, rgb_of(f->ambient)), c->ambient_light), att);
        if (t->rec) {
            rt_rec_term(t->rec, RT_T_AMBIENT, nlayers, 0,
                        rgb_scale(rgb_mul(rgb_of(f->ambient), c->ambient_light), att), rgb_mul(tmp, fil));
            if (!rgb_is_zero(rgb_of(f->emission)))
                rt_rec_term(t->rec, RT_T_EMISSION, nlayers, 0, rgb_scale(rgb_of(f->emission), att),
                            rgb_mul(rgb_scale(rgb_mul(pig, rgb_of(f->emission)), att), fil));
        }
        tmp = rgb_add(tmp, rgb_scale(rgb_mul(pig, rgb_of(f->emission)), att));
        if (lit && (f->diffuse != 0.0 || f->diffuse_back != 0.0 || f->specular != 0.0 || f->phong != 0.0)) {
            Fin fd;
            fin_setup(&fd, f, c->legacy);
            tmp = rgb_add(tmp, lights_on_layer(t, ray, hit, &fd, n, pig, att, slots, nlayers, fil));
        }
        res = rgb_add(res, rgb_mul(tmp, fil));

        if (found) {
            fil = rgb_mul(fil, rgb_add(rgb_scale(pig, pc.f), rgb1(pc.t)));
            if (f->conserve_energy) {
                RtRGB k = rgb_sub(rgb1(1.0), L->reflec);
                fil = rgb_mul(fil, rgb(d_min(k.r, 1.0), d_min(k.g, 1.0), d_min(k.b, 1.0)));
            }
        }
        trans = d_min(1.0, fabs(rgb_grey(fil)));
    }

    bool tir = false;
    if (c->want_refraction && trans > c->adc_bailout) {
        double w1 = rgb_max_abs(fil);
        RtSample rs;
        tir = refract(t, ray, tex->finish, id, in, hit->p, top_n, rawn, weight * w1, &rs);
        RtRGB attc = rgb1(1.0);
        if (rt_interiors_has(&ray->ins, id))
            attc = fade(in, hit->t, 0);
        if (tir)
            res = rgb_add(res, rgb_mul(attc, rs.c));
        else if (one_found) {
            res = rgb_add(res, rgb_mul(rgb_mul(attc, rs.c), fil));
            res_t = rgb_grey(attc) * rs.t * trans;
        } else {
            res = rgb_add(res, rgb_mul(attc, rs.c));
            res_t = rgb_grey(attc) * rs.t;
        }
        if (t->rec) {
            RtRGB w = (tir || !one_found) ? attc : rgb_mul(attc, fil);
            rt_rec_term(t->rec, tir ? RT_T_TIR : RT_T_TRANSMISSION, 0, 0, w, rgb_mul(w, rs.c));
        }
    }

    if (c->want_reflection && !tir) {
        /* with total internal reflection the reflection already came back through the
         * refraction path (all layers share the unperturbed normal here) */
        for (int i = 0; i < nlayers; i++) {
            if (rgb_is_zero(lr[i].reflec))
                continue;
            RtRGB rc;
            rt_reflect(t, ray, lr[i].f, hit->p, top_n, rawn, lr[i].weight, &rc);
            if (lr[i].reflex != 1.0)
                rc = rgb(pow(rc.r, lr[i].reflex), pow(rc.g, lr[i].reflex), pow(rc.b, lr[i].reflex));
            res = rgb_add(res, rgb_mul(lr[i].reflec, rc));
            if (t->rec)
                rt_rec_term(t->rec, RT_T_REFLECTION, i + 1, 0, lr[i].reflec, rgb_mul(lr[i].reflec, rc));
        }
    }
    out->c = rgb_add(out->c, res);
    out->t += res_t;
}

/* ComputeShadowTexture: how much of the light one transparent texture lets through. */
RtRGB rt_shadow_texture(const RgTexture *tex, const RgInterior *in, const void *in_id,
                        const RtInteriors *ray_ins, V3 ipoint, V3 rawn, V3 dir, double depth,
                        const RtHit *hit)
{
    if (tex && tex->tmap) {
        const RgTexture *ta, *tb;
        double wa = 1, wb = 0;
        if (tmap_pick(tex, hit, ipoint, rawn, dir, 0.0, &ta, &tb, &wa, &wb) == 1)
            return rt_shadow_texture(ta, in, in_id, ray_ins, ipoint, rawn, dir, depth, hit);
        return rgb_add(rgb_scale(rt_shadow_texture(ta, in, in_id, ray_ins, ipoint, rawn, dir, depth, hit), wa),
                       rgb_scale(rt_shadow_texture(tb, in, in_id, ray_ins, ipoint, rawn, dir, depth, hit), wb));
    }
    RtRGB acc = rgb1(1.0);
    for (const RgTexture *ly = tex; ly; ly = ly->next_layer) {
        RgColor pc;
        RtPigCtx pctx = {rawn, dir, hit, 0};
        if (rt_pigment(ly->pigment, ipoint, &pctx, &pc))
            acc = rgb_mul(acc, rgb_add(rgb_scale(rgb_of(pc), pc.f), rgb1(pc.t)));
        if (in && in->caustics != 0.0) {
            /* POV's fake caustics: the parsed value times 45 as an exponent.
             * changed 2026-12-20 (H44): with the layer's perturbed normal, as POV-Ray's
             * ComputeShadowTexture does (it was the raw normal: interior/caustic2.pov) */
            V3 ln = rawn;
            if (ly->normal && ly->normal->pattern) {
                RtPatCtx nctx = {1, rawn, ipoint, 1, dir, hit, 0.0, NULL, 0};
                ln = rt_normal_perturb(ly->normal, ipoint, rawn, &nctx);
            }
            double k = 1.0 + pow(fabs(v3_dot(ln, dir)), in->caustics * 45.0);
            acc = rgb_scale(acc, k);
        }
    }
    if (rt_interiors_has(ray_ins, in_id))
        acc = rgb_mul(acc, fade(in, depth, 1));
    return acc;
}
