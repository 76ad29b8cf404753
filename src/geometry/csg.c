/* csg.c: union, merge, intersection and difference (pov-semantics §8.2).
 *
 * A CSG object collects its children's crossings and keeps those that lie
 * on the boundary of the combined solid: union keeps all of them (inner
 * surfaces stay visible, unless the union is turned inside out: then it
 * keeps what a merge keeps), merge drops a crossing inside any other child,
 * intersection keeps one inside every other child, and difference {A B C}
 * is A intersected with the inverses of B and C, done here by negating the
 * inside test instead of flipping the children. Children carry transforms
 * that map straight to world space (scene.c pushes a CSG's transforms down
 * to them), so every child sees the same ray. The reported Isect names the
 * primitive that was hit; texture and interior inheritance from the CSG
 * parent is resolved by the tracer.
 *
 * A CSG of many children gets a bounding hierarchy of its own over them
 * (built by its prepare hook once the scene is final, kept in o->data), so
 * that a ray tests only the children whose boxes it enters, and the inside
 * tests that decide which crossings count ask only the children whose
 * boxes hold the point: a point query is a ray segment of length zero.
 * Without the tree (few children, or before prepare) the children are
 * walked in turn; both ways give the same crossings.
 */
#include <math.h>
#include "geometry/scene.h"
#include "geometry/bvh.h"
#include "base/stats.h"
#include "geometry/bvh.h"

/* From this many children on a CSG builds its tree. */
#define TREE_MIN 8

/* Keep the nearest `max` crossings when a union reports more than fit. */
static void keep(Isect *out, int *n, int max, const Isect *h)
{
	Isect *slot = isect_slot(out, n, max, h->t);
	if (slot)
		*slot = *h;
}

static const Bvh *tree_of(const Object *o)
{
	return o->nchildren >= TREE_MIN ? o->data : NULL;
}

/* Does member c take p out of (difference) or into (the others) the
 * combination? A subtracted member is its shape inverted but its clip
 * kept, as in POV-Ray, so a point outside its clip is taken out too. */
static bool member_claims(const Object *o, const Object *c, Vec3 p)
{
	if (o->csg == CSG_DIFFERENCE)
		return !object_inside_inverted(c, p);
	return object_inside(c, p);
}

/* A point query: is p claimed by some child other than skip and skip2? */
typedef struct {
	const Object *o, *skip, *skip2;
	Vec3 p;
} PointQuery;

static bool visit_point(void *ctx, const Object *c, double *tmax)
{
	(void)tmax;
	const PointQuery *q = ctx;
	return c != q->skip && c != q->skip2 && member_claims(q->o, c, q->p);
}

static bool inside_other(const Object *o, const Object *skip, const Object *skip2, Vec3 p)
{
	const Bvh *b = tree_of(o);
	if (b) {
		PointQuery q = {o, skip, skip2, p};
		double tmax = 0;
		return bvh_traverse(b, p, v3(1, 1, 1), 0, &tmax, visit_point, &q);
	}
	for (int j = 0; j < o->nchildren; j++) {
		const Object *c = o->children[j];
		if (c != skip && c != skip2 && member_claims(o, c, p))
			return true;
	}
	return false;
}

/* Is o turned inside out an odd number of times, by `inverse` or by being
 * subtracted in a difference (its own or an enclosing CSG's)? POV-Ray
 * inverts a CSG by inverting its children and turning a union into the
 * intersection of the inverted children (CSG::Invert, then Morph), so an
 * inverted union keeps only the crossings a merge keeps: the inner
 * surfaces of a union cut out of a difference are not drawn. Intersections
 * and merges keep the same crossings either way. */
static bool turned_inside_out(const Object *o)
{
	bool odd = false;
	for (const Object *c = o; c; c = c->parent) {
		odd ^= c->inverse;
		const Object *up = c->parent;
		if (up && up->csg == CSG_DIFFERENCE && up->nchildren && up->children[0] != c)
			odd = !odd;
	}
	return odd;
}

/* Does child c's crossing at p lie on the combined surface? merge_like:
 * a union turned inside out (turned_inside_out). */
static bool accept(const Object *o, const Object *c, Vec3 p, bool merge_like)
{
	const Object *a = o->children[0];
	switch (o->csg) {
	case CSG_UNION:
		return !merge_like || !inside_other(o, c, NULL, p);
	case CSG_MERGE:
		return !inside_other(o, c, NULL, p);
	case CSG_DIFFERENCE:
		/* inside A (unless this is A's own crossing) and in no other part */
		if (c != a && !object_inside(a, p))
			return false;
		return !inside_other(o, c, a, p);
	default:                 /* intersection: inside every other child */
		for (int j = 0; j < o->nchildren; j++)
			if (o->children[j] != c && !object_inside(o->children[j], p))
				return false;
		return true;
	}
}

typedef struct {
	const Object *o;
	const Ray *r;
	double tmin, tmax;
	Isect *out;
	int n, max;
	struct Stats *st;
	bool merge_like;
} RayQuery;

static bool visit_child(void *ctx, const Object *c, double *tmax)
{
	(void)tmax;                /* every crossing counts, not only the nearest */
	RayQuery *q = ctx;
	Isect buf[ISECT_MAX];
	int k = object_intersect(c, q->r, q->tmin, q->tmax, buf, ISECT_MAX, q->st);
	for (int m = 0; m < k; m++)
		if (accept(q->o, c, v3madd(q->r->o, q->r->d, buf[m].t), q->merge_like))
			keep(q->out, &q->n, q->max, &buf[m]);
	return false;
}

/* The children's crossings that lie on the combined surface; each child's
 * test is counted into st under its own kind (object_intersect counts this
 * one under the CSG's). */
static int csg_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                         Isect *out, int max, struct Stats *st)
{
	RayQuery q = {o, r, tmin, tmax, out, 0, max, st,
	              o->csg == CSG_UNION && turned_inside_out(o)};
	const Bvh *b = tree_of(o);
	if (b) {
		double t = tmax;
		bvh_traverse(b, r->o, r->d, tmin, &t, visit_child, &q);
	} else {
		for (int i = 0; i < o->nchildren; i++)
			visit_child(&q, o->children[i], NULL);
	}
	return q.n;
}

static Vec3 csg_normal(const Object *o, const Isect *h)
{
	(void)o;
	return object_normal(h);
}

static bool csg_inside(const Object *o, Vec3 p)
{
	if (o->nchildren == 0)
		return false;
	switch (o->csg) {
	case CSG_UNION:
	case CSG_MERGE:
		return inside_other(o, NULL, NULL, p);
	case CSG_DIFFERENCE:
		return object_inside(o->children[0], p) && !inside_other(o, o->children[0], NULL, p);
	default:
		for (int j = 0; j < o->nchildren; j++)
			if (!object_inside(o->children[j], p))
				return false;
		return true;
	}
}

/* A height field is solid all the way down, below its box: POV-Ray leaves
 * it out of an intersection's box, and a tree's point queries, which ask
 * only the children whose boxes hold the point, would miss it. */
static bool solid_past_box(const Object *c)
{
	return c->csg == CSG_NONE && c->ops->solid_past_bounds;
}

static bool csg_prepare(Object *o)
{
	if (o->nchildren < TREE_MIN || o->data)
		return true;
	for (int j = 0; j < o->nchildren; j++)
		if (solid_past_box(o->children[j]))
			return true;         /* walked child by child */
	o->data = bvh_build(o->children, o->nchildren);
	return o->data != NULL;
}

static void csg_release(Object *o)
{
	if (o->nchildren >= TREE_MIN) {
		bvh_free(o->data);
		o->data = NULL;
	}
}

/* World box of a child: its local box through its own transform (single:
 * as POV-Ray's min_extent has it, bvh_object_extent). */
static bool child_box(const Object *c, Vec3 *lo, Vec3 *hi, bool single)
{
	if (c->has_box)
		return bvh_object_bounds(c, lo, hi);
	if (single)
		return bvh_object_extent(c, lo, hi);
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

/* A box as POV-Ray stores one: the corner in float, the lengths in float,
 * the far corner their sum in double (Make_BBox_from_min_max and back). */
static void float_box(Vec3 *lo, Vec3 *hi)
{
	float c[3] = {(float)lo->x, (float)lo->y, (float)lo->z};
	float l[3] = {(float)(hi->x - lo->x), (float)(hi->y - lo->y), (float)(hi->z - lo->z)};
	*lo = v3(c[0], c[1], c[2]);
	*hi = v3((double)c[0] + l[0], (double)c[1] + l[1], (double)c[2] + l[2]);
}

/* The members' world boxes combined by the CSG's kind. *empty (if given)
 * is set when the boxes of an intersection do not overlap. */
static bool csg_box(const Object *o, Vec3 *lo, Vec3 *hi, bool single, bool *empty)
{
	bool any = false;
	if (empty)
		*empty = false;
	for (int j = 0; j < o->nchildren; j++) {
		Vec3 a, b;
		bool fin = child_box(o->children[j], &a, &b, single);
		if (fin && single)
			float_box(&a, &b);
		if (o->csg == CSG_UNION || o->csg == CSG_MERGE) {
			if (!fin)
				return false;
		} else if (o->csg == CSG_DIFFERENCE && j > 0) {
			break;               /* only A limits A - B */
		} else if (!fin || solid_past_box(o->children[j])) {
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
	/* an axis-aligned plane cuts an intersection's box on its axis, as
	 * POV-Ray's CSG::Compute_BBox has it */
	for (int j = 0; any && o->csg == CSG_INTERSECTION && j < o->nchildren; j++) {
		Vec3 a, b;
		if (plane_half_box(o->children[j], &a, &b)) {
			*lo = v3(fmax(lo->x, a.x), fmax(lo->y, a.y), fmax(lo->z, a.z));
			*hi = v3(fmin(hi->x, b.x), fmin(hi->y, b.y), fmin(hi->z, b.z));
		}
	}
	if (any && (lo->x > hi->x || lo->y > hi->y || lo->z > hi->z)) {
		*hi = *lo;              /* empty: a degenerate box still bounds nothing */
		if (empty)
			*empty = true;
	}
	return any;
}

static bool csg_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	return csg_box(o, lo, hi, false, NULL);
}

/* ---- the box min_extent reports ----
 * POV-Ray keeps a CSG's bounding box as a float corner and float lengths.
 * It makes it from its members' boxes once, when the CSG is made
 * (CSG::Compute_BBox); from then on every transform of the CSG boxes that
 * box, eight corners through the matrix (Recompute_BBox). So a rotated
 * union reports the box of its turned box, which can be much larger than
 * its turned members' boxes, and scripts that place objects by min_extent
 * rely on it. The tracer bounds a CSG by its members, not by this box. */

#define POV_CRITICAL_LENGTH 1e6  /* a longer box counts as unbounded */
#define POV_HALF_HUGE 1e10       /* half of POV-Ray's BOUND_HUGE */

static void set_pov_box(Scene *s, Object *o, Vec3 lo, Vec3 hi)
{
	float *b = arena_alloc(&s->arena, 6 * sizeof *b);
	b[0] = (float)lo.x;
	b[1] = (float)lo.y;
	b[2] = (float)lo.z;
	b[3] = (float)(hi.x - lo.x);
	b[4] = (float)(hi.y - lo.y);
	b[5] = (float)(hi.z - lo.z);
	o->pov_box = b;
}

static void seal_pov_box(Scene *s, Object *o)
{
	Vec3 lo, hi;
	bool empty;
	if (!csg_box(o, &lo, &hi, true, &empty))
		return;                  /* unbounded: reported as +-1e10 */
	/* POV-Ray keeps its first, unbounded box when the members' boxes do not
	 * meet, and makes an over-long one unbounded */
	if (empty || hi.x - lo.x > POV_CRITICAL_LENGTH || hi.y - lo.y > POV_CRITICAL_LENGTH ||
	    hi.z - lo.z > POV_CRITICAL_LENGTH) {
		lo = v3(-POV_HALF_HUGE, -POV_HALF_HUGE, -POV_HALF_HUGE);
		hi = v3(POV_HALF_HUGE, POV_HALF_HUGE, POV_HALF_HUGE);
	}
	set_pov_box(s, o, lo, hi);
}

void csg_transform_pov_box(Scene *s, Object *o, const Transform *t)
{
	if (!o->pov_box)
		return;
	const float *b = o->pov_box;
	Vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (int i = 0; i < 8; i++) {
		Vec3 c = v3(b[0] + (i & 1 ? (double)b[3] : 0.0), b[1] + (i & 2 ? (double)b[4] : 0.0),
		            b[2] + (i & 4 ? (double)b[5] : 0.0));
		c = mat_point(&t->fwd, c);
		lo = v3(fmin(lo.x, c.x), fmin(lo.y, c.y), fmin(lo.z, c.z));
		hi = v3(fmax(hi.x, c.x), fmax(hi.y, c.y), fmax(hi.z, c.z));
	}
	lo = v3(fmax(lo.x, -POV_HALF_HUGE), fmax(lo.y, -POV_HALF_HUGE), fmax(lo.z, -POV_HALF_HUGE));
	hi = v3(fmin(hi.x, POV_HALF_HUGE), fmin(hi.y, POV_HALF_HUGE), fmin(hi.z, POV_HALF_HUGE));
	set_pov_box(s, o, lo, hi);   /* a new box: a copied CSG shares the old */
}

static bool csg_extent(const Object *o, const Mat4 *xf, Vec3 *lo, Vec3 *hi)
{
	(void)xf;                    /* a CSG's transforms are in its members */
	const float *b = o->pov_box;
	if (!b)
		return csg_box(o, lo, hi, true, NULL);
	*lo = v3(b[0], b[1], b[2]);
	*hi = v3((double)b[0] + b[3], (double)b[1] + b[4], (double)b[2] + b[5]);
	return true;
}

static const ShapeOps union_ops = {
	.kind = SHAPE_CSG_UNION, .intersect = csg_intersect, .normal = csg_normal,
	.inside = csg_inside, .bounds = csg_bounds, .extent = csg_extent,
	.prepare = csg_prepare, .release = csg_release,
};
static const ShapeOps merge_ops = {
	.kind = SHAPE_CSG_MERGE, .intersect = csg_intersect, .normal = csg_normal,
	.inside = csg_inside, .bounds = csg_bounds, .extent = csg_extent,
	.prepare = csg_prepare, .release = csg_release,
};
/* POV-Ray counts a difference as an intersection */
static const ShapeOps intersection_ops = {
	.kind = SHAPE_CSG_INTERSECTION, .intersect = csg_intersect, .normal = csg_normal,
	.inside = csg_inside, .bounds = csg_bounds, .extent = csg_extent,
	.prepare = csg_prepare, .release = csg_release,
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
	seal_pov_box(s, o);
	return o;
}
