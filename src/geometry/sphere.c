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
 *
 * A rotation, translation or uniform scale is taken into the centre and
 * radius (as POV-Ray does for a sphere without a transform of its own), so
 * that the sphere of `object { Ball scale s translate p }` tests the world
 * ray directly. The direction's length is divided out once, through
 * a = d.d: the perpendicular part uses b/a, and the roots c/q and q/a.
 */
#include <math.h>
#include "geometry/shapes.h"
#include "base/stats.h"

/* ax[j]: where the transforms taken in have turned the sphere's axis j
 * (unit; uv_mapping measures its angles against the original axes); an
 * untransformed sphere shares the identity's axes, so that a million of
 * them take 48 bytes each, not 112 */
typedef struct { Vec3 c; double r, inv_r; const Vec3 *ax; } Sphere;

static const Vec3 identity_axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

static int sphere_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                            Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Sphere *s = o->data;
	double a = v3dot(r->d, r->d);
	if (!(a > 0) || max < 1)
		return 0;
	double ia = 1.0 / a;
	Vec3 f = v3sub(r->o, s->c);
	double b = v3dot(f, r->d);               /* -t_ca * a */
	Vec3 perp = v3madd(f, r->d, -b * ia);
	double r2 = s->r * s->r;
	double disc = r2 - v3dot(perp, perp);
	double tie = r2 < 1 ? 1e-10 * r2 : 1e-10;
	if (!(disc > tie))
		return 0;
	double c = v3dot(f, f) - r2;
	double q = -(b + copysign(sqrt(a * disc), b));
	/* t0 = c/q: its sign is known without the division, and a root at or
	 * behind the origin is of no use to a caller looking ahead (the root
	 * a secondary ray leaving the surface starts at) */
	double t1 = q * ia;
	double t0 = tmin >= 0 && !(c > 0 && q > 0) && !(c < 0 && q < 0) ? 0 : q != 0 ? c / q : 0;
	if (t0 > t1) {
		double tmp = t0;
		t0 = t1;
		t1 = tmp;
	}
	int n = 0;
	double ts[2] = {t0, t1};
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
	/* the hit is on the surface: |P - C| is the radius (POV-Ray's
	 * formula; no square root), unless the point's rounding is large
	 * against the radius (a tiny sphere far out) */
	Vec3 d = v3sub(h->p_local, s->c);
	double k2 = v3dot(d, d) * (s->inv_r * s->inv_r);
	if (fabs(k2 - 1) < 1e-12)
		return v3scale(d, s->inv_r);
	return v3norm(d);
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

static bool sphere_absorb(Scene *sc, Object *o, const Transform *t)
{
	double k = mat_similarity_scale(&t->fwd);
	if (k == 0)
		return false;
	Sphere *s = arena_dup(&sc->arena, o->data, sizeof *s);
	s->c = mat_point(&t->fwd, s->c);
	s->r *= k;
	s->inv_r = s->r != 0 ? 1 / fabs(s->r) : 0;
	Vec3 *ax = arena_alloc(&sc->arena, 3 * sizeof *ax);
	for (int j = 0; j < 3; j++)
		ax[j] = v3scale(mat_dir(&t->fwd, s->ax[j]), 1 / k);
	s->ax = ax;
	o->data = s;
	return true;
}

/* uv_mapping's uv (POV-Ray's Sphere::UVCoord), from the direction of the
 * hit in the sphere's original frame: u the longitude from +x towards +z,
 * v the latitude from the south pole (0) to the north (1). */
static bool sphere_hit_uv(const Object *o, const Isect *h, double uv[2])
{
	const Sphere *s = o->data;
	Vec3 d = v3sub(h->p_local, s->c);
	double x = v3dot(d, s->ax[0]), y = v3dot(d, s->ax[1]), z = v3dot(d, s->ax[2]);
	double len = sqrt(x * x + y * y + z * z);
	uv[0] = uv[1] = 0;
	if (len == 0)
		return true;
	x /= len;
	y /= len;
	z /= len;
	uv[0] = shape_uv_turn(x, z);
	uv[1] = 0.5 + asin(y) / 3.14159265358979323846;
	return true;
}

static const ShapeOps sphere_ops = {
	.kind = SHAPE_SPHERE,
	.intersect = sphere_intersect,
	.normal = sphere_normal,
	.inside = sphere_inside,
	.bounds = sphere_bounds,
	.absorb = sphere_absorb,
	.hit_uv = sphere_hit_uv,
};

Object *sphere_new(Scene *sc, Vec3 centre, double radius)
{
	Object *o = arena_alloc(&sc->arena, sizeof *o);
	Sphere *s = arena_alloc(&sc->arena, sizeof *s);
	s->c = centre;
	s->r = radius;
	s->inv_r = radius != 0 ? 1 / fabs(radius) : 0;
	s->ax = identity_axes;
	o->ops = &sphere_ops;
	o->data = s;
	return o;
}
