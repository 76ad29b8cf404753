/* image_tga.c: Targa files read by hand, the way POV-Ray 3.7 reads them.
 *
 * OpenImageIO expands a colour-mapped Targa into colours, but a
 * height_field takes such a file's palette indices (times 256), and
 * `filter N`/`transmit N` name its entries; so snell reads Targa itself
 * and keeps what POV-Ray's reader keeps. The file is colour-mapped when
 * its header gives a colour map (whatever its type says), and then its
 * pixels must be 8 bits; an 8-bit file without one is grey but held as
 * colour (r = g = b), as POV-Ray holds it, so a height_field reads it
 * through the red-and-green rule of colour images. 16-bit pixels take
 * alpha from their top bit, 32-bit ones from their fourth byte. A
 * run-length packet fills the row it starts in, even past its end (the
 * rest wraps to that row's start), as POV-Ray's decoder does.
 */
#include "io/image_codec.h"
#include "base/diag.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* One colour of `bits` bits (8, 15, 16, 24, 32) into 0..255 r, g, b, a;
 * false for another size. */
static bool convert(int bits, const unsigned char *b, unsigned char rgba[4])
{
	rgba[3] = 255;
	switch (bits) {
	case 8:
		rgba[0] = rgba[1] = rgba[2] = b[0];
		return true;
	case 15:
	case 16:
		rgba[0] = (unsigned char)((b[1] & 0x7c) << 1);
		rgba[1] = (unsigned char)((((b[1] & 0x03) << 3) | ((b[0] & 0xe0) >> 5)) << 3);
		rgba[2] = (unsigned char)((b[0] & 0x1f) << 3);
		if (bits == 16)
			rgba[3] = b[1] & 0x80 ? 255 : 0;
		return true;
	case 24:
	case 32:
		rgba[0] = b[2];
		rgba[1] = b[1];
		rgba[2] = b[0];
		if (bits == 32)
			rgba[3] = b[3];
		return true;
	default:
		return false;
	}
}

typedef struct {
	FILE *f;
	bool eof;
} In;

static bool get(In *in, unsigned char *b, size_t n)
{
	if (fread(b, 1, n, in->f) != n) {
		in->eof = true;
		return false;
	}
	return true;
}

int img_tga_read(const char *path, ImgImage *im, char *err, size_t errlen)
{
	memset(im, 0, sizeof *im);
	In in = {fopen(path, "rb"), false};
	if (!in.f)
		return diag_errbuf(err, errlen, "cannot read '%s': %s", path, strerror(errno));
	const char *why = NULL;
	unsigned char hd[18], b[256];
	unsigned char *idx = NULL;
	float *rgba = NULL;
	if (!get(&in, hd, 18)) {
		why = "cannot read the Targa header";
		goto fail;
	}
	int idlen = hd[0], ftype = hd[2], cmlen = hd[5] | hd[6] << 8, cmbits = hd[7];
	int w = hd[12] | hd[13] << 8, h = hd[14] | hd[15] << 8, bits = hd[16];
	bool top_first = (hd[17] & 0x20) != 0;
	int cmbytes = (cmbits + 7) / 8, pbytes = (bits + 7) / 8;
	bool rle = ftype == 9 || ftype == 10 || ftype == 11;
	if (ftype < 1 || ftype > 11 || (ftype > 3 && ftype < 9)) {
		why = "unsupported Targa image type";
		goto fail;
	}
	if (bits != 8 && bits != 15 && bits != 16 && bits != 24 && bits != 32) {
		why = "unsupported Targa pixel size";
		goto fail;
	}
	if (cmlen > 256) {
		why = "a Targa colour map of more than 256 entries";
		goto fail;
	}
	if (idlen > 0 && !get(&in, b, (size_t)idlen)) {
		why = "truncated Targa file";
		goto fail;
	}
	if (w == 0 || h == 0) {
		/* (the pixel loop would run past a zero-width row) */
		why = "a Targa image of zero width or height";
		goto fail;
	}
	size_t npix = (size_t)w * h;
	/* The header's size is held to the file's length before the image is
	 * allocated: a 100-byte file whose header says 65535 x 65535 would
	 * otherwise ask for 64 GB. Each pixel takes its bytes when stored
	 * plainly; a run-length packet (one byte, then one pixel) covers at most
	 * 128 of them. */
	if (npix > IMG_MAX_PIXELS) {
		why = "an image of more than 2^28 pixels";
		goto fail;
	}
	struct stat st;
	size_t per = cmlen > 0 ? 1 : (size_t)pbytes;
	size_t least = rle ? (npix + 127) / 128 * (1 + per) : npix * per;
	size_t before = 18 + (size_t)idlen + (size_t)cmlen * cmbytes;
	if (fstat(fileno(in.f), &st) == 0 && S_ISREG(st.st_mode) &&
	    (size_t)st.st_size < before + least) {
		why = "truncated Targa file: its header's width and height need more data than the file holds";
		goto fail;
	}
	if (cmlen > 0) {
		if (bits != 8) {
			why = "a colour-mapped Targa needs 8-bit pixels";
			goto fail;
		}
		im->pal = calloc(256, sizeof *im->pal);
		idx = calloc(npix ? npix : 1, 1);
		if (!im->pal || !idx) {
			why = "out of memory";
			goto fail;
		}
		for (int i = 0; i < 256; i++)
			im->pal[i][3] = 1.0f;
		for (int i = 0; i < cmlen; i++) {
			unsigned char c[4];
			if (cmbytes > 4 || !get(&in, b, (size_t)cmbytes)) {
				why = "cannot read the Targa colour map";
				goto fail;
			}
			if (!convert(cmbits, b, c)) {
				why = "unsupported Targa colour map entry size";
				goto fail;
			}
			for (int k = 0; k < 4; k++)
				im->pal[i][k] = c[k] / 255.0f;
		}
	} else {
		rgba = calloc(npix ? npix * 4 : 1, sizeof *rgba);
		if (!rgba) {
			why = "out of memory";
			goto fail;
		}
	}
	/* one pixel (its index, or its colour) into row `line`, column x */
	int x = 0, y = 0;
	while (y < h) {
		int line = top_first ? y : h - 1 - y;
		int count = 1;
		bool run = false;
		if (rle) {
			unsigned char hb;
			if (!get(&in, &hb, 1)) {
				why = "truncated Targa data";
				goto fail;
			}
			run = (hb & 0x80) != 0;
			count = (hb & 0x7f) + 1;
		}
		unsigned char px[4] = {0, 0, 0, 255};
		int index = 0;
		for (int k = 0; k < count; k++) {
			if (k == 0 || !run) {
				if (!get(&in, b, (size_t)(cmlen > 0 ? 1 : pbytes))) {
					why = "truncated Targa data";
					goto fail;
				}
				if (cmlen > 0) {
					index = b[0];
					if (index >= cmlen) {
						why = "a Targa pixel names a colour past the colour map";
						goto fail;
					}
				} else {
					convert(bits, b, px);
				}
			}
			size_t at = (size_t)line * w + x;
			if (cmlen > 0) {
				idx[at] = (unsigned char)index;
			} else {
				for (int c = 0; c < 4; c++)
					rgba[at * 4 + c] = px[c] / 255.0f;
			}
			if (++x == w) {
				x = 0;
				if (++y == h && !run)
					break;
				if (!run)
					line = top_first ? y : h - 1 - y;
			}
		}
	}
	fclose(in.f);
	in.f = NULL;
	im->w = w;
	im->h = h;
	im->bits = 8;
	if (cmlen > 0) {
		if (!img_expand_palette(im, idx, (const float (*)[4])im->pal, cmlen, npix)) {
			why = "out of memory";
			goto fail;
		}
		im->index = idx;
		im->npal = cmlen;
		return 0;
	}
	bool opaque = bits <= 24 && bits != 16;
	im->nch = opaque ? 3 : 4;
	if (opaque)
		for (size_t i = 0; i < npix; i++)
			memmove(rgba + i * 3, rgba + i * 4, 3 * sizeof *rgba);
	im->pix = rgba;
	return 0;
fail:
	if (in.f)
		fclose(in.f);
	free(idx);
	free(rgba);
	img_image_free(im);
	return diag_errbuf(err, errlen, "cannot read '%s': %s", path, why);
}
