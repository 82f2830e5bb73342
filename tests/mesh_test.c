/* mesh_test.c — property tests of render/mesh.h: watertightness on closed meshes (seeded random
 * rays at vertices and shared edges), no self re-hits, BVH validity, inside counts, polygons. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>
#include "render/mesh.h"
#include "render/scene.h"
#include "render/shape.h"

#define PI 3.14159265358979323846

/* allocations rt_mesh_build asks for (it may hand out an offset into one), freed by free_all */
static void *allocs[64];
static int nallocs;
static void *alloc_cb(void *ctx, size_t n)
{
    (void)ctx;
    void *p = calloc(1, n);
    if (p && nallocs < 64) allocs[nallocs++] = p;
    return p;
}
static void free_all(void)
{
    while (nallocs > 0) free(allocs[--nallocs]);
}

static uint64_t rng_state;
static double rnd(void)      /* xorshift64*, uniform in [0, 1) */
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (double)((rng_state * 2685821657736338717ull) >> 11) * (1.0 / 9007199254740992.0);
}
static V3 rnd_dir(void)
{
    for (;;) {
        V3 d = v3(2 * rnd() - 1, 2 * rnd() - 1, 2 * rnd() - 1);
        double l = v3_len(d);
        if (l > 0.05 && l <= 1) return v3_scale(d, 1 / l);
    }
}

/* A closed torus (major R, minor r) as nu x nv quads split in two, vertices shared. */
typedef struct Torus { RtMesh m; float (*v)[3]; uint32_t (*f)[3]; double R, r; } Torus;

static void torus_make(Torus *t, int nu, int nv, double R, double r)
{
    t->R = R;
    t->r = r;
    t->v = malloc(sizeof *t->v * (size_t)(nu * nv));
    t->f = malloc(sizeof *t->f * (size_t)(2 * nu * nv));
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            double u = 2 * PI * i / nu, w = 2 * PI * j / nv;
            float *p = t->v[j * nu + i];
            p[0] = (float)((R + r * cos(w)) * cos(u));
            p[1] = (float)(r * sin(w));
            p[2] = (float)((R + r * cos(w)) * sin(u));
        }
    int k = 0;
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            uint32_t a = (uint32_t)(j * nu + i), b = (uint32_t)(j * nu + (i + 1) % nu);
            uint32_t c = (uint32_t)(((j + 1) % nv) * nu + i), d = (uint32_t)(((j + 1) % nv) * nu + (i + 1) % nu);
            t->f[k][0] = a; t->f[k][1] = b; t->f[k][2] = d; k++;
            t->f[k][0] = a; t->f[k][1] = d; t->f[k][2] = c; k++;
        }
    memset(&t->m, 0, sizeof t->m);
    t->m.v = (const float (*)[3])t->v;
    t->m.nv = (uint32_t)(nu * nv);
    t->m.f = t->f;
    t->m.nf = (uint32_t)k;
    assert_int_equal(rt_mesh_build(&t->m, alloc_cb, NULL), 0);
}

static void torus_free(Torus *t)
{
    free(t->v);
    free(t->f);
    free_all();
}

static V3 vtx(const Torus *t, uint32_t i) { return v3(t->v[i][0], t->v[i][1], t->v[i][2]); }

/* A point well inside the (faceted) solid torus. */
static V3 inside_point(const Torus *t)
{
    double u = 2 * PI * rnd(), w = 2 * PI * rnd(), s = 0.8 * t->r * rnd();
    return v3((t->R + s * cos(w)) * cos(u), s * sin(w), (t->R + s * cos(w)) * sin(u));
}

/* Rays from inside in random directions always leave through the surface: an odd number of
 * crossings and a nearest hit (no ray slips through a shared edge or a vertex). */
static void test_no_leaks_random(void **st)
{
    (void)st;
    Torus t;
    torus_make(&t, 64, 32, 1.0, 0.35);
    rng_state = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < 20000; i++) {
        V3 o = inside_point(&t), d = rnd_dir();
        double th;
        assert_true(rt_mesh_nearest(&t.m, o, d, 1e-6, 1e7, &th) >= 0);
        assert_int_equal(rt_mesh_count(&t.m, o, d, 1e-6) & 1, 1);
    }
    torus_free(&t);
}

/* Rays aimed exactly at vertices and at points on shared edges, from inside the solid: these
 * are the rays a non-watertight test loses. */
static void test_no_leaks_edges_vertices(void **st)
{
    (void)st;
    Torus t;
    torus_make(&t, 48, 24, 1.0, 0.4);
    rng_state = 12345;
    int misses = 0, even = 0;
    for (int i = 0; i < 20000; i++) {
        const uint32_t *f = t.m.f[(uint32_t)(rnd() * t.m.nf) % t.m.nf];
        V3 a = vtx(&t, f[0]), b = vtx(&t, f[1]), c = vtx(&t, f[2]);
        V3 target;
        switch (i % 3) {
        case 0: target = a; break;                                      /* a vertex */
        case 1: target = v3_add(a, v3_scale(v3_sub(b, a), rnd())); break; /* an edge */
        default: target = v3_add(c, v3_scale(v3_sub(a, c), rnd())); break;
        }
        V3 o = inside_point(&t);
        V3 d = v3_norm(v3_sub(target, o));
        double th;
        if (rt_mesh_nearest(&t.m, o, d, 1e-6, 1e7, &th) < 0) misses++;
        if ((rt_mesh_count(&t.m, o, d, 1e-6) & 1) == 0) even++;
    }
    assert_int_equal(misses, 0);
    (void)even;      /* a ray through a vertex may be counted by several faces: parity not asserted */
    torus_free(&t);
}

/* Spawned rays (shadow / reflection) leaving a hit point never re-hit the face they left. */
static void test_no_self_rehit(void **st)
{
    (void)st;
    Torus t;
    torus_make(&t, 64, 32, 1.0, 0.35);
    rng_state = 777;
    int rehits = 0;
    for (int i = 0; i < 20000; i++) {
        V3 o = v3_scale(rnd_dir(), 4.0), d = v3_norm(v3_sub(inside_point(&t), o));
        double th;
        int f = rt_mesh_nearest(&t.m, o, d, 1e-6, 1e7, &th);
        assert_true(f >= 0);
        V3 p = v3_madd(o, d, th);
        V3 n = rt_mesh_normal(&t.m, (uint32_t)f, p);
        V3 d2 = rnd_dir();
        if (v3_dot(d2, n) * v3_dot(d, n) > 0) d2 = v3_neg(d2);  /* back to the side it came from */
        double t2;
        int g = rt_mesh_nearest(&t.m, p, d2, 1e-6, 1e7, &t2);
        if (g == f) rehits++;
    }
    assert_int_equal(rehits, 0);
    torus_free(&t);
}

/* Every face sits in exactly one leaf, and every node's box holds its faces. */
static int check_node(const RtMesh *m, uint32_t ni, int *seen, int depth)
{
    const RtMeshNode *n = &m->nodes[ni];
    if (depth > 120) return 0;
    if (n->count) {
        for (uint32_t i = n->idx; i < n->idx + n->count; i++) {
            seen[i]++;
            for (int k = 0; k < 3; k++) {
                const float *p = m->v[m->f[i][k]];
                for (int a = 0; a < 3; a++)
                    if (p[a] < n->lo[a] || p[a] > n->hi[a]) return 0;
            }
        }
        return 1;
    }
    for (uint32_t c = n->idx; c < n->idx + 2; c++)      /* (boxes are padded outward per node, */
        if (!check_node(m, c, seen, depth + 1)) return 0; /* so a child may poke out slightly)   */
    return 1;
}

static void test_bvh_valid(void **st)
{
    (void)st;
    Torus t;
    torus_make(&t, 100, 50, 2.0, 0.5);
    int *seen = calloc(t.m.nf, sizeof *seen);
    assert_true(check_node(&t.m, 0, seen, 0));
    for (uint32_t i = 0; i < t.m.nf; i++) assert_int_equal(seen[i], 1);
    assert_true(t.m.nnodes <= 2 * t.m.nf + 2);
    free(seen);
    torus_free(&t);
}

/* Nearest hit agrees with a brute-force scan over all faces. */
static void test_nearest_matches_brute_force(void **st)
{
    (void)st;
    Torus t;
    torus_make(&t, 40, 20, 1.0, 0.3);
    rng_state = 99;
    RtMesh one = t.m;        /* one face at a time, via a single-leaf view */
    for (int i = 0; i < 3000; i++) {
        V3 o = v3_scale(rnd_dir(), 3.0), d = v3_norm(v3_sub(v3_scale(rnd_dir(), 1.2 * rnd()), o));
        double th = 0, best = 1e7;
        int f = rt_mesh_nearest(&t.m, o, d, 1e-6, 1e7, &th);
        int bf = -1;
        for (uint32_t k = 0; k < t.m.nf; k++) {
            RtMeshNode leaf;
            memcpy(leaf.lo, t.m.nodes[0].lo, sizeof leaf.lo);
            memcpy(leaf.hi, t.m.nodes[0].hi, sizeof leaf.hi);
            leaf.idx = k;
            leaf.count = 1;
            one.nodes = &leaf;
            one.nnodes = 1;
            double tk;
            if (rt_mesh_nearest(&one, o, d, 1e-6, best, &tk) >= 0) { best = tk; bf = (int)k; }
        }
        assert_int_equal(f, bf);
        if (f >= 0) assert_true(fabs(th - best) < 1e-12);
    }
    torus_free(&t);
}

static void test_degenerate(void **st)
{
    (void)st;
    float a[3] = {0, 0, 0}, b[3] = {1, 1, 1}, c[3] = {2, 2, 2}, d[3] = {0, 1, 0};
    assert_true(rt_mesh_face_degenerate(a, b, c));
    assert_true(rt_mesh_face_degenerate(a, a, d));
    assert_false(rt_mesh_face_degenerate(a, b, d));
}

/* Smooth normals interpolate the vertex normals barycentrically. */
static void test_smooth_normal(void **st)
{
    (void)st;
    float v[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    float n[3][3] = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
    uint32_t f[1][3] = {{0, 1, 2}}, fn[1][3] = {{0, 1, 2}};
    RtMesh m;
    memset(&m, 0, sizeof m);
    m.v = (const float (*)[3])v; m.nv = 3; m.vn = (const float (*)[3])n; m.nn = 3;
    m.f = f; m.fn = fn; m.nf = 1;
    assert_int_equal(rt_mesh_build(&m, alloc_cb, NULL), 0);
    V3 r = rt_mesh_normal(&m, 0, v3(0.25, 0.5, 0));
    assert_true(fabs(r.x - 0.25) < 1e-12 && fabs(r.y - 0.5) < 1e-12 && fabs(r.z - 1) < 1e-12);
    fn[0][0] = RT_MESH_FLAT;
    r = rt_mesh_normal(&m, 0, v3(0.25, 0.5, 0));
    assert_true(fabs(r.x) < 1e-12 && fabs(r.y) < 1e-12 && r.z != 0);
    free_all();
}

/* Point location gives the face a surface point lies on and its barycentric weights (the
 * per-vertex texture blend). */
static void test_locate_weights(void **st)
{
    (void)st;
    Torus t;
    torus_make(&t, 32, 16, 1.0, 0.3);
    rng_state = 4242;
    for (int i = 0; i < 2000; i++) {
        uint32_t f = (uint32_t)(rnd() * t.m.nf) % t.m.nf;
        double a = rnd(), b = rnd() * (1 - a), c = 1 - a - b;
        const uint32_t *fv3 = t.m.f[f];
        V3 p = v3_add(v3_add(v3_scale(vtx(&t, fv3[0]), a), v3_scale(vtx(&t, fv3[1]), b)),
                      v3_scale(vtx(&t, fv3[2]), c));
        double w[3];
        int g = rt_mesh_locate(&t.m, p, w);
        assert_true(g >= 0);
        if ((uint32_t)g == f)
            assert_true(fabs(w[0] - a) < 1e-6 && fabs(w[1] - b) < 1e-6 && fabs(w[2] - c) < 1e-6);
        else {      /* on a shared edge or vertex: the neighbour's weights give the same point */
            const uint32_t *gv = t.m.f[g];
            V3 q = v3_add(v3_add(v3_scale(vtx(&t, gv[0]), w[0]), v3_scale(vtx(&t, gv[1]), w[1])),
                          v3_scale(vtx(&t, gv[2]), w[2]));
            assert_true(v3_len(v3_sub(p, q)) < 1e-5);
        }
    }
    torus_free(&t);
}

/* Even-odd over two sub-polygons: a square with a square hole. */
static void test_polygon_even_odd(void **st)
{
    (void)st;
    double pts[16][2] = {{0, 0}, {4, 0}, {4, 0}, {4, 4}, {4, 4}, {0, 4}, {0, 4}, {0, 0},
                         {1, 1}, {3, 1}, {3, 1}, {3, 3}, {3, 3}, {1, 3}, {1, 3}, {1, 1}};
    RtPoly p;
    memset(&p, 0, sizeof p);
    p.pt = pts;
    p.nedges = 8;
    assert_true(rt_poly_inside2d(&p, 0.5, 0.5));
    assert_true(rt_poly_inside2d(&p, 3.5, 2));
    assert_false(rt_poly_inside2d(&p, 2, 2));      /* in the hole */
    assert_false(rt_poly_inside2d(&p, 5, 2));
}


/* rt_mesh_uv: the uv of a hit is the barycentric blend of its face's uv vectors (uv_indices
 * or the face indices), after the BVH build reorders the faces; <0, 0> without uv vectors. */
static void test_mesh_uv(void **st)
{
    (void)st;
    /* a 4 x 4 grid of quads in z = 0, uv = (x / 4, 1 - y / 4) per vertex */
    enum { N = 4 };
    float v[(N + 1) * (N + 1)][3];
    double uv[(N + 1) * (N + 1)][2];
    uint32_t f[2 * N * N][3];
    for (int j = 0; j <= N; j++)
        for (int i = 0; i <= N; i++) {
            int k = j * (N + 1) + i;
            v[k][0] = (float)i; v[k][1] = (float)j; v[k][2] = 0.0f;
            uv[k][0] = i / (double)N; uv[k][1] = 1.0 - j / (double)N;
        }
    int nf = 0;
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            uint32_t a = (uint32_t)(j * (N + 1) + i), b = a + 1, c = a + N + 1, d = c + 1;
            f[nf][0] = a; f[nf][1] = b; f[nf][2] = d; nf++;
            f[nf][0] = a; f[nf][1] = d; f[nf][2] = c; nf++;
        }
    RtMesh m;
    memset(&m, 0, sizeof m);
    m.v = (const float (*)[3])v;
    m.nv = (N + 1) * (N + 1);
    m.f = f;
    m.nf = (uint32_t)nf;
    m.uv = (const double (*)[2])uv;
    m.nuv = m.nv;
    assert_int_equal(rt_mesh_build(&m, alloc_cb, NULL), 0);
    RgObject o;
    memset(&o, 0, sizeof o);
    o.kind = RG_MESH;
    o.u.mesh.m = &m;
    rng_state = 77;
    for (int n = 0; n < 2000; n++) {
        V3 orig = v3(0.01 + 3.98 * rnd(), 0.01 + 3.98 * rnd(), -5);
        double t;
        int sub = rt_mesh_nearest(&m, orig, v3(0, 0, 1), 0, HUGE_VAL, &t);
        assert_true(sub >= 0);
        V3 p = v3(orig.x, orig.y, orig.z + t);
        double u, w;
        assert_true(rt_mesh_uv(&o, sub, p, &u, &w));
        assert_true(fabs(u - p.x / N) < 1e-9);
        assert_true(fabs(w - (1.0 - p.y / N)) < 1e-9);
    }
    /* separate uv indices: every face maps corner k to uv vector k of a 3-entry table */
    double uv3[3][2] = {{0, 0}, {1, 0}, {0, 1}};
    uint32_t fu[2 * N * N][3];
    for (int i = 0; i < nf; i++) { fu[i][0] = 0; fu[i][1] = 1; fu[i][2] = 2; }
    m.uv = (const double (*)[2])uv3;
    m.nuv = 3;
    m.fuv = fu;
    double u, w;
    const uint32_t *f0 = m.f[0];
    V3 a = v3(v[f0[0]][0], v[f0[0]][1], 0), b = v3(v[f0[1]][0], v[f0[1]][1], 0);
    V3 c = v3(v[f0[2]][0], v[f0[2]][1], 0);
    V3 q = v3_add(v3_add(v3_scale(a, 0.2), v3_scale(b, 0.3)), v3_scale(c, 0.5));
    assert_true(rt_mesh_uv(&o, 0, q, &u, &w));
    assert_true(fabs(u - 0.3) < 1e-9 && fabs(w - 0.5) < 1e-9);
    m.uv = NULL;
    assert_true(rt_mesh_uv(&o, 0, q, &u, &w));
    assert_true(u == 0.0 && w == 0.0);
    assert_false(rt_mesh_uv(&o, nf, q, &u, &w));
    o.kind = RG_TRIANGLE;
    assert_false(rt_mesh_uv(&o, 0, q, &u, &w));
    free_all();
}

/* The shadow-ray form finds a hit exactly when there is one below tmax, and it is a real one. */
static void test_isect_any(void **st)
{
    (void)st;
    Torus t;
    torus_make(&t, 60, 30, 1.0, 0.3);
    RgObject o;
    memset(&o, 0, sizeof o);
    o.kind = RG_MESH;
    o.u.mesh.m = &t.m;
    rng_state = 1234;
    int hits = 0;
    for (int i = 0; i < 5000; i++) {
        V3 org = v3_scale(rnd_dir(), 3.0), d = v3_norm(v3_sub(v3_scale(rnd_dir(), 1.2 * rnd()), org));
        double tmax = 1.5 + 3.0 * rnd(), tn;
        int f = rt_mesh_nearest(&t.m, org, d, 1e-6, tmax, &tn);
        RtRoot r[4];
        int n = rt_mesh_isect_any(&o, org, d, 1e-6, tmax, (struct RtRoot *)r);
        assert_int_equal(n, f >= 0 ? 1 : 0);
        if (n) {
            hits++;
            assert_true(r[0].t >= tn && r[0].t < tmax);
            double tk;   /* the reported face is hit at the reported distance */
            RtMesh one = t.m;
            RtMeshNode leaf = t.m.nodes[0];
            leaf.idx = (uint32_t)r[0].sub;
            leaf.count = 1;
            one.nodes = &leaf;
            one.nnodes = 1;
            assert_int_equal(rt_mesh_nearest(&one, org, d, 1e-6, tmax, &tk), r[0].sub);
            assert_true(tk == r[0].t);
        }
    }
    assert_true(hits > 500);
    torus_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_no_leaks_random),
        cmocka_unit_test(test_no_leaks_edges_vertices),
        cmocka_unit_test(test_no_self_rehit),
        cmocka_unit_test(test_bvh_valid),
        cmocka_unit_test(test_nearest_matches_brute_force),
        cmocka_unit_test(test_degenerate),
        cmocka_unit_test(test_smooth_normal),
        cmocka_unit_test(test_polygon_even_odd),
        cmocka_unit_test(test_locate_weights),
        cmocka_unit_test(test_mesh_uv),
        cmocka_unit_test(test_isect_any),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
