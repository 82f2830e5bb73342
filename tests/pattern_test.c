/* pattern_test.c — unit tests for render/noise.c, render/pattern.c, render/colormap.c, render/pat_tiling.c and render/pat_density.c. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>

#include "render/pattern.h"

/* Golden values: produced by this implementation after it was verified pixel-exact against
 * POV-Ray 3.7 renders (128x128 orthographic views, 0 of 16384 pixels differing). */
typedef struct Gold { double n1, n2, n3, turb; V3 dn; double prand; } Gold;
static const V3 gold_pts[4] = { {0.3, 0.7, 1.1}, {-2.25, 3.5, -0.125}, {10.5, -7.3, 2.9}, {0.5, 0.5, 0.5} };
static const Gold gold[4] = {
    {0.85531098758775803, 0.68958521726421096, 0.57330235388277662, 1.3831142012074131,
     {0.35531098758775814, 0.18898704544893438, -0.11438314393531861}, 0.81472369190305471},
    {0.16291042949676515, 0.35040877411209004, 0.57192713992464284, 0.86637583846587318,
     {-0.33708957050323485, -0.19771606976165768, 0.028292420426940926}, 0.5822491638828069},
    {0.48681908511071992, 0.50907731421296143, 0.66313965661218688, 1.2238278747130895,
     {-0.013180914889280061, 0.13236298296224006, -0.10992713788800007}, 0.63118873466737568},
    {0.41346047124999996, 0.47314217026615513, 0.67210384355265762, 1.1315523520586663,
     {-0.086539528750000039, -0.19951749374999994, 0.073615243750000031}, 0.14025535830296576},
};

#define NEAR(a, b) assert_true(fabs((a) - (b)) < 1e-12)

static void test_noise_golden(void **state)
{
    (void)state;
    for (int i = 0; i < 4; i++) {
        RtTurb t;
        rt_turb_default(&t);
        NEAR(rt_noise(gold_pts[i], 1), gold[i].n1);
        NEAR(rt_noise(gold_pts[i], 2), gold[i].n2);
        NEAR(rt_noise(gold_pts[i], 3), gold[i].n3);
        NEAR(rt_turbulence(gold_pts[i], &t, 2), gold[i].turb);
        V3 d = rt_dnoise(gold_pts[i]);
        NEAR(d.x, gold[i].dn.x);
        NEAR(d.y, gold[i].dn.y);
        NEAR(d.z, gold[i].dn.z);
        NEAR(rt_pattern_rand((size_t)i * 1000), gold[i].prand);
    }
}

static void test_noise_range(void **state)
{
    (void)state;
    for (int i = 0; i < 2000; i++) {
        V3 p = v3(i * 0.37 - 300.0, i * 0.011 + 5.0, -i * 0.093);
        for (int g = 1; g <= 3; g++) {
            double v = rt_noise(p, g);
            assert_true(v >= 0.0 && v <= 1.0);
        }
    }
}

static void test_patterns_golden(void **state)
{
    (void)state;
    static const RtPatKind ks[] = { RT_PAT_GRANITE, RT_PAT_WRINKLES, RT_PAT_CRACKLE, RT_PAT_WAVES,
                                    RT_PAT_RIPPLES, RT_PAT_AGATE, RT_PAT_CELLS };
    static const double want[] = { 0.7376571155341286, 0.4365108077653656, 0.0026250715344056097,
                                   0.43693179310917318, 0.57213684698964995, 0.55437069450772802,
                                   0.90710862213745713 };
    for (unsigned k = 0; k < sizeof ks / sizeof *ks; k++) {
        RtPattern p;
        rt_pattern_init(&p, ks[k]);
        NEAR(rt_pattern_eval(&p, gold_pts[1]), want[k]);
    }
}

static void test_discrete(void **state)
{
    (void)state;
    RtPattern p;
    rt_pattern_init(&p, RT_PAT_CHECKER);
    assert_true(rt_pattern_eval(&p, v3(0.5, 0.5, 0.5)) == 0.0);
    assert_true(rt_pattern_eval(&p, v3(1.5, 0.5, 0.5)) == 1.0);
    assert_true(rt_pattern_eval(&p, v3(-0.5, 0.5, 0.5)) == 1.0);
    p.frequency = 3;   /* ignored by discrete patterns */
    assert_true(rt_pattern_eval(&p, v3(1.5, 0.5, 0.5)) == 1.0);
    rt_pattern_init(&p, RT_PAT_HEXAGON);
    double h = rt_pattern_eval(&p, v3(0, 0, 0));
    assert_true(h == 0.0 || h == 1.0 || h == 2.0);
    rt_pattern_init(&p, RT_PAT_BRICK);
    assert_true(rt_pattern_eval(&p, v3(0, -0.2, 1)) == 0.0);  /* mortar layer */
    assert_true(rt_pattern_eval(&p, v3(2, 1.5, 1)) == 1.0);
    assert_int_equal(rt_pattern_discrete_count(RT_PAT_HEXAGON), 3);
    assert_int_equal(rt_pattern_discrete_count(RT_PAT_BOZO), 0);
}

static void test_waves(void **state)
{
    (void)state;
    RtPattern p;
    rt_pattern_init(&p, RT_PAT_GRADIENT);
    NEAR(rt_pattern_eval(&p, v3(0.25, 0, 0)), 0.25);
    NEAR(rt_pattern_eval(&p, v3(-0.25, 0, 0)), 0.75);
    p.wave = RT_WAVE_TRIANGLE;
    NEAR(rt_pattern_eval(&p, v3(0.75, 0, 0)), 0.5);
    p.wave = RT_WAVE_SINE;
    NEAR(rt_pattern_eval(&p, v3(0.25, 0, 0)), 1.0);
    p.wave = RT_WAVE_POLY;
    p.exponent = 2;
    NEAR(rt_pattern_eval(&p, v3(0.5, 0, 0)), 0.25);
    p.wave = RT_WAVE_RAMP;
    p.frequency = 2;
    p.phase = 0.1;
    NEAR(rt_pattern_eval(&p, v3(0.2, 0, 0)), 0.5);
    rt_pattern_init(&p, RT_PAT_MARBLE);
    assert_int_equal(p.wave, RT_WAVE_TRIANGLE);
}

static void test_colormap(void **state)
{
    (void)state;
    RtBlendEntry e[4] = {
        { 0.2, { 0, 0, 0, 0, 0 } }, { 0.6, { 1, 0.5, 0, 0.4, 0.8 } },
        { 0.6, { 0, 1, 0, 0, 0 } }, { 0.8, { 0, 0, 1, 0, 0 } }
    };
    RtBlendMap m = { 4, e };
    RgColor c = rt_colormap_eval(&m, 0.1);      /* below the first entry */
    assert_true(c.r == 0 && c.g == 0);
    c = rt_colormap_eval(&m, 0.4);              /* halfway 0.2..0.6 */
    NEAR(c.r, 0.5);
    NEAR(c.f, 0.2);
    NEAR(c.t, 0.4);
    c = rt_colormap_eval(&m, 0.6);              /* on a duplicate: the first of the pair */
    NEAR(c.r, 1.0);
    c = rt_colormap_eval(&m, 0.7);              /* between the second 0.6 and 0.8 */
    NEAR(c.g, 0.5);
    NEAR(c.b, 0.5);
    c = rt_colormap_eval(&m, 5.0);
    NEAR(c.b, 1.0);
    const RtBlendMap *d = rt_colormap_default(RT_PAT_BOZO);
    assert_int_equal(d->n, 6);
    assert_int_equal(rt_colormap_default(RT_PAT_ONION)->n, 2);
}

static void test_pigment(void **state)
{
    (void)state;
    RtPigmentPattern pp = { 0 };
    rt_pattern_init(&pp.pat, RT_PAT_CHECKER);       /* default map: blue / green */
    RgPigment pig = { 0 };
    pig.kind = RG_PIG_PATTERN;
    pig.pattern = &pp;
    Xform xf;
    xf_identity(&xf);
    xf_scale(&xf, v3(2, 2, 2));
    pig.xf = &xf;
    RgColor c = rt_pigment_pattern_color(&pig, v3(1, 1, 1));    /* pattern point 0.5 */
    assert_true(c.b == 1.0 && c.g == 0.0);
    c = rt_pigment_pattern_color(&pig, v3(3, 1, 1));            /* pattern point 1.5 */
    assert_true(c.g == 1.0 && c.b == 0.0);

    RgPigment red = { 0 }, white = { 0 };
    red.kind = white.kind = RG_PIG_SOLID;
    red.color.r = 1;
    white.color.r = white.color.g = white.color.b = 1;
    const RgPigment *subs[2] = { &red, &white };
    double vals[2] = { 0, 1 };
    RtPigmentPattern pm = { 0 };
    rt_pattern_init(&pm.pat, RT_PAT_GRADIENT);
    pm.nsub = 2;
    pm.sub = subs;
    pm.sub_value = vals;
    RgPigment pig2 = { 0 };
    pig2.kind = RG_PIG_PATTERN;
    pig2.pattern = &pm;
    c = rt_pigment_color(&pig2, v3(0.25, 0, 0));
    NEAR(c.r, 1.0);
    NEAR(c.g, 0.25);
}

static void test_warps(void **state)
{
    (void)state;
    RtWarp w[2] = { { 0 } };
    w[0].kind = RT_WARP_REPEAT;
    w[0].repeat.axis = 0;
    w[0].repeat.width = 2;
    w[0].repeat.flip = v3(1, 1, 1);
    w[0].repeat.offset = v3(0, 0, 0);
    RtPattern p;
    rt_pattern_init(&p, RT_PAT_GRADIENT);
    p.warps = w;
    p.nwarps = 1;
    V3 q = rt_pattern_warp(&p, v3(5.5, 1, 1));
    NEAR(q.x, 1.5);
    w[0].kind = RT_WARP_TRANSFORM;
    xf_identity(&w[0].xf);
    xf_translate(&w[0].xf, v3(1, 0, 0));
    q = rt_pattern_warp(&p, v3(5.5, 1, 1));
    NEAR(q.x, 4.5);
}

static void test_slope_aoi(void **state)
{
    (void)state;
    RtPattern p;
    rt_pattern_init(&p, RT_PAT_SLOPE);
    assert_int_equal(rt_pattern_slope_setup(&p, v3(0, 2, 0), 0, 0, v3(0, 0, 0), 0, 0, 0), 0);
    NEAR(p.slope_len, 1.0);
    RtPatCtx c = { 1, v3(0, 0, -1), v3(0, 0, 0), 0, v3(0, 0, 0), NULL, 0, NULL, 0 };
    NEAR(rt_pattern_eval_ctx(&p, v3(0, 0, 0), &c), 0.5);            /* vertical wall */
    c.normal = v3(0, 1, 0);
    NEAR(rt_pattern_eval_ctx(&p, v3(0, 0, 0), &c), 1.0 - RT_PAT_EPSILON);  /* flat top */
    assert_true(rt_pattern_eval(&p, v3(0, 0, 0)) == 0.0);           /* no normal: 0 */
    assert_int_equal(rt_pattern_slope_setup(&p, v3(0, 0, 0), 0, 0, v3(0, 0, 0), 0, 0, 0), -1);
    rt_pattern_init(&p, RT_PAT_AOI);
    RtPatCtx r = { 1, v3(0, 0, -1), v3(0, 0, 0), 1, v3(0, 0, 1), NULL, 0, NULL, 0 };
    NEAR(rt_pattern_eval_ctx(&p, v3(0, 0, 0), &r), 1.0);
}

static void test_more_warps(void **state)
{
    (void)state;
    RtWarp w;
    rt_warp_init(&w, RT_WARP_BLACK_HOLE);
    w.bh.repeat = 1;
    w.bh.repeat_vec = v3(1, 3, 0);
    w.bh.radius = 1.2;
    assert_int_equal(rt_warp_black_hole_fixup(&w), 1);     /* x grown to 2.4, y fine */
    NEAR(w.bh.center.x, 1.2);
    NEAR(w.bh.repeat_vec.x, 2.4);
    NEAR(w.bh.repeat_vec.y, 3.0);
    RtPattern p;
    rt_pattern_init(&p, RT_PAT_GRADIENT);
    rt_warp_init(&w, RT_WARP_CUBIC);
    p.warps = &w;
    p.nwarps = 1;
    V3 q = rt_pattern_warp(&p, v3(2, 0, 0));                /* +x face centre */
    NEAR(q.x, 0.625);
    NEAR(q.y, 0.5);
    NEAR(q.z, 2.0);
    rt_warp_init(&w, RT_WARP_PLANAR);
    w.map.offset = 0.5;
    q = rt_pattern_warp(&p, v3(3, 4, 9));
    NEAR(q.z, 0.5);
    NEAR(q.y, 4.0);
}

static double cb_const(void *ctx, V3 p)
{
    (void)p;
    return *(const double *)ctx;
}

static void test_average_callback(void **state)
{
    (void)state;
    RgPigment a = { 0 }, b = { 0 };
    a.kind = b.kind = RG_PIG_SOLID;
    a.color.r = 1;
    b.color.g = 1;
    const RgPigment *subs[2] = { &a, &b };
    double w[2] = { 1, 3 };
    RtPigmentPattern pp = { 0 };
    rt_pattern_init(&pp.pat, RT_PAT_AVERAGE);
    pp.nsub = 2;
    pp.sub = subs;
    pp.sub_value = w;
    RgPigment pig = { 0 };
    pig.kind = RG_PIG_PATTERN;
    pig.pattern = &pp;
    RgColor c = rt_pigment_color(&pig, v3(0, 0, 0));
    NEAR(c.r, 0.25);
    NEAR(c.g, 0.75);

    RtPattern p;
    double k = 1.75;
    rt_pattern_init(&p, RT_PAT_CALLBACK);
    p.cb = cb_const;
    p.cb_ctx = &k;
    NEAR(rt_pattern_eval(&p, v3(0, 0, 0)), 0.75);            /* function: wraps above 1 */
    NEAR(rt_color_grey((RgColor){ 1, 1, 1, 0, 0 }), 1.0);
}

static void test_normals(void **state)
{
    (void)state;
    /* golden: verified against POV-Ray 3.7 renders of lit planes/spheres (0 pixels off) */
    static const RtPatKind ks[] = { RT_PAT_BUMPS, RT_PAT_WRINKLES, RT_PAT_RIPPLES, RT_PAT_GRANITE,
                                    RT_PAT_FACETS };
    static const V3 want[] = {
        { 0.0091003468079584211, 0.087053469042619472, -0.99616207376893273 },
        { 0.27913481675442814, 0.351469392789232, -0.893617938499357 },
        { 0.00094597880581440835, 0.068528824855410245, -0.99764868831068776 },
        { 0.050993290759715731, 0.4840440057970441, -0.87355657215171023 },
        { 0.018029071037401003, 0.015039236646625809, -0.99972434898756724 },
    };
    for (unsigned k = 0; k < sizeof ks / sizeof *ks; k++) {
        RtNormalPattern np;
        rt_normal_pattern_init(&np, ks[k]);
        RgNormal nr = { 0 };
        nr.amount = 0.5;
        nr.pattern = &np;
        V3 n = rt_normal_perturb(&nr, v3(0.3, -1.7, 2.2), v3(0, 0, -1), NULL);
        assert_true(fabs(n.x - want[k].x) < 1e-9 && fabs(n.y - want[k].y) < 1e-9 &&
                    fabs(n.z - want[k].z) < 1e-9);
        NEAR(v3_len(n), 1.0);
    }
    RtNormalPattern np;
    rt_normal_pattern_init(&np, RT_PAT_BOZO);
    RgNormal nr = { 0 };
    nr.pattern = &np;                       /* amount 0: unchanged */
    V3 n = rt_normal_perturb(&nr, v3(1, 2, 3), v3(0, 1, 0), NULL);
    NEAR(n.y, 1.0);
    assert_true(rt_normal_perturb(NULL, v3(0, 0, 0), v3(1, 0, 0), NULL).x == 1.0);
}


/* tiling (render/pat_tiling.c): bevel values at known places; every type stays in [0, 1] */
static void test_tiling(void **state)
{
    (void)state;
    NEAR(rt_tiling_value(1, v3(0.5, 0, 0.5)), 0.0);     /* square centre */
    NEAR(rt_tiling_value(1, v3(0.0, 7, 0.25)), 1.0);    /* on an edge (y is ignored) */
    NEAR(rt_tiling_value(1, v3(0.75, 0, 0.5)), 0.5);
    NEAR(rt_tiling_value(10, v3(0.5, 0, 1.5)), 1.0);    /* odd rows shifted by half */
    assert_true(rt_tiling_value(3, v3(0.5, 0, 0.2)) < 0.5);  /* upward triangle: first half */
    for (int t = 1; t <= 27; t++) {
        assert_true(rt_tiling_supported(t));
        for (int i = 0; i < 400; i++) {
            V3 p = v3(-7.3 + i * 0.0731, 0.0, 5.1 - i * 0.0527);
            double v = rt_tiling_value(t, p);
            assert_true(v >= 0.0 && v <= 1.0 + 1e-9);
        }
    }
    assert_true(rt_tiling_supported(25));
    assert_false(rt_tiling_supported(0));
}

/* density_file (render/pat_density.c): lookups on a 2x2x2 grid */
static void test_density(void **state)
{
    (void)state;
    static const double v[8] = { 0, 1, 0.5, 0.25, 1, 1, 0, 0 };
    RtDensityFile d = { 2, 2, 2, 1, v };
    NEAR(rt_density_value(&d, 0, v3(0.75, 0.25, 0.25)), 1.0);      /* voxel (1,0,0) */
    NEAR(rt_density_value(&d, 0, v3(0.25, 0.75, 0.25)), 0.5);      /* voxel (0,1,0) */
    NEAR(rt_density_value(&d, 0, v3(1.0, 0.5, 0.5)), 0.0);         /* outside [0,1) */
    NEAR(rt_density_value(&d, 0, v3(-0.1, 0.5, 0.5)), 0.0);
    /* trilinear at a voxel corner is the voxel; halfway along x mixes with the next one
     * (the upper neighbour wraps to voxel 0, as POV-Ray does) */
    NEAR(rt_density_value(&d, 1, v3(0.0, 0.0, 0.0)), 0.0);
    NEAR(rt_density_value(&d, 1, v3(0.25, 0.0, 0.0)), 0.5);
    NEAR(rt_density_value(&d, 1, v3(0.75, 0.0, 0.0)), 0.5);       /* between 1 and (wrapped) 0 */
    double c = rt_density_value(&d, 2, v3(0.3, 0.6, 0.2));         /* tricubic: clamped */
    assert_true(c >= 0.0 && c <= 1.0);
    NEAR(rt_density_value(&d, 12, v3(0.25, 0.0, 0.0)), 0.5);       /* modulo 10 */
    NEAR(rt_density_value(NULL, 1, v3(0.5, 0.5, 0.5)), 0.0);
}

/* the average pigment evaluates its pigments at its warped point */
static void test_average_warp(void **state)
{
    (void)state;
    static RtBlendEntry ramp[2] = { { 0, { 0, 0, 0, 0, 0 } }, { 1, { 1, 1, 1, 0, 0 } } };
    RtPigmentPattern gp = { 0 };
    rt_pattern_init(&gp.pat, RT_PAT_GRADIENT);
    gp.cmap.n = 2;
    gp.cmap.e = ramp;
    RgPigment g = { 0 };
    g.kind = RG_PIG_PATTERN;
    g.pattern = &gp;
    const RgPigment *subs[1] = { &g };
    static const double w[1] = { 1.0 };
    RtWarp wl[1];
    rt_warp_init(&wl[0], RT_WARP_TRANSFORM);
    xf_translate(&wl[0].xf, v3(0.25, 0, 0));
    RtPigmentPattern ap = { 0 };
    rt_pattern_init(&ap.pat, RT_PAT_AVERAGE);
    ap.nsub = 1;
    ap.sub_value = w;
    ap.sub = subs;
    RgPigment a = { 0 };
    a.kind = RG_PIG_PATTERN;
    a.pattern = &ap;
    NEAR(rt_pigment_color(&a, v3(0.5, 0, 0)).r, 0.5);
    ap.pat.warps = wl;
    ap.pat.nwarps = 1;
    NEAR(rt_pigment_color(&a, v3(0.5, 0, 0)).r, 0.25);             /* moved by the warp */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_noise_golden),
        cmocka_unit_test(test_noise_range),
        cmocka_unit_test(test_patterns_golden),
        cmocka_unit_test(test_discrete),
        cmocka_unit_test(test_waves),
        cmocka_unit_test(test_colormap),
        cmocka_unit_test(test_pigment),
        cmocka_unit_test(test_warps),
        cmocka_unit_test(test_slope_aoi),
        cmocka_unit_test(test_more_warps),
        cmocka_unit_test(test_average_callback),
        cmocka_unit_test(test_normals),
        cmocka_unit_test(test_tiling),
        cmocka_unit_test(test_density),
        cmocka_unit_test(test_average_warp),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
