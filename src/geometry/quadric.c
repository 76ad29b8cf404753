/* quadric.c: quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }, the surface
 * f(P) = A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0.
 *
 * Along a ray f is a quadratic in t, solved with its origin moved to the
 * point of the ray nearest the local origin (where quadrics are normally
 * centred, the scene's transforms doing the placing) so that far cameras do
 * not cancel the roots away. Each hit is then pulled onto the surface by a
 * Newton step along the gradient. Inside is f <= 0 (POV-Ray); the surface
 * is unbounded in general, so no bounding box is claimed.
 */
#include "geometry/shapes.h"
#include "base/stats.h"

typedef struct {
	double A, B, C, D, E, F, G, H, I, J;
	double size;         /* a length the shape is made on, for the self-hit cut */
} Quadric;

static double qform(const Quadric *q, Vec3 v)
{
	return v.x * (q->A * v.x + q->D * v.y + q->E * v.z) + v.y * (q->B * v.y + q->F * v.z) +
	       q->C * v.z * v.z;
}

static Vec3 qgrad(const Quadric *q, Vec3 p)
{
	return v3(2 * q->A * p.x + q->D * p.y + q->E * p.z + q->G,
	          2 * q->B * p.y + q->D * p.x + q->F * p.z + q->H,
	          2 * q->C * p.z + q->E * p.x + q->F * p.y + q->I);
}

static double qval(const Quadric *q, Vec3 p)
{
	return qform(q, p) + q->G * p.x + q->H * p.y + q->I * p.z + q->J;
}

static int quadric_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                             Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Quadric *q = o->data;
	double dd = v3dot(r->d, r->d);
	if (!(dd > 0)) return 0;
	double ts = -v3dot(r->o, r->d) / dd;
	Vec3 os = v3madd(r->o, r->d, ts);
	double a = qform(q, r->d);
	double b = 0.5 * v3dot(qgrad(q, os), r->d);
	double c = qval(q, os);
	double t0 = 0, t1 = 0;
	int nr = shape_quadratic(a, b, c, &t0, &t1);
	double roots[2] = {t0, t1};
	double lim = fmax(tmin, shape_self_t(r, q->size));
	int n = 0;
	for (int i = 0; i < nr && n < max; i++) {
		double t = ts + roots[i];
		if (!(t > lim && t < tmax)) continue;
		Vec3 p = v3madd(r->o, r->d, t);
		Vec3 g = qgrad(q, p);
		double gg = v3dot(g, g);
		if (gg > 0) p = v3madd(p, g, -qval(q, p) / gg);
		out[n].t = t;
		out[n].obj = o;
		out[n].part = 0;
		out[n].p_local = p;
		n++;
	}
	return n;
}

static Vec3 quadric_normal(const Object *o, const Isect *h)
{
	Vec3 g = qgrad(o->data, h->p_local);
	double l = v3len(g);
	/* a singular point (a cone's tip): no normal exists; pick +y */
	if (!(l > 0)) return v3(0, 1, 0);
	return v3scale(g, 1.0 / l);
}

static bool quadric_inside(const Object *o, Vec3 p)
{
	return qval(o->data, p) <= 0;
}

static bool quadric_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	(void)o; (void)lo; (void)hi;
	return false;
}

static const ShapeOps quadric_ops = {
	.kind = SHAPE_QUADRIC,
	.intersect = quadric_intersect,
	.normal = quadric_normal,
	.inside = quadric_inside,
	.bounds = quadric_bounds, .keeps_bound = true,
};

Object *quadric_new(Scene *s, Vec3 abc, Vec3 def, Vec3 ghi, double j)
{
	Quadric *q = arena_alloc(&s->arena, sizeof *q);
	q->A = abc.x; q->B = abc.y; q->C = abc.z;
	q->D = def.x; q->E = def.y; q->F = def.z;
	q->G = ghi.x; q->H = ghi.y; q->I = ghi.z;
	q->J = j;
	/* The coefficients' own length: sqrt(J/A)-like for ellipsoids, G/A-like
	 * for paraboloids, J/G for a plane. Without it a ray leaving the vertex
	 * of a paraboloid at the local origin would have no cut at all. */
	double qm = fmax(fmax(fabs(q->A), fabs(q->B)), fmax(fmax(fabs(q->C), fabs(q->D)), fmax(fabs(q->E), fabs(q->F))));
	double lm = fmax(fabs(q->G), fmax(fabs(q->H), fabs(q->I)));
	if (qm > 0)
		q->size = fmax(sqrt(fabs(q->J) / qm), lm / qm);
	else if (lm > 0)
		q->size = fabs(q->J) / lm;
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &quadric_ops;
	o->data = q;
	return o;
}
