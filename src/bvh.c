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
 *
 * Robustness: the slab test enlarges each far distance by 2*gamma(3) of
 * double rounding, so a ray exactly along a box face is never lost to
 * rounding; and because NaN compares false, a zero direction component whose
 * slab distance is 0*inf (origin exactly on that face) leaves the interval
 * as it was instead of poisoning it, so such a ray counts as inside the slab.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "bvh.h"

/* Box tests a ray may defer; the build keeps the depth below this. */
#define STACK_SIZE 128
/* Beyond this depth the SAH gives way to median splits, which halve the
 * count and so bound the depth by SAH_DEPTH_LIMIT + log2(n) < STACK_SIZE. */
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

typedef struct {
	float b[2][3];                 /* b[0] = low corner, b[1] = high corner */
	int32_t index;                 /* leaf: first object; interior: second child */
	uint16_t count;                /* objects in a leaf; 0 for interior nodes */
	uint16_t pad;
} Node;

_Static_assert(sizeof(Node) == 32, "BVH nodes are meant to be 32 bytes");

struct Bvh {
	Node *nodes;
	int nnodes;
	const Object **objs;           /* tree objects in leaf order */
	int nobjs;
	const Object **unbounded;
	int nunbounded;
	int max_depth;
};

/* One object during the build: its box and the box's centre. */
typedef struct {
	float lo[3], hi[3], c[3];
	int index;
} Prim;

typedef struct {
	float lo[3], hi[3];
} Box;

typedef struct {
	Node *nodes;
	int nnodes;
	Prim *prims;
	int max_depth;
} Build;

static float round_down(double x)
{
	float f = (float)x;
	if ((double)f > x)
		f = nextafterf(f, -INFINITY);
	/* one more step: the double box itself carries rounding from the
	 * object's transform */
	return nextafterf(f, -INFINITY);
}

static float round_up(double x)
{
	float f = (float)x;
	if ((double)f < x)
		f = nextafterf(f, INFINITY);
	return nextafterf(f, INFINITY);
}

static bool finite3(Vec3 v)
{
	return isfinite(v.x) && isfinite(v.y) && isfinite(v.z);
}

bool bvh_object_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	Vec3 a, b;
	/* An inverted solid is everything outside a finite one. */
	if (!o->ops || !o->ops->bounds || o->inverse || !o->ops->bounds(o, &a, &b))
		return false;
	if (!finite3(a) || !finite3(b) || a.x > b.x || a.y > b.y || a.z > b.z)
		return false;
	/* A CSG's own transform has been pushed down to its members, whose
	 * boxes its bounds hook already combined in world space. */
	if (o->xf && o->csg == CSG_NONE) {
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
	for (int k = 0; k < 3; k++) {
		b->lo[k] = INFINITY;
		b->hi[k] = -INFINITY;
	}
}

static void box_add(Box *b, const float lo[3], const float hi[3])
{
	/* selects, not branches: the build spends most of its time here */
	for (int k = 0; k < 3; k++) {
		b->lo[k] = lo[k] < b->lo[k] ? lo[k] : b->lo[k];
		b->hi[k] = hi[k] > b->hi[k] ? hi[k] : b->hi[k];
	}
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
		float pivot = p[start + (end - start) / 2].c[axis];
		int i = start, j = end - 1;
		while (i <= j) {
			while (p[i].c[axis] < pivot)
				i++;
			while (p[j].c[axis] > pivot)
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
		for (int i = 0; i < NBINS; i++) {
			box_empty(&bins[k][i].box);
			bins[k][i].count = 0;
		}
	}
	for (int i = start; i < end; i++)
		for (int k = 0; k < 3; k++) {
			int bi = bin_of(p[i].c[k], cent->lo[k], scale[k]);
			bins[k][bi].count++;
			box_add(&bins[k][bi].box, p[i].lo, p[i].hi);
		}

	double area = box_area(bounds);
	double best = INFINITY;
	int best_axis = -1, best_bin = 0;
	for (int k = 0; k < 3; k++) {
		if (scale[k] == 0)
			continue;
		/* right[i]: cost share of bins i.. ; swept from the right once */
		double right[NBINS];
		int nright[NBINS];
		Box acc;
		box_empty(&acc);
		int cnt = 0;
		for (int i = NBINS - 1; i > 0; i--) {
			cnt += bins[k][i].count;
			if (bins[k][i].count)
				box_add(&acc, bins[k][i].box.lo, bins[k][i].box.hi);
			nright[i] = cnt;
			right[i] = cnt ? cnt * box_area(&acc) : 0;
		}
		box_empty(&acc);
		cnt = 0;
		for (int i = 1; i < NBINS; i++) {
			cnt += bins[k][i - 1].count;
			if (bins[k][i - 1].count)
				box_add(&acc, bins[k][i - 1].box.lo, bins[k][i - 1].box.hi);
			if (cnt == 0 || nright[i] == 0)
				continue;
			double cost = cnt * box_area(&acc) + right[i];
			if (cost < best) {
				best = cost;
				best_axis = k;
				best_bin = i;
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
		while (i <= j && bin_of(p[i].c[best_axis], cent->lo[best_axis], scale[best_axis]) < best_bin)
			i++;
		while (i <= j && bin_of(p[j].c[best_axis], cent->lo[best_axis], scale[best_axis]) >= best_bin)
			j--;
		if (i >= j)
			break;
		Prim t = p[i];
		p[i] = p[j];
		p[j] = t;
	}
	return i;
}

static int build_node(Build *bd, int start, int end, int depth)
{
	int node = bd->nnodes++;
	Node *nd = &bd->nodes[node];
	Box bounds, cent;
	box_empty(&bounds);
	box_empty(&cent);
	for (int i = start; i < end; i++) {
		box_add(&bounds, bd->prims[i].lo, bd->prims[i].hi);
		box_add(&cent, bd->prims[i].c, bd->prims[i].c);
	}
	memcpy(nd->b[0], bounds.lo, sizeof bounds.lo);
	memcpy(nd->b[1], bounds.hi, sizeof bounds.hi);
	nd->count = 0;
	nd->pad = 0;
	if (depth > bd->max_depth)
		bd->max_depth = depth;

	int n = end - start;
	int mid = n == 1 ? -1 : split(bd, start, end, depth, &bounds, &cent);
	if (mid < 0)
		return new_leaf(bd, node, start, n);
	build_node(bd, start, mid, depth + 1);
	/* the node array was allocated whole, so nd is still valid */
	nd->index = build_node(bd, mid, end, depth + 1);
	return node;
}

Bvh *bvh_build(Object *const *objs, int n)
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
		p->lo[0] = round_down(lo.x), p->lo[1] = round_down(lo.y), p->lo[2] = round_down(lo.z);
		p->hi[0] = round_up(hi.x), p->hi[1] = round_up(hi.y), p->hi[2] = round_up(hi.z);
		for (int k = 0; k < 3; k++)
			p->c[k] = 0.5f * p->lo[k] + 0.5f * p->hi[k];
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
		build_node(&bd, 0, np, 0);
		Node *shrunk = realloc(bd.nodes, (size_t)bd.nnodes * sizeof *bd.nodes);
		b->nodes = shrunk ? shrunk : bd.nodes;
		b->nnodes = bd.nnodes;
		b->max_depth = bd.max_depth;
		for (int i = 0; i < np; i++)
			b->objs[i] = objs[prims[i].index];
		b->nobjs = np;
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
	free(b->nodes);
	free(b->objs);
	free(b->unbounded);
	free(b);
}

/* 1 + 2*gamma(3), gamma(n) = n*u/(1 - n*u) with u = DBL_EPSILON/2: the
 * worst relative error of (bound - org) * invdir in near and far together. */
static const double FAR_SCALE = 1.0 + 2.0 * (3.0 * (DBL_EPSILON / 2)) / (1.0 - 3.0 * (DBL_EPSILON / 2));

/* The ray as the slab test wants it: for each axis the origin, 1/dir, and
 * which of a node's six floats is the near and the far face. */
typedef struct {
	double o[3], inv[3];
	int near[3], far[3];
} SlabRay;

/* Does the ray enter nd's box within [tmin, tmax]? *entry gets where. */
static inline bool box_hit(const Node *nd, const SlabRay *r, double tmin, double tmax, double *entry)
{
	const float *b = &nd->b[0][0];
	double x0 = (b[r->near[0]] - r->o[0]) * r->inv[0];
	double x1 = (b[r->far[0]] - r->o[0]) * r->inv[0] * FAR_SCALE;
	double y0 = (b[r->near[1]] - r->o[1]) * r->inv[1];
	double y1 = (b[r->far[1]] - r->o[1]) * r->inv[1] * FAR_SCALE;
	double z0 = (b[r->near[2]] - r->o[2]) * r->inv[2];
	double z1 = (b[r->far[2]] - r->o[2]) * r->inv[2] * FAR_SCALE;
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

bool bvh_traverse(const Bvh *b, Vec3 org, Vec3 dir, double tmin, double *tmax,
                  BvhVisit visit, void *ctx)
{
	for (int i = 0; i < b->nunbounded; i++)
		if (visit(ctx, b->unbounded[i], tmax))
			return true;
	if (b->nnodes == 0)
		return false;

	SlabRay r = {{org.x, org.y, org.z}, {1.0 / dir.x, 1.0 / dir.y, 1.0 / dir.z}, {0}, {0}};
	for (int k = 0; k < 3; k++) {
		/* signbit, not inv < 0: 1/-0 is -inf, and the sign picks the near face */
		int neg = signbit(r.inv[k]) != 0;
		r.near[k] = 3 * neg + k;
		r.far[k] = 3 * (1 - neg) + k;
	}
	/* Deferred subtrees with the distance at which the ray enters them, so
	 * that one the ray cannot reach before the closest hit so far is
	 * dropped without touching its node. */
	int stack[STACK_SIZE];
	double enter[STACK_SIZE];
	int sp = 0, cur = 0;
	double t0, t1;
	if (!box_hit(&b->nodes[0], &r, tmin, *tmax, &t0))
		return false;
	for (;;) {
		const Node *nd = &b->nodes[cur];
		if (nd->count > 0) {
			for (int i = 0; i < nd->count; i++)
				if (visit(ctx, b->objs[nd->index + i], tmax))
					return true;
		} else {
			int a = cur + 1, c = nd->index;
			bool ha = box_hit(&b->nodes[a], &r, tmin, *tmax, &t0);
			bool hc = box_hit(&b->nodes[c], &r, tmin, *tmax, &t1);
			if (ha && hc) {
				/* nearer child first */
				if (t1 < t0) {
					int n = a;
					a = c;
					c = n;
					double t = t0;
					t0 = t1;
					t1 = t;
				}
				stack[sp] = c;
				enter[sp++] = t1;
				cur = a;
				continue;
			}
			if (ha || hc) {
				cur = ha ? a : c;
				continue;
			}
		}
		for (;;) {
			if (sp == 0)
				return false;
			sp--;
			if (enter[sp] <= *tmax)
				break;
		}
		cur = stack[sp];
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
	Box root;
	memcpy(root.lo, b->nodes[0].b[0], sizeof root.lo);
	memcpy(root.hi, b->nodes[0].b[1], sizeof root.hi);
	double ra = box_area(&root);
	double cost = 0;
	for (int i = 0; i < b->nnodes; i++) {
		const Node *nd = &b->nodes[i];
		Box bx;
		memcpy(bx.lo, nd->b[0], sizeof bx.lo);
		memcpy(bx.hi, nd->b[1], sizeof bx.hi);
		double p = ra > 0 ? box_area(&bx) / ra : 1;
		cost += p * (1.0 + COST_OBJECT * nd->count);
		if (nd->count > 0) {
			info->nleaves++;
			if (nd->count > info->max_leaf)
				info->max_leaf = nd->count;
		}
	}
	info->sah_cost = cost;
}
