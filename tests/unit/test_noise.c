/* test_noise.c: POV-Ray's noise is pinned to the bit, and the faster forms
 * of it (two points at once, noise and vector noise at once, turbulence
 * taken two octaves at a time) give exactly the one-at-a-time values.
 *
 * (Where the processor has AVX-512F the eight-point form runs, else with
 * AVX2 the four-point form; SNELL_NO_AVX512=1 in the environment makes the
 * same run take the four-point form, SNELL_NO_AVX2=1 the two-point form.)
 *
 * The pins are FNV-1a hashes of the bits of noise (generators 1, 2 and 3),
 * the vector noise and both turbulences at 200,000 pseudo-random points
 * from 1e-2 to 2.5e9 (past the int range, where the lattice index saturates
 * as POV-Ray's does), some on or just beside lattice planes. They were
 * taken from the build whose pictures the oracle scenes compare with
 * POV-Ray's, so a change of any bit anywhere in these fails here first.
 * NaN results hash as one value (their sign is not POV-Ray's to keep).
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>
#include "appearance/noise.h"

static uint64_t rng;

static double urand(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}

static Vec3 point(int i)
{
	double sc = i % 7 == 0 ? 1e6 : i % 7 == 1 ? 0.01 : i % 7 == 2 ? 3000 : i % 7 == 3 ? 2.5e9 : 10;
	Vec3 p = v3((urand() * 2 - 1) * sc, (urand() * 2 - 1) * sc, (urand() * 2 - 1) * sc);
	if (i % 11 == 0)
		p.x = floor(p.x);
	if (i % 13 == 0)
		p.y = -floor(p.y) - 1e-12;
	if (i % 17 == 0)
		p.z = nextafter(floor(p.z), -1e300);
	return p;
}

static void hash(uint64_t *h, double d)
{
	uint64_t b;
	if (isnan(d))
		d = NAN;
	memcpy(&b, &d, 8);
	for (int k = 0; k < 8; k++) {
		*h ^= (b >> (8 * k)) & 0xFF;
		*h *= 1099511628211ULL;
	}
}

static bool same(double a, double b)
{
	return memcmp(&a, &b, 8) == 0 || (isnan(a) && isnan(b));
}

static bool same3(Vec3 a, Vec3 b)
{
	return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}

enum { N = 200000 };

/* the hashes the tables and formulas of the oracle-checked build give */
#define PIN_GEN1 0x1bdd09e1ad6c1e0bULL
#define PIN_GEN2 0x9734f64bbad66169ULL
#define PIN_GEN3 0x6b7f9c9637d4eee8ULL
#define PIN_VEC 0x2ba86ca474332000ULL
#define PIN_TURB 0x6b52e2d23c1de36cULL

static void test_pinned(void **state)
{
	(void)state;
	noise_init();
	uint64_t hs[4] = {14695981039346656037ULL, 14695981039346656037ULL,
	                  14695981039346656037ULL, 14695981039346656037ULL};
	uint64_t hv = hs[0], ht = hs[0];
	rng = 88172645463325252ULL;
	for (int i = 0; i < N; i++) {
		Vec3 p = point(i);
		for (int g = 1; g <= 3; g++)
			hash(&hs[g], noise(p, g));
		Vec3 v = noise_vec(p);
		hash(&hv, v.x);
		hash(&hv, v.y);
		hash(&hv, v.z);
		if (i % 8 == 0) {
			for (int g = 1; g <= 3; g++)
				hash(&ht, noise_turb(p, 6, 0.5, 2.0, g));
			Vec3 t = noise_turb_vec(p, 4, 0.6, 2.1);
			hash(&ht, t.x);
			hash(&ht, t.y);
			hash(&ht, t.z);
		}
	}
	print_message("noise pins: %016llx %016llx %016llx vec %016llx turb %016llx\n",
	              (unsigned long long)hs[1], (unsigned long long)hs[2],
	              (unsigned long long)hs[3], (unsigned long long)hv, (unsigned long long)ht);
	assert_true(hs[1] == PIN_GEN1);
	assert_true(hs[2] == PIN_GEN2);
	assert_true(hs[3] == PIN_GEN3);
	assert_true(hv == PIN_VEC);
	assert_true(ht == PIN_TURB);
}

/* the paired and combined forms against the single calls */
static void test_paired(void **state)
{
	(void)state;
	noise_init();
	static const double special[] = {0, -0.0, 1e300, -1e300, INFINITY, -INFINITY, NAN,
	                                 2147483647.5, -2147483648.5, 1e-320, -1e-320, 0.5};
	rng = 12345;
	for (int i = 0; i < N; i++) {
		Vec3 p = point(i), q = point(i + 3);
		if (i < 12 * 12 * 12) {
			p = v3(special[i % 12], special[i / 12 % 12], special[i / 144]);
			q = v3(special[i / 144], special[i % 12], 0.25);
		}
		for (int g = 1; g <= 3; g++) {
			double two[2];
			noise2(p, q, g, two);
			assert_true(same(two[0], noise(p, g)));
			assert_true(same(two[1], noise(q, g)));
			double v;
			Vec3 d;
			noise_and_vec(p, g, &v, &d);
			assert_true(same(v, noise(p, g)));
			assert_true(same3(d, noise_vec(p)));
		}
		if (i % 4 == 0) {
			/* runs of 1 to 12 points: every split into eights, fours,
			 * twos, ones */
			Vec3 pts[12] = {p, q, point(i + 5), v3(p.z, q.x, p.y), v3(q.y, p.x, q.z),
			                v3(-p.x, -p.y, -p.z), v3(q.x * 0.5, q.y * 2, p.z),
			                v3(q.z, -p.x, q.y * 4), v3(p.y * 8, q.z, -q.x), point(i + 7),
			                v3(-q.z, p.z * 0.25, p.x), v3(q.x * 16, -p.y, q.z * 0.5)};
			int n = 1 + i / 4 % 12;
			for (int g = 1; g <= 3; g++) {
				double many[12];
				noise_many(pts, n, g, many);
				for (int k = 0; k < n; k++)
					assert_true(same(many[k], noise(pts[k], g)));
			}
			Vec3 vmany[12];
			noise_vec_many(pts, n, vmany);
			for (int k = 0; k < n; k++)
				assert_true(same3(vmany[k], noise_vec(pts[k])));
		}
		Vec3 vv[2];
		noise_vec2(p, q, vv);
		assert_true(same3(vv[0], noise_vec(p)));
		assert_true(same3(vv[1], noise_vec(q)));
	}
}

/* turbulence two octaves at a time against the octave loop written out */
static void test_turbulence(void **state)
{
	(void)state;
	noise_init();
	rng = 999;
	for (int i = 0; i < N / 10; i++) {
		Vec3 p = point(i);
		int octaves = 1 + i % 12;
		double omega = 0.3 + 0.1 * (i % 5), lambda = 1.5 + 0.25 * (i % 4);
		for (int g = 1; g <= 3; g++) {
			double n = noise(p, g);
			double value = g > 1 ? 2.0 * n - 0.5 : n;
			if (g > 1)
				value = value < 0 ? 0 : value > 1 ? 1 : value;
			double l = lambda, o = omega;
			for (int k = 2; k <= octaves; k++) {
				n = noise(v3scale(p, l), g);
				value += o * (g > 1 ? 2.0 * n - 0.5 : n);
				l *= lambda;
				o *= omega;
			}
			assert_true(same(value, noise_turb(p, octaves, omega, lambda, g)));
		}
		Vec3 r = noise_vec(p);
		double l = lambda, o = omega;
		for (int k = 2; k <= octaves; k++) {
			Vec3 v = noise_vec(v3scale(p, l));
			r = v3(r.x + o * v.x, r.y + o * v.y, r.z + o * v.z);
			l *= lambda;
			o *= omega;
		}
		assert_true(same3(r, noise_turb_vec(p, octaves, omega, lambda)));
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_pinned),
		cmocka_unit_test(test_paired),
		cmocka_unit_test(test_turbulence),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
