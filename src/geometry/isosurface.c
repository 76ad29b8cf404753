/* isosurface.c: isosurface { function { F } contained_by { box | sphere } ... },
 * the surface F(p) = threshold inside a container, solid where F < threshold.
 *
 * The root finding is POV-Ray 3.7's (R. Suzuki's "method 2"): along the
 * ray's stretch inside the container, an interval [t1, t2] can hold a root
 * only if f(t1) + f(t2) < max_gradient * length, since f cannot fall
 * faster than the gradient bound; such an interval is halved, near half
 * first, until it is shorter than `accuracy`, and its far end is the root
 * if f is negative there. The first crossing found after a root starts the
 * next search (max_trace of them), with the sign of f flipped so that the
 * search always looks for f going from positive to negative. Where the ray
 * enters the solid through the container's wall, the wall itself is the
 * surface. The same offsets (5 * accuracy past a root, the container
 * entries) and the same sign games as POV-Ray keep the pictures equal.
 *
 * POV-Ray keeps a per-thread cache across rays and grows max_gradient under
 * `evaluate` from ray to ray; both make a pixel depend on the rays traced
 * before it, so here every ray starts from the declared max_gradient.
 * The largest gradient met is kept (atomically, any thread) for the
 * "max_gradient too low / too high" report after the render.
 */
#include "geometry/shapes.h"
#include "geometry/function.h"
#include "base/stats.h"

#include <float.h>
#include <stdio.h>
#include <stdatomic.h>
#include <stdint.h>
#include <string.h>

#define BOUND_HUGE 2.0e10
#define ISO_EPSILON 1.0e-10

typedef struct {
	const FnProg *fn;
	IsoParams prm;
	_Atomic uint64_t gradient;     /* bits of a non-negative double */
} Iso;

/* One ray's search state. */
typedef struct {
	const Iso *iso;
	Vec3 o, d;
	double vlen;                   /* |d|: t to local length */
	double inv;                    /* +1 or -1: which side counts as outside */
	double maxg;
	double found_gradient;
	uint64_t evals;
	double last_t, last_f;         /* the latest evaluation: the entry point is asked for up to 3 times */
} Search;

static double field(const Iso *s, Vec3 p)
{
	return fn_eval3(s->fn, p.x, p.y, p.z) - s->prm.threshold;
}

static double at_t(Search *s, double t)
{
	if (t == s->last_t)
		return s->last_f;
	s->evals++;
	s->last_t = t;
	s->last_f = field(s->iso, v3madd(s->o, s->d, t));
	return s->last_f;
}

static double along(Search *s, double t)
{
	return s->inv * at_t(s, t);
}

/* The gradient over an interval, for the max_gradient report and for
 * `evaluate`, which raises the gradient the search assumes: the interval's
 * dt, changed if so. */
static double interval_gradient(Search *s, double fa, double fb, double dt, double t21, double len)
{
	const IsoParams *q = &s->iso->prm;
	double g = fabs((fb - fa) * len);
	if (g > s->found_gradient)
		s->found_gradient = g;
	if (q->eval && s->maxg < g * q->eval_param[1]) {
		s->maxg = g * q->eval_param[1] * q->eval_param[1];
		dt = s->maxg * s->vlen * t21;
	}
	return dt;
}

/* Halve [a, b] (f values fa, fb) while it may hold a root; *root gets it. */
static bool find_root_r(Search *s, double ta, double fa, double tb, double fb, double dt, double t21,
                        double len, double *root)
{
	const IsoParams *q = &s->iso->prm;
	dt = interval_gradient(s, fa, fb, dt, t21, len);
	if (t21 < q->accuracy) {
		if (fb < 0) {
			*root = tb;
			return true;
		}
		return false;
	}
	if (fa + fb - dt < 0) {
		t21 *= 0.5;
		dt *= 0.5;
		double tm = ta + t21, fm = along(s, tm);
		if (find_root_r(s, ta, fa, tm, fm, dt, t21, len * 2, root))
			return true;
		return find_root_r(s, tm, fm, tb, fb, dt, t21, len * 2, root);
	}
	return false;
}

/* find_root_r without the recursion: the near halves are walked at once,
 * the far ones wait on a stack, so the intervals are visited in the same
 * order (and the same results found) at a fraction of the calls. A search
 * deeper than the stack goes on recursively. */
static bool find_root_i(Search *s, double ta, double fa, double tb, double fb, double dt, double t21,
                        double len, double *root)
{
	enum { DEPTH = 64 };
	struct { double ta, fa, tb, fb, dt, t21, len; } far[DEPTH];
	int nfar = 0;
	const IsoParams *q = &s->iso->prm;
	for (;;) {
		dt = interval_gradient(s, fa, fb, dt, t21, len);
		if (t21 < q->accuracy) {
			if (fb < 0) {
				*root = tb;
				return true;
			}
		} else if (fa + fb - dt < 0) {
			t21 *= 0.5;
			dt *= 0.5;
			double tm = ta + t21, fm = along(s, tm);
			if (nfar < DEPTH) {
				far[nfar].ta = tm, far[nfar].fa = fm, far[nfar].tb = tb, far[nfar].fb = fb;
				far[nfar].dt = dt, far[nfar].t21 = t21, far[nfar].len = len * 2;
				nfar++;
				tb = tm, fb = fm, len *= 2;
				continue;
			}
			if (find_root_r(s, ta, fa, tm, fm, dt, t21, len * 2, root) ||
			    find_root_r(s, tm, fm, tb, fb, dt, t21, len * 2, root))
				return true;
		}
		if (nfar == 0)
			return false;
		nfar--;
		ta = far[nfar].ta, fa = far[nfar].fa, tb = far[nfar].tb, fb = far[nfar].fb;
		dt = far[nfar].dt, t21 = far[nfar].t21, len = far[nfar].len;
	}
}

static bool find_root(Search *s, double t1, double t2, double *root)
{
	const IsoParams *q = &s->iso->prm;
	double f1 = along(s, t1);
	if (!q->closed && f1 < 0) {
		s->inv = -s->inv;
		f1 = -f1;
	}
	double f2 = along(s, t2);
	double oldmg = s->maxg;
	double t21 = t2 - t1;
	if (q->eval && oldmg > q->eval_param[0])
		s->maxg = oldmg * q->eval_param[2];
	double dt = s->maxg * s->vlen * t21;
	return find_root_i(s, t1, f1, t2, f2, dt, t21, 1.0 / (s->vlen * t21), root);
}

/* The ray's stretch inside the container; side* = the wall crossed (-1 none). */
static bool container_span(const Iso *iso, const Ray *r, double *t1, double *t2, int *side1, int *side2)
{
	const IsoParams *q = &iso->prm;
	*side1 = *side2 = -1;
	if (q->sphere) {
		double len = v3len(r->d);
		if (!(len > 0))
			return false;
		Vec3 d = v3scale(r->d, 1.0 / len);
		Vec3 f = v3sub(r->o, q->centre);
		double b = v3dot(f, d);
		Vec3 perp = v3madd(f, d, -b);
		double disc = q->radius * q->radius - v3dot(perp, perp);
		if (!(disc > 0))
			return false;
		double h = sqrt(disc);
		*t1 = (-b - h) / len;
		*t2 = (-b + h) / len;
		if (*t2 < 0)
			return false;
		*side1 = *side2 = 6;
		return true;
	}
	double lo = -INFINITY, hi = INFINITY;
	double o[3] = {r->o.x, r->o.y, r->o.z}, d[3] = {r->d.x, r->d.y, r->d.z};
	double bl[3] = {q->lo.x, q->lo.y, q->lo.z}, bh[3] = {q->hi.x, q->hi.y, q->hi.z};
	for (int i = 0; i < 3; i++) {
		if (d[i] == 0) {
			if (o[i] < bl[i] || o[i] > bh[i])
				return false;
			continue;
		}
		double ta = (bl[i] - o[i]) / d[i], tb = (bh[i] - o[i]) / d[i];
		int fa = 2 * i, fb = 2 * i + 1;
		if (ta > tb) {
			double t = ta; ta = tb; tb = t;
			int f = fa; fa = fb; fb = f;
		}
		if (ta > lo) { lo = ta; *side1 = fa; }
		if (tb < hi) { hi = tb; *side2 = fb; }
	}
	if (!(lo <= hi) || hi < 0)
		return false;
	*t1 = lo;
	*t2 = hi;
	return true;
}

static void note_gradient(Iso *iso, double g)
{
	uint64_t cur = atomic_load_explicit(&iso->gradient, memory_order_relaxed);
	for (;;) {
		double c;
		memcpy(&c, &cur, sizeof c);
		if (!(g > c))
			return;
		uint64_t want;
		memcpy(&want, &g, sizeof want);
		if (atomic_compare_exchange_weak_explicit(&iso->gradient, &cur, want, memory_order_relaxed,
		                                          memory_order_relaxed))
			return;
	}
}

static int iso_intersect(const Object *o, const Ray *r, double tmin, double tmax, Isect *out, int max,
                         struct Stats *st)
{
	Iso *iso = o->data;
	const IsoParams *q = &iso->prm;
	double t1, t2;
	int side1, side2;
	if (max < 1 || !container_span(iso, r, &t1, &t2, &side1, &side2))
		return 0;
	if (t1 < 0)
		t1 = 0;
	Search s = {iso, r->o, r->d, v3len(r->d), 1, q->max_gradient, 0, 0, NAN, 0};
	if (!(s.vlen > 0))
		return 0;
	double found_t[ISECT_MAX];
	int found_part[ISECT_MAX];
	int n = 0, itrace = 0;
	double acc = q->accuracy, near = s.maxg * acc * 4.0;
	if (q->closed) {
		double f = at_t(&s, t1);
		if (t1 > acc) {
			if (f < 0) {
				/* the ray enters the solid through the container's wall */
				found_t[n] = t1;
				found_part[n++] = side1;
				itrace++;
				s.inv = -s.inv;
			}
		} else {
			if (f < near) {
				t1 = acc * 5.0;
				if (at_t(&s, t1) < 0)
					s.inv = -1;
			}
			if (at_t(&s, t2) < 0) {
				found_t[n] = t2;
				found_part[n++] = side2;
			}
		}
	}
	if (t2 > BOUND_HUGE)
		t2 = BOUND_HUGE;
	if (t1 > t2)
		t1 = t2;
	if (t2 - t1 < acc)
		return 0;   /* POV-Ray drops the wall crossing it may have found too */
	if (t1 < acc && s.inv == 1) {
		/* starting on the surface: step into the side the ray goes */
		if (fabs(at_t(&s, t1)) < near) {
			t1 = acc * 5.0;
			if (at_t(&s, t1) < 0)
				s.inv = -1;
		}
	}
	for (; itrace < q->max_trace && n < ISECT_MAX; itrace++) {
		double root;
		if (!find_root(&s, t1, t2, &root))
			break;
		found_t[n] = root;
		found_part[n++] = -1;
		t1 = root + acc * 5.0;
		if (t2 - t1 < acc)
			break;
		s.inv = -s.inv;
	}
	note_gradient(iso, s.found_gradient);
	if (st)
		st->function_evals += s.evals;
	int k = 0;
	for (int i = 0; i < n && k < max; i++) {
		if (!(found_t[i] > tmin && found_t[i] < tmax))
			continue;
		out[k].t = found_t[i];
		out[k].obj = o;
		out[k].p_local = v3madd(r->o, r->d, found_t[i]);
		out[k].part = found_part[i];
		k++;
	}
	return k;
}

static Vec3 iso_normal(const Object *o, const Isect *h)
{
	const Iso *iso = o->data;
	const IsoParams *q = &iso->prm;
	static const Vec3 faces[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
	if (h->part >= 0 && h->part < 6)
		return faces[h->part];
	Vec3 p = h->p_local;
	if (q->sphere) {
		Vec3 d = v3sub(p, q->centre);
		if (fabs(v3len(d) - q->radius) < ISO_EPSILON)
			return v3scale(d, 1.0 / q->radius);
	}
	/* forward differences with the accuracy as the step, as POV-Ray */
	double f = fn_eval3(iso->fn, p.x, p.y, p.z), e = q->accuracy;
	Vec3 n = v3(fn_eval3(iso->fn, p.x + e, p.y, p.z) - f, fn_eval3(iso->fn, p.x, p.y + e, p.z) - f,
	            fn_eval3(iso->fn, p.x, p.y, p.z + e) - f);
	if (n.x == 0 && n.y == 0 && n.z == 0)
		n.x = 1;
	return v3norm(n);
}

static bool iso_inside(const Object *o, Vec3 p)
{
	const Iso *iso = o->data;
	const IsoParams *q = &iso->prm;
	if (q->sphere) {
		Vec3 d = v3sub(p, q->centre);
		if (v3dot(d, d) > q->radius * q->radius)
			return false;
	} else if (p.x < q->lo.x || p.x > q->hi.x || p.y < q->lo.y || p.y > q->hi.y || p.z < q->lo.z ||
	           p.z > q->hi.z) {
		return false;
	}
	return !(field(iso, p) > 0);
}

static bool iso_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Iso *iso = o->data;
	const IsoParams *q = &iso->prm;
	if (q->sphere) {
		double r = fabs(q->radius);
		*lo = v3sub(q->centre, v3(r, r, r));
		*hi = v3add(q->centre, v3(r, r, r));
	} else {
		*lo = q->lo;
		*hi = q->hi;
	}
	return true;
}

static const ShapeOps iso_ops = {
	.kind = SHAPE_ISOSURFACE,
	.intersect = iso_intersect,
	.normal = iso_normal,
	.inside = iso_inside,
	.bounds = iso_bounds,
};

Object *isosurface_new(Scene *sc, const FnProg *fn, const IsoParams *prm)
{
	Object *o = arena_alloc(&sc->arena, sizeof *o);
	Iso *iso = arena_alloc(&sc->arena, sizeof *iso);
	iso->fn = fn;
	iso->prm = *prm;
	atomic_init(&iso->gradient, 0);
	o->ops = &iso_ops;
	o->data = iso;
	return o;
}

static void report(const Object *o, void (*warn)(SrcLoc at, const char *msg))
{
	for (int i = 0; i < o->nchildren; i++)
		report(o->children[i], warn);
	if (o->ops != &iso_ops)
		return;
	Iso *iso = o->data;
	const IsoParams *q = &iso->prm;
	uint64_t bits = atomic_load(&iso->gradient);
	double found;
	memcpy(&found, &bits, sizeof found);
	double set = q->max_gradient;
	if (q->eval || !(found > ISO_EPSILON) || !(set > ISO_EPSILON))
		return;
	/* POV-Ray's thresholds for the two messages */
	double diff = set - found, prop = fabs(set / found);
	char msg[256];
	if ((prop <= 0.9 && diff <= -0.5) || ((prop <= 0.95 || diff <= -0.1) && set < 10.0))
		snprintf(msg, sizeof msg, "the maximum gradient found was %.3f, but max_gradient of the isosurface "
		         "was set to %.3f; the isosurface may contain holes! Adjust max_gradient to get a proper "
		         "rendering of the isosurface", (float)found, (float)set);
	else if (diff >= 10.0 || (prop >= 1.1 && diff >= 0.5))
		snprintf(msg, sizeof msg, "the maximum gradient found was %.3f, but max_gradient of the isosurface "
		         "was set to %.3f; adjust max_gradient to get a faster rendering of the isosurface",
		         (float)found, (float)set);
	else
		return;
	warn(q->loc, msg);
}

void isosurface_report(const Scene *s, void (*warn)(SrcLoc at, const char *msg))
{
	for (int i = 0; i < s->nobjects; i++)
		report(s->objects[i], warn);
}
