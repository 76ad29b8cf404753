/* noise.c: POV-Ray 3.7's noise, value for value.
 *
 * Two noises live here, because POV-Ray has two. Generators 1 and 2 (the
 * default) are Robert Skinner's variant of Perlin's noise: the lattice
 * point is hashed through a 4096-entry shuffled table into a table of 267
 * random numbers, four consecutive of which make a constant plus a linear
 * gradient for that corner; the eight corners are blended with the cubic
 * s-curve. The two generators only rescale the sum differently. Generator
 * 3 is Perlin's "improved" lattice of unit gradients over a 2048-entry
 * permutation. The vector noise (for turbulence and wood) always uses the
 * first form, taking three gradients per corner.
 *
 * The tables are built from the same 32-bit linear congruential sequence
 * POV-Ray seeds (x' = 1812433253 x + 12345, bits 16..30), so that noise at a
 * point is exactly POV-Ray's, down to the rounding of each operation: the
 * arithmetic below is done in the same order on purpose. Noise is a pure
 * function of the point.
 */
#include <math.h>
#include <stdlib.h>
#include <limits.h>
#include <stdint.h>
#include <pthread.h>
#include "appearance/noise.h"

#define EPS 1e-10
#define PI 3.1415926535897932384626
#define LATTICE_MIN (-10000)

unsigned short noise_hash[8192];

/* Robert Skinner's random table; entry 2i+1 is made half of entry 2i. */
static double rtab[267 * 2];
static const double rtab_values[267] = {
#include "appearance/noise_rtable.inc"
};

/* the generator-3 lattice */
enum { NSOLID = 2048 };
static int sperm[2 * (NSOLID + 1)];
static Vec3 sgrad[2 * (NSOLID + 1)];

static unsigned lcg(unsigned *s)
{
	*s = *s * 1812433253u + 12345u;
	return (*s >> 16) & 0x7FFF;
}

static void build_tables(void)
{
	unsigned s = 0;
	for (int i = 0; i < 4096; i++)
		noise_hash[i] = (unsigned short)i;
	for (int i = 4095; i >= 0; i--) {
		int j = (int)(lcg(&s) % 4096);
		unsigned short t = noise_hash[i];
		noise_hash[i] = noise_hash[j];
		noise_hash[j] = t;
	}
	for (int i = 0; i < 4096; i++)
		noise_hash[4096 + i] = noise_hash[i];

	for (int i = 0; i < 267; i++) {
		rtab[2 * i] = rtab_values[i];
		rtab[2 * i + 1] = rtab_values[i] * 0.5;
	}

	s = 1;
	for (int i = 0; i < NSOLID; i++) {
		double v[3], ss;
		do {
			for (int k = 0; k < 3; k++)
				v[k] = (double)((int)(lcg(&s) % (NSOLID << 1)) - NSOLID) / (double)NSOLID;
			ss = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
		} while (ss > 1.0 || ss < 1.0e-5);
		ss = 1.0 / sqrt(ss);
		sgrad[i] = v3(v[0] * ss, v[1] * ss, v[2] * ss);
	}
	for (int i = 0; i < NSOLID; i++)
		sperm[i] = i;
	for (int i = NSOLID; i > 0; i -= 2) {
		int k = sperm[i];
		int j = (int)(lcg(&s) % NSOLID);
		sperm[i] = sperm[j];
		sperm[j] = k;
	}
	for (int i = 0; i < NSOLID + 2; i++) {
		sperm[NSOLID + i] = sperm[i];
		sgrad[NSOLID + i] = sgrad[i];
	}
}

/* The 32768 uniform numbers in [0,1) of POV-Ray's pattern random sequence:
 * the Mersenne Twister MT19937 with its standard seed 5489, each 32-bit
 * output divided by 2^32. */
static double rand_values[32768];

static void build_rand(void)
{
	uint32_t mt[624];
	mt[0] = 5489u;
	for (int i = 1; i < 624; i++)
		mt[i] = 1812433253u * (mt[i - 1] ^ (mt[i - 1] >> 30)) + (uint32_t)i;
	int k = 624;
	for (int n = 0; n < 32768; n++) {
		if (k >= 624) {
			for (int i = 0; i < 624; i++) {
				uint32_t y = (mt[i] & 0x80000000u) | (mt[(i + 1) % 624] & 0x7fffffffu);
				mt[i] = mt[(i + 397) % 624] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
			}
			k = 0;
		}
		uint32_t y = mt[k++];
		y ^= y >> 11;
		y ^= (y << 7) & 0x9d2c5680u;
		y ^= (y << 15) & 0xefc60000u;
		y ^= y >> 18;
		rand_values[n] = (double)y / 4294967296.0;
	}
}

double noise_rand(size_t seed)
{
	return rand_values[seed % 32768];
}

static void build_all(void)
{
	build_tables();
	build_rand();
}

void noise_init(void)
{
	static pthread_once_t once = PTHREAD_ONCE_INIT;
	pthread_once(&once, build_all);
}

/* (int)a as x86 converts it: out of range gives INT_MIN (C leaves it
 * undefined, so it is spelled out). */
static int to_int(double a)
{
	if (!(a > (double)INT_MIN - 1.0 && a < (double)INT_MAX + 1.0))
		return INT_MIN;
	return (int)a;
}

/* The lattice cell of one coordinate: its hashed index and the offset. */
static int cell(double x, double *frac)
{
	int t = x >= 0 ? to_int(x) : to_int(x - (1 - EPS));
	*frac = x - t;
	return (int)(((unsigned)t - (unsigned)LATTICE_MIN) & 0xFFF);
}

static double scurve(double a)
{
	return a * a * (3.0 - 2.0 * a);
}

static const double *rt(int hash, int iz)
{
	return &rtab[(noise_hash[hash ^ iz] & 0xFF) * 2];
}

static double corner(const double *m, double s, double x, double y, double z)
{
	return s * (m[1] + m[2] * x + m[4] * y + m[6] * z);
}

static double solid_noise(Vec3 p);

double noise(Vec3 p, int generator)
{
	if (generator == 3) {
		double sum = 0.5 * (1.59 * solid_noise(p) + 0.985);
		return sum < 0 ? 0 : sum > 1 ? 1 : sum;
	}
	double x0, y0, z0;
	int ix = cell(p.x, &x0), iy = cell(p.y, &y0), iz = cell(p.z, &z0);
	double x1 = x0 - 1, y1 = y0 - 1, z1 = z0 - 1;
	double sx = scurve(x0), sy = scurve(y0), sz = scurve(z0);
	double tx = 1 - sx, ty = 1 - sy, tz = 1 - sz;
	double txty = tx * ty, sxty = sx * ty, txsy = tx * sy, sxsy = sx * sy;
	int h00 = noise_hash[noise_hash[ix] ^ iy];
	int h10 = noise_hash[noise_hash[ix + 1] ^ iy];
	int h01 = noise_hash[noise_hash[ix] ^ (iy + 1)];
	int h11 = noise_hash[noise_hash[ix + 1] ^ (iy + 1)];
	double sum = corner(rt(h00, iz), txty * tz, x0, y0, z0);
	sum += corner(rt(h10, iz), sxty * tz, x1, y0, z0);
	sum += corner(rt(h01, iz), txsy * tz, x0, y1, z0);
	sum += corner(rt(h11, iz), sxsy * tz, x1, y1, z0);
	sum += corner(rt(h00, iz + 1), txty * sz, x0, y0, z1);
	sum += corner(rt(h10, iz + 1), sxty * sz, x1, y0, z1);
	sum += corner(rt(h01, iz + 1), txsy * sz, x0, y1, z1);
	sum += corner(rt(h11, iz + 1), sxsy * sz, x1, y1, z1);
	if (generator == 2) {
		sum += 1.05242;
		sum *= 0.48985582;
	} else {
		sum = sum + 0.5;
	}
	return sum < 0 ? 0 : sum > 1 ? 1 : sum;
}

/* One corner's three gradients, added into r in POV-Ray's corner order. */
static void dcorner(Vec3 *r, const double *m, double s, double x, double y, double z)
{
	r->x += corner(m, s, x, y, z);
	r->y += corner(m + 8, s, x, y, z);
	r->z += corner(m + 16, s, x, y, z);
}

Vec3 noise_vec(Vec3 p)
{
	double x0, y0, z0;
	int ix = cell(p.x, &x0), iy = cell(p.y, &y0), iz = cell(p.z, &z0);
	double x1 = x0 - 1, y1 = y0 - 1, z1 = z0 - 1;
	double sx = scurve(x0), sy = scurve(y0), sz = scurve(z0);
	double tx = 1 - sx, ty = 1 - sy, tz = 1 - sz;
	double txty = tx * ty, sxty = sx * ty, txsy = tx * sy, sxsy = sx * sy;
	int h00 = noise_hash[noise_hash[ix] ^ iy];
	int h10 = noise_hash[noise_hash[ix + 1] ^ iy];
	int h01 = noise_hash[noise_hash[ix] ^ (iy + 1)];
	int h11 = noise_hash[noise_hash[ix + 1] ^ (iy + 1)];
	/* the first corner assigns, the rest add: 0 + a == a exactly */
	Vec3 r = {0, 0, 0};
	const double *m = rt(h00, iz);
	double s = txty * tz;
	r.x = corner(m, s, x0, y0, z0);
	r.y = corner(m + 8, s, x0, y0, z0);
	r.z = corner(m + 16, s, x0, y0, z0);
	/* POV-Ray visits the remaining corners in this order */
	dcorner(&r, rt(h10, iz), sxty * tz, x1, y0, z0);
	dcorner(&r, rt(h11, iz), sxsy * tz, x1, y1, z0);
	dcorner(&r, rt(h01, iz), txsy * tz, x0, y1, z0);
	dcorner(&r, rt(h01, iz + 1), txsy * sz, x0, y1, z1);
	dcorner(&r, rt(h11, iz + 1), sxsy * sz, x1, y1, z1);
	dcorner(&r, rt(h10, iz + 1), sxty * sz, x1, y0, z1);
	dcorner(&r, rt(h00, iz + 1), txty * sz, x0, y0, z1);
	return r;
}

static void solid_setup(double c, int *b0, int *b1, double *r0, double *r1)
{
	double t = c + 10000000.023157213;
	int it = to_int(floor(t));
	*b0 = it & (NSOLID - 1);
	*b1 = (*b0 + 1) & (NSOLID - 1);
	*r0 = t - it;
	*r1 = *r0 - 1.0;
}

static double lerp(double t, double a, double b)
{
	return a + t * (b - a);
}

static double at(int i, double x, double y, double z)
{
	return x * sgrad[i].x + y * sgrad[i].y + z * sgrad[i].z;
}

static double solid_noise(Vec3 p)
{
	int bx0, bx1, by0, by1, bz0, bz1;
	double rx0, rx1, ry0, ry1, rz0, rz1;
	solid_setup(p.x, &bx0, &bx1, &rx0, &rx1);
	solid_setup(p.y, &by0, &by1, &ry0, &ry1);
	solid_setup(p.z, &bz0, &bz1, &rz0, &rz1);
	int i = sperm[bx0], j = sperm[bx1];
	int b00 = sperm[i + by0], b10 = sperm[j + by0];
	int b01 = sperm[i + by1], b11 = sperm[j + by1];
	double sx = scurve(rx0), sy = scurve(ry0), sz = scurve(rz0);
	double a = lerp(sx, at(b00 + bz0, rx0, ry0, rz0), at(b10 + bz0, rx1, ry0, rz0));
	double b = lerp(sx, at(b01 + bz0, rx0, ry1, rz0), at(b11 + bz0, rx1, ry1, rz0));
	double c = lerp(sy, a, b);
	a = lerp(sx, at(b00 + bz1, rx0, ry0, rz1), at(b10 + bz1, rx1, ry0, rz1));
	b = lerp(sx, at(b01 + bz1, rx0, ry1, rz1), at(b11 + bz1, rx1, ry1, rz1));
	double d = lerp(sy, a, b);
	return lerp(sz, c, d);
}

/* generators 2 and 3 stretch each octave by 2 around 0.25 */
static double octave(Vec3 p, int generator)
{
	return generator > 1 ? 2.0 * noise(p, generator) - 0.5 : noise(p, generator);
}

double noise_turb(Vec3 p, int octaves, double omega, double lambda, int generator)
{
	double value = octave(p, generator);
	if (generator > 1)
		value = value < 0 ? 0 : value > 1 ? 1 : value;
	double l = lambda, o = omega;
	for (int i = 2; i <= octaves; i++) {
		value += o * octave(v3scale(p, l), generator);
		if (i < octaves) {
			l *= lambda;
			o *= omega;
		}
	}
	return value;
}

Vec3 noise_turb_vec(Vec3 p, int octaves, double omega, double lambda)
{
	Vec3 r = noise_vec(p);
	double l = lambda, o = omega;
	for (int i = 2; i <= octaves; i++) {
		Vec3 v = noise_vec(v3scale(p, l));
		r.x += o * v.x;
		r.y += o * v.y;
		r.z += o * v.z;
		if (i < octaves) {
			l *= lambda;
			o *= omega;
		}
	}
	return r;
}

double noise_cycloidal(double v)
{
	if (v >= 0.0)
		return sin(((v - floor(v)) * 50000.0) / 50000.0 * (2 * PI));
	return 0.0 - sin(((0.0 - (v + floor(0.0 - v))) * 50000.0) / 50000.0 * (2 * PI));
}

double noise_triangle(double v)
{
	double off = v >= 0.0 ? v - floor(v) : v + 1.0 + floor(fabs(v));
	return off >= 0.5 ? 2.0 * (1.0 - off) : 2.0 * off;
}
