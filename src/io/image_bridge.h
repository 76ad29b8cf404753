/* image_bridge.h: the table image.c finds in the OpenImageIO module.
 *
 * image_oiio.cc is built as a shared module (snell-oiio.so) that snell
 * opens with dlopen when it has an image to write, so that OpenImageIO's
 * load time is not paid at start-up (image.c). The module exports one
 * function, snell_oiio_bridge, returning this table; `version` changes
 * whenever the table does, so a stale module from an older install is
 * refused rather than called wrongly.
 */
#ifndef SNELL_IMAGE_BRIDGE_H
#define SNELL_IMAGE_BRIDGE_H

#include <stddef.h>
#include "io/image.h"

#define IMG_BRIDGE_VERSION 1
#define IMG_BRIDGE_SYMBOL "snell_oiio_bridge"

/* encode's results besides 0 */
enum { IMG_FAILED = -1, IMG_OUT_OF_MEMORY = -2 };

/* Takes the whole encoded file at once; returns 0 or -1 (having recorded
 * its own reason in ctx). */
typedef int (*ImgSink)(void *ctx, const void *bytes, size_t n);

typedef struct {
	int version;
	/* Encode the image as img_write_gamma describes (parameters already
	 * checked) into memory and hand the bytes to sink. Returns 0,
	 * IMG_OUT_OF_MEMORY, IMG_FAILED with a reason in why, or the sink's
	 * -1 (why untouched). */
	int (*encode)(ImgType type, int bits, int w, int h, int nch, const float *pix,
	              double gamma, ImgSink sink, void *ctx, char *why, size_t whylen);
	/* img_read */
	float *(*read)(const char *path, int *w, int *h, int *nch, char *err, size_t errlen);
} ImgBridge;

typedef const ImgBridge *(*ImgBridgeEntry)(void);

#endif
