/* parse_spline.h: `spline { }` and S(t) (parse_spline.c). */
#ifndef SNELL_PARSE_SPLINE_H
#define SNELL_PARSE_SPLINE_H

#include "lang/directive.h"
#include "geometry/spline.h"

/* After the keyword `spline` (kw): the block, as a spline in the scene arena. */
const Spline *parse_spline(Parse *p, const PTok *kw);
/* After an identifier naming spline s: "(" t [ "," kind ] ")", evaluated
 * now into *out (a vector of the spline's components). */
void parse_spline_call(Parse *p, const PTok *id, const Spline *s, Value *out);

#endif
