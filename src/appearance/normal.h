/* normal.h: perturbing a surface normal by a normal block. */
#ifndef SNELL_NORMAL_H
#define SNELL_NORMAL_H

#include "geometry/scene.h"

/* The normal n makes of the unit surface normal N (facing the ray) at world
 * point wp: unit length, as POV-Ray's Perturb_Normal leaves it for the
 * layer. A NULL n returns N. */
Vec3 normal_perturb(const Normal *n, Vec3 N, Vec3 wp);

#endif
