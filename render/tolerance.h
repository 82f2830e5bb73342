/* tolerance.h — every numeric tolerance of prt in one place, starting from POV-Ray 3.7's values. */
#ifndef PRT_TOLERANCE_H
#define PRT_TOLERANCE_H

/* Smallest distance along a ray at which a hit counts (POV-Ray: EPSILON-like per shape,
 * MIN_ISECT_DEPTH). Spawned rays start at the hit point and ignore hits closer than this. */
#define TOL_MIN_ISECT   1.0e-4
#define TOL_EPSILON     1.0e-10    /* generic "is zero" for determinants, ray-plane parallels */
#define TOL_SPHERE      1.0e-6     /* POV-Ray 3.7 sphere.cpp DEPTH_TOLERANCE is 1.0e-6 */
#define TOL_BOX         1.0e-6     /* POV-Ray box DEPTH_TOLERANCE */
#define TOL_PLANE       1.0e-6
#define TOL_CYLINDER    1.0e-9     /* POV-Ray 3.7 cone.cpp Cone_Tolerance (cones and cylinders) */
#define TOL_QUADRIC     1.0e-6     /* POV-Ray 3.7 quadric.cpp DEPTH_TOLERANCE */
#define TOL_TORUS       1.0e-4     /* POV-Ray 3.7 torus.cpp DEPTH_TOLERANCE */
#define TOL_MAX_DIST    1.0e7      /* POV-Ray drops intersections beyond this (MAX_DISTANCE) */
#define TOL_INSIDE      1.0e-6     /* inside tests for CSG */

#endif
