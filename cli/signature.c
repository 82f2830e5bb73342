/* signature.c — prt --signature: the first object along each pixel's camera ray, as colours or raw ids, with a legend. */
#include "cli/signature.h"
#include "cli/options.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "eval/eval.h"
#include "lexer/diag.h"
#include "lexer/source.h"
#include "render/accel.h"
#include "render/img.h"
#include "render/tolerance.h"
#include "render/trace.h"


static int is_sig_opt(const char *a)
{
    return !strcmp(a, "--signature") || !strncmp(a, "--signature=", 12) ||
           !strncmp(a, "--signature-format=", 19);
}

int cli_signature_requested(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "compare")) {
        for (int i = 2; i < argc; i++)
            if (!strcmp(argv[i], "--signature")) return 2;
        return 0;
    }
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--")) break;
        if (!strcmp(argv[i], "--signature") || !strncmp(argv[i], "--signature=", 12)) return 1;
    }
    return 0;
}

/* A distinct colour for object k (1-based): a fixed palette of well separated colours first,
 * then hues spread by the golden ratio. Never black (the background). */
void cli_sig_colour(int k, unsigned char rgb[3])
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

/* A scene evaluated and its signature computed: ids[y*w+x] is the 1-based top-level object
 * seen (nobjects+1 for a primitive outside the list), 0 for nothing. */
typedef struct SigRun {
    SrcSet *src;
    Diag *diag;
    Ev *ev;
    const RgScene *rg;
    char *scene;
    int w, h;
    int *ids;
    long *count;            /* pixels per object (index id-1) */
    long background, unmapped;
} SigRun;

static void sig_free(SigRun *r)
{
    free(r->ids);
    free(r->count);
    if (r->ev) ev_free(r->ev);
    if (r->diag) diag_free(r->diag);
    if (r->src) src_free(r->src);
    free(r->scene);
    img_preload_wait();
}

/* Returns 0, or 1 after the errors were printed. */
static int sig_run(SigRun *r, const CliOptions *o)
{
    memset(r, 0, sizeof *r);
    r->scene = cli_scene_path(o->input);
    r->src = src_new();
    r->diag = diag_new(r->src, stderr);
    diag_set_quiet_warnings(r->diag, o->quiet);
    cli_setup_includes(r->src, &o->include_dirs);
    EvOptions eo;
    memset(&eo, 0, sizeof eo);
    eo.clock = o->clock;
    eo.image_width = o->width;
    eo.image_height = o->height;
    eo.declares = (const char *const *)o->declares.v;
    eo.ndeclares = o->declares.n;
    eo.quiet = o->quiet;
    eo.debug_out = stderr;
    r->ev = ev_new(r->src, r->diag, &eo);
    img_preload();          /* overlaps evaluation and the ray casting */
    if (ev_run_file(r->ev, r->scene) != 0 || diag_errors(r->diag) > 0) goto fail;
    r->rg = ev_scene(r->ev);
    if (!r->rg || diag_errors(r->diag) > 0) goto fail;
    const RgScene *rg = r->rg;
    RtAccel *acc = rt_accel_build(rg);
    if (!acc) {
        fputs("prt: cannot build the scene's acceleration structure\n", stderr);
        return 1;
    }
    SigMaps maps = {0};
    for (int i = 0; i < rg->nobjects; i++) map_add(&maps, rg->objects[i], i);
    qsort(maps.v, maps.n, sizeof *maps.v, map_cmp);
    int w = r->w = o->width, h = r->h = o->height;
    r->ids = calloc((size_t)w * (size_t)h, sizeof *r->ids);
    r->count = calloc((size_t)rg->nobjects + 2, sizeof *r->count);
    if (!r->ids || !r->count) {
        fputs("prt: out of memory\n", stderr);
        free(maps.v);
        rt_accel_free(acc);
        return 1;
    }
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            RtRay ray;
            /* no camera ray (outside the fisheye circle): counted as background */
            int has_ray = rt_camera_ray(&rg->camera, w, h, x + 0.5, y + 0.5, &ray);
            RtHit hit;
            int id = 0;
            if (has_ray && rt_intersect(acc, &ray, TOL_MIN_ISECT, HUGE_VAL, RT_RAY_CAMERA, &hit)) {
                int top = map_find(&maps, hit.obj);
                if (top >= 0) id = top + 1;
                else { r->unmapped++; id = rg->nobjects + 1; }
                r->count[id - 1]++;
            } else {
                r->background++;
            }
            r->ids[(size_t)y * (size_t)w + (size_t)x] = id;
        }
    free(maps.v);
    rt_accel_free(acc);
    return 0;
fail:
    if (!o->quiet) fprintf(stderr, "prt: %d error(s), no signature made\n", diag_errors(r->diag));
    return 1;
}

static void sig_location(const SigRun *r, const RgObject *ob, char *loc, size_t n)
{
    snprintf(loc, n, "(built in)");
    const SrcFile *f = ob->span.file != SRC_NONE ? src_get(r->src, ob->span.file) : NULL;
    if (f) {
        int line, col;
        src_linecol(r->src, ob->span.file, ob->span.beg, &line, &col);
        snprintf(loc, n, "%s:%d:%d", f->path, line, col);
    }
}

/* Writes the signature of the scene o->input to `out` (raw ids when exr) and the legend. */
static int run_signature(const CliOptions *o, const char *out, int exr)
{
    SigRun r;
    int rc = sig_run(&r, o);
    if (rc != 0) { sig_free(&r); return rc; }
    const RgScene *rg = r.rg;
    int w = r.w, h = r.h, nch = exr ? 1 : 3;
    size_t n = (size_t)w * (size_t)h;
    float *pix = calloc(n * (size_t)nch, sizeof(float));
    if (!pix) { fputs("prt: out of memory\n", stderr); sig_free(&r); return 1; }
    for (size_t p = 0; p < n; p++) {
        int id = r.ids[p];
        if (exr) pix[p] = (float)id;
        else if (id) {
            unsigned char c[3];
            cli_sig_colour(id, c);
            for (int k = 0; k < 3; k++) pix[p * 3 + (size_t)k] = (float)c[k] / 255.0f;
        }
    }
    ImgBuf img = {w, h, nch, pix};
    char err[1024];
    if (img_write(out, &img, err, sizeof err) != 0) {
        fprintf(stderr, "prt: %s\n", err);
        free(pix);
        sig_free(&r);
        return 1;
    }
    free(pix);
    printf("signature of %s, %dx%d, written to %s%s\n", r.scene, w, h, out,
           exr ? " (raw ids: 0 = background, k = object k)" : "");
    printf("%-8s %4s  %-15s %-30s %s\n", "colour", "id", "object", "location", "pixels");
    printf("%-8s %4s  %-15s %-30s %ld\n", "#000000", "0", "background", "-", r.background);
    for (int i = 0; i < rg->nobjects; i++) {
        const RgObject *ob = rg->objects[i];
        unsigned char c[3];
        cli_sig_colour(i + 1, c);
        char loc[512], hex[8];
        sig_location(&r, ob, loc, sizeof loc);
        snprintf(hex, sizeof hex, "#%02x%02x%02x", c[0], c[1], c[2]);
        printf("%-8s %4d  %-15s %-30s %ld\n", hex, i + 1,
               rg_kind_name(ob->kind), loc, r.count[i]);
    }
    if (r.unmapped) printf("(%ld pixel(s) hit a primitive outside the object list)\n", r.unmapped);
    sig_free(&r);
    return 0;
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

/* ---- prt compare --signature ------------------------------------------------------------ */

/* Runs argv with stdout and stderr into log; returns the wait status, or -1. */
static int sig_child(char **argv, const char *log)
{
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int in = open("/dev/null", O_RDONLY);
        if (fd >= 0) { dup2(fd, STDOUT_FILENO); dup2(fd, STDERR_FILENO); close(fd); }
        if (in >= 0) { dup2(in, STDIN_FILENO); close(in); }
        execvp(argv[0], argv);
        fprintf(stderr, "cannot run '%s': %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    return status;
}

static int colour_id(const float *px, int nobj, const unsigned char (*pal)[3])
{
    int c[3];
    for (int k = 0; k < 3; k++) {
        double v = px[k] * 255.0 + 0.5;
        c[k] = v < 0 ? 0 : v > 255 ? 255 : (int)v;
    }
    for (int id = 0; id <= nobj; id++)
        if (abs(c[0] - pal[id][0]) <= 2 && abs(c[1] - pal[id][1]) <= 2 && abs(c[2] - pal[id][2]) <= 2)
            return id;
    return -1;
}

static int compare_signature(const CliOptions *o)
{
    SigRun r;
    if (sig_run(&r, o) != 0) { sig_free(&r); return 1; }
    const RgScene *rg = r.rg;
    int rc = 1;
    char dir[PATH_MAX], flat[PATH_MAX + 16], png[PATH_MAX + 16], log[PATH_MAX + 16];
    int temp = !o->keep_dir;
    if (o->keep_dir) {
        snprintf(dir, sizeof dir, "%s", o->keep_dir);
        mkdir(dir, 0755);
    } else {
        snprintf(dir, sizeof dir, "%s/prt-signature-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
        if (!mkdtemp(dir)) {
            fprintf(stderr, "prt: cannot make a temporary directory: %s\n", strerror(errno));
            sig_free(&r);
            return 1;
        }
    }
    snprintf(flat, sizeof flat, "%s/flat.pov", dir);
    snprintf(png, sizeof png, "%s/povray.png", dir);
    snprintf(log, sizeof log, "%s/povray.log", dir);
    unsigned char (*pal)[3] = calloc((size_t)rg->nobjects + 1, sizeof *pal);
    ImgBuf pov = {0};
    char why[256] = "";
    FILE *f = fopen(flat, "w");
    if (!f || !pal) {
        fprintf(stderr, "prt: cannot write '%s': %s\n", flat, strerror(errno));
        if (f) fclose(f);
        goto done;
    }
    int ex = cli_sig_export(f, rg, why, sizeof why);
    if (fclose(f) != 0 || ex != 0) {
        fprintf(stderr, "prt: compare --signature: %s\n", why[0] ? why : "cannot write the flat scene");
        goto done;
    }
    char a_in[PATH_MAX + 24], a_out[PATH_MAX + 24], a_w[32], a_h[32];
    snprintf(a_in, sizeof a_in, "+I%s", flat);
    snprintf(a_out, sizeof a_out, "+O%s", png);
    snprintf(a_w, sizeof a_w, "+W%d", r.w);
    snprintf(a_h, sizeof a_h, "+H%d", r.h);
    char *pargv[] = {o->povray ? o->povray : (char *)"povray", a_in, a_out, a_w, a_h,
                     (char *)"-D", (char *)"-V", (char *)"-A", (char *)"+FN", NULL};
    int st = sig_child(pargv, log);
    char err[1024];
    if (st != 0 || img_read(png, &pov, err, sizeof err) != 0) {
        fprintf(stderr, "prt: povray failed on the flat-colour scene (%s kept)\n", dir);
        temp = 0;
        goto done;
    }
    if (pov.width != r.w || pov.height != r.h || pov.channels < 3) {
        fprintf(stderr, "prt: povray wrote a %dx%d image, expected %dx%d\n", pov.width, pov.height, r.w, r.h);
        goto done;
    }
    for (int id = 1; id <= rg->nobjects; id++) cli_sig_colour(id, pal[id]);
    int w = r.w, h = r.h;
    size_t n = (size_t)w * (size_t)h;
    int *pid = malloc(n * sizeof *pid);
    long *pcount = calloc((size_t)rg->nobjects + 2, sizeof *pcount);
    if (!pid || !pcount) { free(pid); free(pcount); goto done; }
    for (size_t p = 0; p < n; p++) {
        pid[p] = colour_id(pov.pix + p * (size_t)pov.channels, rg->nobjects, (const unsigned char (*)[3])pal);
        if (pid[p] > 0) pcount[pid[p] - 1]++;
    }
    long differ = 0, inner = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t p = (size_t)y * (size_t)w + (size_t)x;
            int a = r.ids[p] > rg->nobjects ? -2 : r.ids[p];
            if (a == pid[p]) continue;
            differ++;
            int edge = 0;
            for (int dy = -1; dy <= 1 && !edge; dy++)
                for (int dx = -1; dx <= 1 && !edge; dx++) {
                    int xx = x + dx, yy = y + dy;
                    if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                    size_t q = (size_t)yy * (size_t)w + (size_t)xx;
                    if (r.ids[q] != r.ids[p] || pid[q] != pid[p]) edge = 1;
                }
            if (!edge) inner++;
        }
    printf("signature: %ld of %zu pixels differ (%.3f %%), %ld away from object edges (%.3f %%)\n",
           differ, n, 100.0 * (double)differ / (double)n, inner, 100.0 * (double)inner / (double)n);
    for (int i = 0; i < rg->nobjects; i++)
        if (r.count[i] != pcount[i]) {
            char loc[512];
            sig_location(&r, rg->objects[i], loc, sizeof loc);
            printf("  object %d %s %s: prt %ld pixels, povray %ld\n", i + 1,
                   rg_kind_name(rg->objects[i]->kind),
                   loc, r.count[i], pcount[i]);
        }
    int pass = (double)inner <= 0.001 * (double)n;
    printf("result %s\n", pass ? "PASS" : "FAIL");
    rc = pass ? 0 : 1;
    free(pid);
    free(pcount);
done:
    img_free(&pov);
    free(pal);
    if (temp) {
        unlink(flat);
        unlink(png);
        unlink(log);
        rmdir(dir);
    }
    sig_free(&r);
    return rc;
}

int cli_signature_compare_main(int argc, char **argv)
{
    char **rest = calloc((size_t)argc + 1, sizeof *rest);
    if (!rest) return 1;
    int nrest = 0;
    for (int i = 0; i < argc; i++)
        if (i < 2 || strcmp(argv[i], "--signature") != 0) rest[nrest++] = argv[i];
    CliOptions o;
    cli_options_init(&o);
    int rc = cli_parse_args(&o, nrest, rest);
    if (rc == 0 && !o.input) {
        fputs("prt: compare --signature needs a scene file\n", stderr);
        rc = 2;
    }
    if (rc == 0) rc = compare_signature(&o);
    cli_options_free(&o);
    free(rest);
    return rc;
}
