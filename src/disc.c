/* disc.c: disc { C, N, r [, hole] }, a flat ring in the plane through C
 * perpendicular to N.
 *
 * A crossing is the plane hit whose distance from C lies between the hole
 * radius and the outer radius, edges included. For CSG and interiors a disc
 * behaves as POV-Ray's does: the half-space behind the normal (strictly) is
 * "inside", as if the disc were a plane. The hit point is projected onto the
 * plane so secondary rays start exactly on it.
 */
#include "shapes.h"
#include "stats.h"

typedef struct { Vec3 c, n; double r2, h2, r, size; } Disc;

static int disc_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                          Isect *out, int max)
{
	const Disc *dc = o->data;
	double dn = v3dot(r->d, dc->n);
	/* POV-Ray's parallel test is on the cosine (1e-10), which is scale-free */
	if (!(fabs(dn) > 1e-10 * v3len(r->d)) || max < 1) return 0;
	double t = v3dot(v3sub(dc->c, r->o), dc->n) / dn;
	double lim = fmax(tmin, shape_self_t(r, dc->size));
	if (!(t > lim && t < tmax)) return 0;
	if (shape_starts_on_plane(r->o, dc->n, dc->c)) return 0;
	Vec3 p = v3madd(r->o, r->d, t);
	p = v3madd(p, dc->n, -v3dot(v3sub(p, dc->c), dc->n));
	Vec3 q = v3sub(p, dc->c);
	double d2 = v3dot(q, q);
	if (d2 < dc->h2 || d2 > dc->r2) return 0;
	out[0].t = t;
	out[0].obj = o;
	out[0].part = 0;
	out[0].p_local = p;
	return 1;
}

static Vec3 disc_normal(const Object *o, const Isect *h)
{
	(void)h;
	const Disc *dc = o->data;
	return dc->n;
}

static bool disc_inside(const Object *o, Vec3 p)
{
	const Disc *dc = o->data;
	return v3dot(v3sub(p, dc->c), dc->n) < 0;
}

static bool disc_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Disc *dc = o->data;
	Vec3 n = dc->n;
	/* a whisker of thickness keeps slab tests on a flat box well defined */
	double pad = 1e-9 * dc->size;
	Vec3 e = v3(dc->r * sqrt(fmax(0, 1 - n.x * n.x)) + pad, dc->r * sqrt(fmax(0, 1 - n.y * n.y)) + pad,
	            dc->r * sqrt(fmax(0, 1 - n.z * n.z)) + pad);
	*lo = v3sub(dc->c, e);
	*hi = v3add(dc->c, e);
	return true;
}

static const ShapeOps disc_ops = {
	.kind = SHAPE_DISC,
	.intersect = disc_intersect,
	.normal = disc_normal,
	.inside = disc_inside,
	.bounds = disc_bounds,
};

Object *disc_new(Scene *s, Vec3 centre, Vec3 normal, double radius, double hole)
{
	if (!(v3dot(normal, normal) > 0)) return NULL;
	Disc *dc = arena_alloc(&s->arena, sizeof *dc);
	dc->c = centre;
	dc->n = v3norm(normal);
	dc->r = fabs(radius);
	dc->r2 = radius * radius;
	dc->h2 = hole * hole;
	dc->size = fmax(shape_maxabs(centre), dc->r);
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &disc_ops;
	o->data = dc;
	return o;
}
