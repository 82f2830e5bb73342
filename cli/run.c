/* run.c — the render pipeline (scene -> eval -> rt_render -> image file), its summary, the --dump modes. */
#include "cli/options.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "eval/eval.h"
#include "lexer/diag.h"
#include "lexer/source.h"
#include "parser/arena.h"
#include "parser/ast.h"
#include "parser/parse.h"
#include "render/img.h"
#include "render/render.h"
#include "render/raytree.h"
#include "render/scene_check.h"


/* The one piece of process state: set by SIGINT/SIGTERM, read by the tracer through
 * RtOptions.cancel. A signal handler can reach nothing else. */
static volatile int cli_cancel;

static void on_signal(int sig)
{
    (void)sig;
    cli_cancel = 1;
}

static void install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = (int)SA_RESETHAND; /* a second interrupt ends prt at once */
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Include path: the +L/-I directories, then $POVINC (':'-separated), then the standard one. */
void cli_setup_includes(SrcSet *src, const CliStrList *dirs)
{
    for (int i = 0; i < dirs->n; i++)
        src_add_include_dir(src, dirs->v[i]);
    const char *env = getenv("POVINC");
    if (env && *env) {
        char *copy = strdup(env), *save = NULL;
        if (copy)
            for (char *d = strtok_r(copy, ":", &save); d; d = strtok_r(NULL, ":", &save))
                src_add_include_dir(src, d);
        free(copy);
    }
    src_add_include_dir(src, CLI_STD_INCLUDE);
}

/* Checks that the scene file can be read; prints the error and returns NULL when not. */
static char *open_scene(const CliOptions *o)
{
    char *path = cli_scene_path(o->input);
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "prt: cannot read scene file '%s': %s\n", o->input, strerror(errno));
        free(path);
        return NULL;
    }
    fclose(f);
    return path;
}

/* frame: the animation frame evaluated (cli/anim.c; -1: the plan's first, or the one image) */
static void ev_options(const CliOptions *o, int frame, EvOptions *eo)
{
    CliAnim an;
    cli_anim_plan(o, &an);
    memset(eo, 0, sizeof *eo);
    cli_anim_eval_options(o, &an, frame < 0 ? an.start : frame, eo);
    eo->image_width = o->width;
    eo->image_height = o->height;
    eo->declares = (const char *const *)o->declares.v;
    eo->ndeclares = o->declares.n;
    eo->quiet = o->quiet;
    eo->debug_out = stderr;
}

/* Pixel index (0-based) of a +SR/+ER/+SC/+EC value: pixels from 1, or a fraction below 1. */
/* The source set (with the include path) and the error printer every mode starts from. */
static Diag *new_diag(const CliOptions *o, SrcSet **src)
{
    *src = src_new();
    Diag *diag = diag_new(*src, stderr);
    diag_set_quiet_warnings(diag, o->quiet);
    cli_setup_includes(*src, &o->include_dirs);
    return diag;
}

/* ... and the evaluator over them. */
static Ev *new_ev(const CliOptions *o, int frame, SrcSet **src, Diag **diag)
{
    *diag = new_diag(o, src);
    EvOptions eo;
    ev_options(o, frame, &eo);
    return ev_new(*src, *diag, &eo);
}

static int region_index(double v, int size, int is_end)
{
    int i;
    if (v < 1.0)
        i = (int)(v * size) - (is_end ? 1 : 0);
    else
        i = (int)v - 1;
    if (i < 0)
        i = 0;
    if (i > size - 1)
        i = size - 1;
    return i;
}

/* A partial render keeps the full image size with the rest black, as POV-Ray 3.7 writes it. */
static void apply_region(const CliOptions *o, float *pix, int w, int h)
{
    if (o->start_row < 0 && o->end_row < 0 && o->start_col < 0 && o->end_col < 0)
        return;
    int r0 = o->start_row < 0 ? 0 : region_index(o->start_row, h, 0);
    int r1 = o->end_row < 0 ? h - 1 : region_index(o->end_row, h, 1);
    int c0 = o->start_col < 0 ? 0 : region_index(o->start_col, w, 0);
    int c1 = o->end_col < 0 ? w - 1 : region_index(o->end_col, w, 1);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            if (y < r0 || y > r1 || x < c0 || x > c1)
                memset(pix + ((size_t)y * (size_t)w + (size_t)x) * 4, 0, 4 * sizeof(float));
}

static void check_warn(void *ctx, Span at, const char *msg)
{
    diag_warning((Diag *)ctx, at, "%s", msg);
}

void cli_check_scene(const RgScene *s, Diag *diag)
{
    rt_scene_check(s, check_warn, diag);
}

void cli_render_options(const CliOptions *o, RtOptions *ro)
{
    rt_options_default(ro);
    ro->width = o->width;
    ro->height = o->height;
    ro->antialias = o->antialias;
    ro->aa_threshold = o->aa_threshold;
    ro->aa_method = o->aa_method;
    ro->aa_depth = o->aa_depth;
    ro->jitter = o->jitter;
    ro->jitter_amount = o->jitter_amount;
    ro->threads = o->threads;
    ro->quiet = o->quiet;
    ro->alpha = o->alpha;
    ro->texture_filter = o->texture_filter;
}

static void print_summary(const CliOptions *o, const char *scene, const char *out,
                          const RtStats *st, double parse_s, double build_s, double total_s)
{
    const char *rule =
        "----------------------------------------------------------------------------\n";
    uint64_t total = st->camera_rays + st->aa_samples + st->shadow_rays + st->reflected_rays +
                     st->refracted_rays;
    fputs(rule, stderr);
    fprintf(stderr, "Render Statistics for %s\n", scene);
    fprintf(stderr, "Image Resolution %d x %d%s%s\n", o->width, o->height,
            out ? ", written to " : "", out ? out : "");
    fputs(rule, stderr);
    fprintf(stderr, "Camera Rays:     %12llu\n", (unsigned long long)st->camera_rays);
    fprintf(stderr, "AA Samples:      %12llu\n", (unsigned long long)st->aa_samples);
    fprintf(stderr, "Shadow Rays:     %12llu\n", (unsigned long long)st->shadow_rays);
    fprintf(stderr, "Reflected Rays:  %12llu\n", (unsigned long long)st->reflected_rays);
    fprintf(stderr, "Refracted Rays:  %12llu\n", (unsigned long long)st->refracted_rays);
    fprintf(stderr, "Total Rays:      %12llu\n", (unsigned long long)total);
    fputs(rule, stderr);
    fprintf(stderr, "Parse Time:      %12.3f s\n", parse_s);
    fprintf(stderr, "Build Time:      %12.3f s\n", build_s);
    fprintf(stderr, "Trace Time:      %12.3f s   using %d thread(s)", st->trace_seconds,
            st->threads_used);
    if (st->trace_seconds > 0)
        fprintf(stderr, ", %.2f M rays/s", (double)total / st->trace_seconds * 1e-6);
    fputc('\n', stderr);
    fprintf(stderr, "Total Time:      %12.3f s\n", total_s);
    if (o->stats)
        fprintf(stderr, "Left Out:        %s\n", st->left_out[0] ? st->left_out : "nothing");
    fputs(rule, stderr);
}

/* One image: the scene evaluated for `frame` of the animation plan `an` (any frame when the
 * plan is off), written to the output file (numbered as POV-Ray's when animating). */
static int run_render(const CliOptions *o, const CliAnim *an, int frame, double t_start)
{
    char *scene = open_scene(o);
    if (!scene)
        return 1;
    char *out = o->output_to_file ? cli_output_path(o) : NULL;
    if (out && an->on) {
        char *numbered = cli_anim_output(out, frame, an->digits);
        free(out);
        out = numbered;
    }
    if (an->on && !o->quiet)
        fprintf(stderr, "prt: frame %d (%d of %d)%s%s\n", frame, (frame - an->start) / an->step + 1,
                cli_anim_frames(an), out ? ", writing " : "", out ? out : "");
    /* OpenImageIO's ~260 libraries load on a thread while the scene is parsed and traced */
    if (out)
        img_preload();
    install_signals();

    SrcSet *src;
    Diag *diag;
    Ev *ev = new_ev(o, frame, &src, &diag);
    int rc = 1;
    float *pix = NULL;

    if (o->verbose && !o->quiet)
        fprintf(stderr, "prt: rendering %s to %s, %dx%d, antialias %s, %d thread(s)\n", scene,
                out ? out : "(no file)", o->width, o->height, o->antialias ? "on" : "off",
                o->threads);

    double t0 = now();
    if (ev_run_file(ev, scene) != 0 || diag_errors(diag) > 0)
        goto done;
    double t1 = now();
    const RgScene *rg = ev_scene(ev);
    if (rg && diag_errors(diag) == 0)
        cli_check_scene(rg, diag);
    double t2 = now();
    if (!rg || diag_errors(diag) > 0)
        goto done;
    if (cli_cancel) {
        fputs("prt: interrupted\n", stderr);
        rc = 130;
        goto done;
    }

    RtOptions ro;
    cli_render_options(o, &ro);
    ro.progress = !o->quiet && isatty(STDERR_FILENO);
    ro.cancel = &cli_cancel;
    {
        char t = out ? cli_ext_type(out) : 0;
        if (t == 'E' || t == 'H')
            ro.file_gamma = 1.0;        /* OpenEXR and Radiance HDR hold linear light */
    }
    size_t n = (size_t)o->width * (size_t)o->height;
    pix = calloc(n * 4, sizeof(float));
    if (!pix) {
        fprintf(stderr, "prt: out of memory for a %dx%d image\n", o->width, o->height);
        goto done;
    }
    RtStats st;
    memset(&st, 0, sizeof st);
    if (rt_render(rg, &ro, pix, &st) != 0) {
        fputs("prt: interrupted\n", stderr);
        rc = 130;
        goto done;
    }
    apply_region(o, pix, o->width, o->height);
    if (out) {
        ImgBuf img = {o->width, o->height, o->alpha ? 4 : 3, pix};
        if (!o->alpha)
            for (size_t i = 0; i < n; i++)      /* RGBA -> RGB in place (forward is safe) */
                for (int c = 0; c < 3; c++)
                    pix[i * 3 + (size_t)c] = pix[i * 4 + (size_t)c];
        char err[1024];
        if (cli_cancel) {
            fputs("prt: interrupted\n", stderr);
            rc = 130;
            goto done;
        }
        if (img_write(out, &img, err, sizeof err) != 0) {
            fprintf(stderr, "prt: %s\n", err);
            goto done;
        }
    }
    rc = 0;
    if (!o->quiet)
        print_summary(o, scene, out, &st, t1 - t0, (t2 - t1) + st.build_seconds,
                      now() - t_start);

done:
    if (rc == 1 && diag_errors(diag) > 0 && !o->quiet)
        fprintf(stderr, "prt: %d error(s), nothing rendered\n", diag_errors(diag));
    else if (rc == 1 && diag_errors(diag) == 0 && !pix)
        fprintf(stderr, "prt: %s: the scene could not be evaluated\n", scene);
    free(pix);
    ev_free(ev);
    diag_free(diag);
    src_free(src);
    free(out);
    free(scene);
    return rc;
}

int cli_run_render(const CliOptions *o)
{
    double t_start = now();
    CliAnim an;
    cli_anim_plan(o, &an);
    cli_anim_warn(o, &an);
    int rc = 0;
    /* an animation renders every frame of the subset, each parsed afresh, as POV-Ray does */
    for (int f = an.start; rc == 0; f += an.step) {
        rc = run_render(o, &an, f, f == an.start ? t_start : now());
        if (!an.on || f + an.step > an.end)
            break;
    }
    img_preload_wait();     /* whatever the outcome, a load that was started ends before exit */
    return rc;
}

int cli_run_dump(const CliOptions *o)
{
    char *scene = open_scene(o);
    if (!scene)
        return 1;
    SrcSet *src;
    Diag *diag = new_diag(o, &src);
    int rc = 1;
    if (o->mode == CLI_DUMP_GRAPH) {
        EvOptions eo;
        ev_options(o, -1, &eo);
        Ev *ev = ev_new(src, diag, &eo);
        if (ev_run_file(ev, scene) == 0 && diag_errors(diag) == 0) {
            const RgScene *rg = ev_scene(ev);
            if (rg && diag_errors(diag) == 0) {
                bld_dump_scene(stdout, rg);
                rc = 0;
            }
        }
        ev_free(ev);
    } else {
        uint32_t id;
        if (src_load(src, scene, &id) != 0) {
            fprintf(stderr, "prt: cannot read scene file '%s': %s\n", scene, strerror(errno));
        } else if (o->mode == CLI_DUMP_TOKENS) {
            rc = lex_dump_tokens(src, diag, id, stdout) == 0 ? 0 : 1;
        } else {
            Arena *a = arena_new();
            Ast *ast = NULL;
            PrsStatus ps = prs_parse(a, src, diag, id, &ast);
            if (ps == PRS_OK && diag_errors(diag) == 0) {
                ast_dump(stdout, ast, src);
                rc = 0;
            } else if (diag_errors(diag) == 0) {
                fprintf(stderr, "prt: %s: %s\n", scene,
                        ps == PRS_INCOMPLETE ? "unexpected end of file" : "syntax error");
            }
            arena_free(a);
        }
    }
    if (fflush(stdout) != 0 && rc == 0) {
        fprintf(stderr, "prt: cannot write the dump: %s\n", strerror(errno));
        rc = 1;
    }
    diag_free(diag);
    src_free(src);
    free(scene);
    return rc;
}

int cli_run_trace_pixel(const CliOptions *o)
{
    char *scene = open_scene(o);
    if (!scene)
        return 1;
    if (o->trace_x >= o->width || o->trace_y >= o->height) {
        fprintf(stderr, "prt: --trace-pixel %d,%d is outside the %dx%d image\n", o->trace_x,
                o->trace_y, o->width, o->height);
        free(scene);
        return 2;
    }
    SrcSet *src;
    Diag *diag;
    Ev *ev = new_ev(o, -1, &src, &diag);
    int rc = 1;
    RtRecorder *rec = rt_rec_new();
    if (rec && ev_run_file(ev, scene) == 0 && diag_errors(diag) == 0) {
        const RgScene *rg = ev_scene(ev);
        if (rg && diag_errors(diag) == 0) {
            cli_check_scene(rg, diag);
            RtOptions ro;
            cli_render_options(o, &ro);
            if (rt_trace_pixel(rg, &ro, o->trace_x, o->trace_y, rec) == 0) {
                if (o->json)
                    rt_rec_print_json(stdout, rec, rg, src);
                else
                    rt_rec_print_text(stdout, rec, rg, src);
                rc = 0;
            } else {
                fputs("prt: --trace-pixel: the scene could not be prepared for tracing\n", stderr);
            }
        }
    }
    if (rc == 1 && diag_errors(diag) > 0 && !o->quiet)
        fprintf(stderr, "prt: %d error(s), nothing traced\n", diag_errors(diag));
    if (fflush(stdout) != 0 && rc == 0) {
        fprintf(stderr, "prt: cannot write the ray tree: %s\n", strerror(errno));
        rc = 1;
    }
    rt_rec_free(rec);
    ev_free(ev);
    diag_free(diag);
    src_free(src);
    free(scene);
    return rc;
}
