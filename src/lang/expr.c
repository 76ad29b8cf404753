/* expr.c: expressions, by precedence climbing over one operator table.
 *
 * A value is a float, a vector of 2 to 5 components, a colour (always 5:
 * r g b f t) or a string. Binary operators promote as POV-Ray does: a float
 * is copied into every component and a shorter vector is padded with zeros.
 * POV-Ray parses #declare right-hand sides and keyword arguments only at
 * the `add` level, so comparisons there need parentheses; expr_add() stops
 * where POV-Ray stops. Colour contexts add the bare-float quirk: a float
 * written where a colour is expected fills all five channels.
 */
#define _POSIX_C_SOURCE 200809L
#include "lang/expr.h"
#include "lang/keywords.h"
#include "lang/func_compile.h"
#include "lang/parse_spline.h"
#include "lang/parse_api.h"
#include "geometry/bvh.h"
#include "appearance/pattern.h"
#include "appearance/noise.h"

#include <ctype.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* math.h in strict C11 has no M_PI */
static const double POV_PI = 3.14159265358979323846;

enum { MAX_DEPTH = 400 };

static void primary(Parse *p, Value *out);
static void unary(Parse *p, Value *out);
static void postfix(Parse *p, Value *out);

static void set_float(Value *v, double f)
{
	memset(v, 0, sizeof *v);
	v->kind = VAL_FLOAT;
	v->n = 1;
	v->v[0] = f;
}

static bool is_punct(const PTok *t, int c) { return t->t.kind == TK_PUNCT && t->t.code == c; }
static bool is_kw(const PTok *t, int kw) { return t->t.kind == TK_KEYWORD && t->t.code == kw; }
static bool is_numeric(const Value *v)
{
	return v->kind == VAL_FLOAT || v->kind == VAL_VECTOR || v->kind == VAL_COLOUR;
}

static bool take_comma(Parse *p)
{
	if (!is_punct(tok_peek(p), ','))
		return false;
	tok_next(p);
	return true;
}

static void expect(Parse *p, int c, const char *ctx)
{
	PTok t = tok_next(p);
	if (!is_punct(&t, c)) {
		char what[80];
		snprintf(what, sizeof what, "'%c' %s", c, ctx);
		parse_expected(p, &t, what);
	}
}

static void enter(Parse *p, SrcLoc at)
{
	if (++p->depth > MAX_DEPTH)
		diag_error(at, "expression nested too deeply");
	diag_stack_check(at);
}

static void need_numeric(const Value *v, SrcLoc at, const char *what)
{
	if (!is_numeric(v))
		diag_error(at, "%s needs a numeric operand, found %s %s", what, val_kind_article(v->kind),
		           val_kind_name(v->kind));
}

static double need_float(const Value *v, SrcLoc at, const char *what)
{
	if (v->kind != VAL_FLOAT)
		diag_error(at, "%s expects a float, found %s %s", what, val_kind_article(v->kind),
		           val_kind_name(v->kind));
	return v->v[0];
}

/* Bring a and b to the same component count (§9.5). */
static void promote(Value *a, Value *b)
{
	int n = a->n > b->n ? a->n : b->n;
	Value *vs[2] = {a, b};
	for (int k = 0; k < 2; k++) {
		Value *v = vs[k];
		if (v->n == 1)
			for (int i = 1; i < n; i++)
				v->v[i] = v->v[0];
		else
			for (int i = v->n; i < n; i++)
				v->v[i] = 0;
		v->n = n;
	}
	ValKind k = (a->kind == VAL_COLOUR || b->kind == VAL_COLOUR) ? VAL_COLOUR
	          : n > 1 ? VAL_VECTOR : VAL_FLOAT;
	a->kind = b->kind = k;
}

static void arith(Parse *p, Value *a, Value *b, int op, SrcLoc at)
{
	char name[2] = {(char)op, 0};
	need_numeric(a, at, name);
	need_numeric(b, at, name);
	promote(a, b);
	for (int i = 0; i < a->n; i++) {
		switch (op) {
		case '+': a->v[i] += b->v[i]; break;
		case '-': a->v[i] -= b->v[i]; break;
		case '*': a->v[i] *= b->v[i]; break;
		case '/':
			if (b->v[i] == 0) {
				diag_warning(at, "divide by zero");
				a->v[i] = a->v[i] < 0 ? -HUGE_VAL : HUGE_VAL;
			} else {
				a->v[i] /= b->v[i];
			}
			break;
		}
	}
	(void)p;
}

/* The binary operators, by precedence climbing over one table (BINARY_PREC):
 *
 * logical = rel { ( "&" | "|" ) rel } ;
 * rel = add { ( "<" | "<=" | "=" | "!=" | ">=" | ">" ) add } ;
 * add = mul { ( "+" | "-" ) mul } ;
 * mul = unary { ( "*" | "/" ) unary } ;
 *
 * All four are left-associative. One function for the four rules, so that
 * an operand passes through one call and one look at the next token, not
 * one per level. */
enum { PREC_LOGIC = 1, PREC_REL, PREC_ADD, PREC_MUL };

static const unsigned char BINARY_PREC[PUNCT_NE + 1] = {
	['&'] = PREC_LOGIC, ['|'] = PREC_LOGIC,
	['<'] = PREC_REL, ['>'] = PREC_REL, ['='] = PREC_REL,
	[PUNCT_LE] = PREC_REL, [PUNCT_GE] = PREC_REL, [PUNCT_NE] = PREC_REL,
	['+'] = PREC_ADD, ['-'] = PREC_ADD,
	['*'] = PREC_MUL, ['/'] = PREC_MUL,
};

static int binary_prec(const PTok *t)
{
	if (t->t.kind != TK_PUNCT || (unsigned)t->t.code > PUNCT_NE)
		return 0;
	return BINARY_PREC[t->t.code];
}

static void compare(Value *out, const Value *r, const PTok *o)
{
	double a, b;
	if (out->kind == VAL_STRING && r->kind == VAL_STRING) {
		/* strings compare like strcmp(), against 0 */
		a = strcmp(out->str, r->str);
		b = 0;
	} else {
		a = need_float(out, o->t.loc, "a comparison");
		b = need_float(r, o->t.loc, "a comparison");
	}
	bool res = false;
	switch (o->t.code) {
	case '<': res = a < b; break;
	case '>': res = a > b; break;
	case PUNCT_LE: res = a <= b; break;
	case PUNCT_GE: res = a >= b; break;
	case '=': res = fabs(a - b) <= 1e-10; break;
	case PUNCT_NE: res = fabs(a - b) > 1e-10; break;
	}
	set_float(out, res);
}

/* An operand of binary(): a unary. A number or an identifier holding a
 * float, vector or colour (most operands) is read here, as primary()
 * would read it, without the calls down to it. */
static void operand(Parse *p, Value *out)
{
	const PTok *t = tok_peek(p);
	if (p->depth < MAX_DEPTH) {           /* (else primary's depth error) */
		if (t->t.kind == TK_NUMBER) {
			set_float(out, t->t.num);
			tok_next(p);
			postfix(p, out);
			return;
		}
		if (t->t.kind == TK_IDENT && t->sym && is_numeric(&t->sym->val)) {
			*out = t->sym->val;
			tok_next(p);
			postfix(p, out);
			return;
		}
	}
	unary(p, out);
}

/* Operators of precedence min and above, with their operands. */
static void binary(Parse *p, Value *out, int min)
{
	operand(p, out);
	for (;;) {
		int prec = binary_prec(tok_peek(p));
		if (prec < min)           /* (0, not an operator, is below every level) */
			return;
		PTok o = tok_next(p);
		Value r;
		binary(p, &r, prec + 1);
		if (prec >= PREC_ADD) {
			arith(p, out, &r, o.t.code, o.t.loc);
		} else if (prec == PREC_REL) {
			compare(out, &r, &o);
		} else {
			bool a = fabs(need_float(out, o.t.loc, "'&' and '|'")) > 1e-10;
			bool b = fabs(need_float(&r, o.t.loc, "'&' and '|'")) > 1e-10;
			set_float(out, o.t.code == '&' ? (a && b) : (a || b));
		}
	}
}

void expr_add(Parse *p, Value *out)
{
	binary(p, out, PREC_ADD);
}

/* full = logical [ "?" full ":" full ] ; */
void expr_full(Parse *p, Value *out)
{
	SrcLoc at = tok_peek(p)->t.loc;
	enter(p, at);
	binary(p, out, PREC_LOGIC);
	if (is_punct(tok_peek(p), '?')) {
		PTok q = tok_next(p);
		bool c = fabs(need_float(out, q.t.loc, "'?'")) > 1e-10;
		Value a, b;
		expr_full(p, &a);
		expect(p, ':', "in a conditional expression");
		expr_full(p, &b);
		*out = c ? a : b;
	}
	p->depth--;
}

/* unary = ( "-" | "+" | "!" ) unary | primary ; */
static void unary(Parse *p, Value *out)
{
	const PTok *t = tok_peek(p);
	if (is_punct(t, '-') || is_punct(t, '+') || is_punct(t, '!')) {
		PTok o = tok_next(p);
		enter(p, o.t.loc);
		unary(p, out);
		p->depth--;
		if (o.t.code == '-') {
			need_numeric(out, o.t.loc, "unary '-'");
			for (int i = 0; i < out->n; i++)
				out->v[i] = -out->v[i];
		} else if (o.t.code == '!') {
			set_float(out, fabs(need_float(out, o.t.loc, "'!'")) <= 1e-10);
		} else {
			need_numeric(out, o.t.loc, "unary '+'");
		}
		return;
	}
	primary(p, out);
}

/* ---- helpers for the built-in functions ---- */

/* A built-in function's arguments are read as POV-Ray's Parse_Float and
 * Parse_Vector read them, at the `add` level: a comparison needs its own
 * parentheses there, so that `vrotate(x <0, 90, 0>)` is two arguments,
 * and the commas between arguments are optional (Parse_Comma). */
static double float_arg(Parse *p)
{
	Value v;
	SrcLoc at = tok_peek(p)->t.loc;
	expr_add(p, &v);
	return need_float(&v, at, "this argument");
}

/* The one float of sin(), sqrt(), chr(), seed() ... : POV-Ray reads it with
 * Parse_Float_Param, a whole expression within the parentheses, so
 * sin(1 < 2) compares (where pow(1 < 2, 3) does not). */
static double param_arg(Parse *p)
{
	Value v;
	SrcLoc at = tok_peek(p)->t.loc;
	expr_full(p, &v);
	return need_float(&v, at, "this argument");
}

static Vec3 vec_arg(Parse *p)
{
	Value v;
	SrcLoc at = tok_peek(p)->t.loc;
	expr_add(p, &v);
	need_numeric(&v, at, "a vector argument");
	if (v.n == 1)
		return v3(v.v[0], v.v[0], v.v[0]);
	if (v.n == 2)
		v.v[2] = 0;
	return v3(v.v[0], v.v[1], v.v[2]);
}

static char *str_arg(Parse *p)
{
	Value v;
	SrcLoc at = tok_peek(p)->t.loc;
	expr_add(p, &v);
	if (v.kind != VAL_STRING)
		diag_error(at, "expected a string, found %s %s", val_kind_article(v.kind), val_kind_name(v.kind));
	return v.str;
}

static void comma(Parse *p) { take_comma(p); }

static void set_vec(Value *v, Vec3 a)
{
	memset(v, 0, sizeof *v);
	v->kind = VAL_VECTOR;
	v->n = 3;
	v->v[0] = a.x;
	v->v[1] = a.y;
	v->v[2] = a.z;
}

/* One component of POV-Ray's single-precision bounding box: the corner,
 * or the corner plus the length, each rounded to float. */
static double extent_single(double lo, double hi, bool lower)
{
	float corner = (float)lo, len = (float)(hi - lo);
	float r = lower ? corner : corner + len;
	return r;
}

static void set_str(Parse *p, Value *v, const char *s, size_t n)
{
	memset(v, 0, sizeof *v);
	v->kind = VAL_STRING;
	v->str = arena_alloc(&p->arena, n + 1);
	memcpy(v->str, s, n);
}

static Vec3 rotate_vec(Vec3 v, Vec3 deg)
{
	Transform t;
	xf_identity(&t);
	xf_rotate(&t, deg);
	return mat_dir(&t.fwd, v);
}

/* Rotation of v by angle degrees about axis (left-handed, as POV-Ray). */
static Vec3 axis_rotate(Vec3 v, Vec3 axis, double deg)
{
	Vec3 a = v3norm(axis);
	double th = deg * POV_PI / 180, c = cos(th), s = sin(th);
	/* POV-Ray's rotation sense: a positive angle turns x toward y about z,
	 * matching `rotate z*angle`, i.e. Rodrigues' formula as written. */
	Vec3 r = v3add(v3add(v3scale(v, c), v3scale(v3cross(a, v), s)), v3scale(a, v3dot(a, v) * (1 - c)));
	return r;
}

int expr_seed(Parse *p, int seed)
{
	unsigned *rng = realloc(p->rng, (size_t)(p->nrng + 1) * sizeof *rng);
	if (!rng)
		diag_fatal("out of memory");
	p->rng = rng;
	p->rng[p->nrng] = (unsigned)seed;
	return p->nrng++;
}

/* POV-Ray's rand(): a 32-bit linear congruential step, scaled to [0,1]. */
double expr_rand(Parse *p, int stream, SrcLoc at)
{
	if (stream < 0 || stream >= p->nrng)
		diag_error(at, "illegal random number generator %d (use a value returned by seed())", stream);
	p->rng[stream] = p->rng[stream] * 1812433253u + 12345u;
	return (double)p->rng[stream] / 4294967295.0;
}

char *expr_decode_string(Parse *p, const Token *t)
{
	char *out = arena_alloc(&p->arena, (size_t)t->len * 3 + 1);
	int o = 0;
	if (t->len > 255)
		diag_error(t->loc, "string longer than 255 characters");
	for (int i = 0; i < t->len; i++) {
		char c = t->text[i];
		if (c != '\\') {
			out[o++] = c;
			continue;
		}
		if (++i >= t->len)
			diag_error(t->loc, "illegal escape sequence at the end of the string");
		switch (t->text[i]) {
		case 'a': out[o++] = '\a'; break;
		case 'b': out[o++] = '\b'; break;
		case 'f': out[o++] = '\f'; break;
		case 'n': out[o++] = '\n'; break;
		case 'r': out[o++] = '\r'; break;
		case 't': out[o++] = '\t'; break;
		case 'v': out[o++] = '\v'; break;
		case '\'': out[o++] = '\''; break;
		case '"': out[o++] = '"'; break;
		case '\\': out[o++] = '\\'; break;
		case 'u': {
			if (i + 4 > t->len - 1)
				diag_error(t->loc, "illegal escape sequence in string: \\u needs 4 hex digits");
			char hex[5];
			memcpy(hex, t->text + i + 1, 4);
			hex[4] = 0;
			for (int k = 0; k < 4; k++)
				if (!isxdigit((unsigned char)hex[k]))
					diag_error(t->loc, "illegal escape sequence in string: \\u needs 4 hex digits");
			unsigned cp = (unsigned)strtoul(hex, NULL, 16);
			i += 4;
			if (cp < 0x80) {
				out[o++] = (char)cp;
			} else if (cp < 0x800) {
				out[o++] = (char)(0xC0 | (cp >> 6));
				out[o++] = (char)(0x80 | (cp & 0x3F));
			} else {
				out[o++] = (char)(0xE0 | (cp >> 12));
				out[o++] = (char)(0x80 | ((cp >> 6) & 0x3F));
				out[o++] = (char)(0x80 | (cp & 0x3F));
			}
			break;
		}
		default:
			diag_error(t->loc, "illegal escape sequence in string: \\%c", t->text[i]);
		}
	}
	out[o] = 0;
	return out;
}

/* str(v, L, P): like printf's %L.Pf, zero-padded for negative L, default
 * precision for negative P. As in POV-Ray the result holds at most 254
 * characters: a wider L gives "<invalid>", a precision that would not fit
 * falls back to none, and a number too long even then is written as %g.
 * Nothing larger ever reaches printf, which would allocate for the digits.
 * n must be more than 254. */
static void fmt_str(char *buf, size_t n, double v, int l, int prec)
{
	enum { MAX_STR = 254 };
	if (l > MAX_STR || l < -MAX_STR) {
		snprintf(buf, n, "<invalid>");
		return;
	}
	if (prec < 0)
		prec = 6;
	if (prec > MAX_STR)
		prec = 0;
	const char *pad = l < 0 ? "0" : "";
	int w = l < 0 ? -l : l;
	char fmt[32];
	snprintf(fmt, sizeof fmt, "%%%s%d.%df", pad, w, prec);
	if (snprintf(buf, n, fmt, v) <= MAX_STR)
		return;
	snprintf(fmt, sizeof fmt, "%%%s%d.0f", pad, w);
	if (snprintf(buf, n, fmt, v) <= MAX_STR)
		return;
	snprintf(fmt, sizeof fmt, "%%%s%dg", pad, w);
	snprintf(buf, n, fmt, v);
}

static bool file_readable(Parse *p, const char *name)
{
	if (access(name, R_OK) == 0)
		return true;
	char path[2048];
	for (int i = 0; i < p->opt->nlib; i++) {
		snprintf(path, sizeof path, "%s/%s", p->opt->lib_paths[i], name);
		if (access(path, R_OK) == 0)
			return true;
	}
	return false;
}

static Array *array_of(Parse *p, const PTok *t)
{
	if (t->t.kind != TK_IDENT || !t->sym || t->sym->val.kind != VAL_ARRAY)
		parse_expected(p, t, "an array identifier");
	return t->sym->val.ptr;
}

/* builtin = constant | function ;
 * constant = "pi" | "true" | "false" | "yes" | "no" | "on" | "off" | "clock" |
 *     "clock_on" | "version" | "x" | "y" | "z" | "t" | "u" | "v" ;
 * function = ( "abs" | "acos" | "acosh" | "asin" | "asinh" | "atan" | "atanh" | "ceil" |
 *     "cos" | "cosh" | "degrees" | "exp" | "floor" | "int" | "ln" | "log" | "radians" |
 *     "sin" | "sinh" | "sqrt" | "tan" | "tanh" | "seed" | "rand" | "chr" ) "(" full ")"
 *     | ( "strlen" | "asc" | "val" | "strupr" | "strlwr" | "file_exists" | "vlength"
 *     | "vnormalize" ) "(" add ")"
 *     | ( "atan2" | "div" | "mod" | "pow" | "strcmp" | "vdot" | "vcross" | "vrotate" )
 *     "(" add [","] add ")" | ( "max" | "min" | "concat" ) "(" add { "," add } ")"
 *     | "select" "(" add [","] add [","] add [ "," add ] ")"
 *     | "vaxis_rotate" "(" add [","] add [","] add ")" | "str" "(" add [","] add [","] add ")"
 *     | "vstr" "(" add [","] add [","] add [","] add [","] add ")"
 *     | "substr" "(" add [","] add [","] add ")" | "defined" "(" IDENT ")"
 *     | "dimensions" "(" IDENT ")" | "dimension_size" "(" IDENT [","] add ")"
 *     | ( "min_extent" | "max_extent" ) "(" OBJECT_IDENT ")"
 *     | "trace" "(" OBJECT_IDENT [","] add [","] add [ [","] IDENT ] ")"
 *     | "inside" "(" OBJECT_IDENT [","] add ")"
 *     | "vturbulence" "(" add [","] add [","] add [","] add [","] ")" ;
 * (POV-Ray reads sin's and sqrt's one float with Parse_Float_Param, a whole
 * expression; every other argument with Parse_Float or Parse_Vector, at the
 * add level, and Parse_Comma, which takes a comma if there is one.) */
/* The function keywords builtin() knows (each needs its '('). */
static bool is_function(int code)
{
	switch (code) {
	case KW_ABS: case KW_ACOS: case KW_ACOSH: case KW_ASC: case KW_ASIN: case KW_ASINH:
	case KW_ATAN: case KW_ATAN2: case KW_ATANH: case KW_CEIL: case KW_CHR: case KW_CONCAT:
	case KW_COS: case KW_COSH: case KW_DEFINED: case KW_DEGREES: case KW_DIMENSIONS:
	case KW_DIMENSION_SIZE: case KW_DIV: case KW_EXP: case KW_FILE_EXISTS: case KW_FLOOR:
	case KW_INT: case KW_LN: case KW_LOG: case KW_MAX: case KW_MIN: case KW_MOD: case KW_POW:
	case KW_RADIANS: case KW_RAND: case KW_SEED: case KW_SELECT: case KW_SIN: case KW_SINH:
	case KW_SQRT: case KW_STR: case KW_STRCMP: case KW_STRLEN: case KW_STRLWR: case KW_STRUPR:
	case KW_SUBSTR: case KW_TAN: case KW_TANH: case KW_VAL: case KW_VAXIS_ROTATE: case KW_VCROSS:
	case KW_VDOT: case KW_VLENGTH: case KW_VNORMALIZE: case KW_VROTATE: case KW_VSTR:
	case KW_MIN_EXTENT: case KW_MAX_EXTENT: case KW_TRACE: case KW_INSIDE: case KW_VTURBULENCE:
		return true;
	}
	return false;
}

/* Could this token begin a vector component? Needed because the commas
 * between components are optional. */
static bool starts_component(const PTok *t)
{
	switch (t->t.kind) {
	case TK_NUMBER: case TK_IDENT: return true;
	case TK_PUNCT: return t->t.code == '(' || t->t.code == '<' || t->t.code == '-' ||
	                      t->t.code == '+' || t->t.code == '!';
	case TK_KEYWORD: break;
	default: return false;
	}
	switch (t->t.code) {
	case KW_PI: case KW_TRUE: case KW_YES: case KW_ON: case KW_FALSE: case KW_NO: case KW_OFF:
	case KW_CLOCK: case KW_CLOCK_ON: case KW_VERSION: case KW_X: case KW_Y: case KW_Z:
	case KW_U: case KW_V: case KW_T:
	case KW_RGB: case KW_RGBF: case KW_RGBT: case KW_RGBFT:
	case KW_SRGB: case KW_SRGBF: case KW_SRGBT: case KW_SRGBFT:
	case KW_COLOR: case KW_COLOUR:
		return true;
	}
	return is_function(t->t.code) || !kw_supported(t->t.code);
}

/* The declared object an identifier names (trace, inside). Its shapes
 * may read patterns (an isosurface of f_noise3d), which need the noise
 * tables now. */
static const Object *object_arg(Parse *p)
{
	PTok t = tok_next(p);
	Value *v = parse_ident_value(p, &t, VAL_OBJECT);
	if (!v)
		parse_expected(p, &t, "an object identifier");
	if (p->uses_noise)
		pattern_set_globals(p->scene->settings.noise_generator, p->scene->settings.number_of_waves);
	return v->ptr;
}

/* trace(OBJECT, origin, direction [, VECTOR_IDENT]), after its '(': the
 * nearest point where the ray from origin along the (normalised)
 * direction meets the object, at a distance of 1e-4 or more (POV-Ray's
 * MIN_ISECT_DEPTH), else <0,0,0>. The optional identifier, which must
 * already hold a vector as in POV-Ray, gets the geometric normal there
 * (outward, flipped for an inverse object; <0,0,0> on a miss). */
static void scene_trace(Parse *p, Value *out)
{
	const Object *o = object_arg(p);
	parse_optional_comma(p);
	Vec3 org = vec_arg(p);
	parse_optional_comma(p);
	Vec3 dir = vec_arg(p);
	parse_optional_comma(p);
	Value *nv = NULL;
	const PTok *t = tok_peek(p);
	if (t->t.kind == TK_IDENT) {
		PTok id = tok_next(p);
		nv = parse_ident_value(p, &id, VAL_VECTOR);
		if (!nv || nv->n != 3)
			diag_error(id.t.loc, "trace's fourth argument must be an identifier that holds a vector "
			           "(declare it first); it receives the normal");
	}
	Vec3 hit = v3(0, 0, 0), n = v3(0, 0, 0);
	double len = v3len(dir);
	if (len > 0) {
		Ray r = {org, v3scale(dir, 1.0 / len)};
		Isect h[ISECT_MAX];
		int k = object_intersect(o, &r, 1e-4, INFINITY, h, ISECT_MAX, NULL);
		int best = -1;
		for (int i = 0; i < k; i++)
			if (best < 0 || h[i].t < h[best].t)
				best = i;
		if (best >= 0) {
			hit = v3add(r.o, v3scale(r.d, h[best].t));
			n = object_normal(&h[best]);
			/* POV-Ray inverts what a difference subtracts and the members
			 * of an inverse CSG, and trace() flips an inverted primitive's
			 * normal; snell keeps those members as they are, so flip here */
			bool flip = false;
			for (const Object *c = h[best].obj; c != o && c->parent; c = c->parent) {
				const Object *up = c->parent;
				if (up->inverse)
					flip = !flip;
				if (up->csg == CSG_DIFFERENCE && up->children[0] != c)
					flip = !flip;
			}
			if (flip)
				n = v3neg(n);
		}
	}
	if (nv) {
		nv->v[0] = n.x;
		nv->v[1] = n.y;
		nv->v[2] = n.z;
	}
	set_vec(out, hit);
}

/* A built-in function or constant keyword. */
static void builtin(Parse *p, const PTok *kw, Value *out)
{
	SrcLoc at = kw->t.loc;
	int code = kw->t.code;
	double a, b;
	Vec3 va, vb;
	switch (code) {
	case KW_PI: set_float(out, POV_PI); return;
	case KW_TRUE: case KW_YES: case KW_ON: set_float(out, 1); return;
	case KW_FALSE: case KW_NO: case KW_OFF: set_float(out, 0); return;
	case KW_CLOCK: set_float(out, p->opt->frame.clock); return;
	case KW_CLOCK_ON: set_float(out, p->opt->frame.clock_on); return;
	case KW_VERSION: set_float(out, p->lang_version); return;
	case KW_X: set_vec(out, v3(1, 0, 0)); return;
	case KW_Y: set_vec(out, v3(0, 1, 0)); return;
	case KW_Z: set_vec(out, v3(0, 0, 1)); return;
	case KW_U: case KW_V:
		memset(out, 0, sizeof *out);
		out->kind = VAL_VECTOR;
		out->n = 2;
		out->v[code == KW_U ? 0 : 1] = 1;
		return;
	case KW_T:
		memset(out, 0, sizeof *out);
		out->kind = VAL_VECTOR;
		out->n = 4;
		out->v[3] = 1;
		return;
	}
	if (!is_punct(tok_peek(p), '(') && !is_function(code)) {
		/* `sphere { 0, pigment {...} }`: not a call, but a keyword that
		 * has no value */
		if (!kw_supported(code))
			parse_unsupported(p, &kw->t);
		parse_expected(p, kw, "a numeric expression");
	}
	expect(p, '(', "after a function name");
	switch (code) {
	case KW_ABS: set_float(out, fabs(param_arg(p))); break;
	case KW_ACOS: case KW_ASIN:
		a = param_arg(p);
		if (a < -1 || a > 1) {
			diag_warning(at, "argument of %s outside [-1,1], clamped", kw_name(code));
			a = a < -1 ? -1 : 1;
		}
		set_float(out, code == KW_ACOS ? acos(a) : asin(a));
		break;
	case KW_ACOSH: set_float(out, acosh(param_arg(p))); break;
	case KW_ASINH: set_float(out, asinh(param_arg(p))); break;
	case KW_ATAN: set_float(out, atan(param_arg(p))); break;
	case KW_ATANH: set_float(out, atanh(param_arg(p))); break;
	case KW_ATAN2:
		a = param_arg(p); comma(p); b = float_arg(p);
		if (a == 0 && b == 0)
			diag_error(at, "domain error in atan2(0, 0)");
		set_float(out, atan2(a, b));
		break;
	case KW_CEIL: set_float(out, ceil(param_arg(p))); break;
	case KW_FLOOR: set_float(out, floor(param_arg(p))); break;
	case KW_INT: set_float(out, trunc(param_arg(p))); break;
	case KW_COS: set_float(out, cos(param_arg(p))); break;
	case KW_COSH: set_float(out, cosh(param_arg(p))); break;
	case KW_SIN: set_float(out, sin(param_arg(p))); break;
	case KW_SINH: set_float(out, sinh(param_arg(p))); break;
	case KW_TAN: set_float(out, tan(param_arg(p))); break;
	case KW_TANH: set_float(out, tanh(param_arg(p))); break;
	case KW_DEGREES: set_float(out, param_arg(p) * 180 / POV_PI); break;
	case KW_RADIANS: set_float(out, param_arg(p) * POV_PI / 180); break;
	case KW_EXP: set_float(out, exp(param_arg(p))); break;
	case KW_LN: case KW_LOG:
		a = param_arg(p);
		if (a <= 0)
			diag_error(at, "%s of %g is not defined", kw_name(code), a);
		set_float(out, code == KW_LN ? log(a) : log10(a));
		break;
	case KW_SQRT:
		a = param_arg(p);
		if (a < 0)
			diag_error(at, "sqrt of the negative number %g", a);
		set_float(out, sqrt(a));
		break;
	case KW_DIV:
		a = param_arg(p); comma(p); b = float_arg(p);
		if (b == 0) {
			diag_warning(at, "divide by zero");
			set_float(out, HUGE_VAL);
		} else {
			set_float(out, trunc(a / b));
		}
		break;
	case KW_MOD:
		a = float_arg(p); comma(p); b = float_arg(p);
		if (b == 0) {
			diag_warning(at, "divide by zero");
			set_float(out, HUGE_VAL);
		} else {
			set_float(out, fmod(a, b));
		}
		break;
	case KW_POW:
		a = float_arg(p); comma(p); b = float_arg(p);
		if (a == 0 && b == 0)
			diag_error(at, "pow(0, 0) is not defined");
		set_float(out, pow(a, b));
		break;
	case KW_MAX: case KW_MIN: {
		a = float_arg(p);
		/* (one argument is enough: max(5) is 5 in POV-Ray) */
		while (is_punct(tok_peek(p), ',')) {
			tok_next(p);
			b = float_arg(p);
			a = code == KW_MAX ? fmax(a, b) : fmin(a, b);
		}
		set_float(out, a);
		break;
	}
	case KW_SEED: {
		/* POV-Ray converts the seed as x86 does: outside int's range the
		 * result is INT_MIN (and seeds that far out are rare) */
		a = param_arg(p);
		set_float(out, expr_seed(p, a > -2147483649.0 && a < 2147483648.0 ? (int)a : INT_MIN));
		break;
	}
	case KW_RAND: set_float(out, expr_rand(p, expr_to_int(param_arg(p)), at)); break;
	case KW_SELECT: {
		double c = float_arg(p);
		Value v1, v2, v3v;
		comma(p); expr_add(p, &v1);
		comma(p); expr_add(p, &v2);
		if (is_punct(tok_peek(p), ',')) {
			tok_next(p);
			expr_add(p, &v3v);
			*out = c < 0 ? v1 : c == 0 ? v2 : v3v;
		} else {
			*out = c < 0 ? v1 : v2;
		}
		break;
	}
	case KW_DEFINED: {
		Token id = tok_raw_next(p);
		Sym *s = id.kind == TK_IDENT ? sym_lookup(&p->syms, id.text, id.len) : NULL;
		bool def = s && s->val.kind != VAL_NONE;
		if (def && s->val.kind == VAL_ARRAY && tok_raw_is(p, '['))
			def = dir_array_element(p, s, &id)->kind != VAL_NONE;
		set_float(out, def);
		break;
	}
	case KW_DIMENSIONS: {
		PTok t = tok_next(p);
		set_float(out, array_of(p, &t)->ndim);
		break;
	}
	case KW_DIMENSION_SIZE: {
		PTok t = tok_next(p);
		Array *arr = array_of(p, &t);
		comma(p);
		int d = expr_to_int(float_arg(p)) - 1;
		set_float(out, d >= 0 && d < arr->ndim ? arr->dims[d] : 0);
		break;
	}
	case KW_FILE_EXISTS: set_float(out, file_readable(p, str_arg(p))); break;
	case KW_MIN_EXTENT: case KW_MAX_EXTENT: {
		/* POV-Ray's bounding box of the object, which it keeps in single
		 * precision as a corner and lengths; an unbounded one is +-1e10 */
		PTok t = tok_next(p);
		Value *v = parse_ident_value(p, &t, VAL_OBJECT);
		if (!v)
			parse_expected(p, &t, "an object identifier");
		Vec3 lo, hi;
		if (!bvh_object_extent(v->ptr, &lo, &hi)) {
			/* (a false return may leave a member's box in lo and hi) */
			lo = v3(-1e10, -1e10, -1e10);
			hi = v3(1e10, 1e10, 1e10);
		}
		/* (each component on its own: gcc 12.2 -O3 turned the loop over the
		 * three into packed code that left x and y of min_extent in double
		 * precision) */
		bool lower = code == KW_MIN_EXTENT;
		set_vec(out, v3(extent_single(lo.x, hi.x, lower), extent_single(lo.y, hi.y, lower),
		                extent_single(lo.z, hi.z, lower)));
		break;
	}
	case KW_TRACE: scene_trace(p, out); break;
	case KW_INSIDE: {
		const Object *o = object_arg(p);
		parse_optional_comma(p);
		Vec3 q = vec_arg(p);
		set_float(out, object_inside(o, q));
		break;
	}
	case KW_VTURBULENCE: {
		/* POV-Ray's DTurbulence, the displacement warp turbulence adds; its
		 * lambda and omega are single precision, its octaves 1 to 10 */
		float lambda = (float)float_arg(p);
		take_comma(p);
		float omega = (float)float_arg(p);
		take_comma(p);
		a = float_arg(p);
		int oct = a < 1 ? 1 : a > 10 ? 10 : (int)a;
		take_comma(p);
		va = vec_arg(p);
		take_comma(p);
		noise_init();
		set_vec(out, noise_turb_vec(va, oct, omega, lambda));
		break;
	}
	case KW_STRCMP: {
		char *s1 = str_arg(p);
		comma(p);
		int c = strcmp(s1, str_arg(p));
		set_float(out, c < 0 ? -1 : c > 0);
		break;
	}
	case KW_STRLEN: set_float(out, (double)strlen(str_arg(p))); break;
	case KW_ASC: set_float(out, (unsigned char)str_arg(p)[0]); break;
	case KW_VAL: set_float(out, atof(str_arg(p))); break;
	case KW_VDOT: va = vec_arg(p); comma(p); vb = vec_arg(p); set_float(out, v3dot(va, vb)); break;
	case KW_VLENGTH: set_float(out, v3len(vec_arg(p))); break;
	case KW_VCROSS: va = vec_arg(p); comma(p); vb = vec_arg(p); set_vec(out, v3cross(va, vb)); break;
	case KW_VNORMALIZE:
		va = vec_arg(p);
		if (v3len(va) == 0) {
			diag_warning(at, "normalizing a zero-length vector");
			set_vec(out, va);
		} else {
			set_vec(out, v3norm(va));
		}
		break;
	case KW_VROTATE: va = vec_arg(p); comma(p); vb = vec_arg(p); set_vec(out, rotate_vec(va, vb)); break;
	case KW_VAXIS_ROTATE:
		va = vec_arg(p); comma(p); vb = vec_arg(p); comma(p); a = float_arg(p);
		set_vec(out, axis_rotate(va, vb, a));
		break;
	case KW_CHR: {
		a = param_arg(p);
		if (!(a >= 0 && a < 65536))
			diag_error(at, "chr(%g): a character code must be from 0 to 65535", a);
		char c = (char)(int)a;
		set_str(p, out, &c, 1);
		break;
	}
	case KW_STR: {
		a = float_arg(p); comma(p);
		int l = expr_to_int(float_arg(p)); comma(p);
		int pr = expr_to_int(float_arg(p));
		char buf[512];
		fmt_str(buf, sizeof buf, a, l, pr);
		set_str(p, out, buf, strlen(buf));
		break;
	}
	case KW_VSTR: {
		/* vstr(N, V, separator, L, P) */
		int n = expr_to_int(float_arg(p));
		comma(p);
		Value v;
		expr_add(p, &v);
		need_numeric(&v, at, "vstr");
		comma(p);
		char *sep = str_arg(p);
		comma(p);
		int l = expr_to_int(float_arg(p)); comma(p);
		int pr = expr_to_int(float_arg(p));
		/* POV-Ray prints 2 to 5 components of the value as it was read:
		 * a float is not promoted (vstr(3, 2, ...) is "2,0,0"), and the
		 * components past the value's own are 0 */
		if (n < 2) n = 2;
		if (n > 5) n = 5;
		char buf[2048] = "";
		for (int i = 0; i < n; i++) {
			char one[256];
			fmt_str(one, sizeof one, i < v.n ? v.v[i] : 0, l, pr);
			if (i)
				strncat(buf, sep, sizeof buf - strlen(buf) - 1);
			strncat(buf, one, sizeof buf - strlen(buf) - 1);
		}
		set_str(p, out, buf, strlen(buf));
		break;
	}
	case KW_CONCAT: {
		char buf[4096] = "";
		for (;;) {
			strncat(buf, str_arg(p), sizeof buf - strlen(buf) - 1);
			if (!is_punct(tok_peek(p), ','))
				break;
			tok_next(p);
		}
		set_str(p, out, buf, strlen(buf));
		break;
	}
	case KW_SUBSTR: {
		char *s = str_arg(p);
		comma(p);
		int st = expr_to_int(float_arg(p));
		comma(p);
		int len = expr_to_int(float_arg(p));
		int sl = (int)strlen(s);
		if (st < 1 || len < 0 || st - 1 + len > sl)
			diag_error(at, "substr(\"%s\", %d, %d) reaches outside the string", s, st, len);
		set_str(p, out, s + st - 1, (size_t)len);
		break;
	}
	case KW_STRUPR: case KW_STRLWR: {
		char *s = str_arg(p);
		set_str(p, out, s, strlen(s));
		for (char *c = out->str; *c; c++)
			*c = (char)(code == KW_STRUPR ? toupper((unsigned char)*c) : tolower((unsigned char)*c));
		break;
	}
	default:
		parse_unsupported(p, &kw->t);
	}
	expect(p, ')', "to close the function's arguments");
}

/* index = "[" full "]" { "[" full "]" } ; */
static Value *index_array(Parse *p, const PTok *id)
{
	Array *a = id->sym->val.ptr;
	int idx = 0;
	for (int d = 0; d < a->ndim; d++) {
		expect(p, '[', "to index an array");
		double v = float_arg(p);
		expect(p, ']', "to close an array index");
		int i = expr_to_int(v);
		if (v != v || i < 0 || i >= a->dims[d])
			diag_error(p->prev->loc, "array index %.15g out of range 0..%d for `%.*s`", v, a->dims[d] - 1,
			           id->t.len, id->t.text);
		idx = idx * a->dims[d] + i;
	}
	Value *v = &a->elem[idx];
	if (v->kind == VAL_NONE)
		diag_error(id->t.loc, "array element of `%.*s` used before it was given a value", id->t.len,
		           id->t.text);
	return v;
}

/* The value an identifier token names, arrays indexed. */
static Value *ident_value(Parse *p, const PTok *id)
{
	if (!id->sym)
		diag_error(id->t.loc, "undeclared identifier `%.*s`", id->t.len, id->t.text);
	Value *v = &id->sym->val;
	if (v->kind == VAL_ARRAY && is_punct(tok_peek(p), '['))
		v = index_array(p, id);
	return v;
}

/* The unevaluated #declare is used: now it is an error. */
_Noreturn void expr_lazy_used(Parse *p, const Lazy *lz, const Token *use)
{
	if (p->lazy_jmp) {
		/* inside a #declare that can itself be kept lazy */
		p->lazy_loc = use->loc;
		p->lazy_kw = lz->what;
		longjmp(*p->lazy_jmp, 1);
	}
	diag_error(use->loc, "`%.*s` uses `%s` (declared at %s:%d:%d), which is not supported yet", use->len,
	           use->text, lz->what >= 0 ? kw_name(lz->what) : "a value", lz->loc.file, lz->loc.line, lz->loc.col);
}

/* component = "x" | "y" | "z" | "t" | "u" | "v" | "red" | "green" | "blue" | "filter" |
 *     "transmit" | "gray" ; */
static int component(Parse *p, const Value *v, const PTok *name)
{
	int idx = -1;
	if (name->t.kind == TK_KEYWORD) {
		switch (name->t.code) {
		case KW_X: case KW_U: case KW_RED: idx = 0; break;
		case KW_Y: case KW_V: case KW_GREEN: idx = 1; break;
		case KW_Z: case KW_BLUE: idx = 2; break;
		case KW_T: case KW_FILTER: idx = 3; break;
		case KW_TRANSMIT: idx = 4; break;
		case KW_GRAY: idx = 5; break;
		}
	}
	if (idx < 0)
		parse_expected(p, name, "a component name (x y z t u v red green blue filter transmit gray) after '.'");
	if (v->kind == VAL_COLOUR && name->t.code == KW_T)
		idx = 4;
	if (idx < 5 && (idx >= v->n || v->n == 1))
		diag_error(name->t.loc, "bad operands for period operator: a %d-component value has no .%.*s",
		           v->n, name->t.len, name->t.text);
	return idx;
}

static void colour_keyword(Parse *p, PTok kw, Value *out);

/* A numeric primary's optional ". component". */
static void postfix(Parse *p, Value *out)
{
	if (is_punct(tok_peek(p), '.')) {
		tok_next(p);
		PTok name = tok_next(p);
		int idx = component(p, out, &name);
		double c = idx == 5 ? 0.297 * out->v[0] + 0.589 * out->v[1] + 0.114 * out->v[2] : out->v[idx];
		set_float(out, c);
	}
}

/* primary = ( NUMBER | STRING | IDENT [ index ] | "(" full ")" | "<" add [","] add [
 *     [","] add [ [","] add [ [","] add ] ] ] [","] ">" | colour_keyword | builtin ) [ "."
 *     component ] ; */
static void primary_body(Parse *p, Value *out)
{
	PTok t = tok_next(p);
	memset(out, 0, sizeof *out);
	switch (t.t.kind) {
	case TK_NUMBER:
		set_float(out, t.t.num);
		break;
	case TK_STRING:
		out->kind = VAL_STRING;
		out->str = expr_decode_string(p, &t.t);
		break;
	case TK_IDENT: {
		Value *v = ident_value(p, &t);
		if (v->kind == VAL_LAZY)
			expr_lazy_used(p, v->ptr, &t.t);
		if (v->kind == VAL_FUNCTION) {
			fnc_call(p, &t, v->ptr, out);
			break;
		}
		if (v->kind == VAL_SPLINE) {
			parse_spline_call(p, &t, v->ptr, out);
			break;
		}
		if (!is_numeric(v) && v->kind != VAL_STRING)
			parse_expected(p, &t, "a numeric expression");
		*out = *v;
		break;
	}
	case TK_PUNCT:
		if (t.t.code == '(') {
			expr_full(p, out);
			expect(p, ')', "to close the parenthesis");
		} else if (t.t.code == '<') {
			/* As POV-Ray: the comma after each of the first four
			 * components is optional, so it may trail before the '>' */
			int n = 0;
			for (;;) {
				Value c;
				SrcLoc at = tok_peek(p)->t.loc;
				expr_add(p, &c);
				out->v[n++] = need_float(&c, at, "a vector component");
				bool comma = n < 5 && take_comma(p);
				if (is_punct(tok_peek(p), '>')) {
					tok_next(p);
					break;
				}
				if (n == 5) {
					/* POV-Ray takes no comma after the fifth */
					take_comma(p);
					diag_error(tok_peek(p)->t.loc, "a vector has at most 5 components");
				}
				if (!comma && !starts_component(tok_peek(p))) {
					PTok s = tok_next(p);
					parse_expected(p, &s, "',' or '>' in a vector");
				}
			}
			if (n < 2)
				diag_error(t.t.loc, "a vector needs at least 2 components");
			out->kind = VAL_VECTOR;
			out->n = n;
		} else {
			parse_expected(p, &t, "a numeric expression");
		}
		break;
	case TK_KEYWORD:
		switch (t.t.code) {
		case KW_RGB: case KW_RGBF: case KW_RGBT: case KW_RGBFT:
		case KW_SRGB: case KW_SRGBF: case KW_SRGBT: case KW_SRGBFT:
		case KW_COLOR: case KW_COLOUR:
		case KW_RED: case KW_GREEN: case KW_BLUE: case KW_FILTER: case KW_TRANSMIT:
			colour_keyword(p, t, out);
			return;
		}
		builtin(p, &t, out);
		break;
	default:
		parse_expected(p, &t, "a numeric expression");
	}
	/* Strings take no postfix: not peeking after them keeps a #debug from
	 * running the directive that follows it before it prints. */
	if (is_numeric(out))
		postfix(p, out);
}

/* Every nesting -- parentheses, vector components, function arguments,
 * string functions -- passes through here, so one depth count bounds them
 * all before the C stack runs out. */
static void primary(Parse *p, Value *out)
{
	enter(p, tok_peek(p)->t.loc);
	primary_body(p, out);
	p->depth--;
}

/* sRGB -> the scene's working space (§6.3). */
static double srgb_decode(Parse *p, double v)
{
	double lin = v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
	const Settings *s = &p->scene->settings;
	if (!s->assumed_gamma_srgb && s->assumed_gamma > 0 && fabs(s->assumed_gamma - 1) > 1e-9)
		return pow(lin, 1 / s->assumed_gamma);
	return lin;
}

/* channel = ( "red" | "green" | "blue" | "filter" | "transmit" ) add ; */
/* `red f`, `green f`, ... after a colour replace single channels. */
static void channel_overrides(Parse *p, double *c)
{
	for (;;) {
		const PTok *t = tok_peek(p);
		if (t->t.kind != TK_KEYWORD)
			return;
		int idx;
		switch (t->t.code) {
		case KW_RED: idx = 0; break;
		case KW_GREEN: idx = 1; break;
		case KW_BLUE: idx = 2; break;
		case KW_FILTER: idx = 3; break;
		case KW_TRANSMIT: idx = 4; break;
		default: return;
		}
		tok_next(p);
		c[idx] = expr_float(p);
	}
}

/* colour_keyword = ( "rgb" | "rgbf" | "rgbt" | "rgbft" | "srgb" | "srgbf" | "srgbt" |
 *     "srgbft" ) add { channel } | ( "color" | "colour" ) colour | channel { channel } ; */
/* rgb/rgbf/rgbt/rgbft/srgb... and the single-channel keywords. */
static void colour_keyword(Parse *p, PTok kw, Value *out)
{
	int code = kw.t.code;
	memset(out, 0, sizeof *out);
	out->kind = VAL_COLOUR;
	out->n = 5;
	if (code == KW_COLOR || code == KW_COLOUR) {
		Colour c = expr_colour(p);
		double v[5] = {c.r, c.g, c.b, c.f, c.t};
		memcpy(out->v, v, sizeof v);
		return;
	}
	if (code == KW_RED || code == KW_GREEN || code == KW_BLUE || code == KW_FILTER || code == KW_TRANSMIT) {
		double f = expr_float(p);
		int idx = code == KW_RED ? 0 : code == KW_GREEN ? 1 : code == KW_BLUE ? 2 : code == KW_FILTER ? 3 : 4;
		out->v[idx] = f;
		channel_overrides(p, out->v);
		return;
	}
	bool srgb = code == KW_SRGB || code == KW_SRGBF || code == KW_SRGBT || code == KW_SRGBFT;
	if (srgb && !p->assumed_gamma_seen)
		diag_error(kw.t.loc, "cannot parse sRGB colours before assumed_gamma has been set");
	int n = (code == KW_RGB || code == KW_SRGB) ? 3 : (code == KW_RGBFT || code == KW_SRGBFT) ? 5 : 4;
	double v[5] = {0};
	expr_vector_n(p, v, n);
	out->v[0] = v[0];
	out->v[1] = v[1];
	out->v[2] = v[2];
	if (code == KW_RGBF || code == KW_SRGBF)
		out->v[3] = v[3];
	else if (code == KW_RGBT || code == KW_SRGBT)
		out->v[4] = v[3];
	else if (n == 5) {
		out->v[3] = v[3];
		out->v[4] = v[4];
	}
	if (srgb)
		for (int i = 0; i < 3; i++)
			out->v[i] = srgb_decode(p, out->v[i]);
	channel_overrides(p, out->v);
}

Colour val_to_colour(const Value *v)
{
	Colour c = {0, 0, 0, 0, 0};
	double x[5] = {0};
	if (v->n == 1) {
		for (int i = 0; i < 5; i++)
			x[i] = v->v[0];
	} else {
		for (int i = 0; i < v->n && i < 5; i++)
			x[i] = v->v[i];
	}
	c.r = x[0];
	c.g = x[1];
	c.b = x[2];
	c.f = x[3];
	c.t = x[4];
	return c;
}

bool expr_starts_string(Parse *p)
{
	const PTok *t = tok_peek(p);
	if (t->t.kind == TK_STRING)
		return true;
	if (t->t.kind == TK_IDENT)
		return t->sym && t->sym->val.kind == VAL_STRING;
	if (t->t.kind != TK_KEYWORD)
		return false;
	switch (t->t.code) {
	case KW_STR: case KW_CONCAT: case KW_CHR: case KW_SUBSTR: case KW_STRUPR: case KW_STRLWR:
	case KW_VSTR: case KW_DATETIME:
		return true;
	}
	return false;
}

bool expr_starts_colour(Parse *p)
{
	const PTok *t = tok_peek(p);
	if (t->t.kind == TK_KEYWORD) {
		switch (t->t.code) {
		case KW_RGB: case KW_RGBF: case KW_RGBT: case KW_RGBFT:
		case KW_SRGB: case KW_SRGBF: case KW_SRGBT: case KW_SRGBFT:
		case KW_COLOR: case KW_COLOUR:
		case KW_RED: case KW_GREEN: case KW_BLUE: case KW_FILTER: case KW_TRANSMIT:
			return true;
		}
		return false;
	}
	return expr_ident_kind(p) == VAL_COLOUR;
}

ValKind expr_ident_kind(Parse *p)
{
	const PTok *t = tok_peek(p);
	if (t->t.kind != TK_IDENT || !t->sym)
		return VAL_NONE;
	const Value *v = &t->sym->val;
	if (v->kind == VAL_ARRAY) {
		/* an element's kind, if the array is indexed here */
		const Token *n = tok_raw_peek(p);
		const Array *a = v->ptr;
		if (n->kind == TK_PUNCT && n->code == '[')
			return a->elem[0].kind;
	}
	return v->kind;
}

/* colour = [ "color" | "colour" ] ( channel { channel } | add { channel } ) ; */
Colour expr_colour(Parse *p)
{
	const PTok *t = tok_peek(p);
	if (is_kw(t, KW_COLOR) || is_kw(t, KW_COLOUR))
		tok_next(p);
	Colour c = {0, 0, 0, 0, 0};
	t = tok_peek(p);
	bool channel_first = t->t.kind == TK_KEYWORD &&
	        (t->t.code == KW_RED || t->t.code == KW_GREEN || t->t.code == KW_BLUE ||
	         t->t.code == KW_FILTER || t->t.code == KW_TRANSMIT);
	if (!channel_first) {
		Value v;
		SrcLoc at = t->t.loc;
		expr_add(p, &v);
		need_numeric(&v, at, "a colour");
		c = val_to_colour(&v);
	}
	double v[5] = {c.r, c.g, c.b, c.f, c.t};
	channel_overrides(p, v);
	Colour r = {v[0], v[1], v[2], v[3], v[4]};
	return r;
}

/* float = add ; */
double expr_float(Parse *p)
{
	Value v;
	SrcLoc at = tok_peek(p)->t.loc;
	expr_add(p, &v);
	if (v.kind == VAL_FLOAT)
		return v.v[0];
	if (is_numeric(&v))
		diag_error(at, "expected a float, found a %d-component %s", v.n, val_kind_name(v.kind));
	diag_error(at, "expected a float, found %s %s", val_kind_article(v.kind), val_kind_name(v.kind));
}

void expr_vector_n(Parse *p, double *out, int n)
{
	Value v;
	SrcLoc at = tok_peek(p)->t.loc;
	expr_add(p, &v);
	need_numeric(&v, at, "a vector");
	for (int i = 0; i < n; i++)
		out[i] = v.n == 1 ? v.v[0] : i < v.n ? v.v[i] : 0;
}

/* vector = add ; */
Vec3 expr_vector(Parse *p)
{
	double v[3];
	expr_vector_n(p, v, 3);
	return v3(v[0], v[1], v[2]);
}

/* string_expr = primary ; */
/* Strings have no operators, so a string expression is one primary and
 * nothing after it is read. */
char *expr_string(Parse *p)
{
	Value v;
	SrcLoc at = tok_peek(p)->t.loc;
	primary(p, &v);
	if (v.kind != VAL_STRING)
		diag_error(at, "expected a string, found %s %s", val_kind_article(v.kind), val_kind_name(v.kind));
	return v.str;
}

double expr_paren_float(Parse *p)
{
	expect(p, '(', "before the condition");
	Value v;
	SrcLoc at = tok_peek(p)->t.loc;
	expr_full(p, &v);
	expect(p, ')', "after the condition");
	return need_float(&v, at, "a condition");
}
