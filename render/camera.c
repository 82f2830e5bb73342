/* camera.c — primary rays: POV-Ray's perspective and orthographic projections through pixel centres. */
#include "render/trace.h"
#include "render/pattern.h"

/* POV-Ray maps the image to [-0.5, 0.5] on both axes, x to the right and y downward in pixels
 * (so up in the image plane is 0.5 - py/height); right and up already carry the aspect ratio
 * and handedness. Measured against povray 3.7: pixel i is sampled at its centre, i + 0.5. */
void rt_camera_ray(const RgCamera *cam, int width, int height, double px, double py, RtRay *ray)
{
    double sx = px / (double)width - 0.5;
    double sy = 0.5 - py / (double)height;
    if (cam->kind == RG_CAM_ORTHOGRAPHIC) {
        ray->o = v3_add(cam->location, v3_add(v3_scale(cam->right, sx), v3_scale(cam->up, sy)));
        ray->d = v3_norm(cam->direction);
    } else {
        ray->o = cam->location;
        ray->d = v3_norm(v3_add(cam->direction, v3_add(v3_scale(cam->right, sx), v3_scale(cam->up, sy))));
    }
    /* camera normal: POV-Ray perturbs the unit direction like a surface normal, the pattern
     * evaluated at the image-plane point <sx, sy, 0> (no surface context) */
    if (cam->normal && cam->normal->pattern)
        ray->d = rt_normal_perturb(cam->normal, v3(sx, sy, 0.0), ray->d, NULL);
}
