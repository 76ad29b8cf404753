/* pigment.h: evaluating a pigment at a world-space point. */
#ifndef SNELL_PIGMENT_H
#define SNELL_PIGMENT_H

#include <stdbool.h>
#include "geometry/scene.h"

/* The five-channel colour of p at world point wp (NULL p = black). */
Colour pigment_eval(const Pigment *p, Vec3 wp);
/* The same at a surface hit: uv (NULL: none) is the hit's <u, v, 0>, what
 * uv_mapping pigments are evaluated at. Without one they see the point's
 * x and y, as POV-Ray's default uv is. */
Colour pigment_eval_uv(const Pigment *p, Vec3 wp, const Vec3 *uv);

/* Could p yield a colour with nonzero filter or transmit anywhere? Used by
 * the scene analysis to tell opaque objects from see-through ones. */
bool pigment_can_transmit(const Pigment *p);

#endif
