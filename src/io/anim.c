/* anim.c: POV-Ray 3.7's animation arithmetic, so that a frame of snell's
 * is the frame POV-Ray would render (pov-semantics §11.3).
 *
 * POV-Ray keeps every clock in single precision and passes the predeclared
 * identifiers (clock_delta, frame_number, ...) to the parser as text
 * printed with six significant digits, so a scene reads clock_delta 1/3 as
 * 0.333333 while its clock in frame 2 is (float)(1/3). We reproduce both
 * roundings rather than "improve" them: a scene that tests
 * `clock = initial_clock + clock_delta` must take the branch POV-Ray does.
 * Whether there is an animation at all is POV-Ray's test too: frames 1..1
 * and 0..0 (or none given) are a still whose clock is +K; anything else,
 * even 5..5, is an animation, whose one-frame clock is 0/0 as in POV-Ray.
 */
#include "io/anim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* A subset bound as POV-Ray reads it: 0 or >= 1 is a frame number, a value
 * in (0,1) a fraction of the frames (computed in float, then truncated). */
static int subset_frame(double given, int initial, int final)
{
	float v = (float)given;
	if (v < 0)
		v = 0;
	if (v == 0 || v >= 1)
		return (int)v;
	return (int)((float)(final - initial + 1) * v);
}

void anim_plan(const Options *o, AnimPlan *a)
{
	memset(a, 0, sizeof *a);
	int fi = o->frame_initial_set ? o->frame_initial : 0;
	int ff = o->frame_final_set ? o->frame_final : 0;
	a->active = !((fi == 0 && ff == 0) || (fi == 1 && ff == 1));
	a->initial = o->frame_initial_set ? (o->frame_initial > 0 ? o->frame_initial : 0) : 1;
	int final = o->frame_final_set ? o->frame_final : 1;
	a->final = final > a->initial ? final : a->initial;
	a->step = o->frame_step > 1 ? o->frame_step : 1;
	a->initial_clock = (float)o->clock_initial;
	a->final_clock = (float)o->clock_final;
	if (o->cyclic)
		a->final++;
	a->first = a->initial;
	if (o->subset_start_set) {
		a->first = subset_frame(o->subset_start, a->initial, a->final);
		if (a->first < a->initial)
			a->first = a->initial;
	}
	if (o->subset_end_set) {
		a->last = subset_frame(o->subset_end, a->initial, a->final);
		if (a->last < a->first)
			a->last = a->first;
	} else {
		a->last = o->cyclic ? a->final - 1 : a->final;
	}
	/* float difference, double quotient: POV-Ray's expression */
	a->delta = (double)(a->final_clock - a->initial_clock) / (double)(a->final - a->initial);
	a->digits = 1;
	for (int i = a->final; i >= 10; i /= 10)
		a->digits++;
	if (!a->active) {
		a->first = a->last = 0;
		a->step = 1;
	}
}

int anim_count(const AnimPlan *a)
{
	/* the first frame is always rendered, even past the last (POV-Ray) */
	if (a->last <= a->first)
		return 1;
	return 1 + (a->last - a->first) / a->step;
}

int anim_frame(const AnimPlan *a, int i)
{
	return a->first + i * a->step;
}

/* A value as the parser receives it from POV-Ray's front end: a float,
 * printed with six significant digits and read back. */
static double as_declared(double v)
{
	char buf[64];
	snprintf(buf, sizeof buf, "%g", (double)(float)v);
	return strtod(buf, NULL);
}

double anim_clock_at(const AnimPlan *a, int frame, double offset)
{
	double k = (double)(frame - a->initial) + offset;
	return (double)(float)(a->delta * k + (double)a->initial_clock);
}

void anim_vars(const AnimPlan *a, int frame, FrameVars *fv)
{
	fv->clock = anim_clock_at(a, frame, 0);
	fv->clock_on = true;
	fv->clock_delta = as_declared(a->delta);
	fv->frame_number = as_declared(frame);
	fv->initial_frame = as_declared(a->initial);
	fv->final_frame = as_declared(a->final);
	fv->initial_clock = as_declared(a->initial_clock);
	fv->final_clock = as_declared(a->final_clock);
}

char *anim_name(const char *name, const char *ext, int frame, int digits)
{
	if (strcmp(name, "-") == 0)
		return strdup("-");
	size_t n = strlen(name), keep = n;
	const char *slash = strrchr(name, '/');
	const char *dot = strrchr(name, '.');
	if (ext) {
		size_t k = strlen(ext);
		if (n > k && strcasecmp(name + n - k, ext) == 0)
			keep = n - k;
	} else if (dot && (!slash || dot > slash + 1)) {
		keep = (size_t)(dot - name);
	}
	char num[32];
	int len = snprintf(num, sizeof num, "%0*d", digits, frame);
	char *s = malloc(n + (size_t)len + 1);
	if (!s)
		return NULL;
	memcpy(s, name, keep);
	memcpy(s + keep, num, (size_t)len);
	strcpy(s + keep + len, name + keep);
	return s;
}

/* The working gamma's transfer curve and its inverse (pov-semantics §6.1,
 * as output.c applies it): a legacy scene's values are taken as they are. */
static double srgb_decode(double v)
{
	return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

static double srgb_encode(double v)
{
	return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
}

static double working_to_linear(const WorkingGamma *g, double v)
{
	if (g->legacy || (!g->srgb && g->gamma == 1.0))
		return v;
	if (v <= 0)
		return 0;
	return g->srgb ? srgb_decode(v) : pow(v, g->gamma);
}

static double linear_to_working(const WorkingGamma *g, double v)
{
	if (g->legacy || (!g->srgb && g->gamma == 1.0))
		return v;
	if (v <= 0)
		return 0;
	return g->srgb ? srgb_encode(v) : pow(v, 1.0 / g->gamma);
}

void anim_blur_add(double *acc, const float *img, size_t n, const WorkingGamma *g)
{
	for (size_t i = 0; i < n; i++) {
		for (int c = 0; c < 3; c++)
			acc[i * 4 + c] += working_to_linear(g, img[i * 4 + c]);
		acc[i * 4 + 3] += img[i * 4 + 3];
	}
}

void anim_blur_finish(float *img, const double *acc, size_t n, int count, const WorkingGamma *g)
{
	for (size_t i = 0; i < n; i++) {
		for (int c = 0; c < 3; c++)
			img[i * 4 + c] = (float)linear_to_working(g, acc[i * 4 + c] / count);
		img[i * 4 + 3] = (float)(acc[i * 4 + 3] / count);
	}
}
