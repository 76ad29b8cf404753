/* bvh.c: a bounding volume hierarchy over the top-level objects, built
 * with the binned surface area heuristic and traversed with a small stack.
 *
 * The idea is pbrt's: the tree is one flat array of nodes in depth-first
 * order, here 64-byte pairs, one per interior node, holding both children's
 * boxes and references. Boxes are floats rounded outward
 * from the objects' double boxes, which halves the node without ever making
 * a box smaller than its object. A ray computes 1/dir and the sign of each
 * component once (the sign says which face of each slab is near). At an
 * interior node it tests both children, goes on into the one it enters
 * first and leaves the other on the stack with its entry distance; a
 * deferred subtree that starts beyond the closest hit found meanwhile is
 * dropped unopened. That ordering (rather than pbrt's choice by the sign of
 * the split axis) halved the traversal's instruction count on a dense
 * random field of spheres. Objects with no finite box cannot be placed in
 * a tree and live in a side list that every ray visits.
 * The tree is built straight into its walk's layout, 64-byte pairs (both
 * children of an interior node on one cache line, bvh_walk.h): a node's
 * children get their boxes when it is split, so that beyond the prims
 * there is no scratch, and the walk keeps only the root's box, the pairs,
 * and per object the pair lane that holds its leaf's box (for the shadow
 * hint).
 *
 * Robustness: the slab test enlarges each far distance by 2*gamma(3) of
 * double rounding, so a ray exactly along a box face is never lost to
 * rounding; and because NaN compares false, a zero direction component whose
 * slab distance is 0*inf (origin exactly on that face) leaves the interval
 * as it was instead of poisoning it, so such a ray counts as inside the slab.
 */
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "base/bigmem.h"
#include "geometry/bvh.h"
#include "geometry/bvh_walk.h"

/* Beyond this depth the SAH gives way to median splits, which halve the
 * count and so bound the depth by SAH_DEPTH_LIMIT + log2(n) < BVH_STACK_SIZE. */
#define SAH_DEPTH_LIMIT 64
#define NBINS 16
/* The SAH may stop splitting at this many objects per leaf. */
#define MAX_LEAF 4
/* Cost of visiting one object (callback, ray transform, shape test) in
 * units of one box test. */
#define COST_OBJECT 4.0
/* A box reaching this far is an "infinite" box in all but name (POV-Ray
 * uses 2e10 for its own): it would swallow the tree's root, so its object
 * goes to the side list with the truly unbounded ones. */
#define HUGE_COORD 1e10
/* Up to this many objects a ray tests every object's box in turn instead
 * of walking the tree: no stack, no ordering, fewer boxes (a tree of n
 * has 2n - 1). */
#define FLAT_MAX 8
/* A subtree is worth a thread of its own from this many objects on. */
#define PAR_MIN_OBJECTS 20000

/* Boxes during the build are four floats wide (the fourth is 0 and never
 * read), so that growing one is a vector min and max. */
typedef struct {
	float lo[4], hi[4];
} Box;

/* One object during the build: its box (centre computed when needed). */
typedef struct {
	Box b;
	int index;
} Prim;

/* One builder: the shared arrays, and the pairs it numbers. A subtree
 * built by another thread gets a builder of its own, numbering from the
 * start of the pairs its parent set aside for it. */
typedef struct {
	Prim *prims;
	BvhPair *pairs;
	int *leaf;                     /* Bvh.leaf */
	int next;                      /* the next pair this builder makes */
	int npairs;                    /* pairs made */
	int max_depth;
} Build;

/* The next float below / above a finite f (nextafterf without the call:
 * the build rounds six of them per object). */
static inline float float_down(float f)
{
	uint32_t u;
	memcpy(&u, &f, sizeof u);
	if (f > 0)
		u--;
	else if (f < 0)
		u++;
	else
		u = 0x80000001u;               /* -0 and +0 both go to -FLT_TRUE_MIN */
	memcpy(&f, &u, sizeof f);
	return f;
}

static inline float float_up(float f)
{
	return -float_down(-f);
}

static float round_down(double x)
{
	float f = (float)x;
	if ((double)f > x)
		f = float_down(f);
	/* one more step: the double box itself carries rounding from the
	 * object's transform */
	return float_down(f);
}

static float round_up(double x)
{
	float f = (float)x;
	if ((double)f < x)
		f = float_up(f);
	return float_up(f);
}

static bool finite3(Vec3 v)
{
	return isfinite(v.x) && isfinite(v.y) && isfinite(v.z);
}

static bool object_bounds(const Object *o, Vec3 *lo, Vec3 *hi, bool single);

bool bvh_object_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	return object_bounds(o, lo, hi, false);
}

bool bvh_object_extent(const Object *o, Vec3 *lo, Vec3 *hi)
{
	return object_bounds(o, lo, hi, true);
}

/* single: a shape's own box is first kept as POV-Ray keeps it, a float
 * corner and float lengths, and that box is transformed (min_extent of a
 * rotated torus then has POV-Ray's digits); the BVH takes the box in double
 * precision and rounds it outwards itself. */
static bool object_bounds(const Object *o, Vec3 *lo, Vec3 *hi, bool single)
{
	Vec3 a, b;
	/* An inverted solid is everything outside a finite one. */
	if (!o->ops || o->inverse)
		return false;
	if (o->has_box) {              /* narrowed by clipped_by or bounded_by */
		*lo = o->box_lo;
		*hi = o->box_hi;
		return true;
	}
	if (single && o->ops->extent)
		return o->ops->extent(o, o->xf ? &o->xf->fwd : NULL, lo, hi);
	if (!o->ops->bounds || !o->ops->bounds(o, &a, &b))
		return false;
	if (!finite3(a) || !finite3(b) || a.x > b.x || a.y > b.y || a.z > b.z)
		return false;
	/* A CSG's own transform has been pushed down to its members, whose
	 * boxes its bounds hook already combined in world space. */
	if (o->xf && o->csg == CSG_NONE) {
		if (single) {
			float ax = (float)a.x, ay = (float)a.y, az = (float)a.z;
			float lx = (float)(b.x - a.x), ly = (float)(b.y - a.y), lz = (float)(b.z - a.z);
			a = v3(ax, ay, az);
			b = v3((double)ax + lx, (double)ay + ly, (double)az + lz);
		}
		Vec3 l = v3(INFINITY, INFINITY, INFINITY), h = v3(-INFINITY, -INFINITY, -INFINITY);
		for (int i = 0; i < 8; i++) {
			Vec3 c = v3(i & 1 ? b.x : a.x, i & 2 ? b.y : a.y, i & 4 ? b.z : a.z);
			Vec3 p = mat_point(&o->xf->fwd, c);
			l = v3(fmin(l.x, p.x), fmin(l.y, p.y), fmin(l.z, p.z));
			h = v3(fmax(h.x, p.x), fmax(h.y, p.y), fmax(h.z, p.z));
		}
		a = l;
		b = h;
		if (!finite3(a) || !finite3(b))
			return false;
	}
	*lo = a;
	*hi = b;
	return true;
}

static void box_empty(Box *b)
{
	for (int k = 0; k < 4; k++) {
		b->lo[k] = INFINITY;
		b->hi[k] = -INFINITY;
	}
}

static inline void box_add(Box *b, const Box *a)
{
	/* selects, not branches, over four lanes: vector min/max (minps is
	 * a < b ? a : b, the select written out below) */
#if defined(__SSE2__) && !defined(SNELL_NO_SIMD)
	_mm_storeu_ps(b->lo, _mm_min_ps(_mm_loadu_ps(a->lo), _mm_loadu_ps(b->lo)));
	_mm_storeu_ps(b->hi, _mm_max_ps(_mm_loadu_ps(a->hi), _mm_loadu_ps(b->hi)));
#else
	for (int k = 0; k < 4; k++) {
		b->lo[k] = a->lo[k] < b->lo[k] ? a->lo[k] : b->lo[k];
		b->hi[k] = a->hi[k] > b->hi[k] ? a->hi[k] : b->hi[k];
	}
#endif
}

/* The centre of a prim's box, as a point box (lo = hi). */
static inline void box_centre(Box *c, const Box *a)
{
#if defined(__SSE2__) && !defined(SNELL_NO_SIMD)
	__m128 half = _mm_set1_ps(0.5f);
	__m128 m = _mm_add_ps(_mm_mul_ps(half, _mm_loadu_ps(a->lo)), _mm_mul_ps(half, _mm_loadu_ps(a->hi)));
	_mm_storeu_ps(c->lo, m);
	_mm_storeu_ps(c->hi, m);
#else
	for (int k = 0; k < 4; k++)
		c->lo[k] = c->hi[k] = 0.5f * a->lo[k] + 0.5f * a->hi[k];
#endif
}

static inline float centre(const Prim *p, int k)
{
	return 0.5f * p->b.lo[k] + 0.5f * p->b.hi[k];
}

/* Half the surface area; only ratios of areas are used. */
static double box_area(const Box *b)
{
	double dx = (double)b->hi[0] - b->lo[0];
	double dy = (double)b->hi[1] - b->lo[1];
	double dz = (double)b->hi[2] - b->lo[2];
	return dx * dy + dy * dz + dz * dx;
}

/* Which of NBINS equal slices of [cmin, cmin + extent] holds c. Binning and
 * partitioning both call this, so they agree exactly. */
static int bin_of(float c, float cmin, float scale)
{
	float f = (c - cmin) * scale;      /* compared first: NaN or huge is no int */
	return !(f >= 0) ? 0 : f >= NBINS ? NBINS - 1 : (int)f;
}

/* Reorder prims[start..end) so that the element with rank `mid` along
 * `axis` is in place and everything before it is not greater. */
static void select_median(Prim *p, int start, int end, int mid, int axis)
{
	while (end - start > 1) {
		float pivot = centre(&p[start + (end - start) / 2], axis);
		int i = start, j = end - 1;
		while (i <= j) {
			while (centre(&p[i], axis) < pivot)
				i++;
			while (centre(&p[j], axis) > pivot)
				j--;
			if (i <= j) {
				Prim t = p[i];
				p[i] = p[j];
				p[j] = t;
				i++;
				j--;
			}
		}
		if (mid <= j)
			end = j + 1;
		else if (mid >= i)
			start = i;
		else
			return;
	}
}

typedef struct {
	Box box;
	int count;
} Bin;

/* Counts the objects of prims[start..end) into NBINS bins along each axis
 * by their centres (bin_of's bins) and grows each bin's box by theirs. */
static void bin_all(Bin bins[3][NBINS], const Prim *p, int start, int end, const Box *cent,
                    const float scale[3])
{
#if defined(__SSE2__) && !defined(SNELL_NO_SIMD)
	/* All three axes at once, each lane bin_of's arithmetic (the same
	 * roundings, so the same bins as the partition's scalar bin_of): the
	 * slot is (c - cmin) * scale clamped to [0, NBINS - 1] and truncated,
	 * where maxps's second operand (0) replaces a NaN. Bins start empty, so
	 * every object grows one without a branch on whether it is the first. */
	const __m128 half = _mm_set1_ps(0.5f), zero = _mm_setzero_ps(), top = _mm_set1_ps(NBINS - 1);
	const __m128 cmin = _mm_loadu_ps(cent->lo);
	const __m128 sc = _mm_setr_ps(scale[0], scale[1], scale[2], 0);
	__m128 blo[3][NBINS], bhi[3][NBINS];
	int count[3][NBINS] = {{0}};
	for (int k = 0; k < 3; k++)
		for (int i = 0; i < NBINS; i++) {
			blo[k][i] = _mm_set1_ps(INFINITY);
			bhi[k][i] = _mm_set1_ps(-INFINITY);
		}
	for (int i = start; i < end; i++) {
		__m128 lo = _mm_loadu_ps(p[i].b.lo), hi = _mm_loadu_ps(p[i].b.hi);
		__m128 c = _mm_add_ps(_mm_mul_ps(half, lo), _mm_mul_ps(half, hi));
		__m128 f = _mm_min_ps(_mm_max_ps(_mm_mul_ps(_mm_sub_ps(c, cmin), sc), zero), top);
		int32_t bi[4];
		_mm_storeu_si128((__m128i *)bi, _mm_cvttps_epi32(f));
		for (int k = 0; k < 3; k++) {
			count[k][bi[k]]++;
			blo[k][bi[k]] = _mm_min_ps(lo, blo[k][bi[k]]);
			bhi[k][bi[k]] = _mm_max_ps(hi, bhi[k][bi[k]]);
		}
	}
	for (int k = 0; k < 3; k++)
		for (int i = 0; i < NBINS; i++) {
			_mm_storeu_ps(bins[k][i].box.lo, blo[k][i]);
			_mm_storeu_ps(bins[k][i].box.hi, bhi[k][i]);
			bins[k][i].count = count[k][i];
		}
#else
	for (int k = 0; k < 3; k++)
		for (int i = 0; i < NBINS; i++)
			bins[k][i].count = 0;
	/* a bin's box is set by its first object, grown by the others */
	for (int i = start; i < end; i++) {
		Box c;
		box_centre(&c, &p[i].b);
		for (int k = 0; k < 3; k++) {
			int bi = bin_of(c.lo[k], cent->lo[k], scale[k]);
			if (bins[k][bi].count++)
				box_add(&bins[k][bi].box, &p[i].b);
			else
				bins[k][bi].box = p[i].b;
		}
	}
#endif
}

/* Puts the objects of prims[start..end) whose centre's bin along `axis`
 * is below best_bin, of which there are mid - start, before the others:
 * the k-th misplaced object of [start, mid) counted upward is swapped with
 * the k-th of [mid, end) counted downward, as Hoare's two scans pair them
 * (so the order is theirs, which the tree below depends on). The scans
 * collect a block of misplaced positions at a time without a branch on
 * each object's side, which is a coin toss in a random scene. */
static void partition(Prim *p, int start, int end, int mid, int axis, float cmin, float scale,
                      int best_bin)
{
	enum { BLOCK = 64 };
	int a[BLOCK], b[BLOCK];
	int na = 0, nb = 0, ia = 0, ib = 0;
	int i = start, j = end - 1;
	for (;;) {
		while (ia == na && i < mid) {
			ia = na = 0;
			for (int lim = mid - i < BLOCK ? mid : i + BLOCK; i < lim; i++) {
				a[na] = i;
				na += bin_of(centre(&p[i], axis), cmin, scale) >= best_bin;
			}
		}
		while (ib == nb && j >= mid) {
			ib = nb = 0;
			for (int lim = j - mid < BLOCK ? mid - 1 : j - BLOCK; j > lim; j--) {
				b[nb] = j;
				nb += bin_of(centre(&p[j], axis), cmin, scale) < best_bin;
			}
		}
		/* both sides hold as many misplaced objects */
		if (ia == na || ib == nb)
			return;
		for (; ia < na && ib < nb; ia++, ib++) {
			Prim t = p[a[ia]];
			p[a[ia]] = p[b[ib]];
			p[b[ib]] = t;
		}
	}
}

/* Choose the split of prims[start..end): returns the index of the first
 * object of the second child (after reordering), or -1 for a leaf. */
static int split(Build *bd, int start, int end, int depth, const Box *bounds,
                 const Box *cent)
{
	Prim *p = bd->prims;
	int n = end - start;
	int axis = 0;
	for (int k = 1; k < 3; k++)
		if (cent->hi[k] - cent->lo[k] > cent->hi[axis] - cent->lo[axis])
			axis = k;
	if (!(cent->hi[axis] > cent->lo[axis])) {
		/* All centres coincide: no split separates anything. A leaf
		 * holds them unless there are too many to count in a node. */
		return n <= UINT16_MAX ? -1 : start + n / 2;
	}
	if (depth >= SAH_DEPTH_LIMIT) {
		int mid = start + n / 2;
		select_median(p, start, end, mid, axis);
		return mid;
	}

	Bin bins[3][NBINS];
	float scale[3];
	for (int k = 0; k < 3; k++) {
		float ext = cent->hi[k] - cent->lo[k];
		scale[k] = ext > 0 ? NBINS / ext : 0;
	}
	bin_all(bins, p, start, end, cent, scale);

	/* Candidate k, i puts bins < i on the left. Between two full bins
	 * every i gives the same two sets and cost, so only the first of
	 * them (just past a full bin) is costed: the sweeps run over the
	 * full bins alone (few, in the many small nodes). */
	double area = box_area(bounds);
	double best = INFINITY;
	int best_axis = -1, best_bin = 0;
	for (int k = 0; k < 3; k++) {
		if (scale[k] == 0)
			continue;
		int full[NBINS], m = 0;
		for (int i = 0; i < NBINS; i++)
			if (bins[k][i].count)
				full[m++] = i;
		/* right[j]: count times area of full bins j..m-1 */
		double right[NBINS];
		Box acc = bins[k][full[m - 1]].box;
		int cnt = bins[k][full[m - 1]].count;
		for (int j = m - 1; j > 0; j--) {
			if (j < m - 1) {
				cnt += bins[k][full[j]].count;
				box_add(&acc, &bins[k][full[j]].box);
			}
			right[j] = cnt * box_area(&acc);
		}
		acc = bins[k][full[0]].box;
		cnt = bins[k][full[0]].count;
		for (int j = 1; j < m; j++) {
			if (j > 1) {
				cnt += bins[k][full[j - 1]].count;
				box_add(&acc, &bins[k][full[j - 1]].box);
			}
			double cost = cnt * box_area(&acc) + right[j];
			if (cost < best) {
				best = cost;
				best_axis = k;
				best_bin = full[j - 1] + 1;
			}
		}
	}
	if (best_axis < 0) {
		/* Centres spread but all in one bin on every axis (a few far
		 * outliers): fall back to the median. */
		int mid = start + n / 2;
		select_median(p, start, end, mid, axis);
		return mid;
	}
	/* Two child box tests, then the objects of the children in proportion
	 * to the chance of entering each; against testing them all here. */
	double split_cost = 1.0 + COST_OBJECT * best / (area > 0 ? area : 1);
	if (n <= MAX_LEAF && COST_OBJECT * n <= split_cost)
		return -1;

	int mid = start;
	for (int b = 0; b < best_bin; b++)
		mid += bins[best_axis][b].count;
	partition(p, start, end, mid, best_axis, cent->lo[best_axis], scale[best_axis], best_bin);
	return mid;
}

/* A node's box and the box of its objects' centres. */
static void node_bounds(const Build *bd, int start, int end, Box *bounds, Box *cent)
{
	box_empty(bounds);
	box_empty(cent);
	for (int i = start; i < end; i++) {
		Box c;
		box_add(bounds, &bd->prims[i].b);
		box_centre(&c, &bd->prims[i].b);
		box_add(cent, &c);
	}
}

static void build_node(Build *bd, int start, int end, int depth, const Box *bounds, const Box *cent,
                       int32_t *index, uint16_t *count);

/* Child `lane` of pair p, over prims[start..end): its box (and its
 * centres' box) into *bounds and *cent and into the pair. */
static BvhPair *child_box(Build *bd, int p, int lane, int start, int end, Box *bounds, Box *cent)
{
	node_bounds(bd, start, end, bounds, cent);
	BvhPair *pp = &bd->pairs[p];
	for (int f = 0; f < 3; f++) {
		pp->f[f][lane] = bounds->lo[f];
		pp->f[3 + f][lane] = bounds->hi[f];
	}
	return pp;
}

/* A leaf child's objects learn where their box is (for the shadow hint). */
static void child_leaves(Build *bd, const BvhPair *pp, int p, int lane)
{
	for (int k = 0; k < pp->count[lane]; k++)
		bd->leaf[pp->index[lane] + k] = 2 * p + lane;
}

/* Child `lane` of pair p: its box, its subtree built, and, if it is a
 * leaf, its objects' leaf entries. */
static void build_child(Build *bd, int p, int lane, int start, int end, int depth)
{
	Box bounds, cent;
	BvhPair *pp = child_box(bd, p, lane, start, end, &bounds, &cent);
	build_node(bd, start, end, depth, &bounds, &cent, &pp->index[lane], &pp->count[lane]);
	child_leaves(bd, pp, p, lane);
}

/* The subtree over prims[start..end), whose box and centres' box are
 * given: its reference (a pair, or a leaf's first object and count) into
 * *index and *count. Pairs are numbered in depth-first order. Returns the
 * split, -1 for a leaf. */
static int open_node(Build *bd, int start, int end, int depth, const Box *bounds, const Box *cent,
                     int32_t *index, uint16_t *count)
{
	if (depth > bd->max_depth)
		bd->max_depth = depth;
	int n = end - start;
	int mid = n == 1 ? -1 : split(bd, start, end, depth, bounds, cent);
	if (mid < 0) {
		*index = start;
		*count = (uint16_t)n;
		return -1;
	}
	int p = bd->next++;
	bd->npairs++;
	bd->pairs[p].pad = 0;
	*index = p;
	*count = 0;
	return mid;
}

static void build_node(Build *bd, int start, int end, int depth, const Box *bounds, const Box *cent,
                       int32_t *index, uint16_t *count)
{
	int mid = open_node(bd, start, end, depth, bounds, cent, index, count);
	if (mid < 0)
		return;
	int p = *index;
	build_child(bd, p, 0, start, mid, depth + 1);
	build_child(bd, p, 1, mid, end, depth + 1);
}

/* A subtree built by another thread: child 1 of pair p. */
typedef struct {
	Build bd;
	int p, start, end, depth, threads;
} Job;

static void build_par(Build *bd, int start, int end, int depth, const Box *bounds, const Box *cent,
                      int32_t *index, uint16_t *count, int threads);

static void build_child_par(Build *bd, int p, int lane, int start, int end, int depth, int threads)
{
	if (threads < 2 || end - start < PAR_MIN_OBJECTS) {
		build_child(bd, p, lane, start, end, depth);
		return;
	}
	Box bounds, cent;
	BvhPair *pp = child_box(bd, p, lane, start, end, &bounds, &cent);
	build_par(bd, start, end, depth, &bounds, &cent, &pp->index[lane], &pp->count[lane], threads);
	child_leaves(bd, pp, p, lane);
}

static void *job_run(void *arg)
{
	Job *j = arg;
	build_child_par(&j->bd, j->p, 1, j->start, j->end, j->depth, j->threads);
	return NULL;
}

/* build_node, with the two children of large nodes built at the same time
 * while there are threads to spare. The tree is the same node for node.
 * A subtree of m objects has at most m - 1 pairs, so the first child
 * (m1 objects) numbers its pairs from p + 1 and the second from p + m1,
 * each on its own thread; the pairs the first leaves unused are never
 * reached (nor touched: the array is not zeroed). */
static void build_par(Build *bd, int start, int end, int depth, const Box *bounds, const Box *cent,
                      int32_t *index, uint16_t *count, int threads)
{
	if (threads < 2 || end - start < PAR_MIN_OBJECTS) {
		build_node(bd, start, end, depth, bounds, cent, index, count);
		return;
	}
	int mid = open_node(bd, start, end, depth, bounds, cent, index, count);
	if (mid < 0)
		return;
	int p = *index;
	Job j = {{bd->prims, bd->pairs, bd->leaf, p + (mid - start), 0, 0}, p, mid, end, depth + 1,
	         threads / 2};
	pthread_t th;
	bool par = pthread_create(&th, NULL, job_run, &j) == 0;
	build_child_par(bd, p, 0, start, mid, depth + 1, threads - threads / 2);
	if (par)
		pthread_join(th, NULL);
	else
		job_run(&j);
	bd->npairs += j.bd.npairs;
	if (j.bd.max_depth > bd->max_depth)
		bd->max_depth = j.bd.max_depth;
}

Bvh *bvh_build(Object *const *objs, int n)
{
	return bvh_build_mt(objs, n, 1);
}

/* The boxes of objs[lo..hi) as prims (from prims[0]) and the objects
 * without one (from unbounded[0]), both in order, with the box of the
 * prims and of their centres (the root's, when the scan is the whole). */
typedef struct {
	Object *const *objs;
	int lo, hi;
	Prim *prims;
	const Object **unbounded;
	int np, nu;
	Box bounds, cent;
} Scan;

static void *scan_run(void *arg)
{
	Scan *sc = arg;
	box_empty(&sc->bounds);
	box_empty(&sc->cent);
	for (int i = sc->lo; i < sc->hi; i++) {
		Vec3 lo, hi;
		bool fin = bvh_object_bounds(sc->objs[i], &lo, &hi);
		if (fin && (fabs(lo.x) >= HUGE_COORD || fabs(lo.y) >= HUGE_COORD || fabs(lo.z) >= HUGE_COORD ||
		            fabs(hi.x) >= HUGE_COORD || fabs(hi.y) >= HUGE_COORD || fabs(hi.z) >= HUGE_COORD))
			fin = false;
		if (!fin) {
			sc->unbounded[sc->nu++] = sc->objs[i];
			continue;
		}
		Prim *p = &sc->prims[sc->np++];
		p->b.lo[0] = round_down(lo.x), p->b.lo[1] = round_down(lo.y), p->b.lo[2] = round_down(lo.z);
		p->b.hi[0] = round_up(hi.x), p->b.hi[1] = round_up(hi.y), p->b.hi[2] = round_up(hi.z);
		p->b.lo[3] = p->b.hi[3] = 0;
		p->index = i;
		Box c;
		box_add(&sc->bounds, &p->b);
		box_centre(&c, &p->b);
		box_add(&sc->cent, &c);
	}
	return NULL;
}

/* scan_run over all n objects, in two halves at once when there are
 * threads and objects enough; the second half's results are moved down
 * to follow the first's. */
static void scan_all(Scan *all, int threads)
{
	Scan half = *all;
	half.lo = all->lo + (all->hi - all->lo) / 2;
	half.prims += half.lo - all->lo;
	half.unbounded += half.lo - all->lo;
	pthread_t th;
	if (threads < 2 || all->hi - all->lo < 2 * PAR_MIN_OBJECTS ||
	    pthread_create(&th, NULL, scan_run, &half) != 0) {
		scan_run(all);
		return;
	}
	all->hi = half.lo;
	scan_run(all);
	pthread_join(th, NULL);
	memmove(all->prims + all->np, half.prims, (size_t)half.np * sizeof *half.prims);
	memmove(all->unbounded + all->nu, half.unbounded, (size_t)half.nu * sizeof *half.unbounded);
	all->np += half.np;
	all->nu += half.nu;
	all->hi = half.hi;
	box_add(&all->bounds, &half.bounds);
	box_add(&all->cent, &half.cent);
}

Bvh *bvh_build_mt(Object *const *objs, int n, int threads)
{
	Bvh *b = calloc(1, sizeof *b);
	if (!b)
		return NULL;
	/* the build's arrays on huge pages (bigmem): a million objects' prims
	 * are 9,000 first touches of 4 KB pages otherwise, at ~15 us each */
	Prim *prims = n > 0 ? bigmem_alloc((size_t)n, sizeof *prims) : NULL;
	b->unbounded = n > 0 ? malloc((size_t)n * sizeof *b->unbounded) : NULL;
	if (n > 0 && (!prims || !b->unbounded))
		goto fail;
	Scan sc = {objs, 0, n, prims, b->unbounded, 0, 0, {{0}, {0}}, {{0}, {0}}};
	scan_all(&sc, threads);
	int np = sc.np;
	b->nunbounded = sc.nu;
	if (np > 0) {
		/* a tree of np objects has at most np - 1 pairs; on a cache line
		 * each (aligned by hand: bigmem gives malloc's alignment below
		 * 2 MB), on huge pages when large: the walk's lookups into tens
		 * of megabytes then miss the TLB far less */
		size_t npairs = np > 1 ? (size_t)np - 1 : 0;
		b->pairs_mem = npairs ? bigmem_alloc(1, npairs * sizeof *b->pairs + 63) : NULL;
		b->objs = bigmem_alloc((size_t)np, sizeof *b->objs);
		b->leaf = bigmem_alloc((size_t)np, sizeof *b->leaf);
		if ((npairs && !b->pairs_mem) || !b->objs || !b->leaf)
			goto fail;
		b->pairs = (BvhPair *)(((uintptr_t)b->pairs_mem + 63) & ~(uintptr_t)63);
		Build bd = {prims, b->pairs, b->leaf, 0, 0, 0};
		memcpy(b->root.b[0], sc.bounds.lo, sizeof b->root.b[0]);
		memcpy(b->root.b[1], sc.bounds.hi, sizeof b->root.b[1]);
		build_par(&bd, 0, np, 0, &sc.bounds, &sc.cent, &b->root.index, &b->root.count, threads);
		for (int j = 0; j < b->root.count; j++)
			b->leaf[b->root.index + j] = -1;
		b->nnodes = 2 * bd.npairs + 1;
		b->max_depth = bd.max_depth;
		for (int i = 0; i < np; i++)
			b->objs[i] = objs[prims[i].index];
		b->nobjs = np;
		if (np <= FLAT_MAX) {
			if (!(b->flat = calloc((size_t)np, sizeof *b->flat)))
				goto fail;
			for (int i = 0; i < np; i++) {
				memcpy(b->flat[i].b[0], prims[i].b.lo, sizeof b->flat[i].b[0]);
				memcpy(b->flat[i].b[1], prims[i].b.hi, sizeof b->flat[i].b[1]);
				b->flat[i].index = i;
				b->flat[i].count = 1;
			}
		}
	}
	free(prims);
	return b;
fail:
	free(prims);
	bvh_free(b);
	return NULL;
}

void bvh_free(Bvh *b)
{
	if (!b)
		return;
	free(b->pairs_mem);
	free(b->flat);
	free(b->leaf);
	free(b->objs);
	free(b->unbounded);
	free(b);
}

bool bvh_traverse(const Bvh *b, Vec3 org, Vec3 dir, double tmin, double *tmax,
                  BvhVisit visit, void *ctx)
{
	return bvh_traverse_hint(b, org, dir, tmin, tmax, visit, ctx, NULL);
}

bool bvh_traverse_hint(const Bvh *b, Vec3 org, Vec3 dir, double tmin, double *tmax,
                       BvhVisit visit, void *ctx, int *hint)
{
	return bvh_walk(b, org, dir, tmin, tmax, visit, ctx, hint, NULL);
}

/* Adds the node with box bx and reference (index, count) and its subtree
 * to the figures, in depth-first order (the order of the binary nodes the
 * SAH cost was first summed in). */
static void info_node(const Bvh *b, const Box *bx, double ra, int32_t index, unsigned count,
                      BvhInfo *info)
{
	double p = ra > 0 ? box_area(bx) / ra : 1;
	info->sah_cost += p * (1.0 + COST_OBJECT * count);
	if (count > 0) {
		info->nleaves++;
		if ((int)count > info->max_leaf)
			info->max_leaf = (int)count;
		return;
	}
	const BvhPair *pp = &b->pairs[index];
	for (int j = 0; j < 2; j++) {
		Box c = {{0}, {0}};
		for (int f = 0; f < 3; f++) {
			c.lo[f] = pp->f[f][j];
			c.hi[f] = pp->f[3 + f][j];
		}
		info_node(b, &c, ra, pp->index[j], pp->count[j], info);
	}
}

void bvh_info(const Bvh *b, BvhInfo *info)
{
	memset(info, 0, sizeof *info);
	info->nobjects = b->nobjs + b->nunbounded;
	info->nunbounded = b->nunbounded;
	info->nnodes = b->nnodes;
	info->max_depth = b->max_depth;
	if (b->nnodes == 0)
		return;
	Box root = {{0}, {0}};
	memcpy(root.lo, b->root.b[0], sizeof b->root.b[0]);
	memcpy(root.hi, b->root.b[1], sizeof b->root.b[1]);
	info_node(b, &root, box_area(&root), b->root.index, b->root.count, info);
}
