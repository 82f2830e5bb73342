/* image_map.c — image-based pigments, patterns and bump maps (stub until the images work lands). */
#include "render/image_map.h"

RgColor rt_image_map_color(const RtImageMap *m, V3 p, const RtPatCtx *ctx)
{
    (void)m; (void)p; (void)ctx;
    RgColor c = {0, 0, 0, 0, 0};
    return c;
}

double rt_image_map_value(const RtImageMap *m, V3 p, const RtPatCtx *ctx)
{
    (void)m; (void)p; (void)ctx;
    return 0;
}

V3 rt_bump_map_perturb(const RgNormal *nrm, V3 world_point, V3 n, const RtPatCtx *ctx)
{
    (void)nrm; (void)world_point; (void)ctx;
    return n;
}

bool rt_hit_uv(const void *hit, double *u, double *v)
{
    (void)hit;
    *u = *v = 0;
    return false;
}
