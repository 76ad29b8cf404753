/* trace.h: the recursive Whitted tracer (trace.c) and its scene analysis.
 *
 * tracer_new() looks at the built scene once and decides which effects are
 * live; trace_camera_ray() then follows one camera ray through reflections
 * and refractions and returns its unclipped colour (rgb) and transmit (t,
 * for alpha output). Tracing never allocates and never writes shared state:
 * all counting goes to the caller's Stats.
 */
#ifndef SNELL_TRACE_H
#define SNELL_TRACE_H

#include <stdio.h>
#include "geometry/scene.h"
#include "base/stats.h"

typedef struct Tracer Tracer;

typedef struct TraceOptions {
	int quality;                   /* +Q, 9 */
	bool alpha;                    /* +UA: background transmit kept */
	bool schlick;                  /* snell-only: Schlick instead of exact Fresnel */
	int threads;                   /* tracer_new may use this many (0 = 1) */
	/* the radiosity cache file (+RF, default object.rca): read before the
	 * pretrace (+RFI), written after it (+RFO) */
	const char *rad_file;
	bool rad_load, rad_save;
} TraceOptions;

Tracer *tracer_new(const Scene *s, const TraceOptions *opt);
void tracer_free(Tracer *t);
unsigned tracer_effects(const Tracer *t);        /* FX_* bits */

/* Trace one camera ray; `log`, when not NULL, receives the ray tree
 * (--trace-pixel). */
Colour trace_camera_ray(const Tracer *t, Ray r, Stats *st, FILE *log);

/* With radiosity: POV-Ray's pretrace over a width x height image through
 * `cam`, once (later calls do nothing); it fills the tracer's radiosity
 * cache on the calling thread, before any render thread starts. Without
 * radiosity it does nothing. */
void tracer_pretrace(const Tracer *t, const Camera *cam, int width, int height, Stats *st);

#endif
