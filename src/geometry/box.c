/* box.c: the axis-aligned box { A, B }.
 *
 * The slab method: each axis cuts the ray into an interval, and the box is
 * their intersection. The face a crossing belongs to is the slab that set
 * the interval's end; when two slabs end at (nearly) the same distance the
 * ray crossed an edge, and like POV-Ray we credit the face the ray meets
 * most head-on, which keeps corner pixels from picking a sideways normal.
 * Hit points are snapped onto their face so that a ray leaving the surface
 * starts exactly on it. The surface counts as inside (POV-Ray).
 */
#include "geometry/shapes.h"
#include "base/stats.h"

typedef struct { Vec3 lo, hi; double size; } Box;

static double comp(Vec3 v, int i) { return i == 0 ? v.x : i == 1 ? v.y : v.z; }

static void set_comp(Vec3 *v, int i, double x)
{
	if (i == 0) v->x = x;
	else if (i == 1) v->y = x;
	else v->z = x;
}

/* part encodes the face: axis*2 + (1 for the high side). */
static int box_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                         Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Box *b = o->data;
	double ta[3], tb[3], ad[3];
	int fa[3], fb[3];
	double t0 = -INFINITY, t1 = INFINITY;

	for (int i = 0; i < 3; i++) {
		double d = comp(r->d, i), p = comp(r->o, i);
		double lo = comp(b->lo, i), hi = comp(b->hi, i);
		ad[i] = fabs(d);
		if (d == 0) {
			if (p < lo || p > hi) return 0;
			ta[i] = -INFINITY;
			tb[i] = INFINITY;
			fa[i] = fb[i] = -1;
			continue;
		}
		double inv = 1.0 / d;
		ta[i] = (lo - p) * inv;
		tb[i] = (hi - p) * inv;
		fa[i] = 2 * i;
		fb[i] = 2 * i + 1;
		if (ta[i] > tb[i]) {
			double tt = ta[i]; ta[i] = tb[i]; tb[i] = tt;
			fa[i] = 2 * i + 1;
			fb[i] = 2 * i;
		}
		if (ta[i] > t0) t0 = ta[i];
		if (tb[i] < t1) t1 = tb[i];
	}
	if (!(t0 <= t1)) return 0;

	/* Slab ends closer than `tie` mean the ray crossed an edge: pick the
	 * face it meets most head-on. */
	double tie = 1e-12 * (b->size + shape_maxabs(r->o)) / (v3len(r->d) + 1e-300);
	int f0 = -1, f1 = -1;
	double w0 = -1, w1 = -1;
	for (int i = 0; i < 3; i++) {
		if (fa[i] < 0) continue;
		if (ta[i] >= t0 - tie && ad[i] > w0) { f0 = fa[i]; w0 = ad[i]; }
		if (tb[i] <= t1 + tie && ad[i] > w1) { f1 = fb[i]; w1 = ad[i]; }
	}
	if (f1 < 0) return 0;

	double lim = tmin;
	double self = shape_self_t(r, b->size);
	if (self > lim) lim = self;
	int n = 0;
	double ts[2] = {t0, t1};
	int fs[2] = {f0, f1};
	for (int k = 0; k < 2 && n < max; k++) {
		if (fs[k] < 0 || !(ts[k] > lim) || !(ts[k] < tmax)) continue;
		Isect *h = &out[n++];
		h->t = ts[k];
		h->obj = o;
		h->part = fs[k];
		h->p_local = v3madd(r->o, r->d, ts[k]);
		int axis = fs[k] / 2;
		set_comp(&h->p_local, axis, (fs[k] & 1) ? comp(b->hi, axis) : comp(b->lo, axis));
	}
	return n;
}

static Vec3 box_normal(const Object *o, const Isect *h)
{
	(void)o;
	double s = (h->part & 1) ? 1.0 : -1.0;
	switch (h->part / 2) {
	case 0: return v3(s, 0, 0);
	case 1: return v3(0, s, 0);
	default: return v3(0, 0, s);
	}
}

static bool box_inside(const Object *o, Vec3 p)
{
	const Box *b = o->data;
	return p.x >= b->lo.x && p.x <= b->hi.x && p.y >= b->lo.y && p.y <= b->hi.y &&
	       p.z >= b->lo.z && p.z <= b->hi.z;
}

static bool box_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Box *b = o->data;
	*lo = b->lo;
	*hi = b->hi;
	return true;
}

/* uv_mapping's uv (POV-Ray's Box::UVCoord): the hit point scaled into the
 * unit box, then each face laid out on a cube's unfolded net, four faces
 * around the middle band (v from 1/3 to 2/3) and the y faces above and
 * below it, none of them mirrored seen from outside. */
static bool box_hit_uv(const Object *o, const Isect *h, double uv[2])
{
	const Box *b = o->data;
	Vec3 d = v3sub(b->hi, b->lo);
	Vec3 p = v3sub(h->p_local, b->lo);
	p = v3(p.x / d.x, p.y / d.y, p.z / d.z);
	double u, v;
	switch (h->part) {
	case 0: u = p.z / 4.0; v = 1.0 / 3.0 + p.y / 3.0; break;
	case 1: u = 3.0 / 4.0 - p.z / 4.0; v = 1.0 / 3.0 + p.y / 3.0; break;
	case 2: u = 1.0 / 4.0 + p.x / 4.0; v = p.z / 3.0; break;
	case 3: u = 1.0 / 4.0 + p.x / 4.0; v = 3.0 / 3.0 - p.z / 3.0; break;
	case 4: u = 1.0 - p.x / 4.0; v = 1.0 / 3.0 + p.y / 3.0; break;
	default: u = 1.0 / 4.0 + p.x / 4.0; v = 1.0 / 3.0 + p.y / 3.0; break;
	}
	uv[0] = u;
	uv[1] = v;
	return true;
}

/* A box that has only been scaled and moved stays an axis-aligned box in
 * the scene's frame, as in POV-Ray (Box::Scale and Box::Translate change
 * the corners while the box has no transform of its own): no ray transform
 * per test, and a negative scale swaps the corners, so uv_mapping lays the
 * unfolded cube out in the scene's frame, unmirrored. Any other transform
 * (a rotation, a shear, or anything after one) is kept as a transform. */
static bool box_absorb(Scene *sc, Object *o, const Transform *t)
{
	const double (*m)[4] = t->fwd.m;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			if (i != j && m[i][j] != 0)
				return false;
	if (m[0][0] == 0 || m[1][1] == 0 || m[2][2] == 0)
		return false;
	const Box *b = o->data;
	Vec3 a = mat_point(&t->fwd, b->lo), c = mat_point(&t->fwd, b->hi);
	Box *nb = arena_alloc(&sc->arena, sizeof *nb);
	nb->lo = v3(fmin(a.x, c.x), fmin(a.y, c.y), fmin(a.z, c.z));
	nb->hi = v3(fmax(a.x, c.x), fmax(a.y, c.y), fmax(a.z, c.z));
	nb->size = fmax(shape_maxabs(nb->lo), shape_maxabs(nb->hi));
	o->data = nb;
	return true;
}

static const ShapeOps box_ops = {
	.kind = SHAPE_BOX,
	.intersect = box_intersect,
	.normal = box_normal,
	.inside = box_inside,
	.bounds = box_bounds,
	.hit_uv = box_hit_uv,
	.absorb = box_absorb,
};

Object *box_new(Scene *s, Vec3 a, Vec3 b)
{
	Box *bx = arena_alloc(&s->arena, sizeof *bx);
	bx->lo = v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
	bx->hi = v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
	bx->size = fmax(shape_maxabs(bx->lo), shape_maxabs(bx->hi));
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &box_ops;
	o->data = bx;
	return o;
}
