/* symtab.c — the evaluator's scopes: a stack of symbol frames (global, include, macro, function). */
#include <stdlib.h>
#include <string.h>
#include "eval/evcore.h"

static uint32_t hash_str(const char *s)
{
    uint32_t h = 2166136261u;
    for (; *s; s++) h = (h ^ (unsigned char)*s) * 16777619u;
    return h;
}

static void *xcalloc(size_t n, size_t sz)
{
    void *p = calloc(n ? n : 1, sz);
    if (!p) { fprintf(stderr, "prt: out of memory\n"); abort(); }
    return p;
}

void evs_init(Ev *ev)
{
    EvCore *c = ev->core;
    c->capframes = 16;
    c->frames = xcalloc((size_t)c->capframes, sizeof(Frame));
    c->nframes = 0;
    evs_push(ev, FR_GLOBAL);
}

static void frame_clear(Frame *f)
{
    if (f->tab) {
        for (uint32_t i = 0; i < f->cap; i++) free(f->tab[i]);
        free(f->tab);
    }
    memset(f, 0, sizeof *f);
}

void evs_free(Ev *ev)
{
    EvCore *c = ev->core;
    for (int i = 0; i < c->nframes; i++) frame_clear(&c->frames[i]);
    free(c->frames);
    for (int i = 0; i < c->ngrave; i++) free(c->graveyard[i]);
    free(c->graveyard);
    c->frames = NULL;
    c->nframes = 0;
}

void evs_push(Ev *ev, int kind)
{
    EvCore *c = ev->core;
    if (c->nframes >= EV_MAX_FRAMES)
        ev_error(ev, (Span){SRC_NONE, 0, 0}, "too many nested scopes");
    if (c->nframes == c->capframes) {
        c->capframes *= 2;
        Frame *nf = realloc(c->frames, (size_t)c->capframes * sizeof(Frame));
        if (!nf) abort();
        c->frames = nf;
    }
    Frame *f = &c->frames[c->nframes++];
    memset(f, 0, sizeof *f);
    f->kind = kind;
}

void evs_pop(Ev *ev)
{
    EvCore *c = ev->core;
    if (c->nframes <= 1) return;
    frame_clear(&c->frames[--c->nframes]);
}

void evs_truncate(Ev *ev, int n)
{
    while (ev->core->nframes > n && ev->core->nframes > 1) evs_pop(ev);
}

static Sym **slot(Frame *f, const char *name, uint32_t h)
{
    uint32_t m = f->cap - 1, i = h & m;
    for (;;) {
        Sym *s = f->tab[i];
        if (!s || (s->hash == h && strcmp(s->name, name) == 0)) return &f->tab[i];
        i = (i + 1) & m;
    }
}

Sym *evs_find_in(Frame *f, const char *name)
{
    if (!f->tab) return NULL;
    return *slot(f, name, hash_str(name));
}

Sym *evs_find(Ev *ev, const char *name)
{
    EvCore *c = ev->core;
    uint32_t h = hash_str(name);
    for (int i = c->nframes - 1; i >= 0; i--) {
        Frame *f = &c->frames[i];
        if (!f->tab) continue;
        Sym *s = *slot(f, name, h);
        if (s) return s;
    }
    return NULL;
}

static void grow(Frame *f)
{
    uint32_t ncap = f->cap ? f->cap * 2 : 8;
    Sym **nt = xcalloc(ncap, sizeof(Sym *));
    Sym **old = f->tab;
    uint32_t ocap = f->cap;
    f->tab = nt;
    f->cap = ncap;
    for (uint32_t i = 0; i < ocap; i++)
        if (old[i]) *slot(f, old[i]->name, old[i]->hash) = old[i];
    free(old);
}

Sym *evs_define(Ev *ev, Frame *f, const char *name)
{
    uint32_t h = hash_str(name);
    if (f->tab) {
        Sym *s = *slot(f, name, h);
        if (s) return s;
    }
    if ((f->n + 1) * 4 > f->cap * 3) grow(f);
    Sym **sp = slot(f, name, h);
    Sym *s = xcalloc(1, sizeof *s);
    s->name = arena_strdup(ev->arena, name);
    s->hash = h;
    s->v.kind = V_NONE;
    *sp = s;
    f->n++;
    return s;
}

/* Removes the most local definition; the symbol itself is kept until ev_free because a
 * by-reference parameter may still point at it. */
int evs_undef(Ev *ev, const char *name)
{
    EvCore *c = ev->core;
    uint32_t h = hash_str(name);
    for (int i = c->nframes - 1; i >= 0; i--) {
        Frame *f = &c->frames[i];
        if (!f->tab) continue;
        Sym **sp = slot(f, name, h);
        if (!*sp) continue;
        Sym *s = *sp;
        /* delete with backward-shift so probing stays correct */
        uint32_t m = f->cap - 1, j = (uint32_t)(sp - f->tab);
        f->tab[j] = NULL;
        for (uint32_t k = (j + 1) & m; f->tab[k]; k = (k + 1) & m) {
            Sym *t = f->tab[k];
            f->tab[k] = NULL;
            *slot(f, t->name, t->hash) = t;
        }
        f->n--;
        s->v.kind = V_NONE;
        s->ref = NULL;
        if (c->ngrave == c->capgrave) {
            c->capgrave = c->capgrave ? c->capgrave * 2 : 16;
            Sym **g = realloc(c->graveyard, (size_t)c->capgrave * sizeof(Sym *));
            if (!g) abort();
            c->graveyard = g;
        }
        c->graveyard[c->ngrave++] = s;
        return 1;
    }
    return 0;
}

/* ev_lookup: innermost frame first, following by-reference parameters. */
Value *ev_lookup(Ev *ev, const char *name)
{
    EvCore *c = ev->core;
    if (c->fn_depth > 0) {
        Frame *f = &c->frames[c->nframes - 1];
        if (f->kind == FR_FUNC)
            for (int i = 0; i < f->np; i++)
                if (!strcmp(f->pnames[i], name)) return &f->pvals[i];
    }
    Value *v = evs_value(evs_find(ev, name));
    if (!v || v->kind == V_NONE) return NULL;
    return v;
}

/* #local: the innermost include/macro frame (the global one in the main file).
 * #declare: an existing symbol of that name wherever it is visible, else a new global.
 * Either way, a by-reference parameter found there is written through (as POV-Ray does). */
void ev_declare(Ev *ev, const char *name, const Value *v, int local)
{
    EvCore *c = ev->core;
    Sym *s;
    if (local) {
        int i = c->nframes - 1;
        while (i > 0 && c->frames[i].kind == FR_FUNC) i--;
        s = evs_define(ev, &c->frames[i], name);
    } else {
        s = evs_find(ev, name);
        if (!s) s = evs_define(ev, &c->frames[0], name);
    }
    Value tmp;
    ev_value_copy(ev, &tmp, v);
    *evs_value(s) = tmp;
}

/* edit distance between a and b, or limit+1 when it exceeds limit */
static int edit_distance(const char *a, const char *b, int limit)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 64 || lb > 64) return limit + 1;
    if ((la > lb ? la - lb : lb - la) > (size_t)limit) return limit + 1;
    int row[65];
    for (size_t j = 0; j <= lb; j++) row[j] = (int)j;
    for (size_t i = 1; i <= la; i++) {
        int prev = row[0], best;
        row[0] = (int)i;
        best = row[0];
        for (size_t j = 1; j <= lb; j++) {
            int cur = row[j];
            int sub = prev + (a[i - 1] != b[j - 1]);
            int del = row[j] + 1, ins = row[j - 1] + 1;
            row[j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
            prev = cur;
            if (row[j] < best) best = row[j];
        }
        if (best > limit) return limit + 1;
    }
    return row[lb];
}

/* A visible identifier close to `name` (for "did you mean"), or a keyword, or NULL. */
const char *evs_suggest(Ev *ev, const char *name)
{
    EvCore *c = ev->core;
    const char *best = NULL;
    size_t len = strlen(name);
    if (len < 3) return NULL;
    int bestd = len <= 5 ? 1 : 2;
    const int limit = bestd;
    for (int i = c->nframes - 1; i >= 0; i--) {
        Frame *f = &c->frames[i];
        for (uint32_t k = 0; f->tab && k < f->cap; k++) {
            Sym *s = f->tab[k];
            if (!s || evs_value(s)->kind == V_NONE) continue;
            int d = edit_distance(name, s->name, bestd);
            if (d <= bestd && (d < bestd || !best)) { best = s->name; bestd = d; }
        }
        if (f->kind == FR_FUNC)
            for (int k = 0; k < f->np; k++) {
                int d = edit_distance(name, f->pnames[k], bestd);
                if (d <= bestd && (d < bestd || !best)) { best = f->pnames[k]; bestd = d; }
            }
    }
    if (!best) {
        const char *k = kw_suggest(name, len);
        if (k && edit_distance(name, k, limit) <= limit) best = k;
    }
    return best;
}

_Noreturn void ev_undeclared(Ev *ev, Span at, const char *name)
{
    const char *s = evs_suggest(ev, name);
    if (s && strcmp(s, name) != 0)
        ev_error(ev, at, "undeclared identifier '%s' (did you mean '%s'?)", name, s);
    ev_error(ev, at, "undeclared identifier '%s'", name);
}
