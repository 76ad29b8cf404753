/* image.h: image files, written and read through OpenImageIO. The C++ that
 * talks to it (image_oiio.cc) is a module of its own, snell-oiio.so, which
 * image.c loads only when a picture is written or read, so that a program
 * using this plain C interface does not pay OpenImageIO's load time at
 * start-up. */
#ifndef SNELL_IMAGE_H
#define SNELL_IMAGE_H

#include <stdbool.h>
#include <stddef.h>

typedef enum { IMG_PNG, IMG_PPM, IMG_TGA, IMG_EXR, IMG_HDR } ImgType;

/* Guess the type from a file name's extension; -1 if unknown. */
int img_type_from_name(const char *path);
const char *img_type_extension(ImgType t);   /* ".png", ... */

/* Write w*h pixels of nch (3 or 4) floats each, top row first.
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

/* Start loading OpenImageIO on a thread of its own, for an img_write to
 * come; it overlaps whatever the caller does next, and img_write (called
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

/* Read any image OpenImageIO knows as floats (integer formats scaled to
 * 0..1, no colour conversion). Returns a malloc'd buffer the caller frees,
 * or NULL with a message in err. */
float *img_read(const char *path, int *w, int *h, int *nch, char *err, size_t errlen);

#endif
