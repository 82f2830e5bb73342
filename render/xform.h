/* xform.h — affine transforms (POV-Ray's translate/rotate/scale/matrix) with their inverses. */
#ifndef PRT_XFORM_H
#define PRT_XFORM_H

#include "render/vec.h"

/* Column-vector convention: p' = M p, with m[i][3] the translation. POV-Ray writes matrices
 * for row vectors (`matrix <v00,v01,v02, v10,...,v32>` maps p to p*V), so xf_matrix()
 * transposes. inv is always kept exact alongside m. */
typedef struct Xform {
    double m[3][4];
    double inv[3][4];
} Xform;

void xf_identity(Xform *t);
int xf_is_identity(const Xform *t);
void xf_translate(Xform *t, V3 v);
void xf_scale(Xform *t, V3 v);                 /* components of 0 are taken as 1, like POV */
/* POV-Ray rotate <a,b,c>: degrees, about x, then y, then z, in POV's left-handed sense. */
void xf_rotate(Xform *t, V3 deg);
void xf_axis_rotate(Xform *t, V3 axis, double deg);   /* as vaxis_rotate */
/* POV's 12-value matrix; returns 0, or -1 when it is singular (t untouched). */
int xf_matrix(Xform *t, const double v[12]);
/* *t = then ∘ first: apply `first`, then `then`. out may alias either argument. */
void xf_compose(Xform *out, const Xform *first, const Xform *then);
void xf_invert(Xform *out, const Xform *t);    /* swap m and inv */

V3 xf_point(const Xform *t, V3 p);
V3 xf_dir(const Xform *t, V3 d);
V3 xf_inv_point(const Xform *t, V3 p);
V3 xf_inv_dir(const Xform *t, V3 d);
V3 xf_normal(const Xform *t, V3 n);  /* object-space normal to world: inverse transpose, not normalised */

#endif
