/* scene_check.c — warnings about a finished scene that only the render side can judge: interiors that never act, objects out of reach. */
#include <stdio.h>
#include <string.h>
#include "render/scene_check.h"
#include "render/accel.h"
#include "render/tolerance.h"
#include "render/trace.h"


/* What can make use of interior `in` under o: light passing through some primitive carrying
 * it (ior, fade), or a fresnel reflection on one (ior alone). Texture maps count as both. */
typedef struct Use { int transmit, fresnel; } Use;

static int tex_fresnel(const RgTexture *t)
{
    for (; t; t = t->next_layer)
        if (t->tmap || (t->finish && t->finish->reflection_fresnel))
            return 1;
    return 0;
}

static void interior_use(const RgObject *o, const RgInterior *in, Use *u, int depth)
{
    if (depth > 200) {
        u->transmit = u->fresnel = 1;
        return;
    }
    if (o->nkids == 0) {
        if (o->interior != in)
            return;
        if (!rt_object_opaque(o))
            u->transmit = 1;
        if (tex_fresnel(o->tex) || tex_fresnel(o->interior_tex))
            u->fresnel = 1;
        return;
    }
    for (int i = 0; i < o->nkids; i++)
        interior_use(o->kids[i], in, u, depth + 1);
}

/* The interior is warned about where it first appears going down the tree (the object the
 * scene gave it to; its children inherited it). */
static int check_interiors(const RgObject *o, const RgInterior *parent, RtCheckWarn warn, void *ctx,
                           int depth)
{
    int n = 0;
    if (depth > 200)
        return 0;
    const RgInterior *in = o->interior;
    if (in && in != parent && (in->ior != 1.0 || in->fade_distance != 0.0)) {
        Use u = {0, 0};
        interior_use(o, in, &u, 0);
        int ior_idle = in->ior != 1.0 && !u.transmit && !u.fresnel;
        int fade_idle = in->fade_distance != 0.0 && !u.transmit;
        if (ior_idle || fade_idle) {
            char what[96] = "", msg[320];
            if (ior_idle)
                snprintf(what, sizeof what, "ior %g", in->ior);
            if (fade_idle)
                snprintf(what + strlen(what), sizeof what - strlen(what), "%sfade_distance %g",
                         what[0] ? " and " : "", in->fade_distance);
            snprintf(msg, sizeof msg,
                     "interior %s %s no effect: no pigment of this %s filters or transmits light "
                     "(give it rgbf or rgbt)", what, ior_idle && fade_idle ? "have" : "has",
                     rg_kind_name(o->kind));
            warn(ctx, o->span, msg);
            n++;
        }
    }
    for (int i = 0; i < o->nkids; i++)
        n += check_interiors(o->kids[i], in, warn, ctx, depth + 1);
    return n;
}

/* Distance from p to the box [lo, hi] (0 inside). */
static double box_distance(V3 p, V3 lo, V3 hi)
{
    double dx = p.x < lo.x ? lo.x - p.x : p.x > hi.x ? p.x - hi.x : 0.0;
    double dy = p.y < lo.y ? lo.y - p.y : p.y > hi.y ? p.y - hi.y : 0.0;
    double dz = p.z < lo.z ? lo.z - p.z : p.z > hi.z ? p.z - hi.z : 0.0;
    return sqrt(dx * dx + dy * dy + dz * dz);
}

/* Distance from the camera to o (world space), or -1 when it is not known. */
static double camera_distance(const RgObject *o, V3 cam)
{
    V3 lo, hi;
    if (rt_object_bounds(o, &lo, &hi)) {
        if (!isfinite(lo.x) || !isfinite(lo.y) || !isfinite(lo.z) || !isfinite(hi.x) ||
            !isfinite(hi.y) || !isfinite(hi.z))
            return -1.0;
        return box_distance(cam, lo, hi);
    }
    if (o->kind == RG_PLANE && !(o->flags & RG_INVERSE) && o->nclip == 0) {
        V3 n = o->u.plane.normal, p0 = v3_scale(n, o->u.plane.dist);
        if (o->xf) {
            p0 = xf_point(o->xf, p0);
            n = xf_normal(o->xf, n);
        }
        double len = v3_len(n);
        if (!(len > 0.0))
            return -1.0;
        return fabs(v3_dot(v3_sub(cam, p0), n)) / len;
    }
    return -1.0;
}

static int check_distance(const RgObject *o, V3 cam, RtCheckWarn warn, void *ctx)
{
    double d = camera_distance(o, cam);
    if (d > TOL_MAX_DIST) {
        char msg[320];
        snprintf(msg, sizeof msg,
                 "this %s lies entirely more than 1e7 units from the camera (%.3g): hits that far "
                 "are dropped (POV-Ray's limit), so camera rays never reach it", rg_kind_name(o->kind), d);
        warn(ctx, o->span, msg);
        return 1;
    }
    /* the parts of a plain union are looked at one by one */
    int n = 0;
    if (d >= 0.0 && o->kind == RG_UNION && !o->xf && o->nclip == 0)
        for (int i = 0; i < o->nkids; i++)
            n += check_distance(o->kids[i], cam, warn, ctx);
    return n;
}

int rt_scene_check(const RgScene *s, RtCheckWarn warn, void *ctx)
{
    int n = 0;
    for (int i = 0; i < s->nobjects; i++) {
        n += check_interiors(s->objects[i], NULL, warn, ctx, 0);
        n += check_distance(s->objects[i], s->camera.location, warn, ctx);
    }
    return n;
}
