/* focal_blur.c — focal blur as POV-Ray 3.7 renders it: lens sample grid, confidence test, lens rays. */
#include <stdlib.h>
#include <string.h>
#include "render/focal_blur.h"
#include "render/pattern.h"

#define FB_PI 3.14159265358979323846

/* POV-Ray 3.7's facts, in prt's words:
 *   - focal blur is on when aperture != 0 and blur_samples > 0 (any camera type);
 *   - each image sample (every anti-aliasing sample too) traces up to blur_samples rays, in
 *     batches (the hexagonal grids' rings: 7, 6, 6, ... then 4 at a time; 4 at a time below
 *     7 samples), and after each batch stops when at least blur_samples_min rays were traced
 *     and, in every channel (r, g, b, transmit), the variance of the mean
 *     (S2/n - (S1/n)^2) / n is below threshold[n-1] =
 *     variance * chdtri(n, confidence) / chdtri(blur_samples - 1, confidence)
 *     (threshold 0 for blur_samples 1);
 *   - ray k moves to a sub-pixel position: a cell of a 16x16 grid over the pixel, chosen by a
 *     hash of the pixel, plus a jitter of [-1, 0) cells (POV's jitter table is in [-0.5, 0.5)
 *     and it subtracts another 0.5);
 *   - its lens point is grid[k] (in a unit-diameter disc) plus a jitter of +-max_jitter on each
 *     axis, scaled by aperture/2, along xperp = unit(up x direction) and -yperp,
 *     yperp = unit(direction x xperp);
 *   - the ray starts at location + lens offset (3.7 drops the orthographic and cylinder 3/4
 *     origin shift here) and goes along dir * focal_distance/|direction| - lens offset, dir
 *     being the pinhole ray's direction before normalisation; then the camera normal perturbs it.
 * POV-Ray's hash and jitter tables are not reproduced: prt draws the cells and jitters from
 * its own hash of the sample position and ray number, so blurred regions differ from
 * POV-Ray's by noise (in-focus points do not move). */

struct RtFocalBlur {
    RgCamera pin;           /* the camera without its normal: rt_camera_ray's pinhole ray */
    const RgNormal *normal;
    int nmax, nmin;
    const int *batches;     /* batch sizes ending in 0 (then 4 at a time), or NULL */
    double radius;          /* aperture / 2 */
    double max_jitter;
    double focal_scale;     /* focal_distance / |direction| */
    V3 xperp, yperp;
    double *thresh;         /* [nmax] */
    double (*grid)[2];      /* [nmax] lens points in the disc of diameter 1 */
};

/* ---- the chi-square quantile ----------------------------------------------------------------- */

/* The regularised lower incomplete gamma function P(a, x): its series below a + 1, else one
 * minus the continued fraction of Q (modified Lentz). */
static double gamma_p(double a, double x)
{
    if (x <= 0.0) return 0.0;
    double lg = a * log(x) - x - lgamma(a);
    if (x < a + 1.0) {
        double term = 1.0 / a, sum = term;
        for (int n = 1; n < 1000; n++) {
            term *= x / (a + n);
            sum += term;
            if (fabs(term) < fabs(sum) * 1e-16) break;
        }
        return sum * exp(lg);
    }
    double b = x + 1.0 - a, cc = 1e300, d = 1.0 / b, h = d;
    for (int i = 1; i < 1000; i++) {
        double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (fabs(d) < 1e-300) d = 1e-300;
        cc = b + an / cc;
        if (fabs(cc) < 1e-300) cc = 1e-300;
        d = 1.0 / d;
        double del = d * cc;
        h *= del;
        if (fabs(del - 1.0) < 1e-16) break;
    }
    return 1.0 - exp(lg) * h;
}

double rt_chi2_upper_inv(double df, double y)
{
    /* upper tail Q(df/2, x/2) = y, found by bisection (Q falls from 1 to 0) */
    double a = 0.5 * df, lo = 0.0, hi = df + 10.0;
    while (1.0 - gamma_p(a, 0.5 * hi) > y && hi < 1e12) hi *= 2.0;
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        if (1.0 - gamma_p(a, 0.5 * mid) > y) lo = mid;
        else hi = mid;
        if (hi - lo <= 1e-14 * hi) break;
    }
    return 0.5 * (lo + hi);
}

/* ---- the lens grid ----------------------------------------------------------------------------- */

/* POV-Ray's standard grids (points in [-0.5, 0.5]^2, the first ring first), their batch sizes
 * and their own jitter amounts. */
static const double grid4[4][2] = {{-0.25, 0.25}, {0.25, 0.25}, {-0.25, -0.25}, {0.25, -0.25}};
static const double hex7[7][2] = {
    {-0.288675, 0}, {0, 0}, {0.288675, 0}, {-0.144338, 0.25}, {-0.144338, -0.25},
    {0.144338, 0.25}, {0.144338, -0.25}};
static const int hex7_batches[] = {7, 0};
static const double hex19[19][2] = {
    {-0.192450, 0.333333}, {-0.192450, -0.333333}, {0.192450, 0.333333}, {0.192450, -0.333333},
    {0.384900, 0}, {-0.384900, 0}, {0, 0},
    {0, 0.333333}, {0, -0.333333}, {-0.288675, 0.166667}, {-0.288675, -0.166667},
    {0.288675, 0.166667}, {0.288675, -0.166667},
    {-0.096225, 0.166667}, {-0.096225, -0.166667}, {0.096225, 0.166667}, {0.096225, -0.166667},
    {-0.192450, 0}, {0.192450, 0}};
static const int hex19_batches[] = {7, 6, 6, 0};
static const double hex37[37][2] = {
    {0, 0}, {-0.216506, 0.375}, {0.216506, -0.375}, {-0.216506, -0.375}, {0.216506, 0.375},
    {-0.433013, 0}, {0.433013, 0},
    {-0.144338, 0.25}, {0.144338, -0.25}, {-0.144338, -0.25}, {0.144338, 0.25},
    {-0.288675, 0}, {0.288675, 0},
    {-0.072169, 0.125}, {0.072169, -0.125}, {-0.072169, -0.125}, {0.072169, 0.125},
    {-0.144338, 0}, {0.144338, 0},
    {-0.360844, 0.125}, {-0.360844, -0.125}, {0.360844, 0.125}, {0.360844, -0.125},
    {-0.288675, 0.25}, {-0.288675, -0.25}, {0.288675, 0.25}, {0.288675, -0.25},
    {-0.072169, 0.375}, {-0.072169, -0.375}, {0.072169, 0.375}, {0.072169, -0.375},
    {-0.216506, 0.125}, {-0.216506, -0.125}, {0.216506, 0.125}, {0.216506, -0.125},
    {0, 0.25}, {0, -0.25}};
static const int hex37_batches[] = {7, 6, 6, 4, 4, 4, 4, 2, 0};

/* The radical inverse of i in base b (Halton): prt's low-discrepancy points for the samples
 * past the standard grid (POV-Ray uses its own sub-random sequence on the disc). */
static double radical_inverse(unsigned i, unsigned b)
{
    double f = 1.0, r = 0.0;
    while (i) {
        f /= b;
        r += f * (i % b);
        i /= b;
    }
    return r;
}

/* The samples past the standard grid: points in the disc of diameter 1 that avoid the cells
 * of a (2 ceil(sqrt(n/pi)) + 1)^2 grid already taken, while the budget of 10 n candidates
 * lasts (POV-Ray's rule). */
static void fill_grid(RtFocalBlur *fb, int nstd)
{
    int n = fb->nmax;
    int gs = 2 * (int)ceil(sqrt(n / FB_PI)) + 1;
    unsigned char *used = calloc((size_t)gs * gs, 1);
    if (!used) return;
    for (int i = 0; i < nstd; i++) {
        int xi = (int)((fb->grid[i][0] + 0.5) * gs), yi = (int)((fb->grid[i][1] + 0.5) * gs);
        used[yi * gs + xi] = 1;
    }
    long remain = 10L * n;
    unsigned seq = 1;
    for (int i = nstd; i < n; i++) {
        double x, y;
        int xi, yi;
        for (;;) {
            /* the next candidate inside the disc */
            do {
                x = radical_inverse(seq, 2) - 0.5;
                y = radical_inverse(seq, 3) - 0.5;
                seq++;
            } while (x * x + y * y > 0.25);
            xi = (int)((x + 0.5) * gs);
            yi = (int)((y + 0.5) * gs);
            if (xi > gs - 1) xi = gs - 1;
            if (yi > gs - 1) yi = gs - 1;
            remain--;
            if (!used[yi * gs + xi] || remain <= n - i) break;
        }
        fb->grid[i][0] = x;
        fb->grid[i][1] = y;
        used[yi * gs + xi] = 1;
    }
    free(used);
}

RtFocalBlur *rt_focal_blur_new(const RgCamera *cam)
{
    if (cam->aperture == 0.0 || cam->blur_samples <= 0) return NULL;
    RtFocalBlur *fb = calloc(1, sizeof *fb);
    if (!fb) return NULL;
    int n = cam->blur_samples;
    fb->pin = *cam;
    fb->pin.normal = NULL;
    fb->normal = cam->normal;
    fb->nmax = n;
    fb->nmin = cam->blur_samples_min;
    fb->radius = 0.5 * cam->aperture;
    fb->thresh = calloc((size_t)n, sizeof *fb->thresh);
    fb->grid = calloc((size_t)n, sizeof *fb->grid);
    if (!fb->thresh || !fb->grid) {
        rt_focal_blur_free(fb);
        return NULL;
    }
    if (n > 1) {
        double t1 = cam->variance / rt_chi2_upper_inv(n - 1, cam->confidence);
        for (int i = 0; i < n; i++) fb->thresh[i] = t1 * rt_chi2_upper_inv(i + 1, cam->confidence);
    }
    const double (*std)[2] = grid4;
    int nstd = 4;
    if (n >= 37) { std = hex37; nstd = 37; fb->batches = hex37_batches; }
    else if (n >= 19) { std = hex19; nstd = 19; fb->batches = hex19_batches; }
    else if (n >= 7) { std = hex7; nstd = 7; fb->batches = hex7_batches; }
    switch (n) {
    case 7: fb->max_jitter = 0.144338; break;
    case 19: fb->max_jitter = 0.096225; break;
    case 37: fb->max_jitter = 0.0721688; break;
    default: fb->max_jitter = 0.5 / sqrt((double)n); break;
    }
    for (int i = 0; i < nstd && i < n; i++) {
        fb->grid[i][0] = std[i][0];
        fb->grid[i][1] = std[i][1];
    }
    if (n > nstd) fill_grid(fb, nstd);
    fb->xperp = v3_norm(v3_cross(cam->up, cam->direction));
    fb->yperp = v3_norm(v3_cross(cam->direction, fb->xperp));
    fb->focal_scale = cam->focal_distance / v3_len(cam->direction);
    return fb;
}

void rt_focal_blur_free(RtFocalBlur *fb)
{
    if (!fb) return;
    free(fb->thresh);
    free(fb->grid);
    free(fb);
}

/* ---- the rays ---------------------------------------------------------------------------------- */

/* The length of the pinhole ray's direction before rt_camera_ray normalises it (POV-Ray scales
 * that vector by focal_distance/|direction|, so it places the sharp surface). sx, sy in
 * [-0.5, 0.5] as in camera.c. */
static double pinhole_len(const RgCamera *cam, double sx, double sy)
{
    double deg = FB_PI / 180.0, lr = v3_len(cam->right), lu = v3_len(cam->up);
    switch (cam->kind) {
    case RG_CAM_PERSPECTIVE:
        return v3_len(v3_add(cam->direction, v3_add(v3_scale(cam->right, sx), v3_scale(cam->up, sy))));
    case RG_CAM_ORTHOGRAPHIC:
    case RG_CAM_SPHERICAL:
        return v3_len(cam->direction);
    case RG_CAM_ULTRA_WIDE_ANGLE: {
        double x = sx * cam->angle * deg, y = sy * cam->angle * (lu / lr) * deg;
        double a = sin(x), b = sin(y), c = cos(x) * cos(y);
        return sqrt(a * a + b * b + c * c);
    }
    case RG_CAM_CYLINDER:
        if (cam->cyl_type == 1) return sqrt(1.0 + sy * lu * sy * lu);
        if (cam->cyl_type == 2) return sqrt(1.0 + sx * lr * sx * lr);
        return 1.0;
    case RG_CAM_PANORAMIC: {
        double a = (0.5 - sx) * FB_PI, b = sy * FB_PI, ty;
        if (fabs(FB_PI / 2 - fabs(b)) < 1e-10) ty = b > 0 ? 2e10 : -2e10;
        else ty = tan(b);
        return v3_len(v3_add(v3_add(v3_scale(cam->right, cos(a)), v3_scale(cam->up, ty)),
                             v3_scale(cam->direction, sin(a))));
    }
    default:    /* fisheye, omnimax: built from unit vectors */
        return 1.0;
    }
}

/* Traces lens ray k of the image point (x, y) with lens jitter (jx, jy) in units of the grid;
 * returns 0 where the camera has no ray there. */
static int lens_ray(RtThread *t, const RtFocalBlur *fb, double x, double y, int k, double jx,
                    double jy, RtSample *out)
{
    const RtCtx *c = t->c;
    RtTRay ray;
    if (!rt_camera_ray(&fb->pin, c->width, c->height, x, y, &ray.r)) return 0;
    double sx = x / (double)c->width - 0.5, sy = 0.5 - y / (double)c->height;
    double len = pinhole_len(&fb->pin, sx, sy);
    double xl = fb->radius * (fb->grid[k][0] + jx), yl = fb->radius * (fb->grid[k][1] + jy);
    V3 defl = v3_sub(v3_scale(fb->xperp, xl), v3_scale(fb->yperp, yl));
    ray.r.o = v3_add(fb->pin.location, defl);
    ray.r.d = v3_norm(v3_sub(v3_scale(ray.r.d, len * fb->focal_scale), defl));
    /* the camera normal, at the image-plane point (camera.c uses the type's own coordinates
     * for the angular types; here sx, sy for every type) */
    if (fb->normal && fb->normal->pattern)
        ray.r.d = rt_normal_perturb(fb->normal, v3(sx, sy, 0.0), ray.r.d, NULL);
    rt_trace_primary(t, &ray, x, y, (uint64_t)k << 20, out);
    return 1;
}

void rt_focal_blur_sample(RtThread *t, const RtFocalBlur *fb, double px, double py, RtSample *out)
{
    /* the stream of cells and jitters depends only on the sample position */
    uint64_t seed = rt_hash64((((uint64_t)(uint32_t)(int32_t)floor(px * 4096.0)) << 32) ^
                              (uint32_t)(int32_t)floor(py * 4096.0) ^ 0xf0ca1b1f0ca1b1ULL);
    double sum[4] = {0, 0, 0, 0}, s1[4] = {0, 0, 0, 0}, s2[4] = {0, 0, 0, 0};
    int nr = 0, level = 0;
    do {
        int batch = 4;
        if (fb->batches && fb->batches[level] > 0) batch = fb->batches[level++];
        for (int i = 0; i < batch && nr < fb->nmax; i++, nr++) {
            uint64_t h = rt_hash64(seed + (uint64_t)nr * 0x9e3779b97f4a7c15ULL);
            int cx = (int)(h & 15u), cy = (int)((h >> 4) & 15u);
            double dx = (2 * cx + 1) / 32.0 - 0.5 + (rt_hash_unit(h ^ 0x1111) - 1.0) / 16.0;
            double dy = (2 * cy + 1) / 32.0 - 0.5 + (rt_hash_unit(h ^ 0x2222) - 1.0) / 16.0;
            double jx = (rt_hash_unit(h ^ 0x3333) - 0.5) * 2.0 * fb->max_jitter;
            double jy = (rt_hash_unit(h ^ 0x4444) - 0.5) * 2.0 * fb->max_jitter;
            RtSample s;
            double v[4];
            if (lens_ray(t, fb, px + dx, py + dy, nr, jx, jy, &s)) {
                v[0] = s.c.r; v[1] = s.c.g; v[2] = s.c.b; v[3] = s.t;
                for (int k = 0; k < 4; k++) sum[k] += v[k];
            } else {
                v[0] = v[1] = v[2] = 0.0;
                v[3] = 1.0;
            }
            for (int k = 0; k < 4; k++) {
                s1[k] += v[k];
                s2[k] += v[k] * v[k];
            }
        }
        double n = nr, lim = fb->thresh[nr - 1];
        int calm = 1;
        for (int k = 0; k < 4; k++) {
            double var = (s2[k] / n - (s1[k] / n) * (s1[k] / n)) / n;
            if (!(fabs(var) < lim)) calm = 0;
        }
        if (nr >= fb->nmin && calm) break;
    } while (nr < fb->nmax);
    out->c = rgb(sum[0] / nr, sum[1] / nr, sum[2] / nr);
    out->t = sum[3] / nr;
}
