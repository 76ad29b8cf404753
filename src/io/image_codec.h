/* image_codec.h: what image.c shares with the format modules inside io/
 * (image_png.c for libpng, image_pnm.c for the hand-written PPM/PGM,
 * image_gif.c and image_tga.c for the palette formats read by hand).
 * Nothing outside io/ includes this: image.h is the interface.
 *
 * Encoders fill a growable byte buffer in memory; image.c puts the bytes
 * on disk atomically. Every encoder quantises with the same rule.
 */
#ifndef SNELL_IMAGE_CODEC_H
#define SNELL_IMAGE_CODEC_H

#include <stdbool.h>
#include <stddef.h>
#include "io/image.h"

/* The largest image the hand-written and libpng readers take: 2^28 pixels
 * (4 GB as float RGBA). A header asking for more is refused before any
 * allocation; a real scene's maps are far smaller. */
#define IMG_MAX_PIXELS ((size_t)1 << 28)

/* A file being encoded: n bytes at p, room for cap. */
typedef struct {
	unsigned char *p;
	size_t n, cap;
} ImgBytes;

/* Append n bytes; false (b unchanged) when memory runs out. */
bool imgbytes_put(ImgBytes *b, const void *bytes, size_t n);
void imgbytes_free(ImgBytes *b);

/* q = floor(clamp(v,0,1)*max + 0.5), NaN as 0 (image.h's rule). */
unsigned img_quantise(float v, unsigned max);

/* A palette image's pixels (GIF, colour-mapped TGA): RGB, or RGBA when some
 * of the npal entries is not opaque, each looked up from the pixel's index.
 * false: out of memory. */
bool img_expand_palette(ImgImage *im, const unsigned char *index, const float (*pal)[4], int npal,
                        size_t npix);

/* Encoder results besides 0 (image_bridge.h's encode uses the same). */
enum { IMGC_FAILED = -1, IMGC_OUT_OF_MEMORY = -2 };

/* PNG through libpng: nch 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA),
 * bits 8 or 16, tagged as img_write_gamma says. Returns 0 or an IMGC_
 * code with a reason in why (IMGC_FAILED). */
int img_png_encode(ImgBytes *out, int bits, int w, int h, int nch, const float *pix,
                   double gamma, char *why, size_t whylen);
/* Binary PPM (P6) of the first three channels, 8 or 16 bits. */
int img_pnm_encode(ImgBytes *out, int bits, int w, int h, int nch, const float *pix);

/* Readers: fill *im (image.h) or return -1 with the whole message
 * ("cannot read 'PATH': why") in err. */
int img_png_read(const char *path, ImgImage *im, char *err, size_t errlen);
/* Binary and plain PPM and PGM (P2, P3, P5, P6). 1 when the file is not a
 * PNM file at all (nothing reported), so the caller can try another. */
int img_pnm_read(const char *path, ImgImage *im, char *err, size_t errlen);
/* GIF with its palette (image_gif.c); pot: POV-Ray's 16-bit height file,
 * a GIF whose halves hold each height's high and low byte. */
int img_gif_read(const char *path, bool pot, ImgImage *im, char *err, size_t errlen);
/* Targa, colour-mapped ones with their palette (image_tga.c). */
int img_tga_read(const char *path, ImgImage *im, char *err, size_t errlen);

#endif
