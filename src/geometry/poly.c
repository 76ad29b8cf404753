/* poly.c: poly { N, <a0, a1, ...> }, cubic { <20> } and quartic { <35> }:
 * the surface where a polynomial of total degree N in x, y, z is zero,
 * solid where it is negative.
 *
 * The coefficients are kept in POV-Ray's order: x's power descending, then
 * y's, then z's, each over what the total degree leaves (for N = 2: x², xy,
 * xz, x, y², yz, y, z², z, 1). That order is exactly a nested Horner scheme
 * (x outermost, z innermost), so along a ray o + s d every coordinate is a
 * linear polynomial in s and the whole polynomial in s comes from Horner
 * steps on polynomials instead of on numbers: no binomial tables, and one
 * rounding per step.
 *
 * Where POV-Ray solves that polynomial from the ray origin (closed-form
 * cubic and quartic unless `sturm`, Sturm sequences on [0, 1e7] above), the
 * expansion here is about the point of the ray nearest the local origin, so
 * a far camera does not cancel the digits away, and the roots come from
 * roots.c's isolation by derivatives, which keeps full precision at double
 * roots. `sturm` is therefore accepted and changes nothing. The search runs
 * over the part of the ray inside the object's clipped_by box when it has
 * one, and otherwise inside a bound on the roots' size. POV-Ray
 * bounds no poly (its box is the clip's), and neither does this: it sits
 * outside the bounding hierarchy unless clipped or bounded.
 */
#include "geometry/shapes.h"
#include "geometry/roots.h"
#include "base/stats.h"

typedef struct {
	int order, nterms;
	double *c;           /* POV-Ray's term order */
	double size;         /* a length the coefficients are made on */
} Poly;

/* p *= (a + b s), p of degree *deg (-1: zero), capped at cap. */
static void mul_linear(double *p, int *deg, double a, double b, int cap)
{
	if (*deg < 0)
		return;
	int nd = *deg + 1 <= cap ? *deg + 1 : cap;
	if (nd > *deg)
		p[nd] = 0;
	for (int m = nd; m > 0; m--)
		p[m] = a * p[m] + b * p[m - 1];
	p[0] *= a;
	*deg = nd;
}

static void add_poly(double *p, int *deg, const double *q, int qdeg)
{
	for (int m = *deg + 1; m <= qdeg; m++)
		p[m] = 0;
	for (int m = 0; m <= qdeg; m++)
		p[m] += q[m];
	if (qdeg > *deg)
		*deg = qdeg;
}

/* The polynomial along o + s d, coefficients of s^0..s^order into e. */
static void along_ray(const Poly *pl, Vec3 o, Vec3 d, double *e)
{
	int n = pl->order, term = 0;
	double P[ROOTS_MAX_DEGREE + 1], Q[ROOTS_MAX_DEGREE + 1], R[ROOTS_MAX_DEGREE + 1];
	int dp = -1;
	for (int i = n; i >= 0; i--) {
		int dq = -1;
		for (int j = n - i; j >= 0; j--) {
			int dr = -1;
			for (int k = n - i - j; k >= 0; k--) {
				mul_linear(R, &dr, o.z, d.z, n);
				double c = pl->c[term++];
				if (dr < 0) {
					if (c == 0)
						continue;
					R[0] = c;
					dr = 0;
				} else {
					R[0] += c;
				}
			}
			mul_linear(Q, &dq, o.y, d.y, n);
			if (dr >= 0)
				add_poly(Q, &dq, R, dr);
		}
		mul_linear(P, &dp, o.x, d.x, n);
		if (dq >= 0)
			add_poly(P, &dp, Q, dq);
	}
	for (int m = 0; m <= n; m++)
		e[m] = m <= dp ? P[m] : 0;
}

static void powers(double v, int n, double *pw)
{
	pw[0] = 1;
	for (int i = 1; i <= n; i++)
		pw[i] = pw[i - 1] * v;
}

static double poly_value(const Poly *pl, Vec3 p)
{
	int n = pl->order, term = 0;
	double x[ROOTS_MAX_DEGREE + 1], y[ROOTS_MAX_DEGREE + 1], z[ROOTS_MAX_DEGREE + 1];
	powers(p.x, n, x);
	powers(p.y, n, y);
	powers(p.z, n, z);
	double sum = 0;
	for (int i = n; i >= 0; i--)
		for (int j = n - i; j >= 0; j--)
			for (int k = n - i - j; k >= 0; k--) {
				double c = pl->c[term++];
				if (c != 0)
					sum += c * x[i] * y[j] * z[k];
			}
	return sum;
}

static Vec3 poly_gradient(const Poly *pl, Vec3 p)
{
	int n = pl->order, term = 0;
	double x[ROOTS_MAX_DEGREE + 1], y[ROOTS_MAX_DEGREE + 1], z[ROOTS_MAX_DEGREE + 1];
	powers(p.x, n, x);
	powers(p.y, n, y);
	powers(p.z, n, z);
	Vec3 g = v3(0, 0, 0);
	for (int i = n; i >= 0; i--)
		for (int j = n - i; j >= 0; j--)
			for (int k = n - i - j; k >= 0; k--) {
				double c = pl->c[term++];
				if (c == 0)
					continue;
				if (i) g.x += i * c * x[i - 1] * y[j] * z[k];
				if (j) g.y += j * c * x[i] * y[j - 1] * z[k];
				if (k) g.z += k * c * x[i] * y[j] * z[k - 1];
			}
	return g;
}

/* o + t d, computed from a far origin, is off the surface by the rounding
 * of the origin's coordinates; a ray leaving it would meet the surface
 * again there. Newton steps along the gradient put it back (kept only
 * while they shrink the polynomial's value). */
static Vec3 onto_surface(const Poly *pl, Vec3 p)
{
	double f = poly_value(pl, p);
	for (int it = 0; it < 2 && f != 0; it++) {
		Vec3 g = poly_gradient(pl, p);
		double gg = v3dot(g, g);
		if (!(gg > 0) || !isfinite(gg))
			break;
		Vec3 np = v3madd(p, g, -f / gg);
		double nf = poly_value(pl, np);
		if (!(fabs(nf) < fabs(f)))
			break;
		p = np;
		f = nf;
	}
	return p;
}

/* The ray's parameter range inside the world box lo..hi (wo, wd: the ray
 * in world space); false when it misses. */
static bool box_span(Vec3 wo, Vec3 wd, Vec3 lo, Vec3 hi, double *t0, double *t1)
{
	double a = -INFINITY, b = INFINITY;
	const double o[3] = {wo.x, wo.y, wo.z}, d[3] = {wd.x, wd.y, wd.z};
	const double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
	for (int i = 0; i < 3; i++) {
		if (d[i] == 0) {
			if (o[i] < l[i] || o[i] > h[i])
				return false;
			continue;
		}
		double u = (l[i] - o[i]) / d[i], v = (h[i] - o[i]) / d[i];
		if (u > v) { double w = u; u = v; v = w; }
		if (u > a) a = u;
		if (v < b) b = v;
	}
	*t0 = a;
	*t1 = b;
	return a <= b;
}

static int poly_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                          Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Poly *pl = o->data;
	double dl = v3len(r->d);
	if (!(dl > 0))
		return 0;
	/* A hit outside a clip is dropped anyway, so the search may stop at the
	 * clips' box; a bound alone only decides whether the shape is tested
	 * (POV-Ray keeps hits outside it), so its box must not narrow it. */
	if (o->has_box && o->nclip && (o->nbound == 0 || o->bound == o->clip)) {
		Vec3 wo = r->o, wd = r->d;
		if (o->xf) {
			wo = mat_point(&o->xf->fwd, r->o);
			wd = mat_dir(&o->xf->fwd, r->d);
		}
		double b0, b1;
		if (!box_span(wo, wd, o->box_lo, o->box_hi, &b0, &b1))
			return 0;
		/* a hair wider, so a root on the box's face is not lost */
		double pad = 1e-9 * (b1 - b0) + 1e-12 * fabs(b1);
		tmin = fmax(tmin, b0 - pad);
		tmax = fmin(tmax, b1 + pad);
		if (!(tmin < tmax))
			return 0;
	}
	Vec3 dn = v3scale(r->d, 1.0 / dl);
	double ts = -v3dot(r->o, dn);                 /* along dn, in length units */
	Vec3 q = v3madd(r->o, dn, ts);
	int n = pl->order;
	double e[ROOTS_MAX_DEGREE + 1];
	along_ray(pl, q, dn, e);

	/* Leading terms that are rounding noise against the rest at the
	 * polynomial's own length scale would put spurious roots far away. */
	double big = 0, lk = 1, w[ROOTS_MAX_DEGREE + 1];
	for (int i = 0; i <= n; i++) {
		w[i] = fabs(e[i]) * lk;
		big = fmax(big, w[i]);
		lk *= pl->size;
	}
	while (n > 0 && !(w[n] > 1e-13 * big))
		n--;
	if (n <= 0)
		return 0;
	/* Fujiwara's bound on the size of every root */
	double bound = 0;
	for (int k = 1; k <= n; k++) {
		double v = fabs(e[n - k] / e[n]);
		if (k == n)
			v *= 0.5;
		if (v > 0)
			bound = fmax(bound, pow(v, 1.0 / k));
	}
	bound = 2 * bound * (1 + 1e-12) + 1e-300;
	double lo = fmax(-bound, tmin * dl - ts), hi = fmin(bound, tmax * dl - ts);
	if (!(lo <= hi))
		return 0;
	double roots[ROOTS_MAX_DEGREE];
	int nr = roots_in(e, n, lo, hi, roots);

	double lim = fmax(tmin, shape_root_self_t(r, pl->size));
	int nh = 0;
	for (int i = 0; i < nr && nh < max; i++) {
		double t = (ts + roots[i]) / dl;
		if (!(t > lim && t < tmax))
			continue;
		out[nh].t = t;
		out[nh].obj = o;
		out[nh].part = 0;
		out[nh].p_local = onto_surface(pl, v3madd(r->o, r->d, t));
		nh++;
	}
	return nh;
}

static Vec3 poly_normal(const Object *o, const Isect *h)
{
	Vec3 g = poly_gradient(o->data, h->p_local);
	double l = v3len(g);
	/* a singular point: POV-Ray's choice */
	if (!(l > 0) || !isfinite(l))
		return v3(1, 0, 0);
	return v3scale(g, 1.0 / l);
}

static bool poly_inside(const Object *o, Vec3 p)
{
	return poly_value(o->data, p) <= 0;
}

static bool poly_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	(void)o; (void)lo; (void)hi;
	return false;
}

static const ShapeOps poly_ops = {
	.kind = SHAPE_POLY,
	.intersect = poly_intersect,
	.normal = poly_normal,
	.inside = poly_inside,
	.bounds = poly_bounds, .keeps_bound = true,
};

int poly_term_count(int order)
{
	return (order + 1) * (order + 2) * (order + 3) / 6;
}

Object *poly_new(Scene *s, int order, const double *coef)
{
	if (order < 1 || order > ROOTS_MAX_DEGREE)
		return NULL;
	Poly *pl = arena_alloc(&s->arena, sizeof *pl);
	pl->order = order;
	pl->nterms = poly_term_count(order);
	pl->c = arena_dup(&s->arena, coef, (size_t)pl->nterms * sizeof *coef);
	/* The length the coefficients are made on: the constant term against
	 * the largest term of top degree, as the radius of x^N + ... - r^N. */
	double top = 0;
	int term = 0;
	for (int i = order; i >= 0; i--)
		for (int j = order - i; j >= 0; j--)
			for (int k = order - i - j; k >= 0; k--, term++)
				if (i + j + k == order)
					top = fmax(top, fabs(pl->c[term]));
	double c0 = fabs(pl->c[pl->nterms - 1]);
	pl->size = top > 0 && c0 > 0 ? pow(c0 / top, 1.0 / order) : 1;
	if (!(pl->size > 0) || !isfinite(pl->size))
		pl->size = 1;
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &poly_ops;
	o->data = pl;
	return o;
}
