/* disc.c: disc { C, N, r [, hole] }, a flat ring in the plane through C
 * perpendicular to N.
 *
 * A crossing is the plane hit whose distance from C lies between the hole
 * radius and the outer radius, edges included. For CSG and interiors a disc
 * behaves as POV-Ray's does: the half-space behind the normal (strictly) is
 * "inside", as if the disc were a plane. The hit point is projected onto the
 * plane so secondary rays start exactly on it.
 */
#include "geometry/shapes.h"
#include "base/stats.h"

typedef struct { Vec3 c, n; double r2, h2, r, size; Vec3 blo, bhi; } Disc;

static int disc_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                          Isect *out, int max, struct Stats *st)
{
	(void)st;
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

/* POV-Ray's box, not the tightest one, because here the box shows: the
 * disc's solid is a half-space, and CSG intersects its members' boxes, so
 * intersection { sphere {0, 0.8} disc {<0,0.1,0>, <0.3,1,0>, 0.5} } is cut
 * to the disc's box in POV-Ray (verified by rendering; the lower part of the
 * sphere is clipped on one side). POV-Ray's box is the square [-r, r]^2 of
 * its canonical disc, SMALL_TOLERANCE (1e-3) thick, turned by the shortest
 * rotation from +z to N, then boxed again. Copied for the picture's sake;
 * the 1e-3 is absolute as in POV-Ray (too thick only errs on the safe side
 * for tiny discs; for huge ones it is still far above the hit precision). */
static bool disc_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Disc *dc = o->data;
	*lo = dc->blo;
	*hi = dc->bhi;
	return true;
}

static void pov_box(Disc *dc)
{
	Vec3 n = dc->n, ex, ey;
	double sxy = sqrt(n.x * n.x + n.y * n.y);
	if (fabs(n.z) > 1.0 - 1e-10 || !(sxy > 0)) {
		/* POV-Ray rotates about x by 0 or 180 degrees */
		ex = v3(1, 0, 0);
		ey = v3(0, n.z < 0 ? -1 : 1, 0);
		n = v3(0, 0, n.z < 0 ? -1 : 1);
	} else {
		/* Rodrigues' rotation about k = (z x N)/|z x N| by acos(N.z) */
		Vec3 k = v3(-n.y / sxy, n.x / sxy, 0);
		double c = n.z, sn = sxy;
		Vec3 axes[2] = {v3(1, 0, 0), v3(0, 1, 0)};
		for (int i = 0; i < 2; i++) {
			Vec3 v = axes[i];
			axes[i] = v3add(v3add(v3scale(v, c), v3scale(v3cross(k, v), sn)),
			                v3scale(k, v3dot(k, v) * (1 - c)));
		}
		ex = axes[0];
		ey = axes[1];
	}
	double r = dc->r, th = 1e-3;
	for (int i = 0; i < 8; i++) {
		Vec3 q = v3add(dc->c, v3add(v3add(v3scale(ex, i & 1 ? r : -r), v3scale(ey, i & 2 ? r : -r)),
		                            v3scale(n, i & 4 ? th : -th)));
		if (i == 0) {
			dc->blo = dc->bhi = q;
		} else {
			dc->blo = v3(fmin(dc->blo.x, q.x), fmin(dc->blo.y, q.y), fmin(dc->blo.z, q.z));
			dc->bhi = v3(fmax(dc->bhi.x, q.x), fmax(dc->bhi.y, q.y), fmax(dc->bhi.z, q.z));
		}
	}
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
	pov_box(dc);
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &disc_ops;
	o->data = dc;
	return o;
}
