/* texfilter.c — texture filtering helpers: the pixel footprint on the surface, uv derivatives, lookups through img_texture. */
#include "render/texfilter.h"
#include "render/accel.h"
#include "render/image_map.h"

#include <math.h>

bool rt_footprint_axes(const RtPatCtx *ctx, const Xform *xf, V3 *a, V3 *b)
{
    V3 zero = {0, 0, 0};
    *a = *b = zero;
    if (!ctx || !(ctx->footprint > 0) || !ctx->has_normal || !ctx->has_ray)
        return false;
    V3 n = v3_norm(ctx->normal), d = v3_norm(ctx->ray_dir);
    double c = fabs(v3_dot(n, d));
    V3 across = v3_cross(n, d);         /* in the tangent plane, across the view */
    double la = v3_len(across);
    if (!(la > 1e-12)) {                /* looking straight at the surface: any tangent pair */
        V3 t = fabs(n.x) < 0.9 ? v3(1, 0, 0) : v3(0, 1, 0);
        across = v3_norm(v3_cross(n, t));
    } else
        across = v3_scale(across, 1.0 / la);
    V3 along = v3_cross(across, n);     /* the view's projection onto the surface */
    double stretch = c > 1.0 / RT_FOOTPRINT_MAX_STRETCH ? 1.0 / c : RT_FOOTPRINT_MAX_STRETCH;
    *a = v3_scale(across, ctx->footprint);
    *b = v3_scale(along, ctx->footprint * stretch);
    if (xf) {
        *a = xf_inv_dir(xf, *a);
        *b = xf_inv_dir(xf, *b);
    }
    return true;
}

static double fold(double x)
{
    return x - floor(x + 0.5);          /* into [-0.5, 0.5) */
}

/* <du, dv, 0> of the hit's uv across world vector w (central difference). */
static bool hit_uv_step(const RtHit *hit, V3 w, V3 *out)
{
    RtHit h0 = *hit, h1 = *hit;
    double u0, v0, u1, v1;
    h0.p = v3_madd(hit->p, w, -0.5);
    h1.p = v3_madd(hit->p, w, 0.5);
    /* the step in the primitive's own space, for the uv of shapes that have one: through the
     * leaf's own transform (exact for top-level objects; inside a transformed CSG it only sets
     * the filter's width, never where the lookup is) */
    V3 lw = hit->obj && hit->obj->xf ? xf_inv_dir(hit->obj->xf, w) : w;
    h0.lp = v3_madd(hit->lp, lw, -0.5);
    h1.lp = v3_madd(hit->lp, lw, 0.5);
    if (!rt_hit_uv(&h0, &u0, &v0) || !rt_hit_uv(&h1, &u1, &v1))
        return false;
    *out = v3(fold(u1 - u0), fold(v1 - v0), 0.0);
    return true;
}

bool rt_footprint_axes_uv(const RtPatCtx *ctx, const Xform *xf, V3 *a, V3 *b)
{
    V3 wa, wb, zero = {0, 0, 0};
    if (!ctx || !ctx->hit || !rt_footprint_axes(ctx, NULL, &wa, &wb))
        return false;
    if (!hit_uv_step(ctx->hit, wa, a) || !hit_uv_step(ctx->hit, wb, b)) {
        *a = *b = zero;
        return false;
    }
    if (xf) {
        *a = xf_inv_dir(xf, *a);
        *b = xf_inv_dir(xf, *b);
    }
    return true;
}

/* Central difference of the map along half of v either side of p; false when either end has
 * no coordinates. */
static bool diff(RtUvFn uv, const void *self, V3 p, V3 v, bool seams, double *du, double *dv)
{
    double u0, v0, u1, v1;
    if (!uv(self, v3_madd(p, v, -0.5), &u0, &v0) || !uv(self, v3_madd(p, v, 0.5), &u1, &v1))
        return false;
    *du = u1 - u0;
    *dv = v1 - v0;
    if (seams) {
        *du = fold(*du);
        *dv = fold(*dv);
    }
    return true;
}

void rt_uv_derivs(RtUvFn uv, const void *self, V3 p, V3 a, V3 b, bool seams, double d[4])
{
    if (!diff(uv, self, p, a, seams, &d[0], &d[1]) || !diff(uv, self, p, b, seams, &d[2], &d[3]))
        d[0] = d[1] = d[2] = d[3] = 0;
}

int rt_texfilter_lookup(const ImgTexture *tex, int wrap, double u, double v, const double d[4],
                        int nchannels, float *out)
{
    return img_texture(tex, wrap, (float)u, (float)(1.0 - v), (float)d[0], (float)-d[1],
                       (float)d[2], (float)-d[3], nchannels, out);
}
