/* bld_rainbow.c — the rainbow builder: rainbow { } blocks (top level and #declare'd) into the scene's RgRainbow list, POV-Ray 3.7's Parse_Rainbow rules. */
#include <math.h>
#include <string.h>
#include "eval/bld.h"
#include "render/rainbow.h"

#define RB_EPS 1.0e-10

/* Create_Rainbow's values. arc_angle and falloff_angle are kept as POV keeps them: a given
 * one is stored halved in radians, the defaults are a bare 180 (more than any arc). */
static void rainbow_defaults(struct RgRainbow *r)
{
    memset(r, 0, sizeof *r);
    r->distance = RT_RAINBOW_DEFAULT_DISTANCE;
    r->arc_angle = 180.0;
    r->falloff_angle = 180.0;
    r->right = v3(1, 0, 0);
    r->up = v3(0, 1, 0);
}

/* arc_angle / falloff_angle: 0 to 360 degrees, stored as half the angle in radians */
static double half_angle(Ev *ev, EvCursor *c, const char *what)
{
    double a = ev_next_float(ev, c);
    if (a < 0.0 || a > 360.0)
        ev_error(ev, c->last, "rainbow %s %g is out of range: use 0 to 360 degrees", what, a);
    return a * M_PI / 360.0;
}

/* The rainbow's colour_map, read by the pigment builder's color_map item. */
static RtBlendMap color_map(Ev *ev, EvCursor *c, const Ast *it)
{
    RgPigment *p = bld_alloc(ev, sizeof *p);
    memset(p, 0, sizeof *p);
    p->kind = RG_PIG_SOLID;
    int owned = 0;
    if (!bld_pigment_pattern_item(ev, c, it, p, &owned) || p->kind != RG_PIG_PATTERN)
        bld_unexpected(ev, it, "rainbow");
    return ((const RtPigmentPattern *)p->pattern)->cmap;
}

/* Parse_Rainbow's end: the falloff band, the checks, the orthonormal frame, and angle and
 * width moved to radians (angle to the band's inner edge). POV-Ray 3.7 runs this again on
 * a copied rainbow identifier, whose angle and width are already converted. */
static void rainbow_finish(Ev *ev, Span at, struct RgRainbow *r, int arc_given, int falloff_given)
{
    if (arc_given && !falloff_given)
        r->falloff_angle = r->arc_angle;
    if (r->arc_angle < r->falloff_angle)
        ev_error(ev, at, "rainbow arc_angle %g is smaller than its falloff_angle %g",
                 r->arc_angle * 360.0 / M_PI, r->falloff_angle * 360.0 / M_PI);
    r->falloff_width = r->arc_angle - r->falloff_angle;
    if (fabs(v3_dot(r->antisolar, r->antisolar)) < RB_EPS)
        ev_error(ev, at, "rainbow direction is <0, 0, 0>: it must point at the rainbow's centre");
    if (fabs(v3_dot(r->up, r->up)) < RB_EPS)
        ev_error(ev, at, "rainbow up vector is <0, 0, 0>: it must have a direction");
    r->antisolar = v3_scale(r->antisolar, 1.0 / v3_len(r->antisolar));
    r->up = v3_scale(r->up, 1.0 / v3_len(r->up));
    if (fabs(1.0 - fabs(v3_dot(r->up, r->antisolar))) < RB_EPS)
        ev_error(ev, at, "rainbow up and direction vectors are parallel");
    r->right = v3_cross(r->up, r->antisolar);
    r->up = v3_cross(r->antisolar, r->right);
    r->up = v3_scale(r->up, 1.0 / v3_len(r->up));
    r->right = v3_scale(r->right, 1.0 / v3_len(r->right));
    r->angle = (r->angle - 0.5 * r->width) * M_PI / 180.0;
    r->width *= M_PI / 180.0;
}

/* rainbow { [RAINBOW_IDENT] ITEMS } */
static void rainbow_block(Ev *ev, const Ast *block, struct RgRainbow *r, int depth)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const Ast *p = ev_peek(ev, &c);
    const Ast *base = bld_inherited_block(ev, &c, K_rainbow, depth);  /* rainbow { RAINBOW_IDENT ... } */
    if (base) {
        rainbow_block(ev, base, r, depth + 1);
        ev_warning(ev, p->span, "POV-Ray 3.7 converts a rainbow identifier's angle and width "
                   "to radians once more: this rainbow is drawn as POV-Ray draws it (barely)");
    }
    int arc_given = 0, falloff_given = 0;
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (it->kind == A_BLOCK && (it->op == K_color_map || it->op == K_colour_map)) {
            r->cmap = color_map(ev, &c, it);
            continue;
        }
        if (it->kind != A_KW) bld_unexpected(ev, it, "rainbow");
        switch (it->op) {
        case K_angle: r->angle = ev_next_float(ev, &c); break;
        case K_direction: r->antisolar = ev_next_vector(ev, &c); break;
        case K_distance: r->distance = ev_next_float(ev, &c); break;
        case K_jitter: r->jitter = ev_next_float(ev, &c); break;
        case K_width: r->width = ev_next_float(ev, &c); break;
        case K_up: r->up = ev_next_vector(ev, &c); break;
        case K_falloff_angle:
            falloff_given = 1;
            r->falloff_angle = half_angle(ev, &c, "falloff_angle");
            break;
        case K_arc_angle:
            arc_given = 1;
            r->arc_angle = half_angle(ev, &c, "arc_angle");
            break;
        default: bld_unexpected(ev, it, "rainbow");
        }
    }
    rainbow_finish(ev, block->span, r, arc_given, falloff_given);
}

void bld_rainbow(Ev *ev, const Ast *block)
{
    struct RgRainbow *r = bld_alloc(ev, sizeof *r);
    rainbow_defaults(r);
    rainbow_block(ev, block, r, 0);
    if (r->cmap.n == 0)
        ev_warning(ev, block->span, "rainbow without a color_map has no effect");
    else if (r->width == 0.0)
        ev_warning(ev, block->span, "rainbow without a width has no effect");
    if (r->distance < 0.0)
        ev_error(ev, block->span, "rainbow distance %g is negative: it must be greater than 0",
                 r->distance);
    RgScene *s = ev->scene;
    const struct RgRainbow **nr = bld_alloc(ev, sizeof *nr * (size_t)(s->nrainbows + 1));
    for (int i = 0; i < s->nrainbows; i++) nr[i] = s->rainbows[i];
    nr[s->nrainbows++] = r;
    s->rainbows = nr;
}

