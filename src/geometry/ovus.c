/* ovus.c: ovus { r_bottom, r_top }: an egg made of two spheres (the bottom
 * one at the origin, the top one centred at y = r_bottom) joined by a
 * piece of a spindle torus tangent to both, with POV-Ray's construction of
 * the joining circle (its radius, centre and the heights where the pieces
 * meet).
 *
 * The torus piece is the quartic in t of a torus whose tube circle is
 * centred at distance -H from the axis; of its roots only those on that
 * (inner, spindle) sheet and between the two joining heights count. The
 * quartic is solved like torus.c's, on the part of the ray inside the
 * bounding sphere, with the origin moved to the middle of it.
 */
#include "geometry/shapes.h"
#include "geometry/roots.h"
#include "base/stats.h"

typedef struct {
	double rb, rt;                 /* bottom and top radius */
	double rc, v, hpos;            /* joining circle: radius, centre height, centre distance */
	double ybot, ytop;             /* the torus piece lies in ybot < y < ytop */
} Ovus;

enum { OV_BOTTOM, OV_TOP, OV_TORUS };

/* The hit point, placed exactly on its piece's surface: its sphere, or
 * the tube around the joining circle, so that a ray leaving it does not
 * meet the surface again at once. */
static Vec3 on_surface(const Ovus *ov, Vec3 p, int part)
{
	Vec3 c;
	double rad;
	if (part == OV_BOTTOM) {
		c = v3(0, 0, 0);
		rad = ov->rb;
	} else if (part == OV_TOP) {
		c = v3(0, ov->rb, 0);
		rad = ov->rt;
	} else {
		double rho = sqrt(p.x * p.x + p.z * p.z);
		if (!(rho > 0))
			return p;
		c = v3(-ov->hpos * p.x / rho, ov->v, -ov->hpos * p.z / rho);
		rad = ov->rc;
	}
	Vec3 d = v3sub(p, c);
	double l = v3len(d);
	return l > 0 ? v3madd(c, d, rad / l) : p;
}

static void push(Isect *out, int *n, int max, const Object *o, const Ray *r, double t, int part)
{
	if (*n >= max) return;
	out[*n].t = t;
	out[*n].obj = o;
	out[*n].p_local = on_surface(o->data, v3madd(r->o, r->d, t), part);
	out[*n].part = part;
	out[*n].u = 0;
	(*n)++;
}

static int sphere_roots(Vec3 o, Vec3 d, Vec3 c, double rad, double *t)
{
	double dl = v3len(d);
	Vec3 dn = v3scale(d, 1 / dl);
	Vec3 f = v3sub(o, c);
	double b = v3dot(f, dn);
	Vec3 perp = v3madd(f, dn, -b);
	double disc = rad * rad - v3dot(perp, perp);
	if (!(disc > 0)) return 0;
	double cc = v3dot(f, f) - rad * rad;
	double q = -(b + copysign(sqrt(disc), b));
	double t0 = q != 0 ? cc / q : 0, t1 = q;
	t[0] = fmin(t0, t1) / dl;
	t[1] = fmax(t0, t1) / dl;
	return 2;
}

static int ovus_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                          Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Ovus *ov = o->data;
	double size = ov->rb + ov->rt;
	double lim = fmax(tmin, shape_root_self_t(r, size));
	int n = 0;
	double t[2];
	if (sphere_roots(r->o, r->d, v3(0, 0, 0), ov->rb, t))
		for (int i = 0; i < 2; i++)
			if (t[i] > lim && t[i] < tmax && r->o.y + t[i] * r->d.y < ov->ybot)
				push(out, &n, max, o, r, t[i], OV_BOTTOM);
	if (sphere_roots(r->o, r->d, v3(0, ov->rb, 0), ov->rt, t))
		for (int i = 0; i < 2; i++)
			if (t[i] > lim && t[i] < tmax && r->o.y + t[i] * r->d.y > ov->ytop)
				push(out, &n, max, o, r, t[i], OV_TOP);
	/* the torus, in a frame centred on its centre (0, v, 0) */
	double dl = v3len(r->d);
	Vec3 dn = v3scale(r->d, 1 / dl);
	Vec3 P = v3sub(r->o, v3(0, ov->v, 0));
	double R = ov->hpos, rr = ov->rc;
	double bound = R + rr;
	double ts = -v3dot(P, dn);
	Vec3 q = v3madd(P, dn, ts);
	double h2 = bound * bound - v3dot(q, q);
	if (!(h2 > 0))
		return n;
	double h = sqrt(h2) * (1 + 1e-9) + 1e-12 * bound;
	double qq = v3dot(q, q), beta = v3dot(q, dn);
	double gamma = qq + R * R - rr * rr;
	double e = dn.x * dn.x + dn.z * dn.z, f = q.x * dn.x + q.z * dn.z, g = q.x * q.x + q.z * q.z;
	double R4 = 4 * R * R;
	double c[5] = {
		gamma * gamma - R4 * g,
		4 * beta * gamma - 2 * R4 * f,
		4 * beta * beta + 2 * gamma - R4 * e,
		4 * beta,
		1,
	};
	double roots[4];
	int nr = roots_in(c, 4, -h, h, roots);
	for (int i = 0; i < nr; i++) {
		double tt = (ts + roots[i]) / dl;
		if (!(tt > lim && tt < tmax))
			continue;
		Vec3 p = v3madd(r->o, r->d, tt);
		if (!(p.y > ov->ybot && p.y < ov->ytop))
			continue;
		double rho = sqrt(p.x * p.x + p.z * p.z);
		double inner = (rho + R) * (rho + R) + (p.y - ov->v) * (p.y - ov->v) - rr * rr;
		double outer = (rho - R) * (rho - R) + (p.y - ov->v) * (p.y - ov->v) - rr * rr;
		if (fabs(inner) <= fabs(outer))
			push(out, &n, max, o, r, tt, OV_TORUS);
	}
	return n;
}

static Vec3 ovus_normal(const Object *o, const Isect *h)
{
	const Ovus *ov = o->data;
	Vec3 p = h->p_local;
	Vec3 nrm;
	if (h->part == OV_BOTTOM) {
		nrm = p;
	} else if (h->part == OV_TOP) {
		nrm = v3sub(p, v3(0, ov->rb, 0));
	} else {
		double rho = sqrt(p.x * p.x + p.z * p.z);
		double k = rho > 0 ? 1 + ov->hpos / rho : 1;
		nrm = v3(p.x * k, p.y - ov->v, p.z * k);
	}
	double l = v3len(nrm);
	return l > 0 ? v3scale(nrm, 1 / l) : v3(0, 1, 0);
}

static bool ovus_inside(const Object *o, Vec3 p)
{
	const Ovus *ov = o->data;
	if (v3dot(p, p) < ov->rb * ov->rb)
		return true;
	Vec3 q = v3sub(p, v3(0, ov->rb, 0));
	if (v3dot(q, q) < ov->rt * ov->rt)
		return true;
	if (p.y > ov->ybot && p.y < ov->ytop) {
		double rho = sqrt(p.x * p.x + p.z * p.z);
		double d = (rho + ov->hpos) * (rho + ov->hpos) + (p.y - ov->v) * (p.y - ov->v);
		if (d < ov->rc * ov->rc)
			return true;
	}
	return false;
}

static bool ovus_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Ovus *ov = o->data;
	double big = fmax(ov->rc - ov->hpos, fmax(ov->rb, ov->rt));
	*lo = v3(-big, -ov->rb, -big);
	*hi = v3(big, ov->rb + ov->rt, big);
	return true;
}

/* uv_mapping's uv (POV-Ray's Ovus::CalcUV): as a sphere's, about the
 * point half the top radius above the origin (POV-Ray's choice, whatever
 * the radii). */
static bool ovus_hit_uv(const Object *o, const Isect *h, double uv[2])
{
	const Ovus *ov = o->data;
	Vec3 d = v3sub(h->p_local, v3(0, ov->rt / 2, 0));
	double len = v3len(d);
	uv[0] = uv[1] = 0;
	if (len == 0)
		return true;
	d = v3scale(d, 1 / len);
	uv[0] = shape_uv_turn(d.x, d.z);
	uv[1] = 0.5 + asin(d.y) / 3.14159265358979323846;
	return true;
}

static const ShapeOps ovus_ops = {
	.kind = SHAPE_OVUS,
	.intersect = ovus_intersect,
	.normal = ovus_normal,
	.inside = ovus_inside,
	.bounds = ovus_bounds,
	.hit_uv = ovus_hit_uv,
};

Object *ovus_new(Scene *sc, double rb, double rt)
{
	if (rt >= 2 * rb)
		return sphere_new(sc, v3(0, rb, 0), rt);
	Ovus *ov = arena_alloc(&sc->arena, sizeof *ov);
	ov->rb = rb;
	ov->rt = rt;
	if (rb > rt) {
		ov->rc = 2 * rb;
		ov->v = 2 * rt - rb - rt * rt / (2 * rb);
		ov->hpos = sqrt(rb * rb - ov->v * ov->v);
		ov->ybot = -ov->v;
		ov->ytop = (rb - ov->v) * rt / (ov->rc - rt) + rb;
	} else {
		ov->rc = 2 * rt;
		ov->v = -2 * rt + rb + 1.5 * rt * rt / rb;
		ov->hpos = sqrt(rt * rt - (ov->v - rb) * (ov->v - rb));
		ov->ytop = 2 * rb - ov->v;
		ov->ybot = -ov->v * rb / (ov->rc - rb);
	}
	Object *o = arena_alloc(&sc->arena, sizeof *o);
	o->ops = &ovus_ops;
	o->data = ov;
	return o;
}
