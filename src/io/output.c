/* output.c: from rendered values to the numbers in the file.
 *
 * Lighting runs on colour values as the scene writes them. What the file
 * receives depends on the scene's gamma mode (pov-semantics §6): a scene
 * without #version and without assumed_gamma gets its values written as
 * they are; otherwise values are decoded from the working gamma to linear
 * and encoded with File_Gamma (sRGB unless told otherwise). Float formats
 * (EXR, HDR) always receive linear values. Quantisation is the image
 * writer's job.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/image.h"
#include "io/output.h"

WorkingGamma output_working_gamma(const Settings *s)
{
	WorkingGamma g = {false, false, 1.0};
	if (!s->assumed_gamma_set && s->version < 3.7 - 1e-9) {
		g.legacy = true;
		return g;
	}
	if (s->assumed_gamma_set) {
		g.srgb = s->assumed_gamma_srgb;
		g.gamma = s->assumed_gamma;
	}
	return g;
}

static double srgb_decode(double v)
{
	return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

static double srgb_encode(double v)
{
	return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
}

static double to_linear(const WorkingGamma *g, double v)
{
	if (g->legacy || (!g->srgb && g->gamma == 1.0))
		return v;
	if (v <= 0)
		return 0;
	return g->srgb ? srgb_decode(v) : pow(v, g->gamma);
}

static double to_file(const Options *o, const WorkingGamma *g, double v)
{
	if (g->legacy)
		return v;
	double lin = to_linear(g, v);
	if (o->file_gamma_set && !o->file_gamma_srgb)
		return lin > 0 ? pow(lin, 1.0 / o->file_gamma) : 0;
	return lin > 0 ? srgb_encode(lin) : 0;
}

int output_type(const Options *o)
{
	int type = o->format >= 0 ? o->format : img_type_from_name(o->output);
	return type < 0 ? IMG_PNG : type;
}

int output_write(const Options *o, const Settings *s, const float *rgbt, int w, int h,
                 char *err, size_t errlen)
{
	int type = output_type(o);
	bool linear_file = type == IMG_EXR || type == IMG_HDR;
	int ncol = o->grey ? 1 : 3, nch = ncol + (o->alpha ? 1 : 0);
	float *pix = malloc((size_t)w * h * nch * sizeof *pix);
	if (!pix) {
		snprintf(err, errlen, "out of memory for a %dx%d image", w, h);
		return -1;
	}
	WorkingGamma g = output_working_gamma(s);
	for (size_t i = 0; i < (size_t)w * h; i++) {
		if (o->grey) {
			/* POV-Ray's weights, on the rendered values */
			const float *v = rgbt + i * 4;
			double y = 0.297 * v[0] + 0.589 * v[1] + 0.114 * v[2];
			pix[i * nch] = (float)to_file(o, &g, y);
		} else {
			for (int c = 0; c < 3; c++) {
				double v = rgbt[i * 4 + c];
				pix[i * nch + c] = (float)(linear_file ? to_linear(&g, v) : to_file(o, &g, v));
			}
		}
		if (o->alpha) {
			double a = 1.0 - rgbt[i * 4 + 3];
			pix[i * nch + ncol] = (float)(a < 0 ? 0 : a > 1 ? 1 : a);
		}
	}
	int bits = o->bits ? o->bits : 8;
	/* The PNG's transfer tags say what to_file did, as POV-Ray's do: a
	 * File_Gamma power curve is tagged gAMA 1/gamma alone; sRGB (the
	 * default), and every legacy-mode scene, whose values POV-Ray writes
	 * untouched under an sRGB tag whatever File_Gamma says, get sRGB. */
	double tag = !g.legacy && o->file_gamma_set && !o->file_gamma_srgb ? o->file_gamma : 0;
	int rc = img_write_gamma(o->output, type, bits, w, h, nch, pix, tag, err, errlen);
	free(pix);
	return rc;
}

/* Bytes the run will hold at its peak: the render buffer (r, g, b, t
 * floats), and when a file is written the encoded copy, the quantised
 * samples and the file in memory (in a buffer that grows by doubling). */
static double bytes_needed(const Options *o)
{
	double px = (double)o->width * o->height, need = px * 4 * sizeof(float);
	if (!o->output_off) {
		int type = output_type(o);
		int nch = o->alpha ? 4 : 3;
		int sample = type == IMG_EXR || type == IMG_HDR ? 4 : o->bits > 8 ? 2 : 1;
		need += px * nch * (sizeof(float) + 3.0 * sample);
	}
	return need;
}

/* What the process may have: the machine's memory, or less if a limit on
 * its address space says so. 0 if unknown. */
static double bytes_available(void)
{
	long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
	double have = pages > 0 && size > 0 ? (double)pages * (double)size : 0;
	struct rlimit r;
	if (getrlimit(RLIMIT_AS, &r) == 0 && r.rlim_cur != RLIM_INFINITY &&
	    (have == 0 || (double)r.rlim_cur < have))
		have = (double)r.rlim_cur;
	return have;
}

/* Can a file be created at path: does its folder exist, and may we write
 * there? */
static int creatable(const char *path, char *err, size_t errlen)
{
	const char *slash = strrchr(path, '/');
	char dir[4096];
	if (!slash)
		snprintf(dir, sizeof dir, ".");
	else
		snprintf(dir, sizeof dir, "%.*s", slash == path ? 1 : (int)(slash - path), path);
	struct stat st;
	if (stat(dir, &st) != 0) {
		snprintf(err, errlen, "cannot write '%s': folder '%s' %s", path, dir,
		         errno == ENOENT ? "does not exist" : strerror(errno));
		return -1;
	}
	if (!S_ISDIR(st.st_mode)) {
		snprintf(err, errlen, "cannot write '%s': '%s' is not a folder", path, dir);
		return -1;
	}
	if (access(dir, W_OK) != 0) {
		snprintf(err, errlen, "cannot write '%s': folder '%s' is not writable (%s)", path, dir,
		         strerror(errno));
		return -1;
	}
	return 0;
}

int output_preflight(const Options *o, char *err, size_t errlen)
{
	double need = bytes_needed(o), have = bytes_available();
	if (have > 0 && need > have) {
		snprintf(err, errlen, "a %dx%d render needs about %.1f GiB of memory, more than this "
		         "machine has", o->width, o->height, need / (1 << 30));
		return -1;
	}
	if (!o->output_off && o->output && strcmp(o->output, "-") != 0 &&
	    creatable(o->output, err, errlen) != 0)
		return -1;
	if (o->stats_file && creatable(o->stats_file, err, errlen) != 0)
		return -1;
	return 0;
}
