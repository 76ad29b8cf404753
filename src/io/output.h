/* output.h: rendered values -> file encoding -> image file. */
#ifndef SNELL_OUTPUT_H
#define SNELL_OUTPUT_H

#include <stddef.h>
#include "io/options.h"
#include "geometry/scene.h"

/* The working gamma a scene renders in, and whether its file output is
 * gamma-encoded at all (pov-semantics §6.1). */
typedef struct {
	bool legacy;                   /* no gamma handling: values written as they are */
	bool srgb;                     /* working space is sRGB (assumed_gamma srgb) */
	double gamma;                  /* working gamma otherwise */
} WorkingGamma;

WorkingGamma output_working_gamma(const Settings *s);

/* The ImgType the options write: +F's, else the output name's, else PNG. */
int output_type(const Options *o);

/* Encode `rgbt` (w*h pixels of r, g, b, transmit) for the options' file
 * type and write it atomically. Returns 0 or -1 with a message in err. */
int output_write(const Options *o, const Settings *s, const float *rgbt, int w, int h,
                 char *err, size_t errlen);

/* Before the scene is read: will the machine hold the render, and can the
 * image and statistics files be created where they are to go? Either
 * failing would otherwise show only after the render (with the image
 * already written). Returns 0 or -1 with a message in err. */
int output_preflight(const Options *o, char *err, size_t errlen);

#endif
