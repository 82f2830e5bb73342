/* scene.c — render-graph helpers: the one table of object-kind names, the solid-interior lookup. */
#include "render/scene.h"

const char *rg_kind_name(RgKind k)
{
    static const char *const names[RG__KIND_COUNT] = {
        [RG_SPHERE] = "sphere", [RG_BOX] = "box", [RG_PLANE] = "plane",
        [RG_CYLINDER] = "cylinder", [RG_CONE] = "cone", [RG_DISC] = "disc",
        [RG_QUADRIC] = "quadric", [RG_TORUS] = "torus", [RG_UNION] = "union",
        [RG_MERGE] = "merge", [RG_INTERSECTION] = "intersection", [RG_DIFFERENCE] = "difference",
        [RG_MESH] = "mesh", [RG_TRIANGLE] = "triangle", [RG_SMOOTH_TRIANGLE] = "smooth_triangle",
        [RG_POLYGON] = "polygon", [RG_POLY_SURF] = "poly",
        [RG_PRISM] = "prism", [RG_LATHE] = "lathe", [RG_SOR] = "sor", [RG_BLOB] = "blob",
        [RG_SUPERELLIPSOID] = "superellipsoid",
        [RG_BICUBIC] = "bicubic_patch",     /* H41 */
        [RG_JULIA] = "julia_fractal",       /* H42 */
    };
    return (unsigned)k < RG__KIND_COUNT && names[k] ? names[k] : "object";
}

bool rg_scene_is_solid(const RgScene *s, const void *id)
{
    int lo = 0, hi = s->nsolid - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        if (s->solid_ids[mid] == id)
            return true;
        if ((uintptr_t)s->solid_ids[mid] < (uintptr_t)id)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return false;
}
