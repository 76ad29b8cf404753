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
#include <stdbool.h>
#include <stddef.h>

#define X (v[0])
#define Y (v[1])
#define Z (v[2])
#define P(i) (v[3 + (i)])

static const double FN_PI = 3.14159265358979323846;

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

static double f_blob(const double *v, const FnProg *f)
{
	(void)f;
	double y2 = Y * Y, z2 = Z * Z, h = P(0) * 0.5;
	double a = ((X + h) * (X + h) + y2 + z2) * P(2) * P(2);
	double b = ((X - h) * (X - h) + y2 + z2) * P(4) * P(4);
	if (a > 1)
		a = 1;
	if (b > 1)
		b = 1;
	return -(P(1) * (1 - a) * (1 - a) + P(3) * (1 - b) * (1 - b));
}

static double f_comma(const double *v, const FnProg *f)
{
	(void)f;
	double x = X, a = P(0);
	if (x == 0 && Z == 0)
		x = 0.0001;
	double th = atan2(Z, x);
	double r = sqrt((x + a * 0.25) * (x + a * 0.25) + Z * Z);
	double t = cos(th * 0.5) * a * 0.5 - sqrt((r - a * 0.75) * (r - a * 0.75) + Y * Y);
	if (Z < t)
		t = Z;
	double s = a * 0.5 - sqrt((x - a * 0.5) * (x - a * 0.5) + Z * Z + Y * Y);
	return -(t > s ? t : s);
}

/* the three axis-stretched Gaussians of f_cross_ellipsoids and friends */
static void three_gauss(const double *v, double g[3])
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	g[0] = exp(-(x2 * P(0) + y2 * P(0) + z2) * P(1));
	g[1] = exp(-(x2 * P(0) + y2 + z2 * P(0)) * P(1));
	g[2] = exp(-(x2 + y2 * P(0) + z2 * P(0)) * P(1));
}

static double f_cross_ellipsoids(const double *v, const FnProg *f)
{
	(void)f;
	double g[3];
	three_gauss(v, g);
	double r = g[0] > g[1] ? g[0] : g[1];
	r = r > g[2] ? r : g[2];
	return P(3) - r * P(2);
}

static double f_flange_cover(const double *v, const FnProg *f)
{
	(void)f;
	double g[3];
	three_gauss(v, g);
	return P(3) - (g[0] + g[1] + g[2]) * P(2);
}

static double f_isect_ellipsoids(const double *v, const FnProg *f)
{
	(void)f;
	double g[3];
	three_gauss(v, g);
	double r = g[0] < g[1] ? g[0] : g[1];
	r = r < g[2] ? r : g[2];
	return P(3) - r * P(2);
}

static double cushion_odd(const double *v)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return z2 * x2 - z2 * z2 - 2 * Z * x2 + 2 * z2 * Z + x2 - z2 - (x2 - Z) * (x2 - Z) - y2 * y2 -
	       2 * x2 * y2 - y2 * z2 + 2 * y2 * Z + y2;
}

static double f_cushion(const double *v, const FnProg *f)
{
	(void)f;
	return clamp10(P(0), cushion_odd(v));
}

static double f_odd(const double *v, const FnProg *f)
{
	(void)f;
	return clamp10(P(0), cushion_odd(v));
}

static double f_devils_curve(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return clamp10(P(0), -(x2 * x2 + 2 * x2 * z2 - 0.36 * x2 - y2 * y2 + 0.25 * y2 + z2 * z2));
}

static double f_dupin_cyclid(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z, d2 = P(5) * P(5);
	double b2 = P(2) * P(2), c2 = P(4) * P(4);
	double p1 = b2 - c2 - (P(3) + P(1)) * (P(3) + P(1));
	double p2 = b2 - c2 - (P(3) - P(1)) * (P(3) - P(1));
	double m2 = P(3) * P(3), a2 = P(1) * P(1), s = x2 + y2 + z2;
	double r = p1 * p2 * (x2 * x2 + y2 * y2 + z2 * z2) + 2 * (p1 * p2 * (x2 * y2 + x2 * z2 + y2 * z2)) +
	           2 * d2 * ((-c2 - m2 + b2 + a2) * (2 * X * P(3) + 2 * Y * P(4) - d2) - 4 * P(4) * b2 * Y) * s +
	           4 * d2 * d2 * (P(3) * X + P(4) * Y) * (-d2 + P(4) * Y + P(3) * X) + 4 * d2 * d2 * a2 * y2 +
	           d2 * d2 * d2 * d2;
	return clamp10(P(0), -r);
}

static double f_enneper(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z = Z;
	if (fabs(z) < 0.2)
		z = 0.2;
	double z2 = z * z;
	/* POV-Ray's constants 2/3, 1/4, 8/9 and 2/9 are integer divisions: 0 */
	double r = (y2 - x2) / (2 * z) + 2 * z2 / 9;
	double r2 = (y2 - x2) / (4 * z);
	return clamp10(P(0), -(r * r * r - 6 * r2 * r2));
}

static double f_folium_surface(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return clamp10(P(0), (y2 + z2) * (1 + (P(2) - 4 * P(1)) * X) + x2 * (1 + P(2)));
}

static double f_helix1(const double *v, const FnProg *f)
{
	(void)f;
	double x = X, z = Z, r = sqrt(x * x + z * z), r2;
	if (x == 0 && z == 0)
		x = 0.000001;
	double th = fmod(atan2(z, x) * P(0) + Y * P(1) * P(0), 2 * FN_PI);
	if (th < 0)
		th += 2 * FN_PI;
	z = (th - FN_PI) / P(4) / (P(1) * P(0));
	x = r - P(3);
	if (P(5) == 1) {
		r2 = sqrt(x * x + z * z);
	} else {
		if (P(6) != 0) {
			double c = cos(P(6) * FN_PI / 180), s = sin(P(6) * FN_PI / 180), xr = x * c - z * s;
			z = x * s + z * c;
			x = xr;
		}
		if (P(5) != 0) {
			double e = 2.0 / P(5);
			r2 = pow(pow(fabs(x), e) + pow(fabs(z), e), P(5) * 0.5);
		} else {
			r2 = fabs(x) > fabs(z) ? fabs(x) : fabs(z);
		}
	}
	double m = P(3) + r;
	return -P(2) + (m < r2 ? m : r2);
}

static double f_helix2(const double *v, const FnProg *f)
{
	(void)f;
	double th = Y * P(1), c = cos(th), s = sin(th);
	double x2 = X - P(3) * c, z2 = Z - P(3) * s;
	double x = x2 * c + z2 * s, z = -x2 * s + z2 * c;
	if (P(5) == 1)
		return sqrt(x * x + z * z) - P(2);
	double r2;
	if (P(5) != 0) {
		double e = 2.0 / P(5);
		r2 = pow(pow(fabs(x), e) + pow(fabs(z), e), P(5) * 0.5);
	} else {
		r2 = fabs(x) > fabs(z) ? fabs(x) : fabs(z);
	}
	return r2 - P(2);
}

static double f_hunt_surface(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z, a = x2 + y2 + z2 - 13, b = 3 * x2 + y2 - 4 * z2 - 12;
	return clamp10(P(0), -(4 * a * a * a + 27 * b * b));
}

static double f_hyperbolic_torus(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z, a = P(1) * P(1), b = P(2) * P(2);
	double r = x2 * x2 + 2 * x2 * y2 - 2 * x2 * z2 - 2 * (a + b) * x2 + y2 * y2 - 2 * y2 * z2 +
	           2 * (a - b) * y2 + z2 * z2 + 2 * (a + b) * z2 + (a - b) * (a - b);
	return clamp10(P(0), -r);
}

static double f_kampyle_of_eudoxus(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, c2 = P(2) * P(2);
	return clamp10(P(0), -((Y * Y + Z * Z) - c2 * x2 * x2 + c2 * P(1) * P(1) * x2));
}

static double f_klein_bottle(const double *v, const FnProg *f)
{
	(void)f;
	double s = X * X + Y * Y + Z * Z, m = s - 2 * Y - 1;
	return clamp10(P(0), -((s + 2 * Y - 1) * (m * m - 8 * Z * Z) + 16 * X * Z * m));
}

static double f_kummer_surface_v1(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return clamp10(P(0), -(x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2 - x2 * y2 - x2 * z2 - y2 * z2 + 1));
}

static double f_kummer_surface_v2(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return clamp10(P(0), -(x2 * x2 + y2 * y2 + z2 * z2 + P(1) * (x2 + y2 + z2) +
	                       P(2) * (x2 * y2 + x2 * z2 + y2 * z2) + P(3) * X * Y * Z - 1));
}

static double f_lemniscate_of_gerono(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X;
	return clamp10(P(0), -(x2 * x2 - x2 + Y * Y + Z * Z));
}

static double f_mitre(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return clamp10(P(0), -(4 * x2 * (x2 + y2 + z2) - y2 * (1 - y2 - z2)));
}

static double f_nodal_cubic(const double *v, const FnProg *f)
{
	(void)f;
	return clamp10(P(0), -(Y * Y * Y + Z * Z * Z - 6 * Y * Z));
}

static double f_ovals_of_cassini(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, z2 = Z * Z, s = x2 + Y * Y + z2 + P(1) * P(1);
	return clamp10(P(0), -(s * s - P(3) * P(1) * P(1) * (x2 + z2) - P(2) * P(2)));
}

static double f_parabolic_torus(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z, a = P(1) * P(1), b = P(2) * P(2);
	double r = x2 * x2 + 2 * x2 * y2 - 2 * x2 * Z - (a + b) * x2 + y2 * y2 - 2 * y2 * Z + (a - b) * y2 +
	           z2 + (a + b) * Z + (a - b) * (a - b);
	return clamp10(P(0), -r);
}

static double f_piriform(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X;
	return -clamp10(P(0), -((x2 * x2 - x2 * X) + Y * Y + Z * Z));
}

static double f_poly4(const double *v, const FnProg *f)
{
	(void)f;
	double y2 = Y * Y, t = P(0) + P(1) * Y + P(2) * y2 + P(3) * y2 * Y + P(4) * y2 * y2;
	if (t < -5)
		t = -5;
	return -t + sqrt(X * X + Z * Z);
}

static double f_quantum(const double *v, const FnProg *f)
{
	(void)f;
	double x = X;
	if (x == 0 && Z == 0)
		x = 1e-6;
	double r = sqrt(x * x + Z * Z), th = cos(atan2(r, Y));
	r = sqrt(r * r + Y * Y) * 2;
	double t = r * r * exp(-r * 0.33333333) * (3 * th * th - 1);
	return (t * t - 12.0) * -0.1;
}

static double f_quartic_paraboloid(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, z2 = Z * Z;
	return clamp10(P(0), -(x2 * x2 + z2 * z2 - Y));
}

static double f_quartic_saddle(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, z2 = Z * Z;
	return clamp10(P(0), -(x2 * x2 - z2 * z2 - Y));
}

static double f_spikes(const double *v, const FnProg *f)
{
	(void)f;
	double g[3];
	three_gauss(v, g);
	double r = exp(-(X * X + Y * Y + Z * Z) * P(3)) * P(4) - g[0] - g[1] - g[2];
	return -r * P(2);
}

static double f_spiral(const double *v, const FnProg *f)
{
	(void)f;
	double x = X, r = sqrt(X * X + Z * Z);
	if (x == 0 && Z == 0)
		x = 0.000001;
	r += P(0) * atan2(Z, x) / (2 * FN_PI);
	double r2 = fmod(r, P(0)) - P(0) * 0.5;
	if (P(5) == 1) {
		r2 = sqrt(r2 * r2 + Y * Y);
	} else if (P(5) != 0) {
		double e = 2 / P(5);
		r2 = pow(pow(fabs(r2), e) + pow(fabs(Y), e), 1.0 / e);
	} else {
		r2 = fabs(r2) > fabs(Y) ? fabs(r2) : fabs(Y);
	}
	r = sqrt(x * x + Y * Y + Z * Z);
	double a = P(2) - r, b = P(1) - (r2 < r ? r2 : r);
	return -(a < b ? a : b);
}

static double f_strophoid(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, c2 = P(3) * P(3);
	return clamp10(P(0), -((P(2) - X) * (Y * Y + Z * Z) - c2 * P(1) * x2 - c2 * x2 * X));
}

/* ---- the 2-D curves and the rest (POV-Ray's ROT2D: with P(p) > 0 the
 * curve in the (x, y) plane is swept round the y axis at distance P(d),
 * then turned by P(a) degrees in that plane) ---- */

typedef struct { double x, y, x2, y2; } Plane2;

static Plane2 rot2d(const double *v, double p, double d, double ang)
{
	Plane2 q = {X, Y, X * X, Y * Y};
	if (p > 0) {
		double r = sqrt(q.x2 + Z * Z) - d, th = ang * FN_PI / 180.0;
		if (th != 0) {
			q.x = r * cos(th) - Y * sin(th);
			q.y = r * sin(th) + Y * cos(th);
		} else {
			q.x = r;
		}
		q.x2 = q.x * q.x;
		q.y2 = q.y * q.y;
	}
	return q;
}

/* POV-Ray's min(hi, max(s, lo)), NaN going to lo as its comparisons do. */
static double clamp_to(double s, double lo, double hi)
{
	double m = s > lo ? s : lo;
	return hi < m ? hi : m;
}

static double f_algbr_cyl1(const double *v, const FnProg *f)
{
	(void)f;
	Plane2 q = rot2d(v, P(2), P(3), P(4));
	double ax = fabs(q.x);
	double r = -(q.x2 * ax - q.x2 + q.y2);
	return -clamp_to(P(0) * r, -P(1), P(1));
}

static double f_algbr_cyl2(const double *v, const FnProg *f)
{
	(void)f;
	Plane2 q = rot2d(v, P(2), P(3), P(4));
	double r = -(2 * q.x2 * q.x2 - 3 * q.x2 * q.y + q.y2 - 2 * q.y2 * q.y + q.y2 * q.y2);
	return clamp_to(P(0) * r, -P(1), P(1));
}

static double f_algbr_cyl3(const double *v, const FnProg *f)
{
	(void)f;
	Plane2 q = rot2d(v, P(2), P(3), P(4));
	double r = -(q.x2 * q.x2 + q.x2 * q.y2 - 2 * q.x2 * q.y - q.x * q.y2 + q.y2);
	return clamp_to(P(0) * r, -P(1), P(1));
}

static double f_algbr_cyl4(const double *v, const FnProg *f)
{
	(void)f;
	Plane2 q = rot2d(v, P(2), P(3), P(4));
	double r = -(q.x2 * q.x2 + q.y2 * q.y2 + 2 * q.x2 * q.y2 + 3 * q.x2 * q.y - q.y2 * q.y);
	return clamp_to(P(0) * r, -P(1), P(1));
}

static double f_boy_surface(const double *v, const FnProg *f)
{
	(void)f;
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z, w = 1 - Z, ph = x2 + y2, s2 = sqrt(2.0);
	double r = P(1) * (64 * w * w * w * z2 * Z - 48 * w * w * z2 * (3 * x2 + 3 * y2 + 2 * z2) +
	                   12 * w * Z * (27 * ph * ph - 24 * z2 * ph + 36 * s2 * Y * Z * (y2 - 3 * x2) + 4 * z2 * z2) +
	                   (9 * x2 + 9 * y2 - 2 * z2) *
	                           (-81 * ph * ph - 72 * z2 * ph + 108 * s2 * X * Z * (x2 - 3 * y2) + 4 * z2 * z2));
	return clamp_to(P(0) * r, -10, 10);
}

static double f_devils_curve_2d(const double *v, const FnProg *f)
{
	(void)f;
	Plane2 q = rot2d(v, P(3), P(4), P(5));
	double r = -(q.x2 * (q.x2 - P(1) * P(1)) - q.y2 * (q.y2 - P(2) * P(2)));
	return clamp_to(P(0) * r, -10, 10);
}

static double f_folium_surface_2d(const double *v, const FnProg *f)
{
	(void)f;
	Plane2 q = rot2d(v, P(3), P(4), P(5));
	double r = -(q.y2 * (1 + (P(2) - 4 * P(1)) * q.x) + q.x2 * (1 + P(2)));
	return clamp_to(P(0) * r, -10, 10);
}

static double f_kampyle_of_eudoxus_2d(const double *v, const FnProg *f)
{
	(void)f;
	Plane2 q = rot2d(v, P(3), P(4), P(5));
	/* P(1) * P(2) in the last term, as POV-Ray writes it */
	double r = -(q.y2 - P(2) * P(2) * q.x2 * q.x2 + P(2) * P(2) * P(1) * P(2) * q.x2);
	return clamp_to(P(0) * r, -10, 10);
}

static double f_lemniscate_of_gerono_2d(const double *v, const FnProg *f)
{
	(void)f;
	Plane2 q = rot2d(v, P(3), P(4), P(5));
	double r = -(q.y2 - P(2) * P(2) * P(1) * P(1) * q.x2 + P(2) * P(2) * q.x2 * q.x2);
	return clamp_to(P(0) * r, -10, 10);
}

static double f_piriform_2d(const double *v, const FnProg *f)
{
	(void)f;
	Plane2 q = rot2d(v, P(4), P(5), P(6));
	double r = -(q.y * q.y - P(1) * P(3) * P(3) * q.x2 * q.x - P(2) * P(3) * P(3) * q.x2 * q.x2);
	return clamp_to(P(0) * r, -10, 10);
}

static double f_strophoid_2d(const double *v, const FnProg *f)
{
	(void)f;
	Plane2 q = rot2d(v, P(4), P(5), P(6));
	double c2 = P(3) * P(3);
	double r = -((P(2) - q.x) * q.y2 - c2 * P(1) * q.x2 - c2 * q.x2 * q.x);
	return clamp_to(P(0) * r, -10, 10);
}

static double f_witch_of_agnesi_2d(const double *v, const FnProg *f)
{
	(void)f;
	Plane2 q = rot2d(v, P(3), P(4), P(5));
	double r = -(P(1) * P(1) * q.y + q.x2 * q.y - P(2));
	return clamp_to(P(0) * r, -10, 10);
}

static double f_helical_torus(const double *v, const FnProg *f)
{
	(void)f;
	double x = X, r2 = sqrt(X * X + Z * Z);
	if (X == 0 && Z == 0)
		x = 0.000001;
	double ph = atan2(x, Z);
	double a = atan2(r2 - P(0), Y);
	double r = sqrt((r2 - P(0)) * (r2 - P(0)) + Y * Y);
	double th = fmod(ph * P(1) + a * P(2), 2 * FN_PI);
	if (th < 0)
		th += 2 * FN_PI;
	a = atan2((th - FN_PI) * P(8), r - P(5));
	a = cos(a * P(7) + ph * P(9)) * P(3) + P(4);
	r2 = P(4) + P(5) - P(0) - r2;
	th -= FN_PI;
	double d = sqrt((r - P(5)) * (r - P(5)) + th * th * P(6)), e = r + P(5);
	a -= d < e ? d : e;
	return -(r2 > a ? r2 : a);
}

/* The distance to the nearest edge of a hexagonal tiling of the (x, y)
 * plane, across it (hex_x) or along it (hex_y). */
static void hex_cell(const double *v, double *px, double *py, bool *turned)
{
	double s3 = sqrt(3.0);
	double x1 = fabs(fmod(fabs(X), s3) - s3 / 2), y1 = fabs(fmod(fabs(Y), 3) - 1.5);
	double x2 = s3 / 2 - x1, y2 = 1.5 - y1;
	if (x1 * x1 + y1 * y1 > x2 * x2 + y2 * y2) {
		x1 = x2;
		y1 = y2;
	}
	*px = x1;
	*py = y1;
	*turned = !(atan2(y1, x1) < FN_PI / 6);
}

static double f_hex_x(const double *v, const FnProg *f)
{
	(void)f;
	double x1, y1;
	bool turned;
	hex_cell(v, &x1, &y1, &turned);
	return turned ? cos(FN_PI / 3) * x1 + sin(FN_PI / 3) * y1 : x1;
}

static double f_hex_y(const double *v, const FnProg *f)
{
	(void)f;
	double x1, y1;
	bool turned;
	hex_cell(v, &x1, &y1, &turned);
	return turned ? fabs(-sin(FN_PI / 3) * x1 + cos(FN_PI / 3) * y1) : y1;
}

/* One family of f_mesh1's threads: along the axis u, weaving in y. */
static double mesh_thread(double u, double w, double spacing, double ph, double amp, double thick,
                          double scale, double sign)
{
	double r = fmod(u, spacing * 2);
	if (r < 0)
		r += spacing * 2;
	r = fabs(r - spacing) * thick;
	double r2 = (w + sign * cos(ph) * amp) * scale;
	return -sqrt(r2 * r2 + r * r);
}

static double f_mesh1(const double *v, const FnProg *f)
{
	(void)f;
	double th = FN_PI / P(0), ph = FN_PI / P(1);
	double a = mesh_thread(X, Y, P(0), Z * ph, P(3), P(2), P(4), -1);
	double b = mesh_thread(X - P(0), Y, P(0), Z * ph, P(3), P(2), P(4), 1);
	double m = b > a ? b : a;
	double c = mesh_thread(Z, Y, P(1), X * th, P(3), P(2), P(4), 1);
	m = c > m ? c : m;
	double d = mesh_thread(Z - P(1), Y, P(1), X * th, P(3), P(2), P(4), -1);
	return -(d > m ? d : m);
}

static double f_polytubes(const double *v, const FnProg *f)
{
	(void)f;
	double y2 = Y * Y;
	double r2 = P(1) + P(2) * Y + P(3) * y2 + P(4) * y2 * Y + P(5) * y2 * y2;
	double r = -10000;
	int n = (int)P(0);
	for (int i = 0; i < n; i++) {
		double dx = X - r2 * sin(2 * FN_PI / P(0) * i), dz = Z - r2 * cos(2 * FN_PI / P(0) * i);
		double d = -sqrt(dx * dx + dz * dz);
		r = d > r ? d : r;
	}
	return -r;
}

static const struct { int n; FnNative fn; int nparams; } table[] = {
	{0, f_algbr_cyl1, 5},
	{1, f_algbr_cyl2, 5},
	{2, f_algbr_cyl3, 5},
	{3, f_algbr_cyl4, 5},
	{4, f_bicorn, 2},
	{5, f_bifolia, 2},
	{6, f_blob, 5},
	{7, f_blob2, 4},
	{8, f_boy_surface, 2},
	{9, f_comma, 1},
	{10, f_cross_ellipsoids, 4},
	{11, f_crossed_trough, 1},
	{12, f_cubic_saddle, 1},
	{13, f_cushion, 1},
	{14, f_devils_curve, 1},
	{15, f_devils_curve_2d, 6},
	{16, f_dupin_cyclid, 6},
	{17, f_ellipsoid, 3},
	{18, f_enneper, 1},
	{19, f_flange_cover, 4},
	{20, f_folium_surface, 3},
	{21, f_folium_surface_2d, 6},
	{22, f_glob, 1},
	{23, f_heart, 1},
	{24, f_helical_torus, 10},
	{25, f_helix1, 7},
	{26, f_helix2, 7},
	{27, f_hex_x, 1},
	{28, f_hex_y, 1},
	{30, f_hunt_surface, 1},
	{31, f_hyperbolic_torus, 3},
	{32, f_isect_ellipsoids, 4},
	{33, f_kampyle_of_eudoxus, 3},
	{34, f_kampyle_of_eudoxus_2d, 6},
	{35, f_klein_bottle, 1},
	{36, f_kummer_surface_v1, 1},
	{37, f_kummer_surface_v2, 4},
	{38, f_lemniscate_of_gerono, 1},
	{39, f_lemniscate_of_gerono_2d, 6},
	{40, f_mesh1, 5},
	{41, f_mitre, 1},
	{42, f_nodal_cubic, 1},
	{43, f_odd, 1},
	{44, f_ovals_of_cassini, 4},
	{45, f_paraboloid, 1},
	{46, f_parabolic_torus, 3},
	{47, f_ph, 0},
	{48, f_pillow, 1},
	{49, f_piriform, 1},
	{50, f_piriform_2d, 7},
	{51, f_poly4, 5},
	{52, f_polytubes, 6},
	{53, f_quantum, 1},
	{54, f_quartic_paraboloid, 1},
	{55, f_quartic_saddle, 1},
	{56, f_quartic_cylinder, 3},
	{57, f_r, 0},
	{60, f_rounded_box, 4},
	{61, f_sphere, 1},
	{62, f_spikes, 5},
	{63, f_spikes_2d, 4},
	{64, f_spiral, 6},
	{65, f_steiners_roman, 1},
	{66, f_strophoid, 4},
	{67, f_strophoid_2d, 7},
	{68, f_superellipsoid, 2},
	{69, f_th, 0},
	{70, f_torus, 2},
	{71, f_torus2, 3},
	{72, f_torus_gumdrop, 1},
	{73, f_umbrella, 1},
	{74, f_witch_of_agnesi, 2},
	{75, f_witch_of_agnesi_2d, 6},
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
