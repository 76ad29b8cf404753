/* tile.h: partial renders as tiles that know where they sit, and the
 * stitching of tiles back into the picture. */
#ifndef SNELL_TILE_H
#define SNELL_TILE_H

#include <stddef.h>
#include "io/options.h"
#include "geometry/scene.h"

/* Write the window x0..x1, y0..y1 (0-based, inclusive) of a full-size
 * render (rgbt as render_image makes it, w*h pixels) to o->output as a
 * PNG tile: only the window's pixels, an oFFs chunk with its offset and a
 * tEXt chunk "snell-tile" with the full size and the render's identity.
 * Returns 0 or -1 with a message in err. */
int tile_write(const Options *o, const Settings *s, const float *rgbt, int w, int h,
               int x0, int x1, int y0, int y1, char *err, size_t errlen);

/* Put tiles together into `out`, which is then byte for byte the file a
 * single render would have written. Tiles that are not snell's, come from
 * different renders, overlap or leave pixels uncovered are errors.
 * Returns 0 or -1 with a message in err. */
int tile_stitch(const char *out, char *const *tiles, int ntiles, char *err, size_t errlen);

#endif
