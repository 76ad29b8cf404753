/* compare.c: snell-compare, the oracle. It renders one scene with POV-Ray
 * and with snell under the same switches, measures how far apart the two
 * pictures are, and says whether snell passes.
 *
 * The comparison is made on linear 16-bit PNGs (+FN16 File_Gamma=1.0), so
 * a difference means different light, not different rounding of an
 * encoding; --png8 compares both renderers' ordinary 8-bit sRGB output
 * instead, for gamma tests. The bar is the project's: PSNR >= 40 dB and at
 * most 0.5% of the pixels off by more than 0.02 in some channel.
 *
 * POV-Ray is slow and does not change, so its picture can be cached under
 * a hash of everything that decides it: the scene and the files it
 * includes, POV-Ray's version text and the switches. Each run can add an
 * entry (three images and the figures) to an HTML report; since many runs
 * go in parallel under `make check`, each writes its own fragment and the
 * index is rebuilt from all fragments under a lock.
 *
 * Exit status: 0 pass, 1 miss (or snell failed), 2 usage, 3 POV-Ray failed.
 */
#define _GNU_SOURCE
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "config.h"
#include "io/image.h"

/* configure's --with-povray-includes: where POV-Ray finds colors.inc. */
#ifndef POV_INCLUDE_DIR
#define POV_INCLUDE_DIR "/usr/share/povray-3.7/include"
#endif

enum { EXIT_PASS = 0, EXIT_MISS = 1, EXIT_USAGE = 2, EXIT_POVRAY = 3 };

/* Includes followed when hashing a scene for the cache. */
#define MAX_HASHED_FILES 256

typedef struct {
	const char *cache_dir, *report_dir, *name, *povray, *snell;
	double min_psnr, max_off;      /* dB; fraction of pixels */
	double off_level;              /* a pixel is off if a channel differs by more (0.02) */
	double amplify;                /* for the difference image */
	int timeout;                   /* seconds per render, 0 = none */
	int frame;                     /* --frame: compare this frame of an animation, 0 = a still */
	bool keep, png8, quiet;
	char **pass;                   /* switches for both renderers */
	int npass;
	const char *scene;
} Config;

typedef struct {
	double psnr, off, maxdiff;     /* psnr = INFINITY for identical images */
	long noff;
	int w, h, nch;
} Figures;

static const char *prog = "snell-compare";

static void die(int status, const char *fmt, ...) __attribute__((format(printf, 2, 3), noreturn));

static void die(int status, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fprintf(stderr, "%s: ", prog);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
	va_end(ap);
	exit(status);
}

static void *xmalloc(size_t n)
{
	void *p = malloc(n ? n : 1);
	if (!p)
		die(EXIT_MISS, "out of memory");
	return p;
}

static char *xstrdup(const char *s)
{
	size_t n = strlen(s) + 1;
	return memcpy(xmalloc(n), s, n);
}

static char *xasprintf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

static char *xasprintf(const char *fmt, ...)
{
	va_list ap;
	char *s;
	va_start(ap, fmt);
	if (vasprintf(&s, fmt, ap) < 0)
		die(EXIT_MISS, "out of memory");
	va_end(ap);
	return s;
}

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static void usage(FILE *out)
{
	fputs(
"usage: snell-compare [options] scene.pov [povray/snell switches...]\n"
"\n"
"Render the scene with povray and with snell using the same switches\n"
"(defaults +W160 +H120 -D +WT1 -A -J come first, so yours win), compare the\n"
"two linear 16-bit images and exit 0 if snell meets the bar, 1 if not, 3 if\n"
"POV-Ray itself fails on the scene, 2 for bad usage.\n"
"\n"
"  --report DIR     add an entry (images, difference, figures) to DIR/index.html\n"
"  --cache DIR      keep POV-Ray's image in DIR, keyed by the scene, its\n"
"                   includes, POV-Ray's version and the switches\n"
"  --psnr N         PSNR bar in dB (default 40)\n"
"  --max-off PCT    percentage of pixels allowed off (default 0.5)\n"
"  --off-level D    a pixel is off when a channel differs by more than D\n"
"                   (default 0.02)\n"
"  --png8           compare both renderers' default 8-bit sRGB PNGs instead\n"
"  --keep           keep the rendered images and logs (the folder is printed)\n"
"  --name NAME      name of the report entry (default: the scene's base name)\n"
"  --amplify K      scale of the difference image (default 10)\n"
"  --timeout SEC    give up on a renderer after SEC seconds (default 1800, 0 = never)\n"
"  --frame N        compare frame N of the animation the switches ask for\n"
"                   (+KFI.. +KFF..): both render it alone (+SFN +EFN)\n"
"  --povray PATH    POV-Ray to run (default $POVRAY or povray)\n"
"  --snell PATH     snell to run (default $SNELL, else snell beside this\n"
"                   program, else snell on the PATH)\n"
"  --quiet          print only failures\n"
"  --help, --version\n",
	      out);
}

static bool is_switch(const char *a, char letter)
{
	return (a[0] == '+' || a[0] == '-') && toupper((unsigned char)a[1]) == letter;
}

static bool ends_with_ci(const char *s, const char *suffix)
{
	size_t n = strlen(s), k = strlen(suffix);
	return n >= k && strcasecmp(s + n - k, suffix) == 0;
}

static double need_number(const char *opt, const char *v)
{
	char *end;
	double d = v ? strtod(v, &end) : 0;
	if (!v || !*v || *end || !isfinite(d) || d < 0)
		die(EXIT_USAGE, "option '%s' needs a non-negative number", opt);
	return d;
}

/* Is the first n bytes of `a` exactly the option name `s`? */
static bool named(const char *a, size_t n, const char *s)
{
	return n == strlen(s) && strncmp(a, s, n) == 0;
}

static void parse_args(Config *c, int argc, char **argv)
{
	c->min_psnr = 40;
	c->max_off = 0.005;
	c->off_level = 0.02;
	c->amplify = 10;
	c->timeout = 1800;
	c->povray = getenv("POVRAY");
	c->snell = getenv("SNELL");
	c->pass = xmalloc((size_t)argc * sizeof *c->pass);
	for (int i = 1; i < argc; i++) {
		char *a = argv[i];
		if (a[0] != '-' || a[1] != '-') {
			c->pass[c->npass++] = a;
			if (ends_with_ci(a, ".pov") && a[0] != '+' && a[0] != '-' && !strchr(a, '='))
				c->scene = a;
			else if (is_switch(a, 'I') && a[2])
				c->scene = a + 2;
			continue;
		}
		char *eq = strchr(a, '=');
		char *val = eq ? eq + 1 : NULL;
		size_t n = eq ? (size_t)(eq - a) : strlen(a);
		bool flag = true;
		if (named(a, n, "--help")) {
			usage(stdout);
			exit(0);
		} else if (named(a, n, "--version")) {
			printf("snell-compare %s\n", PACKAGE_VERSION);
			exit(0);
		} else if (named(a, n, "--keep")) {
			c->keep = true;
		} else if (named(a, n, "--png8")) {
			c->png8 = true;
		} else if (named(a, n, "--quiet")) {
			c->quiet = true;
		} else {
			flag = false;
		}
		if (flag) {
			if (eq)
				die(EXIT_USAGE, "option '%.*s' takes no value", (int)n, a);
			continue;
		}
		if (!eq) {
			if (i + 1 >= argc)
				die(EXIT_USAGE, "option '%s' needs a value", a);
			val = argv[++i];
		}
		if (named(a, n, "--cache"))
			c->cache_dir = val;
		else if (named(a, n, "--report"))
			c->report_dir = val;
		else if (named(a, n, "--name"))
			c->name = val;
		else if (named(a, n, "--povray"))
			c->povray = val;
		else if (named(a, n, "--snell"))
			c->snell = val;
		else if (named(a, n, "--psnr"))
			c->min_psnr = need_number("--psnr", val);
		else if (named(a, n, "--max-off"))
			c->max_off = need_number("--max-off", val) / 100.0;
		else if (named(a, n, "--off-level"))
			c->off_level = need_number("--off-level", val);
		else if (named(a, n, "--amplify"))
			c->amplify = need_number("--amplify", val);
		else if (named(a, n, "--timeout"))
			c->timeout = (int)need_number("--timeout", val);
		else if (named(a, n, "--frame")) {
			c->frame = (int)need_number("--frame", val);
			if (c->frame < 0)
				die(EXIT_USAGE, "option '--frame' needs a frame number >= 0");
			c->frame++;   /* 0 means none */
		}
		else
			die(EXIT_USAGE, "unknown option '%.*s' (try --help)", (int)n, a);
	}
	if (!c->scene)
		die(EXIT_USAGE, "no scene given (try --help)");
	if (!c->povray || !*c->povray)
		c->povray = "povray";
}

/* snell beside this executable (the build tree or the install bin/), else
 * whatever "snell" the PATH finds; newly allocated either way, so main()
 * frees it like its other strings. */
static char *find_snell(const Config *c)
{
	if (c->snell && *c->snell)
		return xstrdup(c->snell);
	char self[PATH_MAX];
	ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
	if (n > 0) {
		self[n] = '\0';
		char *slash = strrchr(self, '/');
		if (slash) {
			char *p = xasprintf("%.*s/snell", (int)(slash - self), self);
			if (access(p, X_OK) == 0)
				return p;
			free(p);
		}
	}
	return xstrdup("snell");
}

/* Run argv with stdout and stderr going to `log`. The alarm survives
 * exec, so a renderer that hangs is killed by SIGALRM after the timeout.
 * Returns the exit status, or -1 (with *why set) if it did not exit. */
static int run(char **argv, const char *log, int timeout, const char **why)
{
	fflush(NULL);
	pid_t pid = fork();
	if (pid < 0) {
		*why = "cannot fork";
		return -1;
	}
	if (pid == 0) {
		int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
		int nul = open("/dev/null", O_RDONLY);
		if (fd >= 0) {
			dup2(fd, 1);
			dup2(fd, 2);
		}
		if (nul >= 0)
			dup2(nul, 0);
		if (timeout > 0)
			alarm((unsigned)timeout);
		execvp(argv[0], argv);
		fprintf(stderr, "cannot run %s: %s\n", argv[0], strerror(errno));
		_exit(127);
	}
	int st;
	while (waitpid(pid, &st, 0) < 0)
		if (errno != EINTR) {
			*why = "lost the child process";
			return -1;
		}
	if (WIFEXITED(st))
		return WEXITSTATUS(st);
	*why = WTERMSIG(st) == SIGALRM ? "timed out" : strsignal(WTERMSIG(st));
	return -1;
}

/* The last lines of a log, for the user to see why a renderer failed. */
static void print_tail(const char *log, int lines)
{
	FILE *f = fopen(log, "r");
	if (!f)
		return;
	char *buf[64] = {0};
	char *line = NULL;
	size_t cap = 0;
	int n = 0;
	if (lines > 64)
		lines = 64;
	while (getline(&line, &cap, f) >= 0) {
		free(buf[n % lines]);
		buf[n % lines] = xstrdup(line);
		n++;
	}
	for (int i = n > lines ? n - lines : 0; i < n; i++) {
		fprintf(stderr, "  | %s", buf[i % lines] ? buf[i % lines] : "\n");
		free(buf[i % lines]);
		buf[i % lines] = NULL;
	}
	free(line);
	fclose(f);
}

/* Two independent 64-bit FNV-1a streams make a 128-bit key: plenty for a
 * cache that only has to tell versions of the same scenes apart. */
typedef struct { uint64_t a, b; } Hash;

static void hash_bytes(Hash *h, const void *p, size_t n)
{
	const unsigned char *s = p;
	for (size_t i = 0; i < n; i++) {
		h->a = (h->a ^ s[i]) * 0x100000001b3ULL;
		h->b = (h->b ^ (s[i] ^ 0x5a)) * 0x100000001b3ULL + 0x9e3779b97f4a7c15ULL;
	}
}

static void hash_str(Hash *h, const char *s)
{
	hash_bytes(h, s, strlen(s) + 1);
}

static char *read_file(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t cap = 65536, n = 0, k;
	char *buf = xmalloc(cap + 1);
	while ((k = fread(buf + n, 1, cap - n, f)) > 0) {
		n += k;
		if (n == cap) {
			cap *= 2;
			char *nb = realloc(buf, cap + 1);
			if (!nb)
				die(EXIT_MISS, "out of memory");
			buf = nb;
		}
	}
	fclose(f);
	buf[n] = '\0';
	*len = n;
	return buf;
}

/* POV-Ray's message when its render threads did not start in time. */
#define POV_STARTUP_TIMEOUT "Timed out waiting for worker thread startup"

static bool log_has(const char *path, const char *needle)
{
	size_t len;
	char *text = read_file(path, &len);
	bool has = text && strstr(text, needle) != NULL;
	free(text);
	return has;
}

typedef struct {
	const char *dirs[64];
	int ndirs;
	char *seen[MAX_HASHED_FILES];
	int nseen;
} IncludeSearch;

/* Does a quoted name look like an image file a scene reads? */
static bool image_name(const char *name)
{
	static const char *const ext[] = {".png", ".ppm", ".pgm", ".tga", ".tif", ".tiff", ".jpg",
	                                  ".jpeg", ".gif", ".exr", ".hdr", ".iff", ".bmp"};
	const char *dot = strrchr(name, '.');
	if (!dot)
		return false;
	for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++)
		if (strcasecmp(dot, ext[i]) == 0)
			return true;
	return false;
}

/* Hash a file's bytes, then every file it names in #include "..." that
 * can be found (scene folder, current folder, +L paths, POV-Ray's own
 * include folder), depth first, and every image file it names in a
 * string (image_map { png "x.png" }), so that a changed picture renders
 * POV-Ray again. Missing files are just skipped: the key only has to
 * change when something that exists changes. */
static void hash_file_tree(Hash *h, IncludeSearch *is, const char *path)
{
	if (is->nseen >= MAX_HASHED_FILES)
		return;
	for (int i = 0; i < is->nseen; i++)
		if (strcmp(is->seen[i], path) == 0)
			return;
	size_t len;
	char *text = read_file(path, &len);
	if (!text)
		return;
	is->seen[is->nseen++] = xstrdup(path);
	hash_bytes(h, text, len);
	hash_bytes(h, "", 1);
	for (char *p = text; (p = strchr(p, '"')) != NULL;) {
		char *end = strchr(p + 1, '"');
		if (!end)
			break;
		if (end - p < 1000) {
			char *name = xasprintf("%.*s", (int)(end - p - 1), p + 1);
			for (int d = 0; image_name(name) && d < is->ndirs; d++) {
				char *cand = name[0] == '/' ? xstrdup(name) : xasprintf("%s/%s", is->dirs[d], name);
				size_t ilen;
				char *bytes = read_file(cand, &ilen);
				free(cand);
				if (bytes) {
					hash_bytes(h, bytes, ilen);
					free(bytes);
					break;
				}
			}
			free(name);
		}
		p = end + 1;
	}
	for (char *p = text; (p = strstr(p, "#include")) != NULL;) {
		p += 8;
		while (*p == ' ' || *p == '\t')
			p++;
		if (*p != '"')
			continue;
		char *end = strchr(p + 1, '"');
		if (!end || end - p > 1000)
			continue;
		char *name = xasprintf("%.*s", (int)(end - p - 1), p + 1);
		for (int d = 0; d < is->ndirs; d++) {
			char *cand = name[0] == '/' ? xstrdup(name) : xasprintf("%s/%s", is->dirs[d], name);
			bool found = access(cand, R_OK) == 0;
			if (found)
				hash_file_tree(h, is, cand);
			free(cand);
			if (found)
				break;
		}
		free(name);
		p = end;
	}
	free(text);
}

static char *cache_key(const Config *c, char **pov_args, int nargs, const char *workdir)
{
	Hash h = {0xcbf29ce484222325ULL, 0x84222325cbf29ce4ULL};
	hash_str(&h, "snell-compare cache 1");

	/* POV-Ray's version text, so that an upgrade re-renders everything */
	char *log = xasprintf("%s/povray-version.txt", workdir);
	char *argv[] = {(char *)c->povray, "--version", NULL};
	const char *why;
	if (run(argv, log, 60, &why) < 0)
		die(EXIT_POVRAY, "cannot run '%s --version': %s", c->povray, why);
	size_t len;
	char *ver = read_file(log, &len);
	if (ver) {
		/* keep the lines that describe the program, not complaints about a
		 * missing per-user configuration file */
		for (char *line = strtok(ver, "\n"); line; line = strtok(NULL, "\n"))
			if (!strstr(line, "configuration file"))
				hash_str(&h, line);
		free(ver);
	}
	free(log);

	/* the switches, but not where the scene lives: the same scene in
	 * another checkout should find its picture */
	for (int i = 0; i < nargs; i++)
		if (pov_args[i] != c->scene &&
		    !(is_switch(pov_args[i], 'I') && pov_args[i] + 2 == c->scene))
			hash_str(&h, pov_args[i]);

	IncludeSearch is = {.ndirs = 0};
	char *scene_dir = xstrdup(c->scene);
	char *slash = strrchr(scene_dir, '/');
	if (slash)
		*slash = '\0';
	else
		strcpy(scene_dir, ".");
	is.dirs[is.ndirs++] = scene_dir;
	is.dirs[is.ndirs++] = ".";
	for (int i = 0; i < c->npass && is.ndirs < 63; i++) {
		const char *a = c->pass[i];
		if (is_switch(a, 'L') && a[2])
			is.dirs[is.ndirs++] = a + 2;
		else if (strncasecmp(a, "Library_Path=", 13) == 0)
			is.dirs[is.ndirs++] = a + 13;
	}
	is.dirs[is.ndirs++] = POV_INCLUDE_DIR;
	const char *scene = c->scene;
	char *with_ext = NULL;
	if (access(scene, R_OK) != 0 && !ends_with_ci(scene, ".pov"))
		scene = with_ext = xasprintf("%s.pov", c->scene);
	hash_file_tree(&h, &is, scene);
	for (int i = 0; i < is.nseen; i++)
		free(is.seen[i]);
	free(with_ext);
	free(scene_dir);
	return xasprintf("%016llx%016llx", (unsigned long long)h.a, (unsigned long long)h.b);
}

static int copy_file(const char *from, const char *to)
{
	size_t len;
	char *data = read_file(from, &len);
	if (!data)
		return -1;
	char *tmp = xasprintf("%s.tmp%ld", to, (long)getpid());
	FILE *f = fopen(tmp, "wb");
	int rc = -1;
	if (f) {
		rc = fwrite(data, 1, len, f) == len ? 0 : -1;
		if (fclose(f) != 0)
			rc = -1;
		if (rc == 0 && rename(tmp, to) != 0)
			rc = -1;
		if (rc != 0)
			unlink(tmp);
	}
	free(tmp);
	free(data);
	return rc;
}

static int make_dirs(const char *path)
{
	char *p = xstrdup(path);
	for (char *s = p + 1; *s; s++)
		if (*s == '/') {
			*s = '\0';
			mkdir(p, 0777);
			*s = '/';
		}
	int rc = mkdir(p, 0777) == 0 || errno == EEXIST ? 0 : -1;
	free(p);
	return rc;
}

static bool compare_images(const char *a_path, const char *b_path, double level, Figures *f, float **a_out,
                           float **b_out, char *err, size_t errlen)
{
	int aw, ah, an, bw, bh, bn;
	float *a = img_read(a_path, &aw, &ah, &an, err, errlen);
	if (!a)
		return false;
	float *b = img_read(b_path, &bw, &bh, &bn, err, errlen);
	if (!b) {
		free(a);
		return false;
	}
	if (aw != bw || ah != bh || an != bn) {
		snprintf(err, errlen, "POV-Ray's image is %dx%d with %d channels, snell's %dx%d with %d",
		         aw, ah, an, bw, bh, bn);
		free(a);
		free(b);
		return false;
	}
	double sum = 0, maxd = 0;
	long noff = 0;
	size_t npix = (size_t)aw * ah;
	for (size_t i = 0; i < npix; i++) {
		bool off = false;
		for (int c = 0; c < an; c++) {
			double d = fabs((double)a[i * an + c] - b[i * an + c]);
			sum += d * d;
			if (d > maxd)
				maxd = d;
			if (d > level)
				off = true;
		}
		noff += off;
	}
	double mse = sum / (double)(npix * an);
	f->psnr = mse > 0 ? 10 * log10(1.0 / mse) : INFINITY;
	f->noff = noff;
	f->off = (double)noff / (double)npix;
	f->maxdiff = maxd;
	f->w = aw;
	f->h = ah;
	f->nch = an;
	*a_out = a;
	*b_out = b;
	return true;
}

static double srgb_encode(double v)
{
	if (!(v > 0))
		return 0;
	return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
}

/* An 8-bit RGB picture a browser shows correctly: linear images are
 * encoded to sRGB, already-encoded (--png8) ones are copied. */
static int write_display(const char *path, const float *pix, int w, int h, int nch,
                         bool linear, char *err, size_t errlen)
{
	size_t n = (size_t)w * h;
	float *rgb = xmalloc(n * 3 * sizeof *rgb);
	for (size_t i = 0; i < n; i++)
		for (int c = 0; c < 3; c++) {
			double v = pix[i * nch + (c < nch ? c : 0)];
			rgb[i * 3 + c] = (float)(linear ? srgb_encode(v) : v);
		}
	int rc = img_write(path, IMG_PNG, 8, w, h, 3, rgb, err, errlen);
	free(rgb);
	return rc;
}

static int write_difference(const char *path, const float *a, const float *b, int w, int h,
                            int nch, double amplify, char *err, size_t errlen)
{
	size_t n = (size_t)w * h;
	float *d = xmalloc(n * 3 * sizeof *d);
	for (size_t i = 0; i < n; i++)
		for (int c = 0; c < 3; c++) {
			int k = c < nch ? c : 0;
			d[i * 3 + c] = (float)(fabs((double)a[i * nch + k] - b[i * nch + k]) * amplify);
		}
	int rc = img_write(path, IMG_PNG, 8, w, h, 3, d, err, errlen);
	free(d);
	return rc;
}

static void html_escape(FILE *f, const char *s)
{
	for (; *s; s++)
		switch (*s) {
		case '<': fputs("&lt;", f); break;
		case '>': fputs("&gt;", f); break;
		case '&': fputs("&amp;", f); break;
		case '"': fputs("&quot;", f); break;
		default: fputc(*s, f);
		}
}

/* A name usable as a file name and an HTML anchor. */
static char *entry_name(const Config *c)
{
	const char *src = c->name;
	char *base = NULL;
	if (!src) {
		const char *slash = strrchr(c->scene, '/');
		base = xstrdup(slash ? slash + 1 : c->scene);
		if (ends_with_ci(base, ".pov"))
			base[strlen(base) - 4] = '\0';
		src = base;
	}
	char *name = xstrdup(*src ? src : "scene");
	for (char *p = name; *p; p++)
		if (!isalnum((unsigned char)*p) && *p != '-' && *p != '_' && *p != '.')
			*p = '_';
	if (name[0] == '.')
		name[0] = '_';
	free(base);
	return name;
}

static const char *status_word(int status)
{
	return status == EXIT_PASS ? "pass" : status == EXIT_POVRAY ? "povray-failed" : "miss";
}

static int by_name(const void *x, const void *y)
{
	return strcmp(*(char *const *)x, *(char *const *)y);
}

/* index.html = a header, every fragment in name order, a footer. Rebuilt
 * whole by each run while it holds the report's lock. */
static void rebuild_index(const char *dir)
{
	DIR *d = opendir(dir);
	if (!d)
		return;
	char **names = NULL;
	int n = 0, cap = 0;
	struct dirent *e;
	while ((e = readdir(d)) != NULL) {
		if (!ends_with_ci(e->d_name, ".frag"))
			continue;
		if (n == cap) {
			cap = cap ? cap * 2 : 64;
			char **nn = realloc(names, (size_t)cap * sizeof *names);
			if (!nn)
				die(EXIT_MISS, "out of memory");
			names = nn;
		}
		names[n++] = xstrdup(e->d_name);
	}
	closedir(d);
	qsort(names, (size_t)n, sizeof *names, by_name);

	int counts[3] = {0, 0, 0};
	char **bodies = xmalloc((size_t)(n ? n : 1) * sizeof *bodies);
	for (int i = 0; i < n; i++) {
		char *p = xasprintf("%s/%s", dir, names[i]);
		size_t len;
		bodies[i] = read_file(p, &len);
		free(p);
		if (!bodies[i])
			continue;
		counts[strstr(bodies[i], "status=pass ") ? 0 :
		       strstr(bodies[i], "status=povray-failed ") ? 2 : 1]++;
	}

	char *tmp = xasprintf("%s/.index.html.tmp%ld", dir, (long)getpid());
	char *final = xasprintf("%s/index.html", dir);
	FILE *f = fopen(tmp, "w");
	if (f) {
		fprintf(f,
"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>snell vs POV-Ray</title>\n"
"<style>\nbody{font-family:sans-serif;margin:1em}table{border-collapse:collapse}\n"
"td,th{border:1px solid #ccc;padding:4px;vertical-align:top}\n"
"img{image-rendering:pixelated;width:320px}\ntr.pass td.st{background:#cfc}\n"
"tr.miss td.st{background:#fcc}\ntr.povray-failed td.st{background:#fec}\n"
".sw{font-family:monospace;font-size:smaller}\n</style></head><body>\n"
"<h1>snell vs POV-Ray</h1>\n<p>%d scenes: %d pass, %d miss, %d POV-Ray failed. "
"Bar: PSNR &ge; 40 dB and &le; 0.5%% of pixels off by more than 0.02 (unless a scene "
"says otherwise). Difference images are |POV-Ray &minus; snell| amplified.</p>\n"
"<table>\n<tr><th>scene</th><th>result</th><th>POV-Ray</th><th>snell</th>"
"<th>difference</th></tr>\n",
		        n, counts[0], counts[1], counts[2]);
		for (int i = 0; i < n; i++)
			if (bodies[i])
				fputs(bodies[i], f);
		fputs("</table>\n</body></html>\n", f);
		if (fclose(f) == 0)
			rename(tmp, final);
		else
			unlink(tmp);
	}
	for (int i = 0; i < n; i++) {
		free(bodies[i]);
		free(names[i]);
	}
	free(bodies);
	free(names);
	free(tmp);
	free(final);
}

typedef struct {
	int status;
	bool have_figures;
	Figures fig;
	const char *message;           /* failure text, or NULL */
	double t_pov, t_snell;         /* seconds, t_pov < 0 = from the cache */
	bool images[3];                /* povray.png, snell.png, diff.png written */
} Outcome;

static void write_report(const Config *c, const char *name, const Outcome *o)
{
	if (make_dirs(c->report_dir) != 0) {
		fprintf(stderr, "%s: cannot create report folder '%s': %s\n", prog, c->report_dir,
		        strerror(errno));
		return;
	}
	char *lockname = xasprintf("%s/.lock", c->report_dir);
	int lock = open(lockname, O_RDWR | O_CREAT, 0644);
	if (lock >= 0)
		flock(lock, LOCK_EX);

	char *frag = xasprintf("%s/%s.frag", c->report_dir, name);
	char *tmp = xasprintf("%s.tmp%ld", frag, (long)getpid());
	FILE *f = fopen(tmp, "w");
	if (f) {
		const char *st = status_word(o->status);
		fprintf(f, "<!-- status=%s -->\n<tr class=\"%s\" id=\"", st, st);
		html_escape(f, name);
		fputs("\"><td><b>", f);
		html_escape(f, name);
		fputs("</b><br><span class=\"sw\">", f);
		html_escape(f, c->scene);
		for (int i = 0; i < c->npass; i++)
			if (c->pass[i] != c->scene && !(is_switch(c->pass[i], 'I') &&
			                                 c->pass[i] + 2 == c->scene)) {
				fputc(' ', f);
				html_escape(f, c->pass[i]);
			}
		fprintf(f, "%s</span></td>\n<td class=\"st\"><b>%s</b>", c->png8 ? " (8-bit)" : "", st);
		if (o->have_figures) {
			if (isinf(o->fig.psnr))
				fputs("<br>PSNR &infin; (identical)", f);
			else
				fprintf(f, "<br>PSNR %.2f dB", o->fig.psnr);
			fprintf(f, "<br>%.3f%% off (%ld px)<br>max diff %.4f<br>%dx%d",
			        100 * o->fig.off, o->fig.noff, o->fig.maxdiff, o->fig.w, o->fig.h);
		}
		if (o->message) {
			fputs("<br>", f);
			html_escape(f, o->message);
		}
		if (o->t_pov >= 0)
			fprintf(f, "<br>POV-Ray %.2fs", o->t_pov);
		else
			fputs("<br>POV-Ray cached", f);
		if (o->t_snell >= 0)
			fprintf(f, ", snell %.2fs", o->t_snell);
		fputs("</td>\n", f);
		static const char *files[3] = {"povray", "snell", "diff"};
		for (int i = 0; i < 3; i++) {
			if (o->images[i]) {
				fputs("<td><img src=\"", f);
				html_escape(f, name);
				fprintf(f, "/%s.png\" alt=\"%s\"></td>", files[i], files[i]);
			} else {
				fputs("<td></td>", f);
			}
		}
		fputs("</tr>\n", f);
		if (fclose(f) == 0)
			rename(tmp, frag);
		else
			unlink(tmp);
	}
	rebuild_index(c->report_dir);
	if (lock >= 0) {
		flock(lock, LOCK_UN);
		close(lock);
	}
	free(tmp);
	free(frag);
	free(lockname);
}

/* An animation's frame is written under a numbered name (povray07.png
 * for povray.png): move the one frame file of `stem` in the work folder
 * to `want`. Nothing to do for a still. */
static void take_frame_file(const Config *c, const char *workdir, const char *stem,
                            const char *want)
{
	if (!c->frame || access(want, R_OK) == 0)
		return;
	DIR *d = opendir(workdir);
	if (!d)
		return;
	size_t n = strlen(stem);
	struct dirent *e;
	while ((e = readdir(d))) {
		const char *s = e->d_name;
		if (strncmp(s, stem, n) != 0 || !isdigit((unsigned char)s[n]))
			continue;
		char *end;
		long f = strtol(s + n, &end, 10);
		if (f == c->frame - 1 && strcmp(end, ".png") == 0) {
			char *from = xasprintf("%s/%s", workdir, s);
			rename(from, want);
			free(from);
			break;
		}
	}
	closedir(d);
}

int main(int argc, char **argv)
{
	Config c = {0};
	parse_args(&c, argc, argv);
	char *snell = find_snell(&c);
	char *name = entry_name(&c);

	const char *tmpdir = getenv("TMPDIR");
	char *workdir = xasprintf("%s/snell-compare.XXXXXX", tmpdir && *tmpdir ? tmpdir : "/tmp");
	if (!mkdtemp(workdir))
		die(EXIT_MISS, "cannot create a work folder: %s", strerror(errno));

	/* Defaults first, the user's switches next (later wins), then what the
	 * comparison needs. */
	const char *defaults[] = {"+W160", "+H120", "-D", "+WT1", "-A", "-J"};
	const char *format_linear[] = {"+FN16", "File_Gamma=1.0"};
	const char *format_png8[] = {"+FN8"};
	int ndef = 6, nfmt = c.png8 ? 1 : 2;
	const char **fmt = c.png8 ? format_png8 : format_linear;
	int nargs = ndef + c.npass + 1 + nfmt + 2;
	char **args = xmalloc((size_t)(nargs + 3) * sizeof *args);
	int k = 0;
	for (int i = 0; i < ndef; i++)
		args[k++] = (char *)defaults[i];
	for (int i = 0; i < c.npass; i++)
		args[k++] = c.pass[i];
	if (c.frame) {
		args[k++] = xasprintf("+SF%d", c.frame - 1);
		args[k++] = xasprintf("+EF%d", c.frame - 1);
	}
	args[k++] = "-D";
	for (int i = 0; i < nfmt; i++)
		args[k++] = (char *)fmt[i];

	char *pov_png = xasprintf("%s/povray.png", workdir);
	char *snell_png = xasprintf("%s/snell.png", workdir);
	char *pov_log = xasprintf("%s/povray.log", workdir);
	char *snell_log = xasprintf("%s/snell.log", workdir);
	Outcome out = {.status = EXIT_MISS, .t_pov = -1, .t_snell = -1};
	char msg[1024] = "";
	const char *why = NULL;

	/* POV-Ray, or its cached picture */
	char *cached = NULL;
	if (c.cache_dir) {
		if (make_dirs(c.cache_dir) != 0)
			die(EXIT_MISS, "cannot create cache folder '%s': %s", c.cache_dir, strerror(errno));
		char *key = cache_key(&c, args, k, workdir);
		cached = xasprintf("%s/%s.png", c.cache_dir, key);
		free(key);
	}
	bool have_pov = false;
	if (cached && access(cached, R_OK) == 0 && copy_file(cached, pov_png) == 0) {
		have_pov = true;
	} else {
		char **argv_pov = xmalloc((size_t)(k + 3) * sizeof *argv_pov);
		argv_pov[0] = (char *)c.povray;
		memcpy(argv_pov + 1, args, (size_t)k * sizeof *args);
		argv_pov[k + 1] = xasprintf("+O%s", pov_png);
		argv_pov[k + 2] = NULL;
		double t0 = now_s();
		int rc = run(argv_pov, pov_log, c.timeout, &why);
		/* POV-Ray 3.7 gives up when its worker threads are slow to start,
		 * which a loaded machine can cause; that says nothing about the
		 * scene, so try again (twice at most) rather than fail the test. */
		for (int retry = 0; rc != 0 && retry < 2 && log_has(pov_log, POV_STARTUP_TIMEOUT); retry++) {
			fprintf(stderr, "%s: POV-Ray timed out starting its threads; running it again\n", prog);
			t0 = now_s();
			rc = run(argv_pov, pov_log, c.timeout, &why);
		}
		out.t_pov = now_s() - t0;
		take_frame_file(&c, workdir, "povray", pov_png);
		free(argv_pov[k + 1]);
		free(argv_pov);
		if (rc != 0 || access(pov_png, R_OK) != 0) {
			snprintf(msg, sizeof msg, "POV-Ray failed on %s (%s)", c.scene,
			         rc < 0 ? why : rc == 127 ? "could not run povray" : "see its messages");
			fprintf(stderr, "%s: %s:\n", prog, msg);
			print_tail(pov_log, 12);
			out.status = EXIT_POVRAY;
			out.message = msg;
		} else {
			have_pov = true;
			if (cached && copy_file(pov_png, cached) != 0)
				fprintf(stderr, "%s: warning: cannot store POV-Ray's image in '%s'\n", prog,
				        cached);
		}
	}

	/* snell */
	bool have_snell = false;
	if (have_pov) {
		char **argv_snell = xmalloc((size_t)(k + 3) * sizeof *argv_snell);
		argv_snell[0] = (char *)snell;
		memcpy(argv_snell + 1, args, (size_t)k * sizeof *args);
		argv_snell[k + 1] = xasprintf("+O%s", snell_png);
		argv_snell[k + 2] = NULL;
		double t0 = now_s();
		int rc = run(argv_snell, snell_log, c.timeout, &why);
		out.t_snell = now_s() - t0;
		take_frame_file(&c, workdir, "snell", snell_png);
		free(argv_snell[k + 1]);
		free(argv_snell);
		if (rc != 0 || access(snell_png, R_OK) != 0) {
			snprintf(msg, sizeof msg, "snell failed on %s (%s)", c.scene,
			         rc < 0 ? why : rc == 127 ? "could not run snell" : "see its messages");
			fprintf(stderr, "%s: %s:\n", prog, msg);
			print_tail(snell_log, 12);
			out.message = msg;
		} else {
			have_snell = true;
		}
	}

	float *a = NULL, *b = NULL;
	char err[512];
	if (have_pov && have_snell) {
		if (!compare_images(pov_png, snell_png, c.off_level, &out.fig, &a, &b, err, sizeof err)) {
			snprintf(msg, sizeof msg, "cannot compare: %s", err);
			fprintf(stderr, "%s: %s\n", prog, msg);
			out.message = msg;
		} else {
			out.have_figures = true;
			bool pass = out.fig.psnr >= c.min_psnr && out.fig.off <= c.max_off;
			out.status = pass ? EXIT_PASS : EXIT_MISS;
			if (!pass || !c.quiet) {
				char ps[32];
				if (isinf(out.fig.psnr))
					snprintf(ps, sizeof ps, "inf");
				else
					snprintf(ps, sizeof ps, "%.2f", out.fig.psnr);
				printf("%s: PSNR %s dB, %.3f%% of pixels off by > %g (%ld), "
				       "max diff %.4f: %s\n",
				       c.scene, ps, 100 * out.fig.off, c.off_level, out.fig.noff, out.fig.maxdiff,
				       pass ? "pass" : "MISS");
			}
		}
	}

	if (c.report_dir) {
		char *entry = xasprintf("%s/%s", c.report_dir, name);
		if (make_dirs(entry) == 0) {
			const char *files[3] = {"povray", "snell", "diff"};
			char *paths[3];
			for (int i = 0; i < 3; i++)
				paths[i] = xasprintf("%s/%s.png", entry, files[i]);
			/* stale images from an earlier run must not be shown */
			for (int i = 0; i < 3; i++)
				unlink(paths[i]);
			int w, h, n;
			float *pa = a, *pb = b;
			if (!pa && have_pov)
				pa = img_read(pov_png, &w, &h, &n, err, sizeof err);
			else
				w = out.fig.w, h = out.fig.h, n = out.fig.nch;
			if (pa && write_display(paths[0], pa, w, h, n, !c.png8, err, sizeof err) == 0)
				out.images[0] = true;
			if (pb && write_display(paths[1], pb, w, h, n, !c.png8, err, sizeof err) == 0)
				out.images[1] = true;
			if (a && b && write_difference(paths[2], a, b, w, h, n, c.amplify, err,
			                               sizeof err) == 0)
				out.images[2] = true;
			if (pa != a)
				free(pa);
			for (int i = 0; i < 3; i++)
				free(paths[i]);
		}
		free(entry);
		write_report(&c, name, &out);
	}
	free(a);
	free(b);

	if (c.keep) {
		fprintf(stderr, "%s: images and logs kept in %s\n", prog, workdir);
	} else {
		const char *files[] = {pov_png, snell_png, pov_log, snell_log};
		for (int i = 0; i < 4; i++)
			unlink(files[i]);
		char *v = xasprintf("%s/povray-version.txt", workdir);
		unlink(v);
		free(v);
		rmdir(workdir);
	}
	free(cached);
	free(pov_png);
	free(snell_png);
	free(pov_log);
	free(snell_log);
	free(args);
	free(workdir);
	free(name);
	free(snell);
	free(c.pass);
	return out.status;
}
