/* parametric.c: parametric { function { X(u,v) } function { Y(u,v) }
 * function { Z(u,v) } <u1,v1>, <u2,v2> [contained_by] [precompute]
 * [accuracy] [max_gradient] }, the surface (X, Y, Z)(u, v), found as
 * POV-Ray 3.7 finds it.
 *
 * The search splits the (u, v) rectangle, longer side first, depth first
 * with the lower half first. For a patch, each coordinate function is
 * bounded from its four corners and max_gradient (an edge of length d
 * whose ends differ by dy may bulge by (max_gradient d - dy) / 2 beyond
 * them, and the two edges' bounds are joined the same way across); the
 * ray's stretch inside the resulting box in x, y and z must overlap the
 * container's stretch and the other coordinates' stretches, and start
 * nearer than the best hit so far. A patch whose size (in u, v or along
 * the ray) is below `accuracy` gives a hit where the ray enters its box,
 * with the patch's low corner as its (u, v). POV-Ray subtracts the
 * accuracy from every corner value, so the surface is found shifted by
 * -accuracy on each axis, and only the nearest hit is reported; the
 * normal is the cross product of forward differences, step `accuracy`,
 * at the hit's (u, v). A parametric surface has no inside.
 *
 * `precompute depth, x, y, z` keeps the bounds of the first levels of
 * the split for the named coordinates; they equal what the search would
 * compute, so they change only the time.
 *
 * POV-Ray mixes units: the ray's stretch through a patch's bounds (a
 * distance along the ray, unit length in the world) and the patch's (u, v)
 * size are compared with one accuracy, and hits nearer than 4 * accuracy
 * are dropped. snell keeps that, since measuring along the ray in the
 * object's own space changed the pictures of scaled surfaces (see
 * docs/stability.md); only the flatness tests on the ray are relative.
 */
#include "geometry/shapes.h"
#include "geometry/function.h"
#include "base/stats.h"

#include <string.h>

typedef struct {
	ParametricSpec s;
	int pdepth;                    /* precompute levels; 0 = none */
	double *plo[3], *phi[3];       /* per coordinate, by sector (1 .. 2^depth - 1) */
} Param;

enum { PAR_STACK = 32, PAR_MAX_SECTOR = 10000000 };

static double at_uv(const FnProg *f, double u, double v)
{
	return fn_eval3(f, u, v, 0);
}

/* a and b at the ends of an edge of length dx, bounded with max_gradient */
static void edge_bounds(double dx, double a, double b, double mg, double *lo, double *hi)
{
	double ofs = (mg * dx - fabs(a - b)) / 2;
	if (ofs < 0)
		ofs = 0;
	*hi = fmax(a, b) + ofs;
	*lo = fmin(a, b) - ofs;
}

/* POV-Ray's bound of f over the patch [u0,u1] x [v0,v1]. */
static void patch_bounds(const Param *pm, const FnProg *f, double u0, double v0, double u1, double v1,
                         double *lo, double *hi, uint64_t *evals)
{
	double acc = pm->s.accuracy, mg = pm->s.max_gradient;
	double f00 = at_uv(f, u0, v0) - acc, f01 = at_uv(f, u0, v1) - acc;
	double f10 = at_uv(f, u1, v0) - acc, f11 = at_uv(f, u1, v1) - acc;
	*evals += 4;
	double l0, h0, l1, h1, junk;
	edge_bounds(v1 - v0, f00, f01, mg, &l0, &h0);
	edge_bounds(v1 - v0, f10, f11, mg, &l1, &h1);
	edge_bounds(u1 - u0, h0, h1, mg, &junk, hi);
	edge_bounds(u1 - u0, l0, l1, mg, lo, &junk);
}

/* The precomputed levels: sector k covers what the search's sector k
 * covers (children 2k low half, 2k + 1 high half). */
static void precompute(Param *pm, int k, double u0, double v0, double u1, double v1, int last)
{
	if (k >= last) {
		uint64_t ev = 0;
		for (int j = 0; j < 3; j++)
			if (pm->plo[j])
				patch_bounds(pm, pm->s.fn[j], u0, v0, u1, v1, &pm->plo[j][k], &pm->phi[j][k], &ev);
		return;
	}
	if (u1 - u0 < v1 - v0) {
		double vm = (v0 + v1) / 2;
		precompute(pm, 2 * k, u0, v0, u1, vm, last);
		precompute(pm, 2 * k + 1, u0, vm, u1, v1, last);
	} else {
		double um = (u0 + u1) / 2;
		precompute(pm, 2 * k, u0, v0, um, v1, last);
		precompute(pm, 2 * k + 1, um, v0, u1, v1, last);
	}
	for (int j = 0; j < 3; j++)
		if (pm->plo[j]) {
			pm->phi[j][k] = fmax(pm->phi[j][2 * k], pm->phi[j][2 * k + 1]);
			pm->plo[j][k] = fmin(pm->plo[j][2 * k], pm->plo[j][2 * k + 1]);
		}
}

/* The container's stretch of the line (t1 may be negative for a sphere,
 * as POV-Ray has it; the box's starts at 0). */
static bool container_span(const Param *pm, const Ray *r, double dl, double *t1, double *t2)
{
	const ParametricSpec *s = &pm->s;
	if (s->sphere) {
		Vec3 d = v3scale(r->d, 1 / dl);
		Vec3 oc = v3sub(s->centre, r->o);
		double tc = v3dot(oc, d), r2 = s->radius * s->radius;
		if (v3dot(oc, oc) >= r2 && tc < 0)
			return false;
		Vec3 perp = v3madd(oc, d, -tc);
		double h2 = r2 - v3dot(perp, perp);
		if (!(h2 > 1e-10 * fmin(r2, 1)))
			return false;
		double h = sqrt(h2);
		*t1 = (tc - h) / dl;
		*t2 = (tc + h) / dl;
		return true;
	}
	double a = 0, b = INFINITY;
	const double o[3] = {r->o.x, r->o.y, r->o.z}, d[3] = {r->d.x, r->d.y, r->d.z};
	const double lo[3] = {s->lo.x, s->lo.y, s->lo.z}, hi[3] = {s->hi.x, s->hi.y, s->hi.z};
	for (int k = 0; k < 3; k++) {
		if (fabs(d[k]) <= 1e-10 * dl) {
			if (o[k] < lo[k] || o[k] > hi[k])
				return false;
			continue;
		}
		double x = (lo[k] - o[k]) / d[k], y = (hi[k] - o[k]) / d[k];
		if (x > y) { double z = x; x = y; y = z; }
		a = fmax(a, x);
		b = fmin(b, y);
		if (a > b)
			return false;
	}
	*t1 = a;
	*t2 = b;
	return true;
}

static int par_intersect(const Object *o, const Ray *r, double tmin, double tmax, Isect *out, int max,
                         struct Stats *st)
{
	const Param *pm = o->data;
	const ParametricSpec *s = &pm->s;
	double dl = v3len(r->d);
	if (max < 1 || !(dl > 0))
		return 0;
	double depth1, depth2;
	if (!container_span(pm, r, dl, &depth1, &depth2))
		return 0;
	/* lengths along the ray in the object's units: t * dl */
	double acc_t = s->accuracy;
	if (depth1 == depth2)
		depth1 = 0;
	if ((depth1 += 4 * acc_t) > depth2)
		return 0;
	const double P[3] = {r->o.x, r->o.y, r->o.z}, D[3] = {r->d.x, r->d.y, r->d.z};
	bool flat[3];
	for (int k = 0; k < 3; k++)
		flat[k] = fabs(D[k]) < 1e-10 * dl;
	int maxpre = pm->pdepth ? 1 << pm->pdepth : 0;

	double lo[2][PAR_STACK], hi[2][PAR_STACK];
	int sector[PAR_STACK];
	lo[0][0] = s->u1; hi[0][0] = s->u2;
	lo[1][0] = s->v1; hi[1][0] = s->v2;
	sector[0] = 1;
	double best = HUGE_VAL, bu = 0, bv = 0;
	uint64_t evals = 0;
	int i = 0;
	while (i >= 0) {
		double u0 = lo[0][i], u1 = hi[0][i], v0 = lo[1][i], v1 = hi[1][i];
		double len = u1 - u0;
		int split = 0;
		if (v1 - v0 > len) {
			len = v1 - v0;
			split = 1;
		}
		double tlo[3], thi[3], tlen = 0, tpot = 0;
		bool miss = false;
		for (int k = 0; k < 3 && !miss; k++) {
			double flo, fhi;
			if (sector[i] < maxpre && pm->plo[k]) {
				flo = pm->plo[k][sector[i]];
				fhi = pm->phi[k][sector[i]];
			} else {
				patch_bounds(pm, s->fn[k], u0, v0, u1, v1, &flo, &fhi, &evals);
			}
			if (flat[k]) {
				miss = fhi < P[k] || flo > P[k];
				continue;
			}
			double a = (fhi - P[k]) / D[k], b = (flo - P[k]) / D[k];
			if (a > b) { double z = a; a = b; b = z; }
			if (a > depth2 || b < depth1 || (tpot = a) > best) {
				miss = true;
				break;
			}
			for (int j = 0; j < k; j++)
				if (!flat[j] && (a > thi[j] || b < tlo[j]))
					miss = true;
			tlo[k] = a;
			thi[k] = b;
			tlen = fmax(tlen, b - a);
		}
		if (miss) {
			i--;
			continue;
		}
		len = fmin(len, tlen);
		if (len < s->accuracy || i + 1 >= PAR_STACK) {
			if (best > tpot && tpot > depth1) {
				best = tpot;
				bu = u0;
				bv = v0;
			}
			i--;
			continue;
		}
		/* the low half on top, searched first */
		sector[i] = sector[i] * 2 >= PAR_MAX_SECTOR ? PAR_MAX_SECTOR : sector[i] * 2;
		sector[i + 1] = sector[i];
		sector[i]++;
		i++;
		lo[0][i] = u0; hi[0][i] = u1;
		lo[1][i] = v0; hi[1][i] = v1;
		double mid = (hi[split][i] + lo[split][i]) / 2;
		hi[split][i] = mid;
		lo[split][i - 1] = mid;
	}
	if (st)
		st->function_evals += evals;
	if (!(best < depth2) || !(best > tmin && best < tmax))
		return 0;
	out[0].t = best;
	out[0].obj = o;
	out[0].part = 0;
	out[0].p_local = v3madd(r->o, r->d, best);
	out[0].u = bu;
	out[0].n = v3(bu, bv, 0);      /* the hit's (u, v) */
	return 1;
}

static Vec3 par_normal(const Object *o, const Isect *h)
{
	const Param *pm = o->data;
	const ParametricSpec *s = &pm->s;
	double u = h->n.x, v = h->n.y, e = s->accuracy;
	Vec3 p, pu, pv;
	double *c[3] = {&p.x, &p.y, &p.z}, *cu[3] = {&pu.x, &pu.y, &pu.z}, *cv[3] = {&pv.x, &pv.y, &pv.z};
	for (int k = 0; k < 3; k++) {
		*c[k] = at_uv(s->fn[k], u, v);
		*cu[k] = at_uv(s->fn[k], u + e, v);
		*cv[k] = at_uv(s->fn[k], u, v + e);
	}
	Vec3 n = v3norm(v3cross(v3sub(pu, p), v3sub(pv, p)));
	if (!(v3dot(n, n) > 0) || !isfinite(n.x + n.y + n.z))
		return v3(0, 1, 0);
	return n;
}

static bool par_inside(const Object *o, Vec3 p)
{
	(void)o;
	(void)p;
	return false;
}

static bool par_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const ParametricSpec *s = &((const Param *)o->data)->s;
	if (s->sphere) {
		Vec3 rr = v3(s->radius, s->radius, s->radius);
		*lo = v3sub(s->centre, rr);
		*hi = v3add(s->centre, rr);
	} else {
		*lo = s->lo;
		*hi = s->hi;
	}
	return true;
}

static bool par_uv(const Object *o, const Isect *h, double uv[2])
{
	(void)o;
	uv[0] = h->n.x;
	uv[1] = h->n.y;
	return true;
}

static const ShapeOps par_ops = {
	.kind = SHAPE_PARAMETRIC,
	.intersect = par_intersect,
	.normal = par_normal,
	.inside = par_inside,
	.bounds = par_bounds,
	.hit_uv = par_uv,
};

Object *parametric_new(Scene *sc, const ParametricSpec *spec)
{
	Param *pm = arena_alloc(&sc->arena, sizeof *pm);
	pm->s = *spec;
	if (pm->s.u1 > pm->s.u2) { double z = pm->s.u1; pm->s.u1 = pm->s.u2; pm->s.u2 = z; }
	if (pm->s.v1 > pm->s.v2) { double z = pm->s.v1; pm->s.v1 = pm->s.v2; pm->s.v2 = z; }
	if (spec->precompute_depth > 0 && spec->precompute_flags) {
		pm->pdepth = spec->precompute_depth;
		size_t n = (size_t)1 << pm->pdepth;
		for (int j = 0; j < 3; j++)
			if (spec->precompute_flags & (1 << j)) {
				pm->plo[j] = arena_alloc(&sc->arena, n * sizeof(double));
				pm->phi[j] = arena_alloc(&sc->arena, n * sizeof(double));
			}
		precompute(pm, 1, pm->s.u1, pm->s.v1, pm->s.u2, pm->s.v2, 1 << (pm->pdepth - 1));
	}
	Object *o = arena_alloc(&sc->arena, sizeof *o);
	o->ops = &par_ops;
	o->data = pm;
	return o;
}
