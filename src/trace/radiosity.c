/* radiosity.c: POV-Ray 3.7's radiosity, its irradiance cache and pretrace
 * (facts from POV-Ray's radiosity.cpp, radiositytask.cpp and view.cpp;
 * the code is snell's own).
 *
 * The light arriving at a diffuse surface point is estimated by shooting
 * `count` rays over the hemisphere, cosine-weighted, and averaging what
 * they see (a "sample"). A sample is valid near its point for a distance
 * proportional to the harmonic mean of the distances its rays travelled
 * (Ward's irradiance caching): nearby points take the weighted mean of
 * the samples whose error estimate (distance over that radius plus the
 * turn of the normal) is below error_bound, and only gather anew where too
 * few samples reach. Samples taken by sample rays (bounce depth 1, 2, ...)
 * are cached apart, with looser rules that double per bounce.
 *
 * The cache is filled by the pretrace: passes over the image on a coarse
 * jittered grid, each half the spacing of the last (pretrace_start down to
 * pretrace_end, as fractions of the image's larger side), with the error
 * bound lowered by low_error_factor. Then fill passes, on grids finer
 * still down to a pixel, take the final render's rules (its error bound,
 * gathering only where no sample reaches) and store what they gather:
 * the samples POV-Ray's final render would add to its cache, taken here
 * in a fixed order. The final render only reads the cache: where no
 * sample reaches it gathers one for the point alone and keeps it nowhere.
 * So the pretrace, single-threaded and in raster order, alone decides
 * what is cached, and the final picture is a pure function of the scene
 * and the image size, whatever the threads and tiles.
 * POV-Ray instead keeps the final render's samples too (in the order its
 * threads take them), interleaves the pretrace passes by tile and takes
 * its jitter from a seeded Mersenne twister; those are the differences
 * against its picture.
 *
 * Sample directions: with the direction pool at its default (1600 or
 * count, if larger) POV-Ray 3.7 draws them from a 2-D Halton sequence in
 * bases 2 and 3 mapped to the cosine-weighted hemisphere (r = sqrt(u),
 * phi = 2 pi v), turned onto the normal; a smaller pool selects its legacy
 * table, which the parser refuses. Each bounce depth reads the pool as a
 * stream, `count` directions per sample, wrapping at its end; the
 * pretrace keeps the streams going in its fixed order, the final render
 * starts a stream at a hash of the point.
 *
 * The cache keeps its samples in bounding trees (one per bounce depth,
 * over their points and radii) and the newest in a hashed multi-level
 * grid: a sample goes to the level whose cells are at least twice the
 * largest radius it can be reused within, and a query looks at the cells
 * within reach on each level in use. When the grid holds a quarter as many
 * samples as the trees, and at each fill pass and the end of the pretrace,
 * the trees are rebuilt over all of them and the grid emptied (a fixed
 * point in the sample sequence, so the order of sums stays a function of
 * the scene alone). The final render reads the trees only, and through
 * each tree's reach grid: a uniform grid whose cells list, in the tree's
 * order, the samples that can reach into them at the final render's error
 * bound, so that a query reads one cell where the tree walk visited some
 * ninety nodes and eighty samples, and sums the same samples in the same
 * order.
 */
#include "trace/radiosity.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define RAD_MAX_DEPTH 20
#define RAD_PI 3.14159265358979323846
#define AVG_NEAR_EPSILON 1e-6
#define RAD_EPSILON 0.001
#define WEIGHT_ERROR_BOUND_OFFSET 0.25
#define IN_FRONT_LIMIT (-0.05)
#define POV_EPSILON 1e-10
/* a sample's grid cell is at least CELL_REACH times the farthest it is
 * reused (CELL_REACH 1 and 0.5 measured no faster: more cells per query) */
#define CELL_REACH 2
/* the fill passes stop after one that gathered at fewer than this share of
 * its positions */
#define FILL_STOP (1.0 / 64)
/* the fewest samples the grid holds before they go into the trees */
#define FREEZE_MIN 256
/* a fill pass also refines around the positions that found less weight
 * than this share of nearest_count (their neighbours may find none; on the
 * bench room 1/16 to 1/256 all cut the final render's gathers, 1/64 most) */
#define FILL_WEAK (1.0 / 64)

typedef struct {
	Vec3 p, n, to_near;
	RGB ill;
	double hm, nearest, quality;
	int depth;
	int next;                      /* next sample in the same grid cell */
} Sample;

/* Where a sample is and how far it reaches, apart from the rest of it: a
 * query examines hundreds of samples for each it takes, so the loop over
 * a cell reads these 40 bytes and not the whole Sample. */
typedef struct {
	double x, y, z, hm;
	int next;                      /* next sample in the same grid cell */
} Probe;

/* What POV-Ray derives per bounce depth (GetRecursionSettings). */
typedef struct {
	int rays;                      /* max(5, count / 2^d) */
	int reuse_count;               /* nearest_count, then 2, then 1 */
	double eb_factor;              /* 2^d */
	double min_reuse, max_reuse;   /* (minimum|maximum)_reuse * 2^d */
	int trace_level;               /* int(1.5 (d+1)) */
	double weight;                 /* (brightness / 2)^(d+1) */
} DepthRule;

typedef struct {
	int64_t x, y, z;
	int level, depth;
	int head;                      /* -1: empty slot */
} Cell;

/* A node of the final render's tree over one depth's samples: the bounds
 * of its samples' points and their largest radius; a leaf (n > 0) holds
 * order[first .. first + n - 1], an inner node its children at first and
 * first + 1. */
typedef struct {
	double lo[3], hi[3];
	double hm;
	/* the bounds of its samples' reach at the tree's error bound e0:
	 * the union of the boxes p -+ hm e0 */
	double rlo[3], rhi[3];
	int first, n;
} TreeNode;

/* A cell of a reach grid: its key (the packed cell position; 0: empty
 * slot) and its samples, list[first .. first + n - 1]. */
typedef struct {
	uint64_t key;
	int first, n;
} ReachCell;

/* The final render's lookup at e0: a uniform grid whose cells list the
 * samples whose reach box (as in the tree) overlaps them, in the tree's
 * order, so that a query reads one cell's list and sums as the tree walk
 * would. */
typedef struct {
	ReachCell *cell;               /* hashed cells; NULL with dense NULL: no grid */
	size_t cap;                    /* power of two */
	/* or, where the grid's box holds few enough cells, all of them:
	 * cell (x, y, z) lists list[dense[i] .. dense[i + 1] - 1], i = (z ny + y) nx + x */
	int *dense;
	int64_t nx, ny, nz;
	int *list;
	double lo[3], hi[3];           /* the reach boxes' union */
	double inv;                    /* 1 / cell side */
} ReachGrid;

typedef struct {
	TreeNode *node;
	int *order;                    /* sample indices, leaf by leaf */
	int nnodes;
	int cap;                       /* samples order and node have room for */
	bool built;                    /* holds this freeze's samples */
	double e0;                     /* the final render's error bound at this depth */
	ReachGrid g;
} SampleTree;

struct RadCache {
	RadiositySettings s;
	Vec3 cam;
	DepthRule rule[RAD_MAX_DEPTH];
	int depths;
	Vec3 *dirs;
	int ndirs;
	unsigned stream[RAD_MAX_DEPTH]; /* pretrace: next pool index per depth */
	bool pretrace;                  /* filling */
	bool fill;                      /* filling by the final render's rules */
	uint64_t fill_queries, fill_gathers; /* depth 0, in the current fill pass */
	uint64_t fill_weak;             /* of those, found under FILL_WEAK x nearest_count */
	bool pretraced;                 /* the pretrace has run */
	Sample *smp;
	Probe *probe;                   /* per sample, the same index */
	int nsmp, capsmp;
	Cell *cells;
	size_t ncells, capcells;        /* capcells: power of two */
	/* grid levels in use, per depth: [lo, hi], lo > hi when none */
	int lv_lo[RAD_MAX_DEPTH], lv_hi[RAD_MAX_DEPTH];
	double eb_reach;                /* the largest lookup error bound at depth 0 */
	SampleTree tree[RAD_MAX_DEPTH]; /* built when the pretrace ends; empty: use the grid */
	int frozen;                     /* samples in the trees; the grid holds the rest */
};

static double halton(unsigned i, unsigned base)
{
	double h = 0, q = 1.0 / base;
	while (i > 0) {
		h += (i % base) * q;
		i /= base;
		q /= base;
	}
	return h;
}

RadCache *rad_new(const RadiositySettings *rs, Vec3 camera)
{
	RadCache *rc = calloc(1, sizeof *rc);
	if (!rc)
		return NULL;
	rc->s = *rs;
	rc->cam = camera;
	rc->depths = rs->recursion_limit < RAD_MAX_DEPTH ? rs->recursion_limit : RAD_MAX_DEPTH;
	for (int d = 0; d < rc->depths; d++) {
		DepthRule *r = &rc->rule[d];
		int n = (int)(rs->count * pow(0.5, d));
		r->rays = n > 5 ? n : 5;
		r->reuse_count = d == 0 ? rs->nearest_count : d == 1 ? (rs->nearest_count < 2 ? rs->nearest_count : 2) : 1;
		r->eb_factor = pow(2.0, d);
		r->min_reuse = rs->minimum_reuse * pow(2.0, d);
		r->max_reuse = rs->maximum_reuse * pow(2.0, d);
		r->trace_level = (int)(1.5 * (d + 1));
		r->weight = pow(0.5 * rs->brightness, d + 1);
		rc->lv_lo[d] = 1;
		rc->lv_hi[d] = 0;
	}
	rc->ndirs = rs->directions > rs->count ? rs->directions : rs->count;
	rc->dirs = malloc((size_t)rc->ndirs * sizeof *rc->dirs);
	rc->capcells = 1024;
	rc->cells = malloc(rc->capcells * sizeof *rc->cells);
	if (!rc->dirs || !rc->cells) {
		rad_free(rc);
		return NULL;
	}
	for (size_t i = 0; i < rc->capcells; i++)
		rc->cells[i].head = -1;
	for (int i = 0; i < rc->ndirs; i++) {
		double r = sqrt(halton((unsigned)i + 1, 2));
		double phi = halton((unsigned)i + 1, 3) * (2 * RAD_PI);
		double x = r * cos(phi), z = r * sin(phi);
		double y = 1 - x * x - z * z;
		rc->dirs[i] = v3(x, y > 0 ? sqrt(y) : 0, z);
	}
	double lef = rs->low_error_factor > 1 ? rs->low_error_factor : 1;
	rc->eb_reach = rs->error_bound * lef + WEIGHT_ERROR_BOUND_OFFSET;
	return rc;
}

static void tree_free(SampleTree *t)
{
	free(t->node);
	free(t->order);
	free(t->g.cell);
	free(t->g.dense);
	free(t->g.list);
	*t = (SampleTree){0};
}

void rad_free(RadCache *rc)
{
	if (!rc)
		return;
	free(rc->dirs);
	free(rc->smp);
	free(rc->probe);
	for (int d = 0; d < RAD_MAX_DEPTH; d++)
		tree_free(&rc->tree[d]);
	free(rc->cells);
	free(rc);
}

bool rad_in_pretrace(const RadCache *rc)
{
	return rc->pretrace;
}

int rad_recursion_limit(const RadCache *rc)
{
	return rc->depths;
}

/* ---- the grid ------------------------------------------------------------ */

static size_t cell_hash(int64_t x, int64_t y, int64_t z, int level, int depth)
{
	uint64_t h = (uint64_t)x * 0x9e3779b97f4a7c15ULL;
	h ^= (uint64_t)y * 0xc2b2ae3d27d4eb4fULL + (h << 6) + (h >> 2);
	h ^= (uint64_t)z * 0x165667b19e3779f9ULL + (h << 6) + (h >> 2);
	h ^= (uint64_t)(level + 4096) * 0x27d4eb2f165667c5ULL + (uint64_t)depth * 0x94d049bb133111ebULL;
	h ^= h >> 31;
	return (size_t)h;
}

static Cell *cell_find(const RadCache *rc, int64_t x, int64_t y, int64_t z, int level, int depth)
{
	size_t m = rc->capcells - 1;
	for (size_t i = cell_hash(x, y, z, level, depth) & m;; i = (i + 1) & m) {
		Cell *c = &rc->cells[i];
		if (c->head < 0)
			return c;
		if (c->x == x && c->y == y && c->z == z && c->level == level && c->depth == depth)
			return c;
	}
}

static bool grow_cells(RadCache *rc)
{
	size_t cap = rc->capcells * 2;
	Cell *old = rc->cells;
	size_t oldcap = rc->capcells;
	Cell *nc = malloc(cap * sizeof *nc);
	if (!nc)
		return false;
	for (size_t i = 0; i < cap; i++)
		nc[i].head = -1;
	rc->cells = nc;
	rc->capcells = cap;
	for (size_t i = 0; i < oldcap; i++)
		if (old[i].head >= 0)
			*cell_find(rc, old[i].x, old[i].y, old[i].z, old[i].level, old[i].depth) = old[i];
	free(old);
	return true;
}

static void freeze(RadCache *rc);

static void add_sample(RadCache *rc, const Sample *s, Stats *st)
{
	if (rc->nsmp == rc->capsmp) {
		int cap = rc->capsmp ? rc->capsmp * 2 : 4096;
		Sample *n = realloc(rc->smp, (size_t)cap * sizeof *n);
		if (!n)
			return;                /* the sample is used for its point only */
		rc->smp = n;
		Probe *np = realloc(rc->probe, (size_t)cap * sizeof *np);
		if (!np)
			return;
		rc->probe = np;
		rc->capsmp = cap;
	}
	if (2 * (rc->ncells + 1) > rc->capcells && !grow_cells(rc))
		return;
	/* the largest distance it may ever be reused within */
	double reach = s->hm * rc->eb_reach * rc->rule[s->depth].eb_factor;
	int level = (int)ceil(log2(CELL_REACH * reach > 1e-300 ? CELL_REACH * reach : 1e-300));
	double size = ldexp(1.0, level);
	int64_t x = (int64_t)floor(s->p.x / size), y = (int64_t)floor(s->p.y / size),
	        z = (int64_t)floor(s->p.z / size);
	Cell *c = cell_find(rc, x, y, z, level, s->depth);
	if (c->head < 0) {
		*c = (Cell){x, y, z, level, s->depth, -1};
		rc->ncells++;
	}
	int k = rc->nsmp++;
	rc->smp[k] = *s;
	rc->smp[k].next = c->head;
	rc->probe[k] = (Probe){s->p.x, s->p.y, s->p.z, s->hm, c->head};
	c->head = k;
	int d = s->depth;
	if (rc->lv_lo[d] > rc->lv_hi[d]) {
		rc->lv_lo[d] = rc->lv_hi[d] = level;
	} else {
		if (level < rc->lv_lo[d]) rc->lv_lo[d] = level;
		if (level > rc->lv_hi[d]) rc->lv_hi[d] = level;
	}
	st->rad_stored++;
	/* the grid's lookups slow down as it fills: move its samples into the
	 * trees once it holds a quarter as many as they do (no caller holds on
	 * to a tree or a cell across a gather) */
	int fresh = rc->nsmp - rc->frozen;
	if (fresh >= FREEZE_MIN && 4 * fresh >= rc->frozen)
		freeze(rc);
}

/* POV-Ray's weight of one cached sample for a query (AverageNearBlock),
 * given delta = q - b->p and its square d2, which the caller found below
 * (hm eb)^2. The turn of the normals is tested first: alone it rejects
 * most of the samples that get this far (a wall's query and a sample on
 * the wall across the corner), and since the error is the distance term,
 * never negative, plus the turn, a turn at the bound already fails the
 * error test (the same samples, the same weights). */
static double sample_weight(const Sample *b, Vec3 delta, double d2, Vec3 n, double eb, bool smooth)
{
	double turn = 2 * sqrt(fabs(1 - v3dot(n, b->n)));
	if (!(turn < eb))
		return 0;
	double dist = sqrt(d2), ri = b->hm;
	bool apart = dist > AVG_NEAR_EPSILON;
	Vec3 du = v3(0, 0, 0);
	if (apart) {
		du = v3scale(delta, 1 / dist);
		double c = v3dot(b->to_near, du);
		if (c > 0)
			ri = c * b->nearest + (1 - c) * ri;
	}
	if (!(dist < ri * eb))
		return 0;
	double e = dist / ri + turn;
	if (!(e < eb))
		return 0;
	double in_front = 1;
	if (apart) {
		Vec3 half = v3add(n, b->n);
		double hl = sqrt(v3dot(half, half));
		if (!(hl > 0))
			return 0;
		in_front = v3dot(du, half) / hl;
	}
	if (!(in_front > IN_FRONT_LIMIT))
		return 0;
	double w, t = e / eb;
	if (!smooth)
		w = 1 - t;
	else if (t < 0.5)
		w = 1 - (2 * t) * (2 * t) / 2;
	else
		w = (2 * (1 - t)) * (2 * (1 - t)) / 2;
	if (in_front <= 0)
		w *= 1 - in_front / IN_FRONT_LIMIT;
	if (!(w > RAD_EPSILON))
		return 0;
	return w * b->quality;
}

/* ---- the final render's tree ---------------------------------------------- */

/* The grid suits a cache that grows, but a query looks at some 20 cells
 * and 200 samples for the 10 it takes. Once the pretrace is over the cache
 * no longer changes, so each depth's samples go into a bounding tree
 * (median splits on the widest axis of their points, leaves of up to 8)
 * in which a query visits only the nodes whose points lie within their
 * largest radius times its error bound. A node also keeps the union of
 * its samples' reach boxes (point -+ radius x the final render's error
 * bound): a query at that bound or below, nearly every one, tests only
 * that box, which leaves out the nodes one large radius would have let in
 * (on the bench room 5% of the instructions; leaves of 16 and 4 measured
 * slower). */
enum { TREE_LEAF = 8 };

typedef struct {
	double key;
	int idx;
} Keyed;

/* The strict order of a split: by key, then by sample index, so that any
 * sort or selection gives the same sequence. */
static inline bool keyed_less(const Keyed *x, const Keyed *y)
{
	return x->key < y->key || (x->key == y->key && x->idx < y->idx);
}

/* Rearranges v[0 .. n-1] so that v[0 .. m-1] are the m first in keyed
 * order and v[m] the next (Hoare partitions about a median of three; the
 * bounds checks keep a NaN key, never expected, from running off). */
static void keyed_select(Keyed *v, int n, int m)
{
	int lo = 0, hi = n - 1;
	while (hi > lo) {
		Keyed a = v[lo], b = v[lo + (hi - lo) / 2], c = v[hi], pv;
		if (keyed_less(&a, &b))
			pv = keyed_less(&b, &c) ? b : keyed_less(&a, &c) ? c : a;
		else
			pv = keyed_less(&a, &c) ? a : keyed_less(&b, &c) ? c : b;
		int i = lo, j = hi;
		while (i <= j) {
			while (i <= hi && keyed_less(&v[i], &pv))
				i++;
			while (j >= lo && keyed_less(&pv, &v[j]))
				j--;
			if (i <= j) {
				Keyed t = v[i];
				v[i] = v[j];
				v[j] = t;
				i++;
				j--;
			}
		}
		if (m <= j)
			hi = j;
		else if (m >= i)
			lo = i;
		else
			break;
	}
}

static void keyed_sort_small(Keyed *v, int n)
{
	for (int i = 1; i < n; i++) {
		Keyed x = v[i];
		int j = i;
		for (; j > 0 && keyed_less(&x, &v[j - 1]); j--)
			v[j] = v[j - 1];
		v[j] = x;
	}
}

/* Fills node `at` with samples order[0 .. n-1] (n > 0); tmp holds n. */
static void tree_fill(const RadCache *rc, SampleTree *t, int at, int *order, int n, Keyed *tmp)
{
	TreeNode *nd = &t->node[at];
	double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
	double hm = 0, hm_lo = INFINITY;
	double rlo[3] = {INFINITY, INFINITY, INFINITY}, rhi[3] = {-INFINITY, -INFINITY, -INFINITY};
	for (int i = 0; i < n; i++) {
		const Probe *pb = &rc->probe[order[i]];
		double v[3] = {pb->x, pb->y, pb->z};
		/* a margin for rounding: the sample's own test decides */
		double r = pb->hm * t->e0 * (1 + 1e-9) + 1e-12;
		for (int a = 0; a < 3; a++) {
			if (v[a] < lo[a])
				lo[a] = v[a];
			if (v[a] > hi[a])
				hi[a] = v[a];
			if (v[a] - r < rlo[a])
				rlo[a] = v[a] - r;
			if (v[a] + r > rhi[a])
				rhi[a] = v[a] + r;
		}
		if (pb->hm > hm)
			hm = pb->hm;
		if (pb->hm < hm_lo)
			hm_lo = pb->hm;
	}
	memcpy(nd->lo, lo, sizeof lo);
	memcpy(nd->hi, hi, sizeof hi);
	memcpy(nd->rlo, rlo, sizeof rlo);
	memcpy(nd->rhi, rhi, sizeof rhi);
	nd->hm = hm;
	if (n <= TREE_LEAF) {
		nd->first = (int)(order - t->order);
		nd->n = n;
		return;
	}
	int axis = 0;
	for (int a = 1; a < 3; a++)
		if (hi[a] - lo[a] > hi[axis] - lo[axis])
			axis = a;
	/* a node's reach is its largest radius: where the radii differ by more
	 * than the points are spread, parting large from small buys more
	 * (axis 3: the radius) */
	if ((hm - hm_lo) * 2 * rc->eb_reach > hi[axis] - lo[axis])
		axis = 3;
	for (int i = 0; i < n; i++) {
		const Probe *pb = &rc->probe[order[i]];
		tmp[i] = (Keyed){axis == 0 ? pb->x : axis == 1 ? pb->y : axis == 2 ? pb->z : pb->hm,
		                 order[i]};
	}
	/* the halves of the sorted sequence: an inner child orders its own
	 * samples anew (its bounds and axis do not depend on their order), so
	 * only a leaf's samples need sorting, which gives the same tree as
	 * sorting the node's (the tree build was 3% of the room's time) */
	int m = n / 2;
	keyed_select(tmp, n, m);
	if (m <= TREE_LEAF)
		keyed_sort_small(tmp, m);
	if (n - m <= TREE_LEAF)
		keyed_sort_small(tmp + m, n - m);
	for (int i = 0; i < n; i++)
		order[i] = tmp[i].idx;
	int child = t->nnodes;
	t->nnodes += 2;
	nd->first = child;
	nd->n = 0;
	tree_fill(rc, t, child, order, m, tmp);
	tree_fill(rc, t, child + 1, order + m, n - m, tmp);
}

/* ---- the reach grid --------------------------------------------------------- */

enum { GRID_BITS = 21 };               /* per axis of a packed cell key */

/* The slot for a key: the top bits of a multiplicative hash, which every
 * bit of the key reaches (the middle bits, taken before, never saw z's:
 * cells one above another shared their slot, and the probe chains were
 * what building the grid and reading it cost). */
static size_t reach_hash(uint64_t key, size_t cap)
{
	uint64_t h = key * 0x9e3779b97f4a7c15ULL;
	h ^= h >> 29;
	h *= 0xbf58476d1ce4e5b9ULL;
	return (size_t)(h >> 32) & (cap - 1);
}

static ReachCell *reach_find(const ReachGrid *g, uint64_t key)
{
	for (size_t i = reach_hash(key, g->cap);; i = (i + 1) & (g->cap - 1))
		if (g->cell[i].key == key || g->cell[i].key == 0)
			return &g->cell[i];
}

/* Doubles the cell table, keeping its cells. */
static bool reach_grow(ReachGrid *g)
{
	ReachGrid ng = *g;
	ng.cap = 2 * g->cap;
	ng.cell = calloc(ng.cap, sizeof *ng.cell);
	if (!ng.cell)
		return false;
	for (size_t i = 0; i < g->cap; i++)
		if (g->cell[i].key)
			*reach_find(&ng, g->cell[i].key) = g->cell[i];
	free(g->cell);
	*g = ng;
	return true;
}

/* The cells [c0, c1] per axis that sample k's reach box overlaps. */
static void reach_span(const RadCache *rc, const SampleTree *t, int k, int64_t c0[3], int64_t c1[3])
{
	const Probe *pb = &rc->probe[k];
	double v[3] = {pb->x, pb->y, pb->z};
	double r = pb->hm * t->e0 * (1 + 1e-9) + 1e-12;
	for (int a = 0; a < 3; a++) {
		c0[a] = (int64_t)floor((v[a] - r - t->g.lo[a]) * t->g.inv);
		c1[a] = (int64_t)floor((v[a] + r - t->g.lo[a]) * t->g.inv);
		if (c0[a] < 0)
			c0[a] = 0;
	}
}

static uint64_t reach_key(int64_t x, int64_t y, int64_t z)
{
	/* + 1: key 0 marks an empty slot */
	return ((uint64_t)x | (uint64_t)y << GRID_BITS | (uint64_t)z << (2 * GRID_BITS)) + 1;
}

/* Builds t's reach grid over its n samples (t->order); without memory, or
 * when the lists would grow past 64 entries a sample, there is none. The
 * cell side is the median reach box's side (on the bench room 0.5, 0.75,
 * 1.4 and 2 times that measured no faster), widened where the packed keys
 * or the 64 entries a sample call for it. */
static void grid_build(const RadCache *rc, SampleTree *t, int n)
{
	ReachGrid *g = &t->g;
	Keyed *ks = malloc((size_t)n * sizeof *ks);
	if (!ks)
		return;
	for (int a = 0; a < 3; a++) {
		g->lo[a] = INFINITY;
		g->hi[a] = -INFINITY;
	}
	for (int i = 0; i < n; i++) {
		const Probe *pb = &rc->probe[t->order[i]];
		double v[3] = {pb->x, pb->y, pb->z};
		double r = pb->hm * t->e0 * (1 + 1e-9) + 1e-12;
		for (int a = 0; a < 3; a++) {
			if (v[a] - r < g->lo[a])
				g->lo[a] = v[a] - r;
			if (v[a] + r > g->hi[a])
				g->hi[a] = v[a] + r;
		}
		ks[i] = (Keyed){2 * r, i};
	}
	keyed_select(ks, n, n / 2);
	double h = ks[n / 2].key;
	free(ks);
	double ext = 0;
	for (int a = 0; a < 3; a++)
		if (g->hi[a] - g->lo[a] > ext)
			ext = g->hi[a] - g->lo[a];
	if (!(h > 0) || !isfinite(ext))
		return;
	double budget = 64.0 * n + 4096, entries = 0;
	for (int tries = 0;; tries++) {
		if (ext / h > (double)((1 << GRID_BITS) - 2)) {
			h = ext / ((1 << GRID_BITS) - 2);
			continue;
		}
		g->inv = 1 / h;
		entries = 0;
		for (int i = 0; i < n; i++) {
			int64_t c0[3], c1[3];
			reach_span(rc, t, t->order[i], c0, c1);
			entries += (double)(c1[0] - c0[0] + 1) * (double)(c1[1] - c0[1] + 1) *
			           (double)(c1[2] - c0[2] + 1);
		}
		if (entries <= budget || tries > 60)
			break;
		h *= 1.25;
	}
	if (entries > budget || entries > INT32_MAX / 2)
		return;
	/* every cell of the box, where they are no more than a few per entry
	 * (the bench room: 16k cells, 144k entries): a query reads its cell
	 * directly, and the table is a quarter of the hashed one's pages
	 * (which grew by doubling, each copy touching fresh ones) */
	double dims[3], cells = 1;
	for (int a = 0; a < 3; a++) {
		dims[a] = floor((g->hi[a] - g->lo[a]) * g->inv) + 1;
		cells *= dims[a];
	}
	if (cells <= 2 * entries + 65536 && cells < INT32_MAX / 2) {
		g->nx = (int64_t)dims[0];
		g->ny = (int64_t)dims[1];
		g->nz = (int64_t)dims[2];
		g->dense = calloc((size_t)cells + 1, sizeof *g->dense);
		g->list = malloc((size_t)entries * sizeof *g->list);
		if (!g->dense || !g->list) {
			free(g->dense);
			free(g->list);
			g->dense = NULL;
			g->list = NULL;
			return;
		}
		int total = 0;
		/* count into each cell's end, sum, then place from the last
		 * sample back, so that each list is in the tree's order */
		for (int pass = 0; pass < 2; pass++) {
			for (int i = pass ? n - 1 : 0; pass ? i >= 0 : i < n; i += pass ? -1 : 1) {
				int k = t->order[i];
				int64_t c0[3], c1[3];
				reach_span(rc, t, k, c0, c1);
				for (int a = 0; a < 3; a++) {
					int64_t top = a == 0 ? g->nx : a == 1 ? g->ny : g->nz;
					if (c1[a] > top - 1)
						c1[a] = top - 1;
				}
				for (int64_t z = c0[2]; z <= c1[2]; z++)
					for (int64_t y = c0[1]; y <= c1[1]; y++)
						for (int64_t x = c0[0]; x <= c1[0]; x++) {
							int64_t ci = (z * g->ny + y) * g->nx + x;
							if (pass == 0) {
								g->dense[ci + 1]++;
								total++;
							}
							else
								g->list[--g->dense[ci + 1]] = k;
						}
			}
			if (pass == 0)
				for (int64_t i = 0; i < (int64_t)cells; i++)
					g->dense[i + 1] += g->dense[i];
		}
		/* dense[i + 1] is now cell i's first; shift so dense[i] is */
		memmove(g->dense, g->dense + 1, (size_t)cells * sizeof *g->dense);
		g->dense[(int64_t)cells] = total;
		return;
	}
	/* the cell table grows as cells are found: a cell lists many
	 * samples, so it is far smaller than the entries */
	size_t cap = 1024, used = 0;
	g->cell = calloc(cap, sizeof *g->cell);
	g->list = malloc((size_t)entries * sizeof *g->list);
	if (!g->cell || !g->list) {
		free(g->cell);
		free(g->list);
		g->cell = NULL;
		g->list = NULL;
		return;
	}
	g->cap = cap;
	/* count, then place: each cell's list in the tree's order */
	for (int pass = 0; pass < 2; pass++) {
		for (int i = 0; i < n; i++) {
			int k = t->order[i];
			int64_t c0[3], c1[3];
			reach_span(rc, t, k, c0, c1);
			for (int64_t z = c0[2]; z <= c1[2]; z++)
				for (int64_t y = c0[1]; y <= c1[1]; y++)
					for (int64_t x = c0[0]; x <= c1[0]; x++) {
						ReachCell *c = reach_find(g, reach_key(x, y, z));
						if (pass == 0) {
							if (c->key == 0) {
								if (2 * (used + 1) > g->cap && !reach_grow(g)) {
									free(g->cell);
									free(g->list);
									g->cell = NULL;
									g->list = NULL;
									return;
								}
								c = reach_find(g, reach_key(x, y, z));
								c->key = reach_key(x, y, z);
								used++;
							}
							c->n++;
						} else {
							g->list[c->first + c->n++] = k;
						}
					}
		}
		if (pass == 0) {
			int at = 0;
			for (size_t i = 0; i < g->cap; i++) {
				g->cell[i].first = at;
				at += g->cell[i].n;
				g->cell[i].n = 0;
			}
		}
	}
}

/* The trees of every depth; a depth whose tree cannot be built (no memory)
 * keeps using the grid. */
static void build_trees(RadCache *rc)
{
	Keyed *tmp = malloc((size_t)(rc->nsmp > 0 ? rc->nsmp : 1) * sizeof *tmp);
	if (!tmp)
		return;
	for (int d = 0; d < rc->depths; d++) {
		SampleTree *t = &rc->tree[d];
		int n = 0;
		for (int k = 0; k < rc->nsmp; k++)
			n += rc->smp[k].depth == d;
		if (n == 0)
			continue;
		/* the arrays are kept from one freeze to the next, with room for
		 * as many samples as the cache has (its pages are touched only
		 * as the trees grow into them): fresh ones each time, or copies
		 * as they grew, cost their pages' first touches again */
		if (n > t->cap) {
			int cap = n > rc->capsmp ? n : rc->capsmp;
			int *o = realloc(t->order, (size_t)cap * sizeof *o);
			if (o)
				t->order = o;
			TreeNode *nd = o ? realloc(t->node, (size_t)(2 * cap + 1) * sizeof *nd) : NULL;
			if (nd)
				t->node = nd;
			if (!o || !nd) {
				tree_free(t);
				continue;
			}
			t->cap = cap;
		}
		n = 0;
		for (int k = 0; k < rc->nsmp; k++)
			if (rc->smp[k].depth == d)
				t->order[n++] = k;
		t->nnodes = 1;
		t->e0 = rc->s.error_bound * rc->rule[d].eb_factor;
		tree_fill(rc, t, 0, t->order, n, tmp);
		t->built = true;
		/* the final render's, not the pretrace's: rebuilt at every
		 * freeze its cost would outweigh what the pretrace's queries
		 * gain */
		if (!rc->pretrace)
			grid_build(rc, t, n);
	}
	free(tmp);
}

/* Sample k's share of lookup()'s sums, if it may be reused at q: first
 * the quick distance test on its probe, then its weight. */
static inline void probe_add(const RadCache *rc, int k, double eb, Vec3 q, Vec3 n, bool smooth,
                             RGB *sum, double *wsum)
{
	const Probe *pb = &rc->probe[k];
	double dx = q.x - pb->x, dy = q.y - pb->y, dz = q.z - pb->z;
	double quick = pb->hm * eb;
	double d2 = dx * dx + dy * dy + dz * dz;
	if (!(d2 < quick * quick))
		return;
	const Sample *b = &rc->smp[k];
	double w = sample_weight(b, v3(dx, dy, dz), d2, n, eb, smooth);
	if (w > 0) {
		*sum = rgb_add(*sum, rgb_scale(b->ill, w));
		*wsum += w;
	}
}

/* lookup()'s sums over the samples in a tree, in the tree's order. */
static void tree_accumulate(const RadCache *rc, const SampleTree *t, double eb, Vec3 q, Vec3 n,
                            bool smooth, RGB *psum, double *pwsum)
{
	double wsum = 0;
	RGB sum = rgb(0, 0, 0);
	int stack[64];
	int top = 0;
	stack[top++] = 0;
	/* the final render's usual error bound: its samples' reach boxes */
	bool tight = eb <= t->e0;
	if (tight && (t->g.cell || t->g.dense)) {
		const ReachGrid *g = &t->g;
		if (!(q.x >= g->lo[0] && q.x <= g->hi[0] && q.y >= g->lo[1] && q.y <= g->hi[1] &&
		      q.z >= g->lo[2] && q.z <= g->hi[2]))
			return;
		int64_t x = (int64_t)((q.x - g->lo[0]) * g->inv),
		        y = (int64_t)((q.y - g->lo[1]) * g->inv),
		        z = (int64_t)((q.z - g->lo[2]) * g->inv);
		const int *at, *end;
		if (g->dense) {
			x = x < g->nx ? x : g->nx - 1;
			y = y < g->ny ? y : g->ny - 1;
			z = z < g->nz ? z : g->nz - 1;
			int64_t ci = (z * g->ny + y) * g->nx + x;
			at = g->list + g->dense[ci];
			end = g->list + g->dense[ci + 1];
		} else {
			const ReachCell *c = reach_find(g, reach_key(x, y, z));
			at = g->list + c->first;
			end = at + c->n;
		}
		for (; at < end; at++)
			probe_add(rc, *at, eb, q, n, smooth, &sum, &wsum);
		*psum = rgb_add(*psum, sum);
		*pwsum += wsum;
		return;
	}
	while (top > 0) {
		const TreeNode *nd = &t->node[stack[--top]];
		if (tight) {
			if (q.x < nd->rlo[0] || q.x > nd->rhi[0] || q.y < nd->rlo[1] ||
			    q.y > nd->rhi[1] || q.z < nd->rlo[2] || q.z > nd->rhi[2])
				continue;
		} else {
			/* every sample here reaches no farther than hm eb */
			double r = nd->hm * eb;
			if (q.x < nd->lo[0] - r || q.x > nd->hi[0] + r || q.y < nd->lo[1] - r ||
			    q.y > nd->hi[1] + r || q.z < nd->lo[2] - r || q.z > nd->hi[2] + r)
				continue;
		}
		if (nd->n == 0) {
			/* the first child comes off the stack first: samples in
			 * tree order */
			stack[top++] = nd->first + 1;
			stack[top++] = nd->first;
			continue;
		}
		for (int i = 0; i < nd->n; i++) {
			int k = t->order[nd->first + i];
			probe_add(rc, k, eb, q, n, smooth, &sum, &wsum);
		}
	}
	*psum = rgb_add(*psum, sum);
	*pwsum += wsum;
}

/* The trees are rebuilt over every sample so far at the start of each fill
 * pass and when the pretrace ends; the grid then starts empty and holds
 * only the samples taken after (none, in the final render). If a tree
 * cannot be built every sample stays in the grid. */
static void freeze(RadCache *rc)
{
	for (int d = 0; d < RAD_MAX_DEPTH; d++) {
		SampleTree *t = &rc->tree[d];
		free(t->g.cell);
		free(t->g.dense);
		free(t->g.list);
		t->g = (ReachGrid){0};
		t->built = false;
	}
	build_trees(rc);
	bool ok = true;
	for (int k = 0; k < rc->nsmp && ok; k++)
		ok = rc->tree[rc->smp[k].depth].built;
	if (!ok) {
		for (int d = 0; d < RAD_MAX_DEPTH; d++)
			tree_free(&rc->tree[d]);
		return;
	}
	for (size_t i = 0; i < rc->capcells; i++)
		rc->cells[i].head = -1;
	rc->ncells = 0;
	rc->frozen = rc->nsmp;
	for (int d = 0; d < RAD_MAX_DEPTH; d++) {
		rc->lv_lo[d] = 1;
		rc->lv_hi[d] = 0;
	}
}

/* The weighted mean of the samples of this depth that may be reused at q;
 * returns the sum of weights (0: none, *out untouched). */
static double lookup(const RadCache *rc, double eb, Vec3 q, Vec3 n, int depth, RGB *out)
{
	bool smooth = (!rc->pretrace || rc->fill) && depth == 0;
	double wsum = 0;
	RGB sum = rgb(0, 0, 0);
	if (rc->tree[depth].built)
		tree_accumulate(rc, &rc->tree[depth], eb, q, n, smooth, &sum, &wsum);
	/* a sample at a level reaches no farther than hm eb, and its hm eb_reach
	 * eb_factor is at most half the level's cell (add_sample): so only the
	 * cells within that of q can hold one that counts (the margin covers
	 * log2's rounding in add_sample) */
	double reach = eb / (CELL_REACH * rc->eb_reach * rc->rule[depth].eb_factor) * (1 + 1e-9);
	for (int level = rc->lv_lo[depth]; level <= rc->lv_hi[depth]; level++) {
		double size = ldexp(1.0, level), inv = 1 / size, R = size * reach;
		int64_t lo[3], hi[3];
		double qv[3] = {q.x, q.y, q.z};
		for (int a = 0; a < 3; a++) {
			lo[a] = (int64_t)floor((qv[a] - R) * inv);
			hi[a] = (int64_t)floor((qv[a] + R) * inv);
		}
		for (int64_t cz = lo[2]; cz <= hi[2]; cz++)
			for (int64_t cy = lo[1]; cy <= hi[1]; cy++)
				for (int64_t cx = lo[0]; cx <= hi[0]; cx++) {
					const Cell *c = cell_find(rc, cx, cy, cz, level, depth);
					for (int k = c->head; k >= 0; k = rc->probe[k].next)
						probe_add(rc, k, eb, q, n, smooth, &sum, &wsum);
				}
	}
	if (wsum > 0)
		*out = rgb_scale(sum, 1 / wsum);
	return wsum;
}

/* ---- gathering ----------------------------------------------------------- */

static uint64_t mix64(uint64_t z)
{
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

static unsigned point_stream(Vec3 p, int depth)
{
	double v[3] = {p.x, p.y, p.z};
	uint64_t h = (uint64_t)depth * 0x9e3779b97f4a7c15ULL;
	for (int i = 0; i < 3; i++) {
		uint64_t b;
		memcpy(&b, &v[i], sizeof b);
		h = mix64(h ^ b);
	}
	return (unsigned)(h >> 11);
}

/* GatherLight: `rays` sample rays over the hemisphere of N; returns the
 * quality of the result, the mean light in *ill; caches it in the pretrace. */
static double gather(RadCache *rc, RadTraceFn fn, void *ctx, RadTicket *tk, Vec3 p, Vec3 N,
                     RGB *ill, Stats *st)
{
	int d = tk->depth;
	const DepthRule *r = &rc->rule[d];
	double to_eye = v3len(v3sub(rc->cam, p));
	double reuse_min = to_eye * r->min_reuse;
	double max_dist = isinf(r->max_reuse) ? INFINITY : to_eye * r->max_reuse;
	int n = r->rays < rc->ndirs ? r->rays : rc->ndirs;
	float saved_quality = tk->quality;
	double adc = rc->s.adc_bailout;
	double weight = adc + POV_EPSILON > r->weight ? adc + POV_EPSILON : r->weight;
	int level = r->trace_level;

	/* POV-Ray's frame: Y onto the normal, X across it and the Z axis
	 * (the Y axis when the normal is close to Z) */
	Vec3 off = fabs(N.z) > 0.9 ? v3(0, 1, 0) : v3(0, 0, 1);
	Vec3 fx = v3norm(v3cross(N, off));
	Vec3 fz = v3norm(v3cross(fx, N));
	unsigned at = rc->pretrace ? rc->stream[d] : point_stream(p, d) % (unsigned)rc->ndirs;

	RGB sum = rgb(0, 0, 0);
	double qsum = 0, inv_sum = 0, smallest = INFINITY;
	Vec3 min_dir = N;
	for (int i = 0; i < n; i++) {
		Vec3 v = rc->dirs[at];
		at = at + 1 == (unsigned)rc->ndirs ? 0 : at + 1;
		Vec3 dir;
		if (N.y > 1 - RAD_EPSILON)
			dir = v;
		else if (N.y < -1 + RAD_EPSILON)
			dir = v3neg(v);
		else
			dir = v3add(v3add(v3scale(fx, v.x), v3scale(N, v.y)), v3scale(fz, v.z));
		tk->quality = 1;
		tk->depth = d + 1;
		tk->imp_queried = (float)i / (float)(n - 1);
		double dist = INFINITY;
		RGB col = fn(ctx, p, dir, level, level + 1, weight, adc, &dist);
		tk->depth = d;
		if (tk->imp_found >= tk->imp_queried) {
			double q = tk->quality;
			if (tk->imp_found < 1) {
				unsigned last = (unsigned)floor(tk->imp_found * (n - 1));
				q *= (double)n / (double)(last + 1);
			}
			double mx = rgb_max(col);
			if (rc->s.max_sample > 0 && mx > rc->s.max_sample)
				col = rgb_scale(col, rc->s.max_sample / mx);
			qsum += q;
			sum = rgb_add(sum, rgb_scale(col, q));
		}
		if (dist < smallest) {
			smallest = dist;
			min_dir = dir;
		}
		inv_sum += 1 / dist;
	}
	tk->imp_queried = -1;
	if (rc->pretrace)
		rc->stream[d] = at;
	st->rad_rays += (uint64_t)n;
	st->rad_gathered++;
	*ill = qsum == 0 ? sum : rgb_scale(sum, 1 / qsum);
	double mean = n / inv_sum;
	double quality = qsum / n;
	if (rc->pretrace && smallest > max_dist * 0.0001) {
		if (mean < reuse_min)
			mean = reuse_min;
		if (mean > max_dist)
			mean = max_dist;
		Sample s = {p, N, min_dir, *ill, mean, smallest, quality, d, -1};
		if (isfinite(mean))
			add_sample(rc, &s, st);
	}
	tk->quality = saved_quality > quality ? saved_quality : (float)quality;
	return quality;
}

RGB rad_ambient(RadCache *rc, RadTraceFn fn, void *ctx, RadTicket *tk, Vec3 p, Vec3 rawN,
                Vec3 N, double weight, Stats *st)
{
	(void)rawN;  /* POV-Ray also keeps sample rays above the raw surface: not yet */
	int d = tk->depth;
	const DepthRule *r = &rc->rule[d];
	bool final_rules = !rc->pretrace || rc->fill;
	double eb = final_rules ? rc->s.error_bound : rc->s.error_bound * rc->s.low_error_factor;
	if (weight < WEIGHT_ERROR_BOUND_OFFSET)
		eb += WEIGHT_ERROR_BOUND_OFFSET - weight;
	st->rad_queries++;
	RGB amb = rgb(0, 0, 0);
	double reuse = lookup(rc, eb * r->eb_factor, p, N, d, &amb);
	if (rc->fill && d == 0) {
		rc->fill_queries++;
		if (reuse < FILL_WEAK * r->reuse_count)
			rc->fill_weak++;
	}
	if (reuse * 4 >= r->reuse_count || (final_rules && !rc->s.always_sample && reuse > 0)) {
		st->rad_reused++;
	} else {
		if (rc->fill && d == 0)
			rc->fill_gathers++;
		RGB g;
		double q = gather(rc, fn, ctx, tk, p, N, &g, st);
		if (reuse > 0)
			amb = rgb_scale(rgb_add(rgb_scale(amb, reuse), rgb_scale(g, q)), 1 / (reuse + q));
		else
			amb = g;
		reuse += q;
	}
	float qual = (float)(4 * reuse) / (float)r->reuse_count;
	if (qual < tk->quality)
		tk->quality = qual;
	double gt = rc->s.gray_threshold;
	if (gt != 0) {
		double grey = rgb_grey(amb) * gt;
		amb = rgb(amb.r * (1 - gt) + grey, amb.g * (1 - gt) + grey, amb.b * (1 - gt) + grey);
	}
	return rgb_scale(amb, rc->s.brightness);
}

/* ---- the pretrace ---------------------------------------------------------- */

/* A jitter in [-1, 1], a pure function of pass, position and axis. */
static double jitter(int pass, int ix, int iy, int axis)
{
	uint64_t h = mix64(((uint64_t)(uint32_t)pass << 40) ^ ((uint64_t)(uint32_t)ix << 20) ^
	                   (uint64_t)(uint32_t)iy ^ ((uint64_t)axis << 62));
	return (double)(h >> 11) * (2.0 / 9007199254740992.0) - 1;
}

/* One pass over the image on a grid of `size` pixels, each position
 * jittered (by up to a pixel, half the spacing on fine grids). */
static void grid_pass(int pass, double size, int width, int height,
                      void (*trace_pixel)(void *ctx, double x, double y), void *ctx)
{
	double jit = size / 2 < 1 ? size / 2 : 1;
	double offset = (size - 1) / 2;
	int iy = 0;
	for (double y = 0; y < height; y += size, iy++) {
		int ix = 0;
		for (double x = 0; x < width; x += size, ix++)
			trace_pixel(ctx, x + offset + jit * jitter(pass, ix, iy, 0),
			            y + offset + jit * jitter(pass, ix, iy, 1));
	}
}

void rad_pretrace(RadCache *rc, int width, int height,
                  void (*trace_pixel)(void *ctx, double x, double y), void *ctx)
{
	if (rc->pretraced)
		return;
	rc->pretraced = true;
	double wh = width > height ? width : height;
	double start = wh * rc->s.pretrace_start, end = wh * rc->s.pretrace_end;
	if (end < 1)
		end = 1;
	int steps = (int)floor(log(start / end) / log(2.0) + (1 - POV_EPSILON)) + 1;
	rc->pretrace = true;
	freeze(rc);                     /* samples loaded from a file, if any */
	int pass = 0;
	double size = start;
	for (; pass < steps; pass++) {
		size = start * pow(0.5, pass);
		if (size < end)
			size = end;
		grid_pass(pass, size, width, height, trace_pixel, ctx);
	}
	/* The fill passes: the final render's rules (its error bound, reuse
	 * of whatever is found, gathering only where nothing is) on grids
	 * twice as fine each time, down to a pixel, storing what they gather.
	 * They take the samples POV-Ray's final render would add to its cache,
	 * in a fixed order, so that the final render, which keeps nothing,
	 * rarely has to gather a sample of its own. After the first, a pass
	 * traces only the positions near those where the one before gathered
	 * or found little weight (within a cell of it): elsewhere the cache
	 * already reaches well (on the bench room the one-pixel pass went from
	 * 77k queries to 6k, for 432 samples against 454; refining around the
	 * weak positions too, 16k queries, halves the final render's gathers).
	 * They stop once a pass gathered at fewer than 1 in 64 of its
	 * positions. */
	rc->fill = true;
	unsigned char *prev = NULL;     /* the last fill pass: where it gathered or was weak */
	int pnx = 0, pny = 0;
	double psize = size;
	while (size > 1) {
		size = size / 2 < 1 ? 1 : size / 2;
		rc->fill_queries = rc->fill_gathers = rc->fill_weak = 0;
		freeze(rc);
		int nx = (int)ceil(width / size), ny = (int)ceil(height / size);
		unsigned char *got = calloc((size_t)nx * (size_t)ny, 1);
		double jit = size / 2 < 1 ? size / 2 : 1;
		double offset = (size - 1) / 2;
		for (int iy = 0; iy < ny; iy++)
			for (int ix = 0; ix < nx; ix++) {
				double x = ix * size, y = iy * size;
				if (prev) {
					/* refine only around where the last pass gathered */
					int px = (int)(x / psize), py = (int)(y / psize);
					bool near = false;
					for (int dy = -1; dy <= 1 && !near; dy++)
						for (int dx = -1; dx <= 1 && !near; dx++) {
							int qx = px + dx, qy = py + dy;
							near = qx >= 0 && qy >= 0 && qx < pnx && qy < pny &&
							       prev[(size_t)qy * pnx + qx];
						}
					if (!near)
						continue;
				}
				uint64_t before = rc->fill_gathers + rc->fill_weak;
				trace_pixel(ctx, x + offset + jit * jitter(pass, ix, iy, 0),
				            y + offset + jit * jitter(pass, ix, iy, 1));
				if (got && rc->fill_gathers + rc->fill_weak != before)
					got[(size_t)iy * nx + ix] = 1;
			}
		pass++;
		free(prev);
		prev = got;
		pnx = nx;
		pny = ny;
		psize = size;
		if (!got || (double)rc->fill_gathers < FILL_STOP * (double)rc->fill_queries)
			break;
	}
	free(prev);
	rc->fill = false;
	rc->pretrace = false;
	freeze(rc);
}

/* ---- the cache file's hooks (radiosity_file.c reads and writes it) -------- */

bool rad_add_loaded(RadCache *rc, const RadFileSample *f)
{
	if (f->depth < 0 || f->depth >= rc->depths)
		return false;
	Sample s = {f->p, f->n, f->to_near, f->ill, f->hm, f->nearest, 1.0, f->depth, -1};
	Stats scratch;
	memset(&scratch, 0, sizeof scratch);
	add_sample(rc, &s, &scratch);
	return scratch.rad_stored == 1;
}

int rad_sample_count(const RadCache *rc)
{
	return rc->nsmp;
}

void rad_sample_get(const RadCache *rc, int i, RadFileSample *out)
{
	const Sample *s = &rc->smp[i];
	*out = (RadFileSample){s->p, s->n, s->to_near, s->ill, s->hm, s->nearest, s->depth};
}
