/* pattern.h: a pattern maps a point to a value, POV-Ray's way. */
#ifndef SNELL_PATTERN_H
#define SNELL_PATTERN_H

#include "geometry/scene.h"

/* The scene-wide settings patterns read: global_settings' noise_generator
 * (default 2) and number_of_waves (default 10). Set by the parser before
 * the render; noise_init() must have run. */
void pattern_set_globals(int noise_generator, int number_of_waves);

/* The point p's warps and transforms make of world point wp (Warp_EPoint). */
Vec3 pattern_warp(const Pigment *p, Vec3 wp);

/* The value of p's pattern at the warped point tp: the pattern, then the
 * frequency/phase step and the wave shape (Evaluate_TPat). */
double pattern_eval(const Pigment *p, Vec3 tp);

/* The wave sources and frequencies of waves and ripples (their count). */
int pattern_waves(const Vec3 **sources, const double **frequencies);

/* p's noise generator (its own, else global_settings'; NULL p: the latter). */
int pattern_noise_generator(const Pigment *p);

/* quilted's cubic, and POV-Ray's FLOOR (mirrored about 0: FLOOR(-0.5) = -1). */
double pattern_quilt_cubic(double t, double p1, double p2);
double pattern_floor(double a);

#endif
