/* prism.c: prism { [spline] [sweep] h1, h2, n, <u,v>... [open] }.
 *
 * A closed plane curve in x-z, made of linear, quadratic (three points per
 * piece, the first a control point), cubic (Catmull-Rom, four points) or
 * Bezier (four points) segments, swept along y from h1 to h2: straight up
 * (linear_sweep) or as a cone from the origin (conic_sweep, the curve
 * scaled by y so that it is the given one at y = 1). Each segment is kept
 * as a cubic S(w) = ((A w + B) w + C) w + D, w in [0,1], exactly as POV-Ray
 * builds it, including its rule that a curve returning to its first point
 * ends a sub-curve and the next point starts another (holes and islands,
 * inside by crossing parity).
 *
 * Along a ray each wall is one cubic in w: for the linear sweep, the ray's
 * x-z projection crossing the curve; for the conic sweep, the ray meeting
 * the line from the origin through (Sx, 1, Sy). roots.c finds its roots in
 * [0,1]; the caps (unless `open`) are the planes y = h1, h2 where the point
 * lies inside the curve.
 */
#include "geometry/shapes.h"
#include "geometry/roots.h"
#include "base/stats.h"

typedef struct {
	double A[2], B[2], C[2], D[2];
	double u1, u2, v1, v2;          /* the segment's box in the curve's plane */
} Seg;

typedef struct {
	bool conic, closed, degenerate;
	double h1, h2;
	int n;
	Seg *seg;
	double u1, u2, v1, v2;
} Prism;

enum { PART_WALL, PART_BASE, PART_CAP };

static double seg_at(const Seg *s, int k, double w)
{
	return ((s->A[k] * w + s->B[k]) * w + s->C[k]) * w + s->D[k];
}

static double seg_slope(const Seg *s, int k, double w)
{
	return (3 * s->A[k] * w + 2 * s->B[k]) * w + s->C[k];
}

/* Inside the curve: crossings of the half-line from (u, v) towards +u. */
static bool in_curve(const Prism *pr, double u, double v)
{
	if (!(u >= pr->u1 && u <= pr->u2 && v >= pr->v1 && v <= pr->v2))
		return false;
	int nc = 0;
	for (int i = 0; i < pr->n; i++) {
		const Seg *s = &pr->seg[i];
		if (v < s->v1 || v > s->v2 || u > s->u2)
			continue;
		double c[4] = {s->D[1] - v, s->C[1], s->B[1], s->A[1]}, w[3];
		int k = roots_in(c, 3, 0, 1, w);
		for (int j = 0; j < k; j++)
			if (seg_at(s, 0, w[j]) >= u)
				nc++;
	}
	return nc & 1;
}

static void add(Isect *out, int *n, int max, const Object *o, const Ray *r, double t, int part, double w)
{
	if (*n >= max)
		return;
	out[*n].t = t;
	out[*n].obj = o;
	out[*n].p_local = v3madd(r->o, r->d, t);
	out[*n].part = part;
	out[*n].u = w;
	(*n)++;
}

static bool prism_bounds(const Object *o, Vec3 *lo, Vec3 *hi);

static int prism_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                           Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Prism *pr = o->data;
	if (pr->degenerate)
		return 0;
	Vec3 D = r->d;
	double size = fmax(fmax(fabs(pr->u1), fabs(pr->u2)), fmax(fabs(pr->v1), fabs(pr->v2)));
	size = fmax(size, fmax(fabs(pr->h1), fabs(pr->h2)));
	/* solve from the point of the ray nearest the middle of the box, so
	 * that the coefficients stay of the prism's size however far away the
	 * ray starts; t0 is added back */
	Vec3 lo, hi;
	prism_bounds(o, &lo, &hi);
	double dd = v3dot(D, D);
	if (!(dd > 0))
		return 0;
	double t0 = v3dot(v3sub(v3scale(v3add(lo, hi), 0.5), r->o), D) / dd;
	Vec3 P = v3madd(r->o, D, t0);
	Ray sr = {P, D};
	double lim = fmax(tmin, shape_root_self_t(r, size)) - t0;
	tmax -= t0;
	int n = 0;
	if (pr->closed && D.y != 0) {
		double hs[2] = {pr->h1, pr->h2};
		for (int k = 0; k < 2; k++) {
			double h = hs[k];
			if (pr->conic && fabs(h) <= 1e-10)
				continue;
			if (shape_starts_on_plane(P, v3(0, 1, 0), v3(0, h, 0)))
				continue;
			double t = (h - P.y) / D.y;
			if (!(t > lim && t < tmax))
				continue;
			double u = P.x + t * D.x, v = P.z + t * D.z;
			if (pr->conic) {
				u /= h;
				v /= h;
			}
			if (in_curve(pr, u, v))
				add(out, &n, max, o, &sr, t, k == 0 ? PART_BASE : PART_CAP, 0);
		}
	}
	double k1 = P.z * D.y - P.y * D.z, k2 = P.y * D.x - P.x * D.y, k3 = P.x * D.z - P.z * D.x;
	for (int i = 0; i < pr->n; i++) {
		const Seg *s = &pr->seg[i];
		double c[4];
		if (!pr->conic) {
			c[3] = s->A[0] * D.z - s->A[1] * D.x;
			c[2] = s->B[0] * D.z - s->B[1] * D.x;
			c[1] = s->C[0] * D.z - s->C[1] * D.x;
			c[0] = (s->D[0] - P.x) * D.z - (s->D[1] - P.z) * D.x;
		} else {
			c[3] = s->A[0] * k1 + s->A[1] * k2;
			c[2] = s->B[0] * k1 + s->B[1] * k2;
			c[1] = s->C[0] * k1 + s->C[1] * k2;
			c[0] = s->D[0] * k1 + s->D[1] * k2 + k3;
		}
		double w[3];
		int nr = roots_in(c, 3, 0, 1, w);
		for (int j = 0; j < nr; j++) {
			double sx = seg_at(s, 0, w[j]), sz = seg_at(s, 1, w[j]), t;
			if (!pr->conic) {
				if (fabs(D.x) >= fabs(D.z))
					t = (sx - P.x) / D.x;
				else
					t = (sz - P.z) / D.z;
			} else {
				double hx = D.x - sx * D.y, hz = D.z - sz * D.y;
				if (fabs(hx) >= fabs(hz))
					t = (sx * P.y - P.x) / hx;
				else
					t = (sz * P.y - P.z) / hz;
			}
			if (!(t > lim && t < tmax))
				continue;
			double y = P.y + t * D.y;
			if (y >= pr->h1 && y <= pr->h2)
				add(out, &n, max, o, &sr, t, PART_WALL, w[j]);
		}
	}
	for (int i = 0; i < n; i++)
		out[i].t += t0;
	return n;
}

static Vec3 prism_normal(const Object *o, const Isect *h)
{
	const Prism *pr = o->data;
	if (h->part == PART_BASE)
		return v3(0, -1, 0);
	if (h->part == PART_CAP)
		return v3(0, 1, 0);
	int best = 0;
	double bd = INFINITY;
	/* the segment: the one whose curve passes nearest the hit at w */
	Vec3 p = h->p_local;
	double qu = p.x, qv = p.z;
	if (pr->conic && fabs(p.y) > 0) {
		qu /= p.y;
		qv /= p.y;
	}
	for (int i = 0; i < pr->n; i++) {
		double du = seg_at(&pr->seg[i], 0, h->u) - qu, dv = seg_at(&pr->seg[i], 1, h->u) - qv;
		double d = du * du + dv * dv;
		if (d < bd) {
			bd = d;
			best = i;
		}
	}
	const Seg *s = &pr->seg[best];
	Vec3 n = v3(seg_slope(s, 1, h->u), 0, -seg_slope(s, 0, h->u));
	if (pr->conic && fabs(p.y) > 0)
		n.y = -(p.x * n.x + p.z * n.z) / p.y;
	double l = v3len(n);
	return l > 0 ? v3scale(n, 1 / l) : v3(1, 0, 0);
}

static bool prism_inside(const Object *o, Vec3 p)
{
	const Prism *pr = o->data;
	if (pr->degenerate || !(p.y >= pr->h1 && p.y < pr->h2))
		return false;
	double u = p.x, v = p.z;
	if (pr->conic) {
		if (!(fabs(p.y) > 1e-10))
			return false;
		u /= p.y;
		v /= p.y;
	}
	return in_curve(pr, u, v);
}

static bool prism_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Prism *pr = o->data;
	if (!pr->conic) {
		*lo = v3(pr->u1, pr->h1, pr->v1);
		*hi = v3(pr->u2, pr->h2, pr->v2);
		return true;
	}
	double xs[4] = {pr->u1 * pr->h1, pr->u1 * pr->h2, pr->u2 * pr->h1, pr->u2 * pr->h2};
	double zs[4] = {pr->v1 * pr->h1, pr->v1 * pr->h2, pr->v2 * pr->h1, pr->v2 * pr->h2};
	*lo = v3(fmin(fmin(xs[0], xs[1]), fmin(xs[2], xs[3])), pr->h1,
	         fmin(fmin(zs[0], zs[1]), fmin(zs[2], zs[3])));
	*hi = v3(fmax(fmax(xs[0], xs[1]), fmax(xs[2], xs[3])), pr->h2,
	         fmax(fmax(zs[0], zs[1]), fmax(zs[2], zs[3])));
	return true;
}

static const ShapeOps prism_ops = {
	.kind = SHAPE_PRISM,
	.intersect = prism_intersect,
	.normal = prism_normal,
	.inside = prism_inside,
	.bounds = prism_bounds,
};

static bool same(const double *a, const double *b)
{
	return fabs(a[0] - b[0]) < 1e-10 && fabs(a[1] - b[1]) < 1e-10;
}

/* Is the point list closed (POV-Ray's test in its parser)? */
static bool is_closed(int kind, const double (*pt)[2], int n)
{
	if (kind == SPLINE_BEZIER) {
		int start = 0;
		for (int i = 4; i < n; i += 4)
			if (!same(pt[i], pt[i - 1])) {
				if (!same(pt[i - 1], pt[start]))
					return false;
				start = i;
			}
		return same(pt[n - 1], pt[start]);
	}
	int i = kind == SPLINE_LINEAR ? 1 : 2;
	const double *first = kind == SPLINE_LINEAR ? pt[0] : pt[1];
	bool closed = false;
	for (; i < n; i++) {
		closed = false;
		if (same(first, pt[i])) {
			i += kind == SPLINE_LINEAR ? 1 : kind == SPLINE_QUADRATIC ? 2 : 3;
			if (i < n)
				first = pt[i];
			closed = true;
		}
	}
	return closed;
}

/* The cubic coefficients of the piece starting at pt[i]; false if the
 * points run out. */
static bool make_seg(int kind, const double (*pt)[2], int n, int i, Seg *s)
{
	int need = kind == SPLINE_LINEAR ? 2 : kind == SPLINE_QUADRATIC ? 3 : 4;
	if (i + need > n)
		return false;
	double ex[2][4];
	int ne = 2;
	for (int k = 0; k < 2; k++) {
		const double p0 = pt[i][k], p1 = pt[i + 1][k];
		const double p2 = need > 2 ? pt[i + 2][k] : 0, p3 = need > 3 ? pt[i + 3][k] : 0;
		switch (kind) {
		case SPLINE_LINEAR:
			s->A[k] = 0; s->B[k] = 0; s->C[k] = p1 - p0; s->D[k] = p0;
			ex[k][0] = p0; ex[k][1] = p1;
			break;
		case SPLINE_QUADRATIC:
			s->A[k] = 0;
			s->B[k] = 0.5 * p0 - p1 + 0.5 * p2;
			s->C[k] = -0.5 * p0 + 0.5 * p2;
			s->D[k] = p1;
			ex[k][0] = p1; ex[k][1] = p2;
			break;
		case SPLINE_CUBIC:
			s->A[k] = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3;
			s->B[k] = p0 - 2.5 * p1 + 2 * p2 - 0.5 * p3;
			s->C[k] = -0.5 * p0 + 0.5 * p2;
			s->D[k] = p1;
			ex[k][0] = p1; ex[k][1] = p2;
			break;
		default:               /* Bezier, from p3 back to p0 as POV-Ray has it */
			s->A[k] = p0 - 3 * p1 + 3 * p2 - p3;
			s->B[k] = 3 * p1 - 6 * p2 + 3 * p3;
			s->C[k] = 3 * p2 - 3 * p3;
			s->D[k] = p3;
			ex[k][0] = p0; ex[k][1] = p1; ex[k][2] = p2; ex[k][3] = p3;
			ne = 4;
			break;
		}
	}
	double lo[2], hi[2];
	for (int k = 0; k < 2; k++) {
		lo[k] = hi[k] = ex[k][0];
		for (int j = 1; j < ne; j++) {
			lo[k] = fmin(lo[k], ex[k][j]);
			hi[k] = fmax(hi[k], ex[k][j]);
		}
		if (kind == SPLINE_QUADRATIC || kind == SPLINE_CUBIC) {
			/* the extremes inside the piece */
			double c[3] = {s->C[k], 2 * s->B[k], 3 * s->A[k]}, w[2];
			int nr = roots_in(c, 2, 0, 1, w);
			for (int j = 0; j < nr; j++) {
				double x = seg_at(s, k, w[j]);
				lo[k] = fmin(lo[k], x);
				hi[k] = fmax(hi[k], x);
			}
		}
	}
	s->u1 = lo[0]; s->u2 = hi[0];
	s->v1 = lo[1]; s->v2 = hi[1];
	return true;
}

Object *prism_new(Scene *sc, int kind, bool conic, double h1, double h2,
                  const double (*pts)[2], int npts, bool open, bool sturm, int *status)
{
	(void)sturm;
	Prism *pr = arena_alloc(&sc->arena, sizeof *pr);
	pr->conic = conic;
	pr->closed = !open;
	pr->h1 = fmin(h1, h2);
	pr->h2 = fmax(h1, h2);
	*status = 0;
	double (*pt)[2] = arena_alloc(&sc->arena, (size_t)(npts + 1) * sizeof *pt);
	for (int i = 0; i < npts; i++) {
		pt[i][0] = pts[i][0];
		pt[i][1] = pts[i][1];
	}
	int n = npts;
	if (!is_closed(kind, (const double (*)[2])pt, n)) {
		if (kind == SPLINE_LINEAR) {
			/* close the last outline with its first point */
			const double *first = pt[0];
			for (int i = 1; i < n; i++)
				if (same(first, pt[i])) {
					i++;
					if (i < n)
						first = pt[i];
				}
			pt[n][0] = first[0];
			pt[n][1] = first[1];
			n++;
			*status = 1;
		} else {
			pr->degenerate = true;
			*status = 2;
		}
	}
	pr->seg = arena_alloc(&sc->arena, (size_t)n * sizeof *pr->seg);
	const double *first = kind == SPLINE_LINEAR ? pt[0] : pt[1];
	pr->u1 = pr->v1 = INFINITY;
	pr->u2 = pr->v2 = -INFINITY;
	int ns = 0;
	for (int i = 0; i < n - 1; i++) {
		Seg *s = &pr->seg[ns];
		if (!make_seg(kind, (const double (*)[2])pt, n, i, s))
			break;
		pr->u1 = fmin(pr->u1, s->u1); pr->u2 = fmax(pr->u2, s->u2);
		pr->v1 = fmin(pr->v1, s->v1); pr->v2 = fmax(pr->v2, s->v2);
		ns++;
		switch (kind) {
		case SPLINE_LINEAR:
			if (same(pt[i + 1], first)) {
				i++;
				if (i + 1 < n)
					first = pt[i + 1];
			}
			break;
		case SPLINE_QUADRATIC:
			if (same(pt[i + 2], first)) {
				i += 2;
				if (i + 2 < n)
					first = pt[i + 2];
			}
			break;
		case SPLINE_CUBIC:
			if (same(pt[i + 2], first)) {
				i += 3;
				if (i + 2 < n)
					first = pt[i + 2];
			}
			break;
		default:
			i += 3;
			break;
		}
	}
	pr->n = ns;
	if (!ns)
		pr->degenerate = true;
	Object *o = arena_alloc(&sc->arena, sizeof *o);
	o->ops = &prism_ops;
	o->data = pr;
	return o;
}
