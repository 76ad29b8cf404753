/* media.h: participating media along one ray segment (POV-Ray 3.7's
 * ComputeMedia, interior/media.cpp). */
#ifndef SNELL_MEDIA_H
#define SNELL_MEDIA_H

#include <stdint.h>
#include "geometry/scene.h"
#include "base/stats.h"
#include "trace/photons.h"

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
	/* photons in media: the map each sample of a lit ray gathers from
	 * (NULL: none) and its settings */
	const PhotonMap *mmap;
	const PhotonSettings *ps;
	/* the photon pass: its random numbers come from POV-Ray's table in
	 * turn (one sequence for the pass) instead of from the ray */
	PhotonRand *seq;
} MediaEnv;

/* col, the light leaving r->o + depth r->d toward r->o, as it arrives at
 * r->o through the n media ms (r->d unit). A shadow ray only loses light
 * to extinction. */
Colour media_apply(const MediaEnv *e, const Media *const *ms, int n, const Ray *r, double depth,
                   Colour col, bool shadow);

/* A photon ray's segment through media with photons on (POV-Ray's
 * ComputeMediaAndDepositPhotons): photons are left along it, a step of
 * spread x distance x factor apart (at most max_steps per interval), and
 * the colour is what comes out the far end. depth0 is the distance the
 * photon travelled before r->o; deposit() receives each photon's place,
 * its distance past r->o and its colour as the light shines it. */
typedef struct {
	bool parallel;
	double spread, depth0, factor, jitter;
	int max_steps;
	void (*deposit)(void *user, Vec3 p, double dist, RGB col);
	void *user;
} MediaPhotonPass;

RGB media_deposit(const MediaEnv *e, const Media *const *ms, int n, const Ray *r, double depth,
                  RGB col, const MediaPhotonPass *pp);

#endif
