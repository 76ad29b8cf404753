/* lathe.c: lathe { [spline] n, <r,h>... } and sor { n, <r,h>... [open] }.
 *
 * Both turn a curve in the (radius, height) plane around the y axis.
 *
 * A lathe's curve is made of linear, quadratic, cubic (Catmull-Rom) or
 * Bezier pieces, each the cubic (x(w), y(w)), w in [0,1], built as POV-Ray
 * builds it. A ray meets the turned piece where |P + t D|_xz = x(w) with
 * t D.y = y(w) - P.y; multiplying out by D.y^2 leaves one polynomial in w
 * of twice the piece's degree (up to 6), whose roots in [0,1] roots.c
 * finds. For a ray that is horizontal the height fixes w and a quadratic
 * gives t. Inside is crossing parity of the radial half-line in the
 * (r, h) plane, as in POV-Ray, so a curve that is not closed still has an
 * inside.
 *
 * A sor (surface of revolution) is instead r^2 = f(h), f a cubic per piece
 * matching the radii and slopes at the points (Hermite interpolation), so
 * along a ray it is a cubic in t; its flat ends are capped unless `open`.
 * Its cubic is solved about the middle of the part of the ray inside the
 * bounding cylinder, which keeps the coefficients of the object's size.
 */
#include "geometry/shapes.h"
#include "geometry/roots.h"
#include "base/stats.h"

typedef struct {
	double A[2], B[2], C[2], D[2];
} Piece;

typedef struct {
	int n;
	Piece *pc;
	double r1, r2, h1, h2;
	double *ph1, *ph2;              /* each piece's height range */
} Lathe;

static double pc_at(const Piece *s, int k, double w)
{
	return ((s->A[k] * w + s->B[k]) * w + s->C[k]) * w + s->D[k];
}

static double pc_slope(const Piece *s, int k, double w)
{
	return (3 * s->A[k] * w + 2 * s->B[k]) * w + s->C[k];
}

/* a (degree na) times b (degree nb), added into out */
static void poly_mul_add(const double *a, int na, const double *b, int nb, double f, double *out)
{
	for (int i = 0; i <= na; i++)
		for (int j = 0; j <= nb; j++)
			out[i + j] += f * a[i] * b[j];
}

static int lathe_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                           Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Lathe *la = o->data;
	Vec3 D = r->d;
	double dd = v3dot(D, D);
	if (!(dd > 0))
		return 0;
	/* solve from the point of the ray nearest the middle of the bounding
	 * cylinder (t0 is added back), keeping the coefficients small */
	double t0 = v3dot(v3sub(v3(0, 0.5 * (la->h1 + la->h2), 0), r->o), D) / dd;
	Vec3 P = v3madd(r->o, D, t0);
	double rr = D.x * D.x + D.z * D.z;
	/* the ray's distance from the axis against the largest radius */
	if (rr > 0) {
		double c = P.x * D.z - P.z * D.x;
		if (c * c > la->r2 * la->r2 * rr * (1 + 1e-9))
			return 0;
	} else if (P.x * P.x + P.z * P.z > la->r2 * la->r2) {
		return 0;
	}
	double size = fmax(la->r2, fmax(fabs(la->h1), fabs(la->h2)));
	double lim = fmax(tmin, shape_root_self_t(r, size)) - t0;
	tmax -= t0;
	double m = D.x * P.x + D.z * P.z, q = P.x * P.x + P.z * P.z;
	double dl = sqrt(rr + D.y * D.y);
	bool flat = !(fabs(D.y) > 1e-10 * dl);
	int n = 0;
	for (int i = 0; i < la->n && n < max; i++) {
		const Piece *s = &la->pc[i];
		if (!flat) {
			double ty1 = (la->ph1[i] - P.y) / D.y, ty2 = (la->ph2[i] - P.y) / D.y;
			if (fmax(ty1, ty2) <= lim || fmin(ty1, ty2) >= tmax)
				continue;
		} else if (P.y < la->ph1[i] - 1e-12 * size || P.y > la->ph2[i] + 1e-12 * size) {
			continue;
		}
		double X[4] = {s->D[0], s->C[0], s->B[0], s->A[0]};
		double Y[4] = {s->D[1] - P.y, s->C[1], s->B[1], s->A[1]};
		double c[7] = {0};
		double w[6];
		int nw;
		if (flat) {
			nw = roots_in(Y, 3, 0, 1, w);
		} else {
			poly_mul_add(Y, 3, Y, 3, rr, c);
			double y1[4] = {2 * D.y * m * Y[0], 2 * D.y * m * Y[1], 2 * D.y * m * Y[2], 2 * D.y * m * Y[3]};
			for (int k = 0; k < 4; k++)
				c[k] += y1[k];
			poly_mul_add(X, 3, X, 3, -D.y * D.y, c);
			c[0] += D.y * D.y * q;
			nw = roots_in(c, 6, 0, 1, w);
		}
		for (int j = 0; j < nw && n < max; j++) {
			double ts[2];
			int nt = 0;
			if (!flat) {
				ts[nt++] = (pc_at(s, 1, w[j]) - P.y) / D.y;
			} else {
				double x = pc_at(s, 0, w[j]), t0, t1;
				if (shape_quadratic(rr, m, q - x * x, &t0, &t1) == 2) {
					ts[nt++] = t0;
					ts[nt++] = t1;
				}
			}
			for (int k = 0; k < nt && n < max; k++) {
				if (!(ts[k] > lim && ts[k] < tmax))
					continue;
				out[n].t = ts[k] + t0;
				out[n].obj = o;
				out[n].p_local = v3madd(P, D, ts[k]);
				out[n].part = i;
				out[n].u = w[j];
				n++;
			}
		}
	}
	return n;
}

static Vec3 lathe_normal(const Object *o, const Isect *h)
{
	const Lathe *la = o->data;
	const Piece *s = &la->pc[h->part];
	Vec3 p = h->p_local;
	double r = sqrt(p.x * p.x + p.z * p.z);
	if (!(r > 1e-10))
		return v3(0, 1, 0);
	double dx = pc_slope(s, 0, h->u), dy = pc_slope(s, 1, h->u);
	Vec3 n = v3(dy * p.x / r, -dx, dy * p.z / r);
	double l = v3len(n);
	return l > 0 ? v3scale(n, 1 / l) : v3(0, 1, 0);
}

static bool lathe_inside(const Object *o, Vec3 p)
{
	const Lathe *la = o->data;
	if (!(p.y >= la->h1 && p.y <= la->h2))
		return false;
	double r = sqrt(p.x * p.x + p.z * p.z);
	if (!(r >= la->r1 && r <= la->r2))
		return false;
	int nc = 0;
	for (int i = 0; i < la->n; i++) {
		const Piece *s = &la->pc[i];
		if (p.y < la->ph1[i] - 1e-10 || p.y > la->ph2[i] + 1e-10)
			continue;
		double c[4] = {s->D[1] - p.y, s->C[1], s->B[1], s->A[1]}, w[3];
		int k = roots_in(c, 3, 0, 1, w);
		for (int j = 0; j < k; j++)
			if (pc_at(s, 0, w[j]) >= r)
				nc++;
	}
	return nc & 1;
}

static bool lathe_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Lathe *la = o->data;
	*lo = v3(-la->r2, la->h1, -la->r2);
	*hi = v3(la->r2, la->h2, la->r2);
	return true;
}

/* uv_mapping's uv (POV-Ray's Lathe::UVCoord): u the turn around the y
 * axis from +x towards +z, v how far along the curve, each piece an equal
 * share (piece i from i/n to (i+1)/n by its parameter), at most 1. */
static bool lathe_hit_uv(const Object *o, const Isect *h, double uv[2])
{
	const Lathe *la = o->data;
	uv[0] = shape_uv_turn(h->p_local.x, h->p_local.z);
	uv[1] = fmin(1.0, (h->u + h->part) / la->n);
	return true;
}

static const ShapeOps lathe_ops = {
	.kind = SHAPE_LATHE,
	.intersect = lathe_intersect,
	.normal = lathe_normal,
	.inside = lathe_inside,
	.bounds = lathe_bounds,
	.hit_uv = lathe_hit_uv,
};

Object *lathe_new(Scene *sc, int kind, const double (*pt)[2], int npts)
{
	Lathe *la = arena_alloc(&sc->arena, sizeof *la);
	int ns = kind == SPLINE_LINEAR ? npts - 1 : kind == SPLINE_QUADRATIC ? npts - 2
	       : kind == SPLINE_CUBIC ? npts - 3 : npts / 4;
	if (ns < 1)
		ns = 0;
	la->pc = arena_alloc(&sc->arena, (size_t)(ns ? ns : 1) * sizeof *la->pc);
	la->ph1 = arena_alloc(&sc->arena, (size_t)(ns ? ns : 1) * sizeof *la->ph1);
	la->ph2 = arena_alloc(&sc->arena, (size_t)(ns ? ns : 1) * sizeof *la->ph2);
	la->r1 = la->h1 = INFINITY;
	la->r2 = la->h2 = -INFINITY;
	for (int sgi = 0, i = 0; sgi < ns; sgi++) {
		Piece *s = &la->pc[sgi];
		double ex[2][4];
		int ne = 2;
		for (int k = 0; k < 2; k++) {
			double p0 = pt[i][k], p1 = pt[i + 1][k];
			double p2 = kind != SPLINE_LINEAR ? pt[i + 2][k] : 0;
			double p3 = kind == SPLINE_CUBIC || kind == SPLINE_BEZIER ? pt[i + 3][k] : 0;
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
			default:
				s->A[k] = p3 - 3 * p2 + 3 * p1 - p0;
				s->B[k] = 3 * p2 - 6 * p1 + 3 * p0;
				s->C[k] = 3 * p1 - 3 * p0;
				s->D[k] = p0;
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
				double c[3] = {s->C[k], 2 * s->B[k], 3 * s->A[k]}, w[2];
				int nr = roots_in(c, 2, 0, 1, w);
				for (int j = 0; j < nr; j++) {
					lo[k] = fmin(lo[k], pc_at(s, k, w[j]));
					hi[k] = fmax(hi[k], pc_at(s, k, w[j]));
				}
			}
		}
		la->ph1[sgi] = lo[1];
		la->ph2[sgi] = hi[1];
		la->r1 = fmin(la->r1, lo[0]);
		la->r2 = fmax(la->r2, hi[0]);
		la->h1 = fmin(la->h1, lo[1]);
		la->h2 = fmax(la->h2, hi[1]);
		i += kind == SPLINE_BEZIER ? 4 : 1;
	}
	la->n = ns;
	Object *o = arena_alloc(&sc->arena, sizeof *o);
	o->ops = &lathe_ops;
	o->data = la;
	return o;
}

/* ---- sor ---------------------------------------------------------------- */

typedef struct {
	int n;
	double (*k)[4];                 /* r^2 = ((A h + B) h + C) h + D per piece */
	double *ph1, *ph2;
	double r2, h1, h2;
	double base_r2, cap_r2;
	bool closed;
} Sor;

enum { SOR_CURVE, SOR_BASE, SOR_CAP };

static double sor_f(const double *k, double h)
{
	return ((k[0] * h + k[1]) * h + k[2]) * h + k[3];
}

static int sor_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                         Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Sor *so = o->data;
	Vec3 P = r->o, D = r->d;
	double size = fmax(so->r2, fmax(fabs(so->h1), fabs(so->h2)));
	double lim = fmax(tmin, shape_root_self_t(r, size));
	/* the part of the ray inside the bounding cylinder */
	double ta = lim, tb = tmax;
	if (D.y != 0) {
		double t1 = (so->h1 - P.y) / D.y, t2 = (so->h2 - P.y) / D.y;
		ta = fmax(ta, fmin(t1, t2));
		tb = fmin(tb, fmax(t1, t2));
	} else if (P.y < so->h1 || P.y > so->h2) {
		return 0;
	}
	double rr = D.x * D.x + D.z * D.z;
	double m = D.x * P.x + D.z * P.z, q = P.x * P.x + P.z * P.z;
	double R2 = so->r2 * so->r2 * (1 + 1e-9);
	if (rr > 0) {
		double t0, t1;
		if (shape_quadratic(rr, m, q - R2, &t0, &t1) < 2)
			return 0;
		ta = fmax(ta, t0);
		tb = fmin(tb, t1);
	} else if (q > R2) {
		return 0;
	}
	int n = 0;
	if (so->closed && D.y != 0) {
		double hs[2] = {so->h1, so->h2}, rs[2] = {so->base_r2, so->cap_r2};
		for (int k = 0; k < 2 && n < max; k++) {
			/* POV-Ray caps only radii^2 above 1e-4; here that is taken
			 * relative to the largest radius, so the cap stays at any scale */
			if (!(rs[k] > 1e-4 * fmax(so->r2 * so->r2, 1e-300)))
				continue;
			if (shape_starts_on_plane(P, v3(0, 1, 0), v3(0, hs[k], 0)))
				continue;
			double t = (hs[k] - P.y) / D.y;
			if (!(t > lim && t < tmax))
				continue;
			double u = P.x + t * D.x, v = P.z + t * D.z;
			if (u * u + v * v <= rs[k]) {
				out[n].t = t;
				out[n].obj = o;
				out[n].p_local = v3madd(P, D, t);
				out[n].part = k == 0 ? SOR_BASE : SOR_CAP;
				out[n].u = 0;
				n++;
			}
		}
	}
	if (!(ta < tb) || !isfinite(ta) || !isfinite(tb))
		return n;
	double tm = 0.5 * (ta + tb), hw = 0.5 * (tb - ta);
	Vec3 Q = v3madd(P, D, tm);
	double mq = D.x * Q.x + D.z * Q.z, qq = Q.x * Q.x + Q.z * Q.z;
	for (int i = 0; i < so->n && n < max; i++) {
		const double *k = so->k[i];
		double A = k[0], B = k[1], C = k[2];
		double c[4] = {
			Q.y * (Q.y * (A * Q.y + B) + C) + k[3] - qq,
			D.y * (Q.y * (3 * A * Q.y + 2 * B) + C) - 2 * mq,
			D.y * D.y * (3 * A * Q.y + B) - rr,
			A * D.y * D.y * D.y,
		};
		double s[3];
		int ns = roots_in(c, 3, -hw, hw, s);
		for (int j = 0; j < ns && n < max; j++) {
			double t = tm + s[j];
			if (!(t > lim && t < tmax))
				continue;
			double h = P.y + t * D.y;
			if (h < so->ph1[i] || h > so->ph2[i])
				continue;
			out[n].t = t;
			out[n].obj = o;
			out[n].p_local = v3madd(Q, D, s[j]);
			out[n].part = SOR_CURVE;
			out[n].u = i;
			n++;
		}
	}
	return n;
}

static Vec3 sor_normal(const Object *o, const Isect *h)
{
	const Sor *so = o->data;
	if (h->part == SOR_BASE)
		return v3(0, -1, 0);
	if (h->part == SOR_CAP)
		return v3(0, 1, 0);
	const double *k = so->k[(int)h->u];
	Vec3 p = h->p_local;
	double d = 0.5 * (p.y * (3 * k[0] * p.y + 2 * k[1]) + k[2]);
	Vec3 n = v3(p.x, -d, p.z);
	double l = v3len(n);
	return l > 0 ? v3scale(n, 1 / l) : v3(0, 1, 0);
}

static bool sor_inside(const Object *o, Vec3 p)
{
	const Sor *so = o->data;
	if (!(p.y >= so->h1 && p.y <= so->h2))
		return false;
	double r0 = p.x * p.x + p.z * p.z;
	if (r0 > so->r2 * so->r2)
		return false;
	for (int i = 0; i < so->n; i++)
		if (p.y >= so->ph1[i] && p.y <= so->ph2[i])
			return r0 <= sor_f(so->k[i], p.y);
	return false;
}

static bool sor_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Sor *so = o->data;
	*lo = v3(-so->r2, so->h1, -so->r2);
	*hi = v3(so->r2, so->h2, so->r2);
	return true;
}

/* uv_mapping's uv (POV-Ray's Sor::UVCoord): u as a lathe's; v along the
 * curve by height, each piece an equal share; on the base disc v runs from
 * -1 at the centre to 0 at the rim, on the cap from 2 down to 1. */
static bool sor_hit_uv(const Object *o, const Isect *h, double uv[2])
{
	const Sor *so = o->data;
	Vec3 p = h->p_local;
	uv[0] = shape_uv_turn(p.x, p.z);
	double r = sqrt(p.x * p.x + p.z * p.z);
	if (h->part == SOR_BASE) {
		uv[1] = r / sqrt(so->base_r2) - 1;
	} else if (h->part == SOR_CAP) {
		uv[1] = 2 - r / sqrt(so->cap_r2);
	} else {
		int i = (int)h->u;
		double per = 1.0 / so->n;
		uv[1] = (p.y - so->ph1[i]) / (so->ph2[i] - so->ph1[i]) * per + i * per;
	}
	return true;
}

static const ShapeOps sor_ops = {
	.kind = SHAPE_SOR,
	.intersect = sor_intersect,
	.normal = sor_normal,
	.inside = sor_inside,
	.bounds = sor_bounds,
	.hit_uv = sor_hit_uv,
};

/* Solve the 4x4 system m x = b by elimination with partial pivoting. */
static bool solve4(double m[4][4], double b[4], double x[4])
{
	for (int c = 0; c < 4; c++) {
		int piv = c;
		for (int r = c + 1; r < 4; r++)
			if (fabs(m[r][c]) > fabs(m[piv][c]))
				piv = r;
		if (m[piv][c] == 0)
			return false;
		for (int k = 0; k < 4; k++) {
			double t = m[c][k]; m[c][k] = m[piv][k]; m[piv][k] = t;
		}
		double t = b[c]; b[c] = b[piv]; b[piv] = t;
		for (int r = c + 1; r < 4; r++) {
			double f = m[r][c] / m[c][c];
			for (int k = c; k < 4; k++)
				m[r][k] -= f * m[c][k];
			b[r] -= f * b[c];
		}
	}
	for (int r = 3; r >= 0; r--) {
		double s = b[r];
		for (int k = r + 1; k < 4; k++)
			s -= m[r][k] * x[k];
		x[r] = s / m[r][r];
	}
	return true;
}

Object *sor_new(Scene *sc, const double (*pt)[2], int npts, bool open)
{
	Sor *so = arena_alloc(&sc->arena, sizeof *so);
	int ns = npts - 3;
	so->closed = !open;
	so->k = arena_alloc(&sc->arena, (size_t)ns * sizeof *so->k);
	so->ph1 = arena_alloc(&sc->arena, (size_t)ns * sizeof *so->ph1);
	so->ph2 = arena_alloc(&sc->arena, (size_t)ns * sizeof *so->ph2);
	so->h1 = INFINITY;
	so->h2 = -INFINITY;
	so->r2 = 0;
	for (int i = 0; i < ns; i++) {
		if (fabs(pt[i + 2][1] - pt[i][1]) < 1e-10 || fabs(pt[i + 3][1] - pt[i + 1][1]) < 1e-10)
			return NULL;
		double w1 = pt[i + 1][1], w2 = pt[i + 2][1];
		double b[4] = {
			pt[i + 1][0] * pt[i + 1][0],
			pt[i + 2][0] * pt[i + 2][0],
			2 * pt[i + 1][0] * (pt[i + 2][0] - pt[i][0]) / (pt[i + 2][1] - pt[i][1]),
			2 * pt[i + 2][0] * (pt[i + 3][0] - pt[i + 1][0]) / (pt[i + 3][1] - pt[i + 1][1]),
		};
		double m[4][4] = {
			{w1 * w1 * w1, w1 * w1, w1, 1},
			{w2 * w2 * w2, w2 * w2, w2, 1},
			{3 * w1 * w1, 2 * w1, 1, 0},
			{3 * w2 * w2, 2 * w2, 1, 0},
		};
		double *k = so->k[i];
		if (!solve4(m, b, k))
			return NULL;
		double rmax = fmax(pt[i + 1][0], pt[i + 2][0]);
		double c[3] = {k[2], 2 * k[1], 3 * k[0]}, hs[2];
		int nr = roots_in(c, 2, w1, w2, hs);
		for (int j = 0; j < nr; j++) {
			double f = sor_f(k, hs[j]);
			if (f > 0)
				rmax = fmax(rmax, sqrt(f));
		}
		so->ph1[i] = w1;
		so->ph2[i] = w2;
		so->r2 = fmax(so->r2, rmax);
		so->h1 = fmin(so->h1, w1);
		so->h2 = fmax(so->h2, w2);
	}
	so->n = ns;
	so->cap_r2 = fmax(0, sor_f(so->k[ns - 1], so->ph2[ns - 1]));
	so->base_r2 = fmax(0, sor_f(so->k[0], so->ph1[0]));
	Object *o = arena_alloc(&sc->arena, sizeof *o);
	o->ops = &sor_ops;
	o->data = so;
	return o;
}
