/* signature.c — prt --signature: the first object along each pixel's camera ray, as colours or raw ids, with a legend. */
#include "cli/signature.h"
#include "cli/options.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eval/eval.h"
#include "lexer/diag.h"
#include "lexer/source.h"
#include "render/accel.h"
#include "render/img.h"
#include "render/tolerance.h"
#include "render/trace.h"

#define SIG_STD_INCLUDE "/usr/share/povray-3.7/include"

static int is_sig_opt(const char *a)
{
    return !strcmp(a, "--signature") || !strncmp(a, "--signature=", 12) ||
           !strncmp(a, "--signature-format=", 19);
}

int cli_signature_requested(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--")) break;
        if (!strcmp(argv[i], "--signature") || !strncmp(argv[i], "--signature=", 12)) return 1;
    }
    return 0;
}

/* A distinct colour for object k (1-based): a fixed palette of well separated colours first,
 * then hues spread by the golden ratio. Never black (the background). */
static void sig_colour(int k, unsigned char rgb[3])
{
    static const unsigned char pal[][3] = {
        {230, 25, 75}, {60, 180, 75}, {255, 225, 25}, {0, 130, 200}, {245, 130, 48},
        {145, 30, 180}, {70, 240, 240}, {240, 50, 230}, {210, 245, 60}, {250, 190, 212},
        {0, 128, 128}, {220, 190, 255}, {170, 110, 40}, {255, 250, 200}, {128, 0, 0},
        {170, 255, 195}, {128, 128, 0}, {255, 215, 180}, {0, 0, 128}, {128, 128, 128},
        {255, 255, 255}
    };
    int np = (int)(sizeof pal / sizeof pal[0]);
    if (k >= 1 && k <= np) {
        memcpy(rgb, pal[k - 1], 3);
        return;
    }
    double h = fmod((double)k * 0.6180339887498949, 1.0) * 6.0;
    double s = (k / 7) % 2 ? 0.65 : 0.9, v = (k / 3) % 2 ? 0.75 : 0.95;
    int i = (int)h;
    double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    double r, g, b;
    switch (i % 6) {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
    }
    rgb[0] = (unsigned char)(r * 255 + 0.5);
    rgb[1] = (unsigned char)(g * 255 + 0.5);
    rgb[2] = (unsigned char)(b * 255 + 0.5);
}

/* Every primitive under a top-level object maps to that object's index. */
typedef struct SigMap { const RgObject *o; int top; } SigMap;
typedef struct SigMaps { SigMap *v; size_t n, cap; } SigMaps;

static void map_add(SigMaps *m, const RgObject *o, int top)
{
    if (m->n == m->cap) {
        m->cap = m->cap ? m->cap * 2 : 64;
        SigMap *nv = realloc(m->v, sizeof *nv * m->cap);
        if (!nv) abort();
        m->v = nv;
    }
    m->v[m->n++] = (SigMap){o, top};
    for (int i = 0; i < o->nkids; i++) map_add(m, o->kids[i], top);
}

static int map_cmp(const void *a, const void *b)
{
    uintptr_t x = (uintptr_t)((const SigMap *)a)->o, y = (uintptr_t)((const SigMap *)b)->o;
    return x < y ? -1 : x > y;
}

static int map_find(const SigMaps *m, const RgObject *o)
{
    size_t lo = 0, hi = m->n;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        if ((uintptr_t)m->v[mid].o < (uintptr_t)o) lo = mid + 1;
        else hi = mid;
    }
    return lo < m->n && m->v[lo].o == o ? m->v[lo].top : -1;
}

static const char *const kind_names[RG__KIND_COUNT] = {
    "sphere", "box", "plane", "cylinder", "cone", "disc", "quadric", "torus",
    "union", "merge", "intersection", "difference",
    "mesh", "triangle", "smooth_triangle", "polygon"
};

static void setup_includes(SrcSet *src, const CliOptions *o)
{
    for (int i = 0; i < o->include_dirs.n; i++) src_add_include_dir(src, o->include_dirs.v[i]);
    const char *env = getenv("POVINC");
    if (env && *env) {
        char *copy = strdup(env), *save = NULL;
        if (copy)
            for (char *d = strtok_r(copy, ":", &save); d; d = strtok_r(NULL, ":", &save))
                src_add_include_dir(src, d);
        free(copy);
    }
    src_add_include_dir(src, SIG_STD_INCLUDE);
}

/* Writes the signature of the scene o->input to `out` (raw ids when exr) and the legend. */
static int run_signature(const CliOptions *o, const char *out, int exr)
{
    char *scene = cli_scene_path(o->input);
    SrcSet *src = src_new();
    Diag *diag = diag_new(src, stderr);
    diag_set_quiet_warnings(diag, o->quiet);
    setup_includes(src, o);
    EvOptions eo;
    memset(&eo, 0, sizeof eo);
    eo.clock = o->clock;
    eo.image_width = o->width;
    eo.image_height = o->height;
    eo.declares = (const char *const *)o->declares.v;
    eo.ndeclares = o->declares.n;
    eo.quiet = o->quiet;
    eo.debug_out = stderr;
    Ev *ev = ev_new(src, diag, &eo);
    int rc = 1;
    RtAccel *acc = NULL;
    float *pix = NULL;
    long *count = NULL;
    SigMaps maps = {0};
    const RgScene *rg = NULL;
    if (ev_run_file(ev, scene) != 0 || diag_errors(diag) > 0) goto done;
    rg = ev_scene(ev);
    if (!rg || diag_errors(diag) > 0) goto done;
    acc = rt_accel_build(rg);
    if (!acc) {
        fputs("prt: cannot build the scene's acceleration structure\n", stderr);
        goto done;
    }
    for (int i = 0; i < rg->nobjects; i++) map_add(&maps, rg->objects[i], i);
    qsort(maps.v, maps.n, sizeof *maps.v, map_cmp);

    int w = o->width, h = o->height, nch = exr ? 1 : 3;
    size_t n = (size_t)w * (size_t)h;
    pix = calloc(n * (size_t)nch, sizeof(float));
    count = calloc((size_t)rg->nobjects + 2, sizeof(long));
    if (!pix || !count) {
        fputs("prt: out of memory\n", stderr);
        goto done;
    }
    long background = 0, unmapped = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            RtRay ray;
            rt_camera_ray(&rg->camera, w, h, x + 0.5, y + 0.5, &ray);
            RtHit hit;
            int id = 0;   /* 1-based top-level object, 0: nothing */
            if (rt_intersect(acc, &ray, TOL_MIN_ISECT, HUGE_VAL, RT_RAY_CAMERA, &hit)) {
                int top = map_find(&maps, hit.obj);
                if (top >= 0) id = top + 1;
                else { unmapped++; id = rg->nobjects + 1; }
            } else {
                background++;
            }
            if (id) count[id - 1 + 0]++;
            size_t p = ((size_t)y * (size_t)w + (size_t)x) * (size_t)nch;
            if (exr) {
                pix[p] = (float)id;
            } else if (id) {
                unsigned char c[3];
                sig_colour(id, c);
                for (int k = 0; k < 3; k++) pix[p + (size_t)k] = (float)c[k] / 255.0f;
            }
        }
    ImgBuf img = {w, h, nch, pix};
    char err[1024];
    if (img_write(out, &img, err, sizeof err) != 0) {
        fprintf(stderr, "prt: %s\n", err);
        goto done;
    }
    printf("signature of %s, %dx%d, written to %s%s\n", scene, w, h, out,
           exr ? " (raw ids: 0 = background, k = object k)" : "");
    printf("%-8s %4s  %-15s %-30s %s\n", "colour", "id", "object", "location", "pixels");
    printf("%-8s %4s  %-15s %-30s %ld\n", "#000000", "0", "background", "-", background);
    for (int i = 0; i < rg->nobjects; i++) {
        const RgObject *ob = rg->objects[i];
        unsigned char c[3];
        sig_colour(i + 1, c);
        char loc[512] = "(built in)";
        const SrcFile *f = ob->span.file != SRC_NONE ? src_get(src, ob->span.file) : NULL;
        if (f) {
            int line, col;
            src_linecol(src, ob->span.file, ob->span.beg, &line, &col);
            snprintf(loc, sizeof loc, "%s:%d:%d", f->path, line, col);
        }
        char hex[8];
        snprintf(hex, sizeof hex, "#%02x%02x%02x", c[0], c[1], c[2]);
        printf("%-8s %4d  %-15s %-30s %ld\n", hex, i + 1,
               ob->kind < RG__KIND_COUNT ? kind_names[ob->kind] : "?", loc, count[i]);
    }
    if (unmapped) printf("(%ld pixel(s) hit a primitive outside the object list)\n", unmapped);
    rc = 0;
done:
    if (rc && diag_errors(diag) > 0 && !o->quiet)
        fprintf(stderr, "prt: %d error(s), no signature written\n", diag_errors(diag));
    free(maps.v);
    free(count);
    free(pix);
    if (acc) rt_accel_free(acc);
    ev_free(ev);
    diag_free(diag);
    src_free(src);
    free(scene);
    return rc;
}

int cli_signature_main(int argc, char **argv)
{
    const char *out = NULL;
    int exr = -1;
    char **rest = calloc((size_t)argc + 1, sizeof *rest);
    if (!rest) return 1;
    int nrest = 0;
    rest[nrest++] = argv[0];
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!is_sig_opt(a)) { rest[nrest++] = argv[i]; continue; }
        if (!strncmp(a, "--signature-format=", 19)) {
            const char *f = a + 19;
            if (!strcmp(f, "exr")) exr = 1;
            else if (!strcmp(f, "png")) exr = 0;
            else {
                fprintf(stderr, "prt: --signature-format must be png or exr, not '%s'\n", f);
                free(rest);
                return 2;
            }
        } else if (a[11] == '=') {
            out = a + 12;
        } else if (i + 1 < argc) {
            out = argv[++i];
        } else {
            fputs("prt: --signature needs a file name\n", stderr);
            free(rest);
            return 2;
        }
    }
    if (!out || !*out) {
        fputs("prt: --signature needs a file name\n", stderr);
        free(rest);
        return 2;
    }
    if (exr < 0) exr = cli_ext_type(out) == 'E';
    CliOptions o;
    cli_options_init(&o);
    int rc = cli_parse_args(&o, nrest, rest);
    if (rc == 0 && !o.input) {
        fputs("prt: --signature needs a scene file\n", stderr);
        rc = 2;
    }
    if (rc == 0) rc = run_signature(&o, out, exr);
    cli_options_free(&o);
    free(rest);
    return rc;
}
