/* geom_test.c — property tests (seeded random rays) for transforms, shapes, CSG and the BVH. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "render/accel.h"
#include "render/shape.h"
#include "render/roots.h"
#include "render/tolerance.h"
#include "render/render.h"

/* ---- helpers ----------------------------------------------------------------------------- */

static uint64_t rng_state;
static void rng_seed(uint64_t s) { rng_state = s * 0x9E3779B97F4A7C15ull + 1; }
static double rnd(void)       /* [0, 1) */
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}
static double rnd_in(double a, double b) { return a + (b - a) * rnd(); }
static V3 rnd_unit(void)
{
    for (;;) {
        V3 v = v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
        double l = v3_dot(v, v);
        if (l > 1e-4 && l <= 1.0)
            return v3_scale(v, 1.0 / sqrt(l));
    }
}

#define MAXOBJ 64
typedef struct Pool { RgObject o[MAXOBJ]; Xform x[MAXOBJ]; RgObject *kid[MAXOBJ][8]; int n, nx; } Pool;
static Pool pool;

static RgObject *new_obj(RgKind k)
{
    assert_true(pool.n < MAXOBJ);
    RgObject *o = &pool.o[pool.n++];
    memset(o, 0, sizeof *o);
    o->kind = k;
    return o;
}
static Xform *new_xf(void) { assert_true(pool.nx < MAXOBJ); return &pool.x[pool.nx++]; }

static RgObject *mk_sphere(V3 c, double r)
{
    RgObject *o = new_obj(RG_SPHERE);
    o->u.sphere.center = c;
    o->u.sphere.radius = r;
    return o;
}
static RgObject *mk_box(V3 lo, V3 hi)
{
    RgObject *o = new_obj(RG_BOX);
    o->u.box.lo = lo;
    o->u.box.hi = hi;
    return o;
}
static RgObject *mk_cone(RgKind k, V3 b, double br, V3 c, double cr, unsigned flags)
{
    RgObject *o = new_obj(k);
    o->u.cone.base = b;
    o->u.cone.cap = c;
    o->u.cone.base_r = br;
    o->u.cone.cap_r = k == RG_CYLINDER ? br : cr;
    o->flags = flags;
    return o;
}
static RgObject *mk_csg(RgKind k, int n, ...)
{
    RgObject *o = new_obj(k);
    RgObject **kids = pool.kid[pool.n - 1];
    va_list ap;
    va_start(ap, n);
    for (int i = 0; i < n; i++)
        kids[i] = va_arg(ap, RgObject *);
    va_end(ap);
    o->kids = kids;
    o->nkids = n;
    return o;
}
static int setup(void **st) { (void)st; pool.n = pool.nx = 0; rng_seed(12345); return 0; }

/* All hits (any object) along the ray by repeated nearest queries. */
static int all_hits(const RgObject *o, V3 ro, V3 rd, double *ts, V3 *ns, int max)
{
    int n = 0;
    double tmin = 1e-9;
    uint64_t tests = 0;
    RtIsect h;
    while (n < max && rt_obj_nearest(NULL, o, ro, rd, tmin, TOL_MAX_DIST, 0, &h, &tests)) {
        ts[n] = h.t;
        ns[n] = v3_norm(h.n);
        n++;
        tmin = h.t + 1e-7 * (1 + fabs(h.t));
    }
    return n;
}

/* ---- xform ------------------------------------------------------------------------------ */

static void assert_v3_near(V3 a, V3 b, double eps)
{
    assert_true(fabs(a.x - b.x) <= eps);
    assert_true(fabs(a.y - b.y) <= eps);
    assert_true(fabs(a.z - b.z) <= eps);
}

static void test_xf_rotate(void **st)
{
    (void)st;
    Xform t;
    xf_rotate(&t, v3(0, 90, 0));          /* checked with POV-Ray: <1,0,0> -> <0,0,-1> */
    assert_v3_near(xf_point(&t, v3(1, 0, 0)), v3(0, 0, -1), 1e-15);
    xf_rotate(&t, v3(90, 0, 0));
    assert_v3_near(xf_point(&t, v3(0, 1, 0)), v3(0, 0, 1), 1e-15);
    xf_rotate(&t, v3(0, 0, 90));
    assert_v3_near(xf_point(&t, v3(1, 0, 0)), v3(0, 1, 0), 1e-15);
    /* order: x first, then y, then z */
    Xform a, b, c, abc;
    xf_rotate(&a, v3(30, 0, 0));
    xf_rotate(&b, v3(0, 40, 0));
    xf_rotate(&c, v3(0, 0, 50));
    xf_compose(&abc, &a, &b);
    xf_compose(&abc, &abc, &c);
    xf_rotate(&t, v3(30, 40, 50));
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++)
            assert_true(fabs(t.m[i][j] - abc.m[i][j]) < 1e-14);
    Xform ax;
    xf_axis_rotate(&ax, v3(0, 2, 0), 37);
    xf_rotate(&t, v3(0, 37, 0));
    assert_v3_near(xf_point(&ax, v3(1, 2, 3)), xf_point(&t, v3(1, 2, 3)), 1e-14);
}

static void test_xf_scale_translate_matrix(void **st)
{
    (void)st;
    Xform t;
    xf_scale(&t, v3(2, 0, -3));           /* 0 taken as 1 */
    assert_v3_near(xf_point(&t, v3(1, 1, 1)), v3(2, 1, -3), 0);
    assert_v3_near(xf_inv_point(&t, v3(2, 1, -3)), v3(1, 1, 1), 1e-15);
    xf_translate(&t, v3(1, 2, 3));
    assert_v3_near(xf_point(&t, v3(0, 0, 0)), v3(1, 2, 3), 0);
    assert_v3_near(xf_dir(&t, v3(1, 0, 0)), v3(1, 0, 0), 0);
    /* POV matrix is for row vectors: p' = p * V, last row the translation */
    double v[12] = {1, 2, 0, 0, 1, 0, 0, 0, 1, 5, 6, 7};
    assert_int_equal(xf_matrix(&t, v), 0);
    assert_v3_near(xf_point(&t, v3(1, 0, 0)), v3(6, 8, 7), 1e-15);   /* x*row0 + row3 */
    assert_v3_near(xf_inv_point(&t, v3(6, 8, 7)), v3(1, 0, 0), 1e-14);
    double sing[12] = {1, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0};
    Xform keep = t;
    assert_int_equal(xf_matrix(&t, sing), -1);
    assert_memory_equal(&keep, &t, sizeof t);
    Xform id;
    xf_identity(&id);
    assert_true(xf_is_identity(&id));
    assert_false(xf_is_identity(&t));
}

static void test_xf_roundtrip(void **st)
{
    (void)st;
    for (int k = 0; k < 200; k++) {
        Xform acc, s;
        xf_identity(&acc);
        for (int j = 0; j < 5; j++) {
            switch ((int)(rnd() * 4)) {
            case 0: xf_rotate(&s, v3(rnd_in(-360, 360), rnd_in(-360, 360), rnd_in(-360, 360))); break;
            case 1: xf_scale(&s, v3(rnd_in(0.1, 5), rnd_in(-5, -0.1), rnd_in(0.1, 5))); break;
            case 2: xf_translate(&s, v3(rnd_in(-9, 9), rnd_in(-9, 9), rnd_in(-9, 9))); break;
            default: {
                double v[12];
                for (int i = 0; i < 12; i++) v[i] = rnd_in(-2, 2);
                v[0] += 3; v[4] += 3; v[8] += 3;
                assert_int_equal(xf_matrix(&s, v), 0);
            }
            }
            xf_compose(&acc, &acc, &s);
        }
        V3 p = v3(rnd_in(-5, 5), rnd_in(-5, 5), rnd_in(-5, 5));
        V3 q = xf_point(&acc, p);
        assert_v3_near(xf_inv_point(&acc, q), p, 1e-9 * (1 + v3_len(q)));
        V3 d = rnd_unit();
        assert_v3_near(xf_inv_dir(&acc, xf_dir(&acc, d)), d, 1e-9);
        /* normals stay perpendicular to transformed tangents */
        V3 n = rnd_unit(), tg = v3_cross(n, rnd_unit());
        assert_true(fabs(v3_dot(xf_normal(&acc, n), xf_dir(&acc, tg))) < 1e-9 * (1 + v3_len(xf_dir(&acc, tg)) * v3_len(xf_normal(&acc, n))));
        Xform inv;
        xf_invert(&inv, &acc);
        assert_v3_near(xf_point(&inv, q), p, 1e-9 * (1 + v3_len(q)));
    }
}

/* ---- per-shape properties --------------------------------------------------------------- */

/* Distance-like residual of the surface through p (0 on the surface). */
static double surf_residual(const RgObject *o, V3 p)
{
    switch (o->kind) {
    case RG_SPHERE: return v3_len(v3_sub(p, o->u.sphere.center)) - o->u.sphere.radius;
    case RG_BOX: {
        V3 l = o->u.box.lo, h = o->u.box.hi;
        double d = HUGE_VAL;
        double c[6] = {p.x - l.x, h.x - p.x, p.y - l.y, h.y - p.y, p.z - l.z, h.z - p.z};
        for (int i = 0; i < 6; i++) d = d_min(d, fabs(c[i]));
        return d;
    }
    case RG_TORUS: {
        double l = sqrt(p.x * p.x + p.z * p.z) - o->u.torus.major;
        return sqrt(l * l + p.y * p.y) - o->u.torus.minor;
    }
    case RG_QUADRIC: {
        RgObject tmp = *o;
        (void)tmp;
        double v = o->u.quadric.a * p.x * p.x + o->u.quadric.b * p.y * p.y + o->u.quadric.c * p.z * p.z +
                   o->u.quadric.j;
        return v;
    }
    default: return 0.0;
    }
}

/* Shoots seeded rays from a sphere of radius `far` around the origin towards the shape and
 * checks every hit: on the surface, unit outward normal, alternating entries and exits. */
static void check_shape(const RgObject *o, double scale, int closed, int convex)
{
    int hits_seen = 0;
    for (int k = 0; k < 3000; k++) {
        V3 ro = v3_scale(rnd_unit(), 4.0 * scale);
        V3 target = v3_scale(v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1)), scale);
        V3 rd = v3_norm(v3_sub(target, ro));
        double ts[16];
        V3 ns[16];
        int n = all_hits(o, ro, rd, ts, ns, 16);
        hits_seen += n;
        if (convex)
            assert_true(n <= 2);
        if (closed)
            assert_true(n % 2 == 0 || n == 1);   /* 1: tangent grazing */
        for (int i = 0; i < n; i++) {
            V3 p = v3_madd(ro, rd, ts[i]);
            assert_true(fabs(surf_residual(o, p)) < 1e-9 * scale + 1e-12);
            assert_true(fabs(v3_len(ns[i]) - 1.0) < 1e-12);
            if (closed) {
                double e = 1e-6 * scale;
                /* ignore hits within e of a sharp edge where both probes may leave the solid */
                bool in_m = rt_obj_inside(NULL, o, false, v3_madd(p, ns[i], -e));
                bool in_p = rt_obj_inside(NULL, o, false, v3_madd(p, ns[i], e));
                if (in_m != in_p || n == 2) {
                    assert_true(in_m);
                    assert_false(in_p);
                }
                /* entering hits face the ray, exiting ones do not */
                if (n == 2)
                    assert_true((v3_dot(ns[i], rd) < 0) == (i == 0));
            }
        }
    }
    assert_true(hits_seen > 100);
}

/* From inside a closed convex shape, a ray hits exactly once. */
static void check_from_inside(const RgObject *o, V3 lo, V3 hi)
{
    int tried = 0;
    for (int k = 0; k < 20000 && tried < 1000; k++) {
        V3 p = v3(rnd_in(lo.x, hi.x), rnd_in(lo.y, hi.y), rnd_in(lo.z, hi.z));
        if (!rt_obj_inside(NULL, o, false, p))
            continue;
        tried++;
        double ts[8];
        V3 ns[8];
        V3 d = rnd_unit();
        int n = all_hits(o, p, d, ts, ns, 8);
        assert_int_equal(n, 1);
        assert_true(v3_dot(ns[0], d) > 0);    /* leaving: outward normal along the ray */
    }
    assert_true(tried > 500);
}

static void test_sphere(void **st)
{
    (void)st;
    RgObject *s = mk_sphere(v3(0.1, -0.2, 0.3), 0.9);
    check_shape(s, 1, 1, 1);
    check_from_inside(s, v3(-1, -1, -1), v3(1, 1, 1));
    /* huge and tiny spheres, directly and through a scale */
    RgObject *big = mk_sphere(v3(0, 0, 0), 1e6);
    check_shape(big, 1e6, 1, 1);
    RgObject *tiny = mk_sphere(v3(0, 0, 0), 1e-5);
    check_shape(tiny, 1e-5, 1, 1);
    RgObject *ts = mk_sphere(v3(0, 0, 0), 1);
    Xform *x = new_xf();
    xf_scale(x, v3(1e-5, 1e-5, 1e-5));
    ts->xf = x;
    uint64_t tests = 0;
    RtIsect h;
    assert_true(rt_obj_nearest(NULL, ts, v3(0, 0, -1), v3(0, 0, 1), 0, 10, 0, &h, &tests));
    assert_true(fabs(h.t - (1 - 1e-5)) < 1e-15);
}

static void test_box(void **st)
{
    (void)st;
    RgObject *b = mk_box(v3(-0.7, -0.4, -0.9), v3(0.8, 0.6, 0.5));
    check_shape(b, 1, 1, 1);
    check_from_inside(b, v3(-1, -1, -1), v3(1, 1, 1));
    RgObject *sw = mk_box(v3(1, 1, 1), v3(-1, -1, -1));   /* swapped corners */
    assert_true(rt_obj_inside(NULL, sw, false, v3(0, 0, 0)));
    /* a ray along a face plane / edge does not produce NaN or a bogus hit count */
    double ts[8];
    V3 ns[8];
    int n = all_hits(sw, v3(-5, 1, 0), v3(1, 0, 0), ts, ns, 8);
    assert_true(n <= 2);
    for (int i = 0; i < n; i++)
        assert_false(isnan(ts[i]));
}

static double cone_residual(const RgObject *o, V3 p)
{
    V3 ax = v3_sub(o->u.cone.cap, o->u.cone.base);
    double L = v3_len(ax);
    V3 a = v3_scale(ax, 1 / L);
    V3 q = v3_sub(p, o->u.cone.base);
    double h = v3_dot(q, a);
    double rad = v3_len(v3_madd(q, a, -h));
    double r = o->u.cone.base_r + (o->u.cone.cap_r - o->u.cone.base_r) * h / L;
    double side = fabs(rad - r);
    if (o->flags & RG_OPEN)
        return side;
    double caps = d_min(fabs(h), fabs(h - L));
    return d_min(side, caps);
}

static void check_cone(const RgObject *o, int closed)
{
    for (int k = 0; k < 3000; k++) {
        V3 ro = v3_scale(rnd_unit(), 5.0);
        V3 rd = v3_norm(v3_sub(v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1)), ro));
        double ts[8];
        V3 ns[8];
        int n = all_hits(o, ro, rd, ts, ns, 8);
        assert_true(n <= 4);
        if (closed)
            assert_true(n <= 2);
        for (int i = 0; i < n; i++) {
            V3 p = v3_madd(ro, rd, ts[i]);
            assert_true(cone_residual(o, p) < 1e-9);
            assert_true(fabs(v3_len(ns[i]) - 1) < 1e-12);
            if (closed && n == 2) {
                bool in_m = rt_obj_inside(NULL, o, false, v3_madd(p, ns[i], -1e-6));
                bool in_p = rt_obj_inside(NULL, o, false, v3_madd(p, ns[i], 1e-6));
                if (in_m != in_p) {
                    assert_true(in_m);
                    assert_false(in_p);
                }
                assert_true((v3_dot(ns[i], rd) < 0) == (i == 0));
            }
        }
    }
}

static void test_cylinder_cone(void **st)
{
    (void)st;
    RgObject *cy = mk_cone(RG_CYLINDER, v3(-0.3, -0.8, 0.1), 0.5, v3(0.4, 0.7, -0.2), 0, 0);
    check_cone(cy, 1);
    check_from_inside(cy, v3(-1, -1, -1), v3(1, 1, 1));
    RgObject *co = mk_cone(RG_CONE, v3(0, -1, 0), 0.9, v3(0.2, 0.8, 0.1), 0.2, 0);
    check_cone(co, 1);
    check_from_inside(co, v3(-1, -1, -1), v3(1, 1, 1));
    RgObject *apex = mk_cone(RG_CONE, v3(0, -1, 0), 1.0, v3(0, 1, 0), 0.0, 0);
    check_cone(apex, 1);
    RgObject *open = mk_cone(RG_CYLINDER, v3(0, -1, 0), 0.7, v3(0, 1, 0), 0, RG_OPEN);
    check_cone(open, 0);
    /* open: a ray down the axis sees no caps; inside is still the solid's */
    double ts[8];
    V3 ns[8];
    assert_int_equal(all_hits(open, v3(0, 5, 0), v3(0, -1, 0), ts, ns, 8), 0);
    assert_true(rt_obj_inside(NULL, open, false, v3(0, 0, 0)));
    RgObject *capped = mk_cone(RG_CYLINDER, v3(0, -1, 0), 0.7, v3(0, 1, 0), 0, 0);
    assert_int_equal(all_hits(capped, v3(0, 5, 0), v3(0, -1, 0), ts, ns, 8), 2);
    assert_true(fabs(ts[0] - 4) < 1e-12 && fabs(ts[1] - 6) < 1e-12);
    assert_v3_near(ns[0], v3(0, 1, 0), 1e-12);
}

static void test_plane_disc(void **st)
{
    (void)st;
    RgObject *p = new_obj(RG_PLANE);
    p->u.plane.normal = v3(0, 1, 0);
    p->u.plane.dist = 2;
    assert_true(rt_obj_inside(NULL, p, false, v3(0, 0, 0)));
    assert_false(rt_obj_inside(NULL, p, false, v3(0, 3, 0)));
    double ts[4];
    V3 ns[4];
    assert_int_equal(all_hits(p, v3(0, 0, 0), v3_norm(v3(1, 1, 0)), ts, ns, 4), 1);
    assert_true(fabs(ts[0] - 2 * sqrt(2)) < 1e-12);
    assert_int_equal(all_hits(p, v3(0, 0, 0), v3(1, 0, 0), ts, ns, 4), 0);   /* parallel */
    V3 lo, hi;
    assert_false(rt_object_bounds(p, &lo, &hi));
    RgObject *d = new_obj(RG_DISC);
    d->u.disc.center = v3(1, 1, 1);
    d->u.disc.normal = v3(0, 0, 1);
    d->u.disc.radius = 1;
    d->u.disc.hole = 0.5;
    assert_int_equal(all_hits(d, v3(1.7, 1, -3), v3(0, 0, 1), ts, ns, 4), 1);
    assert_int_equal(all_hits(d, v3(1.2, 1, -3), v3(0, 0, 1), ts, ns, 4), 0);   /* hole */
    assert_int_equal(all_hits(d, v3(2.2, 1, -3), v3(0, 0, 1), ts, ns, 4), 0);   /* outside */
    assert_true(rt_obj_inside(NULL, d, false, v3(0, 0, 0)));    /* POV: behind the normal */
    assert_true(rt_object_bounds(d, &lo, &hi));
    assert_true(lo.x <= 0 && hi.x >= 2 && lo.z <= 1 && hi.z >= 1);
}

static void test_quadric(void **st)
{
    (void)st;
    RgObject *q = new_obj(RG_QUADRIC);   /* ellipsoid x^2/1 + y^2/0.25 + z^2/0.64 = 1 */
    q->u.quadric.a = 1;
    q->u.quadric.b = 4;
    q->u.quadric.c = 1 / 0.64;
    q->u.quadric.j = -1;
    for (int k = 0; k < 2000; k++) {
        V3 ro = v3_scale(rnd_unit(), 4);
        V3 rd = v3_norm(v3_sub(v3(rnd_in(-1, 1), rnd_in(-.5, .5), rnd_in(-.8, .8)), ro));
        double ts[4];
        V3 ns[4];
        int n = all_hits(q, ro, rd, ts, ns, 4);
        assert_true(n <= 2);
        for (int i = 0; i < n; i++) {
            V3 p = v3_madd(ro, rd, ts[i]);
            assert_true(fabs(surf_residual(q, p)) < 1e-9);
            if (n == 2) {
                assert_true(rt_obj_inside(NULL, q, false, v3_madd(p, ns[i], -1e-6)));
                assert_false(rt_obj_inside(NULL, q, false, v3_madd(p, ns[i], 1e-6)));
            }
        }
    }
    V3 lo, hi;
    assert_false(rt_object_bounds(q, &lo, &hi));   /* quadrics are unbounded */
    /* a cylinder-like quadric x^2 + z^2 = 1 hit along x from far away: no cancellation */
    RgObject *c = new_obj(RG_QUADRIC);
    c->u.quadric.a = 1;
    c->u.quadric.c = 1;
    c->u.quadric.j = -1;
    double ts[4];
    V3 ns[4];
    assert_int_equal(all_hits(c, v3(-1e6, 0, 0), v3(1, 0, 0), ts, ns, 4), 2);
    assert_true(fabs(ts[0] - (1e6 - 1)) < 1e-6 && fabs(ts[1] - (1e6 + 1)) < 1e-6);
}

static void test_torus(void **st)
{
    (void)st;
    RgObject *t = new_obj(RG_TORUS);
    t->u.torus.major = 1;
    t->u.torus.minor = 0.25;
    check_shape(t, 1, 1, 0);
    double ts[8];
    V3 ns[8];
    int n = all_hits(t, v3(-5, 0, 0), v3(1, 0, 0), ts, ns, 8);
    assert_int_equal(n, 4);
    double want[4] = {3.75, 4.25, 5.75, 6.25};
    for (int i = 0; i < 4; i++)
        assert_true(fabs(ts[i] - want[i]) < 1e-10);
    /* sturm flag: same answers */
    t->flags |= RG_STURM;
    assert_int_equal(all_hits(t, v3(-5, 0, 0), v3(1, 0, 0), ts, ns, 8), 4);
    /* far away and thin */
    RgObject *thin = new_obj(RG_TORUS);
    thin->u.torus.major = 1000;
    thin->u.torus.minor = 0.01;
    n = all_hits(thin, v3(-1e5, 0, 0), v3(1, 0, 0), ts, ns, 8);
    assert_int_equal(n, 4);
    assert_true(fabs(ts[0] - (1e5 - 1000.01)) < 1e-6);
    assert_true(fabs(ts[1] - (1e5 - 999.99)) < 1e-6);
}

static void test_roots(void **st)
{
    (void)st;
    double r[4];
    assert_int_equal(rt_solve_quadratic(1, -1e8, 1, r), 2);     /* cancellation-prone */
    assert_true(fabs(r[0] - 1e-8) < 1e-20);
    assert_true(fabs(r[1] - 1e8) < 1e-6);
    assert_int_equal(rt_solve_quadratic(1, 0, 1, r), 0);
    assert_int_equal(rt_solve_quadratic(0, 2, -4, r), 1);
    assert_true(r[0] == 2);
    /* (t-1)(t-2)(t-3)(t-4) = t^4 - 10t^3 + 35t^2 - 50t + 24 */
    double c[5] = {1, -10, 35, -50, 24};
    assert_int_equal(rt_solve_poly_sturm(c, 4, 0, 10, r), 4);
    for (int i = 0; i < 4; i++)
        assert_true(fabs(r[i] - (i + 1)) < 1e-12);
    assert_int_equal(rt_solve_poly_sturm(c, 4, 1.5, 3.5, r), 2);
    /* double root (t-1)^2 (t^2+1) = t^4 - 2t^3 + 2t^2 - 2t + 1 */
    double d[5] = {1, -2, 2, -2, 1};
    int n = rt_solve_poly_sturm(d, 4, -5, 5, r);
    assert_int_equal(n, 1);
    assert_true(fabs(r[0] - 1) < 1e-6);
}

/* ---- transforms on shapes -------------------------------------------------------------- */

static void test_transformed_hits(void **st)
{
    (void)st;
    RgObject *kinds[4];
    kinds[0] = mk_sphere(v3(0.2, 0, 0), 0.8);
    kinds[1] = mk_box(v3(-0.5, -0.5, -0.5), v3(0.5, 0.7, 0.5));
    kinds[2] = mk_cone(RG_CONE, v3(0, -1, 0), 0.8, v3(0, 1, 0), 0.3, 0);
    kinds[3] = new_obj(RG_TORUS);
    kinds[3]->u.torus.major = 0.8;
    kinds[3]->u.torus.minor = 0.2;
    for (int s = 0; s < 4; s++) {
        RgObject *plain = kinds[s];
        RgObject *moved = new_obj(plain->kind);
        *moved = *plain;
        Xform *x = new_xf(), step;
        xf_scale(x, v3(1.5, 0.5, 2));
        xf_rotate(&step, v3(20, 30, 40));
        xf_compose(x, x, &step);
        xf_translate(&step, v3(1, -2, 3));
        xf_compose(x, x, &step);
        moved->xf = x;
        for (int k = 0; k < 500; k++) {
            V3 ro = v3_scale(rnd_unit(), 4);
            V3 rd = v3_norm(v3_sub(v3(rnd_in(-.5, .5), rnd_in(-.5, .5), rnd_in(-.5, .5)), ro));
            uint64_t tests = 0;
            RtIsect a, b;
            bool ha = rt_obj_nearest(NULL, plain, ro, rd, 1e-6, 1e9, 0, &a, &tests);
            /* the same ray in world space */
            V3 wo = xf_point(x, ro), wd = xf_dir(x, rd);
            double len = v3_len(wd);
            bool hb = rt_obj_nearest(NULL, moved, wo, v3_scale(wd, 1 / len), 1e-6, 1e9, 0, &b, &tests);
            assert_int_equal(ha, hb);
            if (!ha)
                continue;
            assert_true(fabs(b.t / len - a.t) < 1e-9);
            V3 wn = v3_norm(xf_normal(x, a.n));
            assert_v3_near(v3_norm(b.n), wn, 1e-9);
            assert_v3_near(v3_madd(wo, v3_scale(wd, 1 / len), b.t), xf_point(x, v3_madd(ro, rd, a.t)), 1e-9);
        }
    }
}

/* ---- CSG ------------------------------------------------------------------------------- */

static int hits_of(const RgObject *o, V3 ro, V3 rd, double *ts, V3 *ns)
{
    return all_hits(o, ro, rd, ts, ns, 16);
}

static void test_csg_identities(void **st)
{
    (void)st;
    RgObject *a = mk_sphere(v3(0, 0, 0), 1);
    RgObject *a2 = mk_sphere(v3(0, 0, 0), 1.0000001);   /* A' ⊃ A, surfaces not coincident */
    RgObject *ia = mk_csg(RG_INTERSECTION, 2, a, a2);
    RgObject *da = mk_csg(RG_DIFFERENCE, 2, a, a2);
    RgObject *b = mk_sphere(v3(0.8, 0, 0), 0.7);
    RgObject *un = mk_csg(RG_UNION, 2, a, b);
    RgObject *mg = mk_csg(RG_MERGE, 2, a, b);
    RgObject *df = mk_csg(RG_DIFFERENCE, 2, a, b);
    for (int k = 0; k < 2000; k++) {
        V3 ro = v3_scale(rnd_unit(), 4);
        V3 rd = v3_norm(v3_sub(v3(rnd_in(-1, 1.5), rnd_in(-1, 1), rnd_in(-1, 1)), ro));
        double t1[16], t2[16];
        V3 n1[16], n2[16];
        int n = hits_of(a, ro, rd, t1, n1);
        int m = hits_of(ia, ro, rd, t2, n2);
        assert_int_equal(n, m);                       /* A ∩ A' = A */
        for (int i = 0; i < n; i++) {
            assert_true(fabs(t1[i] - t2[i]) < 1e-12);
            assert_v3_near(n1[i], n2[i], 1e-12);
        }
        assert_int_equal(hits_of(da, ro, rd, t2, n2), 0);   /* A − A' = ∅ */
        /* merge hits are the union hits that are on no inner surface */
        int nu = hits_of(un, ro, rd, t1, n1);
        int nm = hits_of(mg, ro, rd, t2, n2);
        assert_true(nm <= nu && nm % 2 == 0);
        int j = 0;
        for (int i = 0; i < nu; i++) {
            V3 p = v3_madd(ro, rd, t1[i]);
            bool on_a = fabs(v3_len(p) - 1.0) < 1e-9;
            bool inner = on_a ? rt_obj_inside(NULL, b, false, p) : rt_obj_inside(NULL, a, false, p);
            if (!inner) {
                assert_true(j < nm);
                assert_true(fabs(t1[i] - t2[j]) < 1e-12);
                j++;
            }
        }
        assert_int_equal(j, nm);
        /* difference: hits alternate in/out and the B-part normals point into B */
        int nd = hits_of(df, ro, rd, t2, n2);
        assert_true(nd % 2 == 0);
        for (int i = 0; i < nd; i++) {
            assert_true((v3_dot(n2[i], rd) < 0) == (i % 2 == 0));
            V3 p = v3_madd(ro, rd, t2[i]);
            assert_true(rt_obj_inside(NULL, df, false, v3_madd(p, n2[i], -1e-6)));
            assert_false(rt_obj_inside(NULL, df, false, v3_madd(p, n2[i], 1e-6)));
        }
    }
}

static void test_inverse_clip_bound(void **st)
{
    (void)st;
    RgObject *s = mk_sphere(v3(0, 0, 0), 1);
    s->flags = RG_INVERSE;
    assert_false(rt_inside(s, v3(0, 0, 0)));
    assert_true(rt_inside(s, v3(2, 0, 0)));
    double ts[8];
    V3 ns[8];
    assert_int_equal(hits_of(s, v3(-5, 0, 0), v3(1, 0, 0), ts, ns), 2);
    assert_v3_near(ns[0], v3(1, 0, 0), 1e-12);    /* flipped: points into the sphere */
    V3 lo, hi;
    assert_false(rt_object_bounds(s, &lo, &hi));

    /* inverse union = intersection of inverses: inner surfaces disappear like merge */
    RgObject *a = mk_sphere(v3(-0.5, 0, 0), 1), *b = mk_sphere(v3(0.5, 0, 0), 1);
    RgObject *u = mk_csg(RG_UNION, 2, a, b);
    u->flags = RG_INVERSE;
    assert_int_equal(hits_of(u, v3(-5, 0, 0), v3(1, 0, 0), ts, ns), 2);
    assert_true(fabs(ts[0] - 3.5) < 1e-12 && fabs(ts[1] - 6.5) < 1e-12);
    assert_v3_near(ns[0], v3(1, 0, 0), 1e-12);
    assert_false(rt_inside(u, v3(0, 0, 0)));

    /* clipped_by: the sphere cut by the half-space y < 0 (no cap: open hemisphere) */
    RgObject *c = mk_sphere(v3(0, 0, 0), 1);
    RgObject *pl = new_obj(RG_PLANE);
    pl->u.plane.normal = v3(0, 1, 0);
    pl->u.plane.dist = 0;
    RgObject *clips[1] = {pl};
    c->clip = clips;
    c->nclip = 1;
    int n = hits_of(c, v3(0, 5, 0), v3(0, -1, 0), ts, ns);
    assert_int_equal(n, 1);                       /* only the lower pole */
    assert_true(fabs(ts[0] - 6) < 1e-12);
    assert_true(rt_object_bounds(c, &lo, &hi));
    assert_false(rt_inside(c, v3(0, 0.5, 0)));
    assert_true(rt_inside(c, v3(0, -0.5, 0)));

    /* bounded_by: a ray missing the bound sees nothing (even where the object is) */
    RgObject *big = mk_sphere(v3(0, 0, 0), 2);
    RgObject *bnd = mk_box(v3(-1, -1, -1), v3(1, 1, 1));
    RgObject *bl[1] = {bnd};
    big->bound = bl;
    big->nbound = 1;
    assert_int_equal(hits_of(big, v3(-5, 1.5, 0), v3(1, 0, 0), ts, ns), 0);
    assert_int_equal(hits_of(big, v3(-5, 0, 0), v3(1, 0, 0), ts, ns), 2);
    assert_true(rt_object_bounds(big, &lo, &hi));
    assert_true(hi.x <= 1.0 + 1e-12);
}

static void test_intersection_plane_bounds(void **st)
{
    (void)st;
    /* intersection of a box and a plane is bounded; its hits include the plane's cut face */
    RgObject *b = mk_box(v3(-1, -1, -1), v3(1, 1, 1));
    RgObject *p = new_obj(RG_PLANE);
    p->u.plane.normal = v3(0, 1, 0);
    p->u.plane.dist = 0.5;
    RgObject *i = mk_csg(RG_INTERSECTION, 2, b, p);
    V3 lo, hi;
    assert_true(rt_object_bounds(i, &lo, &hi));
    double ts[8];
    V3 ns[8];
    assert_int_equal(hits_of(i, v3(0, 5, 0), v3(0, -1, 0), ts, ns), 2);
    assert_true(fabs(ts[0] - 4.5) < 1e-12);
    assert_v3_near(ns[0], v3(0, 1, 0), 1e-12);
}

/* ---- accel ------------------------------------------------------------------------------- */

static RgObject *rand_prim(RgObject *o, double spread)
{
    memset(o, 0, sizeof *o);
    V3 c = v3(rnd_in(-spread, spread), rnd_in(-spread, spread), rnd_in(-spread, spread));
    double r = rnd_in(0.05, 0.6);
    switch ((int)(rnd() * 4)) {
    case 0:
        o->kind = RG_SPHERE; o->u.sphere.center = c; o->u.sphere.radius = r; break;
    case 1:
        o->kind = RG_BOX; o->u.box.lo = v3_sub(c, v3(r, r * .5, r)); o->u.box.hi = v3_add(c, v3(r * .7, r, r)); break;
    case 2:
        o->kind = RG_CYLINDER; o->u.cone.base = c; o->u.cone.cap = v3_madd(c, rnd_unit(), r * 2);
        o->u.cone.base_r = o->u.cone.cap_r = r * .4; break;
    default:
        o->kind = RG_TORUS; o->u.torus.major = r; o->u.torus.minor = r * .3; break;
    }
    return o;
}

static void test_bvh_vs_brute(void **st)
{
    (void)st;
    enum { N = 1500 };
    RgObject *objs = calloc(N + 8, sizeof *objs);
    RgObject **list = calloc(N + 8, sizeof *list);
    Xform *xfs = calloc(N, sizeof *xfs);
    RgObject **ukids = calloc(N, sizeof *ukids);
    for (int scene = 0; scene < 3; scene++) {
        int n = 0;
        for (int i = 0; i < N - 100; i++) {
            RgObject *o = rand_prim(&objs[i], 10);
            if (rnd() < 0.3) {
                Xform s;
                xf_rotate(&xfs[i], v3(rnd_in(0, 360), rnd_in(0, 360), rnd_in(0, 360)));
                xf_scale(&s, v3(rnd_in(.5, 2), rnd_in(.5, 2), rnd_in(.5, 2)));
                xf_compose(&xfs[i], &s, &xfs[i]);
                o->xf = &xfs[i];
            }
            if (rnd() < 0.05)
                o->flags |= RG_NO_SHADOW;
            list[n++] = o;
        }
        /* a translated plain union of 100 (flattened by the accel), and a plane */
        RgObject *u = &objs[N];
        memset(u, 0, sizeof *u);
        u->kind = RG_UNION;
        for (int i = 0; i < 100; i++)
            ukids[i] = rand_prim(&objs[N - 100 + i], 3);
        u->kids = ukids;
        u->nkids = 100;
        Xform ux;
        xf_translate(&ux, v3(2, 3, -4));
        u->xf = &ux;
        list[n++] = u;
        RgObject *pl = &objs[N + 1];
        memset(pl, 0, sizeof *pl);
        pl->kind = RG_PLANE;
        pl->u.plane.normal = v3(0, 1, 0);
        pl->u.plane.dist = -9;
        list[n++] = pl;
        RgScene sc;
        memset(&sc, 0, sizeof sc);
        sc.objects = list;
        sc.nobjects = n;
        RtAccel *a = rt_accel_build(&sc);
        assert_non_null(a);
        int agree = 0;
        for (int k = 0; k < 10000; k++) {
            RtRay ray;
            ray.o = v3(rnd_in(-15, 15), rnd_in(-15, 15), rnd_in(-15, 15));
            ray.d = rnd_unit();
            unsigned flags = (k & 1) ? RT_RAY_SHADOW : RT_RAY_CAMERA;
            RtHit h;
            bool hit = rt_intersect(a, &ray, 1e-4, 1e9, flags, &h);
            /* brute force */
            bool bh = false;
            double bt = 1e9;
            const RgObject *bo = NULL;
            unsigned skip = rt_skip_mask(flags);
            uint64_t tests = 0;
            for (int i = 0; i < n; i++) {
                if (list[i]->flags & skip)
                    continue;
                RtIsect is;
                if (rt_obj_nearest(NULL, list[i], ray.o, ray.d, 1e-4, bt, skip, &is, &tests)) {
                    bh = true;
                    bt = is.t;
                    bo = is.obj;
                }
            }
            assert_int_equal(hit, bh);
            if (hit) {
                assert_true(fabs(h.t - bt) < 1e-9 * (1 + bt));
                assert_true(h.obj == bo);
                assert_true(fabs(v3_len(h.n) - 1) < 1e-12);
                agree++;
            }
        }
        assert_true(agree > 1000);
        RtAccelStats stats;
        rt_accel_stats(a, &stats);
        assert_true(stats.rays == 10000);
        rt_accel_free(a);
    }
    free(objs);
    free(list);
    free(xfs);
    free(ukids);
}

static void test_max_dist_and_flags(void **st)
{
    (void)st;
    RgObject *far = mk_sphere(v3(0, 0, 2e7), 1);
    RgObject *ns = mk_sphere(v3(0, 0, 5), 1);
    ns->flags = RG_NO_SHADOW | RG_NO_REFLECTION;
    RgObject *u = mk_csg(RG_UNION, 1, mk_sphere(v3(0, 0, 10), 1));
    u->flags = RG_NO_IMAGE;
    RgObject *list[3] = {far, ns, u};
    RgScene sc;
    memset(&sc, 0, sizeof sc);
    sc.objects = list;
    sc.nobjects = 3;
    RtAccel *a = rt_accel_build(&sc);
    RtRay r = {v3(0, 0, 0), v3(0, 0, 1)};
    RtHit h;
    assert_true(rt_intersect(a, &r, 1e-4, HUGE_VAL, 0, &h));
    assert_true(h.obj == ns && fabs(h.t - 4) < 1e-12);
    assert_true(rt_intersect(a, &r, 1e-4, HUGE_VAL, RT_RAY_SHADOW, &h));
    assert_true(fabs(h.t - 9) < 1e-12);
    assert_false(rt_intersect(a, &r, 1e-4, HUGE_VAL, RT_RAY_SHADOW | RT_RAY_CAMERA, &h));  /* far one > 1e7 */
    r.o = v3(0, 0, 2e7 - 5);
    assert_true(rt_intersect(a, &r, 1e-4, HUGE_VAL, 0, &h));   /* near it: fine */
    rt_accel_free(a);
}

static void test_big_union(void **st)
{
    (void)st;
    enum { N = 10000 };
    RgObject *sp = calloc(N + 1, sizeof *sp);
    RgObject **kids = calloc(N, sizeof *kids);
    for (int i = 0; i < N; i++) {
        sp[i].kind = RG_SPHERE;
        sp[i].u.sphere.center = v3(rnd_in(-50, 50), rnd_in(-50, 50), rnd_in(-50, 50));
        sp[i].u.sphere.radius = 0.3;
        kids[i] = &sp[i];
    }
    RgObject *u = &sp[N];
    u->kind = RG_UNION;
    u->kids = kids;
    u->nkids = N;
    RgObject *list[1] = {u};
    RgScene sc;
    memset(&sc, 0, sizeof sc);
    sc.objects = list;
    sc.nobjects = 1;
    RtAccel *a = rt_accel_build(&sc);
    for (int k = 0; k < 2000; k++) {
        RtRay r = {v3(rnd_in(-60, 60), rnd_in(-60, 60), -80), v3(0, 0, 1)};
        RtHit h;
        rt_intersect(a, &r, 1e-4, HUGE_VAL, 0, &h);
    }
    RtAccelStats s;
    rt_accel_stats(a, &s);
    assert_true(s.prim_tests < 2000 * 200);    /* not linear in the 10 000 children */
    rt_accel_free(a);
    free(sp);
    free(kids);
}

static void test_grazing(void **st)
{
    (void)st;
    RgObject *s = mk_sphere(v3(0, 0, 0), 1);
    for (int k = 0; k < 1000; k++) {
        double y = 1.0 + rnd_in(-1e-9, 1e-9);
        double ts[4];
        V3 ns[4];
        int n = hits_of(s, v3(-3, y, 0), v3(1, 0, 0), ts, ns);
        assert_true(n <= 2);
        for (int i = 0; i < n; i++) {
            assert_false(isnan(ts[i]));
            assert_true(fabs(ts[i] - 3) < 1e-3);
        }
    }
    RgObject *b = mk_box(v3(-1, -1, -1), v3(1, 1, 1));
    for (int k = 0; k < 1000; k++) {
        V3 o = v3(-3, 1 + rnd_in(-1e-12, 1e-12), 1 + rnd_in(-1e-12, 1e-12));
        double ts[4];
        V3 ns[4];
        int n = hits_of(b, o, v3(1, 0, 0), ts, ns);
        assert_true(n <= 2);
        for (int i = 0; i < n; i++)
            assert_false(isnan(ts[i]) || isnan(ns[i].x));
    }
}


static void test_bounds(void **st)
{
    (void)st;
    V3 lo, hi;
    RgObject *s = mk_sphere(v3(1, 0, 0), 0.5);
    Xform *x = new_xf(), step;
    xf_rotate(x, v3(10, 20, 30));
    xf_scale(&step, v3(2, 2, 2));
    xf_compose(x, x, &step);
    s->xf = x;
    assert_true(rt_object_bounds(s, &lo, &hi));        /* similarity: exact, as POV */
    V3 c = xf_point(x, v3(1, 0, 0));
    assert_v3_near(lo, v3(c.x - 1, c.y - 1, c.z - 1), 1e-12);
    assert_v3_near(hi, v3(c.x + 1, c.y + 1, c.z + 1), 1e-12);
    RgObject *b = mk_box(v3(-1, -1, -1), v3(1, 1, 1));
    Xform *bx = new_xf();
    xf_rotate(bx, v3(0, 45, 0));
    b->xf = bx;
    assert_true(rt_object_bounds(b, &lo, &hi));
    assert_true(fabs(hi.x - sqrt(2)) < 1e-12 && fabs(hi.y - 1) < 1e-12);
    RgObject *a = mk_sphere(v3(0, 0, 0), 1), *c2 = mk_sphere(v3(3, 0, 0), 1);
    RgObject *u = mk_csg(RG_UNION, 2, a, c2);
    assert_true(rt_object_bounds(u, &lo, &hi));
    assert_v3_near(lo, v3(-1, -1, -1), 0);
    assert_v3_near(hi, v3(4, 1, 1), 0);
    RgObject *in = mk_csg(RG_INTERSECTION, 2, a, mk_sphere(v3(1, 0, 0), 1));
    assert_true(rt_object_bounds(in, &lo, &hi));
    assert_v3_near(lo, v3(0, -1, -1), 0);
    assert_v3_near(hi, v3(1, 1, 1), 0);
    RgObject *df = mk_csg(RG_DIFFERENCE, 2, a, c2);
    assert_true(rt_object_bounds(df, &lo, &hi));
    assert_v3_near(hi, v3(1, 1, 1), 0);
    RgObject *pl = new_obj(RG_PLANE);
    pl->u.plane.normal = v3(0, 1, 0);
    RgObject *up = mk_csg(RG_UNION, 2, a, pl);
    assert_false(rt_object_bounds(up, &lo, &hi));
    assert_true(lo.x == -HUGE_VAL && hi.z == HUGE_VAL);
    RgObject *t = new_obj(RG_TORUS);
    t->u.torus.major = 2;
    t->u.torus.minor = 0.5;
    assert_true(rt_object_bounds(t, &lo, &hi));
    assert_v3_near(hi, v3(2.5, 0.5, 2.5), 0);
    RgObject *cy = mk_cone(RG_CYLINDER, v3(0, 0, 0), 1, v3(0, 2, 0), 0, 0);
    assert_true(rt_object_bounds(cy, &lo, &hi));
    assert_v3_near(lo, v3(-1, 0, -1), 1e-12);
    assert_v3_near(hi, v3(1, 2, 1), 1e-12);
}

/* Degenerate objects: no crash, no NaN, no bogus hits. */
static void test_degenerate(void **st)
{
    (void)st;
    RgObject *list[8];
    list[0] = mk_sphere(v3(0, 0, 0), 0);
    list[1] = mk_box(v3(1, 1, 1), v3(1, 1, 1));
    list[2] = mk_cone(RG_CONE, v3(0, 0, 0), 1, v3(0, 0, 0), 0.5, 0);   /* zero axis */
    list[3] = mk_cone(RG_CONE, v3(0, 0, 0), 0, v3(0, 1, 0), 0, 0);     /* zero radii */
    list[4] = new_obj(RG_TORUS);                                       /* zero radii */
    list[5] = new_obj(RG_DISC);                                        /* zero normal */
    list[6] = new_obj(RG_QUADRIC);                                     /* all zero */
    list[7] = new_obj(RG_PLANE);                                       /* zero normal */
    RgScene sc;
    memset(&sc, 0, sizeof sc);
    sc.objects = list;
    sc.nobjects = 8;
    RtAccel *a = rt_accel_build(&sc);
    assert_non_null(a);
    for (int k = 0; k < 2000; k++) {
        RtRay r = {v3(rnd_in(-3, 3), rnd_in(-3, 3), rnd_in(-3, 3)), rnd_unit()};
        if (k % 7 == 0)
            r.d = v3(0, 0, 1);
        RtHit h;
        if (rt_intersect(a, &r, 1e-4, HUGE_VAL, 0, &h)) {
            assert_false(isnan(h.t) || isnan(h.n.x) || isnan(h.n.y) || isnan(h.n.z));
            assert_true(h.t > 1e-4);
        }
        for (int i = 0; i < 8; i++)
            (void)rt_inside(list[i], r.o);
    }
    RtAccelStats stats;
    rt_accel_stats(a, &stats);
    rt_accel_free(a);
    /* an empty scene */
    sc.nobjects = 0;
    a = rt_accel_build(&sc);
    assert_non_null(a);
    RtRay r = {v3(0, 0, 0), v3(0, 0, 1)};
    RtHit h;
    assert_false(rt_intersect(a, &r, 1e-4, HUGE_VAL, 0, &h));
    rt_accel_free(a);
}

/* Exponentially spaced spheres: a degenerate SAH input must not overflow the traversal. */
static void test_bvh_adversarial(void **st)
{
    (void)st;
    enum { N = 2000 };
    RgObject *sp = calloc(N, sizeof *sp);
    RgObject **list = calloc(N, sizeof *list);
    for (int i = 0; i < N; i++) {
        double x = pow(1.01, i);
        sp[i].kind = RG_SPHERE;
        sp[i].u.sphere.center = v3(x, 0, 0);
        sp[i].u.sphere.radius = 0.004 * x;
        list[i] = &sp[i];
    }
    RgScene sc;
    memset(&sc, 0, sizeof sc);
    sc.objects = list;
    sc.nobjects = N;
    RtAccel *a = rt_accel_build(&sc);
    for (int k = 0; k < N; k += 7) {
        double x = pow(1.01, k);
        RtRay r = {v3(x, 0.01 * x, 0), v3(0, -1, 0)};   /* t stays below TOL_MAX_DIST */
        RtHit h;
        assert_true(rt_intersect(a, &r, 1e-9, HUGE_VAL, 0, &h));
        assert_true(h.obj == &sp[k]);
    }
    rt_accel_free(a);
    free(sp);
    free(list);
}

/* Big CSG nodes get a BVH over their children: results must equal the linear ones. */
static void test_indexed_csg(void **st)
{
    (void)st;
    enum { N = 300 };
    RgObject *sp = calloc(N, sizeof *sp);
    RgObject **kids = calloc(N, sizeof *kids);
    for (int i = 0; i < N; i++) {
        rand_prim(&sp[i], 4);
        kids[i] = &sp[i];
    }
    RgObject un, mg, df, bx, cu, pl, iu;
    memset(&un, 0, sizeof un);
    un.kind = RG_UNION;
    un.kids = kids;
    un.nkids = N;
    mg = un;
    mg.kind = RG_MERGE;
    mg.nkids = N / 2;
    memset(&bx, 0, sizeof bx);
    bx.kind = RG_BOX;
    bx.u.box.lo = v3(-2, -2, -2);
    bx.u.box.hi = v3(2, 2, 6);
    RgObject *dk[2] = {&un, &bx};
    memset(&df, 0, sizeof df);
    df.kind = RG_DIFFERENCE;
    df.kids = dk;
    df.nkids = 2;
    memset(&pl, 0, sizeof pl);
    pl.kind = RG_PLANE;
    pl.u.plane.normal = v3(0.3, 1, 0);
    pl.u.plane.dist = 0.5;
    RgObject *cl[1] = {&pl};
    cu = un;
    cu.clip = cl;
    cu.nclip = 1;
    iu = un;
    iu.flags = RG_INVERSE;
    iu.nkids = 20;
    RgObject ii = un;                 /* inverted intersection: a merge of inverted children */
    ii.kind = RG_INTERSECTION;
    ii.flags = RG_INVERSE;
    ii.nkids = 12;
    RgObject id = un;                 /* inverted difference */
    id.kind = RG_DIFFERENCE;
    id.flags = RG_INVERSE;
    id.nkids = 12;
    RgObject *top[7] = {&df, &mg, &cu, &iu, &un, &ii, &id};
    RgScene sc;
    memset(&sc, 0, sizeof sc);
    sc.objects = top;
    sc.nobjects = 7;
    RtGeomCtx *g = rt_geom_ctx_build(&sc);
    assert_non_null(g);
    for (int t = 0; t < 7; t++) {
        const RgObject *o = top[t];
        int hits = 0;
        for (int k = 0; k < 3000; k++) {
            V3 ro = v3(rnd_in(-8, 8), rnd_in(-8, 8), rnd_in(-8, 8));
            V3 rd = rnd_unit();
            RtIsect a, b;
            uint64_t ta = 0, tb = 0;
            bool ha = rt_obj_nearest(NULL, o, ro, rd, 1e-6, 1e9, 0, &a, &ta);
            bool hb = rt_obj_nearest(g, o, ro, rd, 1e-6, 1e9, 0, &b, &tb);
            assert_int_equal(ha, hb);
            if (ha) {
                hits++;
                assert_true(fabs(a.t - b.t) < 1e-9 * (1 + a.t));   /* torus roots depend on the range */
                assert_true(a.obj == b.obj);
                assert_v3_near(v3_norm(a.n), v3_norm(b.n), 1e-6);
            }
            V3 p = v3(rnd_in(-5, 5), rnd_in(-5, 5), rnd_in(-5, 5));
            assert_int_equal(rt_obj_inside(NULL, o, false, p), rt_obj_inside(g, o, false, p));
        }
        if (t < 5)                    /* 5 and 6 may legitimately be (nearly) empty */
            assert_true(hits > 20);
    }
    rt_geom_ctx_free(g);
    free(sp);
    free(kids);
}

#define KID_N 10

/* RtHit.sub is the primitive's RtRoot.sub (box: face 0..5 = -x,+x,-y,+y,-z,+z) however deep the
 * primitive sits: direct, transformed, in a flattened union, in CSG, in an indexed CSG node. */
static void test_hit_sub(void **st)
{
    (void)st;
    RgObject *direct = mk_box(v3(-1, -1, -1), v3(1, 1, 1));
    RgObject *moved = mk_box(v3(-1, -1, -1), v3(1, 1, 1));
    Xform *x = new_xf();
    xf_translate(x, v3(10, 0, 0));
    moved->xf = x;
    RgObject *inner = mk_box(v3(19, -1, -1), v3(21, 1, 1));
    RgObject *diff = mk_csg(RG_DIFFERENCE, 2, inner, mk_sphere(v3(20, 0, -1), 0.5));
    RgObject *merged[KID_N];
    for (int i = 0; i < KID_N; i++)
        merged[i] = mk_box(v3(29 + 0.1 * i, -1, -1), v3(31, 1 + 0.1 * i, 1 + i));
    RgObject *mg = new_obj(RG_MERGE);
    mg->kids = merged;
    mg->nkids = KID_N;
    /* a box moved by its own transform inside a moved difference: lp undoes both */
    RgObject *deep = mk_box(v3(-1, -1, -1), v3(1, 1, 1));
    Xform *xd = new_xf();
    xf_translate(xd, v3(0, 0, 50));
    deep->xf = xd;
    RgObject *dd = mk_csg(RG_DIFFERENCE, 2, deep, mk_sphere(v3(0, 0, 80), 0.5));
    Xform *xdd = new_xf();
    xf_translate(xdd, v3(40, 0, 0));
    dd->xf = xdd;
    RgObject *list[5] = {direct, moved, diff, mg, dd};
    RgScene sc;
    memset(&sc, 0, sizeof sc);
    sc.objects = list;
    sc.nobjects = 5;
    RtAccel *a = rt_accel_build(&sc);
    assert_non_null(a);
    static const struct { double x; V3 o, d; int sub; bool sphere; } c[] = {
        {0, {0, 0.5, -5}, {0, 0, 1}, 4, false},   {0, {5, 0.2, 0.3}, {-1, 0, 0}, 1, false},
        {10, {0, -5, 0.1}, {0, 1, 0}, 2, false},  {10, {0.3, 0.2, 5}, {0, 0, -1}, 5, false},
        {20, {0.9, 0.9, -5}, {0, 0, 1}, 4, false}, {20, {0, 0, -5}, {0, 0, 1}, -1, true},
        {20, {-5, 0.5, 0.5}, {1, 0, 0}, 0, false}, {30, {0.5, 5, 0.5}, {0, -1, 0}, 3, false},
    };
    for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
        RtRay r = {v3_add(c[i].o, v3(c[i].x, 0, 0)), c[i].d};
        RtHit h;
        if (!rt_intersect(a, &r, 1e-4, HUGE_VAL, 0, &h))
            fail_msg("case %d: no hit", (int)i);
        if (c[i].sphere)
            assert_true(h.obj->kind == RG_SPHERE && h.sub >= 0);
        else
            assert_int_equal(h.sub, c[i].sub);
    }
    /* lp: the point in the hit primitive's own space */
    RtRay r1 = {v3(10, -5, 0.1), v3(0, 1, 0)};
    RtHit h;
    assert_true(rt_intersect(a, &r1, 1e-4, HUGE_VAL, 0, &h) && h.obj == moved);
    assert_v3_near(h.lp, v3(0, -1, 0.1), 1e-12);
    RtRay r2 = {v3(40, 0.5, 40), v3(0, 0, 1)};
    assert_true(rt_intersect(a, &r2, 1e-4, HUGE_VAL, 0, &h) && h.obj == deep);
    assert_int_equal(h.sub, 4);
    assert_v3_near(h.lp, v3(0, 0.5, -1), 1e-12);
    assert_v3_near(h.p, v3(40, 0.5, 49), 1e-12);
    RtRay r3 = {v3(0, 0.5, -5), v3(0, 0, 1)};
    assert_true(rt_intersect(a, &r3, 1e-4, HUGE_VAL, 0, &h) && h.obj == direct);
    assert_v3_near(h.lp, v3(0, 0.5, -1), 1e-12);
    rt_accel_free(a);
}

/* rt_srgb_float is exactly the float of the sRGB formula (render.h), over random values of the
 * whole range, values spread evenly in log, and the inputs whose exact result lies nearest a
 * float rounding boundary among many tried. */
static void test_srgb_float(void **st)
{
    (void)st;
    RtSrgbTable *t = malloc(sizeof *t);
    assert_non_null(t);
    rt_srgb_init(t);
    for (int i = 0; i < 3000000; i++) {
        double v = i % 2 ? rnd_in(0.0031308, 1.0) : exp(log(0.0031308) * rnd());
        if (i % 3 == 0)
            v = nextafter(v, (i & 4) ? 1.0 : 0.0);
        float want = (float)(1.055 * pow(v, 1.0 / 2.4) - 0.055);
        if (!(v > 0.0031308 && v < 1.0))
            continue;
        if (rt_srgb_float(t, v) != want)
            fail_msg("v = %.17g: %.9g, want %.9g", v, (double)rt_srgb_float(t, v), (double)want);
    }
    /* inputs whose result lies right at a rounding boundary of float */
    for (int i = 0; i < 300000; i++) {
        float f = (float)rnd_in(0.0405, 0.999);
        double mid = 0.5 * ((double)f + (double)nextafterf(f, 2.0f));
        double v = pow((mid + 0.055) / 1.055, 2.4);
        for (int d = -3; d <= 3; d++, v = nextafter(v, 1.0)) {
            if (d == -3)
                for (int s = 0; s < 3; s++)
                    v = nextafter(v, 0.0);
            assert_true(rt_srgb_float(t, v) == (float)(1.055 * pow(v, 1.0 / 2.4) - 0.055));
        }
    }
    /* the segment ends and the range ends */
    for (int e = -9; e <= -1; e++)
        for (int k = 0; k <= 64; k++) {
            double v0 = ldexp(1.0 + k / 64.0, e);
            for (int d = -2; d <= 2; d++) {
                double v = v0;
                for (int s = 0; s < (d < 0 ? -d : d); s++)
                    v = nextafter(v, d < 0 ? 0.0 : 2.0);
                if (!(v > 0.0031308 && v < 1.0))
                    continue;
                assert_true(rt_srgb_float(t, v) == (float)(1.055 * pow(v, 1.0 / 2.4) - 0.055));
            }
        }
    free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_xf_rotate, setup),
        cmocka_unit_test_setup(test_xf_scale_translate_matrix, setup),
        cmocka_unit_test_setup(test_xf_roundtrip, setup),
        cmocka_unit_test_setup(test_roots, setup),
        cmocka_unit_test_setup(test_sphere, setup),
        cmocka_unit_test_setup(test_box, setup),
        cmocka_unit_test_setup(test_cylinder_cone, setup),
        cmocka_unit_test_setup(test_plane_disc, setup),
        cmocka_unit_test_setup(test_quadric, setup),
        cmocka_unit_test_setup(test_torus, setup),
        cmocka_unit_test_setup(test_transformed_hits, setup),
        cmocka_unit_test_setup(test_csg_identities, setup),
        cmocka_unit_test_setup(test_inverse_clip_bound, setup),
        cmocka_unit_test_setup(test_intersection_plane_bounds, setup),
        cmocka_unit_test_setup(test_grazing, setup),
        cmocka_unit_test_setup(test_bounds, setup),
        cmocka_unit_test_setup(test_degenerate, setup),
        cmocka_unit_test_setup(test_max_dist_and_flags, setup),
        cmocka_unit_test_setup(test_big_union, setup),
        cmocka_unit_test_setup(test_bvh_vs_brute, setup),
        cmocka_unit_test_setup(test_bvh_adversarial, setup),
        cmocka_unit_test_setup(test_indexed_csg, setup),
        cmocka_unit_test_setup(test_hit_sub, setup),
        cmocka_unit_test_setup(test_srgb_float, setup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
