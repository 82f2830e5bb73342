/* shape_bicubic.c — bicubic_patch as POV-Ray 3.7 renders it: the patch is split (de Casteljau)
 * until flat enough or u_steps/v_steps deep, each piece is two triangles whose normal is the
 * patch normal at the corners interpolated across the triangle; bounding spheres cull. */
#include <stdlib.h>
#include <string.h>
#include "render/shape.h"
#include "render/bicubic.h"

/* POV-Ray 3.7 bezier.cpp's constants. */
#define BZ_EPS  1.0e-10         /* degenerate products, parallel rays, sphere slack */
#define BZ_TOL  1.0e-5          /* smallest depth */
#define BZ_PEPS 1.0e-10         /* POV's EPSILON: two corners are the same point */

typedef V3 Patch[4][4];

static const RgBicubic *bz_of(const RgObject *o)
{
    return o->u.bicubic.p;
}

/* The unit patch normal at (u, v): the cross product of the u and v derivatives of the
 * Bernstein form; <1,0,0> where it (nearly) vanishes. */
static V3 bz_normal_at(const Patch cp, double u, double v)
{
    static const double C[4] = {1.0, 3.0, 3.0, 1.0};
    double pu[4], qu[4], pv[4], qv[4], dpu[4], dqu[4], dpv[4], dqv[4];
    pu[0] = qu[0] = pv[0] = qv[0] = 1.0;
    dpu[0] = dqu[0] = dpv[0] = dqv[0] = 0.0;
    for (int i = 1; i < 4; i++) {
        pu[i] = pu[i - 1] * u;  qu[i] = qu[i - 1] * (1.0 - u);
        pv[i] = pv[i - 1] * v;  qv[i] = qv[i - 1] * (1.0 - v);
        dpu[i] = i * pu[i - 1]; dqu[i] = -i * qu[i - 1];
        dpv[i] = i * pv[i - 1]; dqv[i] = -i * qv[i - 1];
    }
    V3 tu = v3(0, 0, 0), tv = v3(0, 0, 0);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double c = C[i] * C[j];
            double bu = pu[i] * qu[3 - i], bv = pv[j] * qv[3 - j];
            tu = v3_madd(tu, cp[i][j], c * bv * (dpu[i] * qu[3 - i] + pu[i] * dqu[3 - i]));
            tv = v3_madd(tv, cp[i][j], c * bu * (dpv[j] * qv[3 - j] + pv[j] * dqv[3 - j]));
        }
    V3 n = v3_cross(tu, tv);
    double nn = v3_dot(n, n);
    if (nn > BZ_EPS * v3_dot(tu, tu) * v3_dot(tv, tv))
        return v3_scale(n, 1.0 / sqrt(nn));
    return v3(1, 0, 0);
}

static V3 mid(V3 a, V3 b)
{
    return v3(0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z));
}

/* One cubic split at its middle: a[0..3] -> lo[0..3], hi[0..3]. */
static void split4(const V3 a[4], V3 lo[4], V3 hi[4])
{
    V3 h = mid(a[1], a[2]);
    lo[0] = a[0];
    lo[1] = mid(a[0], a[1]);
    hi[2] = mid(a[2], a[3]);
    lo[2] = mid(lo[1], h);
    hi[1] = mid(h, hi[2]);
    lo[3] = mid(lo[2], hi[1]);
    hi[0] = lo[3];
    hi[3] = a[3];
}

/* Split along u (the first index) into lo (u in [u0, um]) and hi. */
static void split_u(const Patch p, Patch lo, Patch hi)
{
    for (int j = 0; j < 4; j++) {
        V3 a[4] = {p[0][j], p[1][j], p[2][j], p[3][j]}, l[4], h[4];
        split4(a, l, h);
        for (int i = 0; i < 4; i++) { lo[i][j] = l[i]; hi[i][j] = h[i]; }
    }
}

/* Split along v (the second index). */
static void split_v(const Patch p, Patch lo, Patch hi)
{
    for (int i = 0; i < 4; i++) {
        V3 l[4], h[4];
        split4(p[i], l, h);
        for (int j = 0; j < 4; j++) { lo[i][j] = l[j]; hi[i][j] = h[j]; }
    }
}

static double dist3(V3 a, V3 b)
{
    return v3_len(v3_sub(a, b));
}

/* POV-Ray's flatness measure: the largest distance of a control point from the plane of three
 * distinct corners, or -1 when no such corners are found (then the piece is never flat). */
static double flatness_of(const Patch p)
{
    V3 a = p[0][0], b = p[0][3], c;
    if (dist3(a, b) < BZ_PEPS) {
        b = p[3][3];
        if (dist3(a, b) < BZ_PEPS) return -1.0;
        c = p[3][0];
        if (dist3(b, c) < BZ_PEPS) return -1.0;
    } else {
        c = p[3][0];
        if (dist3(b, c) < BZ_PEPS) return -1.0;
    }
    V3 e1 = v3_sub(a, b), e2 = v3_sub(c, b);
    V3 n = v3_cross(e1, e2);
    double nn = v3_dot(n, n);
    if (nn <= BZ_EPS * v3_dot(e1, e1) * v3_dot(e2, e2))
        return -1.0;
    n = v3_scale(n, 1.0 / sqrt(nn));
    double d = -v3_dot(n, a), worst = 0.0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double e = fabs(v3_dot(n, p[i][j]) + d);
            if (e > worst) worst = e;
        }
    return worst;
}

/* The sphere about the control points' mean through the farthest one (squared radius). */
static void bound_sphere(const Patch p, V3 *c, double *r2)
{
    V3 s = v3(0, 0, 0);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) s = v3_add(s, p[i][j]);
    s = v3_scale(s, 1.0 / 16.0);
    double r = 0.0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            V3 d = v3_sub(p[i][j], s);
            double q = v3_dot(d, d);
            if (q > r) r = q;
        }
    *c = s;
    *r2 = r;
}

/* ---- building the tree ---------------------------------------------------------------- */

typedef struct BzBuild {
    const RgBicubic *b;
    const V3 (*pts)[4];         /* the control points the tree is made of */
    RtBezNode *nodes;
    RtBezLeaf *leaves;
    int nnodes, cnodes, nleaves, cleaves;
} BzBuild;

static void *grow_to(void *p, int *cap, int need, size_t elem)
{
    if (need <= *cap) return p;
    int c = *cap ? *cap : 16;
    while (c < need) c *= 2;
    void *r = realloc(p, (size_t)c * elem);
    if (!r) abort();
    *cap = c;
    return r;
}

static int new_node(BzBuild *bb)
{
    bb->nodes = grow_to(bb->nodes, &bb->cnodes, bb->nnodes + 1, sizeof *bb->nodes);
    memset(&bb->nodes[bb->nnodes], 0, sizeof *bb->nodes);
    return bb->nnodes++;
}

static void make_leaf(BzBuild *bb, int ni, const Patch p, double u0, double u1, double v0,
                      double v1)
{
    bb->leaves = grow_to(bb->leaves, &bb->cleaves, bb->nleaves + 1, sizeof *bb->leaves);
    RtBezLeaf *l = &bb->leaves[bb->nleaves];
    const V3 (*cp)[4] = bb->pts;
    l->p[0] = p[0][0]; l->p[1] = p[0][3]; l->p[2] = p[3][3]; l->p[3] = p[3][0];
    l->n[0] = bz_normal_at(cp, u0, v0);
    l->n[1] = bz_normal_at(cp, u0, v1);
    l->n[2] = bz_normal_at(cp, u1, v1);
    l->n[3] = bz_normal_at(cp, u1, v0);
    l->u0 = u0; l->u1 = u1; l->v0 = v0; l->v1 = v1;
    bb->nodes[ni].leaf = bb->nleaves++;
}

/* POV-Ray's order: a flat piece is a leaf; else both directions are halved while depth is
 * below both step counts, one direction while below only its own, and a leaf at the end. */
static int build_node(BzBuild *bb, const Patch p, double u0, double u1, double v0, double v1,
                      int depth)
{
    int ni = new_node(bb);
    bound_sphere(p, &bb->nodes[ni].c, &bb->nodes[ni].r2);
    bb->nodes[ni].leaf = -1;
    double f = flatness_of(p);
    int su = depth < bb->b->u_steps, sv = depth < bb->b->v_steps;
    if ((f >= 0.0 && f < bb->b->flatness) || (!su && !sv)) {
        make_leaf(bb, ni, p, u0, u1, v0, v1);
        return ni;
    }
    double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
    int k[4], nk = 0;
    if (su && sv) {
        Patch l, r, ll, lu, rl, ru;
        split_u(p, l, r);
        split_v(l, ll, lu);
        split_v(r, rl, ru);
        k[nk++] = build_node(bb, ll, u0, um, v0, vm, depth + 1);
        k[nk++] = build_node(bb, lu, u0, um, vm, v1, depth + 1);
        k[nk++] = build_node(bb, rl, um, u1, v0, vm, depth + 1);
        k[nk++] = build_node(bb, ru, um, u1, vm, v1, depth + 1);
    } else if (su) {
        Patch l, r;
        split_u(p, l, r);
        k[nk++] = build_node(bb, l, u0, um, v0, v1, depth + 1);
        k[nk++] = build_node(bb, r, um, u1, v0, v1, depth + 1);
    } else {
        Patch l, u;
        split_v(p, l, u);
        k[nk++] = build_node(bb, l, u0, u1, v0, vm, depth + 1);
        k[nk++] = build_node(bb, u, u0, u1, vm, v1, depth + 1);
    }
    bb->nodes[ni].nkids = nk;
    for (int i = 0; i < nk; i++) bb->nodes[ni].kids[i] = k[i];
    return ni;
}

int rt_bicubic_build(RgBicubic *b, const Xform *w, void *(*alloc)(void *ctx, size_t n),
                     void *ctx)
{
    if (b->u_steps > RT_BEZ_MAX_STEPS || b->v_steps > RT_BEZ_MAX_STEPS)
        return 0;
    Patch pts;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) pts[i][j] = w ? xf_point(w, b->cp[i][j]) : b->cp[i][j];
    b->world = w != NULL;
    if (w) b->w = *w;
    BzBuild bb = {b, (const V3 (*)[4])pts, NULL, NULL, 0, 0, 0, 0};
    build_node(&bb, (const V3 (*)[4])pts, 0.0, 1.0, 0.0, 1.0, 0);
    RtBezNode *n = alloc(ctx, (size_t)bb.nnodes * sizeof *n);
    RtBezLeaf *l = alloc(ctx, (size_t)bb.nleaves * sizeof *l);
    memcpy(n, bb.nodes, (size_t)bb.nnodes * sizeof *n);
    memcpy(l, bb.leaves, (size_t)bb.nleaves * sizeof *l);
    free(bb.nodes);
    free(bb.leaves);
    b->nodes = n;
    b->nleaves = bb.nleaves;
    b->nnodes = bb.nnodes;
    b->leaves = l;
    V3 lo = b->cp[0][0], hi = lo;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            V3 q = b->cp[i][j];
            lo = v3(d_min(lo.x, q.x), d_min(lo.y, q.y), d_min(lo.z, q.z));
            hi = v3(d_max(hi.x, q.x), d_max(hi.y, q.y), d_max(hi.z, q.z));
        }
    b->lo = lo;
    b->hi = hi;
    return 1;
}

/* ---- intersection ----------------------------------------------------------------------- */

/* Whether the ray's line passes within the node's sphere (origin inside: yes). */
static bool sphere_hit(const RtBezNode *nd, V3 ro, V3 rd, double dd)
{
    V3 oc = v3_sub(nd->c, ro);
    double d1 = v3_dot(oc, oc);
    if (d1 < nd->r2)
        return true;
    double pr = v3_dot(oc, rd);
    return d1 - pr * pr / dd <= nd->r2 + BZ_EPS;
}

/* Triangle k of a leaf: its three corners (and which of the leaf's corners they are). */
static void tri_corners(int k, int idx[3])
{
    idx[0] = 0;
    idx[1] = k ? 2 : 1;
    idx[2] = k ? 3 : 2;
}

/* The ray against triangle (a, b, c): POV-Ray's test (degenerate and parallel rejections,
 * edges inclusive). */
static bool tri_hit(V3 a, V3 b, V3 c, V3 ro, V3 rd, double dd, double *t)
{
    V3 e1 = v3_sub(b, a), e2 = v3_sub(c, a);
    V3 n = v3_cross(e1, e2);
    double nn = v3_dot(n, n);
    if (nn <= BZ_EPS * v3_dot(e1, e1) * v3_dot(e2, e2))
        return false;
    double len = sqrt(nn);
    n = v3_scale(n, 1.0 / len);
    double dn = v3_dot(rd, n);
    if (fabs(dn) < BZ_EPS * sqrt(dd))
        return false;
    double tt = v3_dot(v3_sub(a, ro), n) / dn;
    V3 q = v3_sub(v3_madd(ro, rd, tt), a);
    double wa = v3_dot(v3_cross(q, e2), n) / len;
    double wb = v3_dot(v3_cross(e1, q), n) / len;
    if (wa < 0.0 || wb < 0.0 || wa + wb > 1.0)
        return false;
    *t = tt;
    return true;
}

static int bz_isect(const RgObject *o, V3 ro, V3 rd, double tmin, double tmax, RtRoot *out)
{
    const RgBicubic *b = bz_of(o);
    if (!b || !b->nnodes)
        return 0;
    if (b->world) {         /* affine: t is the same along the mapped ray */
        ro = xf_point(&b->w, ro);
        rd = xf_dir(&b->w, rd);
    }
    double dd = v3_dot(rd, rd);
    if (dd == 0.0)
        return 0;
    int stack[4 * (2 * RT_BEZ_MAX_STEPS + 2)], sp = 0, n = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        const RtBezNode *nd = &b->nodes[stack[--sp]];
        if (!sphere_hit(nd, ro, rd, dd))
            continue;
        if (nd->leaf < 0) {
            for (int i = nd->nkids - 1; i >= 0; i--) stack[sp++] = nd->kids[i];
            continue;
        }
        const RtBezLeaf *l = &b->leaves[nd->leaf];
        for (int k = 0; k < 2; k++) {
            int ix[3];
            tri_corners(k, ix);
            double t;
            if (tri_hit(l->p[ix[0]], l->p[ix[1]], l->p[ix[2]], ro, rd, dd, &t)
                && t > tmin && t < tmax)
                rt_root_keep(out, &n, t, nd->leaf * 2 + k);
        }
    }
    return n;
}

/* The barycentric weights (of corners 0, 1, 2) of p projected on the triangle. */
static void tri_weights(V3 a, V3 b, V3 c, V3 p, double w[3])
{
    V3 e1 = v3_sub(b, a), e2 = v3_sub(c, a), q = v3_sub(p, a);
    V3 n = v3_cross(e1, e2);
    double nn = v3_dot(n, n);
    if (!(nn > 0.0)) {
        w[0] = 1.0; w[1] = w[2] = 0.0;
        return;
    }
    w[1] = v3_dot(v3_cross(q, e2), n) / nn;
    w[2] = v3_dot(v3_cross(e1, q), n) / nn;
    w[0] = 1.0 - w[1] - w[2];
}

static const RtBezLeaf *leaf_weights(const RgBicubic *b, int sub, V3 p, int ix[3], double w[3])
{
    if (sub < 0 || sub / 2 >= b->nleaves)
        return NULL;
    const RtBezLeaf *l = &b->leaves[sub / 2];
    if (b->world)
        p = xf_point(&b->w, p);
    tri_corners(sub & 1, ix);
    tri_weights(l->p[ix[0]], l->p[ix[1]], l->p[ix[2]], p, w);
    return l;
}

/* A normal of the mapped space as an object-space one: M^T n, which the caller's inverse
 * transpose of M takes back to n. */
static V3 world_to_obj_normal(const RgBicubic *b, V3 n)
{
    if (!b->world)
        return n;
    const double (*m)[4] = b->w.m;
    return v3(m[0][0] * n.x + m[1][0] * n.y + m[2][0] * n.z,
              m[0][1] * n.x + m[1][1] * n.y + m[2][1] * n.z,
              m[0][2] * n.x + m[1][2] * n.y + m[2][2] * n.z);
}

/* The corner normals interpolated with the hit's weights (POV-Ray's smoothing). */
static V3 bz_normal(const RgObject *o, V3 p, int sub)
{
    int ix[3];
    double w[3];
    const RtBezLeaf *l = leaf_weights(bz_of(o), sub, p, ix, w);
    if (!l)
        return v3(1, 0, 0);
    V3 n = v3_scale(l->n[ix[0]], w[0]);
    n = v3_madd(n, l->n[ix[1]], w[1]);
    n = v3_madd(n, l->n[ix[2]], w[2]);
    double nn = v3_dot(n, n);
    n = nn > BZ_EPS ? v3_scale(n, 1.0 / sqrt(nn)) : v3(1, 0, 0);
    return world_to_obj_normal(bz_of(o), n);
}

void rt_bicubic_uv(const RgBicubic *b, int sub, V3 lp, double *u, double *v)
{
    int ix[3];
    double w[3];
    *u = *v = 0.0;
    const RtBezLeaf *l = leaf_weights(b, sub, lp, ix, w);
    if (!l)
        return;
    /* the leaf corners' patch (u, v): P00, P03, P33, P30 */
    const double cu[4] = {l->u0, l->u0, l->u1, l->u1}, cv[4] = {l->v0, l->v1, l->v1, l->v0};
    double pu = 0.0, pv = 0.0;
    for (int k = 0; k < 3; k++) {
        pu += w[k] * cu[ix[k]];
        pv += w[k] * cv[ix[k]];
    }
    /* POV-Ray maps (patch v, patch u) through the uv_vectors quadrilateral */
    double s = pv, t = pu;
    const double (*st)[2] = b->st;
    double a0 = st[0][0] + s * (st[1][0] - st[0][0]), a1 = st[0][1] + s * (st[1][1] - st[0][1]);
    double b0 = st[3][0] + s * (st[2][0] - st[3][0]), b1 = st[3][1] + s * (st[2][1] - st[3][1]);
    *u = a0 + t * (b0 - a0);
    *v = a1 + t * (b1 - a1);
}

/* A patch has no inside (POV-Ray: it is not a solid). */
static bool bz_inside(const RgObject *o, V3 p)
{
    (void)o; (void)p;
    return false;
}

static bool bz_bounds(const RgObject *o, V3 *lo, V3 *hi)
{
    const RgBicubic *b = bz_of(o);
    if (!b) return false;
    V3 d = v3_sub(b->hi, b->lo);
    double pad = 1e-9 * (fabs(d.x) + fabs(d.y) + fabs(d.z)) + 1e-12;
    *lo = v3(b->lo.x - pad, b->lo.y - pad, b->lo.z - pad);
    *hi = v3(b->hi.x + pad, b->hi.y + pad, b->hi.z + pad);
    return true;
}

const RtShapeOps rt_shape_bicubic = {bz_isect, bz_normal, bz_inside, bz_bounds, BZ_TOL, NULL};
