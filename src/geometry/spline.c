/* spline.c: POV-Ray's splines (linear, quadratic, natural and cubic,
 * which is Catmull-Rom), evaluated as POV-Ray's Get_Spline_Val does.
 *
 * The entries are kept sorted by t. Outside [t0, tn] a spline is its first
 * or last entry (Catmull-Rom: its second or last-but-one, and the mean of
 * two entries when it has only two); a quadratic through three entries
 * takes the segment's neighbours, the first segment those after it; the
 * natural spline's second derivatives come from the tridiagonal system
 * with zero ends, solved once when the spline is built. Nothing is cached
 * per call, so any thread may evaluate any spline.
 */
#include "geometry/spline.h"

#include <string.h>

/* The first entry whose t is not below t: 0 at or before the first, n at
 * or after the last (POV-Ray's findt, whose bisection this mirrors). */
static int find(const Spline *s, double t)
{
	const SplineEntry *e = s->e;
	int n = s->n;
	if (n == 0 || t <= e[0].t)
		return 0;
	if (t >= e[n - 1].t)
		return n;
	int lo = 0, hi = n - 1;
	while (hi - lo > 1) {
		int mid = lo + (hi - lo) / 2;
		if (t > e[mid].t)
			lo = mid;
		else
			hi = mid;
	}
	return hi;
}

void spline_insert(Spline *s, double t, const double v[5])
{
	int i = find(s, t);
	if (s->n > 0 && ((i < s->n && s->e[i].t == t) || (i == s->n && s->e[i - 1].t == t))) {
		int k = i < s->n ? i : i - 1;
		memcpy(s->e[k].v, v, sizeof s->e[k].v);
		return;
	}
	memmove(&s->e[i + 1], &s->e[i], (size_t)(s->n - i) * sizeof *s->e);
	s->e[i].t = t;
	memcpy(s->e[i].v, v, sizeof s->e[i].v);
	memset(s->e[i].coeff, 0, sizeof s->e[i].coeff);
	s->n++;
}

void spline_finish(Spline *s, double *work)
{
	int n = s->n;
	SplineEntry *e = s->e;
	for (int i = 0; i < n; i++)
		memset(e[i].coeff, 0, sizeof e[i].coeff);
	if (s->kind != SPL_NATURAL || n < 3)
		return;
	/* the tridiagonal solve's h, b, u and v, n each */
	double *h = work, *b = work + n, *u = work + 2 * n, *w = work + 3 * n;
	for (int k = 0; k < 5; k++) {
		for (int i = 0; i <= n - 2; i++) {
			h[i] = e[i + 1].t - e[i].t;
			b[i] = (e[i + 1].v[k] - e[i].v[k]) / h[i];
		}
		u[1] = 2 * (h[0] + h[1]);
		w[1] = 6 * (b[1] - b[0]);
		for (int i = 2; i <= n - 2; i++) {
			u[i] = 2 * (h[i] + h[i - 1]) - (h[i - 1] * h[i - 1]) / u[i - 1];
			w[i] = 6 * (b[i] - b[i - 1]) - (h[i - 1] * w[i - 1]) / u[i - 1];
		}
		e[n - 1].coeff[k] = 0;
		for (int i = n - 2; i > 0; i--)
			e[i].coeff[k] = (w[i] - h[i] * e[i + 1].coeff[k]) / u[i];
		e[0].coeff[k] = 0;
	}
}

static double linear(const SplineEntry *e, int i, int k, double t)
{
	return (t - e[i].t) * (e[i + 1].v[k] - e[i].v[k]) / (e[i + 1].t - e[i].t) + e[i].v[k];
}

/* The parabola through entries i-1, i, i+1, as POV-Ray writes it out. */
static double quadratic(const SplineEntry *e, int i, int k, double t)
{
	double p1 = e[i - 1].t, p2 = e[i].t, p3 = e[i + 1].t;
	double v1 = e[i - 1].v[k], v2 = e[i].v[k], v3 = e[i + 1].v[k];
	double n = (p2 - p1) * (p3 - p1) * (p3 - p2);
	double a = (-p2 * v1 + p3 * v1 + p1 * v2 - p3 * v2 - p1 * v3 + p2 * v3) / n;
	double b = (p2 * p2 * v1 - p3 * p3 * v1 - p1 * p1 * v2 + p3 * p3 * v2 + p1 * p1 * v3 - p2 * p2 * v3) / n;
	double c = (-p2 * p2 * p3 * v1 + p2 * p3 * p3 * v1 + p1 * p1 * p3 * v2 - p1 * p3 * p3 * v2 -
	            p1 * p1 * p2 * v3 + p1 * p2 * p2 * v3) / n;
	return (a * t + b) * t + c;
}

static double natural(const SplineEntry *e, int i, int k, double t)
{
	double h = e[i + 1].t - e[i].t, d = t - e[i].t;
	double q = e[i].coeff[k] / 2.0 + (d * (e[i + 1].coeff[k] - e[i].coeff[k])) / (6.0 * h);
	q = -(h / 6.0) * (e[i + 1].coeff[k] + 2.0 * e[i].coeff[k]) + (e[i + 1].v[k] - e[i].v[k]) / h + d * q;
	return e[i].v[k] + d * q;
}

/* Catmull-Rom between entries i and i+1, with the tangents from their
 * neighbours' slopes. */
static double catmull_rom(const SplineEntry *e, int i, int k, double t)
{
	double dt = e[i + 1].t - e[i].t, u = (t - e[i].t) / dt;
	double s0 = (e[i].v[k] - e[i - 1].v[k]) / (e[i].t - e[i - 1].t);
	double s1 = (e[i + 1].v[k] - e[i].v[k]) / (e[i + 1].t - e[i].t);
	double s2 = (e[i + 2].v[k] - e[i + 1].v[k]) / (e[i + 2].t - e[i + 1].t);
	double dp0 = (s0 + s1) / 2.0 * dt, dp1 = (s2 + s1) / 2.0 * dt;
	return e[i].v[k] * (2 * u * u * u - 3 * u * u + 1) + e[i + 1].v[k] * (3 * u * u - 2 * u * u * u) +
	       dp0 * (u * u * u - 2 * u * u + u) + dp1 * (u * u * u - u * u);
}

void spline_eval(const Spline *s, double t, double out[5])
{
	const SplineEntry *e = s->e;
	int last = s->n - 1;
	if (last <= 0) {
		memcpy(out, e[0].v, 5 * sizeof *out);
		return;
	}
	int i = find(s, t);
	for (int k = 0; k < 5; k++) {
		double v;
		if (s->kind == SPL_CUBIC) {
			if (last == 1)
				v = (e[0].v[k] + e[1].v[k]) / 2.0;
			else if (i < 2)
				v = e[1].v[k];
			else if (i >= last)
				v = e[last - 1].v[k];
			else
				v = catmull_rom(e, i - 1, k, t);
		} else if (i == 0) {
			v = e[0].v[k];
		} else if (i > last) {
			v = e[last].v[k];
		} else if (s->kind == SPL_QUADRATIC) {
			if (last == 1)
				v = linear(e, i - 1, k, t);
			else
				v = quadratic(e, i > 1 ? i - 1 : i, k, t);
		} else if (s->kind == SPL_NATURAL) {
			v = natural(e, i - 1, k, t);
		} else {
			v = linear(e, i - 1, k, t);
		}
		out[k] = v;
	}
}

void spline_fn(const double *vars, const FnProg *self, double *out)
{
	double v[5];
	spline_eval(self->data, vars[0], v);
	memcpy(out, v, (size_t)self->nret * sizeof *out);
}
