/* pat_tiling.c — POV-Ray 3.7's `tiling N` pattern (tilings of the x-z plane 1..24, Penrose 25..27): value per tile type with a bevel towards the edges. */
#include "render/pattern.h"

#include <math.h>

/* Conventions (POV-Ray 3.7, measured): a pattern with N tile types gives the inside of tile
 * type k the value k/N and its edge (the caulk) (k+1)/N; the bevel covers the range between.
 * The plane is folded onto a small fundamental region by translations and mirrors, then the
 * distances to the edges of the tile found there give the bevel. The folds below follow the
 * tilings' geometry; some thresholds (0.5000001 and the like) are POV-Ray's own and keep
 * the tile types apart at their edges. */

#define R2 1.4142135623730950488
#define R2H 0.70710678118654752440
#define R3 1.7320508075688772935
#define R3H 0.86602540378443864676

typedef struct TlP { double x, z; } TlP;

static double tl_max(double a, double b) { return a > b ? a : b; }
static double tl_min(double a, double b) { return a < b ? a : b; }
static double tl_clamp01(double v) { return tl_min(1.0, tl_max(0.0, v)); }
/* a reduced to [0, m) */
static double tl_wrap(double a, double m) { return a - m * floor(a / m); }
/* distance-from-centre bevel of a unit cell coordinate: 0 at the centre, 1 at the edge */
static double tl_tri(double a) { return 2.0 * fabs(a - 0.5); }
/* bevel of a coordinate running over a cell of width 2 centred at 0 (|a| in [0, 1]) */
static double tl_wide(double a) { return 2.0 * (tl_max(fabs(a), 0.5) - 0.5); }

/* 1: squares */
static double tl_square(TlP p)
{
    double x = fabs(p.x), z = fabs(p.z);
    return tl_max(tl_tri(x - floor(x)), tl_tri(z - floor(z)));
}

/* The fold of a point of the [0,1.5] x [0,sqrt3/2] cell of a hexagon lattice onto the part
 * of one hexagon near its centre; returns the hexagon's bevel. */
static double tl_hex_cell(double x, double z)
{
    if (R3 * x + z < R3H) {         /* the corner belongs to the neighbouring hexagon */
        x = 0.5 - x;
        z = R3H - z;
    }
    if (x > 1.0) x = 2.0 - x;
    double a = 1.0 - z / R3H;
    double b = 1.0 - (R3 * x + z - R3H) / R3;
    return tl_clamp01(tl_max(a, b));
}

/* 2: hexagons */
static double tl_hexagon(TlP p)
{
    double x = tl_wrap(p.x + 0.5, 3.0), z = tl_wrap(p.z, R3);
    if (z > R3H) z = R3 - z;
    if (x > 1.5) { x -= 1.5; z = R3H - z; }
    return tl_hex_cell(x, z);
}

/* The bevel of an equilateral triangle of side 1 in its fundamental region (x in [0,0.5]) */
static double tl_tri_bevel(double x, double z)
{
    return tl_max(1.0 - 2.0 * R3 * z, 1.0 - (R3 * x - z) * R3);
}

/* Folds [0,0.5] x [0,sqrt3/2] of a triangle strip onto one triangle; *flip toggles when the
 * point lies in the upside-down neighbour. at_zero_flips: whether x == 0 counts as such. */
static void tl_tri_fold(double *x, double *z, int *flip, int at_zero_flips)
{
    if (*x != 0.0) {
        if (*z / *x > R3) {
            *z = R3H - *z;
            *x = 0.5 - *x;
            *flip = !*flip;
        }
    } else {
        *z = R3H - *z;
        *x = 0.5;
        if (at_zero_flips) *flip = !*flip;
    }
}

/* 3: triangles (two orientations) */
static double tl_triangle(TlP p)
{
    int up = 0;
    double x = tl_wrap(p.x, 1.0), z = tl_wrap(p.z, R3);
    if (z > R3H) { z = R3 - z; up = !up; }
    if (x > 0.5) x = 1.0 - x;
    tl_tri_fold(&x, &z, &up, 0);
    return up / 2.0 + 0.5 * tl_tri_bevel(x, z);
}

/* The lozenge (60-degree rhombus) bevel from [0,1) x [0,sqrt3/2] after the first fold. */
static double tl_lozenge_core(double x, double z)
{
    if (2.0 * z > R3H) { z = R3H - z; x = 1.5 - x; }
    if (x > 0.75) x -= 1.0;
    if (x != 0.0 && z / x > R3) { z = R3H - z; x = 0.5 - x; }
    double a = 1.0 - z * 4.0 * R3 / 3.0;
    double b = 1.0 - fabs(R3 * x - z) * R3 * 2.0 / 3.0;
    return tl_max(a, b);
}

/* 4: lozenges */
static double tl_lozenge(TlP p)
{
    double x = tl_wrap(p.x, 1.0), z = tl_wrap(p.z, R3);
    if (z > R3H) { z -= R3H; x += 0.5; }
    return tl_lozenge_core(x, z);
}

/* 5: rhombuses in three orientations (the "cubes" tiling) */
static double tl_rhombus(TlP p)
{
    int kind = 0;
    double x = tl_wrap(p.x + 0.5, 3.0), z = tl_wrap(p.z, R3);
    if (z > R3H) { z = R3 - z; kind = 2 - kind; }
    if (x > 1.5) { x -= 1.5; z = R3H - z; kind = 2 - kind; }
    if (x < 0.5) { x = 1.0 - x; kind = 2 - kind; }
    x -= 0.5;
    if (x == 0.0 || z / x > R3) {       /* the upright one: rotated onto the flat one */
        double rx = x / 2.0 + z * R3H;
        double rz = z / 2.0 - x * R3H;
        x = rx;
        z = rz;
        kind = 1;
    }
    return tl_clamp01(tl_lozenge_core(x, z) / 3.0 + kind / 3.0);
}

/* Rectangle tilings on a grid: each unit cell says how to move the point into the frame of
 * the rectangle (or square) covering it and which kind of tile that is. */
typedef struct TlCell { signed char dx, dz, kind; } TlCell;

/* bevel of a 2x1 domino lying along z (kind 1) or along x (kind 0), point already moved */
static double tl_domino(double x, double z, int along_z)
{
    if (along_z) return tl_max(tl_tri(x), tl_wide(z));
    return tl_max(tl_wide(x), tl_tri(z));
}

/* 6: dominoes in a 4x4 pinwheel-like arrangement */
static double tl_rectangle(TlP p)
{
    static const TlCell cells[16] = {
        {0, 1, 1}, {2, 0, 0}, {2, 0, 0}, {3, 0, 1},
        {0, 1, 1}, {1, 2, 1}, {3, 1, 0}, {3, 1, 0},
        {0, 2, 0}, {1, 2, 1}, {2, 3, 1}, {4, 2, 0},
        {1, 3, 0}, {1, 3, 0}, {2, 3, 1}, {3, 4, 1},
    };
    double x = tl_wrap(p.x, 4.0), z = tl_wrap(p.z, 4.0);
    int i = (int)x + 4 * (int)z;
    int k = 1;
    if (i >= 0 && i < 16) { x -= cells[i].dx; z -= cells[i].dz; k = cells[i].kind; }
    return fabs(tl_domino(x, z, k) / 2.0 + k / 2.0);
}

/* 7: octagons and squares */
static double tl_octa_square(TlP p)
{
    double m = R2 + 1.0;
    double x = fabs(tl_wrap(p.x, m) - (R2H + 0.5));
    double z = fabs(tl_wrap(p.z, m) - (R2H + 0.5));
    if (z > x) { double t = x; x = z; z = t; }
    if (x + z < R2H) return (x + z) / R2;     /* the square */
    double a = 1.0 - z, b = (R2 + R2H - (x + z)) / R2;
    return tl_max(0.500000000001, tl_max(a, b));
}

/* 8: rows of squares between rows of triangles */
static double tl_square_triangle(TlP p)
{
    int flip = 0;
    double x = tl_wrap(p.x, 1.0), z = tl_wrap(p.z, 2.0 + R3);
    if (z > R3H + 1.0) {
        z -= R3H + 1.0;
        x += x > 0.5 ? -0.5 : 0.5;
    }
    if (x > 0.5) x = 1.0 - x;
    z -= 1.0;
    if (z > 0.0) {
        tl_tri_fold(&x, &z, &flip, 1);
        return (flip + tl_tri_bevel(x, z)) / 3.0;
    }
    if (z < -0.5) z = -1.0 - z;
    if (x > 0.5) x = 1.0 - x;
    double a = tl_min(2.0 + 2.0 * R3 * fabs(x), 3.0);
    double b = tl_min(2.0 + 2.0 * R3 * fabs(z), 3.0);
    return (5.0000001 - tl_min(a, b)) / 3.0;
}

/* 9: hexagons with triangles between them (trihexagonal) */
static double tl_hexa_triangle(TlP p)
{
    int flip = 0;
    double x = tl_wrap(p.x + 0.5, 2.0), z = tl_wrap(p.z, 2.0 * R3);
    if (z > R3) { z -= R3; x += x < 1.0 ? 1.0 : -1.0; }
    if (z > R3H) { z = R3 - z; flip = !flip; }
    if (x > 1.0) x = 2.0 - x;
    if (R3 * x + z < R3H) {         /* triangle */
        double a = 1.0 - z * 2.0 * R3;
        double b = 1.0 + (R3 * x + z - R3H) * R3;
        return (flip + tl_max(a, b)) / 3.0;
    }
    double a = 2.0 + 2.0 * z * R3;
    double b = 2.0 + 2.0 * (R3 * x + z - R3H) * R3H;
    return tl_max(5.0 - tl_min(a, b), 2.0000001) / 3.0;
}

/* 10: squares, every other row shifted by half a square */
static double tl_square_offset(TlP p)
{
    double z = tl_wrap(p.z, 2.0), x = p.x;
    if (z > 1.0) { x += 0.5; z -= 1.0; }
    x -= floor(x);
    return tl_max(tl_tri(x), tl_tri(z));
}

/* Square surrounded by four 2x1 rectangles on a 3x3 grid (11, 12): kind 0 the square,
 * 1 rectangles along x, 2 rectangles along z; cells outside the table stay kind 2. */
static double tl_square_rect_grid(double x, double z)
{
    static const TlCell cells[9] = {
        {0, 1, 2}, {2, 0, 1}, {2, 0, 1},
        {0, 1, 2}, {1, 1, 0}, {2, 2, 2},
        {1, 2, 1}, {1, 2, 1}, {2, 2, 2},
    };
    int i = (int)x + 3 * (int)z, k = 2;
    if (i >= 0 && i < 9) { x -= cells[i].dx; z -= cells[i].dz; k = cells[i].kind; }
    double v;
    if (k == 1) v = tl_max(tl_wide(x), tl_tri(z));
    else if (k == 2) v = tl_max(tl_tri(x), tl_wide(z));
    else v = tl_max(tl_tri(x), tl_tri(z));
    return (v + k) / 3.0;
}

/* 11: a square with four rectangles turning around it */
static double tl_square_rectangle(TlP p)
{
    return tl_square_rect_grid(tl_wrap(p.x, 3.0), tl_wrap(p.z, 3.0));
}

/* 12: the same, mirrored in both directions every 3 units */
static double tl_rectangle_square(TlP p)
{
    return tl_square_rect_grid(fabs(tl_wrap(p.x, 6.0) - 3.0), fabs(tl_wrap(p.z, 6.0) - 3.0));
}

/* 13 and 14: squares with a smaller square inside, split into trapezoids. ntypes 3 or 5;
 * with 5 the trapezoids of each side have their own value (mir*: which side). */
static double tl_square_internal_n(TlP p, int five)
{
    double x = tl_wrap(p.x * R2, 4.0) - 2.0;
    double z = tl_wrap(p.z * R2, 4.0) - 2.0;
    int mx = x < 0 ? 1 : 0, mz = z < 0 ? 2 : 3;
    x = fabs(x);
    z = fabs(z);
    int cell = (int)x + 2 * (int)z;
    double a, b;
    switch (cell) {
    case 0: {
        double cx = tl_max(x - 0.5, 0.0) * 2.0, cz = tl_max(z - 0.5, 0.0) * 2.0;
        return five ? (4.000001 + tl_max(cx, cz)) / 5.0 : tl_max(cx, cz) / 3.0;
    }
    case 1:
        if (five) {
            a = fabs(1.5 - x) * 2.0;
            if (z > 0.5) a = tl_max(a, 1.0 - R2 * fabs(x - z));
            return (a + mx) / 5.0;
        }
        a = (2.0 + fabs(1.5 - x) * 2.0) / 3.0;
        if (z > 0.5) a = tl_max(a, (3.0 - R2 * fabs(x - z)) / 3.0);
        return a;
    case 2:
        if (five) {
            a = fabs(1.5 - z) * 2.0;
            if (x > 0.5) a = tl_max(a, 1.0 - R2 * fabs(x - z));
            return (a + mz) / 5.0;
        }
        a = (1.0 + fabs(1.5 - z) * 2.0) / 3.0;
        if (x > 0.5) a = tl_max(a, (2.0 - R2 * fabs(x - z)) / 3.0);
        return a;
    case 3:
        if (five) {
            if (x > z) return (tl_max(fabs(1.5 - x) * 2.0, 1.0 - R2 * fabs(z - x)) + mx) / 5.0;
            return (tl_max(fabs(1.5 - z) * 2.0, 1.0 - R2 * fabs(x - z)) + mz) / 5.0;
        }
        if (x > z) {
            a = (2.0 + fabs(1.5 - x) * 2.0) / 3.0;
            b = (3.0 - R2 * fabs(z - x)) / 3.0;
        } else {
            a = (1.0 + fabs(1.5 - z) * 2.0) / 3.0;
            b = (2.0 - R2 * fabs(x - z)) / 3.0;
        }
        return tl_max(a, b);
    default:
        return 0.0;
    }
}

/* 15: unit squares and 2x2 squares on a 5x5 grid (kind 0 small, 1 large) */
static double tl_square_double(TlP p)
{
    static const TlCell cells[25] = {
        {0, 0, 0}, {2, 0, 1}, {2, 0, 1}, {4, 1, 1}, {4, 1, 1},
        {1, 2, 1}, {1, 2, 1}, {2, 1, 0}, {4, 1, 1}, {4, 1, 1},
        {1, 2, 1}, {1, 2, 1}, {3, 3, 1}, {3, 3, 1}, {4, 2, 0},
        {0, 4, 1}, {1, 3, 0}, {3, 3, 1}, {3, 3, 1}, {5, 4, 1},
        {0, 4, 1}, {2, 5, 1}, {2, 5, 1}, {3, 4, 0}, {5, 4, 1},
    };
    double x = tl_wrap(p.x, 5.0), z = tl_wrap(p.z, 5.0);
    int i = (int)x + 5 * (int)z, k = 1;
    if (i >= 0 && i < 25) { x -= cells[i].dx; z -= cells[i].dz; k = cells[i].kind; }
    if (k) return fabs(tl_max(tl_wide(x), tl_wide(z)) / 2.0 + 0.50000001);
    return fabs(tl_max(tl_tri(x), tl_tri(z)) / 2.0);
}

/* 16 and 17: hexagons, squares and triangles (rhombitrihexagonal). With six types every
 * square and triangle orientation has its own value. */
static double tl_hexa_square_tri_n(TlP p, int six)
{
    int mx = 0, mz = 0, rot = 0;
    double x = tl_wrap(p.x + 0.5, 3.0 + R3);
    double z = tl_wrap(p.z, 2.0 * (1.0 + R3));
    if (x > R3H + 1.5) {
        x -= R3H + 1.5;
        z += z < R3 + 1.0 ? R3H + 0.5 : -(R3H + 0.5);
    }
    if (z > R3 + 1.0) z -= R3 + 1.0;
    if (z > 0.5 + R3H) { z = R3 + 1.0 - z; mz = !mz; }
    if (x > 1.0 + R3H) { x = R3 + 2.0 - x; mx = !mx; }
    if (R3 * x + z < R3H + 2.0 && x < 0.5 + R3H) {
        /* rotate the lower part by 60 degrees about the square's centre */
        double cx = x - (1.0 + R3H), cz = z - (0.5 + R3H);
        x = cx / 2.0 - cz * R3H + 1.0 + R3H;
        z = cz / 2.0 + cx * R3H + 0.5 + R3H;
        rot = !rot;
        if (z < 0) z = -z;
        if (x > 1.0 + R3H) {
            x = R3 + 2.0 - x;
            mx = !mx;
            mz = !mz;
        }
    }
    if (!(R3 * x + z < R3H + 2.0) && !(z < 0.5)) {     /* hexagon */
        double hz = fabs(z - 0.5), hx = fabs(x - R3H);
        double d = tl_min(2.0 * hz * R3, (R3 * hx + hz) * R3 - 1.5);
        if (six) return tl_max(6.0 - d, 5.000001) / 6.0;
        return tl_max(3.0 - d, 2.0000001) / 3.0;
    }
    if (z < 0.5) {
        if (x > R3H + 0.5) {        /* square */
            double sx = x - (R3H + 0.5), sz = z - 0.5;
            double v = tl_max(tl_max(1.0 + sz * 2.0 * R3, 0.0), tl_max(1.0 - sx * 2.0 * R3, 0.0));
            if (six) return (v + rot * (1.000001 + ((mx + mz) % 2))) / 6.0;
            return v / 3.0;
        }
        double tx = fabs(x - (R3H + 0.5));      /* triangle */
        double v = tl_max(2.0 - tx * 2.0 * R3, (R3 * z + tx) * R3 + 0.5);
        if (six) return (v + ((rot + mx) % 2 ? 2.0 : 3.0)) / 6.0;
        return v / 3.0;
    }
    return 0.0;
}

/* 18: pairs of dominoes (2x1) in alternating orientations */
static double tl_rectangle_pair(TlP p)
{
    static const TlCell cells[16] = {
        {0, 1, 1}, {1, 1, 1}, {3, 0, 0}, {3, 0, 0},
        {0, 1, 1}, {1, 1, 1}, {3, 1, 0}, {3, 1, 0},
        {1, 2, 0}, {1, 2, 0}, {2, 3, 1}, {3, 3, 1},
        {1, 3, 0}, {1, 3, 0}, {2, 3, 1}, {3, 3, 1},
    };
    double x = tl_wrap(p.x, 4.0), z = tl_wrap(p.z, 4.0);
    int i = (int)x + 4 * (int)z, k = 1;
    if (i >= 0 && i < 16) { x -= cells[i].dx; z -= cells[i].dz; k = cells[i].kind; }
    return fabs((tl_domino(x, z, k) + k) / 2.0);
}

/* 19 and 20: hexagons in a triangle lattice, rows shifted right (19) or left (20) */
static double tl_hexa_tri_hand(TlP p, int left)
{
    double x = p.x, z = p.z;
    int row = (int)(z / R3H);       /* C truncation, as the row shift is counted */
    row /= 3;
    if (z < 0) row -= 1;
    x += left ? -(row / 2.0) : row / 2.0;
    z = tl_wrap(z, 3.0 * R3H);
    x = tl_wrap(x + 7.0, 7.0);
    if (!left) {
        if (x > 4.5 && z > R3) { x -= 4.5; z -= R3H; }
        if (x > 5.0 && z < R3H) { x -= 5.0; z += R3; }
        if (x > 2.5 && z < R3) { x -= 2.5; z += R3H; }
    } else {
        if (x > 2.0 && z < R3H) { x -= 2.0; z += R3; }
        if (x > 4.5 && z < R3) { x -= 4.5; z += R3H; }
        if (x > 2.5 && z > R3) { x -= 2.5; z -= R3H; }
    }
    int flip = 0;
    int band = (int)(z / R3H);
    if (band == 2) {
        band = 1;
        z = 2.0 * R3 - z;
        flip = !flip;
    }
    if (!band || x > 2.0 || z + R3 * x < R3 || R3 * x - z > R3) {     /* triangle */
        x = tl_wrap(x, 1.0);
        z = tl_wrap(z, R3);
        if (z > R3H) { z = R3 - z; flip = !flip; }
        if (x > 0.5) x = 1.0 - x;
        tl_tri_fold(&x, &z, &flip, 1);
        return (flip + tl_tri_bevel(x, z)) / 3.0;
    }
    z -= R3H;                       /* hexagon */
    if (x > 1.0) x = 2.0 - x;
    double a = 2.0 + 2.0 * z * R3;
    double b = 2.0 + 2.0 * (R3 * x + z - R3H) * R3H;
    return tl_max(5.0 - tl_min(a, b), 2.000001) / 3.0;
}

/* 21: squares and triangles (snub square), six tile types */
static double tl_square_tri(TlP p)
{
    int odd = 0, type = 0, back = 0;
    double m = 1.0 + R3, h = 0.5 + R3H;
    double x = tl_wrap(p.x, m), z = tl_wrap(p.z, m);
    if (z > h) { z = m - z; odd = !odd; }
    if (x > h) { x = m - x; odd = !odd; back = 1; }
    int fx = 2.0 * x + (R3 - 1.0) * 2.0 * z / (R3 + 1.0) > R3;
    int fz = 2.0 * z * R3 + (R3 - 3.0) * 2.0 * x / (R3 + 1.0) > R3;
    double t;
    switch (fx + 2 * fz) {
    case 0:
        type = 2 * back;
        break;
    case 1:
        type = back ? 1 + 2 * odd : 3 - 2 * odd;
        t = x;
        x = z;
        z = h - t;
        break;
    case 2:
        type = back ? 3 - 2 * odd : 1 + 2 * odd;
        t = z;
        z = x;
        x = h - t;
        break;
    default:
        type = back ? 0 : 2;
        x = h - x;
        z = h - z;
        break;
    }
    if (x == 0.0) z = 0.0;
    double s = z * 2.0 * R3 - R3 + x * 2.0;
    if (s < 0) {                    /* triangle */
        double d = tl_min(-1.5 / R3 * s, 2.0 * x * R3);
        return (type + 1.0 - d) / 6.0;
    }
    s = tl_min(s * 1.5 / R3, 1.0);  /* square */
    if (odd) return tl_min(tl_max((6.0 - s) / 6.0, 5.000001 / 6.0), 1.0);
    return tl_max(tl_min((5.0 - s) / 6.0, 5.0 / 6.0), 4.000001 / 6.0);
}

/* 22: dodecagons and triangles */
static double tl_dodeca_tri(TlP p)
{
    int flip = 0;
    double x = tl_wrap(p.x, 2.0 + R3), z = tl_wrap(p.z, 3.0 + 2.0 * R3);
    if (z > R3 + 1.5) {
        z -= R3 + 1.5;
        x += (x < 1.0 + R3H ? 1.0 : -1.0) * (1.0 + R3H);
    }
    if (x > 1.0 + R3H) x = 2.0 + R3 - x;
    if (z > 1.0 + R3H) { z = 2.0 + R3 - z; flip = !flip; }
    double d2 = x - R3H - 0.5 + z * R3;
    if (d2 < 0.0) {
        double ox = x, oz = z;
        x = (1.0 + R3) / 4.0 + 0.5 * ox - R3H * oz;
        z = (3.0 + R3) / 4.0 - R3H * ox - 0.5 * oz;
        d2 = -d2;
    }
    double d1 = z * 3.0, d3 = (z - R3H - 0.5 + x * R3) * R3, d4 = x * 3.0;
    d2 *= R3;
    if (d3 < 0.0) return (tl_max(d3, -1.0) + 1 + flip) / 3.0;
    double v = tl_min(tl_min(tl_min(d1, d2), tl_min(d3, d4)), 1.0);
    return (3.0000001 - v) / 3.0;
}

/* 23 and 24: dodecagons, hexagons and squares; with five types the squares of the two
 * orientations and ... differ (POV's dodeca_hex_5). */
static double tl_dodeca_hex_n(TlP p, int five)
{
    int mx = 0, mz = 0;
    double x = tl_wrap(p.x, 3.0 + R3), z = tl_wrap(p.z, 3.0 + 3.0 * R3);
    if (z > 1.5 * R3 + 1.5) {
        z -= 1.5 * R3 + 1.5;
        x += (x < 1.5 + R3H ? 1.0 : -1.0) * (1.5 + R3H);
    }
    if (x > 1.5 + R3H) { x = 3.0 + R3 - x; mx = !mx; }
    if (z > 1.0 + R3) { z = 2.0 + 2.0 * R3 - z; mz = !mz; }
    if (x - R3H - 1.5 + z * R3 < 0.0) {
        double ox = x, oz = z;
        x = (3.0 + R3) / 4.0 + 0.5 * ox - R3H * oz;
        z = (3.0 + 3.0 * R3) / 4.0 - R3H * ox - 0.5 * oz;
    }
    double d2 = x - R3H - 2.5 + z * R3;
    double d1 = z * 2.0 - R3;
    double d3 = z - 1.5 * R3 - 0.5 + x * R3;
    double d4 = (x - 0.5) * 2.0;
    double v;
    if (d2 >= 0.0 && d1 >= 0.0 && d3 >= 0.0 && d4 >= 0.0) {      /* dodecagon */
        v = tl_min(tl_min(tl_min(d1, d2), tl_min(d3, d4)), 1.0);
        v = (five ? 5.000001 : 3.000001) - v;
    } else {
        double d5 = 2.0 * z - 2.0 * R3 - 1.0;
        if (d5 >= 0) {
            v = 2.0 - tl_min(d5, -d4);
        } else {
            double d6 = R3 * x - z - R3H + 0.5, d7 = d6 - 2.0;
            int c = (d6 >= 0 ? 0 : 1) + (d7 >= 0.0 ? 2 : 0);
            if (c == 1) v = 1.0 - tl_min(tl_min(tl_min(-d6, -d3), -d5), 1.0);
            else if (c == 2) v = 1.0 - tl_min(tl_min(d7, -d1), 1.0);
            else {
                double s = tl_min(tl_min(d6, -d2), -d7);
                v = five ? (mz + mx) % 2 + 3.0 - s : 2.0 - s;
            }
        }
    }
    return v / (five ? 5.0 : 3.0);
}


/* 26 and 27: Penrose tilings, kites and darts (P2) or rhombs (P3), by recursive deflation of
 * half-tiles (triangles) down to the level where the point lies, the centre of the plane being
 * the centre of the five-fold star. Degrees as constants of the golden triangles. */
#define PN_PHI 1.6180339887498948482
#define PN_INVPHI 0.61803398874989484820
#define PN_SQRPHI 2.6180339887498948482
#define PN_INVSQRPHI 0.38196601125010515180
#define PN_S36 0.58778525229247312917
#define PN_C36 0.80901699437494742410
#define PN_S72 0.95105651629515357212
#define PN_C72 0.30901699437494742410
#define PN_S108 PN_S72
#define PN_C108 (-PN_C72)
#define PN_S144 PN_S36
#define PN_C144 (-PN_C36)
#define PN_TAN72 3.0776835371752534026
#define PN_TAN108 (-PN_TAN72)
#define PN_TAN144 (-0.72654252800536088590)
#define PN_COS18 PN_S72
#define PN_EPS 1e-6

static double tl_max3(double a, double b, double c) { return tl_max(a, tl_max(b, c)); }

static double pn_dart(double x, double z, int depth, int rhombs);

/* half kite: apex at the origin, axis along +x, long edge to <1, 0> */
static double pn_kite(double x, double z, int depth, int rhombs)
{
    z = fabs(z);
    if (depth > 0) {
        if (z < (x - PN_INVPHI) * PN_TAN144)
            return pn_dart(x * PN_PHI, z * PN_PHI, depth - 1, rhombs);
        x -= PN_C36;
        z -= PN_S36;
        return pn_kite((x * PN_C108 - z * PN_S108) * PN_PHI, (z * PN_C108 + x * PN_S108) * PN_PHI,
                       depth - 1, rhombs);
    }
    if (rhombs) {
        if (z < (x - PN_INVPHI) * PN_TAN72) {
            double a = fabs(PN_S72 * (x - PN_INVPHI) - PN_C72 * z) * 5.55;
            double b = fabs(PN_S108 * (x - 1) - PN_C108 * z) * 5.55;
            return tl_max3(1.0 - a / 2, 1.0 - b / 2, 0.5 + PN_EPS);
        }
        double a = fabs(z) * 5.55;
        double b = fabs(PN_S72 * (x - PN_INVPHI) - PN_C72 * z) * 5.55;
        return tl_min(tl_max3(0.5 - a / 2, 0.5 - b / 2, 0.0), 0.5 - PN_EPS);
    }
    double a = fabs(PN_S36 * x - PN_C36 * z) * 4.46;
    double b = fabs(PN_S108 * (x - 1) - PN_C108 * z) * 4.46;
    return tl_min(tl_max3(0.5 - a / 2, 0.5 - b / 2, 0.0), 0.5 - PN_EPS);
}

/* half dart */
static double pn_dart(double x, double z, int depth, int rhombs)
{
    z = fabs(z);
    if (depth > 0) {
        if (z < (x - PN_INVPHI) * PN_TAN108)
            return pn_kite((x * PN_C36 + z * PN_S36) * PN_PHI, (z * PN_C36 - x * PN_S36) * PN_PHI,
                           depth - 1, rhombs);
        x -= 1;
        return pn_dart((x * PN_C144 + z * PN_S144) * PN_PHI, (z * PN_C144 - x * PN_S144) * PN_PHI,
                       depth - 1, rhombs);
    }
    if (rhombs) {
        double a = fabs(PN_S36 * x - PN_C36 * z) * 5.55;
        double b = fabs(PN_S144 * (x - 1) - PN_C144 * z) * 5.55;
        return tl_min(tl_max3(0.5 - a / 2, 0.5 - b / 2, 0.0), 0.5 - PN_EPS);
    }
    double a = fabs(z) * 4.46;
    double b = fabs(PN_S144 * (x - 1) - PN_C144 * z) * 4.46;
    return tl_max3(1.0 - a / 2, 1.0 - b / 2, 0.5 + PN_EPS);
}

static double tl_penrose(TlP p, int rhombs, int sun)
{
    double x = p.x, z = p.z;
    double r = sqrt(x * x + z * z);
    if (r <= 1e-10)
        return 1.0;
    z = fabs(z);                            /* mirror and five-fold symmetry */
    if (x < r * PN_C36) {
        double s = x < r * PN_C108 ? PN_S144 : PN_S72;
        double c = x < r * PN_C108 ? PN_C144 : PN_C72;
        double rx = x * c + z * s, rz = z * c - x * s;
        x = rx;
        z = fabs(rz);
    }
    if (rhombs) {
        x *= PN_INVPHI;
        z *= PN_INVPHI;
    }
    double dist = fabs(PN_S108 * x - PN_C108 * z) / PN_COS18;
    int depth = dist > 1.0 ? (int)ceil(log(dist) / log(PN_SQRPHI)) : 0;   /* (0 for dist <= 1) */
    double k = pow(PN_INVSQRPHI, depth);
    x *= k;
    z *= k;
    if (depth % 2) {
        double rx = x * PN_C36 + z * PN_S36, rz = z * PN_C36 - x * PN_S36;
        x = rx;
        z = fabs(rz);
    }
    depth *= 2;
    if (sun) {
        depth += 1;
        x *= PN_INVPHI;
        z *= PN_INVPHI;
    }
    return pn_kite(x, z, depth, rhombs);
}

/* 25: Penrose P1 (pentagons, stars, boats and diamonds), the same way with its six prototiles
 * (three kinds of pentagon). */
#define PN_S18 0.30901699437494742410
#define PN_C18 PN_S72
#define PN_S162 PN_S18
#define PN_C162 (-PN_C18)
#define PN_TAN18 0.32491969623290632616
#define PN_TAN36 0.72654252800536088590
#define PN_TAN54 1.3763819204711735382
#define PN_TAN126 (-PN_TAN54)
#define PN_TAN162 (-PN_TAN18)

/* five-fold symmetry of a pentagon centred at the origin, one vertex on -x */
static void p1_sym(double *x, double *z)
{
    double r = sqrt(*x * *x + *z * *z);
    *z = fabs(*z);
    if (*x < r * PN_C36) {
        double s = *x < r * PN_C108 ? PN_S144 : PN_S72;
        double c = *x < r * PN_C108 ? PN_C144 : PN_C72;
        double rx = *x * c + *z * s, rz = *z * c - *x * s;
        *x = rx;
        *z = fabs(rz);
    }
}

static double p1_pdist(double x) { return fabs(x - 0.5 / PN_TAN36) * 5.55 * PN_INVPHI; }
static double p1_band(double lo, double hi, double v)
{
    return tl_min(tl_max(v, lo + (lo > 0 ? PN_EPS : 0)), hi - PN_EPS);
}

static double p1_pent1(double x, double z, int d);
static double p1_pent2(double x, double z, int d, int quad);
static double p1_pent3(double x, double z, int d, int wedge);
static double p1_star(double x, double z, int d);
static double p1_boat(double x, double z, int d, int wedge);
static double p1_diamond(double x, double z, int d, int side_a);

static double p1_pent1(double x, double z, int d)
{
    z = fabs(z);
    p1_sym(&x, &z);
    if (d > 0) {
        if (z < (x - 0.5 / PN_TAN36) * PN_TAN54 + 0.5)
            return p1_pent2((x - 0.5 / PN_TAN36 - PN_INVPHI * 0.5 * PN_C72 / PN_S36) * PN_PHI,
                            z * PN_PHI, d - 1, 0);
        return p1_star((x * PN_C36 + z * PN_S36) * PN_PHI, (z * PN_C36 - x * PN_S36) * PN_PHI, d - 1);
    }
    return p1_band(0.0, 1.0 / 6, 1.0 / 6 - p1_pdist(x) / 6);
}

static double p1_pent2(double x, double z, int d, int quad)
{
    z = fabs(z);
    if (d > 0) {
        if (quad) {
            double e = x - PN_INVSQRPHI * 0.5 / PN_S36;
            if (z < e * PN_TAN54)
                return p1_pent1((x - 0.5 / PN_S36) * PN_PHI, z * PN_PHI, d - 1);
            if (z < e * PN_TAN162)
                return p1_diamond(-x * PN_PHI, z * PN_PHI, d - 1, 1);
            return p1_pent2((x * PN_C108 - z * PN_S108 + PN_INVPHI * 0.5 / PN_S36) * PN_PHI,
                            (z * PN_C108 + x * PN_S108) * PN_PHI, d - 1, 1);
        }
        if (z < (x + 0.5 / PN_S36) * PN_TAN18)
            return p1_diamond((x + 0.5 / PN_S36 - PN_INVSQRPHI * 0.5 / PN_S36) * PN_PHI, z * PN_PHI,
                              d - 1, 0);
        return p1_pent3((-(x * PN_C36 + z * PN_S36) - PN_C72 * 0.5 / PN_S36) * PN_PHI,
                        ((z * PN_C36 - x * PN_S36) - PN_S72 * 0.5 / PN_S36) * PN_PHI, d - 1, 0);
    }
    p1_sym(&x, &z);
    return p1_band(1.0 / 6, 2.0 / 6, 2.0 / 6 - p1_pdist(x) / 6);
}

static double p1_pent3(double x, double z, int d, int wedge)
{
    z = fabs(z);
    if (d > 0) {
        double k = PN_INVSQRPHI * 0.5 * PN_C72 / PN_S36;
        if (wedge && x > k)
            return p1_pent2(-(x - k - PN_INVPHI * 0.5 / PN_TAN36) * PN_PHI, z * PN_PHI, d - 1, 1);
        if (!wedge && x < 0.5 * PN_C108 / PN_S36)
            return p1_pent2((x * PN_C144 + z * PN_S144 - 0.5 / PN_S36) * PN_PHI,
                            (z * PN_C144 - x * PN_S144) * PN_PHI, d - 1, 0);
        if (!wedge && z > (x - PN_INVSQRPHI * 0.5 / PN_S36) * PN_TAN126)
            return p1_pent3((-(x * PN_C36 - z * PN_S36) - PN_C72 * 0.5 / PN_S36) * PN_PHI,
                            ((z * PN_C36 + x * PN_S36) - PN_S72 * 0.5 / PN_S36) * PN_PHI, d - 1, 0);
        return p1_boat(x * PN_PHI, z * PN_PHI, d - 1, wedge);
    }
    p1_sym(&x, &z);
    return p1_band(2.0 / 6, 3.0 / 6, 3.0 / 6 - p1_pdist(x) / 6);
}

static double p1_spoke(double x, double z)
{
    return fabs(PN_S162 * (x - PN_PHI * 0.5 / PN_S36) - PN_C162 * z) * 5.55 * PN_INVPHI;
}

static double p1_star(double x, double z, int d)
{
    z = fabs(z);
    if (d > 0) {
        if (x < PN_INVPHI * 0.5 / PN_TAN36)
            return p1_pent1(x * PN_PHI, z * PN_PHI, d - 1);
        return p1_pent3(-(x - PN_INVPHI / PN_TAN36) * PN_PHI, z * PN_PHI, d - 1, 1);
    }
    return p1_band(3.0 / 6, 4.0 / 6, 4.0 / 6 - p1_spoke(x, z) / 6);
}

static double p1_boat(double x, double z, int d, int wedge)
{
    z = fabs(z);
    if (d > 0) {
        if (wedge && x > PN_PHI * 0.5 * PN_C108 / PN_S36)
            return p1_pent1(-x * PN_PHI, z * PN_PHI, d - 1);
        double rx = x, rz = z;
        if (!wedge) {
            rx = x * PN_C72 - z * PN_S72;
            rz = z * PN_C72 + x * PN_S72;
        }
        rx += 0.5 / PN_S36;
        return p1_pent3(rx * PN_PHI, rz * PN_PHI, d - 1, 1);
    }
    double a = fabs(x - PN_INVPHI * 0.5 * PN_C72 / PN_S36) * 5.55 * PN_INVPHI;
    x = -x;
    p1_sym(&x, &z);
    double b = p1_spoke(x, z);
    return tl_min(tl_max3(5.0 / 6 - a / 6, 5.0 / 6 - b / 6, 4.0 / 6 + PN_EPS), 5.0 / 6 - PN_EPS);
}

static double p1_diamond(double x, double z, int d, int side_a)
{
    z = fabs(z);
    if (d > 0)
        return side_a ? p1_pent1(x * PN_PHI, z * PN_PHI, d - 1) : p1_pent3(x * PN_PHI, z * PN_PHI, d - 1, 1);
    double dist = fabs(PN_S18 * (x + PN_INVPHI * 0.5 / PN_S36) - PN_C18 * z) * 5.55 * PN_INVPHI;
    return p1_band(5.0 / 6, 1.0, 1.0 - dist / 6);
}

static double tl_penrose1(TlP p)
{
    double x = p.x, z = p.z;
    if (sqrt(x * x + z * z) <= 1e-10)
        return 1.0;
    p1_sym(&x, &z);
    double dist = x * 2.0 * PN_TAN36;
    int depth = dist > 1.0 ? (int)ceil(log(dist) / log(PN_SQRPHI * PN_SQRPHI)) : 0;
    double k = pow(PN_INVSQRPHI * PN_INVSQRPHI, depth);
    return p1_pent1(x * k, z * k, depth * 4);
}

int rt_tiling_supported(int type)
{
    return type >= 1 && type <= 27;
}

double rt_tiling_value(int type, V3 pt)
{
    TlP p = { pt.x, pt.z };
    switch (type) {
    case 1: return tl_square(p);
    case 2: return tl_hexagon(p);
    case 3: return tl_triangle(p);
    case 4: return tl_lozenge(p);
    case 5: return tl_rhombus(p);
    case 6: return tl_rectangle(p);
    case 7: return tl_octa_square(p);
    case 8: return tl_square_triangle(p);
    case 9: return tl_hexa_triangle(p);
    case 10: return tl_square_offset(p);
    case 11: return tl_square_rectangle(p);
    case 12: return tl_rectangle_square(p);
    case 13: return tl_square_internal_n(p, 0);
    case 14: return tl_square_internal_n(p, 1);
    case 15: return tl_square_double(p);
    case 16: return tl_hexa_square_tri_n(p, 0);
    case 17: return tl_hexa_square_tri_n(p, 1);
    case 18: return tl_rectangle_pair(p);
    case 19: return tl_hexa_tri_hand(p, 0);
    case 20: return tl_hexa_tri_hand(p, 1);
    case 21: return tl_square_tri(p);
    case 22: return tl_dodeca_tri(p);
    case 23: return tl_dodeca_hex_n(p, 0);
    case 24: return tl_dodeca_hex_n(p, 1);
    case 25: return tl_penrose1(p);
    case 26: return tl_penrose(p, 0, 0);
    case 27: return tl_penrose(p, 1, 0);
    default: return 0.0;
    }
}
