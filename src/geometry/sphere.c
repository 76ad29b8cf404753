/* sphere.c: sphere { C, r }.
 *
 * The ray is solved in the precise form of Haines, Guenther and
 * Akenine-Moeller (Ray Tracing Gems, ch. 7): the discriminant is taken from
 * the component of (O - C) perpendicular to the ray, r^2 - |f_perp|^2,
 * which does not cancel catastrophically for distant origins, and the near
 * root comes from c/q so that it stays accurate when the origin sits on the
 * surface (the case every secondary ray is in). The local direction need
 * not be unit length: we solve with the unit direction and divide by its
 * length so t keeps the caller's units.
 *
 * POV-Ray decides silhouette ties with r^2 - d_perp^2 > 1e-10; we use the
 * same test for r >= 1 and scale it by r^2 below, where an absolute 1e-10
 * would swallow a sphere of radius 1e-5 whole. POV-Ray also drops roots
 * at or below 1e-6 and beyond 1e7; we leave near and far limits to the
 * caller (the tracer uses relative ray offsets and no far limit).
 */
#include <math.h>
#include "geometry/scene.h"
#include "base/stats.h"

typedef struct { Vec3 c; double r; } Sphere;

static int sphere_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                            Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Sphere *s = o->data;
	double len = v3len(r->d);
	if (!(len > 0) || max < 1)
		return 0;
	Vec3 d = v3scale(r->d, 1.0 / len);
	Vec3 f = v3sub(r->o, s->c);
	double b = v3dot(f, d);                  /* -t_ca */
	Vec3 perp = v3madd(f, d, -b);
	double r2 = s->r * s->r;
	double disc = r2 - v3dot(perp, perp);
	double tie = r2 < 1 ? 1e-10 * r2 : 1e-10;
	if (!(disc > tie))
		return 0;
	double c = v3dot(f, f) - r2;
	double q = -(b + copysign(sqrt(disc), b));
	double t0 = q != 0 ? c / q : 0, t1 = q;
	if (t0 > t1) {
		double tmp = t0;
		t0 = t1;
		t1 = tmp;
	}
	int n = 0;
	double ts[2] = {t0 / len, t1 / len};
	for (int i = 0; i < 2 && n < max; i++)
		if (ts[i] > tmin && ts[i] < tmax) {
			out[n].t = ts[i];
			out[n].obj = o;
			out[n].p_local = v3madd(r->o, r->d, ts[i]);
			out[n].part = i;
			n++;
		}
	return n;
}

static Vec3 sphere_normal(const Object *o, const Isect *h)
{
	const Sphere *s = o->data;
	return v3norm(v3sub(h->p_local, s->c));
}

static bool sphere_inside(const Object *o, Vec3 p)
{
	const Sphere *s = o->data;
	Vec3 f = v3sub(p, s->c);
	return v3dot(f, f) < s->r * s->r;
}

static bool sphere_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Sphere *s = o->data;
	double r = fabs(s->r);
	*lo = v3sub(s->c, v3(r, r, r));
	*hi = v3add(s->c, v3(r, r, r));
	return true;
}

static const ShapeOps sphere_ops = {
	.kind = SHAPE_SPHERE,
	.intersect = sphere_intersect,
	.normal = sphere_normal,
	.inside = sphere_inside,
	.bounds = sphere_bounds,
};

Object *sphere_new(Scene *sc, Vec3 centre, double radius)
{
	Object *o = arena_alloc(&sc->arena, sizeof *o);
	Sphere *s = arena_alloc(&sc->arena, sizeof *s);
	s->c = centre;
	s->r = radius;
	o->ops = &sphere_ops;
	o->data = s;
	return o;
}
