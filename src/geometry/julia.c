/* julia.c: julia_fractal { <c> [quaternion | hypercomplex] [sqr | cube |
 * reciprocal | exp | ... | pwr(a,b)] max_iteration N precision P
 * slice <s>, d }, the 3-D slice of a 4-D Julia set, drawn as POV-Ray
 * draws it.
 *
 * A point p of space is the 4-D point (p, w) on the slice s.(p, w) = d.
 * It is inside when z -> f(z) + c, started there, stays within the escape
 * radius for max_iteration steps. A ray is marched through the bounding
 * sphere in steps no shorter than 1/precision: for quaternions the step is
 * the distance estimate sqrt(|z|^2/|z'|^2) log|z|^2 / 2^n (3^n for the
 * cube), for hypercomplexes |z|^2 over twice the slope of |z|^2 along the
 * ray when that is plausible. Where the inside test flips, the crossing is
 * refined by halving the step down to 1e-7. The normal is the gradient of
 * the last iterate, carried through the chain of derivatives.
 *
 * These are POV-Ray's formulas to the letter, slips included, since they
 * decide which points count as inside: the hypercomplex `cube` iterates
 * z^2 as `sqr` does (only its distance step differs), and the inside test
 * of a hypercomplex function starts from (x, y, y) where its march starts
 * from (x, y, z). Distances are in the fractal's own space with a unit
 * direction, as in POV-Ray.
 */
#include <string.h>
#include "geometry/shapes.h"
#include "base/stats.h"

#define TOL 1e-7             /* POV-Ray's Fractal_Tolerance (fractal.cpp) */
#define HTOL 1e-8            /* and hcmplx.cpp's own */
#define NEAR_CUT 1e-4        /* MIN_ISECT_DEPTH, in the fractal's units */

typedef struct { double x, y; } Cx;

typedef struct {
	double c[4];             /* the Julia parameter, x y z t */
	double slice[4], slice_d;
	int iter;
	double precision;        /* the minimum step, 1 / precision */
	int algebra;             /* JULIA_QUATERNION or JULIA_HYPERCOMPLEX */
	int func;                /* JULIA_SQR ... */
	Cx expo;                 /* pwr's exponent */
	double exit2, r2, r;
} Julia;

/* The iterates, x y z w per step: at most JULIA_MAX_ITER + 1 of them, on
 * the C stack of whoever asks. */
typedef struct { double v[4][JULIA_MAX_ITER + 1]; } Stack;

static double slice_w(const Julia *j, double x, double y, double z)
{
	return (j->slice_d - j->slice[0] * x - j->slice[1] * y - j->slice[2] * z) / j->slice[3];
}

/* ---- complex functions (of each duplex half of a hypercomplex) ---------- */

static Cx cx_mul(Cx a, Cx b) { return (Cx){a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x}; }

/* a / b, or a unchanged when b is zero (POV-Ray's Complex_Div leaves its
 * target alone then, and its callers pass the target in as a) */
static Cx cx_div(Cx a, Cx b, Cx keep)
{
	double m = b.x * b.x + b.y * b.y;
	if (m == 0) return keep;
	double rx = b.x / m, ry = -b.y / m;
	return (Cx){a.x * rx - a.y * ry, a.x * ry + a.y * rx};
}

static Cx cx_ln(Cx a) { return (Cx){log(sqrt(a.x * a.x + a.y * a.y)), atan2(a.y, a.x)}; }

static Cx cx_sqrt(Cx a)
{
	if (a.x == 0 && a.y == 0) return (Cx){0, 0};
	double m = sqrt(sqrt(a.x * a.x + a.y * a.y)), th = atan2(a.y, a.x) / 2;
	return (Cx){m * cos(th), m * sin(th)};
}

static Cx cx_atanh(Cx a)
{
	if (a.x == 0) return (Cx){0, atan(a.y)};
	if (fabs(a.x) == 1 && a.y == 0) return (Cx){0, 0};   /* POV-Ray leaves garbage */
	if (fabs(a.x) < 1 && a.y == 0) return (Cx){log((1 + a.x) / (1 - a.x)) / 2, 0};
	Cx q = cx_div((Cx){1 + a.x, a.y}, (Cx){1 - a.x, -a.y}, (Cx){0, 0});
	q = cx_ln(q);
	return (Cx){0.5 * q.x, 0.5 * q.y};
}

static Cx cfunc(const Julia *j, Cx a)
{
	switch (j->func) {
	case JULIA_EXP: {
		double e = exp(a.x);
		return (Cx){e * cos(a.y), e * sin(a.y)};
	}
	case JULIA_LN: return cx_ln(a);
	case JULIA_SIN: return (Cx){sin(a.x) * cosh(a.y), cos(a.x) * sinh(a.y)};
	case JULIA_COS: return (Cx){cos(a.x) * cosh(a.y), -sin(a.x) * sinh(a.y)};
	case JULIA_SINH: return (Cx){sinh(a.x) * cos(a.y), cosh(a.x) * sin(a.y)};
	case JULIA_COSH: return (Cx){cosh(a.x) * cos(a.y), sinh(a.x) * sin(a.y)};
	case JULIA_ASIN: {           /* -i ln(iz + sqrt(1 - z^2)) */
		Cx t = cx_mul(a, a);
		t = cx_sqrt((Cx){1 - t.x, -t.y});
		t = cx_ln((Cx){t.x - a.y, t.y + a.x});
		return (Cx){t.y, -t.x};
	}
	case JULIA_ACOS: {           /* -i ln(z + sqrt(z^2 - 1)) */
		Cx t = cx_mul(a, a);
		t = cx_sqrt((Cx){t.x - 1, t.y});
		t = cx_ln((Cx){t.x + a.x, t.y + a.y});
		return (Cx){t.y, -t.x};
	}
	case JULIA_ASINH: {
		Cx t = cx_mul(a, a);
		t = cx_sqrt((Cx){t.x + 1, t.y});
		return cx_ln((Cx){t.x + a.x, t.y + a.y});
	}
	case JULIA_ACOSH: {
		Cx t = cx_mul(a, a);
		t = cx_sqrt((Cx){t.x - 1, t.y});
		return cx_ln((Cx){a.x + t.x, a.y + t.y});
	}
	case JULIA_ATANH: return cx_atanh(a);
	case JULIA_ATAN: {
		if (a.x == 0 && a.y == 0) return (Cx){0, 0};
		if (a.y == 0) return (Cx){atan(a.x), 0};
		if (a.x == 0) {
			Cx t = cx_atanh((Cx){a.y, 0});
			return (Cx){-t.y, t.x};
		}
		Cx iz = {-a.y, a.x};
		Cx q = cx_div((Cx){1 - iz.x, -iz.y}, (Cx){1 + iz.x, iz.y}, (Cx){0, 0});
		q = cx_ln(q);
		return (Cx){-q.y * 0.5, 0.5 * q.x};
	}
	case JULIA_TAN: {
		double x = 2 * a.x, y = 2 * a.y, den = cos(x) + cosh(y);
		if (den == 0) return (Cx){0, 0};
		return (Cx){sin(x) / den, sinh(y) / den};
	}
	case JULIA_TANH: {
		double x = 2 * a.x, y = 2 * a.y, den = cosh(x) + cos(y);
		if (den == 0) return (Cx){0, 0};
		return (Cx){sinh(x) / den, sin(y) / den};
	}
	case JULIA_PWR: {
		if (a.x == 0 && a.y == 0) return (Cx){0, 0};
		Cx t = cx_mul(cx_ln(a), j->expo);
		double e = t.x < -690 ? 0 : exp(t.x);
		return (Cx){e * cos(t.y), e * sin(t.y)};
	}
	}
	return a;
}

/* ---- hypercomplex arithmetic --------------------------------------------- */

typedef struct { double x, y, z, w; } H4;

static H4 hmul(H4 a, H4 b)
{
	return (H4){a.x * b.x - a.y * b.y - a.z * b.z + a.w * b.w,
	            a.y * b.x + a.x * b.y - a.w * b.z - a.z * b.w,
	            a.z * b.x - a.w * b.y + a.x * b.z - a.y * b.w,
	            a.w * b.x + a.z * b.y + a.y * b.z + a.x * b.w};
}

static H4 hsqr(H4 a)
{
	return (H4){a.x * a.x - a.y * a.y - a.z * a.z + a.w * a.w, 2 * (a.x * a.y - a.z * a.w),
	            2 * (a.z * a.x - a.w * a.y), 2 * (a.w * a.x + a.z * a.y)};
}

/* 1/a; a itself when a is a zero divisor (POV-Ray's HReciprocal fails and
 * its caller goes on with whatever its result held: stale values we
 * cannot copy, so the point simply maps to c) */
static H4 hrecip(H4 a)
{
	double det = ((a.x - a.w) * (a.x - a.w) + (a.y + a.z) * (a.y + a.z)) *
	             ((a.x + a.w) * (a.x + a.w) + (a.y - a.z) * (a.y - a.z));
	if (det == 0) return (H4){0, 0, 0, 0};
	double mod = a.x * a.x + a.y * a.y + a.z * a.z + a.w * a.w, k = a.x * a.w - a.y * a.z;
	return (H4){(a.x * mod - 2 * a.w * k) / det, (-a.y * mod - 2 * a.z * k) / det,
	            (-a.z * mod - 2 * a.y * k) / det, (a.w * mod - 2 * a.x * k) / det};
}

/* f applied to each half of the duplex form (x - w, y + z), (x + w, y - z) */
static H4 hfunc(const Julia *j, H4 a)
{
	Cx ra = cfunc(j, (Cx){a.x - a.w, a.y + a.z}), rb = cfunc(j, (Cx){a.x + a.w, a.y - a.z});
	return (H4){0.5 * (ra.x + rb.x), 0.5 * (ra.y + rb.y), 0.5 * (ra.y - rb.y), 0.5 * (rb.x - ra.x)};
}

static H4 at(const Stack *s, int i) { return (H4){s->v[0][i], s->v[1][i], s->v[2][i], s->v[3][i]}; }

static void put(Stack *s, int i, H4 a)
{
	s->v[0][i] = a.x;
	s->v[1][i] = a.y;
	s->v[2][i] = a.z;
	s->v[3][i] = a.w;
}

/* One step of the map, from the stack's step i - 1 (hypercomplex). */
static H4 hstep(const Julia *j, H4 z)
{
	H4 r;
	switch (j->func) {
	case JULIA_SQR:
	case JULIA_CUBE: r = hsqr(z); break;
	case JULIA_RECIPROCAL: r = hrecip(z); break;
	default: r = hfunc(j, z); break;
	}
	return (H4){r.x + j->c[0], r.y + j->c[1], r.z + j->c[2], r.w + j->c[3]};
}

/* The hypercomplex normal from the first n iterates (POV-Ray's
 * Normal_Calc_HCompl*): the product of the derivatives along the orbit,
 * up to a constant, turned by the n-th iterate. */
static Vec3 hnormal(const Julia *j, const Stack *s, int n)
{
	H4 d = at(s, 0);
	double pow2 = 2;
	for (int i = 1; i < n; i++) {
		H4 zi = at(s, i);
		switch (j->func) {
		case JULIA_SQR:
		case JULIA_CUBE:
			d = hmul(zi, d);
			pow2 *= 2;
			break;
		case JULIA_RECIPROCAL: {
			H4 q = hsqr(hrecip(zi));
			d = hmul(d, (H4){-q.x, -q.y, -q.z, -q.w});
			break;
		}
		default:
			d = hmul(hfunc(j, zi), d);
			break;
		}
	}
	H4 zn = at(s, n);
	double k = j->func == JULIA_SQR ? pow2 : 1;
	double n1 = zn.x * k, n2 = zn.y * k, n3 = zn.z * k, n4 = zn.w * k;
	return v3(d.x * n1 + d.y * n2 + d.z * n3 + d.w * n4, -d.y * n1 + d.x * n2 - d.w * n3 + d.z * n4,
	          -d.z * n1 - d.w * n2 + d.x * n3 + d.y * n4);
}

/* ---- quaternions ---------------------------------------------------------- */

static H4 qstep(const Julia *j, H4 z)
{
	double d = z.y * z.y + z.z * z.z + z.w * z.w, x2 = z.x * z.x;
	if (j->func == JULIA_CUBE) {
		double t = 3 * x2 - d;
		return (H4){z.x * (x2 - 3 * d) + j->c[0], z.y * t + j->c[1], z.z * t + j->c[2], z.w * t + j->c[3]};
	}
	double x = 2 * z.x;
	return (H4){x2 - d + j->c[0], x * z.y + j->c[1], x * z.z + j->c[2], x * z.w + j->c[3]};
}

/* The quaternion normal (POV-Ray's Normal_Calc_Julia and _z3): the three
 * rows of the Jacobian of the n-fold map, applied to its last iterate. */
static Vec3 qnormal(const Julia *j, const Stack *s, int n)
{
	double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
	H4 z = at(s, 0);
	for (int i = 1; i <= n; i++) {
		for (int r = 0; r < 3; r++) {
			double *a = m[r];
			if (j->func == JULIA_CUBE) {
				double t = z.y * z.y + z.z * z.z + z.w * z.w, x2 = z.x * z.x;
				double x3 = x2 - t, x4 = 3 * x2 - t;
				double dt = 2 * (a[1] * z.y + a[2] * z.z + a[3] * z.w);
				double dt2 = 6 * z.x * a[0] - dt;
				a[0] = (a[0] * x3 - z.x * dt) * 3;
				a[1] = a[1] * x4 + z.y * dt2;
				a[2] = a[2] * x4 + z.z * dt2;
				a[3] = a[3] * x4 + z.w * dt2;
			} else {
				double t = a[0] * z.x - a[1] * z.y - a[2] * z.z - a[3] * z.w;
				a[1] = a[0] * z.y + z.x * a[1];
				a[2] = a[0] * z.z + z.x * a[2];
				a[3] = a[0] * z.w + z.x * a[3];
				a[0] = t;
			}
		}
		z = at(s, i);
	}
	return v3(m[0][0] * z.x + m[0][1] * z.y + m[0][2] * z.z + m[0][3] * z.w,
	          m[1][0] * z.x + m[1][1] * z.y + m[1][2] * z.z + m[1][3] * z.w,
	          m[2][0] * z.x + m[2][1] * z.y + m[2][2] * z.z + m[2][3] * z.w);
}

/* ---- the inside test and the distance step ------------------------------- */

static double norm2(H4 z) { return z.x * z.x + z.y * z.y + z.z * z.z + z.w * z.w; }

/* |z|^2 summed in the order POV-Ray's escape test sums it (the rounding
 * decides points on the edge). */
static double escape_norm(const Julia *j, H4 z)
{
	if (j->algebra == JULIA_QUATERNION)
		return (z.y * z.y + z.z * z.z + z.w * z.w) + z.x * z.x;
	if (j->func == JULIA_SQR)
		return (z.x * z.x + z.w * z.w) + (z.y * z.y + z.z * z.z);
	return norm2(z);
}

/* Does the orbit of p stay bounded? Fills the stack as it goes. */
static bool iterate(const Julia *j, Vec3 p, Stack *s)
{
	H4 z = {p.x, p.y, p.z, 0};
	if (j->algebra == JULIA_HYPERCOMPLEX && j->func != JULIA_SQR && j->func != JULIA_CUBE &&
	    j->func != JULIA_RECIPROCAL)
		z.z = p.y;                   /* POV-Ray's Iteration_HCompl_Func, w too */
	z.w = slice_w(j, z.x, z.y, z.z);
	put(s, 0, z);
	for (int i = 1; i <= j->iter; i++) {
		if (escape_norm(j, z) > j->exit2) return false;
		z = j->algebra == JULIA_QUATERNION ? qstep(j, z) : hstep(j, z);
		put(s, i, z);
	}
	return true;
}

/* The inside test with the step to take along dir (unit): POV-Ray's
 * D_Iteration_* methods. */
static bool iterate_dist(const Julia *j, Vec3 p, Vec3 dir, double *dist, Stack *s)
{
	H4 z = {p.x, p.y, p.z, slice_w(j, p.x, p.y, p.z)};
	put(s, 0, z);
	for (int i = 1; i <= j->iter; i++) {
		double f = escape_norm(j, z);
		if (f > j->exit2) {
			if (j->algebra == JULIA_QUATERNION) {
				/* |z_i| / |dz_i/dz_0| from the product of the iterates */
				H4 d = at(s, 0);
				double pw = j->func == JULIA_CUBE ? 1.0 / 3 : 0.5, k = j->func == JULIA_CUBE ? 3 : 2;
				for (int m = 1; m < i; m++) {
					H4 q = at(s, m);
					H4 r;
					if (j->func == JULIA_CUBE) {
						r.x = d.x * q.x - d.y * q.y - d.z * q.z - d.w * q.w;
						r.y = d.x * q.y + d.y * q.x - d.z * q.w + d.w * q.z;
						r.z = d.x * q.z + d.y * q.w + d.z * q.x - d.w * q.y;
						r.w = d.x * q.w - d.y * q.z + d.z * q.y + d.w * q.x;
					} else {
						r.x = d.x * q.x - d.y * q.y - d.z * q.z - d.w * q.w;
						r.y = d.x * q.y + d.y * q.x + d.w * q.z - d.z * q.w;
						r.z = d.x * q.z + d.z * q.x + d.y * q.w - d.w * q.y;
						r.w = d.x * q.w + d.w * q.x + d.z * q.y - d.y * q.z;
					}
					d = r;
					pw /= k;
				}
				*dist = pw * sqrt(f / norm2(d)) * log(f);
				return false;
			}
			Vec3 n = hnormal(j, s, i - 1);
			double step = v3dot(n, dir);
			*dist = j->precision;
			if (step < -HTOL) {
				step *= -2;
				if (f > j->precision * step && f < 30 * j->precision * step) *dist = f / step;
			}
			return false;
		}
		z = j->algebra == JULIA_QUATERNION ? qstep(j, z) : hstep(j, z);
		put(s, i, z);
	}
	*dist = j->precision;
	return true;
}

/* The unit normal from the iterates of a point at the surface (all
 * max_iteration of them: the point is inside). */
static Vec3 stack_normal(const Julia *j, const Stack *s)
{
	Vec3 n = j->algebra == JULIA_QUATERNION ? qnormal(j, s, j->iter) : hnormal(j, s, j->iter);
	double l = v3len(n);
	return l > 0 ? v3scale(n, 1 / l) : v3(0, 1, 0);
}

/* The ray's entry and exit of the bounding sphere (POV-Ray's
 * Sphere::Intersect, with its absolute 1e-10s). */
static bool bound(const Julia *j, Vec3 o, Vec3 d, double *t0, double *t1)
{
	Vec3 oc = v3neg(o);
	double oc2 = v3dot(oc, oc), tc = v3dot(oc, d);
	if (oc2 >= j->r2 && tc < 1e-10) return false;
	double h2 = j->r2 - oc2 + tc * tc;
	if (!(h2 > 1e-10)) return false;
	double h = sqrt(h2);
	*t0 = tc - h;
	*t1 = tc + h;
	return true;
}

static int julia_intersect(const Object *o, const Ray *r, double tmin, double tmax, Isect *out, int max,
                           struct Stats *st)
{
	(void)st;
	const Julia *j = o->data;
	double len = v3len(r->d);
	if (!(len > 0) || max < 1) return 0;
	Vec3 dir = v3scale(r->d, 1 / len), org = r->o;
	double depth, dmax;
	if (!bound(j, org, dir, &depth, &dmax) || dmax < TOL) return 0;
	if (tmax * len < dmax) dmax = tmax * len;   /* what lies beyond is not asked for */
	if (depth < TOL) depth = TOL;
	/* POV-Ray keeps the iterates in one array per thread, and where the
	 * inside test of a hypercomplex function escapes at the crossing its
	 * normal reads the entries an earlier test left there; we start each
	 * ray with zeros, so the picture stays a function of the ray */
	Stack s;
	for (int k = 0; k < 4; k++) memset(s.v[k], 0, sizeof s.v[k][0] * (size_t)(j->iter + 1));
	bool last = false;
	double dist, dnext = 0;
	Vec3 next = v3add(org, v3scale(dir, depth)), ip = next;
	bool cur = iterate_dist(j, next, dir, &dist, &s), nx = cur;
	if (cur) {
		/* starting inside (a shadow ray from the surface): step off it */
		next = v3add(next, v3scale(dir, 2 * TOL));
		depth += 2 * TOL;
		if (depth > dmax) return 0;
		cur = iterate_dist(j, next, dir, &dist, &s);
	}
	int n = 0;
	while (depth < dmax) {
		for (;;) {
			if (dist < j->precision) dist = j->precision;
			depth += dist;
			if (depth > dmax) return n;
			ip = next;
			next = v3add(next, v3scale(dir, dist));
			nx = iterate_dist(j, next, dir, &dnext, &s);
			if (nx != cur) {
				depth -= dist;
				break;
			}
			dist = dnext;
		}
		/* halve the step to the crossing */
		while (dist > TOL) {
			dist *= 0.5;
			Vec3 mid = v3add(ip, v3scale(dir, dist));
			last = iterate(j, mid, &s);
			if (last == cur) {
				ip = mid;
				depth += dist;
				if (depth > dmax) return n;
			}
		}
		if (!cur) {
			ip = v3add(ip, v3scale(dir, dist));
			depth += dist;
			iterate(j, ip, &s);
		} else if (last != cur) {
			iterate(j, ip, &s);
		}
		double t = depth / len;
		/* POV-Ray drops crossings nearer than 1e-4 (MIN_ISECT_DEPTH): the
		 * one a ray leaving the surface finds at once. Here 1e-4 of the
		 * fractal's own units, so that the cut scales with it */
		if (t > tmin && t < tmax && depth >= NEAR_CUT) {
			out[n].t = t;
			out[n].obj = o;
			out[n].p_local = ip;
			out[n].part = 0;
			out[n].n = stack_normal(j, &s);
			if (++n == max) return n;   /* marching outward: the rest are farther */
		}
		/* POV-Ray stops at the first crossing of a fractal that is not in a
		 * CSG, even one its caller then drops as too near (a shadow ray
		 * leaving the surface): so no farther one may block it */
		if (!o->parent) return n;
		ip = next;
		dist = dnext;
		cur = nx;
	}
	return n;
}

/* The normal is found with the crossing, from the iterates as the march
 * left them (see julia_intersect). */
static Vec3 julia_normal(const Object *o, const Isect *h)
{
	(void)o;
	return h->n;
}

static bool julia_inside(const Object *o, Vec3 p)
{
	Stack s;
	return iterate(o->data, p, &s);
}

static bool julia_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Julia *j = o->data;
	*lo = v3(-j->r, -j->r, -j->r);
	*hi = v3(j->r, j->r, j->r);
	return true;
}

static const ShapeOps julia_ops = {
	.kind = SHAPE_JULIA,
	.intersect = julia_intersect,
	.normal = julia_normal,
	.inside = julia_inside,
	.bounds = julia_bounds,
};

Object *julia_new(Scene *s, const JuliaSpec *js)
{
	Julia *j = arena_alloc(&s->arena, sizeof *j);
	memcpy(j->c, js->c, sizeof j->c);
	memcpy(j->slice, js->slice, sizeof j->slice);
	j->slice_d = js->slice_d;
	j->iter = js->iter;
	j->precision = js->precision;
	j->algebra = js->algebra;
	j->func = js->func;
	j->expo = (Cx){js->expo[0], js->expo[1]};
	if (j->algebra == JULIA_QUATERNION) {
		double r = 1 + sqrt(j->c[0] * j->c[0] + j->c[1] * j->c[1] + j->c[2] * j->c[2] + j->c[3] * j->c[3]);
		r += TOL;
		if (r > 2) r = 2;
		j->r = r;
		j->exit2 = r * r + TOL;
	} else {
		j->r = 4;
		j->exit2 = 16;
	}
	j->r2 = j->r * j->r;
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &julia_ops;
	o->data = j;
	return o;
}
