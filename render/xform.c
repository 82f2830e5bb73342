/* xform.c — affine transforms (translate/rotate/scale/matrix/compose) with exact inverses. */
#include <math.h>
#include <string.h>
#include "render/xform.h"
#include "render/tolerance.h"

/* Every constructor (xf_translate, xf_scale, xf_rotate, xf_axis_rotate, xf_matrix) SETS *t to
 * that one transform; chain them with xf_compose(&acc, &acc, &step). */

void xf_identity(Xform *t)
{
    memset(t, 0, sizeof *t);
    for (int i = 0; i < 3; i++) {
        t->m[i][i] = 1.0;
        t->inv[i][i] = 1.0;
    }
}

int xf_is_identity(const Xform *t)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++)
            if (t->m[i][j] != (i == j ? 1.0 : 0.0))
                return 0;
    return 1;
}

void xf_translate(Xform *t, V3 v)
{
    xf_identity(t);
    t->m[0][3] = v.x;
    t->m[1][3] = v.y;
    t->m[2][3] = v.z;
    t->inv[0][3] = -v.x;
    t->inv[1][3] = -v.y;
    t->inv[2][3] = -v.z;
}

void xf_scale(Xform *t, V3 v)
{
    double s[3] = {v.x, v.y, v.z};
    xf_identity(t);
    for (int i = 0; i < 3; i++) {
        double k = s[i] == 0.0 ? 1.0 : s[i];   /* POV-Ray: a 0 scale component is taken as 1 */
        t->m[i][i] = k;
        t->inv[i][i] = 1.0 / k;
    }
}

/* Sine/cosine of degrees, exact at multiples of 90 so rotate 90*y gives an exact matrix. */
static void sincos_deg(double deg, double *s, double *c)
{
    double r = fmod(deg, 360.0);
    if (r < 0) r += 360.0;
    if (r == 0.0) { *s = 0; *c = 1; return; }
    if (r == 90.0) { *s = 1; *c = 0; return; }
    if (r == 180.0) { *s = 0; *c = -1; return; }
    if (r == 270.0) { *s = -1; *c = 0; return; }
    double a = deg * (3.14159265358979323846 / 180.0);
    *s = sin(a);
    *c = cos(a);
}

/* Sets the rotation part of t (and its transpose as inverse) from a 3x3 orthonormal r. */
static void set_rotation(Xform *t, const double r[3][3])
{
    xf_identity(t);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            t->m[i][j] = r[i][j];
            t->inv[j][i] = r[i][j];
        }
}

static void mat3_mul(double out[3][3], const double a[3][3], const double b[3][3])
{
    double r[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
    memcpy(out, r, sizeof r);
}

/* POV-Ray rotate <a,b,c>: about x by a, then y by b, then z by c (degrees). Checked against
 * POV-Ray: a point at <1,0,0> rotated 90*y lands at <0,0,-1>, i.e. the usual matrices
 * y' = y cos - z sin, z' = y sin + z cos (x); x' = x cos + z sin, z' = -x sin + z cos (y);
 * x' = x cos - y sin, y' = x sin + y cos (z) — clockwise looking down the axis in POV's
 * left-handed frame. */
void xf_rotate(Xform *t, V3 deg)
{
    double sx, cx, sy, cy, sz, cz;
    sincos_deg(deg.x, &sx, &cx);
    sincos_deg(deg.y, &sy, &cy);
    sincos_deg(deg.z, &sz, &cz);
    double rx[3][3] = {{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}};
    double ry[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
    double rz[3][3] = {{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}};
    double r[3][3];
    mat3_mul(r, ry, rx);
    mat3_mul(r, rz, r);
    set_rotation(t, r);
}

/* vaxis_rotate(V, axis, deg): rotation about axis by deg in the same sense as rotate
 * (axis_rotate about <0,1,0> == rotate y*deg). */
void xf_axis_rotate(Xform *t, V3 axis, double deg)
{
    V3 a = v3_norm(axis);
    if (v3_len(a) == 0.0) {
        xf_identity(t);
        return;
    }
    double s, c;
    sincos_deg(deg, &s, &c);
    double k = 1.0 - c;
    double r[3][3] = {
        {c + a.x * a.x * k, a.x * a.y * k - a.z * s, a.x * a.z * k + a.y * s},
        {a.y * a.x * k + a.z * s, c + a.y * a.y * k, a.y * a.z * k - a.x * s},
        {a.z * a.x * k - a.y * s, a.z * a.y * k + a.x * s, c + a.z * a.z * k},
    };
    set_rotation(t, r);
}

/* Inverts the affine 3x4 a into out; returns -1 when singular. */
static int affine_invert(double out[3][4], const double a[3][4])
{
    double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    double scale = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            scale = d_max(scale, fabs(a[i][j]));
    if (scale == 0.0 || fabs(det) <= TOL_EPSILON * scale * scale * scale || !isfinite(det))
        return -1;
    double id = 1.0 / det;
    double r[3][4];
    r[0][0] = c00 * id;
    r[1][0] = c01 * id;
    r[2][0] = c02 * id;
    r[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * id;
    r[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * id;
    r[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * id;
    r[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * id;
    r[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * id;
    r[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * id;
    for (int i = 0; i < 3; i++)
        r[i][3] = -(r[i][0] * a[0][3] + r[i][1] * a[1][3] + r[i][2] * a[2][3]);
    memcpy(out, r, sizeof r);
    return 0;
}

/* matrix <v00,v01,v02, v10,v11,v12, v20,v21,v22, v30,v31,v32>: POV maps the row vector
 * p to p*V (v3x the translation), so column-vector m[i][j] = v[j][i]. */
int xf_matrix(Xform *t, const double v[12])
{
    double m[3][4];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            m[i][j] = v[j * 3 + i];
        m[i][3] = v[9 + i];
    }
    double inv[3][4];
    if (affine_invert(inv, m) != 0)
        return -1;
    memcpy(t->m, m, sizeof m);
    memcpy(t->inv, inv, sizeof inv);
    return 0;
}

/* r = a * b (affine 3x4, b applied first). */
static void affine_mul(double r[3][4], const double a[3][4], const double b[3][4])
{
    double o[3][4];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 4; j++)
            o[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        o[i][3] += a[i][3];
    }
    memcpy(r, o, sizeof o);
}

void xf_compose(Xform *out, const Xform *first, const Xform *then)
{
    Xform r;
    affine_mul(r.m, then->m, first->m);
    affine_mul(r.inv, first->inv, then->inv);
    *out = r;
}

void xf_invert(Xform *out, const Xform *t)
{
    Xform r;
    memcpy(r.m, t->inv, sizeof r.m);
    memcpy(r.inv, t->m, sizeof r.inv);
    *out = r;
}

/* The linear part of m applied to d. */
static V3 mul_dir(const double (*m)[4], V3 d)
{
    return v3(m[0][0] * d.x + m[0][1] * d.y + m[0][2] * d.z,
              m[1][0] * d.x + m[1][1] * d.y + m[1][2] * d.z,
              m[2][0] * d.x + m[2][1] * d.y + m[2][2] * d.z);
}

/* m applied to the point p (the translation added last, as ((a + b) + c) + t). */
static V3 mul_point(const double (*m)[4], V3 p)
{
    V3 r = mul_dir(m, p);
    return v3(r.x + m[0][3], r.y + m[1][3], r.z + m[2][3]);
}

V3 xf_point(const Xform *t, V3 p) { return mul_point(t->m, p); }
V3 xf_dir(const Xform *t, V3 d) { return mul_dir(t->m, d); }
V3 xf_inv_point(const Xform *t, V3 p) { return mul_point(t->inv, p); }
V3 xf_inv_dir(const Xform *t, V3 d) { return mul_dir(t->inv, d); }

/* n_world = inv^T n_object. */
V3 xf_normal(const Xform *t, V3 n)
{
    const double (*m)[4] = t->inv;
    return v3(m[0][0] * n.x + m[1][0] * n.y + m[2][0] * n.z,
              m[0][1] * n.x + m[1][1] * n.y + m[2][1] * n.z,
              m[0][2] * n.x + m[1][2] * n.y + m[2][2] * n.z);
}
