/* pattern.h: a pattern maps a point to a value, POV-Ray's way. */
#ifndef SNELL_PATTERN_H
#define SNELL_PATTERN_H

#include "geometry/scene.h"

/* The scene-wide settings patterns read: global_settings' noise_generator
 * (default 2) and number_of_waves (default 10). Set by the parser before
 * the render; noise_init() must have run. */
void pattern_set_globals(int noise_generator, int number_of_waves);

/* The point p's warps and transforms make of world point wp (Warp_EPoint).
 * Inline for the usual way into pattern space, transforms only (marble's
 * and wood's classic turbulence, added to the value later, skipped): a
 * pigment and a normal take it at every hit, and a call would pass the
 * point both ways through memory. From the first other warp on,
 * pattern_warp_rest does the rest. */
Vec3 pattern_warp_rest(const Pigment *p, int from, Vec3 q);

/* POV-Ray's limit on a pattern-space coordinate, without a branch: NaN
 * passes as it is (the second operand of each comparison) */
static inline double pattern_clamp(double a)
{
	const double lim = 1.0e17;
	a = lim < a ? lim : a;
	return -lim > a ? -lim : a;
}

static inline Vec3 pattern_warp(const Pigment *p, Vec3 wp)
{
	Vec3 q = wp;
	for (int i = 0; i < p->nwarps; i++) {
		const Warp *w = &p->warps[i];
		if (w->kind == WARP_TRANSFORM)
			q = mat_point(&w->xf->inv, q);
		else if (!(w->kind == WARP_CLASSIC_TURB && (p->kind == PAT_MARBLE || p->kind == PAT_WOOD)))
			return pattern_warp_rest(p, i, q);
	}
	return v3(pattern_clamp(q.x), pattern_clamp(q.y), pattern_clamp(q.z));
}

/* The value of p's pattern at the warped point tp: the pattern, then the
 * frequency/phase step and the wave shape (Evaluate_TPat). */
double pattern_eval(const Pigment *p, Vec3 tp);
/* Its second half: the frequency/phase step and the wave shape of the
 * pattern's raw value v (for callers that take the raw values together). */
double pattern_wave(const Pigment *p, double v);

/* The surface point patterns are evaluated for (POV-Ray's Intersection
 * and Ray): slope reads its normal (the raw one facing the ray, then the
 * last layer normal bent, in the space it was bent in) and its point, aoi
 * the normal and the ray's direction. The tracer makes its hit current on
 * its thread while it shades it; with none (sky, media, functions) both
 * patterns are 0, as in POV-Ray. pattern_hit_enter returns the hit it
 * replaces, for pattern_hit_leave; pattern_hit_normal records a bent
 * normal in the current hit (none: ignored). */
typedef struct PatternHit { Vec3 p, normal, dir; } PatternHit;
PatternHit *pattern_hit_enter(PatternHit *h);
void pattern_hit_leave(PatternHit *prev);
void pattern_hit_normal(Vec3 n);

/* The wave sources and frequencies of waves and ripples (their count). */
int pattern_waves(const Vec3 **sources, const double **frequencies);

/* p's noise generator (its own, else global_settings'; NULL p: the latter). */
int pattern_noise_generator(const Pigment *p);

/* quilted's cubic, and POV-Ray's FLOOR (mirrored about 0: FLOOR(-0.5) = -1). */
double pattern_quilt_cubic(double t, double p1, double p2);
double pattern_floor(double a);

#endif
