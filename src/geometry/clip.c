/* clip.c: clipped_by and bounded_by with POV-Ray 3.7's semantics.
 *
 * A clip is a set of solids: a crossing of the object survives only where
 * its point lies inside all of them, and the object's inside test asks
 * them too (but a CSG difference inverts only the shape, never its clip:
 * object_inside_inverted). A bound is a promise that the object lies inside
 * it: a ray that neither crosses the bound anywhere along its whole line
 * nor starts inside it skips the object. POV-Ray keeps no check that the
 * promise holds, so a bound that is too small cuts the object, and the
 * picture shows it: whole rays vanish, not parts of the surface.
 *
 * Both also narrow the object's bounding box to the intersection of their
 * boxes when that is smaller (by volume) than the object's own, and the box
 * then works as a bound of its own: a ray that misses it misses the object.
 * A top-level primitive loses its bound altogether (POV-Ray's default
 * Remove_Bounds), keeping only that box; CSG, quadric, poly and text keep
 * theirs (ShapeOps.keeps_bound).
 */
#include <math.h>
#include "geometry/clip.h"
#include "geometry/bvh.h"
#include "base/stats.h"

static Object **copy_list(Scene *s, Object **l, int n)
{
	Object **c = arena_alloc(&s->arena, (size_t)n * sizeof *c);
	for (int i = 0; i < n; i++)
		c[i] = object_copy(s, l[i]);
	return c;
}

void clip_copy(Scene *s, Object *c, const Object *o)
{
	if (o->nbound)
		c->bound = copy_list(s, o->bound, o->nbound);
	if (o->nclip)
		c->clip = o->clip == o->bound ? c->bound : copy_list(s, o->clip, o->nclip);
}

void clip_transform(Scene *s, Object *o, const Transform *t)
{
	for (int i = 0; i < o->nbound; i++)
		object_transform(s, o->bound[i], t);
	if (o->clip != o->bound)
		for (int i = 0; i < o->nclip; i++)
			object_transform(s, o->clip[i], t);
}

static double volume(Vec3 lo, Vec3 hi)
{
	return (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
}

/* Narrow [*lo, *hi] (volume *v; INFINITY when unbounded) to the common box
 * of the list when that is smaller. Inverted or unbounded members leave
 * the box as it is, as in POV-Ray. */
static void narrow(Object **l, int n, Vec3 *lo, Vec3 *hi, double *v, bool *fin)
{
	if (!n)
		return;
	Vec3 a = v3(-INFINITY, -INFINITY, -INFINITY), b = v3(INFINITY, INFINITY, INFINITY);
	for (int i = 0; i < n; i++) {
		Vec3 l2, h2;
		if (!bvh_object_bounds(l[i], &l2, &h2))
			continue;
		a = v3(fmax(a.x, l2.x), fmax(a.y, l2.y), fmax(a.z, l2.z));
		b = v3(fmin(b.x, h2.x), fmin(b.y, h2.y), fmin(b.z, h2.z));
	}
	if (!isfinite(a.x + a.y + a.z + b.x + b.y + b.z))
		return;
	if (a.x > b.x || a.y > b.y || a.z > b.z)
		b = a;                  /* empty: a point box bounds nothing */
	double nv = volume(a, b);
	if (!*fin || nv < *v) {
		*lo = a;
		*hi = b;
		*v = nv;
		*fin = true;
	}
}

void object_limit_box(Object *o)
{
	o->has_box = false;
	if (!o->nclip && !o->nbound)
		return;
	Vec3 lo, hi;
	bool fin = bvh_object_bounds(o, &lo, &hi);
	double v = fin ? volume(lo, hi) : INFINITY;
	narrow(o->bound, o->nbound, &lo, &hi, &v, &fin);
	narrow(o->clip, o->nclip, &lo, &hi, &v, &fin);
	if (fin) {
		o->has_box = true;
		o->box_lo = lo;
		o->box_hi = hi;
	}
}

/* The slab test: does the ray enter [lo, hi] within (tmin, tmax)? */
static bool box_entered(Vec3 lo, Vec3 hi, const Ray *r, double tmin, double tmax)
{
	double o[3] = {r->o.x, r->o.y, r->o.z}, d[3] = {r->d.x, r->d.y, r->d.z};
	double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
	double t0 = tmin, t1 = tmax;
	for (int k = 0; k < 3; k++) {
		if (d[k] == 0) {
			if (o[k] < l[k] || o[k] > h[k])
				return false;
			continue;
		}
		double a = (l[k] - o[k]) / d[k], b = (h[k] - o[k]) / d[k];
		if (a > b) { double x = a; a = b; b = x; }
		if (a > t0) t0 = a;
		if (b < t1) t1 = b;
		if (t0 > t1)
			return false;
	}
	return true;
}

bool clip_ray_may_hit(const Object *o, const Ray *r, double tmin, double tmax, struct Stats *st)
{
	if (o->has_box && !box_entered(o->box_lo, o->box_hi, r, tmin, tmax))
		return false;
	for (int i = 0; i < o->nbound; i++) {
		const Object *b = o->bound[i];
		if (st)
			st->isect_tests[SHAPE_BOUND_REGION]++;
		Isect tmp[ISECT_MAX];
		if (!object_inside(b, r->o) && object_intersect(b, r, tmin, INFINITY, tmp, ISECT_MAX, st) == 0)
			return false;
		if (st)
			st->isect_hits[SHAPE_BOUND_REGION]++;
	}
	return true;
}

bool clip_contains(const Object *o, Vec3 p)
{
	for (int i = 0; i < o->nclip; i++)
		if (!object_inside(o->clip[i], p))
			return false;
	return true;
}

int clip_filter(const Object *o, const Ray *r, Isect *out, int n, struct Stats *st)
{
	int k = 0;
	for (int i = 0; i < n; i++) {
		if (st)
			st->isect_tests[SHAPE_CLIP_REGION]++;
		if (clip_contains(o, v3madd(r->o, r->d, out[i].t))) {
			out[k++] = out[i];
			if (st)
				st->isect_hits[SHAPE_CLIP_REGION]++;
		}
	}
	return k;
}

void clip_link_top(Object *o)
{
	if (o->nbound && o->csg == CSG_NONE && !o->ops->keeps_bound) {
		o->bound = NULL;
		o->nbound = 0;
	}
}
