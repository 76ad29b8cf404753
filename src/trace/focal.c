/* focal.c: focal blur as POV-Ray 3.7 samples it (tracepixel.cpp).
 *
 * Each image sample traces rays from points spread over the lens disc, in
 * batches, and stops once the variance of the mean falls below a threshold
 * taken from the chi-square distribution at the camera's `confidence`,
 * scaled by `variance`, and at least the minimum of `blur_samples` rays were
 * traced. The batch sizes and the thresholds are POV-Ray's; the lens points
 * and the jitter are snell's own: a golden-angle spiral over the disc,
 * rotated and jittered per image sample by a hash of its position. So the
 * picture is deterministic for any thread count or tile, and agrees with
 * POV-Ray's in the mean, not sample for sample (POV-Ray's pattern comes from
 * its own random tables).
 */
#include "trace/focal.h"
#include "trace/camera.h"
#include "base/chi2.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

struct FocalBlur {
	int n, nmin;
	double *threshold;          /* by number of samples - 1 */
	double *lx, *ly;            /* lens points in the disc of radius 0.5 */
	double max_jitter;
	const int *batches;         /* 0-terminated, then batches of 4 */
};

/* POV-Ray's batches for its 7, 19 and 37-point hexagonal grids */
static const int batches7[] = {7, 0};
static const int batches19[] = {7, 6, 6, 0};
static const int batches37[] = {7, 6, 6, 4, 4, 4, 4, 2, 0};
static const int batches_none[] = {0};

FocalBlur *focal_new(const Camera *c, bool *failed)
{
	*failed = false;
	if (c->aperture == 0 || c->blur_samples <= 0)
		return NULL;
	int n = c->blur_samples;
	FocalBlur *fb = calloc(1, sizeof *fb);
	if (fb) {
		fb->threshold = calloc((size_t)n, sizeof *fb->threshold);
		fb->lx = calloc((size_t)n, sizeof *fb->lx);
		fb->ly = calloc((size_t)n, sizeof *fb->ly);
	}
	if (!fb || !fb->threshold || !fb->lx || !fb->ly) {
		focal_free(fb);
		*failed = true;
		return NULL;
	}
	fb->n = n;
	fb->nmin = c->blur_samples_min;
	if (n > 1) {
		double t1 = c->variance / chi2_upper_inverse(n - 1, c->confidence);
		for (int i = 0; i < n; i++)
			fb->threshold[i] = t1 * chi2_upper_inverse(i + 1, c->confidence);
	}
	fb->batches = n >= 37 ? batches37 : n >= 19 ? batches19 : n >= 7 ? batches7 : batches_none;
	fb->max_jitter = 0.5 / sqrt((double)n);
	const double golden = 2.39996322972865332;
	for (int k = 0; k < n; k++) {
		double r = 0.5 * sqrt((k + 0.5) / n), a = k * golden;
		fb->lx[k] = r * cos(a);
		fb->ly[k] = r * sin(a);
	}
	return fb;
}

void focal_free(FocalBlur *fb)
{
	if (!fb)
		return;
	free(fb->threshold);
	free(fb->lx);
	free(fb->ly);
	free(fb);
}

static uint64_t mix64(uint64_t z)
{
	z += 0x9e3779b97f4a7c15ULL;
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

/* Uniform in [0, 1) from a hash. */
static double unit(uint64_t h)
{
	return (double)(h >> 11) * (1.0 / 9007199254740992.0);
}

Colour focal_sample(const FocalBlur *fb, const Tracer *tr, const Camera *c, double x, double y,
                    int w, int h, Stats *st)
{
	int64_t ix = (int64_t)floor(x * 4096.0 + 0.5), iy = (int64_t)floor(y * 4096.0 + 0.5);
	uint64_t seed = mix64((uint64_t)ix * 0x100000001b3ULL ^ mix64((uint64_t)iy ^ 0x5bd1e995ULL));
	double spin = unit(seed) * 2 * 3.14159265358979323846, cs = cos(spin), sn = sin(spin);
	double sum[4] = {0, 0, 0, 0}, s1[4] = {0, 0, 0, 0}, s2[4] = {0, 0, 0, 0};
	int nr = 0, level = 0;
	do {
		int batch = 4;
		if (fb->batches[level] > 0)
			batch = fb->batches[level++];
		for (int i = 0; i < batch && nr < fb->n; i++, nr++) {
			uint64_t hs = mix64(seed ^ (uint64_t)(nr + 1) * 0x9e3779b97f4a7c15ULL);
			double dx = unit(hs) - 0.5, dy = unit(mix64(hs)) - 0.5;
			double jx = (unit(mix64(hs ^ 1)) * 2 - 1) * fb->max_jitter;
			double jy = (unit(mix64(hs ^ 2)) * 2 - 1) * fb->max_jitter;
			double lx = fb->lx[nr] * cs - fb->ly[nr] * sn + jx;
			double ly = fb->lx[nr] * sn + fb->ly[nr] * cs + jy;
			Ray r;
			double v[4] = {0, 0, 0, 1};
			if (camera_lens_ray(c, x + dx, y + dy, w, h, lx, ly, &r)) {
				Colour col = trace_camera_ray(tr, r, st, NULL);
				v[0] = col.r; v[1] = col.g; v[2] = col.b; v[3] = col.t;
				for (int k = 0; k < 4; k++)
					sum[k] += v[k];
			}
			for (int k = 0; k < 4; k++) {
				s1[k] += v[k];
				s2[k] += v[k] * v[k];
			}
		}
		double n = nr;
		bool good = nr >= fb->nmin;
		for (int k = 0; k < 4 && good; k++) {
			double var = (s2[k] / n - (s1[k] / n) * (s1[k] / n)) / n;
			good = var < fb->threshold[nr - 1];
		}
		if (good)
			break;
	} while (nr < fb->n);
	return (Colour){sum[0] / nr, sum[1] / nr, sum[2] / nr, 0, sum[3] / nr};
}
