/* roots.c: real roots of a polynomial inside an interval.
 *
 * The idea is the one torus.c uses, for any degree: between two
 * consecutive real roots of the derivative a polynomial is monotone, so it
 * has at most one root there, and a sign change brackets it. The
 * derivative's roots come from the same procedure one degree down, ending
 * at a quadratic solved in the cancellation-free product form. Each
 * bracketed root is polished by Newton steps that fall back to bisection
 * whenever a step would leave the bracket, so the iteration always
 * converges and never produces a NaN. Unlike a closed-form cubic or quartic
 * this keeps full precision near double roots, and unlike Sturm sequences
 * it needs no division of polynomials.
 */
#include <math.h>
#include "geometry/roots.h"

double roots_eval(const double *c, int n, double x)
{
	double p = c[n];
	for (int i = n - 1; i >= 0; i--)
		p = p * x + c[i];
	return p;
}

static double eval_d(const double *c, int n, double x, double *deriv)
{
	double p = c[n], dp = 0;
	for (int i = n - 1; i >= 0; i--) {
		dp = dp * x + p;
		p = p * x + c[i];
	}
	*deriv = dp;
	return p;
}

/* The one root in [lo, hi], where f(lo) = flo and f(hi) differ in sign. */
static double bracketed(const double *c, int n, double lo, double hi, double flo)
{
	double x = 0.5 * (lo + hi);
	for (int it = 0; it < 200; it++) {
		double d, f = eval_d(c, n, x, &d);
		if (f == 0)
			return x;
		if ((f < 0) == (flo < 0))
			lo = x;
		else
			hi = x;
		double nx = d != 0 ? x - f / d : 0.5 * (lo + hi);
		if (!(nx > lo && nx < hi))
			nx = 0.5 * (lo + hi);
		if (nx == x || hi - lo <= 4e-16 * fmax(fabs(lo), fabs(hi)))
			return nx;
		x = nx;
	}
	return x;
}

/* Drop leading terms that cannot matter anywhere in [-x, x]: each term is
 * weighed by its size at x, so that the test does not depend on the units
 * of the variable. */
static int trim(const double *c, int n, double x)
{
	double big = 0, xk = 1, w[ROOTS_MAX_DEGREE + 1];
	if (!(x > 0) || !isfinite(x))
		x = 1;
	for (int i = 0; i <= n; i++) {
		w[i] = fabs(c[i]) * xk;
		big = fmax(big, w[i]);
		xk *= x;
	}
	while (n > 0 && !(w[n] > 1e-15 * big))
		n--;
	return n;
}

int roots_in(const double *c, int n, double lo, double hi, double *out)
{
	if (!(lo <= hi))
		return 0;
	n = trim(c, n, fmax(fabs(lo), fabs(hi)));
	if (n <= 0)
		return 0;
	if (n == 1) {
		double x = -c[0] / c[1];
		if (x >= lo && x <= hi) {
			out[0] = x;
			return 1;
		}
		return 0;
	}
	if (n == 2) {
		double a = c[2], b = 0.5 * c[1], cc = c[0];
		double disc = b * b - a * cc;
		if (disc < 0)
			return 0;
		double q = -(b + copysign(sqrt(disc), b));
		double r0, r1;
		if (q == 0) {
			r0 = r1 = 0;
		} else {
			r0 = q / a;
			r1 = cc / q;
		}
		if (r0 > r1) { double t = r0; r0 = r1; r1 = t; }
		int k = 0;
		if (r0 >= lo && r0 <= hi) out[k++] = r0;
		if (r1 >= lo && r1 <= hi && (k == 0 || r1 != out[k - 1])) out[k++] = r1;
		return k;
	}
	double dc[ROOTS_MAX_DEGREE];
	for (int i = 1; i <= n; i++)
		dc[i - 1] = i * c[i];
	double edges[ROOTS_MAX_DEGREE + 2];
	int ne = 0;
	edges[ne++] = lo;
	int nc = roots_in(dc, n - 1, lo, hi, edges + 1);
	ne += nc;
	edges[ne++] = hi;
	int nr = 0;
	double fa = roots_eval(c, n, edges[0]);
	if (fa == 0)
		out[nr++] = edges[0];
	for (int i = 0; i + 1 < ne && nr < n; i++) {
		double a = edges[i], b = edges[i + 1];
		double fb = roots_eval(c, n, b);
		if (fb == 0) {
			if (nr == 0 || out[nr - 1] != b)
				out[nr++] = b;
		} else if (fa != 0 && (fa < 0) != (fb < 0)) {
			out[nr++] = bracketed(c, n, a, b, fa);
		}
		fa = fb;
	}
	return nr;
}
