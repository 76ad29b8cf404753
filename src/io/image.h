/* image.h: image files, written and read. The one interface to them:
 * behind it PNG goes through libpng, PPM/PGM through snell's own code, and
 * every other format through OpenImageIO, in a module of its own
 * (snell-oiio.so) that is loaded only when such a file is written or read,
 * so that a program using this plain C interface does not pay
 * OpenImageIO's load time for a PNG. */
#ifndef SNELL_IMAGE_H
#define SNELL_IMAGE_H

#include <stdbool.h>
#include <stddef.h>

typedef enum { IMG_PNG, IMG_PPM, IMG_TGA, IMG_EXR, IMG_HDR } ImgType;
/* Kinds img_load also reads that snell never writes. */
enum { IMG_IN_GIF = 16, IMG_IN_POT };

/* Guess the type from a file name's extension; -1 if unknown. */
int img_type_from_name(const char *path);
const char *img_type_extension(ImgType t);   /* ".png", ... */
/* Whether writing this type loads OpenImageIO (TGA, EXR, HDR). */
bool img_type_needs_module(int type);

/* Write w*h pixels of nch floats each, top row first: 3 (RGB) or 4
 * (RGBA); PNG also takes 1 (grey) and 2 (grey, alpha).
 * Integer types (PNG, PPM, TGA) take values already in file encoding and
 * quantise them as q = floor(clamp(v,0,1)*max + 0.5) with max = 2^bits-1
 * (bits 8 or 16); EXR and HDR store the floats as they are (linear).
 * The file is written to a temporary name in the same folder and renamed
 * over `path` only when complete, so a failure never leaves a partial file
 * or clobbers an existing one. Returns 0, or -1 with a message in err. */
int img_write(const char *path, ImgType type, int bits, int w, int h, int nch,
              const float *pix, char *err, size_t errlen);
/* img_write, also recording the file's transfer curve in a PNG the way
 * POV-Ray does: gamma <= 0 means sRGB (sRGB and gAMA chunks), otherwise a
 * power curve (gAMA 1/gamma; 1.0 = linear). Other types ignore it. path
 * "-" writes to standard output. img_write is this with gamma 0. */
int img_write_gamma(const char *path, ImgType type, int bits, int w, int h, int nch,
                    const float *pix, double gamma, char *err, size_t errlen);

/* Start loading OpenImageIO on a thread of its own, for an img_write of
 * a type that needs it to come; it overlaps whatever the caller does next, and img_write (called
 * from the same thread) joins it. Without this, the first img_write or
 * img_read loads it on the spot.
 * A failure to load is reported by img_write/img_read ("cannot load the
 * OpenImageIO bridge (PATH: reason)"). */
void img_preload(void);
/* Join the thread img_preload started, if no img_write has. A program
 * that called img_preload must call this before it exits: exit() would
 * run the exit handlers that the libraries loaded so far have registered,
 * destructors among them, while the rest are still being initialised. */
void img_preload_wait(void);
/* CPU seconds spent loading OpenImageIO so far (0 if it was not loaded):
 * benchmarks take it off a render's CPU time (after img_preload_wait). */
double img_load_cpu_s(void);
/* Whether that thread is still loading (so img_preload_wait would block). */
bool img_preload_busy(void);

/* An image file as read: what the file holds, before any gamma, map or
 * palette rule of the scene's is applied. */
typedef enum { IMG_TRANSFER_NONE, IMG_TRANSFER_SRGB, IMG_TRANSFER_POWER } ImgTransfer;
typedef struct {
	int w, h;
	int nch;                   /* 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA */
	float *pix;                /* w*h*nch samples, top row first; integer files 0..1 */
	int bits;                  /* bits per sample in the file (32: floats) */
	bool linear;               /* a float format (EXR, HDR): linear values, may exceed 1 */
	/* A palette image also keeps each pixel's index and the palette
	 * (pix holds the colours, with alpha when the palette has any). */
	int npal;
	unsigned char *index;      /* w*h, NULL without a palette */
	float (*pal)[4];           /* npal RGBA */
	/* The encoding the file declares: an sRGB chunk, or a gAMA value g
	 * (decoding gamma 1/g in file_gamma). */
	ImgTransfer transfer;
	double file_gamma;
} ImgImage;

/* Read an image file. `type` IMG_PNG reads it through libpng, and IMG_PPM
 * (PPM or PGM), IMG_TGA, IMG_IN_GIF and IMG_IN_POT (POV-Ray's 16-bit
 * height GIF, read as 16-bit grey) through snell's own readers, and
 * nothing else is tried; -1 goes by the contents: PNG, GIF and PNM as
 * those, anything else through OpenImageIO (loaded then). Returns 0, or -1 with "cannot read 'PATH':
 * why" in err (*im then empty). */
int img_load(const char *path, int type, ImgImage *im, char *err, size_t errlen);
void img_image_free(ImgImage *im);

/* Read any image as floats (integer formats scaled to 0..1, no colour
 * conversion, palettes expanded). Returns a malloc'd buffer the caller
 * frees, or NULL with a message in err. */
float *img_read(const char *path, int *w, int *h, int *nch, char *err, size_t errlen);

#endif
