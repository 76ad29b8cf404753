/* clip.h: clipped_by and bounded_by, as scene.c's object-level geometry
 * applies them (clip.c). */
#ifndef SNELL_CLIP_H
#define SNELL_CLIP_H

#include "geometry/scene.h"

struct Stats;

/* A deep copy of o's clip and bound lists into c (a copy of o), keeping
 * them one list when they were linked. */
void clip_copy(Scene *s, Object *c, const Object *o);
/* Move o's clip and bound objects with o. */
void clip_transform(Scene *s, Object *o, const Transform *t);
/* POV-Ray's tests before a ray reaches the shape (r in world space): the
 * narrowed box (has_box) must be entered within (tmin, tmax), and every
 * bound must be crossed somewhere along the ray or hold its origin. */
bool clip_ray_may_hit(const Object *o, const Ray *r, double tmin, double tmax, struct Stats *st);
/* Keep the crossings whose world point lies inside every clip; returns the
 * new count. */
int clip_filter(const Object *o, const Ray *r, Isect *out, int n, struct Stats *st);
/* Is the world point p inside every clip object of o? */
bool clip_contains(const Object *o, Vec3 p);
/* What POV-Ray does as a top-level object joins the scene: the bound of a
 * shape it finds cheap to intersect is dropped (its box stays narrowed). */
void clip_link_top(Object *o);

#endif
