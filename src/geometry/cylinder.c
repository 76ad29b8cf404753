/* cylinder.c: cylinder { A, B, r [open] } and cone { A, rA, B, rB [open] }.
 *
 * One shape covers both: along the unit axis U from A (z = 0) to B (z = L)
 * the radius is rho(z) = rA + k z, with k = 0 for a cylinder. The side is
 * the quadric |q|^2 = rho(z)^2, q being the part of (P - A) across the
 * axis; the caps are discs at the two ends. POV-Ray solves in a canonical
 * unit cylinder/cone reached through a matrix; we stay in the object's own
 * coordinates, which keeps the numbers at their real scale, and express
 * POV-Ray's canonical inside tolerances (1e-10 of the radius and of the
 * length) as the same relative margins.
 *
 * Precision: the quadratic is solved with its origin moved to the point of
 * the ray nearest the shape's centre, so a far-away camera does not cancel
 * the answer away, and every side hit is projected back onto the surface by
 * one Newton step so that secondary rays start on it.
 */
#include "geometry/shapes.h"
#include "base/stats.h"

enum { PART_SIDE, PART_CAP_A, PART_CAP_B };

typedef struct {
	Vec3 a, b, u;        /* ends and unit axis a -> b */
	double len;
	double ra, rb, k;    /* radius at a, at b, slope d rho / dz */
	bool open, cylinder;
	/* POV-Ray's canonical frame for the inside test: the big radius and
	 * the axial length that the canonical unit space maps to 1 */
	double rbig, zscale;
	double size;
} Cone;

static double rho_at(const Cone *c, double z) { return c->ra + c->k * z; }

/* implicit side function f = |q|^2 - rho^2 and its gradient at w = P - A */
static double side_f(const Cone *c, Vec3 w, Vec3 *grad)
{
	double z = v3dot(w, c->u);
	Vec3 q = v3madd(w, c->u, -z);
	double rho = rho_at(c, z);
	if (grad) *grad = v3scale(v3madd(q, c->u, -rho * c->k), 2.0);
	return v3dot(q, q) - rho * rho;
}

static int push(Isect *out, int n, int max, const Object *o, double t, int part, Vec3 p)
{
	if (n >= max) return n;
	out[n].t = t;
	out[n].obj = o;
	out[n].part = part;
	out[n].p_local = p;
	return n + 1;
}

static int cone_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                          Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Cone *c = o->data;
	double lim = fmax(tmin, shape_self_t(r, c->size));
	double dd = v3dot(r->d, r->d);
	if (!(dd > 0)) return 0;
	int n = 0;

	/* Move the origin next to the shape so the coefficients stay small. */
	Vec3 mid = v3scale(v3add(c->a, c->b), 0.5);
	double ts = v3dot(v3sub(mid, r->o), r->d) / dd;
	Vec3 w = v3sub(v3madd(r->o, r->d, ts), c->a);
	double wz = v3dot(w, c->u), dz = v3dot(r->d, c->u);
	Vec3 wq = v3madd(w, c->u, -wz), dq = v3madd(r->d, c->u, -dz);
	double rho = rho_at(c, wz);
	double qa = v3dot(dq, dq) - c->k * c->k * dz * dz;
	double qb = v3dot(wq, dq) - c->k * dz * rho;
	double qc = v3dot(wq, wq) - rho * rho;
	double t0 = 0, t1 = 0;
	int nr = shape_quadratic(qa, qb, qc, &t0, &t1);
	double roots[2] = {t0, t1};
	for (int i = 0; i < nr; i++) {
		double t = ts + roots[i];
		if (!(t > lim && t < tmax)) continue;
		Vec3 p = v3madd(r->o, r->d, t);
		Vec3 g;
		Vec3 pw = v3sub(p, c->a);
		double f = side_f(c, pw, &g);
		double gg = v3dot(g, g);
		if (gg > 0) {
			p = v3madd(p, g, -f / gg);
			pw = v3sub(p, c->a);
		}
		double z = v3dot(pw, c->u);
		if (z < 0 || z > c->len) continue;
		n = push(out, n, max, o, t, PART_SIDE, p);
	}

	if (!c->open && dz != 0) {
		for (int e = 0; e < 2; e++) {
			Vec3 ctr = e ? c->b : c->a;
			double rad = e ? c->rb : c->ra;
			if (rad == 0) continue;
			double t = v3dot(v3sub(ctr, r->o), c->u) / dz;
			if (!(t > lim && t < tmax)) continue;
			Vec3 p = v3madd(r->o, r->d, t);
			p = v3madd(p, c->u, -v3dot(v3sub(p, ctr), c->u));
			Vec3 q = v3sub(p, ctr);
			if (v3dot(q, q) > rad * rad) continue;
			n = push(out, n, max, o, t, e ? PART_CAP_B : PART_CAP_A, p);
		}
	}
	return n;
}

static Vec3 cone_normal(const Object *o, const Isect *h)
{
	const Cone *c = o->data;
	if (h->part == PART_CAP_A) return v3neg(c->u);
	if (h->part == PART_CAP_B) return c->u;
	Vec3 g;
	side_f(c, v3sub(h->p_local, c->a), &g);
	double l = v3len(g);
	if (!(l > 0)) {
		/* the tip of a cone: any direction is as good; take the axis */
		return c->k > 0 ? v3neg(c->u) : c->u;
	}
	return v3scale(g, 1.0 / l);
}

/* POV-Ray's test in its canonical space, where the big radius and the
 * tip-to-big-end length are 1: closed shapes exclude a 1e-10 skin, open
 * ones include it. */
static bool cone_inside(const Object *o, Vec3 p)
{
	const Cone *c = o->data;
	double margin = c->open ? 1e-10 : -1e-10;
	Vec3 w = v3sub(p, c->a);
	double z = v3dot(w, c->u);
	Vec3 q = v3madd(w, c->u, -z);
	double rho = rho_at(c, z) / c->rbig;
	double w2 = v3dot(q, q) / (c->rbig * c->rbig);
	if (z / c->zscale < -margin || (c->len - z) / c->zscale < -margin) return false;
	if (c->cylinder) return w2 <= 1.0 + margin;
	return w2 <= rho * rho + margin;
}

static bool cone_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Cone *c = o->data;
	Vec3 ext = v3(sqrt(fmax(0, 1 - c->u.x * c->u.x)), sqrt(fmax(0, 1 - c->u.y * c->u.y)),
	              sqrt(fmax(0, 1 - c->u.z * c->u.z)));
	Vec3 ea = v3scale(ext, fabs(c->ra)), eb = v3scale(ext, fabs(c->rb));
	Vec3 la = v3sub(c->a, ea), ha = v3add(c->a, ea);
	Vec3 lb = v3sub(c->b, eb), hb = v3add(c->b, eb);
	*lo = v3(fmin(la.x, lb.x), fmin(la.y, lb.y), fmin(la.z, lb.z));
	*hi = v3(fmax(ha.x, hb.x), fmax(ha.y, hb.y), fmax(ha.z, hb.z));
	return true;
}

/* POV-Ray's bounding box, which min_extent and max_extent show (the BVH
 * takes the tight one above): the canonical box [-1, 1]^2 x [dist, 1]
 * mapped to the world by the canonical frame (scale by the big radius and
 * the length from the apex, turn z onto the axis about <-u.y, u.x, 0>,
 * move to the origin) and then by the object's transform, boxed by its
 * eight corners. POV-Ray recomputes it so after every transform, so a
 * slanted or rotated cylinder's box is wider than the tight one but
 * narrower than the box of its box. */
static bool cone_extent(const Object *o, const Mat4 *xf, Vec3 *lo, Vec3 *hi)
{
	const Cone *c = o->data;
	/* POV-Ray's apex is the first point and its frame runs from the
	 * second; a cone's bigger end becomes the apex */
	Vec3 base = c->b, up = v3scale(c->u, -1.0);
	double r = fabs(c->ra), len = c->len, dist = 0.0;
	if (!c->cylinder && fabs(c->ra - c->rb) >= 1e-10) {
		double rs = c->rb, rl = c->ra;
		if (rl < rs) {
			base = c->a;
			up = c->u;
			rl = c->rb;
			rs = c->ra;
		}
		double tmpf = rs * len / (rl - rs), tlen = tmpf + len;
		r = rl;
		if ((rl - rs) * len / tlen >= 1e-10) {
			base = v3madd(base, up, -tmpf);
			len = tlen;
			dist = tmpf / tlen;
		}
	}
	/* the rotation of z onto up (POV-Ray's Compute_Axis_Rotation_Transform) */
	Vec3 n;
	double uz = up.z;
	if (fabs(up.z) > 1.0 - 1e-10) {
		n = v3(1, 0, 0);
		uz = up.z < 0 ? -1.0 : 1.0;
	} else {
		n = v3norm(v3(-up.y, up.x, 0));
	}
	double ang = acos(uz), cs = cos(ang), sn = sin(ang);
	double m[3][3] = {
		{n.x * n.x + cs * (1 - n.x * n.x), n.x * n.y * (1 - cs) + n.z * sn, n.x * n.z * (1 - cs) - n.y * sn},
		{n.x * n.y * (1 - cs) - n.z * sn, n.y * n.y + cs * (1 - n.y * n.y), n.y * n.z * (1 - cs) + n.x * sn},
		{n.x * n.z * (1 - cs) + n.y * sn, n.y * n.z * (1 - cs) - n.x * sn, n.z * n.z + cs * (1 - n.z * n.z)},
	};
	/* the canonical box as POV-Ray stores it: float corner and lengths */
	float llz = (float)dist, lenz = (float)(1.0 - dist);
	*lo = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
	*hi = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
	for (int i = 1; i <= 8; i++) {
		double p[3] = {(i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (double)llz + ((i & 4) ? (double)lenz : 0.0)};
		p[0] *= r;
		p[1] *= r;
		p[2] *= len;
		double w[3];
		for (int k = 0; k < 3; k++)
			w[k] = p[0] * m[0][k] + p[1] * m[1][k] + p[2] * m[2][k];
		Vec3 q = v3(w[0] + base.x, w[1] + base.y, w[2] + base.z);
		if (xf)
			q = mat_point(xf, q);
		*lo = v3(fmin(lo->x, q.x), fmin(lo->y, q.y), fmin(lo->z, q.z));
		*hi = v3(fmax(hi->x, q.x), fmax(hi->y, q.y), fmax(hi->z, q.z));
	}
	return true;
}

static const ShapeOps cylinder_ops = {
	.kind = SHAPE_CYLINDER,
	.intersect = cone_intersect,
	.normal = cone_normal,
	.inside = cone_inside,
	.bounds = cone_bounds,
	.extent = cone_extent,
};

static const ShapeOps cone_ops = {
	.kind = SHAPE_CONE,
	.intersect = cone_intersect,
	.normal = cone_normal,
	.inside = cone_inside,
	.bounds = cone_bounds,
	.extent = cone_extent,
};

static Object *make(Scene *s, Vec3 a, double ra, Vec3 b, double rb, bool open, bool cyl)
{
	Vec3 axis = v3sub(b, a);
	double len = v3len(axis);
	/* POV-Ray rejects |B - A| < 1e-10 absolutely; we reject only a true
	 * zero-length axis relative to the coordinates, so tiny cones work. */
	if (!(len > 1e-15 * fmax(shape_maxabs(a), shape_maxabs(b))) || len == 0) return NULL;
	Cone *c = arena_alloc(&s->arena, sizeof *c);
	c->a = a;
	c->b = b;
	c->u = v3scale(axis, 1.0 / len);
	c->len = len;
	c->open = open;
	if (!cyl) {
		/* POV-Ray's two tests for "really a cylinder": equal radii, and a
		 * taper so slight that it vanishes in canonical space */
		double big = fmax(ra, rb), small = fmin(ra, rb);
		if (fabs(ra - rb) < 1e-10) {
			cyl = true;
			ra = rb;      /* POV-Ray keeps the second (apex) radius */
		} else if ((big - small) * (big - small) / big < 1e-10) {
			cyl = true;
			ra = rb = big;  /* tested after its swap: the apex is the big end */
		}
	}
	c->cylinder = cyl;
	c->ra = ra;
	c->rb = rb;
	c->k = cyl ? 0 : (rb - ra) / len;
	if (cyl) {
		c->rbig = fabs(rb);
		c->zscale = len;
	} else {
		c->rbig = fmax(fabs(ra), fabs(rb));
		c->zscale = c->rbig / fabs(c->k);
	}
	if (!(c->rbig > 0)) c->rbig = 1;      /* zero radius: never hit; keep inside finite */
	c->size = fmax(fmax(shape_maxabs(a), shape_maxabs(b)), fmax(len, c->rbig));
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = cyl ? &cylinder_ops : &cone_ops;
	o->data = c;
	return o;
}

Object *cylinder_new(Scene *s, Vec3 a, Vec3 b, double r, bool open)
{
	return make(s, a, r, b, r, open, true);
}

Object *cone_new(Scene *s, Vec3 a, double ra, Vec3 b, double rb, bool open)
{
	return make(s, a, ra, b, rb, open, false);
}

void cone_set_open(Scene *s, Object *o, bool open)
{
	if (o->ops != &cone_ops && o->ops != &cylinder_ops) return;
	Cone *c = arena_dup(&s->arena, o->data, sizeof(Cone));
	c->open = open;
	o->data = c;
}
