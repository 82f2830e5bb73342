/* roots.c — stable quadratic roots and Sturm-sequence isolation of polynomial roots. */
#include <math.h>
#include <string.h>
#include "render/roots.h"

int rt_solve_quadratic(double a, double b, double c, double out[2])
{
    if (a == 0.0) {
        if (b == 0.0)
            return 0;
        out[0] = -c / b;
        return 1;
    }
    double disc = b * b - 4.0 * a * c;
    if (disc < 0.0)
        return 0;
    double s = sqrt(disc);
    double q = -0.5 * (b + (b >= 0.0 ? s : -s));
    double r0, r1;
    if (q == 0.0) {            /* b == 0 and c == 0: double root at 0 */
        out[0] = out[1] = 0.0;
        return 2;
    }
    r0 = q / a;
    r1 = c / q;
    if (r0 > r1) { double t = r0; r0 = r1; r1 = t; }
    out[0] = r0;
    out[1] = r1;
    return 2;
}

#define MAXDEG 6

typedef struct Poly { int deg; double c[MAXDEG + 1]; } Poly;   /* c[i]: coefficient of t^i */

static double poly_eval(const Poly *p, double t)
{
    double v = p->c[p->deg];
    for (int i = p->deg - 1; i >= 0; i--)
        v = v * t + p->c[i];
    return v;
}

/* Remainder of a / b, negated (the Sturm step); returns its degree or -1 when ~zero. */
static void poly_neg_rem(const Poly *a, const Poly *b, Poly *r)
{
    Poly w = *a;
    double scale = 0;
    for (int i = 0; i <= a->deg; i++)
        scale = fmax(scale, fabs(a->c[i]));
    for (int k = a->deg - b->deg; k >= 0; k--) {
        double f = w.c[k + b->deg] / b->c[b->deg];
        for (int j = 0; j <= b->deg; j++)
            w.c[k + j] -= f * b->c[j];
        w.c[k + b->deg] = 0.0;
    }
    int d = b->deg - 1;
    while (d >= 0 && fabs(w.c[d]) <= 1e-12 * scale)
        d--;
    r->deg = d;
    for (int i = 0; i <= (d < 0 ? 0 : d); i++)
        r->c[i] = -w.c[i];
    if (d < 0)
        r->c[0] = 0.0;
}

typedef struct Sturm { int n; Poly p[MAXDEG + 1]; } Sturm;

static void sturm_build(Sturm *s, const Poly *p)
{
    s->p[0] = *p;
    Poly *d = &s->p[1];
    d->deg = p->deg - 1;
    for (int i = 1; i <= p->deg; i++)
        d->c[i - 1] = i * p->c[i];
    s->n = 2;
    while (s->p[s->n - 1].deg > 0 && s->n <= MAXDEG) {
        Poly r;
        poly_neg_rem(&s->p[s->n - 2], &s->p[s->n - 1], &r);
        if (r.deg < 0)
            break;
        s->p[s->n++] = r;
    }
}

static int sturm_changes(const Sturm *s, double t)
{
    int changes = 0;
    double prev = 0.0;
    for (int i = 0; i < s->n; i++) {
        double v = poly_eval(&s->p[i], t);
        if (v == 0.0)
            continue;
        if (prev != 0.0 && ((v < 0) != (prev < 0)))
            changes++;
        prev = v;
    }
    return changes;
}

/* Refines the single root of p in (a, b): bisection guarded Newton. */
static double refine(const Poly *p, const Poly *dp, double a, double b)
{
    double fa = poly_eval(p, a), fb = poly_eval(p, b);
    if (fb == 0.0) return b;
    if (fa == 0.0) {
        /* a root at a itself is not one of (a, b]'s (a ray starting on the surface): bracket
         * the counted one with p's sign just right of a, the sign of p'(a) */
        fa = poly_eval(dp, a);
        if (fa == 0.0) fa = -fb;
    }
    if ((fa < 0) == (fb < 0)) {
        /* even-multiplicity root (no sign change): minimise |p| by bisection on p' */
        double lo = a, hi = b;
        for (int i = 0; i < 100 && hi - lo > 1e-15 * (fabs(lo) + fabs(hi) + 1e-300); i++) {
            double m = 0.5 * (lo + hi);
            double dm = poly_eval(dp, m), dl = poly_eval(dp, lo);
            if ((dm < 0) == (dl < 0)) lo = m; else hi = m;
        }
        return 0.5 * (lo + hi);
    }
    double x = 0.5 * (a + b);
    for (int i = 0; i < 100; i++) {
        double fx = poly_eval(p, x);
        if (fx == 0.0)
            return x;
        if ((fx < 0) == (fa < 0)) { a = x; fa = fx; } else { b = x; fb = fx; }
        double d = poly_eval(dp, x);
        double nx = d != 0.0 ? x - fx / d : 0.5 * (a + b);
        if (!(nx > a && nx < b))
            nx = 0.5 * (a + b);
        if (fabs(nx - x) <= 1e-15 * (fabs(x) + 1e-300) || b - a <= 1e-15 * (fabs(a) + fabs(b)))
            return nx;
        x = nx;
    }
    return x;
}

static int isolate(const Sturm *s, double a, double b, int na, int nb, double *out, int n, int depth)
{
    int k = na - nb;
    if (k <= 0)
        return n;
    if (k == 1 || depth > 60 || b - a <= 1e-14 * (fabs(a) + fabs(b))) {
        out[n++] = refine(&s->p[0], &s->p[1], a, b);
        return n;
    }
    double m = 0.5 * (a + b);
    int nm = sturm_changes(s, m);
    n = isolate(s, a, m, na, nm, out, n, depth + 1);
    return isolate(s, m, b, nm, nb, out, n, depth + 1);
}

int rt_solve_poly_sturm(const double *c, int n, double lo, double hi, double *out)
{
    Poly p;
    int lead = 0;
    while (lead < n && c[lead] == 0.0)
        lead++;
    p.deg = n - lead;
    if (p.deg <= 0 || p.deg > MAXDEG)
        return 0;
    for (int i = 0; i <= p.deg; i++)
        p.c[p.deg - i] = c[lead + i] / c[lead];
    if (p.deg <= 2) {
        double r[2];
        int k = p.deg == 2 ? rt_solve_quadratic(1.0, p.c[1], p.c[0], r) : (r[0] = -p.c[0], 1);
        int m = 0;
        for (int i = 0; i < k; i++)
            if (r[i] > lo && r[i] < hi)
                out[m++] = r[i];
        return m;
    }
    Sturm s;
    sturm_build(&s, &p);
    int na = sturm_changes(&s, lo), nb = sturm_changes(&s, hi);
    return isolate(&s, lo, hi, na, nb, out, 0, 0);
}
