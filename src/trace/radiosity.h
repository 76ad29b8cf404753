/* radiosity.h: POV-Ray 3.7's radiosity (radiosity.c): an irradiance cache
 * filled by a pretrace and read by the final render.
 *
 * The tracer (trace.c) asks rad_ambient() for the light gathered at a
 * surface point wherever POV-Ray's ComputeLightedTexture would; the cache
 * answers from nearby samples or gathers a new one by tracing sample rays
 * back through the tracer's RadTraceFn. rad_pretrace() runs POV-Ray's
 * pretrace passes over the image on one thread, in a fixed order; after
 * it the cache is read-only, so the final render may use any number of
 * threads and still draws the same picture.
 */
#ifndef SNELL_RADIOSITY_H
#define SNELL_RADIOSITY_H

#include "geometry/scene.h"
#include "base/stats.h"

typedef struct RadCache RadCache;

/* POV-Ray's per-ray radiosity state (its TraceTicket fields). */
typedef struct RadTicket {
	int depth;                     /* radiosity bounce of the current ray */
	float quality;                 /* how good the cached light under this ray was */
	float imp_queried;             /* importance a sample ray needs; < 0: no test */
	float imp_found;               /* importance of what it hit */
} RadTicket;

/* One sample ray, traced by the tracer: origin p (on the surface), unit
 * direction d, started at trace level `level` with max_trace_level `mtl`,
 * weight and adc_bailout as given. Returns its colour; *dist is the
 * distance to what it hit (INFINITY: nothing). The tracer keeps `tk` (its
 * own RadTicket, the one passed to rad_ambient) up to date. */
typedef RGB (*RadTraceFn)(void *ctx, Vec3 p, Vec3 d, int level, int mtl, double weight,
                          double adc, double *dist);

RadCache *rad_new(const RadiositySettings *rs, Vec3 camera);
void rad_free(RadCache *rc);

/* The gathered light at p (rawN: the surface normal facing the ray, N:
 * the perturbed one), already scaled by brightness and gray_threshold.
 * weight: how much this ambient can still matter (POV-Ray's weight times
 * the largest contribution). */
RGB rad_ambient(RadCache *rc, RadTraceFn fn, void *ctx, RadTicket *tk, Vec3 p, Vec3 rawN,
                Vec3 N, double weight, Stats *st);

/* Is the cache being filled (the pretrace is running)? Pretrace camera
 * rays need no direct light: only what they gather matters. */
bool rad_in_pretrace(const RadCache *rc);

/* Pretrace passes over a width x height image: trace_pixel(ctx, x, y)
 * traces one camera ray at image position (x, y). */
void rad_pretrace(RadCache *rc, int width, int height,
                  void (*trace_pixel)(void *ctx, double x, double y), void *ctx);

/* Highest radiosity depth that still gathers (recursion_limit). */
int rad_recursion_limit(const RadCache *rc);

/* ---- the cache file (+RFI, +RFO: radiosity_file.c) ----------------------- */

/* One cached sample as the cache file holds it. */
typedef struct RadFileSample {
	Vec3 p, n, to_near;            /* point, normal, direction to its nearest hit */
	RGB ill;                       /* the gathered light */
	double hm, nearest;            /* harmonic mean and smallest ray length */
	int depth;                     /* bounce depth, 0-based */
} RadFileSample;

/* Add a sample read from a file to the cache, before the pretrace, with
 * quality 1 as POV-Ray does; false when its depth is beyond the
 * recursion limit (it could never be reused) or memory runs out. */
bool rad_add_loaded(RadCache *rc, const RadFileSample *s);
/* The samples in the cache, in the order they were added (the loaded
 * ones first); `i` from 0 to rad_sample_count() - 1. */
int rad_sample_count(const RadCache *rc);
void rad_sample_get(const RadCache *rc, int i, RadFileSample *out);

/* +RFI: read the cache file `name` into the cache (before the pretrace);
 * a missing file or lines that are not samples are warnings, as POV-Ray
 * goes on without them. Returns whether the file was read. */
bool rad_file_load(RadCache *rc, const char *name, Stats *st);
/* The cache file's samples from `text` (len bytes, for the fuzzer and
 * rad_file_load): the number loaded; bad lines are warnings at `name`. */
int rad_file_parse(RadCache *rc, const char *name, const char *text, size_t len);
/* +RFO: write the samples from index `from` on to `name`, appended when
 * `append`; a file that cannot be written is a warning. */
void rad_file_save(const RadCache *rc, const char *name, int from, bool append);

#endif
