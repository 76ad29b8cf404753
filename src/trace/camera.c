/* camera.c: a sample position on the image -> a world-space camera ray,
 * for every camera type of POV-Ray 3.7 but the mesh camera (pov-semantics
 * §1.3, §1.4).
 *
 * The camera vectors arrive final (the parser has applied angle, look_at
 * and transforms). Perspective, orthographic, panoramic and spherical use
 * them unnormalised, so their lengths set the field of view; fisheye,
 * omnimax, ultra_wide_angle and the cylinders take only their directions
 * (and read the lengths of right and up as aspect ratios), as POV-Ray does.
 * The resulting direction is made unit length, which the tracer relies on
 * (t is then a distance). Fisheye and omnimax have image positions outside
 * their disc: there is no ray, and the pixel is black and transparent.
 */
#include "trace/camera.h"
#include "appearance/normal.h"
#include "geometry/shapes.h"

#include <math.h>

static const double CAM_PI = 3.14159265358979323846;

/* Rodrigues' rotation of v about the unit axis k by a radians (right-handed,
 * as POV-Ray's axis rotation transform). */
static Vec3 rotate_about(Vec3 v, Vec3 k, double a)
{
	double c = cos(a), s = sin(a);
	return v3add(v3add(v3scale(v, c), v3scale(v3cross(k, v), s)), v3scale(k, v3dot(k, v) * (1 - c)));
}

static Vec3 comb3(double a, Vec3 u, double b, Vec3 v, double c, Vec3 w)
{
	return v3add(v3add(v3scale(u, a), v3scale(v, b)), v3scale(w, c));
}

/* Polar angle phi of (x0, y0) on the disc, as POV-Ray measures it. */
static double disc_phi(double x0, double y0, double rad)
{
	if (rad == 0)
		return 0;
	return x0 < 0 ? CAM_PI - asin(y0 / rad) : asin(y0 / rad);
}

/* Where mesh m's faces start in the running count, and how many it has. */
static int first_face(const MeshCamera *mc, int m)
{
	return m ? mc->total[m - 1] : 0;
}

static int face_count(const MeshCamera *mc, int m)
{
	return mc->total[m] - first_face(mc, m);
}

/* mesh_camera ray k of the sample at (x, y) (POV-Ray's CreateCameraRay):
 * from a face's centroid (methods 0 to 2: one face per pixel, in the order
 * the faces were given) or from the point of the first mesh whose uv holds
 * the pixel's (method 3), along the face's normal (or the smooth normal
 * there), moved by location.z along it and turned round when direction.z
 * is below -EPSILON, then through the mesh's transform. The sample position
 * is clamped to the image and, as in POV-Ray, taken half a pixel up: rows
 * 0 and 1 both use the first row of faces. False where no face is. */
static bool mesh_ray(const Camera *c, double x, double y, int w, int h, int k, Ray *r)
{
	const MeshCamera *mc = &c->mesh;
	x += 0.5;
	y -= 0.5;
	x = fmax(0.0, fmin(x, w - 1.0));
	y = fmax(0.0, fmin(y, h - 1.0));
	const Object *o = NULL;
	long face = -1;
	MeshFaceView f;
	Vec3 org = {0, 0, 0}, dir = {0, 0, 0};
	unsigned long px = (unsigned long)x, py = (unsigned long)y;
	switch (mc->method) {
	case 0: {
		o = mc->meshes[k];
		unsigned long i = py * (unsigned long)w + px;
		int n = face_count(mc, k);
		if (i >= (unsigned long)n)
			return false;
		face = (long)i;
		break;
	}
	case 1: {
		long total = mc->total[mc->nmeshes - 1];
		long i = (long)(py * (unsigned long)w + px) + (long)k * total;
		if (i >= total)
			return false;
		int m = 0;
		while (mc->total[m] <= i)
			m++;
		o = mc->meshes[m];
		face = i - first_face(mc, m);
		break;
	}
	case 2: {
		unsigned long per = (unsigned long)w / (unsigned long)mc->nmeshes;
		unsigned long m = per ? (unsigned long)(x / ((double)w / mc->nmeshes)) : 0;
		if (m >= (unsigned long)mc->nmeshes)
			return false;
		o = mc->meshes[m];
		unsigned long i = py * per + px;
		int n = face_count(mc, (int)m);
		if (i >= (unsigned long)n)
			return false;
		face = (long)i;
		break;
	}
	case 3: {
		double u = (x - 0.5) / w, v = 1.0 - (y + 0.5) / h;
		o = mc->meshes[0];
		int n = face_count(mc, 0);
		unsigned cu = u * 10 < 9 ? (unsigned)(u * 10) : 9, cv = v * 10 < 9 ? (unsigned)(v * 10) : 9;
		const uint32_t *up = &mc->xref[(size_t)cu * mc->xwords];
		const uint32_t *vp = &mc->xref[(size_t)(cv + 10) * mc->xwords];
		for (int wd = 0; wd < mc->xwords && face < 0; wd++) {
			uint32_t both = up[wd] & vp[wd];
			for (int b = 0; b < 32 && both; b++, both >>= 1) {
				if (!(both & 1))
					continue;
				int i = wd * 32 + b;
				if (i >= n)
					break;
				mesh_face_at(o, i, &f);
				double (*t)[2] = f.uv;
				double scale = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
				double b1 = ((t[1][0] - u) * (t[2][1] - v) - (t[2][0] - u) * (t[1][1] - v)) / scale;
				double b2 = ((t[2][0] - u) * (t[0][1] - v) - (t[0][0] - u) * (t[2][1] - v)) / scale;
				double b3 = ((t[0][0] - u) * (t[1][1] - v) - (t[1][0] - u) * (t[0][1] - v)) / scale;
				if (b1 < 0 || b2 < 0 || b3 < 0)
					continue;
				org = v3add(v3add(v3scale(f.p[0], b1), v3scale(f.p[1], b2)), v3scale(f.p[2], b3));
				dir = mc->smooth ? mesh_face_smooth_normal(&f, org) : f.fn;
				face = i;
				break;
			}
		}
		if (face < 0)
			return false;
		break;
	}
	}
	if (mc->method != 3) {
		mesh_face_at(o, (int)face, &f);
		org = v3scale(v3add(v3add(f.p[0], f.p[1]), f.p[2]), 1.0 / 3);
		dir = f.fn;
	}
	org = v3madd(org, dir, c->location.z);
	if (c->direction.z < -1e-10)
		dir = v3neg(dir);
	if (o->xf) {
		org = mat_point(&o->xf->fwd, org);
		dir = mat_normal(&o->xf->inv, dir);
	}
	r->o = org;
	r->d = dir;
	return true;
}

/* The ray with its direction as POV-Ray builds it, before normalising
 * (focal blur scales that length). */
/* A perspective camera's ray direction through (x, y), not normalised. */
static inline Vec3 perspective_dir(const Camera *c, double x, double y, int w, int h)
{
	double u = (x + 0.5) / w;
	double v = (h - 0.5 - y) / h;
	return comb3(1, c->direction, u - 0.5, c->right, v - 0.5, c->up);
}

static bool raw_ray(const Camera *c, double x, double y, int w, int h, Ray *r)
{
	if (c->type == CAM_MESH)
		return mesh_ray(c, x, y, w, h, 0, r);
	/* u runs 0..1 left to right, v 0..1 bottom to top, at pixel centres */
	double u = (x + 0.5) / w;
	double v = (h - 0.5 - y) / h;
	double x0 = u - 0.5, y0 = v - 0.5;
	/* the lengths of right and up only for the cameras that use them
	 * (two square roots on every perspective camera ray otherwise) */
	double rl = 0, ul = 0;
	Vec3 R = c->right, U = c->up, D = c->direction;
	if (c->type != CAM_PERSPECTIVE && c->type != CAM_ORTHOGRAPHIC && c->type != CAM_PANORAMIC &&
	    c->type != CAM_SPHERICAL) {
		rl = v3len(c->right);
		ul = v3len(c->up);
		R = v3norm(R);
		U = v3norm(U);
		D = v3norm(D);
	}
	r->o = c->location;
	switch (c->type) {
	case CAM_PERSPECTIVE:
		r->d = perspective_dir(c, x, y, w, h);
		break;
	case CAM_ORTHOGRAPHIC:
		r->o = comb3(1, c->location, x0, R, y0, U);
		r->d = D;
		break;
	case CAM_FISHEYE: {
		double fx = (2 * u - 1) * rl, fy = (2 * v - 1) * ul;
		double rad = sqrt(fx * fx + fy * fy);
		if (rad > 1)
			return false;
		double phi = disc_phi(fx, fy, rad);
		double theta = rad * c->angle * CAM_PI / 360;
		r->d = comb3(cos(phi) * sin(theta), R, sin(phi) * sin(theta), U, cos(theta), D);
		break;
	}
	case CAM_OMNIMAX: {
		/* POV-Ray's constants: the dome's aspect 1.283458 and its radial
		 * polynomial */
		double aspect = rl / ul;
		double fx = 2 * u - 1, fy = 2 * v - 1;
		if (aspect > 1) {
			if (aspect > 1.283458) {
				fx *= aspect / 1.283458;
				fy = (fy - 1) / 1.283458 + 1;
			} else {
				fy = (fy - 1) / aspect + 1;
			}
		} else {
			fy /= aspect;
		}
		double rad = sqrt(fx * fx + fy * fy);
		if (rad > 1)
			return false;
		double phi = disc_phi(fx, fy, rad);
		double r3 = rad * rad * rad;
		double theta = 1.411269 * rad - 0.09439 * r3 + 0.25674 * r3 * rad * rad;
		double cp = cos(phi), sp = sin(phi), ct = cos(theta), st = sin(theta);
		/* nothing below 45 degrees under the projection axis */
		if (sp * st < tan(135.0 * CAM_PI / 180) * ct)
			return false;
		r->d = comb3(cp * st, R, sp * st, U, ct, D);
		break;
	}
	case CAM_PANORAMIC: {
		double lon = (1 - u) * CAM_PI;
		double lat = CAM_PI / 2 * (2 * v - 1);
		double ty;
		if (fabs(CAM_PI / 2 - fabs(lat)) < 1e-10)
			ty = lat > 0 ? 2e10 : -2e10;
		else
			ty = tan(lat);
		r->d = comb3(cos(lon), R, ty, U, sin(lon), D);
		break;
	}
	case CAM_ULTRA_WIDE_ANGLE: {
		double ax = x0 * c->angle * CAM_PI / 180;
		double ay = y0 * c->angle * (ul / rl) * CAM_PI / 180;
		r->d = comb3(sin(ax), R, sin(ay), U, cos(ax) * cos(ay), D);
		break;
	}
	case CAM_CYLINDER_1: {
		double a = x0 * c->angle * CAM_PI / 180;
		r->d = comb3(sin(a), R, y0 * ul, U, cos(a), D);
		break;
	}
	case CAM_CYLINDER_2: {
		double a = y0 * c->angle * CAM_PI / 180;
		r->d = comb3(x0 * rl, R, sin(a), U, cos(a), D);
		break;
	}
	case CAM_CYLINDER_3: {
		double a = x0 * c->angle * CAM_PI / 180;
		r->d = v3add(v3scale(R, sin(a)), v3scale(D, cos(a)));
		r->o = v3add(c->location, v3scale(U, y0 * ul));
		break;
	}
	case CAM_CYLINDER_4: {
		double a = y0 * c->angle * CAM_PI / 180;
		r->d = v3add(v3scale(U, sin(a)), v3scale(D, cos(a)));
		r->o = v3add(c->location, v3scale(R, x0 * rl));
		break;
	}
	case CAM_MESH:                 /* mesh_ray, above */
		return false;
	case CAM_SPHERICAL: {
		double lat = y0 * c->v_angle * CAM_PI / 180;
		double lon = x0 * c->h_angle * CAM_PI / 180;
		Vec3 d = rotate_about(D, v3norm(R), -lat);
		r->d = rotate_about(d, v3norm(U), lon);
		break;
	}
	}
	return true;
}

/* A camera normal bends the unit direction as a surface normal is bent, at
 * the point (x0, y0, 0) of the image plane (POV-Ray's CreateCameraRay;
 * perspective and orthographic cameras only, where x0 and y0 run -0.5..0.5). */
static Vec3 bend(const Camera *c, Vec3 d, double x, double y, int w, int h)
{
	double x0 = (x + 0.5) / w - 0.5, y0 = (h - 0.5 - y) / h - 0.5;
	return normal_perturb(c->normal, v3norm(d), v3(x0, y0, 0));
}

int camera_rays(const Camera *c)
{
	return c->type == CAM_MESH ? c->mesh.rays : 1;
}

bool camera_ray_k(const Camera *c, double x, double y, int w, int h, int k, Ray *r)
{
	if (!(c->type == CAM_MESH ? mesh_ray(c, x, y, w, h, k, r) : raw_ray(c, x, y, w, h, r)))
		return false;
	if (c->normal)
		r->d = bend(c, r->d, x, y, w, h);
	r->d = v3norm(r->d);
	return true;
}

bool camera_ray(const Camera *c, double x, double y, int w, int h, Ray *r)
{
	if (c->type == CAM_PERSPECTIVE && !c->normal) {
		/* raw_ray's perspective ray without raw_ray: the call, its
		 * switch and the direction's trip through *r were a third of a
		 * plain camera ray's set-up */
		r->o = c->location;
		r->d = v3norm(perspective_dir(c, x, y, w, h));
		return true;
	}
	if (!raw_ray(c, x, y, w, h, r))
		return false;
	if (c->normal)
		r->d = bend(c, r->d, x, y, w, h);
	r->d = v3norm(r->d);
	return true;
}

/* POV-Ray's JitterCameraRay: the eye moves by the lens offset across the
 * plane of up and direction, and the ray turns back so that it meets the
 * unblurred ray on the focal plane. The origin is the camera location plus
 * that offset for every camera type, as in POV-Ray. */
bool camera_lens_ray(const Camera *c, double x, double y, int w, int h, double lx, double ly, Ray *r)
{
	if (!raw_ray(c, x, y, w, h, r))
		return false;
	Vec3 xp = v3norm(v3cross(c->up, c->direction));
	Vec3 yp = v3norm(v3cross(c->direction, xp));
	double rad = c->aperture * 0.5;
	Vec3 defl = v3sub(v3scale(xp, rad * lx), v3scale(yp, rad * ly));
	r->o = v3add(c->location, defl);
	r->d = v3norm(v3sub(v3scale(r->d, c->focal_distance / v3len(c->direction)), defl));
	if (c->normal)
		r->d = v3norm(bend(c, r->d, x, y, w, h));
	return true;
}
