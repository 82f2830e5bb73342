/* sig_export.c — writes prt's evaluated scene back as POV-Ray SDL with flat colours (prt compare --signature). */
#include "cli/signature.h"

#include <stdio.h>
#include <string.h>

#include "render/mesh.h"
#include "render/sweep.h"
#include "render/blob.h"
#include "render/bicubic.h"     /* H41 */
#include "render/julia.h"       /* H42 */

static void vec(FILE *f, V3 v)
{
    fprintf(f, "<%.17g, %.17g, %.17g>", v.x, v.y, v.z);
}

/* prt keeps p' = M p (column vectors); POV-Ray's matrix maps row vectors: its entry v[j][i] is
 * M[i][j] and the fourth row is the translation. */
static void matrix(FILE *f, const Xform *t)
{
    if (!t || xf_is_identity(t)) return;
    fputs(" matrix <", f);
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 3; i++)
            fprintf(f, "%s%.17g", (i || j) ? ", " : "", t->m[i][j]);
    fputs(">", f);
}

static int object(FILE *f, const RgObject *o, const char *tex, int depth, char *why, size_t whylen);

static int object_list(FILE *f, RgObject *const *v, int n, int depth, char *why, size_t whylen)
{
    for (int i = 0; i < n; i++)
        if (object(f, v[i], NULL, depth, why, whylen) != 0) return -1;
    return 0;
}

/* One object in its parent's space; tex (or NULL) is written after its transform. */
static int object(FILE *f, const RgObject *o, const char *tex, int depth, char *why, size_t whylen)
{
    fprintf(f, "%*s", depth * 2, "");
    switch (o->kind) {
    case RG_SPHERE:
        fputs("sphere { ", f); vec(f, o->u.sphere.center); fprintf(f, ", %.17g", o->u.sphere.radius);
        break;
    case RG_BOX:
        fputs("box { ", f); vec(f, o->u.box.lo); fputs(", ", f); vec(f, o->u.box.hi);
        break;
    case RG_PLANE:
        fputs("plane { ", f); vec(f, o->u.plane.normal); fprintf(f, ", %.17g", o->u.plane.dist);
        break;
    case RG_CYLINDER:
        fputs("cylinder { ", f); vec(f, o->u.cone.base); fputs(", ", f); vec(f, o->u.cone.cap);
        fprintf(f, ", %.17g", o->u.cone.base_r);
        if (o->flags & RG_OPEN) fputs(" open", f);
        break;
    case RG_CONE:
        fputs("cone { ", f); vec(f, o->u.cone.base); fprintf(f, ", %.17g, ", o->u.cone.base_r);
        vec(f, o->u.cone.cap); fprintf(f, ", %.17g", o->u.cone.cap_r);
        if (o->flags & RG_OPEN) fputs(" open", f);
        break;
    case RG_DISC:
        fputs("disc { ", f); vec(f, o->u.disc.center); fputs(", ", f); vec(f, o->u.disc.normal);
        fprintf(f, ", %.17g, %.17g", o->u.disc.radius, o->u.disc.hole);
        break;
    case RG_QUADRIC: {
        const double *q = &o->u.quadric.a;
        fprintf(f, "quadric { <%.17g, %.17g, %.17g>, <%.17g, %.17g, %.17g>, <%.17g, %.17g, %.17g>, %.17g",
                q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7], q[8], q[9]);
        break;
    }
    case RG_TORUS:
        fprintf(f, "torus { %.17g, %.17g", o->u.torus.major, o->u.torus.minor);
        if (o->flags & RG_STURM) fputs(" sturm", f);
        break;
    case RG_POLY_SURF: {
        int n = o->u.psurf.order, cnt = (n + 1) * (n + 2) * (n + 3) / 6;
        fprintf(f, "poly { %d, <", n);
        for (int i = 0; i < cnt; i++) fprintf(f, "%s%.17g", i ? ", " : "", o->u.psurf.c[i]);
        fputc('>', f);
        if (o->flags & RG_STURM) fputs(" sturm", f);
        break;
    }
    case RG_BLOB: {             /* H36: components in element space, each with its matrix */
        const RgBlob *b = o->u.blob.b;
        fprintf(f, "blob { threshold %.17g", b->threshold);
        for (int i = 0; i < b->ncomp; i++) {
            const RgBlobComp *c = &b->comp[i];
            if (c->cylinder)
                fprintf(f, " cylinder { <0, 0, 0>, <0, 0, %.17g>", c->len);
            else {
                fputs(" sphere { ", f);
                vec(f, c->o);
            }
            fprintf(f, ", %.17g, strength %.17g", c->radius, c->strength);
            matrix(f, c->xf);
            fputs(" }", f);
        }
        if (o->flags & RG_STURM) fputs(" sturm", f);
        break;
    }
    case RG_BICUBIC: {          /* H41 */
        const RgBicubic *b = o->u.bicubic.p;
        fprintf(f, "bicubic_patch { type %d flatness %.17g u_steps %d v_steps %d accuracy %.17g",
                b->type, b->flatness, b->u_steps, b->v_steps, b->accuracy);
        fputs(" uv_vectors", f);
        for (int k = 0; k < 4; k++)
            fprintf(f, "%s <%.17g, %.17g>", k ? "," : "", b->st[k][0], b->st[k][1]);
        for (int k = 0; k < 16; k++) {
            fputs(k ? ", " : " ", f);
            vec(f, b->cp[k / 4][k % 4]);
        }
        break;
    }
    case RG_JULIA: {            /* H42 */
        const RgJulia *j = o->u.julia.j;
        fprintf(f, "julia_fractal { <%.17g, %.17g, %.17g, %.17g> %s ", j->c[0], j->c[1], j->c[2],
                j->c[3], j->algebra == RG_JULIA_QUATERNION ? "quaternion" : "hypercomplex");
        if (j->func == RG_JF_PWR)
            fprintf(f, "pwr(%.17g, %.17g)", j->pwr[0], j->pwr[1]);
        else
            fputs(rg_julia_func_name(j->func), f);
        fprintf(f, " max_iteration %d precision %.17g slice <%.17g, %.17g, %.17g, %.17g>, %.17g",
                j->max_iter, j->precision, j->slice[0], j->slice[1], j->slice[2], j->slice[3],
                j->slice_dist);
        break;
    }
    case RG_SUPERELLIPSOID:     /* H37 */
        fprintf(f, "superellipsoid { <%.17g, %.17g>", o->u.superellipsoid.e, o->u.superellipsoid.n);
        break;
    case RG_PRISM: {            /* H34 */
        static const char *const spl[] = {"linear", "quadratic", "cubic", "bezier"};
        const RgSweep *s = o->u.sweep.s;
        fprintf(f, "prism { %s_spline %s_sweep %.17g, %.17g, %d", spl[s->spline & 3],
                s->sweep == RG_SWEEP_CONIC ? "conic" : "linear", s->h1, s->h2, s->npts);
        for (int i = 0; i < s->npts; i++)
            fprintf(f, ", <%.17g, %.17g>", s->pts[2 * i], s->pts[2 * i + 1]);
        if (o->flags & RG_OPEN) fputs(" open", f);
        if (o->flags & RG_STURM) fputs(" sturm", f);
        break;
    }
    case RG_LATHE: case RG_SOR: {   /* H35: the points as given (sor: open right after them) */
        static const char *const spl[] = {"linear", "quadratic", "cubic", "bezier"};
        const RgSweep *s = o->u.sweep.s;
        if (o->kind == RG_LATHE) fprintf(f, "lathe { %s_spline %d", spl[s->spline & 3], s->npts);
        else fprintf(f, "sor { %d", s->npts);
        for (int i = 0; i < s->npts; i++)
            fprintf(f, ", <%.17g, %.17g>", s->pts[2 * i], s->pts[2 * i + 1]);
        if (o->kind == RG_SOR && (o->flags & RG_OPEN)) fputs(" open", f);
        if (o->flags & RG_STURM) fputs(" sturm", f);
        break;
    }
    case RG_UNION: case RG_MERGE: case RG_INTERSECTION: case RG_DIFFERENCE: {
        static const char *const names[] = {"union", "merge", "intersection", "difference"};
        fprintf(f, "%s {\n", names[o->kind - RG_UNION]);
        if (object_list(f, o->kids, o->nkids, depth + 1, why, whylen) != 0) return -1;
        fprintf(f, "%*s", depth * 2, "");
        break;
    }
    case RG_MESH: {
        const RtMesh *m = o->u.mesh.m;
        fputs("mesh {\n", f);
        for (uint32_t i = 0; i < m->nf; i++) {
            fprintf(f, "%*striangle {", depth * 2 + 2, "");
            for (int k = 0; k < 3; k++) {
                const float *v = m->v[m->f[i][k]];
                fprintf(f, "%s<%.9g, %.9g, %.9g>", k ? ", " : " ", v[0], v[1], v[2]);
            }
            fputs(" }\n", f);
        }
        fprintf(f, "%*s", depth * 2, "");
        if (m->has_inside) { fputs("inside_vector ", f); vec(f, m->inside_vec); }
        break;
    }
    case RG_TRIANGLE: case RG_SMOOTH_TRIANGLE: {
        const RtTri *t = o->u.tri.t;
        fputs("triangle { ", f);
        vec(f, t->p[0]); fputs(", ", f); vec(f, t->p[1]); fputs(", ", f); vec(f, t->p[2]);
        break;
    }
    case RG_POLYGON: {
        /* edges k: pt[2k] -> pt[2k+1], chained into closed loops (POV closes a sub-polygon
         * when a point repeats the sub-polygon's first one) */
        const RtPoly *p = o->u.poly.p;
        int npts = 0;
        for (int k = 0; k < p->nedges; k++) {
            int start = k == 0 || p->pt[2 * k][0] != p->pt[2 * k - 1][0] || p->pt[2 * k][1] != p->pt[2 * k - 1][1];
            npts += start ? 2 : 1;
        }
        fprintf(f, "polygon { %d", npts + 0);
        for (int k = 0; k < p->nedges; k++) {
            int start = k == 0 || p->pt[2 * k][0] != p->pt[2 * k - 1][0] || p->pt[2 * k][1] != p->pt[2 * k - 1][1];
            for (int e = start ? 0 : 1; e < 2; e++) {
                const double *uv = p->pt[2 * k + e];
                V3 q = v3_add(p->origin, v3_add(v3_scale(p->ex, uv[0]), v3_scale(p->ey, uv[1])));
                fputs(", ", f);
                vec(f, q);
            }
        }
        break;
    }
    default:
        snprintf(why, whylen, "objects of kind %d cannot be exported for POV-Ray", (int)o->kind);
        return -1;
    }
    if (o->flags & RG_INVERSE) fputs(" inverse", f);
    if (o->flags & RG_NO_IMAGE) fputs(" no_image", f);
    matrix(f, o->xf);
    if (o->nclip) {
        /* clip objects live in the object's parent space: after the object's own transform */
        fputs(" clipped_by {\n", f);
        if (object_list(f, o->clip, o->nclip, depth + 1, why, whylen) != 0) return -1;
        fprintf(f, "%*s}", depth * 2, "");
    }
    if (tex) fprintf(f, " %s", tex);
    fputs(" }\n", f);
    return 0;
}

int cli_sig_export(FILE *f, const RgScene *s, char *why, size_t whylen)
{
    const RgCamera *c = &s->camera;
    fputs("// flat-colour variant written by prt compare --signature: each top-level object\n"
          "// emits its signature colour, no lights\n#version 3.7;\n"
          "global_settings { assumed_gamma 1.0 ambient_light 0 }\n"
          "background { rgb 0 }\n", f);
    /* added 2026-12-20 (camera types): the type first, and its angle (kept as given by the
     * types other than perspective/orthographic, so the vectors stay as written) */
    static const char *const kinds[] = {
        [RG_CAM_PERSPECTIVE] = "perspective", [RG_CAM_ORTHOGRAPHIC] = "orthographic",
        [RG_CAM_FISHEYE] = "fisheye", [RG_CAM_ULTRA_WIDE_ANGLE] = "ultra_wide_angle",
        [RG_CAM_OMNIMAX] = "omnimax", [RG_CAM_PANORAMIC] = "panoramic",
        [RG_CAM_CYLINDER] = "cylinder", [RG_CAM_SPHERICAL] = "spherical"};
    fprintf(f, "camera { %s", kinds[c->kind]);
    if (c->kind == RG_CAM_CYLINDER) fprintf(f, " %d", c->cyl_type);
    fputs(" location ", f);
    vec(f, c->location);
    fputs(" direction ", f); vec(f, c->direction);
    fputs(" right ", f); vec(f, c->right);
    fputs(" up ", f); vec(f, c->up);
    if (c->kind == RG_CAM_SPHERICAL) fprintf(f, " angle %.17g, %.17g", c->angle, c->v_angle);
    else if (c->kind != RG_CAM_PERSPECTIVE && c->kind != RG_CAM_ORTHOGRAPHIC)
        fprintf(f, " angle %.17g", c->angle);
    fputs(" }\n", f);
    for (int i = 0; i < s->nobjects; i++) {
        unsigned char rgb[3];
        cli_sig_colour(i + 1, rgb);
        char tex[160];
        snprintf(tex, sizeof tex,
                 "texture { pigment { srgb <%d, %d, %d> / 255 } finish { emission 1 diffuse 0 ambient 0 } }",
                 rgb[0], rgb[1], rgb[2]);
        if (object(f, s->objects[i], tex, 0, why, whylen) != 0) return -1;
    }
    return 0;
}
