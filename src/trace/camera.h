/* camera.h: pixel position -> camera ray (pov-semantics §1.3, §1.4). */
#ifndef SNELL_CAMERA_H
#define SNELL_CAMERA_H

#include <stdbool.h>
#include "geometry/scene.h"

/* x, y are sample positions in pixels (the centre of pixel i is i), for an
 * image w by h; row 0 is the top. The direction is normalised. False where
 * the camera has no ray (outside a fisheye's or omnimax's disc): POV-Ray
 * then gives black with transmit 1. */
bool camera_ray(const Camera *c, double x, double y, int w, int h, Ray *r);

/* A mesh_camera shoots several rays per pixel (POV-Ray's rays per pixel):
 * camera_rays says how many (1 for every other camera), camera_ray_k makes
 * ray k (camera_ray is ray 0). The pixel's colour is the mean of the rays
 * that exist; with none it is black with transmit 1. */
int camera_rays(const Camera *c);
bool camera_ray_k(const Camera *c, double x, double y, int w, int h, int k, Ray *r);

/* The same ray through the lens point (lx, ly) of the aperture (the disc
 * of radius 0.5 in lens units, scaled by aperture/2), focused on the focal
 * plane: focal blur. */
bool camera_lens_ray(const Camera *c, double x, double y, int w, int h, double lx, double ly, Ray *r);

#endif
