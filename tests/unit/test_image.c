/* test_image.c: image files come back as they were written, with the
 * precision, rounding and tags promised in image.h, and a failed write
 * never damages the file it was meant to replace.
 *
 * Files go to a scratch folder per run. The checks read the files back
 * both through img_read and, where it matters, as raw bytes (PNG bit depth
 * and chunks, the PPM header), so a reader and writer that agree on a
 * wrong format cannot pass together. The EXR is also handed to oiiotool,
 * an independent reader.
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <math.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cmocka.h>

#include "io/image.h"

static char scratch[64];
static char err[512];

static int make_scratch(void **state)
{
	(void)state;
	strcpy(scratch, "/tmp/test_image.XXXXXX");
	return mkdtemp(scratch) ? 0 : -1;
}

static int remove_scratch(void **state)
{
	(void)state;
	char cmd[128];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", scratch);
	return system(cmd) == 0 ? 0 : -1;
}

static char *path_in(const char *name)
{
	static char buf[4][256];
	static int k;
	k = (k + 1) % 4;
	snprintf(buf[k], sizeof buf[k], "%s/%s", scratch, name);
	return buf[k];
}

static unsigned char *slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	fseek(f, 0, SEEK_SET);
	unsigned char *buf = malloc((size_t)n + 1);
	assert_non_null(buf);
	assert_int_equal(fread(buf, 1, (size_t)n, f), (size_t)n);
	fclose(f);
	*len = (size_t)n;
	return buf;
}

/* A w*h image whose samples are k/max for a different k in every sample,
 * so that any loss of precision or channel mix-up shows. */
static float *ramp(int w, int h, int nch, unsigned max)
{
	float *p = malloc((size_t)w * h * nch * sizeof *p);
	assert_non_null(p);
	for (int i = 0; i < w * h * nch; i++)
		p[i] = (float)((double)((i * 2654435761u) % (max + 1)) / max);
	return p;
}

static float *read_back(const char *path, int w, int h, int nch)
{
	int rw, rh, rn;
	float *r = img_read(path, &rw, &rh, &rn, err, sizeof err);
	if (!r)
		fail_msg("img_read(%s): %s", path, err);
	assert_int_equal(rw, w);
	assert_int_equal(rh, h);
	assert_int_equal(rn, nch);
	return r;
}

static void round_trip_exact(ImgType type, const char *name, int bits, int nch)
{
	const int w = 37, h = 11;
	unsigned max = bits == 16 ? 65535u : 255u;
	float *p = ramp(w, h, nch, max);
	if (img_write(path_in(name), type, bits, w, h, nch, p, err, sizeof err) != 0)
		fail_msg("img_write(%s): %s", name, err);
	float *r = read_back(path_in(name), w, h, nch);
	for (int i = 0; i < w * h * nch; i++)
		if (lround(r[i] * (double)max) != lround(p[i] * (double)max))
			fail_msg("%s sample %d: wrote %u/%u, read %g/%u", name, i,
			         (unsigned)lround(p[i] * (double)max), max, r[i] * max, max);
	free(p);
	free(r);
}

static void test_png_round_trips(void **state)
{
	(void)state;
	round_trip_exact(IMG_PNG, "a8.png", 8, 3);
	round_trip_exact(IMG_PNG, "a16.png", 16, 3);
	round_trip_exact(IMG_PNG, "alpha8.png", 8, 4);
	round_trip_exact(IMG_PNG, "alpha16.png", 16, 4);
	/* grey, and grey with alpha (+FNg) */
	round_trip_exact(IMG_PNG, "grey8.png", 8, 1);
	round_trip_exact(IMG_PNG, "grey16.png", 16, 1);
	round_trip_exact(IMG_PNG, "greya8.png", 8, 2);
	round_trip_exact(IMG_PNG, "greya16.png", 16, 2);
}

static void test_ppm_tga_round_trips(void **state)
{
	(void)state;
	round_trip_exact(IMG_PPM, "a8.ppm", 8, 3);
	round_trip_exact(IMG_PPM, "a16.ppm", 16, 3);
	round_trip_exact(IMG_TGA, "a.tga", 8, 3);
	round_trip_exact(IMG_TGA, "alpha.tga", 8, 4);
}

/* 16 bits must really be 16: the PNG header says so, and two values 1/65535
 * apart (the same at 8 bits) stay apart. */
static void test_sixteen_bits_are_sixteen(void **state)
{
	(void)state;
	/* (k + 0.2)/65535: k after rounding, whatever float does to the sum */
	float p[6] = {32768.2f / 65535, 32769.2f / 65535, 0.25f, 1.2f / 65535, 0.0f, 1.0f};
	assert_int_equal(img_write(path_in("s16.png"), IMG_PNG, 16, 2, 1, 3, p, err, sizeof err), 0);
	size_t len;
	unsigned char *b = slurp(path_in("s16.png"), &len);
	assert_non_null(b);
	assert_true(len > 26);
	assert_memory_equal(b + 12, "IHDR", 4);
	assert_int_equal(b[24], 16);      /* bit depth */
	assert_int_equal(b[25], 2);       /* colour type RGB */
	free(b);
	float *r = read_back(path_in("s16.png"), 2, 1, 3);
	assert_int_equal(lround(r[0] * 65535), 32768);
	assert_int_equal(lround(r[1] * 65535), 32769);
	assert_int_equal(lround(r[3] * 65535), 1);
	free(r);

	assert_int_equal(img_write(path_in("s8.png"), IMG_PNG, 8, 2, 1, 3, p, err, sizeof err), 0);
	b = slurp(path_in("s8.png"), &len);
	assert_int_equal(b[24], 8);
	free(b);

	assert_int_equal(img_write(path_in("s16.ppm"), IMG_PPM, 16, 2, 1, 3, p, err, sizeof err), 0);
	b = slurp(path_in("s16.ppm"), &len);
	assert_non_null(memmem(b, len, "65535", 5));
	/* samples are big-endian: the last one (1.0) is ff ff, the one before it 0 */
	assert_int_equal(b[len - 1], 0xff);
	assert_int_equal(b[len - 2], 0xff);
	assert_int_equal(b[len - 3], 0x00);
	free(b);
	r = read_back(path_in("s16.ppm"), 2, 1, 3);
	assert_int_equal(lround(r[1] * 65535), 32769);
	free(r);
}

/* q = floor(clamp(v,0,1)*max + 0.5), with NaN as 0 */
static void test_quantisation_rule(void **state)
{
	(void)state;
	/* values a little either side of the .5 boundaries (a float cannot sit
	 * exactly on most of them); 187.516 is pov-semantics' example */
	float p[12] = {0.5f, -1.0f, 2.0f, 187.516f / 255, 186.49f / 255, 1e-9f,
	               NAN, 0.999f, 0.0019f, 0.002f, 254.51f / 255, 254.49f / 255};
	static const int want8[12] = {128, 0, 255, 188, 186, 0, 0, 255, 0, 1, 255, 254};
	assert_int_equal(img_write(path_in("q.png"), IMG_PNG, 8, 4, 1, 3, p, err, sizeof err), 0);
	float *r = read_back(path_in("q.png"), 4, 1, 3);
	for (int i = 0; i < 12; i++)
		if (lround(r[i] * 255) != want8[i])
			fail_msg("sample %d (%g): got %ld, want %d", i, p[i], lround(r[i] * 255), want8[i]);
	free(r);
	/* 0.5 at 16 bits is 32768 (32767.5 rounds up) */
	assert_int_equal(img_write(path_in("q16.png"), IMG_PNG, 16, 4, 1, 3, p, err, sizeof err), 0);
	r = read_back(path_in("q16.png"), 4, 1, 3);
	assert_int_equal(lround(r[0] * 65535), 32768);
	assert_int_equal(lround(r[1] * 65535), 0);
	assert_int_equal(lround(r[2] * 65535), 65535);
	free(r);
}

/* PNG alpha is stored un-premultiplied and read back as stored. */
static void test_alpha_not_premultiplied(void **state)
{
	(void)state;
	float p[8] = {0.8f, 0.6f, 0.4f, 0.5f, 1.0f, 1.0f, 1.0f, 0.0f};
	assert_int_equal(img_write(path_in("al.png"), IMG_PNG, 8, 2, 1, 4, p, err, sizeof err), 0);
	float *r = read_back(path_in("al.png"), 2, 1, 4);
	assert_int_equal(lround(r[0] * 255), 204);
	assert_int_equal(lround(r[1] * 255), 153);
	assert_int_equal(lround(r[3] * 255), 128);
	assert_int_equal(lround(r[4] * 255), 255);   /* colour kept under alpha 0 */
	assert_int_equal(lround(r[7] * 255), 0);
	free(r);
}

static bool has_chunk(const unsigned char *b, size_t len, const char *type,
                      const unsigned char **data)
{
	for (size_t i = 8; i + 8 <= len;) {
		uint32_t n = (uint32_t)b[i] << 24 | b[i + 1] << 16 | b[i + 2] << 8 | b[i + 3];
		if (memcmp(b + i + 4, type, 4) == 0) {
			*data = b + i + 8;
			return true;
		}
		i += 12 + n;
	}
	return false;
}

/* Like POV-Ray's: sRGB output carries sRGB and gAMA 1/2.2 chunks, a power
 * curve only gAMA (1.0 = 100000). */
static void test_png_gamma_tags(void **state)
{
	(void)state;
	float p[3] = {0.5f, 0.5f, 0.5f};
	const unsigned char *d;
	size_t len;
	assert_int_equal(img_write(path_in("g.png"), IMG_PNG, 8, 1, 1, 3, p, err, sizeof err), 0);
	unsigned char *b = slurp(path_in("g.png"), &len);
	assert_true(has_chunk(b, len, "sRGB", &d));
	assert_true(has_chunk(b, len, "gAMA", &d));
	assert_int_equal(d[0] << 24 | d[1] << 16 | d[2] << 8 | d[3], 45455);
	free(b);
	assert_int_equal(img_write_gamma(path_in("g1.png"), IMG_PNG, 16, 1, 1, 3, p, 1.0, err,
	                                 sizeof err), 0);
	b = slurp(path_in("g1.png"), &len);
	assert_false(has_chunk(b, len, "sRGB", &d));
	assert_true(has_chunk(b, len, "gAMA", &d));
	assert_int_equal(d[0] << 24 | d[1] << 16 | d[2] << 8 | d[3], 100000);
	free(b);
	assert_int_equal(img_write_gamma(path_in("g22.png"), IMG_PNG, 8, 1, 1, 3, p, 2.2, err,
	                                 sizeof err), 0);
	b = slurp(path_in("g22.png"), &len);
	assert_false(has_chunk(b, len, "sRGB", &d));
	assert_true(has_chunk(b, len, "gAMA", &d));
	assert_int_equal(d[0] << 24 | d[1] << 16 | d[2] << 8 | d[3], 45455);
	free(b);
}

/* EXR keeps full floats (not half), out-of-range values included, through
 * its compression, and oiiotool reads it. HDR is RGBE (8-bit mantissas), without alpha. */
static void test_float_formats(void **state)
{
	(void)state;
	const int w = 5, h = 3;
	float p[5 * 3 * 4];
	for (int i = 0; i < w * h * 4; i++)
		p[i] = (float)(0.1234567 * (i + 1) - 0.5);
	p[7] = 3.5f;
	assert_int_equal(img_write(path_in("f.exr"), IMG_EXR, 0, w, h, 4, p, err, sizeof err), 0);
	float *r = read_back(path_in("f.exr"), w, h, 4);
	for (int i = 0; i < w * h * 4; i++)
		assert_float_equal(r[i], p[i], 0);
	free(r);

	/* several compressed blocks, the last one short, smooth and noisy data */
	const int bw = 97, bh = 41;
	float *big = ramp(bw, bh, 3, 65535);
	for (int i = 0; i < bw * bh * 3 / 2; i++)
		big[i] = (float)(i % bw) * 0.01f + 2.0f;
	assert_int_equal(img_write(path_in("big.exr"), IMG_EXR, 0, bw, bh, 3, big, err, sizeof err),
	                 0);
	r = read_back(path_in("big.exr"), bw, bh, 3);
	for (int i = 0; i < bw * bh * 3; i++)
		if (r[i] != big[i])
			fail_msg("EXR sample %d: wrote %.9g, read %.9g", i, big[i], r[i]);
	free(r);
	free(big);

	char cmd[400];
	snprintf(cmd, sizeof cmd, "oiiotool '%s' --printstats > '%s' 2>&1", path_in("f.exr"),
	         path_in("stats.txt"));
	if (system(cmd) != 0)
		fail_msg("oiiotool --printstats could not read the EXR");
	size_t len;
	unsigned char *text = slurp(path_in("stats.txt"), &len);
	assert_non_null(memmem(text, len, "float", 5));
	assert_non_null(memmem(text, len, "Stats Max", 9));
	free(text);

	float q[5 * 3 * 3];
	for (int i = 0; i < w * h * 3; i++)
		q[i] = (float)(0.05 + 0.3 * i);
	assert_int_equal(img_write(path_in("f.hdr"), IMG_HDR, 0, w, h, 3, q, err, sizeof err), 0);
	r = read_back(path_in("f.hdr"), w, h, 3);
	/* RGBE shares one exponent per pixel: the error is relative to the
	 * pixel's largest channel */
	for (int i = 0; i < w * h * 3; i++) {
		const float *px = q + i / 3 * 3;
		float big = fmaxf(px[0], fmaxf(px[1], px[2]));
		if (fabsf(r[i] - q[i]) > big / 128)
			fail_msg("HDR sample %d: wrote %g, read %g", i, q[i], r[i]);
	}
	free(r);
	/* RGBA to HDR: alpha is dropped */
	assert_int_equal(img_write(path_in("a.hdr"), IMG_HDR, 0, w, h, 4, p, err, sizeof err), 0);
	r = read_back(path_in("a.hdr"), w, h, 3);
	free(r);
}

static int count_temp_files(void)
{
	DIR *d = opendir(scratch);
	assert_non_null(d);
	int n = 0;
	struct dirent *e;
	while ((e = readdir(d)) != NULL)
		if (strstr(e->d_name, ".tmp"))
			n++;
	closedir(d);
	return n;
}

/* A write that fails (here because the file size limit is hit half way,
 * which works even for root) leaves the old file exactly as it was and
 * no temporary file behind. */
static void test_failed_write_keeps_old_file(void **state)
{
	(void)state;
	float small[3] = {0.1f, 0.2f, 0.3f};
	const char *target = path_in("keep.png");
	assert_int_equal(img_write(target, IMG_PNG, 8, 1, 1, 3, small, err, sizeof err), 0);
	size_t len0, len1;
	unsigned char *before = slurp(target, &len0);

	const int w = 400, h = 300;
	float *noise = ramp(w, h, 3, 65535);
	struct rlimit old, lim;
	getrlimit(RLIMIT_FSIZE, &old);
	lim = old;
	lim.rlim_cur = 4096;
	void (*prev)(int) = signal(SIGXFSZ, SIG_IGN);
	assert_int_equal(setrlimit(RLIMIT_FSIZE, &lim), 0);
	int rc = img_write(target, IMG_PNG, 16, w, h, 3, noise, err, sizeof err);
	setrlimit(RLIMIT_FSIZE, &old);
	signal(SIGXFSZ, prev);
	assert_int_equal(rc, -1);
	assert_non_null(strstr(err, "keep.png"));

	unsigned char *after = slurp(target, &len1);
	assert_int_equal(len0, len1);
	assert_memory_equal(before, after, len0);
	assert_int_equal(count_temp_files(), 0);
	free(after);

	/* the same through each format */
	static const ImgType types[] = {IMG_PPM, IMG_TGA, IMG_EXR, IMG_HDR};
	for (size_t t = 0; t < sizeof types / sizeof types[0]; t++) {
		setrlimit(RLIMIT_FSIZE, &lim);
		signal(SIGXFSZ, SIG_IGN);
		rc = img_write(target, types[t], 8, w, h, 3, noise, err, sizeof err);
		setrlimit(RLIMIT_FSIZE, &old);
		signal(SIGXFSZ, prev);
		if (rc != -1)
			fail_msg("type %d: a write beyond the size limit succeeded", (int)types[t]);
		after = slurp(target, &len1);
		assert_int_equal(len0, len1);
		assert_memory_equal(before, after, len0);
		free(after);
		assert_int_equal(count_temp_files(), 0);
	}
	free(noise);

	/* a folder that does not exist */
	assert_int_equal(img_write(path_in("no/such/dir/x.png"), IMG_PNG, 8, 1, 1, 3, small, err,
	                           sizeof err), -1);
	assert_non_null(strstr(err, "x.png"));

	/* a read-only folder (root may write anyway, so only checked for others) */
	if (geteuid() != 0) {
		const char *ro = path_in("ro");
		assert_int_equal(mkdir(ro, 0755), 0);
		char inner[300];
		snprintf(inner, sizeof inner, "%s/old.png", ro);
		assert_int_equal(img_write(inner, IMG_PNG, 8, 1, 1, 3, small, err, sizeof err), 0);
		unsigned char *b0 = slurp(inner, &len0);
		chmod(ro, 0555);
		float other[3] = {0.9f, 0.9f, 0.9f};
		assert_int_equal(img_write(inner, IMG_PNG, 8, 1, 1, 3, other, err, sizeof err), -1);
		chmod(ro, 0755);
		unsigned char *b1 = slurp(inner, &len1);
		assert_int_equal(len0, len1);
		assert_memory_equal(b0, b1, len0);
		free(b0);
		free(b1);
	}
	free(before);

	/* bad parameters are refused before anything is created */
	assert_int_equal(img_write(path_in("bad.png"), IMG_PNG, 8, 0, 1, 3, small, err, sizeof err),
	                 -1);
	assert_int_equal(img_write(path_in("bad.png"), IMG_PNG, 8, 1, 1, 5, small, err, sizeof err),
	                 -1);
	assert_int_equal(img_write(path_in("bad.png"), IMG_PNG, 8, 1, 1, 0, small, err, sizeof err),
	                 -1);
	/* grey is PNG's alone */
	assert_int_equal(img_write(path_in("bad.tga"), IMG_TGA, 8, 1, 1, 1, small, err, sizeof err),
	                 -1);
	assert_int_equal(access(path_in("bad.tga"), F_OK), -1);
	assert_int_equal(access(path_in("bad.png"), F_OK), -1);
}

/* A successful write replaces the old file and gives it ordinary
 * permissions (not the 0600 of a temporary file). */
static void test_replace_and_mode(void **state)
{
	(void)state;
	float a[3] = {0.1f, 0.2f, 0.3f}, b[3] = {0.71f, 0.8f, 0.9f};
	const char *target = path_in("replace.png");
	assert_int_equal(img_write(target, IMG_PNG, 8, 1, 1, 3, a, err, sizeof err), 0);
	assert_int_equal(img_write(target, IMG_PNG, 8, 1, 1, 3, b, err, sizeof err), 0);
	float *r = read_back(target, 1, 1, 3);
	assert_int_equal(lround(r[0] * 255), 181);
	free(r);
	struct stat st;
	assert_int_equal(stat(target, &st), 0);
	mode_t um = umask(022);
	umask(um);
	assert_int_equal(st.st_mode & 0777, 0666 & ~um);
	assert_int_equal(count_temp_files(), 0);
}

static void test_names(void **state)
{
	(void)state;
	assert_int_equal(img_type_from_name("a.png"), IMG_PNG);
	assert_int_equal(img_type_from_name("dir/A.PNG"), IMG_PNG);
	assert_int_equal(img_type_from_name("a.ppm"), IMG_PPM);
	assert_int_equal(img_type_from_name("a.tga"), IMG_TGA);
	assert_int_equal(img_type_from_name("a.exr"), IMG_EXR);
	assert_int_equal(img_type_from_name("a.hdr"), IMG_HDR);
	assert_int_equal(img_type_from_name("a"), -1);
	assert_int_equal(img_type_from_name("a.jpg"), -1);
	assert_int_equal(img_type_from_name("x.png/a"), -1);
	assert_string_equal(img_type_extension(IMG_PNG), ".png");
	assert_string_equal(img_type_extension(IMG_PPM), ".ppm");
	assert_string_equal(img_type_extension(IMG_TGA), ".tga");
	assert_string_equal(img_type_extension(IMG_EXR), ".exr");
	assert_string_equal(img_type_extension(IMG_HDR), ".hdr");
	int w, h, n;
	assert_null(img_read(path_in("absent.png"), &w, &h, &n, err, sizeof err));
	assert_non_null(strstr(err, "absent.png"));
}

int main(void)
{
	setenv("SNELL_OIIO_MODULE", TEST_MODULE, 0);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_png_round_trips),
		cmocka_unit_test(test_ppm_tga_round_trips),
		cmocka_unit_test(test_sixteen_bits_are_sixteen),
		cmocka_unit_test(test_quantisation_rule),
		cmocka_unit_test(test_alpha_not_premultiplied),
		cmocka_unit_test(test_png_gamma_tags),
		cmocka_unit_test(test_float_formats),
		cmocka_unit_test(test_failed_write_keeps_old_file),
		cmocka_unit_test(test_replace_and_mode),
		cmocka_unit_test(test_names),
	};
	return cmocka_run_group_tests(tests, make_scratch, remove_scratch);
}
