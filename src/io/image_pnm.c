/* image_pnm.c: PPM and PGM, written and read by hand.
 *
 * The format is a header line and raw samples, and OpenImageIO 2.4 gets it
 * wrong at 16 bits both ways (its writer scrambles the samples, its reader
 * turns 65535 into 65534), so snell does it itself. The writer makes
 * binary PPM (P6) as POV-Ray does; the reader takes what POV-Ray reads:
 * PGM and PPM, plain (P2, P3) and binary (P5, P6), 8 or 16 bits
 * (big-endian, any maximum up to 65535).
 */
#include "io/image_codec.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int img_pnm_encode(ImgBytes *out, int bits, int w, int h, int nch, const float *pix)
{
	char head[64];
	unsigned max = bits == 16 ? 65535 : 255;
	int k = snprintf(head, sizeof head, "P6\n%d %d\n%u\n", w, h, max);
	size_t n = (size_t)w * h, bytes = bits == 16 ? 2 : 1;
	unsigned char *p = malloc(n * 3 * bytes);
	if (!p)
		return IMGC_OUT_OF_MEMORY;
	unsigned char *q = p;
	for (size_t i = 0; i < n; i++)
		for (int c = 0; c < 3; c++) {
			unsigned v = img_quantise(pix[i * nch + c], max);
			if (bytes == 2)
				*q++ = (unsigned char)(v >> 8);
			*q++ = (unsigned char)(v & 0xff);
		}
	bool ok = imgbytes_put(out, head, (size_t)k) && imgbytes_put(out, p, n * 3 * bytes);
	free(p);
	return ok ? 0 : IMGC_OUT_OF_MEMORY;
}

/* One header field: skips white space and # comments. Binary files have
 * exactly one white-space byte after the last field, which this reads. */
static bool field(FILE *f, unsigned *v)
{
	int c = getc(f);
	for (;;) {
		while (c == ' ' || c == '\t' || c == '\n' || c == '\r')
			c = getc(f);
		if (c != '#')
			break;
		while (c != '\n' && c != EOF)
			c = getc(f);
	}
	if (c < '0' || c > '9')
		return false;
	*v = 0;
	while (c >= '0' && c <= '9') {
		if (*v > 100000000)
			return false;
		*v = *v * 10 + (unsigned)(c - '0');
		c = getc(f);
	}
	return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == EOF;
}

int img_pnm_read(const char *path, ImgImage *im, char *err, size_t errlen)
{
	memset(im, 0, sizeof *im);
	FILE *f = fopen(path, "rb");
	if (!f) {
		snprintf(err, errlen, "cannot read '%s': %s", path, strerror(errno));
		return -1;
	}
	int p = getc(f), kind = getc(f);
	if (p != 'P' || (kind != '2' && kind != '3' && kind != '5' && kind != '6')) {
		fclose(f);
		return 1;
	}
	const char *why = NULL;
	unsigned W, H, max;
	if (!field(f, &W) || !field(f, &H) || !field(f, &max) || W == 0 || H == 0 || max == 0 ||
	    max > 65535 || W > 65535 || H > 65535 || (size_t)W * H > IMG_MAX_PIXELS) {
		fclose(f);
		snprintf(err, errlen, "cannot read '%s': bad PNM header", path);
		return -1;
	}
	int nch = kind == '2' || kind == '5' ? 1 : 3;
	bool plain = kind == '2' || kind == '3';
	size_t n = (size_t)W * H * nch, bytes = max > 255 ? 2 : 1;
	float *buf = malloc(n * sizeof *buf);
	unsigned char *raw = plain ? NULL : malloc(n * bytes);
	if (!buf || (!plain && !raw)) {
		why = "out of memory";
	} else if (plain) {
		for (size_t i = 0; i < n && !why; i++) {
			unsigned v;
			if (!field(f, &v))
				why = "file is truncated or has a bad sample";
			else
				buf[i] = (float)(v > max ? max : v) / (float)max;
		}
	} else if (fread(raw, 1, n * bytes, f) != n * bytes) {
		why = "file is truncated";
	} else {
		for (size_t i = 0; i < n; i++) {
			unsigned q = bytes == 2 ? (unsigned)(raw[2 * i] << 8 | raw[2 * i + 1]) : raw[i];
			buf[i] = (float)(q > max ? max : q) / (float)max;
		}
	}
	fclose(f);
	free(raw);
	if (why) {
		free(buf);
		snprintf(err, errlen, "cannot read '%s': %s", path, why);
		return -1;
	}
	im->w = (int)W;
	im->h = (int)H;
	im->nch = nch;
	im->pix = buf;
	im->bits = bytes * 8;
	return 0;
}
