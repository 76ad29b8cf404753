/* stats.h: render statistics. Each render thread counts into its own Stats
 * and the totals are summed at the end, so counts are the same for any
 * thread count. The figures are those POV-Ray prints (pov-semantics §10),
 * plus the list of effects the scene analysis switched on. */
#ifndef SNELL_STATS_H
#define SNELL_STATS_H

#include <stdint.h>
#include <stdio.h>
#include <stdbool.h>

enum {
	SHAPE_SPHERE, SHAPE_PLANE, SHAPE_BOX, SHAPE_CYLINDER, SHAPE_CONE, SHAPE_TORUS,
	SHAPE_DISC, SHAPE_TRIANGLE, SHAPE_MESH, SHAPE_POLYGON, SHAPE_QUADRIC, SHAPE_ISOSURFACE,
	SHAPE_CSG_UNION, SHAPE_CSG_MERGE, SHAPE_CSG_INTERSECTION,
	SHAPE_BOUNDING_BOX,
	SHAPE_CLIP_REGION, SHAPE_BOUND_REGION,
	SHAPE_PRISM, SHAPE_LATHE, SHAPE_SOR, SHAPE_SUPERELLIPSOID, SHAPE_OVUS,
	SHAPE_POLY, SHAPE_BLOB, SHAPE_TEXT, SHAPE_HFIELD,  /* clipped_by and bounded_by tests */
	SHAPE_BICUBIC, SHAPE_JULIA, SHAPE_SPHERE_SWEEP, SHAPE_PARAMETRIC,
	SHAPE_COUNT
};
extern const char *const stats_shape_names[SHAPE_COUNT];

/* Effect bits found live by the scene analysis. */
enum {
	FX_SHADOWS = 1 << 0, FX_REFLECTION = 1 << 1, FX_REFRACTION = 1 << 2,
	FX_FRESNEL = 1 << 3, FX_FADE = 1 << 4, FX_AREA_LIGHTS = 1 << 5,
	FX_ANTIALIASING = 1 << 6, FX_TRANSMISSION = 1 << 7,
	FX_FOG = 1 << 8, FX_SKY_SPHERE = 1 << 9, FX_FOCAL_BLUR = 1 << 10,
	FX_NORMALS = 1 << 11, FX_RADIOSITY = 1 << 12, FX_MEDIA = 1 << 13,
	FX_MOTION_BLUR = 1 << 14, FX_PROJECTED_THROUGH = 1 << 15, FX_RAINBOW = 1 << 16,
	FX_AREA_ILLUMINATION = 1 << 17, FX_PHOTONS = 1 << 18, FX_CRAND = 1 << 19, FX_IRID = 1 << 20,
	FX_MEDIA_PHOTONS = 1 << 21, FX_DISPERSION = 1 << 22,
	FX_UV_MAPPING = 1 << 23,
	FX_COUNT_BITS = 24
};
extern const char *const stats_effect_names[FX_COUNT_BITS];

typedef struct Stats {
	uint64_t pixels, samples;
	uint64_t rays;                 /* every call of the ray tracer */
	uint64_t camera_rays;
	uint64_t saved;                /* cut by adc_bailout */
	uint64_t shadow_rays;          /* shadow ray tests (POV: Shadow Ray Tests) */
	uint64_t shadow_hits;          /* tests that found a blocker */
	uint64_t reflected_rays, total_internal;
	uint64_t refracted_rays, transmitted_rays;
	int max_level;                 /* deepest level reached */
	uint64_t isect_tests[SHAPE_COUNT], isect_hits[SHAPE_COUNT];
	uint64_t function_evals;       /* user-function runs by shapes' root finders (isosurface) */
	uint64_t normal_perturbs;      /* layer normals bent by a normal block */
	uint64_t uv_lookups;           /* hits whose uv was found (uv_mapping) */
	/* radiosity (trace/radiosity.c): ambient queries, samples gathered
	 * (and of those kept in the cache: pretrace only), queries answered
	 * from the cache, sample rays shot */
	uint64_t rad_queries, rad_gathered, rad_stored, rad_reused, rad_rays;
	uint64_t rad_loaded;           /* samples read from the cache file (+RFI) */
	uint64_t media_samples, media_intervals;   /* POV-Ray's Media Samples and Intervals */
	uint64_t subframes;            /* --motion-blur: scenes rendered into the frame (0: none) */
	uint64_t projected_tests;      /* shadow rays tested against a projected_through object */
	uint64_t rainbow_rays;         /* rays a rainbow coloured */
	uint64_t area_lit_samples;     /* area_illumination: area-light samples shaded one by one */
	/* photons (trace/photons.c): shot, stored in the map, gathers made;
	 * read from a load_file instead of shot (surface and media maps) */
	uint64_t photons_shot, photons_stored, photon_gathers, photons_loaded;
	/* photons in media: stored in the media map, gathers by media samples */
	uint64_t media_photons_stored, media_photon_gathers;
	uint64_t dispersed_rays;       /* refractions split into dispersion bands */
} Stats;

void stats_add(Stats *into, const Stats *from);

typedef struct StatsReport {
	int width, height, max_trace_level;
	unsigned effects;
	double parse_s, build_s, trace_s;
	double image_load_cpu_s;   /* CPU time spent loading OpenImageIO */
	bool partial;
} StatsReport;

/* POV-Ray-style block to `out`; JSON to a file (written atomically). */
void stats_print(FILE *out, const Stats *st, const StatsReport *rep);
int stats_write_json(const char *path, const Stats *st, const StatsReport *rep);

#endif
