/* roots.h — polynomial root finding: stable quadratic and a Sturm-sequence solver for the torus. */
#ifndef PRT_ROOTS_H
#define PRT_ROOTS_H

/* Real roots of a t^2 + b t + c = 0 in ascending order (a may be 0: linear); returns count 0..2.
 * Uses q = -0.5 (b + sign(b) sqrt(disc)) so neither root suffers cancellation. */
int rt_solve_quadratic(double a, double b, double c, double out[2]);

/* Real roots in (lo, hi) of the polynomial c[0] t^n + c[1] t^(n-1) + ... + c[n] (n <= 6),
 * ascending, found by Sturm-sequence isolation and bracketed Newton/bisection refinement.
 * Returns the count (each distinct root once). */
int rt_solve_poly_sturm(const double *c, int n, double lo, double hi, double *out);

#endif
