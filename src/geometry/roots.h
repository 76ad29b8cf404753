/* roots.h: real roots of polynomials on an interval (roots.c), shared by
 * the shapes whose surfaces are polynomial along a ray or a curve. */
#ifndef SNELL_ROOTS_H
#define SNELL_ROOTS_H

/* Degrees up to ROOTS_MAX_DEGREE (POV-Ray's poly goes to 35). */
#define ROOTS_MAX_DEGREE 35

/* c[0] + c[1] x + ... + c[n] x^n at x (Horner). */
double roots_eval(const double *c, int n, double x);

/* The real roots of c (degree n, coefficients low to high) in [lo, hi],
 * increasing, each once (a root where the polynomial touches zero without
 * crossing is found when the value there is exactly 0 or changes sign
 * between the roots of the derivative around it). Leading coefficients
 * that are zero, or negligible against the largest, are dropped. Returns
 * the count (at most n); never NaN for finite input. */
int roots_in(const double *c, int n, double lo, double hi, double *out);

#endif
