/* stats.c: the render statistics, printed the way POV-Ray prints them
 * (pov-semantics §10) and written as JSON for tests and benchmarks.
 *
 * Counting happens elsewhere, into per-thread Stats that are summed with
 * stats_add(), so every figure is the same whatever the thread count.
 */
#include <stdio.h>
#include <string.h>
#include "base/stats.h"

const char *const stats_shape_names[SHAPE_COUNT] = {
	[SHAPE_SPHERE] = "Sphere", [SHAPE_PLANE] = "Plane", [SHAPE_BOX] = "Box",
	[SHAPE_CYLINDER] = "Cone/Cylinder", [SHAPE_CONE] = "Cone", [SHAPE_TORUS] = "Torus",
	[SHAPE_DISC] = "Disc", [SHAPE_TRIANGLE] = "Triangle", [SHAPE_MESH] = "Mesh",
	[SHAPE_POLYGON] = "Polygon", [SHAPE_QUADRIC] = "Quadric", [SHAPE_ISOSURFACE] = "Isosurface",
	[SHAPE_CSG_UNION] = "CSG Union", [SHAPE_CSG_MERGE] = "CSG Merge",
	[SHAPE_CSG_INTERSECTION] = "CSG Intersection", [SHAPE_BOUNDING_BOX] = "Bounding Box",
	[SHAPE_CLIP_REGION] = "Clipping Object", [SHAPE_BOUND_REGION] = "Bounding Object",
	[SHAPE_PRISM] = "Prism", [SHAPE_LATHE] = "Lathe", [SHAPE_SOR] = "Surface of Revolution",
	[SHAPE_SUPERELLIPSOID] = "Superellipsoid", [SHAPE_OVUS] = "Ovus", [SHAPE_POLY] = "Quartic/Poly",
	[SHAPE_BLOB] = "Blob", [SHAPE_TEXT] = "True Type Font",
	[SHAPE_HFIELD] = "Height Field",
	[SHAPE_BICUBIC] = "Bicubic Patch", [SHAPE_JULIA] = "Julia Fractal", [SHAPE_SPHERE_SWEEP] = "Sphere Sweep",
	[SHAPE_PARAMETRIC] = "Parametric",
};

const char *const stats_effect_names[FX_COUNT_BITS] = {
	"shadows", "reflection", "refraction", "fresnel", "fade", "area_lights",
	"antialiasing", "transmission", "fog", "sky_sphere", "focal_blur",
	"normals", "radiosity", "media", "motion_blur", "projected_through", "rainbow",
	"area_illumination", "photons", "crand", "iridescence",
	"media_photons", "dispersion", "uv_mapping",
};

void stats_add(Stats *into, const Stats *from)
{
	into->pixels += from->pixels;
	into->samples += from->samples;
	into->rays += from->rays;
	into->camera_rays += from->camera_rays;
	into->saved += from->saved;
	into->shadow_rays += from->shadow_rays;
	into->shadow_hits += from->shadow_hits;
	into->reflected_rays += from->reflected_rays;
	into->total_internal += from->total_internal;
	into->refracted_rays += from->refracted_rays;
	into->transmitted_rays += from->transmitted_rays;
	if (from->max_level > into->max_level)
		into->max_level = from->max_level;
	for (int i = 0; i < SHAPE_COUNT; i++) {
		into->isect_tests[i] += from->isect_tests[i];
		into->isect_hits[i] += from->isect_hits[i];
	}
	into->function_evals += from->function_evals;
	into->normal_perturbs += from->normal_perturbs;
	into->uv_lookups += from->uv_lookups;
	into->rad_queries += from->rad_queries;
	into->rad_gathered += from->rad_gathered;
	into->rad_stored += from->rad_stored;
	into->rad_loaded += from->rad_loaded;
	into->rad_reused += from->rad_reused;
	into->rad_rays += from->rad_rays;
	into->media_samples += from->media_samples;
	into->media_intervals += from->media_intervals;
	into->subframes += from->subframes;
	into->projected_tests += from->projected_tests;
	into->rainbow_rays += from->rainbow_rays;
	into->area_lit_samples += from->area_lit_samples;
	into->photons_shot += from->photons_shot;
	into->photons_stored += from->photons_stored;
	into->photon_gathers += from->photon_gathers;
	into->photons_loaded += from->photons_loaded;
	into->media_photons_stored += from->media_photons_stored;
	into->media_photon_gathers += from->media_photon_gathers;
	into->dispersed_rays += from->dispersed_rays;
}

static void rule(FILE *out)
{
	for (int i = 0; i < 76; i++)
		fputc('-', out);
	fputc('\n', out);
}

void stats_print(FILE *out, const Stats *st, const StatsReport *rep)
{
	rule(out);
	fprintf(out, "Render Statistics%s\n", rep->partial ? " (Partial Image Rendered)" : "");
	fprintf(out, "Image Resolution %d x %d\n", rep->width, rep->height);
	rule(out);
	double spp = st->pixels ? (double)st->samples / (double)st->pixels : 0;
	fprintf(out, "Pixels:  %15.0f   Samples: %15.0f   Smpls/Pxl: %.2f\n",
	        (double)st->pixels, (double)st->samples, spp);
	fprintf(out, "Rays:    %15.0f   Saved:   %15.0f   Max Level: %d/%d\n",
	        (double)st->rays, (double)st->saved, st->max_level, rep->max_trace_level);
	rule(out);
	fprintf(out, "Ray->Shape Intersection          Tests       Succeeded  Percentage\n");
	rule(out);
	for (int i = 0; i < SHAPE_COUNT; i++) {
		if (!st->isect_tests[i])
			continue;
		double pct = 100.0 * (double)st->isect_hits[i] / (double)st->isect_tests[i];
		fprintf(out, "%-22s  %14.0f  %14.0f  %8.2f\n", stats_shape_names[i],
		        (double)st->isect_tests[i], (double)st->isect_hits[i], pct);
	}
	rule(out);
	if (st->shadow_rays)
		fprintf(out, "Shadow Ray Tests:   %15.0f   Succeeded:       %15.0f\n",
		        (double)st->shadow_rays, (double)st->shadow_hits);
	if (st->reflected_rays) {
		fprintf(out, "Reflected Rays:     %15.0f", (double)st->reflected_rays);
		if (st->total_internal)
			fprintf(out, "   Total Internal:  %15.0f", (double)st->total_internal);
		fputc('\n', out);
	}
	if (st->refracted_rays)
		fprintf(out, "Refracted Rays:     %15.0f\n", (double)st->refracted_rays);
	if (st->transmitted_rays)
		fprintf(out, "Transmitted Rays:   %15.0f\n", (double)st->transmitted_rays);
	if (st->function_evals)
		fprintf(out, "Function evaluations: %13.0f\n", (double)st->function_evals);
	if (st->normal_perturbs)
		fprintf(out, "Normals perturbed:    %13.0f\n", (double)st->normal_perturbs);
	if (st->uv_lookups)
		fprintf(out, "UV lookups:           %13.0f\n", (double)st->uv_lookups);
	if (st->rad_queries) {
		fprintf(out, "Radiosity Queries:  %15.0f   Reused:          %15.0f\n",
		        (double)st->rad_queries, (double)st->rad_reused);
		fprintf(out, "Radiosity Samples:  %15.0f   Cached:          %15.0f\n",
		        (double)st->rad_gathered, (double)st->rad_stored);
		fprintf(out, "Radiosity Rays:     %15.0f\n", (double)st->rad_rays);
		if (st->rad_loaded)
			fprintf(out, "Radiosity Loaded:   %15.0f\n", (double)st->rad_loaded);
	}
	if (st->photons_shot) {
		fprintf(out, "Photons Shot:       %15.0f   Stored:          %15.0f\n",
		        (double)st->photons_shot, (double)st->photons_stored);
		fprintf(out, "Photon Gathers:     %15.0f\n", (double)st->photon_gathers);
	}
	if (st->photons_loaded) {
		fprintf(out, "Photons Loaded:     %15.0f\n", (double)st->photons_loaded);
		fprintf(out, "Photon Gathers:     %15.0f\n", (double)st->photon_gathers);
	}
	if (st->dispersed_rays)
		fprintf(out, "Dispersed Rays:     %15.0f\n", (double)st->dispersed_rays);
	if (st->media_photons_stored)
		fprintf(out, "Media Photons:      %15.0f   Gathers:         %15.0f\n",
		        (double)st->media_photons_stored, (double)st->media_photon_gathers);
	if (st->subframes)
		fprintf(out, "Motion blur subframes: %12.0f\n", (double)st->subframes);
	if (st->media_samples)
		fprintf(out, "Media Intervals:    %15.0f   Media Samples:   %15.0f\n",
		        (double)st->media_intervals, (double)st->media_samples);
	if (rep->effects) {
		fprintf(out, "Effects:           ");
		for (int i = 0; i < FX_COUNT_BITS; i++)
			if (rep->effects & (1u << i))
				fprintf(out, " %s", stats_effect_names[i]);
		fputc('\n', out);
	}
	fprintf(out, "Time: parse %.3f s, build %.3f s, trace %.3f s\n",
	        rep->parse_s, rep->build_s, rep->trace_s);
	rule(out);
}

static void json_counts(FILE *f, const char *key, const uint64_t *v)
{
	fprintf(f, "  \"%s\": {", key);
	int first = 1;
	for (int i = 0; i < SHAPE_COUNT; i++) {
		if (!v[i])
			continue;
		fprintf(f, "%s\"%s\": %llu", first ? "" : ", ", stats_shape_names[i],
		        (unsigned long long)v[i]);
		first = 0;
	}
	fprintf(f, "},\n");
}

int stats_write_json(const char *path, const Stats *st, const StatsReport *rep)
{
	char tmp[4096];
	if (snprintf(tmp, sizeof tmp, "%s.tmp", path) >= (int)sizeof tmp)
		return -1;
	FILE *f = fopen(tmp, "w");
	if (!f)
		return -1;
	fprintf(f, "{\n");
	fprintf(f, "  \"width\": %d,\n  \"height\": %d,\n", rep->width, rep->height);
	fprintf(f, "  \"partial\": %s,\n", rep->partial ? "true" : "false");
	fprintf(f, "  \"pixels\": %llu,\n", (unsigned long long)st->pixels);
	fprintf(f, "  \"samples\": %llu,\n", (unsigned long long)st->samples);
	fprintf(f, "  \"rays\": %llu,\n", (unsigned long long)st->rays);
	fprintf(f, "  \"camera_rays\": %llu,\n", (unsigned long long)st->camera_rays);
	fprintf(f, "  \"saved\": %llu,\n", (unsigned long long)st->saved);
	fprintf(f, "  \"shadow_rays\": %llu,\n", (unsigned long long)st->shadow_rays);
	fprintf(f, "  \"shadow_hits\": %llu,\n", (unsigned long long)st->shadow_hits);
	fprintf(f, "  \"reflected_rays\": %llu,\n", (unsigned long long)st->reflected_rays);
	fprintf(f, "  \"total_internal\": %llu,\n", (unsigned long long)st->total_internal);
	fprintf(f, "  \"refracted_rays\": %llu,\n", (unsigned long long)st->refracted_rays);
	fprintf(f, "  \"transmitted_rays\": %llu,\n", (unsigned long long)st->transmitted_rays);
	fprintf(f, "  \"function_evals\": %llu,\n", (unsigned long long)st->function_evals);
	fprintf(f, "  \"normal_perturbs\": %llu,\n", (unsigned long long)st->normal_perturbs);
	fprintf(f, "  \"uv_lookups\": %llu,\n", (unsigned long long)st->uv_lookups);
	fprintf(f, "  \"rad_queries\": %llu,\n", (unsigned long long)st->rad_queries);
	fprintf(f, "  \"rad_gathered\": %llu,\n", (unsigned long long)st->rad_gathered);
	fprintf(f, "  \"rad_stored\": %llu,\n", (unsigned long long)st->rad_stored);
	fprintf(f, "  \"rad_loaded\": %llu,\n", (unsigned long long)st->rad_loaded);
	fprintf(f, "  \"rad_reused\": %llu,\n", (unsigned long long)st->rad_reused);
	fprintf(f, "  \"rad_rays\": %llu,\n", (unsigned long long)st->rad_rays);
	fprintf(f, "  \"media_samples\": %llu,\n", (unsigned long long)st->media_samples);
	fprintf(f, "  \"media_intervals\": %llu,\n", (unsigned long long)st->media_intervals);
	fprintf(f, "  \"subframes\": %llu,\n", (unsigned long long)st->subframes);
	fprintf(f, "  \"projected_tests\": %llu,\n", (unsigned long long)st->projected_tests);
	fprintf(f, "  \"rainbow_rays\": %llu,\n", (unsigned long long)st->rainbow_rays);
	fprintf(f, "  \"area_lit_samples\": %llu,\n", (unsigned long long)st->area_lit_samples);
	fprintf(f, "  \"photons_shot\": %llu,\n", (unsigned long long)st->photons_shot);
	fprintf(f, "  \"photons_stored\": %llu,\n", (unsigned long long)st->photons_stored);
	fprintf(f, "  \"photon_gathers\": %llu,\n", (unsigned long long)st->photon_gathers);
	fprintf(f, "  \"photons_loaded\": %llu,\n", (unsigned long long)st->photons_loaded);
	fprintf(f, "  \"media_photons_stored\": %llu,\n", (unsigned long long)st->media_photons_stored);
	fprintf(f, "  \"media_photon_gathers\": %llu,\n", (unsigned long long)st->media_photon_gathers);
	fprintf(f, "  \"dispersed_rays\": %llu,\n", (unsigned long long)st->dispersed_rays);
	fprintf(f, "  \"max_level\": %d,\n", st->max_level);
	fprintf(f, "  \"max_trace_level\": %d,\n", rep->max_trace_level);
	fprintf(f, "  \"effects\": [");
	int first = 1;
	for (int i = 0; i < FX_COUNT_BITS; i++)
		if (rep->effects & (1u << i)) {
			fprintf(f, "%s\"%s\"", first ? "" : ", ", stats_effect_names[i]);
			first = 0;
		}
	fprintf(f, "],\n");
	json_counts(f, "isect_tests", st->isect_tests);
	/* hits are listed for the same kinds as tests */
	fprintf(f, "  \"isect_hits\": {");
	first = 1;
	for (int i = 0; i < SHAPE_COUNT; i++) {
		if (!st->isect_tests[i])
			continue;
		fprintf(f, "%s\"%s\": %llu", first ? "" : ", ", stats_shape_names[i],
		        (unsigned long long)st->isect_hits[i]);
		first = 0;
	}
	fprintf(f, "},\n");
	fprintf(f, "  \"parse_s\": %.6f,\n  \"build_s\": %.6f,\n  \"trace_s\": %.6f,\n",
	        rep->parse_s, rep->build_s, rep->trace_s);
	fprintf(f, "  \"image_load_cpu_s\": %.6f\n", rep->image_load_cpu_s);
	fprintf(f, "}\n");
	int bad = ferror(f);
	if (fclose(f) != 0 || bad) {
		remove(tmp);
		return -1;
	}
	if (rename(tmp, path) != 0) {
		remove(tmp);
		return -1;
	}
	return 0;
}
