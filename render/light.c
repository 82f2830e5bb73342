/* light.c — light sources: point, spot, parallel, distance fade, and shadow rays through transparent objects (area lights: area_light.c). */
#include "render/trace.h"
#include "render/raytree.h"
#include "render/tolerance.h"
#include "render/area_light.h"

/* POV-Ray's spotlight edge: 0 below low, 1 from high on, a smooth cubic in between. */
static double cubic_step(double low, double high, double pos)
{
    if (pos < low)
        return 0.0;
    if (pos >= high)
        return 1.0;
    pos = (pos - low) / (high - low);
    return (3.0 - 2.0 * pos) * pos * pos;
}

/* The light's axis (POV's Direction: from the light toward point_at, unit) and the cosines of
 * the spotlight's radius and falloff angles (given in degrees). */
void rt_light_pre(const RgLight *l, RtLightPre *pre)
{
    pre->axis = v3_norm(v3_sub(l->point_at, l->pos));
    pre->cos_radius = cos(l->radius * (M_PI / 180.0));
    pre->cos_falloff = cos(l->falloff * (M_PI / 180.0));
}

/* Angular and distance attenuation (POV-Ray 3.7's Attenuate_Light). dir points from the surface
 * to the light; dist is the (positive) distance along it. Angles are the degrees as written:
 * the cone test compares cosines, tightness is an exponent on the cosine. */
static inline __attribute__((always_inline)) double
attenuate(const RgLight *l, const RtLightPre *pre, V3 dir, double dist)
{
    double att = 1.0;
    if (l->kind == RG_LIGHT_SPOT) {
        double cost = v3_dot(dir, pre->axis);
        if (dist > 0.0)
            cost = -cost;
        if (!(cost > 0.0))
            return 0.0;
        att = pow(cost, l->tightness);
        if (pre->cos_radius > 0.0 && cost < pre->cos_radius)
            att *= cubic_step(pre->cos_falloff, pre->cos_radius, cost);
    }
    if (att > 0.0 && l->fade_power > 0.0) {
        if (fabs(l->fade_distance) >= RT_EPS)
            att *= 2.0 / (1.0 + pow(dist / l->fade_distance, l->fade_power));
        else
            att *= pow(dist, -l->fade_power);
    }
    return att;
}

double rt_light_attenuate(const RgLight *l, const RtLightPre *pre, V3 dir, double dist)
{
    return attenuate(l, pre, dir, dist);
}

RtRGB rt_light_ray(const RgLight *l, const RtLightPre *pre, V3 p, V3 *dir, double *dist)
{
    V3 d = v3_sub(l->pos, p);
    double len = v3_len(d);
    if (len > 0)
        d = v3_scale(d, 1.0 / len);
    if (l->kind == RG_LIGHT_PARALLEL) {
        /* parallel light: every ray comes along the light's axis; the distance is the one to
         * the plane through the light perpendicular to it */
        V3 ax = pre->axis;
        len *= -v3_dot(ax, d);
        d = v3_neg(ax);
    }
    *dir = d;
    *dist = len;
    return rgb_scale(rgb_of(l->color), attenuate(l, pre, d, len));
}

static bool texture_opaque(const RgTexture *tx)
{
    for (; tx; tx = tx->next_layer)
        if (tx->tmap || rt_pigment_may_transmit(tx->pigment))   /* texture maps: not known */
            return false;
    return true;
}

/* POV's OPAQUE_FLAG: no layer of either texture lets light through. */
bool rt_object_opaque(const RgObject *o)
{
    if (!o->tex)
        return true;
    return texture_opaque(o->tex) && texture_opaque(o->interior_tex);
}

/* Shadow test toward the light (TraceShadowRay + TracePointLightShadowRay + ComputeShadowColour):
 * the ray stops at the first opaque object; transparent ones filter the light by their pigments'
 * filter/transmit colours and the distance fade of interiors the ray leaves, and the ray goes on
 * from each such hit. The shadow ray keeps track of interiors from the eye ray's. */
RtRGB rt_shadow(RtThread *t, const RgLight *l, const RtTRay *eye, V3 p, V3 dir, double dist, RtRGB col)
{
    const RtCtx *c = t->c;
    if (t->rec)
        rt_rec_shadow_begin(t->rec, (int)(l - c->scene->lights), p, dir, dist, col, t->level);
    if (t->level > c->max_level) {
        if (t->rec)
            rt_rec_shadow_end(t->rec, RT_END_MAX_LEVEL, NULL, 0.0, rgb1(0));
        return rgb1(0);
    }
    t->shadow_rays++;
    RtRay r = {p, dir};
    double depth = dist;
    if (c->all_opaque) {
        /* the loop below would stop at the nearest hit, which is opaque: any hit will do */
        if (depth - RT_SHADOW_TOL > RT_SHADOW_TOL &&
            rt_occluded(c->accel, &r, RT_SHADOW_TOL, depth - RT_SHADOW_TOL, RT_RAY_SHADOW)) {
            if (t->rec) {
                /* the ray tree names the nearest blocker (the render needs none) */
                RtHit h;
                bool f = rt_intersect(c->accel, &r, RT_SHADOW_TOL, depth - RT_SHADOW_TOL, RT_RAY_SHADOW, &h);
                rt_rec_shadow_end(t->rec, RT_END_BLOCKED, f ? h.obj : NULL, f ? h.t : 0.0, rgb1(0));
            }
            return rgb1(0);
        }
        col = rt_fog_shadow(c, l, &eye->ins, p, dir, dist, col);   /* media_attenuation lights */
        if (t->rec)
            rt_rec_shadow_end(t->rec, RT_END_LIGHT_CLEAR, NULL, 0.0, col);
        return col;
    }
    RtInteriors ins = eye->ins;
    int filtered = 0;
    for (;;) {
        RtHit h;
        if (!(depth - RT_SHADOW_TOL > RT_SHADOW_TOL))
            break;
        if (!rt_intersect(c->accel, &r, RT_SHADOW_TOL, depth - RT_SHADOW_TOL, RT_RAY_SHADOW, &h))
            break;
        const RgObject *o = h.obj;
        if (rt_object_opaque(o)) {
            if (t->rec)
                rt_rec_shadow_end(t->rec, RT_END_BLOCKED, o, dist - depth + h.t, rgb1(0));
            return rgb1(0);
        }
        V3 rawn = h.n;
        double nd = v3_dot(rawn, dir);
        if (nd > 0.0)
            rawn = v3_neg(rawn);
        const RgTexture *tex = (nd > 0.0 && o->interior_tex) ? o->interior_tex : o->tex;
        if (tex) {
            const void *id;
            const RgInterior *in;
            rt_interiors_for(o, &id, &in);
            RtRGB filt = rt_shadow_texture(tex, in, id, &ins, h.p, rawn, dir, h.t, &h);
            if (t->rec)
                rt_rec_shadow_filter(t->rec, o, dist - depth + h.t, filt);
            filtered = 1;
            if (rgb_avg_abs(filt) < c->adc_bailout) {
                if (t->rec)
                    rt_rec_shadow_end(t->rec, RT_END_BLOCKED, NULL, 0.0, rgb1(0));
                return rgb1(0);
            }
            col = rgb_mul(col, filt);
            col = rt_fog_shadow(c, l, &ins, r.o, dir, h.t, col);
            /* entering or leaving this object's interior */
            if (ins.n == 0 || !rt_interiors_remove(&ins, id))
                rt_interiors_push(&ins, id, in);
        }
        if (rgb_near_zero(col, RT_EPS)) {
            if (t->rec)
                rt_rec_shadow_end(t->rec, RT_END_BLOCKED, NULL, 0.0, rgb1(0));
            return rgb1(0);
        }
        depth -= h.t;
        r.o = h.p;
    }
    if (depth > RT_SHADOW_TOL)
        col = rt_fog_shadow(c, l, &ins, r.o, dir, depth, col);
    if (t->rec)
        rt_rec_shadow_end(t->rec, filtered ? RT_END_LIGHT_FILTERED : RT_END_LIGHT_CLEAR, NULL, 0.0, col);
    return col;
}
