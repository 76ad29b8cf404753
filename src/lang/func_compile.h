/* func_compile.h: `function { ... }` bodies -> compiled programs
 * (geometry/function.h), and calls of them from scene expressions. */
#ifndef SNELL_FUNC_COMPILE_H
#define SNELL_FUNC_COMPILE_H

#include "lang/directive.h"
#include "geometry/function.h"

/* After the keyword `function` (kw): [ "(" params ")" ] "{" body "}".
 * `name` (may be NULL) is the declared name, for messages. The program
 * lives in the scene arena. Features snell lacks (pigment functions, ...)
 * go through parse_unsupported, so a #declare of one stays lazy. */
const FnProg *fnc_parse(Parse *p, const PTok *kw, const char *name);
/* The same without a parameter list (isosurface, patterns): x, y, z. */
const FnProg *fnc_parse_xyz(Parse *p, const PTok *kw);

/* After an identifier naming function f: "(" args ")", evaluated now into
 * *out (a float, or a vector for a transform function). */
void fnc_call(Parse *p, const PTok *id, const FnProg *f, Value *out);

#endif
