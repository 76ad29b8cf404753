/* pavement.h: POV-Ray 3.7's pavement pattern. */
#ifndef SNELL_PAVEMENT_H
#define SNELL_PAVEMENT_H

#include "geometry/scene.h"

/* The pattern's value at q (in pattern space), 0 inside a tile, 1 on its
 * border; 0 everywhere for parameters pavement_shapes refuses. */
double pavement_value(const Pigment *p, Vec3 q);

/* How many shapes (values of `pattern`) there are of `tiles` tiles with
 * `sides` sides: -1 for a number of sides other than 3, 4 and 6, 0 for a
 * number of tiles out of range (1 to 6, for hexagons 1 to 5). */
int pavement_shapes(int sides, int tiles);

#endif
