/* pigment.c — the colour of a pigment at a hit for the tracer: solid colours, patterns through render/pattern.h. */
#include "render/trace.h"
#include "render/pattern.h"

bool rt_pigment(const RgPigment *pg, V3 p, const RtPigCtx *ctx, RgColor *out)
{
    if (!pg) {
        RgColor black = {0, 0, 0, 0, 0};
        *out = black;
        return true;
    }
    switch (pg->kind) {
    case RG_PIG_SOLID:
        *out = pg->color;
        return true;
    case RG_PIG_PATTERN:
    case RG_PIG_IMAGE:
        if (!pg->pattern) {
            *out = pg->color;
            return true;
        }
        if (ctx) {
            RtPatCtx pc = { 0 };
            pc.has_normal = 1;
            pc.normal = ctx->normal;
            pc.ipoint = p;
            pc.has_ray = 1;
            pc.ray_dir = ctx->ray_dir;
            pc.hit = ctx->hit;
            pc.footprint = ctx->footprint;
            pc.pat_xf = NULL;       /* rt_pigment_color_ctx sets it for image maps */
            *out = rt_pigment_color_ctx(pg, p, &pc);
        } else
            *out = rt_pigment_color_ctx(pg, p, NULL);
        return true;
    default:
        *out = pg->color;
        return true;
    }
}

static bool color_transmits(RgColor c)
{
    return c.f != 0.0 || c.t != 0.0;
}

static bool may_transmit(const RgPigment *pg, int depth)
{
    if (!pg)
        return false;
    if (pg->kind == RG_PIG_SOLID || !pg->pattern)
        return color_transmits(pg->color);
    if (pg->kind == RG_PIG_IMAGE)
        return true;        /* image maps: alpha, filter/transmit all or per index */
    if (depth > 32)
        return true;
    const RtPigmentPattern *pp = pg->pattern;
    if (pp->nsub > 0) {
        for (int i = 0; i < pp->nsub; i++)
            if (may_transmit(pp->sub[i], depth + 1))
                return true;
        return false;
    }
    const RtBlendMap *m = pp->cmap.n > 0 ? &pp->cmap : rt_colormap_default((int)pp->pat.kind);
    for (int i = 0; i < m->n; i++)
        if (color_transmits(m->e[i].color))
            return true;
    return false;
}

/* Whether this pigment can ever let light through (filter or transmit anywhere in it). */
bool rt_pigment_may_transmit(const RgPigment *pg)
{
    return may_transmit(pg, 0);
}
