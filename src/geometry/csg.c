/* csg.c: union, merge, intersection and difference (pov-semantics §8.2).
 *
 * A CSG object collects its children's crossings and keeps those that lie
 * on the boundary of the combined solid: union keeps all of them (inner
 * surfaces stay visible), merge drops a crossing inside any other child,
 * intersection keeps one inside every other child, and difference {A B C}
 * is A intersected with the inverses of B and C, done here by negating the
 * inside test instead of flipping the children. Children carry transforms
 * that map straight to world space (scene.c pushes a CSG's transforms down
 * to them), so every child sees the same ray. The reported Isect names the
 * primitive that was hit; texture and interior inheritance from the CSG
 * parent is resolved by the tracer.
 */
#include <math.h>
#include "geometry/scene.h"
#include "base/stats.h"
#include "geometry/bvh.h"

/* Keep the nearest `max` crossings when a union reports more than fit. */
static void keep(Isect *out, int *n, int max, const Isect *h)
{
	if (*n < max) {
		out[(*n)++] = *h;
		return;
	}
	int far = 0;
	for (int i = 1; i < *n; i++)
		if (out[i].t > out[far].t)
			far = i;
	if (h->t < out[far].t)
		out[far] = *h;
}

/* Is p inside child j as the combination sees it? */
static bool child_in(const Object *o, int j, Vec3 p)
{
	if (o->csg == CSG_DIFFERENCE && j > 0)
		return object_inside_inverted(o->children[j], p);
	return object_inside(o->children[j], p);
}

static bool accept(const Object *o, int i, Vec3 p)
{
	switch (o->csg) {
	case CSG_UNION:
		return true;
	case CSG_MERGE:
		for (int j = 0; j < o->nchildren; j++)
			if (j != i && object_inside(o->children[j], p))
				return false;
		return true;
	default:                 /* intersection, difference */
		for (int j = 0; j < o->nchildren; j++)
			if (j != i && !child_in(o, j, p))
				return false;
		return true;
	}
}

/* The children's crossings that lie on the combined surface; each child's
 * test is counted into st under its own kind (object_intersect counts this
 * one under the CSG's). */
static int csg_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                         Isect *out, int max, struct Stats *st)
{
	Isect buf[ISECT_MAX];
	int n = 0;
	for (int i = 0; i < o->nchildren; i++) {
		int k = object_intersect(o->children[i], r, tmin, tmax, buf, ISECT_MAX, st);
		for (int m = 0; m < k; m++)
			if (accept(o, i, v3madd(r->o, r->d, buf[m].t)))
				keep(out, &n, max, &buf[m]);
	}
	return n;
}

static Vec3 csg_normal(const Object *o, const Isect *h)
{
	(void)o;
	return object_normal(h);
}

static bool csg_inside(const Object *o, Vec3 p)
{
	if (o->csg == CSG_UNION || o->csg == CSG_MERGE) {
		for (int j = 0; j < o->nchildren; j++)
			if (object_inside(o->children[j], p))
				return true;
		return false;
	}
	for (int j = 0; j < o->nchildren; j++)
		if (!child_in(o, j, p))
			return false;
	return o->nchildren > 0;
}

/* World box of a child: its local box through its own transform. */
static bool child_box(const Object *c, Vec3 *lo, Vec3 *hi)
{
	if (c->has_box)
		return bvh_object_bounds(c, lo, hi);
	if (c->inverse || !c->ops->bounds || !c->ops->bounds(c, lo, hi))
		return false;
	if (c->csg != CSG_NONE || !c->xf)
		return true;
	Vec3 a = *lo, b = *hi;
	for (int k = 0; k < 8; k++) {
		Vec3 q = v3(k & 1 ? b.x : a.x, k & 2 ? b.y : a.y, k & 4 ? b.z : a.z);
		q = mat_point(&c->xf->fwd, q);
		if (k == 0) {
			*lo = *hi = q;
		} else {
			*lo = v3(fmin(lo->x, q.x), fmin(lo->y, q.y), fmin(lo->z, q.z));
			*hi = v3(fmax(hi->x, q.x), fmax(hi->y, q.y), fmax(hi->z, q.z));
		}
	}
	return true;
}

static bool csg_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	bool any = false;
	for (int j = 0; j < o->nchildren; j++) {
		Vec3 a, b;
		bool fin = child_box(o->children[j], &a, &b);
		if (o->csg == CSG_UNION || o->csg == CSG_MERGE) {
			if (!fin)
				return false;
		} else if (o->csg == CSG_DIFFERENCE && j > 0) {
			break;               /* only A limits A - B */
		} else if (!fin) {
			continue;            /* an unbounded member does not widen an intersection */
		}
		if (!any) {
			*lo = a;
			*hi = b;
			any = true;
		} else if (o->csg == CSG_UNION || o->csg == CSG_MERGE) {
			*lo = v3(fmin(lo->x, a.x), fmin(lo->y, a.y), fmin(lo->z, a.z));
			*hi = v3(fmax(hi->x, b.x), fmax(hi->y, b.y), fmax(hi->z, b.z));
		} else {
			*lo = v3(fmax(lo->x, a.x), fmax(lo->y, a.y), fmax(lo->z, a.z));
			*hi = v3(fmin(hi->x, b.x), fmin(hi->y, b.y), fmin(hi->z, b.z));
		}
	}
	if (any && (lo->x > hi->x || lo->y > hi->y || lo->z > hi->z))
		*hi = *lo;              /* empty: a degenerate box still bounds nothing */
	return any;
}

static const ShapeOps union_ops = {
	.kind = SHAPE_CSG_UNION, .intersect = csg_intersect, .normal = csg_normal,
	.inside = csg_inside, .bounds = csg_bounds,
};
static const ShapeOps merge_ops = {
	.kind = SHAPE_CSG_MERGE, .intersect = csg_intersect, .normal = csg_normal,
	.inside = csg_inside, .bounds = csg_bounds,
};
/* POV-Ray counts a difference as an intersection */
static const ShapeOps intersection_ops = {
	.kind = SHAPE_CSG_INTERSECTION, .intersect = csg_intersect, .normal = csg_normal,
	.inside = csg_inside, .bounds = csg_bounds,
};

Object *csg_new(Scene *s, CsgKind kind, Object **children, int n)
{
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->csg = kind == CSG_NONE ? CSG_UNION : kind;
	o->ops = o->csg == CSG_UNION ? &union_ops
	       : o->csg == CSG_MERGE ? &merge_ops : &intersection_ops;
	o->children = arena_alloc(&s->arena, (size_t)(n > 0 ? n : 1) * sizeof *o->children);
	for (int i = 0; i < n; i++) {
		o->children[i] = children[i];
		children[i]->parent = o;
	}
	o->nchildren = n;
	int deep = 0;
	for (int i = 0; i < n; i++)
		deep = children[i]->depth > deep ? children[i]->depth : deep;
	o->depth = deep + 1;
	return o;
}
