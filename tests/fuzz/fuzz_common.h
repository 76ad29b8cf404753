/* fuzz_common.h: what both libFuzzer targets share.
 *
 * The front end reads scenes only from files (parse_scene takes an
 * Options naming opt->input), so each input is written to a private file
 * in /dev/shm and parsed from there: the fuzzer exercises exactly the path
 * a user's file takes, including the reading code. Loops are bounded far
 * below the default so that `#while (1)` is a quick error, not a timeout.
 */
#ifndef SNELL_FUZZ_COMMON_H
#define SNELL_FUZZ_COMMON_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/diag.h"
#include "io/options.h"
#include "lang/parser.h"
#include "trace/render.h"
#include "trace/trace.h"

static char fuzz_path[64];

static int fuzz_write_input(const uint8_t *data, size_t size)
{
	if (!fuzz_path[0])
		snprintf(fuzz_path, sizeof fuzz_path, "/dev/shm/snell-fuzz-%ld.pov", (long)getpid());
	FILE *f = fopen(fuzz_path, "wb");
	if (!f)
		return -1;
	size_t put = fwrite(data, 1, size, f);
	fclose(f);
	return put == size ? 0 : -1;
}

/* Parse the input as a scene with a tiny image and bounded loops; NULL when
 * the scene was rejected (the message went to stderr). */
static Scene *fuzz_parse(const uint8_t *data, size_t size, Options *o, int w, int h)
{
	opt_init(o);
	if (fuzz_write_input(data, size) != 0)
		return NULL;
	o->input = strdup(fuzz_path);
	o->width = w;
	o->height = h;
	o->max_iterations = 20000;
	o->quiet_all = 1;
	return parse_scene(o);
}

/* Render the scene at w x h on one thread (method 1 antialiasing when
 * antialias), trace depth capped at 4 so that a deep mirror box cannot make
 * one input slow. */
/* A radiosity cache file for fuzz_render to load (+RFI), or NULL. */
static const char *fuzz_rad_load;

static inline void fuzz_render(Scene *s, int w, int h, bool antialias)
{
	if (s->settings.max_trace_level > 4)
		s->settings.max_trace_level = 4;
	TraceOptions topt = {.quality = 9, .rad_file = fuzz_rad_load, .rad_load = fuzz_rad_load != NULL};
	Tracer *tr = tracer_new(s, &topt);
	RenderParams p = {0};
	p.width = w;
	p.height = h;
	p.x1 = w - 1;
	p.y1 = h - 1;
	p.method = 1;
	p.threshold = 0.3;
	p.depth = 2;
	p.jitter_amount = 1.0;
	p.aa_exponent = 1.0;
	p.threads = 1;
	p.antialias = antialias;
	Stats st;
	memset(&st, 0, sizeof st);
	free(render_image(tr, &s->camera, &p, &st));
	tracer_free(tr);
}

static void fuzz_done(Options *o)
{
	opt_free(o);
	diag_reset();
	unlink(fuzz_path);
}

#endif
