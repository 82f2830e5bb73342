/* area_light.c — area lights: grid positions (circular, orient, jitter) and the adaptive soft shadow test (POV-Ray 3.7). */
#include <stdlib.h>
#include <string.h>
#include "render/area_light.h"
#include "render/raytree.h"

void rt_area_ray(const RgLight *l, V3 p, V3 off, V3 *dir, double *dist)
{
    V3 c = v3_add(l->pos, off);
    V3 d = v3_sub(c, p);
    double len = v3_len(d);
    if (len > 0.0)
        d = v3_scale(d, 1.0 / len);
    if (l->kind == RG_LIGHT_PARALLEL) {
        /* every ray of a parallel light is parallel to point_at -> sample; the distance is
         * the one to the plane through the sample perpendicular to it */
        V3 v = v3_norm(v3_sub(c, l->point_at));
        len *= v3_dot(v, d);
        d = v;
    }
    *dir = d;
    *dist = len;
}

void rt_area_axes(const RgLight *l, V3 p, V3 *a1, V3 *a2)
{
    if (!l->orient) {
        *a1 = l->area_axis1;
        *a2 = l->area_axis2;
        return;
    }
    /* a square grid facing p: axis 1 across the ray and a fixed helper direction (y when the
     * ray is within 0.01 of the z axis, z otherwise), axis 2 across the ray and axis 1 */
    V3 d;
    double dist;
    rt_area_ray(l, p, v3(0, 0, 0), &d, &dist);
    double len = v3_len(l->area_axis1);
    V3 helper = fabs(fabs(d.z) - 1.0) < 0.01 ? v3(0, 1, 0) : v3(0, 0, 1);
    V3 u = v3_norm(v3_cross(d, helper));
    V3 w = v3_norm(v3_cross(d, u));
    *a1 = v3_scale(u, len);
    *a2 = v3_scale(w, len);
}

V3 rt_area_offset(const RgLight *l, V3 a1, V3 a2, double u, double v)
{
    int n1 = l->area_size1, n2 = l->area_size2;
    if (l->circular) {
        /* both in -1/2..1/2 (nudged off the centre), then pulled in so that each square
         * shell of the grid lands on a circle of the shell's half-width */
        u = u / (n1 - 1) - 0.5 + 0.001;
        v = v / (n2 - 1) - 0.5 + 0.001;
        double k = d_max(fabs(u), fabs(v)) / sqrt(u * u + v * v);
        return v3_add(v3_scale(a1, u * k), v3_scale(a2, v * k));
    }
    V3 o = v3(0, 0, 0);
    if (n1 > 1)
        o = v3_scale(a1, u / (n1 - 1) - 0.5);
    if (n2 > 1)
        o = v3_add(o, v3_scale(a2, v / (n2 - 1) - 0.5));
    return o;
}

double rt_area_jitter(RtThread *t)
{
    t->rng = rt_hash64(t->rng + 0x632be59bd9b4e019ULL);
    return (double)(t->rng >> 11) * (1.0 / 9007199254740992.0) - 0.5;
}

/* ---- the adaptive shadow test ------------------------------------------------------------ */

typedef struct Grid {
    RtThread *t;
    const RgLight *l;
    const RtTRay *eye;
    V3 p, a1, a2;
    RtRGB col;              /* the light's colour before the test */
    int adaptive;
    RtRGB *s;               /* one per grid point, u-major: s[u * size2 + v] */
    unsigned char *done;
} Grid;

/* The shadow test toward grid point (u, v), once per point. */
static RtRGB grid_point(Grid *g, int u, int v)
{
    int k = u * g->l->area_size2 + v;
    if (!g->done[k]) {
        double ju = u, jv = v;
        if (g->l->jitter) {
            ju += rt_area_jitter(g->t);
            jv += rt_area_jitter(g->t);
        }
        V3 dir;
        double dist;
        rt_area_ray(g->l, g->p, rt_area_offset(g->l, g->a1, g->a2, ju, jv), &dir, &dist);
        g->s[k] = rt_shadow(g->t, g->l, g->eye, g->p, dir, dist, g->col);
        g->done[k] = 1;
    }
    return g->s[k];
}

static double colour_distance(RtRGB a, RtRGB b)
{
    return fabs(a.r - b.r) + fabs(a.g - b.g) + fabs(a.b - b.b);
}

/* The region [u1,u2] x [v1,v2]: the mean of its corners, each corner replaced by its quarter's
 * mean when the region is subdivided. */
static RtRGB grid_region(Grid *g, int u1, int v1, int u2, int v2, int level)
{
    RtRGB c[4] = {grid_point(g, u1, v1), grid_point(g, u2, v1), grid_point(g, u1, v2),
                  grid_point(g, u2, v2)};
    if ((u2 - u1 > 1 || v2 - v1 > 1) &&
        (level < g->adaptive || colour_distance(c[0], c[1]) > 0.1 ||
         colour_distance(c[1], c[3]) > 0.1 || colour_distance(c[3], c[2]) > 0.1 ||
         colour_distance(c[2], c[0]) > 0.1)) {
        int ulo = (u1 + u2) / 2, uhi = (u1 + u2 + 1) / 2;   /* floor and ceil of the middle */
        int vlo = (v1 + v2) / 2, vhi = (v1 + v2 + 1) / 2;
        c[0] = grid_region(g, u1, v1, ulo, vlo, level + 1);
        c[1] = grid_region(g, uhi, v1, u2, vlo, level + 1);
        c[2] = grid_region(g, u1, vhi, ulo, v2, level + 1);
        c[3] = grid_region(g, uhi, vhi, u2, v2, level + 1);
    }
    return rgb_scale(rgb_add(rgb_add(c[0], c[1]), rgb_add(c[2], c[3])), 0.25);
}

#define GRID_ON_STACK 1024

RtRGB rt_area_shadow(RtThread *t, const RgLight *l, const RtTRay *eye, V3 p, V3 dir, double dist,
                     RtRGB col)
{
    const RtCtx *c = t->c;
    struct RtRecorder *rec = t->rec;
    if (rec)
        rt_rec_shadow_begin(rec, (int)(l - c->scene->lights), p, dir, dist, col, t->level);
    if (t->level > c->max_level) {
        if (rec)
            rt_rec_shadow_end(rec, RT_END_MAX_LEVEL, NULL, 0.0, rgb1(0));
        return rgb1(0);
    }
    size_t n = (size_t)l->area_size1 * (size_t)l->area_size2;
    RtRGB s_stack[GRID_ON_STACK];
    unsigned char d_stack[GRID_ON_STACK];
    Grid g = {t, l, eye, p, {0, 0, 0}, {0, 0, 0}, col,
              l->adaptive < 0 ? RT_AREA_ADAPTIVE_DEFAULT : l->adaptive, s_stack, d_stack};
    if (n > GRID_ON_STACK) {
        g.s = malloc(n * sizeof *g.s);
        g.done = calloc(n, 1);
        if (!g.s || !g.done) {      /* out of memory: the centre alone */
            free(g.s);
            free(g.done);
            t->rec = NULL;
            RtRGB r = rt_shadow(t, l, eye, p, dir, dist, col);
            t->rec = rec;
            if (rec)
                rt_rec_shadow_end(rec, RT_END_LIGHT_FILTERED, NULL, 0.0, r);
            return r;
        }
    } else
        memset(d_stack, 0, n);
    rt_area_axes(l, p, &g.a1, &g.a2);
    t->rec = NULL;      /* the samples are not recorded one by one */
    RtRGB r = grid_region(&g, 0, 0, l->area_size1 - 1, l->area_size2 - 1, 0);
    t->rec = rec;
    if (g.s != s_stack) {
        free(g.s);
        free(g.done);
    }
    if (rec) {
        RtRecEnd why = rgb_is_zero(r) ? RT_END_BLOCKED
                     : (r.r == col.r && r.g == col.g && r.b == col.b) ? RT_END_LIGHT_CLEAR
                     : RT_END_LIGHT_FILTERED;
        rt_rec_shadow_end(rec, why, NULL, 0.0, r);
    }
    return r;
}
