/* spline.h: POV-Ray's splines, S(t) for a sorted list of (t, vector)
 * entries, and the spline functions made of them. */
#ifndef SNELL_SPLINE_H
#define SNELL_SPLINE_H

#include "geometry/function.h"

/* cubic_spline is POV-Ray's Catmull-Rom. */
typedef enum { SPL_LINEAR = 1, SPL_QUADRATIC, SPL_NATURAL, SPL_CUBIC } SplineKind;

typedef struct {
	double t;
	double v[5];
	double coeff[5];           /* natural splines: second derivatives */
} SplineEntry;

typedef struct Spline {
	SplineKind kind;
	int n;                     /* entries, sorted by t, at least 1 */
	int terms;                 /* components its values have, 2..5 */
	SplineEntry *e;
} Spline;

/* Put (t, v) in its place; an entry at the same t is replaced. e must have
 * room for one more entry. */
void spline_insert(Spline *s, double t, const double v[5]);
/* After the last insert or change of kind: the natural spline's
 * coefficients (work: room for 4 n doubles). */
void spline_finish(Spline *s, double *work);
/* S(t): all five components into out (the first `terms` are its value). */
void spline_eval(const Spline *s, double t, double out[5]);
/* `function { spline { } }`: self->data is the spline, vars[0] its t. */
void spline_fn(const double *vars, const FnProg *self, double *out);

#endif
