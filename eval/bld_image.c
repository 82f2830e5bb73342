/* bld_image.c — builders for image_map, image_pattern, bump_map and material_map blocks (stub until the images work lands). */
#include "eval/bld.h"

void bld_image_map_pigment(Ev *ev, const Ast *block, RgPigment *p)
{
    (void)p;
    ev_error(ev, block->span, "image_map is not supported yet");
}

void bld_image_pattern(Ev *ev, const Ast *block, RtPattern *pat)
{
    (void)pat;
    ev_error(ev, block->span, "image_pattern is not supported yet");
}

void bld_bump_map(Ev *ev, const Ast *block, RtNormalPattern *np)
{
    (void)np;
    ev_error(ev, block->span, "bump_map is not supported yet");
}

void bld_material_map(Ev *ev, const Ast *block, RgTexture *t)
{
    (void)t;
    ev_error(ev, block->span, "material_map is not supported yet");
}
