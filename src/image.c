/* image.c: writing image files (PNG, PPM, TGA, OpenEXR, Radiance HDR).
 *
 * The encoders are small and written here, on zlib alone, rather than
 * through OpenImageIO, because Debian's OpenImageIO pulls in some 260
 * shared libraries (OpenCV, GDAL, FFmpeg, OpenVDB...) whose loading costs
 * about a second before main() even runs; a renderer that must start in
 * milliseconds cannot link it. OpenImageIO stays the reader (image_oiio.cc,
 * used by snell-compare and the tests), which makes it an independent check
 * of every file written here.
 *
 * snell decides every stored value itself: integer formats are quantised
 * with POV-Ray's rule, float formats store the floats as they are. Writes are atomic:
 * the file is assembled in memory, written to a temporary name beside the
 * target and renamed over it only once every byte is on disk, so a failed
 * write never clobbers or truncates an existing picture.
 */
#define _GNU_SOURCE
#include "image.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#ifndef PACKAGE_VERSION
#define PACKAGE_VERSION "?"
#endif

static const char *const extensions[] = {".png", ".ppm", ".tga", ".exr", ".hdr"};
enum { NTYPES = sizeof extensions / sizeof extensions[0] };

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

/* A growing byte buffer; `failed` records an allocation failure once, so
 * the encoders need not check every append. */
typedef struct {
	unsigned char *p;
	size_t n, cap;
	bool failed;
} Buf;

static void put(Buf *b, const void *data, size_t n)
{
	if (b->failed)
		return;
	if (b->n + n > b->cap) {
		size_t cap = b->cap ? b->cap : 4096;
		while (cap < b->n + n)
			cap *= 2;
		unsigned char *p = realloc(b->p, cap);
		if (!p) {
			b->failed = true;
			return;
		}
		b->p = p;
		b->cap = cap;
	}
	memcpy(b->p + b->n, data, n);
	b->n += n;
}

static void put8(Buf *b, unsigned v)
{
	unsigned char c = (unsigned char)v;
	put(b, &c, 1);
}

static void put_be32(Buf *b, uint32_t v)
{
	unsigned char c[4] = {v >> 24, v >> 16, v >> 8, v};
	put(b, c, 4);
}

static void put_le16(Buf *b, unsigned v)
{
	unsigned char c[2] = {v & 0xff, (v >> 8) & 0xff};
	put(b, c, 2);
}

static void put_le32(Buf *b, uint32_t v)
{
	unsigned char c[4] = {v, v >> 8, v >> 16, v >> 24};
	put(b, c, 4);
}

static void put_le64(Buf *b, uint64_t v)
{
	put_le32(b, (uint32_t)v);
	put_le32(b, (uint32_t)(v >> 32));
}

static void put_float(Buf *b, float f)
{
	uint32_t u;
	memcpy(&u, &f, 4);
	put_le32(b, u);
}

static void put_str(Buf *b, const char *s)
{
	put(b, s, strlen(s) + 1);
}

/* The header's rule, q = floor(clamp(v,0,1)*max + 0.5); NaN counts as 0 so
 * a stray bad sample cannot turn into garbage. */
static unsigned quantise(float v, unsigned max)
{
	double x = v;
	if (!(x > 0.0))
		return 0;
	if (x > 1.0)
		x = 1.0;
	return (unsigned)floor(x * max + 0.5);
}

static void png_chunk(Buf *b, const char *type, const unsigned char *data, size_t n)
{
	put_be32(b, (uint32_t)n);
	put(b, type, 4);
	if (n)
		put(b, data, n);
	uLong crc = crc32(0L, (const Bytef *)type, 4);
	if (n)
		crc = crc32(crc, data, (uInt)n);
	put_be32(b, (uint32_t)crc);
}

/* zlib's allocations go through malloc here, so that a test build's
 * injected failures reach them too (alloc_inject.c). */
static voidpf z_alloc(voidpf opaque, uInt n, uInt size)
{
	(void)opaque;
	return calloc(n, size);
}

static void z_free(voidpf opaque, voidpf p)
{
	(void)opaque;
	free(p);
}

/* compress2() with z_alloc: deflate `n` bytes of `src` into `dst`, whose
 * room is *dn (compressBound(n) is enough); *dn gets the size. zlib counts
 * in uInt, so more than 4 GiB goes in and comes out in several pieces.
 * Returns zlib's status. */
static int deflate_all(unsigned char *dst, uLongf *dn, const unsigned char *src, uLong n)
{
	const uInt most = (uInt)-1;
	z_stream zs;
	memset(&zs, 0, sizeof zs);
	zs.zalloc = z_alloc;
	zs.zfree = z_free;
	int rc = deflateInit(&zs, 6);
	if (rc != Z_OK)
		return rc;
	zs.next_in = (Bytef *)src;
	zs.next_out = dst;
	uLong in_left = n, out_left = *dn;
	do {
		if (zs.avail_in == 0) {
			zs.avail_in = in_left > most ? most : (uInt)in_left;
			in_left -= zs.avail_in;
		}
		if (zs.avail_out == 0) {
			zs.avail_out = out_left > most ? most : (uInt)out_left;
			out_left -= zs.avail_out;
		}
		rc = deflate(&zs, in_left ? Z_NO_FLUSH : Z_FINISH);
	} while (rc == Z_OK && (zs.avail_out || out_left));
	*dn = zs.total_out;
	deflateEnd(&zs);
	return rc == Z_STREAM_END ? Z_OK : rc == Z_OK ? Z_BUF_ERROR : rc;
}

static const char out_of_memory[] = "out of memory";

/* PNG, rows filtered by the usual heuristic (of the five filters, the one
 * whose output has the smallest sum of magnitudes), deflated by zlib. The
 * colour tags follow POV-Ray: sRGB output gets gAMA 1/2.2 and an sRGB
 * chunk, a power curve gAMA alone. */
static unsigned char paeth(int a, int b, int c)
{
	int p = a + b - c, pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
	return (unsigned char)(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

/* Filter `cur` (n bytes, bpp bytes per pixel; `prev` the previous raw row
 * or NULL) into out[0] = filter type, out[1..n]. */
static void filter_row(const unsigned char *cur, const unsigned char *prev, size_t n,
                       size_t bpp, unsigned char *out, unsigned char *scratch)
{
	unsigned long best = ~0ul;
	for (int f = 0; f < 5; f++) {
		unsigned long sum = 0;
		for (size_t i = 0; i < n; i++) {
			int a = i >= bpp ? cur[i - bpp] : 0, b = prev ? prev[i] : 0;
			int c = prev && i >= bpp ? prev[i - bpp] : 0;
			int pred = f == 0 ? 0 : f == 1 ? a : f == 2 ? b : f == 3 ? (a + b) / 2 : paeth(a, b, c);
			unsigned char v = (unsigned char)(cur[i] - pred);
			scratch[i] = v;
			sum += v < 128 ? v : 256 - v;
		}
		if (sum < best) {
			best = sum;
			out[0] = (unsigned char)f;
			memcpy(out + 1, scratch, n);
		}
	}
}

static bool encode_png(Buf *b, int bits, int w, int h, int nch, const float *pix,
                       double gamma, const char **why)
{
	static const unsigned char sig[8] = {137, 'P', 'N', 'G', '\r', '\n', 26, '\n'};
	put(b, sig, 8);
	unsigned char ihdr[13];
	uint32_t W = (uint32_t)w, H = (uint32_t)h;
	unsigned char hdr[8] = {W >> 24, W >> 16, W >> 8, W, H >> 24, H >> 16, H >> 8, H};
	memcpy(ihdr, hdr, 8);
	ihdr[8] = (unsigned char)bits;
	ihdr[9] = nch == 4 ? 6 : 2;           /* RGBA or RGB */
	ihdr[10] = ihdr[11] = ihdr[12] = 0;   /* deflate, adaptive filters, no interlace */
	png_chunk(b, "IHDR", ihdr, 13);

	uint32_t g = gamma <= 0 ? 45455 : (uint32_t)floor(100000.0 / gamma + 0.5);
	unsigned char gama[4] = {g >> 24, g >> 16, g >> 8, g};
	png_chunk(b, "gAMA", gama, 4);
	if (gamma <= 0) {
		unsigned char intent = 0;     /* perceptual, as POV-Ray writes */
		png_chunk(b, "sRGB", &intent, 1);
	}
	static const char software[] = "Software\0snell " PACKAGE_VERSION;
	png_chunk(b, "tEXt", (const unsigned char *)software, sizeof software - 1);

	size_t bps = bits == 16 ? 2 : 1, row = 1 + (size_t)w * nch * bps;
	size_t raw_n = row * (size_t)h;
	unsigned char *raw = malloc(raw_n);
	uLongf z_n = compressBound((uLong)raw_n);
	unsigned char *z = malloc(z_n);
	if (!raw || !z) {
		free(raw);
		free(z);
		*why = out_of_memory;
		return false;
	}
	unsigned max = bits == 16 ? 65535u : 255u;
	size_t n = row - 1;
	unsigned char *cur = malloc(n), *prev = malloc(n), *scratch = malloc(n);
	if (!cur || !prev || !scratch) {
		free(cur);
		free(prev);
		free(scratch);
		free(raw);
		free(z);
		*why = out_of_memory;
		return false;
	}
	for (int y = 0; y < h; y++) {
		unsigned char *r = cur;
		const float *src = pix + (size_t)y * w * nch;
		for (int i = 0; i < w * nch; i++) {
			unsigned q = quantise(src[i], max);
			if (bits == 16)
				*r++ = (unsigned char)(q >> 8);
			*r++ = (unsigned char)q;
		}
		filter_row(cur, y ? prev : NULL, n, (size_t)nch * bps, raw + row * (size_t)y, scratch);
		unsigned char *t = prev;
		prev = cur;
		cur = t;
	}
	free(cur);
	free(prev);
	free(scratch);
	int zrc = deflate_all(z, &z_n, raw, (uLong)raw_n);
	free(raw);
	if (zrc != Z_OK) {
		free(z);
		*why = zrc == Z_MEM_ERROR ? out_of_memory : "deflate failed";
		return false;
	}
	/* a chunk holds less than 2 GiB; readers take IDAT in any pieces */
	for (uLongf at = 0; at < z_n; at += 1u << 30)
		png_chunk(b, "IDAT", z + at, z_n - at < 1u << 30 ? z_n - at : 1u << 30);
	free(z);
	png_chunk(b, "IEND", NULL, 0);
	return true;
}

/* Binary PPM (P6): RGB only, big-endian samples at 16 bits. */
static bool encode_ppm(Buf *b, int bits, int w, int h, int nch, const float *pix)
{
	unsigned max = bits == 16 ? 65535u : 255u;
	char head[96];
	int n = snprintf(head, sizeof head, "P6\n# snell %s\n%d %d\n%u\n", PACKAGE_VERSION, w, h,
	                 max);
	put(b, head, (size_t)n);
	for (size_t i = 0; i < (size_t)w * h; i++)
		for (int c = 0; c < 3; c++) {
			unsigned q = quantise(pix[i * nch + c], max);
			if (bits == 16)
				put8(b, q >> 8);
			put8(b, q & 0xff);
		}
	return true;
}

/* Uncompressed true-colour TGA, BGR(A), rows stored top first. */
static bool encode_tga(Buf *b, int w, int h, int nch, const float *pix)
{
	put8(b, 0);                    /* no image id */
	put8(b, 0);                    /* no colour map */
	put8(b, 2);                    /* uncompressed true colour */
	for (int i = 0; i < 5; i++)
		put8(b, 0);                /* colour map spec */
	put_le16(b, 0);                /* x origin */
	put_le16(b, 0);                /* y origin */
	put_le16(b, (unsigned)w);
	put_le16(b, (unsigned)h);
	put8(b, nch == 4 ? 32 : 24);
	put8(b, (nch == 4 ? 8 : 0) | 0x20);   /* alpha bits; origin top-left */
	for (size_t i = 0; i < (size_t)w * h; i++) {
		const float *p = pix + i * nch;
		put8(b, quantise(p[2], 255));
		put8(b, quantise(p[1], 255));
		put8(b, quantise(p[0], 255));
		if (nch == 4)
			put8(b, quantise(p[3], 255));
	}
	return true;
}

/* Scanline OpenEXR with 32-bit float channels and ZIP compression: blocks
 * of 16 scanlines, each channel's row in turn and the channels in name
 * order (A, B, G, R); a block's bytes are split into even and odd halves
 * and delta-coded before zlib, as the format prescribes. A block that does
 * not shrink is stored as it is, which readers recognise by its size. */
enum { EXR_LINES = 16 };

static void exr_attr(Buf *b, const char *name, const char *type, uint32_t size)
{
	put_str(b, name);
	put_str(b, type);
	put_le32(b, size);
}

static void exr_block(Buf *b, const unsigned char *raw, size_t n, int y, unsigned char *tmp,
                      unsigned char *z, uLongf zcap)
{
	size_t half = (n + 1) / 2;
	for (size_t i = 0; i < n; i++)
		tmp[i % 2 ? half + i / 2 : i / 2] = raw[i];
	for (size_t i = n - 1; i > 0; i--)
		tmp[i] = (unsigned char)(tmp[i] - tmp[i - 1] + 128);
	uLongf zn = zcap;
	bool packed = deflate_all(z, &zn, tmp, (uLong)n) == Z_OK && zn < n;
	put_le32(b, (uint32_t)y);
	put_le32(b, (uint32_t)(packed ? zn : n));
	put(b, packed ? z : raw, packed ? zn : n);
}

static bool encode_exr(Buf *b, int w, int h, int nch, const float *pix)
{
	static const char *names[4] = {"A", "B", "G", "R"};
	static const int rgba_index[4] = {3, 2, 1, 0};   /* position of A, B, G, R in a pixel */
	int first = nch == 4 ? 0 : 1;

	put_le32(b, 20000630);             /* magic 76 2f 31 01 */
	put_le32(b, 2);                    /* version 2, single-part scanline */
	exr_attr(b, "channels", "chlist", (uint32_t)(nch * 18 + 1));
	for (int c = first; c < 4; c++) {
		put(b, names[c], 2);           /* name and its NUL */
		put_le32(b, 2);                /* FLOAT */
		put8(b, 0);                    /* pLinear */
		put8(b, 0);
		put8(b, 0);
		put8(b, 0);
		put_le32(b, 1);                /* x sampling */
		put_le32(b, 1);                /* y sampling */
	}
	put8(b, 0);
	exr_attr(b, "compression", "compression", 1);
	put8(b, 3);                        /* ZIP, 16 scanlines per block */
	for (int k = 0; k < 2; k++) {
		exr_attr(b, k ? "displayWindow" : "dataWindow", "box2i", 16);
		put_le32(b, 0);
		put_le32(b, 0);
		put_le32(b, (uint32_t)(w - 1));
		put_le32(b, (uint32_t)(h - 1));
	}
	exr_attr(b, "lineOrder", "lineOrder", 1);
	put8(b, 0);                        /* increasing y */
	exr_attr(b, "pixelAspectRatio", "float", 4);
	put_float(b, 1.0f);
	exr_attr(b, "screenWindowCenter", "v2f", 8);
	put_float(b, 0.0f);
	put_float(b, 0.0f);
	exr_attr(b, "screenWindowWidth", "float", 4);
	put_float(b, 1.0f);
	put8(b, 0);                        /* end of header */

	/* the offset table is filled in once the blocks' sizes are known */
	int nblocks = (h + EXR_LINES - 1) / EXR_LINES;
	size_t table = b->n;
	for (int i = 0; i < nblocks; i++)
		put_le64(b, 0);
	size_t cap = (size_t)EXR_LINES * w * nch * 4;
	uLongf zcap = compressBound((uLong)cap);
	unsigned char *raw = malloc(cap), *tmp = malloc(cap), *z = malloc(zcap);
	bool ok = raw && tmp && z;
	for (int i = 0; ok && i < nblocks; i++) {
		int y0 = i * EXR_LINES, y1 = y0 + EXR_LINES < h ? y0 + EXR_LINES : h;
		size_t n = 0;
		for (int y = y0; y < y1; y++)
			for (int c = first; c < 4; c++)
				for (int x = 0; x < w; x++) {
					float f = pix[((size_t)y * w + x) * nch + rgba_index[c]];
					uint32_t u;
					memcpy(&u, &f, 4);
					unsigned char le[4] = {u, u >> 8, u >> 16, u >> 24};
					memcpy(raw + n, le, 4);
					n += 4;
				}
		uint64_t at = b->n;
		exr_block(b, raw, n, y0, tmp, z, zcap);
		if (!b->failed)
			for (int k = 0; k < 8; k++)
				b->p[table + (size_t)i * 8 + k] = (unsigned char)(at >> (8 * k));
	}
	free(raw);
	free(tmp);
	free(z);
	return ok;
}

/* Radiance RGBE: a shared exponent per pixel. Scanlines of legal width
 * are run-length coded (as literals only), because a flat scanline whose
 * first pixel happens to read 2,2,<128 would be taken for a coded one. */
static void rgbe(const float *p, unsigned char out[4])
{
	double r = p[0] > 0 ? p[0] : 0, g = p[1] > 0 ? p[1] : 0, bl = p[2] > 0 ? p[2] : 0;
	double v = r > g ? r : g;
	if (bl > v)
		v = bl;
	if (!(v >= 1e-32) || !isfinite(v)) {
		memset(out, 0, 4);
		return;
	}
	int e;
	double scale = frexp(v, &e) * 256.0 / v;
	out[0] = (unsigned char)(r * scale);
	out[1] = (unsigned char)(g * scale);
	out[2] = (unsigned char)(bl * scale);
	out[3] = (unsigned char)(e + 128);
}

static bool encode_hdr(Buf *b, int w, int h, int nch, const float *pix)
{
	char head[128];
	int n = snprintf(head, sizeof head,
	                 "#?RADIANCE\n# snell %s\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n",
	                 PACKAGE_VERSION, h, w);
	put(b, head, (size_t)n);
	unsigned char *line = malloc((size_t)w * 4);
	if (!line)
		return false;
	bool coded = w >= 8 && w <= 32767;
	for (int y = 0; y < h; y++) {
		for (int x = 0; x < w; x++)
			rgbe(pix + ((size_t)y * w + x) * nch, line + (size_t)x * 4);
		if (!coded) {
			put(b, line, (size_t)w * 4);
			continue;
		}
		put8(b, 2);
		put8(b, 2);
		put8(b, (unsigned)w >> 8);
		put8(b, (unsigned)w & 0xff);
		for (int c = 0; c < 4; c++)
			for (int x = 0; x < w; x += 128) {
				int k = w - x < 128 ? w - x : 128;
				put8(b, (unsigned)k);
				for (int i = 0; i < k; i++)
					put8(b, line[(size_t)(x + i) * 4 + c]);
			}
	}
	free(line);
	return true;
}

static int fail(char *err, size_t errlen, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static int fail(char *err, size_t errlen, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	if (err && errlen)
		vsnprintf(err, errlen, fmt, ap);
	va_end(ap);
	return -1;
}

/* Files we create get the permissions a plain fopen() would give them. */
static mode_t creation_mode(void)
{
	mode_t m = umask(022);
	umask(m);
	return 0666 & ~m;
}

/* Write all of `b` to `fd`; false with errno set on any failure. */
static bool write_all(int fd, const Buf *b)
{
	size_t done = 0;
	while (done < b->n) {
		ssize_t k = write(fd, b->p + done, b->n - done);
		if (k < 0) {
			if (errno == EINTR)
				continue;
			return false;
		}
		done += (size_t)k;
	}
	return true;
}

int img_write_gamma(const char *path, ImgType type, int bits, int w, int h, int nch,
                    const float *pix, double gamma, char *err, size_t errlen)
{
	if ((int)type < 0 || (int)type >= NTYPES)
		return fail(err, errlen, "unknown image type");
	if (!path || !*path || w <= 0 || h <= 0 || w > 65535 || h > 65535 ||
	    (nch != 3 && nch != 4) || !pix)
		return fail(err, errlen, "bad image parameters");
	if (bits != 8 && bits != 16)
		bits = 8;

	Buf b = {0};
	const char *why = out_of_memory;
	bool ok;
	switch (type) {
	case IMG_PNG: ok = encode_png(&b, bits, w, h, nch, pix, gamma, &why); break;
	case IMG_PPM: ok = encode_ppm(&b, bits, w, h, nch, pix); break;
	case IMG_TGA: ok = encode_tga(&b, w, h, nch, pix); break;
	case IMG_EXR: ok = encode_exr(&b, w, h, nch, pix); break;
	default: ok = encode_hdr(&b, w, h, nch, pix); break;
	}
	if (!ok || b.failed) {
		free(b.p);
		if (b.failed || why == out_of_memory)
			return fail(err, errlen, "out of memory writing '%s'", path);
		return fail(err, errlen, "cannot write '%s': %s", path, why);
	}

	if (strcmp(path, "-") == 0) {
		ok = fwrite(b.p, 1, b.n, stdout) == b.n && fflush(stdout) == 0;
		free(b.p);
		if (!ok)
			return fail(err, errlen, "cannot write the image to standard output: %s",
			            strerror(errno));
		return 0;
	}

	/* .<name>.tmpXXXXXX<ext> beside the target */
	const char *slash = strrchr(path, '/');
	int dirlen = slash ? (int)(slash - path + 1) : 0;
	const char *ext = extensions[type];
	char *tmp = NULL;
	if (asprintf(&tmp, "%.*s.%s.tmpXXXXXX%s", dirlen, path, path + dirlen, ext) < 0) {
		free(b.p);
		return fail(err, errlen, "out of memory writing '%s'", path);
	}
	int fd = mkstemps(tmp, (int)strlen(ext));
	if (fd < 0) {
		int e = errno;
		free(tmp);
		free(b.p);
		return fail(err, errlen, "cannot write '%s': cannot create a file in '%.*s': %s", path,
		            dirlen ? dirlen : 1, dirlen ? path : ".", strerror(e));
	}
	fchmod(fd, creation_mode());
	ok = write_all(fd, &b);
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
	free(b.p);
	if (!ok)
		return fail(err, errlen, "cannot write '%s': %s", path, strerror(e));
	return 0;
}

int img_write(const char *path, ImgType type, int bits, int w, int h, int nch,
              const float *pix, char *err, size_t errlen)
{
	return img_write_gamma(path, type, bits, w, h, nch, pix, 0.0, err, errlen);
}
