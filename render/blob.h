/* blob.h — the blob's data (RgObject.u.blob.b): field elements, the components as written, bounds. */
#ifndef PRT_BLOB_H
#define PRT_BLOB_H

#include "render/scene.h"

/* One field element. Each element adds c0 r^4 + c1 r^2 + c2 (that is strength (1 - r^2/R^2)^2)
 * where r < R (r^2 < rad2), r measured in the element's own space:
 *   RG_BLOBE_SPHERE      r = |p - o|, p in blob space (xf is NULL)
 *   RG_BLOBE_ELLIPSOID   r = |q - o|, q = xf^-1 p
 *   RG_BLOBE_CYLINDER    r = |(q.x, q.y)| for 0 <= q.z <= len
 *   RG_BLOBE_BASE_HEMI   r = |q| for q.z <= 0        (the cylinder's rounded ends)
 *   RG_BLOBE_APEX_HEMI   r = |q - (0,0,len)| for q.z >= len
 * A cylinder component is three elements (cylinder, base and apex hemispheres, one xf). */
typedef enum RgBlobElemKind {
    RG_BLOBE_SPHERE, RG_BLOBE_ELLIPSOID, RG_BLOBE_CYLINDER, RG_BLOBE_BASE_HEMI, RG_BLOBE_APEX_HEMI
} RgBlobElemKind;

typedef struct RgBlobElem {
    RgBlobElemKind kind;
    V3 o;                   /* sphere / ellipsoid centre (element space) */
    double rad2, len;       /* squared radius; cylinder length (its axis is element z) */
    double c[3];            /* c0 = s / rad2^2, c1 = -2 s / rad2, c2 = s (s: strength) */
    const Xform *xf;        /* element space -> blob space; NULL for RG_BLOBE_SPHERE */
    V3 bc;                  /* bounding sphere in blob space (centre, squared radius) */
    double br2;
    int comp;               /* the component it comes from */
} RgBlobElem;

/* A component as the builder read it (for --dump-graph and the signature export): a sphere
 * { o, r, s } or cylinder { <0,0,0>, <0,0,len>, r, s } in its element space, mapped to blob
 * space by xf (NULL: identity). */
typedef struct RgBlobComp {
    int cylinder;
    V3 o;
    double radius, len, strength;
    const Xform *xf;
} RgBlobComp;

typedef struct RgBlob {
    double threshold;       /* default 1 */
    int nelem, ncomp;
    const RgBlobElem *e;
    const RgBlobComp *comp;
    V3 lo, hi;              /* blob-space box around the positive elements */
    int has_bounds;         /* 0 when no element has a positive strength */
} RgBlob;

/* Completes b from its elements e[0..b->nelem) (kind, o, rad2, len, c[2] = strength, xf and
 * comp set): the field coefficients, the bounding spheres, the box; then b->e = e. */
void rt_blob_prepare(RgBlob *b, RgBlobElem *e);

#endif
