/* raytree.c — the ray tree of one pixel: the recorder behind the tracer's hooks, tracing one pixel as a render does, text and JSON output. */
#include <stdlib.h>
#include <string.h>
#include "render/raytree.h"
#include "render/tolerance.h"

/* ---- the recorder ----------------------------------------------------------------------- */

/* Most nodes kept: a deep tree (two mirrors, max_trace_level 256) stops being recorded there. */
#define REC_LIMIT 100000

RtRecorder *rt_rec_new(void)
{
    RtRecorder *r = calloc(1, sizeof *r);
    if (!r)
        return NULL;
    r->limit = REC_LIMIT;
    r->cur = -1;
    return r;
}

void rt_rec_free(RtRecorder *r)
{
    if (!r)
        return;
    free(r->nodes);
    free(r);
}

void rt_rec_clear(RtRecorder *r)
{
    r->n = 0;
    r->dropped = 0;
    r->cur = -1;
    r->pending_tir = 0;
    r->skip = 0;
}

/* A new node under the current ray, or -1 when the recorder is full. */
static int node_new(RtRecorder *r, int is_ray)
{
    if (r->n >= r->limit) {
        r->dropped++;
        return -1;
    }
    if (r->n == r->cap) {
        int cap = r->cap ? r->cap * 2 : 64;
        RtRecNode *nv = realloc(r->nodes, sizeof *nv * (size_t)cap);
        if (!nv) {
            r->dropped++;
            return -1;
        }
        r->nodes = nv;
        r->cap = cap;
    }
    int i = r->n++;
    RtRecNode *nd = &r->nodes[i];
    memset(nd, 0, sizeof *nd);
    nd->is_ray = is_ray;
    nd->parent = r->cur;
    nd->first = nd->last = nd->next = -1;
    if (r->cur >= 0) {
        RtRecNode *p = &r->nodes[r->cur];
        if (p->last >= 0)
            r->nodes[p->last].next = i;
        else
            p->first = i;
        p->last = i;
    }
    return i;
}

static RtRecNode *cur_ray(RtRecorder *r)
{
    return (r->skip == 0 && r->cur >= 0) ? &r->nodes[r->cur] : NULL;
}

static void ray_open(RtRecorder *r, RtRecKind kind, int level, double weight, V3 o, V3 d)
{
    if (r->skip > 0) {
        r->skip++;
        return;
    }
    int i = node_new(r, 1);
    if (i < 0) {
        r->skip = 1;        /* this ray and everything under it go uncounted but for dropped */
        return;
    }
    RtRecNode *nd = &r->nodes[i];
    nd->kind = kind;
    nd->level = level;
    nd->weight = weight;
    nd->o = o;
    nd->d = d;
    nd->end = RT_END_OPEN;
    r->cur = i;
}

static void ray_close(RtRecorder *r)
{
    if (r->skip > 0) {
        r->skip--;
        return;
    }
    if (r->cur >= 0)
        r->cur = r->nodes[r->cur].parent;
}

void rt_rec_ray_begin(RtRecorder *r, const RtTRay *ray, double weight, int level, bool continued)
{
    RtRecKind k = ray->kind == RT_KIND_PRIMARY ? RT_REC_CAMERA
                : ray->kind == RT_KIND_REFLECT ? RT_REC_REFLECTED : RT_REC_REFRACTED;
    if (r->pending_tir)
        k = RT_REC_TIR;
    r->pending_tir = 0;
    ray_open(r, k, level, weight, ray->r.o, ray->r.d);
    RtRecNode *nd = cur_ray(r);
    if (nd)
        nd->continued = continued;
}

void rt_rec_ray_cut(RtRecorder *r, RtRecEnd why)
{
    RtRecNode *nd = cur_ray(r);
    if (nd)
        nd->end = why;
    ray_close(r);
}

void rt_rec_hit(RtRecorder *r, const RtHit *h, V3 rawn, bool leaving, bool interior_tex)
{
    RtRecNode *nd = cur_ray(r);
    if (!nd)
        return;
    nd->end = RT_END_HIT;
    nd->obj = h->obj;
    nd->t = h->t;
    nd->p = h->p;
    nd->n = rawn;
    nd->sn = rawn;
    nd->leaving = leaving;
    nd->interior_tex = interior_tex;
}

void rt_rec_footprint(RtRecorder *r, double fp)
{
    RtRecNode *nd = cur_ray(r);
    if (nd)
        nd->footprint = fp;
}

void rt_rec_miss(RtRecorder *r)
{
    RtRecNode *nd = cur_ray(r);
    if (nd)
        nd->end = RT_END_MISS;
}

void rt_rec_ray_end(RtRecorder *r, const RtSample *out)
{
    RtRecNode *nd = cur_ray(r);
    if (nd) {
        nd->colour = out->c;
        nd->transmit = out->t;
        if (nd->end == RT_END_OPEN)
            nd->end = RT_END_HIT;
    }
    ray_close(r);
}

void rt_rec_next_is_tir(RtRecorder *r)
{
    r->pending_tir = 1;
}

static RtRecNode *entry(RtRecorder *r, RtRecTerm term, int layer, int light)
{
    if (r->skip > 0 || r->cur < 0)
        return NULL;
    int i = node_new(r, 0);
    if (i < 0)
        return NULL;
    RtRecNode *nd = &r->nodes[i];
    nd->term = term;
    nd->layer = layer;
    nd->light = light;
    return nd;
}

void rt_rec_term(RtRecorder *r, RtRecTerm term, int layer, int light, RtRGB weight, RtRGB value)
{
    RtRecNode *nd = entry(r, term, layer, light);
    if (nd) {
        nd->weight3 = weight;
        nd->value = value;
    }
}

void rt_rec_pigment(RtRecorder *r, int layer, RgColor pc, V3 sn)
{
    RtRecNode *nd = entry(r, RT_T_PIGMENT, layer, 0);
    if (nd) {
        nd->value = rgb(pc.r, pc.g, pc.b);
        nd->value2 = pc.f;
        nd->value3 = pc.t;
        nd->sn = sn;
    }
    RtRecNode *ray = cur_ray(r);
    if (ray && layer == 1)
        ray->sn = sn;
}

void rt_rec_texmap(RtRecorder *r, double wa, double wb)
{
    RtRecNode *nd = entry(r, RT_T_TEXMAP, 0, 0);
    if (nd) {
        nd->value2 = wa;
        nd->value3 = wb;
    }
}

void rt_rec_shadow_begin(RtRecorder *r, int light, V3 p, V3 dir, double dist, RtRGB col, int level)
{
    ray_open(r, RT_REC_SHADOW, level, 0.0, p, dir);
    RtRecNode *nd = cur_ray(r);
    if (nd) {
        nd->light = light + 1;
        nd->t = dist;
        nd->light_in = col;
    }
}

void rt_rec_shadow_filter(RtRecorder *r, const RgObject *o, double t, RtRGB filt)
{
    RtRecNode *nd = entry(r, RT_T_FILTER, 0, 0);
    if (nd) {
        nd->obj = o;
        nd->t = t;
        nd->weight3 = filt;
    }
}

void rt_rec_shadow_end(RtRecorder *r, RtRecEnd why, const RgObject *blocker, double bt, RtRGB col)
{
    RtRecNode *nd = cur_ray(r);
    if (nd) {
        nd->end = why;
        nd->obj = blocker;
        nd->blocker_t = bt;
        nd->colour = col;
    }
    ray_close(r);
}

/* ---- one pixel, as rt_render traces it ------------------------------------------------------ */

/* The same context rt_render sets up (rt_ctx_init), then the pixel's centre sample. */
int rt_trace_pixel(const RgScene *scene, const RtOptions *opt, int px, int py, RtRecorder *rec)
{
    if (px < 0 || py < 0 || px >= opt->width || py >= opt->height)
        return -1;
    RtCtx c;
    if (rt_ctx_init(&c, scene, opt, NULL) != 0 || !c.accel) {
        rt_ctx_release(&c);
        return -1;
    }
    RtThread th;
    memset(&th, 0, sizeof th);
    th.c = &c;
    th.rec = rec;
    if (rec) {
        rt_rec_clear(rec);
        rec->px = px;
        rec->py = py;
        rec->width = opt->width;
        rec->height = opt->height;
        rec->antialias = opt->antialias;
        rec->max_level = c.max_level;
        rec->adc_bailout = c.adc_bailout;
    }
    RtSample s;
    rt_trace_sample(&th, px + 0.5, py + 0.5, &s);
    th.rec = NULL;
    /* as aa.c keeps a sample (single precision) and render.c writes it (alpha, encoding) */
    s.c = rgb((float)s.c.r, (float)s.c.g, (float)s.c.b);
    s.t = (float)s.t;
    if (rec) {
        rec->lin = s;
        RtEncode enc;
        rt_encode_setup(scene, opt, &enc);
        double v[3] = {s.c.r, s.c.g, s.c.b}, a = 1.0;
        if (opt->alpha) {
            a = 1.0 - d_min(1.0, d_max(0.0, s.t));
            if (a > 0.0)
                for (int k = 0; k < 3; k++)
                    v[k] /= a;
        }
        for (int k = 0; k < 3; k++)
            rec->rgba[k] = (float)rt_encode(&enc, v[k]);
        rec->rgba[3] = (float)a;
    }
    rt_ctx_release(&c);
    return 0;
}

/* ---- printing ----------------------------------------------------------------------------- */

static const char *obj_kind(const RgObject *o)
{
    return rg_kind_name(o->kind);
}

/* A number as %.6g, without "-0". */
static const char *num(char *buf, double v)
{
    if (v == 0.0 || fabs(v) < 5e-13)
        v = 0.0;
    if (!isfinite(v))
        snprintf(buf, 32, v > 0 ? "inf" : v < 0 ? "-inf" : "nan");
    else
        snprintf(buf, 32, "%.6g", v);
    return buf;
}

/* JSON gets more digits than the text (programs compare them). */
static const char *jnum(char *buf, double v)
{
    if (v == 0.0 || fabs(v) < 5e-15)
        v = 0.0;
    if (!isfinite(v))
        snprintf(buf, 32, "null");
    else
        snprintf(buf, 32, "%.10g", v);
    return buf;
}

static void put_num(FILE *f, double v)
{
    char b[32];
    fputs(num(b, v), f);
}

static void put_jnum(FILE *f, double v)
{
    char b[32];
    fputs(jnum(b, v), f);
}

static void put_v3(FILE *f, V3 v, int json)
{
    char a[32], b[32], c[32];
    if (json)
        fprintf(f, "[%s, %s, %s]", jnum(a, v.x), jnum(b, v.y), jnum(c, v.z));
    else
        fprintf(f, "<%s, %s, %s>", num(a, v.x), num(b, v.y), num(c, v.z));
}

static void put_rgb(FILE *f, RtRGB v, int json)
{
    put_v3(f, v3(v.r, v.g, v.b), json);
}

/* A weight: one number when the three channels agree. */
static void put_weight(FILE *f, RtRGB w, int json)
{
    if (w.r == w.g && w.g == w.b)
        (json ? put_jnum : put_num)(f, w.r);
    else
        put_rgb(f, w, json);
}

static void put_json_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\')
            fprintf(f, "\\%c", ch);
        else if (ch < 0x20)
            fprintf(f, "\\u%04x", ch);
        else
            fputc(ch, f);
    }
    fputc('"', f);
}

static void span_text(const SrcSet *src, Span sp, char *buf, size_t n)
{
    const SrcFile *sf = (src && sp.file != SRC_NONE) ? src_get(src, sp.file) : NULL;
    if (!sf) {
        snprintf(buf, n, "(no location)");
        return;
    }
    int line, col;
    src_linecol(src, sp.file, sp.beg, &line, &col);
    snprintf(buf, n, "%s:%d:%d", sf->path, line, col);
}

static int contains(const RgObject *top, const RgObject *o, int depth)
{
    if (top == o)
        return 1;
    if (depth > 200)
        return 0;
    for (int i = 0; i < top->nkids; i++)
        if (contains(top->kids[i], o, depth + 1))
            return 1;
    return 0;
}

/* The top-level object a primitive belongs to (NULL when it is one itself or is not found). */
static const RgObject *top_of(const RgScene *s, const RgObject *o)
{
    if (!s)
        return NULL;
    for (int i = 0; i < s->nobjects; i++)
        if (s->objects[i] != o && contains(s->objects[i], o, 0))
            return s->objects[i];
    return NULL;
}

typedef struct Out {
    FILE *f;
    const RtRecorder *r;
    const RgScene *s;
    const SrcSet *src;
} Out;

static void obj_text(const Out *o, const RgObject *ob)
{
    char loc[512];
    span_text(o->src, ob->span, loc, sizeof loc);
    fprintf(o->f, "%s at %s", obj_kind(ob), loc);
    const RgObject *top = top_of(o->s, ob);
    if (top) {
        span_text(o->src, top->span, loc, sizeof loc);
        fprintf(o->f, " (in the %s at %s)", obj_kind(top), loc);
    }
}

static void light_text(const Out *o, int light)
{
    fprintf(o->f, "light %d", light);
}

static const char *light_kind(const RgLight *l)
{
    return l->kind == RG_LIGHT_SPOT ? "spotlight" : l->kind == RG_LIGHT_PARALLEL ? "parallel light"
                                                                                 : "point light";
}

static const char *const kind_text[] = {
    "camera ray", "reflected ray", "refracted ray", "total internal reflection ray", "shadow ray"
};
static const char *const kind_json[] = {"camera", "reflected", "refracted", "tir", "shadow"};
static const char *const term_text[RT_T__COUNT] = {
    "ambient", "emission", "diffuse", "phong", "specular", "reflection", "transmission",
    "total internal reflection", "pigment", "texture_map", "filter", "no light", "light behind",
    "shadowless", "no texture"
};
static const char *const term_json[RT_T__COUNT] = {
    "ambient", "emission", "diffuse", "phong", "specular", "reflection", "transmission",
    "total_internal_reflection", "pigment", "texture_map", "filter", "light_none", "light_behind",
    "shadowless", "no_texture"
};
static const char *const end_json[] = {
    "open", "hit", "miss", "max_trace_level", "adc_bailout", "clear", "filtered", "blocked",
    "truncated"
};

static void indent(FILE *f, int d)
{
    for (int i = 0; i < d; i++)
        fputs("  ", f);
}

static void text_ray(const Out *o, int i, int d);

static void text_entry(const Out *o, const RtRecNode *e, int d)
{
    FILE *f = o->f;
    indent(f, d);
    switch (e->term) {
    case RT_T_PIGMENT:
        fprintf(f, "layer %d pigment rgbft <", e->layer);
        put_num(f, e->value.r); fputs(", ", f);
        put_num(f, e->value.g); fputs(", ", f);
        put_num(f, e->value.b); fputs(", ", f);
        put_num(f, e->value2); fputs(", ", f);
        put_num(f, e->value3); fputs(">", f);
        fputs(", normal ", f);
        put_v3(f, e->sn, 0);
        break;
    case RT_T_TEXMAP:
        fputs("texture_map: two textures blended with weights ", f);
        put_num(f, e->value2);
        fputs(" and ", f);
        put_num(f, e->value3);
        fputs(" (their terms below are not scaled by them)", f);
        break;
    case RT_T_FILTER:
        fputs("through ", f);
        obj_text(o, e->obj);
        fputs(", distance ", f);
        put_num(f, e->t);
        fputs(", filter ", f);
        put_rgb(f, e->weight3, 0);
        break;
    case RT_T_LIGHT_NONE:
    case RT_T_LIGHT_BEHIND:
    case RT_T_SHADOWLESS:
        light_text(o, e->light);
        fputs(e->term == RT_T_LIGHT_NONE ? ": no light reaches the point (spotlight cone or fade)"
              : e->term == RT_T_LIGHT_BEHIND ? ": behind the surface, not lit"
              : ": shadowless, no shadow ray", f);
        break;
    case RT_T_NO_TEXTURE:
        fputs("no texture: black", f);
        break;
    default:
        fputs(term_text[e->term], f);
        if (e->layer > 0 && e->term != RT_T_TRANSMISSION && e->term != RT_T_TIR)
            fprintf(f, ", layer %d", e->layer);
        if (e->light > 0) {
            fputs(", ", f);
            light_text(o, e->light);
        }
        fputs(": weight ", f);
        put_weight(f, e->weight3, 0);
        fputs(", adds ", f);
        put_rgb(f, e->value, 0);
        break;
    }
    fputc('\n', f);
}

static void text_children(const Out *o, const RtRecNode *nd, int d)
{
    for (int c = nd->first; c >= 0; c = o->r->nodes[c].next) {
        const RtRecNode *e = &o->r->nodes[c];
        if (e->is_ray)
            text_ray(o, c, d);
        else
            text_entry(o, e, d);
    }
}

static void text_shadow(const Out *o, const RtRecNode *nd, int d)
{
    FILE *f = o->f;
    indent(f, d);
    fputs("shadow ray to ", f);
    light_text(o, nd->light);
    fputs("\n", f);
    indent(f, d + 1);
    fputs("origin ", f);
    put_v3(f, nd->o, 0);
    fputs(", direction ", f);
    put_v3(f, nd->d, 0);
    fputs(", distance ", f);
    put_num(f, nd->t);
    fputs(", light ", f);
    put_rgb(f, nd->light_in, 0);
    fputc('\n', f);
    text_children(o, nd, d + 1);
    indent(f, d + 1);
    switch (nd->end) {
    case RT_END_LIGHT_CLEAR:
        fputs("clear: the light arrives, ", f);
        put_rgb(f, nd->colour, 0);
        break;
    case RT_END_LIGHT_FILTERED:
        fputs("filtered: the light arrives as ", f);
        put_rgb(f, nd->colour, 0);
        break;
    case RT_END_BLOCKED:
        if (nd->obj) {
            fputs("blocked by ", f);
            obj_text(o, nd->obj);
            fputs(", distance ", f);
            put_num(f, nd->blocker_t);
        } else {
            fputs("blocked: too little light left", f);
        }
        break;
    case RT_END_MAX_LEVEL:
        fprintf(f, "not traced: max_trace_level %d reached, no light", o->r->max_level);
        break;
    default:
        fputs("(unfinished)", f);
        break;
    }
    fputc('\n', f);
}

static void text_ray(const Out *o, int i, int d)
{
    FILE *f = o->f;
    const RtRecNode *nd = &o->r->nodes[i];
    if (nd->kind == RT_REC_SHADOW) {
        text_shadow(o, nd, d);
        return;
    }
    indent(f, d);
    fprintf(f, "%s, level %d, weight ", kind_text[nd->kind], nd->level);
    put_num(f, nd->weight);
    if (nd->continued)
        fputs(" (straight through: the same ior on both sides)", f);
    fputc('\n', f);
    indent(f, d + 1);
    fputs("origin ", f);
    put_v3(f, nd->o, 0);
    fputs(", direction ", f);
    put_v3(f, nd->d, 0);
    fputc('\n', f);
    switch (nd->end) {
    case RT_END_MAX_LEVEL:
        indent(f, d + 1);
        fprintf(f, "not traced: max_trace_level %d reached\n", o->r->max_level);
        return;
    case RT_END_ADC:
        indent(f, d + 1);
        fputs("not traced: weight below adc_bailout ", f);
        put_num(f, o->r->adc_bailout);
        fputc('\n', f);
        return;
    case RT_END_MISS:
        indent(f, d + 1);
        fputs("miss: background ", f);
        put_rgb(f, nd->colour, 0);
        fputs(", transmit ", f);
        put_num(f, nd->transmit);
        fputc('\n', f);
        return;
    default:
        break;
    }
    if (nd->obj) {
        indent(f, d + 1);
        fputs("hit ", f);
        obj_text(o, nd->obj);
        fputc('\n', f);
        indent(f, d + 1);
        fputs("distance ", f);
        put_num(f, nd->t);
        fputs(", point ", f);
        put_v3(f, nd->p, 0);
        fputs(", normal ", f);
        put_v3(f, nd->n, 0);
        fputs(nd->leaving ? ", leaving" : ", entering", f);
        if (nd->interior_tex)
            fputs(", interior_texture", f);
        if (nd->footprint > 0.0) {
            fputs(", footprint ", f);
            put_num(f, nd->footprint);
        }
        fputc('\n', f);
    }
    text_children(o, nd, d + 1);
    indent(f, d + 1);
    fputs("colour ", f);
    put_rgb(f, nd->colour, 0);
    fputs(", transmit ", f);
    put_num(f, nd->transmit);
    fputc('\n', f);
}

void rt_rec_print_text(FILE *f, const RtRecorder *r, const RgScene *scene, const SrcSet *src)
{
    Out o = {f, r, scene, src};
    fprintf(f, "pixel %d,%d of %dx%d (its centre, %g,%g)\n", r->px, r->py, r->width, r->height,
            r->px + 0.5, r->py + 0.5);
    fputs("colour ", f);
    put_rgb(f, r->lin.c, 0);
    fputs(", transmit ", f);
    put_num(f, r->lin.t);
    fprintf(f, "; written as %d %d %d", (int)(r->rgba[0] * 255.0f + 0.5f),
            (int)(r->rgba[1] * 255.0f + 0.5f), (int)(r->rgba[2] * 255.0f + 0.5f));
    fputc('\n', f);
    if (r->antialias)
        fputs("anti-aliasing is on: the image's pixel may average more samples than this one\n", f);
    for (int i = 0; scene && i < scene->nlights; i++) {
        char loc[512];
        span_text(src, scene->lights[i].span, loc, sizeof loc);
        fprintf(f, "light %d: %s at %s\n", i + 1, light_kind(&scene->lights[i]), loc);
    }
    if (r->n > 0 && r->nodes[0].is_ray)
        text_ray(&o, 0, 0);
    else if (!r->dropped)   /* added 2026-12-20 (camera types): outside the fisheye circle */
        fputs("no camera ray: the camera has none through this point (black, transmit 1)\n", f);
    if (r->dropped)
        fprintf(f, "(the recorder was full: %ld more ray(s) and term(s) not shown)\n", r->dropped);
}

/* ---- JSON ------------------------------------------------------------------------------------- */

static void json_obj(const Out *o, const char *key, const RgObject *ob, double t)
{
    FILE *f = o->f;
    char loc[512];
    fprintf(f, "\"%s\": {\"object\": \"%s\", \"location\": ", key, obj_kind(ob));
    span_text(o->src, ob->span, loc, sizeof loc);
    put_json_str(f, loc);
    const RgObject *top = top_of(o->s, ob);
    if (top) {
        span_text(o->src, top->span, loc, sizeof loc);
        fprintf(f, ", \"in\": {\"object\": \"%s\", \"location\": ", obj_kind(top));
        put_json_str(f, loc);
        fputc('}', f);
    }
    if (t >= 0.0) {
        fputs(", \"distance\": ", f);
        put_jnum(f, t);
    }
}

static void json_num(FILE *f, double v)
{
    if (!isfinite(v))
        fputs("null", f);
    else
        put_jnum(f, v);
}

static void json_weight(FILE *f, RtRGB w)
{
    put_weight(f, w, 1);
}

static void json_ray(const Out *o, int i);

static void json_entry(const Out *o, const RtRecNode *e)
{
    FILE *f = o->f;
    fprintf(f, "{\"term\": \"%s\"", term_json[e->term]);
    if (e->layer > 0)
        fprintf(f, ", \"layer\": %d", e->layer);
    if (e->light > 0)
        fprintf(f, ", \"light\": %d", e->light);
    switch (e->term) {
    case RT_T_PIGMENT:
        fputs(", \"rgbft\": [", f);
        put_jnum(f, e->value.r); fputs(", ", f);
        put_jnum(f, e->value.g); fputs(", ", f);
        put_jnum(f, e->value.b); fputs(", ", f);
        put_jnum(f, e->value2); fputs(", ", f);
        put_jnum(f, e->value3); fputs("], \"normal\": ", f);
        put_v3(f, e->sn, 1);
        break;
    case RT_T_TEXMAP:
        fputs(", \"weights\": [", f);
        put_jnum(f, e->value2);
        fputs(", ", f);
        put_jnum(f, e->value3);
        fputs("]", f);
        break;
    case RT_T_FILTER:
        fputs(", ", f);
        json_obj(o, "through", e->obj, e->t);
        fputs("}, \"filter\": ", f);
        put_rgb(f, e->weight3, 1);
        break;
    case RT_T_LIGHT_NONE:
    case RT_T_LIGHT_BEHIND:
    case RT_T_SHADOWLESS:
    case RT_T_NO_TEXTURE:
        break;
    default:
        fputs(", \"weight\": ", f);
        json_weight(f, e->weight3);
        fputs(", \"colour\": ", f);
        put_rgb(f, e->value, 1);
        break;
    }
    fputc('}', f);
}

static void json_ray(const Out *o, int i)
{
    FILE *f = o->f;
    const RtRecNode *nd = &o->r->nodes[i];
    fprintf(f, "{\"kind\": \"%s\", \"level\": %d", kind_json[nd->kind], nd->level);
    if (nd->kind == RT_REC_SHADOW) {
        fprintf(f, ", \"light\": %d", nd->light);
    } else {
        fputs(", \"weight\": ", f);
        put_jnum(f, nd->weight);
        if (nd->continued)
            fputs(", \"straight_through\": true", f);
    }
    fputs(", \"origin\": ", f);
    put_v3(f, nd->o, 1);
    fputs(", \"direction\": ", f);
    put_v3(f, nd->d, 1);
    fprintf(f, ", \"end\": \"%s\"", end_json[nd->end]);
    if (nd->kind == RT_REC_SHADOW) {
        fputs(", \"distance\": ", f);
        json_num(f, nd->t);
        fputs(", \"light_colour\": ", f);
        put_rgb(f, nd->light_in, 1);
        if (nd->end == RT_END_BLOCKED && nd->obj) {
            fputs(", ", f);
            json_obj(o, "blocker", nd->obj, nd->blocker_t);
            fputc('}', f);
        }
    } else if (nd->obj && nd->end == RT_END_HIT) {
        fputs(", ", f);
        json_obj(o, "hit", nd->obj, nd->t);
        fputs(", \"point\": ", f);
        put_v3(f, nd->p, 1);
        fputs(", \"normal\": ", f);
        put_v3(f, nd->n, 1);
        fprintf(f, ", \"side\": \"%s\"", nd->leaving ? "leaving" : "entering");
        if (nd->interior_tex)
            fputs(", \"interior_texture\": true", f);
        if (nd->footprint > 0.0) {
            fputs(", \"footprint\": ", f);
            put_jnum(f, nd->footprint);
        }
        fputc('}', f);
    }
    fputs(", \"events\": [", f);
    int first = 1;
    for (int c = nd->first; c >= 0; c = o->r->nodes[c].next) {
        const RtRecNode *e = &o->r->nodes[c];
        if (!first)
            fputs(", ", f);
        first = 0;
        if (e->is_ray) {
            fputs("{\"ray\": ", f);
            json_ray(o, c);
            fputc('}', f);
        } else {
            json_entry(o, e);
        }
    }
    fputs("], \"colour\": ", f);
    put_rgb(f, nd->colour, 1);
    if (nd->kind != RT_REC_SHADOW) {
        fputs(", \"transmit\": ", f);
        put_jnum(f, nd->transmit);
    }
    fputc('}', f);
}

void rt_rec_print_json(FILE *f, const RtRecorder *r, const RgScene *scene, const SrcSet *src)
{
    Out o = {f, r, scene, src};
    fprintf(f, "{\"pixel\": [%d, %d], \"image\": [%d, %d], \"antialias\": %s, ", r->px, r->py,
            r->width, r->height, r->antialias ? "true" : "false");
    fprintf(f, "\"max_trace_level\": %d, \"adc_bailout\": ", r->max_level);
    put_jnum(f, r->adc_bailout);
    fputs(", \"colour\": ", f);
    put_rgb(f, r->lin.c, 1);
    fputs(", \"transmit\": ", f);
    put_jnum(f, r->lin.t);
    fprintf(f, ", \"written\": [%d, %d, %d]", (int)(r->rgba[0] * 255.0f + 0.5f),
            (int)(r->rgba[1] * 255.0f + 0.5f), (int)(r->rgba[2] * 255.0f + 0.5f));
    fputs(", \"lights\": [", f);
    for (int i = 0; scene && i < scene->nlights; i++) {
        char loc[512];
        span_text(src, scene->lights[i].span, loc, sizeof loc);
        fprintf(f, "%s{\"light\": %d, \"kind\": \"%s\", \"location\": ", i ? ", " : "", i + 1,
                light_kind(&scene->lights[i]));
        put_json_str(f, loc);
        fputs(", \"position\": ", f);
        put_v3(f, scene->lights[i].pos, 1);
        fputc('}', f);
    }
    fputs("], \"ray\": ", f);
    if (r->n > 0 && r->nodes[0].is_ray)
        json_ray(&o, 0);
    else
        fputs("null", f);
    fprintf(f, ", \"not_recorded\": %ld}\n", r->dropped);
}
