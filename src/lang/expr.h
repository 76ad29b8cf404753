/* expr.h: numeric, vector, colour and string expressions (pov-semantics
 * §12.2, §9.1, §9.5). */
#ifndef SNELL_EXPR_H
#define SNELL_EXPR_H

#include "lang/directive.h"

/* The whole grammar (conditional, logical, relational): inside parentheses
 * and #if/#while/#switch conditions. */
void expr_full(Parse *p, Value *out);
/* The `add` level only: #declare right-hand sides and keyword arguments. */
void expr_add(Parse *p, Value *out);

/* A float used as a count, index or length: truncated toward zero and held
 * inside +-2^30 (NaN gives 0), so that 1e60 or inf is a large number that
 * fails a range check later, never an undefined conversion or an overflow
 * in the arithmetic that follows. */
static inline int expr_to_int(double v)
{
	if (!(v == v))
		return 0;
	if (v > 1073741823.0)
		return 1073741823;
	if (v < -1073741824.0)
		return -1073741824;
	return (int)v;
}

double expr_float(Parse *p);                 /* add level, must be a float */
Vec3 expr_vector(Parse *p);                  /* add level, float or vector promoted to 3 */
void expr_vector_n(Parse *p, double *v, int n);  /* promoted/padded to n components */
Colour expr_colour(Parse *p);                /* colour context: keywords, overrides, bare float quirk */
char *expr_string(Parse *p);                 /* parse-arena string */
/* '(' full expression ')' as a float, for directives. */
double expr_paren_float(Parse *p);

/* The kind of value the identifier at the next token names (an array's
 * element kind when it is indexed there); VAL_NONE if not an identifier. */
ValKind expr_ident_kind(Parse *p);
/* Does a string expression start here? */
bool expr_starts_string(Parse *p);
/* Is the next token the start of a colour (keyword or colour-valued identifier)? */
bool expr_starts_colour(Parse *p);

/* Promote a numeric value to a colour the POV-Ray way (float -> all 5). */
Colour val_to_colour(const Value *v);
/* Decode a string literal's escapes (§12.1) into the parse arena. */
char *expr_decode_string(Parse *p, const Token *t);

/* POV-Ray's seed()/rand() streams. */
int expr_seed(Parse *p, int seed);
double expr_rand(Parse *p, int stream, SrcLoc at);

/* An identifier whose #declare was kept lazy is used at `use`: inside a
 * declaration that can be kept lazy too, unwind to it; else the error
 * "`X` uses `kw` (declared at ...), which is not supported yet". */
_Noreturn void expr_lazy_used(Parse *p, const Lazy *lz, const Token *use);

#endif
