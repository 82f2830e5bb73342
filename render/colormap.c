/* colormap.c — colour map / blend map search and interpolation (POV-Ray 3.7 rules), default maps. */
#include "render/colormap.h"
#include "render/pattern.h"

void rt_blend_search(const double *values, int n, size_t stride, double value,
                     int *prev, int *next, double *wprev, double *wnext)
{
#define BV(i) (*(const double *)((const char *)values + (size_t)(i) * stride))
    *wprev = 0.0;
    *wnext = 1.0;
    if (n <= 0) {
        *prev = *next = 0;
        return;
    }
    if (value >= BV(n - 1)) {           /* at or past the last entry: the last one */
        *prev = *next = n - 1;
        return;
    }
    int ip = 0, in = 0;
    while (value > BV(in)) {
        ip = in;
        in++;
    }
    if (value == BV(in) || ip == in) {
        *prev = *next = in;
        return;
    }
    *prev = ip;
    *next = in;
    *wprev = (BV(in) - value) / (BV(in) - BV(ip));
    *wnext = 1.0 - *wprev;
#undef BV
}

RgColor rt_colormap_eval(const RtBlendMap *m, double v)
{
    RgColor black = { 0, 0, 0, 0, 0 };
    if (!m || m->n <= 0)
        return black;
    int ip, in;
    double wp, wn;
    rt_blend_search(&m->e[0].value, m->n, sizeof(RtBlendEntry), v, &ip, &in, &wp, &wn);
    if (ip == in)
        return m->e[in].color;
    const RgColor *a = &m->e[ip].color, *b = &m->e[in].color;
    RgColor c = {
        wp * a->r + wn * b->r, wp * a->g + wn * b->g, wp * a->b + wn * b->b,
        wp * a->f + wn * b->f, wp * a->t + wn * b->t
    };
    return c;
}

double rt_color_grey(RgColor c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }

/* ---- POV-Ray's built-in default maps --------------------------------------------------- */

#define CM_E(v, r, g, b) { (v), { (r), (g), (b), 0.0, 0.0 } }

static const RtBlendEntry cm_gray[] = { CM_E(0.0, 0, 0, 0), CM_E(1.0, 1, 1, 1) };
static const RtBlendEntry cm_agate[] = {
    CM_E(0.0, 1.0, 1.0, 1.0), CM_E(0.5, 0.95, 0.75, 0.5), CM_E(0.5, 0.9, 0.7, 0.5),
    CM_E(0.6, 0.9, 0.7, 0.4), CM_E(0.6, 1.0, 0.7, 0.4), CM_E(1.0, 0.6, 0.3, 0.0)
};
static const RtBlendEntry cm_bozo[] = {
    CM_E(0.4, 1, 1, 1), CM_E(0.4, 0, 1, 0), CM_E(0.6, 0, 1, 0),
    CM_E(0.6, 0, 0, 1), CM_E(0.8, 0, 0, 1), CM_E(0.8, 1, 0, 0)
};
static const RtBlendEntry cm_brick[] = { CM_E(0.0, 0.5, 0.5, 0.5), CM_E(1.0, 0.6, 0.15, 0.15) };
static const RtBlendEntry cm_checker[] = { CM_E(0.0, 0, 0, 1), CM_E(1.0, 0, 1, 0) };
/* cubic, square and triangular: POV lists these values (the patterns are discrete, see
 * rt_pigment_pattern_color, which indexes them by position). */
static const RtBlendEntry cm_cubic[] = {
    CM_E(0.0, 1, 0, 0), CM_E(1.0, 0, 1, 0), CM_E(1.0, 0, 0, 1),
    CM_E(1.0, 1, 1, 0), CM_E(1.0, 0, 1, 1), CM_E(2.0, 1, 0, 1)
};
static const RtBlendEntry cm_hexagon[] = { CM_E(0.0, 0, 0, 1), CM_E(1.0, 0, 1, 0), CM_E(2.0, 1, 0, 0) };
static const RtBlendEntry cm_mandel[] = {
    CM_E(0.001, 0, 0, 0), CM_E(0.001, 0, 1, 1), CM_E(0.012, 1, 1, 0),
    CM_E(0.015, 1, 0, 1), CM_E(0.1, 0, 1, 1)
};
static const RtBlendEntry cm_marble[] = {
    CM_E(0.0, 0.9, 0.8, 0.8), CM_E(0.9, 0.9, 0.08, 0.08), CM_E(0.9, 0.0, 0.0, 0.0)
};
static const RtBlendEntry cm_radial[] = {
    CM_E(0.0, 0, 1, 1), CM_E(0.333, 1, 1, 0), CM_E(0.666, 1, 0, 1), CM_E(1.0, 0, 1, 1)
};
static const RtBlendEntry cm_wood[] = {
    CM_E(0.6, 0.666, 0.312, 0.2), CM_E(0.6, 0.4, 0.1333, 0.066)
};

#define CM_MAP(a, n) { (n), (a) }
static const RtBlendMap cm_maps[] = {
    CM_MAP(cm_gray, 2), CM_MAP(cm_agate, 6), CM_MAP(cm_bozo, 6), CM_MAP(cm_brick, 2),
    CM_MAP(cm_checker, 2), CM_MAP(cm_cubic, 6), CM_MAP(cm_hexagon, 3), CM_MAP(cm_mandel, 5),
    CM_MAP(cm_marble, 3), CM_MAP(cm_radial, 4), CM_MAP(cm_cubic, 4), CM_MAP(cm_cubic, 6),
    CM_MAP(cm_wood, 2)
};

const RtBlendMap *rt_colormap_default(int kind)
{
    switch (kind) {
    case RT_PAT_AGATE: return &cm_maps[1];
    case RT_PAT_BOZO: return &cm_maps[2];
    case RT_PAT_BRICK: return &cm_maps[3];
    case RT_PAT_CHECKER: return &cm_maps[4];
    case RT_PAT_OBJECT: return &cm_maps[4];    /* POV gives object the checker map ("sic") */
    case RT_PAT_CUBIC: return &cm_maps[5];
    case RT_PAT_HEXAGON: return &cm_maps[6];
    case RT_PAT_MANDEL: return &cm_maps[7];
    case RT_PAT_MARBLE: return &cm_maps[8];
    case RT_PAT_RADIAL: return &cm_maps[9];
    case RT_PAT_SQUARE: return &cm_maps[10];
    case RT_PAT_TRIANGULAR: return &cm_maps[11];
    case RT_PAT_WOOD: return &cm_maps[12];
    default: return &cm_maps[0];
    }
}
