/* anim.h: POV-Ray 3.7's animation: which frames are rendered, with which
 * clock and identifiers, and under which file names. */
#ifndef SNELL_ANIM_H
#define SNELL_ANIM_H

#include <stdbool.h>
#include "io/options.h"
#include <stddef.h>
#include "io/options.h"
#include "io/output.h"

typedef struct {
	bool active;                   /* an animation; else one still, +K's clock */
	int initial, final;            /* the frame range (final + 1 when cyclic, as POV-Ray) */
	int first, last, step;         /* the frames rendered: first, first+step, ... <= last */
	int digits;                    /* digits of `final`, for the file names */
	float initial_clock, final_clock;
	double delta;                  /* clock per frame */
} AnimPlan;

/* The plan for the options (after opt_finish). */
void anim_plan(const Options *o, AnimPlan *a);
/* How many frames the plan renders (at least 1), and the i-th's number. */
int anim_count(const AnimPlan *a);
int anim_frame(const AnimPlan *a, int i);
/* What the scene sees in frame `frame`, rounded as POV-Ray rounds it. */
void anim_vars(const AnimPlan *a, int frame, FrameVars *fv);
/* The clock `offset` frame intervals after frame `frame`'s (motion blur's
 * subframes), in POV-Ray's single precision. */
double anim_clock_at(const AnimPlan *a, int frame, double offset);
/* `name` (an output or statistics file) numbered for a frame: the number,
 * zero-padded to `digits`, goes before the extension `ext` if the name
 * ends with it (case-insensitively), else at the end; "-" stays "-".
 * Returns a malloc'd string, NULL when out of memory. */
char *anim_name(const char *name, const char *ext, int frame, int digits);

/* Motion blur: add a subframe's picture (n pixels of r, g, b, transmit in
 * the working gamma g) to acc in linear light; then write the average of
 * `count` subframes back into img, in the working gamma again. */
void anim_blur_add(double *acc, const float *img, size_t n, const WorkingGamma *g);
void anim_blur_finish(float *img, const double *acc, size_t n, int count, const WorkingGamma *g);

#endif
