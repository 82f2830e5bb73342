/* repl.c — prt -i / prt repl: a live scene fed fragment by fragment, with commands, undo and renders. */
#include "cli/repl.h"
#include "cli/options.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <setjmp.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <wchar.h>
#include <locale.h>

#include <histedit.h>

#include "eval/eval.h"
#include "lexer/diag.h"
#include "lexer/source.h"
#include "parser/arena.h"
#include "parser/ast.h"
#include "parser/parse.h"
#include "render/img.h"
#include "render/render.h"
#include "render/raytree.h"

#define REPL_PROMPT "prt> "
#define REPL_PROMPT2 "...> "

/* The only process state, as a signal handler can reach nothing else: Ctrl-C sets
 * repl_cancel (the tracer and the evaluator's loop/macro hook read it); a second Ctrl-C while a
 * fragment is still evaluating (somewhere without a hook) abandons it through repl_jmp (the scene is then restored from
 * the snapshot taken before the fragment). */
static volatile int repl_cancel;
static volatile sig_atomic_t repl_in_eval;
static sigjmp_buf repl_jmp;

static void on_sigint(int sig)
{
    (void)sig;
    if (repl_in_eval && repl_cancel) {
        repl_in_eval = 0;
        siglongjmp(repl_jmp, 1);
    }
    repl_cancel = 1;
}

static void install_sigint(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_sigint;
    sa.sa_flags = 0;            /* no SA_RESTART: a read at the prompt returns EINTR */
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
}

#define CMDERR(...) (r->failed = 1, fprintf(stderr, __VA_ARGS__))

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

typedef struct Frag {
    char *text;             /* as typed, top-level print-only expressions blanked */
    int line;               /* first input line */
    EvSnapshot *before;     /* the scene before it (for .undo) */
} Frag;

typedef struct Repl {
    SrcSet *src;
    Diag *diag;
    Ev *ev;
    Arena *arena;           /* fragment ASTs (macros and functions keep pointing into them) */
    char *scene;            /* the loaded scene file (absolute), or NULL */
    Frag *frags;
    int nfrags, capfrags;
    int width, height, antialias, threads;
    int texture_filter;     /* --texture-filter=mipmap */
    CliStrList incdirs;
    int tty_in, tty_out;
    int line;               /* input lines read so far */
    /* timings: evaluation since the last render, and the last render's phases */
    double eval_since, t_eval, t_scene, t_trace, t_build, t_write, t_total;
    int nthreads, have_time;
    char *last_file;
    EditLine *el;
    History *hist;
    char *histfile;
    char *self;             /* this program, for .compare */
    int failed;             /* some fragment or command failed (exit status 1 when piped) */
} Repl;

/* ---- setup ---------------------------------------------------------------------------- */

static void drop_frags(Repl *r)
{
    for (int i = 0; i < r->nfrags; i++) {
        free(r->frags[i].text);
        ev_snapshot_free(r->frags[i].before);
    }
    r->nfrags = 0;
}

/* A fresh evaluator, with `scene` evaluated into it when given. On failure (errors printed)
 * returns -1 and leaves the session as it was. */
static int new_session(Repl *r, const char *scene)
{
    SrcSet *src = src_new();
    Diag *diag = diag_new(src, stderr);
    cli_setup_includes(src, &r->incdirs);
    EvOptions eo;
    memset(&eo, 0, sizeof eo);
    eo.image_width = r->width;
    eo.image_height = r->height;
    eo.debug_out = stderr;
    eo.cancel = &repl_cancel;
    Ev *ev = ev_new(src, diag, &eo);
    char *abs = NULL;
    if (scene) {
        abs = realpath(scene, NULL);
        if (!abs) {
            CMDERR("prt: cannot read scene file '%s': %s\n", scene, strerror(errno));
            goto fail;
        }
        repl_cancel = 0;
        repl_in_eval = 1;
        if (sigsetjmp(repl_jmp, 1) != 0) {
            CMDERR("%s", "prt: interrupted, scene not loaded\n");
            goto fail;
        }
        double t0 = now();
        int rc = ev_run_file(ev, abs);
        repl_in_eval = 0;
        r->eval_since = now() - t0;
        if (rc != 0 || diag_errors(diag) > 0) {
            CMDERR("prt: %s: scene not loaded\n", scene);
            goto fail;
        }
    }
    drop_frags(r);
    if (r->ev) ev_free(r->ev);
    if (r->diag) diag_free(r->diag);
    if (r->src) src_free(r->src);
    r->ev = ev;
    r->diag = diag;
    r->src = src;
    free(r->scene);
    r->scene = abs;
    if (!scene) r->eval_since = 0;
    return 0;
fail:
    repl_in_eval = 0;
    free(abs);
    ev_free(ev);
    diag_free(diag);
    src_free(src);
    return -1;
}

/* ---- input ------------------------------------------------------------------------------ */

static const char *prompt_text = REPL_PROMPT;
static char *el_prompt(EditLine *el)
{
    (void)el;
    return (char *)prompt_text;
}

/* libedit's own reader retries a read interrupted by a signal: this one gives up when
 * Ctrl-C was pressed, so el_gets returns and the prompt starts again. */
static int repl_getc(EditLine *el, wchar_t *wc)
{
    (void)el;
    mbstate_t st;
    memset(&st, 0, sizeof st);
    for (;;) {
        char ch;
        ssize_t n = read(STDIN_FILENO, &ch, 1);
        if (n == 0) return 0;
        if (n < 0) {
            if (errno == EINTR && !repl_cancel) continue;
            return -1;
        }
        wchar_t w;
        size_t k = mbrtowc(&w, &ch, 1, &st);
        if (k == (size_t)-2) continue;               /* more bytes of this character */
        if (k == (size_t)-1) { memset(&st, 0, sizeof st); w = (unsigned char)ch; }
        *wc = w;
        return 1;
    }
}

static void open_editline(Repl *r, const char *argv0)
{
    r->el = el_init(argv0, stdin, stdout, stderr);
    if (!r->el) return;
    r->hist = history_init();
    HistEvent he;
    history(r->hist, &he, H_SETSIZE, 1000);
    history(r->hist, &he, H_SETUNIQUE, 1);
    const char *home = getenv("HOME");
    if (home && *home) {
        size_t n = strlen(home) + 20;
        r->histfile = malloc(n);
        if (r->histfile) {
            snprintf(r->histfile, n, "%s/.prt_history", home);
            history(r->hist, &he, H_LOAD, r->histfile);
        }
    }
    el_set(r->el, EL_PROMPT, el_prompt);
    el_set(r->el, EL_EDITOR, "emacs");
    el_set(r->el, EL_HIST, history, r->hist);
    el_set(r->el, EL_SIGNAL, 1);
    el_set(r->el, EL_GETCFN, repl_getc);
    el_source(r->el, NULL);
}

static void close_editline(Repl *r)
{
    if (r->hist) {
        HistEvent he;
        if (r->histfile) history(r->hist, &he, H_SAVE, r->histfile);
        history_end(r->hist);
    }
    if (r->el) el_end(r->el);
    free(r->histfile);
}

/* One input line (malloc'd, no newline), NULL at end of input. *interrupted is set when
 * Ctrl-C was pressed at the prompt. */
static char *read_line(Repl *r, const char *prompt, int *interrupted)
{
    *interrupted = 0;
    if (r->el) {
        prompt_text = prompt;
        int n = 0;
        repl_cancel = 0;
        const char *s = el_gets(r->el, &n);
        if (repl_cancel) {
            repl_cancel = 0;
            *interrupted = 1;
            return NULL;
        }
        if (!s || n <= 0) return NULL;
        char *line = strdup(s);
        size_t len = strlen(line);
        while (len && (line[len - 1] == '\n' || line[len - 1] == '\r')) line[--len] = 0;
        if (len && r->hist) {
            HistEvent he;
            history(r->hist, &he, H_ENTER, line);
            if (r->histfile) history(r->hist, &he, H_SAVE, r->histfile);
        }
        return line;
    }
    char *line = NULL;
    size_t cap = 0;
    ssize_t n;
    for (;;) {
        errno = 0;
        n = getline(&line, &cap, stdin);
        if (n < 0 && errno == EINTR && !feof(stdin)) {
            clearerr(stdin);
            if (repl_cancel) { repl_cancel = 0; *interrupted = 1; free(line); return NULL; }
            continue;
        }
        break;
    }
    if (n < 0) { free(line); return NULL; }
    while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r')) line[--n] = 0;
    return line;
}

/* ---- fragments -------------------------------------------------------------------------- */

/* Whether text parses to the end without running out inside an open construct. The trial
 * parse has its own source set and a throwaway Diag: its messages are not shown. */
static int is_incomplete(const char *text)
{
    SrcSet *ts = src_new();
    uint32_t id = src_add_text(ts, "<stdin>", text, strlen(text));
    char *mb = NULL;
    size_t ms = 0;
    FILE *mf = open_memstream(&mb, &ms);
    Diag *d = diag_new(ts, mf ? mf : stderr);
    Arena *a = arena_new();
    Ast *ast = NULL;
    PrsStatus st = prs_parse(a, ts, d, id, &ast);
    arena_free(a);
    diag_free(d);
    if (mf) fclose(mf);
    free(mb);
    src_free(ts);
    return st == PRS_INCOMPLETE;
}

/* A top-level expression that only prints (a user macro call may place objects: kept). */
static int print_only(Repl *r, const Ast *it)
{
    if (!ev_item_is_expr(it)) return 0;
    if (it->kind == A_CALL && it->str && ev_is_macro_name(r->ev, it->str)) return 0;
    return 1;
}

static void push_frag(Repl *r, char *text, int line, EvSnapshot *before)
{
    if (r->nfrags == r->capfrags) {
        r->capfrags = r->capfrags ? r->capfrags * 2 : 16;
        Frag *nf = realloc(r->frags, sizeof *nf * (size_t)r->capfrags);
        if (!nf) abort();
        r->frags = nf;
    }
    r->frags[r->nfrags++] = (Frag){text, line, before};
}

/* Evaluates one complete fragment (text holds its lines, the first being input line `line`). */
static void run_fragment(Repl *r, const char *text, int line)
{
    size_t tlen = strlen(text), pad = (size_t)(line > 1 ? line - 1 : 0);
    /* padded with newlines so that messages give the line of the whole input */
    char *padded = malloc(pad + tlen + 1);
    if (!padded) abort();
    memset(padded, '\n', pad);
    memcpy(padded + pad, text, tlen + 1);
    uint32_t id = src_add_text(r->src, "<stdin>", padded, pad + tlen);
    free(padded);

    diag_reset_counts(r->diag);
    double t0 = now();
    Ast *ast = NULL;
    PrsStatus st = prs_parse(r->arena, r->src, r->diag, id, &ast);
    if (st != PRS_OK || !ast || diag_errors(r->diag) > 0) {
        if (st == PRS_INCOMPLETE && diag_errors(r->diag) == 0) {
            uint32_t end = (uint32_t)(pad + tlen);
            diag_error(r->diag, (Span){id, end, end}, "unexpected end of input");
        }
        r->failed = 1;
        fflush(stderr);
        return;
    }
    int keep = 0;
    for (uint32_t i = 0; i < ast->nkids; i++)
        if (!print_only(r, ast->kids[i])) keep = 1;

    EvSnapshot *snap = ev_snapshot(r->ev);
    volatile int rc = -1;
    repl_cancel = 0;
    repl_in_eval = 1;
    if (sigsetjmp(repl_jmp, 1) == 0) {
        rc = ev_run_fragment(r->ev, ast, stdout, NULL, NULL);
        repl_in_eval = 0;
    } else {
        fflush(stdout);
        CMDERR("%s", "prt: interrupted, the scene is as it was before the fragment\n");
        rc = -2;
    }
    repl_in_eval = 0;
    fflush(stdout);
    if (rc != 0 || diag_errors(r->diag) > 0) {
        r->failed = 1;
        ev_restore(r->ev, snap);
        fflush(stderr);
        return;
    }
    r->eval_since += now() - t0;
    if (!keep) {
        ev_snapshot_free(snap);
        return;
    }
    /* the text kept for .save: print-only top-level expressions blanked */
    char *kept = strdup(text);
    for (uint32_t i = 0; i < ast->nkids; i++) {
        const Ast *it = ast->kids[i];
        if (!print_only(r, it) || it->span.file != id) continue;
        for (uint32_t b = it->span.beg; b < it->span.end && b >= pad && b - pad < tlen; b++)
            if (kept[b - pad] != '\n') kept[b - pad] = ' ';
    }
    push_frag(r, kept, line, snap);
}

/* ---- commands --------------------------------------------------------------------------- */

static void cmd_help(void)
{
    fputs("Type SDL (declarations, directives, objects, lights, camera, macro calls): each\n"
          "fragment is evaluated into the live scene when its braces and #...#end balance.\n"
          "A bare expression prints its value. An error leaves the scene as it was.\n"
          "Commands:\n"
          "  .help                  this list\n"
          "  .render [WxH] [FILE]   render the scene to FILE (preview on a terminal)\n"
          "  .show NAME             the value or description of an identifier\n"
          "  .objects               the objects and lights in the scene, with source locations\n"
          "  .undo                  drop the last fragment\n"
          "  .reset                 drop every fragment (back to the loaded scene)\n"
          "  .load FILE             start again from scene FILE\n"
          "  .save FILE             write the session as a .pov file rendering the same scene\n"
          "  .time                  evaluation, build and trace times of the last render\n"
          "  .trace X Y [json]      the ray tree of pixel X,Y (from the top left) of a render\n"
          "  .compare [WxH]         render the session with POV-Ray and prt and compare\n"
          "  .quit                  leave (as does end of input)\n"
          "Ctrl-C interrupts a render or an evaluation (press it twice if one does not stop).\n", stdout);
}

/* Parses "WxH" into w, h; returns 0, or -1. */
static int parse_size(const char *s, int *w, int *h)
{
    char *end;
    long a = strtol(s, &end, 10);
    if (end == s || (*end != 'x' && *end != 'X')) return -1;
    const char *p = end + 1;
    long b = strtol(p, &end, 10);
    if (end == p || *end) return -1;
    if (a < 1 || b < 1 || a > 16384 || b > 16384) return -1;
    *w = (int)a;
    *h = (int)b;
    return 0;
}

static char *default_image(const Repl *r)
{
    if (r->last_file) return strdup(r->last_file);
    if (!r->scene) return strdup("repl.png");
    const char *base = strrchr(r->scene, '/');
    base = base ? base + 1 : r->scene;
    size_t n = strlen(base);
    const char *dot = strrchr(base, '.');
    if (dot) n = (size_t)(dot - base);
    char *s = malloc(n + 5);
    if (!s) abort();
    memcpy(s, base, n);
    memcpy(s + n, ".png", 5);
    return s;
}

static void cmd_render(Repl *r, char **args, int nargs)
{
    int w = r->width, h = r->height;
    const char *file = NULL;
    for (int i = 0; i < nargs; i++) {
        if (isdigit((unsigned char)args[i][0]) && strchr(args[i], 'x') && !file) {
            if (parse_size(args[i], &w, &h) != 0) {
                CMDERR(".render: bad size '%s' (expected WxH, e.g. 320x240)\n", args[i]);
                return;
            }
        } else if (!file) {
            file = args[i];
        } else {
            CMDERR("%s", ".render: usage: .render [WxH] [FILE]\n");
            return;
        }
    }
    char *out = file ? strdup(file) : default_image(r);
    if (!cli_ext_type(out)) {
        CMDERR(".render: '%s' does not end with an image extension (.png, .tga, .ppm, ...)\n",
                out);
        free(out);
        return;
    }
    double t0 = now();
    diag_reset_counts(r->diag);
    const RgScene *rg = ev_scene(r->ev);
    double t1 = now();
    if (!rg || diag_errors(r->diag) > 0) {
        CMDERR("%s", ".render: the scene cannot be rendered\n");
        free(out);
        return;
    }
    cli_check_scene(rg, r->diag);
    RtOptions ro;
    rt_options_default(&ro);
    ro.width = w;
    ro.height = h;
    ro.antialias = r->antialias;
    ro.threads = r->threads;
    ro.texture_filter = r->texture_filter;
    ro.quiet = 1;
    ro.progress = r->tty_out && isatty(STDERR_FILENO);
    ro.cancel = &repl_cancel;
    char t = cli_ext_type(out);
    if (t == 'E' || t == 'H') ro.file_gamma = 1.0;
    size_t n = (size_t)w * (size_t)h;
    float *pix = calloc(n * 4, sizeof(float));
    if (!pix) {
        CMDERR(".render: out of memory for a %dx%d image\n", w, h);
        free(out);
        return;
    }
    RtStats st;
    memset(&st, 0, sizeof st);
    repl_cancel = 0;
    if (rt_render(rg, &ro, pix, &st) != 0) {
        repl_cancel = 0;
        CMDERR("%s", ".render: interrupted\n");
        free(pix);
        free(out);
        return;
    }
    double t2 = now();
    float *rgb = malloc(n * 3 * sizeof(float));
    if (!rgb) abort();
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < 3; c++) rgb[i * 3 + (size_t)c] = pix[i * 4 + (size_t)c];
    ImgBuf img = {w, h, 3, rgb};
    char err[1024];
    int wrc = img_write(out, &img, err, sizeof err);
    free(rgb);
    double t3 = now();
    if (wrc != 0) {
        CMDERR(".render: %s\n", err);
    } else {
        r->t_eval = r->eval_since;
        r->t_scene = t1 - t0;
        r->t_build = st.build_seconds;
        r->t_trace = st.trace_seconds;
        r->t_write = t3 - t2;
        r->t_total = t3 - t0;
        r->nthreads = st.threads_used;
        r->have_time = 1;
        r->eval_since = 0;
        free(r->last_file);
        r->last_file = strdup(out);
        if (r->tty_out) {
            int cols, rows;
            cli_term_size(STDOUT_FILENO, &cols, &rows);
            cli_preview(stdout, pix, w, h, cols, rows > 4 ? rows - 3 : rows);
        }
        printf("rendered %dx%d to %s in %.3f s\n", w, h, out, t3 - t0);
    }
    free(pix);
    free(out);
}

/* .trace X Y [json]: the ray tree of one pixel of the image .render would make. */
static void cmd_trace(Repl *r, char **args, int nargs)
{
    int json = nargs == 3 && !strcmp(args[2], "json");
    char *end;
    long x = -1, y = -1;
    if (nargs == 2 || json) {
        x = strtol(args[0], &end, 10);
        if (end == args[0] || *end) x = -1;
        y = strtol(args[1], &end, 10);
        if (end == args[1] || *end) y = -1;
    }
    if (x < 0 || y < 0) {
        CMDERR("%s", ".trace: usage: .trace X Y [json]\n");
        return;
    }
    if (x >= r->width || y >= r->height) {
        CMDERR(".trace: pixel %ld,%ld is outside the %dx%d image\n", x, y, r->width, r->height);
        return;
    }
    diag_reset_counts(r->diag);
    const RgScene *rg = ev_scene(r->ev);
    if (!rg || diag_errors(r->diag) > 0) {
        CMDERR("%s", ".trace: the scene cannot be rendered\n");
        return;
    }
    RtOptions ro;
    rt_options_default(&ro);
    ro.width = r->width;
    ro.height = r->height;
    ro.antialias = r->antialias;
    ro.texture_filter = r->texture_filter;
    RtRecorder *rec = rt_rec_new();
    if (!rec || rt_trace_pixel(rg, &ro, (int)x, (int)y, rec) != 0) {
        CMDERR("%s", ".trace: the scene could not be prepared for tracing\n");
        rt_rec_free(rec);
        return;
    }
    if (json)
        rt_rec_print_json(stdout, rec, rg, r->src);
    else
        rt_rec_print_text(stdout, rec, rg, r->src);
    rt_rec_free(rec);
}

static void cmd_time(Repl *r)
{
    if (!r->have_time) {
        CMDERR("%s", ".time: nothing rendered yet\n");
        return;
    }
    printf("parse+eval: %8.3f s   (fragments since the previous render)\n", r->t_eval);
    printf("scene:      %8.3f s\n", r->t_scene);
    printf("build:      %8.3f s\n", r->t_build);
    printf("trace:      %8.3f s   using %d thread(s)\n", r->t_trace, r->nthreads);
    printf("write:      %8.3f s\n", r->t_write);
    printf("render:     %8.3f s   (scene + trace + write)\n", r->t_total);
    printf("total:      %8.3f s   (parse+eval + render)\n", r->t_eval + r->t_total);
}

static void print_loc(Repl *r, Span sp)
{
    const SrcFile *f = sp.file != SRC_NONE ? src_get(r->src, sp.file) : NULL;
    if (!f) { fputs("(built in)", stdout); return; }
    int line, col;
    src_linecol(r->src, sp.file, sp.beg, &line, &col);
    printf("%s:%d:%d", f->path, line, col);
}

static void cmd_objects(Repl *r)
{
    const RgScene *s = ev_scene(r->ev);
    if (!s) return;
    printf("%d object(s), %d light(s)\n", s->nobjects, s->nlights);
    for (int i = 0; i < s->nobjects; i++) {
        const RgObject *o = s->objects[i];
        printf("  %3d  %-14s ", i + 1, rg_kind_name(o->kind));
        print_loc(r, o->span);
        if (o->nkids) printf("  (%d children)", o->nkids);
        putchar('\n');
    }
    for (int i = 0; i < s->nlights; i++) {
        const RgLight *l = &s->lights[i];
        printf("  L%-3d %-14s ", i + 1,
               l->kind == RG_LIGHT_SPOT ? "spotlight" : l->kind == RG_LIGHT_PARALLEL ? "parallel" : "light_source");
        print_loc(r, l->span);
        putchar('\n');
    }
}

static void first_line(const char *text, char *buf, size_t n)
{
    while (*text == ' ' || *text == '\t' || *text == '\n') text++;
    size_t i = 0;
    while (text[i] && text[i] != '\n' && i + 4 < n) { buf[i] = text[i]; i++; }
    if (text[i] && text[i] != '\n') { memcpy(buf + i, "...", 3); i += 3; }
    buf[i] = 0;
}

static void cmd_undo(Repl *r)
{
    if (r->nfrags == 0) {
        CMDERR("%s", ".undo: nothing to undo\n");
        return;
    }
    Frag *f = &r->frags[--r->nfrags];
    ev_restore(r->ev, f->before);
    char buf[64];
    first_line(f->text, buf, sizeof buf);
    printf("undone: %s\n", buf);
    free(f->text);
}

static void cmd_reset(Repl *r)
{
    if (r->nfrags > 0) {
        ev_restore(r->ev, r->frags[0].before);
        r->frags[0].before = NULL;
    }
    drop_frags(r);
    printf("reset to %s\n", r->scene ? r->scene : "an empty scene");
}

/* Writes the session (the scene's #include, then the fragments kept) to path. */
static int save_session(Repl *r, const char *path)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        CMDERR(".save: cannot write '%s': %s\n", path, strerror(errno));
        return -1;
    }
    fputs("// prt REPL session: the scene file, then the fragments kept\n", f);
    if (r->scene) fprintf(f, "#include \"%s\"\n", r->scene);
    for (int i = 0; i < r->nfrags; i++) {
        const char *t = r->frags[i].text;
        fputs(t, f);
        size_t n = strlen(t);
        if (n == 0 || t[n - 1] != '\n') fputc('\n', f);
    }
    if (fclose(f) != 0) {
        CMDERR(".save: cannot write '%s': %s\n", path, strerror(errno));
        return -1;
    }
    return 0;
}

static void cmd_compare(Repl *r, char **args, int nargs)
{
    int w = r->width, h = r->height;
    if (nargs > 1 || (nargs == 1 && parse_size(args[0], &w, &h) != 0)) {
        CMDERR("%s", ".compare: usage: .compare [WxH]\n");
        return;
    }
    char path[64];
    snprintf(path, sizeof path, "prt-repl-%ld.pov", (long)getpid());
    if (save_session(r, path) != 0) return;
    CliOptions o;
    cli_options_init(&o);
    o.mode = CLI_COMPARE;
    free(o.input);
    o.input = strdup(path);
    o.width = w;
    o.height = h;
    o.antialias = r->antialias;
    if (r->scene) {
        char *dir = strdup(r->scene);
        char *sl = strrchr(dir, '/');
        if (sl) { *sl = 0; cli_strlist_add(&o.include_dirs, *dir ? dir : "/"); }
        free(dir);
    }
    for (int i = 0; i < r->incdirs.n; i++) cli_strlist_add(&o.include_dirs, r->incdirs.v[i]);
    fflush(stdout);
    if (cli_run_compare(&o, r->self) != 0) r->failed = 1;
    fflush(stdout);
    cli_options_free(&o);
    unlink(path);
    install_sigint();
}

/* Splits a command line into words in place (no quoting: file names without spaces). */
static int split_words(char *s, char **w, int max)
{
    int n = 0;
    for (;;) {
        while (*s == ' ' || *s == '\t') s++;
        if (!*s) break;
        if (n == max) return -1;
        w[n++] = s;
        while (*s && *s != ' ' && *s != '\t') s++;
        if (*s) *s++ = 0;
    }
    return n;
}

/* Returns 1 when the session should end. */
static int run_command(Repl *r, char *line)
{
    char *w[8];
    int n = split_words(line, w, 8);
    if (n <= 0) {
        CMDERR("%s", "prt: too many words in the command\n");
        return 0;
    }
    const char *c = w[0] + 1;
    char **args = w + 1;
    int nargs = n - 1;
    if (!strcmp(c, "help")) cmd_help();
    else if (!strcmp(c, "quit") || !strcmp(c, "exit") || !strcmp(c, "q")) return 1;
    else if (!strcmp(c, "render")) cmd_render(r, args, nargs);
    else if (!strcmp(c, "show")) {
        if (nargs != 1) CMDERR("%s", ".show: usage: .show NAME\n");
        else if (ev_show(r->ev, args[0], stdout) != 0)
            CMDERR(".show: '%s' is not defined\n", args[0]);
    } else if (!strcmp(c, "objects")) {
        if (nargs) CMDERR("%s", ".objects: usage: .objects\n");
        else cmd_objects(r);
    } else if (!strcmp(c, "undo")) {
        if (nargs) CMDERR("%s", ".undo: usage: .undo\n");
        else cmd_undo(r);
    } else if (!strcmp(c, "reset")) {
        if (nargs) CMDERR("%s", ".reset: usage: .reset\n");
        else cmd_reset(r);
    } else if (!strcmp(c, "load")) {
        if (nargs != 1) CMDERR("%s", ".load: usage: .load FILE\n");
        else if (new_session(r, args[0]) == 0) printf("loaded %s\n", r->scene);
    } else if (!strcmp(c, "save")) {
        if (nargs != 1) CMDERR("%s", ".save: usage: .save FILE\n");
        else if (save_session(r, args[0]) == 0)
            printf("saved %d fragment(s) to %s\n", r->nfrags, args[0]);
    } else if (!strcmp(c, "time")) {
        if (nargs) CMDERR("%s", ".time: usage: .time\n");
        else cmd_time(r);
    } else if (!strcmp(c, "trace")) cmd_trace(r, args, nargs);
    else if (!strcmp(c, "compare")) cmd_compare(r, args, nargs);
    else CMDERR("prt: unknown command '.%s' (.help lists the commands)\n", c);
    return 0;
}

static int is_command(const char *line)
{
    while (*line == ' ' || *line == '\t') line++;
    return line[0] == '.' && isalpha((unsigned char)line[1]);
}

static int only_space(const char *s)
{
    for (; *s; s++)
        if (!isspace((unsigned char)*s)) return 0;
    return 1;
}

/* ---- main ------------------------------------------------------------------------------- */

static int usage(void)
{
    fputs("prt: usage: prt -i [+WW] [+HH] [+A] [+LDIR] [--texture-filter=mipmap|none] [scene.pov]\n",
          stderr);
    return 2;
}

int repl_main(int argc, char **argv)
{
    Repl r;
    memset(&r, 0, sizeof r);
    r.width = 320;
    r.height = 240;
    const char *scene = NULL;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        char *end;
        if (!strcmp(a, "--texture-filter=mipmap") || !strcmp(a, "--texture-filter=none")) {
            r.texture_filter = a[17] == 'm';
        } else if ((a[0] == '+' || a[0] == '-') && (a[1] == 'W' || a[1] == 'w') && a[2] != 'T' && a[2] != 't') {
            long v = strtol(a + 2, &end, 10);
            if (end == a + 2 || *end || v < 1 || v > 16384) return usage();
            r.width = (int)v;
        } else if ((a[0] == '+' || a[0] == '-') && (a[1] == 'H' || a[1] == 'h')) {
            long v = strtol(a + 2, &end, 10);
            if (end == a + 2 || *end || v < 1 || v > 16384) return usage();
            r.height = (int)v;
        } else if ((a[0] == '+' || a[0] == '-') && (a[1] == 'A' || a[1] == 'a') && !a[2]) {
            r.antialias = a[0] == '+';
        } else if ((a[0] == '+' && (a[1] == 'L' || a[1] == 'l') && a[2]) ||
                   (a[0] == '-' && a[1] == 'I' && a[2])) {
            cli_strlist_add(&r.incdirs, a + 2);
        } else if (a[0] == '+' && (a[1] == 'W' || a[1] == 'w') && (a[2] == 'T' || a[2] == 't')) {
            long v = strtol(a + 3, &end, 10);
            if (end == a + 3 || *end || v < 0) return usage();
            r.threads = (int)v;
        } else if (a[0] == '-' || a[0] == '+' || scene) {
            return usage();
        } else {
            scene = a;
        }
    }
    char self[PATH_MAX];
    ssize_t sn = readlink("/proc/self/exe", self, sizeof self - 1);
    if (sn > 0) self[sn] = 0;
    else snprintf(self, sizeof self, "prt");
    r.self = self;
    r.tty_in = isatty(STDIN_FILENO);
    if (r.tty_in) setlocale(LC_CTYPE, "");
    r.tty_out = isatty(STDOUT_FILENO);
    r.arena = arena_new();
    img_preload();          /* the image module loads while the scene is read and typed */
    install_sigint();
    if (new_session(&r, scene) != 0) {
        if (new_session(&r, NULL) != 0) return 1;
    }
    if (r.tty_in) {
        open_editline(&r, "prt");
        if (scene && r.scene) printf("loaded %s (.help lists the commands)\n", r.scene);
        else puts("prt interactive session (.help lists the commands)");
    }

    char *buf = NULL;
    size_t blen = 0;
    int bline = 0;
    for (;;) {
        int intr = 0;
        char *line = read_line(&r, blen ? REPL_PROMPT2 : REPL_PROMPT, &intr);
        if (intr) {
            if (r.tty_in) fputs("^C\n", stdout);
            blen = 0;
            continue;
        }
        if (!line) {
            if (r.tty_in) putchar('\n');
            if (blen && !only_space(buf)) run_fragment(&r, buf, bline);
            break;
        }
        r.line++;
        if (is_command(line)) {
            if (blen && !only_space(buf)) {
                r.failed = 1;
                fprintf(stderr, "prt: the incomplete fragment from line %d was discarded\n", bline);
            }
            blen = 0;
            int quit = run_command(&r, line);
            free(line);
            fflush(stdout);
            fflush(stderr);
            if (quit) break;
            continue;
        }
        size_t ln = strlen(line);
        if (blen == 0) bline = r.line;
        char *nb = realloc(buf, blen + ln + 2);
        if (!nb) abort();
        buf = nb;
        memcpy(buf + blen, line, ln);
        blen += ln;
        buf[blen++] = '\n';
        buf[blen] = 0;
        free(line);
        if (only_space(buf)) { blen = 0; continue; }
        if (is_incomplete(buf)) continue;
        run_fragment(&r, buf, bline);
        blen = 0;
        fflush(stdout);
    }
    free(buf);
    close_editline(&r);
    drop_frags(&r);
    free(r.frags);
    ev_free(r.ev);
    diag_free(r.diag);
    src_free(r.src);
    arena_free(r.arena);
    free(r.scene);
    free(r.last_file);
    cli_strlist_free(&r.incdirs);
    img_preload_wait();
    return r.failed && !r.tty_in ? 1 : 0;
}
