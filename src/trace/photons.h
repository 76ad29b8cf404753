/* photons.h: POV-Ray 3.7's photon map (photons.c): where photons are shot,
 * how they are stored, sorted into a kd-tree and gathered.
 *
 * The tracer (trace.c) follows each photon through the scene; this module
 * knows nothing of surfaces. photon_shoot() walks POV-Ray's grid of
 * directions from one light over one target's bounding sphere and hands
 * each photon ray to a callback; photon_store() keeps one photon where the
 * tracer says it lands; photon_map_build() balances the kd-tree and picks
 * the gather radius as POV-Ray does; photon_gather() then answers, for a
 * surface point, the photons that light it. Shooting runs on one thread in
 * a fixed order (lights, then targets, in scene order), with POV-Ray's own
 * random table, so the map is the same whatever the thread count; after
 * photon_map_build() the map is read-only.
 */
#ifndef SNELL_PHOTONS_H
#define SNELL_PHOTONS_H

#include <stdint.h>
#include "geometry/scene.h"
#include "base/stats.h"

/* One photon as POV-Ray keeps it: single-precision position, colour in
 * RGBE, the kd-tree split axis, and the direction it came from in two
 * signed bytes (angles in units of pi/127). */
typedef struct Photon {
	float loc[3];
	unsigned char rgbe[4];
	unsigned char axis;
	signed char theta, phi;
} Photon;

typedef struct PhotonMap {
	Photon *ph;
	int n, cap;
	bool failed;                   /* an allocation failed: photons were lost */
	double min_rad;                /* gather radius (estimated if not given) */
	double rad_step;               /* added by the one expansion step */
	int steps;                     /* gathers at most (POV-Ray: 2) */
	float (*box)[6];               /* per kd node: its subtree's bounds (lo, hi); NULL: none */
	/* photon counts over a coarse grid of the map's bounds, summed from
	 * the low corner (NULL: none): a gather whose box of cells holds no
	 * photon answers nothing without walking the tree */
	float *xyz;                    /* the positions again, packed, for the leaf scans */
	int32_t *sum;
	int gn[3];                     /* cells per axis */
	double glo[3], ginv;           /* the grid's low corner, 1 / cell side */
} PhotonMap;

/* The shooting loop's random numbers: POV-Ray's table of 32768 uniform
 * doubles, read in turn (one sequence for the whole shooting pass). */
typedef struct PhotonRand {
	int index;
} PhotonRand;

/* The next number of the sequence (it steps before it reads). */
double photon_rand_next(PhotonRand *r);

/* One photon ray, for the tracer to follow. Returns whether the ray hit
 * the target (POV-Ray's hitObject, for autostop). */
typedef bool (*PhotonRayFn)(void *ctx, Vec3 origin, Vec3 dir, RGB colour, double spread);

/* Shoot photons from l toward a target whose world bounding box is
 * [lo, hi] with spacing multiplier density. */
void photon_shoot(const PhotonSettings *ps, const Light *l, Vec3 lo, Vec3 hi, double density,
                  PhotonRand *rnd, PhotonRayFn fn, void *ctx, Stats *st);

/* Keep a photon at p that arrived from `from` with colour col. */
void photon_store(PhotonMap *m, Vec3 p, Vec3 from, RGB col);

/* Sort the surface map m and the media map (NULL: none) into POV-Ray's
 * kd-trees and choose their gather radii. */
void photon_map_build(PhotonMap *m, PhotonMap *media, const PhotonSettings *ps);
void photon_map_free(PhotonMap *m);

/* The photon file of save_file and load_file: POV-Ray 3.7's layout (its
 * kd-tree order, so a loaded map is not sorted again). photon_map_save
 * writes both built maps (media may be NULL: an empty map) and returns 0
 * or an errno value. photon_map_load fills the empty maps m and media
 * (NULL: its photons are skipped) from the bytes of a file the parser
 * checked, and chooses their gather radii as photon_map_build does;
 * false when memory runs out. */
int photon_map_save(const PhotonMap *m, const PhotonMap *media, const char *path);
bool photon_map_load(PhotonMap *m, PhotonMap *media, const PhotonSettings *ps, const unsigned char *b,
                     size_t len);

/* Most photons a gather may hold (the gather maximum is capped to it). */
#define PHOTON_GATHER_MAX 4096

/* The photons around p (N: the surface normal the gather is flattened
 * along; zero for a media map's round gather), by POV-Ray's adaptive gather; out must hold ps->gather_max
 * entries. Returns the count; *radius gets the radius they were found in. */
int photon_gather(const PhotonMap *m, const PhotonSettings *ps, Vec3 p, Vec3 N,
                  const Photon **out, double *radius);

/* A photon's colour and the unit direction toward where it came from. */
RGB photon_colour(const Photon *ph);
Vec3 photon_direction(const Photon *ph);

#endif
