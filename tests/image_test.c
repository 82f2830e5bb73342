/* image_test.c — unit tests of render/image_map.c and render/uvmap.c: map types, once, wrap and the y flip, interpolation weights, palette indices, object uv (cmocka). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "render/image_map.h"

/* A 4x2 image: pixel (x, y) has red x/4, green y/2, alpha 1; row 0 is the top. */
static float pix[4 * 2 * 4];

static void make_map(RtImageMap *m)
{
    memset(m, 0, sizeof *m);
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 4; x++) {
            float *p = pix + (y * 4 + x) * 4;
            p[0] = x / 4.0f;
            p[1] = y / 2.0f;
            p[2] = 0.0f;
            p[3] = 1.0f;
        }
    m->w = 4;
    m->h = 2;
    m->width = 4;
    m->height = 2;
    m->pix = pix;
    m->gradient = v3(1, -1, 0);
    m->torus_r0 = 1.0;
    m->use = RT_IMG_USE_COLOR;
}

static void test_planar_flip(void **state)
{
    (void)state;
    RtImageMap m;
    make_map(&m);
    double x, y;
    /* bottom-left quarter of the unit square is the last row, first column */
    assert_true(rt_image_map_pos(&m, v3(0.1, 0.1, 0), &x, &y));
    assert_int_equal((int)x, 0);
    assert_int_equal((int)y, 1);
    assert_true(rt_image_map_pos(&m, v3(0.9, 0.9, 5), &x, &y));
    assert_int_equal((int)x, 3);
    assert_int_equal((int)y, 0);
    /* tiles repeat, also at negative coordinates */
    assert_true(rt_image_map_pos(&m, v3(-0.1, 1.1, 0), &x, &y));
    assert_int_equal((int)x, 3);
    assert_int_equal((int)y, 1);
    RgColor c = rt_image_map_color(&m, v3(0.6, 0.2, 0), NULL);
    assert_float_equal(c.r, 0.5, 1e-6);
    assert_float_equal(c.g, 0.5, 1e-6);
    assert_float_equal(c.t, 0.0, 1e-12);
}

static void test_once(void **state)
{
    (void)state;
    RtImageMap m;
    make_map(&m);
    m.once = 1;
    double x, y;
    assert_false(rt_image_map_pos(&m, v3(1.2, 0.5, 0), &x, &y));
    assert_false(rt_image_map_pos(&m, v3(0.5, -0.01, 0), &x, &y));
    RgColor c = rt_image_map_color(&m, v3(1.5, 0.5, 0), NULL);
    assert_float_equal(c.t, 1.0, 0);        /* POV's clear colour off the map */
}

static void test_bilinear(void **state)
{
    (void)state;
    RtImageMap m;
    make_map(&m);
    m.interp = RT_IMG_BILINEAR;
    m.once = 1;
    int idx;
    /* halfway between the centres of pixels 1 and 2 of row 0: red (0.25 + 0.5) / 2 */
    RgColor c = rt_image_map_texel(&m, 2.0, 0.5, &idx);
    assert_float_equal(c.r, 0.375, 1e-9);
    assert_float_equal(c.g, 0.0, 1e-9);
    /* at a pixel centre: the pixel */
    c = rt_image_map_texel(&m, 1.5, 1.5, &idx);
    assert_float_equal(c.r, 0.25, 1e-9);
    assert_float_equal(c.g, 0.5, 1e-9);
}

static void test_palette_value(void **state)
{
    (void)state;
    RtImageMap m;
    make_map(&m);
    static const uint8_t index[8] = {0, 1, 2, 3, 3, 2, 1, 0};
    static const RgColor pal[4] = {{1, 0, 0, 0, 0}, {0, 1, 0, 0, 0}, {0, 0, 1, 0, 0.5}, {1, 1, 1, 0, 0}};
    m.index = index;
    m.pal = pal;
    m.npal = 4;
    RgColor c = rt_image_map_color(&m, v3(0.6, 0.9, 0), NULL);     /* row 0, x 2 */
    assert_float_equal(c.b, 1.0, 0);
    assert_float_equal(c.t, 0.5, 0);
    m.material_n = 3;                       /* index 3 of 3 textures: the last one */
    assert_float_equal(rt_image_map_value(&m, v3(0.9, 0.9, 0), NULL), 2.0, 0);
    m.material_n = 0;
    m.use = RT_IMG_USE_COLOR;               /* grey of white */
    assert_float_equal(rt_image_map_value(&m, v3(0.9, 0.9, 0), NULL), 1.0, 1e-9);
}

static void test_spherical(void **state)
{
    (void)state;
    RtImageMap m;
    make_map(&m);
    m.map_type = RT_IMG_SPHERICAL;
    double x, y;
    /* +x on the equator: u 0, v 0.5 -> column 0, the boundary row */
    assert_true(rt_image_map_pos(&m, v3(1, 0.2, 0), &x, &y));
    assert_int_equal((int)x, 0);
    assert_int_equal((int)y, 0);
    /* +z: a quarter turn */
    assert_true(rt_image_map_pos(&m, v3(0, -0.2, 1), &x, &y));
    assert_int_equal((int)x, 1);
    assert_int_equal((int)y, 1);
}

static void test_object_uv(void **state)
{
    (void)state;
    RgObject o;
    memset(&o, 0, sizeof o);
    double u, v;
    o.kind = RG_SPHERE;
    o.u.sphere.center = v3(0, 0, 0);
    o.u.sphere.radius = 1;
    assert_true(rt_object_uv(&o, 0, v3(0, 0, 1), &u, &v));
    assert_float_equal(u, 0.25, 1e-12);
    assert_float_equal(v, 0.5, 1e-12);
    o.kind = RG_BOX;
    o.u.box.lo = v3(-1, -1, -1);
    o.u.box.hi = v3(1, 1, 1);
    assert_true(rt_object_uv(&o, 4, v3(0, 0, -1), &u, &v));   /* -z face centre */
    assert_float_equal(u, 0.875, 1e-12);
    assert_float_equal(v, 0.5, 1e-12);
    assert_true(rt_object_uv(&o, -1, v3(0, 1, 0), &u, &v));   /* face from the point: +y */
    assert_float_equal(u, 0.375, 1e-12);
    assert_float_equal(v, 5.0 / 6.0, 1e-12);
    o.kind = RG_TORUS;
    o.u.torus.major = 1;
    o.u.torus.minor = 0.25;
    assert_true(rt_object_uv(&o, 0, v3(1.25, 0, 0), &u, &v));
    assert_float_equal(u, 0.5, 1e-12);
    assert_float_equal(v, 0.5, 1e-12);
    o.kind = RG_PLANE;
    assert_false(rt_object_uv(&o, 0, v3(1, 2, 3), &u, &v));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_planar_flip),
        cmocka_unit_test(test_once),
        cmocka_unit_test(test_bilinear),
        cmocka_unit_test(test_palette_value),
        cmocka_unit_test(test_spherical),
        cmocka_unit_test(test_object_uv),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
