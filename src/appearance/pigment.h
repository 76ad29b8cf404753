/* pigment.h: evaluating a pigment at a world-space point. */
#ifndef SNELL_PIGMENT_H
#define SNELL_PIGMENT_H

#include <stdbool.h>
#include "geometry/scene.h"

/* The five-channel colour of p at world point wp (NULL p = black). */
Colour pigment_eval(const Pigment *p, Vec3 wp);

/* Could p yield a colour with nonzero filter or transmit anywhere? Used by
 * the scene analysis to tell opaque objects from see-through ones. */
bool pigment_can_transmit(const Pigment *p);

#endif
