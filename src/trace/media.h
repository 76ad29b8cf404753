/* media.h: participating media along one ray segment (POV-Ray 3.7's
 * ComputeMedia, interior/media.cpp). */
#ifndef SNELL_MEDIA_H
#define SNELL_MEDIA_H

#include <stdint.h>
#include "geometry/scene.h"
#include "base/stats.h"

/* The light of l reaching point p, after shadows (black if none), and the
 * unit direction from p toward it: the tracer's shadow machinery, given to
 * the media code for scattering. */
typedef RGB (*MediaLightFn)(void *user, const Light *l, Vec3 p, Vec3 *to_light);

typedef struct {
	const Scene *scene;
	Stats *st;
	MediaLightFn light;            /* NULL: no light scatters (shadow rays) */
	void *user;
	uint64_t seed;                 /* method 1 and jitter: a pure function of it and the ray */
	/* the lights that scatter: those of the object the segment ends on, as
	 * for its surface (light_group: its group's lights, and the global
	 * ones unless no_global); group 0 and no_global false where it ends on
	 * nothing */
	int group;
	bool no_global;
} MediaEnv;

/* col, the light leaving r->o + depth r->d toward r->o, as it arrives at
 * r->o through the n media ms (r->d unit). A shadow ray only loses light
 * to extinction. */
Colour media_apply(const MediaEnv *e, const Media *const *ms, int n, const Ray *r, double depth,
                   Colour col, bool shadow);

#endif
