/* eval_test.c — the evaluator's data-driven tests (tests/eval/NAME.test), printed as TAP. */
/* Each case is an SDL fragment with its exact #debug output or exact diagnostics, run through
 * prs_parse and ev_run_ast. `eval_test --bless FILE...` rewrites the expected sections with
 * the actual results (review the diff before committing).
 *
 * A .test file holds cases; text outside cases is commentary:
 *   %% description
 *   SDL lines ...
 *   %%OUT            exact #debug output (default: none)
 *   ...
 *   %%DIAG           exact diagnostics of a successful run (default: none)
 *   ...
 *   %%FAIL           exact diagnostics; the run must fail
 *   ...
 *   %%END
 * `%%DECLARE Name=value` lines in the SDL part become EvOptions.declares (Declare=Name=value).
 * `%%ANIM clock clock_on frame_number initial_frame final_frame initial_clock final_clock
 * clock_delta` sets EvOptions' animation values (as the CLI computes them for a frame).
 * The fragment is registered as "t.pov"; include files come from tests/eval/inc and the
 * standard POV-Ray include directory. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include "lexer/source.h"
#include "lexer/diag.h"
#include "parser/parse.h"
#include "eval/eval.h"

typedef struct Buf { char *s; size_t n, cap; } Buf;

static void buf_add(Buf *b, const char *s, size_t n)
{
    if (b->n + n + 1 > b->cap) {
        b->cap = (b->n + n + 1) * 2;
        b->s = realloc(b->s, b->cap);
        if (!b->s) abort();
    }
    memcpy(b->s + b->n, s, n);
    b->n += n;
    b->s[b->n] = 0;
}

static const char *str_or_empty(const Buf *b) { return b->s ? b->s : ""; }

static int ntests, nfailed, bless;
static char incdir[4096];
static Buf blessed;   /* --bless: the file rewritten with the actual results */

static void show(const char *label, const char *text)
{
    printf("#   %s:\n", label);
    const char *p = text;
    while (*p) {
        const char *nl = strchr(p, '\n');
        size_t n = nl ? (size_t)(nl - p) : strlen(p);
        printf("#     |%.*s|\n", (int)n, p);
        p += n + (nl ? 1 : 0);
    }
}

static char *declares[16];
static int ndeclares;
static double anim[8];      /* %%ANIM values, all 0 when the case has none */

static void run_case(const char *file, int line, const char *name, const Buf *sdl,
                     const Buf *out, const Buf *diag, int fail, int has_out)
{
    SrcSet *s = src_new();
    src_add_include_dir(s, incdir);
    src_add_include_dir(s, "/usr/share/povray-3.7/include");
    char *dbuf = NULL, *obuf = NULL;
    size_t dlen = 0, olen = 0;
    FILE *df = open_memstream(&dbuf, &dlen);
    FILE *of = open_memstream(&obuf, &olen);
    Diag *d = diag_new(s, df);
    uint32_t id = src_add_text(s, "t.pov", str_or_empty(sdl), sdl->n);
    Arena *a = arena_new();
    Ast *ast = NULL;
    int rc = -1;
    PrsStatus st = prs_parse(a, s, d, id, &ast);
    if (st == PRS_OK) {
        EvOptions opt = {0};
        opt.debug_out = of;
        opt.image_width = 320;
        opt.image_height = 240;
        opt.declares = (const char *const *)declares;
        opt.ndeclares = ndeclares;
        opt.clock = anim[0];
        opt.clock_on = (int)anim[1];
        opt.frame_number = (int)anim[2];
        opt.initial_frame = (int)anim[3];
        opt.final_frame = (int)anim[4];
        opt.initial_clock = anim[5];
        opt.final_clock = anim[6];
        opt.clock_delta = anim[7];
        Ev *ev = ev_new(s, d, &opt);
        rc = ev_run_ast(ev, ast);
        if (rc == 0) ev_scene(ev);
        ev_free(ev);
    } else if (st == PRS_INCOMPLETE) {
        fprintf(df, "(parse incomplete)\n");
    }
    fclose(df);
    fclose(of);
    /* include files are named relative to tests/eval/inc whatever srcdir is */
    char prefix[4200];
    snprintf(prefix, sizeof prefix, "%s/", incdir);
    size_t pl = strlen(prefix);
    for (char *q; (q = strstr(dbuf, prefix)) != NULL;) memmove(q, q + pl, strlen(q + pl) + 1);
    dlen = strlen(dbuf);
    int ok = 1;
    if (fail && rc != -1) ok = 0;
    if (!fail && rc != 0) ok = 0;
    if (strcmp(obuf, str_or_empty(out)) != 0) ok = 0;
    if (strcmp(dbuf, str_or_empty(diag)) != 0) ok = 0;
    ntests++;
    if (bless) {
        int rfail = rc != 0;
        if (olen || has_out) { buf_add(&blessed, "%%OUT\n", 6); buf_add(&blessed, obuf, olen); }
        if (rfail) { buf_add(&blessed, "%%FAIL\n", 7); buf_add(&blessed, dbuf, dlen); }
        else if (dlen) { buf_add(&blessed, "%%DIAG\n", 7); buf_add(&blessed, dbuf, dlen); }
        buf_add(&blessed, "%%END\n", 6);
    }
    if (ok) printf("ok %d - %s:%d %s\n", ntests, file, line, name);
    else {
        nfailed++;
        printf("not ok %d - %s:%d %s\n", ntests, file, line, name);
        printf("#   run returned %d (wanted %s)\n", rc, fail ? "failure" : "success");
        show("debug output", obuf);
        show("expected debug output", str_or_empty(out));
        show("diagnostics", dbuf);
        show("expected diagnostics", str_or_empty(diag));
    }
    free(dbuf);
    free(obuf);
    arena_free(a);
    diag_free(d);
    src_free(s);
}

static void run_file(const char *dir, const char *fname)
{
    char path[8192];
    snprintf(path, sizeof path, "%s/%s", dir, fname);
    FILE *f = fopen(path, "r");
    if (!f) { printf("not ok %d - cannot open %s\n", ++ntests, path); nfailed++; return; }
    char *line = NULL;
    size_t cap = 0;
    ssize_t n;
    int lineno = 0, in = 0, start = 0, fail = 0, has_out = 0;
    Buf sdl = {0}, out = {0}, diag = {0}, *cur = NULL;
    char name[512] = "";
    while ((n = getline(&line, &cap, f)) >= 0) {
        lineno++;
        if (bless && (!in || cur == &sdl) && strncmp(line, "%%OUT", 5) && strncmp(line, "%%DIAG", 6)
            && strncmp(line, "%%FAIL", 6) && strncmp(line, "%%END", 5) && strncmp(line, "%%DECLARE ", 10)
            && strncmp(line, "%%ANIM ", 7))
            buf_add(&blessed, line, (size_t)n);
        if (!in) {
            if (!strncmp(line, "%%", 2) && line[2] != '%') {
                in = 1;
                start = lineno;
                fail = 0;
                has_out = 0;
                sdl.n = out.n = diag.n = 0;
                if (sdl.s) sdl.s[0] = 0;
                if (out.s) out.s[0] = 0;
                if (diag.s) diag.s[0] = 0;
                const char *p = line + 2;
                while (*p == ' ') p++;
                snprintf(name, sizeof name, "%s", p);
                name[strcspn(name, "\n")] = 0;
                cur = &sdl;
                while (ndeclares > 0) free(declares[--ndeclares]);
                memset(anim, 0, sizeof anim);
            }
            continue;
        }
        if (!strncmp(line, "%%DECLARE ", 10) && cur == &sdl) {
            if (bless) buf_add(&blessed, line, (size_t)n);
            if (ndeclares < 16) {
                declares[ndeclares] = strdup(line + 10);
                declares[ndeclares][strcspn(declares[ndeclares], "\n")] = 0;
                ndeclares++;
            }
            continue;
        }
        if (!strncmp(line, "%%ANIM ", 7) && cur == &sdl) {
            if (bless) buf_add(&blessed, line, (size_t)n);
            char *p = line + 7;
            for (int i = 0; i < 8; i++) anim[i] = strtod(p, &p);
            continue;
        }
        if (!strncmp(line, "%%OUT", 5)) { cur = &out; has_out = 1; buf_add(&out, "", 0); continue; }
        if (!strncmp(line, "%%DIAG", 6)) { cur = &diag; buf_add(&diag, "", 0); continue; }
        if (!strncmp(line, "%%FAIL", 6)) { cur = &diag; fail = 1; buf_add(&diag, "", 0); continue; }
        if (!strncmp(line, "%%END", 5)) {
            run_case(fname, start, name, &sdl, &out, &diag, fail, has_out);
            in = 0;
            continue;
        }
        buf_add(cur, line, (size_t)n);
    }
    if (in) { printf("not ok %d - %s:%d case without %%%%END\n", ++ntests, fname, start); nfailed++; }
    free(line);
    free(sdl.s);
    free(out.s);
    free(diag.s);
    fclose(f);
    if (bless) {
        FILE *w = fopen(path, "w");
        if (w) { fwrite(blessed.s, 1, blessed.n, w); fclose(w); }
        blessed.n = 0;
    }
}

static int cmp(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

int main(int argc, char **argv)
{
    const char *srcdir = getenv("srcdir");
    if (!srcdir) srcdir = ".";
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/tests/eval", srcdir);
    snprintf(incdir, sizeof incdir, "%s/tests/eval/inc", srcdir);
    if (argc > 1 && !strcmp(argv[1], "--bless")) { bless = 1; argv++; argc--; }
    if (argc > 1) {
        for (int i = 1; i < argc; i++) run_file(dir, argv[i]);
    } else {
        DIR *dp = opendir(dir);
        if (!dp) { printf("1..0 # cannot open %s\n", dir); return 1; }
        char *names[512];
        int nn = 0;
        struct dirent *de;
        while ((de = readdir(dp)) && nn < 512) {
            size_t l = strlen(de->d_name);
            if (l > 5 && !strcmp(de->d_name + l - 5, ".test")) names[nn++] = strdup(de->d_name);
        }
        closedir(dp);
        qsort(names, (size_t)nn, sizeof *names, cmp);
        for (int i = 0; i < nn; i++) { run_file(dir, names[i]); free(names[i]); }
    }
    printf("1..%d\n", ntests);
    printf("# %d passed, %d failed\n", ntests - nfailed, nfailed);
    return nfailed ? 1 : 0;
}
