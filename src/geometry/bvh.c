/* bvh.c: a bounding volume hierarchy over the top-level objects, built
 * with the binned surface area heuristic and traversed with a small stack.
 *
 * The idea is pbrt's: the tree is one flat array of 32-byte nodes in
 * depth-first order, so an interior node's first child is the next node and
 * only the second child's index is stored. Boxes are floats rounded outward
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
 * After the build the nodes are rewritten as 64-byte pairs (both children
 * of an interior node on one cache line, bvh_walk.h) and freed: the walk
 * keeps only the root's box, the pairs, and per object the pair lane that
 * holds its leaf's box (for the shadow hint).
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

typedef struct {
	BvhNode *nodes;
	int nnodes;
	Prim *prims;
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
	/* selects, not branches, over four lanes: vector min/max */
	for (int k = 0; k < 4; k++) {
		b->lo[k] = a->lo[k] < b->lo[k] ? a->lo[k] : b->lo[k];
		b->hi[k] = a->hi[k] > b->hi[k] ? a->hi[k] : b->hi[k];
	}
}

/* The centre of a prim's box, as a point box (lo = hi). */
static inline void box_centre(Box *c, const Box *a)
{
	for (int k = 0; k < 4; k++)
		c->lo[k] = c->hi[k] = 0.5f * a->lo[k] + 0.5f * a->hi[k];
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

static int new_leaf(Build *bd, int node, int start, int n)
{
	bd->nodes[node].index = start;
	bd->nodes[node].count = (uint16_t)n;
	return node;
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

	struct { Box box; int count; } bins[3][NBINS];
	float scale[3];
	for (int k = 0; k < 3; k++) {
		float ext = cent->hi[k] - cent->lo[k];
		scale[k] = ext > 0 ? NBINS / ext : 0;
		for (int i = 0; i < NBINS; i++)
			bins[k][i].count = 0;
	}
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

	int i = start, j = end - 1;
	for (;;) {
		while (i <= j && bin_of(centre(&p[i], best_axis), cent->lo[best_axis], scale[best_axis]) < best_bin)
			i++;
		while (i <= j && bin_of(centre(&p[j], best_axis), cent->lo[best_axis], scale[best_axis]) >= best_bin)
			j--;
		if (i >= j)
			break;
		Prim t = p[i];
		p[i] = p[j];
		p[j] = t;
	}
	return i;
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

/* Start node `node` over prims[start..end): its box; returns the split
 * (the first object of the second child) or -1 for a leaf. */
static int open_node(Build *bd, int node, int start, int end, int depth)
{
	BvhNode *nd = &bd->nodes[node];
	Box bounds, cent;
	node_bounds(bd, start, end, &bounds, &cent);
	memcpy(nd->b[0], bounds.lo, sizeof nd->b[0]);
	memcpy(nd->b[1], bounds.hi, sizeof nd->b[1]);
	nd->count = 0;
	nd->pad = 0;
	if (depth > bd->max_depth)
		bd->max_depth = depth;
	int n = end - start;
	return n == 1 ? -1 : split(bd, start, end, depth, &bounds, &cent);
}

static int build_node(Build *bd, int start, int end, int depth)
{
	int node = bd->nnodes++;
	int mid = open_node(bd, node, start, end, depth);
	if (mid < 0)
		return new_leaf(bd, node, start, end - start);
	build_node(bd, start, mid, depth + 1);
	/* the node array was allocated whole, so the node is still there */
	bd->nodes[node].index = build_node(bd, mid, end, depth + 1);
	return node;
}

/* A subtree built by another thread, into nodes of its own. */
typedef struct {
	Build bd;
	int start, end, depth, threads;
} Job;

static int build_par(Build *bd, int start, int end, int depth, int threads);

static void *job_run(void *arg)
{
	Job *j = arg;
	build_par(&j->bd, j->start, j->end, j->depth, j->threads);
	return NULL;
}

/* build_node, with the two children of large nodes built at the same time
 * while there are threads to spare. The tree is the same node for node:
 * the second child's nodes are built apart and appended after the first
 * child's, where build_node would have put them. */
static int build_par(Build *bd, int start, int end, int depth, int threads)
{
	if (threads < 2 || end - start < PAR_MIN_OBJECTS)
		return build_node(bd, start, end, depth);
	int node = bd->nnodes++;
	int mid = open_node(bd, node, start, end, depth);
	if (mid < 0)
		return new_leaf(bd, node, start, end - start);
	Job j = {{0}, mid, end, depth + 1, threads / 2};
	j.bd.prims = bd->prims;
	j.bd.nodes = malloc((size_t)(2 * (end - mid) - 1) * sizeof *j.bd.nodes);
	pthread_t th;
	bool par = j.bd.nodes && pthread_create(&th, NULL, job_run, &j) == 0;
	build_par(bd, start, mid, depth + 1, threads - threads / 2);
	if (!par) {
		free(j.bd.nodes);
		bd->nodes[node].index = build_node(bd, mid, end, depth + 1);
		return node;
	}
	pthread_join(th, NULL);
	int base = bd->nnodes;
	for (int i = 0; i < j.bd.nnodes; i++) {
		BvhNode nd = j.bd.nodes[i];
		if (nd.count == 0)
			nd.index += base;
		bd->nodes[base + i] = nd;
	}
	bd->nnodes += j.bd.nnodes;
	if (j.bd.max_depth > bd->max_depth)
		bd->max_depth = j.bd.max_depth;
	free(j.bd.nodes);
	bd->nodes[node].index = base;
	return node;
}

/* The walk's layout of the finished tree: one BvhPair per interior node,
 * numbered in the nodes' depth-first order (the root's is 0); and each
 * object's leaf as the pair lane that holds its box. */
static bool make_pairs(Bvh *b, const BvhNode *nodes)
{
	int *pid = malloc((size_t)b->nnodes * sizeof *pid);
	int np = 0;
	if (!pid)
		return false;
	for (int i = 0; i < b->nnodes; i++)
		pid[i] = nodes[i].count ? -1 : np++;
	/* on a cache line each (aligned by hand: bigmem gives malloc's
	 * alignment below 2 MB), on huge pages when large: the walk's
	 * lookups into tens of megabytes then miss the TLB far less, and a
	 * million objects' pairs fault 30 pages instead of 15,000. (The
	 * build's scratch stays with malloc: on huge pages, freed and
	 * reused, it raised the peak memory.) */
	b->pairs_mem = np ? bigmem_alloc(1, (size_t)np * sizeof *b->pairs + 63) : NULL;
	if (np && !b->pairs_mem) {
		free(pid);
		return false;
	}
	b->pairs = (BvhPair *)(((uintptr_t)b->pairs_mem + 63) & ~(uintptr_t)63);
	for (int i = 0; i < b->nnodes; i++) {
		if (pid[i] < 0)
			continue;
		BvhPair *p = &b->pairs[pid[i]];
		int child[2] = {i + 1, nodes[i].index};
		memset(p, 0, sizeof *p);
		for (int j = 0; j < 2; j++) {
			const BvhNode *c = &nodes[child[j]];
			for (int f = 0; f < 6; f++)
				p->f[f][j] = (&c->b[0][0])[f];
			p->index[j] = c->count ? c->index : pid[child[j]];
			p->count[j] = c->count;
			for (int k = 0; k < c->count; k++)
				b->leaf[c->index + k] = 2 * pid[i] + j;
		}
	}
	free(pid);
	return true;
}

/* bvh_info's figures of the binary tree, taken before its nodes go. */
static void tree_info(Bvh *b, const BvhNode *nodes)
{
	Box root = {{0}, {0}};
	memcpy(root.lo, nodes[0].b[0], sizeof nodes[0].b[0]);
	memcpy(root.hi, nodes[0].b[1], sizeof nodes[0].b[1]);
	double ra = box_area(&root);
	double cost = 0;
	for (int i = 0; i < b->nnodes; i++) {
		const BvhNode *nd = &nodes[i];
		Box bx = {{0}, {0}};
		memcpy(bx.lo, nd->b[0], sizeof nd->b[0]);
		memcpy(bx.hi, nd->b[1], sizeof nd->b[1]);
		double p = ra > 0 ? box_area(&bx) / ra : 1;
		cost += p * (1.0 + COST_OBJECT * nd->count);
		if (nd->count > 0) {
			b->nleaves++;
			if (nd->count > b->max_leaf)
				b->max_leaf = nd->count;
		}
	}
	b->sah_cost = cost;
}

Bvh *bvh_build(Object *const *objs, int n)
{
	return bvh_build_mt(objs, n, 1);
}

Bvh *bvh_build_mt(Object *const *objs, int n, int threads)
{
	Bvh *b = calloc(1, sizeof *b);
	if (!b)
		return NULL;
	Prim *prims = n > 0 ? malloc((size_t)n * sizeof *prims) : NULL;
	b->unbounded = n > 0 ? malloc((size_t)n * sizeof *b->unbounded) : NULL;
	if (n > 0 && (!prims || !b->unbounded))
		goto fail;
	int np = 0;
	for (int i = 0; i < n; i++) {
		Vec3 lo, hi;
		bool fin = bvh_object_bounds(objs[i], &lo, &hi);
		if (fin && (fabs(lo.x) >= HUGE_COORD || fabs(lo.y) >= HUGE_COORD || fabs(lo.z) >= HUGE_COORD ||
		            fabs(hi.x) >= HUGE_COORD || fabs(hi.y) >= HUGE_COORD || fabs(hi.z) >= HUGE_COORD))
			fin = false;
		if (!fin) {
			b->unbounded[b->nunbounded++] = objs[i];
			continue;
		}
		Prim *p = &prims[np++];
		p->b.lo[0] = round_down(lo.x), p->b.lo[1] = round_down(lo.y), p->b.lo[2] = round_down(lo.z);
		p->b.hi[0] = round_up(hi.x), p->b.hi[1] = round_up(hi.y), p->b.hi[2] = round_up(hi.z);
		p->b.lo[3] = p->b.hi[3] = 0;
		p->index = i;
	}
	if (np > 0) {
		Build bd = {0};
		bd.prims = prims;
		bd.nodes = malloc((size_t)(2 * np - 1) * sizeof *bd.nodes);
		b->objs = malloc((size_t)np * sizeof *b->objs);
		if (!bd.nodes || !b->objs) {
			free(bd.nodes);
			goto fail;
		}
		build_par(&bd, 0, np, 0, threads);
		b->nnodes = bd.nnodes;
		b->max_depth = bd.max_depth;
		b->root = bd.nodes[0];
		tree_info(b, bd.nodes);
		for (int i = 0; i < np; i++)
			b->objs[i] = objs[prims[i].index];
		b->nobjs = np;
		bool ok = true;
		if (np <= FLAT_MAX) {
			if ((ok = (b->flat = calloc((size_t)np, sizeof *b->flat)) != NULL)) {
				for (int i = 0; i < np; i++) {
					memcpy(b->flat[i].b[0], prims[i].b.lo, sizeof b->flat[i].b[0]);
					memcpy(b->flat[i].b[1], prims[i].b.hi, sizeof b->flat[i].b[1]);
					b->flat[i].index = i;
					b->flat[i].count = 1;
				}
			}
		} else {
			/* the prims go before the pairs come, and the binary
			 * nodes after: at most two of the three at a time */
			free(prims);
			prims = NULL;
			if ((ok = (b->leaf = malloc((size_t)np * sizeof *b->leaf)) != NULL)) {
				for (int j = 0; j < b->root.count; j++)
					b->leaf[b->root.index + j] = -1;
				ok = make_pairs(b, bd.nodes);
			}
		}
		free(bd.nodes);
		if (!ok)
			goto fail;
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
	return bvh_walk(b, org, dir, tmin, tmax, visit, ctx, hint);
}

void bvh_info(const Bvh *b, BvhInfo *info)
{
	memset(info, 0, sizeof *info);
	info->nobjects = b->nobjs + b->nunbounded;
	info->nunbounded = b->nunbounded;
	info->nnodes = b->nnodes;
	info->max_depth = b->max_depth;
	info->nleaves = b->nleaves;
	info->max_leaf = b->max_leaf;
	info->sah_cost = b->sah_cost;
}
