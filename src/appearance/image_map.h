/* image_map.h: a picture wrapped onto space, as POV-Ray's image_map does.
 *
 * The language reads the file (through io) and fills an ImageMap with
 * colours already in the scene's working space, one five-channel value per
 * pixel (palette filter/transmit and `filter all`/`transmit all` folded
 * in); this file only looks them up. The image lives in the scene arena
 * and may be shared by any number of pigments.
 */
#ifndef SNELL_IMAGE_MAP_H
#define SNELL_IMAGE_MAP_H

#include <stdbool.h>
#include "geometry/scene.h"

enum { IMAP_PLANAR = 0, IMAP_SPHERICAL = 1, IMAP_CYLINDRICAL = 2, IMAP_TORUS = 5 };
enum { IMAP_NEAREST = 0, IMAP_BILINEAR = 2, IMAP_BICUBIC = 3, IMAP_NORMDIST = 4 };

/* The pixels: w*h of r, g, b, filter, transmit, top row first. */
typedef struct ImagePixels {
	int w, h;
	float *px;
	bool premultiplied;            /* colours stored multiplied by 1 - transmit */
} ImagePixels;

typedef struct ImageMap {
	const ImagePixels *img;
	int map_type;                  /* IMAP_* */
	int interpolate;               /* IMAP_NEAREST ... */
	bool once;
} ImageMap;

/* The colour at pattern-space point p; off the image (once) a clear white. */
Colour image_map_eval(const ImageMap *m, Vec3 p);

/* Could the map give a colour with filter or transmit? */
bool image_map_can_transmit(const ImageMap *m);

#endif
