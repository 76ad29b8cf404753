/* plane.c: plane { N, d }, the set N^.P = d.
 *
 * As in POV-Ray the normal is normalised but d is not divided by |N|, so
 * plane{<0,2,0>,1} is y = 1 (pov-semantics §8.2). The inside is the side the
 * normal points away from, the surface included. A ray
 * running parallel to the plane (|N^.D| < 1e-10 |D|) misses; the test is
 * relative to |D| because local directions need not be unit length.
 */
#include <float.h>
#include <math.h>
#include "geometry/shapes.h"
#include "base/stats.h"

/* The Plane and plane_distance are in shapes.h (the tracer's nearest-hit
 * search inlines them). */
static inline double component(Vec3 v, int k)
{
	return plane_component(v, k);
}

static const ShapeOps plane_ops;

static int plane_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                           Isect *out, int max, struct Stats *st)
{
	(void)st;
	/* |den| >= 1e-10 |D| is tested squared: no square root on every ray
	 * (an unbounded plane is tested by every ray and every shadow ray);
	 * a parallel ray's NaN fails the range test */
	double t = plane_distance(o, r);
	if (max < 1 || !(t > tmin && t < tmax))
		return 0;
	out[0].t = t;
	out[0].obj = o;
	out[0].p_local = v3madd(r->o, r->d, t);
	out[0].part = 0;
	return 1;
}

bool plane_is_bare(const Object *o)
{
	return o->ops == &plane_ops && !o->has_box && !o->nbound && !o->xf && !o->nclip;
}

static Vec3 plane_normal(const Object *o, const Isect *h)
{
	(void)h;
	return ((const Plane *)o->data)->n;
}

/* POV-Ray's tolerance is an absolute 1e-10, which at scale 1e-8 puts a
 * whole slab of the outside "inside". Ours is relative to the magnitudes in
 * the sum, which is the rounding error of a point computed on the surface;
 * at ordinary scales the two agree for every point off the surface by more
 * than 1e-10. */
static bool plane_inside(const Object *o, Vec3 q)
{
	const Plane *p = o->data;
	double m = fmax(fmax(fabs(q.x), fabs(q.y)), fmax(fabs(q.z), fabs(p->d)));
	return v3dot(p->n, q) - p->d < 1e-12 * m + DBL_MIN;
}

static bool plane_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	(void)o; (void)lo; (void)hi;
	return false;
}

/* POV-Ray's Compute_Plane_Min_Max: an untransformed plane whose normal is
 * an axis bounds an intersection holding it on that axis. */
bool plane_half_box(const Object *o, Vec3 *lo, Vec3 *hi)
{
	if (o->ops != &plane_ops || o->xf || o->inverse || o->has_box)
		return false;
	const Plane *p = o->data;
	double n[3] = {p->n.x, p->n.y, p->n.z};
	double l[3] = {-INFINITY, -INFINITY, -INFINITY}, h[3] = {INFINITY, INFINITY, INFINITY};
	bool any = false;
	for (int a = 0; a < 3; a++) {
		if (fabs(n[(a + 1) % 3]) >= 1e-10 || fabs(n[(a + 2) % 3]) >= 1e-10)
			continue;
		any = true;
		if (n[a] > 0)
			h[a] = p->d;
		else
			l[a] = -p->d;
	}
	*lo = v3(l[0], l[1], l[2]);
	*hi = v3(h[0], h[1], h[2]);
	return any;
}

static const ShapeOps plane_ops = {
	.kind = SHAPE_PLANE,
	.intersect = plane_intersect,
	.normal = plane_normal,
	.inside = plane_inside,
	.bounds = plane_bounds,
};

Object *plane_new(Scene *sc, Vec3 normal, double distance)
{
	Object *o = arena_alloc(&sc->arena, sizeof *o);
	Plane *p = arena_alloc(&sc->arena, sizeof *p);
	double l = v3len(normal);
	p->n = l > 0 ? v3scale(normal, 1.0 / l) : v3(0, 1, 0);
	p->d = distance;
	p->axis = -1;
	p->sign = 1;
	for (int k = 0; k < 3; k++)
		if (fabs(component(p->n, k)) == 1 && component(p->n, (k + 1) % 3) == 0 &&
		    component(p->n, (k + 2) % 3) == 0) {
			p->axis = k;
			p->sign = component(p->n, k);
		}
	o->ops = &plane_ops;
	o->data = p;
	return o;
}
