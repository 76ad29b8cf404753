/* render.h: the pixel loop. Turns a Tracer and a Camera into a float image,
 * with POV-Ray's antialiasing methods, in tiles handed to threads. */
#ifndef SNELL_RENDER_H
#define SNELL_RENDER_H

#include <signal.h>
#include <stdbool.h>
#include "geometry/scene.h"
#include "base/stats.h"
#include "trace/trace.h"

typedef struct RenderParams {
	int width, height;
	int x0, x1, y0, y1;            /* window to render, inclusive pixel indices */
	bool antialias;
	int method;                    /* 1 or 2 */
	double threshold;
	int depth;
	bool jitter;
	double jitter_amount;
	double aa_exponent;            /* working gamma / Antialias_Gamma, for colour differences */
	int threads;                   /* >= 1 */
	bool progress;                 /* progress line on stderr */
} RenderParams;

/* Set by the signal handler; the render stops at the next tile. */
extern volatile sig_atomic_t render_interrupted;

/* Render into a newly allocated width*height*4 float buffer (linear rgb and
 * transmit, unclipped; pixels outside the window are 0). Returns NULL if
 * interrupted or out of memory. Counters are summed into *st. */
float *render_image(const Tracer *tr, const Camera *cam, const RenderParams *p, Stats *st);

/* Print the ray tree of one pixel's centre sample to `log`. */
void render_trace_pixel(const Tracer *tr, const Camera *cam, const RenderParams *p,
                        int x, int y, FILE *log);

#endif
