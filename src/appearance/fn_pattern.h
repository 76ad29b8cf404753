/* fn_pattern.h: pattern and pigment functions, and the internal functions
 * that read noise (natives for geometry/function.h's programs). */
#ifndef SNELL_FN_PATTERN_H
#define SNELL_FN_PATTERN_H

#include "geometry/function.h"
#include "geometry/scene.h"

/* `function { pattern { } }`: self->data is the Pigment whose pattern
 * (warps, then value and wave) is taken at x, y, z. */
double fnpat_pattern(const double *vars, const FnProg *self);
/* fnpat_pattern at FN_LANES points at once (its FnProg's native4). */
void fnpat_pattern4(const double (*vars)[FN_LANES], const FnProg *self, double *out);
/* pattern_eval(pg, q[i]) into out[i] for n points, the same to the bit,
 * taken together where the pattern allows it: a function pattern through
 * fn_eval3_many, marble's turbulence and bozo's noise as SIMD noise over
 * all the points (a bump normal's four samples, a pattern function's
 * lanes). */
void fnpat_eval_many(const Pigment *pg, const Vec3 *q, int n, double *out);
/* `function { pigment { } }`: self->data's colour at x, y, z as r g b f t. */
void fnpat_pigment(const double *vars, const FnProg *self, double *out);

/* The internal functions that use noise (29, 58, 59, 76, 78; and 77,
 * f_pattern without a pattern, which gives 0), as
 * fn_internal gives the others; NULL for any other number. */
FnNative fnpat_internal(int n, int *nparams);
/* internal function n at FN_LANES points (FnProg.native4), NULL where
 * it has none (it then runs lane by lane). */
FnNative4 fnpat_internal4(int n);
/* Bytes of zeroed memory internal function n keeps for itself in its
 * program's data (0 for most): f_ridged_mf remembers its first call's
 * exponent parameters, as POV-Ray does. */
size_t fnpat_state_size(int n);

#endif
