/* bld_scene.c — camera, light_source, global_settings, background and the builder entry points. */
/* The entry points: bld_init, bld_toplevel, bld_block_value, bld_finish; cameras follow the
 * POV-Ray 3.7 rules. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "eval/bld.h"

/* ---- helpers ---------------------------------------------------------------------------- */

void *bld_alloc(Ev *ev, size_t n)
{
    return arena_alloc(ev->arena, n ? n : 1);
}

_Noreturn void bld_unexpected(Ev *ev, const Ast *it, const char *where)
{
    switch (it->kind) {
    case A_KW:
    case A_BLOCK:
        ev_error(ev, it->span, "unexpected '%s' in %s", kw_name(it->op), where);
    case A_BRACKET:
        ev_error(ev, it->span, "unexpected '[' in %s", where);
    default:
        ev_error(ev, it->span, "unexpected expression in %s", where);
    }
}

double bld_opt_float(Ev *ev, EvCursor *c, double dflt)
{
    const Ast *p = ev_peek(ev, c);
    if (p && ev_is_expr(p)) return ev_next_float(ev, c);
    return dflt;
}

void bld_warn_once(Ev *ev, unsigned bit, Span at, const char *msg)
{
    if (ev->bld->warned & bit) return;
    ev->bld->warned |= bit;
    ev_warning(ev, at, "%s", msg);
}

/* ---- camera ----------------------------------------------------------------------------- */

static void camera_defaults(BldCamera *c)
{
    /* POV-Ray 3.7's Camera::Init: right is 1.33*x whatever the image aspect ratio (measured
     * with the oracle: a 200x100 render of a sphere without a camera is 1.33:2 squashed). */
    c->type = BLD_CAM_PERSPECTIVE;
    c->location = v3(0, 0, 0);
    c->direction = v3(0, 0, 1);
    c->up = v3(0, 1, 0);
    c->right = v3(1.33, 0, 0);
    c->sky = v3(0, 1, 0);
    c->look_at = v3(0, 0, 1);
    c->angle = 90;
    c->normal = NULL;
    c->h_angle = 360;   /* spherical: POV-Ray's defaults */
    c->v_angle = 180;
    c->cyl_type = 1;
    /* H43: focal blur off (POV-Ray's Camera::Init) */
    c->aperture = 0;
    c->blur_samples = c->blur_samples_min = 0;
    c->confidence = 0.9;
    c->variance = 1.0 / 10000.0;
    c->focal_dist = -1;
    c->had_focal_point = 0;
}

/* H43: the end of a camera block: focal_point gives the focal distance |focal_point - location|
 * (location before the transforms); without one the direction's length (0 becomes 1). */
static void camera_focal_finish(BldCamera *c)
{
    if (c->had_focal_point) c->focal_dist = v3_len(v3_sub(c->focal_point, c->location));
    c->had_focal_point = 0;
    if (c->focal_dist < 0) c->focal_dist = v3_len(c->direction);
    if (c->focal_dist == 0) c->focal_dist = 1;
}

static void camera_transform(BldCamera *c, const Xform *t)
{
    /* POV-Ray moves location as a point and direction/up/right as directions (sky and look_at
     * are not transformed: they were already used). */
    c->location = xf_point(t, c->location);
    c->direction = xf_dir(t, c->direction);
    c->up = xf_dir(t, c->up);
    c->right = xf_dir(t, c->right);
}

/* look_at P (see below): turns direction/right/up keeping their lengths and handedness. */
static void apply_look_at(Ev *ev, BldCamera *cam, V3 look_at, Span at, int warn)
{
    double dlen = v3_len(cam->direction), ulen = v3_len(cam->up), rlen = v3_len(cam->right);
    double hand = v3_dot(v3_cross(cam->up, cam->direction), cam->right);
    V3 d = v3_sub(look_at, cam->location);
    if (v3_dot(d, d) < 1e-10)
        ev_error(ev, at, "camera location and look_at must be different");
    d = v3_norm(d);
    V3 r = v3_cross(cam->sky, d);
    if (fabs(r.x) < 1e-10 && fabs(r.y) < 1e-10 && fabs(r.z) < 1e-10) {
        if (warn)
            ev_warning(ev, at, "camera view direction and sky are parallel: "
                       "keeping the given right vector");
        r = cam->right;
    }
    r = v3_norm(r);
    V3 u = v3_cross(d, r);
    cam->direction = v3_scale(d, dlen);
    cam->right = v3_scale(r, hand > 0 ? rlen : -rlen);
    cam->up = v3_scale(u, ulen);
    cam->look_at = look_at;
}

/* Orthographic without its own up/right: the view the perspective camera has in the plane
 * through look_at. */
static void ortho_resize(BldCamera *cam)
{
    double k1 = v3_len(v3_sub(cam->look_at, cam->location)), k2 = v3_len(cam->direction);
    if (k1 > 1e-10 && k2 > 1e-10) {
        cam->right = v3_scale(cam->right, k1 / k2);
        cam->up = v3_scale(cam->up, k1 / k2);
    }
}

static void perpendicular_check(Ev *ev, const BldCamera *cam, Span at);

/* The next camera item: a transform (*is_xf set, *step filled) or a keyword; normal blocks
 * are read into cam->normal (POV-Ray perturbs each primary ray's direction with it, the
 * pattern evaluated at the ray's image-plane point <x, y, 0>, x and y in [-0.5, 0.5]) and
 * set *had_normal; anything else is an error. NULL at the end of the block. */
static const Ast *next_camera_item(Ev *ev, EvCursor *c, Xform *step, int *is_xf, BldCamera *cam,
                                   int *had_normal)
{
    const Ast *it;
    while ((it = ev_next(ev, c))) {
        if ((*is_xf = bld_xform_item(ev, c, it, step)))
            return it;
        if (it->kind == A_BLOCK && it->op == K_normal) {
            cam->normal = bld_normal(ev, it, cam->normal);
            *had_normal = 1;
            continue;
        }
        if (it->op == K_mesh_camera)
            ev_error(ev, it->span, "'mesh_camera' camera is not supported yet");
        if (it->kind != A_KW) bld_unexpected(ev, it, "camera");
        return it;
    }
    return NULL;
}

/* The camera keywords both item orders treat alike (the type, location, direction, sky and
 * the unsupported ones); 1 when `it` was one of them. `cylinder N` takes N truncated to an
 * integer; POV-Ray rejects other than 1..4 (#version < 3.5: ignores it, the type unchanged,
 * and has no spherical camera). */
static int camera_common_item(Ev *ev, EvCursor *c, const Ast *it, BldCamera *cam)
{
    int legacy = ev->scene->globals.version < 3.5;
    switch (it->op) {
    case K_perspective: cam->type = BLD_CAM_PERSPECTIVE; return 1;
    case K_orthographic: cam->type = BLD_CAM_ORTHOGRAPHIC; return 1;
    case K_fisheye: cam->type = BLD_CAM_FISHEYE; return 1;
    case K_ultra_wide_angle: cam->type = BLD_CAM_ULTRA_WIDE_ANGLE; return 1;
    case K_omnimax: cam->type = BLD_CAM_OMNIMAX; return 1;
    case K_panoramic: cam->type = BLD_CAM_PANORAMIC; return 1;
    case K_spherical:
        if (legacy)
            ev_error(ev, it->span, "the spherical camera needs #version 3.5 or later");
        cam->type = BLD_CAM_SPHERICAL;
        return 1;
    case K_cylinder: {
        double n = ev_next_float(ev, c);
        if (!(n >= 1 && n < 5)) {
            if (!legacy) ev_error(ev, c->last, "cylinder camera type must be 1, 2, 3 or 4");
            ev_warning(ev, c->last, "cylinder camera type %g is not 1 to 4: the camera type "
                       "is unchanged", n);
            return 1;
        }
        cam->type = BLD_CAM_CYLINDER;
        cam->cyl_type = (int)n;
        return 1;
    }
    case K_location: cam->location = ev_next_vector(ev, c); return 1;
    case K_direction: cam->direction = ev_next_vector(ev, c); return 1;
    case K_sky: cam->sky = ev_next_vector(ev, c); return 1;
    /* H43: focal blur (render/focal_blur.c). blur_samples N: at most N rays; blur_samples
     * MIN, MAX (#version >= 3.5): at least MIN (a MAX of 0 means N alone); both truncated to
     * integers. confidence outside (0, 1) and variance outside [0, 1] keep the value they
     * had, with POV-Ray's warning. */
    case K_aperture: cam->aperture = ev_next_float(ev, c); return 1;
    case K_blur_samples: {
        double n = ev_next_float(ev, c);
        if (!((int)n > 0)) ev_error(ev, c->last, "blur_samples must be at least 1");
        if (n >= 1e6) ev_error(ev, c->last, "blur_samples %g is too large (at most 999999)", n);
        double m = legacy ? 0 : bld_opt_float(ev, c, 0);
        if (m >= 1e6) ev_error(ev, c->last, "blur_samples %g is too large (at most 999999)", m);
        if ((int)m == 0) {
            cam->blur_samples = (int)n;
            cam->blur_samples_min = 0;
        } else {
            if ((int)n > (int)m)
                ev_error(ev, c->last, "blur_samples minimum %d is larger than the maximum %d",
                         (int)n, (int)m);
            cam->blur_samples_min = (int)n;
            cam->blur_samples = (int)m;
        }
        return 1;
    }
    case K_focal_point:
        cam->focal_point = ev_next_vector(ev, c);
        cam->had_focal_point = 1;
        if (legacy) {   /* applied at once, from the location given so far */
            cam->focal_dist = v3_len(v3_sub(cam->focal_point, cam->location));
            cam->had_focal_point = 0;
        }
        return 1;
    case K_confidence: {
        double k = ev_next_float(ev, c);
        if (k > 0 && k < 1) cam->confidence = k;
        else ev_warning(ev, c->last, "confidence %g is not between 0 and 1 (exclusive): "
                        "keeping %g", k, cam->confidence);
        return 1;
    }
    case K_variance: {
        double k = ev_next_float(ev, c);
        if (k >= 0 && k <= 1) cam->variance = k;
        else ev_warning(ev, c->last, "variance %g is not between 0 and 1: keeping %g", k,
                        cam->variance);
        return 1;
    }
    default: return 0;
    }
}

/* #version < 3.5: POV-Ray applies camera items immediately, in the order written (angle
 * uses the right vector given so far, look_at the vectors given so far, transforms move
 * what exists; orthographic resizes right/up at once). */
static void camera_legacy(Ev *ev, EvCursor *c, const Ast *block, BldCamera *cam)
{
    const Ast *it;
    Xform step;
    int is_xf;
    int had_normal = 0;
    while ((it = next_camera_item(ev, c, &step, &is_xf, cam, &had_normal))) {
        if (is_xf) {
            camera_transform(cam, &step);
            continue;
        }
        if (camera_common_item(ev, c, it, cam)) {
            if (it->op == K_orthographic) ortho_resize(cam);
            continue;
        }
        switch (it->op) {
        case K_up: cam->up = ev_next_vector(ev, c); break;
        case K_right: cam->right = ev_next_vector(ev, c); break;
        case K_look_at: {
            V3 p = ev_next_vector(ev, c);
            apply_look_at(ev, cam, p, c->last, 0);
            break;
        }
        case K_angle: {
            double a = ev_next_float(ev, c);
            if (a < 0) ev_error(ev, it->span, "camera angle must not be negative");
            if (cam->type == BLD_CAM_PERSPECTIVE) {
                if (a >= 180) ev_error(ev, it->span, "camera angle must be smaller than 180 degrees");
                double dl = 0.5 * v3_len(cam->right) / tan(a * (3.14159265358979323846 / 360.0));
                cam->direction = v3_scale(v3_norm(cam->direction), dl);
            }
            cam->angle = a;
            break;
        }
        default: bld_unexpected(ev, it, "camera");
        }
    }
    camera_focal_finish(cam);   /* H43 */
    perpendicular_check(ev, cam, block->span);
}

/* camera { [CAMERA_IDENT TRANSFORMS...] | [CAMERA_TYPE...] CAMERA_ITEMS... }
 *
 * CAMERA_TYPE: perspective, orthographic, fisheye, ultra_wide_angle, omnimax, panoramic,
 * cylinder N, spherical; with #version >= 3.5 only before the other items (POV-Ray's parse error).
 * POV-Ray 3.7 (#version >= 3.5) applies the items in a fixed order whatever their order in the
 * block (the last value of each item wins):
 *   1. right, up, direction, sky, location take their values (else the defaults: a camera
 *      block starts from the default camera, location 0, direction z, up y, right 1.33*x,
 *      sky y, look_at z; a later camera block replaces an earlier one);
 *   2. angle A (perspective/orthographic, 0 < A < 180):
 *        direction = normalize(direction) * (0.5 * |right| / tan(A/2));
 *      (the other types keep A as given, any A >= 0; spherical: angle H [V], see K_angle);
 *   3. look_at P:
 *        handedness = sign of (up x direction) . right  (> 0: left-handed, the default)
 *        direction = normalize(P - location) * |direction|
 *        right = normalize(sky x direction) * |right| * (handedness > 0 ? 1 : -1)
 *        up = normalize(direction) x normalize(right) * |up|
 *      (when sky is parallel to the view direction the given right is kept, with a warning);
 *   4. orthographic without up and right given, or with angle: right and up are scaled by
 *      |look_at - location| / |direction| so the view covers what the perspective camera
 *      would show in the look_at plane;
 *   5. the transforms (all of them, composed in order) move location (point) and direction,
 *      up, right (directions).
 * `camera { CameraIdent ... }` takes only transforms, applied to the copy.
 * With #version < 3.5 the items apply immediately in order instead (camera_legacy). */
void bld_camera(Ev *ev, const Ast *block, BldCamera *cam)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    Xform acc, step;
    xf_identity(&acc);
    Value cv;
    if (bld_peek_value_of(ev, &c, V_CAMERA, &cv)) {
        *cam = *(const BldCamera *)cv.u.p;
        if (ev->scene->globals.version < 3.5) {
            camera_legacy(ev, &c, block, cam);
            return;
        }
        const Ast *it;
        while ((it = ev_next(ev, &c))) {
            if (!bld_xform_item(ev, &c, it, &step))
                ev_error(ev, it->span, "only transforms may follow a camera identifier");
            xf_compose(&acc, &acc, &step);
        }
        camera_transform(cam, &acc);
        return;
    }
    if (ev->scene->globals.version < 3.5) {
        camera_legacy(ev, &c, block, cam);
        return;
    }
    int had_up = 0, had_right = 0, had_angle = 0, had_look_at = 0;
    double angle = cam->angle;
    Span angle_at = block->span, look_at_span = block->span;
    V3 look_at = cam->look_at;
    const Ast *it;
    int is_xf, had_item = 0;
    while ((it = next_camera_item(ev, &c, &step, &is_xf, cam, &had_item))) {
        if (is_xf) {
            xf_compose(&acc, &acc, &step);
            had_item = 1;
            continue;
        }
        switch (it->op) {
        case K_perspective: case K_orthographic: case K_fisheye: case K_ultra_wide_angle:
        case K_omnimax: case K_panoramic: case K_spherical: case K_cylinder:
            /* POV-Ray reads the type (or several in a row) first, then that type's items */
            if (had_item)
                ev_error(ev, it->span, "the camera type ('%s') must come before the other "
                         "camera items", kw_name(it->op));
            break;
        default: had_item = 1; break;
        }
        if (camera_common_item(ev, &c, it, cam))
            continue;
        switch (it->op) {
        case K_up: cam->up = ev_next_vector(ev, &c); had_up = 1; break;
        case K_right: cam->right = ev_next_vector(ev, &c); had_right = 1; break;
        case K_look_at:
            look_at = ev_next_vector(ev, &c);
            look_at_span = c.last;
            had_look_at = 1;
            break;
        case K_angle:
            angle_at = it->span;
            if (cam->type == BLD_CAM_SPHERICAL) {
                /* angle H [V]: V defaults to H/2; the angle of the other types is kept */
                cam->h_angle = ev_next_float(ev, &c);
                if (cam->h_angle < 0)
                    ev_error(ev, c.last, "camera horizontal angle must not be negative");
                cam->v_angle = bld_opt_float(ev, &c, cam->h_angle * 0.5);
                if (cam->v_angle < 0)
                    ev_error(ev, c.last, "camera vertical angle must not be negative");
                break;
            }
            if (cam->type == BLD_CAM_ORTHOGRAPHIC) angle = bld_opt_float(ev, &c, 0);
            else angle = ev_next_float(ev, &c);
            if (angle < 0) ev_error(ev, angle_at, "camera angle must not be negative");
            had_angle = 1;
            break;
        default: bld_unexpected(ev, it, "camera");
        }
    }
    if (had_angle && (cam->type == BLD_CAM_PERSPECTIVE || cam->type == BLD_CAM_ORTHOGRAPHIC)) {
        /* the other types take the angle as it is (fisheye 360 etc.) */
        if (angle >= 180) ev_error(ev, angle_at, "camera angle must be smaller than 180 degrees");
        if (angle > 0) {
            double dl = 0.5 * v3_len(cam->right) / tan(angle * (3.14159265358979323846 / 360.0));
            cam->direction = v3_scale(v3_norm(cam->direction), dl);
        }
    }
    if (had_angle) cam->angle = angle;
    if (had_look_at) apply_look_at(ev, cam, look_at, look_at_span, 1);
    if (cam->type == BLD_CAM_ORTHOGRAPHIC && ((!had_up && !had_right) || had_angle))
        ortho_resize(cam);
    camera_focal_finish(cam);   /* H43: before the transforms, as POV-Ray */
    camera_transform(cam, &acc);
    perpendicular_check(ev, cam, block->span);
}

static void perpendicular_check(Ev *ev, const BldCamera *cam, Span at)
{
    double k1 = v3_dot(cam->right, cam->up), k2 = v3_dot(cam->right, cam->direction),
           k3 = v3_dot(cam->up, cam->direction);
    if (fabs(k1) > 1e-10 || fabs(k2) > 1e-10 || fabs(k3) > 1e-10)
        ev_warning(ev, at, "camera vectors are not perpendicular "
                   "(making look_at the last item may help)");
}

void bld_resolve_camera(const BldCamera *in, RgCamera *out)
{
    static const RgCameraKind kinds[] = {
        [BLD_CAM_PERSPECTIVE] = RG_CAM_PERSPECTIVE, [BLD_CAM_ORTHOGRAPHIC] = RG_CAM_ORTHOGRAPHIC,
        [BLD_CAM_FISHEYE] = RG_CAM_FISHEYE, [BLD_CAM_ULTRA_WIDE_ANGLE] = RG_CAM_ULTRA_WIDE_ANGLE,
        [BLD_CAM_OMNIMAX] = RG_CAM_OMNIMAX, [BLD_CAM_PANORAMIC] = RG_CAM_PANORAMIC,
        [BLD_CAM_CYLINDER] = RG_CAM_CYLINDER, [BLD_CAM_SPHERICAL] = RG_CAM_SPHERICAL};
    out->kind = kinds[in->type];
    /* spherical: horizontal and vertical angle; the others: the angle (cylinder type) */
    out->angle = in->type == BLD_CAM_SPHERICAL ? in->h_angle : in->angle;
    out->v_angle = in->v_angle;
    out->cyl_type = in->cyl_type;
    out->normal = in->normal;
    out->location = in->location;
    out->direction = in->direction;
    out->right = in->right;
    out->up = in->up;
    out->aperture = in->aperture;   /* H43: focal blur */
    out->focal_distance = in->focal_dist > 0 ? in->focal_dist : 1.0;
    out->confidence = in->confidence;
    out->variance = in->variance;
    out->blur_samples = in->blur_samples;
    out->blur_samples_min = in->blur_samples_min;
}

/* ---- light_source ------------------------------------------------------------------------ */

/* looks_like { OBJECT }: the object, made no_shadow and moved to the light's position (POV-Ray;
 * checked with the oracle: later light transforms move and turn it too). */
static RgObject *looks_like(Ev *ev, const Ast *block, V3 pos)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const Ast *it = ev_next(ev, &c);
    Value v;
    if (it && it->kind == A_BLOCK && bld_is_object_kw(it->op)) {
        bld_object_value(ev, it, &v);
    } else if (it && ev_is_expr(it)) {
        ev_eval(ev, it, &v);
        if (v.kind == V_OBJECT) v.u.obj = bld_obj_copy(ev, v.u.obj);
    } else {
        ev_error(ev, it ? it->span : block->span, "looks_like needs an object");
    }
    if (v.kind != V_OBJECT)
        ev_error(ev, it->span, "looks_like needs an object, not a %s", ev_kind_name(v.kind));
    const Ast *extra = ev_next(ev, &c);
    if (extra) bld_unexpected(ev, extra, "looks_like");
    RgObject *o = v.u.obj;
    o->flags |= RG_NO_SHADOW;
    Xform t;
    xf_translate(&t, pos);
    bld_xf_object(ev, o, &t);
    return o;
}

/* One size of an area_light grid: POV-Ray truncates it to a whole number, which must be at
 * least 1 (prt also caps it, so that a grid stays allocatable). */
static int area_size(Ev *ev, EvCursor *c, Span at)
{
    double v = ev_next_float(ev, c);
    if (!(v >= 1.0))
        ev_error(ev, at, "area_light size must be greater than zero");
    if (v >= 4097.0)
        ev_error(ev, at, "area_light size %g is too large (at most 4096)", v);
    return (int)v;
}

/* light_source { <Location>, COLOR [spotlight | parallel | shadowless] [point_at V]
 *   [radius F] [falloff F] [tightness F] [fade_distance F] [fade_power F]
 *   [media_interaction B] [media_attenuation B] [area_light ...] [looks_like {}] TRANSFORMS }
 * Spotlight defaults (set by `spotlight`): radius 30, falloff 45, tightness 0; point_at 0.
 * radius/falloff/tightness need spotlight first, point_at needs spotlight or parallel
 * (as in POV-Ray, where they are errors on a standard light source). */
RgLight *bld_light(Ev *ev, const Ast *block)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    BldLight *bl = bld_alloc(ev, sizeof *bl);
    RgLight *l = &bl->l;
    Value iv;
    if (bld_peek_value_of(ev, &c, V_LIGHT, &iv)) {
        l = bld_light_copy(ev, (const RgLight *)iv.u.p);
        bl = (BldLight *)l;
    } else {
        l->kind = RG_LIGHT_POINT;
        l->pos = ev_next_vector(ev, &c);
        RgColor col = bld_next_color(ev, &c);
        l->color = (RgColor){col.r, col.g, col.b, 0, 0};
        l->media_interaction = 1;
        l->adaptive = -1;       /* not given: POV-Ray samples every grid point */
    }
    l->span = block->span;
    int parallel = l->kind == RG_LIGHT_PARALLEL, spot = l->kind == RG_LIGHT_SPOT;
    Span circular_at = {0};
    const Ast *it;
    Xform xf;
    while ((it = ev_next(ev, &c))) {
        if (bld_xform_item(ev, &c, it, &xf)) { bld_xf_light(ev, l, &xf); continue; }
        if (it->kind == A_BLOCK) {
            switch (it->op) {
            case K_looks_like:
                if (bl->looks_like)
                    ev_error(ev, it->span, "only one looks_like is allowed in a light_source");
                bl->looks_like = looks_like(ev, it, l->pos);
                continue;
            case K_projected_through:
                ev_warning(ev, it->span, "projected_through is not supported yet (ignored)");
                continue;
            case K_photons:
                bld_warn_once(ev, BLD_WARN_PHOTONS, it->span, "photons are not supported (ignored)");
                continue;
            default: bld_unexpected(ev, it, "light_source");
            }
        }
        if (it->kind != A_KW) bld_unexpected(ev, it, "light_source");
        switch (it->op) {
        case K_spotlight:
            if (parallel) ev_error(ev, it->span, "parallel spotlights are not supported yet");
            spot = 1;
            l->kind = RG_LIGHT_SPOT;
            l->radius = 30;
            l->falloff = 45;
            l->tightness = 0;
            break;
        case K_parallel:
            if (spot) ev_error(ev, it->span, "parallel spotlights are not supported yet");
            parallel = 1;
            l->kind = RG_LIGHT_PARALLEL;
            break;
        case K_cylinder:
            ev_error(ev, it->span, "cylinder light sources are not supported yet");
        case K_point_at:
            if (!spot && !parallel)
                ev_error(ev, it->span, "'point_at' needs spotlight or parallel before it");
            l->point_at = ev_next_vector(ev, &c);
            break;
        case K_radius: case K_falloff: case K_tightness: {
            if (!spot) ev_error(ev, it->span, "'%s' needs spotlight before it", kw_name(it->op));
            double v = ev_next_float(ev, &c);
            if (it->op == K_radius) l->radius = v;
            else if (it->op == K_falloff) l->falloff = v;
            else l->tightness = v;
            break;
        }
        case K_shadowless: l->shadowless = 1; break;
        case K_fade_distance: l->fade_distance = ev_next_float(ev, &c); break;
        case K_fade_power: l->fade_power = ev_next_float(ev, &c); break;
        case K_media_interaction: l->media_interaction = bld_opt_float(ev, &c, 1) != 0; break;
        case K_media_attenuation: l->media_attenuation = bld_opt_float(ev, &c, 1) != 0; break;
        case K_area_light:      /* area_light AXIS1, AXIS2, SIZE1, SIZE2 (render/area_light.c) */
            l->area_axis1 = ev_next_vector(ev, &c);
            l->area_axis2 = ev_next_vector(ev, &c);
            l->area_size1 = area_size(ev, &c, it->span);
            l->area_size2 = area_size(ev, &c, it->span);
            break;
        case K_adaptive: {      /* any level <= 0 subdivides only where the corners differ */
            double v = ev_next_float(ev, &c);
            l->adaptive = v >= 1 ? (int)d_min(v, 1000) : 0;
            break;
        }
        case K_jitter: l->jitter = 1; break;
        case K_circular: case K_orient: case K_area_illumination:
            /* as in POV-Ray: the flag is kept (an area_light may follow), with a warning when
             * no area_light came before it */
            if (it->op == K_circular) { l->circular = 1; circular_at = it->span; }
            else if (it->op == K_orient) l->orient = 1;
            else l->area_illumination = bld_opt_float(ev, &c, 1) > 0;
            if (l->area_size1 == 0)
                ev_warning(ev, it->span, "'%s' only affects an area_light", kw_name(it->op));
            break;
        default: bld_unexpected(ev, it, "light_source");
        }
    }
    if (l->circular && (l->area_size1 <= 1 || l->area_size2 <= 1))
        ev_error(ev, circular_at.end > circular_at.beg ? circular_at : block->span,
                 "a circular area_light needs more than 1 point on each axis");
    return l;
}

/* ---- global_settings, background ----------------------------------------------------------- */

static void global_settings(Ev *ev, const Ast *block)
{
    RgGlobals *g = &ev->scene->globals;
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (it->kind == A_BLOCK && (it->op == K_radiosity || it->op == K_photons
                                    || it->op == K_subsurface)) {
            ev_warning(ev, it->span, "'%s' in global_settings is not supported (ignored)",
                       kw_name(it->op));
            continue;
        }
        if (it->kind != A_KW) bld_unexpected(ev, it, "global_settings");
        switch (it->op) {
        case K_max_trace_level: {   /* POV-Ray: at least 1, at most 256 (with a warning) */
            int n = (int)ev_next_float(ev, &c);
            if (n < 1) n = 1;
            if (n > 256) {
                ev_warning(ev, c.last, "max_trace_level %d is more than the maximum 256: using 256", n);
                n = 256;
            }
            g->max_trace_level = n;
            break;
        }
        case K_adc_bailout: g->adc_bailout = ev_next_float(ev, &c); break;
        case K_ambient_light: {
            RgColor a = bld_next_color(ev, &c);
            g->ambient_light = (RgColor){a.r, a.g, a.b, 0, 0};
            break;
        }
        case K_assumed_gamma: {
            const Ast *p = ev_peek(ev, &c);
            if (p && p->kind == A_KW && p->op == K_srgb) {
                ev_next(ev, &c);
                g->assumed_gamma = 2.2;       /* sRGB: approximated by 2.2 */
            } else {
                g->assumed_gamma = ev_next_float(ev, &c);
            }
            g->assumed_gamma_set = 1;
            break;
        }
        case K_number_of_waves: {
            int n = (int)ev_next_float(ev, &c);
            if (n <= 0) {
                ev_warning(ev, c.last, "number_of_waves must be greater than 0: changed to 1");
                n = 1;
            }
            g->number_of_waves = n;
            break;
        }
        case K_noise_generator: {
            int n = (int)ev_next_float(ev, &c);
            if (n < 1 || n > 3)
                ev_error(ev, c.last, "noise_generator must be 1, 2 or 3");
            g->noise_generator = n;
            break;
        }
        case K_max_intersections: g->max_intersections = ev_next_float(ev, &c); break;
        case K_mm_per_unit: (void)ev_next_float(ev, &c); break;
        case K_hf_gray_16: (void)bld_opt_float(ev, &c, 1); break;
        case K_irid_wavelength: g->irid_wavelength = bld_next_color(ev, &c); break;
        case K_charset: {
            const Ast *p = ev_next(ev, &c);
            if (!p || p->kind != A_KW || (p->op != K_ascii && p->op != K_utf8 && p->op != K_sys))
                ev_error(ev, p ? p->span : it->span, "charset must be ascii, utf8 or sys");
            break;
        }
        default: bld_unexpected(ev, it, "global_settings");
        }
    }
}

static void background(Ev *ev, const Ast *block)
{
    EvCursor c;
    ev_cursor_init(ev, &c, block);
    RgColor col = bld_next_color(ev, &c);
    const Ast *it = ev_next(ev, &c);
    if (it) bld_unexpected(ev, it, "background");
    ev->scene->background = col;
    ev->scene->background_set = 1;
}

/* ---- entry points ------------------------------------------------------------------------- */

void bld_init(Ev *ev)
{
    if (!ev->scene) ev->scene = arena_alloc(ev->arena, sizeof *ev->scene);
    ev->bld = arena_alloc(ev->arena, sizeof *ev->bld);
    BldState *b = ev->bld;
    RgTexture *t = arena_alloc(ev->arena, sizeof *t);
    RgPigment *p = arena_alloc(ev->arena, sizeof *p);
    p->kind = RG_PIG_SOLID;                    /* black */
    t->pigment = p;
    t->finish = bld_new_finish(ev, NULL);
    b->def_tex = t;
    camera_defaults(&b->cam);

    RgScene *s = ev->scene;
    RgGlobals *g = &s->globals;
    g->max_trace_level = 5;
    g->adc_bailout = 1.0 / 255.0;
    g->ambient_light = (RgColor){1, 1, 1, 0, 0};
    g->assumed_gamma = 0;
    g->assumed_gamma_set = 0;
    if (g->version == 0) g->version = 3.7;
    g->max_intersections = 64;
    g->number_of_waves = 10;
    g->noise_generator = 2;
    s->background = (RgColor){0, 0, 0, 0, 1};  /* 3.7: black, fully transparent (alpha) */
    s->background_set = 0;
    bld_resolve_camera(&b->cam, &s->camera);
}

void bld_toplevel(Ev *ev, const Ast *block)
{
    if (block->kind != A_BLOCK) bld_unexpected(ev, block, "the scene");
    switch (block->op) {
    case K_camera:
        /* every camera block starts from the default camera (checked with the oracle: a
         * second `camera { angle 50 }` does not keep the first one's location) */
        camera_defaults(&ev->bld->cam);
        bld_camera(ev, block, &ev->bld->cam);
        ev->bld->cam_given = 1;
        return;
    case K_global_settings: global_settings(ev, block); return;
    case K_sky_sphere: bld_sky_sphere(ev, block); return;      /* eval/bld_material.c */
    case K_default:   /* old syntax, still accepted by POV-Ray 3.7 */
        ev_warning(ev, block->span, "'default' should be '#default'");
        bld_default(ev, block);
        return;
    case K_background: background(ev, block); return;
    case K_fog: bld_fog(ev, block); return;            /* eval/bld_fog.c */
    case K_rainbow: bld_rainbow(ev, block); return;    /* eval/bld_rainbow.c (H44) */
    case K_media:
        ev_error(ev, block->span, "%s is not supported yet", kw_name(block->op));
    default: break;
    }
    if (!bld_is_object_kw(block->op))
        ev_error(ev, block->span, "expected an object or a directive, not '%s'", kw_name(block->op));
    Value v;
    bld_object_value(ev, block, &v);
    if (v.kind == V_LIGHT) bld_place_light(ev, (RgLight *)v.u.p);
    else bld_place_object(ev, v.u.obj);
}

void bld_block_value(Ev *ev, const Ast *block, Value *out)
{
    memset(out, 0, sizeof *out);
    if (block->kind != A_BLOCK) bld_unexpected(ev, block, "a value");
    if (bld_is_object_kw(block->op)) {
        bld_object_value(ev, block, out);
        return;
    }
    switch (block->op) {
    case K_pigment: out->kind = V_PIGMENT; out->u.pig = bld_pigment(ev, block, NULL); return;
    case K_normal: out->kind = V_NORMAL; out->u.nrm = bld_normal(ev, block, NULL); return;
    case K_finish: out->kind = V_FINISH; out->u.fin = bld_finish_block(ev, block, NULL); return;
    case K_texture: out->kind = V_TEXTURE; out->u.tex = bld_texture(ev, block); return;
    case K_interior: out->kind = V_INTERIOR; out->u.inter = bld_interior(ev, block, NULL); return;
    case K_material: out->kind = V_MATERIAL; out->u.p = bld_material(ev, block, NULL); return;
    case K_transform: out->kind = V_TRANSFORM; out->u.xf = bld_transform_block(ev, block); return;
    case K_camera: {
        BldCamera *cam = bld_alloc(ev, sizeof *cam);
        camera_defaults(cam);
        bld_camera(ev, block, cam);
        out->kind = V_CAMERA;
        out->u.p = cam;
        return;
    }
    case K_color_map: case K_colour_map: case K_pigment_map: case K_normal_map:
    case K_slope_map: case K_texture_map: case K_material_map: case K_density_map:
    case K_media: case K_density: case K_spline: case K_fog: case K_sky_sphere: case K_rainbow:
        /* kept unevaluated until the features that use them exist (textures issue) */
        out->kind = V_BUILDER;
        out->n = block->op;
        out->u.p = (void *)block;
        return;
    default:
        ev_error(ev, block->span, "'%s' cannot be used as a value", kw_name(block->op));
    }
}

const Ast *bld_inherited_block(Ev *ev, EvCursor *c, int kw, int depth)
{
    const Ast *p = ev_peek(ev, c);
    if (!p || (p->kind != A_IDENT && p->kind != A_INDEX))
        return NULL;
    Value v;
    ev_eval(ev, p, &v);
    if (v.kind == V_BUILDER && v.n == kw) {
        ev_next(ev, c);
        if (depth > 32) ev_error(ev, p->span, "%s identifiers nested too deeply", kw_name(kw));
        return (const Ast *)v.u.p;
    }
    if (v.kind != V_FLOAT && v.kind != V_VECTOR && v.kind != V_COLOR)
        ev_error(ev, p->span, "expected a %s identifier, not %s", kw_name(kw), ev_kind_name(v.kind));
    return NULL;
}

/* ---- the solid objects that fog and rainbows skip ------------------------------------------ */

typedef struct Ids { const void **v; int n, cap; Ev *ev; } Ids;

static void add_id(Ids *s, const void *id)
{
    if (s->n == s->cap) {
        int cap = s->cap ? s->cap * 2 : 16;
        const void **v = bld_alloc(s->ev, sizeof *v * (size_t)cap);
        if (s->n) memcpy(v, s->v, sizeof *v * (size_t)s->n);
        s->v = v;
        s->cap = cap;
    }
    s->v[s->n++] = id;
}

/* The interior identities a ray can carry (render/trace.c rt_interiors_for: the interior, or
 * the object itself when it has none) of o and its children that are not hollow. */
static void solid_ids(const RgObject *o, Ids *s)
{
    if (!(o->flags & RG_HOLLOW))
        add_id(s, o->interior ? (const void *)o->interior : (const void *)o);
    for (int i = 0; i < o->nkids; i++)
        solid_ids(o->kids[i], s);
}

static int cmp_ptr(const void *a, const void *b)
{
    uintptr_t x = (uintptr_t)*(const void *const *)a, y = (uintptr_t)*(const void *const *)b;
    return x < y ? -1 : x > y;
}

void bld_finish(Ev *ev)
{
    RgScene *s = ev->scene;
    bld_resolve_camera(&ev->bld->cam, &s->camera);
    if (s->nfogs == 0 && s->nrainbows == 0)
        return;
    Ids ids = {NULL, 0, 0, ev};
    for (int i = 0; i < s->nobjects; i++)
        solid_ids(s->objects[i], &ids);
    if (ids.n) qsort(ids.v, (size_t)ids.n, sizeof *ids.v, cmp_ptr);
    s->solid_ids = ids.n ? ids.v : NULL;
    s->nsolid = ids.n;
}
