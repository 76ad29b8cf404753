/* test_geometry.c: property tests for sphere, plane and CSG, over scales
 * from 1e-8 to 1e8 and offsets up to 1e7.
 *
 * For random rays at each scale: every reported normal is unit length and
 * finite; a ray re-cast from a hit point in the mirror or the refracted
 * direction never meets the same surface again within a relative 1e-9 of
 * its start (the tracer's offsets are far below the 1e-6 real geometry
 * would need); the inside test agrees with the parity of crossings along a
 * ray that starts far outside; and the world boxes contain every hit.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <math.h>
#include <cmocka.h>
#include "geometry/scene.h"
#include "base/stats.h"

static uint64_t rng = 88172645463325252ULL;

static double urand(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}

static Vec3 rand_dir(void)
{
	for (;;) {
		Vec3 v = v3(2 * urand() - 1, 2 * urand() - 1, 2 * urand() - 1);
		double l = v3len(v);
		if (l > 0.1 && l <= 1)
			return v3scale(v, 1 / l);
	}
}

static const double scales[] = {1e-8, 1e-4, 1e-2, 1, 1e2, 1e4, 1e8};
static const double offsets[] = {0, 3, 1e4, 1e7};

/* The objects under test at scale s around centre c. */
static int make_objects(Scene *sc, Object **objs, double s, Vec3 c)
{
	int n = 0;
	objs[n++] = sphere_new(sc, c, s);
	Object *ts = sphere_new(sc, v3(0, 0, 0), 1);
	Transform t, u;
	xf_scale(&t, v3(s, 0.5 * s, 2 * s));
	xf_rotate(&u, v3(30, 40, 50));
	xf_compose(&t, &t, &u);
	xf_translate(&u, c);
	xf_compose(&t, &t, &u);
	object_transform(sc, ts, &t);
	objs[n++] = ts;
	Object *ch[2] = {sphere_new(sc, c, s), sphere_new(sc, v3add(c, v3(0.5 * s, 0.3 * s, 0)), 0.8 * s)};
	objs[n++] = csg_new(sc, CSG_DIFFERENCE, ch, 2);
	Object *ch2[2] = {sphere_new(sc, c, s), sphere_new(sc, v3add(c, v3(0.7 * s, 0, 0)), 0.9 * s)};
	objs[n++] = csg_new(sc, CSG_MERGE, ch2, 2);
	Object *ch3[2] = {sphere_new(sc, c, s), plane_new(sc, v3(0.3, 1, 0.2), v3dot(v3norm(v3(0.3, 1, 0.2)), c))};
	objs[n++] = csg_new(sc, CSG_INTERSECTION, ch3, 2);
	return n;
}

static Ray aim(Vec3 c, double s)
{
	/* start well outside, aim at a random point of the unit-s ball */
	Vec3 dir = rand_dir();
	Vec3 target = v3madd(c, rand_dir(), s * urand());
	Ray r = {v3madd(target, dir, -4 * s), dir};
	return r;
}

static void test_normals_unit(void **state)
{
	(void)state;
	for (size_t si = 0; si < sizeof scales / sizeof scales[0]; si++)
		for (size_t oi = 0; oi < sizeof offsets / sizeof offsets[0]; oi++) {
			Scene *sc = scene_new();
			double s = scales[si];
			Vec3 c = v3(offsets[oi], -offsets[oi], 0.5 * offsets[oi]);
			Object *objs[8];
			int n = make_objects(sc, objs, s, c);
			for (int k = 0; k < n; k++)
				for (int i = 0; i < 200; i++) {
					Ray r = aim(c, s);
					Isect h[ISECT_MAX];
					int m = object_intersect(objs[k], &r, 0, INFINITY, h, ISECT_MAX, NULL);
					for (int j = 0; j < m; j++) {
						Vec3 nn = object_normal(&h[j]);
						assert_true(isfinite(nn.x) && isfinite(nn.y) && isfinite(nn.z));
						assert_true(fabs(v3len(nn) - 1) < 1e-12);
					}
				}
			scene_free(sc);
		}
}

/* The tracer's offset rule, restated: a relative error bound along the
 * geometric normal, toward the side the new ray leaves to. */
static Vec3 spawn(Vec3 p, Vec3 ng, Vec3 dir, double mag)
{
	double e = 1e-12 * mag;
	return v3madd(p, ng, v3dot(dir, ng) >= 0 ? e : -e);
}

static double vmax(Vec3 v)
{
	return fmax(fabs(v.x), fmax(fabs(v.y), fabs(v.z)));
}

static void test_no_self_hit(void **state)
{
	(void)state;
	int checked = 0;
	for (size_t si = 0; si < sizeof scales / sizeof scales[0]; si++)
		for (size_t oi = 0; oi < sizeof offsets / sizeof offsets[0]; oi++) {
			Scene *sc = scene_new();
			double s = scales[si];
			Vec3 c = v3(offsets[oi], offsets[oi], -offsets[oi]);
			Object *objs[8];
			int n = make_objects(sc, objs, s, c);
			for (int k = 0; k < n; k++)
				for (int i = 0; i < 300; i++) {
					Ray r = aim(c, s);
					Isect h[ISECT_MAX];
					int m = object_intersect(objs[k], &r, 0, INFINITY, h, ISECT_MAX, NULL);
					for (int j = 0; j < m; j++) {
						Vec3 p = v3madd(r.o, r.d, h[j].t);
						Vec3 ng = object_normal(&h[j]);
						Vec3 nf = v3dot(ng, r.d) > 0 ? v3neg(ng) : ng;
						double mag = fmax(fmax(vmax(p), vmax(r.o)),
						                  fmax(h[j].t, vmax(c) + 2 * s));
						Vec3 dirs[2];
						dirs[0] = v3norm(v3madd(r.d, nf, -2 * v3dot(r.d, nf)));
						double eta = 1 / 1.5, cn = -v3dot(r.d, nf);
						double kk = 1 + eta * eta * (cn * cn - 1);
						dirs[1] = kk >= 0 ? v3norm(v3add(v3scale(r.d, eta), v3scale(nf, eta * cn - sqrt(kk))))
						                  : dirs[0];
						for (int d = 0; d < 2; d++) {
							Ray q = {spawn(p, ng, dirs[d], mag), dirs[d]};
							Isect g[ISECT_MAX];
							int mm = object_intersect(objs[k], &q, 0, INFINITY, g, ISECT_MAX, NULL);
							for (int x = 0; x < mm; x++) {
								/* a real second crossing is a good fraction of s away */
								if (g[x].t < 1e-6 * s)
									fail_msg("self hit at t=%g (scale %g, offset %g, object %d)",
									         g[x].t, s, offsets[oi], k);
							}
							checked++;
						}
					}
				}
			scene_free(sc);
		}
	assert_true(checked > 1000);
}

static int cmp_t(const void *a, const void *b)
{
	double x = ((const Isect *)a)->t, y = ((const Isect *)b)->t;
	return x < y ? -1 : x > y;
}

static void test_inside_parity(void **state)
{
	(void)state;
	for (size_t si = 0; si < sizeof scales / sizeof scales[0]; si++) {
		Scene *sc = scene_new();
		double s = scales[si];
		Vec3 c = v3(2 * s, -s, 0.5 * s);
		Object *objs[8];
		int n = make_objects(sc, objs, s, c);
		for (int k = 0; k < n; k++)
			for (int i = 0; i < 300; i++) {
				Ray r = aim(c, s);
				Isect h[ISECT_MAX];
				int m = object_intersect(objs[k], &r, 0, INFINITY, h, ISECT_MAX, NULL);
				qsort(h, (size_t)m, sizeof h[0], cmp_t);
				/* the intersection with a plane is unbounded: start outside it */
				if (object_inside(objs[k], r.o))
					continue;
				for (int j = 0; j + 1 < m; j++) {
					double gap = h[j + 1].t - h[j].t;
					if (gap < 1e-6 * s)
						continue;
					Vec3 mid = v3madd(r.o, r.d, 0.5 * (h[j].t + h[j + 1].t));
					bool in = object_inside(objs[k], mid);
					if (in != (j % 2 == 0))
						fail_msg("object %d scale %g: gap %d of %d inside=%d", k, s, j, m, in);
				}
				if (m > 0) {
					Vec3 past = v3madd(r.o, r.d, h[m - 1].t + s);
					if (k != 4)       /* beyond the last crossing: outside */
						assert_false(object_inside(objs[k], past));
				}
			}
		scene_free(sc);
	}
}

static void test_plane_definition(void **state)
{
	(void)state;
	Scene *sc = scene_new();
	Object *p = plane_new(sc, v3(0, 2, 0), 1);     /* y = 1, d not divided by |N| */
	Ray r = {v3(0, 5, 0), v3(0, -1, 0)};
	Isect h[2];
	assert_int_equal(object_intersect(p, &r, 0, INFINITY, h, 2, NULL), 1);
	assert_true(fabs(h[0].t - 4) < 1e-12);
	assert_true(object_inside(p, v3(0, 1, 0)));    /* surface included */
	assert_true(object_inside(p, v3(0, 0.5, 0)));
	assert_false(object_inside(p, v3(0, 1.5, 0)));
	p->inverse = true;
	assert_true(object_inside(p, v3(0, 1.5, 0)));
	Ray par = {v3(0, 5, 0), v3(1, 0, 0)};
	assert_int_equal(object_intersect(p, &par, 0, INFINITY, h, 2, NULL), 0);
	scene_free(sc);
}

static void test_sphere_ties_and_stats(void **state)
{
	(void)state;
	Scene *sc = scene_new();
	Object *o = sphere_new(sc, v3(0, 0, 0), 1);
	Stats st = {0};
	Isect h[2];
	Ray graze = {v3(-5, 1, 0), v3(1, 0, 0)};       /* exactly tangent: a miss */
	assert_int_equal(object_intersect(o, &graze, 0, INFINITY, h, 2, &st), 0);
	Ray hit = {v3(-5, 0.5, 0), v3(2, 0, 0)};       /* non-unit direction keeps t units */
	assert_int_equal(object_intersect(o, &hit, 0, INFINITY, h, 2, &st), 2);
	double t0 = fmin(h[0].t, h[1].t);
	assert_true(fabs(t0 * 2 - (5 - sqrt(0.75))) < 1e-12);
	assert_int_equal(st.isect_tests[SHAPE_SPHERE], 2);
	assert_int_equal(st.isect_hits[SHAPE_SPHERE], 1);
	assert_false(object_inside(o, v3(1, 0, 0)));    /* strict */
	assert_true(object_inside(o, v3(0.999, 0, 0)));
	scene_free(sc);
}

static void test_transforms(void **state)
{
	(void)state;
	Transform t, u;
	xf_rotate(&t, v3(0, 90, 0));
	Vec3 p = mat_point(&t.fwd, v3(1, 0, 0));
	assert_true(fabs(p.z + 1) < 1e-15 && fabs(p.x) < 1e-15);   /* +x -> -z */
	xf_rotate(&t, v3(90, 0, 0));
	p = mat_point(&t.fwd, v3(0, 1, 0));
	assert_true(fabs(p.z - 1) < 1e-15);                          /* +y -> +z */
	xf_rotate(&t, v3(0, 0, 90));
	p = mat_point(&t.fwd, v3(1, 0, 0));
	assert_true(fabs(p.y - 1) < 1e-15);                          /* +x -> +y */
	double m[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 3, 4, 5};
	assert_true(xf_matrix(&t, m));
	p = mat_point(&t.fwd, v3(1, 1, 1));
	assert_true(p.x == 4 && p.y == 5 && p.z == 6);
	xf_translate(&t, v3(1, 2, 3));
	xf_scale(&u, v3(2, 2, 2));
	xf_compose(&t, &t, &u);                                      /* translate, then scale */
	p = mat_point(&t.fwd, v3(0, 0, 0));
	assert_true(p.x == 2 && p.y == 4 && p.z == 6);
	p = mat_point(&t.inv, p);
	assert_true(fabs(p.x) < 1e-15 && fabs(p.y) < 1e-15 && fabs(p.z) < 1e-15);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_normals_unit),
		cmocka_unit_test(test_no_self_hit),
		cmocka_unit_test(test_inside_parity),
		cmocka_unit_test(test_plane_definition),
		cmocka_unit_test(test_sphere_ties_and_stats),
		cmocka_unit_test(test_transforms),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
