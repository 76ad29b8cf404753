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
#include <string.h>
#include <pthread.h>
#include "appearance/noise.h"
/* the per-hit functions are marked hot: the compiler keeps them together
 * (.text.hot), which saves instruction-cache misses in a textured scene */
#if defined(__GNUC__)
#define HOT __attribute__((hot))
#else
#define HOT
#endif
#if defined(__SSE2__) && !defined(SNELL_NO_SIMD)
#include <emmintrin.h>
#endif
/* Four points at once where the processor has AVX2 (chosen at run time;
 * the build itself assumes only SSE2). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(SNELL_NO_SIMD)
#include <immintrin.h>
#define NOISE_AVX2 1
static int have_avx2;
/* Only "avx2" is enabled for these functions, not "fma": the compiler
 * cannot fuse a multiply and an add, so each lane still rounds as the
 * scalar code does. */
#define AVX2 __attribute__((target("avx2")))
/* Eight points at once where it has AVX-512F. avx512f lets the compiler
 * fuse a multiply and an add written as operators, so these functions
 * write them as the rounding intrinsics (the current rounding mode: a
 * plain vmulpd/vaddpd), which it never fuses: each lane still rounds as
 * the scalar code does. */
#define NOISE_AVX512 1
static int have_avx512;
#define AVX512 __attribute__((target("avx2,avx512f")))
#define M8(a, b) _mm512_mul_round_pd(a, b, _MM_FROUND_CUR_DIRECTION)
#define A8(a, b) _mm512_add_round_pd(a, b, _MM_FROUND_CUR_DIRECTION)
#define S8(a, b) _mm512_sub_round_pd(a, b, _MM_FROUND_CUR_DIRECTION)
#endif

#define EPS 1e-10
#define PI 3.1415926535897932384626
#define LATTICE_MIN (-10000)

unsigned short noise_hash[8192];

/* Robert Skinner's table of 267 random numbers. POV-Ray stores it with
 * each entry followed by half of itself and reads a corner's constant and
 * gradient at 2k+1, 2k+2, 2k+4 and 2k+6: that is half of entry k and
 * entries k+1, k+2 and k+3, kept here side by side (grad[k]). The vector
 * noise reads rows k, k+4 and k+8, kept as one entry per k (vgrad(k)). */
static const double rtab_values[267] = {
#include "appearance/noise_rtable.inc"
};

typedef struct {
	double c, gx, gy, gz;
} Grad;

/* one vector-noise corner: c, gx, gy and gz of the rows k, k+4, k+8 (the
 * lanes x, y, z), 12 doubles; a 4-wide load of any of the four reads the
 * next one's first lane too, unused (the table ends with a spare) */
typedef double VGrad;
#define VG_C 0
#define VG_GX 3
#define VG_GY 6
#define VG_GZ 9

static _Alignas(32) Grad grad[264];   /* 256 + 8: the vector noise also reads rows k+4, k+8 */
static _Alignas(32) double vgrad_tab[256 * 12 + 1];
#define vgrad(k) (&vgrad_tab[12 * (k)])

/* the gradient a hashed corner gets: the hash's low byte (read from
 * noise_hash itself: a table of its own would only add to the data the
 * noise keeps in the first-level cache) */
static inline int hash8(int i)
{
	return noise_hash[i] & 0xFF;
}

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

	for (int k = 0; k < 264; k++) {
		const double *v = &rtab_values[k];
		grad[k] = (Grad){v[0] * 0.5, v[1], v[2], v[3]};
	}
	for (int k = 0; k < 256; k++) {
		const double *v = &rtab_values[k];
		for (int j = 0; j < 3; j++) {
			vgrad(k)[VG_C + j] = v[4 * j] * 0.5;
			vgrad(k)[VG_GX + j] = v[4 * j + 1];
			vgrad(k)[VG_GY + j] = v[4 * j + 2];
			vgrad(k)[VG_GZ + j] = v[4 * j + 3];
		}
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
#ifdef NOISE_AVX2
	__builtin_cpu_init();
	have_avx2 = __builtin_cpu_supports("avx2") && !getenv("SNELL_NO_AVX2");
	/* SNELL_NO_AVX512=1 keeps the four-lane forms (the same values) */
	have_avx512 = have_avx2 && __builtin_cpu_supports("avx512f") && !getenv("SNELL_NO_AVX512");
#endif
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

/* The lattice cell of one coordinate: its hashed index and the offset.
 * POV-Ray truncates x, or x - (1 - EPS) below 0, to an int. */
static inline int cell(double x, double *frac)
{
	double a = x >= 0 ? x : x - (1 - EPS);
#if defined(__SSE2__) && !defined(SNELL_NO_SIMD)
	/* cvttsd2si gives INT_MIN out of range and for NaN: to_int exactly,
	 * without its two compares */
	int t = _mm_cvttsd_si32(_mm_set_sd(a));
#else
	int t = to_int(a);
#endif
	*frac = x - t;
	return (int)(((unsigned)t - (unsigned)LATTICE_MIN) & 0xFFF);
}

static inline double scurve(double a)
{
	return a * a * (3.0 - 2.0 * a);
}

/* One lattice corner's value: s (c + gx x + gy y + gz z), in POV-Ray's
 * order of operations. */
static inline double corner(const Grad *g, double s, double x, double y, double z)
{
	return s * (g->c + g->gx * x + g->gy * y + g->gz * z);
}

/* the gradient of corner (hash, iz) */
static inline const Grad *grad_at(int hash, int iz)
{
	return &grad[hash8(hash ^ iz)];
}

/* The set-up every lattice evaluation shares: the offsets within the cell,
 * the blending weights and the hashes of the cell's four x-y columns. */
typedef struct {
	double x0, y0, z0, x1, y1, z1, sz, tz;
	double txty, sxty, txsy, sxsy;
	int iz, h00, h10, h01, h11;
} Lattice;

static inline void lattice(Vec3 p, Lattice *l)
{
	int ix = cell(p.x, &l->x0), iy = cell(p.y, &l->y0);
	l->iz = cell(p.z, &l->z0);
	l->x1 = l->x0 - 1;
	l->y1 = l->y0 - 1;
	l->z1 = l->z0 - 1;
	double sx = scurve(l->x0), sy = scurve(l->y0);
	l->sz = scurve(l->z0);
	double tx = 1 - sx, ty = 1 - sy;
	l->tz = 1 - l->sz;
	l->txty = tx * ty;
	l->sxty = sx * ty;
	l->txsy = tx * sy;
	l->sxsy = sx * sy;
	int hx0 = noise_hash[ix], hx1 = noise_hash[ix + 1];
	l->h00 = noise_hash[hx0 ^ iy];
	l->h10 = noise_hash[hx1 ^ iy];
	l->h01 = noise_hash[hx0 ^ (iy + 1)];
	l->h11 = noise_hash[hx1 ^ (iy + 1)];
}

static double solid_noise(Vec3 p);

HOT double noise(Vec3 p, int generator)
{
	if (generator == 3) {
		double sum = 0.5 * (1.59 * solid_noise(p) + 0.985);
		return sum < 0 ? 0 : sum > 1 ? 1 : sum;
	}
	Lattice l;
	lattice(p, &l);
	int iz = l.iz, jz = l.iz + 1;
	double s0 = l.tz, s1 = l.sz;
	/* the eight corners are independent; only their sum is in order */
	double c0 = corner(grad_at(l.h00, iz), l.txty * s0, l.x0, l.y0, l.z0);
	double c1 = corner(grad_at(l.h10, iz), l.sxty * s0, l.x1, l.y0, l.z0);
	double c2 = corner(grad_at(l.h01, iz), l.txsy * s0, l.x0, l.y1, l.z0);
	double c3 = corner(grad_at(l.h11, iz), l.sxsy * s0, l.x1, l.y1, l.z0);
	double c4 = corner(grad_at(l.h00, jz), l.txty * s1, l.x0, l.y0, l.z1);
	double c5 = corner(grad_at(l.h10, jz), l.sxty * s1, l.x1, l.y0, l.z1);
	double c6 = corner(grad_at(l.h01, jz), l.txsy * s1, l.x0, l.y1, l.z1);
	double c7 = corner(grad_at(l.h11, jz), l.sxsy * s1, l.x1, l.y1, l.z1);
	double sum = c0 + c1 + c2 + c3 + c4 + c5 + c6 + c7;
	if (generator == 2) {
		sum += 1.05242;
		sum *= 0.48985582;
	} else {
		sum = sum + 0.5;
	}
	return sum < 0 ? 0 : sum > 1 ? 1 : sum;
}

#if (defined(__GNUC__) || defined(__clang__)) && !defined(SNELL_NO_SIMD)
/* The vector noise takes the same lattice three times over, one gradient
 * row per component, so the x and y components go as the two lanes of one
 * vector (each lane does the scalar arithmetic, in the same order, so the
 * values are the same to the bit) and z beside them. */
typedef double Pair __attribute__((vector_size(16)));

/* The gradient of one corner: its three components, x and y as a pair. */
static inline Pair vgrad_xy(const VGrad *g, double s, double x, double y, double z, double *vz)
{
	Pair s2 = {s, s}, x2 = {x, x}, y2 = {y, y}, z2 = {z, z};
	Pair c = {g[VG_C + 0], g[VG_C + 1]}, gx = {g[VG_GX + 0], g[VG_GX + 1]};
	Pair gy = {g[VG_GY + 0], g[VG_GY + 1]}, gz = {g[VG_GZ + 0], g[VG_GZ + 1]};
	*vz = s * (g[VG_C + 2] + g[VG_GX + 2] * x + g[VG_GY + 2] * y + g[VG_GZ + 2] * z);
	return s2 * (c + gx * x2 + gy * y2 + gz * z2);
}

/* The vector noise's eight corners, summed in POV-Ray's corner order
 * into (rxy, rz); each corner's x component (the scalar noise's corner:
 * the same row of the table) is kept in cx, in that order: 000 100 110
 * 010 011 111 101 001. The first corner assigns and the rest add (0 + a
 * would turn a -0 into +0). */
/* the eight corners in POV-Ray's order for the vector noise: their
 * gradients, weights and offsets */
static inline void vsetup(const Lattice *l, const VGrad *g[8], double s[8], double x[8],
                          double y[8], double z[8])
{
	int iz = l->iz, jz = l->iz + 1;
	const int h[8] = {l->h00 ^ iz, l->h10 ^ iz, l->h11 ^ iz, l->h01 ^ iz,
	                  l->h01 ^ jz, l->h11 ^ jz, l->h10 ^ jz, l->h00 ^ jz};
	for (int i = 0; i < 8; i++)
		g[i] = vgrad(hash8(h[i]));
	const double sv[8] = {l->txty * l->tz, l->sxty * l->tz, l->sxsy * l->tz, l->txsy * l->tz,
	                      l->txsy * l->sz, l->sxsy * l->sz, l->sxty * l->sz, l->txty * l->sz};
	const double xv[8] = {l->x0, l->x1, l->x1, l->x0, l->x0, l->x1, l->x1, l->x0};
	const double yv[8] = {l->y0, l->y0, l->y1, l->y1, l->y1, l->y1, l->y0, l->y0};
	const double zv[8] = {l->z0, l->z0, l->z0, l->z0, l->z1, l->z1, l->z1, l->z1};
	for (int i = 0; i < 8; i++) {
		s[i] = sv[i];
		x[i] = xv[i];
		y[i] = yv[i];
		z[i] = zv[i];
	}
}

/* The vector noise's eight corners, summed in POV-Ray's corner order
 * into r; each corner's x component (the scalar noise's corner: the same
 * row of the table) is kept in cx, in that order: 000 100 110 010 011 111
 * 101 001. The first corner assigns and the rest add (0 + a would turn a
 * -0 into +0). */
static inline void vcorners(const Lattice *l, double r[3], double cx[8])
{
	const VGrad *g[8];
	double s[8], x[8], y[8], z[8];
	vsetup(l, g, s, x, y, z);
	double rz;
	Pair v = vgrad_xy(g[0], s[0], x[0], y[0], z[0], &rz);
	Pair rxy = v;
	cx[0] = v[0];
	for (int i = 1; i < 8; i++) {
		double vz;
		v = vgrad_xy(g[i], s[i], x[i], y[i], z[i], &vz);
		rxy += v;
		rz += vz;
		cx[i] = v[0];
	}
	r[0] = rxy[0];
	r[1] = rxy[1];
	r[2] = rz;
}

#ifdef NOISE_AVX2
/* vcorners with the three components as three lanes of one AVX2 register
 * (the fourth reads the next row and is dropped); each lane does the
 * scalar arithmetic in the same order. */
AVX2 static inline __attribute__((always_inline)) void vcorners_avx2(const Lattice *l, double r[3],
                                                                     double cx[8])
{
	const VGrad *g[8];
	double s[8], x[8], y[8], z[8];
	vsetup(l, g, s, x, y, z);
	__m256d acc = _mm256_setzero_pd();
	for (int i = 0; i < 8; i++) {
		__m256d c = _mm256_loadu_pd(g[i] + VG_C), gx = _mm256_loadu_pd(g[i] + VG_GX);
		__m256d gy = _mm256_loadu_pd(g[i] + VG_GY), gz = _mm256_loadu_pd(g[i] + VG_GZ);
		__m256d v = _mm256_add_pd(c, _mm256_mul_pd(gx, _mm256_set1_pd(x[i])));
		v = _mm256_add_pd(v, _mm256_mul_pd(gy, _mm256_set1_pd(y[i])));
		v = _mm256_add_pd(v, _mm256_mul_pd(gz, _mm256_set1_pd(z[i])));
		v = _mm256_mul_pd(_mm256_set1_pd(s[i]), v);
		acc = i == 0 ? v : _mm256_add_pd(acc, v);
		cx[i] = _mm256_cvtsd_f64(v);
	}
	double out[4];
	_mm256_storeu_pd(out, acc);
	r[0] = out[0];
	r[1] = out[1];
	r[2] = out[2];
}

/* one point's whole vector noise, the lattice set-up included, as one
 * AVX2 function (the set-up is not AVX2's own, but a call between the
 * two would pass the lattice through memory) */
HOT AVX2 static void vnoise_avx2(Vec3 p, double r[3], double cx[8])
{
	Lattice l;
	lattice(p, &l);
	vcorners_avx2(&l, r, cx);
}
#endif

/* the vector noise at p: r, and each corner's x component in cx */
static void vector_noise(Vec3 p, double r[3], double cx[8])
{
#ifdef NOISE_AVX2
	if (have_avx2) {
		vnoise_avx2(p, r, cx);
		return;
	}
#endif
	Lattice l;
	lattice(p, &l);
	vcorners(&l, r, cx);
}

HOT Vec3 noise_vec(Vec3 p)
{
	double r[3], cx[8];
	vector_noise(p, r, cx);
	return v3(r[0], r[1], r[2]);
}

HOT void noise_and_vec(Vec3 p, int generator, double *value, Vec3 *vec)
{
	if (generator == 3) {
		*value = noise(p, generator);
		*vec = noise_vec(p);
		return;
	}
	double r[3], cx[8];
	vector_noise(p, r, cx);
	*vec = v3(r[0], r[1], r[2]);
	double c000 = cx[0], c100 = cx[1], c110 = cx[2], c010 = cx[3];
	double c011 = cx[4], c111 = cx[5], c101 = cx[6], c001 = cx[7];
	/* the scalar sum takes noise()'s order */
	double sum = c000 + c100 + c010 + c110 + c001 + c101 + c011 + c111;
	if (generator == 2) {
		sum += 1.05242;
		sum *= 0.48985582;
	} else {
		sum = sum + 0.5;
	}
	*value = sum < 0 ? 0 : sum > 1 ? 1 : sum;
}
#else
/* One corner's three gradients, added into r in POV-Ray's corner order. */
static void dcorner(Vec3 *r, const VGrad *g, double s, double x, double y, double z)
{
	r->x += s * (g[VG_C + 0] + g[VG_GX + 0] * x + g[VG_GY + 0] * y + g[VG_GZ + 0] * z);
	r->y += s * (g[VG_C + 1] + g[VG_GX + 1] * x + g[VG_GY + 1] * y + g[VG_GZ + 1] * z);
	r->z += s * (g[VG_C + 2] + g[VG_GX + 2] * x + g[VG_GY + 2] * y + g[VG_GZ + 2] * z);
}

Vec3 noise_vec(Vec3 p)
{
	Lattice l;
	lattice(p, &l);
	int iz = l.iz, jz = l.iz + 1;
	/* the first corner assigns, the rest add: 0 + a would turn -0 into +0 */
	const VGrad *g = vgrad(hash8(l.h00 ^ iz));
	double s = l.txty * l.tz;
	Vec3 r;
	r.x = s * (g[VG_C + 0] + g[VG_GX + 0] * l.x0 + g[VG_GY + 0] * l.y0 + g[VG_GZ + 0] * l.z0);
	r.y = s * (g[VG_C + 1] + g[VG_GX + 1] * l.x0 + g[VG_GY + 1] * l.y0 + g[VG_GZ + 1] * l.z0);
	r.z = s * (g[VG_C + 2] + g[VG_GX + 2] * l.x0 + g[VG_GY + 2] * l.y0 + g[VG_GZ + 2] * l.z0);
	/* POV-Ray visits the remaining corners in this order */
	dcorner(&r, vgrad(hash8(l.h10 ^ iz)), l.sxty * l.tz, l.x1, l.y0, l.z0);
	dcorner(&r, vgrad(hash8(l.h11 ^ iz)), l.sxsy * l.tz, l.x1, l.y1, l.z0);
	dcorner(&r, vgrad(hash8(l.h01 ^ iz)), l.txsy * l.tz, l.x0, l.y1, l.z0);
	dcorner(&r, vgrad(hash8(l.h01 ^ jz)), l.txsy * l.sz, l.x0, l.y1, l.z1);
	dcorner(&r, vgrad(hash8(l.h11 ^ jz)), l.sxsy * l.sz, l.x1, l.y1, l.z1);
	dcorner(&r, vgrad(hash8(l.h10 ^ jz)), l.sxty * l.sz, l.x1, l.y0, l.z1);
	dcorner(&r, vgrad(hash8(l.h00 ^ jz)), l.txty * l.sz, l.x0, l.y0, l.z1);
	return r;
}

void noise_and_vec(Vec3 p, int generator, double *value, Vec3 *vec)
{
	*value = noise(p, generator);
	*vec = noise_vec(p);
}
#endif

#if defined(__SSE2__) && !defined(SNELL_NO_SIMD)
/* Two points at once, one per lane of an SSE2 register. Each lane does
 * exactly the scalar code's operations in the same order, so each value is
 * the scalar one to the bit; the gain is that the two points' lattice
 * look-ups and arithmetic overlap, where one point alone waits on its
 * chain of dependent loads and its ordered sum. The hashing stays in
 * integer registers. */
typedef struct {
	__m128d x0, y0, z0, x1, y1, z1, sz, tz;
	__m128d txty, sxty, txsy, sxsy;
	int iz[2], h00[2], h10[2], h01[2], h11[2];
} Lattice2;

/* cell() for both lanes: trunc(x) or trunc(x - (1 - EPS)), INT_MIN out of
 * range or NaN (cvttpd2dq's answer, as to_int's) */
static inline __m128i cell2(__m128d x, __m128d *frac)
{
	__m128d neg = _mm_cmplt_pd(x, _mm_setzero_pd());
	/* x - (+0) is x, -0 included */
	__m128d a = _mm_sub_pd(x, _mm_and_pd(neg, _mm_set1_pd(1 - EPS)));
	__m128i t = _mm_cvttpd_epi32(a);
	*frac = _mm_sub_pd(x, _mm_cvtepi32_pd(t));
	t = _mm_and_si128(_mm_sub_epi32(t, _mm_set1_epi32(LATTICE_MIN)), _mm_set1_epi32(0xFFF));
	return t;
}

static inline __m128d scurve2(__m128d a)
{
	return _mm_mul_pd(_mm_mul_pd(a, a), _mm_sub_pd(_mm_set1_pd(3.0), _mm_mul_pd(_mm_set1_pd(2.0), a)));
}

static inline void lattice2(Vec3 p, Vec3 q, Lattice2 *l)
{
	__m128d one = _mm_set1_pd(1.0);
	__m128i ix = cell2(_mm_set_pd(q.x, p.x), &l->x0);
	__m128i iy = cell2(_mm_set_pd(q.y, p.y), &l->y0);
	__m128i iz = cell2(_mm_set_pd(q.z, p.z), &l->z0);
	l->x1 = _mm_sub_pd(l->x0, one);
	l->y1 = _mm_sub_pd(l->y0, one);
	l->z1 = _mm_sub_pd(l->z0, one);
	__m128d sx = scurve2(l->x0), sy = scurve2(l->y0);
	l->sz = scurve2(l->z0);
	__m128d tx = _mm_sub_pd(one, sx), ty = _mm_sub_pd(one, sy);
	l->tz = _mm_sub_pd(one, l->sz);
	l->txty = _mm_mul_pd(tx, ty);
	l->sxty = _mm_mul_pd(sx, ty);
	l->txsy = _mm_mul_pd(tx, sy);
	l->sxsy = _mm_mul_pd(sx, sy);
	int jx[2] = {_mm_cvtsi128_si32(ix), _mm_cvtsi128_si32(_mm_shuffle_epi32(ix, 1))};
	int jy[2] = {_mm_cvtsi128_si32(iy), _mm_cvtsi128_si32(_mm_shuffle_epi32(iy, 1))};
	l->iz[0] = _mm_cvtsi128_si32(iz);
	l->iz[1] = _mm_cvtsi128_si32(_mm_shuffle_epi32(iz, 1));
	for (int k = 0; k < 2; k++) {
		int hx0 = noise_hash[jx[k]], hx1 = noise_hash[jx[k] + 1];
		l->h00[k] = noise_hash[hx0 ^ jy[k]];
		l->h10[k] = noise_hash[hx1 ^ jy[k]];
		l->h01[k] = noise_hash[hx0 ^ (jy[k] + 1)];
		l->h11[k] = noise_hash[hx1 ^ (jy[k] + 1)];
	}
}

/* one corner for both lanes: s (c + gx x + gy y + gz z) */
static inline __m128d corner2(const Grad *a, const Grad *b, __m128d s, __m128d x, __m128d y,
                              __m128d z)
{
	__m128d a0 = _mm_load_pd(&a->c), a1 = _mm_load_pd(&a->gy);
	__m128d b0 = _mm_load_pd(&b->c), b1 = _mm_load_pd(&b->gy);
	__m128d c = _mm_unpacklo_pd(a0, b0), gx = _mm_unpackhi_pd(a0, b0);
	__m128d gy = _mm_unpacklo_pd(a1, b1), gz = _mm_unpackhi_pd(a1, b1);
	__m128d v = _mm_add_pd(c, _mm_mul_pd(gx, x));
	v = _mm_add_pd(v, _mm_mul_pd(gy, y));
	v = _mm_add_pd(v, _mm_mul_pd(gz, z));
	return _mm_mul_pd(s, v);
}

HOT void noise2(Vec3 p, Vec3 q, int generator, double out[2])
{
	if (generator == 3) {
		out[0] = noise(p, 3);
		out[1] = noise(q, 3);
		return;
	}
	Lattice2 l;
	lattice2(p, q, &l);
	int iz[2] = {l.iz[0], l.iz[1]}, jz[2] = {l.iz[0] + 1, l.iz[1] + 1};
	__m128d s0 = l.tz, s1 = l.sz;
	__m128d sum = corner2(&grad[hash8(l.h00[0] ^ iz[0])], &grad[hash8(l.h00[1] ^ iz[1])],
	                      _mm_mul_pd(l.txty, s0), l.x0, l.y0, l.z0);
	sum = _mm_add_pd(sum, corner2(&grad[hash8(l.h10[0] ^ iz[0])], &grad[hash8(l.h10[1] ^ iz[1])],
	                              _mm_mul_pd(l.sxty, s0), l.x1, l.y0, l.z0));
	sum = _mm_add_pd(sum, corner2(&grad[hash8(l.h01[0] ^ iz[0])], &grad[hash8(l.h01[1] ^ iz[1])],
	                              _mm_mul_pd(l.txsy, s0), l.x0, l.y1, l.z0));
	sum = _mm_add_pd(sum, corner2(&grad[hash8(l.h11[0] ^ iz[0])], &grad[hash8(l.h11[1] ^ iz[1])],
	                              _mm_mul_pd(l.sxsy, s0), l.x1, l.y1, l.z0));
	sum = _mm_add_pd(sum, corner2(&grad[hash8(l.h00[0] ^ jz[0])], &grad[hash8(l.h00[1] ^ jz[1])],
	                              _mm_mul_pd(l.txty, s1), l.x0, l.y0, l.z1));
	sum = _mm_add_pd(sum, corner2(&grad[hash8(l.h10[0] ^ jz[0])], &grad[hash8(l.h10[1] ^ jz[1])],
	                              _mm_mul_pd(l.sxty, s1), l.x1, l.y0, l.z1));
	sum = _mm_add_pd(sum, corner2(&grad[hash8(l.h01[0] ^ jz[0])], &grad[hash8(l.h01[1] ^ jz[1])],
	                              _mm_mul_pd(l.txsy, s1), l.x0, l.y1, l.z1));
	sum = _mm_add_pd(sum, corner2(&grad[hash8(l.h11[0] ^ jz[0])], &grad[hash8(l.h11[1] ^ jz[1])],
	                              _mm_mul_pd(l.sxsy, s1), l.x1, l.y1, l.z1));
	if (generator == 2)
		sum = _mm_mul_pd(_mm_add_pd(sum, _mm_set1_pd(1.05242)), _mm_set1_pd(0.48985582));
	else
		sum = _mm_add_pd(sum, _mm_set1_pd(0.5));
	_mm_storeu_pd(out, sum);
	for (int k = 0; k < 2; k++)
		out[k] = out[k] < 0 ? 0 : out[k] > 1 ? 1 : out[k];
}

/* one corner of the vector noise for both lanes, added into r */
static inline void vcorner2(__m128d r[3], const VGrad *a, const VGrad *b, __m128d s, __m128d x,
                            __m128d y, __m128d z)
{
	for (int j = 0; j < 3; j++) {
		__m128d c = _mm_set_pd(b[VG_C + j], a[VG_C + j]), gx = _mm_set_pd(b[VG_GX + j], a[VG_GX + j]);
		__m128d gy = _mm_set_pd(b[VG_GY + j], a[VG_GY + j]), gz = _mm_set_pd(b[VG_GZ + j], a[VG_GZ + j]);
		__m128d v = _mm_add_pd(c, _mm_mul_pd(gx, x));
		v = _mm_add_pd(v, _mm_mul_pd(gy, y));
		v = _mm_add_pd(v, _mm_mul_pd(gz, z));
		r[j] = _mm_add_pd(r[j], _mm_mul_pd(s, v));
	}
}

HOT void noise_vec2(Vec3 p, Vec3 q, Vec3 out[2])
{
	Lattice2 l;
	lattice2(p, q, &l);
	int iz[2] = {l.iz[0], l.iz[1]}, jz[2] = {l.iz[0] + 1, l.iz[1] + 1};
	/* the first corner assigns (see noise_vec) */
	const VGrad *a = vgrad(hash8(l.h00[0] ^ iz[0])), *b = vgrad(hash8(l.h00[1] ^ iz[1]));
	__m128d s = _mm_mul_pd(l.txty, l.tz), r[3];
	for (int j = 0; j < 3; j++) {
		__m128d c = _mm_set_pd(b[VG_C + j], a[VG_C + j]), gx = _mm_set_pd(b[VG_GX + j], a[VG_GX + j]);
		__m128d gy = _mm_set_pd(b[VG_GY + j], a[VG_GY + j]), gz = _mm_set_pd(b[VG_GZ + j], a[VG_GZ + j]);
		__m128d v = _mm_add_pd(c, _mm_mul_pd(gx, l.x0));
		v = _mm_add_pd(v, _mm_mul_pd(gy, l.y0));
		v = _mm_add_pd(v, _mm_mul_pd(gz, l.z0));
		r[j] = _mm_mul_pd(s, v);
	}
	vcorner2(r, vgrad(hash8(l.h10[0] ^ iz[0])), vgrad(hash8(l.h10[1] ^ iz[1])),
	         _mm_mul_pd(l.sxty, l.tz), l.x1, l.y0, l.z0);
	vcorner2(r, vgrad(hash8(l.h11[0] ^ iz[0])), vgrad(hash8(l.h11[1] ^ iz[1])),
	         _mm_mul_pd(l.sxsy, l.tz), l.x1, l.y1, l.z0);
	vcorner2(r, vgrad(hash8(l.h01[0] ^ iz[0])), vgrad(hash8(l.h01[1] ^ iz[1])),
	         _mm_mul_pd(l.txsy, l.tz), l.x0, l.y1, l.z0);
	vcorner2(r, vgrad(hash8(l.h01[0] ^ jz[0])), vgrad(hash8(l.h01[1] ^ jz[1])),
	         _mm_mul_pd(l.txsy, l.sz), l.x0, l.y1, l.z1);
	vcorner2(r, vgrad(hash8(l.h11[0] ^ jz[0])), vgrad(hash8(l.h11[1] ^ jz[1])),
	         _mm_mul_pd(l.sxsy, l.sz), l.x1, l.y1, l.z1);
	vcorner2(r, vgrad(hash8(l.h10[0] ^ jz[0])), vgrad(hash8(l.h10[1] ^ jz[1])),
	         _mm_mul_pd(l.sxty, l.sz), l.x1, l.y0, l.z1);
	vcorner2(r, vgrad(hash8(l.h00[0] ^ jz[0])), vgrad(hash8(l.h00[1] ^ jz[1])),
	         _mm_mul_pd(l.txty, l.sz), l.x0, l.y0, l.z1);
	double v[3][2];
	for (int j = 0; j < 3; j++)
		_mm_storeu_pd(v[j], r[j]);
	out[0] = v3(v[0][0], v[1][0], v[2][0]);
	out[1] = v3(v[0][1], v[1][1], v[2][1]);
}
#else
void noise2(Vec3 p, Vec3 q, int generator, double out[2])
{
	out[0] = noise(p, generator);
	out[1] = noise(q, generator);
}

void noise_vec2(Vec3 p, Vec3 q, Vec3 out[2])
{
	out[0] = noise_vec(p);
	out[1] = noise_vec(q);
}
#endif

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

#ifdef NOISE_AVX2
/* noise2's four-lane form (AVX2 above) */

AVX2 static inline __m128i cell4(__m256d x, __m256d *frac)
{
	__m256d neg = _mm256_cmp_pd(x, _mm256_setzero_pd(), _CMP_LT_OQ);
	__m256d a = _mm256_sub_pd(x, _mm256_and_pd(neg, _mm256_set1_pd(1 - EPS)));
	__m128i t = _mm256_cvttpd_epi32(a);
	*frac = _mm256_sub_pd(x, _mm256_cvtepi32_pd(t));
	return _mm_and_si128(_mm_sub_epi32(t, _mm_set1_epi32(LATTICE_MIN)), _mm_set1_epi32(0xFFF));
}

AVX2 static inline __m256d scurve4(__m256d a)
{
	return _mm256_mul_pd(_mm256_mul_pd(a, a),
	                     _mm256_sub_pd(_mm256_set1_pd(3.0), _mm256_mul_pd(_mm256_set1_pd(2.0), a)));
}

/* one corner for four lanes: the four gradients loaded whole and
 * transposed, then s (c + gx x + gy y + gz z) */
AVX2 static inline __m256d corner4(const int k[4], int row, __m256d s, __m256d x, __m256d y,
                                   __m256d z)
{
	__m256d g0 = _mm256_load_pd(&grad[k[0] + row].c);
	__m256d g1 = _mm256_load_pd(&grad[k[1] + row].c);
	__m256d g2 = _mm256_load_pd(&grad[k[2] + row].c);
	__m256d g3 = _mm256_load_pd(&grad[k[3] + row].c);
	__m256d t0 = _mm256_unpacklo_pd(g0, g1), t1 = _mm256_unpackhi_pd(g0, g1);
	__m256d t2 = _mm256_unpacklo_pd(g2, g3), t3 = _mm256_unpackhi_pd(g2, g3);
	__m256d c = _mm256_permute2f128_pd(t0, t2, 0x20), gy = _mm256_permute2f128_pd(t0, t2, 0x31);
	__m256d gx = _mm256_permute2f128_pd(t1, t3, 0x20), gz = _mm256_permute2f128_pd(t1, t3, 0x31);
	__m256d v = _mm256_add_pd(c, _mm256_mul_pd(gx, x));
	v = _mm256_add_pd(v, _mm256_mul_pd(gy, y));
	v = _mm256_add_pd(v, _mm256_mul_pd(gz, z));
	return _mm256_mul_pd(s, v);
}

/* The gradient indices of one cell's eight corners (numbered x + 2y +
 * 4z), times scale: the same look-ups as lattice(), with unsigned indices
 * (no sign extensions) and both x hashes in one 32-bit load (entries ix
 * and ix + 1, little-endian); every index stays below 8192. The four- and
 * eight-lane set-ups call it once a lane. */
static inline __attribute__((always_inline)) void corner_hashes(unsigned x, unsigned y, unsigned z, int scale,
                                                                int out[8])
{
	uint32_t hx;
	memcpy(&hx, &noise_hash[x], sizeof hx);
	unsigned hx0 = hx & 0xFFFF, hx1 = hx >> 16;
	unsigned h[4] = {noise_hash[hx0 ^ y], noise_hash[hx1 ^ y],
	                 noise_hash[hx0 ^ (y + 1)], noise_hash[hx1 ^ (y + 1)]};
	for (int c = 0; c < 4; c++) {
		out[c] = (noise_hash[h[c] ^ z] & 0xFF) * scale;
		out[c + 4] = (noise_hash[h[c] ^ (z + 1)] & 0xFF) * scale;
	}
}

/* the lattice set-up for four lanes; k[c][lane] is corner c's gradient
 * index (corners numbered x + 2y + 4z) */
typedef struct {
	__m256d x0, y0, z0, x1, y1, z1, sz, tz, txty, sxty, txsy, sxsy;
	int k[8][4];
} Lattice4;

AVX2 static inline void lattice4(const Vec3 p[4], Lattice4 *l)
{
	__m256d one = _mm256_set1_pd(1.0);
	__m128i ix = cell4(_mm256_set_pd(p[3].x, p[2].x, p[1].x, p[0].x), &l->x0);
	__m128i iy = cell4(_mm256_set_pd(p[3].y, p[2].y, p[1].y, p[0].y), &l->y0);
	__m128i izv = cell4(_mm256_set_pd(p[3].z, p[2].z, p[1].z, p[0].z), &l->z0);
	l->x1 = _mm256_sub_pd(l->x0, one);
	l->y1 = _mm256_sub_pd(l->y0, one);
	l->z1 = _mm256_sub_pd(l->z0, one);
	__m256d sx = scurve4(l->x0), sy = scurve4(l->y0);
	l->sz = scurve4(l->z0);
	__m256d tx = _mm256_sub_pd(one, sx), ty = _mm256_sub_pd(one, sy);
	l->tz = _mm256_sub_pd(one, l->sz);
	l->txty = _mm256_mul_pd(tx, ty);
	l->sxty = _mm256_mul_pd(sx, ty);
	l->txsy = _mm256_mul_pd(tx, sy);
	l->sxsy = _mm256_mul_pd(sx, sy);
	unsigned jx[4], jy[4], iz[4];
	_mm_storeu_si128((__m128i *)jx, ix);
	_mm_storeu_si128((__m128i *)jy, iy);
	_mm_storeu_si128((__m128i *)iz, izv);
	for (int k = 0; k < 4; k++) {
		int c8[8];
		corner_hashes(jx[k], jy[k], iz[k], 1, c8);
		for (int c = 0; c < 8; c++)
			l->k[c][k] = c8[c];
	}
}

HOT AVX2 static void noise4(const Vec3 p[4], int generator, double out[4])
{
	Lattice4 l;
	lattice4(p, &l);
	__m256d one = _mm256_set1_pd(1.0);
	__m256d sum = corner4(l.k[0], 0, _mm256_mul_pd(l.txty, l.tz), l.x0, l.y0, l.z0);
	sum = _mm256_add_pd(sum, corner4(l.k[1], 0, _mm256_mul_pd(l.sxty, l.tz), l.x1, l.y0, l.z0));
	sum = _mm256_add_pd(sum, corner4(l.k[2], 0, _mm256_mul_pd(l.txsy, l.tz), l.x0, l.y1, l.z0));
	sum = _mm256_add_pd(sum, corner4(l.k[3], 0, _mm256_mul_pd(l.sxsy, l.tz), l.x1, l.y1, l.z0));
	sum = _mm256_add_pd(sum, corner4(l.k[4], 0, _mm256_mul_pd(l.txty, l.sz), l.x0, l.y0, l.z1));
	sum = _mm256_add_pd(sum, corner4(l.k[5], 0, _mm256_mul_pd(l.sxty, l.sz), l.x1, l.y0, l.z1));
	sum = _mm256_add_pd(sum, corner4(l.k[6], 0, _mm256_mul_pd(l.txsy, l.sz), l.x0, l.y1, l.z1));
	sum = _mm256_add_pd(sum, corner4(l.k[7], 0, _mm256_mul_pd(l.sxsy, l.sz), l.x1, l.y1, l.z1));
	if (generator == 2)
		sum = _mm256_mul_pd(_mm256_add_pd(sum, _mm256_set1_pd(1.05242)), _mm256_set1_pd(0.48985582));
	else
		sum = _mm256_add_pd(sum, _mm256_set1_pd(0.5));
	/* sum < 0 ? 0 : sum > 1 ? 1 : sum, NaN and -0 kept */
	__m256d lo = _mm256_cmp_pd(sum, _mm256_setzero_pd(), _CMP_LT_OQ);
	__m256d hi = _mm256_cmp_pd(sum, one, _CMP_GT_OQ);
	sum = _mm256_blendv_pd(sum, _mm256_setzero_pd(), lo);
	sum = _mm256_blendv_pd(sum, one, hi);
	_mm256_storeu_pd(out, sum);
}

/* the vector noise for four lanes: rows k, k+4 and k+8 of the same table,
 * the corners in POV-Ray's order for the vector noise, the first assigned */
HOT AVX2 static void noise_vec4(const Vec3 p[4], Vec3 out[4])
{
	Lattice4 l;
	lattice4(p, &l);
	static const int order[8] = {0, 1, 3, 2, 6, 7, 5, 4};
	__m256d r[3];
	for (int n = 0; n < 8; n++) {
		int c = order[n];
		__m256d x = c & 1 ? l.x1 : l.x0, y = c & 2 ? l.y1 : l.y0, z = c & 4 ? l.z1 : l.z0;
		__m256d sxy = (c & 3) == 0 ? l.txty : (c & 3) == 1 ? l.sxty : (c & 3) == 2 ? l.txsy : l.sxsy;
		__m256d s = _mm256_mul_pd(sxy, c & 4 ? l.sz : l.tz);
		for (int j = 0; j < 3; j++) {
			__m256d v = corner4(l.k[c], 4 * j, s, x, y, z);
			r[j] = n == 0 ? v : _mm256_add_pd(r[j], v);
		}
	}
	double v[3][4];
	for (int j = 0; j < 3; j++)
		_mm256_storeu_pd(v[j], r[j]);
	for (int k = 0; k < 4; k++)
		out[k] = v3(v[0][k], v[1][k], v[2][k]);
}
#endif

#ifdef NOISE_AVX512
/* noise4's eight-lane form (AVX-512F above) */

AVX512 static inline __m256i cell8(__m512d x, __m512d *frac)
{
	__mmask8 neg = _mm512_cmp_pd_mask(x, _mm512_setzero_pd(), _CMP_LT_OQ);
	/* x - (1 - EPS) in the negative lanes, x itself (-0 included) in the rest */
	__m512d a = _mm512_mask_sub_round_pd(x, neg, x, _mm512_set1_pd(1 - EPS), _MM_FROUND_CUR_DIRECTION);
	__m256i t = _mm512_cvttpd_epi32(a);
	*frac = S8(x, _mm512_cvtepi32_pd(t));
	return _mm256_and_si256(_mm256_sub_epi32(t, _mm256_set1_epi32(LATTICE_MIN)), _mm256_set1_epi32(0xFFF));
}

AVX512 static inline __m512d scurve8(__m512d a)
{
	return M8(M8(a, a), S8(_mm512_set1_pd(3.0), M8(_mm512_set1_pd(2.0), a)));
}

/* one corner for eight lanes: the eight gradients loaded whole, two to a
 * register (lanes 0 and 2, 1 and 3, 4 and 6, 5 and 7, which the
 * shuffles below bring into order), transposed, then
 * s (c + gx x + gy y + gz z); k holds byte offsets, row is added in
 * entries */
AVX512 static inline __m512d corner8(const int k[8], int row, __m512d s, __m512d x, __m512d y,
                                     __m512d z)
{
#define G8(i) _mm256_load_pd((const double *)((const char *)&grad[row] + k[i]))
	__m512d r0 = _mm512_insertf64x4(_mm512_castpd256_pd512(G8(0)), G8(2), 1);
	__m512d r1 = _mm512_insertf64x4(_mm512_castpd256_pd512(G8(1)), G8(3), 1);
	__m512d r2 = _mm512_insertf64x4(_mm512_castpd256_pd512(G8(4)), G8(6), 1);
	__m512d r3 = _mm512_insertf64x4(_mm512_castpd256_pd512(G8(5)), G8(7), 1);
#undef G8
	__m512d u0 = _mm512_unpacklo_pd(r0, r1), u1 = _mm512_unpackhi_pd(r0, r1);
	__m512d u2 = _mm512_unpacklo_pd(r2, r3), u3 = _mm512_unpackhi_pd(r2, r3);
	__m512d c = _mm512_shuffle_f64x2(u0, u2, 0x88), gy = _mm512_shuffle_f64x2(u0, u2, 0xDD);
	__m512d gx = _mm512_shuffle_f64x2(u1, u3, 0x88), gz = _mm512_shuffle_f64x2(u1, u3, 0xDD);
	__m512d v = A8(c, M8(gx, x));
	v = A8(v, M8(gy, y));
	v = A8(v, M8(gz, z));
	return M8(s, v);
}

/* k[c][lane]: corner c's gradient as a byte offset into grad */
typedef struct {
	__m512d x0, y0, z0, x1, y1, z1, sz, tz, txty, sxty, txsy, sxsy;
	_Alignas(32) int k[8][8];
} Lattice8;

/* the x, y and z of eight points (24 doubles in a row) as three registers */
AVX512 static inline void load8(const Vec3 p[8], __m512d *x, __m512d *y, __m512d *z)
{
	/* element by element: the caller has just stored the points one
	 * double at a time, and a wide load of several such stores waits
	 * for them to reach the cache (no store forwarding) */
	*x = _mm512_setr_pd(p[0].x, p[1].x, p[2].x, p[3].x, p[4].x, p[5].x, p[6].x, p[7].x);
	*y = _mm512_setr_pd(p[0].y, p[1].y, p[2].y, p[3].y, p[4].y, p[5].y, p[6].y, p[7].y);
	*z = _mm512_setr_pd(p[0].z, p[1].z, p[2].z, p[3].z, p[4].z, p[5].z, p[6].z, p[7].z);
}

/* the lattice set-up of the points (px, py, pz); the lanes from `lanes`
 * on hold lane 0's point again, and take its hashes instead of hashing */
AVX512 static inline void lattice8r(__m512d px, __m512d py, __m512d pz, int lanes, Lattice8 *l)
{
	__m512d one = _mm512_set1_pd(1.0);
	__m256i ix = cell8(px, &l->x0), iy = cell8(py, &l->y0), izv = cell8(pz, &l->z0);
	l->x1 = S8(l->x0, one);
	l->y1 = S8(l->y0, one);
	l->z1 = S8(l->z0, one);
	__m512d sx = scurve8(l->x0), sy = scurve8(l->y0);
	l->sz = scurve8(l->z0);
	__m512d tx = S8(one, sx), ty = S8(one, sy);
	l->tz = S8(one, l->sz);
	l->txty = M8(tx, ty);
	l->sxty = M8(sx, ty);
	l->txsy = M8(tx, sy);
	l->sxsy = M8(sx, sy);
	_Alignas(32) unsigned jx[8], jy[8], iz[8];
	_mm256_store_si256((__m256i *)jx, ix);
	_mm256_store_si256((__m256i *)jy, iy);
	_mm256_store_si256((__m256i *)iz, izv);
	for (int k = 0; k < lanes; k++) {
		int c8[8];
		corner_hashes(jx[k], jy[k], iz[k], (int)sizeof(Grad), c8);
		for (int c = 0; c < 8; c++)
			l->k[c][k] = c8[c];
	}
	for (int k = lanes; k < 8; k++)
		for (int c = 0; c < 8; c++)
			l->k[c][k] = l->k[c][0];
}

AVX512 static inline void lattice8(const Vec3 p[8], int lanes, Lattice8 *l)
{
	__m512d px, py, pz;
	load8(p, &px, &py, &pz);
	lattice8r(px, py, pz, lanes, l);
}

/* the noise of the eight points of l */
AVX512 static inline __attribute__((always_inline)) __m512d noise8_sum(const Lattice8 *l,
                                                                      int generator)
{
	__m512d sum = corner8(l->k[0], 0, M8(l->txty, l->tz), l->x0, l->y0, l->z0);
	sum = A8(sum, corner8(l->k[1], 0, M8(l->sxty, l->tz), l->x1, l->y0, l->z0));
	sum = A8(sum, corner8(l->k[2], 0, M8(l->txsy, l->tz), l->x0, l->y1, l->z0));
	sum = A8(sum, corner8(l->k[3], 0, M8(l->sxsy, l->tz), l->x1, l->y1, l->z0));
	sum = A8(sum, corner8(l->k[4], 0, M8(l->txty, l->sz), l->x0, l->y0, l->z1));
	sum = A8(sum, corner8(l->k[5], 0, M8(l->sxty, l->sz), l->x1, l->y0, l->z1));
	sum = A8(sum, corner8(l->k[6], 0, M8(l->txsy, l->sz), l->x0, l->y1, l->z1));
	sum = A8(sum, corner8(l->k[7], 0, M8(l->sxsy, l->sz), l->x1, l->y1, l->z1));
	if (generator == 2)
		sum = M8(A8(sum, _mm512_set1_pd(1.05242)), _mm512_set1_pd(0.48985582));
	else
		sum = A8(sum, _mm512_set1_pd(0.5));
	/* sum < 0 ? 0 : sum > 1 ? 1 : sum, NaN and -0 kept */
	__mmask8 lo = _mm512_cmp_pd_mask(sum, _mm512_setzero_pd(), _CMP_LT_OQ);
	__mmask8 hi = _mm512_cmp_pd_mask(sum, _mm512_set1_pd(1.0), _CMP_GT_OQ);
	sum = _mm512_mask_mov_pd(sum, lo, _mm512_setzero_pd());
	return _mm512_mask_mov_pd(sum, hi, _mm512_set1_pd(1.0));
}

/* the first `lanes` points are wanted, the rest repeat p[0] */
HOT AVX512 static void noise8(const Vec3 p[8], int lanes, int generator, double out[8])
{
	Lattice8 l;
	lattice8(p, lanes, &l);
	_mm512_storeu_pd(out, noise8_sum(&l, generator));
}

/* noise_turb of 5 to 8 octaves: the points p lambda^i made in registers
 * (lambda^i by repeated products, and p times 1 is p: the same points to
 * the bit, so the spare lanes reuse lane 0's hashes), their noises, and
 * noise_turb_sum's weighted sum taken from the register: the terms
 * omega^i (2 z_i - 0.5) lane by lane, then added in order as scalars
 * (the same operations as noise_turb_sum, each rounded alone: a sum of
 * products written here as operators could be fused). The noises never
 * go through memory: a scalar load of a wide store just made waits for
 * it to reach the cache. */
HOT AVX512 static double turb8(Vec3 p, int octaves, double omega, double lambda, int generator)
{
	__m512d sc;
	if (lambda == 2.0) {
		/* the default: the products are the powers of two, exactly, and
		 * the chain of seven products need not delay the lattice */
		sc = _mm512_mask_blend_pd((__mmask8)((1u << octaves) - 1), _mm512_set1_pd(1.0),
		                          _mm512_setr_pd(1, 2, 4, 8, 16, 32, 64, 128));
	} else {
		double f[8];
		f[0] = 1.0;
		for (int i = 1; i < 8; i++)
			f[i] = i < octaves ? (i == 1 ? lambda : f[i - 1] * lambda) : 1.0;
		sc = _mm512_setr_pd(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7]);
	}
	Lattice8 l;
	lattice8r(M8(_mm512_set1_pd(p.x), sc), M8(_mm512_set1_pd(p.y), sc), M8(_mm512_set1_pd(p.z), sc), octaves, &l);
	__m512d z = noise8_sum(&l, generator);
	if (generator > 1)
		z = S8(M8(_mm512_set1_pd(2.0), z), _mm512_set1_pd(0.5));
	/* omega^i by noise_turb_sum's repeated products (for the default
	 * 0.5 the powers of two, exactly) */
	__m512d w;
	if (omega == 0.5) {
		w = _mm512_setr_pd(1, 0.5, 0.25, 0.125, 0.0625, 0.03125, 0.015625, 0.0078125);
	} else {
		double o[8];
		o[0] = 1.0;
		o[1] = omega;
		for (int i = 2; i < 8; i++)
			o[i] = o[i - 1] * omega;
		w = _mm512_setr_pd(o[0], o[1], o[2], o[3], o[4], o[5], o[6], o[7]);
	}
	__m512d t = M8(w, z);
	double value = _mm512_cvtsd_f64(z);
	if (generator > 1)
		value = value < 0 ? 0 : value > 1 ? 1 : value;
	for (int i = 1; i < octaves; i++)
		value += _mm512_cvtsd_f64(_mm512_permutexvar_pd(_mm512_set1_epi64(i), t));
	return value;
}

/* noise_vec4's eight-lane form */
HOT AVX512 static void noise_vec8(const Vec3 p[8], int lanes, Vec3 out[8])
{
	Lattice8 l;
	lattice8(p, lanes, &l);
	static const int order[8] = {0, 1, 3, 2, 6, 7, 5, 4};
	__m512d r[3];
	for (int n = 0; n < 8; n++) {
		int c = order[n];
		__m512d x = c & 1 ? l.x1 : l.x0, y = c & 2 ? l.y1 : l.y0, z = c & 4 ? l.z1 : l.z0;
		__m512d sxy = (c & 3) == 0 ? l.txty : (c & 3) == 1 ? l.sxty : (c & 3) == 2 ? l.txsy : l.sxsy;
		__m512d s = M8(sxy, c & 4 ? l.sz : l.tz);
		for (int j = 0; j < 3; j++) {
			__m512d v = corner8(l.k[c], 4 * j, s, x, y, z);
			r[j] = n == 0 ? v : A8(r[j], v);
		}
	}
	/* back to x, y, z per point: the inverse of load8's shuffle */
	double *d = &out[0].x;
	__m512i i0 = _mm512_setr_epi64(0, 8, 0, 1, 9, 0, 2, 10), i1 = _mm512_setr_epi64(0, 1, 8, 3, 4, 9, 6, 7);
	__m512i i2 = _mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5), i3 = _mm512_setr_epi64(10, 1, 2, 11, 4, 5, 12, 7);
	__m512i i4 = _mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0), i5 = _mm512_setr_epi64(0, 13, 2, 3, 14, 5, 6, 15);
	_mm512_storeu_pd(d, _mm512_permutex2var_pd(_mm512_permutex2var_pd(r[0], i0, r[1]), i1, r[2]));
	_mm512_storeu_pd(d + 8, _mm512_permutex2var_pd(_mm512_permutex2var_pd(r[0], i2, r[1]), i3, r[2]));
	_mm512_storeu_pd(d + 16, _mm512_permutex2var_pd(_mm512_permutex2var_pd(r[0], i4, r[1]), i5, r[2]));
}
#endif

/* four, two or one at a time; three go as four (the last point twice):
 * one four-lane call costs less than a pair and a single */
HOT void noise_many(const Vec3 *p, int n, int generator, double *out)
{
	int i = 0;
#ifdef NOISE_AVX512
	/* eights; five to seven left go as eight (the first of them repeated,
	 * its hashes reused) */
	if (have_avx512 && generator != 3) {
		for (; i + 7 < n; i += 8)
			noise8(&p[i], 8, generator, &out[i]);
		if (n - i >= 5) {
			Vec3 q[8];
			double o[8];
			for (int k = 0; k < 8; k++)
				q[k] = p[i + (k < n - i ? k : 0)];
			noise8(q, n - i, generator, o);
			for (int k = 0; i < n; k++, i++)
				out[i] = o[k];
			return;
		}
	}
#endif
#ifdef NOISE_AVX2
	if (have_avx2 && generator != 3) {
		for (; i + 3 < n; i += 4)
			noise4(&p[i], generator, &out[i]);
		if (n - i == 3) {
			Vec3 q[4] = {p[i], p[i + 1], p[i + 2], p[i + 2]};
			double o[4];
			noise4(q, generator, o);
			out[i] = o[0];
			out[i + 1] = o[1];
			out[i + 2] = o[2];
			return;
		}
	}
#endif
	for (; i + 1 < n; i += 2)
		noise2(p[i], p[i + 1], generator, &out[i]);
	if (i < n)
		out[i] = noise(p[i], generator);
}

HOT void noise_vec_many(const Vec3 *p, int n, Vec3 *out)
{
	int i = 0;
#ifdef NOISE_AVX512
	if (have_avx512) {
		for (; i + 7 < n; i += 8)
			noise_vec8(&p[i], 8, &out[i]);
		if (n - i >= 5) {
			Vec3 q[8], o[8];
			for (int k = 0; k < 8; k++)
				q[k] = p[i + (k < n - i ? k : 0)];
			noise_vec8(q, n - i, o);
			for (int k = 0; i < n; k++, i++)
				out[i] = o[k];
			return;
		}
	}
#endif
#ifdef NOISE_AVX2
	if (have_avx2) {
		for (; i + 3 < n; i += 4)
			noise_vec4(&p[i], &out[i]);
		if (n - i == 3) {
			Vec3 q[4] = {p[i], p[i + 1], p[i + 2], p[i + 2]}, o[4];
			noise_vec4(q, o);
			out[i] = o[0];
			out[i + 1] = o[1];
			out[i + 2] = o[2];
			return;
		}
	}
#endif
	for (; i + 1 < n; i += 2)
		noise_vec2(p[i], p[i + 1], &out[i]);
	if (i < n)
		out[i] = noise_vec(p[i]);
}

/* Octave i (from 1) is taken at lambda^(i-1) p, the factor built by
 * repeated products as POV-Ray builds it; the octaves' noises are
 * independent, so they are taken two at a time (noise2) and summed in
 * order afterwards. */
enum { MAX_PAIRED_OCTAVES = 16 };

HOT double noise_turb(Vec3 p, int octaves, double omega, double lambda, int generator)
{
	if (octaves > MAX_PAIRED_OCTAVES || octaves < 2) {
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
#ifdef NOISE_AVX512
	if (have_avx512 && generator != 3 && octaves >= 5 && octaves <= 8) {
		return turb8(p, octaves, omega, lambda, generator);
	}
#endif
	Vec3 pts[MAX_PAIRED_OCTAVES];
	double n[MAX_PAIRED_OCTAVES];
	pts[0] = p;
	double l = lambda;
	for (int i = 1; i < octaves; i++) {
		pts[i] = v3scale(p, l);
		l *= lambda;
	}
	noise_many(pts, octaves, generator, n);
	return noise_turb_sum(n, octaves, omega, generator);
}

/* The turbulence of one point from its octaves' noises z[0..octaves-1]
 * (octave i at the point times lambda^i): the first clamped to [0, 1] for
 * generators 2 and 3, the rest weighted by omega^i, in this order. */
HOT double noise_turb_sum(const double *z, int octaves, double omega, int generator)
{
	double value = generator > 1 ? 2.0 * z[0] - 0.5 : z[0];
	if (generator > 1)
		value = value < 0 ? 0 : value > 1 ? 1 : value;
	double o = omega;
	for (int i = 1; i < octaves; i++) {
		value += o * (generator > 1 ? 2.0 * z[i] - 0.5 : z[i]);
		o *= omega;
	}
	return value;
}

HOT Vec3 noise_turb_vec(Vec3 p, int octaves, double omega, double lambda)
{
	if (octaves > MAX_PAIRED_OCTAVES || octaves < 2) {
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
	Vec3 pts[MAX_PAIRED_OCTAVES], v[MAX_PAIRED_OCTAVES];
	pts[0] = p;
	double l = lambda;
	for (int i = 1; i < octaves; i++) {
		pts[i] = v3scale(p, l);
		l *= lambda;
	}
	noise_vec_many(pts, octaves, v);
	Vec3 r = v[0];
	double o = omega;
	for (int i = 1; i < octaves; i++) {
		r.x += o * v[i].x;
		r.y += o * v[i].y;
		r.z += o * v[i].z;
		o *= omega;
	}
	return r;
}

double noise_cycloidal(double v)
{
	if (v >= 0.0)
		return sin(((v - floor(v)) * 50000.0) / 50000.0 * (2 * PI));
	return 0.0 - sin(((0.0 - (v + floor(0.0 - v))) * 50000.0) / 50000.0 * (2 * PI));
}

/* off >= 0.5 ? 2 (1 - off) : 2 off, as a minimum (no branch on the noise's
 * value): below 0.5, 1 - off rounds to at least 0.5, above off; from 0.5
 * on, 1 - off is exact and at most off; NaN stays NaN */
double noise_triangle(double v)
{
	double off = v >= 0.0 ? v - floor(v) : v + 1.0 + floor(fabs(v));
	double rest = 1.0 - off;
	return 2.0 * (off < rest ? off : rest);
}
