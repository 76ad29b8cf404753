/* noise.h: POV-Ray 3.7's solid noise, vector noise and turbulence. */
#ifndef SNELL_NOISE_H
#define SNELL_NOISE_H

#include <stddef.h>
#include "base/vec.h"

/* Builds the tables once (idempotent, thread-safe). Every other function
 * here assumes it has run; parse_scene and the unit tests call it. */
void noise_init(void);

/* Scalar noise in [0,1] at p for noise_generator 1, 2 or 3. */
double noise(Vec3 p, int generator);

/* Vector noise at p (the same for every generator, as in POV-Ray). */
Vec3 noise_vec(Vec3 p);

/* noise and noise_vec at two points at once (out[0] at p, out[1] at q),
 * each the same to the bit as one call: the two overlap, which is faster
 * wherever a caller has independent points (octaves). */
void noise2(Vec3 p, Vec3 q, int generator, double out[2]);
void noise_vec2(Vec3 p, Vec3 q, Vec3 out[2]);

/* noise at n independent points, out[i] = noise(p[i], generator) to the
 * bit, as many at a time as the processor allows. */
void noise_many(const Vec3 *p, int n, int generator, double *out);
void noise_vec_many(const Vec3 *p, int n, Vec3 *out);

/* noise(p, generator) and noise_vec(p) at once (dents wants both), the
 * same to the bit as the two calls, for little more than the second. */
void noise_and_vec(Vec3 p, int generator, double *value, Vec3 *vec);

/* Fractal sums of octaves (POV-Ray's Turbulence and DTurbulence): octave i
 * is taken at lambda^(i-1) p with weight omega^(i-1). */
double noise_turb(Vec3 p, int octaves, double omega, double lambda, int generator);
/* noise_turb's sum over one point's octave noises z[0..octaves-1], for
 * callers that take the noises in batches. */
double noise_turb_sum(const double *z, int octaves, double omega, int generator);
Vec3 noise_turb_vec(Vec3 p, int octaves, double omega, double lambda);

/* POV-Ray's wave helpers: sin(2 pi v) taken through a 1/50000 grid, and the
 * 0-1-0 triangle of period 1. */
double noise_cycloidal(double v);
double noise_triangle(double v);

/* The 8192-entry hash table (4096 entries, shuffled, stored twice) that the
 * cell patterns and black_hole hash lattice points with. */
extern unsigned short noise_hash[8192];

/* POV-Ray's table of random numbers in [0,1), indexed modulo its size. */
double noise_rand(size_t seed);

/* Hash of a lattice cell, as POV-Ray's Hash3d. */
static inline int noise_hash3(int a, int b, int c)
{
	return noise_hash[noise_hash[noise_hash[a & 0xfff] ^ (b & 0xfff)] ^ (c & 0xfff)];
}

#endif
