/* bvh.h: the bounding volume hierarchy over a scene's top-level objects.
 *
 * bvh_build() puts every object with a finite world-space box into one flat
 * tree (binned surface area heuristic, 64-byte node pairs); objects without one
 * (planes, inverted shapes, unbounded CSG, boxes beyond +-1e10) go into a
 * side list that every traversal visits first. The tree knows nothing of
 * shapes: bvh_traverse() only calls back with the objects whose boxes the
 * ray segment enters, nearest subtree first, and the caller intersects them.
 * Traversal never allocates and never writes to the Bvh, so one Bvh serves
 * all render threads.
 *
 * How trace.c uses it (one Bvh in the Tracer, built in tracer_new from
 * scene->objects, freed in tracer_free):
 *
 *   Nearest hit. The context holds the ray, tmin, the Stats and the best
 *   Isect so far; the visitor calls object_intersect(o, &ray, tmin, *tmax,
 *   hits, ISECT_MAX, st) (scene.c: local space, CSG, counters), and for the
 *   nearest crossing t < *tmax records it and sets *tmax = t. It returns
 *   false (keep going). Start with
 *   *tmax = INFINITY (or the caller's far limit). Objects the ray type
 *   ignores (no_image for camera rays, no_reflection for mirror rays) are
 *   skipped in the visitor.
 *
 *       double tmax = INFINITY;
 *       bvh_traverse(tr->bvh, ray.o, ray.d, tmin, &tmax, visit_nearest, &ctx);
 *
 *   Shadow rays. Set *tmax to the distance to the light (less the relative
 *   margin the tracer uses); the visitor returns true as soon as an opaque
 *   blocker is found, which stops the traversal at once (bvh_traverse then
 *   returns true). For POV-Ray's transparent-blocker rule the visitor
 *   instead records the nearest blocker, lowers *tmax and returns false;
 *   the tracer then continues from that blocker with a new traversal.
 *
 * t is measured in units of `dir`, which need not be normalised (world
 * rays are unit length in snell). The visitor may be called for an object
 * whose box is only touched, or after *tmax has dropped below the box; it
 * must do its own exact test. The visitor must not change anything but
 * *tmax and its own context.
 */
#ifndef SNELL_BVH_H
#define SNELL_BVH_H

#include <stdbool.h>
#include "geometry/scene.h"

typedef struct Bvh Bvh;

/* Returns true to stop the traversal (any-hit found). */
typedef bool (*BvhVisit)(void *ctx, const Object *o, double *tmax);

/* Copies the n object pointers; the objects themselves must outlive the
 * Bvh. Returns NULL only when out of memory. n may be 0. */
Bvh *bvh_build(Object *const *objs, int n);
/* The same tree, built with up to `threads` threads (large subtrees are
 * built side by side). */
Bvh *bvh_build_mt(Object *const *objs, int n, int threads);
void bvh_free(Bvh *b);

/* Visit every unbounded object, then every object whose box the segment
 * [tmin, *tmax] enters, near subtrees first. Returns true if a visit
 * returned true. */
bool bvh_traverse(const Bvh *b, Vec3 org, Vec3 dir, double tmin, double *tmax,
                  BvhVisit visit, void *ctx);

/* bvh_traverse for any-hit queries that tend to stop at the same object
 * (shadow rays toward one light): *hint, when hint is not NULL and *hint
 * >= 0, names an object to visit first (under the box test the traversal
 * would give it); when a visit stops the traversal, *hint is set to that
 * object. Start with *hint = -1. The answer is the same as bvh_traverse's;
 * the hinted object may be visited twice when it finds nothing. */
bool bvh_traverse_hint(const Bvh *b, Vec3 org, Vec3 dir, double tmin, double *tmax,
                       BvhVisit visit, void *ctx, int *hint);

/* World-space box of o: its local box (ShapeOps.bounds) through o->xf, all
 * eight corners (a CSG's box is taken as already in world space, as
 * object_intersect ignores a CSG's xf). False if the object has no finite
 * box (no bounds hook, bounds says unbounded, an inverted shape, or a
 * non-finite result). */
bool bvh_object_bounds(const Object *o, Vec3 *lo, Vec3 *hi);
/* bvh_object_bounds as POV-Ray's min_extent and max_extent see it: a
 * transformed shape's own box is kept in single precision first. */
bool bvh_object_extent(const Object *o, Vec3 *lo, Vec3 *hi);

/* What the build made, for --stats and the benchmark. */
typedef struct BvhInfo {
	int nobjects;                  /* all objects given to bvh_build */
	int nunbounded;                /* of which in the side list */
	int nnodes, nleaves, max_depth, max_leaf;
	double sah_cost;               /* expected cost per ray, in box tests */
} BvhInfo;
void bvh_info(const Bvh *b, BvhInfo *info);

#endif
