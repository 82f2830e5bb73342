/* build_test.c — data-driven tests of the builders: SDL fragments -> render graph dump (TAP).
 *
 * Each tests/build/NAME.test file holds cases in jq's style:
 *
 *   ### name of the case
 *   <SDL fragment, any number of lines>
 *   ---                      (then the expected dump), or
 *   %%FAIL                   (then the exact first line of the error message)
 *   %%WARN text              (optional, any number, after the expected part: a diagnostic
 *                             line that must appear in the messages printed)
 *
 * The dump is bld_dump_scene's text. When the expected dump starts with "camera" it must be
 * a prefix of the dump (the camera, globals, background lines...); otherwise the first three
 * lines of the dump (camera, globals, background) are skipped and the rest must match. The
 * fragment is named t.pov; the standard include directory is on the include path. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "lexer/source.h"
#include "lexer/diag.h"
#include "parser/parse.h"
#include "parser/arena.h"
#include "eval/eval.h"

typedef struct Case {
    char *name;
    char *src;
    char *expect;
    int fail;
    char *warn[16];
    int nwarn;
    int line;
} Case;

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (fread(s, 1, (size_t)n, f) != (size_t)n) { fclose(f); free(s); return NULL; }
    s[n] = 0;
    fclose(f);
    return s;
}

static void append(char **buf, size_t *len, const char *line, size_t n)
{
    *buf = realloc(*buf, *len + n + 2);
    memcpy(*buf + *len, line, n);
    *len += n;
    (*buf)[(*len)++] = '\n';
    (*buf)[*len] = 0;
}

/* Strips the first `skip` lines of s. */
static const char *skip_lines(const char *s, int skip)
{
    while (skip-- > 0) {
        const char *nl = strchr(s, '\n');
        if (!nl) return s + strlen(s);
        s = nl + 1;
    }
    return s;
}

static int run_case(const Case *k, int num)
{
    SrcSet *src = src_new();
    src_add_include_dir(src, "/usr/share/povray-3.7/include");
    char *msgs = NULL, *dump = NULL;
    size_t msgs_len = 0, dump_len = 0;
    FILE *mf = open_memstream(&msgs, &msgs_len);
    Diag *d = diag_new(src, mf);
    uint32_t id = src_add_text(src, "t.pov", k->src, strlen(k->src));
    Arena *a = arena_new();
    Ast *ast = NULL;
    int ok = 1;
    char why[512] = "";
    PrsStatus st = prs_parse(a, src, d, id, &ast);
    int rc = -1;
    Ev *ev = NULL;
    if (st == PRS_OK && ast) {
        EvOptions opt;
        memset(&opt, 0, sizeof opt);
        opt.image_width = 320;
        opt.image_height = 240;
        opt.quiet = 1;
        opt.debug_out = mf;
        ev = ev_new(src, d, &opt);
        rc = ev_run_ast(ev, ast);
    }
    const RgScene *s = (rc == 0) ? ev_scene(ev) : NULL;
    if (s && diag_errors(d) == 0) {
        FILE *df = open_memstream(&dump, &dump_len);
        bld_dump_scene(df, s);
        fclose(df);
    }
    fflush(mf);
    if (k->fail) {
        const char *first = msgs ? msgs : "";
        const char *e = strstr(first, "error: ");
        const char *line_start = e;
        while (line_start && line_start > first && line_start[-1] != '\n') line_start--;
        size_t n = line_start ? strcspn(line_start, "\n") : 0;
        if (rc == 0 && st == PRS_OK && diag_errors(d) == 0) {
            ok = 0;
            snprintf(why, sizeof why, "expected an error, got none");
        } else if (!line_start || strlen(k->expect) != n || strncmp(line_start, k->expect, n) != 0) {
            ok = 0;
            snprintf(why, sizeof why, "error mismatch\n#   expected: %s\n#   got:      %.*s",
                     k->expect, (int)n, line_start ? line_start : "(none)");
        }
    } else {
        if (!dump) {
            ok = 0;
            snprintf(why, sizeof why, "evaluation failed:\n%s", msgs ? msgs : "");
        } else {
            int prefix = strncmp(k->expect, "camera", 6) == 0;
            const char *got = prefix ? dump : skip_lines(dump, 3);
            if (prefix ? strncmp(got, k->expect, strlen(k->expect)) != 0
                       : strcmp(got, k->expect) != 0) {
                ok = 0;
                printf("# expected:\n%s# got:\n%s", k->expect, got);
                if (msgs && *msgs) printf("# messages:\n%s", msgs);
                snprintf(why, sizeof why, "dump mismatch");
            }
        }
    }
    for (int i = 0; ok && i < k->nwarn; i++) {
        if (!msgs || !strstr(msgs, k->warn[i])) {
            ok = 0;
            snprintf(why, sizeof why, "missing message: %s\n# messages:\n%s", k->warn[i],
                     msgs ? msgs : "");
        }
    }
    printf("%s %d - %s (line %d)\n", ok ? "ok" : "not ok", num, k->name, k->line);
    if (!ok) printf("# %s\n", why);
    if (ev) ev_free(ev);
    diag_free(d);
    fclose(mf);
    free(msgs);
    free(dump);
    arena_free(a);
    src_free(src);
    return ok;
}

static int run_file(const char *path, int *num, int *failed)
{
    char *text = slurp(path);
    if (!text) {
        printf("not ok %d - cannot read %s\n", ++*num, path);
        ++*failed;
        return 0;
    }
    Case k;
    memset(&k, 0, sizeof k);
    int have = 0, part = 0, lineno = 0;   /* part: 0 source, 1 expected */
    size_t slen = 0, elen = 0;
    char *p = text;
    for (;;) {
        char *nl = strchr(p, '\n');
        size_t n = nl ? (size_t)(nl - p) : strlen(p);
        int at_end = !nl && n == 0;
        lineno++;
        if (at_end || (n >= 4 && strncmp(p, "### ", 4) == 0)) {
            if (have) {
                if (!k.src) k.src = calloc(1, 1);
                if (!k.expect) k.expect = calloc(1, 1);
                if (k.fail) {          /* the error line is one line without its newline */
                    size_t l = strlen(k.expect);
                    while (l && k.expect[l - 1] == '\n') k.expect[--l] = 0;
                }
                if (!run_case(&k, ++*num)) ++*failed;
                free(k.name); free(k.src); free(k.expect);
                for (int i = 0; i < k.nwarn; i++) free(k.warn[i]);
            }
            if (at_end) break;
            memset(&k, 0, sizeof k);
            k.name = strndup(p + 4, n - 4);
            k.line = lineno;
            have = 1;
            part = 0;
            slen = elen = 0;
        } else if (have && part == 0 && n == 3 && strncmp(p, "---", 3) == 0) {
            part = 1;
        } else if (have && part == 0 && n == 6 && strncmp(p, "%%FAIL", 6) == 0) {
            part = 1;
            k.fail = 1;
        } else if (have && part == 1 && n > 7 && strncmp(p, "%%WARN ", 7) == 0) {
            if (k.nwarn < 16) k.warn[k.nwarn++] = strndup(p + 7, n - 7);
        } else if (have && part == 0) {
            append(&k.src, &slen, p, n);
        } else if (have && part == 1) {
            if (n == 0 && !k.fail) { /* blank lines in expected dumps are not allowed */ }
            else append(&k.expect, &elen, p, n);
        }
        if (!nl) { p += n; continue; }
        p = nl + 1;
    }
    free(text);
    return 1;
}

int main(int argc, char **argv)
{
    static const char *const files[] = {
        "objects.test", "modifiers.test", "csg.test", "materials.test", "camera.test",
        "lights.test", "scene.test", "errors.test", "includes.test", "textures.test",
        "images.test",        /* eval/bld_image.c: image_map, bump_map, ... */
#ifdef PRT_WITH_MESH
        "mesh.test",          /* meshes are built by eval/bld_mesh.c (render/mesh.am) */
#endif
    };
    const char *srcdir = getenv("srcdir");
    if (!srcdir) srcdir = ".";
    int num = 0, failed = 0;
    if (argc > 1) {
        for (int i = 1; i < argc; i++) run_file(argv[i], &num, &failed);
    } else {
        for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
            char path[4096];
            snprintf(path, sizeof path, "%s/tests/build/%s", srcdir, files[i]);
            run_file(path, &num, &failed);
        }
    }
    printf("1..%d\n", num);
    if (failed) printf("# %d of %d failed\n", failed, num);
    return failed ? 1 : 0;
}
