/* normal.h: perturbing a surface normal by a normal block. */
#ifndef SNELL_NORMAL_H
#define SNELL_NORMAL_H

#include "geometry/scene.h"

/* The normal n makes of the unit surface normal N (facing the ray) at world
 * point wp: unit length, as POV-Ray's Perturb_Normal leaves it for the
 * layer. A NULL n returns N. */
Vec3 normal_perturb(const Normal *n, Vec3 N, Vec3 wp);
/* The same at a surface hit whose <u, v, 0> is *uv (NULL: none), for
 * uv_mapping normals (pigment_eval_uv). */
Vec3 normal_perturb_uv(const Normal *n, Vec3 N, Vec3 wp, const Vec3 *uv);

/* A normal into the pattern space of p (through the transforms among its
 * warps, outermost first, as POV-Ray's Warp_Normal) and back (UnWarp_Normal);
 * normalised before and after unless keep_scale. Patterned textures move
 * their entries' normals with these. */
Vec3 normal_warp_into(const Pigment *p, Vec3 n, bool keep_scale);
Vec3 normal_warp_back(const Pigment *p, Vec3 n, bool keep_scale);

#endif
