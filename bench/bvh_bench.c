/* bvh_bench.c: the BVH alone, without parser or shading.
 *
 * For each N given on the command line it fills the cube [0, side]^3 with N
 * unit-diameter spheres at random (side grows with the cube root of N, so
 * the density stays the same), builds the tree, and casts R rays across
 * the cube through a nearest-hit visitor like the tracer's. It prints the
 * build time, the tree's shape, and the time and number of objects
 * visited per ray: the traversal should grow with log N, not with N.
 * bench/run.sh compiles it against src/libsnell.a (--only bvh).
 *
 * usage: bvh_bench [-r RAYS] N...
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "geometry/bvh.h"

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static uint64_t rng = 88172645463325252ull;

static double rnd(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) * (1.0 / 9007199254740992.0);
}

typedef struct {
	Ray r;
	const Object *hit;
	long visits;
} Query;

static bool visit(void *ctx, const Object *o, double *tmax)
{
	Query *q = ctx;
	Isect h[ISECT_MAX];
	q->visits++;
	int n = object_intersect(o, &q->r, 1e-4, *tmax, h, ISECT_MAX, NULL);
	for (int i = 0; i < n; i++)
		if (h[i].t < *tmax) {
			*tmax = h[i].t;
			q->hit = o;
		}
	return false;
}

int main(int argc, char **argv)
{
	int nrays = 1000000;
	int first = 1;
	if (argc > 2 && strcmp(argv[1], "-r") == 0) {
		nrays = atoi(argv[2]);
		first = 3;
	}
	if (first >= argc || nrays <= 0) {
		fprintf(stderr, "usage: bvh_bench [-r RAYS] N...\n");
		return 2;
	}
	/* CPU seconds beside wall seconds: on a busy machine they differ */
	printf("%9s %9s %9s %9s %9s %6s %9s %11s %9s %9s\n", "N", "build s", "build cpu", "nodes", "leaves", "depth",
	       "SAH cost", "ns/ray", "visits", "hit %");
	for (int a = first; a < argc; a++) {
		int n = atoi(argv[a]);
		if (n <= 0)
			continue;
		Scene *s = scene_new();
		double side = cbrt((double)n) * 2.0;
		for (int i = 0; i < n; i++)
			scene_add_object(s, sphere_new(s, v3(rnd() * side, rnd() * side, rnd() * side), 0.5));
		double t0 = now_s();
		clock_t c0 = clock();
		Bvh *b = bvh_build(s->objects, s->nobjects);
		double t1 = now_s();
		double cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
		if (!b) {
			fprintf(stderr, "bvh_bench: out of memory at N=%d\n", n);
			return 1;
		}
		BvhInfo info;
		bvh_info(b, &info);
		long visits = 0, hits = 0;
		double t2 = now_s();
		for (int i = 0; i < nrays; i++) {
			/* from the -x side, across the cube */
			Query q = {{v3(-1, side * rnd(), side * rnd()), v3norm(v3(1, rnd() - 0.5, rnd() - 0.5))}, NULL, 0};
			double tmax = INFINITY;
			bvh_traverse(b, q.r.o, q.r.d, 1e-4, &tmax, visit, &q);
			visits += q.visits;
			hits += q.hit != NULL;
		}
		double t3 = now_s();
		printf("%9d %9.3f %9.3f %9d %9d %6d %9.1f %11.0f %9.2f %9.1f\n", n, t1 - t0, cpu, info.nnodes, info.nleaves,
		       info.max_depth, info.sah_cost, (t3 - t2) / nrays * 1e9, (double)visits / nrays,
		       100.0 * hits / nrays);
		bvh_free(b);
		scene_free(s);
	}
	return 0;
}
