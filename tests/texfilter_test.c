/* texfilter_test.c — filtered texture lookups (img_texture*, render/texfilter.c) through the module prt-oiio.so. */
#include <math.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "render/accel.h"
#include "render/img.h"
#include "render/texfilter.h"

#define N 64

/* A one-pixel checker of 0 and 1 (red and green swapped), blue a left-to-right ramp. */
static ImgBuf checker(void)
{
    ImgBuf b = {N, N, 3, malloc(sizeof(float) * N * N * 3)};
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            float *p = b.pix + ((size_t)y * N + x) * 3;
            p[0] = (float)((x + y) & 1);
            p[1] = 1.0f - p[0];
            p[2] = (x + 0.5f) / N;
        }
    return b;
}

static ImgTexture *tex;

static int setup(void **state)
{
    (void)state;
    char err[512] = "";
    ImgBuf b = checker();
    tex = img_texture_new(&b, err, sizeof err);
    img_free(&b);               /* the pixels are copied */
    if (!tex)
        fprintf(stderr, "img_texture_new: %s\n", err);
    return tex ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    img_texture_free(tex);
    return 0;
}

/* No derivatives: the finest level, bilinear; a texel centre gives the texel. */
static void texel_centres(void **state)
{
    (void)state;
    float out[3];
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 4; x++) {
            assert_int_equal(img_texture(tex, IMG_WRAP_PERIODIC, (x + 0.5f) / N, (y + 0.5f) / N,
                                         0, 0, 0, 0, 3, out), 0);
            assert_float_equal(out[0], (float)((x + y) & 1), 1e-5);
            assert_float_equal(out[1], 1.0f - (float)((x + y) & 1), 1e-5);
            assert_float_equal(out[2], (x + 0.5f) / N, 1e-5);
        }
}

/* A footprint of many texels averages the checker to 1/2 (the filter works on linear values). */
static void minified_average(void **state)
{
    (void)state;
    float out[3];
    float w = 16.0f / N;
    assert_int_equal(img_texture(tex, IMG_WRAP_PERIODIC, 0.3f, 0.6f, w, 0, 0, w, 3, out), 0);
    assert_float_equal(out[0], 0.5f, 0.02);
    assert_float_equal(out[1], 0.5f, 0.02);
    /* an anisotropic footprint: 1 texel across, 32 along t */
    float a = 1.0f / N, b = 32.0f / N;
    assert_int_equal(img_texture(tex, IMG_WRAP_PERIODIC, 0.3f, 0.6f, a, 0, 0, b, 3, out), 0);
    assert_float_equal(out[0], 0.5f, 0.05);
}

static void wrap_modes(void **state)
{
    (void)state;
    float p[3], q[3];
    float s = (5 + 0.5f) / N, t = (9 + 0.5f) / N;
    img_texture(tex, IMG_WRAP_PERIODIC, s, t, 0, 0, 0, 0, 3, p);
    img_texture(tex, IMG_WRAP_PERIODIC, s + 2.0f, t - 1.0f, 0, 0, 0, 0, 3, q);
    for (int c = 0; c < 3; c++)
        assert_float_equal(p[c], q[c], 1e-4);
    /* clamp: beyond the right edge the last column's ramp value */
    img_texture(tex, IMG_WRAP_CLAMP, 1.5f, t, 0, 0, 0, 0, 3, q);
    assert_float_equal(q[2], (N - 0.5f) / N, 1e-4);
    /* black: zero outside */
    img_texture(tex, IMG_WRAP_BLACK, 1.5f, t, 0, 0, 0, 0, 3, q);
    assert_float_equal(q[0] + q[1] + q[2], 0.0f, 1e-6);
    /* more channels than the image has: 0 */
    float four[4];
    img_texture(tex, IMG_WRAP_PERIODIC, s, t, 0, 0, 0, 0, 4, four);
    assert_float_equal(four[3], 0.0f, 1e-6);
}

static void *worker(void *arg)
{
    long bad = 0;
    unsigned seed = (unsigned)(uintptr_t)arg;
    for (int i = 0; i < 20000; i++) {
        seed = seed * 1103515245u + 12345u;
        int x = (int)((seed >> 8) % N), y = (int)((seed >> 20) % N);
        float out[3];
        img_texture(tex, IMG_WRAP_PERIODIC, (x + 0.5f) / N, (y + 0.5f) / N, 0, 0, 0, 0, 3, out);
        if (fabsf(out[0] - (float)((x + y) & 1)) > 1e-4f)
            bad++;
    }
    return (void *)bad;
}

static void threads(void **state)
{
    (void)state;
    pthread_t t[4];
    for (long i = 0; i < 4; i++)
        assert_int_equal(pthread_create(&t[i], NULL, worker, (void *)(i + 1)), 0);
    for (int i = 0; i < 4; i++) {
        void *r;
        pthread_join(t[i], &r);
        assert_int_equal((long)r, 0);
    }
}

static void bad_input(void **state)
{
    (void)state;
    char err[256] = "";
    ImgBuf empty = {0, 0, 3, NULL};
    assert_null(img_texture_new(&empty, err, sizeof err));
    assert_string_equal(err, "cannot make a texture: empty or invalid image");
    float out[2] = {7, 7};
    assert_int_equal(img_texture(NULL, 0, 0.5f, 0.5f, 0, 0, 0, 0, 2, out), -1);
    assert_float_equal(out[0] + out[1], 0.0f, 0);
    assert_int_equal(img_texture_file("/nonexistent/x.png", 0, 0.5f, 0.5f, 0, 0, 0, 0, 2, out,
                                      err, sizeof err), -1);
    assert_true(strncmp(err, "cannot read '/nonexistent/x.png': ", 34) == 0);
    img_texture_free(NULL);
}

/* The footprint on a plane seen at 60 degrees from its normal: across = f, along = 2 f. */
static void footprint_axes(void **state)
{
    (void)state;
    RtPatCtx c;
    memset(&c, 0, sizeof c);
    V3 a, b;
    assert_false(rt_footprint_axes(&c, NULL, &a, &b));
    c.has_normal = c.has_ray = 1;
    c.normal = v3(0, 1, 0);
    c.ray_dir = v3(0, -cos(M_PI / 3), sin(M_PI / 3));
    c.footprint = 0.1;
    assert_true(rt_footprint_axes(&c, NULL, &a, &b));
    assert_float_equal(v3_len(a), 0.1, 1e-12);
    assert_float_equal(v3_len(b), 0.2, 1e-12);
    assert_float_equal(fabs(b.z), 0.2, 1e-12);      /* along the view's projection */
    assert_float_equal(fabs(a.x), 0.1, 1e-12);
    /* in pattern space: a pigment scaled by 4 sees a quarter of it */
    Xform xf;
    xf_identity(&xf);
    xf_scale(&xf, v3(4, 4, 4));
    assert_true(rt_footprint_axes(&c, &xf, &a, &b));
    assert_float_equal(v3_len(a), 0.025, 1e-12);
    assert_float_equal(v3_len(b), 0.05, 1e-12);
}

static bool planar_uv(const void *self, V3 p, double *u, double *v)
{
    (void)self;
    *u = p.x;
    *v = p.y;
    return true;
}

static bool angle_uv(const void *self, V3 p, double *u, double *v)
{
    (void)self;
    *u = atan2(p.z, p.x) / (2 * M_PI);
    if (*u < 0)
        *u += 1;
    *v = p.y;
    return true;
}

static void uv_derivatives(void **state)
{
    (void)state;
    double d[4];
    rt_uv_derivs(planar_uv, NULL, v3(3, 4, 0), v3(0.5, 0, 0), v3(0, 2, 7), false, d);
    assert_float_equal(d[0], 0.5, 1e-12);
    assert_float_equal(d[1], 0.0, 1e-12);
    assert_float_equal(d[2], 0.0, 1e-12);
    assert_float_equal(d[3], 2.0, 1e-12);
    /* across the seam of an angular map (u from 0.99 to 0.01) the step stays small */
    rt_uv_derivs(angle_uv, NULL, v3(1, 0, 0), v3(0, 0, 0.1), v3(0, 0.1, 0), true, d);
    assert_float_equal(d[0], 2 * atan(0.05) / (2 * M_PI), 1e-9);
    assert_float_equal(d[3], 0.1, 1e-12);
}

/* uv_mapping: a unit sphere seen head-on at <0,0,-1>; one footprint of 0.01 across is
 * 0.01 / (2 pi) in u (longitude) and 0.01 / pi in v (latitude). Through a pigment scaled by 2
 * (in uv space) it is half that. */
static void uv_footprint(void **state)
{
    (void)state;
    RgObject o;
    memset(&o, 0, sizeof o);
    o.kind = RG_SPHERE;
    o.u.sphere.radius = 1;
    RtHit h;
    memset(&h, 0, sizeof h);
    h.t = 3;
    h.p = v3(0, 0, -1);
    h.lp = h.p;
    h.n = v3(0, 0, -1);
    h.obj = &o;
    h.sub = -1;
    RtPatCtx c;
    memset(&c, 0, sizeof c);
    c.has_normal = c.has_ray = 1;
    c.normal = v3(0, 0, -1);
    c.ray_dir = v3(0, 0, 1);
    c.footprint = 0.01;
    c.hit = &h;
    V3 a, b;
    assert_true(rt_footprint_axes_uv(&c, NULL, &a, &b));
    double du = 0.01 / (2 * M_PI), dv = 0.01 / M_PI;
    V3 ua = fabs(a.x) > fabs(a.y) ? a : b, va = fabs(a.x) > fabs(a.y) ? b : a;
    assert_float_equal(fabs(ua.x), du, 1e-6);
    assert_float_equal(ua.y, 0.0, 1e-9);
    assert_float_equal(fabs(va.y), dv, 1e-6);
    assert_float_equal(va.x, 0.0, 1e-9);
    assert_float_equal(a.z + b.z, 0.0, 0);
    Xform xf;
    xf_identity(&xf);
    xf_scale(&xf, v3(2, 2, 2));
    assert_true(rt_footprint_axes_uv(&c, &xf, &a, &b));
    assert_float_equal(v3_len(a) + v3_len(b), (du + dv) / 2, 1e-6);
    c.hit = NULL;
    assert_false(rt_footprint_axes_uv(&c, NULL, &a, &b));
}

/* rt_texfilter_lookup flips v: v near 1 is the image's top row. */
static void pov_coordinates(void **state)
{
    (void)state;
    double d[4] = {0, 0, 0, 0};
    float a[3], b[3];
    rt_texfilter_lookup(tex, IMG_WRAP_PERIODIC, (2 + 0.5) / N, 1.0 - (0 + 0.5) / N, d, 3, a);
    img_texture(tex, IMG_WRAP_PERIODIC, (2 + 0.5f) / N, 0.5f / N, 0, 0, 0, 0, 3, b);
    for (int c = 0; c < 3; c++)
        assert_float_equal(a[c], b[c], 1e-5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(texel_centres),  cmocka_unit_test(minified_average),
        cmocka_unit_test(wrap_modes),     cmocka_unit_test(threads),
        cmocka_unit_test(bad_input),      cmocka_unit_test(footprint_axes),
        cmocka_unit_test(uv_derivatives), cmocka_unit_test(pov_coordinates),
        cmocka_unit_test(uv_footprint),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
