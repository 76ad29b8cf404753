/* superellipsoid.c: superellipsoid { <e, n> }: Barr's superquadric
 * (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1 inside the cube [-1,1]^3.
 *
 * The function is evaluated as POV-Ray does, each sum of powers factored by
 * its larger term so that nothing overflows for tiny e or n. Along a ray
 * it is smooth except where a coordinate or the difference of two changes
 * sign, so the ray's part inside the cube is cut at the nine planes x = 0,
 * y = 0, z = 0, x = +-y, x = +-z, y = +-z (POV-Ray's cuts too); within each
 * piece a sign change brackets a root, found by bisection with secant
 * steps, and a piece without one is sampled further for a pair of roots
 * that a ray grazing the surface would pass between samples.
 */
#include <stdlib.h>
#include "geometry/shapes.h"
#include "base/stats.h"

typedef struct { double pe, pn; } Super;   /* 2/e and 2/n */

static double pw(double x, double e)
{
	if (e == 1) return x;
	if (e == 2) return x * x;
	return pow(x, e);
}

/* (a^e + b^e)^(1/e), factored by the larger of a, b >= 0 */
static double g(double a, double b, double e)
{
	if (a < b) { double t = a; a = b; b = t; }
	if (a == 0) return 0;
	double s = 1 + pw(b / a, e);
	return s == 1 ? a : a * pw(s, 1 / e);
}

static double f(const Super *s, Vec3 p)
{
	double u = g(fabs(p.x), fabs(p.y), s->pe);
	return g(u, fabs(p.z), s->pn) - 1;
}

static double root(const Super *s, const Ray *r, double a, double b, double fa, double fb)
{
	for (int it = 0; it < 100; it++) {
		double m = fa != fb ? a - fa * (b - a) / (fb - fa) : 0.5 * (a + b);
		/* keep secant steps away from the ends, so the bracket shrinks */
		double lo = a + 0.05 * (b - a), hi = b - 0.05 * (b - a);
		if (!(m > lo && m < hi)) m = 0.5 * (a + b);
		double fm = f(s, v3madd(r->o, r->d, m));
		if (fm == 0) return m;
		if ((fm < 0) == (fa < 0)) { a = m; fa = fm; }
		else { b = m; fb = fm; }
		if (b - a <= 1e-15 * fmax(fabs(a), fabs(b)))
			break;
	}
	return 0.5 * (a + b);
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

static void push(Isect *out, int *n, int max, const Object *o, const Ray *r, double t)
{
	if (*n >= max) return;
	out[*n].t = t;
	out[*n].obj = o;
	out[*n].p_local = v3madd(r->o, r->d, t);
	out[*n].part = 0;
	out[*n].u = 0;
	(*n)++;
}

static int super_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                           Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Super *s = o->data;
	double dd = v3dot(r->d, r->d);
	if (!(dd > 0))
		return 0;
	/* march from the point of the ray nearest the centre (tc added back) */
	double lim = fmax(tmin, shape_root_self_t(r, 1));
	double tc = -v3dot(r->o, r->d) / dd;
	Ray sr = {v3madd(r->o, r->d, tc), r->d};
	r = &sr;
	double o3[3] = {r->o.x, r->o.y, r->o.z}, d3[3] = {r->d.x, r->d.y, r->d.z};
	double t0 = lim - tc, t1 = tmax - tc;
	for (int k = 0; k < 3; k++) {
		if (d3[k] == 0) {
			if (fabs(o3[k]) > 1.01) return 0;
			continue;
		}
		double a = (-1.01 - o3[k]) / d3[k], b = (1.01 - o3[k]) / d3[k];
		if (a > b) { double t = a; a = b; b = t; }
		t0 = fmax(t0, a);
		t1 = fmin(t1, b);
	}
	if (!(t0 < t1))
		return 0;
	double ts[12];
	int nt = 0;
	ts[nt++] = t0;
	ts[nt++] = t1;
	/* the cutting planes: a.p = 0 for these a */
	static const double pl[9][3] = {
		{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1},
		{1, 0, 0}, {0, 1, 0}, {0, 0, 1},
	};
	for (int i = 0; i < 9; i++) {
		double dn = pl[i][0] * d3[0] + pl[i][1] * d3[1] + pl[i][2] * d3[2];
		if (dn == 0) continue;
		double t = -(pl[i][0] * o3[0] + pl[i][1] * o3[1] + pl[i][2] * o3[2]) / dn;
		if (t > t0 && t < t1) ts[nt++] = t;
	}
	qsort(ts, (size_t)nt, sizeof ts[0], cmp_double);
	int n = 0;
	double fa = f(s, v3madd(r->o, r->d, ts[0]));
	if (fa == 0 && ts[0] > t0)
		push(out, &n, max, o, r, ts[0]);
	for (int i = 0; i + 1 < nt; i++) {
		double a = ts[i], b = ts[i + 1];
		if (!(b > a)) continue;
		double fb = f(s, v3madd(r->o, r->d, b));
		if (fb == 0) {
			push(out, &n, max, o, r, b);
		} else if (fa != 0 && (fa < 0) != (fb < 0)) {
			push(out, &n, max, o, r, root(s, r, a, b, fa, fb));
		} else if (fa > 0 && fb > 0) {
			/* a grazing ray may enter and leave between two samples */
			enum { STEPS = 8 };
			double pa = a, pf = fa;
			for (int k = 1; k <= STEPS; k++) {
				double m = a + (b - a) * k / STEPS;
				double fm = k == STEPS ? fb : f(s, v3madd(r->o, r->d, m));
				if ((fm < 0) != (pf < 0)) {
					push(out, &n, max, o, r, root(s, r, pa, m, pf, fm));
				}
				pa = m;
				pf = fm;
			}
		}
		fa = fb;
	}
	for (int i = 0; i < n; i++)
		out[i].t += tc;
	return n;
}

static Vec3 super_normal(const Object *o, const Isect *h)
{
	const Super *s = o->data;
	Vec3 p = h->p_local;
	double ax = fabs(p.x), ay = fabs(p.y), az = fabs(p.z);
	/* the gradient of f, each term scaled by the larger coordinate */
	double u = g(ax, ay, s->pe);
	double gx = 0, gy = 0, gz = 0;
	if (u > 0) {
		double m = fmax(ax, ay);
		double cx = ax > 0 ? pw(ax / m, s->pe - 1) : 0, cy = ay > 0 ? pw(ay / m, s->pe - 1) : 0;
		/* d u / d x = (x/u)^(pe-1) = (x/m)^(pe-1) (m/u)^(pe-1) */
		double k = pw(m / u, s->pe - 1);
		double F = g(u, az, s->pn);
		double du = F > 0 ? pw(u / F, s->pn - 1) : 0;
		gx = copysign(cx * k * du, p.x);
		gy = copysign(cy * k * du, p.y);
	}
	{
		double F = g(u, az, s->pn);
		gz = F > 0 && az > 0 ? copysign(pw(az / F, s->pn - 1), p.z) : 0;
	}
	Vec3 n = v3(gx, gy, gz);
	double l = v3len(n);
	if (!(l > 0) || !isfinite(l)) {
		/* a cusp: fall back on the direction from the centre */
		n = p;
		l = v3len(n);
	}
	return l > 0 ? v3scale(n, 1 / l) : v3(0, 1, 0);
}

static bool super_inside(const Object *o, Vec3 p)
{
	return f(o->data, p) < 1e-10;
}

static bool super_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	(void)o;
	*lo = v3(-1, -1, -1);
	*hi = v3(1, 1, 1);
	return true;
}

static const ShapeOps super_ops = {
	.kind = SHAPE_SUPERELLIPSOID,
	.intersect = super_intersect,
	.normal = super_normal,
	.inside = super_inside,
	.bounds = super_bounds,
};

Object *superellipsoid_new(Scene *sc, double e, double n)
{
	Super *s = arena_alloc(&sc->arena, sizeof *s);
	s->pe = 2 / e;
	s->pn = 2 / n;
	Object *o = arena_alloc(&sc->arena, sizeof *o);
	o->ops = &super_ops;
	o->data = s;
	return o;
}
