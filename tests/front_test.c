/* front_test.c — front-end tests: the tests/front/ case files (AST dumps, exact errors), the
 * keyword table, diag format, and a parse of every standard include and sample scene. TAP output.
 * Usage: front_test [--ast FILE | --tokens FILE | --time FILE | case-file.test ...] */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include "lexer/source.h"
#include "lexer/diag.h"
#include "lexer/keywords.h"
#include "parser/arena.h"
#include "parser/ast.h"
#include "parser/numlist.h"
#include "parser/parse.h"

typedef struct T { int n, failed; } T;

static void ok(T *t, int cond, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void ok(T *t, int cond, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    printf("%sok %d - ", cond ? "" : "not ", ++t->n);
    vprintf(fmt, ap);
    putchar('\n');
    va_end(ap);
    if (!cond) t->failed++;
}

static void diag_lines(const char *text)
{
    const char *p = text;
    while (*p) {
        const char *e = strchr(p, '\n');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        printf("#   %.*s\n", (int)n, p);
        p += n + (e != NULL);
    }
}

static char *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    if (fread(b, 1, (size_t)n, f) != (size_t)n) { fclose(f); free(b); return NULL; }
    b[n] = '\0';
    fclose(f);
    if (len) *len = (size_t)n;
    return b;
}

/* strips trailing newlines/spaces */
static void rtrim(char *s)
{
    size_t n = strlen(s);
    while (n && (s[n - 1] == '\n' || s[n - 1] == ' ' || s[n - 1] == '\r')) s[--n] = '\0';
}

enum { MODE_AST, MODE_AST_SPANS, MODE_FAIL, MODE_INCOMPLETE, MODE_TOKENS };

/* Runs one case; returns 1 on success, filling *got with the actual output. */
static int run_case(const char *src, size_t srclen, int mode, const char *want, char **got)
{
    SrcSet *s = src_new();
    uint32_t id = src_add_text(s, "t.pov", src, srclen);
    char *dbuf = NULL, *obuf = NULL;
    size_t dlen = 0, olen = 0;
    FILE *dout = open_memstream(&dbuf, &dlen);
    FILE *oout = open_memstream(&obuf, &olen);
    Diag *d = diag_new(s, dout);
    Arena *a = arena_new();
    int pass;
    if (mode == MODE_TOKENS) {
        lex_dump_tokens(s, d, id, oout);
        fputs(dbuf ? "" : "", oout);
        fclose(dout);
        fclose(oout);
        size_t n = strlen(obuf) + strlen(dbuf) + 1;
        *got = malloc(n);
        strcpy(*got, obuf);
        strcat(*got, dbuf);
    } else {
        Ast *root = NULL;
        PrsStatus st = prs_parse(a, s, d, id, &root);
        if (mode == MODE_AST || mode == MODE_AST_SPANS) {
            if (st == PRS_OK && root) ast_dump(oout, root, mode == MODE_AST_SPANS ? s : NULL);
            else fprintf(oout, "status %d\n", (int)st);
        } else {
            fprintf(oout, "%s", st == PRS_OK ? "status OK\n" : st == PRS_ERROR ? "" : "");
            if (mode == MODE_FAIL && st != PRS_ERROR) fprintf(oout, "status %d (want ERROR)\n", (int)st);
            if (mode == MODE_INCOMPLETE && st != PRS_INCOMPLETE)
                fprintf(oout, "status %d (want INCOMPLETE)\n", (int)st);
        }
        fclose(dout);
        fclose(oout);
        size_t n = strlen(obuf) + strlen(dbuf) + 1;
        *got = malloc(n);
        strcpy(*got, obuf);
        strcat(*got, dbuf);
    }
    rtrim(*got);
    pass = strcmp(*got, want) == 0;
    free(dbuf);
    free(obuf);
    arena_free(a);
    diag_free(d);
    src_free(s);
    return pass;
}

static void show_diff(const char *want, const char *got)
{
    printf("#   --- expected\n");
    diag_lines(want);
    printf("#   --- got\n");
    diag_lines(got);
}

/* A .test file: cases "%%TEST name", the SDL text, then "%%AST", "%%AST spans", "%%FAIL",
 * "%%INCOMPLETE" or "%%TOKENS" and the expected output, up to the next "%%TEST". Lines
 * starting with "#|" before a case are comments. */
static void run_file(T *t, const char *path)
{
    char *text = read_file(path, NULL);
    if (!text) { ok(t, 0, "read %s", path); return; }
    const char *base = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
    char *p = strstr(text, "%%TEST ");
    while (p) {
        char *nl = strchr(p, '\n');
        if (!nl) break;
        char name[200];
        snprintf(name, sizeof name, "%.*s", (int)(nl - p - 7), p + 7);
        char *body = nl + 1;
        char *next = strstr(body, "\n%%TEST ");
        char *end = next ? next + 1 : body + strlen(body);
        char *mark = strstr(body, "%%");
        while (mark && mark < end && mark != body && mark[-1] != '\n') mark = strstr(mark + 2, "%%");
        if (!mark || mark >= end) { ok(t, 0, "%s: %s: no expectation", base, name); p = next ? next + 1 : NULL; continue; }
        int mode;
        if (strncmp(mark, "%%AST spans", 11) == 0) mode = MODE_AST_SPANS;
        else if (strncmp(mark, "%%AST", 5) == 0) mode = MODE_AST;
        else if (strncmp(mark, "%%FAIL", 6) == 0) mode = MODE_FAIL;
        else if (strncmp(mark, "%%INCOMPLETE", 12) == 0) mode = MODE_INCOMPLETE;
        else if (strncmp(mark, "%%TOKENS", 8) == 0) mode = MODE_TOKENS;
        else { ok(t, 0, "%s: %s: bad marker", base, name); p = next ? next + 1 : NULL; continue; }
        char *wstart = strchr(mark, '\n');
        wstart = wstart && wstart < end ? wstart + 1 : end;
        size_t srclen = (size_t)(mark - body);
        char *want = malloc((size_t)(end - wstart) + 1);
        memcpy(want, wstart, (size_t)(end - wstart));
        want[end - wstart] = '\0';
        rtrim(want);
        char *got = NULL;
        int pass = run_case(body, srclen, mode, want, &got);
        ok(t, pass, "%s: %s", base, name);
        if (!pass) show_diff(want, got);
        free(want);
        free(got);
        p = next ? next + 1 : NULL;
    }
    free(text);
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* lists files under dir (recursively when rec) whose name ends with ext, sorted */
static void list_files(const char *dir, const char *ext, int rec, char ***out, size_t *n, size_t *cap)
{
    DIR *d = opendir(dir);
    if (!d) return;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.') continue;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        struct stat st;
        if (stat(path, &st) != 0) continue;
        if (S_ISDIR(st.st_mode)) {
            if (rec) list_files(path, ext, rec, out, n, cap);
            continue;
        }
        size_t l = strlen(e->d_name), el = strlen(ext);
        if (l < el || strcmp(e->d_name + l - el, ext) != 0) continue;
        if (*n == *cap) { *cap = *cap ? *cap * 2 : 64; *out = realloc(*out, *cap * sizeof **out); }
        (*out)[(*n)++] = strdup(path);
    }
    closedir(d);
    if (*n > 1) qsort(*out, *n, sizeof **out, cmp_str);
}

static int parse_path(const char *path, char **diagtext, double *secs)
{
    SrcSet *s = src_new();
    uint32_t id;
    if (src_load(s, path, &id) != 0) { src_free(s); return -1; }
    char *dbuf = NULL;
    size_t dlen = 0;
    FILE *dout = open_memstream(&dbuf, &dlen);
    Diag *d = diag_new(s, dout);
    Arena *a = arena_new();
    Ast *root;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    PrsStatus st = prs_parse(a, s, d, id, &root);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (secs) *secs = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    fclose(dout);
    if (diagtext) *diagtext = dbuf; else free(dbuf);
    arena_free(a);
    diag_free(d);
    src_free(s);
    return st == PRS_OK && dlen == 0 ? 0 : 1;
}

static void test_corpus(T *t, const char *dir, const char *ext, int rec)
{
    char **files = NULL;
    size_t n = 0, cap = 0;
    list_files(dir, ext, rec, &files, &n, &cap);
    if (n == 0) { printf("ok %d - # SKIP no %s files under %s\n", ++t->n, ext, dir); return; }
    /* files POV-Ray itself rejects */
    static const char *const known_bad[][2] = {
        { "portfolio/__empty.pov", "a template with '..' placeholders; POV-Ray rejects it too" },
    };
    for (size_t i = 0; i < n; i++) {
        const char *why = NULL;
        for (size_t k = 0; k < sizeof known_bad / sizeof *known_bad; k++) {
            size_t fl = strlen(files[i]), kl = strlen(known_bad[k][0]);
            if (fl >= kl && strcmp(files[i] + fl - kl, known_bad[k][0]) == 0) why = known_bad[k][1];
        }
        if (why) {
            printf("ok %d - # SKIP %s: %s\n", ++t->n, files[i], why);
            free(files[i]);
            continue;
        }
        char *dt = NULL;
        int r = parse_path(files[i], &dt, NULL);
        ok(t, r == 0, "parses %s", files[i]);
        if (r != 0 && dt) diag_lines(dt);
        free(dt);
        free(files[i]);
    }
    free(files);
}

static void test_keywords(T *t)
{
    int sorted = 1, roundtrip = 1;
    for (int k = 0; k < K__COUNT; k++) {
        if (k && strcmp(kw_name((KwId)(k - 1)), kw_name((KwId)k)) >= 0) sorted = 0;
        const char *nm = kw_name((KwId)k);
        if (kw_lookup(nm, strlen(nm)) != k) roundtrip = 0;
    }
    ok(t, sorted, "keywords.def is sorted and has no duplicates");
    ok(t, roundtrip, "kw_lookup finds every keyword");
    ok(t, K__COUNT >= 490, "keyword count %d", (int)K__COUNT);
    ok(t, kw_lookup("Sphere", 6) < 0 && kw_lookup("spher", 5) < 0 && kw_lookup("spheres", 7) < 0,
       "kw_lookup rejects non-keywords");
    ok(t, kw_lookup("sphere", 6) == K_sphere && kw_class(K_sphere) == KC_ITEM, "sphere is an ITEM");
    ok(t, kw_class(K_vlength) == KC_FUNC && kw_class(K_pi) == KC_CONST &&
          kw_class(K_rgb) == KC_PREFIX && kw_class(K_colour) == KC_PREFIX &&
          kw_class(K_version) == KC_CONST, "keyword classes");
    int dirs = 1;
    for (int d = 0; d < D__COUNT; d++) {
        const char *nm = dir_name((DirId)d);
        if (dir_lookup(nm, strlen(nm)) != d) dirs = 0;
    }
    ok(t, dirs && D__COUNT == 28, "dir_lookup finds every directive (%d)", (int)D__COUNT);
    const char *s1 = kw_suggest("sphree", 6), *s2 = kw_suggest("pigmnet", 7),
               *s3 = kw_suggest("zzzzzzzz", 8), *s4 = dir_suggest("declre", 6),
               *s5 = kw_suggest("transalte", 9);
    ok(t, s1 && strcmp(s1, "sphere") == 0, "kw_suggest sphree -> %s", s1 ? s1 : "NULL");
    ok(t, s2 && strcmp(s2, "pigment") == 0, "kw_suggest pigmnet -> %s", s2 ? s2 : "NULL");
    ok(t, s3 == NULL, "kw_suggest zzzzzzzz -> NULL");
    ok(t, s4 && strcmp(s4, "declare") == 0, "dir_suggest declre -> %s", s4 ? s4 : "NULL");
    ok(t, s5 && strcmp(s5, "translate") == 0, "kw_suggest transalte -> %s", s5 ? s5 : "NULL");
}

static char *diag_run(const char *text, void (*fn)(Diag *, uint32_t))
{
    SrcSet *s = src_new();
    uint32_t id = src_add_text(s, "scene.pov", text, strlen(text));
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    Diag *d = diag_new(s, f);
    fn(d, id);
    diag_free(d);
    fclose(f);
    src_free(s);
    return buf;
}

static void diag_case1(Diag *d, uint32_t id)
{
    Span a = { id, 15, 16 }, b = { id, 0, 6 }, c = { id, 18, 24 };
    diag_push_trail(d, c, "in macro 'Foo' called from here");
    diag_error(d, a, "expected a %s", "vector");
    diag_pop_trail(d);
    diag_warning(d, b, "just a warning");
    diag_set_quiet_warnings(d, 1);
    diag_warning(d, b, "silenced");
    Span none = { SRC_NONE, 0, 0 };
    diag_error(d, none, "no location");
}

static void diag_case2(Diag *d, uint32_t id)
{
    Span a = { id, 3, 6 };
    diag_error(d, a, "tab");
    Span e = { id, 8, 8 };
    diag_error(d, e, "at end");
}

static void test_diag(T *t)
{
    char *g = diag_run("sphere { 0, 1, }\n\nFoo(1)\n", diag_case1);
    const char *w =
        "scene.pov:1:16: error: expected a vector\n"
        "  sphere { 0, 1, }\n"
        "                 ^\n"
        "scene.pov:3:1: note: in macro 'Foo' called from here\n"
        "  Foo(1)\n"
        "  ^~~~~~\n"
        "scene.pov:1:1: warning: just a warning\n"
        "  sphere { 0, 1, }\n"
        "  ^~~~~~\n"
        "prt: error: no location\n";
    ok(t, strcmp(g, w) == 0, "diag format with trail, warning, quiet, no location");
    if (strcmp(g, w)) show_diff(w, g);
    free(g);
    g = diag_run("\t\tabc x\n", diag_case2);
    w = "scene.pov:1:4: error: tab\n"
        "  \t\tabc x\n"
        "  \t\t ^~~\n"
        "scene.pov:2:1: error: at end\n"
        "  \n"
        "  ^\n";
    ok(t, strcmp(g, w) == 0, "diag caret keeps tabs; span at end of file");
    if (strcmp(g, w)) show_diff(w, g);
    free(g);
    SrcSet *s = src_new();
    uint32_t id = src_add_text(s, "x", "a\nbc\n\nd", 7);
    int l, c, good = 1;
    src_linecol(s, id, 0, &l, &c); good &= l == 1 && c == 1;
    src_linecol(s, id, 3, &l, &c); good &= l == 2 && c == 2;
    src_linecol(s, id, 5, &l, &c); good &= l == 3 && c == 1;
    src_linecol(s, id, 6, &l, &c); good &= l == 4 && c == 1;
    src_linecol(s, id, 7, &l, &c); good &= l == 4 && c == 2;
    ok(t, good, "src_linecol");
    src_free(s);
    Arena *a = arena_new();
    int al = 1;
    for (int i = 1; i < 5000; i += 37) {
        unsigned char *p = arena_alloc(a, (size_t)i);
        al &= ((uintptr_t)p & 15) == 0 && p[0] == 0 && p[i - 1] == 0;
        memset(p, 0xff, (size_t)i);
    }
    void *big = arena_alloc(a, 1 << 20);
    al &= big != NULL && ((uintptr_t)big & 15) == 0;
    ok(t, al && strcmp(arena_strndup(a, "hello", 4), "hell") == 0, "arena alignment, zeroing, strndup");
    arena_free(a);
}

/* inputs the .test format cannot hold */
static void test_generated(T *t)
{
    size_t n = 30000;
    char *deep = malloc(2 * n + 32);
    strcpy(deep, "#declare A = ");
    size_t k = strlen(deep);
    for (size_t i = 0; i < n; i++) deep[k++] = '(';
    deep[k++] = '1';
    for (size_t i = 0; i < n; i++) deep[k++] = ')';
    deep[k] = '\0';
    char *got = NULL;
    int pass = run_case(deep, k, MODE_FAIL, "", &got);
    (void)pass;
    ok(t, strstr(got, "error: the input is nested too deeply") != NULL,
       "nesting deeper than the parser stack is an error, not a crash");
    free(got);
    free(deep);
    /* a long flat list is fine (left recursion); in a mesh list block it is one packed
     * A_NUMLIST whose last item decodes to the same value */
    for (int packed = 0; packed < 2; packed++) {
        size_t m = 200000;
        char *flat = malloc(m * 16 + 64);
        k = (size_t)sprintf(flat, "%s { %zu", packed ? "face_indices" : "polygon", m);
        for (size_t i = 0; i < m; i++) k += (size_t)sprintf(flat + k, ", <%zu,1,2>", i % 1000);
        k += (size_t)sprintf(flat + k, " }");
        SrcSet *s = src_new();
        uint32_t id = src_add_text(s, "flat.pov", flat, k);
        Diag *d = diag_new(s, stderr);
        Arena *a = arena_new();
        Ast *root = NULL;
        PrsStatus st = prs_parse(a, s, d, id, &root);
        if (!packed) {
            ok(t, st == PRS_OK && root && root->nkids == 1 && root->kids[0]->nkids == m + 1 &&
                  root->kids[0]->kids[m]->kind == A_VEC &&
                  root->kids[0]->kids[m]->kids[0]->num == (double)((m - 1) % 1000),
               "a 200000-entry polygon block");
        } else {
            const Ast *nl = st == PRS_OK && root && root->nkids == 1 && root->kids[0]->nkids == 1
                            ? root->kids[0]->kids[0] : NULL;
            PrsNumItem it = {0};
            int last = 0;
            if (nl && nl->kind == A_NUMLIST && nl->op == (int)(m + 1)) {
                PrsNumCursor c = { nl->str, nl->span.beg, nl->span.end };
                while (prs_numlist_next(&c, &it)) last++;
            }
            ok(t, last == (int)(m + 1) && it.n == 3 && it.v[0] == (double)((m - 1) % 1000) &&
                  it.v[2] == 2.0, "a 200000-entry face_indices block is one packed NUMLIST");
        }
        arena_free(a);
        diag_free(d);
        src_free(s);
        free(flat);
    }
}

static int dump_file(const char *path, int tokens)
{
    SrcSet *s = src_new();
    uint32_t id;
    if (src_load(s, path, &id) != 0) { perror(path); return 2; }
    Diag *d = diag_new(s, stderr);
    Arena *a = arena_new();
    int rc = 0;
    if (tokens) rc = lex_dump_tokens(s, d, id, stdout) != 0;
    else {
        Ast *root;
        PrsStatus st = prs_parse(a, s, d, id, &root);
        if (root) ast_dump(stdout, root, s);
        rc = (int)st;
    }
    arena_free(a);
    diag_free(d);
    src_free(s);
    return rc;
}

/* A big file is mapped: its text matches the file, ends in a NUL, survives src_release (the
 * pages come back from the file) and gives the same parse; a file of an exact number of pages
 * still has its NUL. */
static void test_mapped_source(T *t)
{
    for (int variant = 0; variant < 2; variant++) {
        char path[] = "/tmp/prt_front_mapXXXXXX";
        int fd = mkstemp(path);
        if (fd < 0) { ok(t, 0, "mkstemp"); return; }
        size_t want = variant ? (size_t)4096 * 400 : (size_t)1500000;
        char *buf = malloc(want + 64);
        size_t k = (size_t)sprintf(buf, "vertex_vectors { %d", 1);
        while (k < want - 40) k += (size_t)sprintf(buf + k, ", <%zu,1,2>", k % 1000);
        k += (size_t)sprintf(buf + k, " }\n");
        while (k < want) buf[k++] = '\n';
        FILE *fp = fdopen(fd, "wb");
        fwrite(buf, 1, k, fp);
        fclose(fp);
        SrcSet *s = src_new();
        uint32_t id;
        int rc = src_load(s, path, &id);
        const SrcFile *f = rc == 0 ? src_get(s, id) : NULL;
        int same = f && f->len == k && memcmp(f->text, buf, k) == 0 && f->text[k] == '\0';
        ok(t, same && f->map_len > 0, "a %zu-byte file is mapped, NUL-terminated", k);
        if (f) {
            src_release(s, id, 0, (uint32_t)k);
            ok(t, memcmp(f->text, buf, k) == 0, "its text survives src_release");
            Diag *d = diag_new(s, stderr);
            Arena *a = arena_new();
            Ast *root = NULL;
            PrsStatus st = prs_parse(a, s, d, id, &root);
            ok(t, st == PRS_OK && root && root->nkids == 1 && root->kids[0]->nkids == 1 &&
                  root->kids[0]->kids[0]->kind == A_NUMLIST, "a mapped file parses (packed list)");
            int line, col;
            src_linecol(s, id, (uint32_t)k - 1, &line, &col);
            ok(t, line >= 1 && memcmp(f->text, buf, k) == 0, "line lookup on a mapped file");
            arena_free(a);
            diag_free(d);
        }
        src_free(s);
        free(buf);
        unlink(path);
    }
}

int main(int argc, char **argv)
{
    if (argc == 3 && strcmp(argv[1], "--ast") == 0) return dump_file(argv[2], 0);
    if (argc == 3 && strcmp(argv[1], "--tokens") == 0) return dump_file(argv[2], 1);
    if (argc == 3 && strcmp(argv[1], "--time") == 0) {
        double secs;
        char *dt = NULL;
        int r = parse_path(argv[2], &dt, &secs);
        if (dt) fputs(dt, stderr);
        printf("%s: %.3f s\n", argv[2], secs);
        free(dt);
        return r;
    }
    if (argc == 3 && strcmp(argv[1], "--case") == 0) { /* print a case's output: SDL on stdin */
        static char src[1 << 20];
        size_t n = fread(src, 1, sizeof src - 1, stdin);
        int mode = strcmp(argv[2], "ast") == 0 ? MODE_AST : strcmp(argv[2], "spans") == 0 ? MODE_AST_SPANS
                 : strcmp(argv[2], "fail") == 0 ? MODE_FAIL : strcmp(argv[2], "incomplete") == 0
                 ? MODE_INCOMPLETE : MODE_TOKENS;
        char *got = NULL;
        run_case(src, n, mode, "", &got);
        puts(got);
        free(got);
        return 0;
    }
    T t = { 0, 0 };
    if (argc > 1) {
        for (int i = 1; i < argc; i++) run_file(&t, argv[i]);
    } else {
        const char *srcdir = getenv("srcdir");
        char dir[4096];
        snprintf(dir, sizeof dir, "%s/tests/front", srcdir ? srcdir : ".");
        char **files = NULL;
        size_t n = 0, cap = 0;
        list_files(dir, ".test", 0, &files, &n, &cap);
        ok(&t, n > 0, "found case files in %s", dir);
        for (size_t i = 0; i < n; i++) { run_file(&t, files[i]); free(files[i]); }
        free(files);
        test_keywords(&t);
        test_mapped_source(&t);
        test_diag(&t);
        test_generated(&t);
        test_corpus(&t, "/usr/share/povray-3.7/include", ".inc", 0);
        test_corpus(&t, "/usr/share/doc/povray/examples", ".pov", 1);
        test_corpus(&t, "/usr/share/doc/povray/examples", ".inc", 1);
    }
    printf("1..%d\n", t.n);
    if (t.failed) printf("# %d of %d failed\n", t.failed, t.n);
    return t.failed ? 1 : 0;
}
