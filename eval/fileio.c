/* fileio.c — the user file directives #fopen, #fclose, #read and #write, with POV-Ray 3.7's text formats. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "eval/evcore.h"
#include "parser/parse.h"

/* A file identifier is a V_BUILDER value with n = EV_FILE_TAG and u.p = the EvFile. */
struct EvFile {
    struct EvFile *next;        /* every file opened by this evaluator (freed by ev_files_close) */
    char *name;                 /* as given to #fopen */
    FILE *out;                  /* open for write/append, else NULL */
    uint32_t src;               /* open for read: the file's text as a SrcSet file */
    const char *text;           /* read: its text, len bytes, and the read position */
    size_t len, pos;
    int reading, closed;
};

static EvFile *file_of(const Value *v)
{
    return v && v->kind == V_BUILDER && v->n == EV_FILE_TAG ? (EvFile *)v->u.p : NULL;
}

void ev_files_close(Ev *ev)
{
    EvFile *f = ev->core->files;
    while (f) {
        EvFile *next = f->next;
        if (f->out) fclose(f->out);
        free(f->name);
        free(f);
        f = next;
    }
    ev->core->files = NULL;
}

static void close_file(EvFile *f)
{
    if (f->out) fclose(f->out);
    f->out = NULL;
    f->text = NULL;
    f->closed = 1;
}

/* The open file named by the directive's first argument (an identifier). */
static EvFile *file_arg(Ev *ev, const Ast *id, const char *dir)
{
    if (id->kind != A_IDENT) ev_error(ev, id->span, "%s needs a file identifier first", dir);
    EvFile *f = file_of(ev_lookup(ev, id->str));
    if (!f || f->closed) {
        if (!ev_lookup(ev, id->str))
            ev_error(ev, id->span, "%s: '%s' is not an open file (use #fopen %s \"name\" %s)", dir,
                     id->str, id->str, strcmp(dir, "#read") ? "write" : "read");
        ev_error(ev, id->span, "%s: '%s' is %s, not a file identifier", dir, id->str,
                 ev_value_desc(ev_lookup(ev, id->str)));
    }
    return f;
}

static void do_fopen(Ev *ev, const Ast *n)
{
    const Ast *id = n->kids[0], *mode = n->kids[2];
    const char *name = ev_string(ev, n->kids[1]);
    if (mode->kind != A_KW || (mode->op != K_read && mode->op != K_write && mode->op != K_append))
        ev_error(ev, mode->span, "#fopen needs 'read', 'write' or 'append'");
    EvFile *f = calloc(1, sizeof *f);
    if (!f) ev_error(ev, n->span, "out of memory");
    size_t nl = strlen(name);
    f->name = malloc(nl + 1);
    if (f->name) memcpy(f->name, name, nl + 1);
    f->next = ev->core->files;
    ev->core->files = f;
    if (mode->op == K_read) {
        /* as POV-Ray, a file to read is also searched like an include file */
        const SrcFile *from = n->span.file != SRC_NONE ? src_get(ev->src, n->span.file) : NULL;
        FILE *in = fopen(name, "rb");   /* where #write puts it first */
        char *path = in ? NULL : src_find(ev->src, name, from ? from->path : NULL);
        if (path) in = fopen(path, "rb");
        free(path);
        if (!in)
            ev_error(ev, n->kids[1]->span, "cannot open user file \"%s\" (read): %s", name,
                     strerror(errno));
        size_t cap = 4096, len = 0;
        char *buf = malloc(cap);
        size_t got;
        while (buf && (got = fread(buf + len, 1, cap - len, in)) > 0) {
            len += got;
            if (len == cap) {
                char *nb = realloc(buf, cap *= 2);
                if (!nb) { free(buf); buf = NULL; }
                else buf = nb;
            }
        }
        fclose(in);
        if (!buf) ev_error(ev, n->span, "out of memory");
        f->src = src_add_text(ev->src, name, buf, len);
        free(buf);
        const SrcFile *sf = src_get(ev->src, f->src);
        f->text = sf->text;
        f->len = sf->len;
        f->reading = 1;
    } else {
        f->out = fopen(name, mode->op == K_append ? "ab" : "wb");
        if (!f->out)
            ev_error(ev, n->kids[1]->span, "cannot open user file \"%s\" (%s): %s", name,
                     mode->op == K_append ? "append" : "write", strerror(errno));
    }
    Sym *s = evs_define(ev, &ev->core->frames[0], id->str);   /* file ids are global */
    s->ref = NULL;
    s->v.kind = V_BUILDER;
    s->v.n = EV_FILE_TAG;
    s->v.u.p = f;
}

static void do_fclose(Ev *ev, const Ast *n)
{
    const Ast *id = n->kids[0];
    EvFile *f = file_of(ev_lookup(ev, id->str));
    if (!f) return;   /* as POV-Ray: closing a closed (or unknown) file is allowed */
    close_file(f);
    evs_undef(ev, id->str);
}

/* ---- #write ------------------------------------------------------------------------- */

static void put_num(FILE *out, double d)
{
    fprintf(out, "%g", d);
}

static void write_binary(Ev *ev, EvFile *f, const Ast *a)
{
    int kw = a->kids[0]->op, bytes, big = 0;
    double lo, hi;
    switch (kw) {
    case K_sint8: lo = -128; hi = 127; bytes = 1; break;
    case K_uint8: lo = 0; hi = 255; bytes = 1; break;
    case K_sint16be: big = 1; /* fall through */
    case K_sint16le: lo = -32768; hi = 32767; bytes = 2; break;
    case K_uint16be: big = 1; /* fall through */
    case K_uint16le: lo = 0; hi = 65535; bytes = 2; break;
    case K_sint32be: big = 1; /* fall through */
    case K_sint32le: lo = -2147483648.0; hi = 2147483647.0; bytes = 4; break;
    default:
        ev_error(ev, a->kids[0]->span, "#write: '%s' is not a binary format (uint8, sint16be, ...)",
                 kw_name((KwId)kw));
    }
    Value v;
    ev_eval(ev, a->kids[1], &v);
    int nc = ev_value_ncomp(&v);
    if (v.kind != V_FLOAT && v.kind != V_VECTOR && v.kind != V_COLOR)
        ev_error(ev, a->kids[1]->span, "#write %s needs a float or a vector, not %s",
                 kw_name((KwId)kw), ev_value_desc(&v));
    for (int i = 0; i < nc; i++) {
        double x = v.kind == V_FLOAT ? v.u.f : v.u.v[i];
        long long iv = x <= lo ? (long long)lo : x >= hi ? (long long)hi : (long long)floor(x + 0.5);
        unsigned long long u = (unsigned long long)iv;
        for (int j = 0; j < bytes; j++) {
            int shift = (big ? bytes - 1 - j : j) * 8;
            fputc((int)((u >> shift) & 0xff), f->out);
        }
    }
}

static void do_write(Ev *ev, const Ast *n)
{
    if (n->nkids < 1) ev_error(ev, n->span, "#write needs a file identifier");
    EvFile *f = file_arg(ev, n->kids[0], "#write");
    if (!f->out)
        ev_error(ev, n->kids[0]->span, "cannot write to file \"%s\": it is open for reading only",
                 f->name);
    for (uint32_t i = 1; i < n->nkids; i++) {
        const Ast *a = n->kids[i];
        if (a->kind == A_LIST && a->nkids == 2 && a->kids[0]->kind == A_KW) {
            write_binary(ev, f, a);
            continue;
        }
        Value v;
        ev_eval(ev, a, &v);
        switch (v.kind) {
        case V_STRING: fwrite(v.u.s->s, 1, v.u.s->len, f->out); break;
        case V_FLOAT: put_num(f->out, v.u.f); break;
        case V_VECTOR:   /* POV-Ray writes a space after each vector */
            fputc('<', f->out);
            for (int k = 0; k < v.n; k++) {
                if (k) fputc(',', f->out);
                put_num(f->out, v.u.v[k]);
            }
            fputs("> ", f->out);
            break;
        default:
            ev_error(ev, a->span, "#write needs strings, floats or vectors, not %s (write a "
                     "color's components with vstr())", ev_value_desc(&v));
        }
    }
    fflush(f->out);
}

/* ---- #read -------------------------------------------------------------------------- */

enum { RT_EOF, RT_NUM, RT_STR, RT_PUNCT };

typedef struct RTok { int kind; int ch; size_t beg, end; } RTok;

static void skip_space(EvFile *f)
{
    const char *t = f->text;
    for (;;) {
        while (f->pos < f->len && (t[f->pos] == ' ' || t[f->pos] == '\t' || t[f->pos] == '\n' ||
                                   t[f->pos] == '\r' || t[f->pos] == '\f' || t[f->pos] == '\v'))
            f->pos++;
        if (f->pos + 1 < f->len && t[f->pos] == '/' && t[f->pos + 1] == '/') {
            while (f->pos < f->len && t[f->pos] != '\n') f->pos++;
            continue;
        }
        if (f->pos + 1 < f->len && t[f->pos] == '/' && t[f->pos + 1] == '*') {
            const char *e = strstr(t + f->pos + 2, "*/");
            f->pos = e ? (size_t)(e - t) + 2 : f->len;
            continue;
        }
        return;
    }
}

static Span rspan(const EvFile *f, size_t beg, size_t end)
{
    Span s = { f->src, (uint32_t)beg, (uint32_t)(end > beg ? end - 1 : beg) };
    return s;
}

static RTok next_tok(Ev *ev, EvFile *f)
{
    skip_space(f);
    RTok k = { RT_EOF, 0, f->pos, f->pos };
    if (f->pos >= f->len) return k;
    const char *t = f->text;
    char c = t[f->pos];
    if ((c >= '0' && c <= '9') || (c == '.' && f->pos + 1 < f->len && t[f->pos + 1] >= '0' &&
                                   t[f->pos + 1] <= '9')) {
        size_t p = f->pos;
        while (p < f->len && t[p] >= '0' && t[p] <= '9') p++;
        if (p < f->len && t[p] == '.') {
            p++;
            while (p < f->len && t[p] >= '0' && t[p] <= '9') p++;
        }
        if (p < f->len && (t[p] == 'e' || t[p] == 'E')) {
            size_t q = p + 1;
            if (q < f->len && (t[q] == '+' || t[q] == '-')) q++;
            if (q < f->len && t[q] >= '0' && t[q] <= '9') {
                while (q < f->len && t[q] >= '0' && t[q] <= '9') q++;
                p = q;
            }
        }
        k.kind = RT_NUM;
        k.end = p;
    } else if (c == '"') {
        size_t p = f->pos + 1;
        while (p < f->len && t[p] != '"') {
            if (t[p] == '\\' && p + 1 < f->len) p++;
            if (t[p] == '\n') break;
            p++;
        }
        if (p >= f->len || t[p] != '"')
            ev_error(ev, rspan(f, f->pos, f->pos + 1), "unterminated string in the file \"%s\"",
                     f->name);
        k.kind = RT_STR;
        k.end = p + 1;
    } else {
        k.kind = RT_PUNCT;
        k.ch = (unsigned char)c;
        k.end = f->pos + 1;
    }
    f->pos = k.end;
    return k;
}

static double tok_num(const EvFile *f, RTok k)
{
    char buf[128];
    size_t n = k.end - k.beg < sizeof buf - 1 ? k.end - k.beg : sizeof buf - 1;
    memcpy(buf, f->text + k.beg, n);
    buf[n] = 0;
    return strtod(buf, NULL);
}

static EvString *tok_str(Ev *ev, const EvFile *f, RTok k)
{
    const char *t = f->text;
    size_t n = 0;
    char *buf = malloc(k.end - k.beg + 1);
    if (!buf) ev_error(ev, rspan(f, k.beg, k.end), "out of memory");
    for (size_t p = k.beg + 1; p + 1 < k.end; p++) {
        char c = t[p];
        if (c == '\\' && p + 2 < k.end) {
            char e = t[++p];
            switch (e) {
            case 'n': c = '\n'; break;
            case 't': c = '\t'; break;
            case 'r': c = '\r'; break;
            case 'a': c = '\a'; break;
            case 'b': c = '\b'; break;
            case 'f': c = '\f'; break;
            case 'v': c = '\v'; break;
            case '\\': case '"': case '\'': c = e; break;
            default: buf[n++] = '\\'; c = e; break;
            }
        }
        buf[n++] = c;
    }
    EvString *s = ev_str_new(ev, buf, n);
    free(buf);
    return s;
}

/* A signed float literal; 0 (position unchanged) when the next token does not start one. */
static int read_float(Ev *ev, EvFile *f, double *out)
{
    size_t save = f->pos;
    RTok k = next_tok(ev, f);
    double sign = 1;
    if (k.kind == RT_PUNCT && (k.ch == '-' || k.ch == '+')) {
        sign = k.ch == '-' ? -1 : 1;
        k = next_tok(ev, f);
        if (k.kind != RT_NUM)
            ev_error(ev, rspan(f, k.beg, k.end), "expected a float literal in the file \"%s\"",
                     f->name);
    }
    if (k.kind != RT_NUM) { f->pos = save; return 0; }
    *out = sign * tok_num(f, k);
    return 1;
}

/* Reads one value; returns 1 at the end of the file (after the value and its comma). */
static int read_value(Ev *ev, EvFile *f, Value *v)
{
    size_t save = f->pos;
    RTok k = next_tok(ev, f);
    if (k.kind == RT_EOF) return 1;
    if (k.kind == RT_NUM || (k.kind == RT_PUNCT && (k.ch == '-' || k.ch == '+'))) {
        f->pos = save;
        double d = 0;
        read_float(ev, f, &d);
        ev_set_float(v, d);
    } else if (k.kind == RT_PUNCT && k.ch == '<') {
        double c[5];
        int nc = 0;
        double d;
        while (read_float(ev, f, &d)) {
            if (nc == 5)
                ev_error(ev, rspan(f, k.beg, f->pos), "too many components in a vector in the "
                         "file \"%s\"", f->name);
            c[nc++] = d;
            size_t p = f->pos;
            RTok s = next_tok(ev, f);
            if (s.kind == RT_EOF)
                ev_error(ev, rspan(f, k.beg, f->pos), "incomplete vector in the file \"%s\"",
                         f->name);
            if (!(s.kind == RT_PUNCT && s.ch == ',')) f->pos = p;
        }
        RTok e = next_tok(ev, f);
        if (!(e.kind == RT_PUNCT && e.ch == '>'))
            ev_error(ev, rspan(f, e.beg, e.end), "expected a vector component or '>' in the file "
                     "\"%s\"", f->name);
        if (nc < 2)
            ev_error(ev, rspan(f, k.beg, e.end), "not enough components in a vector in the file "
                     "\"%s\"", f->name);
        memset(v, 0, sizeof *v);
        v->kind = nc == 5 ? V_COLOR : V_VECTOR;
        v->n = nc;
        for (int i = 0; i < nc; i++) v->u.v[i] = c[i];
    } else if (k.kind == RT_STR) {
        memset(v, 0, sizeof *v);
        v->kind = V_STRING;
        v->u.s = tok_str(ev, f, k);
    } else {
        ev_error(ev, rspan(f, k.beg, k.end), "expected a float, vector or string literal in the "
                 "file \"%s\"", f->name);
    }
    size_t p = f->pos;
    RTok c = next_tok(ev, f);
    if (c.kind == RT_EOF) return 1;
    if (!(c.kind == RT_PUNCT && c.ch == ',')) f->pos = p;
    skip_space(f);
    return f->pos >= f->len;
}

static void do_read(Ev *ev, const Ast *n)
{
    if (n->nkids < 1) ev_error(ev, n->span, "#read needs a file identifier");
    const Ast *id = n->kids[0];
    EvFile *f = file_arg(ev, id, "#read");
    if (!f->reading)
        ev_error(ev, id->span, "cannot read from file \"%s\": it is open for writing only", f->name);
    int eof = 0;
    for (uint32_t i = 1; i < n->nkids && !eof; i++) {
        const Ast *t = n->kids[i];
        if (t->kind != A_IDENT && t->kind != A_INDEX)
            ev_error(ev, t->span, "#read needs identifiers to read into");
        Value v = { .kind = V_NONE };
        diag_push_trail(ev->diag, n->span, "read by this #read");
        eof = read_value(ev, f, &v);
        diag_pop_trail(ev->diag);
        if (v.kind == V_NONE) break;   /* nothing left to read */
        if (t->kind == A_IDENT) {
            ev_declare(ev, t->str, &v, 0);
        } else {
            Value tmp;
            ev_value_copy(ev, ev_index_slot(ev, t, &tmp), &v);
        }
    }
    if (eof || f->pos >= f->len) {   /* as POV-Ray: at the end the identifier is undefined */
        close_file(f);
        evs_undef(ev, id->str);
    }
}

void ev_fileio(Ev *ev, const Ast *n)
{
    switch (n->op) {
    case D_fopen: do_fopen(ev, n); return;
    case D_fclose: do_fclose(ev, n); return;
    case D_write: do_write(ev, n); return;
    case D_read: do_read(ev, n); return;
    default: ev_error(ev, n->span, "#%s is not supported yet", dir_name((DirId)n->op));
    }
}
