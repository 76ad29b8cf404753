/* camera.c: a sample position on the image -> a world-space camera ray
 * (pov-semantics §1.3).
 *
 * The camera vectors arrive final (the parser has applied angle, look_at
 * and transforms), and their lengths set the field of view, so they are used
 * unnormalised; only the resulting direction is made unit length, which the
 * tracer relies on (t is then a distance).
 */
#include "trace/camera.h"

Ray camera_ray(const Camera *c, double x, double y, int w, int h)
{
	double x0 = (x + 0.5) / w - 0.5;
	double y0 = 0.5 - (y + 0.5) / h;
	Ray r;
	if (c->type == CAM_ORTHOGRAPHIC) {
		r.o = v3add(c->location, v3add(v3scale(c->right, x0), v3scale(c->up, y0)));
		r.d = v3norm(c->direction);
	} else {
		r.o = c->location;
		r.d = v3norm(v3add(c->direction, v3add(v3scale(c->right, x0), v3scale(c->up, y0))));
	}
	return r;
}
