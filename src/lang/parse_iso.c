/* parse_iso.c: shapes made of user functions (isosurface), whose bodies
 * func_compile.c compiles; the shapes themselves are geometry's. */
#include "lang/parse_api.h"
#include "lang/func_compile.h"
#include "geometry/shapes.h"

#include <math.h>

enum { ISO_MAX_TRACE = 10 };

/* iso_container = "contained_by" "{" ( "box" "{" vector [","] vector "}"
 *     | "sphere" "{" vector [","] float "}" ) "}" ; */
static void iso_container(Parse *p, const PTok *kw, IsoParams *q)
{
	parse_open_block(p, kw);
	PTok k = tok_next(p);
	if (k.t.kind == TK_KEYWORD && k.t.code == KW_BOX) {
		parse_open_block(p, &k);
		Vec3 a = expr_vector(p), b = parse_comma_vector(p);
		parse_close_block(p, &k);
		q->sphere = false;
		q->lo = v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
		q->hi = v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
	} else if (k.t.kind == TK_KEYWORD && k.t.code == KW_SPHERE) {
		parse_open_block(p, &k);
		q->centre = expr_vector(p);
		q->radius = parse_comma_float(p);
		parse_close_block(p, &k);
		q->sphere = true;
	} else {
		parse_expected(p, &k, "`box` or `sphere` in contained_by");
	}
	parse_close_block(p, kw);
}

/* isosurface = "isosurface" "{" "function" "{" fn_or "}" { iso_item } object_modifiers "}" ;
 * iso_item = iso_container | "threshold" float | "accuracy" float | "max_gradient" float
 *     | "evaluate" float [","] float [","] float | "open" | "max_trace" float
 *     | "all_intersections" ; */
Object *parse_isosurface(Parse *p, const PTok *kw)
{
	(void)kw;
	PTok fk = tok_next(p);
	if (fk.t.kind != TK_KEYWORD || fk.t.code != KW_FUNCTION)
		parse_expected(p, &fk, "`function` (an isosurface starts with its function)");
	const FnProg *fn = fnc_parse_xyz(p, &fk);
	IsoParams q = {.lo = {-1, -1, -1}, .hi = {1, 1, 1}, .accuracy = 0.001, .max_gradient = 1.1,
	               .closed = true, .max_trace = 1, .loc = fk.t.loc};
	SrcLoc acc_at = fk.t.loc, mg_at = fk.t.loc, mt_at = fk.t.loc;
	for (;;) {
		const PTok *t = tok_peek(p);
		if (t->t.kind != TK_KEYWORD)
			break;
		int code = t->t.code;
		if (code == KW_CONTAINED_BY) {
			PTok ck = tok_next(p);
			iso_container(p, &ck, &q);
		} else if (code == KW_THRESHOLD) {
			tok_next(p);
			q.threshold = expr_float(p);
		} else if (code == KW_ACCURACY) {
			acc_at = tok_next(p).t.loc;
			q.accuracy = expr_float(p);
		} else if (code == KW_MAX_GRADIENT) {
			mg_at = tok_next(p).t.loc;
			q.max_gradient = expr_float(p);
		} else if (code == KW_MAX_TRACE) {
			mt_at = tok_next(p).t.loc;
			q.max_trace = expr_to_int(expr_float(p));
		} else if (code == KW_EVALUATE) {
			tok_next(p);
			q.eval = true;
			q.eval_param[0] = expr_float(p);
			q.eval_param[1] = parse_comma_float(p);
			q.eval_param[2] = parse_comma_float(p);
		} else if (code == KW_OPEN) {
			tok_next(p);
			q.closed = false;
		} else if (code == KW_ALL_INTERSECTIONS) {
			tok_next(p);
			q.max_trace = ISO_MAX_TRACE;
		} else {
			break;
		}
	}
	if (!(q.accuracy > 0)) {
		diag_warning(acc_at, "isosurface 'accuracy' is not positive; using 0.001 (the default)");
		q.accuracy = 0.001;
	}
	if (!(q.max_gradient > 0)) {
		diag_warning(mg_at, "isosurface 'max_gradient' is not positive; using 1.1 (the default)");
		q.max_gradient = 1.1;
	}
	if (q.max_trace > ISO_MAX_TRACE) {
		diag_warning(mt_at, "isosurface 'max_trace' exceeds the maximum of %d; using %d", ISO_MAX_TRACE,
		             ISO_MAX_TRACE);
		q.max_trace = ISO_MAX_TRACE;
	}
	if (q.max_trace < 1) {
		diag_warning(mt_at, "isosurface 'max_trace' is not positive; using 1 (the default)");
		q.max_trace = 1;
	}
	return isosurface_new(p->scene, fn, &q);
}

/* par_function = "function" "{" fn_or "}" ; (POV-Ray tries a bare
 * expression here, and fails on every one tried: `u, v, 0` gives
 * "Expected 'operand'") */
static const FnProg *par_function(Parse *p)
{
	PTok fk = tok_next(p);
	if (fk.t.kind != TK_KEYWORD || fk.t.code != KW_FUNCTION)
		parse_expected(p, &fk, "`function` (a parametric surface's x, y and z are three "
		               "function { } blocks)");
	return fnc_parse_xyz(p, &fk);
}

/* parametric = "parametric" "{" par_function [","] par_function [","] par_function
 *     vector [","] vector { par_item } object_modifiers "}" ;
 * par_item = iso_container | "accuracy" float | "max_gradient" float
 *     | "precompute" float [","] [ "x" ] [","] [ "y" ] [","] [ "z" ] ; */
Object *parse_parametric(Parse *p, const PTok *kw)
{
	ParametricSpec s = {.lo = {-1, -1, -1}, .hi = {1, 1, 1}, .accuracy = 0.001, .max_gradient = 1};
	for (int k = 0; k < 3; k++) {
		if (k)
			parse_optional_comma(p);
		s.fn[k] = par_function(p);
	}
	double a[2], b[2];
	expr_vector_n(p, a, 2);
	parse_optional_comma(p);
	expr_vector_n(p, b, 2);
	s.u1 = a[0], s.v1 = a[1], s.u2 = b[0], s.v2 = b[1];
	SrcLoc pre_at = kw->t.loc;
	for (;;) {
		const PTok *t = tok_peek(p);
		if (t->t.kind != TK_KEYWORD)
			break;
		int code = t->t.code;
		if (code == KW_CONTAINED_BY) {
			PTok ck = tok_next(p);
			IsoParams q = {0};
			iso_container(p, &ck, &q);
			s.sphere = q.sphere;
			s.lo = q.lo, s.hi = q.hi, s.centre = q.centre, s.radius = q.radius;
		} else if (code == KW_ACCURACY) {
			tok_next(p);
			s.accuracy = expr_float(p);
		} else if (code == KW_MAX_GRADIENT) {
			tok_next(p);
			s.max_gradient = expr_float(p);
		} else if (code == KW_PRECOMPUTE) {
			pre_at = tok_next(p).t.loc;
			s.precompute_depth = expr_to_int(expr_float(p));
			static const int axis[3] = {KW_X, KW_Y, KW_Z};
			for (int k = 0; k < 3; k++) {
				parse_optional_comma(p);
				if (parse_take_kw(p, axis[k]))
					s.precompute_flags |= 1 << k;
			}
		} else {
			break;
		}
	}
	if (s.precompute_flags && (s.precompute_depth < 1 || s.precompute_depth > 20))
		diag_error(pre_at, "precompute: the depth must be 1 to 20 (%d)", s.precompute_depth);
	return parametric_new(p->scene, &s);
}
