/* focal.h: focal blur, POV-Ray's TraceRayWithFocalBlur (focal.c). */
#ifndef SNELL_FOCAL_H
#define SNELL_FOCAL_H

#include <stdbool.h>
#include "geometry/scene.h"
#include "trace/trace.h"

typedef struct FocalBlur FocalBlur;

/* NULL when the camera has no focal blur (aperture 0 or no samples), or
 * when out of memory (*failed is then set). */
FocalBlur *focal_new(const Camera *c, bool *failed);
void focal_free(FocalBlur *fb);

/* One image sample at (x, y) through the lens: up to blur_samples rays,
 * stopping early once the confidence test passes; a pure function of the
 * sample position. */
Colour focal_sample(const FocalBlur *fb, const Tracer *tr, const Camera *c, double x, double y,
                    int w, int h, Stats *st);

#endif
