/* image_gif.c: GIF, and POV-Ray's `pot` height files, read by hand.
 *
 * snell reads GIF itself rather than through OpenImageIO because the
 * scene needs the palette: a height_field takes each pixel's index (times
 * 256), a bump_map's use_index and a material_map the index too, and
 * `filter N`/`transmit N` name palette entries; OpenImageIO hands back
 * colours only. And it reads what POV-Ray 3.7's reader reads, quirks
 * included: only the first image, the global colour table (required;
 * an image with a local table is refused, which POV-Ray misreads),
 * its size taken from four bits of the screen descriptor, the
 * transparent index of a graphic control extension as alpha 0, rows in
 * the order stored (an interlaced image is not reordered), pixels the
 * data leaves out are index 0, and the LZW table stops growing at 4096
 * codes without adding further strings.
 *
 * A pot file is a GIF whose right half holds a second byte for each
 * pixel of the left half: height = left index * 256 + right index, a
 * 16-bit grey image half as wide (the palette plays no part).
 */
#include "io/image_codec.h"
#include "base/diag.h"
#include "base/file.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned char *slurp(const char *path, size_t *n, char *err, size_t errlen)
{
	unsigned char *buf = (unsigned char *)file_read_all(path, n);
	if (!buf)
		diag_errbuf(err, errlen, "cannot read '%s': %s", path, file_error(errno));
	return buf;
}

/* The bytes after the image descriptor: data sub-blocks, read as one
 * stream of bits, least significant first. */
typedef struct {
	const unsigned char *p, *end;
	int left;                      /* bytes left in the current sub-block */
	uint32_t acc;
	int nacc;                      /* bits in acc */
	bool eof;                      /* ran out of data or met the terminator */
} Bits;

static int next_byte(Bits *b)
{
	if (b->left == 0) {
		if (b->p >= b->end || *b->p == 0) {
			b->eof = true;
			return 0;
		}
		b->left = *b->p++;
	}
	if (b->p >= b->end) {
		b->eof = true;
		return 0;
	}
	b->left--;
	return *b->p++;
}

static int next_code(Bits *b, int size)
{
	while (b->nacc < size) {
		b->acc |= (uint32_t)next_byte(b) << b->nacc;
		b->nacc += 8;
	}
	int c = (int)(b->acc & ((1u << size) - 1));
	b->acc >>= size;
	b->nacc -= size;
	return c;
}

enum { MAX_CODES = 4096 };

/* Decode the LZW stream into w*h indices (those never reached stay 0).
 * Returns NULL or the reason it failed. */
static const char *decode(Bits *b, int min_size, unsigned char *out, size_t npix)
{
	unsigned char suffix[MAX_CODES], stack[MAX_CODES + 1];
	uint16_t prefix[MAX_CODES];
	int clear = 1 << min_size, end = clear + 1, first = clear + 2;
	int size = min_size + 1, top = 1 << size, slot = first;
	int oc = 0, fc = 0;
	size_t n = 0;
	for (;;) {
		int c = next_code(b, size);
		if (b->eof || c == end)
			return NULL;
		if (c == clear) {
			size = min_size + 1;
			top = 1 << size;
			slot = first;
			do
				c = next_code(b, size);
			while (c == clear && !b->eof);
			if (b->eof || c == end)
				return NULL;
			if (c >= slot)
				c = 0;
			oc = fc = c;
			if (n == npix)
				return "more pixels than the image holds";
			out[n++] = (unsigned char)c;
			continue;
		}
		int sp = 0, code = c;
		if (code >= slot) {        /* the string just being defined */
			code = oc;
			stack[sp++] = (unsigned char)fc;
		}
		while (code >= first && sp < MAX_CODES) {
			stack[sp++] = suffix[code];
			code = prefix[code];
		}
		stack[sp++] = (unsigned char)code;
		if (slot < top) {
			fc = code;
			suffix[slot] = (unsigned char)fc;
			prefix[slot++] = (uint16_t)oc;
			oc = c;
		}
		if (slot >= top && size < 12) {
			top <<= 1;
			size++;
		}
		while (sp > 0) {
			if (n == npix)
				return "more pixels than the image holds";
			out[n++] = stack[--sp];
		}
	}
}

int img_gif_read(const char *path, bool pot, ImgImage *im, char *err, size_t errlen)
{
	memset(im, 0, sizeof *im);
	size_t len;
	unsigned char *buf = slurp(path, &len, err, errlen);
	if (!buf)
		return -1;
	const char *why = NULL;
	const unsigned char *p = buf, *end = buf + len;
	unsigned char *index = NULL;
	int w = 0, h = 0;
	float (*pal)[4] = calloc(256, sizeof *pal);
	if (!pal) {
		why = "out of memory";
		goto fail;
	}
	for (int i = 0; i < 256; i++)
		pal[i][3] = 1.0f;          /* indices past the table: black */
	if (len < 13) {
		why = "cannot read the GIF header";
		goto fail;
	}
	if (memcmp(p, "GIF", 3) != 0) {
		why = "not a GIF file";
		goto fail;
	}
	if (p[3] != '8' || (p[4] != '7' && p[4] != '9') || p[5] < 'A' || p[5] > 'z') {
		why = "unsupported GIF version";
		goto fail;
	}
	/* POV-Ray takes four bits for the table's size where GIF has three */
	int npal = 1 << ((p[10] & 0x0f) + 1);
	bool interlace_guard = (p[9] & 0x40) != 0;  /* POV-Ray tests a stale byte */
	if (!(p[10] & 0x80)) {
		why = "no global colour table";
		goto fail;
	}
	if (npal > 256) {
		why = "a colour table of more than 256 entries";
		goto fail;
	}
	p += 13;
	if ((size_t)(end - p) < (size_t)npal * 3) {
		why = "truncated colour table";
		goto fail;
	}
	for (int i = 0; i < npal; i++, p += 3) {
		pal[i][0] = p[0] / 255.0f;
		pal[i][1] = p[1] / 255.0f;
		pal[i][2] = p[2] / 255.0f;
		pal[i][3] = 1.0f;
	}
	for (;;) {
		if (p >= end) {
			why = "unexpected end of file";
			goto fail;
		}
		int kind = *p++;
		if (kind == ';') {
			why = "no image in the file";
			goto fail;
		}
		if (kind == '!') {
			if (p >= end) {
				why = "unexpected end of file";
				goto fail;
			}
			int label = *p++;
			if (label == 0xf9 && p < end) {
				int n = *p++;
				if (n == 0)
					continue;
				if ((size_t)(end - p) < (size_t)n) {
					why = "unexpected end of file";
					goto fail;
				}
				if (n >= 4 && (p[0] & 1) && p[3] < npal)
					pal[p[3]][3] = 0.0f;
				p += n;
			}
			while (p < end && *p > 0) {
				size_t n = *p++;
				if ((size_t)(end - p) < n) {
					why = "unexpected end of file";
					goto fail;
				}
				p += n;
			}
			if (p >= end) {
				why = "unexpected end of file";
				goto fail;
			}
			p++;                   /* the terminator */
			continue;
		}
		if (kind != ',') {
			why = "no image in the file";
			goto fail;
		}
		if ((size_t)(end - p) < 10) {
			why = "unexpected end of file";
			goto fail;
		}
		if (interlace_guard) {
			why = "interlaced GIF images are not supported (POV-Ray's message)";
			goto fail;
		}
		w = p[4] | p[5] << 8;
		h = p[6] | p[7] << 8;
		if (p[8] & 0x80) {
			/* OpenImageIO writes these; POV-Ray mostly fails on them with
			 * "Bad code size", or draws noise */
			why = "a GIF image with a local colour table, which POV-Ray 3.7 reads as image data";
			goto fail;
		}
		int min_size = p[9];
		p += 10;
		if (min_size < 2 || min_size > 9) {
			why = "bad LZW code size";
			goto fail;
		}
		size_t npix = (size_t)w * h;
		if (npix > IMG_MAX_PIXELS) {
			/* (pixels past the data stay 0, so the file's length bounds nothing) */
			why = "an image of more than 2^28 pixels";
			goto fail;
		}
		index = calloc(npix ? npix : 1, 1);
		if (!index) {
			why = "out of memory";
			goto fail;
		}
		Bits b = {p, end, 0, 0, 0, false};
		why = decode(&b, min_size, index, npix);
		if (why)
			goto fail;
		break;
	}
	free(buf);
	buf = NULL;
	size_t npix = (size_t)w * h;
	if (pot) {
		if (w & 1) {
			why = "a pot file needs an even width";
			goto fail;
		}
		int hw = w / 2;
		im->w = hw;
		im->h = h;
		im->nch = 1;
		im->bits = 16;
		size_t nout = (size_t)hw * h;
		im->pix = malloc((nout ? nout : 1) * sizeof *im->pix);
		if (!im->pix) {
			why = "out of memory";
			goto fail;
		}
		for (int y = 0; y < h; y++)
			for (int x = 0; x < hw; x++) {
				const unsigned char *row = index + (size_t)y * w;
				im->pix[(size_t)y * hw + x] = (float)(row[x] << 8 | row[x + hw]) / 65535.0f;
			}
		free(index);
		free(pal);
		return 0;
	}
	im->w = w;
	im->h = h;
	im->bits = 8;
	if (!img_expand_palette(im, index, (const float (*)[4])pal, npal, npix)) {
		why = "out of memory";
		goto fail;
	}
	im->index = index;
	im->pal = pal;
	im->npal = npal;
	return 0;
fail:
	free(buf);
	free(index);
	free(pal);
	free(im->pix);
	memset(im, 0, sizeof *im);
	return diag_errbuf(err, errlen, "cannot read '%s': %s", path, why);
}
