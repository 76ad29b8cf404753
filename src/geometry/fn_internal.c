/* fn_internal.c: POV-Ray 3.7's internal functions (`internal(N)`, which
 * functions.inc names f_sphere, f_torus, ...), by their numbers.
 *
 * Each takes x, y, z and then its own parameters in vars[], in the order
 * functions.inc documents; the formulas are POV-Ray's (many clamp their
 * value to [-10, 10] after scaling by the first parameter, "field
 * strength"). Numbers without an entry here are reported by the language
 * as not supported yet.
 */
#include "geometry/function.h"

#include <math.h>
#include <stddef.h>

#define X (v[0])
#define Y (v[1])
#define Z (v[2])
#define P(i) (v[3 + (i)])

static double clamp10(double strength, double r)
{
	double s = strength * r;
	if (s < -10)
		s = -10;
	return s > 10 ? 10 : s;
}

static double f_bicorn(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z, a2 = P(1) * P(1);
	double q = x2 + z2 + 2 * P(1) * Y - a2;
	return clamp10(P(0), y2 * (a2 - (x2 + z2)) - q * q);
}

static double f_bifolia(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, z2 = Z * Z, s = x2 + Y * Y + z2;
	return clamp10(P(0), -(s * s - P(1) * (x2 + z2) * Y));
}

static double f_blob2(const double *v, const FnProg *f)
{
	(void)f;
	double y2 = Y * Y, z2 = Z * Z, dx = X - P(0);
	double r = exp(-(X * X + y2 + z2) * P(1)) + exp(-(dx * dx + y2 + z2) * P(1));
	return P(3) - r * P(2);
}

static double f_crossed_trough(const double *v, const FnProg *f)
{
	(void)f;
	return clamp10(P(0), X * X * Z * Z - Y);
}

static double f_cubic_saddle(const double *v, const FnProg *f)
{
	(void)f;
	return clamp10(P(0), -(X * X * X - Y * Y * Y - Z));
}

static double f_ellipsoid(const double *v, const FnProg *f)
{
	(void)f;
	return sqrt(X * X * P(0) * P(0) + Y * Y * P(1) * P(1) + Z * Z * P(2) * P(2));
}

static double f_glob(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X;
	return clamp10(P(0), 0.5 * x2 * x2 * X + 0.5 * x2 * x2 - (Y * Y + Z * Z));
}

static double f_heart(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z, s = 2 * x2 + y2 + z2 - 1;
	return clamp10(P(0), -(s * s * s - 0.1 * x2 * z2 * Z - y2 * z2 * Z));
}

static double f_paraboloid(const double *v, const FnProg *f)
{
	(void)f;
	return clamp10(P(0), -(X * X - Y + Z * Z));
}

static double f_ph(const double *v, const FnProg *f)
{
	(void)f;
	return atan2(sqrt(X * X + Z * Z), Y);
}

static double f_pillow(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return clamp10(P(0), x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2));
}

static double f_quartic_cylinder(const double *v, const FnProg *f)
{
	(void)f;
	double s = X * X + Z * Z, b2 = P(2) * P(2);
	return clamp10(P(0), -(s * Y * Y + b2 * s - b2 * P(1) * P(1)));
}

static double f_r(const double *v, const FnProg *f)
{
	(void)f;
	return sqrt(X * X + Y * Y + Z * Z);
}

static double f_rounded_box(const double *v, const FnProg *f)
{
	(void)f;
	/* distance to the box shrunk by the radius P0, minus the radius */
	double r = P(0), h[3] = {P(1) - r, P(2) - r, P(3) - r}, q[3] = {X, Y, Z}, s = 0;
	for (int i = 0; i < 3; i++) {
		double hi = q[i] < h[i] ? 0 : q[i] - h[i];
		double lo = q[i] > -h[i] ? 0 : -h[i] - q[i];
		double d = hi > lo ? hi : lo;
		s += d * d;
	}
	return -r + sqrt(s) - 1e-6;
}

static double f_sphere(const double *v, const FnProg *f)
{
	(void)f;
	return -P(0) + sqrt(X * X + Y * Y + Z * Z);
}

static double f_spikes_2d(const double *v, const FnProg *f)
{
	(void)f;
	return -(P(0) * cos(P(1) * X) * cos(P(2) * Z) * exp(-P(3) * (X * X + Z * Z)) - Y);
}

static double f_steiners_roman(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return clamp10(P(0), -(x2 * y2 + x2 * z2 + y2 * z2 + X * Y * Z));
}

static double f_superellipsoid(const double *v, const FnProg *f)
{
	(void)f;
	double e = P(0), n = P(1);
	double xy = pow(pow(fabs(X), 2 / e) + pow(fabs(Y), 2 / e), e / n);
	return 1 - pow(xy + pow(fabs(Z), 2 / n), n * 0.5);
}

static double f_th(const double *v, const FnProg *f)
{
	(void)f;
	return atan2(X, Z);
}

static double f_torus(const double *v, const FnProg *f)
{
	(void)f;
	double d = sqrt(X * X + Z * Z) - P(0);
	return -P(1) + sqrt(d * d + Y * Y);
}

static double f_torus2(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z, a = P(1) * P(1), b = P(2) * P(2);
	double r = x2 * x2 + y2 * y2 + z2 * z2 + 2 * x2 * y2 + 2 * x2 * z2 + 2 * y2 * z2 - 2 * (a + b) * x2 +
	           2 * (a - b) * y2 - 2 * (a + b) * z2 + (a - b) * (a - b);
	return clamp10(P(0), -r);
}

static double f_torus_gumdrop(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z, yz = y2 + z2;
	return clamp10(P(0), -(4 * (x2 * x2 + yz * yz) + 17 * x2 * yz - 20 * (x2 + y2 + z2) + 17));
}

static double f_umbrella(const double *v, const FnProg *f)
{
	(void)f;
	return clamp10(P(0), -(X * X - Y * Z * Z));
}

static double f_witch_of_agnesi(const double *v, const FnProg *f)
{
	(void)f;
	return clamp10(P(0), -(P(1) * (Y - 1) + (X * X + Z * Z) * Y));
}

static const struct { int n; FnNative fn; int nparams; } table[] = {
	{4, f_bicorn, 2},
	{5, f_bifolia, 2},
	{7, f_blob2, 4},
	{11, f_crossed_trough, 1},
	{12, f_cubic_saddle, 1},
	{17, f_ellipsoid, 3},
	{22, f_glob, 1},
	{23, f_heart, 1},
	{45, f_paraboloid, 1},
	{47, f_ph, 0},
	{48, f_pillow, 1},
	{56, f_quartic_cylinder, 3},
	{57, f_r, 0},
	{60, f_rounded_box, 4},
	{61, f_sphere, 1},
	{63, f_spikes_2d, 4},
	{65, f_steiners_roman, 1},
	{68, f_superellipsoid, 2},
	{69, f_th, 0},
	{70, f_torus, 2},
	{71, f_torus2, 3},
	{72, f_torus_gumdrop, 1},
	{73, f_umbrella, 1},
	{74, f_witch_of_agnesi, 2},
};

FnNative fn_internal(int n, int *nparams)
{
	for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
		if (table[i].n == n) {
			*nparams = table[i].nparams + 3;
			return table[i].fn;
		}
	*nparams = 0;
	return NULL;
}
