/* keywords.c — keyword/directive tables from keywords.def: names, classes, lookup, suggestions. */
#include <string.h>
#include "lexer/keywords.h"

typedef struct KwEntry { const char *name; unsigned char len; unsigned char cls; } KwEntry;

static const KwEntry kw_table[K__COUNT] = {
#define KW(w, c) { #w, sizeof(#w) - 1, KC_##c },
#define DIR(w)
#include "lexer/keywords.def"
#undef KW
#undef DIR
};

static const KwEntry dir_table[D__COUNT] = {
#define KW(w, c)
#define DIR(w) { #w, sizeof(#w) - 1, 0 },
#include "lexer/keywords.def"
#undef KW
#undef DIR
};

const char *kw_name(KwId k)
{
    return (unsigned)k < K__COUNT ? kw_table[k].name : "?";
}

KwClass kw_class(KwId k)
{
    return (unsigned)k < K__COUNT ? (KwClass)kw_table[k].cls : KC_ITEM;
}

/* bytewise comparison of (s,n) with a table entry, as strcmp would order them */
static int cmp_entry(const char *s, size_t n, const KwEntry *e)
{
    size_t m = n < e->len ? n : e->len;
    int c = memcmp(s, e->name, m);
    if (c) return c;
    return n < e->len ? -1 : n > e->len ? 1 : 0;
}

int kw_lookup(const char *s, size_t n)
{
    if (n == 0 || n > 32 || s[0] < 'a' || s[0] > 'z') return -1; /* keywords are lower case */
    size_t lo = 0, hi = K__COUNT;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        int c = cmp_entry(s, n, &kw_table[mid]);
        if (c == 0) return (int)mid;
        if (c < 0) hi = mid; else lo = mid + 1;
    }
    return -1;
}

const char *dir_name(DirId d)
{
    return (unsigned)d < D__COUNT ? dir_table[d].name : "?";
}

int dir_lookup(const char *s, size_t n)
{
    for (int i = 0; i < D__COUNT; i++)
        if (cmp_entry(s, n, &dir_table[i]) == 0) return i;
    return -1;
}

/* Optimal string alignment distance (adjacent transpositions count 1), capped: returns a
 * value > cap as soon as every cell of a row exceeds cap. */
static int edit_distance(const char *a, size_t n, const char *b, size_t m, int cap)
{
    enum { MAXL = 64 };
    if (n >= MAXL || m >= MAXL) return cap + 1;
    if ((n > m ? n - m : m - n) > (size_t)cap) return cap + 1;
    int d0[MAXL], d1[MAXL], d2[MAXL]; /* rows i-2, i-1, i */
    int *pp = d0, *p = d1, *c = d2;
    for (size_t j = 0; j <= m; j++) p[j] = (int)j;
    for (size_t i = 1; i <= n; i++) {
        c[0] = (int)i;
        int rowmin = c[0];
        for (size_t j = 1; j <= m; j++) {
            int cost = a[i - 1] != b[j - 1];
            int v = p[j - 1] + cost;
            if (p[j] + 1 < v) v = p[j] + 1;
            if (c[j - 1] + 1 < v) v = c[j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && pp[j - 2] + 1 < v)
                v = pp[j - 2] + 1;
            c[j] = v;
            if (v < rowmin) rowmin = v;
        }
        if (rowmin > cap) return cap + 1;
        int *t = pp; pp = p; p = c; c = t;
    }
    return p[m];
}

static const char *suggest_in(const KwEntry *tab, int count, const char *s, size_t n)
{
    const char *best = NULL;
    int bestd = n <= 4 ? 2 : 3; /* one better than the largest distance accepted */
    for (int i = 0; i < count; i++) {
        int d = edit_distance(s, n, tab[i].name, tab[i].len, bestd - 1);
        if (d < bestd) { bestd = d; best = tab[i].name; }
    }
    return best;
}

const char *kw_suggest(const char *s, size_t n)
{
    return suggest_in(kw_table, K__COUNT, s, n);
}

const char *dir_suggest(const char *s, size_t n)
{
    return suggest_in(dir_table, D__COUNT, s, n);
}
