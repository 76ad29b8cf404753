/* atmosphere.h: what a ray meets besides surfaces: the sky (sky_sphere and
 * background) where it hits nothing, and fog along its way (atmosphere.c). */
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

#endif
