/* noise.c — POV-Ray 3.7-compatible lattice noise (generators 1-3), DNoise, turbulence, hash tables. */
#include "render/noise.h"

#include <math.h>
#include <stdint.h>
#include <threads.h>

/* The 267 lattice coefficients POV-Ray's noise uses (its RTable, even slots). */
static const double nz_coef[267] = {
    -1, 0.604974, -0.937102, 0.414115, 0.576226, -0.0161593,
    0.432334, 0.103685, 0.590539, 0.0286412, 0.46981, -0.84622,
    -0.0734112, -0.304097, -0.40206, -0.210132, -0.919127, 0.652033,
    -0.83151, -0.183948, -0.671107, 0.852476, 0.043595, -0.404532,
    0.75494, -0.335653, 0.618433, 0.605707, 0.708583, -0.477195,
    0.899474, 0.490623, 0.221729, -0.400381, -0.853727, -0.932586,
    0.659113, 0.961303, 0.325948, -0.750851, 0.842466, 0.734401,
    -0.649866, 0.394491, -0.466056, -0.434073, 0.109026, 0.0847028,
    -0.738857, 0.241505, 0.16228, -0.71426, -0.883665, -0.150408,
    -0.90396, -0.686549, -0.785214, 0.488548, 0.0246433, 0.142473,
    -0.602136, 0.375845, -0.00779736, 0.498955, -0.268147, 0.856382,
    -0.386007, -0.596094, -0.867735, -0.570977, -0.914366, 0.28896,
    0.672206, -0.233783, 0.94815, 0.895262, 0.343252, -0.173388,
    -0.767971, -0.314748, 0.824308, -0.342092, 0.721431, -0.24004,
    -0.63653, 0.553277, 0.376272, 0.158984, -0.452659, 0.396323,
    -0.420676, -0.454154, 0.122179, 0.295857, 0.0664225, -0.202075,
    -0.724788, 0.453513, 0.224567, -0.908812, 0.176349, -0.320516,
    -0.697139, 0.742702, -0.900786, 0.471489, -0.133532, 0.119127,
    -0.889769, -0.23183, -0.669673, -0.046891, -0.803433, -0.966735,
    0.475578, -0.652644, 0.0112459, -0.730007, 0.128283, 0.145647,
    -0.619318, 0.272023, 0.392966, 0.646418, -0.0207675, -0.315908,
    0.480797, 0.535668, -0.250172, -0.83093, -0.653773, -0.443809,
    0.119982, -0.897642, 0.89453, 0.165789, 0.633875, -0.886839,
    0.930877, -0.537194, 0.587732, 0.722011, -0.209461, -0.0424659,
    -0.814267, -0.919432, 0.280262, -0.66302, -0.558099, -0.537469,
    -0.598779, 0.929656, -0.170794, -0.537163, 0.312581, 0.959442,
    0.722652, 0.499931, 0.175616, -0.534874, -0.685115, 0.444999,
    0.17171, 0.108202, -0.768704, -0.463828, 0.254231, 0.546014,
    0.869474, 0.875212, -0.944427, 0.130724, -0.110185, 0.312184,
    -0.33138, -0.629206, 0.0606546, 0.722866, -0.0979477, 0.821561,
    0.0931258, -0.972808, 0.0318151, -0.867033, -0.387228, 0.280995,
    -0.218189, -0.539178, -0.427359, -0.602075, 0.311971, 0.277974,
    0.773159, 0.592493, -0.0331884, -0.630854, -0.269947, 0.339132,
    0.581079, 0.209461, -0.317433, -0.284993, 0.181323, 0.341634,
    0.804959, -0.229572, -0.758907, -0.336721, 0.605463, -0.991272,
    -0.0188754, -0.300191, 0.368307, -0.176135, -0.3832, -0.749569,
    0.62356, -0.573938, 0.278309, -0.971313, 0.839994, -0.830686,
    0.439078, 0.66128, 0.694514, 0.0565042, 0.54342, -0.438804,
    -0.0228428, -0.687068, 0.857267, 0.301991, -0.494255, -0.941039,
    0.775509, 0.410575, -0.362081, -0.671534, -0.348379, 0.932433,
    0.886442, 0.868681, -0.225666, -0.062211, -0.0976425, -0.641444,
    -0.848112, 0.724697, 0.473503, 0.998749, 0.174701, 0.559625,
    -0.029099, -0.337392, -0.958129, -0.659785, 0.236042, -0.246937,
    0.659449, -0.027512, 0.821897, -0.226215, 0.0181735, 0.500481,
    -0.420127, -0.427878, 0.566186
};

#define NZ_LATTICE_OFFSET 10000     /* POV's NOISE_MINX: shifts the lattice before masking */
#define NZ_PERLIN_N 2048            /* gradient count of the Perlin generator */
#define NZ_PERLIN_ROLL 10000000.023157213
#define NZ_PATTERN_RANDS 32768

typedef struct NzTables {
    unsigned short hash[8192];
    int perm[2 * (NZ_PERLIN_N + 1)];
    V3 grad[2 * (NZ_PERLIN_N + 1)];
    double prand[NZ_PATTERN_RANDS];
} NzTables;

/* Written exactly once (call_once), read-only afterwards. */
static NzTables nz_tab;
static once_flag nz_once = ONCE_FLAG_INIT;

/* POV's portable LCG: state*1812433253+12345 (mod 2^32), 15 bits taken from bit 16. */
static unsigned nz_lcg(uint32_t *s)
{
    *s = *s * 1812433253u + 12345u;
    return (*s >> 16) & 0x7FFFu;
}

/* MT19937 (the standard Mersenne twister, default seed 5489) for the pattern random table. */
static void nz_fill_prand(double *out, int n)
{
    uint32_t mt[624];
    int idx = 624;
    mt[0] = 5489u;
    for (int i = 1; i < 624; i++)
        mt[i] = 1812433253u * (mt[i - 1] ^ (mt[i - 1] >> 30)) + (uint32_t)i;
    for (int k = 0; k < n; k++) {
        if (idx >= 624) {
            for (int i = 0; i < 624; i++) {
                uint32_t y = (mt[i] & 0x80000000u) | (mt[(i + 1) % 624] & 0x7fffffffu);
                mt[i] = mt[(i + 397) % 624] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
            }
            idx = 0;
        }
        uint32_t y = mt[idx++];
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c5680u;
        y ^= (y << 15) & 0xefc60000u;
        y ^= y >> 18;
        out[k] = (double)y / 4294967296.0;
    }
}

static void nz_build(void)
{
    NzTables *t = &nz_tab;
    uint32_t s = 0;
    for (int i = 0; i < 4096; i++)
        t->hash[i] = (unsigned short)i;
    for (int i = 4095; i >= 0; i--) {
        unsigned j = nz_lcg(&s) % 4096u;
        unsigned short tmp = t->hash[i];
        t->hash[i] = t->hash[j];
        t->hash[j] = tmp;
    }
    for (int i = 0; i < 4096; i++)
        t->hash[4096 + i] = t->hash[i];

    /* Perlin generator: random unit gradients, then a partial permutation. */
    s = 1;
    for (int i = 0; i < NZ_PERLIN_N; i++) {
        double v[3], len2;
        do {
            for (int j = 0; j < 3; j++)
                v[j] = (double)((int)(nz_lcg(&s) % (NZ_PERLIN_N << 1)) - NZ_PERLIN_N) / (double)NZ_PERLIN_N;
            len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        } while (len2 > 1.0 || len2 < 1.0e-5);
        double l = sqrt(len2);
        t->grad[i] = v3(v[0] / l, v[1] / l, v[2] / l);
    }
    for (int i = 0; i < NZ_PERLIN_N; i++)
        t->perm[i] = i;
    t->perm[NZ_PERLIN_N] = 0;
    for (int i = NZ_PERLIN_N; i > 0; i -= 2) {
        int k = t->perm[i];
        int j = (int)(nz_lcg(&s) % NZ_PERLIN_N);
        t->perm[i] = t->perm[j];
        t->perm[j] = k;
    }
    for (int i = 0; i < NZ_PERLIN_N + 2; i++) {
        t->perm[NZ_PERLIN_N + i] = t->perm[i];
        t->grad[NZ_PERLIN_N + i] = t->grad[i];
    }
    nz_fill_prand(t->prand, NZ_PATTERN_RANDS);
}

void rt_noise_init(void) { call_once(&nz_once, nz_build); }

void rt_turb_default(RtTurb *t)
{
    t->turbulence = v3(0, 0, 0);
    t->octaves = 6;
    t->omega = 0.5;
    t->lambda = 2.0;
}

int rt_hash3d(int a, int b, int c)
{
    rt_noise_init();
    const unsigned short *h = nz_tab.hash;
    return h[h[h[a & 0xFFF] ^ (b & 0xFFF)] ^ (c & 0xFFF)];
}

double rt_pattern_rand(size_t index)
{
    rt_noise_init();
    return nz_tab.prand[index % NZ_PATTERN_RANDS];
}

/* ---- lattice noise (generators 1 and 2) ------------------------------------------------ */

/* One lattice axis: the cell index (12 bits after the offset) and the fraction in it. */
static void nz_axis(double v, int *cell, double *frac)
{
    int whole = v >= 0 ? (int)v : (int)(v - (1 - RT_PAT_EPSILON));
    *cell = (whole + NZ_LATTICE_OFFSET) & 0xFFF;
    *frac = v - whole;
}

typedef struct NzCell {
    int ix, iy, iz;
    double fx, fy, fz;          /* fractions (distance from the low corner) */
    double sx, sy, sz;          /* smoothed fractions */
    int h00, h10, h01, h11;     /* 2-D hashes of the four (x,y) columns */
} NzCell;

static void nz_cell(V3 p, NzCell *c)
{
    const unsigned short *h = nz_tab.hash;
    nz_axis(p.x, &c->ix, &c->fx);
    nz_axis(p.y, &c->iy, &c->fy);
    nz_axis(p.z, &c->iz, &c->fz);
    c->sx = c->fx * c->fx * (3.0 - 2.0 * c->fx);
    c->sy = c->fy * c->fy * (3.0 - 2.0 * c->fy);
    c->sz = c->fz * c->fz * (3.0 - 2.0 * c->fz);
    c->h00 = h[h[c->ix] ^ c->iy];
    c->h10 = h[h[c->ix + 1] ^ c->iy];
    c->h01 = h[h[c->ix] ^ (c->iy + 1)];
    c->h11 = h[h[c->ix + 1] ^ (c->iy + 1)];
}

/* Coefficient index (into nz_coef) of one lattice corner. */
static int nz_corner(int col_hash, int iz) { return nz_tab.hash[col_hash ^ iz] & 0xFF; }

/* Linear function of the corner: 0.5*c[k] + c[k+1]*dx + c[k+2]*dy + c[k+3]*dz. */
static double nz_lin(int k, double dx, double dy, double dz)
{
    return (nz_coef[k] * 0.5) + nz_coef[k + 1] * dx + nz_coef[k + 2] * dy + nz_coef[k + 3] * dz;
}

static double nz_lattice(V3 p)
{
    NzCell c;
    nz_cell(p, &c);
    double tx = 1 - c.sx, ty = 1 - c.sy, tz = 1 - c.sz;
    double w00 = tx * ty, w10 = c.sx * ty, w01 = tx * c.sy, w11 = c.sx * c.sy;
    double gx = c.fx - 1, gy = c.fy - 1, gz = c.fz - 1;
    double sum;
    sum  = (w00 * tz) * nz_lin(nz_corner(c.h00, c.iz), c.fx, c.fy, c.fz);
    sum += (w10 * tz) * nz_lin(nz_corner(c.h10, c.iz), gx, c.fy, c.fz);
    sum += (w01 * tz) * nz_lin(nz_corner(c.h01, c.iz), c.fx, gy, c.fz);
    sum += (w11 * tz) * nz_lin(nz_corner(c.h11, c.iz), gx, gy, c.fz);
    sum += (w00 * c.sz) * nz_lin(nz_corner(c.h00, c.iz + 1), c.fx, c.fy, gz);
    sum += (w10 * c.sz) * nz_lin(nz_corner(c.h10, c.iz + 1), gx, c.fy, gz);
    sum += (w01 * c.sz) * nz_lin(nz_corner(c.h01, c.iz + 1), c.fx, gy, gz);
    sum += (w11 * c.sz) * nz_lin(nz_corner(c.h11, c.iz + 1), gx, gy, gz);
    return sum;
}

/* ---- Perlin gradient noise (generator 3) ---------------------------------------------- */

static void nz_perlin_axis(double v, int *b0, int *b1, double *r0, double *r1)
{
    double t = v + NZ_PERLIN_ROLL;
    int it = (int)floor(t);
    *b0 = it & (NZ_PERLIN_N - 1);
    *b1 = (*b0 + 1) & (NZ_PERLIN_N - 1);
    *r0 = t - it;
    *r1 = *r0 - 1.0;
}

static double nz_lerp(double t, double a, double b) { return a + t * (b - a); }

static double nz_gdot(int i, double x, double y, double z)
{
    const V3 *g = &nz_tab.grad[i];
    return x * g->x + y * g->y + z * g->z;
}

static double nz_perlin(V3 p)
{
    int bx0, bx1, by0, by1, bz0, bz1;
    double rx0, rx1, ry0, ry1, rz0, rz1;
    const int *pm = nz_tab.perm;
    nz_perlin_axis(p.x, &bx0, &bx1, &rx0, &rx1);
    nz_perlin_axis(p.y, &by0, &by1, &ry0, &ry1);
    nz_perlin_axis(p.z, &bz0, &bz1, &rz0, &rz1);
    int i = pm[bx0], j = pm[bx1];
    int b00 = pm[i + by0], b10 = pm[j + by0], b01 = pm[i + by1], b11 = pm[j + by1];
    double sx = rx0 * rx0 * (3.0 - 2.0 * rx0);
    double sy = ry0 * ry0 * (3.0 - 2.0 * ry0);
    double sz = rz0 * rz0 * (3.0 - 2.0 * rz0);
    double a = nz_lerp(sx, nz_gdot(b00 + bz0, rx0, ry0, rz0), nz_gdot(b10 + bz0, rx1, ry0, rz0));
    double b = nz_lerp(sx, nz_gdot(b01 + bz0, rx0, ry1, rz0), nz_gdot(b11 + bz0, rx1, ry1, rz0));
    double c = nz_lerp(sy, a, b);
    a = nz_lerp(sx, nz_gdot(b00 + bz1, rx0, ry0, rz1), nz_gdot(b10 + bz1, rx1, ry0, rz1));
    b = nz_lerp(sx, nz_gdot(b01 + bz1, rx0, ry1, rz1), nz_gdot(b11 + bz1, rx1, ry1, rz1));
    double d = nz_lerp(sy, a, b);
    return nz_lerp(sz, c, d);
}

static double nz_clamp01(double v) { return v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v; }

double rt_noise(V3 p, int gen)
{
    rt_noise_init();
    if (gen == RT_NOISE_PERLIN)
        return nz_clamp01(0.5 * (1.59 * nz_perlin(p) + 0.985));
    double sum = nz_lattice(p);
    if (gen == RT_NOISE_ORIGINAL)
        return nz_clamp01(sum + 0.5);
    /* range-corrected generator (POV 3.5+ default) */
    sum += 1.05242;
    sum *= 0.48985582;
    return nz_clamp01(sum);
}

V3 rt_dnoise(V3 p)
{
    rt_noise_init();
    NzCell c;
    nz_cell(p, &c);
    double tx = 1 - c.sx, ty = 1 - c.sy, tz = 1 - c.sz;
    double w00 = tx * ty, w10 = c.sx * ty, w01 = tx * c.sy, w11 = c.sx * c.sy;
    double gx = c.fx - 1, gy = c.fy - 1, gz = c.fz - 1;
    /* The three components use coefficient runs 4 apart, in POV's corner order. */
    struct { int h, dz; double w, dx, dy, ddz; } corner[8] = {
        { c.h00, 0, w00 * tz, c.fx, c.fy, c.fz }, { c.h10, 0, w10 * tz, gx, c.fy, c.fz },
        { c.h11, 0, w11 * tz, gx, gy, c.fz },     { c.h01, 0, w01 * tz, c.fx, gy, c.fz },
        { c.h01, 1, w01 * c.sz, c.fx, gy, gz },   { c.h11, 1, w11 * c.sz, gx, gy, gz },
        { c.h10, 1, w10 * c.sz, gx, c.fy, gz },   { c.h00, 1, w00 * c.sz, c.fx, c.fy, gz },
    };
    double r[3] = { 0, 0, 0 };
    for (int n = 0; n < 8; n++) {
        int k = nz_corner(corner[n].h, c.iz + corner[n].dz);
        for (int a = 0; a < 3; a++) {
            double v = corner[n].w * nz_lin(k + 4 * a, corner[n].dx, corner[n].dy, corner[n].ddz);
            r[a] = n == 0 ? v : r[a] + v;
        }
    }
    return v3(r[0], r[1], r[2]);
}

/* POV treats generators 0/1 alike in turbulence sums; 2 and 3 are stretched and clipped. */
static double nz_turb_term(V3 p, int gen, int clip)
{
    if (gen == RT_NOISE_DEFAULT || gen == RT_NOISE_ORIGINAL)
        return rt_noise(p, gen);
    double v = 2.0 * rt_noise(p, gen) - 0.5;
    return clip ? nz_clamp01(v) : v;
}

double rt_turbulence(V3 p, const RtTurb *t, int gen)
{
    double value = nz_turb_term(p, gen, 1);
    double l = t->lambda, o = t->omega;
    for (int i = 2; i <= t->octaves; i++) {
        value += o * nz_turb_term(v3_scale(p, l), gen, 0);
        if (i < t->octaves) {
            l *= t->lambda;
            o *= t->omega;
        }
    }
    return value;
}

V3 rt_dturbulence(V3 p, const RtTurb *t)
{
    V3 r = rt_dnoise(p);
    double l = t->lambda, o = t->omega;
    for (int i = 2; i <= t->octaves; i++) {
        V3 v = rt_dnoise(v3_scale(p, l));
        r = v3_add(r, v3_scale(v, o));
        if (i < t->octaves) {
            l *= t->lambda;
            o *= t->omega;
        }
    }
    return r;
}

double rt_cycloidal(double v)
{
    const double two_pi = 6.283185307179586476925286766559;
    if (v >= 0.0)
        return sin(((v - floor(v)) * 50000.0) / 50000.0 * two_pi);
    return 0.0 - sin(((0.0 - (v + floor(0.0 - v))) * 50000.0) / 50000.0 * two_pi);
}

double rt_triangle_wave(double v)
{
    double off = v >= 0.0 ? v - floor(v) : v + 1.0 + floor(fabs(v));
    return off >= 0.5 ? 2.0 * (1.0 - off) : 2.0 * off;
}

void rt_wave_sources(int n, V3 *src, double *freq)
{
    uint32_t s = (uint32_t)-560851967;
    for (int i = 0; i < n; i++) {
        src[i] = v3_norm(rt_dnoise(v3((double)i, 0.0, 0.0)));
        freq[i] = (double)nz_lcg(&s) * 0.000030518509476 + 0.01;
    }
}
