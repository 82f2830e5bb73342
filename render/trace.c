/* trace.c — the recursive ray: trace levels, adc_bailout, nearest hit, texture choice, background, interiors. */
#include "render/trace.h"
#include "render/raytree.h"
#include "render/tolerance.h"
#include "render/fog.h"
#include "render/rainbow.h"

/* ---- interiors a ray is in ------------------------------------------------------------------- */

/* The identity and parameters of an object's interior; objects without one share POV's default
 * (ior 1, no fade) but are still told apart by the object itself. */
void rt_interiors_for(const RgObject *o, const void **id, const RgInterior **in)
{
    *in = o->interior;
    *id = o->interior ? (const void *)o->interior : (const void *)o;
}

bool rt_interiors_has(const RtInteriors *s, const void *id)
{
    for (int i = 0; i < s->n; i++)
        if (s->id[i] == id)
            return true;
    return false;
}

bool rt_interiors_remove(RtInteriors *s, const void *id)
{
    for (int i = s->n - 1; i >= 0; i--) {
        if (s->id[i] == id) {
            for (int j = i; j + 1 < s->n; j++) {
                s->id[j] = s->id[j + 1];
                s->in[j] = s->in[j + 1];
            }
            s->n--;
            return true;
        }
    }
    return false;
}

void rt_interiors_push(RtInteriors *s, const void *id, const RgInterior *in)
{
    if (s->n < RT_MAX_INTERIORS) {
        s->id[s->n] = id;
        s->in[s->n] = in;
        s->n++;
    }
}

/* The camera may start inside objects (POV's InitRayContainerState): those interiors are where
 * every primary ray begins. */
void rt_trace_init_interiors(RtCtx *c)
{
    c->ncam_interiors = 0;
    const RgScene *s = c->scene;
    for (int i = 0; i < s->nobjects && c->ncam_interiors < RT_MAX_INTERIORS; i++) {
        const RgObject *o = s->objects[i];
        /* added 2026-12-20 (H31): with fog, objects without an interior count too (POV-Ray
         * gives every object one): the fog's hollow rule needs to know the camera is in them */
        if (!o->interior && s->nfogs == 0 && s->nrainbows == 0)    /* rainbows too (H44) */
            continue;
        if (rt_inside(o, s->camera.location)) {
            rt_interiors_for(o, &c->cam_interior_ids[c->ncam_interiors],
                             &c->cam_interiors[c->ncam_interiors]);
            c->ncam_interiors++;
        }
    }
}

/* ---- background ------------------------------------------------------------------------------- */

static void sky(const RtCtx *c, const RtTRay *ray, RtSample *out)
{
    RgColor bg = c->scene->background;
    if (c->legacy) {
        if (ray->alpha_bg) {
            out->c = rgb1(0);
            out->t = 1.0;
        } else {
            out->c = rgb_of(bg);
            out->t = bg.t;
            if (c->scene->nsky > 0) {
                /* sky_sphere, pre-3.7 rules: the pigments (last first) attenuate each other
                 * through the product of their colours, then filter the background */
                const RgScene *s = c->scene;
                V3 d = s->sky_xf ? xf_inv_point(s->sky_xf, ray->r.d) : ray->r.d;
                RtRGB col = rgb1(0), fc = rgb1(1.0);
                double ff = 1.0, ft = 1.0, tr = 1.0;
                for (int i = s->nsky - 1; i >= 0; i--) {
                    RgColor pc;
                    rt_pigment(s->sky[i], d, NULL, &pc);
                    col = rgb_add(col, rgb_scale(rgb_of(pc), tr * (1.0 - pc.f - pc.t)));
                    fc = rgb_mul(fc, rgb_of(pc));
                    ff *= pc.f;
                    ft *= pc.t;
                    tr = fabs(ff) + fabs(ft);
                }
                col = rgb_mul(col, rgb_of(s->sky_emission));
                out->c = rgb_add(col, rgb_mul(rgb_of(bg), rgb_add(rgb_scale(fc, ff), rgb1(ft))));
                out->t = bg.t * ft;
            }
        }
        return;
    }
    if (!ray->alpha_bg)
        bg.f = bg.t = 0.0;
    double att = 1.0 - bg.f - bg.t;
    if (c->scene->nsky > 0) {
        /* sky_sphere (POV-Ray 3.7): its pigments from the last to the first as filtering
         * layers at the ray direction, then the background as one more layer */
        const RgScene *s = c->scene;
        V3 d = s->sky_xf ? xf_inv_point(s->sky_xf, ray->r.d) : ray->r.d;
        RtRGB col = rgb1(0), fil = rgb1(1.0), em = rgb_of(s->sky_emission);
        for (int i = s->nsky - 1; i >= 0; i--) {
            RgColor pc;
            rt_pigment(s->sky[i], d, NULL, &pc);
            double a = 1.0 - pc.f - pc.t;
            col = rgb_add(col, rgb_mul(rgb_mul(rgb_scale(rgb_of(pc), a), fil), em));
            fil = rgb_mul(fil, rgb_add(rgb_scale(rgb_of(pc), pc.f), rgb1(pc.t)));
        }
        out->c = rgb_add(col, rgb_mul(rgb_scale(rgb_of(bg), att), fil));
        fil = rgb_mul(fil, rgb_add(rgb_scale(rgb_of(bg), bg.f), rgb1(bg.t)));
        out->t = d_min(1.0, fabs(rgb_grey(fil)));
        return;
    }
    out->c = rgb_scale(rgb_of(bg), att);
    out->t = d_min(1.0, fabs(rgb_grey(rgb_add(rgb_scale(rgb_of(bg), bg.f), rgb1(bg.t)))));
}

/* ---- the ray ----------------------------------------------------------------------------------- */

static void texture_colour(RtThread *t, RtTRay *ray, const RtHit *h, double weight, RtSample *out)
{
    const RgObject *o = h->obj;
    V3 rawn = h->n;
    double nd = v3_dot(rawn, ray->r.d);
    if (nd > 0.0)
        rawn = v3_neg(rawn);
    const RgTexture *tex = (nd > 0.0 && o->interior_tex) ? o->interior_tex : o->tex;
    if (t->rec) {
        rt_rec_hit(t->rec, h, rawn, nd > 0.0, nd > 0.0 && o->interior_tex);
        if (!tex)
            rt_rec_term(t->rec, RT_T_NO_TEXTURE, 0, 0, rgb1(0), rgb1(0));
    }
    if (!tex)
        return;
    rt_shade(t, ray, h, tex, rawn, weight, out);
}

/* POV-Ray fogs a ray's light only while the ray is in no solid (non-hollow) object. */
static bool fog_hollow(const RgScene *s, const RtInteriors *ins)
{
    for (int i = 0; i < ins->n; i++)
        if (rg_scene_is_solid(s, ins->id[i]))
            return false;
    return true;
}

static void fog(const RtCtx *c, const RtTRay *ray, double depth, RtSample *out)
{
    const RgScene *s = c->scene;
    if (!fog_hollow(s, &ray->ins))
        return;
    double col[3] = {out->c.r, out->c.g, out->c.b};
    rt_fog_apply(s->fogs, s->nfogs, c->noise_generator, ray->r.o, ray->r.d, depth, 0, col, &out->t);
    out->c = rgb(col[0], col[1], col[2]);
}

/* added 2026-12-20 (H44): POV-Ray's rainbows, applied before fog on rays in no solid object
 * (render/rainbow.c). */
static void rainbow(const RtCtx *c, const RtTRay *ray, double depth, RtSample *out)
{
    const RgScene *s = c->scene;
    for (int i = 0; i < ray->ins.n; i++)
        if (rg_scene_is_solid(s, ray->ins.id[i]))
            return;
    double col[3] = {out->c.r, out->c.g, out->c.b};
    rt_rainbow_apply(s->rainbows, s->nrainbows, ray->r.d, depth, col, &out->t);
    out->c = rgb(col[0], col[1], col[2]);
}

RtRGB rt_fog_shadow(const RtCtx *c, const RgLight *l, const RtInteriors *ins, V3 o, V3 dir,
                    double len, RtRGB col)
{
    const RgScene *s = c->scene;
    if (s->nfogs == 0 || !l->media_attenuation || !l->media_interaction || !fog_hollow(s, ins))
        return col;
    double v[3] = {col.r, col.g, col.b}, tr = 1.0;
    rt_fog_apply(s->fogs, s->nfogs, c->noise_generator, o, dir, len, 1, v, &tr);
    return rgb(v[0], v[1], v[2]);
}

double rt_trace_ray(RtThread *t, RtTRay *ray, double weight, bool continued, RtSample *out)
{
    const RtCtx *c = t->c;
    out->c = rgb1(0);
    out->t = 0.0;
    if (t->rec)
        rt_rec_ray_begin(t->rec, ray, weight, continued ? t->level : t->level + 1, continued);
    if (t->level >= c->max_level || weight < c->adc_bailout) {
        if (t->rec)
            rt_rec_ray_cut(t->rec, t->level >= c->max_level ? RT_END_MAX_LEVEL : RT_END_ADC);
        return HUGE_VAL;
    }
    unsigned flags = (ray->hist & RT_HIST_REFLECTED) ? RT_RAY_REFLECT : RT_RAY_CAMERA;
    RtHit h;
    bool found = rt_intersect(c->accel, &ray->r, TOL_MIN_ISECT, HUGE_VAL, flags, &h);
    if (!continued)
        t->level++;
    if (found)
        texture_colour(t, ray, &h, weight, out);
    else {
        if (t->rec)
            rt_rec_miss(t->rec);
        sky(c, ray, out);
    }
    if (c->scene->nrainbows > 0)    /* added 2026-12-20 (H44): rainbow, render/rainbow.c */
        rainbow(c, ray, found ? h.t : RT_FOG_MISS_DEPTH, out);
    if (c->scene->nfogs > 0)        /* added 2026-12-20 (H31): fog, render/fog.c */
        fog(c, ray, found ? h.t : RT_FOG_MISS_DEPTH, out);
    if (!continued)
        t->level--;
    if (t->rec)
        rt_rec_ray_end(t->rec, out);
    return found ? h.t : HUGE_VAL;
}

void rt_trace_sample(RtThread *t, double px, double py, RtSample *out)
{
    const RtCtx *c = t->c;
    RtTRay ray;
    if (!rt_camera_ray(&c->scene->camera, c->width, c->height, px, py, &ray.r)) {
        /* added 2026-12-20 (camera types): no ray here (outside the fisheye circle) */
        out->c = rgb1(0.0);
        out->t = 1.0;
        return;
    }
    rt_trace_primary(t, &ray, px, py, 0, out);
}

void rt_trace_primary(RtThread *t, RtTRay *ray, double px, double py, uint64_t salt, RtSample *out)
{
    const RtCtx *c = t->c;
    ray->kind = RT_KIND_PRIMARY;
    ray->hist = 0;
    ray->alpha_bg = c->opt->alpha;
    ray->ins.n = 0;
    ray->path = 0.0;
    for (int i = 0; i < c->ncam_interiors; i++)
        rt_interiors_push(&ray->ins, c->cam_interior_ids[i], c->cam_interiors[i]);
    /* crand draws from a stream that depends only on where the sample is */
    uint64_t key = ((uint64_t)(uint32_t)(int32_t)floor(px * 4096.0) << 32) ^ (uint32_t)(int32_t)floor(py * 4096.0);
    t->rng = rt_hash64(key ^ 0x5bd1e995u ^ salt);
    t->level = 0;
    t->camera_rays++;
    rt_trace_ray(t, ray, 1.0, false, out);
}
