/* torus.c: torus { R, r }, the major circle of radius R in the x-z plane
 * around the y axis, swept by a circle of radius r.
 *
 * The surface is the quartic (|P|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + z^2).
 * Rather than a closed-form quartic formula (which loses most of its digits
 * near double roots) or POV-Ray's Sturm sequences, the roots are isolated
 * by calculus: between consecutive roots of the derivative a polynomial is
 * monotone, so each such piece holds at most one root, which a bracketed
 * Newton iteration finds to full precision. The derivative's roots come from
 * the same procedure one degree down, ending at a quadratic. All of this
 * runs on a bounded interval: the part of the ray inside the bounding
 * sphere of radius R + r, with the ray origin first moved to the point of
 * the ray nearest the centre so the coefficients stay of the torus's size.
 * Hits are finally placed exactly on the tube (the nearest point on the
 * major circle plus r along the normal).
 *
 * `sturm` is accepted by the parser and changes nothing: this solver is
 * always the careful one.
 */
#include "geometry/shapes.h"
#include "base/stats.h"

typedef struct { double R, r; } Torus;

/* c[0] + c[1] x + ... + c[n] x^n */
static double poly_eval(const double *c, int n, double x, double *deriv)
{
	double p = c[n], dp = 0;
	for (int i = n - 1; i >= 0; i--) {
		dp = dp * x + p;
		p = p * x + c[i];
	}
	if (deriv) *deriv = dp;
	return p;
}

/* The single root of c in [lo, hi] where c(lo) and c(hi) have opposite
 * signs: Newton steps, falling back to bisection whenever a step would
 * leave the bracket. */
static double poly_bracketed(const double *c, int n, double lo, double hi, double flo)
{
	double x = 0.5 * (lo + hi);
	for (int it = 0; it < 100; it++) {
		double d, f = poly_eval(c, n, x, &d);
		if (f == 0) return x;
		if ((f < 0) == (flo < 0)) lo = x;
		else hi = x;
		double nx = d != 0 ? x - f / d : 0.5 * (lo + hi);
		if (!(nx > lo && nx < hi)) nx = 0.5 * (lo + hi);
		if (nx == x || hi - lo <= 4e-16 * fmax(fabs(lo), fabs(hi))) return nx;
		x = nx;
	}
	return x;
}

/* Real roots of the degree-n polynomial c (c[n] != 0) inside (lo, hi), in
 * increasing order. */
static int poly_roots(const double *c, int n, double lo, double hi, double *out)
{
	if (n == 1) {
		double x = -c[0] / c[1];
		if (x > lo && x < hi) { out[0] = x; return 1; }
		return 0;
	}
	double dc[4];
	for (int i = 1; i <= n; i++) dc[i - 1] = i * c[i];
	double crit[4];
	int nc = poly_roots(dc, n - 1, lo, hi, crit);
	double edges[6];
	int ne = 0;
	edges[ne++] = lo;
	for (int i = 0; i < nc; i++) edges[ne++] = crit[i];
	edges[ne++] = hi;
	int nr = 0;
	double fprev = poly_eval(c, n, edges[0], NULL);
	for (int i = 0; i + 1 < ne; i++) {
		double a = edges[i], b = edges[i + 1];
		double fb = poly_eval(c, n, b, NULL);
		if (fprev == 0 && i > 0) {
			/* exactly on a critical point: a double root; report it twice so
			 * crossing parity is kept */
			if (nr < 4) out[nr++] = a;
		} else if ((fprev < 0) != (fb < 0) && fb != 0) {
			out[nr++] = poly_bracketed(c, n, a, b, fprev);
		}
		fprev = fb;
		if (nr >= 4) break;
	}
	return nr;
}

/* The nearest point of the swept circle's centre line to p, and which of
 * the quartic's two factors p lies on (the second only for spindle tori). */
static Vec3 core_point(const Torus *tr, Vec3 p)
{
	double rho = sqrt(p.x * p.x + p.z * p.z);
	if (!(rho > 0)) return v3(tr->R, 0, 0);
	double s = tr->R / rho;
	Vec3 c = v3(p.x * s, 0, p.z * s);
	if (tr->r > tr->R) {
		double outer = (rho - tr->R) * (rho - tr->R) + p.y * p.y - tr->r * tr->r;
		double inner = (rho + tr->R) * (rho + tr->R) + p.y * p.y - tr->r * tr->r;
		if (fabs(inner) < fabs(outer)) c = v3neg(c);
	}
	return c;
}

static int torus_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                           Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Torus *tr = o->data;
	double R = tr->R, rr = tr->r, size = R + rr;
	double dl = v3len(r->d);
	if (!(dl > 0)) return 0;
	Vec3 dn = v3scale(r->d, 1.0 / dl);
	double ts = -v3dot(r->o, dn);                 /* along dn, in length units */
	Vec3 q = v3madd(r->o, dn, ts);
	double qq = v3dot(q, q);
	double h2 = size * size - qq;
	if (!(h2 > 0)) return 0;
	double h = sqrt(h2) * (1 + 1e-9) + 1e-12 * size;

	double beta = v3dot(q, dn);                   /* ~0 after the shift */
	double gamma = qq + R * R - rr * rr;
	double e = dn.x * dn.x + dn.z * dn.z;
	double f = q.x * dn.x + q.z * dn.z;
	double g = q.x * q.x + q.z * q.z;
	double R4 = 4 * R * R;
	double c[5] = {
		gamma * gamma - R4 * g,
		4 * beta * gamma - 2 * R4 * f,
		4 * beta * beta + 2 * gamma - R4 * e,
		4 * beta,
		1,
	};
	double roots[4];
	int nr = poly_roots(c, 4, -h, h, roots);

	double lim = fmax(tmin, shape_self_t(r, size));
	int n = 0;
	for (int i = 0; i < nr && n < max; i++) {
		double t = (ts + roots[i]) / dl;
		if (!(t > lim && t < tmax)) continue;
		Vec3 p = v3madd(r->o, r->d, t);
		Vec3 cp = core_point(tr, p);
		Vec3 nrm = v3norm(v3sub(p, cp));
		if (v3dot(nrm, nrm) > 0) p = v3madd(cp, nrm, rr);
		out[n].t = t;
		out[n].obj = o;
		out[n].part = 0;
		out[n].p_local = p;
		n++;
	}
	return n;
}

static Vec3 torus_normal(const Object *o, const Isect *h)
{
	const Torus *tr = o->data;
	Vec3 n = v3norm(v3sub(h->p_local, core_point(tr, h->p_local)));
	if (v3dot(n, n) == 0) return v3(0, 1, 0);
	return n;
}

/* pov-semantics §8.2: y^2 + (sqrt(x^2+z^2) - R)^2 <= r^2 */
static bool torus_inside(const Object *o, Vec3 p)
{
	const Torus *tr = o->data;
	double rho = sqrt(p.x * p.x + p.z * p.z) - tr->R;
	return p.y * p.y + rho * rho <= tr->r * tr->r;
}

static bool torus_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Torus *tr = o->data;
	double w = tr->R + tr->r;
	*lo = v3(-w, -tr->r, -w);
	*hi = v3(w, tr->r, w);
	return true;
}

/* uv_mapping's uv (POV-Ray's Torus::CalcUV): u the angle around the y
 * axis, running from 1 at -x the other way round from +z, v the angle
 * around the tube from its inner side, both over a full turn. */
static bool torus_hit_uv(const Object *o, const Isect *h, double uv[2])
{
	const double pi = 3.14159265358979323846;
	const Torus *tr = o->data;
	Vec3 p = h->p_local;
	uv[0] = 1.0 - (atan2(p.z, p.x) + pi) / (2 * pi);
	double rho = sqrt(p.x * p.x + p.z * p.z) - tr->R;
	uv[1] = (atan2(p.y, rho) + pi) / (2 * pi);
	return true;
}

static const ShapeOps torus_ops = {
	.kind = SHAPE_TORUS,
	.intersect = torus_intersect,
	.normal = torus_normal,
	.inside = torus_inside,
	.bounds = torus_bounds,
	.hit_uv = torus_hit_uv,
};

Object *torus_new(Scene *s, double major, double minor)
{
	Torus *tr = arena_alloc(&s->arena, sizeof *tr);
	tr->R = major;
	tr->r = fabs(minor);
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &torus_ops;
	o->data = tr;
	return o;
}
