/* atmosphere.h: what a ray meets besides surfaces: the sky (sky_sphere and
 * background) where it hits nothing, and fog and rainbows along its way
 * (atmosphere.c). */
#ifndef SNELL_ATMOSPHERE_H
#define SNELL_ATMOSPHERE_H

#include <stdbool.h>
#include "geometry/scene.h"

/* The depth POV-Ray gives a ray that hits nothing (its BOUND_HUGE): fog
 * along such a ray is measured over this distance. */
#define ATMO_MISS_DEPTH 2.0e10

/* ComputeSky: the colour of a ray with unit direction d that hits nothing.
 * alpha_bg keeps the background's filter and transmit (+UA camera rays);
 * legacy is the pre-3.7 formula. */
Colour atmo_sky(const Scene *s, Vec3 d, bool alpha_bg, bool legacy);

/* ComputeFog: every fog of the scene applied to `col`, the colour arriving
 * along r (unit direction) from `depth` away. */
Colour atmo_fog(const Scene *s, const Ray *r, double depth, Colour col);

/* ComputeRainbow: the scene's rainbows over `col`, the colour arriving
 * along r from `depth` away; `u` is the jitter's uniform number in [0,1)
 * for each rainbow in turn (u(k, user)). The number of rainbows that
 * coloured the ray goes to *n. */
Colour atmo_rainbow(const Scene *s, const Ray *r, double depth, Colour col,
                    double (*u)(int k, void *user), void *user, int *n);

#endif
