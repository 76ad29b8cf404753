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
/* interpolate: 0 none, 2 bilinear, 3 bicubic, 4 normalised distance; any
 * other value (only an image_map refuses them) weighs the four pixels 0 */
enum { IMAP_NEAREST = 0, IMAP_BILINEAR = 2, IMAP_BICUBIC = 3, IMAP_NORMDIST = 4 };
/* What an image_pattern's value is: the grey, or the alpha (POV-Ray's
 * use_index also gives the grey there) */
enum { IMAP_USE_COLOUR, IMAP_USE_INDEX, IMAP_USE_ALPHA };

/* The pixels: w*h of r, g, b, filter, transmit, top row first. */
typedef struct ImagePixels {
	int w, h;
	float *px;
	bool premultiplied;            /* colours stored multiplied by 1 - transmit */
	bool has_alpha;                /* the file had an alpha channel (image_pattern's use_alpha) */
	const unsigned char *index;    /* w*h palette indices (bump maps), NULL without a palette */
} ImagePixels;

typedef struct ImageMap {
	const ImagePixels *img;
	int map_type;                  /* IMAP_*; any other value maps as planar */
	int interpolate;               /* IMAP_NEAREST ... */
	bool once;
	int use;                       /* a bump map's or image_pattern's IMAP_USE_*
	                                * (a bump map: colour or index heights) */
	int nmats;                     /* a material map's textures */
	/* `repeat`: the image's size in pixels times the repeat factors, in
	 * single precision as POV-Ray keeps it (0: the image's own size);
	 * `offset`: minus the offset times the size in pixels */
	float width, height;
	double off_u, off_v;
} ImageMap;

/* The colour at pattern-space point p; off the image (once) a clear white. */
Colour image_map_eval(const ImageMap *m, Vec3 p);

/* A bump map (POV-Ray's bump_map): the unit normal n bent by the slope of
 * the image's greys (or palette indices) around pattern point p, scaled by
 * amount (bump_size); n unchanged off a `once` image. */
Vec3 image_map_bump(const ImageMap *m, Vec3 p, Vec3 n, double amount);

/* A material map's texture at pattern point p: the palette index, or the
 * red channel times 255 without a palette, taken modulo the number of
 * textures as POV-Ray takes it (an index equal to that number picks the
 * last); texture 0 off a `once` image. */
int image_map_material(const ImageMap *m, Vec3 p);

/* An image_pattern's value at pattern point p, in [0, 1]: the grey of the
 * (interpolated) pixel, or with use_alpha its transmit (its red without
 * an alpha channel); 0 off a `once` image. */
double image_map_pattern(const ImageMap *m, Vec3 p);

/* Could the map give a colour with filter or transmit? */
bool image_map_can_transmit(const ImageMap *m);

#endif
