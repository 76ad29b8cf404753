/* image_png.c: PNG files through libpng, written and read.
 *
 * PNG is what nearly every render writes and most scenes read, so it goes
 * through libpng directly (POV-Ray's own choice, and the format's
 * reference library), which loads in about a millisecond where
 * OpenImageIO takes 0.4 s.
 *
 * The writer tags the file the way POV-Ray 3.7 does, chunk for chunk where
 * the chunk says something about the pixels: gAMA always (1/File_Gamma,
 * or 1/2.2 for sRGB), sRGB with rendering intent 0 (perceptual) when the
 * encoding is sRGB, and sBIT with the sample depth; no cHRM, no oFFs, no
 * time stamp, one Software text. The reader returns the samples as stored
 * (palette indices kept beside the colours) and what the file says of its
 * encoding; what that means for a scene is the caller's business.
 *
 * libpng reports errors by longjmp to the setjmp of the function that
 * called it, so each entry point here has one, with every resource it
 * must release kept in a struct that outlives the jump.
 */
#include "io/image_codec.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

/* libpng's message, kept for the caller; the jump back is png_jmpbuf's. */
typedef struct {
	char msg[200];
} PngErr;

static void on_error(png_structp png, png_const_charp msg)
{
	PngErr *e = png_get_error_ptr(png);
	snprintf(e->msg, sizeof e->msg, "%s", msg);
	png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp msg)
{
	(void)png;
	(void)msg;                 /* a readable file is what counts */
}

/* ---- writing ------------------------------------------------------------ */

typedef struct {
	ImgBytes *out;
	bool nomem;
} Sink;

static void sink_write(png_structp png, png_bytep data, png_size_t n)
{
	Sink *s = png_get_io_ptr(png);
	if (!imgbytes_put(s->out, data, n)) {
		s->nomem = true;
		png_error(png, "out of memory");
	}
}

static void sink_flush(png_structp png)
{
	(void)png;
}

/* One row of samples in file order (big-endian at 16 bits). */
static void pack_row(unsigned char *row, const float *src, int w, int nch, int bits)
{
	size_t n = (size_t)w * nch;
	if (bits == 8) {
		for (size_t i = 0; i < n; i++)
			row[i] = (unsigned char)img_quantise(src[i], 255);
	} else {
		for (size_t i = 0; i < n; i++) {
			unsigned q = img_quantise(src[i], 65535);
			row[2 * i] = (unsigned char)(q >> 8);
			row[2 * i + 1] = (unsigned char)(q & 0xff);
		}
	}
}

/* The parts of a write a longjmp must not lose. */
typedef struct {
	png_structp png;
	png_infop info;
	unsigned char *row;
	Sink sink;
	PngErr err;
} Writer;

int img_png_encode(ImgBytes *out, int bits, int w, int h, int nch, const float *pix,
                   double gamma, char *why, size_t whylen)
{
	static const int color_type[] = {0, PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
	                                 PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
	Writer wr = {0};
	wr.sink.out = out;
	wr.err.msg[0] = '\0';
	int rc = IMGC_FAILED;
	wr.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &wr.err, on_error, on_warning);
	if (!wr.png)
		return IMGC_OUT_OF_MEMORY;
	wr.info = png_create_info_struct(wr.png);
	if (!wr.info) {
		png_destroy_write_struct(&wr.png, NULL);
		return IMGC_OUT_OF_MEMORY;
	}
	if (setjmp(png_jmpbuf(wr.png))) {
		rc = wr.sink.nomem ? IMGC_OUT_OF_MEMORY : IMGC_FAILED;
		if (rc == IMGC_FAILED)
			snprintf(why, whylen, "libpng: %s", wr.err.msg);
		goto done;
	}
	png_set_write_fn(wr.png, &wr.sink, sink_write, sink_flush);
	png_set_IHDR(wr.png, wr.info, (png_uint_32)w, (png_uint_32)h, bits, color_type[nch],
	             PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);

	/* POV-Ray writes gAMA, then sRGB when the curve is sRGB's, then sBIT;
	 * libpng orders the chunks that way itself. */
	double g = gamma > 0 ? gamma : 2.2;
	png_set_gAMA_fixed(wr.png, wr.info, (png_fixed_point)(100000.0 / g + 0.5));
	if (gamma <= 0)
		png_set_sRGB(wr.png, wr.info, PNG_sRGB_INTENT_PERCEPTUAL);
	png_color_8 sbit = {0, 0, 0, 0, 0};
	if (nch >= 3)
		sbit.red = sbit.green = sbit.blue = (png_byte)bits;
	else
		sbit.gray = (png_byte)bits;
	if (nch == 2 || nch == 4)
		sbit.alpha = (png_byte)bits;
	png_set_sBIT(wr.png, wr.info, &sbit);
	png_text text = {0};
	text.compression = PNG_TEXT_COMPRESSION_NONE;
	text.key = "Software";
	text.text = "snell " PACKAGE_VERSION;
	png_set_text(wr.png, wr.info, &text, 1);

	png_write_info(wr.png, wr.info);
	wr.row = malloc((size_t)w * nch * (bits / 8));
	if (!wr.row) {
		rc = IMGC_OUT_OF_MEMORY;
		goto done;
	}
	for (int y = 0; y < h; y++) {
		pack_row(wr.row, pix + (size_t)y * w * nch, w, nch, bits);
		png_write_row(wr.png, wr.row);
	}
	png_write_end(wr.png, NULL);
	rc = 0;
done:
	free(wr.row);
	png_destroy_write_struct(&wr.png, &wr.info);
	return rc;
}

/* ---- reading ------------------------------------------------------------ */

typedef struct {
	FILE *f;
	png_structp png;
	png_infop info;
	unsigned char *raw;
	png_bytep *rows;
	ImgImage im;
	PngErr err;
} Reader;

static void reader_free(Reader *r)
{
	if (r->png)
		png_destroy_read_struct(&r->png, r->info ? &r->info : NULL, NULL);
	if (r->f)
		fclose(r->f);
	free(r->raw);
	free(r->rows);
	img_image_free(&r->im);
}

/* Fill r->im from the decoded rows (samples as the file stores them, or
 * palette indices). */
static bool unpack(Reader *r, int color, int bits, int fch)
{
	ImgImage *im = &r->im;
	size_t npix = (size_t)im->w * im->h;
	if (color == PNG_COLOR_TYPE_PALETTE) {
		png_colorp plte = NULL;
		int nplte = 0;
		png_get_PLTE(r->png, r->info, &plte, &nplte);
		png_bytep trans = NULL;
		int ntrans = 0;
		if (png_get_valid(r->png, r->info, PNG_INFO_tRNS))
			png_get_tRNS(r->png, r->info, &trans, &ntrans, NULL);
		im->npal = 256;
		im->pal = calloc(256, sizeof *im->pal);
		im->index = malloc(npix);
		im->nch = ntrans > 0 ? 4 : 3;
		im->pix = malloc(npix * im->nch * sizeof *im->pix);
		if (!im->pal || !im->index || !im->pix)
			return false;
		for (int i = 0; i < 256; i++) {
			if (i < nplte) {
				im->pal[i][0] = plte[i].red / 255.0f;
				im->pal[i][1] = plte[i].green / 255.0f;
				im->pal[i][2] = plte[i].blue / 255.0f;
			}
			im->pal[i][3] = i < ntrans ? trans[i] / 255.0f : 1.0f;
		}
		im->npal = nplte;
		for (size_t i = 0; i < npix; i++) {
			unsigned k = r->raw[i];
			im->index[i] = (unsigned char)k;
			for (int c = 0; c < im->nch; c++)
				im->pix[i * im->nch + c] = im->pal[k][c];
		}
		return true;
	}
	im->nch = fch;
	im->pix = malloc(npix * fch * sizeof *im->pix);
	if (!im->pix)
		return false;
	size_t ns = npix * fch;
	if (bits == 16)
		for (size_t i = 0; i < ns; i++)
			im->pix[i] = (float)(r->raw[2 * i] << 8 | r->raw[2 * i + 1]) / 65535.0f;
	else
		for (size_t i = 0; i < ns; i++)
			im->pix[i] = (float)r->raw[i] / 255.0f;
	return true;
}

int img_png_read(const char *path, ImgImage *out, char *err, size_t errlen)
{
	Reader r = {0};
	memset(out, 0, sizeof *out);
	r.f = fopen(path, "rb");
	if (!r.f) {
		snprintf(err, errlen, "cannot read '%s': %s", path, strerror(errno));
		return -1;
	}
	unsigned char sig[8];
	if (fread(sig, 1, 8, r.f) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
		fclose(r.f);
		snprintf(err, errlen, "cannot read '%s': not a PNG file", path);
		return -1;
	}
	r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r.err, on_error, on_warning);
	if (r.png)
		r.info = png_create_info_struct(r.png);
	if (!r.png || !r.info) {
		reader_free(&r);
		snprintf(err, errlen, "cannot read '%s': out of memory", path);
		return -1;
	}
	if (setjmp(png_jmpbuf(r.png))) {
		snprintf(err, errlen, "cannot read '%s': %s", path,
		         r.err.msg[0] ? r.err.msg : "bad PNG file");
		reader_free(&r);
		return -1;
	}
	png_init_io(r.png, r.f);
	png_set_sig_bytes(r.png, 8);
	png_set_user_limits(r.png, 65535, 65535);
	png_read_info(r.png, r.info);
	png_uint_32 w, h;
	int bits, color, interlace;
	png_get_IHDR(r.png, r.info, &w, &h, &bits, &color, &interlace, NULL, NULL);
	if ((size_t)w * h > IMG_MAX_PIXELS)
		png_error(r.png, "image too large");
	r.im.w = (int)w;
	r.im.h = (int)h;
	r.im.bits = bits;

	/* What the file says of its encoding: sRGB wins over gAMA. */
	int intent;
	double gama;
	if (png_get_sRGB(r.png, r.info, &intent)) {
		r.im.transfer = IMG_TRANSFER_SRGB;
		r.im.file_gamma = 2.2;
	} else if (png_get_gAMA(r.png, r.info, &gama) && gama > 0) {
		r.im.transfer = IMG_TRANSFER_POWER;
		r.im.file_gamma = 1.0 / gama;
	}

	/* Samples of fewer than 8 bits become bytes: palette indices as they
	 * are, grey scaled to 0..255; a tRNS colour key becomes alpha. */
	if (bits < 8) {
		if (color == PNG_COLOR_TYPE_PALETTE)
			png_set_packing(r.png);
		else
			png_set_expand_gray_1_2_4_to_8(r.png);
		r.im.bits = 8;
	}
	if (color != PNG_COLOR_TYPE_PALETTE && png_get_valid(r.png, r.info, PNG_INFO_tRNS))
		png_set_tRNS_to_alpha(r.png);
	if (interlace != PNG_INTERLACE_NONE)
		png_set_interlace_handling(r.png);
	png_read_update_info(r.png, r.info);
	int fch = png_get_channels(r.png, r.info);
	size_t rowbytes = png_get_rowbytes(r.png, r.info);
	r.raw = malloc(rowbytes * h);
	r.rows = malloc(h * sizeof *r.rows);
	if (!r.raw || !r.rows)
		png_error(r.png, "out of memory");
	for (png_uint_32 y = 0; y < h; y++)
		r.rows[y] = r.raw + y * rowbytes;
	png_read_image(r.png, r.rows);
	png_read_end(r.png, NULL);
	if (!unpack(&r, color, r.im.bits, fch))
		png_error(r.png, "out of memory");
	*out = r.im;
	memset(&r.im, 0, sizeof r.im);
	reader_free(&r);
	return 0;
}
