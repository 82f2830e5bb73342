/* fn_internal.c — POV-Ray 3.7's internal(N) functions (functions.inc's f_sphere, f_torus, f_noise3d, ...), numbered as functions.inc does. */
#include <math.h>
#include <string.h>
#include "render/fnvm.h"
#include "render/noise.h"

/* Each function gets a private copy of its arguments: x, y, z in a[0..2], then the extra
 * parameters P(0), P(1), ... (POV's functions may overwrite their parameters). The formulas
 * are POV-Ray 3.7's (vm/fnintern.cpp), including the clamping of the algebraic surfaces to
 * [-10, 10] and its small offsets against division by zero. */

#define PI_ 3.14159265358979323846
#define P(i) a[(i) + 3]

typedef double (*IntFn)(double *a);

static double clamp10(double v) { return fmin(10.0, fmax(v, -10.0)); }
static double sqr(double v) { return v * v; }

/* POV's ROT2D: a 2-D curve in x, y turned into a surface of revolution about y (p > 0) at
 * distance d, tilted by ang degrees; updates x, y and their squares */
static void rot2d(double *a, double *x2, double *y2, double p, double d, double ang)
{
    if (p <= 0) return;
    double r = sqrt(*x2 + a[2] * a[2]) - d, th = ang * (PI_ / 180.0);
    if (th != 0) {
        double nx = r * cos(th) - a[1] * sin(th);
        double ny = r * sin(th) + a[1] * cos(th);
        a[0] = nx;
        a[1] = ny;
    } else {
        a[0] = r;
    }
    *x2 = a[0] * a[0];
    *y2 = a[1] * a[1];
}

static int ngen_of(double p)
{
    int g = (int)p & 3;
    return g == 0 ? RT_NOISE_ORIGINAL : g;
}

static double noise_at(V3 v, int g) { return rt_noise(v, g); }

/* 0..3: algebraic cylinders */
static double f_algbr_cyl1(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1];
    rot2d(a, &x2, &y2, P(2), P(3), P(4));
    a[0] = fabs(a[0]);
    double r = -(x2 * a[0] - x2 + y2);
    return -fmin(P(1), fmax(P(0) * r, -P(1)));
}
static double f_algbr_cyl2(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1];
    rot2d(a, &x2, &y2, P(2), P(3), P(4));
    double r = -(2 * x2 * x2 - 3 * x2 * a[1] + y2 - 2 * y2 * a[1] + y2 * y2);
    return fmin(P(1), fmax(P(0) * r, -P(1)));
}
static double f_algbr_cyl3(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1];
    rot2d(a, &x2, &y2, P(2), P(3), P(4));
    double r = -(x2 * x2 + x2 * y2 - 2 * x2 * a[1] - a[0] * y2 + y2);
    return fmin(P(1), fmax(P(0) * r, -P(1)));
}
static double f_algbr_cyl4(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1];
    rot2d(a, &x2, &y2, P(2), P(3), P(4));
    double r = -(x2 * x2 + y2 * y2 + 2 * x2 * y2 + 3 * x2 * a[1] - y2 * a[1]);
    return fmin(P(1), fmax(P(0) * r, -P(1)));
}
static double f_bicorn(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    double q = P(1) * P(1);
    double r2 = x2 + z2 + 2 * P(1) * a[1] - q;
    double r = y2 * (q - (x2 + z2)) - r2 * r2;
    return clamp10(P(0) * r);
}
static double f_bifolia(double *a)
{
    double x2 = a[0] * a[0], z2 = a[2] * a[2];
    double r = x2 + a[1] * a[1] + z2;
    r = -(r * r - P(1) * (x2 + z2) * a[1]);
    return clamp10(P(0) * r);
}
static double f_blob(double *a)
{
    double y2 = a[1] * a[1], z2 = a[2] * a[2], h = P(0) * 0.5;
    double r = (sqr(a[0] + h) + y2 + z2) * P(2) * P(2);
    if (r > 1.) r = 1.;
    double t = (sqr(a[0] - h) + y2 + z2) * P(4) * P(4);
    if (t > 1) t = 1.;
    return -(P(1) * (1. - r) * (1. - r) + P(3) * (1. - t) * (1. - t));
}
static double f_blob2(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    double r = exp(-(x2 + y2 + z2) * P(1)) + exp(-(sqr(a[0] - P(0)) + y2 + z2) * P(1));
    return P(3) - r * P(2);
}
static double f_boy_surface(double *a)
{
    double x = a[0], y = a[1], z = a[2], x2 = x * x, y2 = y * y, z2 = z * z;
    double r2 = 1 - z, ph = x2 + y2;
    double r = P(1) * (64 * r2 * r2 * r2 * z2 * z - 48 * r2 * r2 * z2 * (3 * x2 + 3 * y2 + 2 * z2) +
               12 * r2 * z * (27 * ph * ph - 24 * z2 * ph + 36 * sqrt(2.0) * y * z * (y2 - 3 * x2) + 4 * z2 * z2) +
               (9 * x2 + 9 * y2 - 2 * z2) * (-81 * ph * ph - 72 * z2 * ph +
               108 * sqrt(2.0) * x * z * (x2 - 3 * y2) + 4 * z2 * z2));
    return clamp10(P(0) * r);
}
static double f_comma(double *a)
{
    if (a[0] == 0 && a[2] == 0) a[0] = 0.0001;
    double th = atan2(a[2], a[0]);
    double r = sqrt(sqr(a[0] + P(0) * 0.25) + a[2] * a[2]);
    double t = cos(th * 0.5) * P(0) * 0.5 - sqrt(sqr(r - P(0) * 0.75) + a[1] * a[1]);
    t = fmin(a[2], t);
    r = P(0) * 0.5 - sqrt(sqr(a[0] - P(0) * 0.5) + a[2] * a[2] + a[1] * a[1]);
    return -fmax(t, r);
}
static double f_cross_ellipsoids(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    double r = fmax(exp(-(x2 * P(0) + y2 * P(0) + z2) * P(1)), exp(-(x2 * P(0) + y2 + z2 * P(0)) * P(1)));
    r = fmax(r, exp(-(x2 + y2 * P(0) + z2 * P(0)) * P(1)));
    return P(3) - r * P(2);
}
static double f_crossed_trough(double *a)
{
    return clamp10(P(0) * (a[0] * a[0] * a[2] * a[2] - a[1]));
}
static double f_cubic_saddle(double *a)
{
    return clamp10(P(0) * -(a[0] * a[0] * a[0] - a[1] * a[1] * a[1] - a[2]));
}
static double f_cushion(double *a)
{
    double z = a[2], x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = z * z;
    double r = z2 * x2 - z2 * z2 - 2 * z * x2 + 2 * z2 * z + x2 - z2 - (x2 - z) * (x2 - z) -
               y2 * y2 - 2 * x2 * y2 - y2 * z2 + 2 * y2 * z + y2;
    return clamp10(P(0) * r);
}
static double f_devils_curve(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return clamp10(P(0) * -(x2 * x2 + 2 * x2 * z2 - 0.36 * x2 - y2 * y2 + 0.25 * y2 + z2 * z2));
}
static double f_devils_curve_2d(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1];
    rot2d(a, &x2, &y2, P(3), P(4), P(5));
    return clamp10(P(0) * -(x2 * (x2 - P(1) * P(1)) - y2 * (y2 - P(2) * P(2))));
}
static double f_dupin_cyclid(double *a)
{
    double x = a[0], y = a[1], x2 = x * x, y2 = y * y, z2 = a[2] * a[2];
    double r2 = P(5) * P(5), ph = P(2) * P(2), th = P(4) * P(4);
    double p1 = ph - th - sqr(P(3) + P(1)), p2 = ph - th - sqr(P(3) - P(1));
    double p3 = P(3) * P(3), p4 = P(1) * P(1);
    double r = -(p1 * p2 * (x2 * x2 + y2 * y2 + z2 * z2) + 2 * (p1 * p2 * (x2 * y2 + x2 * z2 + y2 * z2)) +
                 2 * r2 * ((-th - p3 + ph + p4) * (2 * x * P(3) + 2 * y * P(4) - r2) - 4 * P(4) * ph * y) *
                 (x2 + y2 + z2) + 4 * r2 * r2 * (P(3) * x + P(4) * y) *
                 (-r2 + P(4) * y + P(3) * x) + 4 * r2 * r2 * p4 * y2 + r2 * r2 * r2 * r2);
    return clamp10(P(0) * r);
}
static double f_ellipsoid(double *a)
{
    return sqrt(a[0] * a[0] * P(0) * P(0) + a[1] * a[1] * P(1) * P(1) + a[2] * a[2] * P(2) * P(2));
}
static double f_enneper(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    if (fabs(a[2]) < 0.2) a[2] = 0.2;
    /* POV-Ray 3.7 wrote 2/3, 1/4, 8/9 and 2/9 in integer arithmetic: those terms are 0 */
    double r = (y2 - x2) / (2 * a[2]) + 2 * z2 / 9;
    double r2 = (y2 - x2) / (4 * a[2]);
    return clamp10(P(0) * -(r * r * r - 6 * r2 * r2));
}
static double f_flange_cover(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    double r = exp(-(x2 * P(0) + y2 * P(0) + z2) * P(1)) + exp(-(x2 * P(0) + y2 + z2 * P(0)) * P(1)) +
               exp(-(x2 + y2 * P(0) + z2 * P(0)) * P(1));
    return P(3) - r * P(2);
}
static double f_folium_surface(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return clamp10(P(0) * ((y2 + z2) * (1 + (P(2) - 4 * P(1)) * a[0]) + x2 * (1 + P(2))));
}
static double f_folium_surface_2d(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1];
    rot2d(a, &x2, &y2, P(3), P(4), P(5));
    return clamp10(P(0) * -(y2 * (1 + (P(2) - 4 * P(1)) * a[0]) + x2 * (1 + P(2))));
}
static double f_glob(double *a)
{
    double x2 = a[0] * a[0];
    return clamp10(P(0) * (0.5 * x2 * x2 * a[0] + 0.5 * x2 * x2 - (a[1] * a[1] + a[2] * a[2])));
}
static double f_heart(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], q = 2 * x2 + y2 + z2 - 1;
    return clamp10(P(0) * -(q * q * q - 0.1 * x2 * z2 * a[2] - y2 * z2 * a[2]));
}
static double f_helical_torus(double *a)
{
    double r2 = sqrt(a[0] * a[0] + a[2] * a[2]);
    if (a[0] == 0 && a[2] == 0) a[0] = 0.000001;
    double ph = atan2(a[0], a[2]);
    double t = atan2(r2 - P(0), a[1]);
    double r = sqrt(sqr(r2 - P(0)) + a[1] * a[1]);
    double th = fmod(ph * P(1) + t * P(2), 2 * PI_);
    if (th < 0) th += 2 * PI_;
    t = atan2((th - PI_) * P(8), r - P(5));
    t = cos(t * P(7) + ph * P(9)) * P(3) + P(4);
    r2 = P(4) + P(5) - P(0) - r2;
    th = th - PI_;
    t = t - fmin(sqrt(sqr(r - P(5)) + th * th * P(6)), r + P(5));
    return -fmax(r2, t);
}
/* helix cross sections: 1 circle, 0 square, else a superellipse */
static double cross_section(double X, double Z, double shape)
{
    if (shape != 0) {
        double t = 2. / shape;
        return pow(pow(fabs(X), t) + pow(fabs(Z), t), shape * .5);
    }
    return fmax(fabs(X), fabs(Z));
}
static double f_helix1(double *a)
{
    double r = sqrt(a[0] * a[0] + a[2] * a[2]), r2;
    if (a[0] == 0 && a[2] == 0) a[0] = 0.000001;
    double th = atan2(a[2], a[0]);
    th = fmod(th * P(0) + a[1] * P(1) * P(0), 2 * PI_);
    if (th < 0) th += 2 * PI_;
    a[2] = (th - PI_) / P(4) / (P(1) * P(0));
    a[0] = r - P(3);
    if (P(5) == 1) {
        r2 = sqrt(a[0] * a[0] + a[2] * a[2]);
    } else {
        if (P(6) != 0) {
            double c = cos(P(6) * (PI_ / 180)), s = sin(P(6) * (PI_ / 180));
            double nx = a[0] * c - a[2] * s;
            a[2] = a[0] * s + a[2] * c;
            a[0] = nx;
        }
        r2 = cross_section(a[0], a[2], P(5));
    }
    return -P(2) + fmin(P(3) + r, r2);
}
static double f_helix2(double *a)
{
    double th = a[1] * P(1), c = cos(th), s = sin(th);
    double x2 = a[0] - P(3) * c, z2 = a[2] - P(3) * s;
    a[0] = x2 * c + z2 * s;
    a[2] = -x2 * s + z2 * c;
    if (P(5) == 1) return sqrt(a[0] * a[0] + a[2] * a[2]) - P(2);
    return cross_section(a[0], a[2], P(5)) - P(2);
}
static double hex_xy(double *a, int want_y)
{
    double x1 = fabs(fmod(fabs(a[0]), sqrt(3.0)) - sqrt(3.0) / 2);
    double y1 = fabs(fmod(fabs(a[1]), 3) - 1.5);
    double x2 = sqrt(3.0) / 2 - x1, y2 = 1.5 - y1;
    if (x1 * x1 + y1 * y1 > x2 * x2 + y2 * y2) { x1 = x2; y1 = y2; }
    double th = atan2(y1, x1);
    if (th < PI_ / 6) return want_y ? y1 : x1;
    if (!want_y) return cos(PI_ / 3) * x1 + sin(PI_ / 3) * y1;
    return fabs(-sin(PI_ / 3) * x1 + cos(PI_ / 3) * y1);
}
static double f_hex_x(double *a) { return hex_xy(a, 0); }
static double f_hex_y(double *a) { return hex_xy(a, 1); }
static double f_hetero_mf(double *a)
{
    V3 v = v3(a[0], a[1], a[2]);
    int g = ngen_of(P(5));
    double signal = (noise_at(v, g) * 2.0 - 1.0) + P(3);
    v = v3_scale(v, P(1));
    double step = pow(P(1), -P(0)), ea = step;
    for (int i = 1; i < P(2); i++) {
        double inc = ((noise_at(v, g) * 2.0 - 1.0) + P(3)) * ea;
        for (int p = (int)P(4); p > 0; --p) inc *= signal;
        signal += inc;
        v = v3_scale(v, P(1));
        ea *= step;
    }
    double rem = P(2) - (int)P(2);
    if (rem != 0.0) {
        double inc = ((noise_at(v, g) * 2.0 - 1.0) + P(3)) * ea;
        signal += rem * inc * signal;
    }
    return signal;
}
static double f_hunt_surface(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], q = x2 + y2 + z2 - 13, w = 3 * x2 + y2 - 4 * z2 - 12;
    return clamp10(P(0) * -(4 * q * q * q + 27 * w * w));
}
static double f_hyperbolic_torus(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], ph = P(1) * P(1), th = P(2) * P(2);
    double r = -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z2 - 2 * (ph + th) * x2 + y2 * y2 -
                 2 * y2 * z2 + 2 * (ph - th) * y2 + z2 * z2 + 2 * (ph + th) * z2 + (ph - th) * (ph - th));
    return clamp10(P(0) * r);
}
static double f_isect_ellipsoids(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    double r = fmin(exp(-(x2 * P(0) + y2 * P(0) + z2) * P(1)), exp(-(x2 * P(0) + y2 + z2 * P(0)) * P(1)));
    r = fmin(r, exp(-(x2 + y2 * P(0) + z2 * P(0)) * P(1)));
    return P(3) - r * P(2);
}
static double f_kampyle_of_eudoxus(double *a)
{
    double x2 = a[0] * a[0];
    double r = -((a[1] * a[1] + a[2] * a[2]) - P(2) * P(2) * x2 * x2 + P(2) * P(2) * P(1) * P(1) * x2);
    return clamp10(P(0) * r);
}
static double f_kampyle_of_eudoxus_2d(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1];
    rot2d(a, &x2, &y2, P(3), P(4), P(5));
    return clamp10(P(0) * -(y2 - P(2) * P(2) * x2 * x2 + P(2) * P(2) * P(1) * P(2) * x2));
}
static double f_klein_bottle(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], s = x2 + y2 + z2, m = s - 2 * a[1] - 1;
    double r = -((s + 2 * a[1] - 1) * (m * m - 8 * z2) + 16 * a[0] * a[2] * m);
    return clamp10(P(0) * r);
}
static double f_kummer_surface_v1(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return clamp10(P(0) * -(x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2 - x2 * y2 - x2 * z2 - y2 * z2 + 1));
}
static double f_kummer_surface_v2(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    double r = -(x2 * x2 + y2 * y2 + z2 * z2 + P(1) * (x2 + y2 + z2) + P(2) * (x2 * y2 + x2 * z2 + y2 * z2) +
                 P(3) * a[0] * a[1] * a[2] - 1);
    return clamp10(P(0) * r);
}
static double f_lemniscate_of_gerono(double *a)
{
    double x2 = a[0] * a[0];
    return clamp10(P(0) * -(x2 * x2 - x2 + a[1] * a[1] + a[2] * a[2]));
}
static double f_lemniscate_of_gerono_2d(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1];
    rot2d(a, &x2, &y2, P(3), P(4), P(5));
    return clamp10(P(0) * -(y2 - P(2) * P(2) * P(1) * P(1) * x2 + P(2) * P(2) * x2 * x2));
}
static double mesh_wrap(double v, double w)
{
    double r = fmod(v, w * 2);
    if (r < 0) r += w * 2;
    return r;
}
static double f_mesh1(double *a)
{
    double th = PI_ / P(0), ph = PI_ / P(1), r, r2, t;
    r = fabs(mesh_wrap(a[0], P(0)) - P(0)) * P(2);
    r2 = (a[1] - cos(a[2] * ph) * P(3)) * P(4);
    t = -sqrt(r2 * r2 + r * r);
    r = fabs(mesh_wrap(a[0] - P(0), P(0)) - P(0)) * P(2);
    r2 = (a[1] + cos(a[2] * ph) * P(3)) * P(4);
    t = fmax(-sqrt(r2 * r2 + r * r), t);
    r = fabs(mesh_wrap(a[2], P(1)) - P(1)) * P(2);
    r2 = (a[1] + cos(a[0] * th) * P(3)) * P(4);
    t = fmax(-sqrt(r2 * r2 + r * r), t);
    r = fabs(mesh_wrap(a[2] - P(1), P(1)) - P(1)) * P(2);
    r2 = (a[1] - cos(a[0] * th) * P(3)) * P(4);
    return -fmax(-sqrt(r2 * r2 + r * r), t);
}
static double f_mitre(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return clamp10(P(0) * -(4 * x2 * (x2 + y2 + z2) - y2 * (1 - y2 - z2)));
}
static double f_nodal_cubic(double *a)
{
    double y = a[1], z = a[2];
    return clamp10(P(0) * -(y * y * y + z * z * z - 6 * y * z));
}
static double f_odd(double *a)
{
    double z = a[2], x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = z * z;
    double r = z2 * x2 - z2 * z2 - 2 * z * x2 + 2 * z2 * z + x2 - z2 -
               (x2 - z) * (x2 - z) - y2 * y2 - 2 * y2 * x2 - y2 * z2 + 2 * y2 * z + y2;
    return clamp10(P(0) * r);
}
static double f_ovals_of_cassini(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    double r2 = x2 + y2 + z2 + P(1) * P(1);
    return clamp10(P(0) * -(r2 * r2 - P(3) * P(1) * P(1) * (x2 + z2) - P(2) * P(2)));
}
static double f_paraboloid(double *a)
{
    return clamp10(P(0) * -(a[0] * a[0] - a[1] + a[2] * a[2]));
}
static double f_parabolic_torus(double *a)
{
    double z = a[2], x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = z * z, ph = P(1) * P(1), th = P(2) * P(2);
    double r = -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z - (ph + th) * x2 + y2 * y2 - 2 * y2 * z +
                 (ph - th) * y2 + z2 + (ph + th) * z + (ph - th) * (ph - th));
    return clamp10(P(0) * r);
}
static double f_ph(double *a) { return atan2(sqrt(a[0] * a[0] + a[2] * a[2]), a[1]); }
static double f_pillow(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return clamp10(P(0) * (x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2)));
}
static double f_piriform(double *a)
{
    double x2 = a[0] * a[0];
    return -clamp10(P(0) * -((x2 * x2 - x2 * a[0]) + a[1] * a[1] + a[2] * a[2]));
}
static double f_piriform_2d(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1];
    rot2d(a, &x2, &y2, P(4), P(5), P(6));
    double r = -(a[1] * a[1] - P(1) * P(3) * P(3) * x2 * a[0] - P(2) * P(3) * P(3) * x2 * x2);
    return clamp10(P(0) * r);
}
static double f_poly4(double *a)
{
    double y2 = a[1] * a[1];
    double t = P(0) + P(1) * a[1] + P(2) * y2 + P(3) * y2 * a[1] + P(4) * y2 * y2;
    if (t < -5.) t = -5.;
    return -t + sqrt(a[0] * a[0] + a[2] * a[2]);
}
static double f_polytubes(double *a)
{
    double y2 = a[1] * a[1];
    double r2 = P(1) + P(2) * a[1] + P(3) * y2 + P(4) * y2 * a[1] + P(5) * y2 * y2, r = -10000;
    for (int i = 0; i < (int)P(0); i++) {
        double x2 = a[0] - r2 * sin(2 * PI_ / P(0) * i), z2 = a[2] - r2 * cos(2 * PI_ / P(0) * i);
        r = fmax(r, -sqrt(x2 * x2 + z2 * z2));
    }
    return -r;
}
static double f_quantum(double *a)
{
    if (a[0] == 0 && a[2] == 0) a[0] = 1e-6;
    double r = sqrt(a[0] * a[0] + a[2] * a[2]);
    double th = cos(atan2(r, a[1]));
    r = sqrt(r * r + a[1] * a[1]) * 2.;
    double t = r * r * exp(-r * 0.33333333) * (3. * th * th - 1);
    return (t * t - 12.0) * (-0.1);
}
static double f_quartic_paraboloid(double *a)
{
    double x2 = a[0] * a[0], z2 = a[2] * a[2];
    return clamp10(P(0) * -(x2 * x2 + z2 * z2 - a[1]));
}
static double f_quartic_saddle(double *a)
{
    double x2 = a[0] * a[0], z2 = a[2] * a[2];
    return clamp10(P(0) * -(x2 * x2 - z2 * z2 - a[1]));
}
static double f_quartic_cylinder(double *a)
{
    double x2 = a[0] * a[0], z2 = a[2] * a[2];
    double r = -((x2 + z2) * a[1] * a[1] + P(2) * P(2) * (x2 + z2) - P(2) * P(2) * P(1) * P(1));
    return clamp10(P(0) * r);
}
static double f_r(double *a) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
static double f_ridge(double *a)
{
    V3 p = v3(a[0], a[1], a[2]);
    int g = ngen_of(P(5)), octaves = (int)P(1);
    double lambda = P(0), l = lambda, omega = P(2), o = omega, off = P(3), ridge = P(4), tot = 1.0;
    double rscale = 1.0 / fmax(ridge, 1.0 - ridge), scale = 1.0 / fmax(off, 1.0 - off);
    double resid = P(1) - (double)octaves;
    double v = fabs(noise_at(p, g) - ridge) * rscale, value = v - off;
    for (int i = 2; i <= octaves; i++) {
        v = fabs(noise_at(v3_scale(p, l), g) - ridge) * rscale;
        value += o * (v - off);
        tot += o;
        l *= lambda;
        o *= omega;
    }
    if (resid != 0.0) {
        v = fabs(noise_at(v3_scale(p, l), g) - ridge) * rscale;
        value += o * (v - off) * resid;
        tot += o * resid;
    }
    return value * scale / tot;
}
static double f_ridged_mf(double *a)
{
    /* P(0) H, P(1) lacunarity, P(2) octaves, P(3) offset, P(4) gain, P(5) noise generator;
     * octave weights freq^-H as POV precomputes them */
    V3 v = v3(a[0], a[1], a[2]);
    int g = ngen_of(P(5));
    double signal = noise_at(v, g) * 2.0 - 1.0;
    if (signal < 0.0) signal = -signal;
    signal = P(3) - signal;
    signal *= signal;
    double result = signal, freq = 1.0;
    for (int i = 1; i < P(2); i++) {
        freq *= P(1);
        v = v3_scale(v, P(1));
        double weight = signal * P(4);
        if (weight > 1.0) weight = 1.0;
        if (weight < 0.0) weight = 0.0;
        signal = noise_at(v, g) * 2.0 - 1.0;
        if (signal < 0.0) signal = -signal;
        signal = P(3) - signal;
        signal *= signal;
        signal *= weight;
        result += signal * pow(freq, -P(0));
    }
    return result;
}
static double f_rounded_box(double *a)
{
    double e[3];
    for (int i = 0; i < 3; i++) {
        double hi = P(i + 1) - P(0), lo = P(0) - P(i + 1);
        double over = a[i] < hi ? 0 : a[i] - hi;
        double under = a[i] > lo ? 0 : lo - a[i];
        e[i] = fmax(under, over);
    }
    return -P(0) + sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) - 1e-6;
}
static double f_sphere(double *a) { return -P(0) + sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
static double f_spikes(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    double r = exp(-(x2 + y2 + z2) * P(3)) * P(4) - exp(-(x2 * P(0) + y2 * P(0) + z2) * P(1)) -
               exp(-(x2 * P(0) + y2 + z2 * P(0)) * P(1)) - exp(-(x2 + y2 * P(0) + z2 * P(0)) * P(1));
    return -r * P(2);
}
static double f_spikes_2d(double *a)
{
    return -(P(0) * cos(P(1) * a[0]) * cos(P(2) * a[2]) * exp(-P(3) * (a[0] * a[0] + a[2] * a[2])) - a[1]);
}
static double f_spiral(double *a)
{
    double r = sqrt(a[0] * a[0] + a[2] * a[2]), r2;
    if (a[0] == 0 && a[2] == 0) a[0] = 0.000001;
    double th = atan2(a[2], a[0]);
    r = r + P(0) * th / (2 * PI_);
    r2 = fmod(r, P(0)) - P(0) * 0.5;
    if (P(5) == 1) {
        r2 = sqrt(r2 * r2 + a[1] * a[1]);
    } else if (P(5) != 0) {
        double t = 2 / P(5);
        r2 = pow(pow(fabs(r2), t) + pow(fabs(a[1]), t), 1. / t);
    } else {
        r2 = fmax(fabs(r2), fabs(a[1]));
    }
    r = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return -fmin(P(2) - r, P(1) - fmin(r2, r));
}
static double f_steiners_roman(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    return clamp10(P(0) * -(x2 * y2 + x2 * z2 + y2 * z2 + a[0] * a[1] * a[2]));
}
static double f_strophoid(double *a)
{
    double x2 = a[0] * a[0], r2 = P(3) * P(3);
    double r = -((P(2) - a[0]) * (a[1] * a[1] + a[2] * a[2]) - r2 * P(1) * x2 - r2 * x2 * a[0]);
    return clamp10(P(0) * r);
}
static double f_strophoid_2d(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1];
    rot2d(a, &x2, &y2, P(4), P(5), P(6));
    double r2 = P(3) * P(3);
    return clamp10(P(0) * -((P(2) - a[0]) * y2 - r2 * P(1) * x2 - r2 * x2 * a[0]));
}
static double f_superellipsoid(double *a)
{
    double p = 2 / P(0), n = 1 / P(1);
    return 1 - pow(pow(pow(fabs(a[0]), p) + pow(fabs(a[1]), p), P(0) * n) + pow(fabs(a[2]), 2 * n), P(1) * .5);
}
static double f_th(double *a) { return atan2(a[0], a[2]); }
static double f_torus(double *a)
{
    double d = sqrt(a[0] * a[0] + a[2] * a[2]) - P(0);
    return -P(1) + sqrt(d * d + a[1] * a[1]);
}
static double f_torus2(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], ph = P(1) * P(1), th = P(2) * P(2);
    double r = -(x2 * x2 + y2 * y2 + z2 * z2 + 2 * x2 * y2 + 2 * x2 * z2 + 2 * y2 * z2 - 2 * (ph + th) * x2 +
                 2 * (ph - th) * y2 - 2 * (ph + th) * z2 + (ph - th) * (ph - th));
    return clamp10(P(0) * r);
}
static double f_torus_gumdrop(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
    double r = -(4 * (x2 * x2 + (y2 + z2) * (y2 + z2)) + 17 * x2 * (y2 + z2) - 20 * (x2 + y2 + z2) + 17);
    return clamp10(P(0) * r);
}
static double f_umbrella(double *a)
{
    return clamp10(P(0) * -(a[0] * a[0] - a[1] * a[2] * a[2]));
}
static double f_witch_of_agnesi(double *a)
{
    return clamp10(P(0) * -(P(1) * (a[1] - 1) + (a[0] * a[0] + a[2] * a[2]) * a[1]));
}
static double f_witch_of_agnesi_2d(double *a)
{
    double x2 = a[0] * a[0], y2 = a[1] * a[1];
    rot2d(a, &x2, &y2, P(3), P(4), P(5));
    return clamp10(P(0) * -(P(1) * P(1) * a[1] + x2 * a[1] - P(2)));
}
static double f_noise_generator(double *a)
{
    return noise_at(v3(a[0], a[1], a[2]), ngen_of(P(0)));
}

typedef struct IntDef { const char *name; int nextra; IntFn fn; } IntDef;

static const IntDef defs[] = {
    {"f_algbr_cyl1", 5, f_algbr_cyl1}, {"f_algbr_cyl2", 5, f_algbr_cyl2},
    {"f_algbr_cyl3", 5, f_algbr_cyl3}, {"f_algbr_cyl4", 5, f_algbr_cyl4},
    {"f_bicorn", 2, f_bicorn}, {"f_bifolia", 2, f_bifolia}, {"f_blob", 5, f_blob},
    {"f_blob2", 4, f_blob2}, {"f_boy_surface", 2, f_boy_surface}, {"f_comma", 1, f_comma},
    {"f_cross_ellipsoids", 4, f_cross_ellipsoids}, {"f_crossed_trough", 1, f_crossed_trough},
    {"f_cubic_saddle", 1, f_cubic_saddle}, {"f_cushion", 1, f_cushion},
    {"f_devils_curve", 1, f_devils_curve}, {"f_devils_curve_2d", 6, f_devils_curve_2d},
    {"f_dupin_cyclid", 6, f_dupin_cyclid}, {"f_ellipsoid", 3, f_ellipsoid},
    {"f_enneper", 1, f_enneper}, {"f_flange_cover", 4, f_flange_cover},
    {"f_folium_surface", 3, f_folium_surface}, {"f_folium_surface_2d", 6, f_folium_surface_2d},
    {"f_glob", 1, f_glob}, {"f_heart", 1, f_heart}, {"f_helical_torus", 10, f_helical_torus},
    {"f_helix1", 7, f_helix1}, {"f_helix2", 7, f_helix2}, {"f_hex_x", 1, f_hex_x},
    {"f_hex_y", 1, f_hex_y}, {"f_hetero_mf", 6, f_hetero_mf},
    {"f_hunt_surface", 1, f_hunt_surface}, {"f_hyperbolic_torus", 3, f_hyperbolic_torus},
    {"f_isect_ellipsoids", 4, f_isect_ellipsoids},
    {"f_kampyle_of_eudoxus", 3, f_kampyle_of_eudoxus},
    {"f_kampyle_of_eudoxus_2d", 6, f_kampyle_of_eudoxus_2d},
    {"f_klein_bottle", 1, f_klein_bottle}, {"f_kummer_surface_v1", 1, f_kummer_surface_v1},
    {"f_kummer_surface_v2", 4, f_kummer_surface_v2},
    {"f_lemniscate_of_gerono", 1, f_lemniscate_of_gerono},
    {"f_lemniscate_of_gerono_2d", 6, f_lemniscate_of_gerono_2d}, {"f_mesh1", 5, f_mesh1},
    {"f_mitre", 1, f_mitre}, {"f_nodal_cubic", 1, f_nodal_cubic}, {"f_odd", 1, f_odd},
    {"f_ovals_of_cassini", 4, f_ovals_of_cassini}, {"f_paraboloid", 1, f_paraboloid},
    {"f_parabolic_torus", 3, f_parabolic_torus}, {"f_ph", 0, f_ph}, {"f_pillow", 1, f_pillow},
    {"f_piriform", 1, f_piriform}, {"f_piriform_2d", 7, f_piriform_2d},
    {"f_poly4", 5, f_poly4}, {"f_polytubes", 6, f_polytubes}, {"f_quantum", 1, f_quantum},
    {"f_quartic_paraboloid", 1, f_quartic_paraboloid},
    {"f_quartic_saddle", 1, f_quartic_saddle}, {"f_quartic_cylinder", 3, f_quartic_cylinder},
    {"f_r", 0, f_r}, {"f_ridge", 6, f_ridge}, {"f_ridged_mf", 6, f_ridged_mf},
    {"f_rounded_box", 4, f_rounded_box}, {"f_sphere", 1, f_sphere}, {"f_spikes", 5, f_spikes},
    {"f_spikes_2d", 4, f_spikes_2d}, {"f_spiral", 6, f_spiral},
    {"f_steiners_roman", 1, f_steiners_roman}, {"f_strophoid", 4, f_strophoid},
    {"f_strophoid_2d", 7, f_strophoid_2d}, {"f_superellipsoid", 2, f_superellipsoid},
    {"f_th", 0, f_th}, {"f_torus", 2, f_torus}, {"f_torus2", 3, f_torus2},
    {"f_torus_gumdrop", 1, f_torus_gumdrop}, {"f_umbrella", 1, f_umbrella},
    {"f_witch_of_agnesi", 2, f_witch_of_agnesi},
    {"f_witch_of_agnesi_2d", 6, f_witch_of_agnesi_2d},
    {"f_noise3d", 0, NULL},              /* 76: the scene's noise generator (below) */
    {"f_pattern", 0, NULL},              /* 77: POV's internal pattern hook, not a user function */
    {"f_noise_generator", 1, f_noise_generator},
};

#define NDEFS ((int)(sizeof defs / sizeof *defs))

int rt_fn_internal_nparams(int n) { return n >= 0 && n < NDEFS ? defs[n].nextra + 3 : -1; }
const char *rt_fn_internal_name(int n) { return n >= 0 && n < NDEFS ? defs[n].name : NULL; }
int rt_fn_internal_known(int n) { return n >= 0 && n < NDEFS && (defs[n].fn || n == 76); }

double rt_fn_internal_eval(int n, const double *args, const int *noise_generator)
{
    if (n == 76) {
        int g = noise_generator && *noise_generator ? *noise_generator : RT_NOISE_RANGE_CORRECTED;
        return rt_noise(v3(args[0], args[1], args[2]), g);
    }
    if (!rt_fn_internal_known(n)) return 0.0;
    double a[RT_FN_MAX_PARAMS];
    int np = defs[n].nextra + 3;
    memcpy(a, args, sizeof *a * (size_t)np);
    return defs[n].fn(a);
}
