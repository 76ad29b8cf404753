/* bvh_walk.h: the BVH's node layout and its traversal, as an inline
 * function for the callers on the per-ray path.
 *
 * bvh_traverse() calls its visitor through a pointer, once per object a ray
 * reaches: an indirect call the tracer makes hundreds of millions of times,
 * whose target alternates between the nearest-hit and the any-hit visitor
 * at the same call site, and which keeps the compiler from seeing the
 * visitor's work next to the walk's. bvh_walk() is the same traversal
 * (bvh.c's bvh_traverse_hint is nothing else); a caller that passes a
 * visitor known at compile time (trace.c's find_nearest and find_any) gets
 * the walk specialised for it, with the visitor inlined. Only bvh.c and
 * the tracer's hit search should include this: everyone else goes through
 * bvh.h.
 */
#ifndef SNELL_BVH_WALK_H
#define SNELL_BVH_WALK_H

#include <float.h>
#include <math.h>
#include <stdint.h>

#include "geometry/bvh.h"

#if defined(__SSE2__) && !defined(SNELL_NO_SIMD)
#include <emmintrin.h>
#endif

/* Box tests a ray may defer; the build keeps the depth below this. */
#define BVH_STACK_SIZE 128

typedef struct {
	float b[2][3];                 /* b[0] = low corner, b[1] = high corner */
	int32_t index;                 /* leaf: first object; interior: second child */
	uint16_t count;                /* objects in a leaf; 0 for interior nodes */
	uint16_t pad;
} BvhNode;

_Static_assert(sizeof(BvhNode) == 32, "BVH nodes are meant to be 32 bytes");

/* An interior node as the walk reads it: both children's boxes, face by
 * face (f[face][0] the first child's, f[face][1] the second's; faces
 * numbered as BvhNode.b flattened, 0-2 low x y z, 3-5 high), so that the
 * two slab tests load each pair of faces with one instruction, and both
 * children's references. 64 bytes: one cache line per node visited, where
 * BvhNode pairs cost the node and its two children. Built from the binary
 * tree after the build; the same boxes, so the same answers. */
typedef struct {
	float f[6][2];
	int32_t index[2];              /* child: a BvhPair index, or its first object if a leaf */
	uint16_t count[2];             /* child's objects; 0 for an interior child */
	uint32_t pad;
} BvhPair;

_Static_assert(sizeof(BvhPair) == 64, "BVH pairs are meant to be 64 bytes");

/* The tree is built as pairs (BvhNode is the root's and the flat list's
 * form): the walk reads the root and the pairs, and bvh_info walks them
 * for its figures. */
struct Bvh {
	BvhNode root;                  /* the root's box; a leaf when count > 0 */
	int nnodes;                    /* nodes of the binary tree (0: no tree) */
	BvhPair *pairs;                /* the interior nodes, pairs[0] the root's */
	void *pairs_mem;               /* pairs' allocation (pairs is it, aligned to 64) */
	BvhNode *flat;                    /* small trees: one box per object, in objs order */
	int *leaf;                     /* objs[i]'s leaf: 2 * pair + lane of the pair that
	                                * holds its box, or -1 for a root leaf */
	const Object **objs;           /* tree objects in leaf order */
	int nobjs;
	const Object **unbounded;
	int nunbounded;
	int max_depth;
};

/* 1 + 2*gamma(3), gamma(n) = n*u/(1 - n*u) with u = DBL_EPSILON/2: the
 * worst relative error of (bound - org) * invdir in near and far together. */
static const double BVH_FAR_SCALE = 1.0 + 2.0 * (3.0 * (DBL_EPSILON / 2)) / (1.0 - 3.0 * (DBL_EPSILON / 2));

/* For each sign pattern of a ray's direction (bit k set: component k
 * negative, by its sign bit: 1/-0 is -inf), which of a node's six floats
 * (BvhNode.b flattened) are the near faces (the first three, x y z) and
 * which the far ones: a table row per ray, where each ray worked out six
 * indices from its signs. */
static const int bvh_faces[8][6] = {
	{0, 1, 2, 3, 4, 5}, {3, 1, 2, 0, 4, 5}, {0, 4, 2, 3, 1, 5}, {3, 4, 2, 0, 1, 5},
	{0, 1, 5, 3, 4, 2}, {3, 1, 5, 0, 4, 2}, {0, 4, 5, 3, 1, 2}, {3, 4, 5, 0, 1, 2},
};

/* The ray as the slab test wants it: for each axis the origin, 1/dir,
 * 1/dir * BVH_FAR_SCALE (the far distances' bound, folded in once per ray:
 * the same four roundings as scaling each far distance), and which of a
 * node's six floats is the near and the far face (rows of bvh_faces). */
typedef struct {
	double o[3], inv[3], invf[3];
	const int *near, *far;
} BvhSlabRay;

static inline void bvh_slab_ray(BvhSlabRay *r, Vec3 org, Vec3 dir)
{
	r->o[0] = org.x, r->o[1] = org.y, r->o[2] = org.z;
	r->inv[0] = 1.0 / dir.x, r->inv[1] = 1.0 / dir.y, r->inv[2] = 1.0 / dir.z;
	for (int k = 0; k < 3; k++)
		r->invf[k] = r->inv[k] * BVH_FAR_SCALE;
	/* 1/dir has dir's sign (1/-0 = -inf): taken from dir, the row's
	 * loads need not wait for the divisions */
	int m = (signbit(dir.x) != 0) | (signbit(dir.y) != 0) << 1 | (signbit(dir.z) != 0) << 2;
	r->near = bvh_faces[m];
	r->far = bvh_faces[m] + 3;
}

/* Does the ray enter nd's box within [tmin, tmax]? *entry gets where. */
static inline bool bvh_box_hit(const BvhNode *nd, const BvhSlabRay *r, double tmin, double tmax, double *entry)
{
	const float *b = &nd->b[0][0];
	double x0 = (b[r->near[0]] - r->o[0]) * r->inv[0];
	double x1 = (b[r->far[0]] - r->o[0]) * r->invf[0];
	double y0 = (b[r->near[1]] - r->o[1]) * r->inv[1];
	double y1 = (b[r->far[1]] - r->o[1]) * r->invf[1];
	double z0 = (b[r->near[2]] - r->o[2]) * r->inv[2];
	double z1 = (b[r->far[2]] - r->o[2]) * r->invf[2];
	/* written so that a NaN distance changes nothing */
	tmin = x0 > tmin ? x0 : tmin;
	tmin = y0 > tmin ? y0 : tmin;
	tmin = z0 > tmin ? z0 : tmin;
	tmax = x1 < tmax ? x1 : tmax;
	tmax = y1 < tmax ? y1 : tmax;
	tmax = z1 < tmax ? z1 : tmax;
	*entry = tmin;
	return tmin <= tmax;
}

/* The ray as the pair test wants it: each axis's origin, 1/dir and
 * 1/dir * BVH_FAR_SCALE in both lanes, set up once per traversal (not per
 * node), and the slab ray's faces (a BvhPair row, f[face], is 8 bytes:
 * the face's number scales in the address). */
typedef struct {
#if defined(__SSE2__) && !defined(SNELL_NO_SIMD)
	__m128d o[3], inv[3], invf[3];
#endif
	const int *near, *far;
	const BvhSlabRay *r;
} BvhPairRay;

static inline void bvh_pair_ray(BvhPairRay *v, const BvhSlabRay *r)
{
#if defined(__SSE2__) && !defined(SNELL_NO_SIMD)
	for (int k = 0; k < 3; k++) {
		v->o[k] = _mm_set1_pd(r->o[k]);
		v->inv[k] = _mm_set1_pd(r->inv[k]);
		v->invf[k] = _mm_set1_pd(r->invf[k]);
	}
#endif
	v->near = r->near;
	v->far = r->far;
	v->r = r;
}

/* bvh_box_hit on a pair node's two children at once, the first in the low
 * lane and the second in the high one, each face pair one load: the same
 * operations on each lane in the same order as the scalar test, so the
 * same answers and entry distances to the bit (maxpd/minpd keep the second
 * operand on NaN, as the scalar selects do). Returns bit 0 for the first
 * child and bit 1 for the second. */
static inline int bvh_pair_hit(const BvhPair *p, const BvhPairRay *v, double tmin, double tmax,
                               double *ea, double *ec)
{
#if defined(__SSE2__) && !defined(SNELL_NO_SIMD)
	__m128d lo = _mm_set1_pd(tmin), hi = _mm_set1_pd(tmax);
	for (int k = 0; k < 3; k++) {
		__m128d n = _mm_cvtps_pd(_mm_castpd_ps(_mm_load_sd((const double *)p->f[v->near[k]])));
		__m128d x = _mm_cvtps_pd(_mm_castpd_ps(_mm_load_sd((const double *)p->f[v->far[k]])));
		__m128d t0 = _mm_mul_pd(_mm_sub_pd(n, v->o[k]), v->inv[k]);
		__m128d t1 = _mm_mul_pd(_mm_sub_pd(x, v->o[k]), v->invf[k]);
		lo = _mm_max_pd(t0, lo);
		hi = _mm_min_pd(t1, hi);
	}
	_mm_storel_pd(ea, lo);
	_mm_storeh_pd(ec, lo);
	return _mm_movemask_pd(_mm_cmple_pd(lo, hi));
#else
	BvhNode a, c;
	for (int i = 0; i < 6; i++) {
		(&a.b[0][0])[i] = p->f[i][0];
		(&c.b[0][0])[i] = p->f[i][1];
	}
	return bvh_box_hit(&a, v->r, tmin, tmax, ea) | bvh_box_hit(&c, v->r, tmin, tmax, ec) << 1;
#endif
}

/* The walk of bvh_traverse_hint (bvh.h), plus entered (may be NULL):
 * whether the caller's previous ray got into the tree, kept by the
 * caller and updated here. When it did, the root's box is not tested
 * (the root pair's test turns back a ray that misses it: the same
 * answer), so that a ray entering the tree as its neighbour did pays for
 * one box test less and one that misses, after a neighbour that missed
 * too, still stops at the root's box. */
static inline __attribute__((always_inline)) bool
bvh_walk(const Bvh *b, Vec3 org, Vec3 dir, double tmin, double *tmax, BvhVisit visit, void *ctx,
         int *hint, bool *entered)
{
	/* the hinted object first, under the same box test the traversal
	 * would give it (so an object is never seen outside its box) */
	int first = hint ? *hint : -1;
	if (first >= b->nunbounded + b->nobjs)
		first = -1;
	if (first >= 0 && first < b->nunbounded && visit(ctx, b->unbounded[first], tmax))
		return true;
	for (int i = 0; i < b->nunbounded; i++)
		if (i != first && visit(ctx, b->unbounded[i], tmax)) {
			if (hint)
				*hint = i;
			return true;
		}
	if (b->nnodes == 0)
		return false;

	BvhSlabRay r;
	bvh_slab_ray(&r, org, dir);
	double t;
	first -= b->nunbounded;
	/* (an object the hint tried is visited again if the walk reaches it:
	 * a visit must not change anything when it finds nothing) */
	if (b->flat) {
		if (first >= 0 && bvh_box_hit(&b->flat[first], &r, tmin, *tmax, &t) &&
		    visit(ctx, b->objs[first], tmax))
			return true;
		for (int i = 0; i < b->nobjs; i++)
			if (bvh_box_hit(&b->flat[i], &r, tmin, *tmax, &t) && visit(ctx, b->objs[i], tmax)) {
				if (hint)
					*hint = b->nunbounded + i;
				return true;
			}
		return false;
	}
	/* Deferred subtrees (a pair index, or a leaf's first object and
	 * count) with the distance at which the ray enters them, so that one
	 * the ray cannot reach before the closest hit so far is dropped
	 * without touching its node. */
	int32_t stack[BVH_STACK_SIZE];
	uint16_t scount[BVH_STACK_SIZE];
	double enter[BVH_STACK_SIZE];
	int sp = 0;
	double t0, t1;
	/* The root's box first, the hinted object's after it: every box in
	 * the tree lies within the root's as floats, and the slab test is
	 * monotonic in each face (a NaN only widens an interval), so a ray
	 * that misses the root misses them all; the shadow rays that pass by
	 * the objects pay for neither the pair set-up nor the hint's box. For
	 * the same reason the root pair's test alone turns such a ray back,
	 * and the root's box is left out after a ray that got into the tree
	 * (entered). */
	if (!(entered && *entered && !b->root.count) && !bvh_box_hit(&b->root, &r, tmin, *tmax, &t0)) {
		if (entered)
			*entered = false;
		return false;
	}
	if (entered)
		*entered = true;
	BvhPairRay pr;
	bvh_pair_ray(&pr, &r);
	if (first >= 0) {
		/* its leaf's box, in its lane of the pair that holds it (the
		 * pair test's lanes are the scalar test to the bit, so this is
		 * the answer the walk would give); a root leaf's is the root's,
		 * just passed with the same bounds */
		int l = b->leaf[first];
		if ((l < 0 || (bvh_pair_hit(&b->pairs[l >> 1], &pr, tmin, *tmax, &t, &t1) >> (l & 1) & 1)) &&
		    visit(ctx, b->objs[first], tmax))
			return true;
	}
	/* the subtree at hand: pairs[cur] when count is 0, else a leaf */
	int32_t cur = b->root.count ? b->root.index : 0;
	unsigned count = b->root.count;
	for (;;) {
		if (count > 0) {
			for (unsigned i = 0; i < count; i++)
				if (visit(ctx, b->objs[cur + i], tmax)) {
					if (hint)
						*hint = b->nunbounded + cur + (int)i;
					return true;
				}
		} else {
			const BvhPair *p = &b->pairs[cur];
			int m = bvh_pair_hit(p, &pr, tmin, *tmax, &t0, &t1);
			/* Branches, not selects, choose the child: a predicted
			 * branch lets the next node's loads start before this
			 * node's box test is done, where an index computed from
			 * the test would wait for it. */
			if (m == 3) {
				/* nearer child first */
				if (t1 < t0) {
					stack[sp] = p->index[0];
					scount[sp] = p->count[0];
					enter[sp++] = t0;
					cur = p->index[1];
					count = p->count[1];
				} else {
					stack[sp] = p->index[1];
					scount[sp] = p->count[1];
					enter[sp++] = t1;
					cur = p->index[0];
					count = p->count[0];
				}
				continue;
			}
			if (m == 1) {
				cur = p->index[0];
				count = p->count[0];
				continue;
			}
			if (m == 2) {
				cur = p->index[1];
				count = p->count[1];
				continue;
			}
		}
		for (;;) {
			if (sp == 0) {
				/* still at the root pair: its test turned the ray back */
				if (entered)
					*entered = cur != 0 || count != 0;
				return false;
			}
			sp--;
			if (enter[sp] <= *tmax)
				break;
		}
		cur = stack[sp];
		count = scount[sp];
	}
}

#endif
