/* sweep.c: sphere_sweep { linear_spline | b_spline | cubic_spline  n, <c>, r ...
 * [tolerance d] }, the solid a sphere of varying radius sweeps along a
 * curve, built as POV-Ray 3.7 builds it.
 *
 * The modelling spheres define segments: linear ones between neighbours,
 * cubic ones (Catmull-Rom or uniform B-spline) over each run of four, the
 * centre C(u) and radius R(u) of each a polynomial in u in [0,1]. A ray
 * O + tD is on the sphere of parameter u where F(u,t) = |O + tD - C(u)|^2
 * - R(u)^2 = 0, and on the swept envelope where moreover dF/du = 0. F is
 * t^2 + A(u) t + B(u), dF/du is A'(u) t + B'(u), so t = -B'/A' and the
 * envelope's u are the roots in [0,1] of B'^2 - A A' B' + A'^2 B, a
 * polynomial of degree 2 (linear) or 10 (cubic), found by roots.c.
 *
 * As in POV-Ray, the ray collects the crossings of the whole line with
 * the parts of the sweep: each segment's end spheres, each segment's
 * closing discs (where the envelope meets its end spheres) and, for
 * each envelope root, its crossing (linear, unless the ray is nearly
 * square to the segment) or both crossings of the sphere at that u
 * (cubic). Sorted, they are thinned with POV-Ray's count of entries and
 * exits (a crossing is kept when it enters from outside every part or
 * leaves the last one, the first and last always), and only then cut to
 * the ray. The inside test is POV-Ray's too: inside when, for some
 * segment, |p - C(u)| = R(u) has a root u in [0,1].
 *
 * Differences that keep the picture where the scene sits and however
 * large it is: the line is solved from its point nearest the sweep's
 * middle; POV-Ray's absolute tolerances (1e-10 on a sphere's half chord
 * squared and on a disc's slope, 1e-4 on the linear envelope's slope) are
 * taken relative to the radius or segment size; `tolerance` (POV-Ray's
 * depth tolerance, 1e-6 by default) is scaled by the sweep's size when it
 * is smaller than 1. A segment whose bound the line misses is skipped
 * (its parts could only add nothing), and the bound of the object is the
 * union of the segments' Bezier hulls widened by their radii (POV-Ray
 * uses the modelling spheres, doubled for Catmull-Rom, which can cut
 * an overshooting curve short).
 */
#include "geometry/shapes.h"
#include "geometry/roots.h"
#include "base/stats.h"

#include <stdlib.h>
#include <string.h>

typedef struct { Vec3 c; double r; } Ball;

typedef struct {
	int deg;                       /* 1 or 3 */
	Vec3 cc[4];                    /* C(u) = sum cc[k] u^k */
	double rc[4];                  /* R(u) = sum rc[k] u^k */
	Ball end[2];                   /* the spheres at u = 0 and 1 */
	Vec3 cd[2];                    /* C'(0), C'(1) */
	double rd[2];                  /* R'(0), R'(1) */
	double clen;                   /* size of the centre's polynomial */
	Vec3 lo, hi;                   /* bound of the segment */
} Seg;

typedef struct {
	int kind;
	int nmodel;
	Ball *model;                   /* as written (after absorbed transforms) */
	int nseg;
	Seg *seg;
	int nball;
	Ball *ball;                    /* the segments' end spheres, each once */
	double tol;
	Vec3 lo, hi, mid;
	double size;
} Sweep;

/* A crossing of one part with the line, in unit-direction units from the
 * line's base point; n points out of the part. */
typedef struct { double t; Vec3 n; bool enter; } Hit;

#define SWEEP_BUF 512

static const double catmull_rom[4][4] = {
	{0, 1, 0, 0},
	{-0.5, 0, 0.5, 0},
	{1, -2.5, 2, -0.5},
	{-0.5, 1.5, -1.5, 0.5},
};
static const double b_spline[4][4] = {
	{1.0 / 6, 4.0 / 6, 1.0 / 6, 0},
	{-3.0 / 6, 0, 3.0 / 6, 0},
	{3.0 / 6, -6.0 / 6, 3.0 / 6, 0},
	{-1.0 / 6, 3.0 / 6, -3.0 / 6, 1.0 / 6},
};

static Vec3 seg_centre(const Seg *s, double u)
{
	Vec3 c = s->cc[s->deg];
	for (int k = s->deg - 1; k >= 0; k--)
		c = v3madd(s->cc[k], c, u);
	return c;
}

static double seg_radius(const Seg *s, double u)
{
	double r = s->rc[s->deg];
	for (int k = s->deg - 1; k >= 0; k--)
		r = s->rc[k] + r * u;
	return r;
}

static void grow(Vec3 *lo, Vec3 *hi, Vec3 c, double r)
{
	lo->x = fmin(lo->x, c.x - r); lo->y = fmin(lo->y, c.y - r); lo->z = fmin(lo->z, c.z - r);
	hi->x = fmax(hi->x, c.x + r); hi->y = fmax(hi->y, c.y + r); hi->z = fmax(hi->z, c.z + r);
}

/* The segment's end spheres, end slopes and bound: the Bezier control
 * points of C(u) hold the curve in their hull, and the largest Bezier
 * coefficient of |R(u)| bounds the radius. */
static void seg_finish(Seg *s)
{
	int n = s->deg;
	for (int e = 0; e < 2; e++) {
		double u = e;
		s->end[e].c = seg_centre(s, u);
		s->end[e].r = seg_radius(s, u);
		Vec3 d = v3(0, 0, 0);
		double rd = 0;
		for (int k = n; k >= 1; k--) {
			d = v3madd(v3scale(s->cc[k], k), d, u);
			rd = k * s->rc[k] + rd * u;
		}
		s->cd[e] = d;
		s->rd[e] = rd;
	}
	Vec3 bp[4];
	double br[4];
	if (n == 1) {
		bp[0] = s->cc[0];
		bp[1] = v3add(s->cc[0], s->cc[1]);
		br[0] = s->rc[0];
		br[1] = s->rc[0] + s->rc[1];
	} else {
		bp[0] = s->cc[0];
		bp[1] = v3madd(s->cc[0], s->cc[1], 1.0 / 3);
		bp[2] = v3madd(v3madd(s->cc[0], s->cc[1], 2.0 / 3), s->cc[2], 1.0 / 3);
		bp[3] = v3add(v3add(s->cc[0], s->cc[1]), v3add(s->cc[2], s->cc[3]));
		br[0] = s->rc[0];
		br[1] = s->rc[0] + s->rc[1] / 3;
		br[2] = s->rc[0] + 2 * s->rc[1] / 3 + s->rc[2] / 3;
		br[3] = s->rc[0] + s->rc[1] + s->rc[2] + s->rc[3];
	}
	double rmax = 0;
	for (int i = 0; i <= n; i++)
		rmax = fmax(rmax, fabs(br[i]));
	s->lo = v3(INFINITY, INFINITY, INFINITY);
	s->hi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (int i = 0; i <= n; i++)
		grow(&s->lo, &s->hi, bp[i], rmax * (1 + 1e-9));
	s->clen = 0;
	for (int k = 1; k <= n; k++)
		s->clen = fmax(s->clen, v3len(s->cc[k]));
	double pad = 1e-9 * (s->clen + rmax);
	grow(&s->lo, &s->hi, s->lo, pad);
	grow(&s->lo, &s->hi, s->hi, pad);
}

/* The segments and spheres from the modelling spheres (POV-Ray's Compute). */
static void sweep_compute(Arena *a, Sweep *sw)
{
	if (sw->kind == SPHERE_SWEEP_LINEAR)
		sw->nseg = sw->nmodel - 1;
	else
		sw->nseg = sw->nmodel - 3;
	sw->seg = arena_alloc(a, (size_t)sw->nseg * sizeof *sw->seg);
	for (int i = 0; i < sw->nseg; i++) {
		Seg *s = &sw->seg[i];
		const Ball *m = &sw->model[i];
		if (sw->kind == SPHERE_SWEEP_LINEAR) {
			s->deg = 1;
			s->cc[0] = m[0].c;
			s->rc[0] = m[0].r;
			s->cc[1] = v3sub(m[1].c, m[0].c);
			s->rc[1] = m[1].r - m[0].r;
		} else {
			const double (*M)[4] = sw->kind == SPHERE_SWEEP_CUBIC ? catmull_rom : b_spline;
			s->deg = 3;
			for (int k = 0; k < 4; k++) {
				Vec3 c = v3(0, 0, 0);
				double r = 0;
				for (int j = 0; j < 4; j++) {
					c = v3madd(c, m[j].c, M[k][j]);
					r += M[k][j] * m[j].r;
				}
				s->cc[k] = c;
				s->rc[k] = r;
			}
		}
		seg_finish(s);
	}
	/* The cubic kinds are smooth at a joint: the two segments' closing
	 * discs there are one disc, computed once so that they tie exactly. */
	if (sw->kind != SPHERE_SWEEP_LINEAR)
		for (int i = 0; i + 1 < sw->nseg; i++) {
			sw->seg[i].end[1] = sw->seg[i + 1].end[0];
			sw->seg[i].cd[1] = sw->seg[i + 1].cd[0];
			sw->seg[i].rd[1] = sw->seg[i + 1].rd[0];
		}
	sw->nball = sw->nseg + 1;
	sw->ball = arena_alloc(a, (size_t)sw->nball * sizeof *sw->ball);
	for (int i = 0; i < sw->nseg; i++)
		sw->ball[i] = sw->seg[i].end[0];
	sw->ball[sw->nseg] = sw->seg[sw->nseg - 1].end[1];

	sw->lo = v3(INFINITY, INFINITY, INFINITY);
	sw->hi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (int i = 0; i < sw->nseg; i++) {
		grow(&sw->lo, &sw->hi, sw->seg[i].lo, 0);
		grow(&sw->lo, &sw->hi, sw->seg[i].hi, 0);
	}
	for (int i = 0; i < sw->nball; i++)
		grow(&sw->lo, &sw->hi, sw->ball[i].c, fabs(sw->ball[i].r));
	sw->mid = v3scale(v3add(sw->lo, sw->hi), 0.5);
	sw->size = shape_maxabs(v3sub(sw->hi, sw->lo));
}

/* Does the whole line o + t d (any t) meet the box? */
static bool line_meets_box(Vec3 o, Vec3 d, Vec3 lo, Vec3 hi)
{
	double t0 = -INFINITY, t1 = INFINITY;
	const double oo[3] = {o.x, o.y, o.z}, dd[3] = {d.x, d.y, d.z};
	const double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
	for (int k = 0; k < 3; k++) {
		if (dd[k] == 0) {
			if (oo[k] < l[k] || oo[k] > h[k])
				return false;
			continue;
		}
		double a = (l[k] - oo[k]) / dd[k], b = (h[k] - oo[k]) / dd[k];
		if (a > b) { double x = a; a = b; b = x; }
		t0 = fmax(t0, a);
		t1 = fmin(t1, b);
		if (t0 > t1)
			return false;
	}
	return true;
}

/* Both crossings of the line with a sphere, when the line cuts it by more
 * than POV-Ray's silhouette tie (1e-10 of the radius squared here). */
static int ball_hits(Vec3 o, Vec3 d, const Ball *b, Hit *out)
{
	Vec3 oc = v3sub(b->c, o);
	double tc = v3dot(oc, d);
	Vec3 perp = v3madd(oc, d, -tc);
	double r2 = b->r * b->r;
	double h2 = r2 - v3dot(perp, perp);
	if (!(h2 > 1e-10 * fmin(r2, 1)))
		return 0;
	double h = sqrt(h2);
	for (int k = 0; k < 2; k++) {
		double t = k ? tc + h : tc - h;
		out[k].t = t;
		out[k].n = v3scale(v3sub(v3madd(o, d, t), b->c), 1.0 / b->r);
	}
	return 2;
}

/* p(x) * q(x) added into out */
static void pmul_add(const double *p, int np, const double *q, int nq, double f, double *out)
{
	for (int i = 0; i <= np; i++)
		for (int j = 0; j <= nq; j++)
			out[i + j] += f * p[i] * q[j];
}

/* The roots of c[0] + c[1] u + c[2] u^2 as POV-Ray's quadratic solver
 * gives them: a discriminant within 1e-10 of 0 (after dividing by c[2],
 * so in units of u^2) is a double root, reported once. A ray square to a
 * straight segment makes exactly such a root. */
static int quadratic_roots(const double *c, double *u)
{
	double big = fmax(fabs(c[0]), fmax(fabs(c[1]), fabs(c[2])));
	if (!(big > 0))
		return 0;
	if (fabs(c[2]) <= 1e-15 * big) {
		if (fabs(c[1]) <= 1e-15 * big)
			return 0;
		u[0] = -c[0] / c[1];
		return 1;
	}
	double b = c[1] / c[2], cc = c[0] / c[2];
	double disc = b * b - 4 * cc;
	if (fabs(disc) < 1e-10) {
		u[0] = -0.5 * b;
		return 1;
	}
	if (disc < 0)
		return 0;
	double q = -0.5 * (b + copysign(sqrt(disc), b));
	u[0] = q;
	u[1] = cc / q;
	return 2;
}

/* The roots in [0, 1] of c (degree 2 or more), increasing. */
static int unit_roots(const double *c, int n, double *out)
{
	if (n > 2)
		return roots_in(c, n, 0, 1, out);
	double u[2];
	int nu = quadratic_roots(c, u), k = 0;
	if (nu == 2 && u[0] > u[1]) { double x = u[0]; u[0] = u[1]; u[1] = x; }
	for (int i = 0; i < nu; i++)
		if (u[i] >= 0 && u[i] <= 1)
			out[k++] = u[i];
	return k;
}

/* Can c (degree n) have a root in [0, 1]? Not when its Bernstein
 * coefficients there all have one strict sign. */
static bool may_vanish(const double *c, int n)
{
	double binom[11][11];
	for (int i = 0; i <= n; i++) {
		binom[i][0] = binom[i][i] = 1;
		for (int j = 1; j < i; j++)
			binom[i][j] = binom[i - 1][j - 1] + binom[i - 1][j];
	}
	int sign = 0;
	for (int k = 0; k <= n; k++) {
		double b = 0;
		for (int i = 0; i <= k; i++)
			b += binom[k][i] / binom[n][i] * c[i];
		int s = b > 0 ? 1 : b < 0 ? -1 : 0;
		if (s == 0 || (sign && s != sign))
			return true;
		sign = s;
	}
	return false;
}

/* The crossings of the line o + t d (d unit) with one segment's closing
 * discs and envelope, appended to out (room for at least 22). */
static int seg_hits(const Seg *s, Vec3 o, Vec3 d, Hit *out)
{
	int n = 0;
	for (int e = 0; e < 2; e++) {
		double dot1 = v3dot(d, s->cd[e]);
		if (!(fabs(dot1) > 1e-10 * v3len(s->cd[e])))
			continue;
		Vec3 v = v3sub(o, s->end[e].c);
		double t = -(v3dot(v, s->cd[e]) + s->end[e].r * s->rd[e]) / dot1;
		if (!isfinite(t))
			continue;
		Vec3 dc = v3sub(v3madd(o, d, t), s->end[e].c);
		if (v3dot(dc, dc) < s->end[e].r * s->end[e].r) {
			out[n].t = t;
			out[n].n = v3norm(e ? s->cd[e] : v3neg(s->cd[e]));
			n++;
		}
	}

	/* Q(u) = (o - C(0)) - (C(u) - C(0)); A = 2 d.Q, B = Q.Q - R^2 */
	int deg = s->deg;
	Vec3 q[4];
	q[0] = v3sub(o, s->cc[0]);
	for (int k = 1; k <= deg; k++)
		q[k] = v3neg(s->cc[k]);
	double A[4] = {0}, B[7] = {0}, dA[3] = {0}, dB[6] = {0};
	for (int k = 0; k <= deg; k++) {
		A[k] = 2 * v3dot(d, q[k]);
		for (int j = 0; j <= deg; j++)
			B[k + j] += v3dot(q[k], q[j]) - s->rc[k] * s->rc[j];
	}
	for (int k = 1; k <= deg; k++)
		dA[k - 1] = k * A[k];
	for (int k = 1; k <= 2 * deg; k++)
		dB[k - 1] = k * B[k];
	/* B'^2 - A A' B' + A'^2 B, degree 4 deg - 2 */
	int np = 4 * deg - 2;
	double P[11] = {0}, AdA[6] = {0};
	pmul_add(dB, 2 * deg - 1, dB, 2 * deg - 1, 1, P);
	pmul_add(A, deg, dA, deg - 1, 1, AdA);
	pmul_add(AdA, 2 * deg - 1, dB, 2 * deg - 1, -1, P);
	double dA2[5] = {0};
	pmul_add(dA, deg - 1, dA, deg - 1, 1, dA2);
	pmul_add(dA2, 2 * deg - 2, B, 2 * deg, 1, P);
	if (deg == 3 && !may_vanish(P, np))
		return n;
	double roots[10];
	int nr = unit_roots(P, np, roots);
	for (int i = 0; i < nr; i++) {
		double u = roots[i];
		if (deg == 1) {
			double fp1 = dA[0];
			if (fabs(fp1) > 1e-4 * s->clen) {
				double t = -(dB[0] + dB[1] * u) / fp1;
				if (isfinite(t)) {
					out[n].t = t;
					out[n].n = v3norm(v3sub(v3madd(o, d, t), seg_centre(s, u)));
					n++;
				}
				continue;
			}
		}
		Ball b = {seg_centre(s, u), seg_radius(s, u)};
		n += ball_hits(o, d, &b, out + n);
	}
	return n;
}

/* By distance; at a tie (the closing discs two cubic segments share)
 * the entry first, so that a joint adds no crossing of its own. */
static int by_t(const void *a, const void *b)
{
	const Hit *x = a, *y = b;
	if (x->t != y->t)
		return x->t < y->t ? -1 : 1;
	return (int)y->enter - (int)x->enter;
}

/* POV-Ray's Find_Valid_Points: a crossing is kept when it enters while
 * outside every part or leaves the only part the line is in; the count
 * starts inside one part, the first and last crossings are always kept. */
static int thin(Hit *h, int n)
{
	int inside = 1, k = 1;
	for (int i = 1; i < n; i++) {
		if (i == n - 1) {
			h[k++] = h[i];
			break;
		}
		bool enter = h[i].enter;
		bool keep = enter ? inside == 0 : inside == 1;
		inside += enter ? 1 : -1;
		if (keep)
			h[k++] = h[i];
	}
	return n > 0 ? k : 0;
}

static int sweep_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                           Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Sweep *sw = o->data;
	double dl = v3len(r->d);
	if (!(dl > 0))
		return 0;
	Vec3 d = v3scale(r->d, 1.0 / dl);
	if (!line_meets_box(r->o, d, sw->lo, sw->hi))
		return 0;
	/* solve from the line's point nearest the middle */
	double ts = v3dot(v3sub(sw->mid, r->o), d);
	Vec3 base = v3madd(r->o, d, ts);

	Hit h[SWEEP_BUF];
	int n = 0;
	for (int i = 0; i < sw->nball && n + 2 <= SWEEP_BUF; i++)
		n += ball_hits(base, d, &sw->ball[i], h + n);
	for (int i = 0; i < sw->nseg && n + 22 <= SWEEP_BUF; i++)
		if (line_meets_box(base, d, sw->seg[i].lo, sw->seg[i].hi))
			n += seg_hits(&sw->seg[i], base, d, h + n);
	if (n == 0)
		return 0;
	for (int i = 0; i < n; i++)
		h[i].enter = v3dot(h[i].n, d) < 0;
	qsort(h, (size_t)n, sizeof h[0], by_t);
	n = thin(h, n);

	/* The cubic kinds keep POV-Ray's phantom crossings inside the solid
	 * (the far side of an envelope root's sphere), which move with the
	 * line: a ray restarted just off one, by the tracer's error bound of
	 * 1e-12 of the coordinates, meets it again just ahead, for ever. So the
	 * cut is ten times that bound. */
	double lim = fmax(tmin, shape_root_self_t(r, sw->size));
	lim = fmax(lim, 1e-11 * shape_maxabs(r->o) / dl);
	lim = fmax(lim, sw->tol * sw->size / dl);
	int k = 0;
	for (int i = 0; i < n && k < max; i++) {
		double t = (ts + h[i].t) / dl;
		if (!(t > lim && t < tmax))
			continue;
		out[k].t = t;
		out[k].obj = o;
		out[k].part = 0;
		out[k].p_local = v3madd(r->o, r->d, t);
		out[k].n = v3norm(h[i].n);
		k++;
	}
	return k;
}

static Vec3 sweep_normal(const Object *o, const Isect *h)
{
	(void)o;
	return h->n;
}

/* POV-Ray's test: |p - C(u)|^2 - R(u)^2 has a root in [0, 1] for some
 * segment (a point that every sphere of a segment holds has none). */
static bool sweep_inside(const Object *o, Vec3 p)
{
	const Sweep *sw = o->data;
	for (int i = 0; i < sw->nseg; i++) {
		const Seg *s = &sw->seg[i];
		if (p.x < s->lo.x || p.y < s->lo.y || p.z < s->lo.z ||
		    p.x > s->hi.x || p.y > s->hi.y || p.z > s->hi.z)
			continue;
		Vec3 q[4];
		q[0] = v3sub(p, s->cc[0]);
		for (int k = 1; k <= s->deg; k++)
			q[k] = v3neg(s->cc[k]);
		double g[7] = {0};
		for (int k = 0; k <= s->deg; k++)
			for (int j = 0; j <= s->deg; j++)
				g[k + j] += v3dot(q[k], q[j]) - s->rc[k] * s->rc[j];
		double roots[6];
		if (unit_roots(g, 2 * s->deg, roots) > 0)
			return true;
	}
	return false;
}

static bool sweep_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Sweep *sw = o->data;
	*lo = sw->lo;
	*hi = sw->hi;
	return true;
}

/* A rotation, translation or uniform scale moves the modelling spheres
 * (as POV-Ray does for a sweep without a transform of its own). */
static bool sweep_absorb(Scene *sc, Object *o, const Transform *t)
{
	double k = mat_similarity_scale(&t->fwd);
	if (k == 0)
		return false;
	const Sweep *old = o->data;
	Sweep *sw = arena_dup(&sc->arena, old, sizeof *sw);
	sw->model = arena_alloc(&sc->arena, (size_t)old->nmodel * sizeof *sw->model);
	for (int i = 0; i < old->nmodel; i++) {
		sw->model[i].c = mat_point(&t->fwd, old->model[i].c);
		sw->model[i].r = old->model[i].r * k;
	}
	sw->tol = old->tol;
	sweep_compute(&sc->arena, sw);
	o->data = sw;
	return true;
}

static const ShapeOps sweep_ops = {
	.kind = SHAPE_SPHERE_SWEEP,
	.intersect = sweep_intersect,
	.normal = sweep_normal,
	.inside = sweep_inside,
	.bounds = sweep_bounds,
	.absorb = sweep_absorb,
};

Object *sphere_sweep_new(Scene *s, int kind, const Vec3 *centres, const double *radii, int n,
                         double tolerance)
{
	if (n < 2 || (kind != SPHERE_SWEEP_LINEAR && n < 4))
		return NULL;
	Sweep *sw = arena_alloc(&s->arena, sizeof *sw);
	sw->kind = kind;
	sw->nmodel = n;
	sw->model = arena_alloc(&s->arena, (size_t)n * sizeof *sw->model);
	for (int i = 0; i < n; i++) {
		sw->model[i].c = centres[i];
		sw->model[i].r = radii[i];
	}
	sw->tol = tolerance;
	sweep_compute(&s->arena, sw);
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &sweep_ops;
	o->data = sw;
	return o;
}
