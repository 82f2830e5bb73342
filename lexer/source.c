/* source.c — the registry of loaded source texts, include-path search and line/column lookup. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/mman.h>
#include <fcntl.h>
#include <unistd.h>
#include "lexer/source.h"

/* Files from this size on are mapped, not read (a 50 MB mesh then costs no copy, and what the
 * parser has consumed can be dropped from memory: src_release). */
#define SRC_MAP_MIN ((size_t)1 << 20)

struct SrcSet {
    SrcFile *files;
    unsigned char *is_file; /* 1 when files[i] came from src_load (matched by path) */
    size_t nfiles, cap;
    char **dirs;
    size_t ndirs;
};

static void *xrealloc(void *p, size_t n)
{
    void *q = realloc(p, n ? n : 1);
    if (!q) { fputs("prt: out of memory\n", stderr); abort(); }
    return q;
}

static char *xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = xrealloc(NULL, n);
    memcpy(p, s, n);
    return p;
}

SrcSet *src_new(void)
{
    SrcSet *s = calloc(1, sizeof *s);
    if (!s) abort();
    return s;
}

void src_free(SrcSet *s)
{
    if (!s) return;
    for (size_t i = 0; i < s->nfiles; i++) {
        free(s->files[i].path);
        if (s->files[i].map_len) munmap(s->files[i].text, s->files[i].map_len);
        else free(s->files[i].text);
        free(s->files[i].line_starts);
    }
    free(s->files);
    free(s->is_file);
    for (size_t i = 0; i < s->ndirs; i++) free(s->dirs[i]);
    free(s->dirs);
    free(s);
}

static uint32_t add_file(SrcSet *s, char *path, char *text, size_t len, int from_file)
{
    if (s->nfiles == s->cap) {
        s->cap = s->cap ? s->cap * 2 : 8;
        s->files = xrealloc(s->files, s->cap * sizeof *s->files);
        s->is_file = xrealloc(s->is_file, s->cap);
    }
    s->is_file[s->nfiles] = (unsigned char)from_file;
    SrcFile *f = &s->files[s->nfiles];
    f->path = path;
    f->text = text;
    f->len = len;
    f->line_starts = NULL;
    f->nlines = 0;
    f->map_len = 0;
    return (uint32_t)s->nfiles++;
}

/* A regular file of len bytes mapped read-only, followed by at least one zero byte: an
 * anonymous zeroed reservation of len + 1 bytes with the file mapped over its start (the
 * kernel zero-fills the last file page past the end; if the file ends on a page boundary the
 * reservation's next page supplies the NUL). NULL when that fails (the caller reads instead). */
static char *map_file(int fd, size_t len, size_t *map_len)
{
    long pg = sysconf(_SC_PAGESIZE);
    size_t ps = pg > 0 ? (size_t)pg : 4096;
    size_t total = (len + 1 + ps - 1) / ps * ps;
    void *r = mmap(NULL, total, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (r == MAP_FAILED) return NULL;
    void *m = mmap(r, len, PROT_READ, MAP_PRIVATE | MAP_FIXED, fd, 0);
    if (m == MAP_FAILED) { munmap(r, total); return NULL; }
#ifdef MADV_SEQUENTIAL
    madvise(r, len, MADV_SEQUENTIAL);
#endif
    *map_len = total;
    return r;
}

void src_release(const SrcSet *s, uint32_t file, uint32_t beg, uint32_t end)
{
    if (file >= s->nfiles) return;
    const SrcFile *f = &s->files[file];
    if (!f->map_len || end <= beg) return;
    if (end > f->len) end = (uint32_t)f->len;
    long pg = sysconf(_SC_PAGESIZE);
    uintptr_t ps = pg > 0 ? (uintptr_t)pg : 4096;
    uintptr_t a = ((uintptr_t)f->text + beg + ps - 1) & ~(ps - 1);
    uintptr_t b = ((uintptr_t)f->text + end) & ~(ps - 1);
    if (b > a) madvise((void *)a, b - a, MADV_DONTNEED);
}

int src_load(SrcSet *s, const char *path, uint32_t *id)
{
    for (size_t i = 0; i < s->nfiles; i++)
        if (s->is_file[i] && strcmp(s->files[i].path, path) == 0) {
            *id = (uint32_t)i;
            return 0;
        }
    {
        int fd = open(path, O_RDONLY);
        struct stat st;
        if (fd >= 0 && fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
            (size_t)st.st_size >= SRC_MAP_MIN && (uint64_t)st.st_size <= 0xfffffff0u) {
            size_t map_len = 0;
            char *text = map_file(fd, (size_t)st.st_size, &map_len);
            close(fd);
            if (text) {
                *id = add_file(s, xstrdup(path), text, (size_t)st.st_size, 1);
                s->files[*id].map_len = map_len;
                return 0;
            }
        } else if (fd >= 0) {
            close(fd);
        }
    }
    FILE *fp = fopen(path, "rb");
    if (!fp) return -1;
    size_t cap = 1 << 16, len = 0;
    char *buf = xrealloc(NULL, cap);
    for (;;) {
        if (cap - len < 2) buf = xrealloc(buf, cap *= 2);
        size_t got = fread(buf + len, 1, cap - len - 1, fp);
        len += got;
        if (got == 0) break;
    }
    int err = ferror(fp);
    fclose(fp);
    if (err) { free(buf); errno = EIO; return -1; }
    if (len > 0xfffffff0u) { free(buf); errno = EFBIG; return -1; }
    buf[len] = '\0';
    *id = add_file(s, xstrdup(path), buf, len, 1);
    return 0;
}

uint32_t src_add_text(SrcSet *s, const char *name, const char *text, size_t len)
{
    char *buf = xrealloc(NULL, len + 1);
    memcpy(buf, text, len);
    buf[len] = '\0';
    return add_file(s, xstrdup(name ? name : "<text>"), buf, len, 0);
}

const SrcFile *src_get(const SrcSet *s, uint32_t id)
{
    return id < s->nfiles ? &s->files[id] : NULL;
}

/* Line starts are computed once per file, on the first lookup. The SrcSet is logically const
 * for callers; the cache is an internal detail. */
static void compute_lines(SrcFile *f)
{
    size_t n = 1;
    for (size_t i = 0; i < f->len; i++) n += f->text[i] == '\n';
    uint32_t *ls = xrealloc(NULL, n * sizeof *ls);
    size_t k = 0;
    ls[k++] = 0;
    for (size_t i = 0; i < f->len; i++)
        if (f->text[i] == '\n') ls[k++] = (uint32_t)(i + 1);
    f->line_starts = ls;
    f->nlines = n;
    if (f->map_len) madvise(f->text, f->len & ~(size_t)4095, MADV_DONTNEED); /* read back on use */
}

void src_linecol(const SrcSet *s, uint32_t file, uint32_t off, int *line, int *col)
{
    if (file >= s->nfiles) { *line = 0; *col = 0; return; }
    SrcFile *f = &((SrcSet *)s)->files[file];
    if (!f->line_starts) compute_lines(f);
    if (off > f->len) off = (uint32_t)f->len;
    size_t lo = 0, hi = f->nlines; /* last line start <= off */
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (f->line_starts[mid] <= off) lo = mid; else hi = mid;
    }
    *line = (int)lo + 1;
    *col = (int)(off - f->line_starts[lo]) + 1;
}

void src_add_include_dir(SrcSet *s, const char *dir)
{
    s->dirs = xrealloc(s->dirs, (s->ndirs + 1) * sizeof *s->dirs);
    s->dirs[s->ndirs++] = xstrdup(dir);
}

static int exists_file(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISREG(st.st_mode);
}

static char *join(const char *dir, size_t dlen, const char *name)
{
    size_t nlen = strlen(name);
    char *p = xrealloc(NULL, dlen + nlen + 2);
    memcpy(p, dir, dlen);
    size_t k = dlen;
    if (k && p[k - 1] != '/') p[k++] = '/';
    memcpy(p + k, name, nlen + 1);
    return p;
}

char *src_find(const SrcSet *s, const char *name, const char *from_file)
{
    if (name[0] == '/') return exists_file(name) ? xstrdup(name) : NULL;
    if (from_file) {
        const char *slash = strrchr(from_file, '/');
        char *p = slash ? join(from_file, (size_t)(slash - from_file + 1), name) : xstrdup(name);
        if (exists_file(p)) return p;
        free(p);
    } else if (exists_file(name)) {
        return xstrdup(name);
    }
    for (size_t i = 0; i < s->ndirs; i++) {
        char *p = join(s->dirs[i], strlen(s->dirs[i]), name);
        if (exists_file(p)) return p;
        free(p);
    }
    return NULL;
}
