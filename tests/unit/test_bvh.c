/* test_bvh.c: the BVH must find exactly what a loop over every object finds.
 *
 * Each test builds a scene of small shapes of its own (a unit sphere and an
 * axis-aligned box placed by transforms, and an unbounded plane), so that
 * it depends only on bvh.c and vec.c. Nearest hits are compared with a
 * brute-force loop that calls the same intersection code, so the two must
 * agree to the last bit; any-hit queries must agree on yes/no. The scenes
 * include the cases that break naive trees: rays along box faces with zero
 * direction components, coincident objects, a geometric progression that
 * pushes the SAH towards a deep tree, and objects with no finite box.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <math.h>
#include <cmocka.h>

#include "geometry/bvh.h"
#include "base/stats.h"

/* The test is linked with -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc
 * (Makefile.am), so every allocation made by bvh.c goes through these and
 * a traversal can be shown to make none. */
void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t m);
void *__real_realloc(void *p, size_t n);
static long allocations;

void *__wrap_malloc(size_t n)
{
	allocations++;
	return __real_malloc(n);
}

void *__wrap_calloc(size_t n, size_t m)
{
	allocations++;
	return __real_calloc(n, m);
}

void *__wrap_realloc(void *p, size_t n)
{
	allocations++;
	return __real_realloc(p, n);
}

/* ---- shapes of the test's own ------------------------------------------ */

static int sphere_isect(const Object *o, const Ray *r, double tmin, double tmax, Isect *out, int max, struct Stats *st)
{
	(void)st;
	(void)max;
	double a = v3dot(r->d, r->d), b = v3dot(r->o, r->d), c = v3dot(r->o, r->o) - 1.0;
	double disc = b * b - a * c;
	if (disc < 0 || a == 0)
		return 0;
	double s = sqrt(disc);
	double ts[2] = {(-b - s) / a, (-b + s) / a};
	int n = 0;
	for (int i = 0; i < 2; i++)
		if (ts[i] > tmin && ts[i] < tmax)
			out[n++] = (Isect){.t = ts[i], .obj = o};
	return n;
}

static bool sphere_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	(void)o;
	*lo = v3(-1, -1, -1);
	*hi = v3(1, 1, 1);
	return true;
}

typedef struct { Vec3 lo, hi; } BoxData;

static int box_isect(const Object *o, const Ray *r, double tmin, double tmax, Isect *out, int max, struct Stats *st)
{
	(void)st;
	(void)max;
	const BoxData *b = o->data;
	double o3[3] = {r->o.x, r->o.y, r->o.z}, d3[3] = {r->d.x, r->d.y, r->d.z};
	double l3[3] = {b->lo.x, b->lo.y, b->lo.z}, h3[3] = {b->hi.x, b->hi.y, b->hi.z};
	double t0 = -INFINITY, t1 = INFINITY;
	for (int k = 0; k < 3; k++) {
		if (d3[k] == 0) {
			if (o3[k] < l3[k] || o3[k] > h3[k])
				return 0;
			continue;
		}
		double a = (l3[k] - o3[k]) / d3[k], c = (h3[k] - o3[k]) / d3[k];
		if (a > c) {
			double t = a;
			a = c;
			c = t;
		}
		t0 = fmax(t0, a);
		t1 = fmin(t1, c);
	}
	if (t0 > t1)
		return 0;
	int n = 0;
	if (t0 > tmin && t0 < tmax)
		out[n++] = (Isect){.t = t0, .obj = o};
	if (t1 > tmin && t1 < tmax && t1 != t0)
		out[n++] = (Isect){.t = t1, .obj = o};
	return n;
}

static bool box_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const BoxData *b = o->data;
	*lo = b->lo;
	*hi = b->hi;
	return true;
}

/* the plane y = 0 */
static int plane_isect(const Object *o, const Ray *r, double tmin, double tmax, Isect *out, int max, struct Stats *st)
{
	(void)st;
	(void)max;
	if (r->d.y == 0)
		return 0;
	double t = -r->o.y / r->d.y;
	if (t > tmin && t < tmax) {
		out[0] = (Isect){.t = t, .obj = o};
		return 1;
	}
	return 0;
}

static bool no_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	(void)o, (void)lo, (void)hi;
	return false;
}

static const ShapeOps sphere_ops = {.kind = SHAPE_SPHERE, .intersect = sphere_isect, .bounds = sphere_bounds};
static const ShapeOps box_ops = {.kind = SHAPE_BOX, .intersect = box_isect, .bounds = box_bounds};
static const ShapeOps plane_ops = {.kind = SHAPE_PLANE, .intersect = plane_isect, .bounds = no_bounds};
static const ShapeOps nobounds_ops = {.kind = SHAPE_SPHERE, .intersect = sphere_isect};

/* ---- a scene: objects, their transforms, their box data ---------------- */

typedef struct {
	Object *objs;
	Object **ptrs;
	Transform *xfs;
	BoxData *boxes;
	int n, cap;
} World;

static void world_init(World *w, int cap)
{
	w->objs = calloc((size_t)cap, sizeof *w->objs);
	w->ptrs = calloc((size_t)cap, sizeof *w->ptrs);
	w->xfs = calloc((size_t)cap, sizeof *w->xfs);
	w->boxes = calloc((size_t)cap, sizeof *w->boxes);
	assert_non_null(w->objs);
	assert_non_null(w->ptrs);
	assert_non_null(w->xfs);
	assert_non_null(w->boxes);
	w->n = 0;
	w->cap = cap;
}

static void world_free(World *w)
{
	free(w->objs);
	free(w->ptrs);
	free(w->xfs);
	free(w->boxes);
}

static Object *world_add(World *w, const ShapeOps *ops)
{
	assert_true(w->n < w->cap);
	Object *o = &w->objs[w->n];
	o->ops = ops;
	w->ptrs[w->n] = o;
	w->n++;
	return o;
}

/* unit sphere scaled by s (per axis), turned by rz degrees about z, moved to c */
static Object *add_sphere(World *w, Vec3 c, Vec3 s, double rz)
{
	Object *o = world_add(w, &sphere_ops);
	Transform *t = &w->xfs[o - w->objs], a, b;
	xf_scale(t, s);
	if (rz != 0) {
		xf_rotate(&a, v3(0, 0, rz));
		xf_compose(&b, t, &a);
		*t = b;
	}
	xf_translate(&a, c);
	xf_compose(&b, t, &a);
	*t = b;
	o->xf = t;
	return o;
}

static Object *add_box(World *w, Vec3 lo, Vec3 hi)
{
	Object *o = world_add(w, &box_ops);
	BoxData *b = &w->boxes[o - w->objs];
	b->lo = lo;
	b->hi = hi;
	o->data = b;
	return o;
}

static uint64_t rng_state;

static double rnd(void)
{
	rng_state ^= rng_state << 13;
	rng_state ^= rng_state >> 7;
	rng_state ^= rng_state << 17;
	return (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

static double rnd_in(double a, double b) { return a + (b - a) * rnd(); }

static Vec3 rnd_dir(void)
{
	for (;;) {
		Vec3 d = v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
		double l = v3dot(d, d);
		if (l > 1e-6 && l <= 1)
			return v3scale(d, 1 / sqrt(l));
	}
}

/* ---- the queries --------------------------------------------------------- */

typedef struct {
	Ray r;
	double tmin;
	const Object *hit;
	long visits;
} Query;

/* bvh_traverse_hint's hint, carried from ray to ray (and from tree to
 * tree: a hint from another tree must be harmless) by check_ray. */
static int any_hint = -1;

static double nearest_on(const Object *o, const Ray *world, double tmin, double tmax)
{
	Ray r = *world;
	if (o->xf) {
		r.o = mat_point(&o->xf->inv, world->o);
		r.d = mat_dir(&o->xf->inv, world->d);
	}
	Isect hits[ISECT_MAX];
	int n = o->ops->intersect(o, &r, tmin, tmax, hits, ISECT_MAX, NULL);
	double best = INFINITY;
	for (int i = 0; i < n; i++)
		if (hits[i].t < best)
			best = hits[i].t;
	return best;
}

static bool visit_nearest(void *ctx, const Object *o, double *tmax)
{
	Query *q = ctx;
	q->visits++;
	double t = nearest_on(o, &q->r, q->tmin, *tmax);
	if (t < *tmax) {
		*tmax = t;
		q->hit = o;
	}
	return false;
}

static bool visit_any(void *ctx, const Object *o, double *tmax)
{
	Query *q = ctx;
	q->visits++;
	if (nearest_on(o, &q->r, q->tmin, *tmax) < *tmax) {
		q->hit = o;
		return true;
	}
	return false;
}

static double brute_nearest(const World *w, const Ray *r, double tmin, double tmax, const Object **hit)
{
	*hit = NULL;
	for (int i = 0; i < w->n; i++) {
		double t = nearest_on(&w->objs[i], r, tmin, tmax);
		if (t < tmax) {
			tmax = t;
			*hit = &w->objs[i];
		}
	}
	return tmax;
}

/* Compare one ray both ways, nearest and any-hit; returns whether it hit. */
static bool check_ray(const World *w, const Bvh *b, Ray r, double tmin, double tmax, long *visits)
{
	const Object *bhit;
	double bt = brute_nearest(w, &r, tmin, tmax, &bhit);
	Query q = {r, tmin, NULL, 0};
	double t = tmax;
	bool stopped = bvh_traverse(b, r.o, r.d, tmin, &t, visit_nearest, &q);
	assert_false(stopped);
	if (t != bt || q.hit != bhit) {
		print_error("ray o=(%.17g,%.17g,%.17g) d=(%.17g,%.17g,%.17g) [%g,%g]: bvh t=%.17g brute t=%.17g\n",
		            r.o.x, r.o.y, r.o.z, r.d.x, r.d.y, r.d.z, tmin, tmax, t, bt);
		/* two objects at exactly the same distance may be found in either order */
		assert_true(t == bt && q.hit && nearest_on(q.hit, &r, tmin, INFINITY) == bt);
	}
	if (visits)
		*visits += q.visits;

	/* any-hit over the same segment, and over segments ending exactly at
	 * and just after the nearest hit: there is a hit before e <= tmax
	 * exactly when the nearest one is before e */
	double ends[3] = {tmax, bt, bhit ? nextafter(bt, INFINITY) : tmax};
	for (int k = 0; k < 3; k++) {
		bool expect = bt < ends[k];
		Query qa = {r, tmin, NULL, 0};
		double e = ends[k];
		bool got = bvh_traverse(b, r.o, r.d, tmin, &e, visit_any, &qa);
		assert_int_equal(got, expect);
		assert_int_equal(qa.hit != NULL, expect);
		/* the same answer when the last blocker (of any earlier ray: a
		 * stale hint) is tried first, and the hint follows the blocker */
		Query qh = {r, tmin, NULL, 0};
		e = ends[k];
		int before = any_hint;
		got = bvh_traverse_hint(b, r.o, r.d, tmin, &e, visit_any, &qh, &any_hint);
		assert_int_equal(got, expect);
		if (!got)
			assert_int_equal(any_hint, before);
		else
			assert_true(any_hint >= 0);
	}
	return bhit != NULL;
}

/* ---- tests ---------------------------------------------------------------- */

static void random_spheres(World *w, int n)
{
	for (int i = 0; i < n; i++) {
		Vec3 c = v3(rnd_in(-50, 50), rnd_in(-50, 50), rnd_in(-50, 50));
		double r = rnd_in(0.05, 1.5);
		if (i % 5 == 0)
			add_sphere(w, c, v3(r, r * rnd_in(0.2, 3), r * rnd_in(0.2, 3)), rnd_in(0, 360));
		else
			add_sphere(w, c, v3(r, r, r), 0);
	}
}

static Ray random_ray(const World *w)
{
	Ray r;
	r.o = v3(rnd_in(-60, 60), rnd_in(-60, 60), rnd_in(-60, 60));
	double u = rnd();
	if (u < 0.4 && w->n > 0) {
		/* aim at an object so that many rays hit something */
		const Object *o = &w->objs[(int)(rnd() * w->n) % w->n];
		Vec3 target = o->xf ? mat_point(&o->xf->fwd, v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1)))
		                    : v3(0, 0, 0);
		r.d = v3norm(v3sub(target, r.o));
	} else {
		r.d = rnd_dir();
	}
	/* zero direction components, the slab test's NaN trap */
	if (u > 0.85)
		r.d.x = 0;
	if (u > 0.93)
		r.d.z = 0;
	if (r.d.x == 0 && r.d.y == 0 && r.d.z == 0)
		r.d.y = 1;
	return r;
}

static void test_random_spheres_match_brute_force(void **state)
{
	(void)state;
	rng_state = 0x9e3779b97f4a7c15ull;
	World w;
	world_init(&w, 3000);
	random_spheres(&w, 3000);
	Bvh *b = bvh_build(w.ptrs, w.n);
	assert_non_null(b);
	BvhInfo info;
	bvh_info(b, &info);
	assert_int_equal(info.nobjects, 3000);
	assert_int_equal(info.nunbounded, 0);
	assert_true(info.max_depth < 128);
	int hits = 0;
	long visits = 0;
	const int nrays = 100000;
	long before = allocations;
	for (int i = 0; i < nrays; i++) {
		Ray r = random_ray(&w);
		double tmax = i % 4 == 0 ? rnd_in(0, 100) : INFINITY;
		hits += check_ray(&w, b, r, 1e-4, tmax, &visits);
	}
	/* the per-ray path never allocates (the build did, so the wrappers
	 * are live) */
	assert_true(before > 0);
	assert_int_equal(allocations, before);
	/* the comparison means little if hardly anything is hit */
	assert_true(hits > nrays / 4);
	/* and the tree must actually cull: a loop would visit 3000 per ray */
	print_message("%d rays, %d hits, %.1f objects visited per nearest-hit ray, %d nodes, depth %d\n",
	              nrays, hits, (double)visits / nrays, info.nnodes, info.max_depth);
	assert_true(visits < 60L * nrays);
	bvh_free(b);
	world_free(&w);
}

/* The threaded build makes the same tree as the serial one, node for
 * node: same shape and figures, and every ray visits the same objects in
 * the same order. 90k objects, so that subtrees on two levels are large
 * enough to get threads of their own. */
static void test_threaded_build_same_tree(void **state)
{
	(void)state;
	rng_state = 0x2545f4914f6cdd1dull;
	World w;
	world_init(&w, 90000);
	random_spheres(&w, 90000);
	Bvh *b1 = bvh_build(w.ptrs, w.n);
	Bvh *b4 = bvh_build_mt(w.ptrs, w.n, 4);
	assert_non_null(b1);
	assert_non_null(b4);
	BvhInfo i1, i4;
	bvh_info(b1, &i1);
	bvh_info(b4, &i4);
	assert_int_equal(i1.nnodes, i4.nnodes);
	assert_int_equal(i1.nleaves, i4.nleaves);
	assert_int_equal(i1.max_depth, i4.max_depth);
	assert_int_equal(i1.max_leaf, i4.max_leaf);
	assert_true(i1.sah_cost == i4.sah_cost);
	for (int i = 0; i < 20000; i++) {
		Ray r = random_ray(&w);
		Query q1 = {r, 1e-4, NULL, 0}, q4 = {r, 1e-4, NULL, 0};
		double t1 = INFINITY, t4 = INFINITY;
		bvh_traverse(b1, r.o, r.d, 1e-4, &t1, visit_nearest, &q1);
		bvh_traverse(b4, r.o, r.d, 1e-4, &t4, visit_nearest, &q4);
		assert_true(t1 == t4);
		assert_ptr_equal(q1.hit, q4.hit);
		assert_int_equal(q1.visits, q4.visits);
	}
	bvh_free(b1);
	bvh_free(b4);
	world_free(&w);
}

/* Unit cubes on an integer lattice with gaps, hit by axis-parallel rays
 * whose origins lie exactly on face planes (and an ulp either side). */
static void test_axis_rays_on_faces(void **state)
{
	(void)state;
	World w;
	world_init(&w, 600);
	for (int x = 0; x < 8; x++)
		for (int y = 0; y < 8; y++)
			for (int z = 0; z < 8; z++)
				if ((x + 2 * y + 3 * z) % 3 != 0)
					add_box(&w, v3(2 * x, 2 * y, 2 * z), v3(2 * x + 1, 2 * y + 1, 2 * z + 1));
	Bvh *b = bvh_build(w.ptrs, w.n);
	assert_non_null(b);
	rng_state = 12345;
	int hits = 0;
	for (int i = 0; i < 20000; i++) {
		double c[3];
		for (int k = 0; k < 3; k++) {
			c[k] = (double)(int)rnd_in(-1, 17);
			int nudge = (int)(rnd() * 5) - 2;
			for (; nudge > 0; nudge--)
				c[k] = nextafter(c[k], INFINITY);
			for (; nudge < 0; nudge++)
				c[k] = nextafter(c[k], -INFINITY);
			if (rnd() < 0.2)
				c[k] = (double)nextafterf((float)c[k], rnd() < 0.5 ? -INFINITY : INFINITY);
		}
		Vec3 d = v3(0, 0, 0);
		int axis = (int)(rnd() * 3) % 3;
		double sgn = rnd() < 0.5 ? -1.0 : 1.0;
		/* positive and negative zeros in the other components */
		Vec3 zeros = v3(rnd() < 0.5 ? 0.0 : -0.0, rnd() < 0.5 ? 0.0 : -0.0, rnd() < 0.5 ? 0.0 : -0.0);
		d = zeros;
		if (axis == 0)
			d.x = sgn;
		else if (axis == 1)
			d.y = sgn;
		else
			d.z = sgn;
		Ray r = {v3(c[0], c[1], c[2]), d};
		hits += check_ray(&w, b, r, -INFINITY, INFINITY, NULL);
		hits += check_ray(&w, b, r, 0, INFINITY, NULL);
	}
	assert_true(hits > 5000);
	bvh_free(b);
	world_free(&w);
}

/* counts[0]: all visits; then one counter per kind of unbounded object */
static bool visit_count(void *ctx, const Object *o, double *tmax)
{
	(void)tmax;
	int *counts = ctx;
	counts[0]++;
	if (o->ops == &plane_ops)
		counts[1]++;
	else if (o->inverse)
		counts[2]++;
	else if (o->ops == &nobounds_ops)
		counts[3]++;
	else if (o->xf && o->xf->fwd.m[0][0] > 1e10)
		counts[4]++;
	return false;
}

static void test_unbounded_always_visited(void **state)
{
	(void)state;
	World w;
	world_init(&w, 200);
	rng_state = 777;
	random_spheres(&w, 100);
	world_add(&w, &plane_ops);
	Object *inv = add_sphere(&w, v3(0, 0, 0), v3(1, 1, 1), 0);
	inv->inverse = true;
	add_sphere(&w, v3(0, 0, 0), v3(1, 1, 1), 0)->ops = &nobounds_ops;
	add_sphere(&w, v3(0, 0, 0), v3(2e11, 2e11, 2e11), 0);
	random_spheres(&w, 50);
	Bvh *b = bvh_build(w.ptrs, w.n);
	assert_non_null(b);
	BvhInfo info;
	bvh_info(b, &info);
	assert_int_equal(info.nobjects, w.n);
	assert_int_equal(info.nunbounded, 4);

	/* a ray leaving the scene's box: only the four side-list objects */
	int counts[5] = {0};
	double tmax = INFINITY;
	bvh_traverse(b, v3(500, 500, 500), v3(1, 0, 0), 0, &tmax, visit_count, counts);
	assert_int_equal(counts[0], 4);
	for (int k = 1; k < 5; k++)
		assert_int_equal(counts[k], 1);
	/* even an empty segment visits them: they have no box to reject */
	int c2[5] = {0};
	tmax = 0;
	bvh_traverse(b, v3(0, 5, 0), v3(0, 1, 0), 1, &tmax, visit_count, c2);
	assert_int_equal(c2[1], 1);
	assert_int_equal(c2[2], 1);
	for (int i = 0; i < 20000; i++)
		check_ray(&w, b, random_ray(&w), 1e-4, INFINITY, NULL);
	bvh_free(b);
	world_free(&w);
}

static void test_degenerate_scenes(void **state)
{
	(void)state;
	/* no objects, one object */
	Bvh *b = bvh_build(NULL, 0);
	assert_non_null(b);
	double tmax = INFINITY;
	int counts[5] = {0};
	assert_false(bvh_traverse(b, v3(0, 0, 0), v3(0, 0, 1), 0, &tmax, visit_count, counts));
	assert_int_equal(counts[0], 0);
	bvh_free(b);

	World w;
	world_init(&w, 2000);
	add_sphere(&w, v3(0, 0, 5), v3(1, 1, 1), 0);
	b = bvh_build(w.ptrs, w.n);
	rng_state = 99;
	for (int i = 0; i < 2000; i++)
		check_ray(&w, b, random_ray(&w), 1e-4, INFINITY, NULL);
	bvh_free(b);

	/* 1500 coincident spheres: no split separates them */
	for (int i = 0; i < 1499; i++)
		add_sphere(&w, v3(0, 0, 5), v3(1, 1, 1), 0);
	b = bvh_build(w.ptrs, w.n);
	assert_non_null(b);
	for (int i = 0; i < 2000; i++)
		check_ray(&w, b, random_ray(&w), 1e-4, INFINITY, NULL);
	bvh_free(b);
	world_free(&w);

	/* a geometric progression of sizes and positions (a worst case for
	 * SAH depth) still gives a shallow enough tree and right answers */
	world_init(&w, 1200);
	for (int i = 0; i < 1200; i++) {
		double s = pow(1.015, i);
		add_sphere(&w, v3(s, 0.5 * s, 0), v3(0.01 * s, 0.01 * s, 0.01 * s), 0);
	}
	b = bvh_build(w.ptrs, w.n);
	assert_non_null(b);
	BvhInfo info;
	bvh_info(b, &info);
	assert_true(info.max_depth < 128);
	for (int i = 0; i < 20000; i++) {
		const Object *o = &w.objs[(int)(rnd() * w.n) % w.n];
		Vec3 target = mat_point(&o->xf->fwd, v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1)));
		Ray r = {v3(rnd_in(-10, 10), rnd_in(-10, 10), rnd_in(-10, 10)), v3(0, 0, 0)};
		r.d = v3norm(v3sub(target, r.o));
		check_ray(&w, b, r, 1e-4, INFINITY, NULL);
	}
	bvh_free(b);
	world_free(&w);
}

/* Nearest subtrees first, and nothing behind the closest hit: a ray down
 * a row of spheres, from either end, meets the first one and must not
 * visit the rest. */
static void test_near_first_and_culled(void **state)
{
	(void)state;
	World w;
	world_init(&w, 64);
	for (int i = 0; i < 64; i++)
		add_sphere(&w, v3(3 * i, 0, 0), v3(1, 1, 1), 0);
	Bvh *b = bvh_build(w.ptrs, w.n);
	const Ray rays[2] = {{v3(-10, 0.1, 0.2), v3(1, 0, 0)}, {v3(250, -0.1, 0.2), v3(-1, 0, 0)}};
	for (int k = 0; k < 2; k++) {
		Query q = {rays[k], 1e-4, NULL, 0};
		double tmax = INFINITY;
		bvh_traverse(b, rays[k].o, rays[k].d, 1e-4, &tmax, visit_nearest, &q);
		assert_ptr_equal(q.hit, &w.objs[k == 0 ? 0 : 63]);
		assert_true(q.visits <= 2);
	}
	bvh_free(b);
	world_free(&w);
}

/* A shape that reports a hit at t = 1 for every ray whose segment holds
 * it: with it, "visited" is exactly "the BVH let the ray into the box". */
static int probe_isect(const Object *o, const Ray *r, double tmin, double tmax, Isect *out, int max, struct Stats *st)
{
	(void)st;
	(void)r, (void)max;
	if (1.0 > tmin && 1.0 < tmax) {
		out[0] = (Isect){.t = 1.0, .obj = o};
		return 1;
	}
	return 0;
}

static const ShapeOps probe_ops = {.kind = SHAPE_BOX, .intersect = probe_isect, .bounds = box_bounds};

static bool probe_visited(const Bvh *b, Ray r)
{
	Query q = {r, 0, NULL, 0};
	double tmax = INFINITY;
	bvh_traverse(b, r.o, r.d, 0, &tmax, visit_nearest, &q);
	return q.hit != NULL;
}

/* Rays that only touch the stored box. bvh.c stores each object's box one
 * float step outside the object's own box, so the stored faces of the box
 * [1,2]^3 are at nextafterf(1, -inf) and nextafterf(2, +inf). */
static void test_rays_touching_the_box(void **state)
{
	(void)state;
	World w;
	world_init(&w, 1);
	Object *o = add_box(&w, v3(1, 1, 1), v3(2, 2, 2));
	o->ops = &probe_ops;
	Bvh *b = bvh_build(w.ptrs, w.n);
	double lo = nextafterf(1.0f, -INFINITY), hi = nextafterf(2.0f, INFINITY);

	/* in a face plane, parallel to it: 0 * inf in the slab test */
	const double zeros[2] = {0.0, -0.0};
	for (int s = 0; s < 2; s++) {
		assert_true(probe_visited(b, (Ray){v3(lo, 1.5, -4), v3(zeros[s], 0, 1)}));
		assert_true(probe_visited(b, (Ray){v3(hi, 1.5, -4), v3(zeros[s], 0, 1)}));
		assert_true(probe_visited(b, (Ray){v3(1.5, lo, 6), v3(0, zeros[s], -1)}));
		assert_true(probe_visited(b, (Ray){v3(lo, hi, -4), v3(zeros[s], zeros[s], 1)}));
		assert_true(probe_visited(b, (Ray){v3(1.5, -4, lo), v3(0, 1, zeros[s])}));
		assert_true(probe_visited(b, (Ray){v3(-4, 1.5, hi), v3(1, 0, zeros[s])}));
		assert_true(probe_visited(b, (Ray){v3(-4, hi, lo), v3(1, zeros[s], zeros[s])}));
		/* and just outside it */
		assert_false(probe_visited(b, (Ray){v3(nextafter(lo, 0), 1.5, -4), v3(zeros[s], 0, 1)}));
		assert_false(probe_visited(b, (Ray){v3(nextafter(hi, 3), 1.5, -4), v3(zeros[s], 0, 1)}));
	}

	/* Through the edge x = lo, y = hi, diagonally: it enters the x slab
	 * exactly where it leaves the y slab, at t = 1 (the direction is exact
	 * so the ray really touches the edge). Rounding of 1/dir decides a
	 * plain slab test either way; the enlarged far distance must not. */
	rng_state = 4242;
	for (int i = 0; i < 20000; i++) {
		double dx = ldexp(floor(rnd_in(1, 1 << 20)), -20), dy = ldexp(floor(rnd_in(1, 1 << 20)), -20);
		Ray r = {v3(lo - dx, hi + dy, 1.5), v3(dx, -dy, 0)};
		assert_true(r.o.x + r.d.x == lo && r.o.y + r.d.y == hi);
		Ray r2 = {v3(lo - dx, hi - dy, 1.5), v3(dx, dy, 0)};
		/* sanity: this one does enter the x slab at the edge too, from
		 * inside the y slab */
		assert_true(probe_visited(b, r));
		assert_true(probe_visited(b, r2));
	}
	bvh_free(b);
	world_free(&w);
}

static void test_object_bounds(void **state)
{
	(void)state;
	World w;
	world_init(&w, 4);
	/* a unit sphere turned 45 degrees: its box's corners turn too */
	Object *o = add_sphere(&w, v3(10, 0, 0), v3(2, 1, 1), 45);
	Vec3 lo, hi;
	assert_true(bvh_object_bounds(o, &lo, &hi));
	double e = (2 + 1) * sqrt(0.5);
	assert_true(fabs(lo.x - (10 - e)) < 1e-12 && fabs(hi.x - (10 + e)) < 1e-12);
	assert_true(fabs(lo.y + e) < 1e-12 && fabs(hi.y - e) < 1e-12);
	assert_true(fabs(lo.z + 1) < 1e-12 && fabs(hi.z - 1) < 1e-12);
	Object *b = add_box(&w, v3(1, 2, 3), v3(4, 5, 6));
	assert_true(bvh_object_bounds(b, &lo, &hi));
	assert_true(lo.x == 1 && lo.y == 2 && lo.z == 3 && hi.x == 4 && hi.y == 5 && hi.z == 6);
	b->inverse = true;
	assert_false(bvh_object_bounds(b, &lo, &hi));
	assert_false(bvh_object_bounds(world_add(&w, &plane_ops), &lo, &hi));
	world_free(&w);
}

/* The same comparison with snell's own spheres, planes and CSG (sphere.c,
 * plane.c, csg.c through scene.c's object_intersect), so that their bounds
 * hooks and transforms are what the tree is built from. */
typedef struct {
	Ray r;
	double tmin;
	const Object *hit;
} RealQuery;

static double real_nearest(const Object *o, const Ray *r, double tmin, double tmax)
{
	Isect hits[ISECT_MAX];
	int n = object_intersect(o, r, tmin, tmax, hits, ISECT_MAX, NULL);
	double best = INFINITY;
	for (int i = 0; i < n; i++)
		if (hits[i].t < best)
			best = hits[i].t;
	return best;
}

static bool visit_real(void *ctx, const Object *o, double *tmax)
{
	RealQuery *q = ctx;
	double t = real_nearest(o, &q->r, q->tmin, *tmax);
	if (t < *tmax) {
		*tmax = t;
		q->hit = o;
	}
	return false;
}

static void test_snell_shapes_match_brute_force(void **state)
{
	(void)state;
	Scene *sc = scene_new();
	rng_state = 2024;
	for (int i = 0; i < 2000; i++) {
		Vec3 c = v3(rnd_in(-40, 40), rnd_in(-40, 40), rnd_in(-40, 40));
		Object *o = sphere_new(sc, c, rnd_in(0.1, 2));
		if (i % 4 == 0) {
			Transform t;
			xf_scale(&t, v3(rnd_in(0.3, 2), rnd_in(0.3, 2), rnd_in(0.3, 2)));
			object_transform(sc, o, &t);
			xf_rotate(&t, v3(rnd_in(0, 90), rnd_in(0, 90), rnd_in(0, 90)));
			object_transform(sc, o, &t);
		}
		if (i % 50 == 0) {
			/* a union of two spheres, moved as a whole */
			Object *kids[2] = {o, sphere_new(sc, v3add(c, v3(1, 0, 0)), 0.5)};
			o = csg_new(sc, CSG_UNION, kids, 2);
			Transform t;
			xf_translate(&t, v3(0, 3, 0));
			object_transform(sc, o, &t);
		}
		scene_add_object(sc, o);
	}
	scene_add_object(sc, plane_new(sc, v3(0, 1, 0), -45));
	Bvh *b = bvh_build(sc->objects, sc->nobjects);
	assert_non_null(b);
	BvhInfo info;
	bvh_info(b, &info);
	assert_int_equal(info.nunbounded, 1);
	int hits = 0;
	for (int i = 0; i < 30000; i++) {
		Ray r = {v3(rnd_in(-50, 50), rnd_in(-50, 50), rnd_in(-50, 50)), rnd_dir()};
		double bt = INFINITY;
		const Object *bhit = NULL;
		for (int j = 0; j < sc->nobjects; j++) {
			double t = real_nearest(sc->objects[j], &r, 1e-4, bt);
			if (t < bt) {
				bt = t;
				bhit = sc->objects[j];
			}
		}
		RealQuery q = {r, 1e-4, NULL};
		double t = INFINITY;
		bvh_traverse(b, r.o, r.d, 1e-4, &t, visit_real, &q);
		assert_true(t == bt);
		assert_true(q.hit == bhit || real_nearest(q.hit, &r, 1e-4, INFINITY) == bt);
		hits += bhit != NULL;
	}
	assert_true(hits > 10000);
	bvh_free(b);
	scene_free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_object_bounds),
		cmocka_unit_test(test_random_spheres_match_brute_force),
		cmocka_unit_test(test_threaded_build_same_tree),
		cmocka_unit_test(test_axis_rays_on_faces),
		cmocka_unit_test(test_rays_touching_the_box),
		cmocka_unit_test(test_near_first_and_culled),
		cmocka_unit_test(test_unbounded_always_visited),
		cmocka_unit_test(test_degenerate_scenes),
		cmocka_unit_test(test_snell_shapes_match_brute_force),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
