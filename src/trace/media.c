/* media.c: participating media along one ray segment, as POV-Ray 3.7's
 * MediaFunction::ComputeMedia (interior/media.cpp) integrates it.
 *
 * The segment is cut into intervals: the parts lit by each light (a spot
 * light's cone, a cylinder light's tube, the whole ray for a point light) get `ratio` of them, the
 * unlit parts the rest, and constant unlit media one. Each interval is
 * sampled: method 1 at random points, method 2 at stratified ones (both
 * with more samples until the variance passes the confidence test), method
 * 3 (the default) at evenly spaced points refined recursively where two
 * neighbours differ by more than aa_threshold, attenuating in order. A
 * sample is the media's extinction, emission and in-scattered light (each
 * light's shadowed colour times the phase function) at one point, times
 * the product of the densities there. POV-Ray's own choices are kept where
 * they bias the result (method 3 spreads its samples over sampleCount/
 * (sampleCount+1) of each interval and weights the ends 1:1:1 at the
 * deepest level), since its picture is the reference. Random numbers come
 * from a generator seeded by the ray, so a pixel has the same media however
 * the image is cut into threads and tiles.
 */
#include "trace/media.h"
#include "appearance/pigment.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MEDIA_MAX_DISTANCE 1.0e7       /* POV-Ray's MAX_DISTANCE */
#define MEDIA_SMALL_TOLERANCE 0.001
#define EPSILON 1e-10                  /* POV-Ray's */
enum { MAX_MEDIA = 64, MAX_MEDIA_LIGHTS = 64, MAX_INTERVALS = 512 };

typedef struct { const Light *l; double s0, s1; } LitLight;
typedef struct { bool lit; double s0, s1, ds; } LitInterval;
typedef struct {
	bool lit;
	int samples;
	double s0, s1, ds;
	RGB od, te, te2;
} Interval;

typedef struct {
	const MediaEnv *e;
	const Media *const *ms;
	int n;
	const Ray *r;
	bool shadow;
	bool use_scattering;
	LitLight lights[MAX_MEDIA_LIGHTS];
	int nlights;
	uint64_t rng;
} Run;

static double rnd(Run *u)
{
	if (u->e->seq)
		return photon_rand_next(u->e->seq);
	uint64_t z = (u->rng += 0x9e3779b97f4a7c15ULL);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	z ^= z >> 31;
	return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

static Interval mk(bool lit, double s0, double s1, double ds)
{
	Interval iv;
	memset(&iv, 0, sizeof iv);
	iv.lit = lit;
	iv.s0 = s0;
	iv.s1 = s1;
	iv.ds = ds;
	return iv;
}

static RGB rgb_exp_neg(RGB a) { return rgb(exp(-a.r), exp(-a.g), exp(-a.b)); }
static double cdist(RGB a, RGB b) { return fabs(a.r - b.r) + fabs(a.g - b.g) + fabs(a.b - b.b); }

/* ---- where the lights reach along the ray ---- */

/* The two roots (-b +- sd) / a of a light's cone or tube quadric (sd the
 * discriminant's square root), nearer first. */
static void ordered_roots(double a, double b, double sd, double *t1, double *t2)
{
	double r1 = (-b + sd) / a, r2 = (-b - sd) / a;
	*t1 = r1 < r2 ? r1 : r2;
	*t2 = r1 < r2 ? r2 : r1;
}

/* The part of the ray inside a spot light's cone (ComputeSpotLightInterval). */
static bool spot_interval(const Ray *r, const Light *l, double *d1, double *d2)
{
	Vec3 dir = v3norm(v3sub(l->point_at, l->location));
	double fc = l->falloff_cos;
	double m = 1 / (fc * fc);
	Vec3 v1 = v3sub(r->o, l->location);
	double k1 = v3dot(r->d, dir), k2 = v3dot(v1, dir), len = v3len(v1);
	bool inside = len > EPSILON ? k2 / len >= fc : false;
	if (k1 <= 0 && k2 < 0)
		return false;
	double k3 = v3dot(v1, r->d), k4 = v3dot(v1, v1);
	double a = 1 - k1 * k1 * m, b = k3 - k1 * k2 * m, c = k4 - k2 * k2 * m;
	if (a != 0) {
		double d = b * b - a * c;
		if (d > EPSILON) {
			double t1, t2;
			ordered_roots(a, b, sqrt(d), &t1, &t2);
			double l1 = k2 + t1 * k1, l2 = k2 + t2 * k1;
			if (l1 <= 0 && l2 <= 0)
				return false;
			if (l1 <= 0 || l2 <= 0) {
				if (l1 <= 0) {
					if (inside) {
						t1 = 0;
						t2 = t2 > 0 ? t2 : MEDIA_MAX_DISTANCE;
					} else {
						t1 = t2;
						t2 = MEDIA_MAX_DISTANCE;
					}
				} else if (inside) {
					t2 = t1;
					t1 = 0;
				} else {
					t2 = MEDIA_MAX_DISTANCE;
				}
			}
			*d1 = t1;
			*d2 = t2;
			return true;
		}
		if (d > -EPSILON) {
			if (inside) {
				*d1 = 0;
				*d2 = -b / a;
			} else {
				*d1 = -b / a;
				*d2 = MEDIA_MAX_DISTANCE;
			}
			return true;
		}
	} else if (inside) {
		*d1 = 0;
		*d2 = -c / b;
		return true;
	}
	return false;
}

/* The part of the ray inside a cylinder light's tube of radius falloff,
 * beyond the light's own plane (ComputeCylinderLightInterval). */
static bool cylinder_interval(const Ray *r, const Light *l, double *d1, double *d2)
{
	Vec3 dir = v3norm(v3sub(l->point_at, l->location));
	Vec3 v1 = v3sub(r->o, l->location);
	double k1 = v3dot(r->d, dir), k2 = v3dot(v1, dir);
	if (k1 <= 0 && k2 < 0)
		return false;
	double a = 1 - k1 * k1;
	if (a == 0)
		return false;
	double k3 = v3dot(v1, r->d), k4 = v3dot(v1, v1);
	double b = k3 - k1 * k2, c = k4 - k2 * k2 - l->cyl_falloff * l->cyl_falloff;
	double d = b * b - a * c;
	if (d <= EPSILON)
		return false;
	double t1, t2;
	ordered_roots(a, b, sqrt(d), &t1, &t2);
	double l1 = k2 + t1 * k1, l2 = k2 + t2 * k1;
	if (l1 <= 0 && l2 <= 0)
		return false;
	if (l1 <= 0)
		t1 = 0;
	else if (l2 <= 0)
		t2 = (MEDIA_MAX_DISTANCE - k2) / k1;
	*d1 = t1;
	*d2 = t2;
	return true;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

/* ComputeMediaLightInterval: the lit and unlit stretches of [0, depth]. */
static int lit_intervals(Run *u, double depth, LitInterval *out)
{
	const Scene *s = u->e->scene;
	u->nlights = 0;
	for (int i = 0; i < s->nlights && u->nlights < MAX_MEDIA_LIGHTS; i++) {
		const Light *l = &s->lights[i];
		/* POV-Ray lights the media with the lights of the object the
		 * segment ends on (light groups); a shadowless light (POV-Ray's
		 * fill light, a light type of its own) lights no media at all:
		 * ComputeOneMediaLightInterval knows only point, spot and
		 * cylinder lights */
		if (!l->media_interaction || l->shadowless ||
		    (l->group ? l->group != u->e->group : u->e->no_global))
			continue;
		double t1 = 0, t2 = depth;
		if (l->spotlight || l->cylinder) {
			bool hit = l->spotlight ? spot_interval(u->r, l, &t1, &t2)
			                        : cylinder_interval(u->r, l, &t1, &t2);
			if (!hit || !(t1 < depth && t2 > MEDIA_SMALL_TOLERANCE))
				continue;
		}
		u->lights[u->nlights++] = (LitLight){l, t1 > 0 ? t1 : 0, t2 < depth ? t2 : depth};
	}
	int n = 0;
	if (!u->nlights)
		return 0;
	double s0[MAX_MEDIA_LIGHTS], s1[MAX_MEDIA_LIGHTS];
	for (int i = 0; i < u->nlights; i++) {
		s0[i] = u->lights[i].s0;
		s1[i] = u->lights[i].s1;
	}
	qsort(s0, (size_t)u->nlights, sizeof *s0, cmp_double);
	qsort(s1, (size_t)u->nlights, sizeof *s1, cmp_double);
	if (s0[0] > 0)
		out[n++] = (LitInterval){false, 0, s0[0], 0};
	out[n++] = (LitInterval){true, s0[0], s1[0], 0};
	for (int i = 1; i < u->nlights; i++) {
		if (s0[i] > out[n - 1].s1) {
			out[n] = (LitInterval){false, out[n - 1].s1, s0[i], 0};
			n++;
			out[n++] = (LitInterval){true, s0[i], s1[i], 0};
		} else if (s1[i] > out[n - 1].s1) {
			out[n - 1].s1 = s1[i];
		}
	}
	if (out[n - 1].s1 < depth) {
		double from = out[n - 1].s1;
		out[n++] = (LitInterval){false, from, depth, 0};
	}
	for (int i = 0; i < n; i++)
		out[i].ds = out[i].s1 - out[i].s0;
	return n;
}

/* ComputeMediaSampleInterval. */
static int sample_intervals(const Media *im, bool constant, const LitInterval *li, int nli,
                            Interval *out)
{
	int n = 0;
	int intervals = im->intervals > nli ? im->intervals : nli;
	if (intervals > MAX_INTERVALS - 2)
		intervals = MAX_INTERVALS - 2;
	if (nli == 1) {
		if (!li[0].lit && constant) {
			out[n++] = mk(false, li[0].s0, li[0].s1, li[0].ds);
		} else {
			double delta = li[0].ds / intervals;
			for (int i = 0; i < intervals; i++)
				out[n++] = mk(li[0].lit, li[0].s0 + delta * i, li[0].s0 + delta * (i + 1), delta);
		}
		return n;
	}
	double sum = 0;
	for (int i = 0; i < nli; i++)
		sum += li[i].lit ? im->ratio : 1 - im->ratio;
	int remaining = intervals;
	for (int i = 0; i < nli; i++) {
		double w = li[i].lit ? im->ratio : 1 - im->ratio;
		int k = (int)(w / sum * intervals) + 1;
		int r = remaining - nli + i + 1;
		if (k > r)
			k = r;
		if (k < 1)
			k = 1;
		double delta = li[i].ds / k;
		for (int j = 0; j < k && n < MAX_INTERVALS - 2; j++)
			out[n++] = mk(li[i].lit, li[i].s0 + delta * j, li[i].s0 + delta * (j + 1), delta);
		remaining -= k;
	}
	return n;
}

/* ---- one sample ---- */

/* The phase functions, averaged over the media (ComputeMediaScatteringAttenuation). */
static double phase(const Run *u, Vec3 to_light)
{
	double k = 0, a = v3dot(to_light, u->r->d);
	for (int i = 0; i < u->n; i++) {
		const Media *m = u->ms[i];
		switch (m->type) {
		case SCATTER_RAYLEIGH: k += 0.799372013 * (1 + a * a); break;
		case SCATTER_MIE_HAZY: k += 0.576655375 * (1 + 9 * pow(0.5 * (1 + a), 8)); break;
		case SCATTER_MIE_MURKY: k += 0.495714547 * (1 + 50 * pow(0.5 * (1 + a), 32)); break;
		case SCATTER_HENYEY_GREENSTEIN: {
			double g = m->eccentricity, g2 = g * g;
			k += (1 - g2) / pow(1 + g2 - 2 * g * a, 1.5);
			break;
		}
		default: k += 1; break;
		}
	}
	return k / u->n;
}

/* ComputeMediaPhotons: the media photons around H, each a small light
 * scattered by sca, over the sphere they were found in. */
static RGB gathered_photons(Run *u, Vec3 H, RGB sca)
{
	const PhotonSettings *ps = u->e->ps;
	const Photon *list[ps->gather_max];
	double r;
	u->e->st->media_photon_gathers++;
	int n = photon_gather(u->e->mmap, ps, H, v3(0, 0, 0), list, &r);
	RGB sum = rgb(0, 0, 0);
	for (int j = 0; j < n; j++)
		sum = rgb_add(sum, rgb_scale(rgb_mul(sca, photon_colour(list[j])),
		                             phase(u, photon_direction(list[j]))));
	return rgb_scale(sum, 3.0 / (3.14159265358979323846 * r * r * r * 4.0));
}

/* ComputeOneMediaSample: d0 in [0,1] across the interval; the sample's
 * emission (times ds) to *col and its optical depth over the interval to *od. */
static void sample(Run *u, Interval *iv, double d0, RGB *col, RGB *od, int method)
{
	u->e->st->media_samples++;
	d0 *= iv->ds;
	double d1 = iv->s0 + d0;
	Vec3 H = v3madd(u->r->o, u->r->d, d1);
	RGB ext = rgb(0, 0, 0), emi = rgb(0, 0, 0), sca = rgb(0, 0, 0);
	for (int i = 0; i < u->n; i++) {
		const Media *m = u->ms[i];
		RGB c = rgb(1, 1, 1);
		for (int k = 0; k < m->ndensity; k++) {
			Colour dc = pigment_eval(m->density[k], H);
			c = rgb_mul(c, rgb(dc.r, dc.g, dc.b));
		}
		ext = rgb_add(ext, rgb_mul(c, m->extinction));
		if (!u->shadow) {
			emi = rgb_add(emi, rgb_mul(c, m->emission));
			sca = rgb_add(sca, rgb_mul(c, m->scattering));
		}
	}
	*od = rgb_scale(ext, iv->ds);
	if (method != 3)
		iv->od = rgb_add(iv->od, *od);
	if (!u->shadow && u->use_scattering && iv->lit && u->e->light) {
		for (int i = 0; i < u->nlights; i++) {
			if (d1 < u->lights[i].s0 || d1 > u->lights[i].s1)
				continue;
			Vec3 to;
			RGB lc = u->e->light(u->e->user, u->lights[i].l, H, &to);
			if (fabs(lc.r) < EPSILON && fabs(lc.g) < EPSILON && fabs(lc.b) < EPSILON)
				continue;
			emi = rgb_add(emi, rgb_scale(rgb_mul(sca, lc), phase(u, to)));
		}
	}
	/* media photons light every sample, lit interval or not */
	if (!u->shadow && u->use_scattering && u->e->mmap && u->e->mmap->n > 0)
		emi = rgb_add(emi, gathered_photons(u, H, sca));
	if (method == 3)
		emi = rgb_scale(emi, iv->ds);
	else
		emi = rgb_mul(rgb_scale(emi, iv->ds), rgb_exp_neg(rgb_scale(ext, d0)));
	*col = emi;
	if (method != 3) {
		iv->te = rgb_add(iv->te, emi);
		iv->te2 = rgb_add(iv->te2, rgb_mul(emi, emi));
	}
	iv->samples++;
}

/* ComputeOneMediaSampleRecursive: the mean over [d1, d3] given its ends. */
static void sample_recursive(Run *u, Interval *iv, double d1, double d3, RGB *res, RGB c1, RGB c3,
                             RGB *odres, RGB od1, RGB od3, int depth, double jitter, double aa)
{
	double d2 = 0.5 * (d1 + d3);
	double jd = d2 + jitter * (d3 - d1) * (rnd(u) - 0.5);
	RGB c2, od2, r2, o2;
	sample(u, iv, jd, &c2, &od2, 3);
	if (depth <= 0) {
		*res = rgb_scale(rgb_add(rgb_add(c1, c2), c3), 1.0 / 3);
		*odres = rgb_scale(rgb_add(rgb_add(od1, od2), od3), 1.0 / 3);
		return;
	}
	if (cdist(c1, c2) > aa) {
		sample_recursive(u, iv, d1, d2, &r2, c1, c2, &o2, od1, od2, depth - 1, jitter, aa);
		*res = rgb_scale(r2, 0.5);
		*odres = rgb_scale(o2, 0.5);
	} else {
		*res = rgb_add(rgb_scale(c1, 1.0 / 3), rgb_scale(c2, 1.0 / 6));
		*odres = rgb_add(rgb_scale(od1, 1.0 / 3), rgb_scale(od2, 1.0 / 6));
	}
	if (cdist(c2, c3) > aa) {
		sample_recursive(u, iv, d2, d3, &r2, c2, c3, &o2, od2, od3, depth - 1, jitter, aa);
		*res = rgb_add(*res, rgb_scale(r2, 0.5));
		*odres = rgb_add(*odres, rgb_scale(o2, 0.5));
	} else {
		*res = rgb_add(*res, rgb_add(rgb_scale(c2, 1.0 / 6), rgb_scale(c3, 1.0 / 3)));
		*odres = rgb_add(*odres, rgb_add(rgb_scale(od2, 1.0 / 6), rgb_scale(od3, 1.0 / 3)));
	}
}

static void adaptive(Run *u, Interval *iv, int niv, const Media *im, double aa, int minsamples)
{
	for (int i = 0; i < niv; i++) {
		u->e->st->media_intervals++;
		int count = (int)(minsamples / 2.0) + 1;
		if (count < 2)
			count = 2;
		double dd = 1.0 / (count + 1), d0 = 0;
		RGB c0, od0, c1, od1, res, odres;
		sample(u, &iv[i], d0 + dd * im->jitter * (rnd(u) - 0.5), &c0, &od0, 3);
		iv[i].te = rgb(0, 0, 0);
		iv[i].od = rgb(0, 0, 0);
		d0 += dd;
		for (int j = 1; j <= count; j++, d0 += dd) {
			sample(u, &iv[i], d0 + dd * im->jitter * (rnd(u) - 0.5), &c1, &od1, 3);
			sample_recursive(u, &iv[i], d0 - dd, d0, &res, c0, c1, &odres, od0, od1, im->aa_level - 1,
			                 im->jitter, aa);
			double n = 1.0 / count;
			iv[i].te = rgb_add(iv[i].te, rgb_mul(res, rgb_exp_neg(rgb_scale(iv[i].od, n))));
			c0 = c1;
			iv[i].od = rgb_add(iv[i].od, odres);
			od0 = od1;
		}
		iv[i].samples = count;
	}
}

static void regular(Run *u, Interval *iv, int niv, const Media *im, int minsamples, bool constant_shadow)
{
	u->e->st->media_intervals += (uint64_t)niv;
	RGB c, od;
	for (int i = 0; i < niv; i++) {
		for (int j = 0; j < minsamples; j++) {
			if (im->method == 2)
				sample(u, &iv[i], (j + 0.5) / minsamples + rnd(u) * im->jitter / minsamples, &c, &od, 2);
			else
				sample(u, &iv[i], rnd(u), &c, &od, 1);
			if (constant_shadow)
				break;
		}
	}
	if (u->shadow || im->max_samples <= minsamples)
		return;
	for (int i = 0; i < niv; i++) {
		if (iv[i].samples >= im->max_samples)
			continue;
		for (;;) {
			double n = 1.0 / iv[i].samples;
			RGB va = rgb_scale(rgb_add(rgb_scale(iv[i].te2, n),
			                           rgb_scale(rgb_mul(iv[i].te, iv[i].te), -n * n)), n);
			double th = im->threshold[iv[i].samples - 1];
			if (!(va.r >= th || va.g >= th || va.b >= th))
				break;
			sample(u, &iv[i], rnd(u), &c, &od, 1);
			if (iv[i].samples > im->max_samples)
				break;
		}
	}
}

/* What the media of a segment share: the generator, the media with the
 * most intervals, and the flags the media combine to. */
typedef struct {
	const Media *im;
	double aa;
	bool use_ext, ignore_photons, constant_shadow, constant;
} MediaSet;

static void run_start(Run *u, MediaSet *ms_out, const MediaEnv *e, const Media *const *ms, int n,
                      const Ray *r, double depth, bool shadow)
{
	u->e = e;
	u->ms = ms;
	u->n = n;
	u->r = r;
	u->shadow = shadow;
	u->nlights = 0;
	uint64_t h = e->seed;
	double key[7] = {r->o.x, r->o.y, r->o.z, r->d.x, r->d.y, r->d.z, depth};
	for (int i = 0; i < 7; i++) {
		uint64_t b;
		memcpy(&b, &key[i], sizeof b);
		h = (h ^ b) * 0x100000001b3ULL;
		h ^= h >> 29;
	}
	u->rng = h;

	MediaSet m = {ms[0], HUGE_VAL, false, true, shadow, true};
	bool use_sca = false;
	for (int i = 0; i < n; i++) {
		const Media *mi = ms[i];
		if (mi->intervals > m.im->intervals)
			m.im = mi;
		if (mi->aa_threshold < m.aa)
			m.aa = mi->aa_threshold;
		m.use_ext = m.use_ext || mi->use_extinction;
		use_sca = use_sca || mi->use_scattering;
		m.ignore_photons = m.ignore_photons && mi->ignore_photons;
		if (mi->ndensity)
			m.constant_shadow = m.constant_shadow && mi->density[mi->ndensity - 1]->kind == PAT_SOLID;
	}
	m.constant = m.im->ndensity == 0;
	u->use_scattering = use_sca;
	*ms_out = m;
}

/* The sampling intervals over [0, depth], padded to cover it. */
static int run_intervals(Run *u, const MediaSet *m, double depth, Interval *iv)
{
	LitInterval li[MAX_MEDIA_LIGHTS * 2 + 2];
	int nli = u->shadow ? 0 : lit_intervals(u, depth, li);
	if (nli == 0)
		li[nli++] = (LitInterval){false, 0, depth, depth};
	int niv = sample_intervals(m->im, m->constant, li, nli, iv);
	if (iv[0].s0 > 0) {
		memmove(iv + 1, iv, (size_t)niv * sizeof *iv);
		iv[0] = mk(false, 0, iv[1].s0, iv[1].s0);
		niv++;
	}
	if (iv[niv - 1].s1 < depth) {
		iv[niv] = mk(false, iv[niv - 1].s1, depth, depth - iv[niv - 1].s1);
		niv++;
	}
	return niv;
}

Colour media_apply(const MediaEnv *e, const Media *const *ms, int n, const Ray *r, double depth,
                   Colour col, bool shadow)
{
	if (n <= 0)
		return col;
	if (n > MAX_MEDIA)
		n = MAX_MEDIA;
	Run u;
	MediaSet m;
	run_start(&u, &m, e, ms, n, r, depth, shadow);
	if (shadow && !m.use_ext)
		return col;
	Interval iv[MAX_INTERVALS];
	int niv = run_intervals(&u, &m, depth, iv);
	if (m.im->method == 3 && !m.constant_shadow)
		adaptive(&u, iv, niv, m.im, m.aa, m.im->min_samples);
	else
		regular(&u, iv, niv, m.im, m.im->min_samples, m.constant_shadow);

	/* ComputeMediaColour */
	RGB od = rgb(0, 0, 0), te = rgb(0, 0, 0);
	for (int i = 0; i < niv; i++) {
		double k = 1.0 / iv[i].samples;
		te = rgb_add(te, rgb_mul(rgb_scale(iv[i].te, k), rgb_exp_neg(od)));
		od = rgb_add(od, rgb_scale(iv[i].od, k));
	}
	RGB att = rgb_exp_neg(od);
	col.r = col.r * att.r + te.r;
	col.g = col.g * att.g + te.g;
	col.b = col.b * att.b + te.b;
	col.t *= rgb_grey(att);
	return col;
}

/* DepositMediaPhotons. Each interval gets as many stratified (and
 * jittered) samples as photon steps fit in it; a sample's photon carries
 * the colour the segment started with, times the length it stands for.
 * The colour leaving is dimmed by the sampled optical depth, and as in
 * POV-Ray an interval too short for one step (0 samples) turns it into
 * NaN, which leaves the photon dark from there on. */
RGB media_deposit(const MediaEnv *e, const Media *const *ms, int n, const Ray *r, double depth,
                  RGB col, const MediaPhotonPass *pp)
{
	if (n <= 0)
		return col;
	if (n > MAX_MEDIA)
		n = MAX_MEDIA;
	Run u;
	MediaSet m;
	run_start(&u, &m, e, ms, n, r, depth, false);
	/* (POV-Ray deposits nothing in media without extinction) */
	if (!m.use_ext)
		return col;
	Interval iv[MAX_INTERVALS];
	int niv = run_intervals(&u, &m, depth, iv);
	double far = pp->parallel ? 1 : pp->depth0;
	for (int i = 0; i < niv; i++) {
		double step = pp->spread * far * pp->factor;
		int k = (int)(iv[i].ds / step);
		double factor = pp->factor;
		if (k > pp->max_steps) {
			k = pp->max_steps;
			factor = iv[i].ds / (pp->spread * far * k);
		}
		e->st->media_intervals++;
		for (int j = 0; j < k; j++) {
			double d0 = (j + 0.5 + rnd(&u) * pp->jitter - 0.5 * pp->jitter) / k;
			RGB c, od;
			sample(&u, &iv[i], d0, &c, &od, 2);
			if (!u.use_scattering || m.ignore_photons)
				continue;
			double dist = d0 * iv[i].ds + iv[i].s0;
			double len = factor * pp->spread * (pp->parallel ? 1 : pp->depth0 + dist);
			pp->deposit(pp->user, v3madd(r->o, r->d, dist), dist, rgb_scale(col, len));
		}
	}
	RGB od = rgb(0, 0, 0);
	for (int i = 0; i < niv; i++)
		od = rgb_add(od, rgb_scale(iv[i].od, 1.0 / iv[i].samples));
	return rgb_mul(col, rgb_exp_neg(od));
}
