/* image.c: image files, each format through the module that suits it.
 *
 * PNG goes through libpng (image_png.c) and PPM/PGM through snell's own
 * code (image_pnm.c): both load in no time. GIF (with POV-Ray's pot
 * files) and Targa are read by hand too (image_gif.c, image_tga.c), to
 * keep their palettes, which OpenImageIO expands. Everything else (TGA,
 * OpenEXR, Radiance HDR on output; JPEG, TIFF, EXR, HDR and the rest on
 * input) goes through OpenImageIO, in image_oiio.cc, which is built as a
 * module of its own (snell-oiio.so) rather than linked: loading Debian's
 * OpenImageIO and its ~260 shared libraries takes ~0.4 s of CPU and
 * ~130 MB, which a renderer that must start in milliseconds cannot pay
 * for a PNG. snell calls img_preload once it knows it will write such a
 * file, so the module loads on a thread of its own while the scene is
 * built and rendered; img_write then waits for it. Other programs (the
 * compare tool, the tests) just call img_write or img_read, which load it
 * on the spot if the file needs it.
 *
 * The module is looked for in $SNELL_OIIO_MODULE if set, else beside the
 * running program (the build tree: src/snell and src/snell-oiio.so are
 * siblings), else in the folder it is installed in. The search uses
 * fixed buffers only, so an allocation failure cannot happen half way
 * through on the loading thread.
 *
 * What stays here is putting the encoded bytes on disk: written to a
 * temporary name beside the target and renamed over it only once every
 * byte is there, so a failed write never clobbers or truncates an
 * existing picture.
 */
#define _GNU_SOURCE
#include "base/diag.h"
#include "io/image.h"
#include "io/image_bridge.h"
#include "io/image_codec.h"

#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#define MODULE_NAME "snell-oiio.so"

static const char *const extensions[] = {".png", ".ppm", ".tga", ".exr", ".hdr"};
enum { NTYPES = sizeof extensions / sizeof extensions[0] };

/* Whether a type is OpenImageIO's to write. */
static bool needs_oiio(ImgType t)
{
	return t != IMG_PNG && t != IMG_PPM;
}

bool img_type_needs_module(int type)
{
	return type >= 0 && type < NTYPES && needs_oiio((ImgType)type);
}

bool img_expand_palette(ImgImage *im, const unsigned char *index, const float (*pal)[4], int npal,
                        size_t npix)
{
	bool alpha = false;
	for (int i = 0; i < npal; i++)
		alpha |= pal[i][3] < 1.0f;
	im->nch = alpha ? 4 : 3;
	im->pix = malloc((npix ? npix : 1) * im->nch * sizeof *im->pix);
	if (!im->pix)
		return false;
	for (size_t i = 0; i < npix; i++)
		for (int c = 0; c < im->nch; c++)
			im->pix[i * im->nch + c] = pal[index[i]][c];
	return true;
}

unsigned img_quantise(float v, unsigned max)
{
	double x = v;
	if (!(x > 0.0))
		return 0;
	if (x > 1.0)
		x = 1.0;
	return (unsigned)floor(x * max + 0.5);
}

bool imgbytes_put(ImgBytes *b, const void *bytes, size_t n)
{
	if (n > b->cap - b->n) {
		size_t cap = b->cap ? b->cap : 4096;
		while (cap - b->n < n) {
			if (cap > SIZE_MAX / 2)
				return false;
			cap *= 2;
		}
		unsigned char *p = realloc(b->p, cap);
		if (!p)
			return false;
		b->p = p;
		b->cap = cap;
	}
	memcpy(b->p + b->n, bytes, n);
	b->n += n;
	return true;
}

void imgbytes_free(ImgBytes *b)
{
	free(b->p);
	b->p = NULL;
	b->n = b->cap = 0;
}

int img_type_from_name(const char *path)
{
	if (!path)
		return -1;
	const char *dot = strrchr(path, '.');
	const char *slash = strrchr(path, '/');
	if (!dot || (slash && dot < slash))
		return -1;
	for (int t = 0; t < NTYPES; t++)
		if (strcasecmp(dot, extensions[t]) == 0)
			return t;
	if (strcasecmp(dot, ".pnm") == 0)
		return IMG_PPM;
	return -1;
}

const char *img_type_extension(ImgType t)
{
	if ((int)t < 0 || (int)t >= NTYPES)
		return "";
	return extensions[t];
}


/* ---- loading the module ------------------------------------------------ */

static pthread_once_t load_once = PTHREAD_ONCE_INIT;
static const ImgBridge *the_bridge;           /* NULL if loading failed */
static char load_error[PATH_MAX + 640];
/* The thread img_preload started and nobody has joined yet; only the
 * thread that called img_preload touches these. */
static pthread_t loader;
static bool loader_running;
static atomic_bool loader_done;               /* set by the thread itself */
/* CPU seconds the load took, on whichever thread did it; 0 until then
 * (read after img_preload_wait's join, or on the thread that loaded). */
static double load_cpu_s;

/* dlopen `path` and check what it holds; false with the reason in why. */
static bool open_module(const char *path, char *why, size_t whylen)
{
	void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
	if (!h) {
		const char *e = dlerror();
		size_t n = strlen(path);
		if (!e)
			e = "dlopen failed";
		else if (strncmp(e, path, n) == 0 && strncmp(e + n, ": ", 2) == 0)
			e += n + 2;                 /* the path is said once */
		snprintf(why, whylen, "%s", e);
		return false;
	}
	ImgBridgeEntry entry;
	void *sym = dlsym(h, IMG_BRIDGE_SYMBOL);
	memcpy(&entry, &sym, sizeof entry);       /* object to function pointer */
	const ImgBridge *b = entry ? entry() : NULL;
	if (!b || b->version != IMG_BRIDGE_VERSION) {
		snprintf(why, whylen, "not a module of this version of snell");
		dlclose(h);
		return false;
	}
	the_bridge = b;
	return true;
}

static double thread_cpu_s(void)
{
	struct timespec ts;
	return clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0 ? ts.tv_sec + ts.tv_nsec * 1e-9 : 0;
}

static void load_module(void)
{
	double cpu0 = thread_cpu_s();
	const char *env = getenv("SNELL_OIIO_MODULE");
	char path[PATH_MAX + 32];
	bool found = false;
	if (env && *env) {
		snprintf(path, sizeof path, "%s", env);
		found = true;
	} else {
		/* beside the running program */
		char exe[PATH_MAX];
		ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
		char *slash = NULL;
		if (n > 0) {
			exe[n] = '\0';
			slash = strrchr(exe, '/');
		}
		if (slash) {
			*slash = '\0';
			snprintf(path, sizeof path, "%s/" MODULE_NAME, exe);
			found = access(path, F_OK) == 0;
		}
		if (!found)
			snprintf(path, sizeof path, "%s", SNELL_MODULE_DIR "/" MODULE_NAME);
	}
	char why[512];
	if (!open_module(path, why, sizeof why))
		snprintf(load_error, sizeof load_error, "cannot load the OpenImageIO bridge (%s: %s)",
		         path, why);
	load_cpu_s = thread_cpu_s() - cpu0;
}

static void *loader_main(void *arg)
{
	(void)arg;
	pthread_once(&load_once, load_module);
	atomic_store(&loader_done, true);
	return NULL;
}

void img_preload(void)
{
	if (loader_running)
		return;
	/* SIGINT and SIGTERM are for the threads that render */
	sigset_t block, old;
	sigemptyset(&block);
	sigaddset(&block, SIGINT);
	sigaddset(&block, SIGTERM);
	pthread_sigmask(SIG_BLOCK, &block, &old);
	/* if there is no thread, img_write loads the module itself */
	loader_running = pthread_create(&loader, NULL, loader_main, NULL) == 0;
	pthread_sigmask(SIG_SETMASK, &old, NULL);
}

/* A join, not just word that the module is there: the thread's exit also
 * runs the libraries' destructors of its thread-local data, which a leak
 * checker at exit would otherwise catch half done. */
void img_preload_wait(void)
{
	if (loader_running) {
		pthread_join(loader, NULL);
		loader_running = false;
	}
}

double img_load_cpu_s(void)
{
	img_preload_wait();
	return load_cpu_s;             /* still 0 if load_module never ran */
}

bool img_preload_busy(void)
{
	return loader_running && !atomic_load(&loader_done);
}

/* The module's table, loading it here unless a thread did; NULL with the
 * reason in err. */
static const ImgBridge *bridge(char *err, size_t errlen)
{
	img_preload_wait();
	pthread_once(&load_once, load_module);
	if (!the_bridge)
		diag_errbuf(err, errlen, "%s", load_error);
	return the_bridge;
}

/* ---- writing the file -------------------------------------------------- */

/* Files we create get the permissions a plain fopen() would give them. */
static mode_t creation_mode(void)
{
	mode_t m = umask(022);
	umask(m);
	return 0666 & ~m;
}

/* Write all n bytes to fd; false with errno set on any failure. */
static bool write_all(int fd, const unsigned char *p, size_t n)
{
	size_t done = 0;
	while (done < n) {
		ssize_t k = write(fd, p + done, n - done);
		if (k < 0) {
			if (errno == EINTR)
				continue;
			return false;
		}
		done += (size_t)k;
	}
	return true;
}

/* Where the encoded bytes go (an ImgSink's context). */
typedef struct {
	const char *path;                  /* "-" for standard output */
	ImgType type;
	char *err;
	size_t errlen;
	bool failed;                       /* with its message in err */
} Destination;

static int write_to(Destination *d, const void *bytes, size_t n)
{
	const char *path = d->path;
	if (strcmp(path, "-") == 0) {
		if (fwrite(bytes, 1, n, stdout) != n || fflush(stdout) != 0)
			return diag_errbuf(d->err, d->errlen, "cannot write the image to standard output: %s",
			                   strerror(errno));
		return 0;
	}

	/* .<name>.tmpXXXXXX<ext> beside the target */
	const char *slash = strrchr(path, '/');
	int dirlen = slash ? (int)(slash - path + 1) : 0;
	const char *ext = extensions[d->type];
	char *tmp = NULL;
	if (asprintf(&tmp, "%.*s.%s.tmpXXXXXX%s", dirlen, path, path + dirlen, ext) < 0)
		return diag_errbuf(d->err, d->errlen, "out of memory writing '%s'", path);
	int fd = mkstemps(tmp, (int)strlen(ext));
	if (fd < 0) {
		int e = errno;
		free(tmp);
		return diag_errbuf(d->err, d->errlen, "cannot write '%s': cannot create a file in '%.*s': %s",
		                   path, dirlen ? dirlen : 1, dirlen ? path : ".", strerror(e));
	}
	fchmod(fd, creation_mode());
	bool ok = write_all(fd, bytes, n);
	int e = errno;
	if (close(fd) != 0 && ok) {
		ok = false;
		e = errno;
	}
	if (ok && rename(tmp, path) != 0) {
		ok = false;
		e = errno;
	}
	if (!ok)
		unlink(tmp);
	free(tmp);
	if (!ok)
		return diag_errbuf(d->err, d->errlen, "cannot write '%s': %s", path, strerror(e));
	return 0;
}

static int write_destination(void *ctx, const void *bytes, size_t n)
{
	Destination *d = ctx;
	int rc = write_to(d, bytes, n);
	d->failed = rc != 0;
	return rc;
}

int img_write_gamma(const char *path, ImgType type, int bits, int w, int h, int nch,
                    const float *pix, double gamma, char *err, size_t errlen)
{
	if ((int)type < 0 || (int)type >= NTYPES)
		return diag_errbuf(err, errlen, "unknown image type");
	if (!path || !*path || w <= 0 || h <= 0 || w > 65535 || h > 65535 ||
	    nch < 1 || nch > 4 || !pix)
		return diag_errbuf(err, errlen, "bad image parameters");
	if (bits != 8 && bits != 16)
		bits = 8;
	Destination d = {path, type, err, errlen, false};
	if (!needs_oiio(type)) {
		ImgBytes bytes = {0};
		char why[256] = "";
		int rc = type == IMG_PNG ? img_png_encode(&bytes, bits, w, h, nch, pix, gamma, why, sizeof why)
		                         : img_pnm_encode(&bytes, bits, w, h, nch, pix);
		if (rc == 0)
			rc = write_to(&d, bytes.p, bytes.n);
		else if (rc == IMGC_OUT_OF_MEMORY)
			rc = diag_errbuf(err, errlen, "out of memory writing '%s'", path);
		else
			rc = diag_errbuf(err, errlen, "cannot write '%s': %s", path, why);
		imgbytes_free(&bytes);
		return rc;
	}
	if (nch < 3)
		return diag_errbuf(err, errlen, "cannot write '%s': grey images are written as PNG only",
		                   path);
	const ImgBridge *b = bridge(err, errlen);
	if (!b)
		return -1;
	char why[512] = "OpenImageIO gave no reason";
	int rc = b->encode(type, bits, w, h, nch, pix, gamma, write_destination, &d, why,
	                   sizeof why);
	if (rc == 0 || d.failed)
		return rc == 0 ? 0 : -1;
	if (rc == IMG_OUT_OF_MEMORY)
		return diag_errbuf(err, errlen, "out of memory writing '%s'", path);
	return diag_errbuf(err, errlen, "cannot write '%s': %s", path, why);
}

int img_write(const char *path, ImgType type, int bits, int w, int h, int nch,
              const float *pix, char *err, size_t errlen)
{
	return img_write_gamma(path, type, bits, w, h, nch, pix, 0.0, err, errlen);
}

void img_image_free(ImgImage *im)
{
	free(im->pix);
	free(im->index);
	free(im->pal);
	memset(im, 0, sizeof *im);
}

static bool starts_with(const char *path, const unsigned char *magic, size_t n)
{
	unsigned char buf[8];
	FILE *f = fopen(path, "rb");
	if (!f)
		return false;
	bool yes = fread(buf, 1, n, f) == n && memcmp(buf, magic, n) == 0;
	fclose(f);
	return yes;
}

int img_load(const char *path, int type, ImgImage *im, char *err, size_t errlen)
{
	static const unsigned char png_magic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
	static const unsigned char gif_magic[4] = {'G', 'I', 'F', '8'};
	memset(im, 0, sizeof *im);
	struct stat st;
	if (access(path, R_OK) != 0 || stat(path, &st) != 0)
		return diag_errbuf(err, errlen, "cannot read '%s': %s", path, strerror(errno));
	if (S_ISDIR(st.st_mode))
		return diag_errbuf(err, errlen, "cannot read '%s': it is a folder", path);
	if (type == IMG_PNG || (type < 0 && starts_with(path, png_magic, 8)))
		return img_png_read(path, im, err, errlen);
	if (type == IMG_IN_GIF || type == IMG_IN_POT || (type < 0 && starts_with(path, gif_magic, 4)))
		return img_gif_read(path, type == IMG_IN_POT, im, err, errlen);
	if (type == IMG_TGA)
		return img_tga_read(path, im, err, errlen);
	int rc = img_pnm_read(path, im, err, errlen);
	if (rc <= 0)
		return rc;
	if (type == IMG_PPM)
		return diag_errbuf(err, errlen, "cannot read '%s': not a PPM or PGM file", path);
	const ImgBridge *b = bridge(err, errlen);
	if (!b)
		return -1;
	im->pix = b->read(path, &im->w, &im->h, &im->nch, err, errlen);
	if (!im->pix)
		return -1;
	int t = img_type_from_name(path);
	im->linear = t == IMG_EXR || t == IMG_HDR;
	im->bits = im->linear ? 32 : 8;
	return 0;
}

float *img_read(const char *path, int *w, int *h, int *nch, char *err, size_t errlen)
{
	ImgImage im;
	if (img_load(path, -1, &im, err, errlen) != 0)
		return NULL;
	float *pix = im.pix;
	*w = im.w;
	*h = im.h;
	*nch = im.nch;
	im.pix = NULL;
	img_image_free(&im);
	return pix;
}
