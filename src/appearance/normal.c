/* normal.c: POV-Ray 3.7's normal perturbation (its Perturb_Normal).
 *
 * A normal block bends the surface normal at a point in one of three ways:
 *  - the bump patterns of their own (bumps, dents, wrinkles, ripples,
 *    waves, quilted, facets, average) add a vector to the normal: the
 *    vector noise, a sum of wave directions, ...;
 *  - any other pattern is taken as a height field: it is evaluated at the
 *    four corners of a small tetrahedron (edge `accuracy`, default 0.02)
 *    around the point and each corner's value pushes the normal away from
 *    that corner, scaled by bump_size; a slope_map reshapes the values
 *    first (a Hermite curve through its point/slope pairs);
 *  - a normal_map (or a list pattern's normals) picks, by the pattern's
 *    value, the two neighbouring normals of the map and blends the normals
 *    each of them makes.
 * In each case the normal first goes into pattern space through the
 * transforms among the pattern's warps (as a normal: the transpose of the
 * matrix), is bent there, and comes back through the inverse transpose;
 * without no_bump_scale it is normalised before and after each of these
 * moves, so a scaled pattern keeps the strength of its bumps. The other
 * warps (turbulence, repeat, ...) move the point only, never the normal.
 * A uv_mapping normal bends the normal with its inner normal at the hit's
 * <u, v, 0>, taking uv space for world space as POV-Ray does.
 * The arithmetic follows POV-Ray's order; bump_size and accuracy are kept
 * in single precision, as POV-Ray keeps them.
 */
#include <limits.h>
#include <stdlib.h>
#include <math.h>
#include "appearance/normal.h"
/* the per-hit functions are marked hot: the compiler keeps them together
 * (.text.hot), which saves instruction-cache misses in a textured scene */
#if defined(__GNUC__)
#define HOT __attribute__((hot))
#else
#define HOT
#endif
#include "appearance/fn_pattern.h"
#include "appearance/image_map.h"
#include "appearance/noise.h"
#include "appearance/pattern.h"

#define EPS 1e-10

/* the corners of the tetrahedron the slope is sampled on */
static const Vec3 pyramid[4] = {
	{0.942809041, -0.333333333, 0.0},
	{-0.471404521, -0.333333333, 0.816496581},
	{-0.471404521, -0.333333333, -0.816496581},
	{0.0, 1.0, 0.0},
};

/* A normal through one transform: m^T n (mat_normal, inline here). */
static inline Vec3 normal_through(const Mat4 *m, Vec3 n)
{
	return v3(m->m[0][0] * n.x + m->m[1][0] * n.y + m->m[2][0] * n.z,
	          m->m[0][1] * n.x + m->m[1][1] * n.y + m->m[2][1] * n.z,
	          m->m[0][2] * n.x + m->m[1][2] * n.y + m->m[2][2] * n.z);
}

/* into pattern space: each transform warp, outermost first, as a normal.
 * POV-Ray normalises before and after; normalising before a linear map
 * whose result is normalised again only rescales it, so once, at the end,
 * gives the same direction (and 0 stays 0). */
HOT Vec3 normal_warp_into(const Pigment *p, Vec3 n, bool keep_scale)
{
	for (int i = 0; i < p->nwarps; i++)
		if (p->warps[i].kind == WARP_TRANSFORM)
			n = normal_through(&p->warps[i].xf->fwd, n);
	return keep_scale ? n : v3norm(n);
}

/* and back, innermost first */
HOT Vec3 normal_warp_back(const Pigment *p, Vec3 n, bool keep_scale)
{
	for (int i = p->nwarps - 1; i >= 0; i--)
		if (p->warps[i].kind == WARP_TRANSFORM)
			n = normal_through(&p->warps[i].xf->inv, n);
	return keep_scale ? n : v3norm(n);
}

/* Search_Blend_Map over normal entries */
static void search(const NormalEntry *m, int n, double v, const NormalEntry **prev,
                   const NormalEntry **cur)
{
	const NormalEntry *p, *c;
	if (v >= m[n - 1].value) {
		p = c = &m[n - 1];
	} else {
		p = c = &m[0];
		while (v > c->value)
			p = c++;
	}
	if (v == c->value)
		p = c;
	*prev = p;
	*cur = c;
}

static double hermite(double t, const NormalEntry *a, const NormalEntry *b)
{
	double tt = t * t, ttt = tt * t;
	double r = ttt * (a->slope + b->slope + 2.0 * (a->point - b->point));
	r += -tt * (2.0 * a->slope + b->slope + 3.0 * (a->point - b->point));
	r += t * a->slope + a->point;
	return r;
}

static double slope_value(const Normal *n, double v)
{
	if (!n->slope)
		return v;
	const NormalEntry *prev, *cur;
	search(n->slope, n->nslope, v, &prev, &cur);
	if (prev == cur)
		return cur->point;
	return hermite((v - prev->value) / (cur->value - prev->value), prev, cur);
}

static Vec3 add_scaled(Vec3 a, double s, Vec3 b)
{
	return v3(a.x + s * b.x, a.y + s * b.y, a.z + s * b.z);
}

static Vec3 ripples(const Normal *n, Vec3 q, Vec3 N)
{
	const Vec3 *src;
	const double *freq;
	int nw = pattern_waves(&src, &freq);
	for (int i = 0; i < nw; i++) {
		Vec3 d = v3sub(q, src[i]);
		double len = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
		if (len == 0.0)
			len = 1.0;
		double index = len * n->pat.frequency + n->pat.phase;
		double s = noise_cycloidal(index) * n->amount;
		N = add_scaled(N, s / (len * (double)nw), d);
	}
	return N;
}

static Vec3 waves(const Normal *n, Vec3 q, Vec3 N)
{
	const Vec3 *src;
	const double *freq;
	int nw = pattern_waves(&src, &freq);
	for (int i = 0; i < nw; i++) {
		Vec3 d = v3sub(q, src[i]);
		double len = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
		if (len == 0.0)
			len = 1.0;
		double index = len * n->pat.frequency * freq[i] + n->pat.phase;
		double s = noise_cycloidal(index) * n->amount / freq[i];
		N = add_scaled(N, s / (len * (double)nw), d);
	}
	return N;
}

static Vec3 wrinkles(const Normal *n, Vec3 q, Vec3 N)
{
	Vec3 r = {0, 0, 0}, t[10], v[10];
	double scale = 1.0;
	for (int i = 0; i < 10; scale *= 2.0, i++)
		t[i] = v3scale(q, scale);
	/* the ten vector noises are independent: several at a time */
	noise_vec_many(t, 10, v);
	/* / 2^i as * 2^-i: the same value, without 30 divisions */
	double inv = 1.0;
	for (int i = 0; i < 10; inv *= 0.5, i++) {
		r.x += fabs(v[i].x * inv);
		r.y += fabs(v[i].y * inv);
		r.z += fabs(v[i].z * inv);
	}
	return add_scaled(N, n->amount, r);
}

static Vec3 quilted(const Normal *n, Vec3 q, Vec3 N)
{
	Vec3 v = v3(q.x - pattern_floor(q.x) - 0.5, q.y - pattern_floor(q.y) - 0.5,
	            q.z - pattern_floor(q.z) - 0.5);
	double t = sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
	t = pattern_quilt_cubic(t, n->pat.control0, n->pat.control1);
	v = v3(v.x * t, v.y * t, v.z * t);
	return add_scaled(N, n->amount, v);
}

static int to_int(double a)
{
	if (!(a > (double)INT_MIN - 1.0 && a < (double)INT_MAX + 1.0))
		return INT_MIN;
	return (int)a;
}

/* PickInCube: the random point of the unit cell holding t */
static Vec3 pick_in_cube(Vec3 t)
{
	double fx = floor(t.x - EPS), fy = floor(t.y - EPS), fz = floor(t.z - EPS);
	size_t seed = (size_t)noise_hash3(to_int(fx), to_int(fy), to_int(fz));
	return v3(fx + noise_rand(seed), fy + noise_rand(seed + 1), fz + noise_rand(seed + 2));
}

static double facet_dist(double metric, Vec3 d)
{
	if (metric == 2)
		return d.x * d.x + d.y * d.y + d.z * d.z;
	if (metric == 1)
		return d.x + d.y + d.z;         /* sic: POV-Ray takes no absolute values */
	return pow(fabs(d.x), metric) + pow(fabs(d.y), metric) + pow(fabs(d.z), metric);
}

/* facets: the normal (or, with coords, the point) is scaled by 1/size and
 * snapped to the nearest random point of the 81 cells around it, as
 * crackle finds its cells */
static Vec3 facets(const Normal *n, Vec3 q, Vec3 N)
{
	N = v3norm(N);
	Vec3 t = n->facets_coords != 0 ? q : N;
	double scale = n->facets_size < 1e-6 ? 1e6 : 1.0 / n->facets_size;
	t = v3scale(t, scale);
	double best = 0;
	Vec3 nearest = {0, 0, 0};
	bool first = true;
	for (int ax = -2; ax <= 2; ax++)
		for (int ay = -2; ay <= 2; ay++)
			for (int az = -2; az <= 2; az++) {
				if ((abs(ax) == 2) + (abs(ay) == 2) + (abs(az) == 2) > 1)
					continue;
				Vec3 c = pick_in_cube(v3(t.x + ax, t.y + ay, t.z + az));
				double s = facet_dist(n->facets_metric, v3sub(c, t));
				if (first || s < best) {
					best = s;
					nearest = c;
					first = false;
				}
			}
	if (n->facets_coords == 0)
		return nearest;
	Vec3 pert = noise_vec(nearest);
	double d = v3dot(pert, N);
	pert = v3sub(pert, v3scale(N, d));
	return add_scaled(N, n->facets_coords, pert);
}

static Vec3 perturb(const Normal *n, Vec3 N, Vec3 wp, const Vec3 *uv);

/* average: the weighted mean of the normals its map's normals make */
static Vec3 average(const Normal *n, Vec3 q, Vec3 N, const Vec3 *uv)
{
	Vec3 sum = {0, 0, 0};
	float total = 0;
	for (int i = 0; i < n->nmap; i++) {
		float w = (float)n->map[i].value;
		Vec3 v = perturb(n->map[i].normal, N, q, uv);
		sum = add_scaled(sum, w, v);
		total += w;
	}
	double k = 1.0 / total;
	return v3(sum.x * k, sum.y * k, sum.z * k);
}

/* the bumps that add a vector of their own to the normal, whatever it is
 * (the height-field patterns too): all but facets, average and bump_map */
static bool additive(PatternKind k)
{
	switch (k) {
	case PAT_FACETS: case PAT_AVERAGE: case PAT_BUMP_MAP: case PAT_UV:
		return false;
	default:
		return true;
	}
}

/* what such a bump adds to the normal in pattern space at tp */
static Vec3 bump_delta(const Normal *n, Vec3 tp)
{
	const Pigment *p = &n->pat;
	Vec3 D = {0, 0, 0};
	switch (p->kind) {
	case PAT_BUMPS: return v3scale(noise_vec(tp), n->amount);
	case PAT_DENTS: {
		double v;
		Vec3 d;
		noise_and_vec(tp, pattern_noise_generator(p), &v, &d);
		v = v * v * v * n->amount;
		return v3scale(d, v);
	}
	case PAT_RIPPLES: return ripples(n, tp, D);
	case PAT_WAVES: return waves(n, tp, D);
	case PAT_WRINKLES: return wrinkles(n, tp, D);
	case PAT_QUILTED: return quilted(n, tp, D);
	default: break;
	}
	double amount = n->amount * -5.0;
	amount *= 0.02 / n->delta;
	Vec3 c[4];
	double pv[4];
	for (int i = 0; i < 4; i++)
		c[i] = add_scaled(tp, n->delta, pyramid[i]);
	/* a function pattern's four samples as one batch (fn_pattern.c) */
	if (p->kind == PAT_FUNCTION)
		fnpat_eval_many(p, c, 4, pv);
	else
		for (int i = 0; i < 4; i++)
			pv[i] = pattern_eval(p, c[i]);
	for (int i = 0; i < 4; i++) {
		double v = slope_value(n, pv[i]);
		D = add_scaled(D, v * amount, pyramid[i]);
	}
	return D;
}

/* A bump that adds D to the normal, without the normal's two trips: into
 * pattern space N goes as A N / |A N| (A the transforms' product as a
 * normal, |A N| = 1 with no_bump_scale), the bump adds D there, and back
 * comes B (A N / |A N| + D) with B = A^-1, which is N / |A N| + B D; its
 * direction is that of N + |A N| B D. So only the length of A N is needed
 * (computed beside the bump, off its chain) and B D, and one
 * normalisation at the end instead of POV-Ray's several (the same
 * direction up to rounding). */
static Vec3 perturb_additive(const Normal *n, Vec3 N, Vec3 wp)
{
	const Pigment *p = &n->pat;
	Vec3 tp = pattern_warp(p, wp);
	double len = 1.0;
	if (!n->no_bump_scale) {
		Vec3 a = N;
		for (int i = 0; i < p->nwarps; i++)
			if (p->warps[i].kind == WARP_TRANSFORM)
				a = normal_through(&p->warps[i].xf->fwd, a);
		len = sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
	}
	Vec3 D = bump_delta(n, tp);
	for (int i = p->nwarps - 1; i >= 0; i--)
		if (p->warps[i].kind == WARP_TRANSFORM)
			D = normal_through(&p->warps[i].xf->inv, D);
	N = add_scaled(N, len, D);
	return n->no_bump_scale ? N : v3norm(N);
}

HOT static Vec3 perturb(const Normal *n, Vec3 N, Vec3 wp, const Vec3 *uv)
{
	if (!n)
		return N;
	const Pigment *p = &n->pat;
	bool keep = n->no_bump_scale;
	if (p->kind == PAT_UV) {
		/* the inner normal bends N in uv space as if it were world space
		 * (POV-Ray has no uv tangents), then the result is made unit */
		Vec3 q = uv ? *uv : v3(wp.x, wp.y, 0);
		return v3norm(perturb(n->map[0].normal, N, q, uv));
	}
	if (n->map && p->kind != PAT_AVERAGE) {
		Vec3 tp = pattern_warp(p, wp);
		double v = pattern_eval(p, tp);
		const NormalEntry *prev, *cur;
		search(n->map, n->nmap, v, &prev, &cur);
		N = normal_warp_into(p, N, keep);
		Vec3 P1 = N;
		N = perturb(cur->normal, N, tp, uv);
		if (prev != cur) {
			P1 = perturb(prev->normal, P1, tp, uv);
			double f = (v - prev->value) / (cur->value - prev->value), g = 1.0 - f;
			N = v3(g * P1.x + f * N.x, g * P1.y + f * N.y, g * P1.z + f * N.z);
		}
		N = normal_warp_back(p, N, keep);
		return v3norm(N);
	}
	if (additive(p->kind))
		return perturb_additive(n, N, wp);
	/* the bumps that read the normal: through pattern space and back */
	N = normal_warp_into(p, N, keep);
	Vec3 tp = pattern_warp(p, wp);
	switch (p->kind) {
	case PAT_FACETS: N = facets(n, tp, N); break;
	case PAT_AVERAGE: N = average(n, tp, N, uv); break;
	case PAT_BUMP_MAP: N = image_map_bump(p->image, tp, N, n->amount); break;
	default: break;
	}
	return normal_warp_back(p, N, keep);
}

Vec3 normal_perturb(const Normal *n, Vec3 N, Vec3 wp)
{
	return normal_perturb_uv(n, N, wp, NULL);
}

HOT Vec3 normal_perturb_uv(const Normal *n, Vec3 N, Vec3 wp, const Vec3 *uv)
{
	N = perturb(n, N, wp, uv);
	if (n && n->no_bump_scale)
		N = v3norm(N);
	return N;
}
