/* fn_pattern.c: the functions of patterns and pigments, and the internal
 * functions made of noise.
 *
 * `function { pattern { ... } }` and `function { pigment { ... } }` are
 * programs whose one instruction is native code here: the point goes
 * through the pattern's warps and the pattern gives its value (POV-Ray's
 * f_pattern), or the whole pigment is evaluated and its five channels are
 * the function's vector (f_pigment). f_noise3d, f_noise_generator,
 * f_hetero_mf, f_ridge and f_ridged_mf (internal 76, 78, 29, 58, 59) read
 * POV-Ray's noise, which lives here in appearance, so geometry's table of
 * internal functions leaves them to this one.
 */
#include "appearance/fn_pattern.h"
#include "appearance/noise.h"
#include "appearance/pattern.h"
#include "appearance/pigment.h"

#include <math.h>
#include <stdatomic.h>

#define X (v[0])
#define Y (v[1])
#define Z (v[2])
#define P(i) (v[3 + (i)])

double fnpat_pattern(const double *v, const FnProg *self)
{
	const Pigment *pg = self->data;
	Vec3 tp = pattern_warp(pg, v3(X, Y, Z));
	/* a function has no surface: slope and aoi are 0 in it, as in POV-Ray */
	PatternHit *outer = pattern_hit_enter(NULL);
	double r = pattern_eval(pg, tp);
	pattern_hit_leave(outer);
	return r;
}

/* noise_turb at n points, out[k] at p[k], the same to the bit: all the
 * octaves of all the points through noise_many (four points of 6 octaves
 * are six four-lane noises, where one point alone takes a four-lane and a
 * two-lane one), then each point's sum in noise_turb's order. The caller
 * keeps n * octaves <= TURB_MANY and octaves >= 1. */
enum { TURB_MANY = 64 };

static void turb_many(const Vec3 *p, int n, int octaves, double omega, double lambda, int gen,
                      double *out)
{
	Vec3 pts[TURB_MANY];
	double nz[TURB_MANY];
	for (int k = 0; k < n; k++) {
		Vec3 *q = &pts[k * octaves];
		q[0] = p[k];
		double l = lambda;
		for (int i = 1; i < octaves; i++) {
			q[i] = v3scale(p[k], l);
			l *= lambda;
		}
	}
	noise_many(pts, n * octaves, gen, nz);
	for (int k = 0; k < n; k++)
		out[k] = noise_turb_sum(&nz[k * octaves], octaves, omega, gen);
}

void fnpat_eval_many(const Pigment *pg, const Vec3 *q, int n, double *out)
{
	switch (pg->kind) {
	case PAT_FUNCTION:
		fn_eval3_many(pg->fn, q, n, out);
		for (int i = 0; i < n; i++) {
			/* raw()'s wrap of a function's value, then the wave */
			double v = out[i];
			out[i] = pattern_wave(pg, v > 1.0 ? fmod(v, 1.0) : v);
		}
		return;
	case PAT_MARBLE: {
		const Warp *t = pg->nwarps ? &pg->warps[pg->nwarps - 1] : NULL;
		if (!t || t->kind != WARP_CLASSIC_TURB || t->octaves < 1 || n * t->octaves > TURB_MANY)
			break;
		/* raw()'s marble: x plus the classic turbulence */
		double turb[TURB_MANY];
		turb_many(q, n, t->octaves, t->omega, t->lambda, pattern_noise_generator(pg), turb);
		for (int i = 0; i < n; i++)
			out[i] = pattern_wave(pg, q[i].x + t->turb.x * turb[i]);
		return;
	}
	case PAT_BOZO: case PAT_SPOTTED: case PAT_BUMPS:
		noise_many(q, n, pattern_noise_generator(pg), out);
		for (int i = 0; i < n; i++)
			out[i] = pattern_wave(pg, out[i]);
		return;
	default:
		break;
	}
	for (int i = 0; i < n; i++)
		out[i] = pattern_eval(pg, q[i]);
}

void fnpat_pattern4(const double (*v)[FN_LANES], const FnProg *self, double *out)
{
	const Pigment *pg = self->data;
	Vec3 tp[FN_LANES];
	for (int l = 0; l < FN_LANES; l++)
		tp[l] = pattern_warp(pg, v3(v[0][l], v[1][l], v[2][l]));
	PatternHit *outer = pattern_hit_enter(NULL);
	fnpat_eval_many(pg, tp, FN_LANES, out);
	pattern_hit_leave(outer);
}

void fnpat_pigment(const double *v, const FnProg *self, double *out)
{
	PatternHit *outer = pattern_hit_enter(NULL);
	Colour c = pigment_eval(self->data, v3(X, Y, Z));
	pattern_hit_leave(outer);
	out[0] = c.r;
	out[1] = c.g;
	out[2] = c.b;
	out[3] = c.f;
	out[4] = c.t;
}

/* f_noise3d: the scene's noise generator, as a bozo pattern would use. */
static double f_noise3d(const double *v, const FnProg *f)
{
	(void)f;
	return noise(v3(X, Y, Z), pattern_noise_generator(NULL));
}

static void f_noise3d4(const double (*v)[FN_LANES], const FnProg *f, double *out)
{
	(void)f;
	Vec3 p[FN_LANES];
	for (int l = 0; l < FN_LANES; l++)
		p[l] = v3(v[0][l], v[1][l], v[2][l]);
	noise_many(p, FN_LANES, pattern_noise_generator(NULL), out);
}

/* f_noise_generator(x, y, z, gen): the generator's low two bits pick it. */
static double f_noise_generator(const double *v, const FnProg *f)
{
	(void)f;
	return noise(v3(X, Y, Z), (int)P(0) & 3);
}

static double snoise(Vec3 q, int gen)
{
	return noise(q, gen) * 2.0 - 1.0;
}

/* f_hetero_mf(x, y, z, H, lacunarity, octaves, offset, T, gen): each
 * octave's increment is scaled by lacunarity^-H and by the signal so far
 * to the power T; a fraction of an octave adds that share of one more. */
static double f_hetero_mf(const double *v, const FnProg *f)
{
	(void)f;
	Vec3 q = v3(X, Y, Z);
	int gen = (int)P(5) & 3;
	double signal = snoise(q, gen) + P(3);
	q = v3scale(q, P(1));
	double step = pow(P(1), -P(0)), weight = step;
	for (int i = 1; i < P(2); i++) {
		double inc = (snoise(q, gen) + P(3)) * weight;
		for (int k = (int)P(4); k > 0; k--)
			inc *= signal;
		signal += inc;
		q = v3scale(q, P(1));
		weight *= step;
	}
	double frac = P(2) - (int)P(2);
	if (frac != 0.0)
		signal += frac * (snoise(q, gen) + P(3)) * weight * signal;
	return signal;
}

/* f_ridge(x, y, z, lambda, octaves, omega, offset, ridge, gen): octaves of
 * |noise - ridge|, weighted omega^i at lambda^i times the point. */
static double f_ridge(const double *v, const FnProg *f)
{
	(void)f;
	Vec3 q = v3(X, Y, Z);
	int gen = (int)P(5) & 3;
	double lambda = P(0), omega = P(2), off = P(3), ridge = P(4);
	int octaves = (int)P(1);
	double rscale = 1.0 / fmax(ridge, 1.0 - ridge), scale = 1.0 / fmax(off, 1.0 - off);
	double resid = P(1) - (double)octaves;
	double value = fabs(noise(q, gen) - ridge) * rscale - off, total = 1.0;
	double l = lambda, o = omega;
	for (int i = 2; i <= octaves; i++) {
		double n = fabs(noise(v3scale(q, l), gen) - ridge) * rscale;
		value += o * (n - off);
		total += o;
		l *= lambda;
		o *= omega;
	}
	if (resid != 0.0) {
		double n = fabs(noise(v3scale(q, l), gen) - ridge) * rscale;
		value += o * (n - off) * resid;
		total += o * resid;
	}
	return value * scale / total;
}

/* What f_ridged_mf keeps from its first call. POV-Ray fills an array of
 * the octaves' weights lacunarity^(-i H) on the first call of the declared
 * function and reads it on every later one: whatever H and lacunarity a
 * later call passes, its octaves are weighed with the first call's (so
 * functions.inc's f_ridged_mf called with two parameter sets gives two
 * different surfaces than each alone). Octaves past the first call's count
 * read past POV-Ray's array; here they continue its sequence. The first
 * RIDGED_W weights are kept, each the pow() a call would take. */
enum { RIDGED_W = 32 };
typedef struct {
	_Atomic int state;         /* 0 unset, 1 being set, 2 set */
	double h, lacunarity;
	double w[RIDGED_W];        /* w[i] = (lacunarity^i)^-h, the powers as a call steps them */
} RidgedFirst;

size_t fnpat_state_size(int n)
{
	return n == 59 ? sizeof(RidgedFirst) : 0;
}

/* f_ridged_mf(x, y, z, H, lacunarity, octaves, offset, gain, gen):
 * Musgrave's ridged multifractal; octave i weighs lacunarity^(-i H), with
 * the H and lacunarity of the function's first call (see RidgedFirst).
 * The octaves' points do not depend on each other, so their noises are
 * taken several at a time (noise_many, the same values to the bit). */
static double f_ridged_mf(const double *v, const FnProg *f)
{
	double h = P(0), lac = P(1);
	RidgedFirst *first = (RidgedFirst *)f->data;
	if (first) {
		int st = atomic_load_explicit(&first->state, memory_order_acquire);
		int unset = 0;
		if (st == 0 && atomic_compare_exchange_strong(&first->state, &unset, 1)) {
			first->h = h;
			first->lacunarity = lac;
			double freq = 1.0;
			first->w[0] = 1.0;
			for (int i = 1; i < RIDGED_W; i++) {
				freq *= lac;
				first->w[i] = pow(freq, -h);
			}
			atomic_store_explicit(&first->state, 2, memory_order_release);
		}
		while ((st = atomic_load_explicit(&first->state, memory_order_acquire)) != 2)
			;
		h = first->h;
		lac = first->lacunarity;
	}
	enum { BATCH = 16, MAX_OCTAVES = 1000000 };
	int gen = (int)P(5) & 3;
	/* rounds i = 1, 2, ... while i < octaves, after the first noise */
	double oct = P(2);
	int rounds = oct > 1 ? (oct > MAX_OCTAVES ? MAX_OCTAVES : (int)ceil(oct) - 1) : 0;
	Vec3 pts[BATCH];
	double nz[BATCH];
	Vec3 q = v3(X, Y, Z);
	double signal = 0, result = 0, freq = 1.0;
	for (int done = 0; done <= rounds;) {
		int n = rounds + 1 - done < BATCH ? rounds + 1 - done : BATCH;
		for (int k = 0; k < n; k++) {
			if (done + k > 0)
				q = v3scale(q, P(1));
			pts[k] = q;
		}
		noise_many(pts, n, gen, nz);
		for (int k = 0; k < n; k++) {
			int i = done + k;
			double sn = nz[k] * 2.0 - 1.0;
			if (i == 0) {
				signal = P(3) - fabs(sn);
				signal *= signal;
				result = signal;
				continue;
			}
			freq *= lac;
			double weight = signal * P(4);
			weight = weight > 1.0 ? 1.0 : weight < 0.0 ? 0.0 : weight;
			signal = P(3) - fabs(sn);
			signal *= signal * weight;
			result += signal * (first && i < RIDGED_W ? first->w[i] : pow(freq, -h));
		}
		done += n;
	}
	return result;
}

/* internal(77) written out: a pattern function without its pattern. */
static double f_pattern_none(const double *v, const FnProg *f)
{
	(void)v, (void)f;
	return 0.0;
}

FnNative4 fnpat_internal4(int n)
{
	return n == 76 ? f_noise3d4 : NULL;
}

FnNative fnpat_internal(int n, int *nparams)
{
	switch (n) {
	case 77: *nparams = 3; return f_pattern_none;
	case 29: *nparams = 3 + 6; return f_hetero_mf;
	case 58: *nparams = 3 + 6; return f_ridge;
	case 59: *nparams = 3 + 6; return f_ridged_mf;
	case 76: *nparams = 3; return f_noise3d;
	case 78: *nparams = 3 + 1; return f_noise_generator;
	}
	return NULL;
}
