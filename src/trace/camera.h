/* camera.h: pixel position -> camera ray (pov-semantics §1.3). */
#ifndef SNELL_CAMERA_H
#define SNELL_CAMERA_H

#include "geometry/scene.h"

/* x, y are sample positions in pixels (the centre of pixel i is i), for an
 * image w by h; row 0 is the top. The direction is normalised. */
Ray camera_ray(const Camera *c, double x, double y, int w, int h);

#endif
