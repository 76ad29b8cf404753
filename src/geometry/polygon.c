/* polygon.c: polygon { n, P1, ..., Pn }, one or more planar outlines.
 *
 * The points span a plane with an orthonormal frame (u, v, w) built the
 * way POV-Ray builds it, so the normal w points the same way: u toward the
 * first point distinct from P1, w = u x (first point off that line). The
 * outlines are stored in 2D (u, v) coordinates; a crossing of the plane is
 * a hit when it lies inside an odd number of outlines (even-odd rule, with
 * a +u test ray and half-open vertex rule). An outline ends where a point
 * repeats its outline's first point; the next point starts a new outline
 * and no edge joins the two. Polygons are not solids: inside is false.
 */
#include "geometry/shapes.h"
#include "base/stats.h"

typedef struct { double x, y; } P2;

typedef struct {
	Vec3 o, u, v, w;
	P2 *pts;
	int n;
	bool degenerate;
	Vec3 lo, hi;
	double size;
} Polygon;

static bool in_outlines(const Polygon *pg, double tx, double ty)
{
	bool inside = false;
	int i = 0;
	while (i + 1 < pg->n) {
		int first = i;
		/* walk one outline: edges (k, k+1) until k+1 repeats `first` */
		int k = i;
		for (; k + 1 < pg->n; k++) {
			P2 a = pg->pts[k], b = pg->pts[k + 1];
			if ((a.y >= ty) != (b.y >= ty)) {
				double x = a.x + (ty - a.y) * (b.x - a.x) / (b.y - a.y);
				if (x >= tx) inside = !inside;
			}
			if (b.x == pg->pts[first].x && b.y == pg->pts[first].y) {
				k++;
				break;
			}
		}
		i = k + 1;
	}
	return inside;
}

static int polygon_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                             Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Polygon *pg = o->data;
	if (pg->degenerate || max < 1) return 0;
	double dn = v3dot(r->d, pg->w);
	if (!(fabs(dn) > 1e-10 * v3len(r->d))) return 0;
	double t = v3dot(v3sub(pg->o, r->o), pg->w) / dn;
	double lim = fmax(tmin, shape_self_t(r, pg->size));
	if (!(t > lim && t < tmax)) return 0;
	if (shape_starts_on_plane(r->o, pg->w, pg->o)) return 0;
	Vec3 p = v3madd(r->o, r->d, t);
	Vec3 q = v3sub(p, pg->o);
	q = v3madd(q, pg->w, -v3dot(q, pg->w));
	if (!in_outlines(pg, v3dot(q, pg->u), v3dot(q, pg->v))) return 0;
	out[0].t = t;
	out[0].obj = o;
	out[0].part = 0;
	out[0].p_local = v3add(pg->o, q);
	return 1;
}

static Vec3 polygon_normal(const Object *o, const Isect *h)
{
	(void)h;
	const Polygon *pg = o->data;
	return pg->w;
}

static bool polygon_inside(const Object *o, Vec3 p)
{
	(void)o; (void)p;
	return false;
}

static bool polygon_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Polygon *pg = o->data;
	*lo = pg->lo;
	*hi = pg->hi;
	return true;
}

static const ShapeOps polygon_ops = {
	.kind = SHAPE_POLYGON,
	.intersect = polygon_intersect,
	.normal = polygon_normal,
	.inside = polygon_inside,
	.bounds = polygon_bounds,
};

static bool same(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

Object *polygon_new(Scene *s, const Vec3 *pts, int n, bool *closed_it, bool *degenerate)
{
	if (closed_it) *closed_it = false;
	if (degenerate) *degenerate = false;
	if (n < 3) return NULL;
	/* The last outline must end on its own first point (verified with
	 * povray: a hole outline ending on its start draws no warning; one left
	 * open gets "Polygon not closed. Closing it."). */
	int start = 0;
	for (int k = 1; k < n - 1; k++)
		if (k > start && same(pts[k], pts[start])) start = k + 1;
	bool close = start >= n - 1 || !same(pts[start], pts[n - 1]);
	int m = n + (close ? 1 : 0);
	if (closed_it) *closed_it = close;

	Polygon *pg = arena_alloc(&s->arena, sizeof *pg);
	pg->n = m;
	pg->pts = arena_alloc(&s->arena, sizeof(P2) * (size_t)m);
	pg->o = pts[0];
	double ext = 0, mag = shape_maxabs(pts[0]);
	for (int i = 0; i < n; i++) {
		ext = fmax(ext, shape_maxabs(v3sub(pts[i], pts[0])));
		mag = fmax(mag, shape_maxabs(pts[i]));
	}
	pg->size = mag;

	/* POV-Ray's frame; its "non-zero" tests are absolute (1e-10 on squared
	 * lengths); ours are relative to the polygon's extent */
	double tiny = 1e-20 * ext * ext;
	Vec3 u = v3(0, 0, 0), v = u, w = u;
	int i = 1;
	for (; i < n; i++) {
		u = v3sub(pts[i], pts[0]);
		if (v3dot(u, u) > tiny) break;
	}
	bool degen = i >= n;
	for (i++; !degen && i < n; i++) {
		v = v3sub(pts[i], pts[0]);
		w = v3cross(u, v);
		if (v3dot(v, v) > tiny && v3dot(w, w) > tiny * tiny) break;
	}
	if (i >= n) degen = true;
	if (!degen) {
		u = v3cross(v, w);
		v = v3cross(w, u);
		pg->u = v3norm(u);
		pg->v = v3norm(v);
		pg->w = v3norm(w);
	} else {
		pg->u = v3(1, 0, 0);
		pg->v = v3(0, 1, 0);
		pg->w = v3(0, 0, 1);
	}
	pg->lo = pts[0];
	pg->hi = pts[0];
	for (int k = 0; k < m; k++) {
		Vec3 p = pts[k < n ? k : start < n ? start : 0];
		Vec3 q = v3sub(p, pts[0]);
		if (fabs(v3dot(q, pg->w)) > 1e-10 * fmax(ext, 1e-300)) degen = true;
		pg->pts[k].x = v3dot(q, pg->u);
		pg->pts[k].y = v3dot(q, pg->v);
		pg->lo = v3(fmin(pg->lo.x, p.x), fmin(pg->lo.y, p.y), fmin(pg->lo.z, p.z));
		pg->hi = v3(fmax(pg->hi.x, p.x), fmax(pg->hi.y, p.y), fmax(pg->hi.z, p.z));
	}
	double pad = 1e-9 * fmax(mag, ext);
	pg->lo = v3(pg->lo.x - pad, pg->lo.y - pad, pg->lo.z - pad);
	pg->hi = v3(pg->hi.x + pad, pg->hi.y + pad, pg->hi.z + pad);
	pg->degenerate = degen;
	if (degenerate) *degenerate = degen;

	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &polygon_ops;
	o->data = pg;
	return o;
}
