/* numlist.c — packed literal lists (A_NUMLIST): number literals, finding a run, decoding it. */
#include <stdlib.h>
#include "parser/numlist.h"

/* Decimal to double. Exact fast path (Clinger): up to 19 significant digits that fit in 2^53
 * and a power of ten <= 22 give one correctly rounded multiply or divide; else strtod. */
double prs_number(const char *s, size_t n)
{
    static const double p10[] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                                  1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21,
                                  1e22 };
    uint64_t m = 0;
    int digits = 0, scale = 0;
    size_t i = 0;
    for (; i < n && s[i] >= '0' && s[i] <= '9'; i++) {
        if (m == 0 && s[i] == '0') continue;
        if (++digits > 19) goto slow;
        m = m * 10 + (uint64_t)(s[i] - '0');
    }
    if (i < n && s[i] == '.') {
        for (i++; i < n && s[i] >= '0' && s[i] <= '9'; i++) {
            if (m == 0 && s[i] == '0') { scale--; continue; }
            if (++digits > 19) goto slow;
            m = m * 10 + (uint64_t)(s[i] - '0');
            scale--;
        }
    }
    if (i < n) goto slow; /* exponent */
    if (m == 0) return 0.0;
    if (m > (UINT64_C(1) << 53) || scale < -22) goto slow;
    return (double)m / p10[-scale];
slow:
    {
        char buf[64];
        if (n < sizeof buf) {      /* the literal is not NUL-terminated in the source text */
            for (size_t k = 0; k < n; k++) buf[k] = s[k];
            buf[n] = '\0';
            return strtod(buf, NULL);
        }
        char *b = malloc(n + 1);
        if (!b) abort();
        for (size_t k = 0; k < n; k++) b[k] = s[k];
        b[n] = '\0';
        double v = strtod(b, NULL);
        free(b);
        return v;
    }
}

static int is_dig(char c) { return c >= '0' && c <= '9'; }

uint32_t prs_number_len(const char *t, uint32_t len, uint32_t i)
{
    uint32_t j = i;
    if (j < len && is_dig(t[j])) {
        while (j < len && is_dig(t[j])) j++;
        if (j < len && t[j] == '.')
            for (j++; j < len && is_dig(t[j]); j++) {}
    } else if (j + 1 < len && t[j] == '.' && is_dig(t[j + 1])) {
        for (j++; j < len && is_dig(t[j]); j++) {}
    } else {
        return 0;
    }
    if (j < len && (t[j] == 'e' || t[j] == 'E')) {
        uint32_t k = j + 1;
        if (k < len && (t[k] == '+' || t[k] == '-')) k++;
        if (k < len && is_dig(t[k])) {
            while (k < len && is_dig(t[k])) k++;
            j = k;
        }
    }
    return j - i;
}

/* white space and comments (an unterminated comment runs to the end: the lexer reports it) */
static uint32_t skip_slow(const char *t, uint32_t len, uint32_t i)
{
    for (;;) {
        while (i < len && (t[i] == ' ' || t[i] == '\t' || t[i] == '\r' || t[i] == '\n' ||
                           t[i] == '\f' || t[i] == '\v'))
            i++;
        if (i + 1 < len && t[i] == '/' && t[i + 1] == '/') {
            while (i < len && t[i] != '\n') i++;
        } else if (i + 1 < len && t[i] == '/' && t[i + 1] == '*') {
            int depth = 1;
            for (i += 2; i < len && depth;) {
                if (i + 1 < len && t[i] == '/' && t[i + 1] == '*') { depth++; i += 2; }
                else if (i + 1 < len && t[i] == '*' && t[i + 1] == '/') { depth--; i += 2; }
                else i++;
            }
        } else {
            return i;
        }
    }
}

static inline uint32_t skip(const char *t, uint32_t len, uint32_t i)
{
    while (i < len && (t[i] == ' ' || t[i] == '\n'))  /* the usual case, inline */
        i++;
    if (i < len && (t[i] == '/' || t[i] == '\t' || t[i] == '\r' || t[i] == '\f' || t[i] == '\v'))
        return skip_slow(t, len, i);
    return i;
}

static int num_start(const char *t, uint32_t len, uint32_t i)
{
    return i < len && (is_dig(t[i]) || (t[i] == '.' && i + 1 < len && is_dig(t[i + 1])));
}

/* A number with an optional '-' (folded into the literal by the grammar) at t[i]: its end, or
 * 0. v (may be NULL) gets its value. */
static uint32_t signed_num(const char *t, uint32_t len, uint32_t i, double *v, uint32_t *beg)
{
    if (beg) *beg = i;
    int neg = 0;
    if (i < len && t[i] == '-') {
        neg = 1;
        i = skip(t, len, i + 1);
    }
    if (v) {                   /* the usual short decimal: length and value in one pass */
        uint64_t m = 0;
        uint32_t j = i;
        while (j < len && is_dig(t[j]) && j - i < 15) m = m * 10 + (uint64_t)(t[j++] - '0');
        int scale = 0;
        if (j < len && t[j] == '.' && j > i) {
            uint32_t d0 = ++j;
            while (j < len && is_dig(t[j]) && j - i < 16) m = m * 10 + (uint64_t)(t[j++] - '0');
            scale = (int)(j - d0);
        }
        if (j > i && !(j < len && (is_dig(t[j]) || t[j] == 'e' || t[j] == 'E' || t[j] == '.'))) {
            static const double p10[] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9,
                                          1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16 };
            double x = (double)m / p10[scale];     /* exact operands: correctly rounded */
            *v = neg ? -x : x;
            return j;
        }
    }
    uint32_t n = prs_number_len(t, len, i);
    if (!n) return 0;
    if (v) {
        double x = prs_number(t + i, n);
        *v = neg ? -x : x;
    }
    return i + n;
}

/* An item at t[i] (a number, or a vector of 2..5 numbers): its end, or 0 when it is not a
 * literal item. out (may be NULL) gets the values. */
static uint32_t item(const char *t, uint32_t len, uint32_t i, PrsNumItem *out)
{
    double *v = out ? out->v : NULL;
    if (out) out->beg = i;
    if (i < len && t[i] != '<') {
        uint32_t e = signed_num(t, len, i, v, NULL);
        if (out) { out->n = 0; out->end = e; }
        return e;
    }
    int n = 0, comma = 1;        /* after '<' or ',': a component (with a sign) may follow */
    i = skip(t, len, i + 1);
    for (;;) {
        if (i >= len) return 0;
        char c = t[i];
        if (c == '>') {
            if (n < 2 || (comma && n == 0)) return 0;
            if (out) { out->n = n; out->end = i + 1; }
            return i + 1;
        }
        if (c == ',') {
            if (comma) return 0;            /* ",," or "<," is a syntax error: not ours */
            comma = 1;
            i = skip(t, len, i + 1);
            continue;
        }
        if (c == '-' && !comma) return 0;   /* `<1 -2>` is a subtraction */
        if (n == 5) return 0;
        uint32_t e = signed_num(t, len, i, v ? &v[n] : NULL, out ? &out->cbeg[n] : NULL);
        if (!e) return 0;
        if (out) out->cend[n] = e;
        n++;
        comma = 0;
        i = skip(t, len, e);
    }
}

/* What may follow a complete item for it to stand alone (not continued by an operator):
 * 1 another item follows (or a comma), 2 the run ends here, 0 the item is not independent. */
static int after_item(const char *t, uint32_t len, uint32_t i)
{
    if (i >= len) return 2;
    char c = t[i];
    if (c == ',' || c == '<' || num_start(t, len, i)) return 1;
    if (c == '}' || c == '#' || c == '"' || c == ';' || c == '_' ||
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'))
        return 2;
    return 0;
}

uint32_t prs_numlist_scan(const char *t, uint32_t len, uint32_t i, uint32_t *beg, uint32_t *end)
{
    uint32_t count = 0, last = i, first = i;
    int comma = 1;                 /* at the start and after a comma, '-' is a sign */
    i = skip(t, len, i);
    for (;;) {
        if (i < len && t[i] == ',') {
            comma = 1;
            i = skip(t, len, i + 1);
            continue;
        }
        if (i >= len || !(t[i] == '<' || num_start(t, len, i) || (comma && t[i] == '-'))) break;
        uint32_t e = item(t, len, i, NULL);
        if (!e) break;
        uint32_t j = skip(t, len, e);
        int a = after_item(t, len, j);
        if (a == 0) break;
        if (count++ == 0) first = i;
        last = e;
        i = j;
        comma = 0;
        if (a == 2) break;
    }
    *beg = first;
    *end = last;
    return count;
}

int prs_numlist_next(PrsNumCursor *c, PrsNumItem *out)
{
    uint32_t i = skip(c->t, c->end, c->pos);
    while (i < c->end && c->t[i] == ',') i = skip(c->t, c->end, i + 1);
    if (i >= c->end) { c->pos = c->end; return 0; }
    uint32_t e = item(c->t, c->end, i, out);
    if (!e) { c->pos = c->end; return 0; }   /* cannot happen on a scanned run */
    c->pos = e;
    return 1;
}
