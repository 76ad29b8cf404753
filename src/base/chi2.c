/* chi2.c: the inverse of the chi-square distribution's upper tail, which
 * POV-Ray's confidence tests use (focal blur's and media's sample
 * thresholds): Cephes' chdtri, written anew as a bisection on the
 * regularised upper incomplete gamma function.
 */
#include <math.h>
#include "base/chi2.h"

/* Regularised upper incomplete gamma Q(a, x). */
static double gamma_q(double a, double x)
{
	if (x <= 0)
		return 1;
	double lg = a * log(x) - x - lgamma(a);
	if (x < a + 1) {
		double term = 1 / a, sum = term;
		for (int n = 1; n < 1000 && fabs(term) > fabs(sum) * 1e-15; n++) {
			term *= x / (a + n);
			sum += term;
		}
		return 1 - sum * exp(lg);
	}
	/* continued fraction (modified Lentz) */
	double b = x + 1 - a, c = 1e300, d = 1 / b, h = d;
	for (int i = 1; i < 1000; i++) {
		double an = -i * (i - a);
		b += 2;
		d = an * d + b;
		if (fabs(d) < 1e-300)
			d = 1e-300;
		c = b + an / c;
		if (fabs(c) < 1e-300)
			c = 1e-300;
		d = 1 / d;
		double del = d * c;
		h *= del;
		if (fabs(del - 1) < 1e-15)
			break;
	}
	return exp(lg) * h;
}

/* The x at which the chi-square distribution with df degrees of freedom
 * has upper tail y (Cephes' chdtri, which POV-Ray calls). */
double chi2_upper_inverse(double df, double y)
{
	double lo = 0, hi = df > 1 ? df : 1;
	while (gamma_q(df / 2, hi / 2) > y)
		hi *= 2;
	for (int i = 0; i < 200; i++) {
		double mid = (lo + hi) / 2;
		if (gamma_q(df / 2, mid / 2) > y)
			lo = mid;
		else
			hi = mid;
	}
	return (lo + hi) / 2;
}
