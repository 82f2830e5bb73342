/* camera.c — primary rays: POV-Ray 3.7's camera types (perspective, orthographic, fisheye,
 * ultra_wide_angle, omnimax, panoramic, cylinder 1-4, spherical) through pixel centres. */
#include "render/trace.h"
#include "render/pattern.h"

#define CAM_PI 3.14159265358979323846

/* v turned by `angle` radians about the unit axis a (right-hand rule in x, y, z numbers, the
 * way POV-Ray's axis rotation turns a vector). */
static V3 axis_turn(V3 v, V3 a, double angle)
{
    double c = cos(angle), s = sin(angle);
    return v3_add(v3_add(v3_scale(v, c), v3_scale(a, v3_dot(a, v) * (1.0 - c))),
                  v3_scale(v3_cross(a, v), s));
}

/* The ray along the polar angle theta from the unit direction, turned toward the image-plane
 * angle phi (0 along right, pi/2 along up): fisheye and omnimax. */
static V3 polar_dir(V3 r, V3 u, V3 d, double phi, double theta)
{
    double st = sin(theta);
    return v3_add(v3_add(v3_scale(r, cos(phi) * st), v3_scale(u, sin(phi) * st)),
                  v3_scale(d, cos(theta)));
}

/* The angle in the image plane of (x, y), radius rad > 0, as POV-Ray takes it (asin of y/rad,
 * mirrored for x < 0). */
static double plane_angle(double x, double y, double rad)
{
    if (rad == 0.0) return 0.0;
    return x < 0.0 ? CAM_PI - asin(y / rad) : asin(y / rad);
}

/* POV-Ray maps the image to [-0.5, 0.5] on both axes, x to the right and y downward in pixels
 * (so up in the image plane is 0.5 - py/height). Measured against povray 3.7: pixel i is
 * sampled at its centre, i + 0.5.
 *
 * perspective, orthographic: right and up carry the aspect ratio and handedness, direction
 *   the zoom (see scene.h).
 * The others use unit right/up/direction (R, U, D) and the given lengths |right|, |up| as:
 *   fisheye: (x, y) = (2 sx |right|, 2 sy |up|), r = |(x, y)|; no ray outside r = 1; the ray
 *     is at polar angle r * angle/2 from D, toward the image-plane angle of (x, y).
 *   omnimax: (x, y) = (2 sx, 2 sy) fitted by aspect = |right|/|up| (1.283458 is the OMNIMAX
 *     frame's), r as fisheye, polar angle 1.411269 r - 0.09439 r^3 + 0.25674 r^5 (rad); no
 *     ray outside r = 1 nor more than 45 degrees below the projection axis.
 *   ultra_wide_angle: h = sx * angle, v = sy * angle * |up|/|right|;
 *     dir = sin h R + sin v U + cos h cos v D.
 *   cylinder 1 (vertical axis): h = sx * angle; dir = sin h R + sy |up| U + cos h D.
 *   cylinder 2 (horizontal axis): v = sy * angle; dir = sx |right| R + sin v U + cos v D.
 *   cylinder 3, 4: as 1, 2 but the linear coordinate moves the origin along U (3) or R (4).
 * And with right/up/direction as given (not made unit):
 *   panoramic: a = (0.5 - sx) * pi, b = sy * pi; dir = cos a right + tan b up + sin a direction.
 *   spherical: direction turned about right by -sy * v_angle, then about up by sx * angle.
 * The camera normal perturbs the unit direction, the pattern evaluated at <x, y, 0> where x,
 * y are the type's last image coordinates (sx, sy for perspective; angles in radians for the
 * angular types). Returns 0 when POV-Ray traces no ray for the point (the pixel is then
 * black and fully transparent). */
int rt_camera_ray(const RgCamera *cam, int width, int height, double px, double py, RtRay *ray)
{
    double sx = px / (double)width - 0.5;
    double sy = 0.5 - py / (double)height;
    double x0 = sx, y0 = sy, deg = CAM_PI / 180.0, lr = 1.0, lu = 1.0;
    V3 r = cam->right, u = cam->up, d = cam->direction;
    if (cam->kind != RG_CAM_PERSPECTIVE && cam->kind != RG_CAM_ORTHOGRAPHIC) {
        lr = v3_len(r);
        lu = v3_len(u);
        r = v3_norm(r);
        u = v3_norm(u);
        d = v3_norm(d);
    }
    ray->o = cam->location;
    switch (cam->kind) {
    case RG_CAM_ORTHOGRAPHIC:
        ray->o = v3_add(cam->location, v3_add(v3_scale(cam->right, sx), v3_scale(cam->up, sy)));
        ray->d = cam->direction;
        break;
    case RG_CAM_FISHEYE: {
        double x = 2.0 * sx * lr, y = 2.0 * sy * lu, rad = sqrt(x * x + y * y);
        if (rad > 1.0) return 0;
        x0 = plane_angle(x, y, rad);
        y0 = rad * cam->angle * (CAM_PI / 360.0);
        ray->d = polar_dir(r, u, d, x0, y0);
        break;
    }
    case RG_CAM_OMNIMAX: {
        double x = 2.0 * sx, y = 2.0 * sy, aspect = lr / lu, frame = 1.283458;
        if (aspect > 1.0) {
            if (aspect > frame) {
                x *= aspect / frame;
                y = (y - 1.0) / frame + 1.0;
            } else
                y = (y - 1.0) / aspect + 1.0;
        } else
            y /= aspect;
        double rad = sqrt(x * x + y * y);
        if (rad > 1.0) return 0;
        x0 = plane_angle(x, y, rad);
        double r3 = rad * rad * rad;
        y0 = 1.411269 * rad - 0.09439 * r3 + 0.25674 * r3 * rad * rad;
        if (sin(x0) * sin(y0) < tan(135.0 * deg) * cos(y0)) return 0;
        ray->d = polar_dir(r, u, d, x0, y0);
        break;
    }
    case RG_CAM_PANORAMIC: {
        x0 = (0.5 - sx) * CAM_PI;
        y0 = sy * CAM_PI;
        double ty;
        if (fabs(CAM_PI / 2 - fabs(y0)) < 1e-10) ty = y0 > 0 ? 2e10 : -2e10;
        else ty = tan(y0);
        ray->d = v3_add(v3_add(v3_scale(cam->right, cos(x0)), v3_scale(cam->up, ty)),
                        v3_scale(cam->direction, sin(x0)));
        break;
    }
    case RG_CAM_ULTRA_WIDE_ANGLE:
        x0 = sx * cam->angle * deg;
        y0 = sy * cam->angle * (lu / lr) * deg;
        ray->d = v3_add(v3_add(v3_scale(r, sin(x0)), v3_scale(u, sin(y0))),
                        v3_scale(d, cos(x0) * cos(y0)));
        break;
    case RG_CAM_CYLINDER:
        if (cam->cyl_type == 1 || cam->cyl_type == 3) {
            x0 = sx * cam->angle * deg;
            y0 = sy * lu;
            ray->d = v3_add(v3_scale(r, sin(x0)), v3_scale(d, cos(x0)));
            if (cam->cyl_type == 1) ray->d = v3_madd(ray->d, u, y0);
            else ray->o = v3_madd(cam->location, u, y0);
        } else {
            y0 = sy * cam->angle * deg;
            x0 = sx * lr;
            ray->d = v3_add(v3_scale(u, sin(y0)), v3_scale(d, cos(y0)));
            if (cam->cyl_type == 2) ray->d = v3_madd(ray->d, r, x0);
            else ray->o = v3_madd(cam->location, r, x0);
        }
        break;
    case RG_CAM_SPHERICAL:
        y0 = sy * cam->v_angle * deg;
        x0 = sx * cam->angle * deg;
        ray->d = axis_turn(axis_turn(cam->direction, r, -y0), u, x0);
        break;
    default:    /* perspective */
        ray->d = v3_add(cam->direction, v3_add(v3_scale(cam->right, sx), v3_scale(cam->up, sy)));
        break;
    }
    ray->d = v3_norm(ray->d);
    /* camera normal: POV-Ray perturbs the unit direction like a surface normal, the pattern
     * evaluated at the image-plane point <x0, y0, 0> (no surface context) */
    if (cam->normal && cam->normal->pattern)
        ray->d = rt_normal_perturb(cam->normal, v3(x0, y0, 0.0), ray->d, NULL);
    return 1;
}
