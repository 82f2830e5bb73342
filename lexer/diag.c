/* diag.c — the one error printer: location, message, source line with caret, include/macro trail. */
#include <stdlib.h>
#include <string.h>
#include "lexer/diag.h"

typedef struct Trail { Span at; char *text; } Trail;

struct Diag {
    const SrcSet *src;
    FILE *out;
    Trail *trail;
    int ntrail, cap;
    int errors, warnings;
    int quiet_warnings;
};

Diag *diag_new(const SrcSet *s, FILE *out)
{
    Diag *d = calloc(1, sizeof *d);
    if (!d) abort();
    d->src = s;
    d->out = out;
    return d;
}

void diag_free(Diag *d)
{
    if (!d) return;
    diag_truncate_trail(d, 0);
    free(d->trail);
    free(d);
}

/* prints the source line holding `at.beg`, then the caret line */
static void show_line(Diag *d, Span at)
{
    const SrcFile *f = src_get(d->src, at.file);
    if (!f) return;
    uint32_t beg = at.beg > f->len ? (uint32_t)f->len : at.beg;
    uint32_t ls = beg;
    while (ls > 0 && f->text[ls - 1] != '\n') ls--;
    uint32_t le = beg;
    while (le < f->len && f->text[le] != '\n') le++;
    uint32_t shown = le;
    if (shown > ls && f->text[shown - 1] == '\r') shown--;
    fputs("  ", d->out);
    fwrite(f->text + ls, 1, shown - ls, d->out);
    fputs("\n  ", d->out);
    for (uint32_t i = ls; i < beg; i++) {
        unsigned char c = (unsigned char)f->text[i];
        if (c == '\t') fputc('\t', d->out);
        else if ((c & 0xC0) != 0x80) fputc(' ', d->out); /* one column per UTF-8 character */
    }
    fputc('^', d->out);
    uint32_t end = at.end < le ? at.end : le;
    for (uint32_t i = beg + 1; i < end; i++)
        if (((unsigned char)f->text[i] & 0xC0) != 0x80) fputc('~', d->out);
    fputc('\n', d->out);
}

static void emit(Diag *d, Span at, const char *kind, const char *fmt, va_list ap)
{
    const SrcFile *f = at.file == SRC_NONE ? NULL : src_get(d->src, at.file);
    if (!f) {
        fprintf(d->out, "prt: %s: ", kind);
        vfprintf(d->out, fmt, ap);
        fputc('\n', d->out);
        return;
    }
    int line, col;
    src_linecol(d->src, at.file, at.beg, &line, &col);
    fprintf(d->out, "%s:%d:%d: %s: ", f->path, line, col, kind);
    vfprintf(d->out, fmt, ap);
    fputc('\n', d->out);
    show_line(d, at);
}

static void emit_trail(Diag *d)
{
    for (int i = d->ntrail - 1; i >= 0; i--)
        diag_note(d, d->trail[i].at, "%s", d->trail[i].text);
}

void diag_verror(Diag *d, Span at, const char *fmt, va_list ap)
{
    d->errors++;
    emit(d, at, "error", fmt, ap);
    emit_trail(d);
    fflush(d->out);
}

void diag_error(Diag *d, Span at, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_verror(d, at, fmt, ap);
    va_end(ap);
}

void diag_warning(Diag *d, Span at, const char *fmt, ...)
{
    d->warnings++;
    if (d->quiet_warnings) return;
    va_list ap;
    va_start(ap, fmt);
    emit(d, at, "warning", fmt, ap);
    va_end(ap);
    emit_trail(d);
    fflush(d->out);
}

void diag_note(Diag *d, Span at, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    emit(d, at, "note", fmt, ap);
    va_end(ap);
}

void diag_push_trail(Diag *d, Span at, const char *text)
{
    if (d->ntrail == d->cap) {
        d->cap = d->cap ? d->cap * 2 : 8;
        d->trail = realloc(d->trail, (size_t)d->cap * sizeof *d->trail);
        if (!d->trail) abort();
    }
    size_t n = strlen(text) + 1;
    char *t = malloc(n);
    if (!t) abort();
    memcpy(t, text, n);
    d->trail[d->ntrail].at = at;
    d->trail[d->ntrail].text = t;
    d->ntrail++;
}

void diag_pop_trail(Diag *d)
{
    if (d->ntrail > 0) free(d->trail[--d->ntrail].text);
}

int diag_trail_depth(const Diag *d) { return d->ntrail; }

void diag_truncate_trail(Diag *d, int depth)
{
    while (d->ntrail > depth && d->ntrail > 0) diag_pop_trail(d);
}

int diag_errors(const Diag *d) { return d->errors; }
int diag_warnings(const Diag *d) { return d->warnings; }
void diag_reset_counts(Diag *d) { d->errors = d->warnings = 0; }
void diag_set_quiet_warnings(Diag *d, int quiet) { d->quiet_warnings = quiet; }
